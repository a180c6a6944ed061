"""Monte Carlo robustness studies of the unicycle controllers over model uncertainty, on Dask.

    scripts/run-study.sh --runs N --workers W --seed S --out DIR [--scheduler tcp://HOST:8786]
                         [--resume] [--levels 10,20,30] [--vary NAME=DIST ...] ...

Modules: ``spec`` (what varies: plant and controller parameters, each loop's set-up; validation,
per-run sampling, the split of a run's values per loop), ``rust_loop`` (one Gauss-Seidel
run through cosim-master's loop, in process: the extension module ``cosim_master``),
``closed_loop`` (the same loop through fmpy: the test oracle and benchmark row), ``metrics`` (a
run's results from its trajectory), ``engine`` (Dask batches, incremental parts, resume),
``summary`` (rates with Wilson intervals), ``figures``, ``recount`` (every number docs/study.md
cites, from a table), ``bench`` (runs per second, Dask overhead, worker RSS), ``options``
(the command line's value checks), ``lock`` (one study per --out directory).
"""
