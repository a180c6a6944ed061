"""The Dask side of a study: batches of runs as tasks, results written as they come, resume.

Every finished task is written at once to DIR/parts/ as its own Parquet file (written to a
temporary name, then renamed), so an interrupted study loses at most the tasks in flight. A
resumed study reads the parts, runs only the missing pairs and assembles the table; a pair is in
exactly one part, so nothing is lost or counted twice. Columns that depend on the machine (cost,
worker) go to DIR/cost.csv, so the results table itself is bit-identical for any cluster.
"""

from __future__ import annotations

import json
import logging
import math
import os
import sys
import tempfile
import threading
import time
import zipfile
from pathlib import Path

import pandas as pd

from .configs import PLANT
from .fmus import ref_for
from .progress import Progress
from .spec import SpecError, StudySpec
from .tasks import failed_row, run_pairs

PACKAGE = Path(__file__).resolve().parent
#: A suspect pair is recorded as crashed when its worker died each time it ran alone.
ALONE_TRIES = 2


def rows_frame(spec: StudySpec, rows: list[dict]) -> pd.DataFrame:
    """Worker rows plus what the study knows of each run: seed, level, the sampled values."""
    names = spec.varied_names()
    full = []
    for r in rows:
        plant, ctrl = spec.sample(r["run"])
        level = spec.level_of(r["run"])
        extra = {"seed": spec.seed, "level": math.nan if level is None else float(level)}
        extra |= {f"p_{n}": plant[n] for n in names}
        if spec.controller != "nominal":
            extra |= {f"c_{n}": ctrl[n] for n in names}
        full.append({"run": r["run"], "config": r["config"], **extra,
                     **{k: v for k, v in r.items() if k not in ("run", "config")}})
    return pd.DataFrame(full)


def _write_atomic(df: pd.DataFrame, path: Path) -> None:
    tmp = path.with_suffix(".tmp")
    df.to_parquet(tmp, index=False)
    os.replace(tmp, path)


def read_parts(out: Path) -> pd.DataFrame | None:
    parts = sorted((out / "parts").glob("*.parquet"))
    if not parts:
        return None
    return pd.concat([pd.read_parquet(p) for p in parts], ignore_index=True)


def assemble(spec: StudySpec, out: Path) -> pd.DataFrame:
    """DIR/results.parquet and .csv, one row per (run, config), sorted by run then config;
    DIR/cost.csv with the per-run cost."""
    df = read_parts(out)
    if df is None:
        raise RuntimeError(f"{out}/parts holds no results")
    dup = df.duplicated(["run", "config"])
    if dup.any():
        raise RuntimeError(f"duplicate rows for {df[dup][['run', 'config']].values.tolist()[:5]}")
    order = {c: i for i, c in enumerate(spec.configs)}
    df = df.assign(_o=df["config"].map(order)).sort_values(["run", "_o"]).drop(columns="_o")
    df = df.reset_index(drop=True)
    df[["run", "config", "cost_s", "worker_pid"]].to_csv(out / "cost.csv", index=False)
    results = df.drop(columns=["cost_s", "worker_pid"])
    _write_atomic(results, out / "results.parquet")
    results.to_csv(out / "results.csv.tmp", index=False)
    os.replace(out / "results.csv.tmp", out / "results.csv")
    return results


def _spec_file(spec: StudySpec, refs) -> dict:
    return {"spec": spec.to_json(), "fmus": {k: r.sha256 for k, r in refs.items()}}


def prepare_out(spec: StudySpec, refs, out: Path, resume: bool) -> set[tuple[int, str]]:
    """Create DIR (or check it on --resume); returns the (run, config) pairs already done."""
    meta = _spec_file(spec, refs)
    f = out / "study.json"
    if f.exists():
        old = json.loads(f.read_text())
        if not resume:
            raise SpecError(f"--out {out}: holds a study already (use --resume, or another --out)")
        if old != meta:
            diff = [k for k in set(old["spec"]) | set(meta["spec"])
                    if old["spec"].get(k) != meta["spec"].get(k)]
            if old["fmus"] != meta["fmus"]:
                diff.append("the FMUs (rebuilt since)")
            raise SpecError(f"--resume: {out} was started with different settings: {', '.join(diff)}")
    elif resume and (out / "parts").exists():
        raise SpecError(f"--resume: {out}/study.json is missing")
    out.mkdir(parents=True, exist_ok=True)
    (out / "parts").mkdir(exist_ok=True)
    f.write_text(json.dumps(meta, indent=1) + "\n")
    df = read_parts(out)
    return set() if df is None else set(zip(df["run"].tolist(), df["config"].tolist()))


def _client(workers: int, scheduler: str | None):
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    # A task whose worker dies is given up at once (KilledWorker): the client re-runs its
    # pairs itself (see _drive), so a crashing pair costs three worker deaths.
    dask.config.set({"distributed.scheduler.allowed-failures": 0})
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None, scheduler_kwargs={"dashboard": False}, silence_logs=int(os.environ.get("STUDY_LOG_LEVEL", logging.ERROR)))
    return Client(cluster), cluster


def _package_zip() -> Path:
    """The study package as a zip, for client.upload_file on remote workers."""
    tmp = Path(tempfile.mkdtemp(prefix="study-pkg-")) / "study_package.zip"
    with zipfile.ZipFile(tmp, "w") as z:
        for p in sorted(PACKAGE.glob("*.py")):
            z.write(p, f"study/{p.name}")
    return tmp


def run_study(spec: StudySpec, out: Path, fmu_dir: Path, workers: int = 2,
              scheduler: str | None = None, resume: bool = False, batch: int | None = None,
              upload: bool | None = None, trace_runs: tuple[int, ...] = (),
              progress: bool = True) -> pd.DataFrame:
    spec.validate()  # before anything starts
    needed = [PLANT] + sorted({c.split("-")[0] for c in spec.configs})
    names = {"fl": "FeedbackLinearization", "af": "AdaptiveFuzzy"}
    refs = {}
    for model_id in [PLANT] + [names[n] for n in needed[1:]]:
        path = fmu_dir / f"{model_id}.fmu"
        if not path.is_file():
            raise SpecError(f"{path} is missing (cargo run --release -p fmu-pack)")
        refs[model_id] = ref_for(path)
    done = prepare_out(spec, refs, out, resume)
    todo = [(r, c) for r in range(spec.runs) for c in spec.configs if (r, c) not in done]
    if not todo:
        return assemble(spec, out)
    pairs_per_run = len(spec.configs)
    if batch is None:  # about 8 tasks per worker, at most 16 runs each
        batch = max(1, min(16, math.ceil(len(todo) / pairs_per_run / (8 * max(workers, 1)))))
    size = batch * pairs_per_run
    batches = [todo[i:i + size] for i in range(0, len(todo), size)]

    client, cluster = _client(workers, scheduler)
    upload = bool(scheduler) if upload is None else upload
    try:
        data = None
        if upload:
            client.upload_file(str(_package_zip()))
            data = client.scatter({k: Path(r.path).read_bytes() for k, r in refs.items()},
                                  broadcast=True)
            refs = {k: type(r)(r.model_id, r.sha256, None) for k, r in refs.items()}
        bar = Progress(len(todo), already=len(done), enabled=progress)
        stop = threading.Event()
        watch = threading.Thread(target=_watchdog, args=(client, cluster, workers, stop), daemon=True)
        watch.start()
        try:
            _drive(client, spec, out, batches, refs, data, set(trace_runs), bar)
        finally:
            stop.set()
        bar.close()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return assemble(spec, out)


def _watchdog(client, cluster, workers: int, stop: threading.Event, grace: float = 20.0) -> None:
    """A nanny whose worker keeps dying may give up; a LocalCluster left with no worker would
    then wait for ever. Replace the closed ones; with a remote cluster, say so."""
    empty_since = None
    while not stop.wait(2.0):
        try:
            n = len(client.scheduler_info()["workers"])
        except Exception:  # noqa: BLE001 - the client is closing
            continue
        if n:
            empty_since = None
            continue
        empty_since = empty_since or time.monotonic()
        if time.monotonic() - empty_since < grace:
            continue
        empty_since = None
        if cluster is None:
            print("warning: the cluster has had no worker for 20 s", file=sys.stderr, flush=True)
            continue
        for name, w in list(cluster.workers.items()):
            if getattr(w.status, "name", "") in ("closed", "closing", "failed", "closing_gracefully"):
                cluster.worker_spec.pop(name, None)
        print(f"warning: no worker left; starting {workers} new worker processes", file=sys.stderr, flush=True)
        cluster.scale(workers)


def _drive(client, spec, out, batches, refs, data, trace_runs, bar) -> None:
    from dask.distributed import as_completed
    from distributed.scheduler import KilledWorker

    def submit(pairs):
        samples = {r: spec.sample(r) for r, _ in pairs}
        return client.submit(run_pairs, pairs, samples, refs, data, spec.stop, spec.step,
                             spec.upright_deg, trace_runs, pure=False)

    # A worker that dies kills every task it holds, also those queued behind the one that took
    # it down: their pairs are suspects, re-run one at a time once the rest is done, when a
    # death can only be their own.
    pending = {}
    for b in batches:
        pending[submit(b)] = b
    suspects = []
    for f in as_completed(list(pending)):
        pairs = pending.pop(f)
        try:
            _write(spec, out, f.result(), bar)
        except KilledWorker:
            suspects += pairs
    for pair in suspects:
        for attempt in range(ALONE_TRIES):
            try:
                results = submit([pair]).result()
                break
            except KilledWorker as e:  # a worker lost under load can also end here: try again
                results = [({"run": pair[0], "config": pair[1],
                             **failed_row("crashed", f"the worker process died each of the "
                                          f"{ALONE_TRIES} times it ran it alone: {e}"),
                             "cost_s": math.nan, "worker_pid": -1}, None)]
        _write(spec, out, results, bar)


def _write(spec, out, results, bar) -> None:
    rows = [r for r, _ in results]
    df = rows_frame(spec, rows)
    first, last = min(r["run"] for r in rows), max(r["run"] for r in rows)
    name = f"part-{first:06d}-{last:06d}-{rows[0]['config']}-{len(rows)}"
    _write_atomic(df, out / "parts" / f"{name}.parquet")
    for row, trace in results:
        if trace is not None:
            (out / "traces").mkdir(exist_ok=True)
            pd.DataFrame(trace).to_csv(out / "traces" / f"run-{row['run']:06d}-{row['config']}.csv",
                                       index=False)
    bar.update(len(rows))
