"""Running cosim-master and reading what it writes: the result CSV and, with
--initial-values, every parameter and --set variable as the FMUs report it after
initialization (so the analysis uses the FMUs' own values, not re-derived ones)."""

from __future__ import annotations

import csv
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

EXIT_DISCARD = 3


@dataclass
class InitialValue:
    causality: str
    set: float | None  # the value --set gave, if any
    value: float  # the FMU's value after initialization


@dataclass
class Result:
    columns: list[str]
    data: np.ndarray  # rows x columns
    exit_code: int = 0
    discard_time: float | None = None
    values: dict[str, InitialValue] = field(default_factory=dict)

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"column {name} not in the result") from None

    def get(self, name: str):
        return self[name] if name in self else None

    @property
    def t(self) -> np.ndarray:
        return self["time"]

    def value(self, name: str) -> float | None:
        """A variable's value after initialization (None if the master did not list it)."""
        v = self.values.get(name)
        return v.value if v is not None else None

    def requested(self, name: str) -> float | None:
        """The value --set asked for, else the value after initialization."""
        v = self.values.get(name)
        if v is None:
            return None
        return v.set if v.set is not None else v.value


def load_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """The master's result file: header names as RFC 4180 quotes them (a name may hold a comma,
    a quote or a line break), then one row of numbers per communication point."""
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        data = np.array([[float(x) for x in r] for r in rows], dtype=float).reshape(-1, len(header))
    return header, data


def load_initial_values(path: Path) -> dict[str, InitialValue]:
    with open(path, newline="") as f:
        return {r["variable"]: InitialValue(r["causality"],
                                            float(r["set"]) if r["set"] else None,
                                            float(r["value"]))
                for r in csv.DictReader(f)}


def load_result(csv_path: Path, values_path: Path, exit_code=0, discard_time=None) -> Result:
    header, data = load_csv(csv_path)
    return Result(header, data, exit_code, discard_time, load_initial_values(values_path))


def discard_time(stderr: str) -> float:
    """The last successful time the master reports after fmi2Discard."""
    m = re.search(r"last successful time = ([-+0-9.eE]+)", stderr)
    if m:
        return float(m.group(1))
    m = re.search(r"fmi2DoStep\(t = ([^,]+),", stderr)
    return float(m.group(1)) if m else float("nan")


def run_master(master: Path, fmu_paths: list[Path], step: float, stop: float, sets: list[str],
               out_dir: Path, algorithm: str) -> tuple[Result, str]:
    """Run the master into out_dir (result.csv, initial-values.csv, master.log); returns the
    result and the command line."""
    csv_path, values_path = out_dir / "result.csv", out_dir / "initial-values.csv"
    cmd = [str(master)]
    for p in fmu_paths:
        cmd += ["--fmu", str(p)]
    cmd += ["--step", repr(step), "--stop", repr(stop), "--algorithm", algorithm]
    if sets:
        cmd += ["--set", *sets]
    cmd += ["--out", str(csv_path), "--initial-values", str(values_path)]
    command = shlex.join(cmd)
    print("$ " + command, flush=True)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    (out_dir / "master.log").write_text(
        f"$ {command}\nexit code {proc.returncode}\n--- stdout\n{proc.stdout}"
        f"--- stderr\n{proc.stderr}")
    if proc.returncode not in (0, EXIT_DISCARD):
        raise SystemExit(f"error: cosim-master exited with code {proc.returncode} "
                         f"(see {out_dir / 'master.log'})")
    discarded = discard_time(proc.stderr) if proc.returncode == EXIT_DISCARD else None
    return load_result(csv_path, values_path, proc.returncode, discarded), command
