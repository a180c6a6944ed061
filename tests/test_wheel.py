"""The Python wheel (tools/unicycle-fmu/build_wheel.py; the test command writes it to
target/wheels/): it installs with pip, its functions return the installed FMUs and SSP files, and
the README's example test passes against the installed copy."""

from __future__ import annotations

import base64
import hashlib
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import REPO_ROOT, REQUIRED_FMUS, fmu_path

TOOL = REPO_ROOT / "tools" / "unicycle-fmu"
EXAMPLE = TOOL / "example_test.py"


def build(out: Path, target: Path = REPO_ROOT / "target") -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(TOOL / "build_wheel.py"), "--target", str(target), "--out", str(out)],
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    for m in REQUIRED_FMUS:
        fmu_path(m)
    out = tmp_path_factory.mktemp("wheels")
    res = build(out)
    assert res.returncode == 0, res.stderr
    (w,) = out.glob("*.whl")
    return w


def test_the_wheel_carries_every_fmu_and_system_with_a_true_record(wheel):
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        record = z.read(next(n for n in names if n.endswith(".dist-info/RECORD"))).decode().splitlines()
        for line in record:
            name, hashed, size = line.rsplit(",", 2)
            if name.endswith("RECORD"):
                continue
            data = z.read(name)
            want = "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            assert (hashed, int(size)) == (want, len(data)), name
        assert len(record) == len(names)
        for m in REQUIRED_FMUS:
            assert z.read(f"unicycle_fmu/data/fmi2/{m}.fmu") == fmu_path(m).read_bytes(), m
            fmi3 = REPO_ROOT / "target" / "fmu" / "fmi3" / f"{m}.fmu"
            assert z.read(f"unicycle_fmu/data/fmi3/{m}.fmu") == fmi3.read_bytes(), m
    assert {f"unicycle_fmu/data/ssp/{s}.ssp" for s in ("5-1-printed", "5-1-consistent", "5-2-printed", "5-2-consistent")} <= names
    # The test command's copy is the same file, byte for byte (fixed timestamps).
    shipped = REPO_ROOT / "target" / "wheels" / wheel.name
    if shipped.is_file():
        assert shipped.read_bytes() == wheel.read_bytes()


def test_the_installed_wheel_runs_the_readme_example(wheel, tmp_path):
    site = tmp_path / "site"
    res = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-index",
                          "--disable-pip-version-check", "--target", str(site), str(wheel)],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    work = tmp_path / "user-ci"
    work.mkdir()
    (work / "test_unicycle.py").write_text(EXAMPLE.read_text())
    env = dict(os.environ, PYTHONPATH=str(site))
    where = subprocess.run([sys.executable, "-c", "import unicycle_fmu as u; print(u.fmu_paths()['UnicyclePlant'])"],
                           cwd=work, env=env, capture_output=True, text=True, timeout=60)
    assert where.returncode == 0, where.stderr
    assert Path(where.stdout.strip()).is_relative_to(site), where.stdout
    res = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "test_unicycle.py"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:]
    assert "3 passed" in res.stdout


def test_the_readme_shows_the_example_as_it_is_run():
    readme = (REPO_ROOT / "README.md").read_text()
    # As a Markdown code block: every non-empty line indented by four spaces.
    block = "".join("    " + line if line.strip() else "\n" for line in EXAMPLE.read_text().splitlines(True))
    assert block.strip() in readme


def test_a_missing_fmu_is_named_and_nothing_is_written(tmp_path):
    target = tmp_path / "target"
    (target / "fmu").mkdir(parents=True)
    res = build(tmp_path / "out", target)
    assert res.returncode != 0
    assert f"build_wheel: {target / 'fmu' / 'UnicyclePlant.fmu'} is missing" in res.stderr
    assert not (tmp_path / "out").exists()
