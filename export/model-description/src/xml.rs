//! modelDescription.xml, element by element in the order the FMI 2.0 schema fixes.

use std::fmt::Write;

use crate::units::{unit_definition, BASE_NAMES};
use crate::{metadata, Causality, Description, Unknown, Var};

pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

pub(crate) fn render<S>(d: &Description<S>, guid: &str) -> String {
    let parts = Parts {
        header: &|w, d| header(w, d, guid),
        variables: &model_variables,
        structure: &model_structure,
    };
    document(d, parts)
}

/// What a version writes its own way; the rest of the document is the same in FMI 2.0 and 3.0.
pub(crate) struct Parts<'a, S> {
    pub header: &'a dyn Fn(&mut String, &Description<S>),
    pub variables: &'a dyn Fn(&mut String, &Description<S>),
    pub structure: &'a dyn Fn(&mut String, &Description<S>),
}

/// The sections in the order both schemas fix.
pub(crate) fn document<S>(d: &Description<S>, parts: Parts<S>) -> String {
    let mut x = String::new();
    (parts.header)(&mut x, d);
    unit_definitions(&mut x, &used_units(&d.variables));
    log_categories(&mut x, d.info.log_categories);
    default_experiment(&mut x, d);
    (parts.variables)(&mut x, d);
    (parts.structure)(&mut x, d);
    x.push_str("</fmiModelDescription>\n");
    x
}

fn header<S>(w: &mut String, d: &Description<S>, guid: &str) {
    let info = &d.info;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{guid}"{} numberOfEventIndicators="{}">"#,
        escape(info.model_name),
        about(info),
        d.event_indicators,
    );
    // One binary, one model identifier, both interfaces (as modelica/Reference-FMUs do).
    let me = d.model_exchange;
    if me {
        let _ = writeln!(
            w,
            r#"  <ModelExchange modelIdentifier="{}" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>"#,
            info.model_identifier
        );
    }
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="{me}"/>"#,
        info.model_identifier
    );
}

/// description .. variableNamingConvention of the root element, FMI 2.0 and 3.0 alike.
pub(crate) fn about(info: &crate::ModelInfo) -> String {
    format!(
        r#" description="{}" author="{}" version="{}" copyright="{}" license="{}" generationTool="unicycle-fmu model-description" generationDateAndTime="{}" variableNamingConvention="flat""#,
        escape(info.description),
        escape(metadata::AUTHOR),
        escape(info.version),
        escape(metadata::COPYRIGHT),
        escape(metadata::LICENSE),
        metadata::GENERATION_DATE_AND_TIME,
    )
}

/// The units of `variables`, sorted, each once.
pub(crate) fn used_units<S>(variables: &[Var<S>]) -> Vec<&'static str> {
    let mut units: Vec<&str> = variables.iter().filter_map(|v| v.unit).collect();
    units.sort_unstable();
    units.dedup();
    units
}

/// The SI base-unit exponents of `unit` as XML attributes (` kg="1" m="2"`).
pub(crate) fn base_unit_attributes(unit: &str) -> String {
    let Some(u) = unit_definition(unit) else {
        return String::new();
    };
    BASE_NAMES
        .iter()
        .zip(u.base)
        .filter(|(_, e)| *e != 0)
        .map(|(n, e)| format!(r#" {n}="{e}""#))
        .collect()
}

pub(crate) fn unit_definitions(w: &mut String, units: &[&str]) {
    if units.is_empty() {
        return;
    }
    let _ = writeln!(w, "  <UnitDefinitions>");
    for u in units.iter().filter_map(|u| unit_definition(u)) {
        let _ = writeln!(w, r#"    <Unit name="{}">"#, escape(u.name));
        let _ = writeln!(w, "      <BaseUnit{}/>", base_unit_attributes(u.name));
        for (name, factor) in u.display {
            let _ = writeln!(
                w,
                r#"      <DisplayUnit name="{}" factor="{factor}"/>"#,
                escape(name)
            );
        }
        let _ = writeln!(w, "    </Unit>");
    }
    let _ = writeln!(w, "  </UnitDefinitions>");
}

pub(crate) fn log_categories(w: &mut String, categories: &[(&str, &str)]) {
    if categories.is_empty() {
        return;
    }
    let _ = writeln!(w, "  <LogCategories>");
    for (name, desc) in categories {
        let _ = writeln!(
            w,
            r#"    <Category name="{}" description="{}"/>"#,
            escape(name),
            escape(desc)
        );
    }
    let _ = writeln!(w, "  </LogCategories>");
}

pub(crate) fn default_experiment<S>(w: &mut String, d: &Description<S>) {
    let e = &d.info.default_experiment;
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        e.start_time, e.stop_time, e.tolerance, e.step_size
    );
}

fn model_variables<S>(w: &mut String, d: &Description<S>) {
    let _ = writeln!(w, "  <ModelVariables>");
    for (vr, v) in d.variables.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", vr + 1);
        // FMI 2.0 refers to a state by its 1-based index.
        let state = v
            .derivative_of
            .and_then(|s| d.value_reference(s))
            .map(|s| s + 1);
        scalar_variable(w, vr, v, &d.defaults, state);
    }
    let _ = writeln!(w, "  </ModelVariables>");
}

fn scalar_variable<S>(w: &mut String, vr: usize, v: &Var<S>, defaults: &S, state: Option<u32>) {
    let _ = writeln!(w, "    <ScalarVariable{}>", common_attributes(vr, v));
    let ty = v.value_type();
    let _ = writeln!(
        w,
        "      <{}{}/>",
        ty.fmi_name(),
        value_attributes(v, defaults, state)
    );
    let _ = writeln!(w, "    </ScalarVariable>");
}

/// name, valueReference, description, causality, variability and initial: the attributes of an
/// FMI 2.0 ScalarVariable and of an FMI 3.0 typed variable alike.
pub(crate) fn common_attributes<S>(vr: usize, v: &Var<S>) -> String {
    let mut a = format!(
        r#" name="{}" valueReference="{vr}" description="{}" causality="{}" variability="{}""#,
        escape(v.name),
        escape(v.description),
        v.causality.fmi_name(),
        v.variability.fmi_name()
    );
    // Inputs carry no `initial`; a parameter's (exact) is written anyway, so that every
    // combination stands explicit for readers and validators.
    if let Some(i) = v.initial.filter(|_| v.causality != Causality::Input) {
        let _ = write!(a, r#" initial="{}""#, i.fmi_name());
    }
    a
}

/// derivative, unit, displayUnit, start, min and max: on FMI 2.0's type element, on FMI 3.0's
/// variable; `state` is how the version refers to the state a derivative belongs to.
pub(crate) fn value_attributes<S>(v: &Var<S>, defaults: &S, state: Option<u32>) -> String {
    let mut attrs = String::new();
    if let Some(s) = state {
        let _ = write!(attrs, r#" derivative="{s}""#);
    }
    if let Some(u) = v.unit {
        let _ = write!(attrs, r#" unit="{}""#, escape(u));
    }
    if let Some(u) = v.display_unit {
        let _ = write!(attrs, r#" displayUnit="{}""#, escape(u));
    }
    if v.has_start() {
        let _ = write!(attrs, r#" start="{}""#, v.get(defaults));
    }
    let (min, max) = v.check.bounds();
    for (name, bound) in [("min", min), ("max", max)] {
        if let Some(b) = bound {
            let _ = write!(attrs, r#" {name}="{b}""#);
        }
    }
    attrs
}

/// `dependencies` and `dependenciesKind` of an unknown (every dependency of this project's
/// models is "dependent": none is a constant factor); nothing for "depends on every known".
/// `index` turns a value reference into the version's reference (FMI 2.0: its 1-based index).
pub(crate) fn dependency_attributes(u: &Unknown, index: impl Fn(usize) -> usize) -> String {
    let Some(deps) = &u.dependencies else {
        return String::new();
    };
    if deps.is_empty() {
        return r#" dependencies="""#.into();
    }
    let list: Vec<String> = deps.iter().map(|&d| index(d).to_string()).collect();
    let kinds = vec!["dependent"; deps.len()].join(" ");
    format!(
        r#" dependencies="{}" dependenciesKind="{kinds}""#,
        list.join(" ")
    )
}

/// Outputs, Derivatives and InitialUnknowns (1-based indices into ModelVariables), as the
/// declarations give them (`structure.rs`). An output's dependencies hold in both interfaces: in
/// co-simulation at a communication point an input set after the step changes the outputs that
/// depend on it at the next read (the runtime recomputes them), and the states a value depends on
/// are the ones the step ended with.
fn model_structure<S>(w: &mut String, d: &Description<S>) {
    let s = &d.structure;
    let index = |vr: usize| vr + 1;
    let _ = writeln!(w, "  <ModelStructure>");
    for (element, unknowns) in [
        ("Outputs", &s.outputs),
        ("Derivatives", &s.derivatives),
        ("InitialUnknowns", &s.initial_unknowns),
    ] {
        if unknowns.is_empty() {
            continue;
        }
        let _ = writeln!(w, "    <{element}>");
        for u in unknowns {
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}"{}/>"#,
                index(u.vr),
                dependency_attributes(u, index)
            );
        }
        let _ = writeln!(w, "    </{element}>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
}
