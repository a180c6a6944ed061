//! Which fmi2 function may be called in which state: one table, named after the standard's
//! functions (the idea of Reference-FMUs' `MASK_fmi2...`), checked once on entry by every shim
//! (`shims::guarded`). The states are those of the co-simulation (FMI 2.0.4, section 4.2.4) and
//! Model Exchange (section 3.2.3) state machines; `StepFailed` is "after fmi2Discard", `Error`
//! "after fmi2Error". A function of one interface is refused in an instance of the other.
#![allow(non_upper_case_globals)]

use crate::engine::Phase::{self, *};
use crate::machine::Interface;

/// An fmi2 function, the states it is legal in and, for the functions of one interface only,
/// that interface.
pub struct Function {
    pub name: &'static str,
    allowed: u16,
    only: Option<Interface>,
}

const fn mask(phases: &[Phase]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < phases.len() {
        m |= 1 << phases[i] as u8;
        i += 1;
    }
    m
}

impl Function {
    const fn new(name: &'static str, phases: &[Phase]) -> Self {
        Self {
            name,
            allowed: mask(phases),
            only: None,
        }
    }

    /// A function of Model Exchange only.
    const fn me(name: &'static str, phases: &[Phase]) -> Self {
        Self {
            only: Some(Interface::ModelExchange),
            ..Self::new(name, phases)
        }
    }

    /// A function of co-simulation only.
    const fn cs(name: &'static str, phases: &[Phase]) -> Self {
        Self {
            only: Some(Interface::CoSimulation),
            ..Self::new(name, phases)
        }
    }

    pub(crate) fn allows(&self, phase: Phase) -> bool {
        self.allowed & (1 << phase as u8) != 0
    }

    /// Whether an instance of `interface` may call it at all.
    pub(crate) fn belongs_to(&self, interface: Interface) -> bool {
        self.only.is_none_or(|i| i == interface)
    }

    /// The message for a call from an instance of the other interface.
    pub(crate) fn wrong_interface(&self, interface: Interface) -> String {
        format!(
            "{} is a function of {:?} only; this instance was instantiated for {interface:?}",
            self.name,
            self.only.unwrap_or(interface)
        )
    }

    /// The message for a call in a state the table does not allow.
    pub(crate) fn refusal(&self, phase: Phase) -> String {
        let allowed: Vec<Phase> = Phase::ALL.into_iter().filter(|&p| self.allows(p)).collect();
        format!(
            "{} is not allowed in state {phase:?} (allowed in: {allowed:?})",
            self.name
        )
    }
}

// tests/conformance/src/phase.rs holds its own copy of these rules, written from the standard:
// an independent oracle of this table, kept apart on purpose.
const ANY: &[Phase] = &Phase::ALL;
/// Where values can be read: outputs exist from initialization mode on.
const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
/// Real values; which variables each state admits is the variable's own rule (engine.rs).
const SETTABLE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
/// Integer, Boolean and String values change only at events (not in ContinuousTimeMode).
const SETTABLE_DISCRETE: &[Phase] = &[Instantiated, InitializationMode, StepComplete, EventMode];
/// fmi2Get*Status: about the last fmi2DoStep.
const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
/// Where the importer may read derivatives (and, after an error, for debugging, as the values).
const CONTINUOUS: &[Phase] = &[EventMode, ContinuousTimeMode, Terminated, Error];
/// The states and event indicators exist from initialization mode on.
const STATES: &[Phase] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];

pub const fmi2SetDebugLogging: Function = Function::new("fmi2SetDebugLogging", ANY);
pub const fmi2FreeInstance: Function = Function::new("fmi2FreeInstance", ANY);
pub const fmi2SetupExperiment: Function = Function::new("fmi2SetupExperiment", &[Instantiated]);
pub const fmi2EnterInitializationMode: Function =
    Function::new("fmi2EnterInitializationMode", &[Instantiated]);
pub const fmi2ExitInitializationMode: Function =
    Function::new("fmi2ExitInitializationMode", &[InitializationMode]);
pub const fmi2Terminate: Function = Function::new(
    "fmi2Terminate",
    &[StepComplete, StepFailed, EventMode, ContinuousTimeMode],
);
pub const fmi2Reset: Function = Function::new("fmi2Reset", ANY);
pub const fmi2GetReal: Function = Function::new("fmi2GetReal", READABLE);
pub const fmi2GetInteger: Function = Function::new("fmi2GetInteger", READABLE);
pub const fmi2GetBoolean: Function = Function::new("fmi2GetBoolean", READABLE);
pub const fmi2GetString: Function = Function::new("fmi2GetString", READABLE);
pub const fmi2SetReal: Function = Function::new("fmi2SetReal", SETTABLE);
pub const fmi2SetInteger: Function = Function::new("fmi2SetInteger", SETTABLE_DISCRETE);
pub const fmi2SetBoolean: Function = Function::new("fmi2SetBoolean", SETTABLE_DISCRETE);
pub const fmi2SetString: Function = Function::new("fmi2SetString", SETTABLE_DISCRETE);
pub const fmi2GetFMUstate: Function = Function::new("fmi2GetFMUstate", ANY);
pub const fmi2SetFMUstate: Function = Function::new("fmi2SetFMUstate", ANY);
pub const fmi2FreeFMUstate: Function = Function::new("fmi2FreeFMUstate", ANY);
pub const fmi2SerializedFMUstateSize: Function = Function::new("fmi2SerializedFMUstateSize", ANY);
pub const fmi2SerializeFMUstate: Function = Function::new("fmi2SerializeFMUstate", ANY);
pub const fmi2DeSerializeFMUstate: Function = Function::new("fmi2DeSerializeFMUstate", ANY);
pub const fmi2GetDirectionalDerivative: Function = Function::new(
    "fmi2GetDirectionalDerivative",
    &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ],
);
// Model Exchange.
pub const fmi2EnterEventMode: Function =
    Function::me("fmi2EnterEventMode", &[EventMode, ContinuousTimeMode]);
pub const fmi2NewDiscreteStates: Function = Function::me("fmi2NewDiscreteStates", &[EventMode]);
pub const fmi2EnterContinuousTimeMode: Function =
    Function::me("fmi2EnterContinuousTimeMode", &[EventMode]);
pub const fmi2CompletedIntegratorStep: Function =
    Function::me("fmi2CompletedIntegratorStep", &[ContinuousTimeMode]);
pub const fmi2SetTime: Function = Function::me("fmi2SetTime", &[EventMode, ContinuousTimeMode]);
pub const fmi2SetContinuousStates: Function =
    Function::me("fmi2SetContinuousStates", &[ContinuousTimeMode]);
pub const fmi2GetEventIndicators: Function = Function::me("fmi2GetEventIndicators", STATES);
pub const fmi2GetContinuousStates: Function = Function::me("fmi2GetContinuousStates", STATES);
pub const fmi2GetDerivatives: Function = Function::me("fmi2GetDerivatives", CONTINUOUS);
pub const fmi2GetNominalsOfContinuousStates: Function = Function::me(
    "fmi2GetNominalsOfContinuousStates",
    &[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ],
);
// Co-simulation. The unsupported ones answer fmi2Error in every state, saying why.
pub const fmi2SetRealInputDerivatives: Function = Function::cs("fmi2SetRealInputDerivatives", ANY);
pub const fmi2GetRealOutputDerivatives: Function =
    Function::cs("fmi2GetRealOutputDerivatives", ANY);
pub const fmi2DoStep: Function = Function::cs("fmi2DoStep", &[StepComplete]);
pub const fmi2CancelStep: Function = Function::cs("fmi2CancelStep", ANY);
pub const fmi2GetStatus: Function = Function::cs("fmi2GetStatus", STATUS);
pub const fmi2GetRealStatus: Function = Function::cs("fmi2GetRealStatus", STATUS);
pub const fmi2GetIntegerStatus: Function = Function::cs("fmi2GetIntegerStatus", STATUS);
pub const fmi2GetBooleanStatus: Function = Function::cs("fmi2GetBooleanStatus", STATUS);
pub const fmi2GetStringStatus: Function = Function::cs("fmi2GetStringStatus", STATUS);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_follows_the_standard_for_the_step_functions() {
        assert!(fmi2DoStep.allows(StepComplete));
        for p in [
            Instantiated,
            InitializationMode,
            StepFailed,
            Terminated,
            Error,
        ] {
            assert!(!fmi2DoStep.allows(p), "{p:?}");
        }
        assert!(fmi2Reset.allows(Error) && fmi2Reset.allows(Instantiated));
        assert!(!fmi2GetReal.allows(Instantiated) && fmi2GetReal.allows(Error));
        assert_eq!(
            fmi2Terminate.refusal(Instantiated),
            "fmi2Terminate is not allowed in state Instantiated (allowed in: [StepComplete, StepFailed, EventMode, ContinuousTimeMode])"
        );
    }
}
