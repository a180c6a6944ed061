//! Naming the variable behind a failed computation: when the equations or a control law give a
//! non-finite or singular result, the master wants to know which value it set caused it, not
//! which internal quantity overflowed.

use model_description::{Causality, Initial, Num, Value, Var};

/// The first parameter, input or state the master set (a Real whose value differs from `reference`)
/// without which `works` succeeds: each is put back to its reference value in turn, and the first
/// whose reset makes `works` pass is the culprit. Returns its name and value.
pub fn blame<S: Clone>(
    vars: &[Var<S>],
    state: &S,
    reference: &S,
    works: impl Fn(&S) -> bool,
) -> Option<(&'static str, f64)> {
    let set_by_master = |v: &&Var<S>| {
        matches!(v.causality, Causality::Parameter | Causality::Input)
            || (v.causality == Causality::Output && v.initial == Some(Initial::Exact))
    };
    for var in vars.iter().filter(set_by_master) {
        let (Value::Real(x), Value::Real(x_ref)) = (var.get(state), var.get(reference)) else {
            continue;
        };
        if x.to_bits() == x_ref.to_bits() {
            continue;
        }
        let mut trial = state.clone();
        if var.set(&mut trial, Value::Real(x_ref)).is_ok() && works(&trial) {
            return Some((var.name, x));
        }
    }
    None
}

/// `what` followed by the culprit found by [`blame`], if any: "… with beta = 1e308: the value
/// must keep the equations finite and solvable".
pub fn explain(what: &str, culprit: Option<(&'static str, f64)>) -> String {
    match culprit {
        Some((name, x)) => format!(
            "{what} with {name} = {}: the value must keep the equations finite and solvable",
            Num(x)
        ),
        None => what.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::explain;

    /// The culprit's value is written by the project's one number format (model_description::Num).
    #[test]
    fn the_culprit_value_prints_short() {
        for (x, text) in [
            (1e308, "1e308"),
            (-1e308, "-1e308"),
            (1e-300, "1e-300"),
            (5e-324, "5e-324"),
            (0.1, "0.1"),
            (22.5, "22.5"),
            (0.1 + 0.2, "0.30000000000000004"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(
                explain("M is not finite", Some(("beta", x))),
                format!(
                    "M is not finite with beta = {text}: the value must keep the equations finite and solvable"
                )
            );
        }
    }
}
