"""`python -m study.bench`'s scaling figures on a tiny scale: the Dask overhead of batched tasks
(its share of a loop) and a worker's RSS read at each mark of loops run."""

from __future__ import annotations

import sys

from conftest import FMU_DIR, REPO_ROOT, fmu_path

sys.path.insert(0, str(REPO_ROOT))
from study import bench  # noqa: E402


def test_batched_throughput_and_worker_rss_are_measured():
    for m in ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy"):
        fmu_path(m)
    r = bench.worker_rss(FMU_DIR, [8, 16], stop=0.01, per_task=8)
    # the warm-up mark and the two asked for, each a plausible resident set (MiB, not bytes)
    assert sorted(r["rss_kib"]) == [0, 8, 16], r
    assert all(10_000 < v < 2_000_000 for v in r["rss_kib"].values()), r
    t = bench.dask_throughput(FMU_DIR, runs=2, workers=1, batch=2)
    assert (t["tasks"], t["runs_per_task"], t["loops"]) == (1, [2], 8), t
    assert t["overhead_pct"] == 100 * t["overhead_per_loop_s"] / t["mean_cost_in_worker_s"]
    # the workers' time outside the loops is the overhead and the idle tail, nothing else
    outside = t["wall_s"] * t["workers"] / t["loops"] - t["mean_cost_in_worker_s"]
    assert abs(t["overhead_per_loop_s"] + t["tail_per_loop_s"] - outside) < 1e-9, t
    assert t["overhead_per_loop_s"] > 0 and t["tail_per_loop_s"] >= 0, t
    # a study's own cut: 3 robots on 2 workers, one run a task
    t = bench.dask_throughput(FMU_DIR, runs=3, workers=2)
    assert (t["tasks"], t["runs_per_task"], t["loops"]) == (3, [1], 12), t


def test_the_cells_are_measured_in_turn_on_clusters_of_both_sizes():
    d = bench.alternated(FMU_DIR, runs=1, repeat=2, study_runs=1)
    # two rounds of the four cells, each cell in both, in the same order
    order = [[(m["workers"], m["path"]) for m in r] for r in d["rounds"]]
    assert order == [[(1, "rust"), (1, "fmpy"), (2, "rust"), (2, "fmpy")]] * 2, order
    for m in d["median"]:
        both = sorted(r["loops_per_s"] for r in (x for rr in d["rounds"] for x in rr)
                      if (r["workers"], r["path"]) == (m["workers"], m["path"]))
        assert m["loops_per_s"] == both[1], (m, both)  # the upper of two: index len // 2
    assert [m["workers"] for m in d["study_scale"]] == [1, 2]
    assert [m["runs_per_task"] for m in d["one_run_a_task"]] == [[1], [1]]
