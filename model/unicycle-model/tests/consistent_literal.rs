//! The consistent model's equations of motion (docs/spec/consistent-model.md) transcribed literally
//! from their Lagrange form, M(q) q̈ + h(q, q̇) = τ with H(ξ) and K(ξ), and src/consistent.rs
//! (whose parameter-only products are precomputed per parameter set) checked against them at
//! random states, inputs and parameter sets: to the bit with the model's own sine and cosine,
//! within 1e-14 of the magnitude of each expression with the standard library's
//! (tests/common/literal.rs).
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

mod common;
#[path = "common/consistent_terms.rs"]
mod consistent_terms;
#[path = "common/literal.rs"]
mod literal;

use common::Lcg;
use consistent_terms::m_h_literal;
use literal::{check_residuals, equations, fast_m_h, random_p_q_qd, Mode, CASES, TOL, V};
use nalgebra::{Vector2, Vector4};
use unicycle_model::params::RobotParams;
use unicycle_model::plant::State;
use unicycle_model::robot::{Variant, BETA, PSI, THETA, XI};
use unicycle_model::trig;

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
