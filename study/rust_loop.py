"""The study's production closed loop: cosim-master's own loop (Gauss-Seidel, controller stepped
first, communication points t_k = k h), called in process through the extension module
`cosim_master` (import/cosim-master-py, built into .venv by scripts/setup.sh).

Each worker process loads a plant and a controller FMU once per pair of archives (a
`cosim_master.ClosedLoop`) and runs every loop of that pair on them, fmi2Reset between runs. The
row, the trace and the cost are those of the fmpy oracle `closed_loop.run_one`, computed from the
trajectory by the same functions (metrics.py); tests/test_study_rust_loop.py checks the two paths
bit for bit. Parameters go by name, as configs.py and experiments/paper.json give them.
"""

from __future__ import annotations

import time

import numpy as np

from . import fmus
from .configs import CONFIGS, PLANT, STATE
from .fmus import FmuRef
from .metrics import PLANT_OUTPUTS, metrics, trace

try:
    import cosim_master
except ImportError as e:  # the one line a worker without the module reports
    cosim_master = None
    _MISSING = (f"the extension module cosim_master is not installed ({e}) "
                "(scripts/setup.sh builds it into .venv; elsewhere: pip install "
                "import/cosim-master-py)")

_LOOPS: dict[tuple, object] = {}


def require() -> None:
    """Refuse, in one line, a study whose client has no cosim_master (before anything starts)."""
    if cosim_master is None:
        from .spec import SpecError

        raise SpecError(_MISSING)


def closed_loop(plant: FmuRef, controller: FmuRef, cfg, data: dict[str, bytes]):
    """This process's ClosedLoop of the two archives, loaded on first use."""
    if cosim_master is None:  # a remote worker without the module: the run's exception
        raise RuntimeError(_MISSING)
    outputs = cfg.commands + cfg.extra_outputs
    key = (plant.sha256, controller.sha256, cfg.commands, outputs)
    loop = _LOOPS.get(key)
    if loop is None:
        paths = [fmus.archive(r.model_id, data.get(r.model_id), r.path, r.sha256)
                 for r in (plant, controller)]
        loop = cosim_master.ClosedLoop(str(paths[0]), str(paths[1]), list(STATE),
                                       list(cfg.commands), list(PLANT_OUTPUTS), list(outputs))
        _LOOPS[key] = loop
    return loop


def _status(call, plant_values: dict, controller_values: dict, plant_id: str) -> str:
    """One refused or warned call, worded as the fmpy loop words it."""
    instance, name, status, t, var = call
    if name == "fmi2DoStep":
        name = f"fmi2DoStep(t={t:.6g})"
    elif name == "fmi2Set":
        values = plant_values if instance == plant_id else controller_values
        name = f"fmi2Set({var}={values.get(var)!r})"
    return f"{instance}.{name}={status}"


def run_one(config: str, plant_values: dict[str, float], controller_values: dict[str, float],
            refs: dict[str, FmuRef], data: dict[str, bytes] | None = None, stop: float | None = None,
            step: float = 1e-3, upright_deg: float = 1.0, keep_trace: bool = False):
    """Run one closed loop; returns (results, trace or None, cost in s), as closed_loop.run_one.
    A fall, an fmi2Error or a value the FMU refuses is an outcome of the run; an unknown name or
    a value of the wrong kind (a NaN, a bool for a Real) raises ValueError naming it."""
    t_start = time.perf_counter()
    cfg = CONFIGS[config]
    stop = cfg.stop if stop is None else stop
    n = int(round(stop / step))
    stop = n * step  # the last communication point, so no step passes the stop time
    loop = closed_loop(refs[PLANT], refs[cfg.controller], cfg, data or {})
    plant_all = dict(cfg.plant_sets) | plant_values
    ctrl_all = dict(cfg.controller_sets) | controller_values
    r = loop.run(plant_all, ctrl_all, step, stop)
    nu = len(cfg.commands) + len(cfg.extra_outputs)
    X = np.frombuffer(r["x"]).reshape(-1, len(PLANT_OUTPUTS))
    U = np.frombuffer(r["u"]).reshape(-1, nu)
    if not len(X):  # failed before the first point: the fmpy loop's zero row
        X = np.zeros((1, len(PLANT_OUTPUTS)))
    completed = r["steps"]
    last_time = completed * step
    messages = r["messages"]
    if r["outcome"] == "completed":
        outcome = "ok"
    elif r["outcome"] == "discarded" and r["instance"] == PLANT:
        if r["last_successful_time"] is not None:
            last_time = r["last_successful_time"]
        outcome = "fell" if any("fell" in m for _, _, _, m in messages) else "discard"
    elif r["outcome"] == "discarded":
        outcome = "controller_discard"
    else:
        outcome = "error"
    row = metrics(cfg, X[: completed + 1], U[:completed], step, outcome, last_time, upright_deg)
    row["statuses"] = "; ".join(_status(c, plant_all, ctrl_all, PLANT) for c in r["calls"])
    row["message"] = next((m for _, s, _, m in messages if s >= 2), "")[:300]
    tr = trace(cfg, X[: completed + 1], U[:completed], step) if keep_trace else None
    return row, tr, time.perf_counter() - t_start
