"""Run the paper's experiments 5-1 and 5-2 with cosim-master and the project's FMUs.

    experiment.py --experiment 5-1|5-2 [--model printed|consistent] [--out DIR]
                  [--master PATH] [--fmu-dir DIR] [--set INSTANCE.VAR=VALUE ...]

5-1, 5-2  as experiments/paper.json defines them (controller, plant set-up, initial lean,
     gains, step, stop), the controller then UnicyclePlant (Gauss-Seidel).
5-1  torque strategy. Figures: roll and pitch deviations with the analytic responses
     b0 (1 + a1 t) e^(-a1 t) and x0 (1 + a2 t) e^(-a2 t), a = sqrt(kp), wheel torques, wheel angles.
5-2  voltage strategy, disturbance d_amplitude at d_omega (option --d-omega, default from the
     data). Figures: membership functions (from the controller's mf_* parameters), deviations,
     F1_hat and F2_hat, motor voltages (saturated and unsaturated).

--model consistent sets equations=2 on every FMU that declares an `equations` parameter (the
consistent model's equations; --model names the model, `equations` is the FMUs' switch). Extra --set
values are passed to the master after the presets (the last one wins). Results go to DIR
(default out/<experiment>-<model>/ in the repository): result.csv, initial-values.csv (the
FMUs' parameters after initialization, which the analysis uses), master.log, PNG figures,
summary.json; the summary is also printed. Exit status: 0 (also when the robot falls: the
master's fmi2Discard exit code 3 is reported in the summary), 1 on errors.

Run with the project venv: .venv/bin/python scripts/experiment.py --experiment 5-1
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import analysis_5_1, analysis_5_2
from experiments import EXPERIMENTS

from .definitions import Experiment, default_d_omega, definition
from .fmus import Fmu, read_fmu
from .master import Result, load_result, run_master
from .plotting import fmt

REPO = Path(__file__).resolve().parents[2]
DEFAULT_MASTER = REPO / "target" / "release" / "cosim-master"
DEFAULT_FMU_DIR = REPO / "target" / "fmu"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--experiment", default="5-1", choices=list(EXPERIMENTS))
    p.add_argument("--model", default="printed", choices=["printed", "consistent"],
                   help="consistent: set equations=2 on every FMU that has an `equations` parameter")
    p.add_argument("--out", type=Path, help="output directory [out/<experiment>-<model>/]")
    p.add_argument("--master", type=Path, default=DEFAULT_MASTER,
                   help=f"cosim-master binary [{DEFAULT_MASTER.relative_to(REPO)}]")
    p.add_argument("--fmu-dir", type=Path, default=DEFAULT_FMU_DIR,
                   help=f"directory of the .fmu files [{DEFAULT_FMU_DIR.relative_to(REPO)}]")
    p.add_argument("--algorithm", default="gauss-seidel", choices=["gauss-seidel", "jacobi"])
    p.add_argument("--step", type=float, help="communication step [the experiment's: "
                   + ", ".join(f"{e.step:g} s for {n}" for n, e in EXPERIMENTS.items()) + "]")
    p.add_argument("--stop", type=float, help="stop time [the experiment's: "
                   + ", ".join(f"{e.stop:g} s for {n}" for n, e in EXPERIMENTS.items()) + "]")
    p.add_argument("--d-omega", type=float, default=default_d_omega(),
                   help=f"5-2 disturbance angular frequency in rad/s [{default_d_omega()!r}]")
    p.add_argument("--set", dest="sets", nargs="+", action="extend", default=[],
                   metavar="INSTANCE.VAR=VALUE", help="extra start values (override presets)")
    p.add_argument("--csv", type=Path,
                   help="analyse this existing result CSV (with initial-values.csv beside it) "
                        "instead of running the master")
    return p.parse_args(argv)


def read_fmus(exp: Experiment, fmu_dir: Path) -> dict[str, Fmu]:
    fmus = {}
    for stem in exp.fmus:
        path = fmu_dir / f"{stem}.fmu"
        if not path.is_file():
            raise SystemExit(f"error: {path} not found (build the FMUs with "
                             f"`cargo run --release -p fmu-pack`)")
        fmu = read_fmu(path)
        fmus[fmu.model_identifier] = fmu
    if list(fmus) != exp.fmus:
        raise SystemExit(f"error: expected instances {exp.fmus}, found {list(fmus)}")
    return fmus


def start_values(exp: Experiment, fmus: dict[str, Fmu], args) -> list[str]:
    """Presets, the `equations` switch, then the user's --set (passed through unparsed)."""
    sets = list(exp.sets)
    if args.model == "consistent":
        switched = [name for name, f in fmus.items() if f.has("equations", "parameter")]
        if not switched:
            raise SystemExit("error: --model consistent, but no FMU declares an `equations` parameter")
        sets += [f"{name}.equations=2" for name in switched]
    return sets + args.sets


def obtain_result(args, exp: Experiment, fmus: dict[str, Fmu], out: Path):
    if args.csv:
        values = args.csv.parent / "initial-values.csv"
        if not values.is_file():
            raise SystemExit(f"error: {values} not found (written by the run that made "
                             f"{args.csv})")
        return load_result(args.csv, values), None
    if not args.master.is_file():
        raise SystemExit(f"error: {args.master} not found "
                         "(cargo build --release -p cosim-master)")
    return run_master(args.master, [f.path for f in fmus.values()], exp.step, exp.stop,
                      start_values(exp, fmus, args), out, args.algorithm)


def equations_values(res: Result, fmus: dict[str, Fmu]) -> dict[str, int]:
    return {name: int(res.value(f"{name}.equations")) for name in fmus
            if res.value(f"{name}.equations") is not None}


def print_header(exp: Experiment, args, res: Result, models: dict[str, int]):
    switches = ", ".join(f"{k}.equations={v}" for k, v in models.items()) or "no equations parameter"
    print(f"\nExperiment {exp.name}, model {args.model} ({switches})")
    if res.discard_time is not None:
        print(f"  the run stopped: fmi2Discard, last successful time {fmt(res.discard_time, 's')} "
              f"(the robot fell or left the model's domain); metrics below use the rows up to "
              f"t = {fmt(float(res.t[-1]), 's')}")
    else:
        print(f"  completed to t = {fmt(float(res.t[-1]), 's')} ({len(res.t) - 1} steps)")


def summary(exp, args, res: Result, models, command, metrics) -> dict:
    return {
        "experiment": exp.name,
        "model": args.model,
        "equations": models,
        "algorithm": args.algorithm,
        "step_s": exp.step,
        "stop_s": exp.stop,
        "start_values": {k: v.set for k, v in res.values.items() if v.set is not None},
        "d_omega_rad_s": args.d_omega if exp.name == "5-2" else None,
        "master_command": command,
        "master_exit_code": res.exit_code,
        "completed": res.discard_time is None,
        "discard_last_successful_time_s": res.discard_time,
        "end_time_s": float(res.t[-1]),
        "csv": "result.csv" if not args.csv else str(args.csv),
        **metrics,
    }


def main(argv=None) -> int:
    args = parse_args(argv)
    exp = definition(args.experiment, args.d_omega)
    exp.step = args.step if args.step is not None else exp.step
    exp.stop = args.stop if args.stop is not None else exp.stop
    out = args.out or (REPO / "out" / f"{exp.name}-{args.model}")
    out.mkdir(parents=True, exist_ok=True)
    try:
        fmus = read_fmus(exp, args.fmu_dir)
        res, command = obtain_result(args, exp, fmus, out)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 1
    if len(res.t) == 0:
        print("error: the result has no rows", file=sys.stderr)
        return 1
    models = equations_values(res, fmus)
    print_header(exp, args, res, models)
    if exp.name == "5-1":
        metrics = analysis_5_1.analyse(res, out)
        analysis_5_1.report(metrics)
    else:
        metrics = analysis_5_2.analyse(res, fmus["AdaptiveFuzzy"], out, exp.step)
        analysis_5_2.report(metrics)
    text = json.dumps(summary(exp, args, res, models, command, metrics), indent=2)
    (out / "summary.json").write_text(text + "\n")
    print(f"  wrote {out}/: {', '.join(metrics['figures'])}, summary.json"
          + (", result.csv, initial-values.csv, master.log" if not args.csv else ""))
    return 0
