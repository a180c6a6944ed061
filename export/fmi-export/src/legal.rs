//! Which fmi2 function may be called in which state: one table, named after the standard's
//! functions (the idea of Reference-FMUs' `MASK_fmi2...`), checked once on entry by every shim
//! (`shims::guarded`). The states are those of the co-simulation state machine (FMI 2.0.4,
//! section 4.2.4); `StepFailed` is "after fmi2Discard", `Error` "after fmi2Error".
#![allow(non_upper_case_globals)]

use crate::engine::Phase::{self, *};

/// An fmi2 function and the states it is legal in.
pub struct Function {
    pub name: &'static str,
    allowed: u8,
}

const fn mask(phases: &[Phase]) -> u8 {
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
        }
    }

    pub(crate) fn allows(&self, phase: Phase) -> bool {
        self.allowed & (1 << phase as u8) != 0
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
];
const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
/// fmi2Get*Status: about the last fmi2DoStep.
const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];

pub const fmi2SetDebugLogging: Function = Function::new("fmi2SetDebugLogging", ANY);
pub const fmi2FreeInstance: Function = Function::new("fmi2FreeInstance", ANY);
pub const fmi2SetupExperiment: Function = Function::new("fmi2SetupExperiment", &[Instantiated]);
pub const fmi2EnterInitializationMode: Function =
    Function::new("fmi2EnterInitializationMode", &[Instantiated]);
pub const fmi2ExitInitializationMode: Function =
    Function::new("fmi2ExitInitializationMode", &[InitializationMode]);
pub const fmi2Terminate: Function = Function::new("fmi2Terminate", &[StepComplete, StepFailed]);
pub const fmi2Reset: Function = Function::new("fmi2Reset", ANY);
pub const fmi2GetReal: Function = Function::new("fmi2GetReal", READABLE);
pub const fmi2GetInteger: Function = Function::new("fmi2GetInteger", READABLE);
pub const fmi2GetBoolean: Function = Function::new("fmi2GetBoolean", READABLE);
pub const fmi2GetString: Function = Function::new("fmi2GetString", READABLE);
pub const fmi2SetReal: Function = Function::new("fmi2SetReal", SETTABLE);
pub const fmi2SetInteger: Function = Function::new("fmi2SetInteger", SETTABLE);
pub const fmi2SetBoolean: Function = Function::new("fmi2SetBoolean", SETTABLE);
pub const fmi2SetString: Function = Function::new("fmi2SetString", SETTABLE);
pub const fmi2GetFMUstate: Function = Function::new("fmi2GetFMUstate", ANY);
pub const fmi2SetFMUstate: Function = Function::new("fmi2SetFMUstate", ANY);
pub const fmi2FreeFMUstate: Function = Function::new("fmi2FreeFMUstate", ANY);
pub const fmi2SerializedFMUstateSize: Function = Function::new("fmi2SerializedFMUstateSize", ANY);
pub const fmi2SerializeFMUstate: Function = Function::new("fmi2SerializeFMUstate", ANY);
pub const fmi2DeSerializeFMUstate: Function = Function::new("fmi2DeSerializeFMUstate", ANY);
/// The unsupported functions answer fmi2Error in every state, saying why.
pub const fmi2GetDirectionalDerivative: Function =
    Function::new("fmi2GetDirectionalDerivative", ANY);
pub const fmi2SetRealInputDerivatives: Function = Function::new("fmi2SetRealInputDerivatives", ANY);
pub const fmi2GetRealOutputDerivatives: Function =
    Function::new("fmi2GetRealOutputDerivatives", ANY);
pub const fmi2DoStep: Function = Function::new("fmi2DoStep", &[StepComplete]);
pub const fmi2CancelStep: Function = Function::new("fmi2CancelStep", ANY);
pub const fmi2GetStatus: Function = Function::new("fmi2GetStatus", STATUS);
pub const fmi2GetRealStatus: Function = Function::new("fmi2GetRealStatus", STATUS);
pub const fmi2GetIntegerStatus: Function = Function::new("fmi2GetIntegerStatus", STATUS);
pub const fmi2GetBooleanStatus: Function = Function::new("fmi2GetBooleanStatus", STATUS);
pub const fmi2GetStringStatus: Function = Function::new("fmi2GetStringStatus", STATUS);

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
            "fmi2Terminate is not allowed in state Instantiated (allowed in: [StepComplete, StepFailed])"
        );
    }
}
