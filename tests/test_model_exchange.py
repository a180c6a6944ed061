"""Model Exchange next to co-simulation, in one FMU and one binary: fmpy integrates the plant with
CVode and gets what the plant's own integrator gets in co-simulation; the fall is an event.

- Both interfaces are declared with one model identifier (the binary is the same file).
- fmpy's simulate_fmu runs each Model Exchange FMU's default experiment under CVode.
- Open loop, constant inputs, both models and both strategies (the voltage one with the built-in
  disturbance): the Model Exchange trajectory under CVode (rtol 1e-11) equals the co-simulation
  one (rtol 1e-12) within 1e-6 rad at every output point.
- The adaptive controller alone, constant inputs: its consequents integrated by CVode equal the
  co-simulation's exact integral over each step (within 1e-9 V).
- The fall: the time the event indicator locates (reported in the FMU's log when it sets
  terminateSimulation) equals the co-simulation fmi2Discard time (lastSuccessfulTime) within 1e-6 s.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import fmu_path

#: The FMUs that offer Model Exchange: all three.
ME_FMUS = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")

ANGLES = ("theta", "psi", "beta", "xi")

CASES = {
    "printed-torque": {"equations": 1, "actuation": 1, "T_theta": 0.4, "T_psi": -0.3},
    "consistent-torque": {"equations": 2, "actuation": 1, "T_theta": 0.4, "T_psi": -0.3},
    "printed-voltage": {"equations": 1, "actuation": 2, "v1": 2.0, "v2": -1.5,
                        "d_amplitude": 1.0, "d_omega": 20.0},
    "consistent-voltage": {"equations": 2, "actuation": 2, "v1": 2.0, "v2": -1.5,
                           "d_amplitude": 1.0, "d_omega": 20.0},
}


def simulate(model_id: str, fmi_type: str, **kw):
    """simulate_fmu with the FMU's log messages collected."""
    messages: list[str] = []

    def logger(component, instance_name, status, category, message):
        messages.append(message.decode())

    result = simulate_fmu(str(fmu_path(model_id)), fmi_type=fmi_type, logger=logger, **kw)
    return result, messages


@pytest.mark.parametrize("model_id", ME_FMUS)
def test_one_binary_offers_both_interfaces(fmus, model_id):
    md = fmus[model_id].model_description
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == model_id
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative


@pytest.mark.parametrize("model_id", ME_FMUS)
def test_default_experiment_runs_in_model_exchange_under_cvode(fmus, model_id):
    md = fmus[model_id].model_description
    result, messages = simulate(model_id, "ModelExchange", solver="CVode")
    assert result["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert not [m for m in messages if "rror" in m], messages


def co_simulation(instance, values: dict, stop: float, h: float = 1e-3):
    """The plant alone in co-simulation: the angles at every communication point, and the time it
    stopped (stop, or the fall's fmi2Discard time)."""
    fmu = instance("UnicyclePlant")
    fmu.initialize(rtol=1e-12, atol=1e-14, **values)
    rows = [fmu.get(*ANGLES)]
    n = round(stop / h)
    for k in range(n):
        if fmu.do_step(k * h, h) != 0:
            return np.array(rows), fmu.last_successful_time()
        rows.append(fmu.get(*ANGLES))
    return np.array(rows), stop


@pytest.mark.parametrize("case", CASES)
def test_model_exchange_under_cvode_matches_co_simulation(instance, case):
    values = {"beta_0": 0.05, "xi_0": -0.03, **CASES[case]}
    stop = 0.25
    cs, end = co_simulation(instance, values, stop)
    assert end == stop, f"{case}: the robot fell in co-simulation at {end}"
    me, messages = simulate("UnicyclePlant", "ModelExchange", solver="CVode", relative_tolerance=1e-11,
                            output_interval=1e-3, stop_time=stop, start_values=values, record_events=False)
    assert len(me) == len(cs), (len(me), len(cs))
    worst = max(float(np.max(np.abs(me[name] - cs[:, i]))) for i, name in enumerate(ANGLES))
    print(f"{case}: largest difference {worst:.3g} rad")
    assert worst < 1e-6, f"{case}: Model Exchange and co-simulation differ by {worst} rad"
    # The comparison has teeth: the robot moves by far more than the bound.
    assert float(np.max(np.abs(cs[:, 3] - cs[0, 3]))) > 1e-2


FALL = re.compile(r"terminateSimulation: the robot fell at t = ([0-9.eE+-]+) s: \|(beta|xi)\|")


@pytest.mark.parametrize("equations", [1, 2])
def test_the_fall_is_an_event_at_the_co_simulation_discard_time(instance, equations):
    values = {"equations": equations, "beta_0": 0.05, "xi_0": 0.1}
    _, t_discard = co_simulation(instance, values, stop=3.0)
    assert t_discard < 3.0, "the robot did not fall in co-simulation"
    result, messages = simulate("UnicyclePlant", "ModelExchange", solver="CVode",
                                relative_tolerance=1e-11, output_interval=1e-3, stop_time=3.0,
                                start_values=values)
    falls = [FALL.search(m) for m in messages]
    falls = [m for m in falls if m]
    assert falls, f"no fall reported: {messages}"
    t_event = float(falls[0].group(1))
    print(f"equations {equations}: event {t_event!r} s, discard {t_discard!r} s")
    assert abs(t_event - t_discard) < 1e-6, (t_event, t_discard)
    # fmpy stopped there: nothing recorded after the event.
    assert result["time"][-1] <= t_event + 1e-12


def test_adaptive_consequents_under_cvode_match_co_simulation():
    """With its inputs held, the adaptation law's rate is constant over a step: co-simulation
    integrates it exactly, so CVode must land on the same consequents and voltages."""
    values = {"beta": 0.05, "xi": -0.03, "beta_dot": 0.1, "xi_dot": -0.2}
    kw = dict(output_interval=1e-3, stop_time=1.0, start_values=values)
    me, messages = simulate("AdaptiveFuzzy", "ModelExchange", solver="CVode", relative_tolerance=1e-10,
                            record_events=False, output=["F1_hat", "F2_hat", "v1_unsat", "v2_unsat"], **kw)
    cs, _ = simulate("AdaptiveFuzzy", "CoSimulation", output=["F1_hat", "F2_hat", "v1_unsat", "v2_unsat"], **kw)
    assert len(me) == len(cs)
    worst = max(float(np.max(np.abs(me[n] - cs[n]))) for n in ("F1_hat", "F2_hat", "v1_unsat", "v2_unsat"))
    print(f"largest difference {worst:.3g} V")
    assert worst < 1e-9, worst
    assert abs(float(cs["F1_hat"][-1])) > 1.0  # the consequents did adapt
