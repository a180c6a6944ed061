//! The consistent model's equations of motion (docs/spec/consistent-model.md) transcribed
//! literally from their Lagrange form, M(q) q̈ + h(q, q̇) = τ with H(ξ) and K(ξ), in `V`s
//! (tests/common/literal.rs): shared by consistent_literal.rs and the derivatives' test.
#![allow(dead_code, non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

use nalgebra::Vector4;
use unicycle_model::params::RobotParams;
use unicycle_model::robot::{BETA, PSI, THETA, XI};

use crate::literal::V;

/// sin and cos: the standard library's, or the model's own (within an ulp of it).
pub type SinCos = fn(f64) -> (f64, f64);

/// M (rows and columns θ, ψ, β, ξ) and h, as the formulas read.
pub fn m_h_literal(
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
