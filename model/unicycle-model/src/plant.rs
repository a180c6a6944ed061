//! The robot with its actuation: ideal torques (torque strategy) or two DC motors driven by
//! voltages (voltage strategy, docs/spec/motors.md), as a first-order ODE in
//! x = (q, q̇) = (θ, ψ, β, ξ, θ̇, ψ̇, β̇, ξ̇).

use nalgebra::{Matrix4, SMatrix, SVector, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::coordinates::{BETA, PSI, THETA, XI};
use crate::params::MotorParams;
use crate::robot::{
    all_finite, generalized_forces, solve_accelerations, solve_accelerations_tangent,
    DynamicsError, Equations, Robot, Variant,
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

/// The seed of the actuation's inputs for a directional derivative: only the fields of the
/// actuation's own strategy are read (torque: `torque`; voltage: `v` and `d`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActuationTangent {
    pub torque: Vector2<f64>,
    pub v: Vector2<f64>,
    pub d: Vector2<f64>,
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
                let consistent = self.robot.variant == Variant::Consistent;
                let (current, t0) = self.motor_drive(&qd, v, d);
                if !(current[0].is_finite() && current[1].is_finite()) {
                    return Err(DynamicsError::NonFinite("armature current"));
                }
                let j = self.reflected_inertia();
                let (mut a, h) = equations.mass_matrix_and_bias(&q, &qd);
                add_reflected_inertia(&mut a, j, consistent);
                let qdd = solve_accelerations(&a, &(generalized_forces(&t0) - h))?;
                let wheel_torque = t0 - pw(&qdd, consistent) * j;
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

    /// The response at (x, actuation) and its directional derivative along (dx, du):
    /// (value, tangent). The value is bit for bit `respond_with(equations, x, actuation)`, and so
    /// are the errors; the tangent's fields are the derivatives of q̈, the wheel torques and the
    /// currents (0 in torque mode). Exact: M(q) and h(q, q̇) are evaluated once over dual numbers
    /// ([`crate::dual`]), and differentiating `A q̈ = rhs` gives `A dq̈ = drhs − dA q̈`, solved
    /// on the factors of A. The motor terms are linear in (q̇, v, d): their tangents are the same
    /// maps applied to (dq̇, dv, dd). `Err(NonFinite("directional derivative"))` when a tangent is
    /// NaN or infinite (a NaN or infinite seed).
    pub fn respond_tangent(
        &self,
        equations: &Equations,
        x: &State,
        actuation: &Actuation,
        dx: &State,
        du: &ActuationTangent,
    ) -> Result<(Response, Response), DynamicsError> {
        let q: Vector4<f64> = x.fixed_rows::<4>(0).into_owned();
        let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
        let dq: Vector4<f64> = dx.fixed_rows::<4>(0).into_owned();
        let dqd: Vector4<f64> = dx.fixed_rows::<4>(4).into_owned();
        let (value, tangent) = match actuation {
            Actuation::Torque(torque) => {
                let ((a, h), (da, dh)) = equations.mass_matrix_and_bias_tangent(&q, &qd, &dq, &dqd);
                let (qdd, dqdd) = solve_accelerations_tangent(
                    &a,
                    &(generalized_forces(torque) - h),
                    &da,
                    &(generalized_forces(&du.torque) - dh),
                )?;
                (
                    Response {
                        qdd,
                        wheel_torque: *torque,
                        current: Vector2::zeros(),
                    },
                    Response {
                        qdd: dqdd,
                        wheel_torque: du.torque,
                        current: Vector2::zeros(),
                    },
                )
            }
            Actuation::Voltage { v, d } => {
                let consistent = self.robot.variant == Variant::Consistent;
                let (current, t0) = self.motor_drive(&qd, v, d);
                if !(current[0].is_finite() && current[1].is_finite()) {
                    return Err(DynamicsError::NonFinite("armature current"));
                }
                let (dcurrent, dt0) = self.motor_drive(&dqd, &du.v, &du.d);
                let j = self.reflected_inertia();
                let ((mut a, h), (da, dh)) =
                    equations.mass_matrix_and_bias_tangent(&q, &qd, &dq, &dqd);
                // The reflected inertia is constant: dA = dM.
                add_reflected_inertia(&mut a, j, consistent);
                let (qdd, dqdd) = solve_accelerations_tangent(
                    &a,
                    &(generalized_forces(&t0) - h),
                    &da,
                    &(generalized_forces(&dt0) - dh),
                )?;
                let wheel_torque = t0 - pw(&qdd, consistent) * j;
                if !(wheel_torque[0].is_finite() && wheel_torque[1].is_finite()) {
                    return Err(DynamicsError::NonFinite("wheel torque"));
                }
                (
                    Response {
                        qdd,
                        wheel_torque,
                        current,
                    },
                    Response {
                        qdd: dqdd,
                        wheel_torque: dt0 - pw(&dqdd, consistent) * j,
                        current: dcurrent,
                    },
                )
            }
        };
        let t = &tangent;
        if !(all_finite(t.qdd.as_slice())
            && all_finite(t.wheel_torque.as_slice())
            && all_finite(t.current.as_slice()))
        {
            return Err(DynamicsError::NonFinite("directional derivative"));
        }
        Ok((value, tangent))
    }

    /// The Jacobians of ẋ = f(x, u) at (x, actuation): (∂f/∂x, ∂f/∂u), one
    /// [`Plant::respond_tangent`] per column. The columns of u: torque mode (T_θ, T_ψ) (the last two
    /// columns are 0); voltage mode (v_1, v_2, d_1, d_2).
    pub fn jacobian(
        &self,
        equations: &Equations,
        x: &State,
        actuation: &Actuation,
    ) -> Result<(SMatrix<f64, 8, 8>, SMatrix<f64, 8, 4>), DynamicsError> {
        let column = |dx: &State, du: &ActuationTangent| -> Result<State, DynamicsError> {
            let (_, t) = self.respond_tangent(equations, x, actuation, dx, du)?;
            Ok(Self::derivative_from(dx, &t))
        };
        let mut jx = SMatrix::<f64, 8, 8>::zeros();
        for k in 0..8 {
            let mut dx = State::zeros();
            dx[k] = 1.0;
            jx.set_column(k, &column(&dx, &ActuationTangent::default())?);
        }
        let mut ju = SMatrix::<f64, 8, 4>::zeros();
        let inputs = match actuation {
            Actuation::Torque(_) => 2,
            Actuation::Voltage { .. } => 4,
        };
        for k in 0..inputs {
            let mut du = ActuationTangent::default();
            let mut e = Vector2::zeros();
            e[k % 2] = 1.0;
            match (actuation, k) {
                (Actuation::Torque(_), _) => du.torque = e,
                (Actuation::Voltage { .. }, 0 | 1) => du.v = e,
                (Actuation::Voltage { .. }, _) => du.d = e,
            }
            ju.set_column(k, &column(&State::zeros(), &du)?);
        }
        Ok((jx, ju))
    }

    /// J_m / n², the motor inertia reflected through the gear.
    #[inline]
    fn reflected_inertia(&self) -> f64 {
        let n = self.motors.n_gear;
        self.motors.J_m / (n * n)
    }

    /// The armature currents and T0 = −P U0 of the voltage strategy at the rates q̇, voltages v
    /// and disturbances d: ω = −W q̇ / n, i = (v − k_b ω − d) / R_a, U0 = (k_m i − B_m ω) / n.
    /// Linear in (q̇, v, d), so applied to tangents it gives their tangents.
    #[inline]
    fn motor_drive(
        &self,
        qd: &Vector4<f64>,
        v: &Vector2<f64>,
        d: &Vector2<f64>,
    ) -> (Vector2<f64>, Vector2<f64>) {
        let mp = &self.motors;
        let n = mp.n_gear;
        // (motor 1, motor 2) = W q̇: printed (ψ̇, θ̇), consistent (ψ̇ − β̇, θ̇ − ξ̇).
        let wqd = if self.robot.variant == Variant::Consistent {
            Vector2::new(qd[PSI] - qd[BETA], qd[THETA] - qd[XI])
        } else {
            Vector2::new(qd[PSI], qd[THETA])
        };
        let omega = -wqd / n;
        let current = (v - omega * mp.k_b - d) / mp.R_a;
        let u0 = (current * mp.k_m - omega * mp.B_m) / n;
        // T0 = −P U0.
        (current, Vector2::new(-u0[1], -u0[0]))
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

/// a = M + j B P W. B P W is +1 at (θ, θ), (ψ, ψ) and −1 at (β, ψ), (ξ, θ); in the consistent
/// variant also −1 at (θ, ξ), (ψ, β) and +1 at (β, β), (ξ, ξ). The products with B, W and P are
/// written out: their entries are 0 and ±1, so each entry is the one nonzero term (or the exact
/// ±1 sum) of the matrix product.
#[inline]
fn add_reflected_inertia(a: &mut Matrix4<f64>, j: f64, consistent: bool) {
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
}

/// P W q̈: printed (θ̈, ψ̈), consistent (θ̈ − ξ̈, ψ̈ − β̈).
#[inline]
fn pw(qdd: &Vector4<f64>, consistent: bool) -> Vector2<f64> {
    if consistent {
        Vector2::new(qdd[THETA] - qdd[XI], qdd[PSI] - qdd[BETA])
    } else {
        Vector2::new(qdd[THETA], qdd[PSI])
    }
}
