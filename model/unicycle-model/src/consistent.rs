//! The physically consistent variant of the robot model (docs/spec/consistent-model.md),
//! derived from first principles by Lagrange's method. Its coordinates are already in the
//! canonical order q = (θ, ψ, β, ξ); `M q̈ + h = τ` with τ = (T_θ, T_ψ, −T_ψ, −T_θ) and M
//! symmetric positive definite.
//!
//! Parameter mapping: m_w = M + 32 m, m_b = m_s, ρ = R − r, I_wheel_spin = I_Bz,
//! I_wheel_roll = I_Bx, I_roller = I_wx, I_body_pitch = I_Sx, I_body_roll = I_body_yaw = I_Sz;
//! I_wz is not used.
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

use nalgebra::{Matrix4, Vector4};

use crate::coordinates::RollPitch as Trig;
use crate::coordinates::{MassBias, BETA, PSI, THETA, XI};
use crate::dual::{F64Ops, Scalar};
use crate::params::RobotParams;

/// Derived constants of the consistent model, computed once per parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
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
    // Parameter-only prefixes of the terms below, computed once per parameter set (each is the
    // left-to-right start of its term, so the results are bit for bit those written out).
    m_w_rho: f64,
    m_w_rho_rho: f64,
    m_b_L: f64,
    two_m_b_L: f64,
    m_b_RL: f64,
    neg_m_b_RL: f64,
    neg_m_b_rL: f64,
    m_b_gL: f64,
    m_tt: f64,
    m_pp: f64,
    m_xx: f64,
    body_inertia_diff: f64,
    p: RobotParams,
}

impl Derived {
    /// M(q) and h(q, q̇) with these constants (the trigonometry computed once). The same
    /// signature as [`Equations::mass_matrix_and_bias`](crate::robot::Equations), which
    /// dispatches to this one.
    #[inline]
    pub fn mass_matrix_and_bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
        self.mass_matrix_and_bias_of(q, qd)
    }

    /// [`Derived::mass_matrix_and_bias`] over any [`Scalar`]: over dual numbers the ε parts are
    /// the directional derivatives, the value parts bit for bit the f64 results.
    #[inline]
    pub fn mass_matrix_and_bias_of<S: Scalar>(
        &self,
        q: &Vector4<S>,
        qd: &Vector4<S>,
    ) -> (Matrix4<S>, Vector4<S>)
    where
        f64: F64Ops<S>,
    {
        let t = Trig::new(q);
        (
            mass_matrix_trig(&self.p, self, &t),
            bias_trig(&self.p, self, &t, qd),
        )
    }

    #[inline]
    pub fn new(p: &RobotParams) -> Self {
        let m_w = p.M + 32.0 * p.m;
        let m_b = p.m_s;
        let m_t = m_w + m_b;
        let rho = p.R - p.r;
        let (R, r, L) = (p.R, p.r, p.L);
        let (I_body_roll, I_body_yaw) = (p.I_Sz, p.I_Sz);
        Self {
            m_w,
            m_b,
            m_t,
            rho,
            I_wheel_spin: p.I_Bz,
            I_wheel_roll: p.I_Bx,
            I_roller: p.I_wx,
            I_body_pitch: p.I_Sx,
            I_body_roll,
            I_body_yaw,
            m_w_rho: m_w * rho,
            m_w_rho_rho: m_w * rho * rho,
            m_b_L: m_b * L,
            two_m_b_L: 2.0 * m_b * L,
            m_b_RL: m_b * R * L,
            neg_m_b_RL: -m_b * R * L,
            neg_m_b_rL: -m_b * r * L,
            m_b_gL: m_b * p.g * L,
            m_tt: p.I_Bz + m_t * R * R,
            m_pp: p.I_wx + m_t * r * r,
            m_xx: p.I_Sx + m_b * L * L,
            body_inertia_diff: I_body_roll - I_body_yaw,
            p: *p,
        }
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
pub fn mass_matrix_and_bias(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
    Derived::new(p).mass_matrix_and_bias(q, qd)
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

fn mass_matrix_trig<S: Scalar>(p: &RobotParams, d: &Derived, t: &Trig<S>) -> Matrix4<S>
where
    f64: F64Ops<S>,
{
    let (r, L) = (p.r, p.L);
    let Trig { sb, cb, sx, cx } = *t;
    let m_b = d.m_b;
    let h_xi = d.m_w_rho + m_b * (d.rho + L * cx);
    let arm = d.rho + L * cx;

    let m_tt = d.m_tt;
    let m_tx = d.m_b_RL * cx;
    let m_pp = d.m_pp;
    let m_pb = r * h_xi * cb;
    let m_px = d.neg_m_b_rL * sb * sx;
    let m_bb = d.I_wheel_roll
        + d.I_body_roll * cx * cx
        + d.I_body_yaw * sx * sx
        + d.m_w_rho_rho
        + m_b * arm * arm;
    let m_xx = d.m_xx;

    let mut m = Matrix4::from_element(S::constant(0.0));
    m[(THETA, THETA)] = S::constant(m_tt);
    m[(THETA, XI)] = m_tx;
    m[(XI, THETA)] = m_tx;
    m[(PSI, PSI)] = S::constant(m_pp);
    m[(PSI, BETA)] = m_pb;
    m[(BETA, PSI)] = m_pb;
    m[(PSI, XI)] = m_px;
    m[(XI, PSI)] = m_px;
    m[(BETA, BETA)] = m_bb;
    m[(XI, XI)] = S::constant(m_xx);
    m
}

fn bias_trig<S: Scalar>(p: &RobotParams, d: &Derived, t: &Trig<S>, qd: &Vector4<S>) -> Vector4<S>
where
    f64: F64Ops<S>,
{
    let (r, L, g) = (p.r, p.L, p.g);
    let Trig { sb, cb, sx, cx } = *t;
    let (bd, xd) = (qd[BETA], qd[XI]);
    let h_xi = d.m_w_rho + d.m_b * (d.rho + L * cx);
    let k_xi = d.body_inertia_diff * cx + d.m_b_L * (d.rho + L * cx);

    let mut h = Vector4::from_element(S::constant(0.0));
    h[THETA] = d.neg_m_b_RL * sx * xd * xd;
    h[PSI] =
        -r * (h_xi * sb * bd * bd + d.two_m_b_L * sx * cb * bd * xd + d.m_b_L * cx * sb * xd * xd);
    h[BETA] = -2.0 * k_xi * sx * bd * xd - g * h_xi * sb;
    h[XI] = k_xi * sx * bd * bd - d.m_b_gL * sx * cb;
    h
}
