"""The SSP files fmu-pack writes to target/ssp (experiments 5-1 and 5-2 on both models), checked
as files against the FMUs they contain, then run by both SSP runners installed here:

- libcosim (libcosimpy's CosimExecution.from_ssp_file): applies the .ssd's parameter sets (only
  parameters: the plant's initial lean is `beta_0`, `xi_0`), passes initial values on during
  initialization and steps Jacobi-style. Its trajectory must equal the project's own Jacobi master
  (target/release/cosim-master --algorithm jacobi --connections-start initial) within 1e-9 rad.
- fmpy.ssp (simulate_ssp): ignores the .ssd's bindings, so parameters/fmpy.ssv goes in as its
  parameter_set; it sets no input in initialization and starts every connector at 0.0, so its
  first step applies no torque and its second the law at the zero state. It must equal the master
  with `--connections-start zero` within 1e-9 rad (and a Python Jacobi loop with that start).

5-1 must stay within 0.2 deg of the analytic response, 5-2 on the consistent model within 1 deg
after 2 s. The files must carry what experiments/paper.json defines (read here by Python's json,
there by the packer's serde_json).
"""

from __future__ import annotations

import csv
import ctypes
import math
import re
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd, read_ssv
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from conftest import REPO_ROOT, STATE_NAMES
from experiments import EXPERIMENTS, MODELS

SSP_DIR = REPO_ROOT / "target" / "ssp"
MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
H = 1e-3
#: System name -> (experiment, model).
DEFINED = {f"{e.name}-{m.name}": (e, m) for e in EXPERIMENTS.values() for m in MODELS.values()}
SYSTEMS = {name: e.stop for name, (e, _) in DEFINED.items()}
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


def ssp_file(name: str) -> Path:
    path = SSP_DIR / f"{name}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-pack` in {REPO_ROOT}", pytrace=False)
    return path


def parameters(name: str) -> dict[str, str]:
    """'Component.variable' -> value text, from the system-level set for fmpy."""
    ps = read_ssv(str(ssp_file(name)), resource="parameters/fmpy.ssv")
    return {p.name: p.value for p in ps.parameters}


def components(name: str) -> dict[str, str]:
    """Component name -> modelIdentifier of its FMU."""
    ssd = read_ssd(str(ssp_file(name)))
    return {c.name: Path(c.source).stem for c in ssd.system.elements}


# ------------------------------------------------------------------------------------------------
# The files


@pytest.mark.parametrize("name", SYSTEMS)
def test_ssp_file_matches_the_fmus_inside(name, tmp_path):
    path = ssp_file(name)
    with zipfile.ZipFile(path) as z:
        entries = set(z.namelist())
        ssd_text = z.read("SystemStructure.ssd").decode()
        z.extractall(tmp_path)
    assert {"SystemStructure.ssd", "parameters/fmpy.ssv", "parameters/initial-lean.ssv",
            "parameters/paper-gains.ssv", "resources/UnicyclePlant.fmu"} <= entries, entries
    ssd = read_ssd(str(path))  # validates against the SSP 1.0 schema
    comps = {c.name: c for c in ssd.system.elements}
    assert set(comps) == {"Plant", "Controller"}
    e, model = DEFINED[name]
    assert Path(comps["Controller"].source).name == f"{e.controller}.fmu"
    # Every connector is a variable of the FMU inside, of its causality, type and unit.
    from xml.etree import ElementTree as ET
    root = ET.fromstring(ssd_text)
    for comp in root.iter(f"{{{NS['ssd']}}}Component"):
        md = read_model_description(str(tmp_path / comp.get("source")))
        variables = {v.name: v for v in md.modelVariables}
        for conn in comp.iter(f"{{{NS['ssd']}}}Connector"):
            v = variables[conn.get("name")]
            assert conn.get("kind") == v.causality, conn.get("name")
            (ty,) = list(conn)
            assert ty.tag == f"{{{NS['ssc']}}}{v.type}", conn.get("name")
            assert ty.get("unit") == v.unit, (conn.get("name"), ty.get("unit"), v.unit)
    # Connections join outputs to the inputs of the same name: the state one way, the actuation
    # the other.
    cons = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
            for c in root.iter(f"{{{NS['ssd']}}}Connection")}
    want = {("Plant", s, "Controller", s) for s in STATE_NAMES} | {("Controller", a, "Plant", a) for a in e.commands}
    assert cons == want
    # The step size libcosim needs, and the one OMSimulator's fixed-step master reads.
    m = re.search(r'<osp:FixedStepAlgorithm baseStepSize="([^"]+)"/>', ssd_text)
    assert m and float(m.group(1)) == e.step == H
    oms = root.find("ssd:System/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']", NS)
    step = oms.find(".//{*}FixedStepMaster") if oms is not None else None
    assert step is not None and float(step.get("stepSize")) == e.step, ssd_text[-800:]
    # Identifiers inside, as OMSimulator needs them for its model name: exp5_1_printed.
    ident = "exp" + name.replace("-", "_")
    assert root.get("name") == ident and root.find("ssd:System", NS).get("name") == ident
    assert re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", ident)
    de = root.find("ssd:DefaultExperiment", NS)
    assert float(de.get("stopTime")) == SYSTEMS[name]
    # The experiment's numbers (to the bit), and nothing else in the sets.
    p = parameters(name)
    want = {f"Plant.{k}": v for k, v in e.plant_values(model.equations, lean=("beta_0", "xi_0")).items()}
    want |= {f"Controller.{k}": v for k, v in e.controller_values(model.equations).items()}
    assert set(p) == set(want), set(p) ^ set(want)
    for k, v in want.items():
        assert (int(p[k]) if isinstance(v, int) else float(p[k])) == v, (k, p[k], v)
        assert isinstance(v, int) or float(p[k]).hex() == float(v).hex(), (k, p[k], v)
    # The component-level sets hold the same values under the component's own names.
    for set_name, comp in (("initial-lean", "Plant"), ("paper-gains", "Controller")):
        ps = read_ssv(str(path), resource=f"parameters/{set_name}.ssv")
        assert {f"{comp}.{q.name}": q.value for q in ps.parameters} == {k: v for k, v in p.items() if k.startswith(comp + ".")}


def test_readme_next_to_the_files_states_the_delay():
    text = (SSP_DIR / "README.md").read_text()
    assert "one communication step of delay" in text
    assert "parameter_set" in text and "0.0" in text


# ------------------------------------------------------------------------------------------------
# Runs


def run_master(name: str, tmp_path, start: str = "initial") -> dict[str, np.ndarray]:
    """The project's Jacobi master on the same system, connections starting as `start` (initial
    or zero): rows t_0 .. t_N."""
    assert MASTER.exists(), f"{MASTER} is missing: run `cargo build --release -p cosim-master`"
    ids = components(name)
    out = tmp_path / f"{name}-master-{start}.csv"
    args = [str(MASTER), "--fmu", str(REPO_ROOT / "target" / "fmu" / f"{ids['Controller']}.fmu"),
            "--fmu", str(REPO_ROOT / "target" / "fmu" / f"{ids['Plant']}.fmu"),
            "--algorithm", "jacobi", "--connections-start", start, "--step", str(H),
            "--stop", str(SYSTEMS[name]), "--quiet", "--out", str(out), "--set"]
    for key, value in parameters(name).items():
        comp, var = key.split(".")
        args.append(f"{ids[comp]}.{var}={value}")
    res = subprocess.run(args, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    plant = ids["Plant"]
    return {s: np.array([float(r[f"{plant}.{s}"]) for r in rows]) for s in ("beta", "xi")}


def run_libcosim(name: str, capfd) -> tuple[dict[str, np.ndarray], str]:
    """libcosim on the .ssp as it is (its default parameter sets): samples t_1 .. t_N."""
    log_output_level(CosimLogLevel.WARNING)
    steps = round(SYSTEMS[name] / H)
    execution = CosimExecution.from_ssp_file(str(ssp_file(name)))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    plant = index["Plant"]
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    observer = CosimObserver.create_time_series(steps + 10)
    assert execution.add_observer(observer)
    for s in ("beta", "xi"):
        assert observer.start_time_series(plant, vr[s], CosimVariableType.REAL)
    assert execution.simulate_until(round(SYSTEMS[name] * 1e9)), f"libcosim failed on {name}"
    out = {}
    for s in ("beta", "xi"):
        _, step_numbers, values = observer.time_series_real_samples(plant, vr[s], 1, steps)
        assert list(step_numbers) == list(range(1, steps + 1))
        out[s] = np.array(values)
    del execution
    ctypes.CDLL(None).fflush(None)
    return out, capfd.readouterr().out


def run_fmpy_ssp(name: str) -> dict[str, np.ndarray]:
    """fmpy.ssp with parameters/fmpy.ssv: its row k holds the values after the step from t_k."""
    path = str(ssp_file(name))
    ps = read_ssv(path, resource="parameters/fmpy.ssv")
    r = simulate_ssp(path, stop_time=SYSTEMS[name] - H / 2, step_size=H, parameter_set=ps)
    return {s: np.asarray(r[f"Plant.{s}"]) for s in ("beta", "xi")}


def run_zero_start_jacobi(name: str, tmp_path) -> dict[str, np.ndarray]:
    """A Jacobi loop over FMU2Slave that starts every connection at 0.0, as fmpy.ssp does."""
    ids = components(name)
    p = parameters(name)
    fmus = {}
    for comp, model_id in ids.items():
        path = REPO_ROOT / "target" / "fmu" / f"{model_id}.fmu"
        md = read_model_description(str(path))
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), unzipdir=str(tmp_path / comp)),
                        modelIdentifier=model_id, instanceName=comp)
        fmu.instantiate()
        variables = {v.name: v for v in md.modelVariables}
        fmu.setupExperiment(startTime=0.0)
        for key, value in p.items():
            c, var = key.split(".")
            if c == comp:
                v = variables[var]
                if v.type == "Integer":
                    fmu.setInteger([v.valueReference], [int(value)])
                else:
                    fmu.setReal([v.valueReference], [float(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmus[comp] = (fmu, {n: v.valueReference for n, v in variables.items()})
    (plant, pv), (ctrl, cv) = fmus["Plant"], fmus["Controller"]
    actuation = ["T_theta", "T_psi"] if name.startswith("5-1") else ["v1", "v2"]
    x, u = [0.0] * len(STATE_NAMES), [0.0, 0.0]
    out = {"beta": [], "xi": []}
    try:
        for k in range(round(SYSTEMS[name] / H)):
            t = k * H
            plant.setReal([pv[a] for a in actuation], u)
            ctrl.setReal([cv[s] for s in STATE_NAMES], x)
            plant.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            x = plant.getReal([pv[s] for s in STATE_NAMES])
            u = ctrl.getReal([cv[a] for a in actuation])
            out["beta"].append(x[2])
            out["xi"].append(x[3])
    finally:
        for fmu, _ in fmus.values():
            fmu.terminate()
            fmu.freeInstance()
    return {k: np.array(v) for k, v in out.items()}


def analytic_5_1(t: np.ndarray, a0: float, wn: float) -> np.ndarray:
    """Double pole at -wn from a0 at rest (s^2 + kd s + kp with kd = 2 wn, kp = wn^2)."""
    return a0 * (1 + wn * t) * np.exp(-wn * t)


@pytest.mark.parametrize("name", SYSTEMS)
def test_libcosim_equals_the_jacobi_master(name, tmp_path, capfd):
    master = run_master(name, tmp_path, "initial")
    cosim, log = run_libcosim(name, capfd)
    lean = float(parameters(name)["Plant.beta_0"])
    # Only parameters were set, and the run starts from the requested lean: the master's t_0
    # row is the lean, libcosim's first sample (t_1) the same state one step on.
    assert master["beta"][0] == lean and master["xi"][0] == lean
    for s in ("beta", "xi"):
        diff = np.max(np.abs(cosim[s] - master[s][1:]))
        print(f"{name} {s}: libcosim - Jacobi master: max {diff:.3e} rad")
        assert diff < 1e-9, f"{name} {s}: libcosim and the Jacobi master differ by {diff:.3e} rad"
        assert abs(cosim[s][0] - lean) < 1e-3, f"{name}: libcosim did not start from the lean"
    warnings = [line for line in log.splitlines() if "warning" in line.lower() or "error" in line.lower()]
    assert not warnings, warnings


@pytest.mark.parametrize("name", SYSTEMS)
def test_fmpy_ssp_equals_the_jacobi_master_started_at_zero(name, tmp_path):
    fmpy_ssp = run_fmpy_ssp(name)
    zero_start = run_zero_start_jacobi(name, tmp_path)
    master_zero = run_master(name, tmp_path, "zero")
    master_initial = run_master(name, tmp_path, "initial")
    lean = float(parameters(name)["Plant.beta_0"])
    assert master_zero["beta"][0] == lean and master_zero["xi"][0] == lean
    for s in ("beta", "xi"):
        assert len(fmpy_ssp[s]) == len(zero_start[s]) == len(master_zero[s]) - 1
        same = np.max(np.abs(fmpy_ssp[s] - master_zero[s][1:]))
        loop = np.max(np.abs(fmpy_ssp[s] - zero_start[s]))
        other = np.max(np.abs(fmpy_ssp[s] - master_initial[s][1:]))
        print(f"{name} {s}: fmpy.ssp - master (zero) {same:.3e} rad; fmpy.ssp - Python zero-start "
              f"Jacobi {loop:.3e} rad; fmpy.ssp - master (initial) {math.degrees(other):.4f} deg")
        assert same < 1e-9, f"{name} {s}: fmpy.ssp and the master started at zero differ by {same:.3e}"
        assert loop < 1e-9, f"{name} {s}: fmpy.ssp and the zero-start Jacobi loop differ by {loop:.3e}"
        # The convention matters: under the other one the runs differ visibly.
        assert other > 1e-4, f"{name} {s}: the start convention made no difference ({other:.3e})"


@pytest.mark.parametrize("name", ["5-1-printed", "5-1-consistent"])
def test_5_1_follows_the_analytic_response_in_both_runners(name, tmp_path, capfd):
    t = np.arange(1, round(SYSTEMS[name] / H) + 1) * H
    lean = float(parameters(name)["Plant.beta_0"])
    runs = {"libcosim": run_libcosim(name, capfd)[0], "fmpy.ssp": run_fmpy_ssp(name)}
    for runner, run in runs.items():
        gains = DEFINED[name][0].gains
        for s, wn in (("beta", math.sqrt(gains["kp1"])), ("xi", math.sqrt(gains["kp2"]))):
            dev = math.degrees(np.max(np.abs(run[s] - analytic_5_1(t, lean, wn))))
            print(f"{name} {runner} {s}: max deviation from the analytic response {dev:.4f} deg")
            assert dev < 0.2, f"{name} {runner} {s}: {dev:.4f} deg off the analytic response"


def test_5_2_consistent_stays_within_one_degree_after_two_seconds(capfd):
    name = "5-2-consistent"
    t = np.arange(1, round(SYSTEMS[name] / H) + 1) * H
    runs = {"libcosim": run_libcosim(name, capfd)[0], "fmpy.ssp": run_fmpy_ssp(name)}
    for runner, run in runs.items():
        for s in ("beta", "xi"):
            worst = math.degrees(np.max(np.abs(run[s][t >= 2.0])))
            print(f"{name} {runner} {s}: max |{s}| after 2 s = {worst:.4f} deg")
            assert worst < 1.0, f"{runner} {s}: {worst:.4f} deg after 2 s"
