"""A fall: from beta = 0.3 rad with zero torque (printed model) the robot tips over; the step
in which |beta| or |xi| passes fall_angle is discarded at the crossing, located by the integrator
whatever the communication step, and the instance reports it the way FMI 2.0 masters expect.

Oracle: this file is the one a master sees (fmpy, through the built .fmu); export/unicycle-plant/tests/fall.rs checks
the same crossing on the plant's Rust API, without the C boundary, and is the faster inner-loop check.
The two must agree; a disagreement is a defect of the FMU layer.
"""

import math

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2LastSuccessfulTime

from conftest import DISCARD, ERROR, OK, STATE_NAMES

H = 1e-3
OUTPUTS = STATE_NAMES + ("T_theta_applied", "T_psi_applied", "i1", "i2")


def run_until_discard(p, t_max=2.0):
    """Steps until fmi2DoStep does not return OK; returns (t, status, outputs before the step)."""
    t = 0.0
    while t < t_max:
        before = p.get_reals(OUTPUTS)
        status = p.do_step(t, H)
        if status != OK:
            return t, status, before
        t += H
    pytest.fail(f"the robot did not fall within {t_max} s: {p.get_reals(STATE_NAMES)}")


def test_fall_is_discarded(instance):
    p = instance("UnicyclePlant")
    p.initialize(beta=0.3)
    fall_angle = p.get("fall_angle")[0]
    assert fall_angle == pytest.approx(math.pi / 2, abs=1e-15)

    t, status, before = run_until_discard(p)
    print(f"discarded in the step from t = {t!r}; outputs then: {before}")
    assert status == DISCARD
    assert 0.1 < t < 1.0
    assert p.terminated() is True
    # The integrator stops at the crossing, located on its dense output: the last successful
    # time lies inside the failing step, and the outputs are the state there, one angle at
    # fall_angle (to the accuracy of the located time) and all finite.
    last = p.last_successful_time()
    print(f"last successful time {last!r}")
    assert t < last <= t + H
    after = p.get_reals(OUTPUTS)
    assert all(math.isfinite(v) for v in after)
    edge = max(abs(after[2]), abs(after[3]))
    assert fall_angle <= edge < fall_angle + 1e-6
    # ... and the state moved on from the last communication point.
    assert after[:8] != before[:8]
    # The reason is logged (as a discard, under the instance's own name).
    discards = [m for m in p.messages if m[1] == DISCARD]
    assert any("fell" in m[3] for m in discards), p.messages
    assert all(m[0] == p.name for m in p.messages)
    # No further step: fmi2Error, with a message.
    n_before = len(p.messages)
    assert p.do_step(last, H) == ERROR
    assert len(p.messages) > n_before and p.messages[-1][1] == ERROR
    assert p.last_successful_time() == last  # status still readable after the refused step


def test_fmpy_do_step_raises_on_discard(instance):
    """What a plain fmpy master sees: FMU2Slave.doStep raises FMICallException for any status
    above fmi2Warning, with the status attached."""
    p = instance("UnicyclePlant")
    p.initialize(beta=0.3)
    t = 0.0
    with pytest.raises(FMICallException) as exc:
        for _ in range(2000):
            p.fmu.doStep(t, H)
            t += H
    assert exc.value.status == DISCARD
    assert t < p.fmu.getRealStatus(fmi2LastSuccessfulTime) <= t + H
    with pytest.raises(FMICallException) as exc:
        p.fmu.doStep(t, H)
    assert exc.value.status == ERROR


def fall_time(p, h, t_max=2.0):
    """Steps of size h until one is not OK; returns (status, last successful time)."""
    k = 0
    while k * h < t_max:
        status = p.do_step(k * h, h)
        if status != OK:
            return status, p.last_successful_time()
        k += 1
    pytest.fail(f"no fall with h = {h}")


@pytest.mark.parametrize("model", [1, 2])
def test_a_fall_inside_one_long_step_is_found(instance, model):
    """One fmi2DoStep(0, h) with h = 1, 2, 5 s or 1e6 s is fmi2Discard at the same crossing time
    as with 1 ms steps, within 1e-9 s, with the state there as outputs (while the fall was checked
    only at communication points, it returned fmi2OK with the robot carried through the fall, or
    failed with 'more than 100000 steps')."""
    short = instance("UnicyclePlant")
    short.initialize(beta=0.3, equations=model)
    status, t_fall = fall_time(short, H)
    assert status == DISCARD
    x_fall = short.get_reals(STATE_NAMES)
    for h in (1.0, 2.0, 5.0, 1e6):
        p = instance("UnicyclePlant")
        p.initialize(beta=0.3, equations=model)
        status = p.do_step(0.0, h)
        t = p.last_successful_time()
        x = p.get_reals(STATE_NAMES)
        message = [m[3] for m in p.messages if m[1] == DISCARD][-1]
        print(f"model {model}, h = {h}: status {status}, fall at {t!r} (1 ms steps: {t_fall!r}, "
              f"difference {t - t_fall:.3g} s); {message}")
        assert status == DISCARD
        assert abs(t - t_fall) < 1e-9
        assert max(abs(a - b) for a, b in zip(x, x_fall)) < 1e-6
        angle = "beta" if abs(x[2]) >= abs(x[3]) else "xi"
        assert f"|{angle}| = " in message and "fell at t = " in message and "fall_angle" in message
        assert p.terminated() is True
