"""libcosim (through libcosimpy 0.0.6) as a second, independent master: it loads all three FMUs
with FMIL, runs UnicyclePlant + FeedbackLinearization in closed loop on its worker threads, and
must agree with a Jacobi loop written here on fmpy's FMU2Slave (libcosim's fixed-step algorithm
is Jacobi: every connection has one step of delay). libcosim's log is captured at TRACE level and
must hold no warning or error about our FMUs.

Nothing is skipped: a missing FMU or a libcosimpy that fails to import is a failure.
"""

from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path

import pytest

# A failed import here is a collection error (the run fails), never a skip.
from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from experiments import EXPERIMENTS

REPO = Path(__file__).resolve().parents[1]
FMU_DIR = REPO / "target" / "fmu"
MODELS = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")
STATE = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")
TORQUES = ("T_theta", "T_psi")

STEP_NS = 1_000_000  # 1 ms
STOP_NS = 3_000_000_000  # 3 s
STEPS = STOP_NS // STEP_NS
H = STEP_NS * 1e-9
INITIAL = EXPERIMENTS["5-1"].lean

LOG_LINE = re.compile(r"^\[[^\]]*\] \[[^\]]*\] \[(\w+)\]\s*(.*)$")


def fmu_file(model_id: str) -> Path:
    path = FMU_DIR / f"{model_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-pack` in {REPO}", pytrace=False)
    return path


@pytest.fixture(scope="module")
def descriptions():
    """modelIdentifier -> {name: ScalarVariable} as fmpy reads them."""
    return {m: {v.name: v for v in read_model_description(str(fmu_file(m))).modelVariables} for m in MODELS}


def flush_c_stdio() -> None:
    """libcosim logs through std::cout, which shares C stdio's buffer: flush it so that pytest's
    fd capture sees every line."""
    ctypes.CDLL(None).fflush(None)


def cosim_log_records(text: str) -> list[tuple[str, str]]:
    """(level, message) of every libcosim log line in captured output."""
    out = []
    for line in text.splitlines():
        m = LOG_LINE.match(line)
        if m:
            out.append((m.group(1), m.group(2)))
    return out


def mentions_our_fmus(message: str, instance_names: tuple[str, ...]) -> bool:
    keys = MODELS + instance_names + ("FMI status",)
    return any(k in message for k in keys)


# ------------------------------------------------------------------------------------------------
# libcosim


def test_libcosim_loads_all_three_fmus(descriptions, capfd):
    log_output_level(CosimLogLevel.TRACE)
    execution = CosimExecution.from_step_size(STEP_NS)
    slaves = {}
    for model_id in MODELS:
        slave = CosimLocalSlave(str(fmu_file(model_id)), f"{model_id.lower()}_1")
        index = execution.add_local_slave(slave)
        assert index >= 0, f"libcosim refused {model_id}"
        slaves[model_id] = (index, slave)
    assert execution.num_slaves() == 3
    causality = {
        "input": CosimVariableCausality.INPUT,
        "parameter": CosimVariableCausality.PARAMETER,
        "output": CosimVariableCausality.OUTPUT,
        "local": CosimVariableCausality.LOCAL,
    }
    kinds = {"Real": CosimVariableType.REAL, "Integer": CosimVariableType.INTEGER, "Boolean": CosimVariableType.BOOLEAN}
    for model_id, (index, _) in slaves.items():
        seen = {v.name.decode(): v for v in execution.slave_variables(index)}
        want = descriptions[model_id]
        assert set(seen) == set(want), f"{model_id}: libcosim sees other variables than fmpy"
        for name, v in want.items():
            got = seen[name]
            assert got.reference == v.valueReference, f"{model_id}.{name}"
            assert CosimVariableType(got.type) == kinds[v.type], f"{model_id}.{name}"
            assert CosimVariableCausality(got.causality) == causality[v.causality], f"{model_id}.{name}"
    # All three step (unconnected) for 50 ms without an error.
    assert execution.simulate_until(50 * STEP_NS), "libcosim failed to step the three FMUs"
    status = execution.status()
    assert status.current_time == 50 * STEP_NS
    del execution
    flush_c_stdio()
    text = capfd.readouterr().out
    records = cosim_log_records(text)
    for model_id in MODELS:
        assert any(f"instantiated {model_id}" in m for _, m in records), (
            f"{model_id}'s own log messages did not reach libcosim's log (capture broken?)"
        )
    bad = [(lvl, m) for lvl, m in records if lvl in ("warning", "error", "fatal")]
    ours = [r for r in bad if mentions_our_fmus(r[1], tuple(f"{m.lower()}_1" for m in MODELS))]
    assert not ours, f"libcosim warnings/errors about our FMUs: {ours}"


def run_libcosim(descriptions, capfd):
    """UnicyclePlant + FeedbackLinearization in libcosim, 22.5 deg roll and pitch: the beta and xi
    time series (steps 1..STEPS) and libcosim's log records."""
    log_output_level(CosimLogLevel.TRACE)
    pv = {n: v.valueReference for n, v in descriptions["UnicyclePlant"].items()}
    cv = {n: v.valueReference for n, v in descriptions["FeedbackLinearization"].items()}
    execution = CosimExecution.from_step_size(STEP_NS)
    plant_slave = CosimLocalSlave(str(fmu_file("UnicyclePlant")), "plant")
    ctrl_slave = CosimLocalSlave(str(fmu_file("FeedbackLinearization")), "controller")
    plant = execution.add_local_slave(plant_slave)
    ctrl = execution.add_local_slave(ctrl_slave)
    for name in STATE:
        assert execution.connect_real_variables(plant, pv[name], ctrl, cv[name]) == 0, name
    for name in TORQUES:
        assert execution.connect_real_variables(ctrl, cv[name], plant, pv[name]) == 0, name
    # The plant's initial lean through its parameters beta_0, xi_0: libcosim sets initial values
    # again in initialization mode, where FMI 2.0 allows no set of the state outputs (their
    # initial is "approx").
    for name in ("beta", "xi"):
        assert execution.real_initial_value(plant, pv[name + "_0"], INITIAL)
        assert execution.real_initial_value(ctrl, cv[name], INITIAL)
    observer = CosimObserver.create_time_series(STEPS + 10)
    assert execution.add_observer(observer)
    for name in ("beta", "xi"):
        assert observer.start_time_series(plant, pv[name], CosimVariableType.REAL)
    assert execution.simulate_until(STOP_NS), "libcosim simulation failed"
    assert execution.status().current_time == STOP_NS
    series = {}
    for name in ("beta", "xi"):
        # From step 1: libcosimpy 0.0.6 trims samples by counting zero step numbers, which
        # drops step 0.
        times, steps, values = observer.time_series_real_samples(plant, pv[name], 1, STEPS)
        assert list(steps) == list(range(1, STEPS + 1)), f"{name}: steps {steps[:3]}..{steps[-3:]}"
        assert times[-1] == STOP_NS
        series[name] = list(values)
    del execution
    flush_c_stdio()
    return series, cosim_log_records(capfd.readouterr().out)


def run_fmpy_jacobi(tmp_path):
    """The same system through fmpy: at each communication point read every output, set every
    input, then step both FMUs (one step of delay on every connection, as in libcosim)."""

    def load(model_id, name):
        path = fmu_file(model_id)
        md = read_model_description(str(path))
        directory = extract(str(path), unzipdir=str(tmp_path / name))
        fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=directory,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        fmu.instantiate()
        return fmu, {v.name: v.valueReference for v in md.modelVariables}

    plant, pv = load("UnicyclePlant", "plant")
    ctrl, cv = load("FeedbackLinearization", "controller")
    try:
        plant.setReal([pv["beta"], pv["xi"]], [INITIAL, INITIAL])
        ctrl.setReal([cv["beta"], cv["xi"]], [INITIAL, INITIAL])
        for fmu in (plant, ctrl):
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        state_vr = [pv[n] for n in STATE]
        ctrl_state_vr = [cv[n] for n in STATE]
        torque_out = [cv[n] for n in TORQUES]
        torque_in = [pv[n] for n in TORQUES]
        beta, xi = [], []
        for k in range(STEPS):
            t = k * H
            x = plant.getReal(state_vr)
            u = ctrl.getReal(torque_out)
            ctrl.setReal(ctrl_state_vr, x)
            plant.setReal(torque_in, u)
            plant.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            b, c = plant.getReal([pv["beta"], pv["xi"]])
            beta.append(b)
            xi.append(c)
        return {"beta": beta, "xi": xi}
    finally:
        for fmu in (plant, ctrl):
            fmu.terminate()
            fmu.freeInstance()


def test_closed_loop_matches_an_fmpy_jacobi_loop_and_converges(descriptions, capfd, tmp_path):
    cosim, records = run_libcosim(descriptions, capfd)
    jacobi = run_fmpy_jacobi(tmp_path)
    for name in ("beta", "xi"):
        a, b = cosim[name], jacobi[name]
        assert len(a) == len(b) == STEPS
        diff = max(abs(x - y) for x, y in zip(a, b))
        assert diff < 1e-9, f"{name}: libcosim and the fmpy Jacobi loop differ by up to {diff:.3e} rad"
        # The comparison has teeth: the same loop shifted by one step differs by far more.
        shifted = max(abs(x - y) for x, y in zip(a[1:], b[:-1]))
        assert shifted > 1e-6, f"{name}: a one-step shift is indistinguishable ({shifted:.3e})"
        # The controller brings the robot upright: from 22.5 deg to below 0.5 deg in 3 s.
        final = math.degrees(abs(a[-1]))
        assert final < 0.5, f"{name} = {final:.4f} deg at 3 s"
        assert math.degrees(abs(b[-1])) < 0.5
        assert max(abs(x) for x in a) <= INITIAL * 1.5, f"{name} overshoots"
    bad = [(lvl, m) for lvl, m in records if lvl in ("warning", "error", "fatal")]
    ours = [r for r in bad if mentions_our_fmus(r[1], ("plant", "controller"))]
    assert not ours, f"libcosim warnings/errors about our FMUs: {ours}"
    # The capture works: our FMUs' own (loggingOn) messages are in it.
    assert any("instantiated UnicyclePlant" in m for _, m in records), "libcosim's log was not captured"
    assert any("instantiated FeedbackLinearization" in m for _, m in records)
