#!/usr/bin/env python3
"""Run the paper's experiments 5-1 and 5-2 with cosim-master and the project's FMUs.

    experiment.py --experiment 5-1|5-2 [--model printed|consistent] [--out DIR]
                  [--master PATH] [--fmu-dir DIR] [--set INSTANCE.VAR=VALUE ...]

5-1  torque strategy: FeedbackLinearization then UnicyclePlant (Gauss-Seidel), h = 1 ms, 5 s,
     UnicyclePlant.actuation = 1, beta0 = xi0 = 22.5 deg, kp1 = 81, kd1 = 18, kp2 = 64, kd2 = 16.
     Figures: roll and pitch deviations with the analytic responses b0 (1 + 9t) e^(-9t) and
     x0 (1 + 8t) e^(-8t), wheel torques, wheel angles.
5-2  voltage strategy: AdaptiveFuzzy then UnicyclePlant, h = 1 ms, 10 s, actuation = 2,
     beta0 = xi0 = 11 deg, kp = 400, kd = 40, gamma = (1000, 20), v_max = 50 V, disturbance
     d_amplitude = 10 V at d_omega (default 2*pi*0.5 rad/s, option --d-omega).
     Figures: membership functions (from the controller's mf_* parameters), deviations,
     F1_hat and F2_hat, motor voltages (saturated and unsaturated).

--model consistent sets model=2 on every FMU that declares a `model` parameter. Extra --set
values override the presets. Results go to DIR (default out/<experiment>-<model>/ in the
repository): result.csv, master.log, PNG figures, summary.json; the summary is also printed.
Exit status: 0 (also when the robot falls: the master's fmi2Discard exit code 3 is reported in
the summary), 1 on errors.

Run with the project venv: .venv/bin/python scripts/experiment.py --experiment 5-1
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
DEFAULT_MASTER = REPO / "target" / "release" / "cosim-master"
DEFAULT_FMU_DIR = REPO / "target" / "fmu"
PLANT = "UnicyclePlant"
EXIT_DISCARD = 3


# --------------------------------------------------------------------------------------------
# modelDescription.xml


@dataclass
class Variable:
    name: str
    causality: str
    variability: str
    type: str  # Real, Integer, Boolean, String, Enumeration
    start: str | None
    unit: str | None = None


@dataclass
class Fmu:
    path: Path
    model_identifier: str
    variables: dict[str, Variable] = field(default_factory=dict)

    def has(self, name: str, causality: str | None = None) -> bool:
        v = self.variables.get(name)
        return v is not None and (causality is None or v.causality == causality)

    def start(self, name: str) -> float | None:
        v = self.variables.get(name)
        if v is None or v.start is None:
            return None
        if v.type == "Boolean":
            return 1.0 if v.start.strip().lower() in ("true", "1") else 0.0
        try:
            return float(v.start)
        except ValueError:
            return None


def read_fmu(path: Path) -> Fmu:
    """Read modelDescription.xml from inside the .fmu archive."""
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    cs = root.find("CoSimulation")
    if cs is None:
        raise SystemExit(f"error: {path}: no <CoSimulation> element")
    fmu = Fmu(path=path, model_identifier=cs.get("modelIdentifier", path.stem))
    mv = root.find("ModelVariables")
    for sv in mv.findall("ScalarVariable") if mv is not None else []:
        typ = next(iter(sv), None)
        fmu.variables[sv.get("name")] = Variable(
            name=sv.get("name"),
            causality=sv.get("causality", "local"),
            variability=sv.get("variability", "continuous"),
            type=typ.tag if typ is not None else "?",
            start=typ.get("start") if typ is not None else None,
            unit=typ.get("unit") if typ is not None else None,
        )
    return fmu


# --------------------------------------------------------------------------------------------
# Experiment definitions


@dataclass
class Experiment:
    name: str
    fmus: list[str]  # file stems in --fmu-dir, in Gauss-Seidel order
    step: float
    stop: float
    sets: dict[str, str]  # "Instance.var" -> value


def experiment_definition(args) -> Experiment:
    if args.experiment == "5-1":
        b0 = repr(math.radians(22.5))
        return Experiment(
            name="5-1",
            fmus=["FeedbackLinearization", PLANT],
            step=1e-3,
            stop=5.0,
            sets={
                f"{PLANT}.actuation": "1",
                f"{PLANT}.beta": b0,
                f"{PLANT}.xi": b0,
                "FeedbackLinearization.kp1": "81",
                "FeedbackLinearization.kd1": "18",
                "FeedbackLinearization.kp2": "64",
                "FeedbackLinearization.kd2": "16",
            },
        )
    b0 = repr(math.radians(11.0))
    return Experiment(
        name="5-2",
        fmus=["AdaptiveFuzzy", PLANT],
        step=1e-3,
        stop=10.0,
        sets={
            f"{PLANT}.actuation": "2",
            f"{PLANT}.beta": b0,
            f"{PLANT}.xi": b0,
            f"{PLANT}.d_amplitude": "10",
            f"{PLANT}.d_omega": repr(args.d_omega),
            "AdaptiveFuzzy.kp1": "400",
            "AdaptiveFuzzy.kd1": "40",
            "AdaptiveFuzzy.kp2": "400",
            "AdaptiveFuzzy.kd2": "40",
            "AdaptiveFuzzy.gamma1": "1000",
            "AdaptiveFuzzy.gamma2": "20",
            "AdaptiveFuzzy.v_max": "50",
        },
    )


# --------------------------------------------------------------------------------------------
# Running the master and reading its result


@dataclass
class Result:
    columns: list[str]
    data: np.ndarray  # rows x columns
    exit_code: int
    discard_time: float | None
    stderr: str

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"column {name} not in the result") from None

    def get(self, name: str):
        return self[name] if name in self else None

    @property
    def t(self) -> np.ndarray:
        return self["time"]


def load_csv(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return header, data


def run_master(master: Path, fmus: list[Fmu], exp: Experiment, sets: dict[str, str],
               out_dir: Path, algorithm: str) -> Result:
    csv = out_dir / "result.csv"
    cmd = [str(master)]
    for f in fmus:
        cmd += ["--fmu", str(f.path)]
    cmd += ["--step", repr(exp.step), "--stop", repr(exp.stop), "--algorithm", algorithm]
    if sets:
        cmd += ["--set"] + [f"{k}={v}" for k, v in sets.items()]
    cmd += ["--out", str(csv)]
    print("$ " + shlex.join(cmd), flush=True)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    (out_dir / "master.log").write_text(
        "$ " + shlex.join(cmd) + "\n" + f"exit code {proc.returncode}\n"
        + "--- stdout\n" + proc.stdout + "--- stderr\n" + proc.stderr)
    if proc.returncode not in (0, EXIT_DISCARD):
        raise SystemExit(f"error: cosim-master exited with code {proc.returncode} "
                         f"(see {out_dir / 'master.log'})")
    discard_time = None
    if proc.returncode == EXIT_DISCARD:
        m = re.search(r"fmi2DoStep\(t = ([^,]+),", proc.stderr)
        discard_time = float(m.group(1)) if m else float("nan")
        m = re.search(r"last successful time = ([-+0-9.eE]+)", proc.stderr)
        if m:
            discard_time = float(m.group(1))
    header, data = load_csv(csv)
    return Result(header, data, proc.returncode, discard_time, proc.stderr)


# --------------------------------------------------------------------------------------------
# Metrics


def settling_time(t: np.ndarray, y: np.ndarray, y0: float, tol: float = 0.02) -> float | None:
    """First time after which |y| stays within tol*|y0| (final value 0); None if the last
    sample is still outside the band."""
    band = tol * abs(y0)
    outside = np.nonzero(np.abs(y) > band)[0]
    if outside.size == 0:
        return float(t[0])
    last = outside[-1]
    if last == len(t) - 1:
        return None
    return float(t[last + 1])


def analytic_settling(a: float, tol: float = 0.02) -> float:
    """Solve (1 + a t) e^(-a t) = tol (decreasing for t > 0) by bisection."""
    lo, hi = 0.0, 100.0 / a
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (1 + a * mid) * math.exp(-a * mid) > tol:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def fmt(x, unit="", digits=4):
    if x is None:
        return "n/a"
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return f"{x:.{digits}g}{(' ' + unit) if unit else ''}"


def savefig(fig, path: Path, written: list[str]):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    written.append(path.name)


def mark_discard(ax, res: Result):
    if res.discard_time is not None:
        ax.axvline(res.discard_time, color="red", lw=0.8, ls=":", label="fmi2Discard")


# --------------------------------------------------------------------------------------------
# Experiment 5-1


def analyse_5_1(res: Result, exp: Experiment, sets: dict[str, str], out: Path) -> dict:
    t = res.t
    beta, xi = res[f"{PLANT}.beta"], res[f"{PLANT}.xi"]
    # The analytic response starts from the requested initial deviation (so that an FMU that
    # ignored the start value shows up as a deviation), else from the first row.
    b0 = float(sets.get(f"{PLANT}.beta", beta[0]))
    x0 = float(sets.get(f"{PLANT}.xi", xi[0]))
    beta_a = b0 * (1 + 9 * t) * np.exp(-9 * t)
    xi_a = x0 * (1 + 8 * t) * np.exp(-8 * t)
    written: list[str] = []

    for name, y, ya, sym, a, fname in [
        ("roll", beta, beta_a, "β", 9, "roll.png"),
        ("pitch", xi, xi_a, "ξ", 8, "pitch.png"),
    ]:
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(t, np.degrees(y), label=f"{sym} (co-simulation)")
        ax.plot(t, np.degrees(ya), "--", label=f"{sym}0 (1 + {a}t) e^(−{a}t)")
        mark_discard(ax, res)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"{name} deviation {sym} [deg]")
        ax.set_title(f"Experiment 5-1: {name} deviation")
        ax.grid(True, alpha=0.3)
        ax.legend()
        savefig(fig, out / fname, written)

    # Torques: the plant's applied torques if it reports them, else the controller's commands.
    # Row 0 holds the values of initialization; the torque applied during step k is in row k+1.
    tq = {}
    fig, ax = plt.subplots(figsize=(7, 4))
    for sym, short in [("θ", "T_theta"), ("ψ", "T_psi")]:
        applied = res.get(f"{PLANT}.{short}_applied")
        command = res.get(f"FeedbackLinearization.{short}")
        y = applied if applied is not None else command
        if y is None:
            continue
        tq[short] = y
        ax.plot(t[1:], y[1:], label=f"T_{sym}" + (" (applied)" if applied is not None else ""))
    mark_discard(ax, res)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("torque [N m]")
    ax.set_title("Experiment 5-1: wheel torques")
    ax.grid(True, alpha=0.3)
    ax.legend()
    savefig(fig, out / "torques.png", written)

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, res[f"{PLANT}.theta"], label="θ (big wheel)")
    ax.plot(t, res[f"{PLANT}.psi"], label="ψ (small wheels)")
    mark_discard(ax, res)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("wheel angle [rad]")
    ax.set_title("Experiment 5-1: wheel angles")
    ax.grid(True, alpha=0.3)
    ax.legend()
    savefig(fig, out / "wheel_angles.png", written)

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
            "beta_analytic": analytic_settling(9.0), "xi_analytic": analytic_settling(8.0),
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


def print_5_1(s: dict):
    st = s["settling_time_2pct_s"]
    dv = s["max_deviation_from_analytic_deg"]
    print(f"  2 % settling time  beta {fmt(st['beta'], 's')} (analytic {fmt(st['beta_analytic'], 's')}),"
          f"  xi {fmt(st['xi'], 's')} (analytic {fmt(st['xi_analytic'], 's')})")
    pk = s["peak_abs_torque_Nm"]
    print(f"  peak |T_theta| {fmt(pk.get('T_theta'), 'N m')},  peak |T_psi| {fmt(pk.get('T_psi'), 'N m')}"
          f"  ({s['torque_source']})")
    print(f"  max |beta - analytic| {fmt(dv['beta_0_3s'], 'deg')} over 3 s, "
          f"{fmt(dv['beta_whole_run'], 'deg')} over the run")
    print(f"  max |xi - analytic|   {fmt(dv['xi_0_3s'], 'deg')} over 3 s, "
          f"{fmt(dv['xi_whole_run'], 'deg')} over the run")
    print(f"  final beta {fmt(s['final_deg']['beta'], 'deg')}, xi {fmt(s['final_deg']['xi'], 'deg')}")


# --------------------------------------------------------------------------------------------
# Experiment 5-2

_KIND_WORDS = {
    "n": "n", "sets": "n", "nsets": "n", "n_sets": "n", "count": "n", "num": "n",
    "number": "n", "num_sets": "n",
    "span": "span", "range": "span", "half_width": "span", "halfwidth": "span", "max": "span",
    "sigma": "sigma", "width": "sigma", "std": "sigma", "sd": "sigma",
    "centre": "centre", "center": "centre", "offset": "centre",
}


def membership_layout(ctrl: Fmu, sets: dict[str, str]) -> dict[str, dict]:
    """Group the controller's mf_* parameters into per-input layouts {input: {n, span, sigma}}.

    A parameter name is mf_<kind>[_<input>] or mf_[<input>_]<kind> with kind one of the words
    in _KIND_WORDS (n/sets/count, span/range, sigma/width, centre/offset); an empty input means
    'all inputs'.
    Values come from the start values in modelDescription.xml unless --set overrides them; a
    sigma <= 0 means the controller's default, the spacing of the centres."""
    kinds = sorted(_KIND_WORDS, key=len, reverse=True)
    groups: dict[str, dict[str, float]] = {}
    for name, v in ctrl.variables.items():
        if not name.startswith("mf_") or v.causality != "parameter":
            continue
        override = sets.get(f"{ctrl.model_identifier}.{name}")
        value = float(override) if override is not None else ctrl.start(name)
        if value is None:
            continue
        rest = name[3:]
        key = kind = None
        for k in kinds:
            if rest == k:
                key, kind = "", _KIND_WORDS[k]
            elif rest.startswith(k + "_"):
                key, kind = rest[len(k) + 1:], _KIND_WORDS[k]
            elif rest.endswith("_" + k):
                key, kind = rest[: -len(k) - 1], _KIND_WORDS[k]
            if kind:
                break
        if kind is None:
            print(f"  note: parameter {name} not understood as a membership-function layout")
            continue
        groups.setdefault(key, {})[kind] = value
        if kind == "span" and v.unit:
            groups[key]["unit"] = v.unit
    shared = groups.pop("", {})
    if not groups and shared:
        groups["input"] = {}
    for g in groups.values():
        for k, v in shared.items():
            g.setdefault(k, v)
    layouts = {}
    for key, g in groups.items():
        if "n" not in g or "span" not in g:
            print(f"  note: membership layout for '{key}' incomplete ({g}); skipped")
            continue
        n = int(round(g["n"]))
        if g.get("sigma", 0.0) <= 0:  # the controller's default: sigma = spacing of the centres
            g["sigma"] = 2 * g["span"] / (n - 1) if n > 1 and g["span"] > 0 else max(1.0, g["span"])
        layouts[key] = {"n": n, "span": g["span"], "sigma": g["sigma"], "centre": g.get("centre", 0.0)}
        if "unit" in g:
            layouts[key]["unit"] = g["unit"]
    return layouts


def centres(n: int, span: float) -> np.ndarray:
    if n <= 1:
        return np.zeros(1)
    m = n - 1
    return span * (2 * np.arange(n) - m) / m


def plot_memberships(layouts: dict, out: Path, written: list[str]):
    keys = list(layouts)
    fig, axes = plt.subplots(len(keys), 1, figsize=(7, 2.6 * len(keys)), squeeze=False)
    for ax, key in zip(axes[:, 0], keys):
        L = layouts[key]
        c = L["centre"] + centres(L["n"], L["span"])
        x = L["centre"] + np.linspace(-L["span"] - 3 * L["sigma"], L["span"] + 3 * L["sigma"], 801)
        for i, ci in enumerate(c):
            ax.plot(x, np.exp(-0.5 * ((x - ci) / L["sigma"]) ** 2), label=f"A{i + 1}")
        unit = L.get("unit") or ("rad/s" if "dot" in key or "rate" in key else "rad")
        ax.set_xlabel(f"{key} input [{unit}]" if key != "input" else "input")
        ax.set_ylabel("μ")
        ax.set_title(f"{L['n']} Gaussian sets on ±{L['span']:g}, σ = {L['sigma']:g}")
        ax.grid(True, alpha=0.3)
        if L["n"] <= 9:
            ax.legend(fontsize="small", ncol=min(L["n"], 5))
    fig.suptitle("Experiment 5-2: membership functions of the fuzzy sets")
    savefig(fig, out / "membership_functions.png", written)


def analyse_5_2(res: Result, fmus: dict[str, Fmu], sets: dict[str, str], out: Path,
                step: float) -> dict:
    ctrl = fmus["AdaptiveFuzzy"]
    t = res.t
    written: list[str] = []
    layouts = membership_layout(ctrl, sets)
    if layouts:
        plot_memberships(layouts, out, written)
    else:
        print("  note: the controller declares no mf_* layout parameters: "
              "membership-function figure skipped")

    beta, xi = res[f"{PLANT}.beta"], res[f"{PLANT}.xi"]
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, y, sym, name in [(axes[0], beta, "β", "roll"), (axes[1], xi, "ξ", "pitch")]:
        ax.plot(t, np.degrees(y))
        mark_discard(ax, res)
        ax.set_ylabel(f"{name} {sym} [deg]")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("time [s]")
    fig.suptitle("Experiment 5-2: deviations")
    savefig(fig, out / "deviations.png", written)

    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, k in zip(axes, ["1", "2"]):
        y = res.get(f"AdaptiveFuzzy.F{k}_hat")
        if y is not None:
            ax.plot(t[1:], y[1:])
        mark_discard(ax, res)
        ax.set_ylabel(f"F̂{k} [V]")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("time [s]")
    fig.suptitle("Experiment 5-2: fuzzy estimates F̂1, F̂2")
    savefig(fig, out / "fuzzy_estimates.png", written)

    v_max = None
    if "AdaptiveFuzzy.v_max" in sets:
        v_max = float(sets["AdaptiveFuzzy.v_max"])
    elif ctrl.start("v_max") is not None:
        v_max = ctrl.start("v_max")
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    volt = {}
    for ax, k in zip(axes, ["1", "2"]):
        v = res.get(f"AdaptiveFuzzy.v{k}")
        vu = res.get(f"AdaptiveFuzzy.v{k}_unsat")
        if vu is not None:
            ax.plot(t[1:], vu[1:], color="0.6", lw=0.8, label=f"v{k} unsaturated")
        if v is not None:
            volt[k] = v
            ax.plot(t[1:], v[1:], label=f"v{k}")
        if v_max is not None:
            for s in (-1, 1):
                ax.axhline(s * v_max, color="k", lw=0.6, ls="--")
        mark_discard(ax, res)
        ax.set_ylabel(f"motor {k} voltage [V]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
        if vu is not None and v_max is not None and np.nanmax(np.abs(vu)) > 4 * v_max:
            ax.set_ylim(-2 * v_max, 2 * v_max)
    axes[1].set_xlabel("time [s]")
    fig.suptitle("Experiment 5-2: motor voltages")
    savefig(fig, out / "voltages.png", written)

    t_end = float(t[-1])
    last1 = t >= t_end - 1.0 - 1e-12
    last2 = t >= t_end - 2.0 - 1e-12
    saturated = {}
    for k in ["1", "2"]:
        flag = res.get(f"AdaptiveFuzzy.saturated{k}")
        source = "saturated flag"
        if flag is None and k in volt and v_max is not None:
            flag = (np.abs(volt[k]) >= v_max * (1 - 1e-9)).astype(float)
            source = "|v| >= v_max"
        if flag is not None:
            # Row k+1 holds the output computed in step k, applied for one step of length h.
            saturated[f"motor{k}"] = {"time_s": float(np.sum(flag[1:] != 0) * step),
                                      "source": source}
    return {
        "initial_deg": {"beta": math.degrees(beta[0]), "xi": math.degrees(xi[0])},
        "final_mean_abs_deg_last_1s": {
            "beta": float(np.degrees(np.mean(np.abs(beta[last1])))),
            "xi": float(np.degrees(np.mean(np.abs(xi[last1])))),
        },
        "time_saturated": saturated,
        "mean_abs_voltage_last_2s_V": {f"motor{k}": float(np.mean(np.abs(v[last2])))
                                       for k, v in volt.items()},
        "max_abs_voltage_V": {f"motor{k}": float(np.max(np.abs(v[1:]))) if len(v) > 1 else None
                              for k, v in volt.items()},
        "max_abs_unsaturated_voltage_V": {
            f"motor{k}": float(np.max(np.abs(res[f"AdaptiveFuzzy.v{k}_unsat"][1:])))
            for k in ["1", "2"] if f"AdaptiveFuzzy.v{k}_unsat" in res and len(t) > 1},
        "v_max_V": v_max,
        "membership_layouts": layouts,
        "figures": written,
    }


def print_5_2(s: dict):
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


# --------------------------------------------------------------------------------------------


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--experiment", default="5-1", choices=["5-1", "5-2"])
    p.add_argument("--model", default="printed", choices=["printed", "consistent"],
                   help="consistent: set model=2 on every FMU that has a `model` parameter")
    p.add_argument("--out", type=Path, help="output directory [out/<experiment>-<model>/]")
    p.add_argument("--master", type=Path, default=DEFAULT_MASTER,
                   help=f"cosim-master binary [{DEFAULT_MASTER.relative_to(REPO)}]")
    p.add_argument("--fmu-dir", type=Path, default=DEFAULT_FMU_DIR,
                   help=f"directory of the .fmu files [{DEFAULT_FMU_DIR.relative_to(REPO)}]")
    p.add_argument("--algorithm", default="gauss-seidel", choices=["gauss-seidel", "jacobi"])
    p.add_argument("--step", type=float, help="communication step [1e-3 s]")
    p.add_argument("--stop", type=float, help="stop time [5 s for 5-1, 10 s for 5-2]")
    p.add_argument("--d-omega", type=float, default=2 * math.pi * 0.5,
                   help="5-2 disturbance angular frequency in rad/s [2*pi*0.5 = pi]")
    p.add_argument("--set", dest="sets", nargs="+", action="extend", default=[],
                   metavar="INSTANCE.VAR=VALUE", help="extra start values (override presets)")
    p.add_argument("--csv", type=Path,
                   help="analyse this existing result CSV instead of running the master")
    args = p.parse_args(argv)

    exp = experiment_definition(args)
    if args.step is not None:
        exp.step = args.step
    if args.stop is not None:
        exp.stop = args.stop
    out = args.out or (REPO / "out" / f"{exp.name}-{args.model}")
    out.mkdir(parents=True, exist_ok=True)

    fmus: dict[str, Fmu] = {}
    for stem in exp.fmus:
        path = args.fmu_dir / f"{stem}.fmu"
        if not path.is_file():
            print(f"error: {path} not found (build the FMUs with "
                  f"`cargo run --release -p fmu-pack`)", file=sys.stderr)
            return 1
        fmu = read_fmu(path)
        fmus[fmu.model_identifier] = fmu
    missing = [n for n in ["AdaptiveFuzzy" if exp.name == "5-2" else "FeedbackLinearization", PLANT]
               if n not in fmus]
    if missing:
        print(f"error: expected instances {missing}, found {list(fmus)}", file=sys.stderr)
        return 1

    sets = dict(exp.sets)
    model_values = {}
    for inst, f in fmus.items():
        if f.has("model", "parameter"):
            if args.model == "consistent":
                sets[f"{inst}.model"] = "2"
            model_values[inst] = int(float(sets.get(f"{inst}.model", f.start("model") or 0)))
    if args.model == "consistent" and not model_values:
        print("error: --model consistent, but no FMU declares a `model` parameter", file=sys.stderr)
        return 1
    for s in args.sets:
        if "=" not in s or "." not in s.split("=", 1)[0]:
            print(f"error: --set {s}: expected INSTANCE.VAR=VALUE", file=sys.stderr)
            return 1
        k, v = s.split("=", 1)
        sets[k.strip()] = v.strip()
    unknown = [k for k in sets if k.split(".", 1)[0] not in fmus
               or not fmus[k.split(".", 1)[0]].has(k.split(".", 1)[1])]
    if unknown:
        print(f"error: variables not declared by the FMUs: {', '.join(unknown)}", file=sys.stderr)
        return 1

    if args.csv:
        header, data = load_csv(args.csv)
        res = Result(header, data, 0, None, "")
        command = None
    else:
        if not args.master.is_file():
            print(f"error: {args.master} not found (cargo build --release -p cosim-master)",
                  file=sys.stderr)
            return 1
        res = run_master(args.master, list(fmus.values()), exp, sets, out, args.algorithm)
        command = (out / "master.log").read_text().splitlines()[0][2:]
    if len(res.t) == 0:
        print("error: the result has no rows", file=sys.stderr)
        return 1

    print(f"\nExperiment {exp.name}, model {args.model} "
          f"({', '.join(f'{k}.model={v}' for k, v in model_values.items()) or 'no model parameter'})")
    if res.discard_time is not None:
        print(f"  the run stopped: fmi2Discard, last successful time {fmt(res.discard_time, 's')} "
              f"(the robot fell or left the model's domain); metrics below use the rows up to "
              f"t = {fmt(float(res.t[-1]), 's')}")
    else:
        print(f"  completed to t = {fmt(float(res.t[-1]), 's')} ({len(res.t) - 1} steps)")

    if exp.name == "5-1":
        metrics = analyse_5_1(res, exp, sets, out)
        print_5_1(metrics)
    else:
        metrics = analyse_5_2(res, fmus, sets, out, exp.step)
        print_5_2(metrics)

    summary = {
        "experiment": exp.name,
        "model": args.model,
        "model_parameter": model_values,
        "algorithm": args.algorithm,
        "step_s": exp.step,
        "stop_s": exp.stop,
        "start_values": sets,
        "d_omega_rad_s": args.d_omega if exp.name == "5-2" else None,
        "master_command": command,
        "master_exit_code": res.exit_code,
        "completed": res.discard_time is None,
        "discard_last_successful_time_s": res.discard_time,
        "end_time_s": float(res.t[-1]),
        "csv": "result.csv" if not args.csv else str(args.csv),
        **metrics,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"  wrote {out}/: {', '.join(metrics['figures'])}, summary.json"
          + (", result.csv, master.log" if not args.csv else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
