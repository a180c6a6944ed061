//! FMU `FeedbackLinearization`: the paper's model-based controller (section 3) with the torque
//! strategy. Its outputs after fmi2ExitInitializationMode and after each fmi2DoStep(t, h) are the
//! control law applied to the inputs set before that call.
#![allow(non_snake_case)]

use fmi_export::{CoSimulation, Logger, ModelExchange, StepOutcome};
use model_description::{field, Check, Description, Known, Var};
use robot_variables::blame::{blame, explain};
use robot_variables::{
    controller_inputs, equations_switch, robot_parameters, Coordinates, References,
};
use serde::{Deserialize, Serialize};
use unicycle_model::control::feedback_linearization::{torque, torque_tangent, FlGains};
use unicycle_model::params::RobotParams;
use unicycle_model::robot::{Equations, EquationsCache, Robot, Variant};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlFmu {
    pub robot: RobotParams,
    pub equations: i32,
    pub gains: Gains,
    /// Whether `torque_limit` clamps the torques.
    pub use_torque_limit: bool,
    pub torque_limit: f64,
    pub x: Coordinates,
    pub refs: References,
    pub T_theta: f64,
    pub T_psi: f64,
    /// A cache, not state: the equations' parameter-only coefficients.
    #[serde(skip)]
    pub cache: EquationsCache,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    pub kp1: f64,
    pub kd1: f64,
    pub kp2: f64,
    pub kd2: f64,
}

impl Default for FlFmu {
    fn default() -> Self {
        let g = FlGains::default();
        Self {
            robot: RobotParams::default(),
            equations: 1,
            gains: Gains {
                kp1: g.kp[0],
                kd1: g.kd[0],
                kp2: g.kp[1],
                kd2: g.kd[1],
            },
            use_torque_limit: false,
            torque_limit: 100.0,
            x: Coordinates::default(),
            refs: References::default(),
            T_theta: 0.0,
            T_psi: 0.0,
            cache: EquationsCache::default(),
        }
    }
}

robot_variables::impl_parts!(FlFmu {
    robot: robot,
    references: refs,
    coordinates: x
});

type S = FlFmu;

/// The inputs the torques depend on: the references and every coordinate of the model's
/// equations (not psi, which no term contains).
const LAW_INPUTS: &[Known] = &[
    Known::Named("theta"),
    Known::Named("beta"),
    Known::Named("xi"),
    Known::Named("theta_dot"),
    Known::Named("psi_dot"),
    Known::Named("beta_dot"),
    Known::Named("xi_dot"),
    Known::Named("beta_ref"),
    Known::Named("xi_ref"),
];

fn variables() -> Vec<Var<S>> {
    let mut v = vec![
        Var::parameter("kp1", "1/s2", "Proportional gain of the roll (beta) loop", field!(S: gains.kp1)).check(Check::POSITIVE),
        Var::parameter("kd1", "1/s", "Derivative gain of the roll (beta) loop", field!(S: gains.kd1)).check(Check::POSITIVE),
        Var::parameter("kp2", "1/s2", "Proportional gain of the pitch (xi) loop", field!(S: gains.kp2)).check(Check::POSITIVE),
        Var::parameter("kd2", "1/s", "Derivative gain of the pitch (xi) loop", field!(S: gains.kd2)).check(Check::POSITIVE),
        Var::parameter("torque_limit", "N.m", "Each output torque is clamped to +-torque_limit when use_torque_limit is true", field!(S: torque_limit)).check(Check::POSITIVE),
        equations_switch(field!(S: equations), "Integer switch, internal model of the law: 1 = equations as printed in the paper; 2 = physically consistent variant"),
    ];
    v.extend(robot_parameters::<S>());
    v.extend(controller_inputs::<S>());
    v.extend([
        Var::output(
            "T_theta",
            "N.m",
            "Torque on the big wheel",
            field!(S: T_theta),
        )
        .depends_on(LAW_INPUTS)
        .initially_depends_on(&[Known::Parameters]),
        Var::output(
            "T_psi",
            "N.m",
            "Torque on the small wheels",
            field!(S: T_psi),
        )
        .depends_on(LAW_INPUTS)
        .initially_depends_on(&[Known::Parameters]),
        // Last, so that the value references of the variables above stay as they were.
        Var::parameter(
            "use_torque_limit",
            "",
            "Whether torque_limit clamps each output torque; false = no limit",
            field!(S: use_torque_limit),
        ),
    ]);
    v
}

impl FlFmu {
    fn robot(&self) -> Robot {
        Robot::new(Variant::from_number(self.equations), self.robot)
    }

    /// The torques for the current inputs, with `equations` those of [`FlFmu::robot`].
    /// The law's gains and torque limit.
    fn law_settings(&self) -> (FlGains, Option<f64>) {
        let g = &self.gains;
        let gains = FlGains {
            kp: [g.kp1, g.kp2],
            kd: [g.kd1, g.kd2],
        };
        (gains, self.use_torque_limit.then_some(self.torque_limit))
    }

    fn torques(&self, equations: &Equations) -> Result<[f64; 2], String> {
        let (gains, limit) = self.law_settings();
        let t = torque(
            equations,
            &self.x.to_state(),
            [self.refs.beta_ref, self.refs.xi_ref],
            &gains,
            limit,
        )
        .map_err(|e| format!("feedback linearization failed: {e}"))?;
        Ok([t[0], t[1]])
    }

    fn law(&mut self) -> Result<(), String> {
        // Parameter-only coefficients once per parameter set, not per step.
        self.cache.refresh(&self.robot());
        let t = self.torques(self.cache.current()).map_err(|e| {
            let culprit = blame(&variables(), self, &Self::default(), |p| {
                p.torques(&p.robot().equations()).is_ok()
            });
            explain(&e, culprit)
        })?;
        self.T_theta = t[0];
        self.T_psi = t[1];
        Ok(())
    }
}

const DOCUMENTATION: &str = include_str!("../doc/feedback_linearization.html");
const DESCRIPTION: &str = "Feedback-linearization controller of the single-wheel robot (torque strategy, Fateh and Keighobadi section 3)";

impl CoSimulation for FlFmu {
    fn description() -> Description<Self> {
        let id = "FeedbackLinearization";
        fmi_export::project_description(id, DESCRIPTION, 5.0, DOCUMENTATION, variables())
            .with_model_exchange(&[])
    }

    /// The law at the inputs as they are (after an input was set between steps).
    fn evaluate(&mut self, _time: f64) -> Result<(), String> {
        self.law()
    }

    fn initialize(&mut self, _start_time: f64, _log: &Logger) -> Result<(), String> {
        self.law()
    }

    fn do_step(&mut self, _time: f64, _step: f64, _log: &Logger) -> Result<StepOutcome, String> {
        self.law()?;
        Ok(StepOutcome::Completed)
    }
}

/// Model Exchange: an algebraic block, no states; its outputs follow its inputs at once.
impl ModelExchange for FlFmu {
    fn tangent(&self, _time: f64, seed: &mut Self) -> Result<(), String> {
        let (gains, limit) = self.law_settings();
        let robot = self.robot();
        let built;
        let equations = match self.cache.current_for(&robot) {
            Some(e) => e,
            None => {
                built = robot.equations();
                &built
            }
        };
        let (_, dt) = torque_tangent(
            equations,
            &self.x.to_state(),
            [self.refs.beta_ref, self.refs.xi_ref],
            &gains,
            limit,
            &seed.x.to_state(),
            [seed.refs.beta_ref, seed.refs.xi_ref],
        )
        .map_err(|e| format!("feedback linearization failed: {e}"))?;
        seed.T_theta = dt[0];
        seed.T_psi = dt[1];
        Ok(())
    }
}

fmi_export::export_fmu!(FlFmu);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_model_description_matches_the_code() {
        model_description::check_committed(fmu_description()).unwrap();
    }
}
