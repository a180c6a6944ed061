"""Explicit switches instead of sentinel zeros: every value a user may want, 0 included, can be
asked for. The plant's initial state takes the route set last per coordinate (the `*_0`
parameter or the state output's start value); the Boolean switches use_h_max, use_torque_limit,
g_from_nominal, mf_sigma_from_spacing and use_projection each turn their value parameter on, and
the value parameters themselves refuse 0 by name with their rule."""

import pytest
from fmpy.fmi1 import FMICallException

from conftest import DISCARD, ERROR, OK

H = 1e-3


def started_in_init_mode(p):
    p.fmu.setupExperiment(startTime=0.0)
    p.fmu.enterInitializationMode()


@pytest.mark.parametrize("order, want", [(("beta", "beta_0"), 0.0), (("beta_0", "beta"), 0.1)])
def test_the_initial_state_route_set_last_wins(instance, order, want):
    values = {"beta": 0.1, "beta_0": 0.0}
    p = instance("UnicyclePlant")
    for name in order:
        p.set(**{name: values[name]})
    started_in_init_mode(p)
    # Both read back in initialization mode: the state output the value the run starts from,
    # the parameter the value it was given.
    assert p.get("beta", "beta_0") == [want, 0.0]
    p.fmu.exitInitializationMode()
    assert p.get("beta") == [want]
    # The same run as a plant given `want` by the start value alone.
    q = instance("UnicyclePlant")
    q.initialize(beta=want)
    for k in range(5):
        p.step_ok(k * H, H)
        q.step_ok(k * H, H)
    assert p.get("beta", "xi", "beta_dot") == q.get("beta", "xi", "beta_dot")


def test_the_routes_are_tracked_per_coordinate(instance):
    p = instance("UnicyclePlant")
    p.set(xi_0=0.2)
    p.set(beta=0.1, xi=0.05)  # xi's start set after xi_0: 0.05 wins
    p.set(beta_0=0.3)
    started_in_init_mode(p)
    assert p.get("beta", "xi", "beta_0", "xi_0") == [0.3, 0.05, 0.3, 0.2]


def test_h_max_is_honoured_only_with_use_h_max(instance):
    def steps(**values):
        p = instance("UnicyclePlant")
        p.initialize(beta=0.05, **values)
        status = p.do_step(0.0, H)
        return status, p.get("n_steps")[0], p.messages

    free = steps(h_max=1e-5)
    assert free[0] == OK and free[1] < 10, free
    bounded = steps(use_h_max=True, h_max=1e-5)
    assert bounded[0] == OK and bounded[1] >= 100, bounded
    tiny = steps(use_h_max=True, h_max=1e-300)
    assert tiny[0] == DISCARD, tiny
    assert any("h_max = 1e-300 s is too small" in m[3] for m in tiny[2]), tiny[2]
    assert steps(h_max=1e-300)[0] == OK


def fl_torques(instance, **values):
    c = instance("FeedbackLinearization")
    c.initialize(beta=0.2, xi=-0.1, **values)
    return c.get("T_theta", "T_psi")


def test_torque_limit_clamps_only_with_use_torque_limit(instance):
    free = fl_torques(instance, torque_limit=1e-3)
    assert min(abs(t) for t in free) > 1e-3, free
    assert fl_torques(instance, use_torque_limit=True, torque_limit=1e-3) == [
        1e-3 if t > 0 else -1e-3 for t in free]
    assert fl_torques(instance, use_torque_limit=True) == free  # the start 100 N m is not reached


def af_run(instance, steps=50, **values):
    c = instance("AdaptiveFuzzy")
    c.initialize(beta=0.05, xi=-0.03, beta_dot=0.2, **values)
    names = ("v1", "v2", "F1_hat", "F2_hat")
    for k in range(steps):
        c.step_ok(k * H, H)
    return c.get(*names)


@pytest.mark.parametrize("switch, value_change", [
    ("g_from_nominal", {"g1": 5.0}),
    ("mf_sigma_from_spacing", {"mf_sigma_angle": 0.5}),
])
def test_a_switch_turned_off_alone_changes_nothing(instance, switch, value_change):
    """The value parameters start at what the switch computes for the defaults."""
    default = af_run(instance)
    assert af_run(instance, **{switch: False}) == default
    assert af_run(instance, **value_change) == default  # ignored while the switch is on
    assert af_run(instance, **{switch: False}, **value_change) != default


def test_projection_bounds_the_consequents_only_with_use_projection(instance):
    free = af_run(instance, projection_bound=1e-3)
    assert abs(free[2]) > 1e-3, free
    bounded = af_run(instance, use_projection=True, projection_bound=1e-3)
    assert abs(bounded[2]) <= 1e-3 and abs(bounded[3]) <= 1e-3, bounded


@pytest.mark.parametrize("model_id, name", [
    ("UnicyclePlant", "h_max"),
    ("FeedbackLinearization", "torque_limit"),
    ("AdaptiveFuzzy", "g1"),
    ("AdaptiveFuzzy", "g2"),
    ("AdaptiveFuzzy", "mf_sigma_angle"),
    ("AdaptiveFuzzy", "mf_sigma_rate"),
    ("AdaptiveFuzzy", "projection_bound"),
])
def test_zero_is_refused_by_name_with_the_rule(instance, model_id, name):
    p = instance(model_id)
    with pytest.raises(FMICallException) as e:
        p.set(**{name: 0.0})
    assert e.value.status == ERROR
    assert [m[3] for m in p.messages if m[1] == ERROR] == [f"fmi2SetReal: {name} = 0 refused: must be > 0"]
    assert p.unpacked.start(name) > 0  # a sensible start, as the rule asks
