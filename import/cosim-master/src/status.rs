//! fmi2Status and fmi3Status as the master sees them (the same codes; FMI 3.0 has no Pending).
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

    /// An fmi3Status: the same codes without fmi2Pending (5 is outside FMI 3.0's enumeration).
    pub fn from_raw3(s: u32) -> Status {
        match Status::from_raw(s) {
            Status::Pending => Status::Invalid(s),
            st => st,
        }
    }

    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

/// The name of an FMI function in FMI `version` (2 or 3), from its FMI 2.0 name: the calls the
/// master makes are written once, as FMI 2.0 names ("fmi2GetReal(x)"), and reported under the
/// name the FMU's version gives them ("fmi3GetFloat64(x)").
pub fn call_name(version: u8, call: &str) -> String {
    let Some(rest) = call.strip_prefix("fmi2").filter(|_| version == 3) else {
        return call.to_owned();
    };
    let rest = rest
        .replacen("SetupExperiment", "EnterInitializationMode", 1)
        .replacen("Real", "Float64", 1)
        .replacen("Integer", "Int32", 1);
    format!("fmi3{rest}")
}

/// A status as FMI `version` spells it (fmi2Discard, fmi3Discard).
pub struct Spelled(pub Status, pub u8);

impl fmt::Display for Spelled {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.0, self.1) {
            (Status::Invalid(x), 3) => write!(f, "invalid fmi3Status {x}"),
            (s, 3) => f.write_str(&s.to_string().replacen("fmi2", "fmi3", 1)),
            (s, _) => s.fmt(f),
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_and_statuses_are_named_by_the_fmus_version() {
        for (two, three) in [
            ("fmi2DoStep", "fmi3DoStep"),
            ("fmi2GetReal", "fmi3GetFloat64"),
            ("fmi2SetReal(x)", "fmi3SetFloat64(x)"),
            ("fmi2SetInteger(n)", "fmi3SetInt32(n)"),
            ("fmi2GetBoolean", "fmi3GetBoolean"),
            ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
            ("fmi2Terminate", "fmi3Terminate"),
        ] {
            assert_eq!(call_name(3, two), three);
            assert_eq!(call_name(2, two), two);
        }
        assert_eq!(Spelled(Status::Discard, 3).to_string(), "fmi3Discard");
        assert_eq!(Spelled(Status::Discard, 2).to_string(), "fmi2Discard");
        assert_eq!(Status::from_raw3(5), Status::Invalid(5));
        assert_eq!(
            Spelled(Status::from_raw3(5), 3).to_string(),
            "invalid fmi3Status 5"
        );
        assert_eq!(Status::from_raw(5), Status::Pending);
        assert_eq!(Status::from_raw3(2), Status::Discard);
    }
}
