//! The robot with its actuation: ideal torques (torque strategy) or two DC motors driven by
//! voltages (voltage strategy, docs/spec/motors.md), as a first-order ODE in
//! x = (q, q̇) = (θ, ψ, β, ξ, θ̇, ψ̇, β̇, ξ̇).

use nalgebra::{SVector, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::coordinates::{BETA, PSI, THETA, XI};
use crate::params::MotorParams;
use crate::robot::{
    generalized_forces, solve_accelerations, DynamicsError, Equations, Robot, Variant,
};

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
    ///
    /// Voltage mode (docs/spec/motors.md#voltage-strategy-actuation--2), with W the robot's
    /// [`Robot::motor_rate_map`] and P the swap of the two motors:
    /// ω = −W q̇ / n, i_k = (v_k − k_b ω_k − d_k) / R_a and k_m i_k = J_m ω̇_k + B_m ω_k + n U_k
    /// give U = U0 + (J_m/n²) W q̈ with U0_k = (k_m i_k − B_m ω_k) / n; the wheel torques are
    /// T = (T_θ, T_ψ) = (−U_2, −U_1) = −P U, so that
    /// (M + (J_m/n²) B P W) q̈ = −B P U0 − h is solved for q̈.
    pub fn respond(&self, x: &State, actuation: &Actuation) -> Result<Response, DynamicsError> {
        self.respond_with(&self.robot.equations(), x, actuation)
    }

    /// [`Plant::respond`] with the robot's equations built once by the caller
    /// (`self.robot.equations()`), for many evaluations at the same parameters.
    pub fn respond_with(
        &self,
        equations: &Equations,
        x: &State,
        actuation: &Actuation,
    ) -> Result<Response, DynamicsError> {
        let q: Vector4<f64> = x.fixed_rows::<4>(0).into_owned();
        let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
        match actuation {
            Actuation::Torque(torque) => Ok(Response {
                qdd: equations.accelerations(&q, &qd, torque)?,
                wheel_torque: *torque,
                current: Vector2::zeros(),
            }),
            Actuation::Voltage { v, d } => {
                // The products with B, W and P are written out: their entries are 0 and ±1, so
                // each entry is the one nonzero term (or the exact ±1 sum) of the matrix product.
                let mp = &self.motors;
                let n = mp.n_gear;
                let consistent = self.robot.variant == Variant::Consistent;
                // (motor 1, motor 2) = W q̇: printed (ψ̇, θ̇), consistent (ψ̇ − β̇, θ̇ − ξ̇).
                let wqd = if consistent {
                    Vector2::new(qd[PSI] - qd[BETA], qd[THETA] - qd[XI])
                } else {
                    Vector2::new(qd[PSI], qd[THETA])
                };
                let omega = -wqd / n;
                let current = (v - omega * mp.k_b - d) / mp.R_a;
                if !(current[0].is_finite() && current[1].is_finite()) {
                    return Err(DynamicsError::NonFinite("armature current"));
                }
                let u0 = (current * mp.k_m - omega * mp.B_m) / n;
                // T0 = −P U0.
                let t0 = Vector2::new(-u0[1], -u0[0]);
                let j = mp.J_m / (n * n);
                let (mut a, h) = equations.mass_matrix_and_bias(&q, &qd);
                // a = M + j B P W. B P W is +1 at (θ, θ), (ψ, ψ) and −1 at (β, ψ), (ξ, θ); in
                // the consistent variant also −1 at (θ, ξ), (ψ, β) and +1 at (β, β), (ξ, ξ).
                a[(THETA, THETA)] += j;
                a[(PSI, PSI)] += j;
                a[(BETA, PSI)] += -j;
                a[(XI, THETA)] += -j;
                if consistent {
                    a[(THETA, XI)] += -j;
                    a[(PSI, BETA)] += -j;
                    a[(BETA, BETA)] += j;
                    a[(XI, XI)] += j;
                }
                let qdd = solve_accelerations(&a, &(generalized_forces(&t0) - h))?;
                // P W q̈: printed (θ̈, ψ̈), consistent (θ̈ − ξ̈, ψ̈ − β̈).
                let pw_qdd = if consistent {
                    Vector2::new(qdd[THETA] - qdd[XI], qdd[PSI] - qdd[BETA])
                } else {
                    Vector2::new(qdd[THETA], qdd[PSI])
                };
                let wheel_torque = t0 - pw_qdd * j;
                if !(wheel_torque[0].is_finite() && wheel_torque[1].is_finite()) {
                    return Err(DynamicsError::NonFinite("wheel torque"));
                }
                Ok(Response {
                    qdd,
                    wheel_torque,
                    current,
                })
            }
        }
    }

    /// Motor shaft speeds ω = −W q̇ / n (motor 1, motor 2) [rad/s] at state x.
    pub fn motor_speeds(&self, x: &State) -> Vector2<f64> {
        let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
        -(self.robot.motor_rate_map() * qd) / self.motors.n_gear
    }

    /// ẋ = (q̇, q̈).
    pub fn derivative(&self, x: &State, actuation: &Actuation) -> Result<State, DynamicsError> {
        Ok(Self::derivative_from(x, &self.respond(x, actuation)?))
    }

    /// ẋ = (q̇, q̈) from the response at x.
    #[inline]
    pub fn derivative_from(x: &State, r: &Response) -> State {
        State::from([
            x[4], x[5], x[6], x[7], r.qdd[0], r.qdd[1], r.qdd[2], r.qdd[3],
        ])
    }
}
