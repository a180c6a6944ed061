//! Which fmi2 and fmi3 function may be called in which state: one table, named after the
//! standard's functions (the idea of Reference-FMUs' `MASK_fmi2...`), checked once on entry by
//! every shim (`shims::guarded`). The states are those of the co-simulation (FMI 2.0.4, section
//! 4.2.4) and Model Exchange (section 3.2.3) state machines, which FMI 3.0 keeps (its Step Mode
//! is `StepComplete`); `StepFailed` is "after fmi2Discard" (FMI 3.0: after fmi3Discard or an
//! early return at the fall), `Error` "after fmi2Error". A function of one interface is refused
//! in an instance of the other, a function of one version in an instance of the other.
#![allow(non_upper_case_globals)]

use crate::machine::Phase::{self, *};
use crate::machine::{Interface, Version};

/// An fmi2 or fmi3 function, the states it is legal in and, for the functions of one interface
/// only, that interface. Its version is its name's.
pub struct Function {
    pub name: &'static str,
    allowed: u16,
    only: Option<Interface>,
    pub(crate) version: Version,
}

const fn version_of(name: &str) -> Version {
    match name.as_bytes()[3] {
        b'2' => Version::Fmi2,
        b'3' => Version::Fmi3,
        _ => panic!("a function name starts with fmi2 or fmi3"),
    }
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
            version: version_of(name),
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

    /// Whether an instance of `version` in `phase` may call it (the interface apart).
    #[inline(always)]
    pub(crate) fn admits(&self, version: Version, phase: Phase) -> bool {
        self.version == version && self.allows(phase)
    }

    /// Whether an instance of `interface` may call it at all.
    pub(crate) fn belongs_to(&self, interface: Interface) -> bool {
        self.only.is_none_or(|i| i == interface)
    }

    /// Why an instance of `version` in `phase` may not call it: the version, else the state.
    pub(crate) fn refusal_for(&self, version: Version, phase: Phase) -> String {
        if self.version != version {
            return format!(
                "{} is a function of {}; this instance was instantiated through {}",
                self.name,
                match self.version {
                    Version::Fmi2 => "FMI 2.0",
                    Version::Fmi3 => "FMI 3.0",
                },
                match version {
                    Version::Fmi2 => "fmi2Instantiate",
                    Version::Fmi3 => "fmi3Instantiate...",
                }
            );
        }
        self.refusal(phase)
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
        let name = |p| self.version.phase_name(p);
        let allowed: Vec<&str> = Phase::ALL
            .into_iter()
            .filter(|&p| self.allows(p))
            .map(name)
            .collect();
        format!(
            "{} is not allowed in state {} (allowed in: [{}])",
            self.name,
            name(phase),
            allowed.join(", ")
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
/// The directional derivatives: wherever the values they differentiate exist.
const DERIVATIVES: &[Phase] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// The nominals are fixed: readable from instantiation on.
const NOMINALS: &[Phase] = &[
    Instantiated,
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
pub const fmi2GetDirectionalDerivative: Function =
    Function::new("fmi2GetDirectionalDerivative", DERIVATIVES);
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
pub const fmi2GetNominalsOfContinuousStates: Function =
    Function::me("fmi2GetNominalsOfContinuousStates", NOMINALS);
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

// FMI 3.0 (fmi3Functions.h): the rows of the functions FMI 2.0 has too hold the same states;
// Step Mode is StepComplete. The functions of capabilities these FMUs declare absent (clocks,
// configuration mode, scheduled execution, event mode in co-simulation, per-element
// dependencies, output derivatives) answer fmi3Error in every state, saying why.
pub const fmi3SetDebugLogging: Function = Function::new("fmi3SetDebugLogging", ANY);
pub const fmi3FreeInstance: Function = Function::new("fmi3FreeInstance", ANY);
pub const fmi3EnterInitializationMode: Function =
    Function::new("fmi3EnterInitializationMode", &[Instantiated]);
pub const fmi3ExitInitializationMode: Function =
    Function::new("fmi3ExitInitializationMode", &[InitializationMode]);
pub const fmi3Terminate: Function = Function::new(
    "fmi3Terminate",
    &[StepComplete, StepFailed, EventMode, ContinuousTimeMode],
);
pub const fmi3Reset: Function = Function::new("fmi3Reset", ANY);
pub const fmi3GetFloat64: Function = Function::new("fmi3GetFloat64", READABLE);
pub const fmi3GetInt32: Function = Function::new("fmi3GetInt32", READABLE);
pub const fmi3GetBoolean: Function = Function::new("fmi3GetBoolean", READABLE);
pub const fmi3SetFloat64: Function = Function::new("fmi3SetFloat64", SETTABLE);
pub const fmi3SetInt32: Function = Function::new("fmi3SetInt32", SETTABLE_DISCRETE);
pub const fmi3SetBoolean: Function = Function::new("fmi3SetBoolean", SETTABLE_DISCRETE);
// The types of which these FMUs declare no variable: a call with value references is refused
// by name (n = 0 is answered fmi3OK), in the states of its kind.
pub const fmi3GetFloat32: Function = Function::new("fmi3GetFloat32", READABLE);
pub const fmi3GetInt8: Function = Function::new("fmi3GetInt8", READABLE);
pub const fmi3GetUInt8: Function = Function::new("fmi3GetUInt8", READABLE);
pub const fmi3GetInt16: Function = Function::new("fmi3GetInt16", READABLE);
pub const fmi3GetUInt16: Function = Function::new("fmi3GetUInt16", READABLE);
pub const fmi3GetUInt32: Function = Function::new("fmi3GetUInt32", READABLE);
pub const fmi3GetInt64: Function = Function::new("fmi3GetInt64", READABLE);
pub const fmi3GetUInt64: Function = Function::new("fmi3GetUInt64", READABLE);
pub const fmi3GetString: Function = Function::new("fmi3GetString", READABLE);
pub const fmi3GetBinary: Function = Function::new("fmi3GetBinary", READABLE);
pub const fmi3GetClock: Function = Function::new("fmi3GetClock", READABLE);
pub const fmi3SetFloat32: Function = Function::new("fmi3SetFloat32", SETTABLE);
pub const fmi3SetInt8: Function = Function::new("fmi3SetInt8", SETTABLE_DISCRETE);
pub const fmi3SetUInt8: Function = Function::new("fmi3SetUInt8", SETTABLE_DISCRETE);
pub const fmi3SetInt16: Function = Function::new("fmi3SetInt16", SETTABLE_DISCRETE);
pub const fmi3SetUInt16: Function = Function::new("fmi3SetUInt16", SETTABLE_DISCRETE);
pub const fmi3SetUInt32: Function = Function::new("fmi3SetUInt32", SETTABLE_DISCRETE);
pub const fmi3SetInt64: Function = Function::new("fmi3SetInt64", SETTABLE_DISCRETE);
pub const fmi3SetUInt64: Function = Function::new("fmi3SetUInt64", SETTABLE_DISCRETE);
pub const fmi3SetString: Function = Function::new("fmi3SetString", SETTABLE_DISCRETE);
pub const fmi3SetBinary: Function = Function::new("fmi3SetBinary", SETTABLE_DISCRETE);
pub const fmi3SetClock: Function = Function::new("fmi3SetClock", SETTABLE_DISCRETE);
pub const fmi3GetFMUState: Function = Function::new("fmi3GetFMUState", ANY);
pub const fmi3SetFMUState: Function = Function::new("fmi3SetFMUState", ANY);
pub const fmi3FreeFMUState: Function = Function::new("fmi3FreeFMUState", ANY);
pub const fmi3SerializedFMUStateSize: Function = Function::new("fmi3SerializedFMUStateSize", ANY);
pub const fmi3SerializeFMUState: Function = Function::new("fmi3SerializeFMUState", ANY);
pub const fmi3DeserializeFMUState: Function = Function::new("fmi3DeserializeFMUState", ANY);
pub const fmi3GetDirectionalDerivative: Function =
    Function::new("fmi3GetDirectionalDerivative", DERIVATIVES);
pub const fmi3GetAdjointDerivative: Function =
    Function::new("fmi3GetAdjointDerivative", DERIVATIVES);
pub const fmi3GetNumberOfVariableDependencies: Function =
    Function::new("fmi3GetNumberOfVariableDependencies", ANY);
pub const fmi3GetVariableDependencies: Function = Function::new("fmi3GetVariableDependencies", ANY);
pub const fmi3EnterConfigurationMode: Function = Function::new("fmi3EnterConfigurationMode", ANY);
pub const fmi3ExitConfigurationMode: Function = Function::new("fmi3ExitConfigurationMode", ANY);
pub const fmi3GetIntervalDecimal: Function = Function::new("fmi3GetIntervalDecimal", ANY);
pub const fmi3GetIntervalFraction: Function = Function::new("fmi3GetIntervalFraction", ANY);
pub const fmi3GetShiftDecimal: Function = Function::new("fmi3GetShiftDecimal", ANY);
pub const fmi3GetShiftFraction: Function = Function::new("fmi3GetShiftFraction", ANY);
pub const fmi3SetIntervalDecimal: Function = Function::new("fmi3SetIntervalDecimal", ANY);
pub const fmi3SetIntervalFraction: Function = Function::new("fmi3SetIntervalFraction", ANY);
pub const fmi3SetShiftDecimal: Function = Function::new("fmi3SetShiftDecimal", ANY);
pub const fmi3SetShiftFraction: Function = Function::new("fmi3SetShiftFraction", ANY);
pub const fmi3EvaluateDiscreteStates: Function = Function::new("fmi3EvaluateDiscreteStates", ANY);
pub const fmi3ActivateModelPartition: Function = Function::new("fmi3ActivateModelPartition", ANY);
// FMI 3.0 Model Exchange.
pub const fmi3EnterEventMode: Function = Function::me("fmi3EnterEventMode", &[ContinuousTimeMode]);
pub const fmi3UpdateDiscreteStates: Function =
    Function::me("fmi3UpdateDiscreteStates", &[EventMode]);
pub const fmi3EnterContinuousTimeMode: Function =
    Function::me("fmi3EnterContinuousTimeMode", &[EventMode]);
pub const fmi3CompletedIntegratorStep: Function =
    Function::me("fmi3CompletedIntegratorStep", &[ContinuousTimeMode]);
pub const fmi3SetTime: Function = Function::me("fmi3SetTime", &[EventMode, ContinuousTimeMode]);
pub const fmi3SetContinuousStates: Function =
    Function::me("fmi3SetContinuousStates", &[ContinuousTimeMode]);
pub const fmi3GetContinuousStateDerivatives: Function =
    Function::me("fmi3GetContinuousStateDerivatives", CONTINUOUS);
pub const fmi3GetEventIndicators: Function = Function::me("fmi3GetEventIndicators", STATES);
pub const fmi3GetContinuousStates: Function = Function::me("fmi3GetContinuousStates", STATES);
pub const fmi3GetNominalsOfContinuousStates: Function =
    Function::me("fmi3GetNominalsOfContinuousStates", NOMINALS);
pub const fmi3GetNumberOfEventIndicators: Function =
    Function::me("fmi3GetNumberOfEventIndicators", ANY);
pub const fmi3GetNumberOfContinuousStates: Function =
    Function::me("fmi3GetNumberOfContinuousStates", ANY);
// FMI 3.0 co-simulation.
pub const fmi3EnterStepMode: Function = Function::cs("fmi3EnterStepMode", ANY);
pub const fmi3GetOutputDerivatives: Function = Function::cs("fmi3GetOutputDerivatives", ANY);
pub const fmi3DoStep: Function = Function::cs("fmi3DoStep", &[StepComplete]);

/// The FMI 3.0 name of an fmi2 function whose messages the engine writes, for an instance of
/// FMI 3.0 (the engine names the call it serves).
pub(crate) fn fmi3_name(fmi2: &'static str) -> &'static str {
    match fmi2 {
        "fmi2SetupExperiment" => fmi3EnterInitializationMode.name,
        "fmi2DoStep" => fmi3DoStep.name,
        "fmi2SetTime" => fmi3SetTime.name,
        "fmi2SetContinuousStates" => fmi3SetContinuousStates.name,
        "fmi2GetContinuousStates" => fmi3GetContinuousStates.name,
        "fmi2GetNominalsOfContinuousStates" => fmi3GetNominalsOfContinuousStates.name,
        "fmi2GetDerivatives" => fmi3GetContinuousStateDerivatives.name,
        "fmi2GetEventIndicators" => fmi3GetEventIndicators.name,
        "fmi2GetDirectionalDerivative" => fmi3GetDirectionalDerivative.name,
        "fmi2NewDiscreteStates" => fmi3UpdateDiscreteStates.name,
        "fmi2CompletedIntegratorStep" => fmi3CompletedIntegratorStep.name,
        "fmi2SerializeFMUstate" => fmi3SerializeFMUState.name,
        "fmi2DeSerializeFMUstate" => fmi3DeserializeFMUState.name,
        "fmi2GetReal" => fmi3GetFloat64.name,
        "fmi2GetInteger" => fmi3GetInt32.name,
        "fmi2GetBoolean" => fmi3GetBoolean.name,
        "fmi2SetReal" => fmi3SetFloat64.name,
        "fmi2SetInteger" => fmi3SetInt32.name,
        "fmi2SetBoolean" => fmi3SetBoolean.name,
        other => other,
    }
}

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

    #[test]
    fn each_row_belongs_to_its_version_and_fmi3_names_step_mode() {
        assert!(fmi3DoStep.admits(Version::Fmi3, StepComplete));
        assert!(!fmi3DoStep.admits(Version::Fmi2, StepComplete));
        assert!(!fmi2DoStep.admits(Version::Fmi3, StepComplete));
        assert!(fmi3EnterInitializationMode.admits(Version::Fmi3, Instantiated));
        assert!(!fmi3EnterInitializationMode.admits(Version::Fmi3, InitializationMode));
        assert_eq!(
            fmi3DoStep.refusal_for(Version::Fmi3, InitializationMode),
            "fmi3DoStep is not allowed in state InitializationMode (allowed in: [StepMode])"
        );
        assert_eq!(
            fmi2Reset.refusal_for(Version::Fmi3, StepComplete),
            "fmi2Reset is a function of FMI 2.0; this instance was instantiated through fmi3Instantiate..."
        );
        // The rows FMI 3.0 shares with FMI 2.0 hold the same states.
        for (a, b) in [
            (&fmi2Terminate, &fmi3Terminate),
            (&fmi2GetReal, &fmi3GetFloat64),
            (&fmi2SetReal, &fmi3SetFloat64),
            (&fmi2SetInteger, &fmi3SetInt32),
            (&fmi2GetDirectionalDerivative, &fmi3GetDirectionalDerivative),
            (&fmi2SetContinuousStates, &fmi3SetContinuousStates),
            (&fmi2GetDerivatives, &fmi3GetContinuousStateDerivatives),
            (&fmi2NewDiscreteStates, &fmi3UpdateDiscreteStates),
        ] {
            for p in Phase::ALL {
                assert_eq!(a.allows(p), b.allows(p), "{} {} {p:?}", a.name, b.name);
            }
            // The engine names the calls whose messages it writes after the instance's version.
            if a.name != "fmi2Terminate" {
                assert_eq!(fmi3_name(a.name), b.name);
            }
        }
    }
}
