"""The study's command line refuses what it cannot run, in one line, before anything starts: every
number of every option, an --out that is a file, an unreachable --scheduler (in bounded time,
leaving nothing behind); one study at a time holds --out (DIR/.lock, released on every exit, a
stale one taken over); a damaged part is moved aside and redone on --resume. Tiny studies (2 runs
of one loop, 0.05 s) keep it quick."""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from conftest import REPO_ROOT, fmu_path

sys.path.insert(0, str(REPO_ROOT))
from study.spec import SpecError, StudySpec  # noqa: E402

TINY = ["--runs", "2", "--configs", "fl-printed", "--stop", "0.05", "--workers", "1",
        "--no-progress"]


def _env() -> dict:
    return dict(os.environ, PYTHONPATH=str(REPO_ROOT))


def cli(*args, timeout=120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "study", *args], cwd=REPO_ROOT, env=_env(),
                          capture_output=True, text=True, timeout=timeout)


def start(*args) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "study", *args], cwd=REPO_ROOT, env=_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def one_line(res) -> str:
    """The command's stderr, which must be exactly one line and no traceback."""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr[-3000:]
    return lines[0]


def dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


# --------------------------------------------------------------------------------------------
# Bad values: all the commands run at once (each is a fresh interpreter), checked one by one.

REFUSED = {
    "step-nan": (["--step", "nan"], "argument --step: 'nan': must be a finite number > 0 (in seconds)"),
    "stop-nan": (["--stop", "nan"], "argument --stop: 'nan': must be a finite number > 0 (in seconds)"),
    "stop-inf": (["--stop", "inf"], "argument --stop: 'inf': must be a finite number > 0"),
    "upright-nan": (["--upright-deg", "nan"],
                    "argument --upright-deg: 'nan': must be a finite number > 0 (in degrees)"),
    "upright-neg": (["--upright-deg", "-1"], "argument --upright-deg: '-1': must be a finite number > 0"),
    "batch-0": (["--batch", "0"], "argument --batch: '0': must be an integer >= 1"),
    "batch-neg": (["--batch", "-1"], "argument --batch: '-1': must be an integer >= 1"),
    "traces-x": (["--traces", "x"],
                 "argument --traces: 'x' is not a run index (comma-separated integers >= 0)"),
    "traces-beyond": (["--traces", "0,7"], "--traces 7: no such run (--runs 2: runs 0 .. 1)"),
    "seed-neg": (["--seed", "-1"], "argument --seed: '-1': must be an integer >= 0"),
    "runs-float": (["--runs", "2.5"], "argument --runs: '2.5' is not an integer >= 1"),
    "steps": (["--step", "1e-9"], "50000000 communication steps a run, at most 1000000"),
    "configs-twice": (["--configs", "fl-printed,fl-printed"], "--configs: fl-printed given twice"),
    "vary-twice": (["--vary", "M=1", "M=2"], "--vary M=2: M is given twice"),
    "scheduler": (["--scheduler", "node1"],
                  "argument --scheduler: 'node1' is not a scheduler address (tcp://HOST:PORT)"),
    "scheduler-port": (["--scheduler", "tcp://node1:99999"], "the port must be in 1 .. 65535"),
    "scheduler-timeout": (["--scheduler-timeout", "nan"],
                          "argument --scheduler-timeout: 'nan': must be a finite number > 0"),
    "rerun-neg": (["--rerun", "-1"], "argument --rerun: '-1': must be an integer >= 0"),
    "against-0": (["--against-fmpy", "0"], "argument --against-fmpy: '0': must be an integer >= 1"),
    "against-x": (["--against-fmpy", "x"], "argument --against-fmpy: 'x' is not an integer >= 1"),
}


# --------------------------------------------------------------------------------------------
# An unreachable scheduler: a closed port, and a server that accepts and never answers

def _closed_port() -> int:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.fixture(scope="module")
def silent_server():
    """A TCP server that accepts connections and never says anything."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(8)
    s.settimeout(0.2)
    stop, conns = threading.Event(), []

    def serve():
        while not stop.is_set():
            try:
                conns.append(s.accept()[0])
            except OSError:
                pass

    t = threading.Thread(target=serve, daemon=True)
    t.start()
    yield s.getsockname()[1]
    stop.set()
    t.join()
    for c in conns:
        c.close()
    s.close()



@pytest.fixture(scope="module")
def refused(tmp_path_factory, silent_server):
    for m in ("UnicyclePlant", "FeedbackLinearization"):
        fmu_path(m)
    root = tmp_path_factory.mktemp("refused")
    afile = root / "a-file"
    afile.write_text("the user's\n")
    cases = {k: (TINY + args + ["--out", str(root / k)], needle) for k, (args, needle) in REFUSED.items()}
    cases["out-file"] = (TINY + ["--out", str(afile)], f"--out {afile}: is a file, not a directory")
    cases["out-under-file"] = (TINY + ["--out", str(afile / "sub")],
                               f"--out {afile / 'sub'}: cannot create the directory: Not a directory")
    cases["collect-nothing"] = (["--collect", "--out", str(root / "none")],
                                f"{root / 'none' / 'study.json'} is missing: {root / 'none'} holds no study")
    cases["rerun-nothing"] = (["--rerun", "0", "--out", str(root / "none")], "study.json is missing")
    cases["against-nothing"] = (["--against-fmpy", "4", "--out", str(root / "none")],
                                "study.json is missing")
    # an unreachable scheduler, into a new and into an existing empty --out
    for port, name in ((_closed_port(), "closed"), (silent_server, "silent")):
        address = f"tcp://127.0.0.1:{port}"
        (root / f"empty-{name}").mkdir()
        for kind, out in (("new", root / name / "study"), ("empty", root / f"empty-{name}")):
            cases[f"scheduler-{name}-{kind}"] = (
                TINY + ["--scheduler", address, "--scheduler-timeout", "2", "--out", str(out)],
                f"error: --scheduler {address}: no Dask scheduler answered within 2 s; nothing "
                "was written to --out")
    t0 = time.monotonic()
    procs = {k: start(*args) for k, (args, _) in cases.items()}
    took = {}
    while len(took) < len(procs) and time.monotonic() - t0 < 300:
        took |= {k: time.monotonic() - t0 for k, p in procs.items()
                 if k not in took and p.poll() is not None}
        time.sleep(0.05)
    done = {}
    for k, p in procs.items():
        if k not in took:  # a command that hangs (a scheduler that never answers)
            p.kill()
        out, err = p.communicate()
        done[k] = (subprocess.CompletedProcess(p.args, p.returncode, out, err), cases[k][1],
                   took.get(k, math.inf))
    print(f"{len(cases)} refused commands, run concurrently, in {time.monotonic() - t0:.1f} s")
    return root, afile, done


SCHEDULER = [f"scheduler-{n}-{o}" for n in ("closed", "silent") for o in ("new", "empty")]


@pytest.mark.parametrize("case", list(REFUSED) + ["out-file", "out-under-file", "collect-nothing",
                                                  "rerun-nothing", "against-nothing"] + SCHEDULER)
def test_bad_value_is_refused_in_one_line_before_anything_starts(refused, case):
    root, afile, done = refused
    res, needle, took = done[case]
    # 2 s of scheduler timeout, the rest is starting an interpreter among 25 others
    assert took < 60, f"{case}: still running after {took:.0f} s"
    assert res.returncode == 2, (res.returncode, res.stderr[-3000:])
    line = one_line(res)
    assert line.startswith("error: ") and needle in line, line
    # nothing written: no --out created, the existing one left empty, a plain retry starts afresh
    assert not (root / case).exists() and not (root / "none").exists()
    assert not (root / "closed").exists() and not (root / "silent").exists()
    assert list((root / "empty-closed").iterdir()) == list((root / "empty-silent").iterdir()) == []
    assert afile.read_text() == "the user's\n"
    print(f"{case}: {line} ({took:.1f} s)")


def test_the_spec_refuses_non_finite_numbers_and_study_json_never_holds_nan():
    nominal = {"r": 0.015, "R": 0.25, "fall_angle": math.pi / 2}
    for field, value, needle in (("step", math.nan, "--step: nan"), ("stop", math.nan, "--stop: nan"),
                                 ("upright_deg", math.nan, "--upright-deg: nan"),
                                 ("upright_deg", -1.0, "--upright-deg: -1.0"),
                                 ("stop", math.inf, "--stop: inf"), ("seed", -1, "--seed: -1")):
        spec = StudySpec(**{"runs": 2, "seed": 0, "configs": ["fl-printed"], "nominal": nominal,
                            field: value})
        with pytest.raises(SpecError, match=needle.replace(".", r"\.")):
            spec.validate()
    from study.engine import meta_text  # the guard, should a NaN get past the checks

    spec = StudySpec(runs=2, seed=0, configs=["fl-printed"], nominal=nominal, step=math.nan)
    with pytest.raises(SpecError, match="non-finite"):
        meta_text({"spec": spec.to_json(), "fmus": {}})


# --------------------------------------------------------------------------------------------
# One finished tiny study, started over a stale lock; the tests below work on copies of it.

@pytest.fixture(scope="module")
def base(tmp_path_factory):
    d = tmp_path_factory.mktemp("base") / "study"
    d.mkdir()
    stale = {"pid": dead_pid(), "host": socket.gethostname(), "started": "earlier",
             "command": "a study killed with SIGKILL"}
    (d / ".lock").write_text(json.dumps(stale) + "\n")
    res = cli(*TINY, "--batch", "1", "--out", str(d))
    assert res.returncode == 0, res.stderr[-3000:]
    return d, res, stale


def test_a_stale_lock_of_a_dead_process_is_taken_over_and_the_lock_released(base):
    d, res, stale = base
    assert (f"warning: took over the stale lock {d / '.lock'}: pid {stale['pid']} on host "
            f"{stale['host']}") in res.stderr
    assert f"pid {stale['pid']} no longer runs on this host" in res.stderr
    assert not (d / ".lock").exists()
    assert len(pd.read_parquet(d / "results.parquet")) == 2
    # study.json is strict JSON (no NaN, no Infinity)
    json.loads((d / "study.json").read_text(), parse_constant=lambda c: pytest.fail(c))


def test_lock_refusals_name_the_holder_and_how_to_remove_it(tmp_path, capsys):
    from study.lock import StudyLock

    lock = tmp_path / ".lock"
    cases = [
        ({"pid": os.getpid(), "host": socket.gethostname(), "started": "now", "command": "c"},
         f"another study holds {lock} (pid {os.getpid()} on host {socket.gethostname()}, "
         f"started now: c); if it no longer runs, remove {lock}"),
        ({"pid": dead_pid(), "host": "elsewhere", "started": "now", "command": "c"},
         "another study holds"),  # another host: its pid cannot be checked from here
    ]
    for holder, needle in cases:
        lock.write_text(json.dumps(holder))
        with pytest.raises(SpecError) as e:
            StudyLock(tmp_path).acquire()
        assert needle in str(e.value), str(e.value)
        assert json.loads(lock.read_text()) == holder  # left alone
    lock.write_text("garbage")
    with pytest.raises(SpecError, match=f"which is not a study's lock .*remove {lock}"):
        StudyLock(tmp_path).acquire()
    # a live pid that is another process than the one that wrote the lock (pid reused)
    lock.write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname(),
                                "identity": "other-boot:1", "started": "then", "command": "c"}))
    with StudyLock(tmp_path) as mine:
        assert json.loads(lock.read_text())["pid"] == os.getpid() and mine.text
    assert "the host has rebooted since" in capsys.readouterr().err
    assert not lock.exists()


def _contend(out: str, barrier, results) -> None:
    from study.lock import StudyLock

    barrier.wait()
    try:
        StudyLock(Path(out)).acquire()
        results.put("won")
        time.sleep(1.0)
    except SpecError as e:
        results.put(str(e))


def test_the_lock_is_atomic_one_of_eight_simultaneous_studies_takes_it(tmp_path):
    ctx = multiprocessing.get_context("fork")
    barrier, results = ctx.Barrier(8), ctx.Queue()
    # with a stale lock in place, all eight also race for the takeover
    (tmp_path / ".lock").write_text(json.dumps({"pid": dead_pid(), "host": socket.gethostname(),
                                                "started": "earlier", "command": "c"}))
    procs = [ctx.Process(target=_contend, args=(str(tmp_path), barrier, results)) for _ in range(8)]
    for p in procs:
        p.start()
    got = [results.get(timeout=60) for _ in procs]
    for p in procs:
        p.join()
    assert got.count("won") == 1, got
    assert all("another study holds" in g for g in got if g != "won"), got


def test_a_second_study_into_the_same_out_fails_at_once_and_sigterm_releases_the_lock(tmp_path):
    d = tmp_path / "two"
    first = start("--runs", "200", "--stop", "0.5", "--workers", "1", "--seed", "1", "--no-progress",
                  "--out", str(d))
    t0 = time.monotonic()
    while not (d / ".lock").exists():
        assert first.poll() is None, first.communicate()
        assert time.monotonic() - t0 < 60, "the first study took no lock"
        time.sleep(0.05)
    t1 = time.monotonic()
    second = cli(*TINY, "--seed", "2", "--out", str(d))
    took = time.monotonic() - t1
    assert first.poll() is None, "the first study ended before the second one tried"
    assert second.returncode == 2
    line = one_line(second)
    assert f"error: --out {d}: another study holds {d / '.lock'} (pid {first.pid} on host" in line
    assert line.endswith(f"if it no longer runs, remove {d / '.lock'}"), line
    meta = json.loads((d / "study.json").read_text()) if (d / "study.json").exists() else None
    assert meta is None or meta["spec"]["seed"] == 1  # the second wrote nothing
    os.kill(first.pid, signal.SIGTERM)
    _, err = first.communicate(timeout=120)
    assert first.returncode == 128 + signal.SIGTERM, err[-3000:]
    assert "interrupted (SIGTERM)" in err
    assert not (d / ".lock").exists()
    print(f"second study refused in {took:.1f} s: {line}")


def test_ctrl_c_releases_the_lock(tmp_path):
    d = tmp_path / "int"
    proc = start("--runs", "200", "--stop", "0.5", "--workers", "1", "--no-progress", "--out", str(d))
    t0 = time.monotonic()
    while not (d / ".lock").exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - t0 < 60, "the study took no lock"
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err[-3000:]
    assert not (d / ".lock").exists()


# --------------------------------------------------------------------------------------------
# --resume over damaged files

def test_resume_moves_damaged_parts_aside_and_runs_their_pairs_again(base, tmp_path):
    src, _, _ = base
    d = tmp_path / "resume"
    shutil.copytree(src, d)
    parts = sorted((d / "parts").glob("*.parquet"))
    assert len(parts) == 2
    parts[0].write_bytes(b"not parquet")
    pd.DataFrame({"x": [1]}).to_parquet(parts[1])
    res = cli(*TINY, "--batch", "1", "--out", str(d), "--resume")
    assert res.returncode == 0, res.stderr[-3000:]
    assert (f"warning: {parts[0]} is damaged (not a readable Parquet file: ArrowInvalid): moved "
            f"to {parts[0].name}.corrupt; its pairs run again") in res.stderr
    assert f"warning: {parts[1]} is damaged (no column run, config, outcome)" in res.stderr
    assert "resuming" not in res.stderr  # nothing was left: both runs again
    assert (d / "parts" / f"{parts[0].name}.corrupt").read_bytes() == b"not parquet"
    assert (d / "results.csv").read_bytes() == (src / "results.csv").read_bytes()


def test_resume_refuses_a_damaged_study_json_and_twice_held_pairs(base, tmp_path):
    src, _, _ = base
    bad_json, twice = tmp_path / "json", tmp_path / "twice"
    for d in (bad_json, twice):
        shutil.copytree(src, d)
    (bad_json / "study.json").write_text('{"spec": {"runs": 2')
    part = sorted((twice / "parts").glob("*.parquet"))[0]
    shutil.copy(part, twice / "parts" / "copy.parquet")
    procs = [start(*TINY, "--batch", "1", "--out", str(d), "--resume") for d in (bad_json, twice)]
    res = [subprocess.CompletedProcess(p.args, p.wait(timeout=120), *p.communicate()) for p in procs]
    assert [r.returncode for r in res] == [2, 2]
    assert one_line(res[0]).startswith(f"error: {bad_json / 'study.json'} is unreadable "
                                       "(JSONDecodeError")
    assert one_line(res[1]) == (f"error: {twice / 'parts' / 'copy.parquet'} and {part} both hold "
                                "run 0 fl-printed: remove the one that does not belong to this study")
    assert not (bad_json / ".lock").exists() and not (twice / ".lock").exists()
