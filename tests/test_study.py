"""The Dask robustness study (study/, scripts/run-study.sh): a 16-run study on a LocalCluster is
bit-identical with 1 and 2 workers, each row equals a single run of its sample made outside the
study, a killed worker and an interrupted study lose and duplicate nothing after --resume, an FMU
crash is recorded as a row, and bad input is refused before anything starts."""

from __future__ import annotations

import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import FMU_DIR, REPO_ROOT, fmu_path

sys.path.insert(0, str(REPO_ROOT))
from study.closed_loop import run_one  # noqa: E402
from study.configs import CONFIGS  # noqa: E402
from study.fmus import ref_for  # noqa: E402
from study.spec import SpecError, StudySpec  # noqa: E402
from study.tasks import METRICS  # noqa: E402

# A short horizon keeps the test study quick; the levels and the disturbance make the runs differ
# (and make some fall on the printed model).
STUDY = ["--runs", "16", "--seed", "7", "--stop", "1.0", "--levels", "10,30",
         "--vary", "d_amplitude=uniform:0,20", "xi=uniform:0.1,0.5", "--no-progress"]


def cli(*args, env=None, **kw) -> subprocess.CompletedProcess:
    e = dict(os.environ, PYTHONPATH=str(REPO_ROOT), **(env or {}))
    return subprocess.run([sys.executable, "-m", "study", *args], cwd=REPO_ROOT, env=e,
                          capture_output=True, text=True, **kw)


def start(*args, env=None) -> subprocess.Popen:
    e = dict(os.environ, PYTHONPATH=str(REPO_ROOT), **(env or {}))
    return subprocess.Popen([sys.executable, "-m", "study", *args], cwd=REPO_ROOT, env=e,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The test study run once with 1 worker and once with 2."""
    for m in ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy"):
        fmu_path(m)
    out = {}
    for w in (1, 2):
        d = tmp_path_factory.mktemp(f"study{w}")
        res = cli(*STUDY, "--workers", str(w), "--out", str(d))
        assert res.returncode == 0, res.stderr[-3000:]
        out[w] = d
    return out


def test_run_seeds_are_the_spawned_children_of_the_study_seed():
    children = np.random.SeedSequence(7).spawn(16)
    for i in (0, 5, 15):
        a = children[i].spawn(2)[0].generate_state(4)
        b = np.random.SeedSequence(7, spawn_key=(i, 0)).generate_state(4)
        assert np.array_equal(a, b)


def test_table_is_bit_identical_for_one_and_two_workers(reference):
    one, two = reference[1], reference[2]
    csv1, csv2 = (one / "results.csv").read_bytes(), (two / "results.csv").read_bytes()
    assert csv1 == csv2
    assert (one / "results.parquet").read_bytes() == (two / "results.parquet").read_bytes()
    df = pd.read_parquet(two / "results.parquet")
    assert len(df) == 16 * 4 and not df.duplicated(["run", "config"]).any()
    assert df["run"].tolist() == sorted(df["run"].tolist())
    # the two workers both ran pairs, and the runs really differ
    cost = pd.read_csv(two / "cost.csv")
    assert cost["worker_pid"].nunique() == 2
    assert df["p_M"].nunique() == 16 and set(df["level"]) == {10.0, 30.0}
    print(f"16 runs x 4 loops: {int(df['success'].sum())} successes, outcomes "
          f"{df['outcome'].value_counts().to_dict()}, mean cost {cost['cost_s'].mean() * 1e3:.1f} ms")


def test_each_row_equals_a_single_run_outside_the_study(reference):
    df = pd.read_parquet(reference[2] / "results.parquet")
    refs = {m: ref_for(FMU_DIR / f"{m}.fmu") for m in ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")}
    params = [c for c in df.columns if c.startswith("p_")]
    for _, row in df.iterrows():
        plant = {c[2:]: float(row[c]) for c in params}
        mine, _, _ = run_one(row["config"], plant, {}, refs, stop=1.0)
        for k in METRICS:
            a, b = mine[k], row[k]
            assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), (row["run"], row["config"], k, a, b)
    # and the command re-runs one row alone from the study's directory
    res = cli("--out", str(reference[2]), "--rerun", "11")
    assert res.returncode == 0, res.stdout + res.stderr
    assert res.stdout.count("equal to the row") == 4


def test_the_study_s_loops_run_again_through_both_paths_equal_its_rows(reference, tmp_path):
    res = cli("--out", str(reference[2]), "--against-fmpy", "12")
    assert res.returncode == 0, res.stdout + res.stderr
    assert "12 loops of" in res.stdout and "(runs 0 .. 2)" in res.stdout, res.stdout
    assert f"equal to the table's rows ({len(METRICS)} columns each)" in res.stdout, res.stdout
    rates = {p: float(x) for p, x in re.findall(r"(rust|fmpy) +[\d.]+ s, +([\d.]+) loops per second",
                                              res.stdout)}
    ratio = float(re.search(r"rust / fmpy: ([\d.]+)x", res.stdout).group(1))
    assert rates["rust"] > rates["fmpy"] > 0 and abs(ratio - rates["rust"] / rates["fmpy"]) < 0.01
    assert "loops per second per worker" in res.stdout, res.stdout
    # one value of the table changed: both paths name it, exit code 1
    d = tmp_path / "altered"
    d.mkdir()
    for f in ("study.json", "cost.csv"):
        (d / f).write_bytes((reference[2] / f).read_bytes())
    df = pd.read_parquet(reference[2] / "results.parquet")
    df.loc[1, "max_abs_beta"] = df.loc[1, "max_abs_beta"] + 1e-15
    df.to_parquet(d / "results.parquet", index=False)
    res = cli("--out", str(d), "--against-fmpy", "3")
    assert res.returncode == 1, res.stdout + res.stderr
    run, config = df.loc[1, "run"], df.loc[1, "config"]
    for path in ("rust", "fmpy"):
        assert f"run {run} {config} ({path}): max_abs_beta" in res.stdout, res.stdout
    assert "2 results differ" in res.stdout, res.stdout


def _wait_for_parts(d: Path, n: int, proc, timeout=120.0):
    t0 = time.monotonic()
    while len(list((d / "parts").glob("*.parquet"))) < n:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - t0 < timeout, "the study wrote no parts"
        time.sleep(0.05)


def test_killed_worker_then_interrupted_study_resumes_complete(reference, tmp_path):
    d = tmp_path / "killed"
    args = [*STUDY, "--workers", "2", "--batch", "1", "--out", str(d)]
    proc = start(*args)
    _wait_for_parts(d, 2, proc)
    # kill a worker process that has run tasks: Dask reschedules its task elsewhere
    pids = pd.concat([pd.read_parquet(p) for p in (d / "parts").glob("*.parquet")])["worker_pid"].unique()
    os.kill(int(pids[0]), signal.SIGKILL)
    _wait_for_parts(d, 6, proc)
    # then kill the whole study (client, scheduler, workers) mid-way
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = len(list((d / "parts").glob("*.parquet")))
    assert not (d / "results.parquet").exists() and done < 16
    res = cli(*args, "--resume")
    assert res.returncode == 0, res.stderr[-3000:]
    rows_done = sum(len(pd.read_parquet(p)) for p in (d / "parts").glob("*.parquet"))
    assert f"resuming: {done * 4} rows done, {64 - done * 4} to run" in res.stderr
    assert f"warning: took over the stale lock {d / '.lock'}" in res.stderr  # the killed client's
    assert rows_done == 64
    assert (d / "results.csv").read_bytes() == (reference[1] / "results.csv").read_bytes()
    print(f"killed worker {pids[0]}, then the study after {done} of 16 runs; resumed to 64 rows")


def test_fmu_crash_in_a_worker_is_recorded_not_dropped(tmp_path):
    d = tmp_path / "crash"
    res = cli("--runs", "4", "--stop", "0.2", "--workers", "2", "--no-progress", "--out", str(d),
              env={"STUDY_CRASH_RUN": "2:af-printed"})
    assert res.returncode == 0, res.stderr[-3000:]
    df = pd.read_parquet(d / "results.parquet")
    assert len(df) == 16
    crashed = df[df["outcome"] == "crashed"]
    assert crashed[["run", "config"]].values.tolist() == [[2, "af-printed"]]
    assert (df.drop(crashed.index)["outcome"] == "ok").all()


@pytest.mark.parametrize("args,needle", [
    (["--vary", "Mass=uniform:10%"], "Mass: not a parameter"),
    (["--vary", "m_s=uniform:-30,20"], "m_s = uniform:-30,20 (range -30 .. 20): a mass must be > 0"),
    (["--vary", "R_a=list:0,1.6"], "R_a = list:0,1.6 (range 0 .. 1.6): R_a must be > 0"),
    (["--vary", "r=uniform:0.1,0.3"], "r, R: the consistent model needs r < R"),
    (["--vary", "L=uniform:abc%"], "L: 'abc' is not a number"),
    (["--vary", "I_Bx=normal:0.2"], "I_Bx = drawn"),
    (["--levels", "10,x"], "--levels: 'x' is not a number"),
    (["--levels", "120"], "--levels: 120.0%"),
])
def test_bad_input_is_refused_before_anything_starts(tmp_path, args, needle):
    d = tmp_path / "bad"
    t0 = time.monotonic()
    res = cli("--runs", "50", "--out", str(d), *args)
    assert res.returncode == 2, res.stdout + res.stderr
    assert needle in res.stderr, res.stderr
    assert not d.exists()  # nothing written, no cluster started
    assert "distributed" not in res.stderr
    print(f"{' '.join(args)}: refused in {time.monotonic() - t0:.2f} s: {res.stderr.strip()}")


def test_r_ge_R_is_only_refused_when_the_consistent_model_runs():
    nominal = {"r": 0.015, "R": 0.25, "fall_angle": math.pi / 2}
    spec = StudySpec(runs=4, seed=0, configs=["fl-printed"], nominal=nominal, vary={"r": "uniform:0.1,0.3"})
    spec.validate()
    spec.configs = ["fl-printed", "af-consistent"]
    with pytest.raises(SpecError, match="r < R"):
        spec.validate()
    assert set(CONFIGS) == {"fl-printed", "fl-consistent", "af-printed", "af-consistent"}


def test_a_study_s_tasks_shrink_towards_the_end_and_hold_every_pair_once():
    from study.engine import MAX_BATCH_RUNS, plan_batches

    for runs, workers in ((3000, 2), (48, 1), (48, 2), (7, 3), (1, 1)):
        todo = [(r, c) for r in range(runs) for c in "abcd"]
        tasks = plan_batches(todo, 4, workers)
        assert [p for t in tasks for p in t] == todo, (runs, workers)
        sizes = [len(t) // 4 for t in tasks]
        assert all(len(t) % 4 == 0 for t in tasks)
        assert sizes == sorted(sizes, reverse=True), sizes
        assert max(sizes) <= MAX_BATCH_RUNS and sizes[-1] == 1, sizes
    # 3000 robots on two workers: the long tasks of 16 runs first, about 200 tasks in all
    sizes = [len(t) // 4 for t in plan_batches([(r, c) for r in range(3000) for c in "abcd"], 4, 2)]
    assert sizes[:150] == [16] * 150 and len(sizes) < 220, (sizes[:5], len(sizes))
    # --batch N: N runs a task, the last what is left
    assert [len(t) for t in plan_batches(list(range(10)), 2, 2, batch=2)] == [4, 4, 2]
