"""The study's test oracle and benchmark row, no longer its production path: one closed-loop run
through fmpy's ctypes bindings, in process. The study runs its loops through cosim-master's own
loop (study/rust_loop.py, the extension module of import/cosim-master-py);
tests/test_study_rust_loop.py checks the two bit for bit and `python -m study.bench` times both.

Gauss-Seidel with a fixed communication step (controller stepped first, then the plant, as
cosim-master and scripts/experiment.py do), the small per-run results of the study, optionally
the trace.

The loop calls fmi2SetReal/fmi2DoStep/fmi2GetReal through fmpy's ctypes bindings on preallocated
buffers: the plant's outputs land in one buffer whose first eight values are the controller's
inputs, the controller's commands in another that is the plant's input buffer.
"""

from __future__ import annotations

import ctypes
import math
import time

import numpy as np

from . import fmus
from .configs import CONFIGS, PLANT, STATE
from .fmus import FmuRef
from .metrics import PLANT_OUTPUTS, STATUS, metrics, settling_time  # noqa: F401 - the oracle's API
from .metrics import trace as trace_of

FMI2_LAST_SUCCESSFUL_TIME = 2


class _Failed(Exception):
    pass


def _set_values(s: fmus.Slave, values: dict[str, float], statuses: list[str]) -> None:
    for name, value in values.items():
        kind = s.type_of(name)
        if kind == "Integer":
            st = s.set_integer(s.c, s.refs([name]), 1, (ctypes.c_int * 1)(int(value)))
        elif kind == "Boolean":  # fmi2Boolean is a C int: 0 or 1
            st = s.set_boolean(s.c, s.refs([name]), 1, (ctypes.c_int * 1)(int(bool(value))))
        else:
            st = s.set_real(s.c, s.refs([name]), 1, (ctypes.c_double * 1)(float(value)))
        if st:
            statuses.append(f"{s.model_id}.fmi2Set({name}={value!r})={STATUS[st]}")
            raise _Failed


def _call(s: fmus.Slave, what: str, st: int, statuses: list[str]) -> None:
    if st:
        statuses.append(f"{s.model_id}.{what}={STATUS[st]}")
        if st > 1:
            raise _Failed


def _start(s: fmus.Slave, values: dict[str, float], stop: float, statuses: list[str]) -> None:
    if not s.fresh:
        _call(s, "fmi2Reset", s.fmu.dll.fmi2Reset(s.c), statuses)
    s.fresh = False
    _set_values(s, values, statuses)
    dll = s.fmu.dll
    _call(s, "fmi2SetupExperiment", dll.fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 1, stop), statuses)
    _call(s, "fmi2EnterInitializationMode", dll.fmi2EnterInitializationMode(s.c), statuses)
    _call(s, "fmi2ExitInitializationMode", dll.fmi2ExitInitializationMode(s.c), statuses)


def _stepper(s: fmus.Slave, inputs: tuple, outputs: tuple, statuses: list[str]):
    """One FMU's part of a communication step as a function of (t, h): fmi2SetReal of `inputs`,
    fmi2DoStep, fmi2GetReal into `outputs` ((value references, count, buffer) each). The ctypes
    functions are bound once here, outside the loop."""
    c, set_real, do_step, get_real = s.c, s.set_real, s.do_step, s.get_real
    in_vr, n_in, in_buf = inputs
    out_vr, n_out, out_buf = outputs

    def step(t: float, h: float) -> None:
        st = set_real(c, in_vr, n_in, in_buf)
        if st:
            _call(s, "fmi2SetReal", st, statuses)
        st = do_step(c, t, h, 1)
        if st:
            _call(s, f"fmi2DoStep(t={t:.6g})", st, statuses)
        st = get_real(c, out_vr, n_out, out_buf)
        if st:
            _call(s, "fmi2GetReal", st, statuses)

    return step


def run_one(config: str, plant_values: dict[str, float], controller_values: dict[str, float],
            refs: dict[str, FmuRef], data: dict[str, bytes] | None = None, stop: float | None = None,
            step: float = 1e-3, upright_deg: float = 1.0, keep_trace: bool = False):
    """Run one closed loop; returns (results, trace or None, cost in s). Never raises for what
    the FMUs do: a fall, an fmi2Error or a refused value is an outcome of the run."""
    t_start = time.perf_counter()
    cfg = CONFIGS[config]
    stop = cfg.stop if stop is None else stop
    data = data or {}
    statuses: list[str] = []
    fmus.LOG.clear()
    plant = fmus.slave(refs[PLANT], data.get(PLANT))
    ctrl = fmus.slave(refs[cfg.controller], data.get(cfg.controller))
    n = int(round(stop / step))
    stop = n * step  # the last communication point, so no step passes the stop time
    X = np.zeros((n + 1, len(PLANT_OUTPUTS)))
    U = np.zeros((n + 1, len(cfg.commands) + len(cfg.extra_outputs)))
    xbuf = (ctypes.c_double * len(PLANT_OUTPUTS))()
    ubuf = (ctypes.c_double * U.shape[1])()
    xview, uview = np.frombuffer(xbuf), np.frombuffer(ubuf)
    outcome, completed, last_time = "ok", 0, 0.0
    try:
        _start(plant, dict(cfg.plant_sets) | plant_values, stop, statuses)
        x_vr, ctrl_in_vr = plant.refs(PLANT_OUTPUTS), ctrl.refs(STATE)
        u_vr, plant_in_vr = ctrl.refs(cfg.commands + cfg.extra_outputs), plant.refs(cfg.commands)
        nx, nu, ncmd = len(PLANT_OUTPUTS), U.shape[1], len(cfg.commands)
        _call(plant, "fmi2GetReal", plant.get_real(plant.c, x_vr, nx, xbuf), statuses)
        X[0] = xview
        _start(ctrl, dict(cfg.controller_sets) | controller_values | dict(zip(STATE, xview[:8])),
               stop, statuses)
        ctrl_step = _stepper(ctrl, (ctrl_in_vr, 8, xbuf), (u_vr, nu, ubuf), statuses)
        plant_step = _stepper(plant, (plant_in_vr, ncmd, ubuf), (x_vr, nx, xbuf), statuses)
        for k in range(n):
            # The communication points of cosim-master: t_k = k h, step t_(k+1) - t_k.
            t, t_next = k * step, (k + 1) * step
            h = t_next - t
            ctrl_step(t, h)
            U[k] = uview
            plant_step(t, h)
            X[k + 1] = xview
            completed = k + 1
            last_time = t_next
    except _Failed:
        last = statuses[-1] if statuses else ""
        if f"{PLANT}.fmi2DoStep" in last and "Discard" in last:
            lst = ctypes.c_double()
            if plant.fmu.dll.fmi2GetRealStatus(plant.c, FMI2_LAST_SUCCESSFUL_TIME, ctypes.byref(lst)) == 0:
                last_time = lst.value
            outcome = "fell" if any("fell" in m for _, _, _, m in fmus.LOG) else "discard"
        elif "fmi2DoStep" in last and "Discard" in last:
            outcome = "controller_discard"
        else:
            outcome = "error"
    message = next((m for _, s, _, m in fmus.LOG if s >= 2), "")[:300]
    row = metrics(cfg, X[: completed + 1], U[:completed], step, outcome, last_time, upright_deg)
    row["statuses"] = "; ".join(statuses)
    row["message"] = message
    trace = None
    if keep_trace:
        trace = trace_of(cfg, X[: completed + 1], U[:completed], step)
    return row, trace, time.perf_counter() - t_start
