"""Speed-ups and restructurings must not change results: experiments 5-1 and 5-2 on both models,
run through the Rust master at 1 ms, stay within 1e-12 rad of the recorded trajectories
(tests/data/trajectories.npz).

What was recorded when:
- 5-1 (feedback linearization): at commit 7d926a1, before the plant's speed-ups (parameter-only
  coefficients computed once per parameter set, the last stage reused across steps, its own sine
  and cosine); unchanged since.
- 5-2 (adaptive fuzzy): again when the controller's outputs after fmi2DoStep became the law at
  the consequents the step reached (before: at the consequents the step started from), so that
  one ModelStructure holds for co-simulation and Model Exchange. That moved 5-2 by at most
  1.3e-3 rad in psi and 3.0e-4 rad in xi over its 10 s, and brought the 1 ms loop slightly nearer the continuous one
  (tests/test_model_exchange_loop.py: 3.73e-3 against 3.76e-3 rad, printed model).

Record again (only when a change of results is intended and explained above), one experiment or all:
    .venv/bin/python tests/test_trajectories_unchanged.py --record [5-2]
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
REFERENCE = Path(__file__).parent / "data" / "trajectories.npz"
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
    print(f"{name}: max |now - recorded| theta {d[0]:.3g}, psi {d[1]:.3g}, beta {d[2]:.3g}, xi {d[3]:.3g} rad")
    assert np.all(np.isfinite(now))
    assert np.all(d <= 1e-12), d


if __name__ == "__main__" and "--record" in sys.argv:
    only = sys.argv[sys.argv.index("--record") + 1:]
    with tempfile.TemporaryDirectory() as tmp:
        now = trajectories(Path(tmp))
    kept = dict(np.load(REFERENCE)) if only else {}
    fresh = {k: v for k, v in now.items() if not only or any(k.startswith(o + "-") for o in only)}
    if only and not fresh:
        sys.exit(f"--record {' '.join(only)}: no experiment of that name ({', '.join(now)})")
    np.savez_compressed(REFERENCE, **(kept | fresh))
    print(f"wrote {REFERENCE}: {', '.join(fresh)} recorded now")
