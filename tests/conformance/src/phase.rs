//! The FMI 2.0 states of both state machines (co-simulation, FMI 2.0.4 section 4.2.4; Model
//! Exchange, section 3.2.3) and which of them admit reads, writes, status queries and each Model
//! Exchange function, written from the standard's tables, and how a get/set call passes its arrays: the one test-side copy, used by the call-sequence fuzzer
//! (tests/conformance/tests/fuzz/main.rs) and the logCalls differential test
//! (tests/conformance/tests/log_calls_differential.rs).
//!
//! An independent oracle of export/fmi-export/src/machine.rs's phases and export/fmi-export/src/legal.rs's tables: kept apart
//! from them on purpose (not derived from the code it checks).

/// The enum and `Phase::ALL`, in the standard's order, from one list.
macro_rules! phases {
    ($($p:ident),* $(,)?) => {
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Phase {
            $($p),*
        }

        impl Phase {
            pub const ALL: [Phase; [$(Phase::$p),*].len()] = [$(Phase::$p),*];
        }
    };
}

phases!(
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
);

use Phase::*;

/// How the value-reference and value arrays of a get/set call are passed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Arrays {
    Normal,
    /// nvr = 0 (the arrays as usual or NULL, as the test chooses).
    Empty,
    NullVr,
    NullValues,
}

/// The states a co-simulation instance passes through.
pub const CO_SIMULATION: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// The states a Model Exchange instance passes through.
pub const MODEL_EXCHANGE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];

/// Where values can be read: outputs exist from initialization mode on, every state but the first.
pub const READABLE: &[Phase] = Phase::ALL.split_at(1).1;
/// Where a co-simulation instance takes values.
pub const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
/// Where a Model Exchange instance takes Real values (footnote: continuous inputs also in
/// ContinuousTimeMode).
pub const ME_SETTABLE_REAL: &[Phase] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
];
/// Integer, Boolean and String values of a Model Exchange instance change only at events.
pub const ME_SETTABLE_DISCRETE: &[Phase] = &[Instantiated, InitializationMode, EventMode];

/// The Model Exchange functions and the states each is allowed in (FMI 2.0.4, section 3.2.3,
/// the table of the calling sequence; an entry marked for the error state counts as allowed
/// there, "for debugging"), in the order of fmi2Functions.h. fmi2GetDirectionalDerivative is a
/// common function; its Model Exchange row is the last entry.
pub const ME_FUNCTIONS: [(&str, &[Phase]); 11] = [
    ("fmi2EnterEventMode", &[EventMode, ContinuousTimeMode]),
    ("fmi2NewDiscreteStates", &[EventMode]),
    ("fmi2EnterContinuousTimeMode", &[EventMode]),
    ("fmi2CompletedIntegratorStep", &[ContinuousTimeMode]),
    ("fmi2SetTime", &[EventMode, ContinuousTimeMode]),
    ("fmi2SetContinuousStates", &[ContinuousTimeMode]),
    (
        "fmi2GetEventIndicators",
        &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
    ),
    (
        "fmi2GetContinuousStates",
        &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
    ),
    (
        "fmi2GetDerivatives",
        &[EventMode, ContinuousTimeMode, Terminated, Error],
    ),
    (
        "fmi2GetNominalsOfContinuousStates",
        &[
            Instantiated,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
    ),
    (
        "fmi2GetDirectionalDerivative",
        &[
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
    ),
];

/// The co-simulation-only functions (a Model Exchange instance must refuse each).
pub const CS_ONLY_FUNCTIONS: [&str; 9] = [
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// fmi2Terminate in Model Exchange: from EventMode or ContinuousTimeMode.
pub const ME_TERMINABLE: &[Phase] = &[EventMode, ContinuousTimeMode];
/// fmi2Get*Status: about the last fmi2DoStep.
pub const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
