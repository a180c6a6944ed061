//! The text of SystemStructure.ssd and of the .ssv parameter sets. libcosim reads them with a
//! namespace-blind parser, so the prefixes are exactly ssd:, ssc:, ssv:, osp: and oms:.

use std::fmt::Write;

use super::{ParameterSet, System};
use crate::units::unit_definition;
use crate::xml::{base_unit_attributes, escape};
use crate::{metadata, Causality, Value};

const NAMESPACES: &str = r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="https://opensimulationplatform.com/xsd/OspModelDescription" xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd""#;

fn top_level_metadata() -> String {
    format!(
        r#"author="{}" copyright="{}" license="{}" generationTool="unicycle-fmu model-description" generationDateAndTime="{}""#,
        escape(metadata::AUTHOR),
        escape(metadata::COPYRIGHT),
        escape(metadata::LICENSE),
        metadata::GENERATION_DATE_AND_TIME
    )
}

/// `<ssc:Real unit="rad"/>` and the like.
fn type_element(
    prefix: &str,
    ty: crate::ValueType,
    unit: Option<&str>,
    value: Option<Value>,
) -> String {
    let mut attrs = String::new();
    if let Some(v) = value {
        let _ = write!(attrs, r#" value="{v}""#);
    }
    if let Some(u) = unit {
        let _ = write!(attrs, r#" unit="{}""#, escape(u));
    }
    format!("<{prefix}:{}{attrs}/>", ty.fmi_name())
}

fn units(w: &mut String, indent: &str, element: &str, names: &[&str]) {
    if names.is_empty() {
        return;
    }
    let _ = writeln!(w, "{indent}<{element}>");
    for u in names.iter().filter_map(|u| unit_definition(u)) {
        let _ = writeln!(
            w,
            r#"{indent}  <ssc:Unit name="{}"><ssc:BaseUnit{}/></ssc:Unit>"#,
            escape(u.name),
            base_unit_attributes(u.name)
        );
    }
    let _ = writeln!(w, "{indent}</{element}>");
}

fn sorted(mut v: Vec<&'static str>) -> Vec<&'static str> {
    v.sort_unstable();
    v.dedup();
    v
}

/// SystemStructure.ssd.
pub fn ssd(s: &System) -> Result<String, String> {
    let mut w = String::new();
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<ssd:SystemStructureDescription {NAMESPACES} version="1.0" name="{}" description="{}" {}>"#,
        s.identifier(),
        escape(&s.description),
        top_level_metadata()
    );
    let connections = s.connections()?;
    // Outputs, and only the inputs that are connected: fmpy.ssp (0.3.x) wires an unconnected input
    // connector to the source of the connection it looked at before.
    let declared = |c: &super::Component, p: &super::Port| {
        p.causality == Causality::Output
            || connections
                .iter()
                .any(|k| k.end_element == c.name && k.end_connector == p.name)
    };
    let _ = writeln!(w, r#"  <ssd:System name="{}">"#, s.identifier());
    let _ = writeln!(w, "    <ssd:Elements>");
    for c in &s.components {
        let _ = writeln!(
            w,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            escape(c.name),
            c.source()
        );
        let _ = writeln!(w, "        <ssd:Connectors>");
        for p in c.interface.connectors().filter(|p| declared(c, p)) {
            let _ = writeln!(
                w,
                r#"          <ssd:Connector name="{}" kind="{}">{}</ssd:Connector>"#,
                escape(p.name),
                p.causality.fmi_name(),
                type_element("ssc", p.value_type, p.unit, None)
            );
        }
        let _ = writeln!(w, "        </ssd:Connectors>");
        let sets: Vec<&ParameterSet> = s
            .parameter_sets
            .iter()
            .filter(|p| p.component == c.name)
            .collect();
        if !sets.is_empty() {
            let _ = writeln!(w, "        <ssd:ParameterBindings>");
            for set in sets {
                let _ = writeln!(
                    w,
                    r#"          <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="parameters/{}.ssv"/>"#,
                    escape(set.name)
                );
            }
            let _ = writeln!(w, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(w, "      </ssd:Component>");
    }
    let _ = writeln!(w, "    </ssd:Elements>");
    if !connections.is_empty() {
        let _ = writeln!(w, "    <ssd:Connections>");
        for c in &connections {
            let _ = writeln!(
                w,
                r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                c.start_element, c.start_connector, c.end_element, c.end_connector
            );
        }
        let _ = writeln!(w, "    </ssd:Connections>");
    }
    // OMSimulator's fixed-step master at the experiment's step (it reads no OSP annotation).
    let _ = writeln!(w, "    <ssd:Annotations>");
    let _ = writeln!(w, r#"      <ssc:Annotation type="org.openmodelica">"#);
    let _ = writeln!(
        w,
        r#"        <oms:Annotations><oms:SimulationInformation><oms:FixedStepMaster description="oms-ma" stepSize="{}"/></oms:SimulationInformation></oms:Annotations>"#,
        s.step_size
    );
    let _ = writeln!(w, "      </ssc:Annotation>");
    let _ = writeln!(w, "    </ssd:Annotations>");
    let _ = writeln!(w, "  </ssd:System>");
    let used = sorted(
        s.components
            .iter()
            .flat_map(|c| {
                c.interface
                    .connectors()
                    .filter(|p| declared(c, p))
                    .filter_map(|p| p.unit)
            })
            .collect(),
    );
    units(&mut w, "  ", "ssd:Units", &used);
    let _ = writeln!(
        w,
        r#"  <ssd:DefaultExperiment startTime="{}" stopTime="{}">"#,
        s.start_time, s.stop_time
    );
    let _ = writeln!(w, "    <ssd:Annotations>");
    let _ = writeln!(
        w,
        r#"      <ssc:Annotation type="com.opensimulationplatform">"#
    );
    let _ = writeln!(
        w,
        r#"        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{}"/></osp:Algorithm>"#,
        s.step_size
    );
    let _ = writeln!(w, "      </ssc:Annotation>");
    let _ = writeln!(w, "    </ssd:Annotations>");
    let _ = writeln!(w, "  </ssd:DefaultExperiment>");
    let _ = writeln!(w, "</ssd:SystemStructureDescription>");
    Ok(w)
}

/// One parameter set as .ssv, with `names(component, variable)` as the parameter names.
fn parameter_set<'a>(
    s: &System,
    set_name: &str,
    entries: impl Iterator<Item = (&'a ParameterSet, &'a (&'static str, Value))>,
    names: impl Fn(&str, &str) -> String,
) -> String {
    let mut w = String::new();
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<ssv:ParameterSet {NAMESPACES} version="1.0" name="{}" {}>"#,
        escape(set_name),
        top_level_metadata()
    );
    let _ = writeln!(w, "  <ssv:Parameters>");
    let mut used = Vec::new();
    for (set, (name, value)) in entries {
        let port = s
            .component(set.component)
            .and_then(|c| c.interface.port(name))
            .filter(|p| p.causality == Causality::Parameter);
        let (ty, unit) = port.map_or((crate::ValueType::Real, None), |p| (p.value_type, p.unit));
        used.extend(unit);
        let _ = writeln!(
            w,
            r#"    <ssv:Parameter name="{}">{}</ssv:Parameter>"#,
            escape(&names(set.component, name)),
            type_element("ssv", ty, unit, Some(*value))
        );
    }
    let _ = writeln!(w, "  </ssv:Parameters>");
    units(&mut w, "  ", "ssv:Units", &sorted(used));
    let _ = writeln!(w, "</ssv:ParameterSet>");
    w
}

/// The .ssv of `set`, names relative to its component (as bound in the .ssd).
pub fn ssv(s: &System, set: &ParameterSet) -> String {
    parameter_set(s, set.name, set.values.iter().map(|v| (set, v)), |_, n| {
        n.to_string()
    })
}

/// Every parameter set of the system in one .ssv under system-level names (`Plant.beta_0`):
/// what fmpy.ssp's `parameter_set` argument expects, since fmpy ignores the .ssd's bindings.
pub fn ssv_system_names(s: &System, name: &str) -> String {
    let entries = s
        .parameter_sets
        .iter()
        .flat_map(|set| set.values.iter().map(move |v| (set, v)));
    parameter_set(s, name, entries, |c, n| format!("{c}.{n}"))
}
