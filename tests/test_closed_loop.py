"""Closed loop UnicyclePlant + FeedbackLinearization through fmpy (two FMU2Slave
instances), Gauss-Seidel with the controller first: set the controller's inputs from the plant's
outputs, step the controller, read its torques, set them as the plant's inputs, step the plant.
Paper experiment 5-1 (experiments/paper.json: initial lean, gains), 3 s. With an exact model and
kd = 2 sqrt(kp) the response is beta0 (1 + a1 t) e^(-a1 t), xi0 (1 + a2 t) e^(-a2 t) with
a = sqrt(kp) (9 and 8); the zero-order hold of the torques over each communication step makes
the deviation O(h)."""

import math

import pytest

from conftest import STATE_NAMES
from experiments import EXPERIMENTS

T_END = 3.0
E = EXPERIMENTS["5-1"]
ANGLE0 = E.lean
A1, A2 = math.sqrt(E.gains["kp1"]), math.sqrt(E.gains["kp2"])


def test_the_gains_are_critically_damped():
    """The analytic response below holds for kd = 2 sqrt(kp) only."""
    assert E.gains["kd1"] == 2 * A1 and E.gains["kd2"] == 2 * A2, E.gains


def closed_loop(instance, h, model):
    plant = instance("UnicyclePlant")
    ctrl = instance("FeedbackLinearization")
    plant.initialize(**E.plant_values(model))
    ctrl.initialize(**E.controller_values(model), beta=ANGLE0, xi=ANGLE0)
    x_vr, x_in_vr = plant.vr(*STATE_NAMES), ctrl.vr(*STATE_NAMES)
    u_out_vr, u_in_vr = ctrl.vr("T_theta", "T_psi"), plant.vr("T_theta", "T_psi")
    t = 0.0
    err_beta = err_xi = 0.0
    max_torque = 0.0
    x = plant.fmu.getReal(x_vr)
    for _ in range(round(T_END / h)):
        ctrl.fmu.setReal(x_in_vr, x)
        ctrl.step_ok(t, h)
        u = ctrl.fmu.getReal(u_out_vr)
        plant.fmu.setReal(u_in_vr, u)
        plant.step_ok(t, h)
        t += h
        x = plant.fmu.getReal(x_vr)
        err_beta = max(err_beta, abs(x[2] - ANGLE0 * (1 + A1 * t) * math.exp(-A1 * t)))
        err_xi = max(err_xi, abs(x[3] - ANGLE0 * (1 + A2 * t) * math.exp(-A2 * t)))
        max_torque = max(max_torque, abs(u[0]), abs(u[1]))
    assert t == pytest.approx(T_END, abs=1e-9)
    # The deviations are (nearly) gone after 3 s.
    assert abs(x[2]) < math.radians(0.06) and abs(x[3]) < math.radians(0.06), x
    return math.degrees(err_beta), math.degrees(err_xi), max_torque


@pytest.fixture(scope="module")
def results():
    return {}


@pytest.mark.parametrize("model", [1, 2])
def test_feedback_linearization_1ms(instance, results, model):
    eb, ex, tmax = closed_loop(instance, 1e-3, model)
    results[(model, 1e-3)] = (eb, ex)
    print(f"model {model}, h = 1 ms: max beta error {eb:.4g} deg, max xi error {ex:.4g} deg, max |T| {tmax:.3g} N m")
    assert eb < 0.06 and ex < 0.06
    assert tmax > 1.0  # the controller really acted


@pytest.mark.parametrize("model", [1, 2])
def test_feedback_linearization_converges_with_h(instance, results, model):
    eb, ex, _ = closed_loop(instance, 1e-4, model)
    eb1, ex1 = results.get((model, 1e-3)) or closed_loop(instance, 1e-3, model)[:2]
    print(f"model {model}, h = 0.1 ms: max beta error {eb:.4g} deg, max xi error {ex:.4g} deg; ratios {eb1 / eb:.3g}, {ex1 / ex:.3g}")
    assert eb1 / eb > 5 and ex1 / ex > 5
    assert eb < 0.006 and ex < 0.006
