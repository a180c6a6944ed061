"""`python -m study --out DIR --against-fmpy N`: the first N loops of the study in DIR (in table
order) run again in this process through both loop paths, in turn loop by loop (the production
path, cosim-master's loop through the module cosim_master, and the fmpy oracle,
closed_loop.py), on the FMUs of --fmu-dir. Every result of either path must equal the table's row
to the bit (exit code 1 naming the first differences otherwise); both paths' loops per second are
timed here side by side, beside what the study's workers spent on the same loops (cost.csv).
"""

from __future__ import annotations

import math
from pathlib import Path

from . import closed_loop, rust_loop
from .spec import SpecError, StudySpec, loop_values

PATHS = {"rust": rust_loop.run_one, "fmpy": closed_loop.run_one}


def same_value(a, b) -> bool:
    """Equal, or both NaN (a metric that does not apply)."""
    if a == b:
        return True
    try:
        return math.isnan(a) and math.isnan(b)
    except TypeError:
        return False


def differences(mine, theirs, columns) -> list[str]:
    """The columns in which two rows differ, each with both values."""
    return [f"{k} {mine[k]!r} against {theirs[k]!r}" for k in columns
            if not same_value(mine[k], theirs[k])]


def read_table(out: Path):
    import pandas as pd

    try:
        return pd.read_parquet(out / "results.parquet")
    except Exception as e:  # noqa: BLE001 - missing or damaged: one line either way
        raise SpecError(f"{out / 'results.parquet'} is unreadable ({type(e).__name__}); "
                        "--collect writes it from the parts") from None


def study_refs(meta: dict, fmu_dir: Path) -> tuple[dict, list[str]]:
    """The FMUs of --fmu-dir the study names, and which of them are not the archives the study
    ran (another SHA-256 than study.json's: a rebuild; the rows tell whether it matters)."""
    from .fmus import ref_for

    refs, rebuilt = {}, []
    for m, sha in meta["fmus"].items():
        path = fmu_dir / f"{m}.fmu"
        if not path.is_file():
            raise SpecError(f"{path} is missing (cargo run --release -p fmu-pack)")
        refs[m] = ref_for(path)
        if refs[m].sha256 != sha:
            rebuilt.append(m)
    return refs, rebuilt


def against_fmpy(out: Path, n: int, fmu_dir: Path) -> int:
    import pandas as pd

    from .engine import load_meta, rows_frame
    from .tasks import METRICS

    meta = load_meta(out)
    spec = StudySpec(**meta["spec"])
    refs, rebuilt = study_refs(meta, fmu_dir)
    rust_loop.require()
    table = read_table(out)
    rows = [r for _, r in table.head(n).iterrows()]
    if rebuilt:
        print(f"note: {', '.join(rebuilt)} in {fmu_dir} are not the archives that made the study "
              "(another SHA-256 than study.json's); comparing with them")
    for c in dict.fromkeys(r["config"] for r in rows):  # instantiate each loop once, untimed
        for run_one in PATHS.values():
            run_one(c, {}, {}, refs, stop=spec.step, step=spec.step)
    costs = {p: [] for p in PATHS}
    differ = []
    for theirs in rows:
        run, config = int(theirs["run"]), theirs["config"]
        plant, ctrl, stop = loop_values(config, *spec.sample(run), spec.stop)
        for name, run_one in PATHS.items():
            row, _, cost = run_one(config, plant, ctrl, refs, stop=stop, step=spec.step,
                                   upright_deg=spec.upright_deg)
            costs[name].append(cost)
            mine = rows_frame(spec, [{"run": run, "config": config, **row}]).iloc[0]
            for d in differences(mine, theirs, METRICS):
                differ.append(f"run {run} {config} ({name}): {d}")
    loops = len(rows)
    rate = {p: loops / sum(c) for p, c in costs.items()}
    print(f"{loops} loops of {out / 'results.parquet'} (runs {int(rows[0]['run'])} .. "
          f"{int(rows[-1]['run'])}) run again here, both paths in turn:")
    for p in PATHS:
        print(f"  {p:5s} {sum(costs[p]):8.3f} s, {rate[p]:8.2f} loops per second")
    print(f"  rust / fmpy: {rate['rust'] / rate['fmpy']:.2f}x loops per second")
    try:
        cost = pd.read_csv(out / "cost.csv").set_index(["run", "config"])["cost_s"]
        spent = [cost.get((int(r["run"]), r["config"]), math.nan) for r in rows]
        if all(math.isfinite(s) for s in spent):
            print(f"  the study's workers on the same loops: {sum(spent):.3f} s, "
                  f"{loops / sum(spent):.2f} loops per second per worker")
    except FileNotFoundError:
        print(f"  (no {out / 'cost.csv'}: the workers' costs left out)")
    except (OSError, KeyError, ValueError) as e:
        print(f"  ({out / 'cost.csv'} unreadable: {type(e).__name__}; the workers' costs left out)")
    if differ:
        print(f"{len(differ)} results differ from the table's rows, the first:")
        for d in differ[:10]:
            print(f"  {d}")
        return 1
    print(f"every result of both paths equal to the table's rows ({len(METRICS)} columns each)")
    return 0
