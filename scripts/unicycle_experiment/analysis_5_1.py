"""Experiment 5-1 (torque strategy, feedback linearization): deviations against the analytic
responses b0 (1 + a1 t) e^(-a1 t) and x0 (1 + a2 t) e^(-a2 t), a = sqrt(kp) of the controller
after initialization (kd = 2 sqrt(kp), the critically damped choice of the paper: 9 and 8),
torques, wheel angles."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from experiments import EXPERIMENTS

from .definitions import PLANT
from .master import Result
from .plotting import finish_axes, fmt, plt, savefig


def settling_time(t: np.ndarray, y: np.ndarray, y0: float, tol: float = 0.02) -> float | None:
    """First time after which |y| stays within tol*|y0| (final value 0); None if the last
    sample is still outside the band."""
    outside = np.nonzero(np.abs(y) > tol * abs(y0))[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == len(t) - 1:
        return None
    return float(t[outside[-1] + 1])


def analytic_settling(a: float, tol: float = 0.02) -> float:
    """Solve (1 + a t) e^(-a t) = tol (decreasing for t > 0) by bisection."""
    lo, hi = 0.0, 100.0 / a
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (1 + a * mid) * math.exp(-a * mid) > tol else (lo, mid)
    return 0.5 * (lo + hi)


def poles(res: Result) -> tuple[float, float]:
    """sqrt(kp1), sqrt(kp2): the double poles of the linearized roll and pitch loops, from the
    controller's values after initialization (the experiment's gains when not listed)."""
    e = EXPERIMENTS["5-1"]
    kp = [res.value(f"{e.controller}.{k}") for k in ("kp1", "kp2")]
    kp = [e.gains[k] if v is None else v for k, v in zip(("kp1", "kp2"), kp)]
    return math.sqrt(kp[0]), math.sqrt(kp[1])


def _plot_deviations(res: Result, analytic: dict, out: Path, written: list[str]):
    t = res.t
    for name, sym, fname in [("roll", "β", "roll.png"), ("pitch", "ξ", "pitch.png")]:
        y, ya, a = analytic[sym]
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(t, np.degrees(y), label=f"{sym} (co-simulation)")
        ax.plot(t, np.degrees(ya), "--", label=f"{sym}0 (1 + {a:g}t) e^(−{a:g}t)")
        finish_axes(ax, res, f"{name} deviation {sym} [deg]", f"Experiment 5-1: {name} deviation")
        savefig(fig, out / fname, written)


def _plot_torques(res: Result, out: Path, written: list[str]) -> dict:
    """The plant's applied torques if it reports them, else the controller's commands. Row 0
    holds the values of initialization; the torque applied during step k is in row k+1."""
    t, tq = res.t, {}
    fig, ax = plt.subplots(figsize=(7, 4))
    for sym, short in [("θ", "T_theta"), ("ψ", "T_psi")]:
        applied = res.get(f"{PLANT}.{short}_applied")
        y = applied if applied is not None else res.get(f"FeedbackLinearization.{short}")
        if y is None:
            continue
        tq[short] = y
        ax.plot(t[1:], y[1:], label=f"T_{sym}" + (" (applied)" if applied is not None else ""))
    finish_axes(ax, res, "torque [N m]", "Experiment 5-1: wheel torques")
    savefig(fig, out / "torques.png", written)
    return tq


def _plot_wheels(res: Result, out: Path, written: list[str]):
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(res.t, res[f"{PLANT}.theta"], label="θ (big wheel)")
    ax.plot(res.t, res[f"{PLANT}.psi"], label="ψ (small wheels)")
    finish_axes(ax, res, "wheel angle [rad]", "Experiment 5-1: wheel angles")
    savefig(fig, out / "wheel_angles.png", written)


def analyse(res: Result, out: Path) -> dict:
    t = res.t
    beta, xi = res[f"{PLANT}.beta"], res[f"{PLANT}.xi"]
    # The analytic response starts from the requested initial deviation (so that an FMU that
    # ignored the start value shows up as a deviation).
    b0, x0 = res.requested(f"{PLANT}.beta"), res.requested(f"{PLANT}.xi")
    b0 = float(beta[0]) if b0 is None else b0
    x0 = float(xi[0]) if x0 is None else x0
    a1, a2 = poles(res)
    beta_a = b0 * (1 + a1 * t) * np.exp(-a1 * t)
    xi_a = x0 * (1 + a2 * t) * np.exp(-a2 * t)
    written: list[str] = []
    _plot_deviations(res, {"β": (beta, beta_a, a1), "ξ": (xi, xi_a, a2)}, out, written)
    tq = _plot_torques(res, out, written)
    _plot_wheels(res, out, written)

    def max_dev(t_max):
        m = t <= t_max + 1e-12
        return (float(np.degrees(np.max(np.abs(beta[m] - beta_a[m])))),
                float(np.degrees(np.max(np.abs(xi[m] - xi_a[m])))))

    d3, dall = max_dev(3.0), max_dev(float(t[-1]))
    return {
        "initial_deg": {"requested_beta": math.degrees(b0), "requested_xi": math.degrees(x0),
                        "beta_t0": float(np.degrees(beta[0])), "xi_t0": float(np.degrees(xi[0]))},
        "settling_time_2pct_s": {
            "beta": settling_time(t, beta, b0), "xi": settling_time(t, xi, x0),
            "beta_analytic": analytic_settling(a1), "xi_analytic": analytic_settling(a2),
        },
        "peak_abs_torque_Nm": {k: float(np.max(np.abs(v[1:]))) if len(v) > 1 else None
                               for k, v in tq.items()},
        "torque_source": "plant T_*_applied" if f"{PLANT}.T_theta_applied" in res
        else "controller outputs",
        "max_deviation_from_analytic_deg": {
            "beta_0_3s": d3[0], "xi_0_3s": d3[1],
            "beta_whole_run": dall[0], "xi_whole_run": dall[1],
        },
        "final_deg": {"beta": float(np.degrees(beta[-1])), "xi": float(np.degrees(xi[-1]))},
        "figures": written,
    }


def report(s: dict):
    st, dv, pk = s["settling_time_2pct_s"], s["max_deviation_from_analytic_deg"], \
        s["peak_abs_torque_Nm"]
    print(f"  2 % settling time  beta {fmt(st['beta'], 's')} "
          f"(analytic {fmt(st['beta_analytic'], 's')}),"
          f"  xi {fmt(st['xi'], 's')} (analytic {fmt(st['xi_analytic'], 's')})")
    print(f"  peak |T_theta| {fmt(pk.get('T_theta'), 'N m')},  "
          f"peak |T_psi| {fmt(pk.get('T_psi'), 'N m')}  ({s['torque_source']})")
    for k in ["beta", "xi"]:
        print(f"  max |{k} - analytic| {fmt(dv[k + '_0_3s'], 'deg')} over 3 s, "
              f"{fmt(dv[k + '_whole_run'], 'deg')} over the run")
    print(f"  final beta {fmt(s['final_deg']['beta'], 'deg')}, "
          f"xi {fmt(s['final_deg']['xi'], 'deg')}")
