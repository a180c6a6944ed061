"""The closed loops 5-1 (feedback linearization) and 5-2 (adaptive fuzzy) with plant and
controller both in Model Exchange, integrated together by one CVode (fmpy's, over the FMUs'
fmi2GetDerivatives: the controller's outputs are fed to the plant inside every right-hand side),
against the co-simulation loop of the Rust master.

The master holds each controller output over a communication step h (zero-order hold), so its
loop differs from the continuous one by O(h): the test checks the difference at h = 1 ms and at
h = 0.1 ms, and that it shrinks with h as a first-order method's does (by about ten), which
fails for any other mismatch (a wrong sign, a missing term, a delayed output).
"""

from __future__ import annotations

import csv
import ctypes
import subprocess

import numpy as np
import pytest
from fmpy.sundials import CVodeSolver

from conftest import FMU_DIR, REPO_ROOT
from experiments import EXPERIMENTS, MODELS, PLANT

MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
STATES = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")
STOP = 0.5


class _NoInput:
    def apply(self, t, **_):
        pass


class Loop:
    """Plant and controller in Model Exchange as one ODE: x = (plant states, controller states)."""

    def __init__(self, plant, controller, commands):
        self.p, self.c = plant, controller
        self.np, self.nc = plant.nx, controller.nx
        self.n = self.np + self.nc
        self.to_controller = controller.vr(*STATES)
        self.commands_out = controller.vr(*commands)
        self.commands_in = plant.vr(*commands)

    def set_x(self, px, n):
        x = np.ctypeslib.as_array(px, (n,))
        self.p.set_states(x[: self.np])
        if self.nc:
            self.c.set_states(x[self.np:])

    def get_x(self, px, n):
        x = np.ctypeslib.as_array(px, (n,))
        x[: self.np] = self.p.states()
        if self.nc:
            x[self.np:] = self.c.states()

    def get_dx(self, px, n):
        dx = np.ctypeslib.as_array(px, (n,))
        self.c.fmu.setReal(self.to_controller, self.p.states())
        self.p.fmu.setReal(self.commands_in, self.c.fmu.getReal(self.commands_out))
        dx[: self.np] = self.p.derivatives()
        if self.nc:
            dx[self.np:] = self.c.derivatives()

    def set_time(self, t):
        self.p.fmu.setTime(t)
        self.c.fmu.setTime(t)

    def get_z(self, pz, nz):
        z = np.ctypeslib.as_array(pz, (nz,))
        z[:] = self.p.event_indicators()

    def nominals(self, px, n):
        np.ctypeslib.as_array(px, (n,))[:] = 1.0


def model_exchange_loop(instance, experiment, equations, times):
    e = EXPERIMENTS[experiment]
    plant = instance(PLANT, model_exchange=True)
    controller = instance(e.controller, model_exchange=True)
    plant.me_initialize(**e.plant_values(equations))
    controller.me_initialize(**e.controller_values(equations),
                             **dict(zip(STATES, plant.states())))
    loop = Loop(plant, controller, e.commands)
    solver = CVodeSolver(nx=loop.n, nz=2, get_x=loop.get_x, set_x=loop.set_x, get_dx=loop.get_dx,
                         get_z=loop.get_z, get_nominals=loop.nominals, set_time=loop.set_time,
                         input=_NoInput(), startTime=0.0, maxStep=1e-3, relativeTolerance=1e-10,
                         maxNumSteps=100000)
    rows, t = [plant.states()[:4]], 0.0
    for t_next in times[1:]:
        event, _, t = solver.step(t, t_next)
        assert not event, f"{experiment}: the robot fell at {t}"
        loop.set_time(t)
        rows.append(plant.states()[:4])
    return np.array(rows)


def co_simulation_loop(experiment, equations, h, tmp_path):
    e = EXPERIMENTS[experiment]
    sets = {f"{PLANT}.{k}": repr(v) for k, v in e.plant_values(equations).items()}
    sets |= {f"{e.controller}.{k}": repr(v) for k, v in e.controller_values(equations).items()}
    out = tmp_path / f"{experiment}-{h}.csv"
    args = [str(MASTER), "--fmu", str(FMU_DIR / f"{e.controller}.fmu"), "--fmu",
            str(FMU_DIR / f"{PLANT}.fmu"), "--step", repr(h), "--stop", repr(STOP),
            "--output-interval", repr(1e-3), "--quiet", "--out", str(out), "--set"]
    res = subprocess.run(args + [f"{k}={v}" for k, v in sets.items()], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    times = np.array([float(r["time"]) for r in rows])
    return times, np.array([[float(r[f"{PLANT}.{a}"]) for a in STATES[:4]] for r in rows])


@pytest.mark.parametrize("experiment", ["5-1", "5-2"])
@pytest.mark.parametrize("model", ["printed", "consistent"])
def test_model_exchange_loop_is_the_limit_of_the_co_simulation_loop(instance, tmp_path, experiment, model):
    equations = MODELS[model].equations
    times, coarse = co_simulation_loop(experiment, equations, 1e-3, tmp_path)
    times_fine, fine = co_simulation_loop(experiment, equations, 1e-4, tmp_path)
    assert np.allclose(times, times_fine)
    me = model_exchange_loop(instance, experiment, equations, times)
    err_coarse = float(np.max(np.abs(me - coarse)))
    err_fine = float(np.max(np.abs(me - fine)))
    print(f"{experiment} {model}: |ME - CS| = {err_coarse:.3g} rad at h = 1 ms, {err_fine:.3g} rad at h = 0.1 ms")
    assert err_fine < 2e-3, err_fine
    assert err_fine < err_coarse / 5, (err_coarse, err_fine)
    # The loop does move the robot by far more than the differences.
    assert float(np.max(np.abs(me[:, 2:] - me[0, 2:]))) > 0.05
