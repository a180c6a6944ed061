//! The FMI 2.0 and FMI 3.0 runtime shared by every FMU of the project, Model Exchange and
//! co-simulation of both versions from one binary; it only exports (the importer used by the conformance tests is the separate crate
//! `fmu-loader`), so it builds for any target. A model implements the safe [`CoSimulation`] and
//! [`ModelExchange`] traits and declares its variables once (see `model_description`); the
//! [`export_fmu!`] macro then exports every fmi2 and fmi3 function of the standards under its
//! plain name.
//!
//! Unsafe code in the project lives in three places: this crate (the C types in [`abi`], the
//! pointer checks and panic guards of the exported functions in [`shims`], the logger call), the
//! importer crate `fmu-loader` (dlopen, calls into an FMU, its C logger shim) and the Rust master's
//! `import/cosim-master/src/fmu/` (calls through the `fmi` crate), plus the counting allocators of the tests
//! `export/unicycle-plant/tests/no_allocation.rs` and `import/cosim-master/tests/no_allocation.rs`. The FMU crates write none
//! themselves (their exported functions come from [`export_fmu!`]); the model, declaration and
//! packer crates forbid it.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
pub mod abi3;
mod continuous;
mod engine;
mod export;
mod export3;
mod fmi3_me_shims;
#[doc(hidden)]
pub mod fmi3_shims;
#[doc(hidden)]
pub mod legal;
mod logger;
mod machine;
mod me_shims;
mod registry;
mod roles;
pub mod shims;
mod snapshot;
mod step_shims;
mod tables;
mod value_shims;

pub use engine::Phase;
pub use logger::{Category, Logger};
pub use machine::{Interface, Version};
pub use model_description::{documentation_html, Description, ModelInfo, Num};

use serde::{de::DeserializeOwned, Serialize};

/// The information of one of the project's FMUs: `identifier` as model name and identifier, the
/// project's version (every crate takes the workspace's), the runtime's [`LOG_CATEGORIES`], and a
/// default experiment from 0 to `stop_time` s in steps of 1 ms at tolerance 1e-8.
pub const fn project_info(
    identifier: &'static str,
    description: &'static str,
    stop_time: f64,
    documentation: &'static str,
) -> ModelInfo {
    ModelInfo {
        model_name: identifier,
        model_identifier: identifier,
        description,
        version: env!("CARGO_PKG_VERSION"),
        default_experiment: model_description::DefaultExperiment {
            start_time: 0.0,
            stop_time,
            tolerance: 1e-8,
            step_size: 1e-3,
        },
        log_categories: LOG_CATEGORIES,
        documentation,
    }
}

/// The checked description of one of the project's FMUs: [`project_info`], `variables` and the
/// model's defaults. An invalid declaration is a bug of the model's crate: it panics, naming it.
pub fn project_description<M: Default>(
    identifier: &'static str,
    description: &'static str,
    stop_time: f64,
    documentation: &'static str,
    variables: Vec<model_description::Var<M>>,
) -> Description<M> {
    let info = project_info(identifier, description, stop_time, documentation);
    Description::new(info, variables, M::default())
        .unwrap_or_else(|e| panic!("{identifier}: invalid declaration: {e}"))
}

/// The Model Exchange face of a model and its directional derivatives, over the same declarations
/// (the continuous states and their derivatives are declared variables: the runtime reads and
/// writes them through their accessors). Plain safe Rust, no FMI types.
pub trait ModelExchange: CoSimulation {
    /// Called in fmi2ExitInitializationMode of a Model Exchange instance, after `initialize`:
    /// what co-simulation takes but the declared continuous states cannot hold. `Err` names the
    /// parameter, its value and the rule.
    fn check_model_exchange(&self) -> Result<(), String> {
        Ok(())
    }

    /// The event indicators at `time` (as many as the description declares), after
    /// [`CoSimulation::evaluate`] at the values set; a sign change is an event.
    fn event_indicators(&self, _time: f64, _z: &mut [f64]) {}

    /// At an event or after an integrator step: `Some(why)` when the simulation must stop here
    /// (terminateSimulation), `None` to go on.
    fn must_stop(&self, _time: f64) -> Option<String> {
        None
    }

    /// The directional derivative at `time`, in place: `seed` is a copy of the model whose states
    /// and inputs hold the seed vector (every other one of them 0); the model overwrites its
    /// derivatives and outputs with their derivatives along it (a state output keeps its seed:
    /// ∂x/∂x = I). Exact: differentiated, not finite differences.
    fn tangent(&self, _time: f64, _seed: &mut Self) -> Result<(), String> {
        Err("this model has no directional derivatives".into())
    }
}

/// The log categories every FMU of the project declares (name, description).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: illegal calls, refused values, failed computations (always logged)",
    ),
    (
        "logStatusDiscard",
        "Discarded steps: a fall, a singular system, a non-finite state (always logged)",
    ),
    (
        "logEvents",
        "Initialization and step summaries: initial state, integrator statistics",
    ),
    (
        "logCalls",
        "Every fmi2 function call with its arguments (very verbose; enable explicitly)",
    ),
];

/// How a communication step ended, as far as the model is concerned.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step reached t + h.
    Completed,
    /// The model cannot continue (the robot fell, the system became singular): outputs keep their
    /// last finite values; `reached` is the last time for which they are valid.
    Discarded { reached: f64, reason: String },
}

/// What a model implements to be run as an FMI 2.0 co-simulation slave: plain safe Rust, no FMI
/// types.
pub trait CoSimulation: Clone + Send + Sync + Serialize + DeserializeOwned + 'static {
    /// The variables and model information (built once per loaded library).
    fn description() -> Description<Self>;

    /// Called in fmi2ExitInitializationMode (and to answer getters during initialization):
    /// check the parameters as a whole and compute the initial outputs.
    fn initialize(&mut self, start_time: f64, log: &Logger) -> Result<(), String>;

    /// Advance from `time` to `time + step` with the inputs set before the call.
    fn do_step(&mut self, time: f64, step: f64, log: &Logger) -> Result<StepOutcome, String>;

    /// fmi2SetupExperiment with toleranceDefined: the master's relative tolerance (finite, > 0).
    /// Models without an error-controlled integrator ignore it.
    fn set_tolerance(&mut self, _tolerance: f64) {}

    /// Recompute the values that depend directly on inputs or, in Model Exchange, on the states
    /// and the time (outputs, derivatives) from the values as they are now, at `time`: after a set
    /// between two steps, or fmi2SetTime or fmi2SetContinuousStates, before the next read. Right
    /// after fmi2DoStep they are current already and this is not called. `Err` refuses the read.
    fn evaluate(&mut self, _time: f64) -> Result<(), String> {
        Ok(())
    }

    /// A deserialized state's relations that no single variable's check sees (counters,
    /// caches); `initialized`: its phase lies after initialization mode. `Err` names the field,
    /// its value and the rule.
    fn check_restored(&self, _initialized: bool) -> Result<(), String> {
        Ok(())
    }
}
