"""The FMI 3.0 archives (target/fmu/fmi3/): the same libraries as the FMI 2.0 ones, answering
through their fmi3 functions. Checked against the FMI 2.0 face of the same FMUs:

- fmpy validates each archive and simulates its default experiment in co-simulation (early return
  allowed and not) and in Model Exchange with CVode;
- the closed loops 5-1 and 5-2 on both models, stepped by one Gauss-Seidel loop over fmpy's
  FMU2Slave or FMU3Slave, agree within 1e-12 rad (same model code, same loop);
- a fall inside one long fmi3DoStep returns early at the time many short FMI 2.0 steps are
  discarded at (within 1e-9 s); without earlyReturnAllowed the step answers fmi3Discard with
  terminateSimulation and the same lastSuccessfulTime;
- the directional derivatives equal FMI 2.0's and the adjoint derivative is their transposed
  product;
- the functions of capabilities the FMUs lack answer fmi3Error with a message, an FMI 3.0
  instance refuses fmi2 calls, and every function of fmi3Functions.h is exported;
- freed, forged and foreign instance and FMU-state pointers and NULL arrays through the fmi3
  functions, under valgrind (tests/platform-driver/fmi3_handles.c): refused, no invalid access,
  no leak.
"""

from __future__ import annotations

import ctypes
import math
import re
import shutil
import subprocess
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3Boolean, fmi3Float64
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, REQUIRED_FMUS
from experiments import EXPERIMENTS, MODELS, PLANT

FMI3_DIR = FMU_DIR / "fmi3"
STATES = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")
ANGLES = ("theta", "psi", "beta", "xi")
FMI3_HEADER = Path(__import__("fmpy").__file__).parent / "c-code" / "fmi3Functions.h"


def fmi3_path(model_id: str) -> Path:
    path = FMI3_DIR / f"{model_id}.fmu"
    assert path.is_file(), f"{path} is missing: run `cargo run --release -p fmu-pack`"
    return path


class Slave:
    """One co-simulation instance of either version, by variable name."""

    def __init__(self, path: Path, tmp: Path, name: str, early_return: bool = False):
        self.md = read_model_description(str(path))
        self.v3 = self.md.fmiVersion == "3.0"
        unzipped = extract(str(path), str(tmp / f"{name}-{self.md.fmiVersion}"))
        self.vrs = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        ident = self.md.coSimulation.modelIdentifier
        if self.v3:
            self.fmu = FMU3Slave(guid=self.md.instantiationToken, unzipDirectory=unzipped,
                                 modelIdentifier=ident, instanceName=name)
            self.fmu.instantiate(earlyReturnAllowed=early_return)
        else:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipped,
                                 modelIdentifier=ident, instanceName=name)
            self.fmu.instantiate()

    def vr(self, *names):
        return [self.vrs[n] for n in names]

    def start(self, values: dict, stop: float):
        """Start values set before initialization (the state outputs are settable only then)."""
        for name, value in values.items():
            self.set(name, value)
        if self.v3:
            self.fmu.enterInitializationMode(stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        vr, ty = [self.vrs[name]], self.types[name]
        if ty in ("Real", "Float64"):
            (self.fmu.setFloat64 if self.v3 else self.fmu.setReal)(vr, [float(value)])
        elif ty in ("Integer", "Int32"):
            (self.fmu.setInt32 if self.v3 else self.fmu.setInteger)(vr, [int(value)])
        else:
            self.fmu.setBoolean(vr, [bool(value)])

    def get(self, vrs):
        return (self.fmu.getFloat64 if self.v3 else self.fmu.getReal)(vrs)

    def put(self, vrs, values):
        (self.fmu.setFloat64 if self.v3 else self.fmu.setReal)(vrs, list(values))

    def step(self, t, h):
        if self.v3:
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        else:
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def closed_loop(version_dir: Path, experiment: str, equations: int, tmp: Path, stop: float):
    """Gauss-Seidel, controller first (as cosim-master): the plant's angles at every step."""
    e = EXPERIMENTS[experiment]
    plant = Slave(version_dir / f"{PLANT}.fmu", tmp, "plant")
    ctrl = Slave(version_dir / f"{e.controller}.fmu", tmp, "controller")
    plant.start(e.plant_values(equations), stop)
    states_out = plant.vr(*STATES)
    ctrl.start(e.controller_values(equations) | dict(zip(STATES, plant.get(states_out))), stop)
    to_ctrl, cmd_out, cmd_in = ctrl.vr(*STATES), ctrl.vr(*e.commands), plant.vr(*e.commands)
    angles = plant.vr(*ANGLES)
    n = round(stop / e.step)
    rows = [plant.get(angles)]
    for k in range(n):
        t = k * e.step
        ctrl.put(to_ctrl, plant.get(states_out))
        ctrl.step(t, e.step)
        plant.put(cmd_in, ctrl.get(cmd_out))
        plant.step(t, e.step)
        rows.append(plant.get(angles))
    plant.free()
    ctrl.free()
    return np.array(rows)


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_fmpy_validates_each_fmi3_archive(model_id):
    problems = validate_fmu(str(fmi3_path(model_id)))
    assert problems == [], problems
    md = read_model_description(str(fmi3_path(model_id)))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation.mightReturnEarlyFromDoStep
    assert md.modelExchange is not None and md.modelExchange.providesAdjointDerivatives
    # fmpy reads FMI 2.0's attribute name; FMI 3.0's (fmi3InterfaceType.xsd) is plural.
    with zipfile.ZipFile(fmi3_path(model_id)) as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    for interface in ("ModelExchange", "CoSimulation"):
        element = root.find(interface)
        assert element.get("providesDirectionalDerivatives") == "true", interface
        assert element.get("providesAdjointDerivatives") == "true", interface


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
@pytest.mark.parametrize("early_return", [False, True])
def test_default_experiment_in_co_simulation(model_id, early_return):
    result = simulate_fmu(str(fmi3_path(model_id)), fmi_type="CoSimulation",
                          early_return_allowed=early_return)
    md = read_model_description(str(fmi3_path(model_id)))
    assert result["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_default_experiment_in_model_exchange_with_cvode(model_id):
    result = simulate_fmu(str(fmi3_path(model_id)), fmi_type="ModelExchange", solver="CVode")
    md = read_model_description(str(fmi3_path(model_id)))
    assert result["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name


@pytest.mark.parametrize("experiment", ["5-1", "5-2"])
@pytest.mark.parametrize("model", ["printed", "consistent"])
def test_fmi3_closed_loops_equal_the_fmi2_ones(tmp_path, experiment, model):
    equations = MODELS[model].equations
    stop = EXPERIMENTS[experiment].stop
    fmi2 = closed_loop(FMU_DIR, experiment, equations, tmp_path / "2", stop)
    fmi3 = closed_loop(FMI3_DIR, experiment, equations, tmp_path / "3", stop)
    diff = float(np.max(np.abs(fmi3 - fmi2)))
    print(f"{experiment} {model}: {len(fmi2)} rows, max |FMI 3 - FMI 2| = {diff:.3g} rad")
    assert fmi2.shape == fmi3.shape
    assert diff <= 1e-12
    # The loop moves the robot: the comparison is not between two resting states.
    assert float(np.max(np.abs(fmi2[:, 2:] - fmi2[0, 2:]))) > 0.05


LEAN = 0.3  # rad: the unpowered plant falls in about a second


def fmi2_discard_time(tmp_path, h=1e-3, stop=5.0):
    plant = Slave(FMU_DIR / f"{PLANT}.fmu", tmp_path, "plant2")
    plant.start({"beta": LEAN}, stop)
    dll, c = plant.fmu.dll, plant.fmu.component
    for k in range(round(stop / h)):
        status = dll.fmi2DoStep(c, ctypes.c_double(k * h), ctypes.c_double(h), 1)
        if status == 2:  # fmi2Discard
            t = ctypes.c_double()
            assert dll.fmi2GetRealStatus(c, 2, ctypes.byref(t)) == 0
            dll.fmi2FreeInstance(c)
            return t.value
    raise AssertionError("the FMI 2.0 plant did not fall")


def one_long_fmi3_step(tmp_path, early_return, stop=5.0):
    plant = Slave(fmi3_path(PLANT), tmp_path, f"plant3-{early_return}", early_return)
    plant.start({"beta": LEAN}, stop)
    flags = [fmi3Boolean() for _ in range(3)]
    last = fmi3Float64()
    status = plant.fmu.dll.fmi3DoStep(plant.fmu.component, fmi3Float64(0.0), fmi3Float64(stop),
                                      fmi3Boolean(True), *[ctypes.byref(f) for f in flags],
                                      ctypes.byref(last))
    lean = max(abs(a) for a in plant.get(plant.vr("beta", "xi")))
    plant.fmu.dll.fmi3FreeInstance(plant.fmu.component)
    return status, [bool(f.value) for f in flags], last.value, lean


def test_a_fall_inside_a_long_step_returns_early_at_the_fmi2_discard_time(tmp_path):
    t2 = fmi2_discard_time(tmp_path)
    status, (event, terminate, early), t3, lean = one_long_fmi3_step(tmp_path, True)
    print(f"FMI 2.0 Discard at {t2!r} s (1 ms steps); FMI 3.0 early return at {t3!r} s (one 5 s step)")
    assert status == 0  # fmi3OK
    assert early and terminate and not event
    assert 0.1 < t3 < 5.0
    assert abs(t3 - t2) <= 1e-9
    # The outputs are the state at the crossing: max(|beta|, |xi|) = fall_angle (90 degrees by
    # default; the unpowered robot leaning sideways falls forwards or backwards first).
    assert abs(lean - math.pi / 2) < 1e-6


def test_without_early_return_the_fall_is_a_discard(tmp_path):
    t2 = fmi2_discard_time(tmp_path)
    status, (event, terminate, early), t3, _ = one_long_fmi3_step(tmp_path, False)
    assert status == 2  # fmi3Discard
    assert terminate and not early and not event
    assert abs(t3 - t2) <= 1e-9


def jacobian(fmu, unknowns, knowns, adjoint=False):
    if not adjoint:
        cols = [fmu.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]
        return np.array(cols).T
    rows = [fmu.getAdjointDerivative(unknowns, knowns, list(np.eye(len(unknowns))[i]),
                                     nSensitivity=len(knowns))
            for i in range(len(unknowns))]
    return np.array(rows)


def test_directional_and_adjoint_derivatives_agree_with_fmi2(tmp_path):
    md = read_model_description(str(fmi3_path(PLANT)))
    unzipped = extract(str(fmi3_path(PLANT)), str(tmp_path / "me3"))
    fmu = FMU3Model(guid=md.instantiationToken, unzipDirectory=unzipped,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me3")
    fmu.instantiate()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setFloat64([vrs["beta"], vrs["xi_dot"]], [0.05, -0.2])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    states = [vrs[n] for n in STATES]
    derivatives = [d.variable.valueReference for d in md.derivatives]
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    knowns = states + inputs
    a = jacobian(fmu, derivatives, knowns)
    adj = jacobian(fmu, derivatives, knowns, adjoint=True)
    seed = np.linspace(-1.0, 1.0, len(derivatives))
    product = np.array(fmu.getAdjointDerivative(derivatives, knowns, list(seed),
                                                 nSensitivity=len(knowns)))
    fmu.terminate()
    fmu.freeInstance()

    md2 = read_model_description(str(FMU_DIR / f"{PLANT}.fmu"))
    unzipped2 = extract(str(FMU_DIR / f"{PLANT}.fmu"), str(tmp_path / "me2"))
    fmu2 = FMU2Model(guid=md2.guid, unzipDirectory=unzipped2,
                     modelIdentifier=md2.modelExchange.modelIdentifier, instanceName="me2")
    fmu2.instantiate()
    fmu2.setReal([vrs["beta"], vrs["xi_dot"]], [0.05, -0.2])
    fmu2.setupExperiment(startTime=0.0)
    fmu2.enterInitializationMode()
    fmu2.exitInitializationMode()
    fmu2.enterContinuousTimeMode()
    a2 = np.array([fmu2.getDirectionalDerivative(derivatives, [k], [1.0]) for k in knowns]).T
    fmu2.terminate()
    fmu2.freeInstance()

    assert a.shape == (8, len(knowns)) and np.any(a != 0)
    assert np.array_equal(a, a2)
    assert np.allclose(adj, a, rtol=1e-14, atol=1e-14)
    assert np.allclose(product, seed @ a, rtol=1e-13, atol=1e-13)


def messages_of_calls(tmp_path):
    """An FMI 3.0 co-simulation instance whose logMessage records every message."""
    md = read_model_description(str(fmi3_path(PLANT)))
    unzipped = extract(str(fmi3_path(PLANT)), str(tmp_path / "calls"))
    messages = []
    fmu = FMU3Slave(guid=md.instantiationToken, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="calls")

    def log(env, status, category, message):
        messages.append((status, message.decode()))

    fmu.instantiate(loggingOn=True, logMessage=log)
    return fmu, messages


def test_absent_capabilities_and_fmi2_calls_are_refused_by_name(tmp_path):
    fmu, messages = messages_of_calls(tmp_path)
    dll, c = fmu.dll, fmu.component
    assert dll.fmi3EnterConfigurationMode(c) == 3
    assert "fmi3EnterConfigurationMode is not supported: there is no structural parameter" in messages[-1][1]
    assert dll.fmi3EnterStepMode(c) == 3
    assert "hasEventMode is false" in messages[-1][1]
    fmu.enterInitializationMode()
    # A Float32 getter for a Float64 variable names it.
    vr = (ctypes.c_uint32 * 1)(2)
    assert dll.fmi3GetFloat32(c, vr, 1, (ctypes.c_float * 1)(), 1) == 3
    assert "is a Float64 variable, not Float32" in messages[-1][1], messages[-1]
    # An fmi2 function on an FMI 3.0 instance.
    assert dll.fmi2Terminate(ctypes.c_void_p(c)) == 3
    assert messages[-1][1] == ("fmi2Terminate is a function of FMI 2.0; this instance was "
                               "instantiated through fmi3Instantiate...")
    # nValues must match.
    assert dll.fmi3GetFloat64(c, vr, 1, (ctypes.c_double * 2)(), 2) == 3
    assert "nValues = 2 but nValueReferences = 1" in messages[-1][1]
    # fmi3DoStep before the end of initialization.
    flags = [fmi3Boolean() for _ in range(3)]
    last = fmi3Float64()
    assert dll.fmi3DoStep(c, fmi3Float64(0.0), fmi3Float64(0.1), fmi3Boolean(True),
                          *[ctypes.byref(f) for f in flags], ctypes.byref(last)) == 3
    assert messages[-1][1] == ("fmi3DoStep is not allowed in state InitializationMode "
                               "(allowed in: [StepMode])"), messages[-1]
    dll.fmi3FreeInstance(c)


def test_time_and_the_event_indicators_are_readable_variables(tmp_path):
    md = read_model_description(str(fmi3_path(PLANT)))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    plant = Slave(fmi3_path(PLANT), tmp_path, "vars")
    plant.start({"beta": 0.25}, 1.0)
    plant.step(0.0, 0.01)
    time, margin, beta = plant.get([vrs["time"], vrs["fall_margin_beta"], vrs["beta"]])
    assert time == pytest.approx(0.01, abs=1e-15)
    assert margin == pytest.approx(math.pi / 2 - abs(beta), abs=1e-15)
    with pytest.raises(Exception):
        plant.put([vrs["time"]], [3.0])
    plant.free()


def test_every_fmi3_function_is_exported():
    names = sorted(set(re.findall(r"^#define (fmi3\w+)\s+fmi3FullName", FMI3_HEADER.read_text(),
                                  flags=re.M)))
    assert len(names) > 70, names
    nm = shutil.which("nm")
    checked = 0
    for model_id in REQUIRED_FMUS:
        unzipped = Path(extract(str(fmi3_path(model_id))))
        # Every ELF library the archive carries (x86_64-linux; aarch64-linux when fmu-pack built
        # it); the PE and Mach-O ones are read in tests/test_platforms.py.
        elves = sorted(unzipped.glob("binaries/*/*.so"))
        assert unzipped / "binaries" / "x86_64-linux" / f"{model_id}.so" in elves
        for so in elves:
            out = subprocess.run([nm, "-D", "--defined-only", str(so)], capture_output=True,
                                 text=True, check=True).stdout
            exported = {line.split()[-1] for line in out.splitlines()}
            missing = [n for n in names if n not in exported]
            assert missing == [], (model_id, so, missing)
            checked += 1
    print(f"{checked} ELF libraries export all {len(names)} fmi3 functions")


def test_fmu_state_reset_and_bad_values_through_fmi3(tmp_path):
    fmu, messages = messages_of_calls(tmp_path)
    md = read_model_description(str(fmi3_path(PLANT)))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    watch = [vrs[n] for n in ("beta", "xi", "T_theta_applied")]
    fmu.setFloat64([vrs["beta"]], [0.2])
    fmu.enterInitializationMode(stopTime=2.0)
    fmu.exitInitializationMode()
    fmu.setFloat64([vrs["T_theta"]], [0.5])
    fmu.doStep(0.0, 0.1)
    state = fmu.getFMUState()
    fmu.doStep(0.1, 0.1)
    first = fmu.getFloat64(watch)
    # Back to t = 0.1 from the state, and from its serialized bytes, the same step again.
    fmu.setFMUState(state)
    fmu.doStep(0.1, 0.1)
    assert fmu.getFloat64(watch) == first
    restored = fmu.deserializeFMUState(fmu.serializeFMUState(state))
    fmu.setFMUState(restored)
    fmu.doStep(0.1, 0.1)
    assert fmu.getFloat64(watch) == first
    fmu.freeFMUState(restored)
    fmu.freeFMUState(state)
    # A made-up state pointer is refused without being read.
    assert fmu.dll.fmi3SetFMUState(fmu.component, ctypes.c_void_p(0x1234)) == 3
    assert "is not a state this instance handed out" in messages[-1][1], messages[-1]
    # A non-finite value is refused by name and changes nothing.
    assert fmu.dll.fmi3SetFloat64(fmu.component, (ctypes.c_uint32 * 1)(vrs["T_theta"]), 1,
                                  (ctypes.c_double * 1)(float("nan")), 1) == 3
    assert messages[-1][1].startswith("fmi3SetFloat64: T_theta"), messages[-1]
    # fmi3Reset: start values back, the same run again.
    fmu.reset()
    fmu.setFloat64([vrs["beta"]], [0.2])
    fmu.enterInitializationMode(stopTime=2.0)
    fmu.exitInitializationMode()
    fmu.setFloat64([vrs["T_theta"]], [0.5])
    fmu.doStep(0.0, 0.1)
    fmu.doStep(0.1, 0.1)
    assert fmu.getFloat64(watch) == first
    assert all(math.isfinite(x) for x in first) and first[0] != 0.2
    fmu.terminate()
    fmu.freeInstance()


def test_the_fmi3_handles_under_valgrind(tmp_path):
    """Instances and FMU states through the fmi3 functions, used right and then freed, forged,
    foreign and NULL (tests/platform-driver/fmi3_handles.c), under valgrind: every refusal is
    fmi3Error without an invalid read or write, and nothing leaks."""
    valgrind, cc = shutil.which("valgrind"), shutil.which("gcc") or shutil.which("cc")
    assert valgrind and cc, "valgrind and gcc are installed by scripts/setup.sh"
    program = tmp_path / "fmi3_handles"
    source = Path(__file__).parent / "platform-driver" / "fmi3_handles.c"
    subprocess.run([cc, "-O1", "-g", "-o", str(program), str(source), "-ldl"], check=True)
    md = read_model_description(str(fmi3_path(PLANT)))
    lib = Path(extract(str(fmi3_path(PLANT)))) / "binaries" / "x86_64-linux" / f"{PLANT}.so"
    beta = next(v.valueReference for v in md.modelVariables if v.name == "beta")
    res = subprocess.run([valgrind, "--error-exitcode=9", "--leak-check=full",
                          "--errors-for-leak-kinds=definite", "--show-leak-kinds=definite",
                          str(program), str(lib), md.instantiationToken, str(beta)],
                         capture_output=True, text=True, timeout=600)
    print(res.stdout.strip())
    assert res.returncode == 0, res.stderr[-4000:]
    assert "all fmi3 calls answered as expected" in res.stdout
    assert "ERROR SUMMARY: 0 errors" in res.stderr, res.stderr[-2000:]
