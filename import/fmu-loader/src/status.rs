//! fmi2Status as the host sees it.

use std::ffi::c_int;

/// An fmi2Status as returned by the library (an out-of-range value is kept, not trusted). The
/// master's own Status (import/cosim-master/src/status.rs) is an independent oracle of this
/// importer: kept apart on purpose (the master does not link this crate, which builds on the
/// exporter's fmi-export).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the fmi2Status enumeration.
    Invalid(i32),
}

impl Status {
    pub(crate) fn from_raw(s: c_int) -> Self {
        match s {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            4 => Self::Fatal,
            5 => Self::Pending,
            other => Self::Invalid(other),
        }
    }

    /// The fmi2Status number.
    pub fn code(self) -> i32 {
        match self {
            Self::Ok => 0,
            Self::Warning => 1,
            Self::Discard => 2,
            Self::Error => 3,
            Self::Fatal => 4,
            Self::Pending => 5,
            Self::Invalid(s) => s,
        }
    }
}
