//! The committed export/model-description/*.xml (and the XML each built library reports) against the
//! rules fmpy's validation and FMIL apply, read with the fmi-schema crate (attributes fmi-schema
//! 0.8 does not model, such as a variable's unit, are read from the raw XML tree).
#![forbid(unsafe_code)]

use std::collections::{BTreeSet, HashMap, HashSet};
use std::str::FromStr;

use conformance::{parse_xml, FMUS};
use fmi_schema::fmi2::{
    Causality, DependenciesKind, Fmi2ModelDescription, Initial, ScalarVariable,
};

#[path = "model_description/rules.rs"]
mod rules;
use rules::*;

fn check(origin: &str, xml: &str) -> Vec<String> {
    let mut problems = Vec::new();
    let md = match Fmi2ModelDescription::from_str(xml) {
        Ok(md) => md,
        Err(e) => return vec![format!("fmi-schema cannot read it: {e}")],
    };
    let root = parse_xml(xml).expect("well-formed");
    let vars = &md.model_variables.variables;

    if md.fmi_version != "2.0" {
        problems.push(format!("fmiVersion {}", md.fmi_version));
    }
    let guid = &md.guid;
    let hex = |s: &str| s.chars().all(|c| c.is_ascii_hexdigit());
    let parts: Vec<&str> = guid
        .trim_start_matches('{')
        .trim_end_matches('}')
        .split('-')
        .collect();
    if !(guid.starts_with('{')
        && guid.ends_with('}')
        && parts.iter().map(|p| p.len()).eq([8, 4, 4, 4, 12])
        && parts.iter().all(|p| hex(p)))
    {
        problems.push(format!("guid {guid} is not a {{8-4-4-4-12}} hex GUID"));
    }
    match &md.co_simulation {
        None => problems.push("no CoSimulation element".into()),
        Some(cs) => {
            let id = &cs.model_identifier;
            let c_ident = id
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if !c_ident {
                problems.push(format!("modelIdentifier {id} is not a C identifier"));
            }
            if !origin.contains(id.as_str()) {
                problems.push(format!("modelIdentifier {id} does not match the file"));
            }
        }
    }
    // Every FMU has a Model Exchange face in the same binary.
    if md.model_exchange.is_none() {
        problems.push("no ModelExchange element".into());
    }
    if let Some(me) = root.child("ModelExchange") {
        let cs_id = root
            .child("CoSimulation")
            .and_then(|c| c.attr("modelIdentifier"));
        if me.attr("modelIdentifier") != cs_id {
            problems.push("ModelExchange and CoSimulation name different binaries".into());
        }
    }

    // Element order of the schema (optional elements may be missing).
    const ORDER: [&str; 8] = [
        "ModelExchange",
        "CoSimulation",
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "DefaultExperiment",
        "VendorAnnotations",
        "ModelVariables",
    ];
    let order: Vec<usize> = root
        .children
        .iter()
        .map(|c| {
            ORDER
                .iter()
                .position(|o| *o == c.name)
                .unwrap_or(if c.name == "ModelStructure" { 8 } else { 99 })
        })
        .collect();
    if order.windows(2).any(|w| w[0] >= w[1]) || order.contains(&99) {
        let names: Vec<_> = root.children.iter().map(|c| c.name.as_str()).collect();
        problems.push(format!(
            "top-level elements out of the schema's order or unknown: {names:?}"
        ));
    }

    // Variables: combinations, start, descriptions; unique names and value references.
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for sv in vars {
        check_variable(sv, &mut problems);
        if !names.insert(sv.name.as_str()) {
            problems.push(format!("variable name {} used twice", sv.name));
        }
        if !vrs.insert(sv.value_reference) {
            problems.push(format!(
                "valueReference {} used twice (also by {})",
                sv.value_reference, sv.name
            ));
        }
    }
    if vars
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .count()
        > 1
    {
        problems.push("more than one independent variable".into());
    }

    // Units: every unit and displayUnit used is defined, display units under their own unit.
    let units: HashMap<&str, BTreeSet<&str>> = md
        .unit_definitions
        .as_ref()
        .map(|u| {
            u.units
                .iter()
                .map(|u| {
                    (
                        u.name.as_str(),
                        u.display_unit.iter().map(|d| d.name.as_str()).collect(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    if let Some(u) = &md.unit_definitions {
        if u.units.len() != units.len() {
            problems.push("a Unit is defined twice".into());
        }
        if u.units.is_empty() {
            problems.push("empty UnitDefinitions".into());
        }
    }
    let simple_types: HashSet<&str> = md
        .type_definitions
        .as_ref()
        .map(|t| t.types.iter().map(|t| t.name.as_str()).collect())
        .unwrap_or_default();
    let mut used_units = BTreeSet::new();
    for (name, attrs) in type_attrs(&root) {
        let unit = attrs.get("unit").map(String::as_str);
        if let Some(u) = unit {
            used_units.insert(u.to_string());
            if !units.contains_key(u) {
                problems.push(format!(
                    "{name}: unit {u} is not defined in UnitDefinitions"
                ));
            }
        }
        if let Some(d) = attrs.get("displayUnit") {
            match unit {
                None => problems.push(format!("{name}: displayUnit {d} without a unit")),
                Some(u) if !units.get(u).is_some_and(|ds| ds.contains(d.as_str())) => problems
                    .push(format!(
                        "{name}: displayUnit {d} is not a DisplayUnit of unit {u}"
                    )),
                _ => {}
            }
        }
        if let Some(t) = attrs.get("declaredType") {
            if !simple_types.contains(t.as_str()) {
                problems.push(format!(
                    "{name}: declaredType {t} is not defined in TypeDefinitions"
                ));
            }
        }
        let num = |k: &str| attrs.get(k).map(|v| v.parse::<f64>());
        match (num("min"), num("max"), num("start")) {
            (Some(Err(_)), ..) | (_, Some(Err(_)), _) => {
                problems.push(format!("{name}: min/max is not a number"))
            }
            (min, max, Some(Ok(s))) => {
                let (lo, hi) = (min.and_then(Result::ok), max.and_then(Result::ok));
                if lo.is_some_and(|lo| s < lo)
                    || hi.is_some_and(|hi| s > hi)
                    || lo.zip(hi).is_some_and(|(l, h)| l > h)
                {
                    problems.push(format!("{name}: start {s} outside [{lo:?}, {hi:?}]"));
                }
            }
            _ => {}
        }
    }
    for u in units.keys() {
        if !used_units.contains(*u) {
            problems.push(format!("unit {u} is defined but never used"));
        }
    }

    // ModelStructure (FMI 2.0.4, section 2.2.8): Outputs are exactly the outputs, in order;
    // Derivatives exactly the Real variables with a derivative attribute, in order (their targets
    // are the continuous states); InitialUnknowns exactly the outputs with initial
    // calculated/approx, the calculated parameters and the state derivatives (a state whose own
    // initial is calculated/approx too), in order. The knowns an unknown may depend on are the
    // inputs and the continuous states.
    let position = |pred: &dyn Fn(&ScalarVariable) -> bool| -> Vec<u32> {
        vars.iter()
            .enumerate()
            .filter(|(_, v)| pred(v))
            .map(|(i, _)| i as u32 + 1)
            .collect()
    };
    let outputs = position(&|v| v.causality == Causality::Output);
    let effective_initial = |v: &ScalarVariable| {
        v.initial.clone().or_else(|| {
            initial_rule(&v.causality, v.variability.unwrap_or_default())
                .ok()
                .and_then(|r| r.1)
        })
    };
    // The index of each Real variable's derivative attribute (1-based), from the plain tree:
    // which variables are state derivatives and of which states.
    let derivative_of: Vec<Option<u32>> = root
        .child("ModelVariables")
        .map(|mv| {
            mv.children_named("ScalarVariable")
                .map(|sv| {
                    sv.child("Real")
                        .and_then(|r| r.attr("derivative"))
                        .and_then(|d| d.parse().ok())
                })
                .collect()
        })
        .unwrap_or_default();
    let derivatives: Vec<u32> = (1..)
        .zip(&derivative_of)
        .filter(|(_, d)| d.is_some())
        .map(|(i, _)| i)
        .collect();
    let states: HashSet<u32> = derivative_of.iter().flatten().copied().collect();
    let initial_unknowns = position(&|v| {
        let index = vars
            .iter()
            .position(|w| std::ptr::eq(w, v))
            .map_or(0, |i| i as u32 + 1);
        // FMI 2.0.4 section 2.2.8: the outputs and calculated parameters computed in
        // initialization, and the states and derivatives with initial approx or calculated.
        let computed = matches!(
            effective_initial(v),
            Some(Initial::Calculated | Initial::Approx)
        );
        ((derivatives.contains(&index) || states.contains(&index)) && computed)
            || (v.causality == Causality::Output
                && matches!(
                    effective_initial(v),
                    Some(Initial::Calculated | Initial::Approx)
                ))
            || v.causality == Causality::CalculatedParameter
    });
    let ms = &md.model_structure;
    let listed: Vec<u32> = ms.outputs.unknowns.iter().map(|u| u.index).collect();
    if listed != outputs {
        problems.push(format!(
            "ModelStructure/Outputs lists {listed:?}, the outputs are at {outputs:?}"
        ));
    }
    let listed: Vec<u32> = ms
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    if listed != initial_unknowns {
        problems.push(format!(
            "ModelStructure/InitialUnknowns lists {listed:?}, expected {initial_unknowns:?}"
        ));
    }
    let listed: Vec<u32> = ms.derivatives.unknowns.iter().map(|u| u.index).collect();
    if listed != derivatives {
        problems.push(format!(
            "ModelStructure/Derivatives lists {listed:?}, the state derivatives are at {derivatives:?}"
        ));
    }
    if !derivatives.is_empty() && md.model_exchange.is_none() {
        problems.push("state derivatives in an FMU without a ModelExchange element".into());
    }
    let knowns: HashSet<u32> = position(&|v| v.causality == Causality::Input)
        .into_iter()
        .chain(states.iter().copied())
        .collect();
    for (list, u) in ms
        .outputs
        .unknowns
        .iter()
        .map(|u| ("Outputs", u))
        .chain(ms.derivatives.unknowns.iter().map(|u| ("Derivatives", u)))
    {
        if u.dependencies.windows(2).any(|w| w[0] >= w[1]) {
            problems.push(format!(
                "{list} index {}: dependencies not strictly ascending",
                u.index
            ));
        }
        if let Some(d) = u.dependencies.iter().find(|d| !knowns.contains(d)) {
            problems.push(format!(
                "{list} index {}: depends on index {d}, which is neither an input nor a continuous state",
                u.index
            ));
        }
        if !u.dependencies_kind.is_empty() && u.dependencies_kind.len() != u.dependencies.len() {
            problems.push(format!(
                "{list} index {}: dependenciesKind and dependencies differ in length",
                u.index
            ));
        }
    }
    for u in &ms.initial_unknowns.unknowns {
        if u.dependencies_kind
            .iter()
            .any(|k| !matches!(k, DependenciesKind::Dependent | DependenciesKind::Constant))
        {
            problems.push(format!(
                "InitialUnknowns index {}: dependenciesKind other than dependent/constant",
                u.index
            ));
        }
    }
    // What fmi-schema cannot tell: a missing dependencies attribute (OMSimulator then assumes
    // every input, a false algebraic loop) and empty lists (invalid in the schema).
    if let Some(structure) = root.child("ModelStructure") {
        for list in ["Outputs", "Derivatives", "InitialUnknowns"] {
            if let Some(l) = structure.child(list) {
                if l.children.is_empty() {
                    problems.push(format!("empty ModelStructure/{list} element"));
                }
                if list == "Outputs" {
                    for u in &l.children {
                        if u.attr("dependencies").is_none() {
                            problems.push(format!(
                                "Outputs index {:?}: no dependencies attribute",
                                u.attr("index")
                            ));
                        }
                    }
                }
            }
        }
    } else {
        problems.push("no ModelStructure".into());
    }

    // Log categories: unique, described.
    if let Some(lc) = &md.log_categories {
        let mut seen = HashSet::new();
        for c in &lc.categories {
            if !seen.insert(c.name.as_str()) {
                problems.push(format!("log category {} declared twice", c.name));
            }
        }
    }
    problems
}

/// Every FMU's description from `source` (where it came from, its text) passes [`check`].
fn check_each_fmu(source: impl Fn(&str) -> (String, String)) {
    let mut all = Vec::new();
    for (id, _) in FMUS {
        let (origin, xml) = source(id);
        for p in check(&origin, &xml) {
            all.push(format!("{origin}: {p}"));
        }
    }
    assert!(
        all.is_empty(),
        "{} problems:\n{}",
        all.len(),
        all.join("\n")
    );
}

#[test]
fn committed_model_descriptions_follow_the_fmpy_and_fmil_rules() {
    check_each_fmu(|id| {
        let path = conformance::workspace_root()
            .join("export/model-description")
            .join(format!("{id}.xml"));
        let xml =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        (path.display().to_string(), xml)
    });
}

#[test]
fn the_libraries_report_model_descriptions_that_follow_the_rules() {
    check_each_fmu(|id| {
        let api = conformance::api(id);
        (
            format!("{id} (built library)"),
            api.model_description().to_owned(),
        )
    });
}

/// The checker itself: each broken variant of a valid description is caught.
#[test]
fn the_checker_catches_broken_descriptions() {
    let path =
        conformance::workspace_root().join("export/model-description/FeedbackLinearization.xml");
    let good = std::fs::read_to_string(path).unwrap();
    assert!(check("FeedbackLinearization", &good).is_empty());
    let first_param = r#"causality="parameter" variability="fixed" initial="exact">"#;
    let broken: [(&str, String); 10] = [
        (
            "parameter initial calculated",
            good.replacen(
                first_param,
                r#"causality="parameter" variability="fixed" initial="calculated">"#,
                1,
            ),
        ),
        (
            "continuous parameter",
            good.replacen(
                first_param,
                r#"causality="parameter" variability="continuous" initial="exact">"#,
                1,
            ),
        ),
        (
            "input with initial",
            good.replacen(
                r#"causality="input" variability="continuous">"#,
                r#"causality="input" variability="continuous" initial="exact">"#,
                1,
            ),
        ),
        (
            "input without start",
            good.replacen(
                r#"<Real unit="rad" displayUnit="deg" start="0"/>"#,
                r#"<Real unit="rad" displayUnit="deg"/>"#,
                1,
            ),
        ),
        (
            "calculated output with start",
            good.replacen(
                r#"<Real unit="N.m"/>"#,
                r#"<Real unit="N.m" start="0"/>"#,
                1,
            ),
        ),
        (
            "undefined unit",
            good.replacen(r#"<Real unit="kg" "#, r#"<Real unit="lb" "#, 1),
        ),
        (
            "display unit of another unit",
            good.replacen(r#"displayUnit="deg""#, r#"displayUnit="deg/s""#, 1),
        ),
        (
            "duplicate value reference",
            good.replacen(r#"valueReference="1""#, r#"valueReference="0""#, 1),
        ),
        (
            "missing output in ModelStructure",
            good.replacen(
                r#"<Unknown index="31" dependencies="20 22"#,
                r#"<Unknown index="30" dependencies="20 22"#,
                1,
            ),
        ),
        (
            "no description",
            good.replacen(
                r#" description="Proportional gain of the roll (beta) loop""#,
                "",
                1,
            ),
        ),
    ];
    for (what, xml) in broken {
        assert_ne!(xml, good, "{what}: the mutation did not apply");
        assert!(
            !check("FeedbackLinearization", &xml).is_empty(),
            "{what} was not caught"
        );
    }
}
