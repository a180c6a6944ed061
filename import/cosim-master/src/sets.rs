//! `--set INSTANCE.VAR=VALUE`: parsing and resolution against the FMUs' variables.

use anyhow::{bail, Context, Result};

use crate::variables::{Causality, FmuInfo, Value};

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
/// Refuses a start value for a variable of a causality that takes none (independent, calculated
/// parameter): the one rule of `--set` and of the SSP parameter sets. `what` names the variable,
/// the message goes on "has causality ... and cannot be set".
pub fn check_settable(causality: Causality, what: std::fmt::Arguments) -> Result<()> {
    if matches!(
        causality,
        Causality::Independent | Causality::CalculatedParameter
    ) {
        bail!("{what} has causality {causality} and cannot be set");
    }
    Ok(())
}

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
        check_settable(
            info.causality,
            format_args!("--set {}.{}: variable", s.instance, s.var),
        )?;
        let value = Value::parse(info.ty, &s.value)
            .with_context(|| format!("--set {}.{}", s.instance, s.var))?;
        out.push(StartValue { fmu, var, value });
    }
    Ok(out)
}
