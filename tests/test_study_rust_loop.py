"""The study's production loop (study/rust_loop.py: cosim-master's loop through the extension
module cosim_master) against its oracle (study/closed_loop.py: the same loop through fmpy's
ctypes bindings): every result of perturbed runs of the committed docs study equal to the bit,
falls included; the traces equal but for the applied torques at t = 0; a value the FMU refuses
worded alike; bad names and values refused by a ValueError that names them; a study whose Python
lacks the module refused in one line."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, REPO_ROOT, fmu_path

sys.path.insert(0, str(REPO_ROOT))
from study import closed_loop, rust_loop  # noqa: E402
from study.configs import CONFIGS, PLANT, STATE  # noqa: E402
from study.fmus import ref_for  # noqa: E402
from study.metrics import PLANT_OUTPUTS  # noqa: E402
from study.spec import StudySpec  # noqa: E402
from study.tasks import METRICS  # noqa: E402

import cosim_master  # noqa: E402  - built into .venv by scripts/setup.sh

MODELS = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")
#: Runs of the docs study (docs/study/study.json): 0 and 1 stay up, 2 falls in both AF loops, 3
#: in af-printed.
RUNS = (0, 2, 3)


@pytest.fixture(scope="module")
def refs():
    for m in MODELS:
        fmu_path(m)
    return {m: ref_for(FMU_DIR / f"{m}.fmu") for m in MODELS}


@pytest.fixture(scope="module")
def docs_spec():
    return StudySpec(**json.loads((REPO_ROOT / "docs" / "study" / "study.json").read_text())["spec"])


def same(a, b) -> bool:
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def test_perturbed_runs_are_equal_to_the_bit_both_ways(refs, docs_spec):
    outcomes = []
    for run in RUNS:
        plant, ctrl = docs_spec.sample(run)
        for config in CONFIGS:
            kw = dict(stop=docs_spec.stop, step=docs_spec.step, upright_deg=docs_spec.upright_deg,
                      keep_trace=True)
            a, ta, _ = closed_loop.run_one(config, plant, ctrl, refs, **kw)
            b, tb, _ = rust_loop.run_one(config, plant, ctrl, refs, **kw)
            for k in METRICS:
                assert same(a[k], b[k]), (run, config, k, a[k], b[k])
            assert ta.keys() == tb.keys()
            for k in ta:
                x, y = ta[k], tb[k]
                assert len(x) == len(y), (run, config, k)
                if k in ("T_theta_applied", "T_psi_applied"):
                    # The master passes the controller's t = 0 answer to the plant during
                    # initialization; the fmpy loop reads the plant before the controller has
                    # answered. Row 0 is in no result (the peaks start after the first step).
                    x, y = x[1:], y[1:]
                assert np.array_equal(x, y, equal_nan=True), (run, config, k)
            outcomes.append(b["outcome"])
    assert outcomes.count("fell") == 3 and outcomes.count("ok") == 9, outcomes


def test_a_value_the_fmu_refuses_is_the_same_error_outcome(refs):
    a, _, _ = closed_loop.run_one("fl-printed", {"M": -1.0}, {}, refs, stop=0.01)
    b, _, _ = rust_loop.run_one("fl-printed", {"M": -1.0}, {}, refs, stop=0.01)
    assert b["outcome"] == "error"
    assert b["statuses"] == a["statuses"] == "UnicyclePlant.fmi2Set(M=-1.0)=fmi2Error"
    assert b["message"] == a["message"] and "M" in b["message"], b["message"]
    # the loop is reset and runs on normally after a refused run
    a, _, _ = closed_loop.run_one("fl-printed", {}, {}, refs, stop=0.2)
    b, _, _ = rust_loop.run_one("fl-printed", {}, {}, refs, stop=0.2)
    assert all(same(a[k], b[k]) for k in METRICS) and b["outcome"] == "ok"


@pytest.mark.parametrize("plant, message", [
    ({"no_such": 1.0}, "UnicyclePlant: has no variable named 'no_such'"),
    ({"M": math.nan}, "UnicyclePlant.M = nan: a Real parameter must be finite (M is Real)"),
    ({"M": math.inf}, "UnicyclePlant.M = inf: a Real parameter must be finite (M is Real)"),
    ({"M": True}, "UnicyclePlant.M = True: a Real takes a number, not a bool (M is Real)"),
    ({"M": "heavy"}, "UnicyclePlant.M = heavy: a Real takes a number (M is Real)"),
])
def test_bad_names_and_values_raise_a_value_error_naming_them(refs, plant, message):
    with pytest.raises(ValueError) as e:
        rust_loop.run_one("fl-printed", plant, {}, refs, stop=0.01)
    assert str(e.value) == message


def test_bad_loop_arguments_are_refused_by_name(refs):
    loop = rust_loop.closed_loop(refs[PLANT], refs["FeedbackLinearization"],
                                 CONFIGS["fl-printed"], {})
    with pytest.raises(ValueError, match=r"^step = NaN, stop = 1: need finite numbers"):
        loop.run({}, {}, math.nan, 1.0)
    with pytest.raises(ValueError, match="FeedbackLinearization: has no variable named 'gain'"):
        loop.run({}, {"gain": 1.0}, 1e-3, 0.01)
    plant, fl = (str(FMU_DIR / f"{m}.fmu") for m in ("UnicyclePlant", "FeedbackLinearization"))
    with pytest.raises(ValueError, match=r"^UnicyclePlant\.nope: not an output or input"):
        cosim_master.ClosedLoop(plant, fl, list(STATE), ["T_theta", "T_psi"], ["nope"], [])
    with pytest.raises(ValueError, match=r"^UnicyclePlant\.M: has causality parameter, a "
                                         r"connection needs an output"):
        cosim_master.ClosedLoop(plant, fl, ["M"], [], list(PLANT_OUTPUTS), [])
    with pytest.raises(RuntimeError, match="missing.fmu: no such file"):
        cosim_master.ClosedLoop(str(FMU_DIR / "missing.fmu"), fl, [], [], [], [])


def test_a_study_without_the_module_is_refused_in_one_line(tmp_path):
    """A client whose Python lacks cosim_master: exit code 2, one line, nothing written."""
    fake = tmp_path / "fake"
    fake.mkdir()
    (fake / "cosim_master.py").write_text("raise ImportError('simulated: not built')\n")
    env = dict(os.environ, PYTHONPATH=f"{fake}{os.pathsep}{REPO_ROOT}")
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "study", "--runs", "1", "--out", str(out),
                          "--no-progress"], cwd=REPO_ROOT, env=env, capture_output=True, text=True)
    assert res.returncode == 2, res.stderr
    assert res.stderr == ("error: the extension module cosim_master is not installed (simulated: "
                          "not built) (scripts/setup.sh builds it into .venv; elsewhere: pip "
                          "install import/cosim-master-py)\n"), res.stderr
    assert not out.exists()


def test_the_committed_docs_table_comes_out_of_today_s_fmus_through_both_paths(refs):
    # the first two runs (eight loops) of docs/study/results.parquet, with the docs study's
    # study.json; --against-fmpy only reads the directory
    d = REPO_ROOT / "docs" / "study"
    before = {f: f.stat().st_mtime_ns for f in d.iterdir()}
    res = subprocess.run([sys.executable, "-m", "study", "--out", str(d), "--against-fmpy", "8",
                          "--fmu-dir", str(FMU_DIR)], cwd=REPO_ROOT, capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(REPO_ROOT)))
    assert res.returncode == 0, res.stdout + res.stderr
    assert "8 loops of" in res.stdout and "equal to the table's rows" in res.stdout, res.stdout
    assert {f: f.stat().st_mtime_ns for f in d.iterdir()} == before
