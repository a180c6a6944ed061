"""Irregular communication steps: every step is accepted, the FMU lands exactly on each
communication point, and the final state equals a regular-step run's."""

import math

from conftest import STATE_NAMES

# One cycle sums to 0.01 s (in decimal); 30 cycles make 0.3 s. A tiny step (1 us) and a long one
# (6 ms, six times the regular step) are among them.
CYCLE = [0.0007, 0.0013, 0.00031, 0.00169, 0.000001, 0.005999]
STEPS = CYCLE * 30
START = dict(beta=0.05, xi=-0.04, theta_dot=0.5, T_theta=2.0, T_psi=-1.0)


def test_irregular_steps_land_exactly(instance):
    assert len(STEPS) == 180
    assert abs(math.fsum(STEPS) - 0.3) < 1e-15

    p = instance("UnicyclePlant")
    p.initialize(**START)
    t = 0.0
    for h in STEPS:
        status = p.do_step(t, h)
        assert status == 0, f"fmi2DoStep({t!r}, {h!r}) returned {status}: {p.log_text()}"
        t += h  # the master's accumulation
        # After each step the FMU's time is exactly the master's communication point.
        assert p.last_successful_time() == t
    assert p.terminated() is False
    # The accumulated time is the exact sum up to rounding of the accumulation itself.
    assert abs(t - math.fsum(STEPS)) <= 4 * len(STEPS) * math.ulp(0.3)
    x_irregular = p.get_reals(STATE_NAMES)

    q = instance("UnicyclePlant")
    q.initialize(**START)
    tq, h = 0.0, 1e-3
    for _ in range(300):
        q.step_ok(tq, h)
        tq += h
    x_regular = q.get_reals(STATE_NAMES)
    assert abs(tq - t) < 1e-14

    diff = max(abs(a - b) for a, b in zip(x_irregular, x_regular))
    print(f"irregular vs regular steps: final time {t!r} vs {tq!r}, max state difference {diff:.3g}")
    assert diff < 1e-8
    # Sanity: the state moved far from the start, so agreement is meaningful.
    assert abs(x_regular[3] - START["xi"]) > 1.0
