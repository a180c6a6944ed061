//! The connection rule: every input is fed by the same-name output of another FMU.

use anyhow::{bail, Result};

use crate::variables::{Causality, FmuInfo, VarType};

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

/// The connection list as printed before a run.
pub fn describe_connections(fmus: &[FmuInfo], wiring: &Wiring) -> String {
    let mut s = String::new();
    if wiring.connections.is_empty() {
        s.push_str("connections: none\n");
    } else {
        s.push_str(&format!("connections ({}):\n", wiring.connections.len()));
    }
    for c in &wiring.connections {
        s.push_str(&format!(
            "  {}.{} -> {}.{} ({})\n",
            fmus[c.from_fmu].instance,
            fmus[c.from_fmu].vars[c.from_var].name,
            fmus[c.to_fmu].instance,
            fmus[c.to_fmu].vars[c.to_var].name,
            c.ty
        ));
    }
    for w in &wiring.warnings {
        s.push_str(&format!("  warning: {w}\n"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::VarInfo;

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
