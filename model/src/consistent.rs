//! The physically consistent variant of the robot model (shared/spec/consistent-model.md),
//! derived from first principles by Lagrange's method. Its coordinates are already in the
//! canonical order q = (θ, ψ, β, ξ); `M q̈ + h = τ` with τ = (T_θ, T_ψ, −T_ψ, −T_θ) and M
//! symmetric positive definite.
//!
//! Parameter mapping: m_w = M + 32 m, m_b = m_s, ρ = R − r, I_wheel_spin = I_Bz,
//! I_wheel_roll = I_Bx, I_roller = I_wx, I_body_pitch = I_Sx, I_body_roll = I_body_yaw = I_Sz;
//! I_wz is not used.
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

use nalgebra::{Matrix4, Vector4};

use crate::coordinates::{BETA, PSI, THETA, XI};
use crate::params::RobotParams;

/// Derived constants of the consistent model.
#[derive(Clone, Copy)]
struct Derived {
    /// Wheel (with its rollers) mass m_w = M + 32 m.
    m_w: f64,
    /// Seat + rider mass m_b = m_s.
    m_b: f64,
    /// m_t = m_w + m_b.
    m_t: f64,
    /// ρ = R − r.
    rho: f64,
    I_wheel_spin: f64,
    I_wheel_roll: f64,
    I_roller: f64,
    I_body_pitch: f64,
    I_body_roll: f64,
    I_body_yaw: f64,
}

impl Derived {
    #[inline]
    fn new(p: &RobotParams) -> Self {
        let m_w = p.M + 32.0 * p.m;
        let m_b = p.m_s;
        Self {
            m_w,
            m_b,
            m_t: m_w + m_b,
            rho: p.R - p.r,
            I_wheel_spin: p.I_Bz,
            I_wheel_roll: p.I_Bx,
            I_roller: p.I_wx,
            I_body_pitch: p.I_Sx,
            I_body_roll: p.I_Sz,
            I_body_yaw: p.I_Sz,
        }
    }
}

#[derive(Clone, Copy)]
struct Trig {
    sb: f64,
    cb: f64,
    sx: f64,
    cx: f64,
}

impl Trig {
    #[inline]
    fn new(q: &Vector4<f64>) -> Self {
        let (sb, cb) = q[BETA].sin_cos();
        let (sx, cx) = q[XI].sin_cos();
        Self { sb, cb, sx, cx }
    }
}

/// Mass matrix M(q), symmetric, rows and columns (θ, ψ, β, ξ).
#[inline]
pub fn mass_matrix(p: &RobotParams, q: &Vector4<f64>) -> Matrix4<f64> {
    mass_matrix_trig(p, &Derived::new(p), &Trig::new(q))
}

/// Velocity and gravity terms h(q, q̇), order (θ, ψ, β, ξ).
#[inline]
pub fn bias(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> Vector4<f64> {
    bias_trig(p, &Derived::new(p), &Trig::new(q), qd)
}

/// Both [`mass_matrix`] and [`bias`], sharing the trigonometry.
#[inline]
pub fn mass_matrix_and_bias(
    p: &RobotParams,
    q: &Vector4<f64>,
    qd: &Vector4<f64>,
) -> (Matrix4<f64>, Vector4<f64>) {
    let d = Derived::new(p);
    let t = Trig::new(q);
    (mass_matrix_trig(p, &d, &t), bias_trig(p, &d, &t, qd))
}

/// Kinetic and potential energy (T, V) of the robot without its motors, computed from the
/// positions and velocities of the bodies (not from M), so that T = ½ q̇ᵀ M q̇ is a check.
pub fn energy(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> (f64, f64) {
    let d = Derived::new(p);
    let Trig { sb, cb, sx, cx } = Trig::new(q);
    let (R, r, L, g) = (p.R, p.r, p.L, p.g);
    let (td, pd, bd, xd) = (qd[THETA], qd[PSI], qd[BETA], qd[XI]);
    let rho = d.rho;

    // Wheel centre p_w = (R θ, r ψ + ρ sβ, r + ρ cβ).
    let vw = [R * td, r * pd + rho * cb * bd, -rho * sb * bd];
    // Seat centre p_b = p_w + L (sξ, cξ sβ, cξ cβ).
    let vb = [
        vw[0] + L * cx * xd,
        vw[1] + L * (-sx * sb * xd + cx * cb * bd),
        vw[2] + L * (-sx * cb * xd - cx * sb * bd),
    ];
    let sq = |v: [f64; 3]| v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let kinetic = 0.5 * d.m_w * sq(vw)
        + 0.5 * d.m_b * sq(vb)
        + 0.5 * d.I_wheel_roll * bd * bd
        + 0.5 * d.I_wheel_spin * td * td
        + 0.5 * (d.I_body_roll * cx * cx + d.I_body_yaw * sx * sx) * bd * bd
        + 0.5 * d.I_body_pitch * xd * xd
        + 0.5 * d.I_roller * pd * pd;
    let potential = g * (d.m_t * (r + rho * cb) + d.m_b * L * cx * cb);
    (kinetic, potential)
}

fn mass_matrix_trig(p: &RobotParams, d: &Derived, t: &Trig) -> Matrix4<f64> {
    let (R, r, L) = (p.R, p.r, p.L);
    let Trig { sb, cb, sx, cx } = *t;
    let m_b = d.m_b;
    let h_xi = d.m_w * d.rho + m_b * (d.rho + L * cx);
    let arm = d.rho + L * cx;

    let m_tt = d.I_wheel_spin + d.m_t * R * R;
    let m_tx = m_b * R * L * cx;
    let m_pp = d.I_roller + d.m_t * r * r;
    let m_pb = r * h_xi * cb;
    let m_px = -m_b * r * L * sb * sx;
    let m_bb = d.I_wheel_roll
        + d.I_body_roll * cx * cx
        + d.I_body_yaw * sx * sx
        + d.m_w * d.rho * d.rho
        + m_b * arm * arm;
    let m_xx = d.I_body_pitch + m_b * L * L;

    let mut m = Matrix4::zeros();
    m[(THETA, THETA)] = m_tt;
    m[(THETA, XI)] = m_tx;
    m[(XI, THETA)] = m_tx;
    m[(PSI, PSI)] = m_pp;
    m[(PSI, BETA)] = m_pb;
    m[(BETA, PSI)] = m_pb;
    m[(PSI, XI)] = m_px;
    m[(XI, PSI)] = m_px;
    m[(BETA, BETA)] = m_bb;
    m[(XI, XI)] = m_xx;
    m
}

fn bias_trig(p: &RobotParams, d: &Derived, t: &Trig, qd: &Vector4<f64>) -> Vector4<f64> {
    let (R, r, L, g) = (p.R, p.r, p.L, p.g);
    let Trig { sb, cb, sx, cx } = *t;
    let (bd, xd) = (qd[BETA], qd[XI]);
    let m_b = d.m_b;
    let h_xi = d.m_w * d.rho + m_b * (d.rho + L * cx);
    let k_xi = (d.I_body_roll - d.I_body_yaw) * cx + m_b * L * (d.rho + L * cx);

    let mut h = Vector4::zeros();
    h[THETA] = -m_b * R * L * sx * xd * xd;
    h[PSI] = -r
        * (h_xi * sb * bd * bd + 2.0 * m_b * L * sx * cb * bd * xd + m_b * L * cx * sb * xd * xd);
    h[BETA] = -2.0 * k_xi * sx * bd * xd - g * h_xi * sb;
    h[XI] = k_xi * sx * bd * bd - m_b * g * L * sx * cb;
    h
}
