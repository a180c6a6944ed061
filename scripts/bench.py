#!/usr/bin/env python3
"""One 1 ms step of UnicyclePlant (torque strategy, beta = xi = 0.1 rad, T = (-45, 3) N m) called
five ways, and the 5-1 closed loop (FeedbackLinearization + plant, 5 s at 1 ms) through the Rust
master, fmpy and libcosim. Prints, from one run: seconds per step and the ratio to the model
called directly, callgrind instruction counts per step (where valgrind exists), and runs per
second of the full closed loop; and the cost of Model Exchange against the model's right-hand side
(callgrind: fmi2GetDerivatives and one fmi2GetDirectionalDerivative column against
`Plant::derivative`). Not part of the test command: the numbers depend on the machine.

    scripts/bench.sh            (builds what it needs, then runs this with the project venv)
"""

from __future__ import annotations

import argparse
import math
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
from experiments import EXPERIMENTS, PLANT  # noqa: E402

FMU_DIR = REPO / "target" / "fmu"
MASTER = REPO / "target" / "release" / "cosim-master"
STEPS_EXAMPLE = REPO / "target" / "release" / "examples" / "fmu_steps"
ME_EXAMPLE = REPO / "target" / "release" / "examples" / "me_calls"
RHS_EXAMPLE = REPO / "target" / "release" / "examples" / "eval_cost"
PLANT_LIBRARY = REPO / "target" / "release" / "libunicycle_plant.so"
H = 1e-3
PLANT_SETS = {"actuation": 1, "beta": 0.1, "xi": 0.1, "T_theta": -45.0, "T_psi": 3.0}
E51 = EXPERIMENTS["5-1"]
B0 = repr(E51.lean)
LOOP_SETS = ([f"{PLANT}.{k}={v!r}" for k, v in E51.plant_values().items()]
             + [f"{E51.controller}.{k}={v!r}" for k, v in E51.gains.items()])
STATE = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")


def fmu(name: str) -> Path:
    return FMU_DIR / f"{name}.fmu"


# --- seconds per plant step ----------------------------------------------------------------


def model_direct() -> float | None:
    """criterion's estimate of PlantFmu::do_step (export/unicycle-plant/benches/do_step.rs, torque strategy)."""
    out = subprocess.run(["cargo", "bench", "-q", "-p", "unicycle-plant", "--bench", "do_step", "--",
                          "--warm-up-time", "1", "--measurement-time", "3", "do_step_1ms_torque"],
                         cwd=REPO, capture_output=True, text=True).stdout
    m = re.search(r"time:\s+\[\S+ \S+ (\S+) (\S+)", out)
    if not m:
        return None
    return float(m.group(1)) * {"ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3}[m.group(2)]


def through_fmi2dostep(steps=300, repeats=20) -> float:
    sets = [f"{PLANT}.{k}={v}" for k, v in PLANT_SETS.items()]
    out = subprocess.run([str(STEPS_EXAMPLE), str(fmu(PLANT)), repr(H), str(steps), str(repeats),
                          *sets], capture_output=True, text=True, check=True).stdout
    return float(out.split()[-1])


def through_fmpy(steps=300, repeats=5) -> float:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu(PLANT)))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    best = math.inf
    with tempfile.TemporaryDirectory() as d:
        unzipped = extract(str(fmu(PLANT)), unzipdir=d)
        for _ in range(repeats):
            s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="p")
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.setInteger([vr["actuation"]], [1])
            s.setReal([vr[k] for k in PLANT_SETS if k != "actuation"],
                      [v for k, v in PLANT_SETS.items() if k != "actuation"])
            s.enterInitializationMode()
            s.exitInitializationMode()
            t0 = time.perf_counter()
            for k in range(steps):
                s.doStep(k * H, H)
            best = min(best, (time.perf_counter() - t0) / steps)
            s.terminate()
            s.freeInstance()
    return best


def _libcosim_execution(names):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)

    ex = CosimExecution.from_step_size(int(H * 1e9))
    slaves = [CosimLocalSlave(str(fmu(n)), n.lower()) for n in names]
    return ex, [ex.add_local_slave(s) for s in slaves], slaves


def through_libcosim(steps=300, repeats=5) -> float:
    from fmpy import read_model_description

    vr = {v.name: v.valueReference for v in read_model_description(str(fmu(PLANT))).modelVariables}
    best = math.inf
    for _ in range(repeats):
        ex, (p,), _keep = _libcosim_execution([PLANT])
        ex.integer_initial_value(p, vr["actuation"], 1)
        for k, v in PLANT_SETS.items():
            if k != "actuation":
                # libcosim sets initial values in initialization mode, where the state outputs
                # (initial="approx") are not settable: the initial state goes through beta_0, xi_0.
                ex.real_initial_value(p, vr[f"{k}_0" if k in STATE else k], v)
        ex.simulate_until(int(H * 1e9))  # initialization and the first step
        t0 = time.perf_counter()
        ex.simulate_until(int((steps + 1) * H * 1e9))
        best = min(best, (time.perf_counter() - t0) / steps)
        del ex
    return best


def master_args(out: Path, stop: float, extra=()) -> list[str]:
    return [str(MASTER), "--fmu", str(fmu("FeedbackLinearization")), "--fmu", str(fmu(PLANT)),
            "--step", repr(H), "--stop", repr(stop), "--quiet", "--set", *LOOP_SETS,
            "--out", str(out), *extra]


def wall(cmd: list[str], runs: int, cpu=False):
    """Best wall time of `runs` runs (and with `cpu`, the best user + system time)."""
    best, best_cpu = math.inf, math.inf
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        best = min(best, time.perf_counter() - t0)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        used = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        best_cpu = min(best_cpu, used)
    return (best, best_cpu) if cpu else best


# --- closed loop runs per second -------------------------------------------------------------


def fmpy_closed_loop(stop=5.0) -> float:
    """Gauss-Seidel over fmpy's FMU2Slave: controller then plant each step."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    t0 = time.perf_counter()
    inst = {}
    with tempfile.TemporaryDirectory() as d:
        for name in ("FeedbackLinearization", PLANT):
            md = read_model_description(str(fmu(name)))
            s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu(name)), unzipdir=f"{d}/{name}"),
                          modelIdentifier=name, instanceName=name)
            s.instantiate()
            s.setupExperiment(startTime=0.0, stopTime=stop)
            inst[name] = (s, {v.name: v.valueReference for v in md.modelVariables})
        (c, cv), (p, pv) = inst["FeedbackLinearization"], inst[PLANT]
        p.setInteger([pv["actuation"]], [E51.plant["actuation"]])
        p.setReal([pv["beta"], pv["xi"]], [float(B0)] * 2)
        c.setReal([cv[k] for k in E51.gains], [float(v) for v in E51.gains.values()])
        for s in (c, p):
            s.enterInitializationMode()
        state_p, state_c = [pv[n] for n in STATE], [cv[n] for n in STATE]
        torque_c, torque_p = [cv["T_theta"], cv["T_psi"]], [pv["T_theta"], pv["T_psi"]]
        c.setReal(state_c, p.getReal(state_p))
        p.setReal(torque_p, c.getReal(torque_c))
        for s in (c, p):
            s.exitInitializationMode()
        n = round(stop / H)
        for k in range(n):
            t = k * H
            c.setReal(state_c, p.getReal(state_p))
            c.doStep(t, H)
            p.setReal(torque_p, c.getReal(torque_c))
            p.doStep(t, H)
        for s in (c, p):
            s.terminate()
            s.freeInstance()
    return time.perf_counter() - t0


def libcosim_closed_loop(stop=5.0) -> float:
    from fmpy import read_model_description

    t0 = time.perf_counter()
    pv = {v.name: v.valueReference for v in read_model_description(str(fmu(PLANT))).modelVariables}
    cv = {v.name: v.valueReference
          for v in read_model_description(str(fmu("FeedbackLinearization"))).modelVariables}
    ex, (p, c), _keep = _libcosim_execution([PLANT, "FeedbackLinearization"])
    for name in STATE:
        ex.connect_real_variables(p, pv[name], c, cv[name])
    for name in ("T_theta", "T_psi"):
        ex.connect_real_variables(c, cv[name], p, pv[name])
    ex.integer_initial_value(p, pv["actuation"], E51.plant["actuation"])
    for name in ("beta_0", "xi_0"):
        ex.real_initial_value(p, pv[name], float(B0))
    for k, v in E51.gains.items():
        ex.real_initial_value(c, cv[k], float(v))
    assert ex.simulate_until(int(stop * 1e9))
    del ex
    return time.perf_counter() - t0


# --- callgrind ----------------------------------------------------------------------------------


def instructions(cmd: list[str]) -> int:
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "cg.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", *cmd],
                       check=True, capture_output=True)
        text = out.read_text(errors="replace")
        total = int(re.search(r"^(?:summary|totals): (\d+)", text, re.M).group(1))
        annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(out)],
                                   capture_output=True, text=True).stdout
    # Inclusive cost of every exported fmi2 function, read on the FMU side (the master calls some
    # through the `fmi` crate's binding and the per-step ones through pointers resolved at load).
    # Each (function, library) once; callgrind may list both libraries' copies under one.
    calls = {}
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:(fmi2\w+) \[(.+\.(?:so|dll|dylib))\]$", line)
        if m:
            calls[(m.group(2), m.group(3))] = int(m.group(1).replace(",", ""))
    return total, calls


def per_step(cmd_long, cmd_short, steps) -> tuple[float, float, float]:
    """(total, net of the FMU calls, the FMUs' fmi2DoStep) per step. The short run once unmeasured
    first, so that both measured runs find the FMU binaries in the master's cache (a measured
    first run that fills it costs more than the long run: a negative figure)."""
    subprocess.run(cmd_short, capture_output=True, check=False)
    (b, cb), (a, ca) = instructions(cmd_short), instructions(cmd_long)
    def delta(only=None):
        cost = lambda calls: sum(v for (name, _), v in calls.items() if only in (None, name))
        return (cost(ca) - cost(cb)) / steps

    every, do_step = delta(), delta("fmi2DoStep")
    return (a - b) / steps, (a - b) / steps - every, do_step


def model_exchange_costs(n: int = 1000) -> None:
    """Instructions of one fmi2GetDerivatives and one directional-derivative column (the eight
    derivatives along one state) of the plant, each after an fmi2SetContinuousStates, against one
    right-hand side of the model crate (Plant::derivative), per model and strategy: the inclusive
    cost of the FMU function, from runs of N and 2N calls."""
    def per_call(cmd, function=None):
        (t1, c1), (t2, c2) = instructions(cmd + [str(n)]), instructions(cmd + [str(2 * n)])
        if function is None:
            return (t2 - t1) / n
        cost = lambda calls: sum(v for (name, _), v in calls.items() if name == function)
        return (cost(c2) - cost(c1)) / n

    print("\nModel Exchange, instructions per call (callgrind; runs of N and 2N calls)")
    for model, equations in (("printed", 1), ("consistent", 2)):
        for strategy, actuation in (("torque", 1), ("voltage", 2)):
            rhs = per_call([str(RHS_EXAMPLE), "derivative" if actuation == 1 else "voltage", model])
            me = [str(ME_EXAMPLE), str(PLANT_LIBRARY)]
            der = per_call(me + ["derivatives", str(equations), str(actuation)], "fmi2GetDerivatives")
            col = per_call(me + ["column", str(equations), str(actuation)], "fmi2GetDirectionalDerivative")
            sets = per_call(me + ["derivatives", str(equations), str(actuation)], "fmi2SetContinuousStates")
            print(f"  {model:10s} {strategy:7s} right-hand side {rhs:6,.0f}; fmi2GetDerivatives {der:6,.0f} "
                  f"({der / rhs:4.2f}x); one directional-derivative column {col:6,.0f} ({col / rhs:4.2f}x); "
                  f"fmi2SetContinuousStates {sets:5,.0f}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--no-criterion", action="store_true", help="skip cargo bench (slow to build)")
    p.add_argument("--runs", type=int, default=5, help="closed-loop runs per master [5]")
    args = p.parse_args()
    for f in (MASTER, STEPS_EXAMPLE, ME_EXAMPLE, RHS_EXAMPLE, PLANT_LIBRARY, fmu(PLANT),
              fmu("FeedbackLinearization")):
        if not f.exists():
            print(f"error: {f} missing (scripts/bench.sh builds it)", file=sys.stderr)
            return 1

    print(f"UnicyclePlant, one {H * 1e3:g} ms step (torque strategy, beta = xi = 0.1 rad, "
          "T = (-45, 3) N m); best of several repeats")
    rows = [("model called directly (criterion mean; its own tilted, moving state)", None if args.no_criterion else model_direct()),
            ("through fmi2DoStep (Rust loop)", through_fmi2dostep()),
            ("through fmpy (FMU2Slave.doStep)", through_fmpy()),
            ("through libcosim (simulate_until)", through_libcosim())]
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "r.csv"
        one, one_cpu = wall(master_args(out, H), 4 * args.runs, cpu=True)
        full = wall(master_args(out, 5.0, ["--output-interval", "5"]), args.runs)
        rows.append(("through the Rust master (closed loop, both FMUs, per step)", (full - one) / 4999))
        base = rows[0][1] or rows[1][1]
        for name, s in rows:
            if s is None:
                print(f"  {name:58s}       (skipped)")
            else:
                print(f"  {name:58s} {s * 1e6:8.2f} µs  {s / base:6.2f}x")

        print("\nInstructions per 1 ms step (callgrind; run of 5 s minus a run of one step)")
        if shutil.which("valgrind") is None:
            print("  valgrind not installed: skipped")
        else:
            sets = [f"{PLANT}.{k}={v}" for k, v in PLANT_SETS.items()]
            ex = [str(STEPS_EXAMPLE), str(fmu(PLANT)), repr(H)]
            plant, _, _ = per_step(ex + ["1001", "1", *sets], ex + ["1", "1", *sets], 1000)
            print(f"  UnicyclePlant fmi2DoStep (Rust loop)                    {plant:10,.0f}")
            for label, extra in [("CSV row every step", []),
                                 ("--output-interval 5 (one row at the end)", ["--output-interval", "5"])]:
                total, own, do_step = per_step(master_args(out, 5.0, extra), master_args(out, H, extra), 4999)
                print(f"  master closed loop, {label:42s} {total:10,.0f}  (master's own, net of "
                      f"every FMU call: {own:,.0f}; both FMUs' fmi2DoStep {do_step:,.0f}, "
                      f"loop / fmi2DoStep = {total / do_step:.3f})")
            model_exchange_costs()

        print(f"\nFull 5 s closed loop of experiment 5-1 (5000 steps), runs per second")
        loops = [("Rust master, CSV row every step", wall(master_args(out, 5.0), args.runs)),
                 ("Rust master, --output-interval 5", full),
                 ("fmpy Gauss-Seidel loop (Python)", min(fmpy_closed_loop() for _ in range(2))),
                 ("libcosim (Jacobi, worker threads)", min(libcosim_closed_loop() for _ in range(2)))]
        for name, s in loops:
            print(f"  {name:40s} {1 / s:8.2f} runs/s  ({s * 1e3:7.1f} ms a run)")
        print(f"  Rust master, one step (start-up)         {1 / one:8.2f} runs/s  ({one * 1e3:7.1f} ms a run,"
              f" {one_cpu * 1e3:.1f} ms CPU)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
