"""`scripts/bench.sh --help` prints the benchmark's options without building anything: with no
cargo on PATH it still answers (a build would fail there)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from conftest import REPO_ROOT


def test_bench_help_answers_without_cargo(tmp_path):
    # A PATH with python and bash only: `cargo` cannot be found, so any build step would fail.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("bash", "env", "dirname"):
        real = next(Path(d) / tool for d in os.environ["PATH"].split(os.pathsep) if (Path(d) / tool).exists())
        (bin_dir / tool).symlink_to(real)
    (bin_dir / "python3").symlink_to(sys.executable)
    for flag in ("--help", "-h"):
        res = subprocess.run([str(REPO_ROOT / "scripts" / "bench.sh"), flag], cwd=tmp_path,
                             env={"PATH": str(bin_dir)}, capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stderr
        assert "--no-criterion" in res.stdout and "--runs RUNS" in res.stdout
        assert "Compiling" not in res.stderr and "cargo" not in res.stderr
