"""The Dask side of a study: batches of runs as tasks, results written as they come, resume.

Every finished task is written at once to DIR/parts/ as its own Parquet file (written to a
temporary name, then renamed), so an interrupted study loses at most the tasks in flight. A
resumed study reads the parts, runs only the missing pairs and assembles the table; a pair is in
exactly one part, so nothing is lost or counted twice. Columns that depend on the machine (cost,
worker) go to DIR/cost.csv, so the results table itself is bit-identical for any cluster. A study
holds DIR/.lock (lock.py) while it runs, and writes study.json only once its cluster answers.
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

from . import rust_loop
from .configs import PLANT
from .fmus import ref_for
from .lock import StudyLock
from .progress import Progress
from .spec import SpecError, StudySpec
from .tasks import METRICS, failed_row, run_pairs

PACKAGE = Path(__file__).resolve().parent
#: A suspect pair is recorded as crashed when its worker died each time it ran alone.
ALONE_TRIES = 2


def rows_frame(spec: StudySpec, rows: list[dict]) -> pd.DataFrame:
    """Worker rows plus what the study knows of each run: seed, level, the sampled values."""
    names = spec.varied_names()
    full, samples = [], {}
    for r in rows:
        if r["run"] not in samples:  # once per run, not per loop: the client's share of the cores
            samples[r["run"]] = spec.sample(r["run"])
        plant, ctrl = samples[r["run"]]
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


#: Columns every part holds whatever the spec (the sampled values p_*, c_* vary with it).
PART_COLUMNS = ("run", "config", *METRICS, "cost_s", "worker_pid")


def _part_problem(spec: StudySpec, df: pd.DataFrame) -> str | None:
    missing = [c for c in PART_COLUMNS if c not in df.columns]
    if missing:
        return f"no column {', '.join(missing[:3])}"
    if not len(df):
        return "no rows"
    if not pd.api.types.is_integer_dtype(df["run"]):
        return f"run is {df['run'].dtype}, not integers"
    bad = df[(df["run"] < 0) | (df["run"] >= spec.runs) | ~df["config"].isin(spec.configs)]
    if len(bad):
        r = bad.iloc[0]
        return f"run {r['run']} {r['config']} is not a pair of this study"
    if df.duplicated(["run", "config"]).any():
        return "a pair twice"
    return None


def scan_parts(spec: StudySpec, out: Path) -> tuple[list[tuple[Path, pd.DataFrame]],
                                                     list[tuple[Path, str]]]:
    """The readable parts of DIR/parts and the others with what is wrong with them. Refuses two
    parts that hold the same pair (which of them is right cannot be told)."""
    good, bad, seen = [], [], {}
    for p in sorted((out / "parts").glob("*.parquet")):
        try:
            df = pd.read_parquet(p)
        except Exception as e:  # noqa: BLE001 - any unreadable file is reported by name
            bad.append((p, f"not a readable Parquet file: {type(e).__name__}"))
            continue
        problem = _part_problem(spec, df)
        if problem:
            bad.append((p, problem))
            continue
        for pair in zip(df["run"].tolist(), df["config"].tolist()):
            if pair in seen:
                raise SpecError(f"{seen[pair]} and {p} both hold run {pair[0]} {pair[1]}: "
                                "remove the one that does not belong to this study")
            seen[pair] = p
        good.append((p, df))
    return good, bad


def read_parts(spec: StudySpec, out: Path) -> pd.DataFrame | None:
    """The rows of every readable part; a damaged one is named on stderr and left out."""
    good, bad = scan_parts(spec, out)
    for p, why in bad:
        print(f"warning: {p} left out: {why}", file=sys.stderr, flush=True)
    if not good:
        return None
    return pd.concat([df for _, df in good], ignore_index=True)


def assemble(spec: StudySpec, out: Path) -> pd.DataFrame:
    """DIR/results.parquet and .csv, one row per (run, config), sorted by run then config;
    DIR/cost.csv with the per-run cost."""
    df = read_parts(spec, out)
    if df is None:
        raise SpecError(f"{out}/parts holds no results")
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


def meta_text(meta: dict) -> str:
    """study.json's text; never NaN or infinity (the spec's numbers are checked finite)."""
    try:
        return json.dumps(meta, indent=1, allow_nan=False) + "\n"
    except ValueError as e:
        raise SpecError(f"study.json would hold a non-finite number ({e}): {meta['spec']}") from None


def load_meta(out: Path) -> dict:
    """DIR/study.json, refused by name when missing or damaged."""
    f = out / "study.json"
    try:
        meta = json.loads(f.read_text())
        StudySpec(**meta["spec"])
        if not isinstance(meta["fmus"], dict):
            raise TypeError("fmus is not a table")
    except FileNotFoundError:
        raise SpecError(f"{f} is missing: {out} holds no study") from None
    except (OSError, ValueError, TypeError, KeyError) as e:
        raise SpecError(f"{f} is unreadable ({type(e).__name__}: {e}); it defines the study, "
                        "so the study cannot go on from it") from None
    return meta


def prepare_out(spec: StudySpec, meta: dict, out: Path, resume: bool) -> set[tuple[int, str]]:
    """Check DIR (the caller holds its lock): refuse another study's directory, and on --resume
    settings that differ; move damaged parts aside (their pairs run again). Writes nothing else;
    returns the (run, config) pairs already done."""
    f = out / "study.json"
    has_parts = any((out / "parts").glob("*.parquet"))
    if f.exists():
        old = load_meta(out)
        if not resume:
            raise SpecError(f"--out {out}: holds a study already (use --resume, or another --out)")
        if old != meta:
            diff = [k for k in set(old["spec"]) | set(meta["spec"])
                    if old["spec"].get(k) != meta["spec"].get(k)]
            if old["fmus"] != meta["fmus"]:
                diff.append("the FMUs (rebuilt since)")
            raise SpecError(f"--resume: {out} was started with different settings: {', '.join(diff)}")
    elif has_parts:
        raise SpecError(f"{'--resume' if resume else '--out'} {out}: holds parts/ but no study.json "
                        "(which study they belong to cannot be told)")
    if not resume:
        return set()
    good, bad = scan_parts(spec, out)
    for p, why in bad:
        aside = p.with_name(p.name + ".corrupt")
        os.replace(p, aside)
        print(f"warning: {p} is damaged ({why}): moved to {aside.name}; its pairs run again",
              file=sys.stderr, flush=True)
    return {pair for _, df in good for pair in zip(df["run"].tolist(), df["config"].tolist())}


def _connect(scheduler: str, timeout: float):
    """A Client of the scheduler at `scheduler`, or a SpecError within about `timeout` s. The
    probe bounds the comm handshake, which distributed's connect timeout leaves unbounded (a
    server that accepts and never answers would hold the client for ever)."""
    import asyncio

    from dask.distributed import Client
    from distributed.comm import connect

    async def probe():
        comm = await asyncio.wait_for(connect(scheduler, timeout=timeout), timeout)
        await comm.close()

    def fail(e: BaseException) -> SpecError:
        timed_out = isinstance(e, (asyncio.TimeoutError, TimeoutError)) or "Timed out" in str(e)
        first = str(e).splitlines()[0] if str(e) else ""
        what = "" if timed_out else f" ({type(e).__name__}: {first})"
        return SpecError(f"--scheduler {scheduler}: no Dask scheduler answered within {timeout:g} s"
                         f"{what}; nothing was written to --out")

    try:
        asyncio.run(probe())
    except Exception as e:  # noqa: BLE001 - any failure is the one line
        raise fail(e) from None
    try:
        return Client(scheduler, timeout=timeout)
    except Exception as e:  # noqa: BLE001
        raise fail(e) from None


def _client(workers: int, scheduler: str | None, timeout: float = 10.0):
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return _connect(scheduler, timeout), None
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


def _make_dir(out: Path) -> list[Path]:
    """Create DIR and its missing parents; returns the ones created, deepest first."""
    if out.exists() and not out.is_dir():
        raise SpecError(f"--out {out}: is a file, not a directory")
    created = [p for p in (out, *out.parents) if not p.exists()]
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SpecError(f"--out {out}: cannot create the directory: {e.strerror or e}") from None
    return created


#: A default task holds at most this many runs (a loop of a study is 10 to 60 ms: 0.6 to 4 s).
MAX_BATCH_RUNS = 16


def plan_batches(todo: list, pairs_per_run: int, workers: int, batch: int | None = None) -> list:
    """`todo` (the pairs still to run, in order) cut into tasks. With `batch`: that many runs'
    pairs each. Without (the default): each task takes about 1/(4 x workers) of what is left, 1 to
    MAX_BATCH_RUNS runs, so a task's Dask overhead is shared by many loops while the tasks shrink
    towards the end, where one worker would otherwise wait for another's long last task."""
    out, i = [], 0
    while i < len(todo):
        if batch is None:
            left = (len(todo) - i) / pairs_per_run
            runs = max(1, min(MAX_BATCH_RUNS, math.ceil(left / (4 * max(workers, 1)))))
        else:
            runs = batch
        out.append(todo[i:i + runs * pairs_per_run])
        i += runs * pairs_per_run
    return out


def run_study(spec: StudySpec, out: Path, fmu_dir: Path, workers: int = 2,
              scheduler: str | None = None, resume: bool = False, batch: int | None = None,
              upload: bool | None = None, trace_runs: tuple[int, ...] = (),
              progress: bool = True, scheduler_timeout: float = 10.0) -> pd.DataFrame:
    """Run (or with resume, continue) the study into `out`, holding out/.lock throughout. Nothing
    is written to `out` but the lock until the cluster answers; directories this call created
    are removed again if the study ends before writing anything into them."""
    spec.validate()  # before anything starts
    rust_loop.require()
    if batch is not None and batch < 1:
        raise SpecError(f"--batch: {batch}: at least one run per task")
    needed = [PLANT] + sorted({c.split("-")[0] for c in spec.configs})
    names = {"fl": "FeedbackLinearization", "af": "AdaptiveFuzzy"}
    refs = {}
    for model_id in [PLANT] + [names[n] for n in needed[1:]]:
        path = fmu_dir / f"{model_id}.fmu"
        if not path.is_file():
            raise SpecError(f"{path} is missing (cargo run --release -p fmu-pack)")
        refs[model_id] = ref_for(path)
    meta = _spec_file(spec, refs)
    text = meta_text(meta)
    created = _make_dir(out)
    try:
        with StudyLock(out):
            return _run_locked(spec, out, refs, meta, text, workers, scheduler, resume, batch,
                               upload, trace_runs, progress, scheduler_timeout)
    finally:
        for d in created:  # only those left empty
            try:
                d.rmdir()
            except OSError:
                break


def _run_locked(spec, out, refs, meta, text, workers, scheduler, resume, batch, upload,
                trace_runs, progress, scheduler_timeout) -> pd.DataFrame:
    done = prepare_out(spec, meta, out, resume)
    todo = [(r, c) for r in range(spec.runs) for c in spec.configs if (r, c) not in done]
    if not todo:
        return assemble(spec, out)
    batches = plan_batches(todo, len(spec.configs), workers, batch)

    client, cluster = _client(workers, scheduler, scheduler_timeout)
    upload = bool(scheduler) if upload is None else upload
    try:
        (out / "parts").mkdir(exist_ok=True)
        (out / "study.json").write_text(text)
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
