"""ModelStructure as a master that trusts the XML reads it (fmpy.read_model_description), checked
against what each FMU does:

- Outputs: an output declared with no dependencies does not change when inputs are set between
  two steps (and one declared to depend on an input changes on such a set); the outputs do
  change over the following fmi2DoStep, so the check has teeth.
- InitialUnknowns: declared without `dependencies` (all knowns): in initialization mode they
  follow the inputs and parameters set, which a master may rely on when it propagates initial
  values (libcosim does).
"""

from __future__ import annotations


import pytest

from conftest import REQUIRED_FMUS
from experiments import EXPERIMENTS

H = 1e-3

#: Input values that differ from the start values and keep every law finite.
PERTURBED = {
    "T_theta": 1.5, "T_psi": -2.0, "v1": 3.0, "v2": -4.0, "d1": 0.5, "d2": -0.5,
    "theta": 0.1, "psi": -0.2, "beta": 0.05, "xi": -0.04, "theta_dot": 0.3, "psi_dot": -0.1,
    "beta_dot": 0.2, "xi_dot": -0.3, "beta_ref": 0.01, "xi_ref": -0.02,
}


def start_values(fmu) -> dict:
    """A lean, so that every controller output is nonzero, and the voltage strategy for the plant
    (its currents then depend on the inputs)."""
    if fmu.unpacked.model_id == "UnicyclePlant":
        return {"actuation": 2, "beta_0": 0.1, "xi_0": 0.05}
    return {"beta": 0.1, "xi": 0.05}


def outputs_of(fmu) -> dict:
    md = fmu.unpacked.model_description
    names = [u.variable.name for u in md.outputs]
    return dict(zip(names, fmu.get(*names)))


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_outputs_change_on_a_set_only_where_declared(instance, model_id):
    fmu = instance(model_id)
    md = fmu.unpacked.model_description
    fmu.initialize(**start_values(fmu))
    fmu.step_ok(0.0, H)
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs and md.outputs
    before = outputs_of(fmu)
    fmu.set(**{n: PERTURBED[n] for n in inputs})
    after = outputs_of(fmu)
    for unknown in md.outputs:
        name = unknown.variable.name
        declared = [d.name for d in unknown.dependencies] if unknown.dependencies is not None else inputs
        changed = after[name] != before[name]
        if declared:
            assert changed, f"{model_id}.{name} is declared to depend on {declared} but a set of them did not change it"
        else:
            assert not changed, f"{model_id}.{name} is declared with no dependency but changed on a set: {before[name]} -> {after[name]}"
    # The inputs do act over the next step.
    fmu.step_ok(H, H)
    stepped = outputs_of(fmu)
    moved = [n for n in stepped if stepped[n] != after[n]]
    assert moved, f"{model_id}: no output changed over the step after the inputs were set"


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_initial_unknowns_follow_the_knowns_in_initialization(instance, model_id):
    fmu = instance(model_id)
    md = fmu.unpacked.model_description
    assert md.initialUnknowns
    for unknown in md.initialUnknowns:
        assert unknown.dependencies is None, f"{unknown.variable.name}: declared as depending on all knowns"
    fmu.set(**start_values(fmu))
    fmu.fmu.setupExperiment(startTime=0.0)
    fmu.fmu.enterInitializationMode()
    names = [u.variable.name for u in md.initialUnknowns]
    before = dict(zip(names, fmu.get(*names)))
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    fmu.set(**{n: PERTURBED[n] for n in inputs})
    after = dict(zip(names, fmu.get(*names)))
    changed = [n for n in names if after[n] != before[n]]
    assert changed, f"{model_id}: no InitialUnknown follows the inputs in initialization"
    # The laws' demands and the plant's currents (voltage strategy) answer at once.
    expected = {"UnicyclePlant": {"i1", "i2"}, "FeedbackLinearization": {"T_theta", "T_psi"},
                "AdaptiveFuzzy": {"v1_unsat", "v2_unsat"}}[model_id]
    assert set(changed) >= expected, f"{model_id}: {changed}"
    fmu.fmu.exitInitializationMode()


def test_initial_state_parameters_and_start_values(instance):
    """theta_0 .. xi_dot_0 set the plant's initial state; per coordinate the one set last of the
    parameter and the state output's start value wins, 0 included (tests/test_parameter_switches.py
    checks the order both ways)."""
    names = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")
    only_parameters = instance("UnicyclePlant")
    only_parameters.initialize(**{f"{n}_0": 0.01 * (i + 1) for i, n in enumerate(names)})
    assert only_parameters.get(*names) == [0.01 * (i + 1) for i in range(len(names))]
    assert only_parameters.get(*(f"{n}_0" for n in names)) == [0.01 * (i + 1) for i in range(len(names))]
    only_starts = instance("UnicyclePlant")
    only_starts.initialize(beta=0.2, xi=-0.1)
    assert only_starts.get("beta", "xi", "beta_0", "xi_0") == [0.2, -0.1, 0.0, 0.0]
    both = instance("UnicyclePlant")
    both.initialize(beta=0.2, beta_0=0.3, xi=-0.1, xi_0=0.0)  # in this order, in one call
    assert both.get("beta", "xi") == [0.3, 0.0]
    # The same run, whichever way it was given.
    a, b = instance("UnicyclePlant"), instance("UnicyclePlant")
    lean = EXPERIMENTS["5-1"].lean
    a.initialize(beta_0=lean)
    b.initialize(beta=lean)
    for k in range(20):
        a.step_ok(k * H, H)
        b.step_ok(k * H, H)
    assert a.get(*names) == b.get(*names)
    assert a.get("beta")[0] != lean
