"""Figures of a study table, one look each: success rate against the uncertainty level (95 % Wilson
intervals, x ticks only at the levels studied), the distribution of the largest deviation over the
last second (falls counted apart), the success rate against the success threshold, 2 % settling
times (runs where both angles settled) and the actuation peaks against the motors' limit.
FL is blue, AF red in every figure; printed dashed, consistent solid.

    PYTHONPATH=. .venv/bin/python -m study.figures DIR/results.parquet --out docs/study
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .spec import stall_torque  # noqa: E402
from .summary import summarize  # noqa: E402

COLOR = {"FL": "C0", "AF": "C3"}
LINE = {"printed": "--", "consistent": "-"}
ORDER = ("fl-printed", "fl-consistent", "af-printed", "af-consistent")
#: The nominal motors' stall torque at 50 V, k_m 50 / (R_a n_gear) = 31.25 N m (docs/study.md).
NOMINAL_STALL = stall_torque(50.0, {"k_m": 0.26, "R_a": 1.6, "n_gear": 0.26})


def _configs(df):
    return [c for c in ORDER if c in set(df["config"])]


def _style(config: str) -> dict:
    short, model = config.split("-")
    return {"color": COLOR[short.upper()], "ls": LINE[model]}


def _levels(df) -> list[float]:
    return sorted(float(v) for v in df["level"].dropna().unique())


def _level_axis(ax, levels) -> None:
    ax.set_xticks(levels, [f"±{lv:g} %" for lv in levels])
    ax.set_xlim(levels[0] - 3, levels[-1] + 3)
    ax.set_xlabel("uncertainty: every robot and motor parameter uniform within ± level")


def success_rate(df: pd.DataFrame, path: Path, threshold_deg: float) -> None:
    s = pd.DataFrame(summarize(df))
    levels = _levels(df)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, config in enumerate(_configs(df)):
        g = s[s["config"] == config].sort_values("level_pct")
        x = g["level_pct"].to_numpy() + (i - 1.5) * 0.4  # apart, so the bars do not hide each other
        lo = np.array([c[0] for c in g["ci95"]])
        hi = np.array([c[1] for c in g["ci95"]])
        y = g["success_rate"].to_numpy()
        ax.errorbar(x, y, yerr=np.maximum(0.0, [y - lo, hi - y]), marker="o", capsize=4, **_style(config),
                    label=f"{config} ({g['runs'].iloc[0]} runs a level)")
    _level_axis(ax, levels)
    ax.set_ylabel(f"success rate (no fall, |β|, |ξ| ≤ {threshold_deg:g}° over the last second)")
    ax.set_ylim(-0.03, 1.03)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title("Success rate with 95 % Wilson intervals")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _deviation_deg(g: pd.DataFrame) -> np.ndarray:
    """Largest |β|, |ξ| over the last second in degrees; a fall (or any failure) is +inf."""
    dev = np.degrees(g["max_abs_dev_last_1s"].to_numpy(dtype=float))
    return np.where(g["outcome"].to_numpy() == "ok", dev, math.inf)


def deviation(df: pd.DataFrame, path: Path, threshold_deg: float) -> None:
    levels = _levels(df)
    models = [m for m in ("printed", "consistent") if m in set(df["model"])]
    fig, axes = plt.subplots(1, len(models), figsize=(6 * len(models), 4.4), squeeze=False)
    finite = _deviation_deg(df)
    finite = finite[np.isfinite(finite) & (finite > 0)]
    floor = max(finite.min(), 1e-6) if len(finite) else 1e-6
    for ax, model in zip(axes[0], models):
        shorts = [c.split("-")[0] for c in _configs(df) if c.endswith(model)]
        for i, lv in enumerate(levels):
            for j, short in enumerate(shorts):
                g = df[(df["level"] == lv) & (df["config"] == f"{short}-{model}")]
                d = _deviation_deg(g)
                ok = np.maximum(d[np.isfinite(d)], floor)
                pos = 3 * i + j
                if len(ok):
                    b = ax.boxplot([ok], positions=[pos], widths=0.7, whis=(0, 100),
                                   patch_artist=True)
                    b["boxes"][0].set(facecolor=COLOR[short.upper()], alpha=0.35)
                fell = int(np.isinf(d).sum())
                ax.annotate(f"{fell}\nfell" if fell else "", (pos, 1), xycoords=("data", "axes fraction"),
                            xytext=(0, -4), textcoords="offset points", ha="center", va="top",
                            fontsize="x-small", color=COLOR[short.upper()])
        ax.axhline(threshold_deg, color="k", lw=0.8)
        ax.text(3 * len(levels) - 1.2, threshold_deg, f" {threshold_deg:g}° success line",
                va="bottom", ha="right", fontsize="x-small")
        ax.set_yscale("log")
        ax.set_ylim(floor / 3, 360)
        ax.set_xticks([3 * i + 0.5 for i in range(len(levels))], [f"±{lv:g} %" for lv in levels])
        ax.set_xlim(-1, 3 * len(levels) - 1)
        ax.set_title(f"{model} model ({', '.join(s.upper() for s in shorts)}: "
                     f"{' / '.join(COLOR[s.upper()].replace('C0', 'blue').replace('C3', 'red') for s in shorts)})",
                     fontsize="small")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("largest |β|, |ξ| over the last second [deg] (upright runs;\n"
                          "whiskers min..max, falls counted at the top)")
    fig.text(0.99, 0.01, f"deviations below {floor:.2g}° drawn at {floor:.2g}°", ha="right",
             fontsize="x-small")
    fig.suptitle("How far from upright the runs end")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def threshold(df: pd.DataFrame, path: Path, threshold_deg: float) -> None:
    """Success rate as a function of the success line: the fraction of runs with no fall and a
    last-second deviation at or below x (the step at x = threshold is the table's rate)."""
    levels = _levels(df)
    models = [m for m in ("printed", "consistent") if m in set(df["model"])]
    fig, axes = plt.subplots(1, len(models), figsize=(6 * len(models), 4.2), squeeze=False,
                             sharey=True)
    x = np.logspace(-6, 2, 400)
    widths = dict(zip(levels, np.linspace(0.8, 2.4, len(levels))))
    for ax, model in zip(axes[0], models):
        for config in [c for c in _configs(df) if c.endswith(model)]:
            for lv in levels:
                d = _deviation_deg(df[(df["level"] == lv) & (df["config"] == config)])
                if not len(d):
                    continue
                rate = (d[None, :] <= x[:, None]).mean(axis=1)
                ax.plot(x, rate, color=COLOR[config[:2].upper()], lw=widths[lv],
                        label=f"{config[:2].upper()} ±{lv:g} %")
        ax.axvline(threshold_deg, color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set_xlabel("success line: |β|, |ξ| over the last second at most [deg]")
        ax.set_title(f"{model} model", fontsize="small")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small", ncol=2)
    axes[0][0].set_ylabel("success rate")
    fig.suptitle(f"Success rate against the success line (the table uses {threshold_deg:g}°)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def settled(g: pd.DataFrame, col: str) -> pd.Series:
    """Settling times of the runs that stayed in the band for at least their last second."""
    return g[col].where(g[col] <= g["end_time"] - 1.0)


def settling(df: pd.DataFrame, path: Path) -> bool:
    """Box plots of the 2 % settling times of β and ξ, runs where both settled only; one panel per
    loop that has such runs. False (nothing written) when none has."""
    both = {c: g[settled(g, "settling_beta").notna() & settled(g, "settling_xi").notna()]
            for c, g in df.groupby("config")}
    configs = [c for c in _configs(df) if len(both.get(c, ()))]
    if not configs:
        return False
    levels = _levels(df)
    fig, axes = plt.subplots(1, len(configs), figsize=(4 * len(configs), 4), sharey=True,
                             squeeze=False)
    for ax, config in zip(axes[0], configs):
        g = both[config]
        for j, (col, sym) in enumerate((("settling_beta", "β"), ("settling_xi", "ξ"))):
            data = [g.loc[g["level"] == lv, col].to_numpy() for lv in levels]
            pos = [3 * i + j for i in range(len(levels))]
            b = ax.boxplot([d if len(d) else [np.nan] for d in data], positions=pos, widths=0.8,
                           whis=(0, 100), patch_artist=True)
            for box in b["boxes"]:
                box.set(facecolor=COLOR[config[:2].upper()], alpha=0.25 if j else 0.55)
            for p, d in zip(pos, data):
                ax.text(p, 0.01, f"{sym}\n{len(d)}", transform=ax.get_xaxis_transform(),
                        ha="center", fontsize="x-small")
        ax.set_xticks([3 * i + 0.5 for i in range(len(levels))], [f"±{lv:g} %" for lv in levels])
        ax.set_title(f"{config}: both settled in {len(g)} of {int((df['config'] == config).sum())}",
                     fontsize="small")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("2 % settling time [s] (β dark, ξ light; min..max)")
    fig.suptitle("2 % settling times of the runs where β and ξ both stayed in the band for "
                 "their last second")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def peaks(df: pd.DataFrame, path: Path) -> None:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.2))
    torque = df[["peak_abs_T_theta", "peak_abs_T_psi"]].max(axis=1)
    bins = np.logspace(np.log10(max(torque.min(), 1.0)), np.log10(torque.max() * 1.05), 60)
    for config in _configs(df):
        m = df["config"] == config
        a1.hist(torque[m], bins=bins, histtype="step", lw=1.4, **_style(config), label=config)
    a1.axvline(NOMINAL_STALL, color="k", lw=0.8)
    a1.text(NOMINAL_STALL, 0.97, " nominal motors' stall\n torque at 50 V, 31.25 N m",
            transform=a1.get_xaxis_transform(), va="top", fontsize="x-small")
    a1.set_xscale("log")
    ticks = [t for t in (10, 20, 31.25, 50, 100, 200, 400) if bins[0] <= t <= bins[-1] * 1.2]
    a1.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    a1.set_xticks(ticks, [f"{t:g}" for t in ticks])
    a1.set_xlabel("peak |applied wheel torque| over the run [N m]")
    a1.set_ylabel("runs")
    a1.legend(fontsize="small", loc="center right")
    a1.set_title("Peak torque (FL commands it, AF's motors deliver it)", fontsize="small")
    af = df[df["controller"] == "AF"]
    if len(af):
        bins = np.linspace(0, max(af["time_saturated"].max(), 0.1) * 1.02, 50)
        for config in [c for c in _configs(df) if c.startswith("af")]:
            g = af[af["config"] == config]
            for fell, alpha in ((False, 1.0), (True, 0.45)):
                h = g[g["fell"] == fell]
                if len(h):
                    a2.hist(h["time_saturated"], bins=bins, histtype="step" if not fell else "stepfilled",
                            alpha=alpha, **_style(config),
                            label=f"{config}, {'fell' if fell else 'stayed up'} ({len(h)})")
        vpeak = af[["peak_abs_v1", "peak_abs_v2"]].max(axis=1)
        v_max = af["p_af.v_max"] if "p_af.v_max" in af else 50.0
        at_limit = int((vpeak >= np.asarray(v_max) - 1e-9).sum())
        a2.set_xlabel("time a motor voltage is clamped at the limit v_max [s]")
        a2.set_ylabel("runs")
        a2.set_title(f"AF: the voltage reaches its limit in {at_limit} of {len(af)} runs; how long "
                     "it stays there", fontsize="small")
        a2.legend(fontsize="x-small")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("table", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--upright-deg", type=float, default=1.0, help="the study's success line [1]")
    a = p.parse_args(argv)
    df = pd.read_parquet(a.table)
    a.out.mkdir(parents=True, exist_ok=True)
    success_rate(df, a.out / "success_rate.png", a.upright_deg)
    deviation(df, a.out / "deviation_last_1s.png", a.upright_deg)
    threshold(df, a.out / "rate_vs_threshold.png", a.upright_deg)
    written = ["success_rate.png", "deviation_last_1s.png", "rate_vs_threshold.png"]
    if settling(df, a.out / "settling_times.png"):
        written.append("settling_times.png")
    peaks(df, a.out / "peak_torque_saturation.png")
    written.append("peak_torque_saturation.png")
    print(f"wrote {a.out}/{', '.join(written)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
