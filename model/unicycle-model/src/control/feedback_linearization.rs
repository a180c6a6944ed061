//! Feedback-linearization controller, torque strategy (paper section 3, eqs. 14–19;
//! docs/spec/controllers.md#feedback-linearization-torque-strategy).
//!
//! The outputs are s = (β, ξ). From the equations of motion `M q̈ + h = B T`,
//! `q̈ = M⁻¹B T − M⁻¹h` is affine in the wheel torques T = (T_θ, T_ψ); its β and ξ rows give
//! `s̈ = P T − k` with the 2×2 decoupling matrix `P`. The law solves `P T = v + k` for
//!
//! ```text
//! v = k_d (ṡ_d − ṡ) + k_p (s_d − s) + s̈_d,   with constant references: ṡ_d = s̈_d = 0,
//! ```
//!
//! so that the closed loop is `ë + k_d ė + k_p e = 0`, e = s_d − s, for an exact model.
//! `M⁻¹B` and `M⁻¹h` come from one LU factorization of M. No heap allocation.

use nalgebra::{Matrix2, Matrix4, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::coordinates::{BETA, PSI, THETA, XI};
use crate::linear::Lu4;
use crate::plant::State;
use crate::robot::{all_finite, Equations};

/// PD gains of the two decoupled loops; index 0 = β (roll) loop, 1 = ξ (pitch) loop.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlGains {
    pub kp: [f64; 2],
    pub kd: [f64; 2],
}

impl Default for FlGains {
    /// The paper's gains (section 5-1): k_p = (81, 64), k_d = (18, 16), i.e. double poles at −9
    /// (β) and −8 (ξ).
    fn default() -> Self {
        Self {
            kp: [81.0, 64.0],
            kd: [18.0, 16.0],
        }
    }
}

/// Why no torque could be computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FlError {
    /// The mass matrix or the 2×2 decoupling matrix is singular.
    Singular,
    /// The named input or intermediate result is NaN or infinite.
    NonFinite(&'static str),
    /// The torque limit is negative or NaN.
    InvalidLimit,
}

impl std::fmt::Display for FlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Singular => write!(f, "singular mass or decoupling matrix"),
            Self::NonFinite(what) => write!(f, "{what} is not finite"),
            Self::InvalidLimit => write!(f, "the torque limit must be >= 0"),
        }
    }
}

impl std::error::Error for FlError {}

/// Relative threshold (against the largest entry squared) below which the determinant of the
/// 2×2 decoupling matrix counts as singular.
const SINGULAR_RTOL: f64 = 1e-12;

/// Wheel torques (T_θ, T_ψ) (N m) that make (β, ξ) follow `ë + k_d ė + k_p e = 0` towards the
/// constant `reference` = (β_d, ξ_d) (rad), for the robot state `x = (q, q̇)` and the robot's
/// `equations` (`robot.equations()`, built once per parameter set: an
/// [`EquationsCache`](crate::robot::EquationsCache) in the FMU).
/// With `torque_limit = Some(l)` each torque is clamped to [−l, l] (`l = ∞` allowed).
pub fn torque(
    equations: &Equations,
    x: &State,
    reference: [f64; 2],
    gains: &FlGains,
    torque_limit: Option<f64>,
) -> Result<Vector2<f64>, FlError> {
    check_inputs(x, &reference, gains, torque_limit)?;
    let q = Vector4::new(x[0], x[1], x[2], x[3]);
    let qd = Vector4::new(x[4], x[5], x[6], x[7]);
    let (m, h) = equations.mass_matrix_and_bias(&q, &qd);
    let law = Law::at(&m, &h, x, reference, gains)?;
    let mut t = law.t;
    if let Some(l) = torque_limit {
        t = t.map(|v| v.clamp(-l, l));
    }
    Ok(t)
}

/// The torques of [`torque`] and their directional derivative along (dx, drefs): (value,
/// tangent); the value (and any error) bit for bit `torque`'s. Exact: M(q) and h(q, q̇) and their
/// derivatives come from one evaluation over dual numbers, and the law is differentiated by hand
/// (d(M⁻¹b) = −M⁻¹ dM M⁻¹b on the factors of M, then the product rule through P, k, Cramer's
/// rule). Where a limit clamps a torque (|T_i| > l) its tangent is 0; at |T_i| = l exactly it is
/// the unclamped one. `Err(NonFinite("direction"))` when the seed is NaN or infinite.
pub fn torque_tangent(
    equations: &Equations,
    x: &State,
    refs: [f64; 2],
    gains: &FlGains,
    limit: Option<f64>,
    dx: &State,
    drefs: [f64; 2],
) -> Result<(Vector2<f64>, Vector2<f64>), FlError> {
    check_inputs(x, &refs, gains, limit)?;
    let q = Vector4::new(x[0], x[1], x[2], x[3]);
    let qd = Vector4::new(x[4], x[5], x[6], x[7]);
    let dq = Vector4::new(dx[0], dx[1], dx[2], dx[3]);
    let dqd = Vector4::new(dx[4], dx[5], dx[6], dx[7]);
    let ((m, h), (dm, dh)) = equations.mass_matrix_and_bias_tangent(&q, &qd, &dq, &dqd);
    let law = Law::at(&m, &h, x, refs, gains)?;
    let Law {
        lu,
        mb0,
        mb1,
        mh,
        p,
        r,
        det,
        t,
    } = law;

    // The tangents of M⁻¹B and M⁻¹h: M y = b gives M dy = db − dM y.
    let (dmb0, dmb1, dmh) = (
        -lu.solve(&(dm * mb0)),
        -lu.solve(&(dm * mb1)),
        lu.solve(&(dh - dm * mh)),
    );
    let dp = Matrix2::new(dmb0[BETA], dmb1[BETA], dmb0[XI], dmb1[XI]);
    let dk = Vector2::new(dmh[BETA], dmh[XI]);
    let ds = [dx[BETA], dx[XI]];
    let dsd = [dx[4 + BETA], dx[4 + XI]];
    let dv = Vector2::from_fn(|i, _| gains.kd[i] * -dsd[i] + gains.kp[i] * (drefs[i] - ds[i]));
    let dr = dv + dk;
    let ddet = dp[(0, 0)] * p[(1, 1)] + p[(0, 0)] * dp[(1, 1)]
        - dp[(1, 0)] * p[(0, 1)]
        - p[(1, 0)] * dp[(0, 1)];
    // t_i = n_i / det: dt_i = (dn_i − t_i ddet) / det.
    let dn0 = dp[(1, 1)] * r[0] + p[(1, 1)] * dr[0] - dp[(0, 1)] * r[1] - p[(0, 1)] * dr[1];
    let dn1 = dp[(0, 0)] * r[1] + p[(0, 0)] * dr[1] - dp[(1, 0)] * r[0] - p[(1, 0)] * dr[0];
    let mut dt = Vector2::new((dn0 - t[0] * ddet) / det, (dn1 - t[1] * ddet) / det);
    if !all_finite(dt.as_slice()) {
        return Err(FlError::NonFinite("direction"));
    }
    let mut value = t;
    if let Some(l) = limit {
        value = value.map(|v| v.clamp(-l, l));
        for i in 0..2 {
            if t[i].abs() > l {
                dt[i] = 0.0;
            }
        }
    }
    Ok((value, dt))
}

/// The inputs' checks of [`torque`], in its order.
#[inline(always)]
fn check_inputs(
    x: &State,
    reference: &[f64; 2],
    gains: &FlGains,
    torque_limit: Option<f64>,
) -> Result<(), FlError> {
    if !all_finite(x.as_slice()) {
        return Err(FlError::NonFinite("state"));
    }
    if !all_finite(reference) {
        return Err(FlError::NonFinite("reference"));
    }
    if !all_finite(&[gains.kp[0], gains.kp[1], gains.kd[0], gains.kd[1]]) {
        return Err(FlError::NonFinite("gains"));
    }
    if let Some(l) = torque_limit {
        if l.is_nan() || l < 0.0 {
            return Err(FlError::InvalidLimit);
        }
    }
    Ok(())
}

/// The law at one state and what its derivative needs: the factors of M, M⁻¹B's columns, M⁻¹h,
/// the decoupling matrix P, r = v + k, det P and the unclamped torques.
struct Law {
    lu: Lu4,
    mb0: Vector4<f64>,
    mb1: Vector4<f64>,
    mh: Vector4<f64>,
    p: Matrix2<f64>,
    r: Vector2<f64>,
    det: f64,
    t: Vector2<f64>,
}

impl Law {
    #[inline(always)]
    fn at(
        m: &Matrix4<f64>,
        h: &Vector4<f64>,
        x: &State,
        reference: [f64; 2],
        gains: &FlGains,
    ) -> Result<Self, FlError> {
        if !(all_finite(m.as_slice()) && all_finite(h.as_slice())) {
            return Err(FlError::NonFinite("dynamics"));
        }

        // One LU of M for both M⁻¹B and M⁻¹h, with the plant's singularity criterion. The
        // columns of B: (T_θ, T_ψ, −T_ψ, −T_θ) = B T.
        let mut b0 = Vector4::zeros();
        b0[THETA] = 1.0;
        b0[XI] = -1.0;
        let mut b1 = Vector4::zeros();
        b1[PSI] = 1.0;
        b1[BETA] = -1.0;
        let lu = Lu4::factor(m).map_err(|_| FlError::Singular)?;
        let (mb0, mb1, mh) = (lu.solve(&b0), lu.solve(&b1), lu.solve(h));

        // s̈ = P T − k (rows β, ξ).
        let p = Matrix2::new(mb0[BETA], mb1[BETA], mb0[XI], mb1[XI]);
        let k = Vector2::new(mh[BETA], mh[XI]);

        let s = [x[BETA], x[XI]];
        let sd = [x[4 + BETA], x[4 + XI]];
        let v = Vector2::from_fn(|i, _| {
            gains.kd[i] * (0.0 - sd[i]) + gains.kp[i] * (reference[i] - s[i])
        });

        if !(all_finite(p.as_slice()) && all_finite(k.as_slice())) {
            return Err(FlError::NonFinite("decoupling matrix"));
        }
        let det = p.determinant();
        let pscale = p.amax();
        if pscale <= 0.0 || det.abs() <= SINGULAR_RTOL * pscale * pscale {
            return Err(FlError::Singular);
        }
        let r = v + k;
        // Cramer's rule for the 2×2 system P T = v + k.
        let t = Vector2::new(
            (p[(1, 1)] * r[0] - p[(0, 1)] * r[1]) / det,
            (p[(0, 0)] * r[1] - p[(1, 0)] * r[0]) / det,
        );
        if !all_finite(t.as_slice()) {
            return Err(FlError::NonFinite("torque"));
        }
        Ok(Self {
            lu,
            mb0,
            mb1,
            mh,
            p,
            r,
            det,
            t,
        })
    }
}
