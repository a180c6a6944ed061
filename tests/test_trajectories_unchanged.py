"""The plant's speed-ups (parameter-only coefficients computed once per parameter set, the last
stage reused across steps, its own sine and cosine) must not change results: experiments 5-1 and
5-2 on both models, run through the Rust master at 1 ms, stay within 1e-12 rad of the
trajectories recorded before any of those changes (commit 7d926a1,
tests/data/trajectories-7d926a1.npz).

Record again (only when a change of results is intended and explained):
    .venv/bin/python tests/test_trajectories_unchanged.py --record
"""

import csv
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
from conftest import FMU_DIR, REPO_ROOT  # noqa: E402
from experiments import EXPERIMENTS, MODELS, PLANT  # noqa: E402

MASTER = REPO_ROOT / "target" / "release" / "cosim-master"
REFERENCE = Path(__file__).parent / "data" / "trajectories-7d926a1.npz"
ANGLES = ("theta", "psi", "beta", "xi")
STEP = next(iter(EXPERIMENTS.values())).step


def experiments():
    """(name, controller, stop, INSTANCE.VAR -> value text) of each experiment on each model,
    as experiments/paper.json defines them."""
    for model in MODELS.values():
        for e in EXPERIMENTS.values():
            sets = {f"{PLANT}.{k}": repr(v) for k, v in e.plant_values(model.equations).items()}
            sets |= {f"{e.controller}.{k}": repr(v) for k, v in e.controller_values(model.equations).items()}
            yield f"{e.name}-model{model.equations}", e.controller, e.stop, sets


def run(controller, stop, sets, out: Path):
    args = [str(MASTER), "--fmu", str(FMU_DIR / f"{controller}.fmu"), "--fmu",
            str(FMU_DIR / f"{PLANT}.fmu"), "--step", repr(STEP), "--stop", repr(stop),
            "--quiet", "--out", str(out), "--set"] + [f"{k}={v}" for k, v in sets.items()]
    res = subprocess.run(args, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[f"{PLANT}.{a}"]) for r in rows] for a in ANGLES])


def trajectories(tmp: Path):
    out = {}
    for name, controller, stop, sets in experiments():
        out[name] = run(controller, stop, sets, tmp / f"{name}.csv")
    return out


@pytest.mark.parametrize("name", [e[0] for e in experiments()])
def test_trajectory_unchanged(name, tmp_path):
    ref = np.load(REFERENCE)[name]
    exp = next(e for e in experiments() if e[0] == name)
    now = run(exp[1], exp[2], exp[3], tmp_path / "run.csv")
    assert now.shape == ref.shape
    d = np.max(np.abs(now - ref), axis=1)
    print(f"{name}: max |now - 7d926a1| theta {d[0]:.3g}, psi {d[1]:.3g}, beta {d[2]:.3g}, xi {d[3]:.3g} rad")
    assert np.all(np.isfinite(now))
    assert np.all(d <= 1e-12), d


if __name__ == "__main__" and "--record" in sys.argv:
    with tempfile.TemporaryDirectory() as tmp:
        np.savez_compressed(REFERENCE, **trajectories(Path(tmp)))
    print(f"wrote {REFERENCE}")
