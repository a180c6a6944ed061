//! One interface over the two model variants: the integrator, the motors, the controllers and the
//! FMU code call this and never care which variant runs.
//!
//! Coordinates are always in the paper's state order q = (θ, ψ, β, ξ). Row i of the mass matrix
//! is the equation of motion of coordinate i, so that `M(q) q̈ + h(q, q̇) = τ` with
//! `τ = B (T_θ, T_ψ)`.

use nalgebra::{Matrix2x4, Matrix4, Matrix4x2, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::params::RobotParams;

/// Index of each coordinate in q.
pub const THETA: usize = 0;
pub const PSI: usize = 1;
pub const BETA: usize = 2;
pub const XI: usize = 3;

/// Which equations of motion describe the robot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Variant {
    /// The paper's appendix, term by term as printed (shared/spec/model.md section 1).
    #[default]
    Printed,
    /// The first-principles model of shared/spec/consistent-model.md.
    Consistent,
}

/// The robot without its motors.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Robot {
    pub variant: Variant,
    pub params: RobotParams,
}

impl Robot {
    pub fn new(variant: Variant, params: RobotParams) -> Self {
        Self { variant, params }
    }

    /// Mass matrix M(q) (rows: equations of θ, ψ, β, ξ; columns: θ̈, ψ̈, β̈, ξ̈).
    pub fn mass_matrix(&self, q: &Vector4<f64>) -> Matrix4<f64> {
        let _ = q;
        todo!()
    }

    /// Velocity and gravity terms h(q, q̇).
    pub fn bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> Vector4<f64> {
        let _ = (q, qd);
        todo!()
    }

    /// B with τ = B (T_θ, T_ψ): (T_θ, T_ψ, −T_ψ, −T_θ) in both variants.
    pub fn torque_matrix(&self) -> Matrix4x2<f64> {
        todo!()
    }

    /// W with the rates the two motors turn, (motor 1, motor 2) = W q̇, before the gear:
    /// printed (ψ̇, θ̇); consistent (ψ̇ − β̇, θ̇ − ξ̇). Motor shaft speeds are ω = −W q̇ / n.
    pub fn motor_rate_map(&self) -> Matrix2x4<f64> {
        todo!()
    }

    /// q̈ for given wheel torques (T_θ, T_ψ); `Err` when M(q) is singular or the result is not finite.
    pub fn accelerations(
        &self,
        q: &Vector4<f64>,
        qd: &Vector4<f64>,
        torque: &Vector2<f64>,
    ) -> Result<Vector4<f64>, DynamicsError> {
        let _ = (q, qd, torque);
        todo!()
    }
}

/// Why the equations of motion could not be solved.
#[derive(Clone, Debug, PartialEq)]
pub enum DynamicsError {
    /// The (mass + reflected motor inertia) matrix could not be factorized.
    SingularMassMatrix,
    /// A computed quantity was NaN or infinite.
    NonFinite(&'static str),
}

impl std::fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::SingularMassMatrix => write!(f, "the mass matrix is singular"),
            Self::NonFinite(what) => write!(f, "{what} is not finite"),
        }
    }
}

impl std::error::Error for DynamicsError {}
