"""The integrator's work is visible as Integer outputs of the plant (n_steps,
n_rejected, n_rhs, cumulative since initialization), so a user sees what a tolerance costs."""

import pytest

H = 0.01


def work_after(instance, rtol, steps=25):
    p = instance("UnicyclePlant")
    p.initialize(beta=0.1, xi=0.05, theta_dot=1.0, T_theta=-45.0, T_psi=3.0, rtol=rtol, atol=rtol * 1e-2)
    assert p.get("n_steps", "n_rejected", "n_rhs") == [0, 0, 0]
    for k in range(steps):
        p.step_ok(k * H, H)
    return p.get("n_steps", "n_rejected", "n_rhs")


def test_counters_grow_with_the_tolerance(instance):
    loose, tight = work_after(instance, 1e-4), work_after(instance, 1e-12)
    print(f"rtol 1e-4: steps, rejected, rhs = {loose}; rtol 1e-12: {tight}")
    for steps, rejected, rhs in (loose, tight):
        assert steps >= 25  # at least one accepted step per communication step
        # Six stages per attempted step (first same as last), plus the start-up evaluations.
        assert 6 * (steps + rejected) <= rhs <= 7 * (steps + rejected) + 2
    assert tight[0] > 2 * loose[0] and tight[2] > 2 * loose[2]


def test_counters_restart_at_reset(instance):
    p = instance("UnicyclePlant")
    p.initialize(beta=0.1)
    p.step_ok(0.0, H)
    first = p.get("n_steps", "n_rhs")
    assert first[0] >= 1 and first[1] >= 6
    p.fmu.reset()
    p.initialize(beta=0.1)
    assert p.get("n_steps", "n_rejected", "n_rhs") == [0, 0, 0]
    p.step_ok(0.0, H)
    assert p.get("n_steps", "n_rhs") == first
