"""Figures of a study table: success rate against the uncertainty level (95 % Wilson intervals),
settling-time distributions, peak voltage against peak torque.

    PYTHONPATH=. .venv/bin/python -m study.figures DIR/results.parquet --out docs/study
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .summary import summarize  # noqa: E402

STYLE = {"fl-printed": ("C0", "--"), "fl-consistent": ("C0", "-"),
         "af-printed": ("C3", "--"), "af-consistent": ("C3", "-")}


def success_rate(df: pd.DataFrame, path: Path) -> None:
    s = pd.DataFrame(summarize(df))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for config, g in s.groupby("config"):
        g = g.sort_values("level_pct")
        lo = np.array([c[0] for c in g["ci95"]])
        hi = np.array([c[1] for c in g["ci95"]])
        color, ls = STYLE.get(config, ("k", "-"))
        ax.errorbar(g["level_pct"], g["success_rate"], yerr=np.maximum(0.0, [g["success_rate"] - lo, hi - g["success_rate"]]),
                    color=color, ls=ls, marker="o", capsize=4, label=f"{config} (n = {g['runs'].iloc[0]} per level)")
    ax.set_xlabel("uncertainty level: every robot and motor parameter uniform ± [%]")
    ax.set_ylabel("success rate (upright at the end)")
    ax.set_ylim(-0.03, 1.03)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title("Success rate with 95 % Wilson intervals")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def settled(g: pd.DataFrame, col: str) -> pd.Series:
    """Settling times of the runs that stayed in the band for at least their last second (a run
    whose last sample alone is inside the band has a settling time equal to its end)."""
    return g[col].where(g[col] <= g["end_time"] - 1.0)


def settling(df: pd.DataFrame, path: Path) -> None:
    configs = [c for c in STYLE if c in set(df["config"])]
    levels = sorted(df["level"].dropna().unique())
    fig, axes = plt.subplots(1, len(configs), figsize=(3.2 * len(configs), 4), sharey=True, squeeze=False)
    for ax, config in zip(axes[0], configs):
        g = df[df["config"] == config]
        data, labels, pos = [], [], []
        for i, lv in enumerate(levels):
            for j, (col, sym) in enumerate((("settling_beta", "β"), ("settling_xi", "ξ"))):
                v = settled(g[g["level"] == lv], col).dropna().to_numpy()
                data.append(v if len(v) else np.array([np.nan]))
                labels.append(f"{sym} {lv:g}%")
                pos.append(3 * i + j)
        ax.boxplot(data, positions=pos, widths=0.8, showfliers=True, flierprops={"markersize": 2})
        ax.set_xticks(pos, labels, rotation=60, fontsize="small")
        n_settled = int((settled(g, "settling_beta").notna() & settled(g, "settling_xi").notna()).sum())
        ax.set_title(f"{config}\n(both settled in {n_settled} of {len(g)})", fontsize="small")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("2 % settling time [s]")
    fig.suptitle("2 % settling times (runs that stayed in the 2 % band for at least their last second)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def peaks(df: pd.DataFrame, path: Path) -> None:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    torque = df[["peak_abs_T_theta", "peak_abs_T_psi"]].max(axis=1)
    bins = np.logspace(np.log10(max(torque.min(), 1e-3)), np.log10(torque.max() * 1.01), 50)
    for config in [c for c in STYLE if c in set(df["config"])]:
        m = df["config"] == config
        color, ls = STYLE[config]
        a1.hist(torque[m], bins=bins, histtype="step", color=color, ls=ls, label=config)
    a1.set_xscale("log")
    a1.set_xlabel("peak |applied wheel torque| [N m]")
    a1.set_ylabel("runs")
    a1.legend(fontsize="small")
    a1.set_title("Peak torque (FL commands it, AF's motors deliver it)")
    af = df[df["controller"] == "AF"]
    vpeak = af[["peak_abs_v1", "peak_abs_v2"]].max(axis=1)
    at_limit = int((vpeak >= 50.0 - 1e-9).sum())
    for config in ("af-printed", "af-consistent"):
        g = af[af["config"] == config]
        if len(g):
            a2.scatter(torque[g.index], g["time_saturated"], s=4, alpha=0.4,
                       color="C3" if config == "af-consistent" else "C1", label=config)
    a2.set_xscale("log")
    a2.set_xlabel("peak |applied wheel torque| [N m]")
    a2.set_ylabel("time with a motor voltage at the 50 V limit [s]")
    a2.legend(fontsize="small")
    a2.set_title(f"AF: peak |v| at the 50 V limit in {at_limit} of {len(af)} runs;\n"
                 f"time saturated against peak torque (median peak |v| {np.median(vpeak):.1f} V)",
                 fontsize="small")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("table", type=Path)
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    df = pd.read_parquet(a.table)
    a.out.mkdir(parents=True, exist_ok=True)
    success_rate(df, a.out / "success_rate.png")
    settling(df, a.out / "settling_times.png")
    peaks(df, a.out / "peak_voltage_torque.png")
    print(f"wrote {a.out}/success_rate.png, settling_times.png, peak_voltage_torque.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
