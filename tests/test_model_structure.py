"""ModelStructure as a master that trusts the XML reads it (fmpy.read_model_description), checked
against what each FMU does:

- Outputs: an output declared with no dependencies does not change when inputs are set between
  two steps (and one declared to depend on an input changes on such a set); the outputs do
  change over the following fmi2DoStep, so the check has teeth.
- InitialUnknowns: each declares its dependencies; in initialization mode one known changed at
  a time moves only the InitialUnknowns that list it.
- Model Exchange: each state and each input changed alone moves only the derivatives and outputs
  that list it, and every listed dependency moves its unknown in some configuration.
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
    if fmu.unpacked.model_id == "AdaptiveFuzzy":
        return {"beta": 0.1, "xi": 0.05, "v_max": 1e6}  # no saturation: every voltage answers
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
            # A Boolean (a saturation flag) need not flip on a small change.
            assert changed or unknown.variable.type != "Real", f"{model_id}.{name} is declared to depend on {declared} but a set of them did not change it"
        else:
            assert not changed, f"{model_id}.{name} is declared with no dependency but changed on a set: {before[name]} -> {after[name]}"
    # The inputs do act over the next step on the outputs that did not follow them at once.
    fmu.step_ok(H, H)
    stepped = outputs_of(fmu)
    later = [u.variable.name for u in md.outputs if u.dependencies is not None and not u.dependencies]
    moved = [n for n in later if stepped[n] != after[n]]
    assert moved or not later, f"{model_id}: no output changed over the step after the inputs were set"


def declared(unknown) -> set[str] | None:
    """The names an unknown is declared to depend on (None: every known)."""
    return None if unknown.dependencies is None else {d.name for d in unknown.dependencies}


def perturbed(var, value):
    """A different admissible value of a known."""
    if var.type == "Boolean":
        return not value
    if var.type == "Integer":
        return {1: 2, 2: 1}.get(value, value + 1)
    return value * 1.05 if value != 0 else 0.01


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_initial_unknowns_change_only_with_what_they_declare(instance, model_id):
    """In initialization mode each known (input or parameter) is changed alone: every
    InitialUnknown that moves lists it among its dependencies. The declarations are not "all
    knowns" any more, so a master can order the initialization without an algebraic loop."""
    md = instance(model_id).unpacked.model_description
    knowns = [v for v in md.modelVariables
              if v.causality == "input" or (v.causality == "parameter" and v.initial == "exact")]
    unknowns = md.initialUnknowns
    assert all(u.dependencies is not None for u in unknowns), "every InitialUnknown declares its dependencies"
    configs = [{"actuation": 1}, {"actuation": 2}] if model_id == "UnicyclePlant" else [{}]
    moved = 0
    for config in configs:
        fmu = instance(model_id)
        fmu.set(**(start_values(fmu) | config))
        fmu.fmu.setupExperiment(startTime=0.0)
        fmu.fmu.enterInitializationMode()
        names = [u.variable.name for u in unknowns]
        base = dict(zip(names, fmu.get(*names)))
        for k in knowns:
            (old,) = fmu.get(k.name)
            new = perturbed(k, PERTURBED.get(k.name, old))
            try:
                fmu.set(**{k.name: new})
                after = dict(zip(names, fmu.get(*names)))
            except Exception:  # noqa: BLE001 - a value this configuration refuses: nothing to learn
                fmu.set(**{k.name: old})
                continue
            for u in unknowns:
                name = u.variable.name
                if after[name] != base[name]:
                    moved += 1
                    deps = declared(u)
                    assert deps is None or k.name in deps, (
                        f"{model_id} ({config}): InitialUnknown {name} changed when {k.name} was set "
                        f"({base[name]} -> {after[name]}) but declares only {sorted(deps)}")
            fmu.set(**{k.name: old})
            assert dict(zip(names, fmu.get(*names))) == base, f"{k.name} set back: values differ"
        fmu.fmu.exitInitializationMode()
    assert moved, f"{model_id}: no InitialUnknown moved at all (the check has no teeth)"


ME_CONFIGS = {
    "UnicyclePlant": [{"equations": e, "actuation": a, "d_amplitude": 1.0, "d_omega": 3.0}
                      for e in (1, 2) for a in (1, 2)],
    "FeedbackLinearization": [{"equations": 1}, {"equations": 2}],
    # Unsaturated (a small lean), and with the consequents at the projection's bound.
    "AdaptiveFuzzy": [{"fuzzy_inputs": 1}, {"fuzzy_inputs": 2},
                      {"use_projection": True, "projection_bound": 0.5, "f_hat_init": 0.5}],
}

#: Declared dependencies no configuration above moves, on purpose: a consequent's rate depends
#: on the other consequents of its loop only through the saturation gate of
#: freeze_when_saturated (checked one way only: a change must be declared).
def through_the_gate(model_id: str, unknown: str, known: str) -> bool:
    return model_id == "AdaptiveFuzzy" and unknown.startswith("der(f") and known.startswith("f")


@pytest.mark.parametrize("model_id", sorted(ME_CONFIGS))
def test_run_time_dependencies_hold_in_model_exchange(instance, model_id):
    """Each state (fmi2SetContinuousStates) and each input (fmi2SetReal in continuous-time mode)
    is changed alone: a derivative or output that moves declares it, and every declared
    dependency moves its unknown in at least one configuration (both models and strategies)."""
    md = instance(model_id).unpacked.model_description
    states = [u.variable.derivative.name for u in md.derivatives]
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    unknowns = [u for u in list(md.derivatives) + list(md.outputs) if u.variable.type == "Real"]
    names = [u.variable.name for u in unknowns]
    seen: set[tuple[str, str]] = set()
    for config in ME_CONFIGS[model_id]:
        fmu = instance(model_id, model_exchange=True)
        lean = {"beta_0": 0.1, "xi_0": 0.05, "theta_dot_0": 0.3, "psi_dot_0": -0.2,
                "beta_dot_0": 0.1, "xi_dot_0": -0.1} if model_id == "UnicyclePlant" else {}
        small = {"beta": 0.01, "xi": -0.01, "beta_dot": 0.02, "xi_dot": -0.02} if model_id == "AdaptiveFuzzy" else {}
        fmu.me_initialize(**config, **lean, **({n: PERTURBED[n] for n in inputs} | small))
        if model_id == "AdaptiveFuzzy" and not config.get("use_projection"):
            # Consequents that differ rule by rule, so that the fuzzy estimates move with x.
            fmu.set_states([0.3 * ((7 * i) % 11 - 5) for i in range(fmu.nx)])
        fmu.fmu.setTime(0.05)
        base = dict(zip(names, fmu.get(*names)))

        def check(known: str) -> None:
            after = dict(zip(names, fmu.get(*names)))
            for u in unknowns:
                name = u.variable.name
                # A state's output is the state itself (dependencies="").
                if after[name] != base[name] and name != known:
                    seen.add((name, known))
                    deps = declared(u)
                    assert deps is None or known in deps, (
                        f"{model_id} ({config}): {name} changed with {known} "
                        f"({base[name]} -> {after[name]}) but declares only {sorted(deps)}")

        for i, state in enumerate(states):
            x = fmu.states()
            x2 = list(x)
            x2[i] += 1e-3
            fmu.set_states(x2)
            check(state)
            fmu.set_states(x)
        for name in inputs:
            (old,) = fmu.get(name)
            fmu.set(**{name: old + 0.25})
            check(name)
            fmu.set(**{name: old})
        assert dict(zip(names, fmu.get(*names))) == base
    for u in unknowns:
        for d in declared(u) or ():
            if through_the_gate(model_id, u.variable.name, d):
                continue
            assert (u.variable.name, d) in seen, (
                f"{model_id}: {u.variable.name} declares {d} but no change of {d} moved it")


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
