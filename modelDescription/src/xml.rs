//! modelDescription.xml, element by element in the order the FMI 2.0 schema fixes.

use std::fmt::Write;

use crate::units::{unit_definition, BASE_NAMES};
use crate::{Causality, Description, Initial, Value, Variability};

/// The modelDescription.xml of `d`.
pub fn model_description_xml<S>(d: &Description<S>) -> String {
    d.xml()
}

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

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

pub(crate) fn render<S>(d: &Description<S>, guid: &str) -> String {
    let info = &d.info;
    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" version="{}" generationTool="unicycle-fmu model-description" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        escape(info.model_name),
        guid,
        escape(info.description),
        escape(info.version)
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        info.model_identifier
    );

    let mut units: Vec<&str> = d.variables.iter().filter_map(|v| v.unit).collect();
    units.sort_unstable();
    units.dedup();
    if !units.is_empty() {
        let _ = writeln!(w, "  <UnitDefinitions>");
        for u in units.iter().filter_map(|u| unit_definition(u)) {
            let _ = writeln!(w, r#"    <Unit name="{}">"#, escape(u.name));
            let exps: String = BASE_NAMES
                .iter()
                .zip(u.base)
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| format!(r#" {n}="{e}""#))
                .collect();
            let _ = writeln!(w, "      <BaseUnit{exps}/>");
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

    if !info.log_categories.is_empty() {
        let _ = writeln!(w, "  <LogCategories>");
        for (name, desc) in info.log_categories {
            let _ = writeln!(
                w,
                r#"    <Category name="{}" description="{}"/>"#,
                escape(name),
                escape(desc)
            );
        }
        let _ = writeln!(w, "  </LogCategories>");
    }

    let e = &info.default_experiment;
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        e.start_time, e.stop_time, e.tolerance, e.step_size
    );

    let _ = writeln!(w, "  <ModelVariables>");
    for (vr, v) in d.variables.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", vr + 1);
        let _ = write!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{vr}" description="{}" causality="{}" variability="{}""#,
            escape(v.name),
            escape(v.description),
            causality(v.causality),
            variability(v.variability)
        );
        // Inputs carry no `initial`; neither does a parameter's default (exact) need spelling out,
        // but writing it keeps every combination explicit for readers and validators.
        if let Some(i) = v.initial.filter(|_| v.causality != Causality::Input) {
            let _ = write!(w, r#" initial="{}""#, initial(i));
        }
        let _ = writeln!(w, ">");
        let mut attrs = String::new();
        if let Some(u) = v.unit {
            let _ = write!(attrs, r#" unit="{}""#, escape(u));
        }
        if let Some(u) = v.display_unit {
            let _ = write!(attrs, r#" displayUnit="{}""#, escape(u));
        }
        if v.has_start() {
            match v.get(&d.defaults) {
                Value::Real(s) => {
                    let _ = write!(attrs, r#" start="{s}""#);
                }
                Value::Integer(s) => {
                    let _ = write!(attrs, r#" start="{s}""#);
                }
                Value::Boolean(s) => {
                    let _ = write!(attrs, r#" start="{s}""#);
                }
            }
        }
        let (min, max) = v.bounds();
        let tag = match v.value_type() {
            crate::ValueType::Real => "Real",
            crate::ValueType::Integer => "Integer",
            crate::ValueType::Boolean => "Boolean",
        };
        if tag != "Boolean" {
            let int = tag == "Integer";
            for (name, bound) in [("min", min), ("max", max)] {
                if let Some(b) = bound {
                    if int {
                        let _ = write!(attrs, r#" {name}="{}""#, b as i64);
                    } else {
                        let _ = write!(attrs, r#" {name}="{b}""#);
                    }
                }
            }
        }
        let _ = writeln!(w, "      <{tag}{attrs}/>");
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");

    let index_of = |name: &str| {
        d.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i + 1)
            .unwrap_or_else(|| panic!("dependency on unknown variable {name}"))
    };
    let outputs: Vec<_> = d
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    let initial_unknowns: Vec<_> = d
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Calculated | Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    let _ = writeln!(w, "  <ModelStructure>");
    if !outputs.is_empty() {
        let _ = writeln!(w, "    <Outputs>");
        for (i, v) in &outputs {
            let deps: Vec<String> = v
                .dependencies
                .iter()
                .map(|n| index_of(n).to_string())
                .collect();
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                i + 1,
                deps.join(" ")
            );
        }
        let _ = writeln!(w, "    </Outputs>");
    }
    if !initial_unknowns.is_empty() {
        let _ = writeln!(w, "    <InitialUnknowns>");
        for (i, _) in &initial_unknowns {
            let _ = writeln!(w, r#"      <Unknown index="{}"/>"#, i + 1);
        }
        let _ = writeln!(w, "    </InitialUnknowns>");
    }
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}
