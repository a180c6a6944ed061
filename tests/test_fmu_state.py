"""FMU state through fmpy: get/set restores a run bit for bit, a serialized state continues
identically in a fresh instance, and altered or truncated buffers are refused with fmi2Error.

Oracle: fmpy is the independent importer here (its own ctypes bindings); the conformance suite
(tests/conformance/tests/fmu_state.rs, restored_state.rs, forged_relations.rs) covers the same calls in
depth through the project's own loader, fmu-loader. This file checks that a third-party master sees the
same behaviour.
"""

import pytest
from fmpy.fmi1 import FMICallException

from conftest import DISCARD, ERROR, STATE_NAMES

H = 1e-3
OUTPUTS = STATE_NAMES + ("T_theta_applied", "T_psi_applied", "i1", "i2")
START = dict(actuation=2, beta=0.05, xi=-0.04, theta_dot=0.5, v1=3.0, v2=-2.0, d_amplitude=1.0, d_omega=5.0)


def run(p, t, n):
    """n steps from t; the outputs after each step and the final time."""
    rows = []
    for _ in range(n):
        p.step_ok(t, H)
        t += H
        rows.append(p.get_reals(OUTPUTS))
    return rows, t


def started(instance):
    p = instance("UnicyclePlant")
    p.initialize(**START)
    _, t = run(p, 0.0, 20)  # a warmed-up integrator (step-size proposal in the state)
    return p, t


def test_get_set_state_bit_identical(instance):
    p, t0 = started(instance)
    state = p.fmu.getFMUstate()
    first, t1 = run(p, t0, 100)
    p.fmu.setFMUstate(state)
    assert p.last_successful_time() == t0
    again, t2 = run(p, t0, 100)
    assert t1 == t2
    assert again == first  # bit for bit
    assert first[-1] != first[0]  # and the run went somewhere
    # Restoring twice works as well (the state is not consumed), and the inputs are part of it.
    p.set(v1=-5.0)
    p.fmu.setFMUstate(state)
    assert p.get("v1")[0] == 3.0
    third, _ = run(p, t0, 100)
    assert third == first
    p.fmu.freeFMUstate(state)


def test_serialized_state_continues_in_a_fresh_instance(instance):
    p, t0 = started(instance)
    state = p.fmu.getFMUstate()
    blob = p.fmu.serializeFMUstate(state)
    p.fmu.freeFMUstate(state)
    p_state_at_t0 = p.get_reals(STATE_NAMES)
    assert isinstance(blob, bytes) and len(blob) > 100
    expected, _ = run(p, t0, 100)

    q = instance("UnicyclePlant")  # only instantiated
    restored = q.fmu.deSerializeFMUstate(blob)
    q.fmu.setFMUstate(restored)
    q.fmu.freeFMUstate(restored)
    assert q.last_successful_time() == t0
    fixed = [k for k in START if k not in STATE_NAMES]
    assert q.get(*fixed) == [START[k] for k in fixed]
    assert q.get_reals(STATE_NAMES) == p_state_at_t0
    continued, _ = run(q, t0, 100)
    assert continued == expected
    # Serializing again gives the same bytes (the format is deterministic).
    r = instance("UnicyclePlant")
    s = r.fmu.deSerializeFMUstate(blob)
    assert r.fmu.serializeFMUstate(s) == blob
    r.fmu.freeFMUstate(s)


@pytest.fixture
def blob(instance):
    p, _ = started(instance)
    state = p.fmu.getFMUstate()
    out = p.fmu.serializeFMUstate(state)
    p.fmu.freeFMUstate(state)
    return out


def refuse(instance, data):
    q = instance("UnicyclePlant")
    with pytest.raises(FMICallException) as exc:
        q.fmu.deSerializeFMUstate(data)
    assert exc.value.status == ERROR
    assert q.messages and q.messages[-1][1] == ERROR, q.messages
    message = q.messages[-1][3]
    # The instance is unharmed: it initializes and steps normally.
    q.initialize(beta=0.01)
    q.step_ok(0.0, H)
    assert q.get("beta")[0] != 0.01
    return message


@pytest.mark.parametrize("where", ["magic", "guid", "payload", "checksum"])
def test_corrupted_state_refused(instance, blob, where):
    position = {"magic": 0, "guid": 20, "payload": len(blob) // 2, "checksum": len(blob) - 1}[where]
    data = bytearray(blob)
    data[position] ^= 0x01
    message = refuse(instance, bytes(data))
    print(f"byte {position} ({where}) flipped: {message}")
    assert "fmi2DeSerializeFMUstate" in message


@pytest.mark.parametrize("keep", [0.5, 0.99, 8])
def test_truncated_state_refused(instance, blob, keep):
    n = int(len(blob) * keep) if isinstance(keep, float) else keep
    message = refuse(instance, blob[:n])
    print(f"truncated to {n} of {len(blob)} bytes: {message}")
    assert "fmi2DeSerializeFMUstate" in message


def test_state_of_another_fmu_refused(instance, blob):
    c = instance("FeedbackLinearization")
    with pytest.raises(FMICallException) as exc:
        c.fmu.deSerializeFMUstate(blob)
    assert exc.value.status == ERROR
    assert "GUID" in c.messages[-1][3] or "another FMU" in c.messages[-1][3], c.messages


def test_rollback_after_a_fall(instance):
    """A master that keeps a state can roll back after fmi2Discard: restoring a state taken
    before the fall brings the instance back to stepping, on the same trajectory."""
    p = instance("UnicyclePlant")
    p.initialize(beta=0.3)
    t = 0.0
    for _ in range(200):
        p.step_ok(t, H)
        t += H
    t_saved = t
    state = p.fmu.getFMUstate()
    reference, t = run(p, t_saved, 50)
    while (status := p.do_step(t, H)) == 0:  # on to the fall
        t += H
    assert status == DISCARD and p.terminated() is True
    p.fmu.setFMUstate(state)
    p.fmu.freeFMUstate(state)
    assert p.terminated() is False
    assert p.last_successful_time() == t_saved
    again, _ = run(p, t_saved, 50)
    assert again == reference
