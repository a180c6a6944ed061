"""Experiment 5-2 (voltage strategy, adaptive fuzzy): membership functions, deviations, fuzzy
estimates, motor voltages."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .definitions import PLANT
from .fmus import Fmu
from .master import Result
from .plotting import finish_axes, fmt, plt, savefig

CTRL = "AdaptiveFuzzy"
# The controller's partition parameters, per fuzzy input: mf_sets_<input>, mf_span_<input>,
# mf_sigma_<input>, mf_centre_<input>, and the switch mf_sigma_from_spacing (declared in
# export/adaptive-fuzzy).
MF_INPUTS = ("angle", "rate")


def membership_layouts(res: Result, ctrl: Fmu) -> dict[str, dict]:
    """{input: {n, span, sigma, centre, unit}} from the controller's values after
    initialization. With mf_sigma_from_spacing (the default) the width is the spacing of the
    centres; where there is no spacing (one set, or span 0) the width is not defined by the
    parameters and the input is left out of the figure."""
    layouts = {}
    from_spacing = res.value(f"{CTRL}.mf_sigma_from_spacing") != 0  # a Boolean, read as 1 or 0
    for key in MF_INPUTS:
        n, span, sigma, centre = (res.value(f"{CTRL}.mf_{k}_{key}")
                                  for k in ("sets", "span", "sigma", "centre"))
        if n is None or span is None:
            continue
        n = int(round(n))
        if from_spacing or sigma is None:
            if n < 2 or span <= 0:
                print(f"  note: {key} partition: {n} set(s) on ±{span:g} with the default "
                      "width; no spacing to draw it with, left out of the figure")
                continue
            sigma = 2 * span / (n - 1)
        layouts[key] = {"n": n, "span": span, "sigma": sigma, "centre": centre or 0.0,
                        "unit": ctrl.unit(f"mf_span_{key}") or ""}
    return layouts


def centres(n: int, span: float) -> np.ndarray:
    if n <= 1:
        return np.zeros(1)
    return span * (2 * np.arange(n) - (n - 1)) / (n - 1)


def _plot_memberships(layouts: dict, out: Path, written: list[str]):
    keys = list(layouts)
    fig, axes = plt.subplots(len(keys), 1, figsize=(7, 2.6 * len(keys)), squeeze=False)
    for ax, key in zip(axes[:, 0], keys):
        L = layouts[key]
        c = L["centre"] + centres(L["n"], L["span"])
        reach = L["span"] + 3 * L["sigma"]
        x = L["centre"] + np.linspace(-reach, reach, 801)
        for i, ci in enumerate(c):
            ax.plot(x, np.exp(-0.5 * ((x - ci) / L["sigma"]) ** 2), label=f"A{i + 1}")
        ax.set_xlabel(f"{key} input [{L['unit']}]")
        ax.set_ylabel("μ")
        ax.set_title(f"{L['n']} Gaussian sets on ±{L['span']:g}, σ = {L['sigma']:g}")
        ax.grid(True, alpha=0.3)
        if L["n"] <= 9:
            ax.legend(fontsize="small", ncol=min(L["n"], 5))
    fig.suptitle("Experiment 5-2: membership functions of the fuzzy sets")
    savefig(fig, out / "membership_functions.png", written)


def _plot_pair(res: Result, series, ylabel, title, out: Path, fname, written, skip_row0=True):
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    first = 1 if skip_row0 else 0
    for ax, (k, y) in zip(axes, series):
        if y is not None:
            ax.plot(res.t[first:], y[first:])
        finish_axes(ax, res, ylabel.format(k=k), legend=False)
    fig.suptitle(title)
    savefig(fig, out / fname, written)


def _plot_voltages(res: Result, v_max, out: Path, written: list[str]) -> dict:
    t, volt = res.t, {}
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, k in zip(axes, ["1", "2"]):
        v, vu = res.get(f"{CTRL}.v{k}"), res.get(f"{CTRL}.v{k}_unsat")
        if vu is not None:
            ax.plot(t[1:], vu[1:], color="0.6", lw=0.8, label=f"v{k} unsaturated")
        if v is not None:
            volt[k] = v
            ax.plot(t[1:], v[1:], label=f"v{k}")
        if v_max is not None:
            for s in (-1, 1):
                ax.axhline(s * v_max, color="k", lw=0.6, ls="--")
        finish_axes(ax, res, f"motor {k} voltage [V]")
        if vu is not None and v_max is not None and np.nanmax(np.abs(vu)) > 4 * v_max:
            ax.set_ylim(-2 * v_max, 2 * v_max)
    fig.suptitle("Experiment 5-2: motor voltages")
    savefig(fig, out / "voltages.png", written)
    return volt


def _time_saturated(res: Result, volt: dict, v_max, step: float) -> dict:
    saturated = {}
    for k in ["1", "2"]:
        flag, source = res.get(f"{CTRL}.saturated{k}"), "saturated flag"
        if flag is None and k in volt and v_max is not None:
            flag, source = (np.abs(volt[k]) >= v_max * (1 - 1e-9)).astype(float), "|v| >= v_max"
        if flag is not None:
            # Row k+1 holds the output computed in step k, applied for one step of length h.
            saturated[f"motor{k}"] = {"time_s": float(np.sum(flag[1:] != 0) * step),
                                      "source": source}
    return saturated


def analyse(res: Result, ctrl: Fmu, out: Path, step: float) -> dict:
    t = res.t
    written: list[str] = []
    layouts = membership_layouts(res, ctrl)
    if layouts:
        _plot_memberships(layouts, out, written)
    beta, xi = res[f"{PLANT}.beta"], res[f"{PLANT}.xi"]
    _plot_pair(res, [("roll β", np.degrees(beta)), ("pitch ξ", np.degrees(xi))], "{k} [deg]",
               "Experiment 5-2: deviations", out, "deviations.png", written, skip_row0=False)
    _plot_pair(res, [(k, res.get(f"{CTRL}.F{k}_hat")) for k in "12"], "F̂{k} [V]",
               "Experiment 5-2: fuzzy estimates F̂1, F̂2", out, "fuzzy_estimates.png", written)
    v_max = res.value(f"{CTRL}.v_max")
    volt = _plot_voltages(res, v_max, out, written)
    t_end = float(t[-1])
    last1, last2 = t >= t_end - 1.0 - 1e-12, t >= t_end - 2.0 - 1e-12
    unsat = {f"motor{k}": float(np.max(np.abs(res[f"{CTRL}.v{k}_unsat"][1:])))
             for k in "12" if f"{CTRL}.v{k}_unsat" in res and len(t) > 1}
    return {
        "initial_deg": {"beta": math.degrees(beta[0]), "xi": math.degrees(xi[0])},
        "final_mean_abs_deg_last_1s": {
            "beta": float(np.degrees(np.mean(np.abs(beta[last1])))),
            "xi": float(np.degrees(np.mean(np.abs(xi[last1])))),
        },
        "time_saturated": _time_saturated(res, volt, v_max, step),
        "mean_abs_voltage_last_2s_V": {f"motor{k}": float(np.mean(np.abs(v[last2])))
                                       for k, v in volt.items()},
        "max_abs_voltage_V": {f"motor{k}": float(np.max(np.abs(v[1:]))) if len(v) > 1 else None
                              for k, v in volt.items()},
        "max_abs_unsaturated_voltage_V": unsat,
        "v_max_V": v_max,
        "membership_layouts": layouts,
        "figures": written,
    }


def report(s: dict):
    f = s["final_mean_abs_deg_last_1s"]
    print(f"  mean |beta| over the last second {fmt(f['beta'], 'deg')}, "
          f"mean |xi| {fmt(f['xi'], 'deg')}")
    for m in ["motor1", "motor2"]:
        sat = s["time_saturated"].get(m)
        print(f"  {m}: saturated {fmt(sat['time_s'] if sat else None, 's')}"
              f"{' (' + sat['source'] + ')' if sat else ''}, "
              f"mean |v| over the last 2 s {fmt(s['mean_abs_voltage_last_2s_V'].get(m), 'V')}, "
              f"max |v| {fmt(s['max_abs_voltage_V'].get(m), 'V')}, "
              f"max |v_unsat| {fmt(s['max_abs_unsaturated_voltage_V'].get(m), 'V')}")
