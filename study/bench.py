"""Benchmark of the study's engine, all figures measured in one run of this script, both loops
side by side on the same FMUs:

1. the per-run path: a 5 s experiment 5-1 through cosim-master's loop in process (the extension
   module cosim_master, the study's production path), through the fmpy oracle loop
   (closed_loop.py), and through the cosim-master command (process start, CSV written and read
   back); the binding's own cost (the PyO3 call around the loop, against one ctypes call into an
   FMU library, of which the fmpy loop makes six per communication step);
2. each of the study's four loops in process through both paths, and the four together;
3. loops per second on LocalClusters of 1 and 2 worker processes (both up at once, the four
   cells measured in turn, --repeat rounds), each loop path, the tasks cut as a study cuts them
   (engine.plan_batches), and of the workers' time outside the loops (wall time x workers minus
   the loops' costs) the Dask overhead (up to each worker's last task's end) and the idle tail
   (after it); the production path also on a study of --study-runs robots (--repeat rounds, 1
   and 2 workers in turn) and with one run a task;
4. a worker's resident memory (VmRSS) after 1,000 and after 10,000 loops of the production path
   (short loops, --rss-stop, so the 10,000 take about a minute; a leak per loop or per step shows
   as growth between the two).

    PYTHONPATH=. .venv/bin/python -m study.bench [--runs 48] [--repeat 3] [--study-runs 240] [--rss-loops 1000,10000] [--out out/bench.json]
"""

from __future__ import annotations

import argparse
import contextlib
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
from .options import integer
from .engine import plan_batches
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


def per_run_paths(fmu_dir: Path, master: Path, reps: int, in_process: dict) -> dict:
    """The 5 s experiment 5-1 (fl-printed): `in_process` (per_loop_paths' row), the binding's
    own costs and the cosim-master command."""
    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization")}
    cfg = CONFIGS["fl-printed"]
    out = {f"in_process_{name}_s": in_process[name] for name in PATHS}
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


def per_loop_paths(fmu_dir: Path, reps: int) -> dict:
    """Each of the study's four loops (nominal robot, its configuration's horizon) in this
    process through both paths, in turn: median seconds a loop, after one unmeasured run of
    each."""
    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization", "AdaptiveFuzzy")}
    out = {}
    for c in CONFIGS:
        for run_one in PATHS.values():
            run_one(c, {}, {}, refs)
        times = {name: [] for name in PATHS}
        for _ in range(reps):  # the paths in turn, so that a slow spell falls on both
            for name, run_one in PATHS.items():
                times[name].append(run_one(c, {}, {}, refs)[2])
        out[c] = {name: statistics.median(t) for name, t in times.items()}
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


def _timed_pairs(*args, **kwargs):
    """run_pairs in a worker, with the wall-clock times (time.time) the task started and ended."""
    t_start = time.time()
    results = run_pairs(*args, **kwargs)
    return t_start, time.time(), os.getpid(), results


def _cluster(workers: int):
    import dask
    from dask.distributed import Client, LocalCluster

    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0", scheduler_kwargs={"dashboard": False},
                           silence_logs=logging.ERROR)
    return cluster, Client(cluster)


def dask_throughput(fmu_dir: Path, runs: int, workers: int, path: str = "rust",
                    batch: int | None = None, client=None) -> dict:
    """Loops per second of `runs` robots x the four loops on `client`'s cluster (default: a new
    LocalCluster of `workers` processes), the tasks cut as a study cuts them
    (engine.plan_batches; `batch` runs a task when given). Of the workers' time not spent inside
    a loop (wall x workers - the loops' costs): the Dask overhead, up to each worker's last
    task's end (scheduling, transfers, start-up latency, Python between the loops), and the idle
    tail after it (one worker waiting for another's last task)."""
    from dask.distributed import wait

    if client is None:
        cluster, client = _cluster(workers)
        with cluster, client:
            return dask_throughput(fmu_dir, runs, workers, path, batch, client)
    refs = {m: ref_for(fmu_dir / f"{m}.fmu") for m in (PLANT, "FeedbackLinearization", "AdaptiveFuzzy")}
    # warm-up: every worker extracts and instantiates the FMUs before the clock starts
    warm = [(0, c) for c in CONFIGS]
    loop = PATHS[path]
    wait([client.submit(run_pairs, warm, {0: ({}, {})}, refs, None, 0.01, 1e-3, 1.0, set(),
                        loop, pure=False, workers=[w])
          for w in client.scheduler_info()["workers"]])
    tasks = plan_batches([(r, c) for r in range(runs) for c in CONFIGS], len(CONFIGS), workers,
                         batch)
    t0 = time.time()
    futures = [client.submit(_timed_pairs, p, {r: ({}, {}) for r, _ in p}, refs, None, None,
                             1e-3, 1.0, set(), loop, pure=False) for p in tasks]
    results = client.gather(futures)
    wall = time.time() - t0
    costs = [row["cost_s"] for *_, batch_rows in results for row, _ in batch_rows]
    n = len(costs)
    last_end = {}
    for _, end, pid, _rows in results:
        last_end[pid] = max(end, last_end.get(pid, end))
    busy = sum(end - t0 for end in last_end.values())  # a worker without a task: all tail
    mean = sum(costs) / n
    overhead = (busy - sum(costs)) / n
    tail = (wall * workers - busy) / n
    return {"path": path, "workers": workers, "tasks": len(tasks),
            "runs_per_task": sorted({len(p) // len(CONFIGS) for p in tasks}, reverse=True),
            "loops": n, "wall_s": wall, "loops_per_s": n / wall, "mean_cost_in_worker_s": mean,
            "overhead_per_loop_s": overhead, "overhead_pct": 100 * overhead / mean,
            "tail_per_loop_s": tail, "tail_pct": 100 * tail / mean,
            "not_in_a_loop_pct": 100 * (overhead + tail) / mean}


def _median(measurements: list[dict]) -> dict:
    """The measurement with the median loops per second."""
    return sorted(measurements, key=lambda m: m["loops_per_s"])[len(measurements) // 2]


def alternated(fmu_dir: Path, runs: int, repeat: int, study_runs: int,
               worker_counts=(1, 2)) -> dict:
    """A LocalCluster of each size, all up at once (the idle ones sleep): `repeat` rounds in
    which every cell (worker count x loop path, `runs` robots) is measured in turn, so that a
    slower spell of a shared machine falls on every cell alike; then `repeat` rounds of the
    production path on `study_runs` robots (the tasks of a study of that size), each worker
    count in turn, and the production path once with one run a task. Every measurement, and
    per cell the one with the median loops per second."""
    with contextlib.ExitStack() as stack:
        clients = {}
        for w in worker_counts:
            cluster, client = _cluster(w)
            stack.enter_context(cluster)
            stack.enter_context(client)
            clients[w] = client
        rounds = [[dask_throughput(fmu_dir, runs, w, p, client=clients[w])
                   for w in worker_counts for p in PATHS] for _ in range(repeat)]
        scale = [[dask_throughput(fmu_dir, study_runs, w, "rust", client=clients[w])
                  for w in worker_counts] for _ in range(repeat)]
        single = [dask_throughput(fmu_dir, runs, w, "rust", batch=1, client=clients[w])
                  for w in worker_counts]
    cell = lambda ms, w, p: [m for m in ms if (m["workers"], m["path"]) == (w, p)]  # noqa: E731
    every = [m for r in rounds for m in r]
    return {"rounds": rounds, "study_scale_rounds": scale, "one_run_a_task": single,
            "median": [_median(cell(every, w, p)) for w in worker_counts for p in PATHS],
            "study_scale": [_median(cell([m for r in scale for m in r], w, "rust"))
                            for w in worker_counts]}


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
    p.add_argument("--runs", type=integer(1), default=48, help="robots per measurement (x 4 loops) [48]")
    p.add_argument("--reps", type=integer(1), default=5, help="runs of each in-process median [5]")
    p.add_argument("--repeat", type=integer(1), default=3,
                   help="rounds of the measurements, in turn [3]")
    p.add_argument("--study-runs", type=integer(1), default=240,
                   help="robots of the production path's study-sized measurement [240]")
    p.add_argument("--fmu-dir", type=Path, default=REPO / "target" / "fmu")
    p.add_argument("--master", type=Path, default=REPO / "target" / "release" / "cosim-master")
    p.add_argument("--out", type=Path, default=REPO / "out" / "bench.json")
    p.add_argument("--rss-loops", default="1000,10000",
                   help="loop counts at which to read the worker's RSS ['1000,10000'; '' skips]")
    p.add_argument("--rss-stop", type=float, default=0.2, help="horizon of those loops [0.2 s]")
    a = p.parse_args(argv)
    res = {"started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "load_average_at_start": os.getloadavg()}
    res["per_loop_in_process"] = mix = per_loop_paths(a.fmu_dir, a.reps)
    res["per_run_5s_experiment_5_1"] = paths = per_run_paths(a.fmu_dir, a.master, a.reps,
                                                             mix["fl-printed"])
    print("5 s experiment 5-1, median of", a.reps, "runs:")
    for k, v in paths.items():
        unit, scale = ("us", 1e6) if k in ("pyo3_call_per_loop_s", "ctypes_call_s") else ("ms", 1e3)
        print(f"  {k:24s} {v * scale:8.1f} {unit}")
    print(f"  fmpy / rust in process = {paths['in_process_fmpy_s'] / paths['in_process_rust_s']:.2f}")
    print(f"Each loop of the study in process, median of {a.reps} runs [ms]:")
    for c, row in mix.items():
        print(f"  {c:14s} rust {row['rust'] * 1e3:7.1f}   fmpy {row['fmpy'] * 1e3:7.1f}   "
              f"fmpy / rust {row['fmpy'] / row['rust']:5.2f}")
    res["rust_over_fmpy_in_process_mix"] = (sum(r["fmpy"] for r in mix.values())
                                            / sum(r["rust"] for r in mix.values()))
    print(f"  the four loops together: fmpy / rust {res['rust_over_fmpy_in_process_mix']:.2f}")

    res["dask"] = dask = alternated(a.fmu_dir, a.runs, a.repeat, a.study_runs)
    by = {(m["path"], m["workers"]): m for m in dask["median"]}
    print(f"Dask, {a.runs} robots x 4 loops (5 s FL, 10 s AF) per measurement, tasks cut as a "
          f"study cuts them; {a.repeat} rounds of the four cells in turn, the median round:")
    print(f"  {'':34s} {'rust, 1 worker':>15s} {'rust, 2':>10s} {'fmpy, 1 worker':>15s} {'fmpy, 2':>10s}")
    rows = [("tasks", "tasks", 1, "{:d}"),
            ("loops per second", "loops_per_s", 1, "{:.2f}"),
            ("mean cost of a loop [ms]", "mean_cost_in_worker_s", 1e3, "{:.1f}"),
            ("Dask overhead [% of a loop]", "overhead_pct", 1, "{:.2f}"),
            ("idle tail [% of a loop]", "tail_pct", 1, "{:.2f}")]
    for label, key, scale, f in rows:
        cells = [f.format(by[(p, w)][key] * scale) for p in PATHS for w in (1, 2)]
        print(f"  {label:34s} {cells[0]:>15s} {cells[1]:>10s} {cells[2]:>15s} {cells[3]:>10s}")
    print("  loops per second of every round: " + "; ".join(
        ", ".join(f"{m['path']} {m['workers']}w {m['loops_per_s']:.2f}" for m in r)
        for r in dask["rounds"]))
    for p in PATHS:
        res[f"speedup_2_over_1_{p}"] = by[(p, 2)]["loops_per_s"] / by[(p, 1)]["loops_per_s"]
    for w in (1, 2):
        res[f"rust_over_fmpy_{w}_worker{'s' if w > 1 else ''}"] = (
            by[("rust", w)]["loops_per_s"] / by[("fmpy", w)]["loops_per_s"])
    res["rust_over_fmpy_per_worker"] = res["rust_over_fmpy_1_worker"]
    res["load_average_at_end"] = os.getloadavg()
    print(f"  rust / fmpy, loops per second: 1 worker {res['rust_over_fmpy_1_worker']:.2f}x, "
          f"2 workers {res['rust_over_fmpy_2_workers']:.2f}x; 2 workers / 1: rust "
          f"{res['speedup_2_over_1_rust']:.2f}x, fmpy {res['speedup_2_over_1_fmpy']:.2f}x (load "
          f"average {res['load_average_at_start'][0]:.2f} at the start, "
          f"{res['load_average_at_end'][0]:.2f} at the end)")
    print("  one run a task (rust): " + "; ".join(
        f"{r['workers']} worker{'s' if r['workers'] > 1 else ''}: Dask overhead "
        f"{r['overhead_per_loop_s'] * 1e3:.2f} ms = {r['overhead_pct']:.2f} % of a loop, idle tail "
        f"{r['tail_pct']:.2f} % ({r['loops_per_s']:.2f} loops/s)" for r in dask["one_run_a_task"]))
    one, two = dask["study_scale"]
    res["speedup_2_over_1_rust_study_scale"] = two["loops_per_s"] / one["loops_per_s"]
    print(f"  a study of {a.study_runs} robots (rust, {one['loops']} loops), the median of "
          f"{a.repeat} rounds: " + "; ".join(
              f"{r['workers']} worker{'s' if r['workers'] > 1 else ''}: {r['tasks']} tasks, "
              f"{r['loops_per_s']:.2f} loops/s, Dask overhead {r['overhead_pct']:.2f} % of a "
              f"loop, idle tail {r['tail_pct']:.2f} %" for r in (one, two))
          + f"; 2 workers / 1: {res['speedup_2_over_1_rust_study_scale']:.2f}x (rounds: "
          + ", ".join(f"{r[1]['loops_per_s'] / r[0]['loops_per_s']:.2f}x"
                      for r in dask["study_scale_rounds"]) + ")")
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
    res["ended_utc"] = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(res, indent=1) + "\n")
    measured = [m for r in dask["rounds"] + dask["study_scale_rounds"] for m in r]
    return 0 if all(math.isfinite(m["wall_s"]) for m in measured) else 1


if __name__ == "__main__":
    raise SystemExit(main())
