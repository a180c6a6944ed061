//! The printed equations of motion (the appendix of the paper, docs/spec/printed-model.md)
//! transcribed literally, term by term and left to right as printed, and src/printed.rs (whose
//! parameter-only products are precomputed per parameter set and grouped differently) checked
//! against them at random states, inputs and parameter sets.
//!
//! Regrouping products changes the rounding (most entries differ in their last bits), so "equal"
//! means: within 1e-14 of the magnitude of the printed expression (tests/common/literal.rs).
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, A11, ...)

mod common;
#[path = "common/literal.rs"]
mod literal;
#[path = "common/printed_terms.rs"]
mod printed_terms;

use common::Lcg;
use literal::{check_residuals, equations, fast_m_h, random_p_q_qd, Mode, CASES, TOL, V};
use nalgebra::{Vector2, Vector4};
use printed_terms::{a_printed, h_printed, tau_printed, SinCos, PAPER};
use unicycle_model::params::RobotParams;
use unicycle_model::plant::State;
use unicycle_model::robot::{Variant, PSI, THETA};
use unicycle_model::trig;

#[test]
fn fast_mass_matrix_and_bias_equal_the_literal_printed_terms() {
    let mut rng = Lcg(0x5eed_0001);
    let sources: [(&str, SinCos); 2] = [("std", f64::sin_cos), ("model", trig::sin_cos)];
    let mut worst = [0.0f64; 2];
    let mut differ = [0usize; 2];
    for case in 0..CASES {
        let (p, q, qd) = random_p_q_qd(&mut rng, case);
        let (m, h) = fast_m_h(Variant::Printed, &p, &q, &qd);
        for (k, (name, sin_cos)) in sources.iter().enumerate() {
            let a = a_printed(&p, &q, *sin_cos);
            let hl = h_printed(&p, &q, &qd, *sin_cos);
            let mut check = |what: String, fast: f64, printed: V| {
                let e = printed.rel(fast);
                differ[k] += usize::from(e != 0.0);
                worst[k] = worst[k].max(e);
                assert!(
                    e <= TOL,
                    "{what} ({name} sin_cos): fast {fast:e}, printed {printed:?} at p = {p:?}, \
                     q = {q}, qd = {qd}"
                );
            };
            for i in 0..4 {
                for j in 0..4 {
                    let fast = m[(PAPER[i], PAPER[j])];
                    check(format!("A{}{}", i + 1, j + 1), fast, a[i][j]);
                }
                check(format!("h{}", i + 1), h[PAPER[i]], hl[i]);
            }
        }
    }
    for (k, (name, _)) in sources.iter().enumerate() {
        eprintln!(
            "{name} sin_cos: worst {:.2} eps of the magnitude, {} of {} numbers not bit-equal",
            worst[k] / f64::EPSILON,
            differ[k],
            CASES * 20
        );
    }
}

/// The printed equations Σ_j A_ij q̈_j + h_i − τ_i at q̈ (paper order), with their magnitudes.
fn printed_residual(
    p: &RobotParams,
    x: &State,
    qdd: &Vector4<f64>,
    torque: &Vector2<f64>,
) -> [V; 4] {
    let q: Vector4<f64> = x.fixed_rows::<4>(0).into_owned();
    let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
    let a = a_printed(p, &q, f64::sin_cos);
    let h = h_printed(p, &q, &qd, f64::sin_cos);
    let tau = tau_printed(torque);
    std::array::from_fn(|i| {
        (0..4).fold(h[i] - tau[i], |acc, j| {
            acc + a[i][j] * V::new(qdd[PAPER[j]])
        })
    })
}

/// The accelerations of the fast path satisfy the literal equations: the residual, with the
/// fast q̈ put into them, is rounding (backward stable elimination: a few ε of the magnitude).
#[test]
fn fast_accelerations_solve_the_literal_printed_equations() {
    check_residuals(0x5eed_0002, CASES, (Variant::Printed, Mode::Torque), |c| {
        let ((q, qd), torque) = (c.q_qd(), c.torque());
        let dx = c.plant.derivative(&c.x, &c.act).unwrap();
        assert_eq!(dx.fixed_rows::<4>(0), qd.fixed_rows::<4>(0));
        let qdd: Vector4<f64> = dx.fixed_rows::<4>(4).into_owned();
        assert_eq!(
            c.plant
                .robot
                .equations()
                .accelerations(&q, &qd, &torque)
                .unwrap(),
            qdd
        );
        equations(printed_residual(&c.plant.robot.params, &c.x, &qdd, &torque))
    });
}

/// Voltage mode: the derivative satisfies the literal equations with the wheel torques it
/// reports, and those torques satisfy the motor equations (L_a = 0, U = (−T_ψ, −T_θ)):
/// ω = −(ψ̇, θ̇)/n, i_k = (v_k − k_b ω_k − d_k)/R_a, k_m i_k = J_m ω̇_k + B_m ω_k + n U_k.
#[test]
fn voltage_mode_derivative_solves_the_literal_equations_and_the_motor_equations() {
    check_residuals(
        0x5eed_0003,
        CASES / 4,
        (Variant::Printed, Mode::Voltage),
        |c| {
            let dx = c.plant.derivative(&c.x, &c.act).unwrap();
            assert_eq!(dx.fixed_rows::<4>(4), c.r.qdd.fixed_rows::<4>(0));
            let p = c.plant.robot.params;
            let mut res = equations(printed_residual(&p, &c.x, &c.r.qdd, &c.r.wheel_torque));
            let (qd, n) = (c.q_qd().1, c.plant.motors.n_gear);
            // Motor 1 turns with ψ, motor 2 with θ.
            for (k, axis) in [(0, PSI), (1, THETA)] {
                let omega = V::new(-(qd[axis] / n));
                let omega_dot = V::new(-(c.r.qdd[axis] / n));
                res.extend(c.motor_residuals(k, omega, omega_dot));
            }
            res
        },
    );
}
