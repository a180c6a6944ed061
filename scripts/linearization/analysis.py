"""The operating point, the trim and the linearization over an fmu.Session (scripts/linearize.py)."""

from __future__ import annotations

import math

import numpy as np

from .fmu import Session, TrimFailed

#: |der(x)| at or below this (rad/s, rad/s^2) counts as zero: an equilibrium.
EQUILIBRIUM_TOL = 1e-9
#: An eigenvalue within this of 0 (relative to the largest, at least 1) is a neutral mode.
ZERO_TOL = 1e-7
TRIM_ITERATIONS = 60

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


