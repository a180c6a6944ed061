//! The consistent model's equations of motion (docs/spec/consistent-model.md) transcribed literally
//! from their Lagrange form, M(q) q̈ + h(q, q̇) = τ with H(ξ) and K(ξ), and src/consistent.rs
//! (whose parameter-only products are precomputed per parameter set) checked against them at
//! random states, inputs and parameter sets: to the bit with the model's own sine and cosine,
//! within 1e-14 of the magnitude of each expression with the standard library's
//! (tests/common/literal.rs).
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

mod common;
#[path = "common/literal.rs"]
mod literal;

use common::Lcg;
use literal::{check_residuals, equations, fast_m_h, random_p_q_qd, Mode, CASES, TOL, V};
use nalgebra::{Vector2, Vector4};
use unicycle_model::params::RobotParams;
use unicycle_model::plant::State;
use unicycle_model::robot::{Variant, BETA, PSI, THETA, XI};
use unicycle_model::trig;

/// sin and cos: the standard library's, or the model's own (within an ulp of it).
type SinCos = fn(f64) -> (f64, f64);

/// M (rows and columns θ, ψ, β, ξ) and h, as the formulas read.
fn m_h_literal(
    p: &RobotParams,
    q: &Vector4<f64>,
    qd: &Vector4<f64>,
    sin_cos: SinCos,
) -> ([[V; 4]; 4], [V; 4]) {
    let v = V::new;
    let (M, m, m_s, R, r, L, g) = (v(p.M), v(p.m), v(p.m_s), v(p.R), v(p.r), v(p.L), v(p.g));
    let I_wheel_spin = v(p.I_Bz);
    let I_wheel_roll = v(p.I_Bx);
    let I_roller = v(p.I_wx);
    let I_body_pitch = v(p.I_Sx);
    let I_body_roll = v(p.I_Sz);
    let I_body_yaw = v(p.I_Sz);
    let m_w = M + 32.0 * m;
    let m_b = m_s;
    let m_t = m_w + m_b;
    let rho = R - r;
    let (sb, cb) = sin_cos(q[BETA]);
    let (sx, cx) = sin_cos(q[XI]);
    let (sb, cb, sx, cx) = (v(sb), v(cb), v(sx), v(cx));
    let (bd, xd) = (v(qd[BETA]), v(qd[XI]));
    let H = m_w * rho + m_b * (rho + L * cx);
    let K = (I_body_roll - I_body_yaw) * cx + m_b * L * (rho + L * cx);
    let zero = v(0.0);

    let M_tt = I_wheel_spin + m_t * R * R;
    let M_tx = m_b * R * L * cx;
    let M_pp = I_roller + m_t * r * r;
    let M_pb = r * H * cb;
    let M_px = -m_b * r * L * sb * sx;
    let M_bb = I_wheel_roll
        + I_body_roll * cx * cx
        + I_body_yaw * sx * sx
        + m_w * rho * rho
        + m_b * (rho + L * cx) * (rho + L * cx);
    let M_xx = I_body_pitch + m_b * L * L;

    let h_t = -m_b * R * L * sx * xd * xd;
    let h_p =
        -r * (H * sb * bd * bd + 2.0 * m_b * L * sx * cb * bd * xd + m_b * L * cx * sb * xd * xd);
    let h_b = -2.0 * K * sx * bd * xd - g * H * sb;
    let h_x = K * sx * bd * bd - m_b * g * L * sx * cb;

    let mut a = [[zero; 4]; 4];
    a[THETA][THETA] = M_tt;
    a[THETA][XI] = M_tx;
    a[XI][THETA] = M_tx;
    a[PSI][PSI] = M_pp;
    a[PSI][BETA] = M_pb;
    a[BETA][PSI] = M_pb;
    a[PSI][XI] = M_px;
    a[XI][PSI] = M_px;
    a[BETA][BETA] = M_bb;
    a[XI][XI] = M_xx;
    let mut h = [zero; 4];
    h[THETA] = h_t;
    h[PSI] = h_p;
    h[BETA] = h_b;
    h[XI] = h_x;
    (a, h)
}

#[test]
fn fast_mass_matrix_and_bias_equal_the_literal_consistent_terms() {
    let mut rng = Lcg(0x5eed_1001);
    let mut worst = 0.0f64;
    for case in 0..CASES {
        let (p, q, qd) = random_p_q_qd(&mut rng, case);
        let (m, h) = fast_m_h(Variant::Consistent, &p, &q, &qd);
        let (a, hl) = m_h_literal(&p, &q, &qd, f64::sin_cos);
        // With the model's own sine and cosine the precomputed products change no bit (each is
        // the left-to-right start of its term).
        let (a2, h2) = m_h_literal(&p, &q, &qd, trig::sin_cos);
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(
                    a2[i][j].v.to_bits(),
                    m[(i, j)].to_bits(),
                    "M[{i}][{j}] at {q}"
                );
            }
            assert_eq!(h2[i].v.to_bits(), h[i].to_bits(), "h[{i}] at {q}, {qd}");
        }
        for i in 0..4 {
            for j in 0..4 {
                let e = a[i][j].rel(m[(i, j)]);
                worst = worst.max(e);
                assert!(
                    e <= TOL,
                    "M[{i}][{j}]: fast {:e}, literal {:?} at p = {p:?}, q = {q}",
                    m[(i, j)],
                    a[i][j]
                );
            }
            let e = hl[i].rel(h[i]);
            worst = worst.max(e);
            assert!(
                e <= TOL,
                "h[{i}]: fast {:e}, literal {:?} at p = {p:?}, q = {q}, qd = {qd}",
                h[i],
                hl[i]
            );
        }
    }
    eprintln!(
        "worst / magnitude: {:.2} eps over {CASES} cases",
        worst / f64::EPSILON
    );
}

/// Σ_j M_ij q̈_j + h_i − τ_i, τ = (T_θ, T_ψ, −T_ψ, −T_θ).
fn residual(p: &RobotParams, x: &State, qdd: &Vector4<f64>, t: &Vector2<f64>) -> [V; 4] {
    let q: Vector4<f64> = x.fixed_rows::<4>(0).into_owned();
    let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
    let (a, h) = m_h_literal(p, &q, &qd, f64::sin_cos);
    let mut tau = [V::new(0.0); 4];
    tau[THETA] = V::new(t[0]);
    tau[PSI] = V::new(t[1]);
    tau[BETA] = V::new(-t[1]);
    tau[XI] = V::new(-t[0]);
    std::array::from_fn(|i| (0..4).fold(h[i] - tau[i], |acc, j| acc + a[i][j] * V::new(qdd[j])))
}

#[test]
fn fast_accelerations_solve_the_literal_consistent_equations() {
    check_residuals(
        0x5eed_1002,
        CASES,
        (Variant::Consistent, Mode::Torque),
        |c| {
            let dx = c.plant.derivative(&c.x, &c.act).unwrap();
            let qdd: Vector4<f64> = dx.fixed_rows::<4>(4).into_owned();
            equations(residual(&c.plant.robot.params, &c.x, &qdd, &c.torque()))
        },
    );
}

/// Voltage mode: the mechanics with the reported wheel torques, and the motor equations with the
/// motors turning with the relative angles, ω = −(ψ̇ − β̇, θ̇ − ξ̇)/n.
#[test]
fn voltage_mode_derivative_solves_the_literal_equations_and_the_motor_equations() {
    check_residuals(
        0x5eed_1003,
        CASES / 4,
        (Variant::Consistent, Mode::Voltage),
        |c| {
            let p = c.plant.robot.params;
            let mut res = equations(residual(&p, &c.x, &c.r.qdd, &c.r.wheel_torque));
            let (qd, n) = (c.q_qd().1, c.plant.motors.n_gear);
            // Motor 1 turns with ψ − β, motor 2 with θ − ξ.
            for (k, (a, b)) in [(0, (PSI, BETA)), (1, (THETA, XI))] {
                let omega = V::new(-((qd[a] - qd[b]) / n));
                let omega_dot = -((V::new(c.r.qdd[a]) - V::new(c.r.qdd[b])) * V::new(1.0 / n));
                res.extend(c.motor_residuals(k, omega, omega_dot));
            }
            res
        },
    );
}
