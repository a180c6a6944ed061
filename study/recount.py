"""Every number docs/study.md cites about a study, recounted from its table (nothing typed by hand):

    PYTHONPATH=. .venv/bin/python -m study.recount docs/study/results.parquet [--upright-deg 1]

Per level and loop: the success rate with its 95 % Wilson interval, falls and other outcomes; the
last second's deviation (median, range of the upright runs); how many runs end inside, and how many
stay the whole last second inside, the 2 % band of the initial lean; 2 % settling times of the
runs where both angles settled; peak torques and voltages, time at the voltage limit; the success
rate against the success line; for falls, the mean relative deviation of each sampled parameter
and its correlation with the fall.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd

from .figures import settled
from .summary import wilson

LINES_DEG = (0.1, 0.5, 0.75, 1.0, 2.0, 5.0)


def _deg(x) -> np.ndarray:
    return np.degrees(np.asarray(x, dtype=float))


def recount(df: pd.DataFrame, upright_deg: float) -> str:
    out = []
    say = out.append
    say(f"{len(df)} rows, {df['run'].nunique()} runs; outcomes "
        + ", ".join(f"{k} {v}" for k, v in df["outcome"].value_counts().sort_index().items()))
    fell = df[df["outcome"] == "fell"]
    if len(fell):
        say(f"falls: end_time {fell['end_time'].min():.6g} .. {fell['end_time'].max():.6g} s; "
            f"largest |beta|, |xi| at the fall {_deg(fell[['max_abs_beta', 'max_abs_xi']].max(axis=1)).min():.2f} "
            f".. {_deg(fell[['max_abs_beta', 'max_abs_xi']].max(axis=1)).max():.2f} deg; first message: "
            f"{fell['message'].iloc[0][:160]!r}")
    for (level, config), g in df.groupby(["level", "config"], sort=True):
        n, k = len(g), int(g["success"].sum())
        lo, hi = wilson(k, n)
        ok = g[g["outcome"] == "ok"]
        dev = _deg(ok["max_abs_dev_last_1s"])
        up = _deg(g.loc[g["success"], "max_abs_dev_last_1s"])
        # the 2 % band of the initial lean (the settling time's band)
        lean = LEAN.get(config[:2], math.nan)
        band = math.degrees(0.02 * lean)
        end_b, end_x = _deg(ok["final_abs_beta"]) <= band, _deg(ok["final_abs_xi"]) <= band
        ends_in = f"{int((end_b & end_x).sum())} (beta {int(end_b.sum())}, xi {int(end_x.sum())})"
        stays_in = int((dev <= band).sum())
        sb, sx = settled(g, "settling_beta"), settled(g, "settling_xi")
        both = sb.notna() & sx.notna()
        torque = g[["peak_abs_T_theta", "peak_abs_T_psi"]].max(axis=1)
        line = (f"±{level:g} % {config:14s} {k:4d}/{n} = {k / n:.3f} [{lo:.3f}, {hi:.3f}]  fell "
                f"{int(g['fell'].sum())}  other {int(((g['outcome'] != 'ok') & ~g['fell']).sum())}"
                f"  | last-second dev of runs up: median {np.median(dev) if len(dev) else math.nan:.3g} "
                f"deg, range {dev.min() if len(dev) else math.nan:.3g} .. {dev.max() if len(dev) else math.nan:.3g}"
                f"; of successes {up.min() if len(up) else math.nan:.3g} .. {up.max() if len(up) else math.nan:.3g}"
                f"  | 2 % band ({band:.3f} deg): end in {ends_in}, stay in {stays_in}"
                f"  | both settled {int(both.sum())}")
        if both.any():
            line += (f": beta {sb[both].min():.3f} .. {sb[both].max():.3f} (median "
                     f"{sb[both].median():.3f}), xi {sx[both].min():.3f} .. {sx[both].max():.3f} "
                     f"(median {sx[both].median():.3f}) s")
        line += (f"  | peak |T| median {torque.median():.4g}, max {torque.max():.4g} N m, "
                 f"T_psi median {g['peak_abs_T_psi'].median():.4g}")
        if g["peak_abs_v1"].notna().any():
            v = g[["peak_abs_v1", "peak_abs_v2"]].max(axis=1)
            line += (f"; peak |v| median {v.median():.4g} V, at the limit in "
                     f"{int((v >= v.max() - 1e-9).sum())}; time at the limit median "
                     f"{g['time_saturated'].median():.3g} s")
        say(line)
        rates = ", ".join(f"{x:g} deg: {(np.where(g['outcome'] == 'ok', _deg(g['max_abs_dev_last_1s']), math.inf) <= x).mean():.3f}"
                          for x in LINES_DEG)
        say(f"      rate against the success line: {rates}")
    if "p_fl.torque_limit" in df:
        say("FL's torque limit (the sampled motors' stall torque): " + "; ".join(
            f"±{lv:g} % {g['p_fl.torque_limit'].min():.2f} .. {g['p_fl.torque_limit'].max():.2f} N m"
            for lv, g in df.groupby("level")))
    params = [c for c in df.columns if c.startswith("p_") and df[c].nunique() > 1
              and c[2:] in NOMINAL]
    for config, g in df.groupby("config"):
        if g["fell"].sum() == 0 or g["fell"].all() or not params:
            continue
        rel = {c: g[c] / NOMINAL.get(c[2:], g[c].mean()) - 1 for c in params if c[2:] in NOMINAL}
        corr = {c: float(np.corrcoef(r, g["fell"].astype(float))[0, 1]) for c, r in rel.items()}
        top = sorted(corr, key=lambda c: -abs(corr[c]))[:5]
        say(f"{config}: {int(g['fell'].sum())} falls; mean relative deviation in the falls / the "
            "others, correlation with a fall: " + "; ".join(
                f"{c[2:]} {100 * rel[c][g['fell']].mean():+.1f} % / {100 * rel[c][~g['fell']].mean():+.1f} %, "
                f"{corr[c]:+.2f}" for c in top))
    return "\n".join(out)


def paired(df: pd.DataFrame) -> str:
    """FL against AF on the same sampled robots (a run's four loops share its robot): per model and
    level, the runs where both succeed, only FL, only AF, neither."""
    out = []
    for model in ("printed", "consistent"):
        fl = df[df["config"] == f"fl-{model}"].set_index("run")
        af = df[df["config"] == f"af-{model}"].set_index("run")
        if not len(fl) or not len(af):
            continue
        for level in sorted(fl["level"].unique()):
            a = fl.loc[fl["level"] == level, "success"]
            b = af.loc[a.index, "success"]
            out.append(f"{model} ±{level:g} %: both succeed {int((a & b).sum())}, only FL "
                       f"{int((a & ~b).sum())}, only AF {int((~a & b).sum())}, neither "
                       f"{int((~a & ~b).sum())} (of {len(a)})")
    return "\n".join(out)


def against_exact(df: pd.DataFrame, exact: pd.DataFrame) -> str:
    """FL with the nominal model (df) against FL given the exact sampled robot (exact, a study run
    with --controller exact on the same seed and distributions: the same robots), and AF."""
    out = []
    for model in ("printed", "consistent"):
        e = exact[exact["config"] == f"fl-{model}"].set_index("run")
        n = df[df["config"] == f"fl-{model}"].set_index("run")
        a = df[df["config"] == f"af-{model}"].set_index("run")
        if not len(e):
            continue
        for level in sorted(e["level"].unique()):
            i = e.index[e["level"] == level]
            es, ns = e.loc[i, "success"], n.loc[i, "success"]
            line = (f"fl-{model} ±{level:g} %: exact model {int(es.sum())}/{len(i)}, nominal "
                    f"{int(ns.sum())}; only exact {int((es & ~ns).sum())}, only nominal "
                    f"{int((ns & ~es).sum())}")
            if len(a):
                line += f"; AF succeeds where exact FL fails: {int((a.loc[i, 'success'] & ~es).sum())}"
            out.append(line)
    return "\n".join(out)


def markdown_table(df: pd.DataFrame) -> str:
    """docs/study.md's table of a study, from summary.summarize (the summary.json numbers)."""
    from .summary import summarize

    def num(v, f="{:.3g}"):
        return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f.format(v)

    rows = ["| level | loop | runs | success | rate [95 % CI] | fell | other failures | both settled "
            "| median settling β / ξ [s] | median peak \\|T_θ\\| / \\|T_ψ\\| [N m] | median time at "
            "the voltage limit [s] |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    order = {c: i for i, c in enumerate(("fl-printed", "fl-consistent", "af-printed", "af-consistent"))}
    for r in sorted(summarize(df), key=lambda r: (order.get(r["config"], 9), r["level_pct"] or 0)):
        other = {k: v for k, v in r["outcomes"].items() if k not in ("ok", "fell")}
        rows.append(
            f"| ±{r['level_pct']:g} % | {r['config']} | {r['runs']} | {r['success']} | "
            f"{r['success_rate']:.3f} [{r['ci95'][0]:.3f}, {r['ci95'][1]:.3f}] | {r['fell']} | "
            f"{', '.join(f'{k} {v}' for k, v in other.items()) or '–'} | {r['settled_both']} | "
            f"{num(r['median_settling_beta_s'])} / {num(r['median_settling_xi_s'])} | "
            f"{num(r['median_peak_abs_T_theta'])} / {num(r['median_peak_abs_T_psi'])} | "
            + ("n/a (torque strategy)" if r["controller"] == "FL" else num(r["median_time_saturated_s"]))
            + " |")
    return "\n".join(rows)


#: The experiments' nominal initial lean [rad] and the plant's nominal parameters, for the 2 %
#: band and the relative deviations (read from experiments/paper.json and the plant FMU's starts).
LEAN: dict[str, float] = {}
NOMINAL: dict[str, float] = {}


def main(argv=None) -> int:
    from experiments import EXPERIMENTS

    from .__main__ import REPO, start_values

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("table", type=Path)
    p.add_argument("--upright-deg", type=float, default=1.0)
    p.add_argument("--lean-deg", type=float, help="the initial lean of every loop, when set by --vary")
    p.add_argument("--fmu-dir", type=Path, default=REPO / "target" / "fmu")
    p.add_argument("--exact", type=Path,
                   help="the table of the same study with --controller exact, to compare with")
    a = p.parse_args(argv)
    LEAN.update({e.short: (math.radians(a.lean_deg) if a.lean_deg else e.lean)
                 for e in EXPERIMENTS.values()})
    NOMINAL.update(start_values(a.fmu_dir / "UnicyclePlant.fmu", booleans=False))
    df = pd.read_parquet(a.table)
    print(recount(df, a.upright_deg))
    print(paired(df))
    if a.exact:
        print(against_exact(df, pd.read_parquet(a.exact)))
    print(markdown_table(df))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
