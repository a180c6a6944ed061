"""fmi2Reset: after a run with non-default parameters, inputs and start values, a reset
instance initializes exactly like a fresh one (start values back), for every FMU.

Oracle: fmpy is the independent importer here; tests/conformance/tests/reset.rs checks the same
through the project's own loader, fmu-loader, also after fmi2Error. This file checks that a
third-party master sees the same behaviour.
"""

import math

import pytest

from conftest import DISCARD

H = 1e-3


def all_values(inst):
    """Every Real and Integer variable, by name."""
    reals = [n for n, v in inst.unpacked.variables.items() if v.type == "Real"]
    ints = [n for n, v in inst.unpacked.variables.items() if v.type == "Integer"]
    values = dict(zip(reals, inst.fmu.getReal(inst.vr(*reals))))
    values.update(zip(ints, inst.fmu.getInteger(inst.vr(*ints))))
    return values


def fresh_run(inst, steps=50):
    inst.initialize()
    values = [all_values(inst)]
    t = 0.0
    for _ in range(steps):
        inst.step_ok(t, H)
        t += H
        values.append(all_values(inst))
    return values


def same(a, b):
    return all(a[k] == b[k] or (math.isnan(a[k]) and math.isnan(b[k])) for k in a) and a.keys() == b.keys()


def test_plant_reset_restores_start_values(instance):
    p = instance("UnicyclePlant")
    p.initialize(equations=2, actuation=2, M=14.0, rtol=1e-6, beta=0.2, xi=-0.1, psi_dot=1.0, v1=4.0, v2=-3.0, d_amplitude=2.0, d_omega=3.0)
    t = 0.0
    for _ in range(30):
        p.step_ok(t, H)
        t += H
    changed = all_values(p)
    p.fmu.reset()

    expected = fresh_run(instance("UnicyclePlant"))
    assert not same(changed, expected[0])
    got = fresh_run(p)
    assert all(same(a, b) for a, b in zip(got, expected))
    # The fresh run starts upright at rest with the start values of the XML.
    for name in ("M", "rtol", "equations", "actuation", "v1", "beta", "xi"):
        assert got[0][name] == p.unpacked.start(name), name
    assert p.last_successful_time() == pytest.approx(50 * H, abs=1e-15)


def test_plant_reset_after_a_fall(instance):
    """Reset is also the way out of fmi2Discard (StepFailed)."""
    p = instance("UnicyclePlant")
    p.initialize(beta=0.3)
    t, status = 0.0, 0
    while status == 0 and t < 2.0:
        status = p.do_step(t, H)
        t += H
    assert status == DISCARD and p.terminated()
    p.fmu.reset()
    got = fresh_run(p, 10)
    expected = fresh_run(instance("UnicyclePlant"), 10)
    assert all(same(a, b) for a, b in zip(got, expected))
    assert p.terminated() is False


def test_controller_reset_restores_start_values(instance):
    c = instance("FeedbackLinearization")
    c.initialize(equations=2, kp1=100.0, beta=0.3, xi=0.2, beta_dot=1.0)
    c.step_ok(0.0, H)
    changed = all_values(c)
    assert changed["T_theta"] != 0.0 or changed["T_psi"] != 0.0
    c.fmu.reset()
    got = fresh_run(c, 5)
    expected = fresh_run(instance("FeedbackLinearization"), 5)
    assert not same(changed, expected[0])
    assert all(same(a, b) for a, b in zip(got, expected))
    assert got[0]["kp1"] == c.unpacked.start("kp1") and got[0]["beta"] == 0.0
