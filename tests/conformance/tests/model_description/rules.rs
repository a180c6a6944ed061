//! The rules of one variable (FMI 2.0 section 2.2.7 and the attributes fmpy and FMIL check),
//! for tests/model_description.rs.

use std::collections::HashMap;

use conformance::Element;
use fmi_schema::fmi2::{Causality, Initial, ScalarVariable, ScalarVariableElement, Variability};

/// The FMI 2.0 table of causality × variability (section 2.2.7): which `initial` values are
/// allowed (None in the list = the attribute may be absent only because none is allowed), and
/// the default when it is absent. Err for an illegal combination.
pub(super) fn initial_rule(
    c: &Causality,
    v: Variability,
) -> Result<(&'static [Initial], Option<Initial>), String> {
    use Causality as C;
    use Variability as V;
    const EXACT: &[Initial] = &[Initial::Exact];
    const CALC_APPROX: &[Initial] = &[Initial::Calculated, Initial::Approx];
    const ANY: &[Initial] = &[Initial::Calculated, Initial::Exact, Initial::Approx];
    const NONE: &[Initial] = &[];
    match (c, v) {
        (C::Parameter, V::Fixed | V::Tunable) => Ok((EXACT, Some(Initial::Exact))),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => {
            Ok((CALC_APPROX, Some(Initial::Calculated)))
        }
        (C::Local, V::Fixed | V::Tunable) => Ok((CALC_APPROX, Some(Initial::Calculated))),
        (C::Output | C::Local, V::Constant) => Ok((EXACT, Some(Initial::Exact))),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Ok((ANY, Some(Initial::Calculated))),
        (C::Input, V::Discrete | V::Continuous) => Ok((NONE, None)),
        (C::Independent, V::Continuous) => Ok((NONE, None)),
        // fmi-schema's own spelling of the causality (its Display), independent of the
        // exporter's and of the master's.
        (c, v) => Err(format!("causality {c} with variability {v:?} is illegal")),
    }
}

pub(super) fn has_start(sv: &ScalarVariable) -> Result<bool, String> {
    match &sv.elem {
        ScalarVariableElement::Real(r) => Ok(r.start.is_some()),
        ScalarVariableElement::Integer(i) => Ok(i.start.is_some()),
        ScalarVariableElement::Boolean(b) => Ok(b.start.is_some()),
        other => Err(format!(
            "{}: {other:?} variables are not used by this project",
            sv.name
        )),
    }
}

pub(super) fn check_variable(sv: &ScalarVariable, problems: &mut Vec<String>) {
    let name = &sv.name;
    let variability = sv.variability.unwrap_or_default();
    if !matches!(sv.elem, ScalarVariableElement::Real(_)) && variability == Variability::Continuous
    {
        problems.push(format!(
            "{name}: only Real variables can be continuous (write variability=\"discrete\")"
        ));
    }
    if sv
        .description
        .as_deref()
        .is_none_or(|d| d.trim().is_empty())
    {
        problems.push(format!("{name}: no description"));
    }
    let (allowed, default) = match initial_rule(&sv.causality, variability) {
        Ok(r) => r,
        Err(e) => {
            problems.push(format!("{name}: {e}"));
            return;
        }
    };
    let initial = match (&sv.initial, default) {
        (Some(i), _) if !allowed.contains(i) => {
            problems.push(format!(
                "{name}: initial=\"{i}\" is not allowed for causality {} / variability {variability:?} (allowed: {allowed:?})",
                sv.causality
            ));
            return;
        }
        (Some(i), _) => Some(i.clone()),
        (None, d) => d,
    };
    let start = match has_start(sv) {
        Ok(s) => s,
        Err(e) => {
            problems.push(e);
            return;
        }
    };
    // Start is required for initial exact/approx, inputs and constants; forbidden for
    // initial calculated and for the independent variable.
    let required = matches!(initial, Some(Initial::Exact | Initial::Approx))
        || sv.causality == Causality::Input
        || variability == Variability::Constant;
    let forbidden = initial == Some(Initial::Calculated) || sv.causality == Causality::Independent;
    if required && !start {
        problems.push(format!(
            "{name}: start is required ({:?}, initial {initial:?})",
            sv.causality
        ));
    }
    if forbidden && start {
        problems.push(format!(
            "{name}: start is not allowed ({:?}, initial {initial:?})",
            sv.causality
        ));
    }
}

/// `(unit, displayUnit, declaredType, min, max, start)` of each variable's type element.
pub(super) fn type_attrs(root: &Element) -> Vec<(String, HashMap<String, String>)> {
    root.child("ModelVariables")
        .map(|mv| {
            mv.children_named("ScalarVariable")
                .map(|sv| {
                    let elem = sv.children.first().cloned().unwrap_or_default();
                    (
                        sv.attr("name").unwrap_or("?").to_string(),
                        elem.attrs.into_iter().collect(),
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}
