//! SSP 1.0 system files (SystemStructure.ssd and parameter sets .ssv) written from the FMUs' own
//! declarations: each component's connectors are its declared inputs and outputs with their
//! types and units, the connections join every input to the output of the same name, and a
//! parameter set may only name declared parameters (values checked by the variable's own rule).
//! Zipping them together with the FMUs into a .ssp is the packer's job (tools/fmu-pack/src/ssp.rs).

mod experiments;
mod write;

use serde::{Deserialize, Serialize};

use crate::{Causality, Check, Description, Value, ValueType};

pub use experiments::{paper_experiments, DATA, TIMING};
pub use write::{ssd, ssv, ssv_system_names};

/// One FMU variable as a system file sees it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Port {
    pub name: &'static str,
    pub causality: Causality,
    pub value_type: ValueType,
    #[serde(borrow)]
    pub unit: Option<&'static str>,
    pub start: Option<Value>,
    /// The variable's own admissibility rule (the one fmi2Set* applies).
    pub check: Check,
}

/// The FMU behind a component: its modelIdentifier and variables. The FMU crate's describe
/// program prints it as JSON ([`Interface::to_json`]), so the packer reads the declarations
/// without linking the FMU crates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Interface {
    pub model_identifier: &'static str,
    pub ports: Vec<Port>,
}

impl<S> Description<S> {
    /// This FMU's interface for system files (every variable, in value-reference order).
    pub fn interface(&self) -> Interface {
        let ports = self
            .variables
            .iter()
            .map(|v| Port {
                name: v.name,
                causality: v.causality,
                value_type: v.value_type(),
                unit: v.unit,
                start: v.has_start().then(|| v.get(&self.defaults)),
                check: v.check,
            })
            .collect();
        Interface {
            model_identifier: self.info.model_identifier,
            ports,
        }
    }
}

impl Interface {
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("an interface always serializes")
    }

    /// The interface [`Interface::to_json`] wrote. The names borrow from `json`, which must
    /// therefore live as long as the program (a packer leaks the few kB it read).
    pub fn from_json(json: &'static str) -> Result<Self, String> {
        serde_json::from_str(json).map_err(|e| format!("interface JSON: {e}"))
    }

    pub fn port(&self, name: &str) -> Option<&Port> {
        self.ports.iter().find(|p| p.name == name)
    }

    /// Inputs and outputs: the connectors of a component (parameters go into parameter sets).
    pub fn connectors(&self) -> impl Iterator<Item = &Port> {
        self.ports
            .iter()
            .filter(|p| matches!(p.causality, Causality::Input | Causality::Output))
    }
}

/// One FMU in a system, under an instance name.
pub struct Component {
    pub name: &'static str,
    pub interface: Interface,
}

impl Component {
    /// Where the FMU lies inside the .ssp.
    pub fn source(&self) -> String {
        format!("resources/{}.fmu", self.interface.model_identifier)
    }
}

/// Values for one component's parameters, stored as .ssv under `parameters/<name>.ssv`.
pub struct ParameterSet {
    pub name: &'static str,
    pub component: &'static str,
    pub values: Vec<(&'static str, Value)>,
}

/// An output connected to an input of another component.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: &'static str,
    pub start_connector: &'static str,
    pub end_element: &'static str,
    pub end_connector: &'static str,
}

/// A whole system: what an .ssd file describes.
pub struct System {
    pub name: &'static str,
    pub description: String,
    pub components: Vec<Component>,
    /// In binding order: a component's first set is the one libcosim applies by default.
    pub parameter_sets: Vec<ParameterSet>,
    pub start_time: f64,
    pub stop_time: f64,
    /// The fixed communication step (the OSP annotation libcosim needs).
    pub step_size: f64,
}

impl System {
    /// The name inside the .ssd (of the SystemStructureDescription and of its System): an
    /// identifier, `exp5_1_printed` for the file 5-1-printed.ssp, because OMSimulator takes it
    /// for its model name and refuses one that is not (`"5-1-printed" is not a valid ident`).
    pub fn identifier(&self) -> String {
        let mut id = String::from("exp");
        id.extend(
            self.name
                .chars()
                .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }),
        );
        id
    }

    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Every input connected to the output of the same name of another component (type and unit
    /// must agree; an input no other component provides stays unconnected).
    pub fn connections(&self) -> Result<Vec<Connection>, String> {
        let mut out = Vec::new();
        for end in &self.components {
            for input in end.interface.connectors() {
                if input.causality != Causality::Input {
                    continue;
                }
                let sources: Vec<(&Component, &Port)> = self
                    .components
                    .iter()
                    .filter(|c| c.name != end.name)
                    .filter_map(|c| {
                        c.interface
                            .port(input.name)
                            .filter(|p| p.causality == Causality::Output)
                            .map(|p| (c, p))
                    })
                    .collect();
                let (start, output) = match sources.as_slice() {
                    [] => continue,
                    [one] => *one,
                    _ => {
                        return Err(format!(
                            "{}.{}: more than one component outputs {}",
                            end.name, input.name, input.name
                        ))
                    }
                };
                if (output.value_type, output.unit) != (input.value_type, input.unit) {
                    return Err(format!(
                        "{}.{} -> {}.{}: type or unit differ ({:?} {:?} vs {:?} {:?})",
                        start.name,
                        output.name,
                        end.name,
                        input.name,
                        output.value_type,
                        output.unit,
                        input.value_type,
                        input.unit
                    ));
                }
                out.push(Connection {
                    start_element: start.name,
                    start_connector: output.name,
                    end_element: end.name,
                    end_connector: input.name,
                });
            }
        }
        Ok(out)
    }

    /// Checks every parameter-set entry against its component's declarations: a parameter (SSP
    /// tools such as libcosim apply sets only to parameters and inputs), of the declared type,
    /// with a value its own rule admits.
    pub fn check(&self) -> Result<(), String> {
        for set in &self.parameter_sets {
            let c = self.component(set.component).ok_or_else(|| {
                format!("parameter set {}: no component {}", set.name, set.component)
            })?;
            for (name, value) in &set.values {
                let where_ = format!("parameter set {}, {}.{name}", set.name, c.name);
                let port = c.interface.port(name).ok_or_else(|| {
                    format!(
                        "{where_}: not a variable of {}",
                        c.interface.model_identifier
                    )
                })?;
                if port.causality != Causality::Parameter {
                    return Err(format!("{where_}: a {:?}, not a parameter", port.causality));
                }
                port.check
                    .validate(name, *value)
                    .map_err(|e| format!("{where_}: {e}"))?;
            }
        }
        self.connections().map(|_| ())
    }

    /// Every file of the system but the FMUs: (path inside the .ssp, text).
    pub fn files(&self) -> Result<Vec<(String, String)>, String> {
        self.check()?;
        let mut files = vec![("SystemStructure.ssd".to_string(), ssd(self)?)];
        for set in &self.parameter_sets {
            files.push((format!("parameters/{}.ssv", set.name), ssv(self, set)));
        }
        files.push((
            "parameters/fmpy.ssv".to_string(),
            ssv_system_names(self, "fmpy"),
        ));
        Ok(files)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The packer gets every interface through the describe program's JSON: start values and
    /// bounds must come back as the same f64, to the bit.
    #[test]
    fn interface_json_gives_back_the_same_bits() {
        let mut bits = 0x2545_f491_4f6c_dd1d_u64;
        let mut values = vec![
            0.1 + 0.2,
            2.225_073_858_507_201_4e-308,
            5e-324,
            f64::MAX,
            -0.0,
        ];
        while values.len() < 20_000 {
            bits = bits.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            let x = f64::from_bits(bits);
            if x.is_finite() {
                values.push(x);
            }
        }
        let names: Vec<&'static str> = (0..values.len())
            .map(|k| &*format!("p{k}").leak())
            .collect();
        let ports = values
            .iter()
            .zip(&names)
            .map(|(&x, &name)| Port {
                name,
                causality: Causality::Parameter,
                value_type: ValueType::Real,
                unit: Some("V.s2/rad"),
                start: Some(Value::Real(x)),
                check: Check::range(x, x.abs()),
            })
            .collect();
        let sent = Interface {
            model_identifier: "M",
            ports,
        };
        let back = Interface::from_json(sent.to_json().leak()).unwrap();
        assert_eq!(back.model_identifier, "M");
        assert_eq!(back.ports.len(), sent.ports.len());
        for (p, q) in sent.ports.iter().zip(&back.ports) {
            let (Some(Value::Real(a)), Some(Value::Real(b))) = (p.start, q.start) else {
                panic!("{}: start {:?} came back as {:?}", p.name, p.start, q.start);
            };
            let (Some((lo, _)), Some((lo2, _))) =
                (p.check.real_interval(), q.check.real_interval())
            else {
                panic!("{}: check {:?} came back as {:?}", p.name, p.check, q.check);
            };
            assert_eq!(
                (a.to_bits(), lo.to_bits()),
                (b.to_bits(), lo2.to_bits()),
                "{}: {a:e} came back as {b:e}",
                p.name
            );
            assert_eq!((q.name, q.unit, q.causality), (p.name, p.unit, p.causality));
        }
    }
}
