//! What the master knows about an FMU's variables, the connection rule and typed values.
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
    /// CSV representation: Reals round-trip exactly (Rust's shortest round-trip formatting,
    /// scientific notation for very small/large magnitudes), Booleans as 0/1.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => {
                if x.is_nan() {
                    f.write_str("nan")
                } else {
                    write!(f, "{x:?}")
                }
            }
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => f.write_str(if *b { "1" } else { "0" }),
        }
    }
}

/// Output `from_var` of FMU `from_fmu` feeds input `to_var` of FMU `to_fmu` (indices into
/// `FmuInfo::vars`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Connection {
    pub from_fmu: usize,
    pub from_var: usize,
    pub to_fmu: usize,
    pub to_var: usize,
    pub ty: VarType,
}

/// Result of the connection rule.
#[derive(Debug, Default)]
pub struct Wiring {
    pub connections: Vec<Connection>,
    /// Same-name pairs that were not connected (type mismatch), one human-readable line each.
    pub warnings: Vec<String>,
}

/// Connect every input of an FMU to the output of the same name of another FMU (Real, Integer,
/// Boolean; the types must agree). An input that matches outputs of two or more other FMUs is an
/// error (ambiguous). Inputs without a matching output stay unconnected.
pub fn connect(fmus: &[FmuInfo]) -> Result<Wiring> {
    let mut wiring = Wiring::default();
    for (to_fmu, dst) in fmus.iter().enumerate() {
        for to_var in dst.with_causality(Causality::Input) {
            let input = &dst.vars[to_var];
            let mut sources = Vec::new();
            for (from_fmu, src) in fmus.iter().enumerate() {
                if from_fmu == to_fmu {
                    continue;
                }
                if let Some(from_var) = src.find(&input.name) {
                    if src.vars[from_var].causality == Causality::Output {
                        sources.push((from_fmu, from_var));
                    }
                }
            }
            if sources.len() > 1 {
                let names: Vec<String> = sources
                    .iter()
                    .map(|&(f, v)| format!("{}.{}", fmus[f].instance, fmus[f].vars[v].name))
                    .collect();
                bail!(
                    "input {}.{} matches several outputs: {}",
                    dst.instance,
                    input.name,
                    names.join(", ")
                );
            }
            if let Some(&(from_fmu, from_var)) = sources.first() {
                let out = &fmus[from_fmu].vars[from_var];
                if out.ty != input.ty || input.ty == VarType::Other {
                    wiring.warnings.push(format!(
                        "not connected: {}.{} ({}) -> {}.{} ({}): types differ or are unsupported",
                        fmus[from_fmu].instance,
                        out.name,
                        out.ty,
                        dst.instance,
                        input.name,
                        input.ty
                    ));
                    continue;
                }
                wiring.connections.push(Connection {
                    from_fmu,
                    from_var,
                    to_fmu,
                    to_var,
                    ty: input.ty,
                });
            }
        }
    }
    Ok(wiring)
}

/// A `--set INSTANCE.VAR=VALUE` request before it is resolved against the FMUs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SetRequest {
    pub instance: String,
    pub var: String,
    pub value: String,
}

impl SetRequest {
    /// Parse `INSTANCE.VAR=VALUE`. The instance name (a modelIdentifier, a C identifier) ends at
    /// the first '.', the variable name at the first '='.
    pub fn parse(text: &str) -> Result<SetRequest> {
        let (lhs, value) = text
            .split_once('=')
            .with_context(|| format!("--set '{text}': expected INSTANCE.VAR=VALUE"))?;
        let (instance, var) = lhs
            .split_once('.')
            .with_context(|| format!("--set '{text}': expected INSTANCE.VAR=VALUE"))?;
        let (instance, var) = (instance.trim(), var.trim());
        if instance.is_empty() || var.is_empty() || value.trim().is_empty() {
            bail!("--set '{text}': expected INSTANCE.VAR=VALUE");
        }
        Ok(SetRequest {
            instance: instance.to_owned(),
            var: var.to_owned(),
            value: value.trim().to_owned(),
        })
    }
}

/// A resolved start value: FMU index, variable index, typed value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartValue {
    pub fmu: usize,
    pub var: usize,
    pub value: Value,
}

/// Resolve `--set` requests: unknown instances or variables, values that do not parse as the
/// declared type, and variables the master must not set are errors.
pub fn resolve_sets(fmus: &[FmuInfo], sets: &[SetRequest]) -> Result<Vec<StartValue>> {
    let mut out = Vec::with_capacity(sets.len());
    for s in sets {
        let fmu = fmus
            .iter()
            .position(|f| f.instance == s.instance)
            .with_context(|| {
                let known: Vec<&str> = fmus.iter().map(|f| f.instance.as_str()).collect();
                format!(
                    "--set {}.{}: unknown instance '{}' (instances: {})",
                    s.instance,
                    s.var,
                    s.instance,
                    known.join(", ")
                )
            })?;
        let var = fmus[fmu].find(&s.var).with_context(|| {
            format!(
                "--set {}.{}: {} has no variable named '{}'",
                s.instance, s.var, s.instance, s.var
            )
        })?;
        let info = &fmus[fmu].vars[var];
        if matches!(
            info.causality,
            Causality::Independent | Causality::CalculatedParameter
        ) {
            bail!(
                "--set {}.{}: variable has causality {} and cannot be set",
                s.instance,
                s.var,
                info.causality
            );
        }
        let value = Value::parse(info.ty, &s.value)
            .with_context(|| format!("--set {}.{}", s.instance, s.var))?;
        out.push(StartValue { fmu, var, value });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmu(name: &str, vars: &[(&str, VarType, Causality)]) -> FmuInfo {
        FmuInfo {
            instance: name.into(),
            vars: vars
                .iter()
                .enumerate()
                .map(|(i, (n, t, c))| VarInfo::new(n, i as u32, *t, *c))
                .collect(),
        }
    }

    #[test]
    fn value_formatting_round_trips() {
        for x in [0.1, -1.0 / 3.0, 1e-300, 6.02e23, 22.5f64.to_radians(), -0.0] {
            let s = Value::Real(x).to_string();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(Value::Boolean(true).to_string(), "1");
        assert_eq!(Value::Integer(-7).to_string(), "-7");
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

    #[test]
    fn ambiguous_inputs_are_errors() {
        use Causality::*;
        use VarType::*;
        let a = fmu("A", &[("x", Real, Output)]);
        let b = fmu("B", &[("x", Real, Output)]);
        let c = fmu("C", &[("x", Real, Input)]);
        let err = connect(&[a, b, c]).unwrap_err().to_string();
        assert!(err.contains("C.x") && err.contains("A.x") && err.contains("B.x"));
    }

    #[test]
    fn type_mismatch_is_a_warning() {
        use Causality::*;
        use VarType::*;
        let a = fmu("A", &[("x", Boolean, Output)]);
        let c = fmu("C", &[("x", Real, Input)]);
        let w = connect(&[a, c]).unwrap();
        assert!(w.connections.is_empty());
        assert_eq!(w.warnings.len(), 1);
    }
}
