"""What a tool shows before it runs anything: each FMU's default experiment runs to its end in
`fmpy simulate` without an error or warning line; the description carries author, copyright,
licence and a fixed generation date (so the GUID, a hash of the description, stays stable);
switches list their values; dimensionless numbers have unit "1"."""

from __future__ import annotations

import csv
import subprocess
import sys

import pytest
from fmpy import read_model_description

from conftest import REQUIRED_FMUS, fmu_path


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_default_experiment_runs_to_its_end_without_a_warning(model_id, tmp_path):
    md = read_model_description(str(fmu_path(model_id)))
    out = tmp_path / f"{model_id}.csv"
    res = subprocess.run([sys.executable, "-m", "fmpy", "simulate", str(fmu_path(model_id)), "--output-file", str(out)],
                         capture_output=True, text=True)
    text = res.stdout + res.stderr
    assert res.returncode == 0, text
    bad = [line for line in text.splitlines() if any(k in line.upper() for k in ("WARNING", "ERROR", "DISCARD", "FATAL"))]
    assert not bad, bad
    with open(out) as f:
        rows = list(csv.reader(f))
    assert float(rows[-1][0]) == float(md.defaultExperiment.stopTime), rows[-1][:3]


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_metadata(model_id):
    md = read_model_description(str(fmu_path(model_id)))
    assert md.author and md.copyright and md.license == "MIT OR Apache-2.0"
    assert md.generationDateAndTime == "2026-12-16T00:00:00Z"
    variables = {v.name: v for v in md.modelVariables}
    for name in ("actuation", "equations", "fuzzy_inputs"):
        if name in variables:
            v = variables[name]
            assert v.type == "Integer", f"{name}: libcosim ignores Enumeration variables"
            assert "1 =" in v.description and "2 =" in v.description, v.description
    for name in ("n_gear", "rtol", "atol", "gamma1", "gamma2", "Q11", "Q12", "Q22"):
        if name in variables:
            assert variables[name].unit == "1", (name, variables[name].unit)
    # Every Real parameter, input and output has a unit.
    missing = [v.name for v in md.modelVariables if v.type == "Real" and v.unit is None]
    assert not missing, missing
