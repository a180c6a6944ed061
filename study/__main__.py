"""python -m study: the command behind scripts/run-study.sh (see docs/study.md)."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path

import numpy as np

from .configs import CONFIGS
from .options import Parser, integer, positive_number, run_indices, scheduler_address
from .spec import GROUPS, PREFIXED, VARIABLE, SpecError, StudySpec, loop_values, prefixed_nominal

REPO = Path(__file__).resolve().parent.parent
EPILOG = f"""
distributions (--vary NAME=DIST, NAME one of {', '.join(VARIABLE)}):
  uniform:10%     nominal +-10 %          uniform:LO,HI   between LO and HI
  normal:5%       nominal, sigma 5 %      normal:SIGMA    nominal, sigma SIGMA
  list:A,B,C      one of them             VALUE           fixed
  stall:VOLTS     (fl.torque_limit only) the run's motors' stall torque at VOLTS, k_m VOLTS / (R_a n_gear)
Controller parameters under the loop's prefix: {', '.join(PREFIXED[:6])}, af.kp1 .. af.kd2,
  af.gamma1, af.gamma2, af.v_max. The set-up (beta_0, xi_0, d_amplitude, d_omega, stop) applies
  to every loop unprefixed, to one controller's loops as fl.NAME / af.NAME (those win).
--levels 10,20,30 with --perturb robot,motors: run i gets uniform +-levels[i % 3] % on every
  perturbed parameter (groups: {', '.join(f'{k} = {" ".join(v)}' for k, v in GROUPS.items())}).
--controller: nominal (the controllers keep the FMU's nominal robot: model mismatch), exact (they
  get the sampled robot), independent (their values are drawn independently: mismatch).
"""


def start_values(fmu: Path, booleans: bool = True) -> dict[str, float]:
    """The Real (and Boolean, as 0.0 / 1.0) start values of an FMU."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    kinds = ("Real", "Boolean") if booleans else ("Real",)
    return {v.name: float(str(v.start).lower() in ("true", "1")) if v.type == "Boolean"
            else float(v.start) for v in md.modelVariables if v.start is not None and v.type in kinds}


def nominal_values(plant_fmu: Path) -> dict[str, float]:
    """The plant's Real start values, and those of every `fl.NAME` / `af.NAME` (the experiments'
    values, else the controller FMUs' starts, read from the FMUs beside the plant's)."""
    plant = start_values(plant_fmu, booleans=False)
    controllers = {}
    for model_id in ("FeedbackLinearization", "AdaptiveFuzzy"):
        path = plant_fmu.with_name(f"{model_id}.fmu")
        if not path.is_file():
            raise SpecError(f"{path} is missing (cargo run --release -p fmu-pack)")
        controllers[model_id] = start_values(path)
    return plant | prefixed_nominal(plant, controllers)


def _levels(text: str) -> list[float]:
    out = []
    for p in text.split(","):
        p = p.strip().rstrip("%")
        try:
            out.append(float(p))
        except ValueError:
            raise SpecError(f"--levels: '{p}' is not a number") from None
    return out


def _names(text: str) -> list[str]:
    out = []
    for n in (p.strip() for p in text.split(",") if p.strip()):
        out += GROUPS.get(n, (n,))
    return list(dict.fromkeys(out))


def parser() -> argparse.ArgumentParser:
    p = Parser(prog="scripts/run-study.sh", description=__doc__, epilog=EPILOG,
               formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=integer(1), default=16, help="sampled robots [16]")
    p.add_argument("--workers", type=integer(1), default=os.cpu_count() or 1,
                   help="LocalCluster worker processes, one thread each [number of cores]")
    p.add_argument("--seed", type=integer(0), default=0, help="study seed, an integer >= 0 [0]")
    p.add_argument("--out", type=Path, default=REPO / "out" / "study", help="[out/study]")
    p.add_argument("--scheduler", type=scheduler_address,
                   help="tcp://HOST:8786 of an existing Dask cluster")
    p.add_argument("--scheduler-timeout", type=positive_number("seconds"), default=10.0,
                   metavar="S",
                   help="give up when the --scheduler has not answered within S seconds [10]")
    p.add_argument("--resume", action="store_true", help="continue the study in --out")
    p.add_argument("--vary", nargs="+", action="extend", default=[], metavar="NAME=DIST")
    p.add_argument("--levels", help="comma-separated +- percent levels, e.g. 10,20,30")
    p.add_argument("--perturb", default="robot,motors", help="what --levels perturbs [robot,motors]")
    p.add_argument("--controller", default="nominal", help="nominal | exact | independent")
    p.add_argument("--configs", default=",".join(CONFIGS), help=f"[{','.join(CONFIGS)}]")
    p.add_argument("--stop", type=positive_number("seconds"),
                   help="horizon [5 s for FL, 10 s for AF]")
    p.add_argument("--step", type=positive_number("seconds"), default=1e-3,
                   help="communication step [1e-3 s]")
    p.add_argument("--upright-deg", type=positive_number("degrees"), default=1.0,
                   help="success: no fall and |beta|, |xi| within this over the last second [1]")
    p.add_argument("--batch", type=integer(1),
                   help="runs per Dask task [each task 1/(4 x workers) of what is left, 1 to 16]")
    p.add_argument("--upload-fmus", dest="upload", action="store_true", default=None,
                   help="ship the FMUs and this package to the workers (default with --scheduler)")
    p.add_argument("--shared-fmus", dest="upload", action="store_false",
                   help="workers read --fmu-dir themselves (a shared path; default locally)")
    p.add_argument("--traces", type=run_indices, default=(),
                   help="comma-separated run indices whose traces to keep")
    p.add_argument("--fmu-dir", type=Path, default=REPO / "target" / "fmu")
    p.add_argument("--rerun", type=integer(0), metavar="RUN",
                   help="re-run one run of the study in --out alone (no Dask) and compare its rows")
    p.add_argument("--against-fmpy", type=integer(1), metavar="N",
                   help="run the first N loops of the study in --out again here through both loop "
                        "paths (cosim_master and the fmpy oracle), timed side by side; every result "
                        "must equal the table's")
    p.add_argument("--collect", action="store_true",
                   help="write the table and summary of what the study in --out has finished so far")
    p.add_argument("--no-progress", action="store_true")
    return p


def spec_from_args(a, nominal) -> StudySpec:
    vary = {}
    for item in a.vary:
        if "=" not in item:
            raise SpecError(f"--vary {item}: expected NAME=DIST")
        k, v = item.split("=", 1)
        if k.strip() in vary:
            raise SpecError(f"--vary {item}: {k.strip()} is given twice")
        vary[k.strip()] = v.strip()
    levels = _levels(a.levels) if a.levels else []
    return StudySpec(runs=a.runs, seed=a.seed, configs=[c.strip() for c in a.configs.split(",")],
                     nominal=nominal, vary=vary, levels=levels,
                     perturb=_names(a.perturb) if levels else [], controller=a.controller,
                     stop=a.stop, step=a.step, upright_deg=a.upright_deg)


def rerun(out: Path, run: int, fmu_dir: Path) -> int:
    from .compare import differences, read_table, study_refs
    from .engine import load_meta, rows_frame
    from .rust_loop import run_one
    from .tasks import METRICS

    meta = load_meta(out)
    spec = StudySpec(**meta["spec"])
    if run >= spec.runs:
        raise SpecError(f"--rerun {run}: the study in {out} has runs 0 .. {spec.runs - 1}")
    refs, _ = study_refs(meta, fmu_dir)
    sample = spec.sample(run)
    table = read_table(out)
    same = True
    for config in spec.configs:
        plant, ctrl, stop = loop_values(config, *sample, spec.stop)
        row, _, _ = run_one(config, plant, ctrl, refs, stop=stop, step=spec.step,
                            upright_deg=spec.upright_deg)
        mine = rows_frame(spec, [{"run": run, "config": config, **row}]).iloc[0]
        theirs = table[(table["run"] == run) & (table["config"] == config)]
        equal = len(theirs) == 1 and not differences(mine, theirs.iloc[0], METRICS)
        same &= equal
        print(f"run {run} {config}: outcome {row['outcome']}, success {row['success']}, "
              f"max |beta| {np.degrees(row['max_abs_beta']):.3f} deg; "
              f"{'equal to' if equal else 'DIFFERENT from'} the row in {out / 'results.parquet'}")
    return 0 if same else 1


def collect(out: Path) -> int:
    from .engine import assemble, load_meta
    from .summary import fmt_table, write_summary

    meta = load_meta(out)
    spec = StudySpec(**meta["spec"])
    df = assemble(spec, out)
    print(fmt_table(write_summary(df, out)))
    print(f"{len(df)} of {spec.runs * len(spec.configs)} rows finished "
          f"({df['run'].nunique()} of {spec.runs} runs)")
    return 0


class Interrupted(KeyboardInterrupt):
    """SIGTERM or SIGHUP, raised in the main thread so that every `finally` (the lock, the
    cluster) runs as on Ctrl-C."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _interrupt(signum, frame):
    raise Interrupted(signum)


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    for sig in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(sig) is not signal.SIG_IGN:  # nohup keeps ignoring SIGHUP
            signal.signal(sig, _interrupt)
    try:
        if a.rerun is not None:
            return rerun(a.out, a.rerun, a.fmu_dir)
        if a.against_fmpy is not None:
            from .compare import against_fmpy

            return against_fmpy(a.out, a.against_fmpy, a.fmu_dir)
        if a.collect:
            return collect(a.out)
        plant_fmu = a.fmu_dir / "UnicyclePlant.fmu"
        if not plant_fmu.is_file():
            raise SpecError(f"{plant_fmu} is missing (cargo run --release -p fmu-pack)")
        spec = spec_from_args(a, nominal_values(plant_fmu))
        spec.validate()
        beyond = [i for i in a.traces if i >= spec.runs]
        if beyond:
            raise SpecError(f"--traces {','.join(map(str, beyond))}: no such run "
                            f"(--runs {spec.runs}: runs 0 .. {spec.runs - 1})")
        from .engine import run_study
        from .summary import fmt_table, write_summary

        df = run_study(spec, a.out, a.fmu_dir, workers=a.workers, scheduler=a.scheduler,
                       resume=a.resume, batch=a.batch, upload=a.upload, trace_runs=a.traces,
                       progress=not a.no_progress, scheduler_timeout=a.scheduler_timeout)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as e:
        signum = getattr(e, "signum", signal.SIGINT)
        print(f"\ninterrupted ({signal.Signals(signum).name}): finished tasks are in "
              f"{a.out}/parts; continue with --resume", file=sys.stderr)
        return 128 + signum
    s = write_summary(df, a.out)
    print(fmt_table(s))
    print(f"wrote {a.out}/results.parquet, results.csv, cost.csv, summary.json ({len(df)} rows)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
