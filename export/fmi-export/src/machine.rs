//! What an instance is, apart from its description and logger: the state machine's states and
//! the data an FMU state captures. Its own module so that the engine and the FMU-state code both
//! build on it without importing each other.

use serde::{Deserialize, Serialize};

/// `Phase` and `Phase::ALL` from one list of the states.
macro_rules! phases {
    ($($(#[$doc:meta])* $name:ident,)*) => {
        /// The states of the FMI 2.0 state machines of co-simulation (spec 2.0.4, section 4.2.4)
        /// and Model Exchange (section 3.2.3): the first four phases and `Terminated` and
        /// `Error` are shared; a co-simulation instance steps in `StepComplete` (and stops in
        /// `StepFailed`), a Model Exchange instance alternates `EventMode` and
        /// `ContinuousTimeMode`. New phases go last: their number is part of a serialized state.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
        pub enum Phase {
            $($(#[$doc])* $name,)*
        }

        impl Phase {
            pub const ALL: [Phase; [$(stringify!($name)),*].len()] = [$(Phase::$name),*];
        }
    };
}

// The conformance fuzzer models these phases on its own (tests/conformance/src/phase.rs, written
// from the standard): an independent oracle of this list, kept apart on purpose (derived from it,
// the fuzzer would agree with any mistake here).
phases! {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// After fmi2Discard: the model cannot go on; outputs, status and FMU state remain readable.
    StepFailed,
    Terminated,
    /// After a computation returned fmi2Error: only reset, free, restore a state, or read.
    Error,
    /// Model Exchange: after initialization and at events (fmi2EnterEventMode).
    EventMode,
    /// Model Exchange: while the importer integrates the states.
    ContinuousTimeMode,
}

/// The interface an instance was instantiated for (fmi2Instantiate's fmuType).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    /// Whether an instance of this interface can be in `phase`.
    pub(crate) fn reaches(self, phase: Phase) -> bool {
        match phase {
            Phase::StepComplete | Phase::StepFailed => self == Interface::CoSimulation,
            Phase::EventMode | Phase::ContinuousTimeMode => self == Interface::ModelExchange,
            _ => true,
        }
    }
}

/// The version of the standard an instance was instantiated through (fmi2Instantiate or one of
/// the fmi3Instantiate functions): it calls that version's functions only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

impl Version {
    /// The standard's name of `phase` in this version (FMI 3.0 calls co-simulation's
    /// StepComplete "Step Mode"; StepFailed is Step Mode after fmi3Discard or an early return at
    /// the fall).
    pub fn phase_name(self, phase: Phase) -> &'static str {
        match (self, phase) {
            (Version::Fmi3, StepComplete) => "StepMode",
            (Version::Fmi3, StepFailed) => "StepDiscarded",
            (_, p) => p.name(),
        }
    }
}

impl Phase {
    fn name(self) -> &'static str {
        match self {
            Instantiated => "Instantiated",
            InitializationMode => "InitializationMode",
            StepComplete => "StepComplete",
            StepFailed => "StepFailed",
            Terminated => "Terminated",
            Error => "Error",
            EventMode => "EventMode",
            ContinuousTimeMode => "ContinuousTimeMode",
        }
    }
}

/// What an FMU state captures: everything that determines future outputs.
#[derive(Clone, Serialize, Deserialize)]
pub(crate) struct Core<M> {
    pub phase: Phase,
    pub model: M,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// During initialization: whether the outputs reflect the values set so far.
    pub outputs_current: bool,
}

impl<M: Clone> Core<M> {
    pub(crate) fn fresh(defaults: &M) -> Self {
        Self {
            phase: Instantiated,
            model: defaults.clone(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
            outputs_current: false,
        }
    }
}

use Phase::*;

/// What an fmi2FMUstate points to. Only the instance that made it reads it (it is found by
/// address in the instance's table of states).
pub(crate) struct StateBox<M> {
    pub core: Core<M>,
}
