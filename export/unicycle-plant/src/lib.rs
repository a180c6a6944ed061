//! FMU `UnicyclePlant`: the electrical single-wheel robot of Fateh and Keighobadi (the
//! equations of motion as printed, or the consistent variant) with its two DC motors, integrated
//! inside fmi2DoStep by an embedded Dormand-Prince 5(4) method that lands on every communication
//! point.
#![allow(non_snake_case)] // variable names follow the paper (T_theta, ...)

mod variables;

use fmi_export::{Category, CoSimulation, Logger, ModelExchange, StepOutcome};
use model_description::{Description, Num};
use nalgebra::Vector2;
use robot_variables::blame::{blame, explain};
use robot_variables::{Coordinates, InitialState};
use serde::{Deserialize, Serialize};
use unicycle_model::coordinates::{BETA, XI};
use unicycle_model::integrator::{Dopri5, Failure, Finish, IntegratorError, Stats};
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::{Actuation, ActuationTangent, Plant, Response, State};
use unicycle_model::robot::{DynamicsError, EquationsCache, Robot, Variant};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub T_theta: f64,
    pub T_psi: f64,
    pub v1: f64,
    pub v2: f64,
    pub d1: f64,
    pub d2: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub T_theta_applied: f64,
    pub T_psi_applied: f64,
    pub i1: f64,
    pub i2: f64,
}

/// The integrator's work since initialization (Integer outputs, saturating at i32::MAX), so a
/// user can see what a tolerance costs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Work {
    pub n_steps: i32,
    pub n_rejected: i32,
    pub n_rhs: i32,
}

impl Work {
    fn add(&mut self, s: &Stats) {
        let add = |n: &mut i32, k: u64| *n = n.saturating_add(i32::try_from(k).unwrap_or(i32::MAX));
        add(&mut self.n_steps, s.accepted);
        add(&mut self.n_rejected, s.rejected);
        add(&mut self.n_rhs, s.rhs_evals);
    }
}

/// The last stage of the previous step, f(t, x) for the inputs then held: the first stage of the
/// next step when nothing changed in between (same time, state and inputs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fsal {
    t: f64,
    x: Coordinates,
    inputs: Inputs,
    derivative: State,
}

/// Everything an instance holds; its serde form is the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantFmu {
    pub robot: RobotParams,
    pub motors: MotorParams,
    pub actuation: i32,
    pub equations: i32,
    pub d_amplitude: f64,
    pub d_omega: f64,
    pub fall_angle: f64,
    /// Whether `h_max` bounds the integrator's steps (otherwise only the communication step does).
    pub use_h_max: bool,
    pub h_max: f64,
    pub integrator: Dopri5,
    pub inputs: Inputs,
    pub x: Coordinates,
    /// The initial state as the master gave it (parameters `*_0`, start values of the outputs).
    pub initial: InitialState,
    pub out: Outputs,
    /// The derivatives of the state at the last evaluation (`der(theta)` ..): (q̇, q̈).
    pub der: Coordinates,
    #[serde(default)]
    pub work: Work,
    /// Saves the next step's first evaluation. Part of the FMU state: a restored state without
    /// it would step to the same outputs with one evaluation more in `n_rhs`.
    pub fsal: Option<Fsal>,
    /// A cache, not state: the equations' parameter-only coefficients.
    #[serde(skip)]
    pub cache: EquationsCache,
}

impl Default for PlantFmu {
    fn default() -> Self {
        Self {
            robot: RobotParams::default(),
            motors: MotorParams::default(),
            actuation: 1,
            equations: 1,
            d_amplitude: 0.0,
            d_omega: 0.0,
            fall_angle: std::f64::consts::FRAC_PI_2,
            use_h_max: false,
            h_max: 1e-3,
            integrator: Dopri5::default(),
            inputs: Inputs::default(),
            x: Coordinates::default(),
            initial: InitialState::default(),
            out: Outputs::default(),
            der: Coordinates::default(),
            work: Work::default(),
            fsal: None,
            cache: EquationsCache::default(),
        }
    }
}

impl PlantFmu {
    pub fn plant(&self) -> Plant {
        Plant {
            robot: Robot::new(Variant::from_number(self.equations), self.robot),
            motors: self.motors,
        }
    }

    /// The actuation at time t: inputs held over the step, the built-in disturbance evaluated.
    pub fn actuation_at(&self, t: f64) -> Actuation {
        let u = &self.inputs;
        if self.actuation == 2 {
            // Without amplitude the disturbance is zero (its sign aside): no sine per evaluation.
            let d = if self.d_amplitude == 0.0 && self.d_omega.is_finite() {
                0.0
            } else {
                self.d_amplitude * (self.d_omega * t).sin()
            };
            Actuation::Voltage {
                v: Vector2::new(u.v1, u.v2),
                d: Vector2::new(u.d1 + d, u.d2 + d),
            }
        } else {
            Actuation::Torque(Vector2::new(u.T_theta, u.T_psi))
        }
    }

    /// The outputs and derivatives of the response `r` at the current state.
    fn set_outputs(&mut self, r: &Response) {
        self.der = Coordinates::from_state(&Plant::derivative_from(&self.x.to_state(), r));
        self.out = Outputs {
            T_theta_applied: r.wheel_torque[0],
            T_psi_applied: r.wheel_torque[1],
            i1: r.current[0],
            i2: r.current[1],
        };
    }

    /// The response at the current state and time t; a failure explained by the variable the
    /// master set.
    fn initial_response(&self, t: f64) -> Result<Response, String> {
        let respond = |p: &Self| p.plant().respond(&p.x.to_state(), &p.actuation_at(t));
        respond(self).map_err(|e| {
            let culprit = blame(&variables::variables(), self, &Self::default(), |p| {
                respond(p).is_ok()
            });
            explain(&e.to_string(), culprit)
        })
    }

    /// The variable the master set that makes the step from `time` fail after `attempted`
    /// integrator steps: with it put back, the same integration gets past that point.
    fn blame_step(&self, time: f64, t1: f64, attempted: u64) -> Option<(&'static str, f64)> {
        if attempted > 1000 {
            return None; // too costly to replay; the message names the quantity only
        }
        let gets_past = |p: &Self| {
            let mut integrator = self.integrator;
            integrator.config.max_steps = attempted + 1;
            let plant = p.plant();
            let mut y = p.x.to_state();
            match integrator.integrate(time, t1, &mut y, |t, x| {
                plant.derivative(x, &p.actuation_at(t))
            }) {
                Ok(_) | Err(IntegratorError::TooManySteps { .. }) => true,
                Err(_) => false,
            }
        };
        blame(&variables::variables(), self, &Self::default(), gets_past)
    }

    /// The reason when `h_max` is what stops the step from `time` to `t1` (more integrator steps
    /// of at most h_max than one call allows, or h_max below the resolution of t): it, its value
    /// and the least value that can get past.
    fn h_max_blocks(
        &self,
        error: &IntegratorError<DynamicsError>,
        time: f64,
        t1: f64,
    ) -> Option<String> {
        let config = &self.integrator.config;
        let h_max = config.h_max?;
        let limit = config.max_steps as f64;
        // Smaller steps are refused as an underflow (retry_step).
        let resolution = 1e-14 * time.abs().max(t1.abs());
        let why = match *error {
            IntegratorError::TooManySteps { .. } if h_max * limit < t1 - time => format!(
                "{} integrator steps (the limit per communication step) of at most h_max cover {} s of {} s",
                config.max_steps,
                Num(h_max * limit),
                Num(t1 - time)
            ),
            IntegratorError::StepSizeUnderflow { t, .. } if h_max < resolution || t + h_max == t => {
                format!("at t = {} s a step of h_max is below the resolution of t", Num(t))
            }
            _ => return None,
        };
        Some(format!(
            "h_max = {} s is too small for the step from t = {} s to {} s: {why}; h_max must be at least {} s, or use_h_max = false for no limit",
            Num(h_max),
            Num(time),
            Num(t1),
            Num(((t1 - time) / limit).max(resolution))
        ))
    }

    /// How far the robot is past falling: > 0 when |beta| or |xi| exceeds fall_angle.
    fn fall_margin(&self, x: &State) -> f64 {
        (x[BETA].abs() - self.fall_angle).max(x[XI].abs() - self.fall_angle)
    }

    fn fall_message(&self, x: &State, t: f64) -> String {
        let (name, angle) = if x[BETA].abs() - self.fall_angle >= x[XI].abs() - self.fall_angle {
            ("beta", x[BETA])
        } else {
            ("xi", x[XI])
        };
        let deg = angle.abs().to_degrees();
        let deg = if deg.is_finite() {
            format!(" ({} deg)", Num(deg))
        } else {
            String::new()
        };
        format!(
            "the robot fell at t = {} s: |{name}| = {} rad{deg} passed fall_angle = {} rad",
            Num(t),
            Num(angle.abs()),
            Num(self.fall_angle)
        )
    }

    /// Stop at (t, x) short of the communication point: the state and the outputs there.
    fn stop_at(&mut self, plant: &Plant, x: &State, t: f64, reason: String) -> StepOutcome {
        self.x = Coordinates::from_state(x);
        if let Ok(r) = plant.respond(x, &self.actuation_at(t)) {
            self.set_outputs(&r);
        }
        StepOutcome::Discarded { reached: t, reason }
    }
}

const DESCRIPTION: &str = "Electrical single-wheel robot (Fateh and Keighobadi): 4-DOF omni-wheel unicycle with two DC motors, torque or voltage strategy";
const DOCUMENTATION: &str = include_str!("../doc/plant.html");

impl CoSimulation for PlantFmu {
    fn description() -> Description<Self> {
        // From upright with zero inputs the printed-model robot falls at 0.325 s: stop before.
        let variables = variables::variables();
        // Two event indicators: the fall in roll and in pitch.
        fmi_export::project_description("UnicyclePlant", DESCRIPTION, 0.3, DOCUMENTATION, variables)
            .with_model_exchange(&[
                (
                    "fall_margin_beta",
                    "fall_angle - |beta|: the robot falls sideways where it crosses 0",
                ),
                (
                    "fall_margin_xi",
                    "fall_angle - |xi|: the robot falls forwards or backwards where it crosses 0",
                ),
            ])
    }

    fn initialize(&mut self, start_time: f64, log: &Logger) -> Result<(), String> {
        if self.equations == 2 && self.robot.r >= self.robot.R {
            return Err(format!(
                "equations = 2 needs r < R (the roller centre lies inside the wheel), got r = {} m, R = {} m",
                Num(self.robot.r),
                Num(self.robot.R)
            ));
        }
        self.integrator.config.h_max = self.use_h_max.then_some(self.h_max);
        self.integrator.reset();
        self.work = Work::default();
        self.fsal = None;
        let r = self
            .initial_response(start_time)
            .map_err(|e| format!("the initial state cannot be evaluated: {e}"))?;
        self.set_outputs(&r);
        log.event(&format!(
            "initial state {:?}, actuation {}, equations {}",
            self.x, self.actuation, self.equations
        ));
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, log: &Logger) -> Result<StepOutcome, String> {
        let plant = self.plant();
        // Parameter-only coefficients once per parameter set, not per right-hand side.
        self.cache.refresh(&plant.robot);
        let equations = self.cache.current();
        let mut x = self.x.to_state();
        if self.fall_margin(&x) > 0.0 {
            return Ok(StepOutcome::Discarded {
                reached: time,
                reason: self.fall_message(&x, time),
            });
        }
        let t1 = time + step;
        let mut integrator = self.integrator;
        let mut fsal = self
            .fsal
            .filter(|c| c.t == time && c.x == self.x && c.inputs == self.inputs)
            .map(|c| c.derivative);
        let mut last = None;
        let result: Result<Finish, Failure<DynamicsError>> = integrator.integrate_until(
            time,
            t1,
            &mut x,
            &mut fsal,
            |t, x| {
                let r = plant.respond_with(equations, x, &self.actuation_at(t))?;
                last = Some(r);
                Ok(Plant::derivative_from(x, &r))
            },
            |x| self.fall_margin(x),
        );
        self.fsal = None;
        match result {
            Ok(Finish { stats, event: None }) => {
                self.work.add(&stats);
                self.integrator = integrator;
                self.x = Coordinates::from_state(&x);
                // The last evaluation is the step's last stage, at (t1, x(t1)).
                if let Some(r) = last {
                    self.set_outputs(&r);
                }
                if let Some(derivative) = fsal {
                    self.fsal = Some(Fsal {
                        t: t1,
                        x: self.x,
                        inputs: self.inputs,
                        derivative,
                    });
                }
                if log.enabled(Category::Events) {
                    log.event(&format!(
                        "step to t = {}: {} steps, {} rejected, {} right-hand sides",
                        Num(t1),
                        stats.accepted,
                        stats.rejected,
                        stats.rhs_evals
                    ));
                }
                Ok(StepOutcome::Completed)
            }
            Ok(Finish {
                stats,
                event: Some(t),
            }) => {
                self.work.add(&stats);
                self.integrator = integrator;
                let reason = self.fall_message(&x, t);
                Ok(self.stop_at(&plant, &x, t, reason))
            }
            Err(Failure { t, stats, error }) => {
                self.work.add(&stats);
                if let Some(why) = self.h_max_blocks(&error, time, t1) {
                    let reason = format!("{why} (last accepted state at t = {} s)", Num(t));
                    return Ok(self.stop_at(&plant, &x, t, reason));
                }
                let what = match &error {
                    IntegratorError::Rhs { error, .. } => error.to_string(),
                    other => other.to_string(),
                };
                let culprit = match error {
                    IntegratorError::Rhs { .. }
                    | IntegratorError::NonFiniteErrorEstimate { .. } => {
                        self.blame_step(time, t1, stats.accepted + stats.rejected)
                    }
                    _ => None,
                };
                let reason = format!(
                    "{} (last finite state at t = {} s)",
                    explain(&what, culprit),
                    Num(t)
                );
                Ok(self.stop_at(&plant, &x, t, reason))
            }
        }
    }

    /// The response at the state and inputs as they are: outputs and derivatives (after an input
    /// was set between steps; in Model Exchange after fmi2SetTime or fmi2SetContinuousStates).
    fn evaluate(&mut self, time: f64) -> Result<(), String> {
        let plant = self.plant();
        self.cache.refresh(&plant.robot);
        let r = plant
            .respond_with(
                self.cache.current(),
                &self.x.to_state(),
                &self.actuation_at(time),
            )
            .map_err(|e| e.to_string())?;
        self.set_outputs(&r);
        Ok(())
    }

    /// The master's tolerance sets rtol = tolerance and atol = tolerance / 100 (the ratio of the
    /// defaults 1e-8 and 1e-10), within the parameters' ranges; rtol or atol set after
    /// fmi2SetupExperiment override it.
    fn set_tolerance(&mut self, tolerance: f64) {
        let rtol = tolerance.clamp(1e-14, 1.0);
        self.integrator.config.rtol = rtol;
        self.integrator.config.atol = rtol * 1e-2;
    }

    fn check_restored(&self, initialized: bool) -> Result<(), String> {
        let Work {
            n_steps,
            n_rejected,
            n_rhs,
        } = self.work;
        for (name, n) in [
            ("n_steps", n_steps),
            ("n_rejected", n_rejected),
            ("n_rhs", n_rhs),
        ] {
            if n < 0 {
                return Err(format!(
                    "{name} = {n} is negative: it counts the integrator's work"
                ));
            }
            if n != 0 && !initialized {
                return Err(format!(
                    "{name} = {n} before initialization: the counters start at 0 in initialization"
                ));
            }
        }
        // Every attempted step evaluates stages 2 to 7 (a saturated count proves nothing).
        let attempted = i64::from(n_steps) + i64::from(n_rejected);
        if n_rhs < i32::MAX && i64::from(n_rhs) < 6 * attempted {
            return Err(format!(
                "n_rhs = {n_rhs} is less than 6 (n_steps + n_rejected) = {}: every attempted step evaluates the equations six times",
                6 * attempted
            ));
        }
        if let Some(c) = &self.fsal {
            // The cache must be what the step would compute, or it would steer the next step.
            let at = Self {
                inputs: c.inputs,
                ..self.clone()
            };
            let x = c.x.to_state();
            let derivative = at.plant().derivative(&x, &at.actuation_at(c.t));
            let bits = |s: &State| s.map(f64::to_bits);
            if derivative.ok().map(|d| bits(&d)) != Some(bits(&c.derivative)) {
                return Err(format!(
                    "the integrator's saved last stage (at t = {} s) is not the derivative of the equations there",
                    Num(c.t)
                ));
            }
        }
        Ok(())
    }
}

/// Model Exchange: the importer integrates the eight states; the fall is an event.
impl ModelExchange for PlantFmu {
    /// fall_angle - |beta| and fall_angle - |xi|: positive while the robot is up.
    fn event_indicators(&self, _time: f64, z: &mut [f64]) {
        z[0] = self.fall_angle - self.x.beta.abs();
        z[1] = self.fall_angle - self.x.xi.abs();
    }

    fn must_stop(&self, time: f64) -> Option<String> {
        let x = self.x.to_state();
        (self.fall_margin(&x) >= 0.0).then(|| self.fall_message(&x, time))
    }

    fn tangent(&self, time: f64, seed: &mut Self) -> Result<(), String> {
        let plant = self.plant();
        // The cached coefficients (they are this robot's after any evaluation), else built now.
        let built;
        let equations = match self.cache.current_for(&plant.robot) {
            Some(e) => e,
            None => {
                built = plant.robot.equations();
                &built
            }
        };
        let u = &seed.inputs;
        let du = ActuationTangent {
            torque: Vector2::new(u.T_theta, u.T_psi),
            v: Vector2::new(u.v1, u.v2),
            d: Vector2::new(u.d1, u.d2),
        };
        let dx = seed.x.to_state();
        let (_, dr) = plant
            .respond_tangent(
                equations,
                &self.x.to_state(),
                &self.actuation_at(time),
                &dx,
                &du,
            )
            .map_err(|e| e.to_string())?;
        seed.set_outputs_tangent(&dx, &dr);
        Ok(())
    }
}

impl PlantFmu {
    /// The outputs and derivatives of a tangent: `dx` the state's, `dr` the response's.
    fn set_outputs_tangent(&mut self, dx: &State, dr: &Response) {
        self.der = Coordinates::from_state(&Plant::derivative_from(dx, dr));
        self.out = Outputs {
            T_theta_applied: dr.wheel_torque[0],
            T_psi_applied: dr.wheel_torque[1],
            i1: dr.current[0],
            i2: dr.current[1],
        };
    }
}

robot_variables::impl_parts!(PlantFmu {
    robot: robot,
    motors: motors,
    coordinates: x,
    initial_state: initial
});

fmi_export::export_fmu!(PlantFmu);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_model_description_matches_the_code() {
        let d = fmu_description();
        model_description::check_committed(d).unwrap();
    }
}
