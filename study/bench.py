"""Benchmark of the study's engine, all figures measured in one run of this script:

1. the per-run path: a 5 s experiment 5-1 through cosim-master (process start, CSV written and
   read back) against the in-process fmpy loop the workers use;
2. runs per second on a LocalCluster with 1 and 2 worker processes, and Dask's overhead per run:
   wall time x workers minus the time the workers spent in the runs, per run.

    PYTHONPATH=. .venv/bin/python -m study.bench [--runs 12] [--out out/bench.json]
"""

from __future__ import annotations

import argparse
import csv
import json
import logging
import math
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from .closed_loop import _metrics, run_one
from .configs import CONFIGS, PLANT
from .fmus import ref_for
from .tasks import run_pairs


def load_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """The master's result file, its header quoted as RFC 4180 says."""
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        return header, np.array([[float(x) for x in r] for r in rows]).reshape(-1, len(header))

REPO = Path(__file__).resolve().parent.parent


def per_run_paths(fmu_dir: Path, master: Path, reps: int) -> dict:
    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization")}
    cfg = CONFIGS["fl-printed"]
    run_one(cfg.name, {}, {}, refs)  # instantiate once, as a worker does
    inproc = [run_one(cfg.name, {}, {}, refs)[2] for _ in range(reps)]
    out = {"in_process_fmpy_s": statistics.median(inproc)}
    if master.is_file():
        times, times_only = [], []
        with tempfile.TemporaryDirectory() as d:
            csv = Path(d) / "r.csv"
            cmd = [str(master), "--fmu", str(fmu_dir / "FeedbackLinearization.fmu"),
                   "--fmu", str(fmu_dir / f"{PLANT}.fmu"), "--step", "0.001", "--stop", "5",
                   "--quiet", "--out", str(csv), "--set"]
            cmd += [f"{PLANT}.{k}={v!r}" for k, v in cfg.plant_sets]
            cmd += [f"FeedbackLinearization.{k}={v!r}" for k, v in cfg.controller_sets]
            for _ in range(reps):
                t0 = time.perf_counter()
                subprocess.run(cmd, check=True, capture_output=True)
                t1 = time.perf_counter()
                header, data = load_csv(csv)
                col = {n: i for i, n in enumerate(header)}
                X = data[:, [col[f"{PLANT}.{n}"] for n in
                             ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot",
                              "xi_dot", "T_theta_applied", "T_psi_applied")]]
                U = data[1:, [col["FeedbackLinearization.T_theta"], col["FeedbackLinearization.T_psi"]]]
                _metrics(cfg, X, U, 1e-3, "ok", 5.0, 1.0)
                times.append(time.perf_counter() - t0)
                times_only.append(t1 - t0)
        out["master_with_csv_s"] = statistics.median(times)
        out["master_process_only_s"] = statistics.median(times_only)
    return out


def dask_throughput(fmu_dir: Path, runs: int, workers: int) -> dict:
    import dask
    from dask.distributed import Client, LocalCluster, wait

    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization", "AdaptiveFuzzy")}
    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, scheduler_kwargs={"dashboard": False}, silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        # warm-up: every worker extracts and instantiates the FMUs before the clock starts
        warm = [(0, c) for c in CONFIGS]
        wait([client.submit(run_pairs, warm, {0: ({}, {})}, refs, None, 0.01, 1e-3, 1.0, set(),
                            pure=False, workers=[w]) for w in client.scheduler_info()["workers"]])
        pairs = [[(r, c) for c in CONFIGS] for r in range(runs)]  # one run (4 loops) per task
        t0 = time.perf_counter()
        futures = [client.submit(run_pairs, p, {p[0][0]: ({}, {})}, refs, None, None, 1e-3, 1.0,
                                 set(), pure=False) for p in pairs]
        results = client.gather(futures)
        wall = time.perf_counter() - t0
    costs = [row["cost_s"] for batch in results for row, _ in batch]
    n = len(costs)
    return {"workers": workers, "loops": n, "wall_s": wall, "loops_per_s": n / wall,
            "mean_cost_in_worker_s": sum(costs) / n,
            "overhead_per_loop_s": (wall * workers - sum(costs)) / n}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=12, help="robots per measurement (x 4 loops)")
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--fmu-dir", type=Path, default=REPO / "target" / "fmu")
    p.add_argument("--master", type=Path, default=REPO / "target" / "release" / "cosim-master")
    p.add_argument("--out", type=Path, default=REPO / "out" / "bench.json")
    a = p.parse_args(argv)
    res = {"load_average_at_start": os.getloadavg()}
    res["per_run_5s_experiment_5_1"] = paths = per_run_paths(a.fmu_dir, a.master, a.reps)
    print("5 s experiment 5-1, median of", a.reps, "runs:")
    for k, v in paths.items():
        print(f"  {k:24s} {v * 1e3:8.1f} ms")
    if "master_with_csv_s" in paths:
        print(f"  master / in-process = {paths['master_with_csv_s'] / paths['in_process_fmpy_s']:.2f}")
    one = dask_throughput(a.fmu_dir, a.runs, 1)
    two = dask_throughput(a.fmu_dir, a.runs, 2)
    res["dask"] = [one, two]
    res["speedup_2_over_1"] = two["loops_per_s"] / one["loops_per_s"]
    res["load_average_at_end"] = os.getloadavg()
    for r in (one, two):
        print(f"Dask, {r['workers']} worker(s): {r['loops']} closed loops in {r['wall_s']:.2f} s = "
              f"{r['loops_per_s']:.2f} loops/s; mean cost in the worker {r['mean_cost_in_worker_s'] * 1e3:.1f} ms; "
              f"Dask overhead {r['overhead_per_loop_s'] * 1e3:.2f} ms per loop "
              f"({100 * r['overhead_per_loop_s'] / r['mean_cost_in_worker_s']:.2f} % of a loop)")
    print(f"speed-up with 2 workers: {res['speedup_2_over_1']:.2f}x "
          f"(load average {res['load_average_at_start'][0]:.2f} at the start, "
          f"{res['load_average_at_end'][0]:.2f} at the end)")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(res, indent=1) + "\n")
    return 0 if all(math.isfinite(r["wall_s"]) for r in (one, two)) else 1


if __name__ == "__main__":
    raise SystemExit(main())
