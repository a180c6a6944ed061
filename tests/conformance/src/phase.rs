//! The FMI 2.0 co-simulation states and which of them admit reads, writes and status queries,
//! written from the standard, and how a get/set call passes its arrays: the one test-side copy, used by the call-sequence fuzzer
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

/// Where values can be read: outputs exist from initialization mode on, every state but the first.
pub const READABLE: &[Phase] = Phase::ALL.split_at(1).1;
pub const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
/// fmi2Get*Status: about the last fmi2DoStep.
pub const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
