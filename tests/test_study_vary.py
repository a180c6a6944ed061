"""`--vary` on the controllers' parameters (fl.kp1 .. fl.use_torque_limit, af.kp1 .. af.v_max) and
on the experiment's set-up per loop (beta_0, xi_0, d_amplitude, d_omega, stop, unprefixed or under
fl. / af.): bad values refused in one line naming the parameter, the value and the rule; the values
routed to the right FMU; the production loop and the fmpy oracle equal to the bit on them (a
Boolean switch included)."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest

from conftest import FMU_DIR, REPO_ROOT, fmu_path

sys.path.insert(0, str(REPO_ROOT))
from study import closed_loop, rust_loop  # noqa: E402
from study.__main__ import nominal_values  # noqa: E402
from study.fmus import ref_for  # noqa: E402
from study.spec import SpecError, StudySpec, loop_values, stall_torque  # noqa: E402
from study.tasks import METRICS  # noqa: E402
from experiments import EXPERIMENTS  # noqa: E402

MODELS = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")
LEAN_11 = EXPERIMENTS["5-2"].lean  # AF's lean, which the like-for-like study gives both


@pytest.fixture(scope="module")
def nominal():
    for m in MODELS:
        fmu_path(m)
    return nominal_values(FMU_DIR / "UnicyclePlant.fmu")


def spec(nominal, vary, configs=("fl-consistent", "af-consistent"), runs=2, **kw) -> StudySpec:
    return StudySpec(runs=runs, seed=3, configs=list(configs), nominal=nominal, vary=vary, **kw)


BAD = {
    "gain": ({"fl.kp1": "-1"}, "fl.kp1 = -1 (-1): a gain cannot be negative"),
    "v_max-range": ({"af.v_max": "uniform:-1,50"},
                    "af.v_max = uniform:-1,50 (range -1 .. 50): a voltage limit cannot be negative"),
    "gamma-nan": ({"af.gamma1": "nan"}, "af.gamma1: 'nan' is not a finite number"),
    "torque-limit": ({"fl.torque_limit": "-5"}, "fl.torque_limit = -5 (-5): a torque limit cannot "
                     "be negative"),
    "boolean-half": ({"fl.use_torque_limit": "0.5"},
                     "fl.use_torque_limit = 0.5 (0.5): a Boolean switch takes 0 or 1"),
    "boolean-uniform": ({"fl.use_torque_limit": "uniform:0,1"}, "a Boolean switch takes 0 or 1"),
    "stop-below-step": ({"stop": "0.0005"}, "stop = 0.0005 (0.0005): the horizon must be >= the "
                        "step (0.001 s)"),
    "stop-too-long": ({"af.stop": "2000"}, "--step 0.001 / af.stop 2000: 2000000 communication "
                      "steps a run, at most 1000000"),
    "stop-percent": ({"stop": "uniform:10%"}, "--vary stop=uniform:10%: stop has no single "
                     "nominal value"),
    "lean": ({"fl.beta_0": "2"}, "fl.beta_0 = 2 (2): the initial lean must stay below fall_angle"),
    "no-such-loop": ({"af.kp1": "300"}, "--vary af.kp1: no af loop in --configs fl-consistent"),
    "stall-volts": ({"fl.torque_limit": "stall:0"}, "fl.torque_limit: 'stall:0': stall takes one "
                    "voltage > 0"),
    "stall-elsewhere": ({"fl.kp1": "stall:50"}, "fl.kp1: unknown distribution 'stall'"),
    "unknown": ({"fl.v_max": "40"}, "fl.v_max: not a parameter the study can vary"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_controller_and_set_up_values_are_refused_naming_them(nominal, case):
    vary, needle = BAD[case]
    configs = ("fl-consistent",) if case == "no-such-loop" else ("fl-consistent", "af-consistent")
    with pytest.raises(SpecError) as e:
        spec(nominal, vary, configs).validate()
    assert needle in str(e.value) and "\n" not in str(e.value), str(e.value)


def test_the_command_refuses_a_bad_gain_in_one_line_and_writes_nothing(tmp_path):
    out = tmp_path / "s"
    res = subprocess.run([sys.executable, "-m", "study", "--runs", "1", "--configs", "fl-printed",
                          "--vary", "fl.kd2=-3", "--no-progress", "--out", str(out)],
                         cwd=REPO_ROOT, env={"PYTHONPATH": str(REPO_ROOT), "PATH": "/usr/bin:/bin"},
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 2, res.stderr
    assert res.stderr == "error: fl.kd2 = -3 (-3): a gain cannot be negative\n"
    assert not out.exists()


def test_values_go_to_the_loops_they_name(nominal):
    s = spec(nominal, {"fl.kp1": "100", "af.kp1": "300", "fl.use_torque_limit": "1",
                       "fl.torque_limit": "stall:50", "beta_0": "0.1", "af.beta_0": "0.05",
                       "stop": "3", "af.stop": "4", "d_amplitude": "0", "k_m": "0.3", "m_s": "18"},
             controller="exact")
    s.validate()
    plant, ctrl = s.sample(0)
    pv, cv, stop = loop_values("fl-consistent", plant, ctrl, None)
    assert pv == {"beta_0": 0.1, "d_amplitude": 0.0, "k_m": 0.3, "m_s": 18.0}
    # the controller gets its own parameters, nothing of AF's, and of the exact robot what its
    # model has: FL's has no motors (k_m would be an unknown name, the run an exception)
    assert cv == {"m_s": 18.0, "kp1": 100.0, "use_torque_limit": True,
                  "torque_limit": 0.3 * (50 / 1.6) / 0.26}
    assert stop == 3.0
    pv, cv, stop = loop_values("af-consistent", plant, ctrl, None)
    assert pv == {"beta_0": 0.05, "d_amplitude": 0.0, "k_m": 0.3, "m_s": 18.0} and stop == 4.0
    assert cv == {"k_m": 0.3, "m_s": 18.0, "kp1": 300.0}
    # the nominal motors' stall torque at 50 V, docs/study.md's 31.25 N m
    assert stall_torque(50.0, nominal) == pytest.approx(31.25, rel=1e-15)


def test_an_exact_controller_with_perturbed_motors_runs_both_loops(nominal):
    """--controller exact with the motors perturbed: FL's model has no motor parameters, so they
    must not reach it (the run was an `exception`: FeedbackLinearization has no variable B_m)."""
    from study.tasks import run_pairs

    refs = {m: ref_for(FMU_DIR / f"{m}.fmu") for m in MODELS}
    s = spec(nominal, {}, runs=1, levels=[20], perturb=["k_m", "B_m", "m_s"], controller="exact",
             stop=0.2)
    s.validate()
    rows = run_pairs([(0, c) for c in s.configs], {0: s.sample(0)}, refs, None, s.stop, s.step,
                     s.upright_deg, set())
    assert [(r["config"], r["outcome"], r["message"][:60]) for r, _ in rows] == [
        ("fl-consistent", "ok", ""), ("af-consistent", "ok", "")]


def test_both_loop_paths_agree_on_controller_and_set_up_values(nominal):
    """A few short loops of a like-for-like set-up (FL's torque limited to the sampled motors'
    stall torque, a Boolean switched on; AF's gains and limit changed; the lean, disturbance and
    horizon set per loop) through the Rust loop and the fmpy oracle: every result equal."""
    refs = {m: ref_for(FMU_DIR / f"{m}.fmu") for m in MODELS}
    s = spec(nominal, {"fl.use_torque_limit": "1", "fl.torque_limit": "stall:50",
                       "beta_0": f"{LEAN_11!r}", "xi_0": f"{LEAN_11!r}", "fl.xi_0": "0.3",
                       "af.v_max": "uniform:35,45", "af.gamma1": "500", "af.kd2": "list:30,50",
                       "d_amplitude": "5", "fl.stop": "0.4", "af.stop": "0.6"},
             configs=("fl-consistent", "fl-printed", "af-consistent"), runs=2, levels=[20],
             perturb=["k_m", "R_a", "n_gear", "m_s"])
    s.validate()
    for run in range(2):
        for config in s.configs:
            plant, ctrl, stop = loop_values(config, *s.sample(run), s.stop)
            a, trace, _ = closed_loop.run_one(config, plant, ctrl, refs, stop=stop, keep_trace=True)
            b, _, _ = rust_loop.run_one(config, plant, ctrl, refs, stop=stop)
            differ = [k for k in METRICS if not (a[k] == b[k] or (isinstance(a[k], float)
                      and math.isnan(a[k]) and math.isnan(b[k])))]
            assert not differ, (run, config, {k: (a[k], b[k]) for k in differ})
            assert a["outcome"] == "ok" and a["end_time"] == pytest.approx(stop), (config, a)
            lean = 0.3 if config.startswith("fl") else LEAN_11
            assert (trace["xi"][0], trace["beta"][0]) == (lean, LEAN_11)
            if config.startswith("fl"):  # the limit holds: no torque above the stall torque
                limit = ctrl["torque_limit"]
                assert max(a["peak_abs_T_theta"], a["peak_abs_T_psi"]) <= limit + 1e-12
                assert max(a["peak_abs_T_theta"], a["peak_abs_T_psi"]) == pytest.approx(limit)
            else:
                assert a["peak_abs_v1"] == ctrl["v_max"] and 35 <= ctrl["v_max"] <= 45
