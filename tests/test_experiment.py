"""scripts/experiment.py end to end on short runs: the analysis takes the FMUs' own values
(the master's --initial-values), the user's --set reaches the master unparsed and wins over
the presets, and --csv re-analyses a finished run to the same numbers."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

from experiments import EXPERIMENTS

REPO = Path(__file__).resolve().parent.parent
SCRIPT = REPO / "scripts" / "experiment.py"
MASTER = REPO / "target" / "release" / "cosim-master"


def run(out: Path, *args: str) -> dict:
    assert MASTER.exists(), f"{MASTER} is missing: run `cargo build --release -p cosim-master`"
    proc = subprocess.run([sys.executable, str(SCRIPT), "--out", str(out), *args],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return json.loads((out / "summary.json").read_text())


def test_5_1_short_run_uses_the_requested_start(tmp_path):
    s = run(tmp_path, "--experiment", "5-1", "--stop", "0.3")
    print("5-1 0.3 s:", s["initial_deg"], s["final_deg"])
    assert s["initial_deg"]["requested_beta"] == EXPERIMENTS["5-1"].lean_deg
    assert s["initial_deg"]["beta_t0"] == s["initial_deg"]["requested_beta"]
    assert s["start_values"]["FeedbackLinearization.kp1"] == EXPERIMENTS["5-1"].gains["kp1"]
    assert s["equations"] == {"FeedbackLinearization": 1, "UnicyclePlant": 1}
    assert s["end_time_s"] == 0.3 and s["completed"]
    assert set(s["figures"]) == {"roll.png", "pitch.png", "torques.png", "wheel_angles.png"}


def test_5_2_layout_and_limit_come_from_the_fmu(tmp_path):
    s = run(tmp_path, "--experiment", "5-2", "--stop", "0.2", "--model", "consistent",
            "--set", "AdaptiveFuzzy.v_max=40", "AdaptiveFuzzy.mf_sets_angle=3",
            "AdaptiveFuzzy.mf_sigma_from_spacing=false", "AdaptiveFuzzy.mf_sigma_rate=0.7")
    print("5-2 0.2 s layouts:", s["membership_layouts"], "v_max", s["v_max_V"])
    assert s["v_max_V"] == 40.0  # the user's --set wins over the preset 50
    assert s["equations"] == {"AdaptiveFuzzy": 2, "UnicyclePlant": 2}
    angle, rate = s["membership_layouts"]["angle"], s["membership_layouts"]["rate"]
    assert angle["n"] == 3
    # The switch off: the widths are the parameters, mf_sigma_angle at its start value.
    assert angle["sigma"] == 0.15 and rate["sigma"] == 0.7
    assert "membership_functions.png" in s["figures"]
    for m in ["motor1", "motor2"]:
        assert s["max_abs_voltage_V"][m] <= 40.0


def test_5_2_widths_are_the_spacing_of_the_centres_by_default(tmp_path):
    s = run(tmp_path, "--experiment", "5-2", "--stop", "0.05", "--set", "AdaptiveFuzzy.mf_sets_angle=3")
    angle, rate = s["membership_layouts"]["angle"], s["membership_layouts"]["rate"]
    # mf_sigma_from_spacing: 2 span / (n - 1), as the switch declares.
    assert math.isclose(angle["sigma"], 2 * angle["span"] / 2, rel_tol=1e-15)
    assert math.isclose(rate["sigma"], 2 * rate["span"] / 4, rel_tol=1e-15)


def test_csv_mode_reproduces_the_analysis(tmp_path):
    first = run(tmp_path / "run", "--experiment", "5-1", "--stop", "0.2")
    again = run(tmp_path / "again", "--experiment", "5-1", "--stop", "0.2",
                "--csv", str(tmp_path / "run" / "result.csv"))
    for k in ["settling_time_2pct_s", "max_deviation_from_analytic_deg", "final_deg",
              "initial_deg", "start_values"]:
        assert again[k] == first[k], k


def test_a_bad_set_is_the_masters_error(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "--out", str(tmp_path), "--stop", "0.01",
                           "--set", "UnicyclePlant.no_such_variable=1"],
                          capture_output=True, text=True)
    print(proc.stderr[-300:])
    assert proc.returncode == 1
    assert "no_such_variable" in (tmp_path / "master.log").read_text()
