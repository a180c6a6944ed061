//! modelDescription.xml, element by element in the order the FMI 2.0 schema fixes.

use std::fmt::Write;

use crate::units::{unit_definition, BASE_NAMES};
use crate::{metadata, Causality, Description, Initial, Var};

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
    pub structure: &'a dyn Fn(&mut String, &[Var<S>]),
}

/// The sections in the order both schemas fix.
pub(crate) fn document<S>(d: &Description<S>, parts: Parts<S>) -> String {
    let mut x = String::new();
    (parts.header)(&mut x, d);
    unit_definitions(&mut x, &used_units(&d.variables));
    log_categories(&mut x, d.info.log_categories);
    default_experiment(&mut x, d);
    (parts.variables)(&mut x, d);
    (parts.structure)(&mut x, &d.variables);
    x.push_str("</fmiModelDescription>\n");
    x
}

fn header<S>(w: &mut String, d: &Description<S>, guid: &str) {
    let info = &d.info;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{guid}"{} numberOfEventIndicators="0">"#,
        escape(info.model_name),
        about(info),
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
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
        scalar_variable(w, vr, v, &d.defaults);
    }
    let _ = writeln!(w, "  </ModelVariables>");
}

fn scalar_variable<S>(w: &mut String, vr: usize, v: &Var<S>, defaults: &S) {
    let _ = writeln!(w, "    <ScalarVariable{}>", common_attributes(vr, v));
    let ty = v.value_type();
    let _ = writeln!(
        w,
        "      <{}{}/>",
        ty.fmi_name(),
        value_attributes(v, defaults)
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

/// unit, displayUnit, start, min and max: on FMI 2.0's type element, on FMI 3.0's variable.
pub(crate) fn value_attributes<S>(v: &Var<S>, defaults: &S) -> String {
    let mut attrs = String::new();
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

/// The value references of the InitialUnknowns (FMI 2.0 and 3.0 alike): outputs whose initial
/// value is approx or calculated, and calculated parameters.
pub(crate) fn initial_unknowns<S>(variables: &[Var<S>]) -> impl Iterator<Item = usize> + '_ {
    variables.iter().enumerate().filter_map(|(vr, v)| {
        ((v.causality == Causality::Output
            && matches!(v.initial, Some(Initial::Calculated | Initial::Approx)))
            || v.causality == Causality::CalculatedParameter)
            .then_some(vr)
    })
}

/// Outputs and InitialUnknowns (1-based indices into ModelVariables).
///
/// FMI 2.0.4 defines an output's `dependencies` "at Communication Points (CoSimulation)": what the
/// output is a function of there, an empty list meaning it depends on none of the knowns (an
/// absent attribute would mean all of them). Every output of this project's FMUs is computed in
/// fmi2DoStep (and fmi2ExitInitializationMode) only; setting an input between two steps does not
/// change it until the next step. So no output has a direct dependency: `dependencies=""` (a
/// master may read and set in any order; tests/test_model_structure.py checks it on the FMUs).
/// During initialization the calculated outputs do follow every known (inputs, parameters and
/// exact start values: the runtime recomputes them on a read after a set), which an
/// InitialUnknown without `dependencies` states.
fn model_structure<S>(w: &mut String, variables: &[Var<S>]) {
    let indexed = || variables.iter().enumerate().map(|(i, v)| (i + 1, v));
    let outputs: Vec<usize> = indexed()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i)
        .collect();
    let initial_unknowns: Vec<usize> = initial_unknowns(variables).map(|vr| vr + 1).collect();
    let _ = writeln!(w, "  <ModelStructure>");
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for i in &outputs {
            let _ = writeln!(w, r#"      <Unknown index="{i}" dependencies=""/>"#);
        }
        let _ = writeln!(w, "    </Outputs>");
    }
    if !initial_unknowns.is_empty() {
        let _ = writeln!(w, "    <InitialUnknowns>");
        for i in &initial_unknowns {
            let _ = writeln!(w, r#"      <Unknown index="{i}"/>"#);
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
}
