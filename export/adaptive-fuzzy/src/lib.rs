//! FMU `AdaptiveFuzzy`: the paper's decentralized indirect adaptive fuzzy controller (section 4)
//! with the voltage strategy. Its outputs are the control law at the inputs and consequents f̂
//! as they are: in co-simulation fmi2DoStep(t, h) integrates the adaptation law over the step
//! with the inputs set before the call held, and the outputs after it are the law at those
//! inputs and the consequents at t + h (a read after a set evaluates the law at the inputs set);
//! in Model Exchange the consequents are the FMU's continuous states and the adaptation law their
//! derivative, and a saturation of either voltage is an event.
#![allow(non_snake_case)]

mod states;
mod variables;

pub use states::{Consequents, RULES};

use fmi_export::{CoSimulation, Logger, ModelExchange, StepOutcome};
use model_description::{Description, Num};
use robot_variables::blame::{blame, explain};
use robot_variables::{Coordinates, References};
use serde::{Deserialize, Serialize};
use unicycle_model::control::adaptive_fuzzy::{
    nominal_gains, AdaptiveFuzzy, AfSeed, FuzzyInputs, LoopConfig, PAPER_Q, PAPER_V_MAX,
};
use unicycle_model::control::fuzzy::FuzzyLayout;
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::robot::{Robot, Variant};

/// The settable configuration (FMU parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Config {
    pub kp1: f64,
    pub kd1: f64,
    pub kp2: f64,
    pub kd2: f64,
    pub gamma1: f64,
    pub gamma2: f64,
    pub q11: f64,
    pub q12: f64,
    pub q22: f64,
    pub v_max: f64,
    /// Whether g1, g2 are computed from the nominal parameters (otherwise the given ones).
    pub g_from_nominal: bool,
    pub g1: f64,
    pub g2: f64,
    pub mf_sets_angle: i32,
    pub mf_sets_rate: i32,
    pub mf_span_angle: f64,
    pub mf_span_rate: f64,
    /// Whether the widths are the spacing of the centres (otherwise the given ones).
    pub mf_sigma_from_spacing: bool,
    pub mf_sigma_angle: f64,
    pub mf_sigma_rate: f64,
    pub mf_centre_angle: f64,
    pub mf_centre_rate: f64,
    pub fuzzy_inputs: i32,
    pub f_hat_init: f64,
    /// Whether the projection keeps the consequents within +-projection_bound.
    pub use_projection: bool,
    pub projection_bound: f64,
    pub freeze_when_saturated: bool,
}

impl Default for Config {
    fn default() -> Self {
        let layout = LoopConfig::default_layout();
        // The values the switches compute for the defaults: turning a switch off alone changes
        // nothing.
        let g = nominal_gains(
            &Robot::new(Variant::from_number(1), RobotParams::default()),
            &MotorParams::default(),
        );
        Self {
            kp1: 400.0,
            kd1: 40.0,
            kp2: 400.0,
            kd2: 40.0,
            gamma1: 1000.0,
            gamma2: 20.0,
            q11: PAPER_Q[0][0],
            q12: PAPER_Q[0][1],
            q22: PAPER_Q[1][1],
            v_max: PAPER_V_MAX,
            g_from_nominal: true,
            g1: g[0],
            g2: g[1],
            mf_sets_angle: layout.sets[0] as i32,
            mf_sets_rate: layout.sets[1] as i32,
            mf_span_angle: layout.span[0],
            mf_span_rate: layout.span[1],
            mf_sigma_from_spacing: true,
            mf_sigma_angle: layout.sigma[0],
            mf_sigma_rate: layout.sigma[1],
            mf_centre_angle: 0.0,
            mf_centre_rate: 0.0,
            fuzzy_inputs: 1,
            f_hat_init: 0.0,
            use_projection: false,
            projection_bound: 2.0 * PAPER_V_MAX,
            freeze_when_saturated: false,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub v1: f64,
    pub v2: f64,
    pub F1_hat: f64,
    pub F2_hat: f64,
    pub v1_unsat: f64,
    pub v2_unsat: f64,
    pub saturated1: bool,
    pub saturated2: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AfFmu {
    pub cfg: Config,
    pub equations: i32,
    pub robot: RobotParams,
    pub motors: MotorParams,
    pub x: Coordinates,
    pub refs: References,
    pub out: Outputs,
    /// Built at initialization; holds the adaptive parameter vectors f̂1, f̂2 (its first
    /// [`RULES`] per loop are overwritten from `f_hat` before every use: those are the truth).
    pub controller: Option<AdaptiveFuzzy>,
    /// The consequents as declared variables (Model Exchange's continuous states).
    pub f_hat: Consequents,
    /// Their rates, the adaptation law, at the last evaluation.
    pub f_hat_rate: Consequents,
}

impl Default for AfFmu {
    fn default() -> Self {
        Self {
            cfg: Config::default(),
            equations: 1,
            robot: RobotParams::default(),
            motors: MotorParams::default(),
            x: Coordinates::default(),
            refs: References::default(),
            out: Outputs::default(),
            controller: None,
            f_hat: Consequents::default(),
            f_hat_rate: Consequents::default(),
        }
    }
}

impl AfFmu {
    /// The gains g1, g2 in use: from the nominal model at upright, or set by hand.
    pub fn gains(&self) -> [f64; 2] {
        if self.cfg.g_from_nominal {
            nominal_gains(
                &Robot::new(Variant::from_number(self.equations), self.robot),
                &self.motors,
            )
        } else {
            [self.cfg.g1, self.cfg.g2]
        }
    }

    fn build(&self) -> Result<AdaptiveFuzzy, String> {
        let c = &self.cfg;
        let mut layout = FuzzyLayout::even(
            [c.mf_sets_angle as usize, c.mf_sets_rate as usize],
            [c.mf_span_angle, c.mf_span_rate],
        );
        if !c.mf_sigma_from_spacing {
            layout.sigma = [c.mf_sigma_angle, c.mf_sigma_rate];
        }
        layout.offset = [c.mf_centre_angle, c.mf_centre_rate];
        let inputs = if c.fuzzy_inputs == 2 {
            FuzzyInputs::ErrorRate
        } else {
            FuzzyInputs::AngleRate
        };
        let g = self.gains();
        let q = [[c.q11, c.q12], [c.q12, c.q22]];
        let make = |kp, kd, gamma, g| LoopConfig {
            kp,
            kd,
            gamma,
            q,
            g,
            inputs,
            layout,
            f_hat_init: c.f_hat_init,
            projection_bound: c.use_projection.then_some(c.projection_bound),
            freeze_when_saturated: c.freeze_when_saturated,
        };
        AdaptiveFuzzy::new(
            [
                make(c.kp1, c.kd1, c.gamma1, g[0]),
                make(c.kp2, c.kd2, c.gamma2, g[1]),
            ],
            c.v_max,
        )
        .map_err(|e| e.to_string())
    }

    fn signals(&self) -> ([f64; 2], [f64; 2], [f64; 2]) {
        (
            [self.x.beta, self.x.xi],
            [self.x.beta_dot, self.x.xi_dot],
            [self.refs.beta_ref, self.refs.xi_ref],
        )
    }

    /// The control law with the current f̂ and inputs.
    fn law(&mut self) -> Result<Outputs, String> {
        let (s, s_dot, s_ref) = self.signals();
        let c = self
            .controller
            .as_mut()
            .ok_or("the controller is not initialized")?;
        let o = c
            .output(s, s_dot, s_ref)
            .map_err(|e| format!("adaptive fuzzy law failed: {e}"))?;
        Ok(Outputs {
            v1: o.v_sat[0],
            v2: o.v_sat[1],
            F1_hat: o.f_hat[0],
            F2_hat: o.f_hat[1],
            v1_unsat: o.v_unsat[0],
            v2_unsat: o.v_unsat[1],
            saturated1: o.saturated[0],
            saturated2: o.saturated[1],
        })
    }

    /// The consequents of the controller into the declared variables (the first [`RULES`]).
    fn publish_f_hat(&mut self) {
        if let Some(c) = &self.controller {
            for (out, l) in [&mut self.f_hat.f1, &mut self.f_hat.f2]
                .into_iter()
                .zip(&c.loops)
            {
                let f = l.f_hat();
                let n = f.len().min(RULES);
                out[..n].copy_from_slice(&f[..n]);
                out[n..].fill(0.0);
            }
        }
    }

    /// The declared variables into the controller (they are the truth: Model Exchange sets
    /// them, a restored state carries them).
    fn adopt_f_hat(&mut self) -> Result<(), String> {
        let Some(c) = self.controller.as_mut() else {
            return Err("the controller is not initialized".into());
        };
        for (from, l) in [&self.f_hat.f1, &self.f_hat.f2]
            .into_iter()
            .zip(&mut c.loops)
        {
            let n = l.rules();
            if n <= RULES {
                l.set_f_hat(&from[..n]).map_err(|e| e.to_string())?;
            } else {
                let mut all = l.f_hat().to_vec();
                all[..RULES].copy_from_slice(from);
                l.set_f_hat(&all).map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }

    /// The adaptation law's rates at the inputs and consequents as they are.
    fn update_rates(&mut self) -> Result<(), String> {
        let (s, s_dot, s_ref) = self.signals();
        let c = self
            .controller
            .as_mut()
            .ok_or("the controller is not initialized")?;
        let n = declared_rules(c);
        if c.loops.iter().any(|l| l.rules() > RULES) {
            // Co-simulation with a larger layout: the declared rates show its first rules.
            let (mut r1, mut r2) = (vec![0.0; c.loops[0].rules()], vec![0.0; c.loops[1].rules()]);
            c.adaptation_rates(s, s_dot, s_ref, [&mut r1, &mut r2])
                .map_err(|e| format!("adaptation failed: {e}"))?;
            self.f_hat_rate = Consequents::default();
            self.f_hat_rate.f1[..n[0]].copy_from_slice(&r1[..n[0]]);
            self.f_hat_rate.f2[..n[1]].copy_from_slice(&r2[..n[1]]);
            return Ok(());
        }
        let rates = &mut self.f_hat_rate;
        let (r1, r2) = (&mut rates.f1, &mut rates.f2);
        r1[n[0]..].fill(0.0);
        r2[n[1]..].fill(0.0);
        c.adaptation_rates(s, s_dot, s_ref, [&mut r1[..n[0]], &mut r2[..n[1]]])
            .map_err(|e| format!("adaptation failed: {e}"))
    }

    fn update_outputs(&mut self) -> Result<(), String> {
        match self.law() {
            Ok(out) => {
                self.out = out;
                Ok(())
            }
            Err(e) => Err(self.explained(&e, |p| p.clone().law().is_ok())),
        }
    }

    /// `what` failed: name the parameter or input the master set without which `works` passes.
    fn explained(&self, what: &str, works: impl Fn(&Self) -> bool) -> String {
        explain(
            what,
            blame(&variables::variables(), self, &Self::default(), works),
        )
    }
}

/// Per loop, how many of its rules the declared consequents hold.
fn declared_rules(c: &AdaptiveFuzzy) -> [usize; 2] {
    [c.loops[0].rules().min(RULES), c.loops[1].rules().min(RULES)]
}

robot_variables::impl_parts!(AfFmu {
    robot: robot,
    motors: motors,
    references: refs,
    coordinates: x
});

const DOCUMENTATION: &str = include_str!("../doc/adaptive_fuzzy.html");
const DESCRIPTION: &str = "Indirect adaptive fuzzy controller of the single-wheel robot (voltage strategy, Fateh and Keighobadi section 4)";

impl CoSimulation for AfFmu {
    fn description() -> Description<Self> {
        let variables = variables::variables();
        // Two event indicators: the saturation of each voltage.
        fmi_export::project_description(
            "AdaptiveFuzzy",
            DESCRIPTION,
            10.0,
            DOCUMENTATION,
            variables,
        )
        .with_model_exchange(&[
            ("saturation_margin_v1", "v_max - |v1 before saturation|: the gate of motor 1 opens or closes where it crosses 0"),
            ("saturation_margin_v2", "v_max - |v2 before saturation|: the gate of motor 2 opens or closes where it crosses 0"),
        ])
    }

    fn initialize(&mut self, _start_time: f64, log: &Logger) -> Result<(), String> {
        self.controller = Some(
            self.build()
                .map_err(|e| self.explained(&e, |p| p.build().is_ok()))?,
        );
        self.publish_f_hat();
        self.update_outputs()?;
        self.update_rates()?;
        let g = self.gains();
        log.event(&format!(
            "g1 = {} V.s2/rad, g2 = {} V.s2/rad",
            Num(g[0]),
            Num(g[1])
        ));
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64, _log: &Logger) -> Result<StepOutcome, String> {
        self.adopt_f_hat()?;
        let (s, s_dot, s_ref) = self.signals();
        let c = self
            .controller
            .as_mut()
            .ok_or("the controller is not initialized")?;
        if let Err(e) = c.adapt(s, s_dot, s_ref, step) {
            // The failed step may have left non-finite consequents in the controller: back to
            // the step's start (the declared ones), so that the culprit can be found by replay.
            self.adopt_f_hat()?;
            let adapts = |p: &Self| {
                let (s, s_dot, s_ref) = p.signals();
                let mut c = p.controller.clone();
                c.as_mut()
                    .is_some_and(|c| c.adapt(s, s_dot, s_ref, step).is_ok())
            };
            return Err(self.explained(&format!("adaptation failed: {e}"), adapts));
        }
        // The outputs at the step's end: the law at the inputs held and the consequents reached.
        self.publish_f_hat();
        self.update_outputs()?;
        self.update_rates()?;
        Ok(StepOutcome::Completed)
    }

    /// The law and the rates at the inputs and consequents as they are (after a set between
    /// steps; in Model Exchange after fmi2SetContinuousStates).
    fn evaluate(&mut self, _time: f64) -> Result<(), String> {
        self.adopt_f_hat()?;
        self.update_outputs()?;
        self.update_rates()
    }
}

/// Model Exchange: the consequents are the continuous states, the adaptation law their
/// derivative; each voltage's saturation is an event (v_max - |v_unsat|).
impl ModelExchange for AfFmu {
    fn check_model_exchange(&self) -> Result<(), String> {
        let c = &self.cfg;
        let rules = (c.mf_sets_angle as usize) * (c.mf_sets_rate as usize);
        if rules > RULES {
            return Err(format!(
                "the consequents are the {RULES} declared continuous states per loop: mf_sets_angle x mf_sets_rate = {} x {} = {rules} rules is more (co-simulation takes any layout)",
                c.mf_sets_angle, c.mf_sets_rate
            ));
        }
        Ok(())
    }

    fn event_indicators(&self, _time: f64, z: &mut [f64]) {
        z[0] = self.cfg.v_max - self.out.v1_unsat.abs();
        z[1] = self.cfg.v_max - self.out.v2_unsat.abs();
    }

    fn tangent(&self, _time: f64, seed: &mut Self) -> Result<(), String> {
        let mut me = self.clone();
        me.adopt_f_hat()?;
        let (s, s_dot, s_ref) = me.signals();
        let c = me
            .controller
            .as_mut()
            .ok_or("the controller is not initialized")?;
        let n = declared_rules(c);
        let d = AfSeed {
            s: [seed.x.beta, seed.x.xi],
            s_dot: [seed.x.beta_dot, seed.x.xi_dot],
            s_ref: [seed.refs.beta_ref, seed.refs.xi_ref],
            f_hat: [&seed.f_hat.f1[..n[0]], &seed.f_hat.f2[..n[1]]],
        };
        let (_, dout) = c
            .output_tangent(s, s_dot, s_ref, &d)
            .map_err(|e| format!("adaptive fuzzy law failed: {e}"))?;
        seed.out = Outputs {
            v1: dout.v_sat[0],
            v2: dout.v_sat[1],
            F1_hat: dout.f_hat[0],
            F2_hat: dout.f_hat[1],
            v1_unsat: dout.v_unsat[0],
            v2_unsat: dout.v_unsat[1],
            ..self.out
        };
        seed.f_hat_rate = Consequents::default();
        let rates = &mut seed.f_hat_rate;
        c.adaptation_rates_tangent(
            s,
            s_dot,
            s_ref,
            &d,
            [&mut rates.f1[..n[0]], &mut rates.f2[..n[1]]],
        )
        .map_err(|e| format!("adaptation failed: {e}"))?;
        Ok(())
    }
}

fmi_export::export_fmu!(AfFmu);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_model_description_matches_the_code() {
        model_description::check_committed(fmu_description()).unwrap();
    }

    #[test]
    fn nominal_gains_follow_the_spec() {
        let fmu = AfFmu::default();
        let g = fmu.gains();
        // R_a / k_m * n * A22(0) with A22(0) = (M + 15.96 m + m_s) R^2 (printed model).
        let p = RobotParams::default();
        let a22 = (p.M + 15.96 * p.m + p.m_s) * p.R * p.R;
        let a33 = p.m_s * p.L * p.L + p.I_Sx;
        assert!((g[0] - 1.6 / 0.26 * 0.26 * a22).abs() < 1e-12, "{g:?}");
        assert!((g[1] - 1.6 / 0.26 * 0.26 * a33).abs() < 1e-12, "{g:?}");
    }

    #[test]
    fn fuzzy_inputs_and_partition_centre_reach_the_law() {
        let log = Logger::silent();
        let run = |fuzzy_inputs: i32, centre: f64| {
            let mut fmu = AfFmu::default();
            fmu.cfg.fuzzy_inputs = fuzzy_inputs;
            fmu.cfg.mf_centre_angle = centre;
            fmu.x.beta = 0.03;
            fmu.x.beta_dot = 0.2;
            fmu.refs.beta_ref = 0.1;
            fmu.initialize(0.0, &log).unwrap();
            for k in 0..50 {
                fmu.do_step(k as f64 * 1e-3, 1e-3, &log).unwrap();
            }
            fmu.out.F1_hat
        };
        let base = run(1, 0.1);
        assert!(base.abs() > 1e-6, "the adaptation moved F1_hat: {base}");
        assert!((run(2, 0.1) - base).abs() > 1e-6 * base.abs());
        assert!((run(1, 0.0) - base).abs() > 1e-6 * base.abs());
    }
}
