//! The FMI 3.0 modelDescription.xml of the same declarations as the FMI 2.0 one (`xml.rs`), in
//! the order the FMI 3.0 schema fixes: typed variable elements (`<Float64>`, `<Int32>`,
//! `<Boolean>`) with the value reference of the FMI 2.0 description, the one `independent`
//! variable `time` after them (value reference = the number of declared variables), the event
//! indicators after it (FMI 3.0 declares them as variables), and a ModelStructure by value
//! reference. Units, log categories and the default experiment are
//! written as for FMI 2.0. The instantiationToken is the FMI 2.0 GUID: both come from one
//! description.

use std::fmt::Write;

use crate::xml::{
    about, common_attributes, dependency_attributes, document, escape, value_attributes, Parts,
};
use crate::{Description, ValueType, Var};

pub(crate) fn render<S>(d: &Description<S>) -> String {
    let parts = Parts {
        header: &header,
        variables: &model_variables,
        structure: &model_structure,
    };
    document(d, parts)
}

fn header<S>(w: &mut String, d: &Description<S>) {
    let info = &d.info;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{}"{}>"#,
        escape(info.model_name),
        d.guid,
        about(info),
    );
    // One binary, one model identifier, both interfaces, as in FMI 2.0. The directional and
    // adjoint derivatives come from the same exact tangents; a fall inside a step returns early.
    let me = d.model_exchange;
    if me {
        let _ = writeln!(
            w,
            r#"  <ModelExchange modelIdentifier="{}" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>"#,
            info.model_identifier
        );
    }
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="{me}" providesAdjointDerivatives="{me}" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>"#,
        info.model_identifier
    );
}

/// The value reference of event indicator `k` in FMI 3.0: after `time`.
pub fn event_indicator_vr<S>(d: &Description<S>, k: usize) -> usize {
    d.variables.len() + 1 + k
}

fn element(ty: ValueType) -> &'static str {
    match ty {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
    }
}

fn model_variables<S>(w: &mut String, d: &Description<S>) {
    let _ = writeln!(w, "  <ModelVariables>");
    for (vr, v) in d.variables.iter().enumerate() {
        let state = v.derivative_of.and_then(|s| d.value_reference(s));
        variable(w, vr, v, &d.defaults, state);
    }
    let _ = writeln!(
        w,
        r#"    <Float64 name="time" valueReference="{}" description="Simulation time" causality="independent" variability="continuous"/>"#,
        d.variables.len()
    );
    for (k, (name, description)) in d.event_indicator_names.iter().enumerate() {
        let _ = writeln!(
            w,
            r#"    <Float64 name="{}" valueReference="{}" description="{}" causality="local" variability="continuous" initial="calculated"/>"#,
            escape(name),
            event_indicator_vr(d, k),
            escape(description)
        );
    }
    let _ = writeln!(w, "  </ModelVariables>");
}

fn variable<S>(w: &mut String, vr: usize, v: &Var<S>, defaults: &S, state: Option<u32>) {
    let _ = writeln!(
        w,
        "    <{}{}{}/>",
        element(v.value_type()),
        common_attributes(vr, v),
        value_attributes(v, defaults, state)
    );
}

/// The same Outputs, derivatives and InitialUnknowns as FMI 2.0's (`xml::model_structure`), by
/// value reference.
fn model_structure<S>(w: &mut String, d: &Description<S>) {
    let s = &d.structure;
    let _ = writeln!(w, "  <ModelStructure>");
    for (element, unknowns) in [
        ("Output", &s.outputs),
        ("ContinuousStateDerivative", &s.derivatives),
        ("InitialUnknown", &s.initial_unknowns),
    ] {
        for u in unknowns {
            let _ = writeln!(
                w,
                r#"    <{element} valueReference="{}"{}/>"#,
                u.vr,
                dependency_attributes(u, |vr| vr)
            );
        }
    }
    for k in 0..d.event_indicators {
        let _ = writeln!(
            w,
            r#"    <EventIndicator valueReference="{}"/>"#,
            event_indicator_vr(d, k)
        );
    }
    let _ = writeln!(w, "  </ModelStructure>");
}
