//! What the importer knows about an FMU's variables (read from its modelDescription.xml) and
//! the typed values the master moves between FMUs.
//!
//! Everything here is pure (no FFI), so it is unit-tested without any FMU.

use std::fmt;

use anyhow::{bail, Context, Result};

/// Data type of a scalar variable, as far as the master handles it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    /// String or Enumeration: listed, never connected, not settable from the command line.
    Other,
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Other => "String/Enumeration",
        })
    }
}

// The master's own spelling of FMI causalities, read from the XML: an independent oracle of the
// exporter's `model_description::Causality` (export/model-description/src/kinds.rs), kept apart on purpose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        })
    }
}

/// One scalar variable of an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    /// Start value as written in modelDescription.xml (if any), for diagnostics only.
    pub start: Option<Value>,
}

impl VarInfo {
    pub fn new(name: &str, vr: u32, ty: VarType, causality: Causality) -> Self {
        Self {
            name: name.to_owned(),
            vr,
            ty,
            causality,
            start: None,
        }
    }
}

/// The variable list of one FMU instance.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuInfo {
    /// Instance name = the FMU's modelIdentifier.
    pub instance: String,
    pub vars: Vec<VarInfo>,
}

impl FmuInfo {
    pub fn find(&self, name: &str) -> Option<usize> {
        self.vars.iter().position(|v| v.name == name)
    }

    /// Indices of the variables with the given causality, in modelDescription order.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = usize> + '_ {
        self.vars
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.causality == c)
            .map(|(i, _)| i)
    }
}

/// A typed value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// Parse `text` as a value of type `ty`.
    pub fn parse(ty: VarType, text: &str) -> Result<Value> {
        let t = text.trim();
        Ok(match ty {
            VarType::Real => Value::Real(
                t.parse::<f64>()
                    .with_context(|| format!("'{text}' is not a Real number"))?,
            ),
            VarType::Integer => Value::Integer(
                t.parse::<i32>()
                    .with_context(|| format!("'{text}' is not an Integer"))?,
            ),
            VarType::Boolean => Value::Boolean(match t.to_ascii_lowercase().as_str() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => bail!("'{text}' is not a Boolean (use true/false or 1/0)"),
            }),
            VarType::Other => bail!("String and Enumeration variables are not supported"),
        })
    }

    /// The default (zero) value of a type, used before the first read.
    pub fn zero(ty: VarType) -> Value {
        match ty {
            VarType::Integer => Value::Integer(0),
            VarType::Boolean => Value::Boolean(false),
            _ => Value::Real(0.0),
        }
    }
}

impl fmt::Display for Value {
    /// The CSV text of the value (see [`write_value`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut text = Vec::with_capacity(24);
        write_value(&mut text, *self);
        f.write_str(std::str::from_utf8(&text).map_err(|_| fmt::Error)?)
    }
}

/// Append the CSV text of a value: Reals with [`write_real`], Integers in decimal, Booleans as
/// 0/1. Used per value per row, so it must not allocate.
pub fn write_value(out: &mut Vec<u8>, value: Value) {
    match value {
        Value::Real(x) => write_real(out, x),
        Value::Integer(i) => out.extend_from_slice(itoa::Buffer::new().format(i).as_bytes()),
        Value::Boolean(b) => out.push(if b { b'1' } else { b'0' }),
    }
}

/// The longest text [`write_real`] appends ("-2.2250738585072014e-308").
pub const MAX_REAL_TEXT: usize = 24;

/// Append the shortest text that parses back to the same bits (`zmij`, a faster shortest
/// round-trip algorithm than ryu's; nan, inf and -inf spelled as Python and numpy read them).
/// The master's one rule for writing a Real.
pub fn write_real(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(real_text(&mut zmij::Buffer::new(), x).as_bytes())
}

/// The text [`write_real`] appends, formatted in `buffer`.
pub fn real_text(buffer: &mut zmij::Buffer, x: f64) -> &str {
    if x.is_finite() {
        buffer.format_finite(x)
    } else if x.is_nan() {
        "nan"
    } else if x > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_formatting_round_trips() {
        let mut cases = vec![0.1, -1.0 / 3.0, 1e-300, 6.02e23, 22.5f64.to_radians(), -0.0];
        cases.extend([
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            1e15,
            1e16,
            123456789.0,
            0.001,
        ]);
        for x in cases {
            let s = Value::Real(x).to_string();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(s.len() <= MAX_REAL_TEXT);
        }
        // Pseudo-random bit patterns: every finite double round-trips.
        let mut bits: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            bits ^= bits << 13;
            bits ^= bits >> 7;
            bits ^= bits << 17;
            let x = f64::from_bits(bits);
            let s = Value::Real(x).to_string();
            let back: f64 = s.parse().unwrap();
            assert!(back.to_bits() == x.to_bits() || x.is_nan(), "{x:e} -> {s}");
            assert!(s.len() <= MAX_REAL_TEXT, "{s}");
        }
        assert_eq!(Value::Real(f64::NAN).to_string(), "nan");
        assert_eq!(Value::Real(f64::NEG_INFINITY).to_string(), "-inf");
        assert_eq!(Value::Real(81.0).to_string(), "81.0");
        assert_eq!(Value::Boolean(true).to_string(), "1");
        assert_eq!(Value::Integer(-7).to_string(), "-7");
        assert_eq!(Value::Integer(i32::MIN).to_string(), "-2147483648");
    }

    #[test]
    fn parse_values_per_type() {
        assert_eq!(
            Value::parse(VarType::Real, "1e-3").unwrap(),
            Value::Real(0.001)
        );
        assert_eq!(
            Value::parse(VarType::Integer, "2").unwrap(),
            Value::Integer(2)
        );
        assert!(Value::parse(VarType::Integer, "2.5").is_err());
        assert_eq!(
            Value::parse(VarType::Boolean, "TRUE").unwrap(),
            Value::Boolean(true)
        );
        assert!(Value::parse(VarType::Boolean, "yes").is_err());
    }
}
