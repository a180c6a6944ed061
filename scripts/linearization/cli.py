"""Linearize the plant FMU at an operating point: A, B, C, D and the poles.

    linearize.py [--fmu FILE] [--set PARAM=VALUE ...] [--state NAME=VALUE ...]
                 [--input NAME=VALUE ...] [--inputs NAME,...]
                 [--trim NAME,... [--trim-zero NAME,...]] [--json FILE]

The FMU (default target/fmu/UnicyclePlant.fmu) is instantiated for Model Exchange through fmpy,
its parameters set (--set, before initialization), then its continuous states (--state, through
fmi2SetContinuousStates) and inputs (--input) in continuous-time mode. Everything not given keeps
its start value: upright, at rest, zero input. The matrices come from
fmi2GetDirectionalDerivative, one column per state or input (exact forward-mode derivatives of
the model code, no finite differences):

    A = d der(x)/dx,  B = d der(x)/du,  C = d y/dx,  D = d y/du

x: the FMU's continuous states in its order (theta .. xi_dot); u: the inputs of the strategy the
`actuation` parameter selects (1, torque: T_theta, T_psi; 2, voltage: v1, v2, d1, d2) or those
--inputs names; y: every Real output of the FMU (the states, T_theta_applied, T_psi_applied, i1,
i2; the Integer counters n_steps, n_rejected, n_rhs are not differentiable). The eigenvalues of
A are printed sorted by real part, the unstable ones (real part > 0) marked, with the doubling
time ln 2/Re for unstable and the time constant 1/|Re| for stable ones.

Where der(x) is not 0 (the printed model's upright at rest with zero input is not an
equilibrium) the command prints der(x) and says so: the matrices then describe the trajectory
through the point, not the motion about an equilibrium. --trim NAMES solves for those inputs or
states (starting from the values given) so that the accelerations der(*_dot) vanish (or the
derivatives --trim-zero names), by Gauss-Newton on the same directional derivatives, and
linearizes there; when they cannot (more conditions than the unknowns can meet) it says how
close the best choice gets and exits with status 1.

Values are decimal numbers or multiples of pi (`pi/2`, `-0.5*pi`); Integer parameters take whole
numbers, Boolean ones true/false. --json FILE also writes everything machine-readable (a new
file: an existing one is never overwritten). Bad input (unknown name, a name of the wrong kind,
non-numeric value, a value the FMU refuses, a missing FMU) gives a one-line error and exit
status 2.

Run with the project venv: .venv/bin/python scripts/linearize.py --set equations=2
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

import numpy as np

from .analysis import EQUILIBRIUM_TOL, apply_point, eigen_table, evaluate, linearize, trim, trim_hint
from .fmu import Plant, Session, TrimFailed, UsageError

REPO = Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO / "target" / "fmu" / "UnicyclePlant.fmu"

#: The inputs of each value of the plant's `actuation` parameter (docs/spec/motors.md).
STRATEGY_INPUTS = {1: ("T_theta", "T_psi"), 2: ("v1", "v2", "d1", "d2")}
STRATEGY_NAMES = {1: "torque", 2: "voltage"}
EQUATIONS_NAMES = {1: "printed", 2: "consistent"}

# ---------------------------------------------------------------------------------------------
# Options

_PI = re.compile(r"^([+-]?)(?:(\d+(?:\.\d*)?|\.\d+)\s*\*\s*)?pi(?:\s*/\s*(\d+(?:\.\d*)?))?$")


def parse_real(option: str, name: str, text: str) -> float:
    """A finite decimal number or a multiple of pi ('-pi/2', '0.5*pi')."""
    s = text.strip()
    m = _PI.match(s)
    if m:
        value = (-1 if m.group(1) == "-" else 1) * float(m.group(2) or 1) * math.pi / float(m.group(3) or 1)
    else:
        try:
            value = float(s)
        except ValueError:
            raise UsageError(f"{option} {name}={text}: not a number (a decimal number, or a multiple "
                             f"of pi such as -pi/2)") from None
    if not math.isfinite(value):
        raise UsageError(f"{option} {name}={text}: the value must be finite")
    return value


def parse_value(option: str, var, text: str):
    """The value of `var` (an fmpy ScalarVariable) in its FMI type."""
    if var.type == "Integer":
        if not re.fullmatch(r"[+-]?\d+", text.strip()):
            raise UsageError(f"{option} {var.name}={text}: {var.name} is an Integer parameter; give a "
                             f"whole number")
        return int(text)
    if var.type == "Boolean":
        words = {"true": True, "1": True, "false": False, "0": False}
        if text.strip().lower() not in words:
            raise UsageError(f"{option} {var.name}={text}: {var.name} is a Boolean parameter; give "
                             f"true or false")
        return words[text.strip().lower()]
    if var.type != "Real":
        raise UsageError(f"{option} {var.name}={text}: {var.name} is of type {var.type}, which this "
                         f"command cannot set")
    return parse_real(option, var.name, text)


def split_assignment(option: str, text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise UsageError(f"{option} {text}: expected NAME=VALUE")
    return name.strip(), value.strip()


def split_names(option: str, text: str) -> list[str]:
    names = [n.strip() for n in text.split(",")]
    if not all(names):
        raise UsageError(f"{option} {text}: expected NAME[,NAME...] without empty names")
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise UsageError(f"{option} {text}: {', '.join(twice)} named twice")
    return names


def parse_args(argv):
    p = argparse.ArgumentParser(prog="linearize.py", description=__doc__.split("\n\n")[0],
                                epilog=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", type=Path, default=DEFAULT_FMU,
                   help=f"the plant FMU [{DEFAULT_FMU.relative_to(REPO)}]")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="PARAM=VALUE",
                   help="a parameter, e.g. equations=2, actuation=2, m_s=20")
    p.add_argument("--state", dest="states", action="append", default=[], metavar="NAME=VALUE",
                   help="a continuous state, e.g. beta=0.05 [its start value: 0]")
    p.add_argument("--input", dest="input_values", action="append", default=[], metavar="NAME=VALUE",
                   help="an input's value, e.g. v1=2 [its start value: 0]")
    p.add_argument("--inputs", metavar="NAME,...",
                   help="the inputs of B and D [the strategy's: T_theta,T_psi or v1,v2,d1,d2]")
    p.add_argument("--trim", metavar="NAME,...",
                   help="solve for these inputs or states so that the accelerations vanish")
    p.add_argument("--trim-zero", metavar="NAME,...",
                   help="the derivatives the trim makes 0, as der(NAME) or NAME of the state "
                        "[the accelerations: theta_dot,psi_dot,beta_dot,xi_dot]")
    p.add_argument("--json", type=Path, metavar="FILE", help="also write the results to FILE (new)")

    def error(message):  # argparse's own errors: one line, status 2, as ours
        raise UsageError(message)

    p.error = error
    return p.parse_args(argv)


# ---------------------------------------------------------------------------------------------
# Printing

def fmt(v: float) -> str:
    return "0" if v == 0 else f"{v:.6g}"


def matrix_text(name: str, m: np.ndarray, rows, cols) -> str:
    width = max(12, *(len(c) + 1 for c in cols)) if cols else 12
    label = max(len(r) for r in rows) + 1
    out = [f"{name} =", " " * label + "".join(f" {c:>{width - 1}}" for c in cols)]
    out += [f"{r:<{label}}" + "".join(f" {fmt(v):>{width - 1}}" for v in row) for r, row in zip(rows, m)]
    return "\n".join(out)


def eigen_text(rows: list[dict]) -> str:
    out = []
    for e in rows:
        value = f"{e['re']:+.6g}" + (f" {'+-'[e['im'] < 0]} {abs(e['im']):.6g}j" if e["im"] else "")
        if e["kind"] == "neutral":
            note = "0: neutral (rigid-body or integrator mode)"
        elif e["kind"] == "undamped":
            note = "undamped oscillation"
        elif e["unstable"]:
            note = f"UNSTABLE  doubling time {e['doubling_time']:.4g} s"
        else:
            note = f"stable    time constant {e['time_constant']:.4g} s"
        if "period" in e:
            note += f", period {e['period']:.4g} s"
        out.append(f"  {value:<24}{e['mode']:<8}{note}")
    return "\n".join(out)


def report(plant, params, x, u_all, xdot, inputs, mats, eig, trim_result, non_equilibrium_hint) -> str:
    strategy = params.get("actuation")
    lines = [f"FMU {plant.path}"]
    if "equations" in params:
        lines.append(f"model: equations = {params['equations']} ({EQUATIONS_NAMES.get(params['equations'], '?')}), "
                     f"actuation = {strategy} ({STRATEGY_NAMES.get(strategy, '?')} strategy)")
    lines.append("state:  " + ", ".join(f"{n} = {fmt(v)}" for n, v in zip(plant.states, x)))
    lines.append("inputs: " + ", ".join(f"{n} = {fmt(v)}" for n, v in u_all.items()))
    if trim_result:
        lines.append(f"trim: {', '.join(f'{k} = {v:.12g}' for k, v in trim_result['unknowns'].items())} make "
                     f"{', '.join(trim_result['targets'])} zero (norm {trim_result['start_norm']:.6g} -> "
                     f"{trim_result['norm']:.3g} in {trim_result['iterations']} iterations)")
    norm = float(np.linalg.norm(xdot))
    lines.append("der(x): " + ", ".join(f"{n} = {fmt(v)}" for n, v in zip(plant.derivatives, xdot))
                 + f"   (norm {norm:.6g})")
    if norm <= EQUILIBRIUM_TOL:
        lines.append(f"equilibrium: der(x) = 0 (norm <= {EQUILIBRIUM_TOL:g}): A, B, C, D are the linearization "
                     f"about this equilibrium.")
    else:
        lines.append(f"NOT AN EQUILIBRIUM: der(x) != 0 here (norm {norm:.6g}). A, B, C, D linearize the "
                     f"trajectory through this point (d/dt dx = der(x) + A dx + B du), not the motion about "
                     f"an equilibrium; the eigenvalues of A are only instantaneous rates.")
        lines += non_equilibrium_hint
    lines += ["", f"B, D columns: inputs {', '.join(inputs)}; C, D rows: the FMU's Real outputs"
              + (f" (the Integer outputs {', '.join(plant.skipped_outputs)} are not differentiable)"
                 if plant.skipped_outputs else ""), ""]
    lines.append(matrix_text("A", mats["A"], plant.derivatives, plant.states))
    lines.append(matrix_text("B", mats["B"], plant.derivatives, inputs))
    lines.append(matrix_text("C", mats["C"], plant.outputs, plant.states))
    lines.append(matrix_text("D", mats["D"], plant.outputs, inputs))
    n_unstable = sum(e["unstable"] for e in eig)
    lines += ["", f"eigenvalues of A [1/s], sorted by real part ({n_unstable} unstable), with the angle "
              f"that dominates each mode:", eigen_text(eig)]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------

def run(argv) -> int:
    args = parse_args(argv)
    plant = Plant(args.fmu)

    params, states, input_values, given = {}, {}, {}, {}
    for option, items, wanted, store in (("--set", args.sets, ("parameter",), params),
                                         ("--state", args.states, ("state",), states),
                                         ("--input", args.input_values, ("input",), input_values)):
        for text in items:
            name, value = split_assignment(option, text)
            plant.check(option, name, text, wanted)
            parsed = parse_value(option, plant.variables[name], value)
            if name in store:
                raise UsageError(f"{option} {text}: {name} given twice ({store[name]!r} and {parsed!r})")
            store[name], given[name] = parsed, value
    chosen = None
    if args.inputs is not None:
        chosen = split_names("--inputs", args.inputs)
        for n in chosen:
            plant.check("--inputs", n, args.inputs, ("input",))
    unknowns, targets = [], []
    if args.trim is not None:
        unknowns = split_names("--trim", args.trim)
        for n in unknowns:
            plant.check("--trim", n, args.trim, ("state", "input"))
        zero = split_names("--trim-zero", args.trim_zero) if args.trim_zero else \
            [s for s in plant.states if s.endswith("_dot")] or plant.states
        for n in zero:
            state = n[4:-1] if n.startswith("der(") and n.endswith(")") else n
            plant.check("--trim-zero", state, args.trim_zero or n, ("state",))
            targets.append(f"der({state})")
    elif args.trim_zero is not None:
        raise UsageError(f"--trim-zero {args.trim_zero}: only with --trim (the unknowns to solve for)")
    if args.json is not None:
        if args.json.exists():
            raise UsageError(f"--json {args.json}: the file exists; this command writes only new files")
        if not args.json.parent.is_dir():
            raise UsageError(f"--json {args.json}: no directory {args.json.parent}")

    point = "the operating point (" + (", ".join(
        f"{k}={given[k]}" for k in {**states, **input_values}) or "start values") + ")"
    session = Session(plant, params, given)

    def compute():
        for name in ("equations", "actuation"):
            if name in plant.variables and name not in params:
                params[name] = session.get_integer(name)
        strategy_inputs = STRATEGY_INPUTS.get(params.get("actuation"), tuple(plant.inputs))
        inputs = chosen if chosen is not None else [n for n in strategy_inputs if n in plant.inputs]
        apply_point(session, states, input_values)
        evaluate(session, point)
        trim_result = trim(session, unknowns, targets) if unknowns else None
        x, xdot = session.states(), evaluate(session, point)
        u_all = dict(zip(plant.inputs, session.reals(plant.inputs)))
        mats = linearize(session, inputs)
        hint = []
        if np.linalg.norm(xdot) > EQUILIBRIUM_TOL:
            hint = trim_hint(session, inputs, xdot) if trim_result is None else [
                f"  the trim made {', '.join(targets)} zero, not the rest of der(x)."]
        return inputs, trim_result, x, xdot, u_all, mats, hint

    try:
        # Any refusal not caught closer is one of the point's values (or the trim's).
        inputs, trim_result, x, xdot, u_all, mats, hint = session.call(point, compute)
    finally:
        session.close()
    eig = eigen_table(mats["A"], plant.states)

    print(report(plant, params, x, u_all, xdot, inputs, mats, eig, trim_result, hint))
    if args.json is not None:
        doc = {"fmu": str(plant.path), "parameters": params,
               "state": dict(zip(plant.states, map(float, x))), "inputs_at": {k: float(v) for k, v in u_all.items()},
               "derivatives": dict(zip(plant.derivatives, map(float, xdot))),
               "equilibrium": bool(np.linalg.norm(xdot) <= EQUILIBRIUM_TOL),
               "trim": trim_result, "states": plant.states, "inputs": inputs, "outputs": plant.outputs,
               **{k: v.tolist() for k, v in mats.items()}, "eigenvalues": eig}
        with open(args.json, "x") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")
    return 0


def main(argv=None) -> int:
    try:
        return run(sys.argv[1:] if argv is None else argv)
    except UsageError as e:
        print(f"linearize.py: error: {e}", file=sys.stderr)
        return 2
    except TrimFailed as e:
        print(f"linearize.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

