//! The paper's experiments 5-1 and 5-2 on both models as SSP systems, from the one definition
//! of the experiments, `experiments/paper.json` at the repository root (compiled in). Each
//! value there takes the type its FMU declares; the initial lean (degrees) becomes the plant's
//! `beta_0` and `xi_0` parameters (libcosim sets only parameters), converted with
//! `f64::to_radians`, the same bits as Python's `math.radians`.

use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use super::{Component, Interface, ParameterSet, System};
use crate::{Value, ValueType};

/// The experiments' data, as compiled in.
pub const DATA: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../experiments/paper.json"
));
const DATA_FILE: &str = "experiments/paper.json";

const PLANT: &str = "Plant";
const CONTROLLER: &str = "Controller";

/// The one-step delay every SSP runner here has, said where the files are.
pub const TIMING: &str = "Jacobi co-simulation (libcosim, fmpy.ssp): every connection has one communication step of delay, so the controller's torque or voltage applied over [t_k, t_k+1] is its law at the state of t_k-1 (at t_0: at the initial state, where the runner passes initial values on in initialization as libcosim does). fmpy.ssp instead starts every connector at 0.0: its first step applies zero torque or voltage and its second the law at the zero state. Pass parameters/fmpy.ssv as fmpy's parameter_set: fmpy ignores the bindings of the .ssd.";

/// A JSON object as (name, number) pairs in the file's order (the order of the .ssv entries).
#[derive(Debug, Default)]
struct Ordered(Vec<(&'static str, serde_json::Number)>);

impl<'de: 'static> Deserialize<'de> for Ordered {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de: 'static> Visitor<'de> for V {
            type Value = Ordered;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an object of numbers")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Ordered, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = map.next_entry::<&'static str, serde_json::Number>()? {
                    out.push((k, v));
                }
                Ok(Ordered(out))
            }
        }
        d.deserialize_map(V)
    }
}

#[derive(Debug, Deserialize)]
struct ModelDef {
    name: &'static str,
    equations: i32,
    text: &'static str,
}

#[derive(Debug, Deserialize)]
struct ExperimentDef {
    name: &'static str,
    description: String,
    controller: &'static str,
    stop: f64,
    initial_lean_deg: f64,
    plant: Ordered,
    gains: Ordered,
}

#[derive(Debug, Deserialize)]
struct Data {
    plant: &'static str,
    step: f64,
    models: Vec<ModelDef>,
    experiments: Vec<ExperimentDef>,
}

fn data() -> Result<Data, String> {
    serde_json::from_str(DATA).map_err(|e| format!("{DATA_FILE}: {e}"))
}

/// `entries` typed as `interface` declares each name (an Integer must be a whole number).
fn typed(
    interface: &Interface,
    what: &str,
    entries: &Ordered,
) -> Result<Vec<(&'static str, Value)>, String> {
    entries
        .0
        .iter()
        .map(|(name, number)| {
            let at = format!("{DATA_FILE}: {what}.{name} = {number}");
            let port = interface
                .port(name)
                .ok_or_else(|| format!("{at}: not a variable of {}", interface.model_identifier))?;
            let value = match port.value_type {
                ValueType::Real => number.as_f64().map(Value::Real),
                ValueType::Integer => number
                    .as_i64()
                    .and_then(|i| i32::try_from(i).ok())
                    .map(Value::Integer),
                ValueType::Boolean => None,
            };
            value
                .map(|v| (*name, v))
                .ok_or_else(|| format!("{at}: not a {:?} value", port.value_type))
        })
        .collect()
}

/// One experiment on one model (its `equations`: 1 as printed, 2 consistent).
fn system(
    d: &Data,
    e: &ExperimentDef,
    m: &ModelDef,
    interface: &dyn Fn(&str) -> Result<Interface, String>,
) -> Result<System, String> {
    let (plant, controller) = (interface(d.plant)?, interface(e.controller)?);
    let mut plant_set = vec![("equations", Value::Integer(m.equations))];
    plant_set.extend(typed(&plant, &format!("{}.plant", e.name), &e.plant)?);
    let lean = Value::Real(e.initial_lean_deg.to_radians());
    plant_set.extend([("beta_0", lean), ("xi_0", lean)]);
    let mut controller_set = typed(&controller, &format!("{}.gains", e.name), &e.gains)?;
    controller_set.push(("equations", Value::Integer(m.equations)));
    Ok(System {
        name: format!("{}-{}", e.name, m.name).leak(),
        description: format!("{}, model {}. {TIMING}", e.description, m.text),
        components: vec![
            Component {
                name: PLANT,
                interface: plant,
            },
            Component {
                name: CONTROLLER,
                interface: controller,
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
        stop_time: e.stop,
        step_size: d.step,
    })
}

/// Every experiment on every model of the data (models outer), each FMU's interface from
/// `interface(modelIdentifier)`.
pub fn paper_experiments(
    interface: &dyn Fn(&str) -> Result<Interface, String>,
) -> Result<Vec<System>, String> {
    let d = data()?;
    let mut out = Vec::new();
    for m in &d.models {
        for e in &d.experiments {
            out.push(system(&d, e, m, interface)?);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_parses_in_file_order() {
        let d = data().unwrap();
        let names: Vec<_> = d.experiments.iter().map(|e| e.name).collect();
        assert_eq!(names, ["5-1", "5-2"]);
        let gains: Vec<_> = d.experiments[0].gains.0.iter().map(|g| g.0).collect();
        assert_eq!(gains, ["kp1", "kd1", "kp2", "kd2"]);
        // Parsed to the bit (serde_json's float_roundtrip): the disturbance frequency is pi.
        let omega = d.experiments[1].plant.0.iter().find(|p| p.0 == "d_omega");
        assert_eq!(omega.unwrap().1.as_f64(), Some(std::f64::consts::PI));
    }
}
