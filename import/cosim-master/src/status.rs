//! fmi2Status as the master sees it.
//!
//! The master keeps its own type rather than the `fmi` crate's `Fmi2Status`, whose conversion
//! panics on a value outside the enumeration: an FMU under test may return one, and the master
//! must report it, not crash. (The exporter's status type in `export/fmi-export/` is deliberately not used:
//! the master is the independent importer.)

use std::fmt;

// import/fmu-loader/src/status.rs, the test host's own reading of the same codes, is kept apart on
// purpose: the two importers are independent oracles of each other, and the master does not link
// fmu-loader, which builds on the exporter's fmi-export crate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the enumeration.
    Invalid(u32),
}

impl Status {
    pub fn from_raw(s: u32) -> Status {
        match s {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            x => Status::Invalid(x),
        }
    }

    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Status::Ok => f.write_str("fmi2OK"),
            Status::Warning => f.write_str("fmi2Warning"),
            Status::Discard => f.write_str("fmi2Discard"),
            Status::Error => f.write_str("fmi2Error"),
            Status::Fatal => f.write_str("fmi2Fatal"),
            Status::Pending => f.write_str("fmi2Pending"),
            Status::Invalid(x) => write!(f, "invalid fmi2Status {x}"),
        }
    }
}
