"""Voltage strategy with v = 0 (no disturbance) while the robot moves: the motors only take
energy out (docs/spec/motors.md).

With L_a = 0 and v = d = 0 the armature current is i_k = -k_b omega_k / R_a, so i_k omega_k <= 0:
electrical power only flows out of the mechanism into the resistance. The motor shaft speeds come
from the wheel rates: omega = -(psi_dot, theta_dot)/n for the printed model and
omega = -(psi_dot - beta_dot, theta_dot - xi_dot)/n for the consistent one. For the consistent
model the robot's mechanical energy T + V (docs/spec/consistent-model.md) plus the rotors'
1/2 J_m omega^2 never increases, and decreases by the dissipated energy
int (k_m k_b / R_a + B_m) |omega|^2 dt.
(The printed model is not passive, see model/unicycle-model/tests/motors.rs, so no energy statement is made
for it.)"""

import math

import pytest

from conftest import STATE_NAMES

H = 1e-3
START = dict(beta=0.03, xi=-0.02, theta_dot=2.0, psi_dot=-3.0, xi_dot=0.1)
PARAMS = "M m m_s R r L I_Bz I_Bx I_wx I_wz I_Sx I_Sz g k_m k_b B_m J_m R_a n_gear".split()


def shaft_speeds(x, model, n):
    theta_dot, psi_dot, beta_dot, xi_dot = x[4:8]
    if model == 1:
        return (-psi_dot / n, -theta_dot / n)
    return (-(psi_dot - beta_dot) / n, -(theta_dot - xi_dot) / n)


def consistent_energy(x, p):
    """T + V of docs/spec/consistent-model.md, in the FMU's parameter names."""
    _, _, b, xi, td, pd, bd, xd = x
    m_w, m_b, rho, L = p["M"] + 32 * p["m"], p["m_s"], p["R"] - p["r"], p["L"]
    sb, cb, sx, cx = math.sin(b), math.cos(b), math.sin(xi), math.cos(xi)
    vw = (p["R"] * td, p["r"] * pd + rho * cb * bd, -rho * sb * bd)
    vb = (vw[0] + L * cx * xd, vw[1] + L * (-sx * sb * xd + cx * cb * bd), vw[2] + L * (-sx * cb * xd - cx * sb * bd))
    sq = lambda v: sum(c * c for c in v)  # noqa: E731
    # I_wheel_spin = I_Bz, I_wheel_roll = I_Bx, I_roller = I_wx, I_body_pitch = I_Sx,
    # I_body_roll = I_body_yaw = I_Sz.
    kinetic = (
        0.5 * m_w * sq(vw)
        + 0.5 * m_b * sq(vb)
        + 0.5 * p["I_Bx"] * bd**2
        + 0.5 * p["I_Bz"] * td**2
        + 0.5 * (p["I_Sz"] * cx**2 + p["I_Sz"] * sx**2) * bd**2
        + 0.5 * p["I_Sx"] * xd**2
        + 0.5 * p["I_wx"] * pd**2
    )
    potential = p["g"] * ((m_w + m_b) * (p["r"] + rho * cb) + m_b * L * cx * cb)
    return kinetic + potential


@pytest.mark.parametrize("model", [1, 2])
def test_unpowered_motors_only_dissipate(instance, model):
    p = instance("UnicyclePlant")
    p.initialize(actuation=2, equations=model, v1=0.0, v2=0.0, **START)
    par = dict(zip(PARAMS, p.get(*PARAMS)))
    n, k_b, R_a = par["n_gear"], par["k_b"], par["R_a"]
    c = par["k_m"] * k_b / R_a + par["B_m"]

    # The printed model falls after about 0.34 s from this state; the consistent one stands 0.5 s.
    steps = 300 if model == 1 else 500
    t = 0.0
    x = p.get_reals(STATE_NAMES)
    energy0 = energy = consistent_energy(x, par) + 0.5 * par["J_m"] * sum(w * w for w in shaft_speeds(x, model, n))
    worst_rise = -math.inf
    worst_current = 0.0
    max_current = 0.0
    dissipated = 0.0
    power_before = c * sum(w * w for w in shaft_speeds(x, model, n))
    for k in range(steps + 1):
        x = p.get_reals(STATE_NAMES)
        i = p.get_reals(["i1", "i2"])
        omega = shaft_speeds(x, model, n)
        for ik, wk in zip(i, omega):
            assert ik * wk <= 0.0, (t, i, omega)
            worst_current = max(worst_current, abs(ik + k_b * wk / R_a))
            max_current = max(max_current, abs(ik))
        if model == 2 and k > 0:
            e = consistent_energy(x, par) + 0.5 * par["J_m"] * sum(w * w for w in omega)
            worst_rise = max(worst_rise, (e - energy) / abs(energy0))
            energy = e
            power = c * sum(w * w for w in omega)
            dissipated += 0.5 * H * (power + power_before)  # trapezoidal rule
            power_before = power
        if k < steps:
            p.step_ok(t, H)
            t += H
    print(f"model {model}: max |i + k_b omega / R_a| = {worst_current:.3g} A, max |i| = {max_current:.3g} A")
    assert worst_current <= 1e-12 * max(1.0, max_current)
    assert max_current > 0.05  # the motors really turn
    if model == 2:
        lost = energy0 - energy
        print(
            f"model 2: E0 = {energy0:.9g} J, lost {lost:.6g} J, dissipated {dissipated:.6g} J, "
            f"largest relative rise per step {worst_rise:.3g}"
        )
        assert worst_rise <= 1e-9
        assert lost > 0.1
        assert lost == pytest.approx(dissipated, rel=1e-4)
