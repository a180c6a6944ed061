//! The robot with its actuation: ideal torques (torque strategy) or two DC motors driven by
//! voltages (voltage strategy, shared/spec/model.md section 2), as a first-order ODE in
//! x = (q, q̇) = (θ, ψ, β, ξ, θ̇, ψ̇, β̇, ξ̇).

use nalgebra::{SVector, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::params::MotorParams;
use crate::robot::{DynamicsError, Robot};

pub type State = SVector<f64, 8>;

/// What drives the wheels.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Actuation {
    /// Ideal wheel torques (T_θ, T_ψ) [N.m].
    Torque(Vector2<f64>),
    /// Motor voltages v = (v_1, v_2) and disturbance voltages d = (d_1, d_2) [V].
    Voltage { v: Vector2<f64>, d: Vector2<f64> },
}

/// Everything the plant computes at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    /// q̈ = (θ̈, ψ̈, β̈, ξ̈).
    pub qdd: Vector4<f64>,
    /// Torques actually applied to the wheels (T_θ, T_ψ) [N.m].
    pub wheel_torque: Vector2<f64>,
    /// Armature currents (i_1, i_2) [A]; zero in torque mode.
    pub current: Vector2<f64>,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub robot: Robot,
    pub motors: MotorParams,
}

impl Plant {
    /// Solve the mechanics (and, in voltage mode, the motor equations together with them as one
    /// linear system, since the motor torque depends on q̈ through J_m).
    pub fn respond(&self, x: &State, actuation: &Actuation) -> Result<Response, DynamicsError> {
        let _ = (x, actuation);
        todo!()
    }

    /// ẋ = (q̇, q̈).
    pub fn derivative(&self, x: &State, actuation: &Actuation) -> Result<State, DynamicsError> {
        let r = self.respond(x, actuation)?;
        let mut dx = State::zeros();
        dx.fixed_rows_mut::<4>(0).copy_from(&x.fixed_rows::<4>(4));
        dx.fixed_rows_mut::<4>(4).copy_from(&r.qdd);
        Ok(dx)
    }
}
