"""The study's summary: success rate per level, controller and model with a 95 % Wilson
interval, falls and failures, settling times and peak actuation."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd


def wilson(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def _med(s: pd.Series) -> float | None:
    s = s.dropna()
    return float(np.median(s)) if len(s) else None


def summarize(df: pd.DataFrame) -> list[dict]:
    out = []
    levels = df["level"].fillna(-1.0)
    for (level, config), g in df.groupby([levels, df["config"]], sort=True):
        n, k = len(g), int(g["success"].sum())
        # settled: inside the 2 % band for at least the run's last second
        # the medians over the runs where both angles settled (not one angle's runs each)
        sb = g["settling_beta"].where(g["settling_beta"] <= g["end_time"] - 1.0)
        sx = g["settling_xi"].where(g["settling_xi"] <= g["end_time"] - 1.0)
        both = sb.notna() & sx.notna()
        sb, sx = sb.where(both), sx.where(both)
        lo, hi = wilson(k, n)
        out.append({
            "level_pct": None if level < 0 else float(level),
            "config": config, "controller": g["controller"].iloc[0], "model": g["model"].iloc[0],
            "runs": n, "success": k, "success_rate": k / n, "ci95": [lo, hi],
            "fell": int(g["fell"].sum()),
            "outcomes": {str(o): int(c) for o, c in g["outcome"].value_counts().sort_index().items()},
            "median_settling_beta_s": _med(sb),
            "median_settling_xi_s": _med(sx),
            "settled_both": int(both.sum()),
            "median_peak_abs_T_theta": _med(g["peak_abs_T_theta"]),
            "median_peak_abs_T_psi": _med(g["peak_abs_T_psi"]),
            "median_peak_abs_v": _med(g[["peak_abs_v1", "peak_abs_v2"]].max(axis=1)),
            "median_time_saturated_s": _med(g["time_saturated"]),
        })
    return out


def fmt_table(summary: list[dict]) -> str:
    lines = ["level  config         runs  success  rate    95 % CI          fell  other failures"]
    for s in summary:
        other = {k: v for k, v in s["outcomes"].items() if k not in ("ok", "fell")}
        lvl = "-" if s["level_pct"] is None else f"{s['level_pct']:g} %"
        lines.append(f"{lvl:>5}  {s['config']:<13} {s['runs']:5d}  {s['success']:7d}  "
                     f"{s['success_rate']:.3f}  [{s['ci95'][0]:.3f}, {s['ci95'][1]:.3f}]  "
                     f"{s['fell']:5d}  {other or ''}")
    return "\n".join(lines)


def write_summary(df: pd.DataFrame, out: Path) -> list[dict]:
    s = summarize(df)
    (out / "summary.json").write_text(json.dumps(s, indent=1) + "\n")
    (out / "summary.txt").write_text(fmt_table(s) + "\n")
    return s
