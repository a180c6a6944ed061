//! The ModelStructure of a description, resolved once from the declarations (FMI 2.0 and 3.0
//! write the same lists): the continuous states and their derivatives, the outputs and the
//! initial unknowns, each with the value references it depends on.
//!
//! A declaration names what a value depends on while the model runs ([`Var::depends_on`]: states
//! and inputs, the knowns of Model Exchange; in co-simulation only the inputs are knowns at a
//! communication point, and the states a value depends on are fixed there) and, for the initial
//! value, which parameters ([`Var::initially_depends_on`]). The initial dependencies of a value
//! are then its inputs, the initial dependencies of its states (for the plant: a state's `*_0`
//! parameter) and its own parameters; a value that declares nothing depends on everything (the
//! attribute is left out, which the standard reads so).

use crate::{Causality, Initial, Var, Variability};

/// What a value may depend on, in a declaration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    /// The variable of this name (a state, an input or a parameter).
    Named(&'static str),
    /// Every input.
    Inputs,
    /// Every continuous state.
    States,
    /// Every parameter (causality parameter, initial exact).
    Parameters,
}

/// One unknown of the ModelStructure: its value reference and the value references it depends on
/// (sorted; `None` = on every known).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unknown {
    pub vr: usize,
    pub dependencies: Option<Vec<usize>>,
}

/// The resolved ModelStructure.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Structure {
    /// Per continuous state, in the order of the state vector: its value reference.
    pub states: Vec<usize>,
    /// The derivatives, in the same order (`states[i]`'s derivative is `derivatives[i].vr`).
    pub derivatives: Vec<Unknown>,
    pub outputs: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// The inputs' value references.
    pub inputs: Vec<usize>,
}

impl Structure {
    /// Whether `vr` is a continuous state or an input: what a directional derivative may be
    /// taken with respect to.
    pub fn is_known(&self, vr: usize) -> bool {
        self.states.contains(&vr) || self.inputs.contains(&vr)
    }

    /// Whether `vr` is a derivative or an output: what a directional derivative may be taken of.
    pub fn is_unknown(&self, vr: usize) -> bool {
        self.derivatives
            .iter()
            .chain(&self.outputs)
            .any(|u| u.vr == vr)
    }
}

fn is_parameter<S>(v: &Var<S>) -> bool {
    v.causality == Causality::Parameter && v.initial == Some(Initial::Exact)
}

fn resolve<S>(
    variables: &[Var<S>],
    states: &[usize],
    knowns: &[Known],
) -> Result<Vec<usize>, String> {
    let mut out = Vec::new();
    for k in knowns {
        match *k {
            Known::Named(name) => match variables.iter().position(|v| v.name == name) {
                Some(vr) => out.push(vr),
                None => return Err(format!("dependency on {name}: no variable of that name")),
            },
            Known::Inputs => out.extend(
                (0..variables.len()).filter(|&vr| variables[vr].causality == Causality::Input),
            ),
            Known::States => out.extend_from_slice(states),
            Known::Parameters => {
                out.extend((0..variables.len()).filter(|&vr| is_parameter(&variables[vr])))
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// The ModelStructure of `variables`; `Err` names a declaration that does not fit (a derivative
/// of no or of a non-continuous variable, a run-time dependency on something that is neither a
/// state nor an input, an initial dependency on something that is not a known at initialization).
pub(crate) fn resolve_structure<S>(variables: &[Var<S>]) -> Result<Structure, String> {
    let position = |name: &str| variables.iter().position(|v| v.name == name);
    let mut states = Vec::new();
    let mut derivative_vrs = Vec::new();
    for (vr, v) in variables.iter().enumerate() {
        if let Some(state) = v.derivative_of {
            let s = position(state).ok_or_else(|| {
                format!("{}: derivative of {state}, which is not declared", v.name)
            })?;
            if variables[s].variability != Variability::Continuous
                || v.variability != Variability::Continuous
            {
                return Err(format!(
                    "{}: a derivative and its state ({state}) must both be continuous",
                    v.name
                ));
            }
            states.push(s);
            derivative_vrs.push(vr);
        }
    }
    let inputs: Vec<usize> = (0..variables.len())
        .filter(|&vr| variables[vr].causality == Causality::Input)
        .collect();
    let run_time = |vr: usize| -> Result<Option<Vec<usize>>, String> {
        let Some(knowns) = &variables[vr].depends else {
            return Ok(None);
        };
        let deps = resolve(variables, &states, knowns)?;
        if let Some(&bad) = deps
            .iter()
            .find(|d| !states.contains(d) && !inputs.contains(d))
        {
            return Err(format!(
                "{} depends on {}, which is neither a continuous state nor an input",
                variables[vr].name, variables[bad].name
            ));
        }
        Ok(Some(deps))
    };
    let initial_of_state = |s: usize| -> Result<Option<Vec<usize>>, String> {
        match &variables[s].initial_depends {
            None => Ok(None),
            Some(k) => resolve(variables, &states, k).map(Some),
        }
    };
    let initial = |vr: usize| -> Result<Option<Vec<usize>>, String> {
        if states.contains(&vr) {
            return initial_of_state(vr);
        }
        let (Some(deps), Some(own)) = (run_time(vr)?, &variables[vr].initial_depends) else {
            return Ok(None);
        };
        let mut all = resolve(variables, &states, own)?;
        for d in deps {
            if states.contains(&d) {
                match initial_of_state(d)? {
                    Some(more) => all.extend(more),
                    None => return Ok(None),
                }
            } else {
                all.push(d);
            }
        }
        all.sort_unstable();
        all.dedup();
        if let Some(&bad) = all
            .iter()
            .find(|&&d| !(inputs.contains(&d) || is_parameter(&variables[d])))
        {
            return Err(format!(
                "{}: its initial value depends on {}, which is neither an input nor a parameter",
                variables[vr].name, variables[bad].name
            ));
        }
        Ok(Some(all))
    };
    let unknown = |vr: usize, deps: Option<Vec<usize>>| Unknown {
        vr,
        dependencies: deps,
    };
    let mut derivatives = Vec::new();
    for &vr in &derivative_vrs {
        derivatives.push(unknown(vr, run_time(vr)?));
    }
    let mut outputs = Vec::new();
    for vr in (0..variables.len()).filter(|&vr| variables[vr].causality == Causality::Output) {
        // A state is known wherever it is an output: it depends on no other known.
        let deps = if states.contains(&vr) {
            Some(Vec::new())
        } else {
            run_time(vr)?
        };
        outputs.push(unknown(vr, deps));
    }
    // FMI 2.0.4 section 2.2.8: outputs and calculated parameters computed in initialization,
    // and the states and derivatives with initial approx or calculated.
    let mut initial_unknowns = Vec::new();
    for (vr, v) in variables.iter().enumerate() {
        let computed = matches!(v.initial, Some(Initial::Calculated | Initial::Approx));
        let listed = (v.causality == Causality::Output && computed)
            || v.causality == Causality::CalculatedParameter
            || ((states.contains(&vr) || derivative_vrs.contains(&vr)) && computed);
        if listed {
            initial_unknowns.push(unknown(vr, initial(vr)?));
        }
    }
    Ok(Structure {
        states,
        derivatives,
        outputs,
        initial_unknowns,
        inputs,
    })
}
