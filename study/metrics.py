"""What a run yields, from its trajectory: the study's per-run results (one row of the table).

Shared by the production loop (rust_loop.py) and the fmpy oracle (closed_loop.py), so the two
paths differ only in how the trajectory is made.
"""

from __future__ import annotations

import math

import numpy as np

from .configs import STATE

STATUS = ("fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending")
#: The plant outputs recorded at every communication point, in the columns of X.
PLANT_OUTPUTS = STATE + ("T_theta_applied", "T_psi_applied")


def settling_time(t: np.ndarray, y: np.ndarray, y0: float, tol: float = 0.02) -> float:
    """First time after which |y| stays within tol*|y0|; NaN if the last sample is outside
    (the definition of scripts/experiment.py)."""
    outside = np.nonzero(np.abs(y) > tol * abs(y0))[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == len(t) - 1:
        return math.nan
    return float(t[outside[-1] + 1])


def metrics(cfg, X, U, step, outcome, last_time, upright_deg) -> dict:
    t = np.arange(len(X)) * step
    beta, xi = X[:, 2], X[:, 3]
    ok = outcome == "ok"
    last = t >= t[-1] - 1.0 - 1e-12
    nan = math.nan
    row = {
        "outcome": outcome,
        "fell": outcome == "fell",
        "end_time": float(last_time),
        "settling_beta": settling_time(t, beta, beta[0]) if ok else nan,
        "settling_xi": settling_time(t, xi, xi[0]) if ok else nan,
        "max_abs_beta": float(np.max(np.abs(beta))),
        "max_abs_xi": float(np.max(np.abs(xi))),
        "final_abs_beta": float(abs(beta[-1])),
        "final_abs_xi": float(abs(xi[-1])),
        "rms_beta": float(np.sqrt(np.mean(beta**2))),
        "rms_xi": float(np.sqrt(np.mean(xi**2))),
        "max_abs_dev_last_1s": float(max(np.max(np.abs(beta[last])), np.max(np.abs(xi[last])))),
    }
    row["success"] = bool(ok and row["max_abs_dev_last_1s"] <= math.radians(upright_deg))
    applied = X[1:, 8:10]  # the torque the plant applied, row k+1 after step k
    row["peak_abs_T_theta"] = float(np.max(np.abs(applied[:, 0]))) if len(applied) else nan
    row["peak_abs_T_psi"] = float(np.max(np.abs(applied[:, 1]))) if len(applied) else nan
    if cfg.strategy == "voltage" and len(U):
        row["peak_abs_v1"] = float(np.max(np.abs(U[:, 0])))
        row["peak_abs_v2"] = float(np.max(np.abs(U[:, 1])))
        saturated = (U[:, 0] != U[:, 2]) | (U[:, 1] != U[:, 3])
        row["time_saturated"] = float(np.count_nonzero(saturated) * step)
    else:
        row["peak_abs_v1"] = row["peak_abs_v2"] = nan
        row["time_saturated"] = 0.0 if cfg.strategy == "torque" else nan
    return row


def trace(cfg, X, U, step) -> dict[str, np.ndarray]:
    """The run's trace: time, the plant outputs at each point, the controller outputs after each
    step (NaN at t = 0, where the controller has not stepped yet)."""
    n = len(X)
    out = {"time": np.arange(n) * step, **{name: X[:, i] for i, name in enumerate(PLANT_OUTPUTS)}}
    for i, name in enumerate(cfg.commands + cfg.extra_outputs):
        out[f"{cfg.controller}.{name}"] = np.concatenate([[math.nan], U[: n - 1, i]])
    return out
