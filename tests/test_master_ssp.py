"""`cosim-master --ssp` on the four generated SSP files (target/ssp) equals, bit for bit, the same
system given as today's command line: `--fmu` for the plant and the controller in the .ssd's
order, the experiment's values of experiments/paper.json as `--set` (the plant's lean as
beta_0/xi_0, as the files bind it), step and stop of the data, Jacobi (the algorithm --ssp
defaults to, as libcosim). The .ssp run names the instances after the .ssd (Plant,
Controller), the --fmu run after the modelIdentifiers; the values must not differ.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import FMU_DIR, REPO_ROOT
from experiments import EXPERIMENTS, MODELS, PLANT

MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
SSP_DIR = REPO_ROOT / "target" / "ssp"
SYSTEMS = {f"{e.name}-{m.name}": (e, m) for m in MODELS.values() for e in EXPERIMENTS.values()}


def master(*args: str) -> subprocess.CompletedProcess:
    assert MASTER.exists(), f"{MASTER} is missing: run `cargo build --release -p cosim-master`"
    return subprocess.run([str(MASTER), *args], capture_output=True, text=True)


def read(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


@pytest.mark.parametrize("name", SYSTEMS)
def test_ssp_run_equals_the_command_line_run(name, tmp_path):
    e, model = SYSTEMS[name]
    ssp = SSP_DIR / f"{name}.ssp"
    if not ssp.is_file():
        pytest.fail(f"{ssp} is missing: run `cargo run --release -p fmu-pack`", pytrace=False)
    a, b = tmp_path / "ssp.csv", tmp_path / "fmu.csv"
    res = master("--ssp", str(ssp), "--quiet", "--out", str(a))
    assert res.returncode == 0, res.stderr
    sets = [f"{PLANT}.{k}={v!r}" for k, v in e.plant_values(model.equations, lean=("beta_0", "xi_0")).items()]
    sets += [f"{e.controller}.{k}={v!r}" for k, v in e.controller_values(model.equations).items()]
    res = master("--fmu", str(FMU_DIR / f"{PLANT}.fmu"), "--fmu", str(FMU_DIR / f"{e.controller}.fmu"),
                 "--algorithm", "jacobi", "--step", repr(e.step), "--stop", repr(e.stop), "--quiet",
                 "--out", str(b), "--set", *sets)
    assert res.returncode == 0, res.stderr
    (ha, va), (hb, vb) = read(a), read(b)
    renamed = [h.replace("Plant.", f"{PLANT}.", 1) if h.startswith("Plant.")
               else h.replace("Controller.", f"{e.controller}.", 1) for h in ha]
    assert renamed == hb
    assert va.shape == vb.shape == (round(e.stop / e.step) + 1, len(ha))
    beta = hb.index(f"{PLANT}.beta")
    print(f"{name}: {va.shape[0]} rows, beta(0) = {va[0, beta]!r}, max |ssp - fmu| = "
          f"{np.max(np.abs(va - vb)):.3g}")
    assert va[0, beta] == e.lean
    assert np.array_equal(va, vb)


def test_parameter_sets_of_a_generated_file(tmp_path):
    """--parameter-set paper-gains leaves the plant's initial-lean set out: upright start."""
    ssp = SSP_DIR / "5-1-printed.ssp"
    out = tmp_path / "r.csv"
    res = master("--ssp", str(ssp), "--parameter-set", "paper-gains", "--stop", "0.01", "--quiet",
                 "--out", str(out))
    assert res.returncode == 0, res.stderr
    header, values = read(out)
    assert values[0, header.index("Plant.beta")] == 0.0
    res = master("--ssp", str(ssp), "--parameter-set", "gains", "--out", str(out))
    assert res.returncode == 1
    assert res.stderr.strip().splitlines()[-1] == (
        f"error: {ssp}: --parameter-set gains: no parameter set of that name is bound in the .ssd "
        "(bound: initial-lean, paper-gains)")
