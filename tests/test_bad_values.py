"""Bad parameters and inputs are refused with fmi2Error and a logged message naming the
variable; the instance keeps working afterwards (a valid set and a step succeed).

Oracle: fmpy is the independent importer here; the conformance suite (tests/conformance/tests/
hardening.rs and the fuzzer in tests/conformance/tests/fuzz/main.rs, which models the admission
rules on its own) is the exhaustive check through fmu-loader. This file checks that a third-party
master sees the same refusals.
"""

import math
import re

import pytest
from fmpy.fmi1 import FMICallException

from conftest import ERROR, STATE_NAMES

PARAMETER_CASES = [
    # (variable, bad value, good value)
    ("M", -1.0, 14.0),
    ("R_a", 0.0, 1.5),
    ("L", math.nan, 0.3),
    ("actuation", 3, 2),
]


def refused(p, name, value):
    """Sets name = value, expects fmi2Error and returns the new log messages."""
    n = len(p.messages)
    with pytest.raises(FMICallException) as exc:
        p.set(**{name: value})
    assert exc.value.status == ERROR
    new = p.messages[n:]
    assert new, f"no message logged for {name} = {value}"
    assert all(m[1] == ERROR and m[2] == "logStatusError" for m in new), new
    text = " ".join(m[3] for m in new)
    assert re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", text), text
    return text


@pytest.mark.parametrize("name,bad,good", PARAMETER_CASES, ids=[c[0] for c in PARAMETER_CASES])
def test_bad_parameter_refused(instance, name, bad, good):
    p = instance("UnicyclePlant")
    start = p.unpacked.start(name)
    text = refused(p, name, bad)
    print(f"{name} = {bad}: {text}")
    # Refused means not applied; a valid value is accepted and the instance runs.
    p.set(**{name: good})
    p.initialize(beta=0.02)
    assert p.get(name)[0] == good != start
    p.step_ok(0.0, 1e-3)
    x = p.get_reals(STATE_NAMES)
    assert all(math.isfinite(v) for v in x) and x[2] != 0.02


def test_bad_parameter_refused_in_initialization_mode(instance):
    p = instance("UnicyclePlant")
    p.fmu.setupExperiment(startTime=0.0)
    p.fmu.enterInitializationMode()
    refused(p, "M", -1.0)
    p.fmu.exitInitializationMode()
    assert p.get("M")[0] == p.unpacked.start("M")
    p.step_ok(0.0, 1e-3)


def test_set_is_all_or_nothing(instance):
    p = instance("UnicyclePlant")
    with pytest.raises(FMICallException) as exc:
        p.fmu.setReal(p.vr("R", "M"), [0.3, -1.0])
    assert exc.value.status == ERROR
    p.initialize()
    assert p.get("R", "M") == [p.unpacked.start("R"), p.unpacked.start("M")]


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan], ids=["inf", "-inf", "nan"])
def test_bad_input_refused(instance, bad):
    p = instance("UnicyclePlant")
    p.initialize(beta=0.05, T_theta=1.0)
    p.step_ok(0.0, 1e-3)
    text = refused(p, "T_theta", bad)
    print(f"T_theta = {bad}: {text}")
    # The old input is still in force, a new valid one is accepted, and stepping goes on.
    assert p.get("T_theta")[0] == 1.0
    p.set(T_theta=-2.0)
    assert p.get("T_theta")[0] == -2.0
    p.step_ok(1e-3, 1e-3)
    assert p.last_successful_time() == 2e-3
    assert all(math.isfinite(v) for v in p.get_reals(STATE_NAMES))
