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

use nalgebra::{Matrix2, Vector2, Vector4};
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
    if !all_finite(x.as_slice()) {
        return Err(FlError::NonFinite("state"));
    }
    if !all_finite(&reference) {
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

    let q = Vector4::new(x[0], x[1], x[2], x[3]);
    let qd = Vector4::new(x[4], x[5], x[6], x[7]);
    let (m, h) = equations.mass_matrix_and_bias(&q, &qd);
    if !(all_finite(m.as_slice()) && all_finite(h.as_slice())) {
        return Err(FlError::NonFinite("dynamics"));
    }

    // One LU of M for both M⁻¹B and M⁻¹h, with the plant's singularity criterion. The columns
    // of B: (T_θ, T_ψ, −T_ψ, −T_θ) = B T.
    let mut b0 = Vector4::zeros();
    b0[THETA] = 1.0;
    b0[XI] = -1.0;
    let mut b1 = Vector4::zeros();
    b1[PSI] = 1.0;
    b1[BETA] = -1.0;
    let lu = Lu4::factor(&m).map_err(|_| FlError::Singular)?;
    let (mb0, mb1, mh) = (lu.solve(&b0), lu.solve(&b1), lu.solve(&h));

    // s̈ = P T − k (rows β, ξ).
    let p = Matrix2::new(mb0[BETA], mb1[BETA], mb0[XI], mb1[XI]);
    let k = Vector2::new(mh[BETA], mh[XI]);

    let s = [x[BETA], x[XI]];
    let sd = [x[4 + BETA], x[4 + XI]];
    let v =
        Vector2::from_fn(|i, _| gains.kd[i] * (0.0 - sd[i]) + gains.kp[i] * (reference[i] - s[i]));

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
    let mut t = Vector2::new(
        (p[(1, 1)] * r[0] - p[(0, 1)] * r[1]) / det,
        (p[(0, 0)] * r[1] - p[(1, 0)] * r[0]) / det,
    );
    if !all_finite(t.as_slice()) {
        return Err(FlError::NonFinite("torque"));
    }
    if let Some(l) = torque_limit {
        t = t.map(|v| v.clamp(-l, l));
    }
    Ok(t)
}
