"""What a Dask task does in its worker: a batch of (run, configuration) pairs, one row each.

Each run goes through cosim-master's loop in process (rust_loop.py). A Python exception in a
run (a bad parameter name or value included) becomes that run's row (outcome "exception"), so
it never takes the batch down; a crash of an FMU kills the worker process, and the client then
re-runs the batch's pairs one by one to record which one crashed (engine.py).
"""

from __future__ import annotations

import math
import os
import traceback

from .rust_loop import run_one
from .configs import CONFIGS
from .spec import loop_values

METRICS = ("outcome", "fell", "success", "end_time", "settling_beta", "settling_xi", "max_abs_beta",
           "max_abs_xi", "final_abs_beta", "final_abs_xi", "rms_beta", "rms_xi",
           "max_abs_dev_last_1s", "peak_abs_T_theta", "peak_abs_T_psi", "peak_abs_v1",
           "peak_abs_v2", "time_saturated", "statuses", "message")
#: The failure the tests inject, "RUN:CONFIG": the worker that runs this pair aborts, as a
#: segfaulting FMU would take its process down.
CRASH_ENV = "STUDY_CRASH_RUN"


def failed_row(outcome: str, message: str) -> dict:
    row = {k: math.nan for k in METRICS}
    row.update(outcome=outcome, fell=False, success=False, statuses="", message=message[:300])
    return row


def run_pairs(pairs, samples, refs, data, stop, step, upright_deg, trace_runs, run_one=run_one):
    """pairs: [(run, config)]; samples: {run: (plant values, controller values)}, split per loop
    by spec.loop_values (controller parameters, set-up, horizon).
    Returns [(row, trace or None)] in the order of `pairs`. `run_one`: the loop (the benchmark
    passes the fmpy oracle's)."""
    crash = os.environ.get(CRASH_ENV)
    out = []
    for run, config in pairs:
        plant, ctrl, run_stop = loop_values(config, *samples[run], stop)
        if crash == f"{run}:{config}":
            os.abort()
        try:
            row, trace, cost = run_one(config, plant, ctrl, refs, data, stop=run_stop, step=step,
                                       upright_deg=upright_deg, keep_trace=run in trace_runs)
        except Exception as e:  # noqa: BLE001 - recorded as the run's outcome
            row, trace, cost = failed_row("exception", f"{type(e).__name__}: {e} "
                                          f"{traceback.format_exc(limit=3)}"), None, math.nan
        row = {"run": run, "config": config, "controller": CONFIGS[config].short,
               "model": CONFIGS[config].model_name, **{k: row[k] for k in METRICS},
               "cost_s": cost, "worker_pid": os.getpid()}
        out.append((row, trace))
    return out
