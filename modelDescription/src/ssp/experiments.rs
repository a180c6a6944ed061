//! The paper's experiments 5-1 and 5-2 on both models as SSP systems. Gains come from the
//! controllers' declared start values (the paper's); the set-up and the initial lean are the
//! experiments' own numbers (section 5 of the paper, as in scripts/experiment.py).

use super::{Component, Interface, ParameterSet, System};
use crate::Value;

/// Makes the interface of each FMU (one call per system that uses it).
pub struct Fmus<'a> {
    pub plant: &'a dyn Fn() -> Interface,
    pub feedback_linearization: &'a dyn Fn() -> Interface,
    pub adaptive_fuzzy: &'a dyn Fn() -> Interface,
}

const PLANT: &str = "Plant";
const CONTROLLER: &str = "Controller";

/// The one-step delay every SSP runner here has, said where the files are.
pub const TIMING: &str = "Jacobi co-simulation (libcosim, fmpy.ssp): every connection has one communication step of delay, so the controller's torque or voltage applied over [t_k, t_k+1] is its law at the state of t_k-1 (at t_0: at the initial state, where the runner passes initial values on in initialization as libcosim does). fmpy.ssp instead starts every connector at 0.0: its first step applies zero torque or voltage and its second the law at the zero state. Pass parameters/fmpy.ssv as fmpy's parameter_set: fmpy ignores the bindings of the .ssd.";

fn starts(interface: &Interface, names: &[&'static str]) -> Vec<(&'static str, Value)> {
    names
        .iter()
        .map(|n| {
            let start = interface.port(n).and_then(|p| p.start);
            (
                *n,
                start.unwrap_or_else(|| panic!("{n} has no start value")),
            )
        })
        .collect()
}

/// One experiment before the model is chosen.
struct Experiment {
    what: &'static str,
    controller: Interface,
    /// The plant's set-up and initial lean.
    plant_values: Vec<(&'static str, Value)>,
    /// The controller parameters whose declared start values are the paper's.
    gains: &'static [&'static str],
    stop_time: f64,
}

/// `model` = 1 (as printed) or 2 (consistent).
fn system(name: &'static str, model: i32, plant: Interface, e: Experiment) -> System {
    let mut plant_set = vec![("model", Value::Integer(model))];
    plant_set.extend(e.plant_values);
    let mut controller_set = starts(&e.controller, e.gains);
    controller_set.push(("model", Value::Integer(model)));
    let model_name = if model == 2 {
        "consistent"
    } else {
        "as printed"
    };
    System {
        name,
        description: format!("{}, model {model_name}. {TIMING}", e.what),
        components: vec![
            Component {
                name: PLANT,
                interface: plant,
            },
            Component {
                name: CONTROLLER,
                interface: e.controller,
            },
        ],
        parameter_sets: vec![
            ParameterSet {
                name: "initial-lean",
                component: PLANT,
                values: plant_set,
            },
            ParameterSet {
                name: "paper-gains",
                component: CONTROLLER,
                values: controller_set,
            },
        ],
        start_time: 0.0,
        stop_time: e.stop_time,
        step_size: 1e-3,
    }
}

/// 5-1 and 5-2, each on the printed (model 1) and the consistent (model 2) equations.
pub fn paper_experiments(f: &Fmus) -> Vec<System> {
    let lean = |deg: f64| {
        let r = Value::Real(deg.to_radians());
        [("beta_0", r), ("xi_0", r)]
    };
    let mut out = Vec::new();
    for model in [1, 2] {
        let mut fl_plant = vec![("actuation", Value::Integer(1))];
        fl_plant.extend(lean(22.5));
        let mut af_plant = vec![
            ("actuation", Value::Integer(2)),
            ("d_amplitude", Value::Real(10.0)),
            ("d_omega", Value::Real(std::f64::consts::PI)),
        ];
        af_plant.extend(lean(11.0));
        // (name with the printed equations, with the consistent ones, the experiment)
        let experiments = [
            ("5-1-printed", "5-1-consistent", Experiment {
                what: "Experiment 5-1: feedback linearization, torque strategy, initial lean 22.5 deg",
                controller: (f.feedback_linearization)(),
                plant_values: fl_plant,
                gains: &["kp1", "kd1", "kp2", "kd2"],
                stop_time: 5.0,
            }),
            ("5-2-printed", "5-2-consistent", Experiment {
                what: "Experiment 5-2: adaptive fuzzy control, voltage strategy, initial lean 11 deg, disturbance 10 sin(pi t) V",
                controller: (f.adaptive_fuzzy)(),
                plant_values: af_plant,
                gains: &["kp1", "kd1", "kp2", "kd2", "gamma1", "gamma2", "Q11", "Q12", "Q22", "v_max"],
                stop_time: 10.0,
            }),
        ];
        for (printed, consistent, e) in experiments {
            let name = if model == 2 { consistent } else { printed };
            out.push(system(name, model, (f.plant)(), e));
        }
    }
    out
}
