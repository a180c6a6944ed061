"""The study's summary, recount and figures on a small made-up table: settling medians over the runs
where both angles settled only, the 2 % band counted per angle, x ticks only at the levels studied,
no empty panel."""

from __future__ import annotations

import math
import sys

import matplotlib
import pandas as pd
import pytest

from conftest import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT))
from study import figures, recount  # noqa: E402
from study.summary import summarize  # noqa: E402

matplotlib.use("Agg")
NAN = math.nan


def table() -> pd.DataFrame:
    rows = []
    # fl-consistent at +-10 %: run 0 settles in both (0.6 / 0.7 s), run 1 in beta only (0.2 s)
    for run, (sb, sx, fin_b) in enumerate(((0.6, 0.7, 1e-4), (0.2, NAN, 1e-2))):
        rows.append(dict(run=run, config="fl-consistent", controller="FL", model="consistent",
                         level=10.0, outcome="ok", fell=False, success=True, end_time=5.0,
                         settling_beta=sb, settling_xi=sx, final_abs_beta=fin_b, final_abs_xi=2e-3,
                         max_abs_dev_last_1s=3e-3, max_abs_beta=0.39, max_abs_xi=0.39,
                         peak_abs_T_theta=27.0, peak_abs_T_psi=203.0, peak_abs_v1=NAN,
                         peak_abs_v2=NAN, time_saturated=0.0, message=""))
    for run, level, fell in ((0, 10.0, False), (1, 30.0, True)):
        rows.append(dict(run=run, config="af-consistent", controller="AF", model="consistent",
                         level=level, outcome="fell" if fell else "ok", fell=fell, success=not fell,
                         end_time=0.4 if fell else 10.0, settling_beta=NAN, settling_xi=NAN,
                         final_abs_beta=0.01, final_abs_xi=0.01, max_abs_dev_last_1s=0.0125,
                         max_abs_beta=0.2, max_abs_xi=1.58 if fell else 0.2, peak_abs_T_theta=31.0,
                         peak_abs_T_psi=31.0, peak_abs_v1=50.0, peak_abs_v2=50.0,
                         time_saturated=0.3, message=""))
    return pd.DataFrame(rows)


def test_settling_medians_are_over_the_runs_where_both_angles_settled():
    s = {(r["config"], r["level_pct"]): r for r in summarize(table())}
    fl = s[("fl-consistent", 10.0)]
    # beta's median over both runs would be 0.4 s; only run 0 settled in both
    assert (fl["settled_both"], fl["median_settling_beta_s"], fl["median_settling_xi_s"]) == (1, 0.6, 0.7)


def test_recount_counts_the_2_percent_band_per_angle_and_the_rate_against_the_line():
    from experiments import EXPERIMENTS

    recount.LEAN.update({e.short: e.lean for e in EXPERIMENTS.values()})
    text = recount.recount(table(), 1.0)
    # 2 % of 22.5 deg is 0.45 deg = 7.85e-3 rad: run 0 ends inside in both angles, run 1 in xi only
    assert "2 % band (0.450 deg): end in 1 (beta 1, xi 2), stay in 2" in text, text
    assert "±30 % af-consistent     0/1 = 0.000" in text and "fell 1" in text
    # 0.0125 rad = 0.716 deg: inside the 0.75 deg line, outside 0.5 deg
    assert "0.5 deg: 0.000, 0.75 deg: 1.000, 1 deg: 1.000" in text


def test_figures_put_ticks_at_the_levels_and_leave_no_panel_empty(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    seen = []
    real = plt.Figure.savefig

    def keep(fig, path, **kw):
        seen.append((path.name, [[t.get_text() for t in ax.get_xticklabels()] for ax in fig.axes],
                     [ax.has_data() for ax in fig.axes]))
        return real(fig, path, **kw)

    monkeypatch.setattr(plt.Figure, "savefig", keep)
    assert figures.main([str(_write(tmp_path)), "--out", str(tmp_path / "f")]) == 0
    by = {name: (ticks, data) for name, ticks, data in seen}
    assert by["success_rate.png"][0] == [["±10 %", "±30 %"]]
    assert by["deviation_last_1s.png"][0] == [["±10 %", "±30 %"]]
    # settling: one panel, fl-consistent's, the only loop with a run settled in both angles
    assert len(by["settling_times.png"][1]) == 1
    assert all(all(data) for _, data in by.values()), by


def _write(tmp_path):
    path = tmp_path / "t.parquet"
    table().to_parquet(path)
    return path


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")
