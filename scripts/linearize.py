#!/usr/bin/env python3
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
import ctypes
import difflib
import json
import math
import re
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
DEFAULT_FMU = REPO / "target" / "fmu" / "UnicyclePlant.fmu"
BUILD_HINT = "build it with `cargo run --release -p fmu-pack`"

#: The inputs of each value of the plant's `actuation` parameter (docs/spec/motors.md).
STRATEGY_INPUTS = {1: ("T_theta", "T_psi"), 2: ("v1", "v2", "d1", "d2")}
STRATEGY_NAMES = {1: "torque", 2: "voltage"}
EQUATIONS_NAMES = {1: "printed", 2: "consistent"}

#: |der(x)| at or below this (rad/s, rad/s^2) counts as zero: an equilibrium.
EQUILIBRIUM_TOL = 1e-9
#: An eigenvalue within this of 0 (relative to the largest, at least 1) is a neutral mode.
ZERO_TOL = 1e-7
TRIM_ITERATIONS = 60


class UsageError(Exception):
    """Bad input: printed as one line, exit status 2."""


class TrimFailed(Exception):
    """The trim has no solution: printed, exit status 1."""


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
# The FMU

class Plant:
    """The FMU's model description: states, inputs, Real outputs, parameters, by name."""

    def __init__(self, path: Path):
        from fmpy import read_model_description

        if not path.is_file():
            raise UsageError(f"--fmu {path}: no such file ({BUILD_HINT})")
        if not zipfile.is_zipfile(path):
            raise UsageError(f"--fmu {path}: not an FMU (an FMU is a zip archive)")
        try:
            self.md = read_model_description(str(path))
        except Exception as e:  # noqa: BLE001 - any unreadable description is the file's fault
            raise UsageError(f"--fmu {path}: unreadable modelDescription.xml ({e})") from None
        if self.md.modelExchange is None or not self.md.modelExchange.providesDirectionalDerivative:
            raise UsageError(f"--fmu {path}: the FMU offers no Model Exchange with directional "
                             f"derivatives")
        self.path = path
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.derivatives = [d.variable.name for d in self.md.derivatives]
        self.states = [d.variable.derivative.name for d in self.md.derivatives]
        self.inputs = [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]
        self.outputs = [o.variable.name for o in self.md.outputs if o.variable.type == "Real"]
        self.skipped_outputs = [o.variable.name for o in self.md.outputs if o.variable.type != "Real"]
        self.parameters = [v.name for v in self.md.modelVariables if v.causality == "parameter"]

    def vr(self, names) -> list[int]:
        return [self.variables[n].valueReference for n in names]

    def kind(self, name: str) -> str:
        if name in self.states:
            return "state"
        if name in self.inputs:
            return "input"
        if name in self.parameters:
            return "parameter"
        if name in self.derivatives:
            return "derivative"
        if name in self.variables:
            return self.variables[name].causality
        return "unknown"

    def check(self, option: str, name: str, shown: str, wanted: tuple[str, ...]) -> None:
        """Refuse `name` unless it is one of the `wanted` kinds, saying what it is."""
        kind = self.kind(name)
        if kind in wanted:
            return
        where = {"state": "--state", "input": "--input", "parameter": "--set"}
        if kind == "unknown":
            pool = [n for n in self.variables if self.kind(n) in wanted]
            close = difflib.get_close_matches(name, pool, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else f" ({', '.join(wanted)}s: {', '.join(pool)})"
            raise UsageError(f"{option} {shown}: the FMU has no variable {name}{hint}")
        extra = ""
        if kind == "parameter" and name.endswith("_0") and name[:-2] in self.states:
            extra = f" (the initial value of the state {name[:-2]})"
        advice = f"; give it with {where[kind]}" if kind in where and where[kind] != option else ""
        raise UsageError(f"{option} {shown}: {name} is a {kind}{extra}, not a "
                         f"{' or '.join(wanted)}{advice}")


class Session:
    """One Model Exchange instance in continuous-time mode; its log collected for refusals."""

    def __init__(self, plant: Plant, parameters: dict):
        from fmpy import extract
        from fmpy.fmi2 import FMU2Model, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
        from fmpy import calloc, free
        from fmpy.logging import addLoggerProxy

        self.plant = plant
        self.messages: list[str] = []
        self._dir = tempfile.TemporaryDirectory(prefix="linearize-")
        extract(str(plant.path), unzipdir=self._dir.name)

        def log(env, instance, status, category, message):
            self.messages.append((message or b"").decode("utf-8", "replace"))

        self._callbacks = cb = fmi2CallbackFunctions()
        self._keep = (fmi2CallbackLoggerTYPE(log), fmi2CallbackAllocateMemoryTYPE(calloc),
                      fmi2CallbackFreeMemoryTYPE(free))
        cb.logger, cb.allocateMemory, cb.freeMemory = self._keep
        addLoggerProxy(ctypes.byref(cb))
        self.fmu = FMU2Model(guid=plant.md.guid, unzipDirectory=self._dir.name,
                             modelIdentifier=plant.md.modelExchange.modelIdentifier, instanceName="linearize")
        self.fmu.instantiate(callbacks=cb)
        for name, value in parameters.items():
            self.call(f"--set {name}={value}", self.set, name, value)
        self.call("the parameters (" + (", ".join(f"{k}={v}" for k, v in parameters.items()) or "start values")
                  + ") at initialization", self._initialize)
        self.nx = len(plant.states)

    def close(self):
        self.fmu.freeInstance()
        self._dir.cleanup()

    def call(self, what: str, function, *args):
        """Run an FMI call; a refusal becomes a UsageError naming `what` and the FMU's message."""
        from fmpy.fmi1 import FMICallException

        before = len(self.messages)
        try:
            return function(*args)
        except FMICallException as e:
            said = " ".join(m.strip() for m in self.messages[before:]) or f"{e.function} returned status {e.status}"
            raise UsageError(f"{what}: the FMU refused it: {said}") from None

    def _initialize(self):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()

    def set(self, name: str, value) -> None:
        var, vr = self.plant.variables[name], [self.plant.variables[name].valueReference]
        {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
         "Boolean": self.fmu.setBoolean}[var.type](vr, [value])

    def get_integer(self, name: str) -> int:
        return self.fmu.getInteger(self.plant.vr([name]))[0]

    def reals(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.plant.vr(names)), dtype=float)

    def states(self) -> np.ndarray:
        x = (ctypes.c_double * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x, dtype=float)

    def set_states(self, x) -> None:
        self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def derivatives(self) -> np.ndarray:
        dx = (ctypes.c_double * self.nx)()
        self.fmu.getDerivatives(dx, self.nx)
        return np.array(dx, dtype=float)

    def jacobian(self, unknowns, knowns) -> np.ndarray:
        """d unknowns / d knowns, one fmi2GetDirectionalDerivative per known (a column)."""
        out = np.zeros((len(unknowns), len(knowns)))
        vu = self.plant.vr(unknowns)
        for j, known in enumerate(knowns):
            out[:, j] = self.fmu.getDirectionalDerivative(vu, self.plant.vr([known]), [1.0])
        return out


# ---------------------------------------------------------------------------------------------
# The operating point, the trim, the linearization

def apply_point(session: Session, states: dict, inputs: dict) -> None:
    x = session.states()
    for name, value in states.items():
        x[session.plant.states.index(name)] = value
    session.call("--state " + ", ".join(f"{k}={v!r}" for k, v in states.items()), session.set_states, x)
    for name, value in inputs.items():
        session.call(f"--input {name}={value!r}", session.set, name, value)


def evaluate(session: Session, what: str) -> np.ndarray:
    return session.call(what, session.derivatives)


def trim(session: Session, unknowns: list[str], targets: list[str]) -> dict:
    """Gauss-Newton (with step halving) on the directional derivatives: the unknowns (states or
    inputs, from their current values) that make the target derivatives 0."""
    plant = session.plant
    rows = [plant.derivatives.index(t) for t in targets]

    def current():
        return np.array([session.states()[plant.states.index(n)] if n in plant.states
                         else session.reals([n])[0] for n in unknowns])

    def put(z):
        x = session.states()
        for n, v in zip(unknowns, z):
            if n in plant.states:
                x[plant.states.index(n)] = v
        session.set_states(x)
        for n, v in zip(unknowns, z):
            if n in plant.inputs:
                session.set(n, float(v))

    def residual(z):
        put(z)
        return session.derivatives()[rows]

    z = current()
    r = residual(z)
    start = float(np.linalg.norm(r))
    iterations = 0
    for iterations in range(1, TRIM_ITERATIONS + 1):
        if np.linalg.norm(r) <= EQUILIBRIUM_TOL / 10:
            break
        jac = session.jacobian([plant.derivatives[i] for i in rows], unknowns)
        step = np.linalg.lstsq(jac, -r, rcond=None)[0]
        t = 1.0
        while t > 1e-6:
            try:
                r_new = residual(z + t * step)
            except Exception:  # noqa: BLE001 - a refused trial point: shorten the step
                r_new = None
            if r_new is not None and np.linalg.norm(r_new) < np.linalg.norm(r):
                break
            t /= 2
        else:
            break  # no descent: a least-squares minimum
        z, r = z + t * step, r_new
        if np.linalg.norm(t * step) <= 1e-15 * max(1.0, float(np.linalg.norm(z))):
            break
    put(z)
    r = session.derivatives()[rows]
    jac = session.jacobian([plant.derivatives[i] for i in rows], unknowns)
    result = {"unknowns": dict(zip(unknowns, map(float, z))), "targets": targets,
              "residual": dict(zip(targets, map(float, r))), "start_norm": start,
              "norm": float(np.linalg.norm(r)), "iterations": iterations,
              "rank": int(np.linalg.matrix_rank(jac))}
    if result["norm"] > EQUILIBRIUM_TOL:
        left = ", ".join(f"{t} = {v:.6g}" for t, v in result["residual"].items() if abs(v) > EQUILIBRIUM_TOL)
        raise TrimFailed(
            f"--trim {','.join(unknowns)}: no solution: {len(targets)} conditions "
            f"({', '.join(targets)}), {len(unknowns)} unknowns, the Jacobian of rank {result['rank']}; "
            f"the best choice found ({', '.join(f'{k} = {v:.9g}' for k, v in result['unknowns'].items())}) "
            f"leaves {left} (norm {result['norm']:.6g}, from {start:.6g})"
            + ("; the derivatives do not move with every unknown there: start from other values "
               "(--state/--input NAME=VALUE)" if result["rank"] < len(unknowns) else ""))
    return result


def eigen_table(a: np.ndarray, states: list[str]) -> list[dict]:
    """The eigenvalues sorted by real part (then imaginary), each with the coordinate that
    dominates its eigenvector (the largest |component| among the first half of the states, the
    positions: which angle the mode moves)."""
    lam, vec = np.linalg.eig(a)
    scale = max(1.0, float(np.max(np.abs(lam)))) if lam.size else 1.0
    half = max(1, len(states) // 2)
    rows = []
    for k in sorted(range(len(lam)), key=lambda k: (-lam[k].real, -lam[k].imag)):
        v = lam[k]
        re_, im_ = float(v.real), float(v.imag)
        mode = states[int(np.argmax(np.abs(vec[:half, k])))]
        if abs(v) <= ZERO_TOL * scale:
            rows.append({"re": re_, "im": im_, "kind": "neutral", "unstable": False, "mode": mode})
            continue
        row = {"re": re_, "im": im_, "unstable": re_ > ZERO_TOL * scale, "mode": mode}
        if abs(re_) <= ZERO_TOL * scale:
            row["kind"] = "undamped"
        elif row["unstable"]:
            row["kind"], row["doubling_time"] = "unstable", math.log(2) / re_
        else:
            row["kind"], row["time_constant"] = "stable", 1 / -re_
        if abs(im_) > ZERO_TOL * scale:
            row["period"] = 2 * math.pi / abs(im_)
        rows.append(row)
    return rows


def linearize(session: Session, inputs: list[str]) -> dict:
    p = session.plant
    return {"A": session.jacobian(p.derivatives, p.states), "B": session.jacobian(p.derivatives, inputs),
            "C": session.jacobian(p.outputs, p.states), "D": session.jacobian(p.outputs, inputs)}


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


def trim_hint(session: Session, inputs: list[str], xdot: np.ndarray) -> list[str]:
    """What the inputs can do about der(x) != 0: exact, since the accelerations are affine in
    the torques and in the voltages (docs/spec/motors.md)."""
    p = session.plant
    acc = [d for d, s in zip(p.derivatives, p.states) if s.endswith("_dot")]
    if not acc or not inputs:
        return []
    rows = [p.derivatives.index(a) for a in acc]
    b = session.jacobian(acc, inputs)
    du, *_ = np.linalg.lstsq(b, -xdot[rows], rcond=None)
    left = float(np.linalg.norm(b @ du + xdot[rows]))
    vel = float(np.linalg.norm(np.delete(xdot, rows)))
    out = []
    if vel > EQUILIBRIUM_TOL:
        out.append(f"  the rates are not 0 (norm of the velocity derivatives {vel:.6g}): no input makes this "
                   f"point an equilibrium; --trim can still make the accelerations 0 (a steady motion).")
    if left <= EQUILIBRIUM_TOL * 10:
        out.append(f"  the inputs can hold it: {', '.join(f'{n} = {v:.9g}' for n, v in zip(inputs, du))} "
                   f"make every acceleration 0 (--trim {','.join(inputs)}).")
        return out
    out.append(f"  the inputs {', '.join(inputs)} cannot make all {len(acc)} accelerations 0 here (rank "
               f"{np.linalg.matrix_rank(b)} of {len(acc)}; the best choice leaves a norm of {left:.6g}).")
    lean = [a for a in ("der(beta_dot)", "der(xi_dot)") if a in acc]
    if len(lean) == 2:
        sub = session.jacobian(lean, inputs)
        if np.linalg.matrix_rank(sub) == 2:
            du2, *_ = np.linalg.lstsq(sub, -xdot[[p.derivatives.index(a) for a in lean]], rcond=None)
            out.append(f"  they can make the lean accelerations 0 ({', '.join(f'{n} = {v:.6g}' for n, v in zip(inputs, du2))}"
                       f"; --trim {','.join(inputs)} --trim-zero beta_dot,xi_dot), the wheels then accelerate;"
                       f" or solve for a state instead, e.g. --trim theta --state theta=-1 (docs/linearization.md).")
    return out


# ---------------------------------------------------------------------------------------------

def run(argv) -> int:
    args = parse_args(argv)
    plant = Plant(args.fmu)

    params, states, input_values = {}, {}, {}
    for option, items, wanted, store in (("--set", args.sets, ("parameter",), params),
                                         ("--state", args.states, ("state",), states),
                                         ("--input", args.input_values, ("input",), input_values)):
        for text in items:
            name, value = split_assignment(option, text)
            plant.check(option, name, text, wanted)
            parsed = parse_value(option, plant.variables[name], value)
            if name in store:
                raise UsageError(f"{option} {text}: {name} given twice ({store[name]!r} and {parsed!r})")
            store[name] = parsed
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

    session = Session(plant, params)
    try:
        for name in ("equations", "actuation"):
            if name in plant.variables and name not in params:
                params[name] = session.get_integer(name)
        strategy_inputs = STRATEGY_INPUTS.get(params.get("actuation"), tuple(plant.inputs))
        inputs = chosen if chosen is not None else [n for n in strategy_inputs if n in plant.inputs]
        apply_point(session, states, input_values)
        trim_result = trim(session, unknowns, targets) if unknowns else None
        x = session.states()
        xdot = evaluate(session, "the operating point (" + (", ".join(
            [f"{k}={v!r}" for k, v in {**states, **input_values}.items()]) or "start values") + ")")
        u_all = dict(zip(plant.inputs, session.reals(plant.inputs)))
        mats = linearize(session, inputs)
        eig = eigen_table(mats["A"], plant.states)
        hint = []
        if np.linalg.norm(xdot) > EQUILIBRIUM_TOL:
            hint = trim_hint(session, inputs, xdot) if trim_result is None else [
                f"  the trim made {', '.join(targets)} zero, not the rest of der(x)."]
    finally:
        session.close()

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
