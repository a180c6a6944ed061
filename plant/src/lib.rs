//! FMU `UnicyclePlant`: the electrical single-wheel robot of Fateh and Keighobadi (the
//! equations of motion as printed, or the consistent variant) with its two DC motors, integrated
//! inside fmi2DoStep by an embedded Dormand-Prince 5(4) method that lands on every communication
//! point.
#![allow(non_snake_case)] // variable names follow the paper (T_theta, ...)

mod variables;

use fmu::{Logger, Model, ModelInfo, StepOutcome};
use model_description::{DefaultExperiment, Description};
use nalgebra::Vector2;
use robot_variables::{Coordinates, InitialState};
use serde::{Deserialize, Serialize};
use unicycle_model::integrator::Dopri5;
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{Robot, Variant};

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

/// Everything an instance holds; its serde form is the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantFmu {
    pub robot: RobotParams,
    pub motors: MotorParams,
    pub actuation: i32,
    pub model: i32,
    pub d_amplitude: f64,
    pub d_omega: f64,
    pub fall_angle: f64,
    pub h_max: f64,
    pub integrator: Dopri5,
    pub inputs: Inputs,
    pub x: Coordinates,
    /// The initial state as the master gave it (parameters `*_0`, start values of the outputs).
    pub initial: InitialState,
    pub out: Outputs,
}

impl Default for PlantFmu {
    fn default() -> Self {
        Self {
            robot: RobotParams::default(),
            motors: MotorParams::default(),
            actuation: 1,
            model: 1,
            d_amplitude: 0.0,
            d_omega: 0.0,
            fall_angle: std::f64::consts::FRAC_PI_2,
            h_max: 0.0,
            integrator: Dopri5::default(),
            inputs: Inputs::default(),
            x: Coordinates::default(),
            initial: InitialState::default(),
            out: Outputs::default(),
        }
    }
}

impl PlantFmu {
    pub fn plant(&self) -> Plant {
        let variant = if self.model == 2 {
            Variant::Consistent
        } else {
            Variant::Printed
        };
        Plant {
            robot: Robot::new(variant, self.robot),
            motors: self.motors,
        }
    }

    /// The actuation at time t: inputs held over the step, the built-in disturbance evaluated.
    pub fn actuation_at(&self, t: f64) -> Actuation {
        let u = &self.inputs;
        if self.actuation == 2 {
            let d = self.d_amplitude * (self.d_omega * t).sin();
            Actuation::Voltage {
                v: Vector2::new(u.v1, u.v2),
                d: Vector2::new(u.d1 + d, u.d2 + d),
            }
        } else {
            Actuation::Torque(Vector2::new(u.T_theta, u.T_psi))
        }
    }

    fn update_outputs(&mut self, plant: &Plant, x: &State, t: f64) -> Result<(), String> {
        let r = plant
            .respond(x, &self.actuation_at(t))
            .map_err(|e| e.to_string())?;
        self.out = Outputs {
            T_theta_applied: r.wheel_torque[0],
            T_psi_applied: r.wheel_torque[1],
            i1: r.current[0],
            i2: r.current[1],
        };
        Ok(())
    }

    fn fallen(&self, x: &State) -> Option<String> {
        let deg = |a: f64| a.to_degrees();
        if x[2].abs() > self.fall_angle || x[3].abs() > self.fall_angle {
            Some(format!(
                "the robot fell: beta = {:.2} deg, xi = {:.2} deg, fall_angle = {:.2} deg",
                deg(x[2]),
                deg(x[3]),
                deg(self.fall_angle)
            ))
        } else {
            None
        }
    }
}

const DOCUMENTATION: &str = include_str!("../doc/plant.html");

impl Model for PlantFmu {
    fn description() -> Description<Self> {
        let info = ModelInfo {
            model_name: "UnicyclePlant",
            model_identifier: "UnicyclePlant",
            description: "Electrical single-wheel robot (Fateh and Keighobadi): 4-DOF omni-wheel unicycle with two DC motors, torque or voltage strategy",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                // From upright with zero inputs the printed-model robot falls at 0.325 s.
                stop_time: 0.3,
                tolerance: 1e-8,
                step_size: 1e-3,
            },
            log_categories: fmu::LOG_CATEGORIES,
            documentation: DOCUMENTATION,
        };
        Description::new(info, variables::variables(), Self::default())
            .expect("valid plant declaration")
    }

    fn initialize(&mut self, start_time: f64, log: &Logger) -> Result<(), String> {
        if self.model == 2 && self.robot.r >= self.robot.R {
            return Err(format!(
                "model 2 needs r < R (the roller centre lies inside the wheel), got r = {} m, R = {} m",
                self.robot.r, self.robot.R
            ));
        }
        self.integrator.config.h_max = (self.h_max > 0.0).then_some(self.h_max);
        self.integrator.reset();
        let x = self.x.to_state();
        self.update_outputs(&self.plant(), &x, start_time)
            .map_err(|e| format!("the initial state cannot be evaluated: {e}"))?;
        log.event(&format!(
            "initial state {:?}, actuation {}, model {}",
            self.x, self.actuation, self.model
        ));
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, _log: &Logger) -> Result<StepOutcome, String> {
        let plant = self.plant();
        let mut x = self.x.to_state();
        let t1 = time + step;
        let mut integrator = self.integrator;
        let result = integrator.integrate(time, t1, &mut x, |t, x| {
            plant.derivative(x, &self.actuation_at(t))
        });
        if let Err(e) = result {
            return Ok(StepOutcome::Discarded {
                reached: time,
                reason: e.to_string(),
            });
        }
        if let Some(reason) = self.fallen(&x) {
            return Ok(StepOutcome::Discarded {
                reached: time,
                reason,
            });
        }
        let previous = self.out;
        if let Err(e) = self.update_outputs(&plant, &x, t1) {
            self.out = previous;
            return Ok(StepOutcome::Discarded {
                reached: time,
                reason: e,
            });
        }
        self.integrator = integrator;
        self.x = Coordinates::from_state(&x);
        Ok(StepOutcome::Completed)
    }
}

robot_variables::impl_parts!(PlantFmu {
    robot: robot,
    motors: motors,
    coordinates: x,
    initial_state: initial
});

fmu::export_fmi2!(PlantFmu);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_model_description_matches_the_code() {
        let d = fmu_description();
        model_description::check_committed("UnicyclePlant", &d.xml()).unwrap();
    }
}
