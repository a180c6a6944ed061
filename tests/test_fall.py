"""5. A fall: from beta = 0.3 rad with zero torque (printed model) the robot tips over; the step
in which |beta| or |xi| would pass fall_angle is discarded and the instance reports it the way
FMI 2.0 masters expect."""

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
    # The last successful time is the start of the failing step: the master's last
    # communication point, a multiple of h, before the failing step's end.
    last = p.last_successful_time()
    assert last == t
    assert abs(last / H - round(last / H)) < 1e-9
    assert last < t + H
    # The outputs keep their last finite values (those at `last`).
    after = p.get_reals(OUTPUTS)
    assert after == before
    assert all(math.isfinite(v) for v in after)
    assert abs(after[2]) <= fall_angle and abs(after[3]) <= fall_angle
    # ... and the robot was on its way down: one of the angles is close to the limit.
    assert max(abs(after[2]), abs(after[3])) > 1.3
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
    assert p.fmu.getRealStatus(fmi2LastSuccessfulTime) == t
    with pytest.raises(FMICallException) as exc:
        p.fmu.doStep(t, H)
    assert exc.value.status == ERROR
