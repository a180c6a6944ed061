"""Named refusals, the model's side: an input or parameter that makes a computation
non-finite is refused by the call that meets it, with a message naming the variable the master
set and its value (shortest round-trip, with an exponent); no output is ever non-finite behind
fmi2OK."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import DISCARD, ERROR, OK

CONTROLLER_INPUTS = ("beta", "xi", "beta_dot", "xi_dot", "beta_ref", "xi_ref")


def short(x):
    """How the FMUs print a number: shortest round-trip, exponent without '+'."""
    return repr(x).replace("e+", "e")


def outputs(p):
    names = [v.name for v in p.unpacked.model_description.modelVariables
             if v.causality == "output" and v.type == "Real"]
    return dict(zip(names, p.get_reals(names)))


def messages(p, status):
    return [m[3] for m in p.messages if m[1] == status]


def exit_init_status(p, **values):
    try:
        p.initialize(**values)
        return OK
    except FMICallException as e:
        return e.status


@pytest.mark.parametrize("controller", ["AdaptiveFuzzy", "FeedbackLinearization"])
@pytest.mark.parametrize("name", CONTROLLER_INPUTS)
@pytest.mark.parametrize("value", [1e308, -1e308])
def test_huge_controller_input_in_initialization_is_an_error_naming_it(instance, controller, name, value):
    p = instance(controller)
    status = exit_init_status(p, **{name: value})
    errors = messages(p, ERROR)
    print(f"{controller} {name} = {value}: status {status}; {errors[-1] if errors else outputs(p)}")
    assert status == ERROR
    assert any(f"{name} = {short(value)}" in m for m in errors), errors


@pytest.mark.parametrize("controller", ["AdaptiveFuzzy", "FeedbackLinearization"])
@pytest.mark.parametrize("name", CONTROLLER_INPUTS)
def test_huge_controller_input_while_stepping_is_an_error_naming_it(instance, controller, name):
    p = instance(controller)
    p.initialize(beta=0.05)
    p.step_ok(0.0, 1e-3)
    assert all(math.isfinite(v) for v in outputs(p).values())
    p.set(**{name: -1e308})
    status = p.do_step(1e-3, 1e-3)
    errors = messages(p, ERROR)
    print(f"{controller} {name} = -1e308 while stepping: status {status}; {errors[-1] if errors else ''}")
    assert status == ERROR
    assert any(f"{name} = -1e308" in m for m in errors), errors


@pytest.mark.parametrize("name, value, fmu", [
    ("M", 1e308, "UnicyclePlant"),
    ("R", 1e308, "AdaptiveFuzzy"),
    ("k_m", 5e-324, "AdaptiveFuzzy"),
    ("mf_span_angle", 1e308, "AdaptiveFuzzy"),
])
def test_parameter_that_breaks_the_equations_is_named(instance, name, value, fmu):
    p = instance(fmu)
    status = exit_init_status(p, **{name: value})
    errors = messages(p, ERROR)
    print(f"{fmu} {name} = {value}: status {status}; {errors[-1] if errors else outputs(p)}")
    if status == OK:
        # Accepted: then every output is finite.
        assert all(math.isfinite(v) for v in outputs(p).values())
    else:
        assert status == ERROR
        assert any(f"{name} = {short(value)}" in m for m in errors), errors
        assert not any(len(w) > 40 and w.isdigit() for m in errors for w in m.split())


def test_huge_plant_input_names_it(instance):
    p = instance("UnicyclePlant")
    p.initialize(beta=0.05)
    p.step_ok(0.0, 1e-3)
    p.set(T_theta=1e308)
    status = p.do_step(1e-3, 1e-3)
    log = messages(p, DISCARD) + messages(p, ERROR)
    print(f"UnicyclePlant T_theta = 1e308: status {status}; {log}")
    assert status in (DISCARD, ERROR)
    assert any("T_theta = 1e308" in m for m in log), log
    assert all(math.isfinite(v) for v in outputs(p).values())
