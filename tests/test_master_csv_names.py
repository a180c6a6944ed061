"""The Rust master's result files quote variable names as RFC 4180 says: Python's csv module and
pandas read back names holding a comma, a double quote and a newline exactly. The names come from
a copy of UnicyclePlant.fmu whose modelDescription.xml renames three variables (the library does
not know the names)."""

import csv
import subprocess
import zipfile
from xml.sax.saxutils import quoteattr

import pandas as pd

from conftest import REPO_ROOT, fmu_path

MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
RENAMED = {"T_theta": "A[1,2]", "T_psi": 'say "hi"', "beta": "two\nlines"}
COLUMNS = [f"UnicyclePlant.{name}" for name in RENAMED.values()]


def renamed_plant(tmp_path):
    out = tmp_path / "UnicyclePlant.fmu"
    with zipfile.ZipFile(fmu_path("UnicyclePlant")) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                for old, new in RENAMED.items():
                    assert text.count(f'name="{old}"') == 1, old
                    text = text.replace(f'name="{old}"', "name=" + quoteattr(new, {"\n": "&#10;"}))
                data = text.encode()
            dst.writestr(item, data)
    return out


def test_names_with_a_comma_a_quote_and_a_newline_read_back_exactly(tmp_path):
    assert MASTER.exists(), f"{MASTER} is missing: run `cargo build --release -p cosim-master`"
    out, initial = tmp_path / "r.csv", tmp_path / "iv.csv"
    args = [str(MASTER), "--fmu", str(renamed_plant(tmp_path)), "--step", "0.001", "--stop", "0.01",
            "--quiet", "--set", "UnicyclePlant.actuation=1", "UnicyclePlant.two\nlines=0.1",
            "--out", str(out), "--initial-values", str(initial)]
    res = subprocess.run(args, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr

    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    assert set(COLUMNS) <= set(rows[0]), rows[0]
    assert len(rows) == 12 and all(len(r) == len(rows[0]) for r in rows)
    frame = pd.read_csv(out)
    assert list(frame.columns) == rows[0]
    assert len(frame) == 11
    assert frame[COLUMNS[2]].iloc[0] == 0.1
    assert all(frame[c].dtype == float for c in COLUMNS)

    with open(initial, newline="") as f:
        listed = {r["variable"]: r for r in csv.DictReader(f)}
    assert listed["UnicyclePlant.two\nlines"]["set"] == "0.1"
    assert pd.read_csv(initial)["variable"].tolist() == list(listed)
