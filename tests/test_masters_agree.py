"""The paper's experiments through two independent masters: a Gauss-Seidel loop over fmpy's
FMU2Slave here, and the Rust co-simulation master (target/release/cosim-master, which imports
the FMUs through the `fmi` crate). Both must give the same trajectories; experiment 5-2 must stay
finite and within the 50 V limit for 10 s on both models.

Oracle: the fmpy loop written here is the independent reference; import/cosim-master/tests/project_fmus.rs
checks the Rust master alone against the analytic 5-1 response.
"""

import csv
import math
import subprocess

import numpy as np
import pytest

from conftest import FMU_DIR, REPO_ROOT, STATE_NAMES
from experiments import EXPERIMENTS, PLANT

MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
H = 1e-3


def run_master(tmp_path, controller, stop, sets):
    assert MASTER.exists(), f"{MASTER} is missing: run `cargo build --release -p cosim-master`"
    out = tmp_path / f"{controller}.csv"
    args = [str(MASTER), "--fmu", str(FMU_DIR / f"{controller}.fmu"), "--fmu", str(FMU_DIR / "UnicyclePlant.fmu"),
            "--step", str(H), "--stop", str(stop), "--quiet", "--out", str(out), "--set"]
    args += [f"{k}={v!r}" for k, v in sets.items()]
    res = subprocess.run(args, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def run_fmpy(instance, controller, stop, sets, outputs):
    plant, ctrl = instance("UnicyclePlant"), instance(controller)
    plant.initialize(**{k.split(".")[1]: v for k, v in sets.items() if k.startswith("UnicyclePlant.")})
    x0 = {n: v for n, v in zip(STATE_NAMES, plant.get(*STATE_NAMES))}
    ctrl.initialize(**x0, **{k.split(".")[1]: v for k, v in sets.items() if k.startswith(controller + ".")})
    x_vr, x_in_vr = plant.vr(*STATE_NAMES), ctrl.vr(*STATE_NAMES)
    u_out_vr, u_in_vr = ctrl.vr(*outputs), plant.vr(*outputs)
    n = round(stop / H)
    traj = {"beta": [], "xi": [], "u": []}
    x = plant.fmu.getReal(x_vr)
    for k in range(n):
        # The same time grid as the Rust master: t_k = k h, step t_(k+1) - t_k.
        t, t_next = k * H, (k + 1) * H
        ctrl.fmu.setReal(x_in_vr, x)
        ctrl.step_ok(t, t_next - t)
        u = ctrl.fmu.getReal(u_out_vr)
        plant.fmu.setReal(u_in_vr, u)
        plant.step_ok(t, t_next - t)
        x = plant.fmu.getReal(x_vr)
        traj["beta"].append(x[2])
        traj["xi"].append(x[3])
        traj["u"].append(u)
    return {k: np.array(v) for k, v in traj.items()}


def sets_of(name: str, model: int | None = None) -> dict:
    """INSTANCE.VAR -> value of experiment `name` (experiments/paper.json)."""
    e = EXPERIMENTS[name]
    return ({f"{PLANT}.{k}": v for k, v in e.plant_values(model).items()}
            | {f"{e.controller}.{k}": v for k, v in e.controller_values(model).items()})


def test_experiment_5_1_same_in_both_masters(instance, tmp_path):
    e = EXPERIMENTS["5-1"]
    sets = sets_of("5-1")
    m = run_master(tmp_path, e.controller, 3.0, sets)
    p = run_fmpy(instance, e.controller, 3.0, sets, e.commands)
    d_beta = np.max(np.abs(m["UnicyclePlant.beta"][1:] - p["beta"]))
    d_xi = np.max(np.abs(m["UnicyclePlant.xi"][1:] - p["xi"]))
    print(f"5-1: max |beta_master - beta_fmpy| {d_beta:.3g} rad, xi {d_xi:.3g} rad")
    assert d_beta < 1e-12 and d_xi < 1e-12
    assert abs(p["beta"][-1]) < math.radians(0.06)


@pytest.mark.parametrize("model", [1, 2])
def test_experiment_5_2_same_in_both_masters_finite_and_limited(instance, tmp_path, model):
    e = EXPERIMENTS["5-2"]
    sets = sets_of("5-2", model)
    m = run_master(tmp_path, e.controller, e.stop, sets)
    p = run_fmpy(instance, e.controller, e.stop, sets, e.commands)
    assert len(m["time"]) == 10001 and len(p["beta"]) == 10000
    for name, column in m.items():
        assert np.all(np.isfinite(column)), name
    v = np.concatenate([m["AdaptiveFuzzy.v1"], m["AdaptiveFuzzy.v2"], p["u"].ravel()])
    assert np.max(np.abs(v)) <= e.gains["v_max"]
    assert np.max(np.abs(v)) > 10.0  # the limiter was reached in the transient
    d = max(np.max(np.abs(m["UnicyclePlant.beta"][1:] - p["beta"])), np.max(np.abs(m["UnicyclePlant.xi"][1:] - p["xi"])))
    print(f"5-2 model {model}: max difference between the masters {d:.3g} rad, final beta {math.degrees(p['beta'][-1]):.3f} deg, xi {math.degrees(p['xi'][-1]):.3f} deg")
    assert d < 1e-12
    if model == 2:
        # On the consistent model the adaptive controller holds the robot near upright.
        assert np.max(np.abs(p["beta"][-2000:])) < math.radians(1.0)
        assert np.max(np.abs(p["xi"][-2000:])) < math.radians(1.0)
