"""Benchmark of the study's engine, all figures measured in one run of this script, both loops
side by side on the same FMUs:

1. the per-run path: a 5 s experiment 5-1 through cosim-master's loop in process (the extension
   module cosim_master, the study's production path), through the fmpy oracle loop
   (closed_loop.py), and through the cosim-master command (process start, CSV written and read
   back); the binding's own cost (the PyO3 call around the loop, against one ctypes call into an
   FMU library, of which the fmpy loop makes six per communication step);
2. loops per second on a LocalCluster with 1 and 2 worker processes, each loop path, and Dask's
   overhead per loop: wall time x workers minus the time the workers spent in the loops, per loop,
   with one run (4 loops) per task and, for the production path, with the runs batched into two
   tasks per worker (what a study's --batch does);
3. a worker's resident memory (VmRSS) after 1,000 and after 10,000 loops of the production path
   (short loops, --rss-stop, so the 10,000 take about a minute; a leak per loop or per step shows
   as growth between the two).

    PYTHONPATH=. .venv/bin/python -m study.bench [--runs 12] [--rss-loops 1000,10000] [--out out/bench.json]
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

from . import closed_loop, rust_loop
from .configs import CONFIGS, PLANT
from .fmus import ref_for
from .metrics import metrics
from .tasks import run_pairs

#: The two loops: the production path first.
PATHS = {"rust": rust_loop.run_one, "fmpy": closed_loop.run_one}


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
    out = {}
    for name, run_one in PATHS.items():
        run_one(cfg.name, {}, {}, refs)  # instantiate once, as a worker does
        out[f"in_process_{name}_s"] = statistics.median(
            run_one(cfg.name, {}, {}, refs)[2] for _ in range(reps))
    out |= binding_costs(refs, cfg, reps)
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
                metrics(cfg, X, U, 1e-3, "ok", 5.0, 1.0)
                times.append(time.perf_counter() - t0)
                times_only.append(t1 - t0)
        out["master_with_csv_s"] = statistics.median(times)
        out["master_process_only_s"] = statistics.median(times_only)
    return out


def binding_costs(refs, cfg, reps: int) -> dict:
    """The PyO3 call's own cost per loop (time in Python around ClosedLoop.run minus the time
    inside it, parameters in and arrays out included) and one ctypes call into an FMU library
    (fmi2GetReal of the plant's ten outputs through fmpy's binding, as the fmpy loop calls it)."""
    import ctypes
    import timeit

    from . import fmus

    loop = rust_loop.closed_loop(refs[PLANT], refs[cfg.controller], cfg, {})
    plant, ctrl = dict(cfg.plant_sets), dict(cfg.controller_sets)
    around = []
    for _ in range(reps):
        t0 = time.perf_counter()
        r = loop.run(plant, ctrl, 1e-3, 5.0)
        around.append(time.perf_counter() - t0 - r["loop_s"])
    s = fmus.slave(refs[PLANT])
    vr = s.refs(("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot",
                 "T_theta_applied", "T_psi_applied"))
    buf = (ctypes.c_double * 10)()
    n = 20000
    per_call = min(timeit.repeat(lambda: s.get_real(s.c, vr, 10, buf), number=n, repeat=3)) / n
    return {"pyo3_call_per_loop_s": statistics.median(around), "ctypes_call_s": per_call}


def dask_throughput(fmu_dir: Path, runs: int, workers: int, path: str = "rust",
                    batch: int = 1) -> dict:
    import dask
    from dask.distributed import Client, LocalCluster, wait

    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization", "AdaptiveFuzzy")}
    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, scheduler_kwargs={"dashboard": False}, silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        # warm-up: every worker extracts and instantiates the FMUs before the clock starts
        warm = [(0, c) for c in CONFIGS]
        loop = PATHS[path]
        wait([client.submit(run_pairs, warm, {0: ({}, {})}, refs, None, 0.01, 1e-3, 1.0, set(),
                            loop, pure=False, workers=[w])
              for w in client.scheduler_info()["workers"]])
        # `batch` runs (4 loops each) per task
        pairs = [[(r, c) for r in range(i, min(i + batch, runs)) for c in CONFIGS]
                 for i in range(0, runs, batch)]
        t0 = time.perf_counter()
        futures = [client.submit(run_pairs, p, {r: ({}, {}) for r, _ in p}, refs, None, None,
                                 1e-3, 1.0, set(), loop, pure=False) for p in pairs]
        results = client.gather(futures)
        wall = time.perf_counter() - t0
    costs = [row["cost_s"] for batch in results for row, _ in batch]
    n = len(costs)
    overhead = (wall * workers - sum(costs)) / n
    return {"path": path, "workers": workers, "batch_runs": batch, "loops": n, "wall_s": wall,
            "loops_per_s": n / wall, "mean_cost_in_worker_s": sum(costs) / n,
            "overhead_per_loop_s": overhead, "overhead_pct": 100 * overhead / (sum(costs) / n)}


def _rss_kib() -> int:
    """This process's resident set (VmRSS of /proc/self/status) in KiB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return -1


def worker_rss(fmu_dir: Path, marks: list[int], stop: float, per_task: int = 100) -> dict:
    """One worker runs max(marks) loops of the production path (the four loops in turn, tasks of
    `per_task` loops, results gathered and dropped as a study does); its VmRSS after the warm-up
    and at each mark."""
    import dask
    from dask.distributed import Client, LocalCluster

    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization", "AdaptiveFuzzy")}
    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    out = {"stop_s": stop, "rss_kib": {}}
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                      scheduler_kwargs={"dashboard": False}, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        runs_per_task = max(1, per_task // len(CONFIGS))
        done, run = 0, 0
        t0 = time.perf_counter()
        for mark in [0] + sorted(marks):
            futures = []
            while done < mark:
                p = [(r, c) for r in range(run, run + runs_per_task) for c in CONFIGS]
                futures.append(client.submit(run_pairs, p, {r: ({}, {}) for r, _ in p}, refs,
                                             None, stop, 1e-3, 1.0, set(), pure=False))
                run += runs_per_task
                done += len(p)
            for f in futures:
                f.result()
                f.release()
            rss = client.run(_rss_kib)
            out["rss_kib"][done] = next(iter(rss.values()))
        out["wall_s"] = time.perf_counter() - t0
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=12, help="robots per measurement (x 4 loops)")
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--fmu-dir", type=Path, default=REPO / "target" / "fmu")
    p.add_argument("--master", type=Path, default=REPO / "target" / "release" / "cosim-master")
    p.add_argument("--out", type=Path, default=REPO / "out" / "bench.json")
    p.add_argument("--rss-loops", default="1000,10000",
                   help="loop counts at which to read the worker's RSS ['1000,10000'; '' skips]")
    p.add_argument("--rss-stop", type=float, default=0.2, help="horizon of those loops [0.2 s]")
    a = p.parse_args(argv)
    res = {"load_average_at_start": os.getloadavg()}
    res["per_run_5s_experiment_5_1"] = paths = per_run_paths(a.fmu_dir, a.master, a.reps)
    print("5 s experiment 5-1, median of", a.reps, "runs:")
    for k, v in paths.items():
        unit, scale = ("us", 1e6) if k in ("pyo3_call_per_loop_s", "ctypes_call_s") else ("ms", 1e3)
        print(f"  {k:24s} {v * scale:8.1f} {unit}")
    print(f"  fmpy / rust in process = {paths['in_process_fmpy_s'] / paths['in_process_rust_s']:.2f}")
    res["dask"] = runs = [dask_throughput(a.fmu_dir, a.runs, w, path)
                          for path in PATHS for w in (1, 2)]
    # the production path with its runs batched, two tasks per worker
    res["dask_batched"] = batched = [dask_throughput(a.fmu_dir, a.runs, w, "rust",
                                                     batch=max(1, math.ceil(a.runs / (2 * w))))
                                     for w in (1, 2)]
    res["load_average_at_end"] = os.getloadavg()
    by = {(r["path"], r["workers"]): r for r in runs}
    print(f"Dask, {a.runs} robots x 4 loops (5 s FL, 10 s AF) per measurement:")
    print(f"  {'':28s} {'rust, 1 worker':>15s} {'rust, 2':>10s} {'fmpy, 1 worker':>15s} {'fmpy, 2':>10s}")
    rows = [("loops per second", "loops_per_s", 1, "{:.2f}"),
            ("mean cost of a loop [ms]", "mean_cost_in_worker_s", 1e3, "{:.1f}"),
            ("Dask overhead per loop [ms]", "overhead_per_loop_s", 1e3, "{:.2f}")]
    for label, key, scale, f in rows:
        cells = [f.format(by[(p, w)][key] * scale) for p in PATHS for w in (1, 2)]
        print(f"  {label:28s} {cells[0]:>15s} {cells[1]:>10s} {cells[2]:>15s} {cells[3]:>10s}")
    for p in PATHS:
        one, two = by[(p, 1)], by[(p, 2)]
        res[f"speedup_2_over_1_{p}"] = two["loops_per_s"] / one["loops_per_s"]
    res["rust_over_fmpy_per_worker"] = by[("rust", 1)]["loops_per_s"] / by[("fmpy", 1)]["loops_per_s"]
    print(f"  per worker, rust / fmpy: {res['rust_over_fmpy_per_worker']:.2f}x loops per second; "
          f"2 workers / 1: rust {res['speedup_2_over_1_rust']:.2f}x, fmpy "
          f"{res['speedup_2_over_1_fmpy']:.2f}x (load average {res['load_average_at_start'][0]:.2f} "
          f"at the start, {res['load_average_at_end'][0]:.2f} at the end)")
    print("  Dask overhead per loop, rust: " + "; ".join(
        f"{r['workers']} worker{'s' if r['workers'] > 1 else ''}, {r['batch_runs']} run(s) a task: "
        f"{r['overhead_per_loop_s'] * 1e3:.2f} ms = {r['overhead_pct']:.2f} % of a loop "
        f"({r['loops_per_s']:.2f} loops/s)" for r in runs[:2] + batched))
    one, two = batched
    res["speedup_2_over_1_rust_batched"] = two["loops_per_s"] / one["loops_per_s"]
    print(f"  batched, 2 workers / 1: {res['speedup_2_over_1_rust_batched']:.2f}x")
    marks = [int(m) for m in a.rss_loops.split(",") if m.strip()]
    if marks:
        res["worker_rss"] = rss = worker_rss(a.fmu_dir, marks, a.rss_stop)
        first, last = rss["rss_kib"][min(marks)], rss["rss_kib"][max(marks)]
        res["rss_growth_pct"] = 100 * (last - first) / first
        print(f"Worker RSS over {max(marks)} loops of {a.rss_stop:g} s (rust): " + ", ".join(
            f"{k} loops {v / 1024:.1f} MiB" for k, v in rss["rss_kib"].items())
            + f"; {min(marks)} -> {max(marks)}: {res['rss_growth_pct']:+.2f} % "
            f"({rss['wall_s']:.0f} s)")
    res["load_average_at_end"] = os.getloadavg()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(res, indent=1) + "\n")
    return 0 if all(math.isfinite(r["wall_s"]) for r in runs) else 1


if __name__ == "__main__":
    raise SystemExit(main())
