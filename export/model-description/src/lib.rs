//! Each FMU declares its variables once, as a list of [`Var`]: name, causality, variability,
//! initial, unit, description, admissible range and how to read and write the value in the
//! model's state. The value reference is the position in that list and the start value is read
//! from the model's default state, so nothing is written twice. From the same list this crate
//! writes modelDescription.xml, the GUID (a hash of the description) and the documentation page;
//! the FMI runtime (`fmi-export`) uses it for the get/set dispatch.
#![forbid(unsafe_code)]

mod access;
mod check;
mod committed;
mod describe;
mod guid;
mod html;
mod kinds;
pub mod metadata;
mod number;
pub mod ssp;
mod structure;
mod terminals;
mod units;
mod variable;
mod xml;
mod xml3;

pub use access::{Access, Scalar};
pub use check::{Check, Min, Why};
pub use committed::{check_committed, committed_path, committed_path_fmi3};
pub use describe::describe_main;
pub use guid::guid_of;
pub use html::documentation_html;
pub use kinds::{Causality, Initial, Value, ValueType, Variability};
pub use number::Num;
pub use structure::{Known, Structure, Unknown};
pub use terminals::terminals_and_icons;
pub use units::{unit_definition, UnitDefinition};
pub use variable::Var;

/// Everything in modelDescription.xml that is not a variable.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// C identifier, also the base name of the shared library in binaries/.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    /// Log categories (name, description) the FMU understands in fmi2SetDebugLogging.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// Longer text for documentation/index.html (HTML fragment).
    pub documentation: &'static str,
}

impl ModelInfo {
    /// A small model's information (tests, probes): `identifier` as model name and identifier,
    /// version "0", a default experiment from 0 to 1 s in steps of 1 ms at tolerance 1e-6, no log
    /// categories, no documentation; change the rest with struct update syntax.
    pub const fn minimal(identifier: &'static str, description: &'static str) -> Self {
        Self {
            model_name: identifier,
            model_identifier: identifier,
            description,
            version: "0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            },
            log_categories: &[],
            documentation: "",
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// A model's complete interface: its information and its variables, in value-reference order.
pub struct Description<S> {
    pub info: ModelInfo,
    pub variables: Vec<Var<S>>,
    /// The state every instance starts from (and returns to on fmi2Reset); start values come from it.
    pub defaults: S,
    pub guid: String,
    /// The ModelStructure, resolved from the declarations.
    pub structure: Structure,
    /// Whether the FMU offers Model Exchange and directional derivatives besides co-simulation.
    pub model_exchange: bool,
    /// How many event indicators the model computes (Model Exchange).
    pub event_indicators: usize,
    /// Their names and descriptions, in order: FMI 3.0 declares each as a variable (after
    /// `time`, `causality="local"`) and lists it as an `<EventIndicator>`.
    pub event_indicator_names: &'static [(&'static str, &'static str)],
}

impl<S> Description<S> {
    /// Checks the declaration (unique names, legal combinations, units known) and computes the GUID.
    pub fn new(info: ModelInfo, variables: Vec<Var<S>>, defaults: S) -> Result<Self, String> {
        for (i, v) in variables.iter().enumerate() {
            v.check_declaration()?;
            if variables[..i].iter().any(|w| w.name == v.name) {
                return Err(format!("variable {} declared twice", v.name));
            }
            for u in [v.unit, v.display_unit].into_iter().flatten() {
                if unit_definition(u).is_none() && !units::is_display_unit(u) {
                    return Err(format!("variable {}: unknown unit {u}", v.name));
                }
            }
        }
        let structure = structure::resolve_structure(&variables)?;
        let mut d = Self {
            info,
            variables,
            defaults,
            guid: String::new(),
            structure,
            model_exchange: false,
            event_indicators: 0,
            event_indicator_names: &[],
        };
        d.guid = guid_of(&xml::render(&d, guid::PLACEHOLDER));
        Ok(d)
    }

    /// The same description offering Model Exchange and directional derivatives, with the event
    /// indicators `indicators` (name, description; its GUID recomputed).
    pub fn with_model_exchange(
        mut self,
        indicators: &'static [(&'static str, &'static str)],
    ) -> Self {
        self.model_exchange = true;
        self.event_indicators = indicators.len();
        self.event_indicator_names = indicators;
        self.guid = guid_of(&xml::render(&self, guid::PLACEHOLDER));
        self
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: u32) -> Option<&Var<S>> {
        self.variables.get(vr as usize)
    }

    /// Value reference of the variable called `name`.
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    /// modelDescription.xml.
    pub fn xml(&self) -> String {
        xml::render(self, &self.guid)
    }

    /// The FMI 3.0 modelDescription.xml of the same declarations.
    pub fn xml_fmi3(&self) -> String {
        xml3::render(self)
    }
}
