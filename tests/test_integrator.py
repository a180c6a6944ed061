"""Accuracy of the embedded Dormand-Prince integrator, seen through the FMU: a 0.3 s run
from a tilted, moving state (printed model, constant torques) at the default tolerances agrees
with a tight-tolerance run to 1e-7 rad, and the error shrinks with the tolerance.

With 1 ms communication steps one DOPRI5 step per communication step is already accurate to
rounding, so the tolerance study uses one 0.3 s communication step, where the integrator
chooses all its steps itself (measured: rtol 1e-4 -> 1.7e-5 rad, 1e-6 -> 9.7e-8 rad,
1e-8 -> 6.0e-10 rad; default tolerances: 2.8e-17 rad at h = 1 ms, 6.0e-10 rad at h = 0.3 s)."""

import pytest

from conftest import STATE_NAMES

T_END = 0.3
START = dict(beta=0.05, xi=-0.04, theta_dot=0.5, T_theta=2.0, T_psi=-1.0)
TIGHT = dict(rtol=1e-13, atol=1e-15)
ANGLES = STATE_NAMES[:4]


def final_state(instance, h, **params):
    p = instance("UnicyclePlant")
    p.initialize(**START, **params)
    t = 0.0
    for _ in range(round(T_END / h)):
        p.step_ok(t, h)
        t += h
    return p.get_reals(STATE_NAMES)


def angle_error(x, ref):
    return max(abs(a - b) for a, b in zip(x[:4], ref[:4]))


@pytest.fixture(scope="module")
def reference(fmus):
    # Module-scoped runs need their own instance handling.
    from conftest import Instance

    out = {}
    for h in (1e-3, T_END):
        p = Instance(fmus["UnicyclePlant"], f"reference_{h}")
        try:
            p.initialize(**START, **TIGHT)
            t = 0.0
            for _ in range(round(T_END / h)):
                p.step_ok(t, h)
                t += h
            out[h] = p.get_reals(STATE_NAMES)
        finally:
            p.free()
    return out


def test_reference_is_converged(reference):
    # The tight runs with 300 communication steps and with one agree to rounding.
    diff = angle_error(reference[1e-3], reference[T_END])
    print(f"tight tolerance, h = 1 ms vs one 0.3 s step: {diff:.3g} rad")
    assert diff < 1e-12
    # And the robot moved (the pitch falls by more than a radian in 0.3 s).
    assert abs(reference[1e-3][3] - START["xi"]) > 1.0


@pytest.mark.parametrize("h", [1e-3, T_END], ids=["h=1ms", "h=0.3s"])
def test_default_tolerances_meet_the_accuracy_target(instance, reference, h):
    err = angle_error(final_state(instance, h), reference[1e-3])
    print(f"default tolerances, h = {h}: max angle error {err:.3g} rad")
    assert err < 1e-7


def test_error_shrinks_with_tolerance(instance, reference):
    errors = {rtol: angle_error(final_state(instance, T_END, rtol=rtol), reference[1e-3]) for rtol in (1e-4, 1e-6, 1e-8)}
    print("one 0.3 s step: " + ", ".join(f"rtol {k:g}: {v:.3g} rad" for k, v in errors.items()))
    e4, e6, e8 = errors[1e-4], errors[1e-6], errors[1e-8]
    assert e4 > e6 > e8 > 0
    assert e4 >= 100 * e8, errors
    # The global error stays within a modest multiple of the requested relative tolerance
    # and is not absurdly small either (the tolerance really reaches the integrator).
    assert 1e-6 < e4 < 1e-4
    assert 1e-9 < e6 < 1e-6
    assert e8 < 1e-8
