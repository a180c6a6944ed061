//! FMI 3.0 modelDescription.xml, read with the master's own element tree (`ssp/xml.rs`), only
//! what the master uses: the `fmi` crate's FMI 3.0 schema (fmi-schema 0.8) refuses valid files,
//! among them the project's own (`<BaseUnit A="1"/>`: it expects `a`; a `unit` attribute on
//! `<Float64>`: it has none), so it is not used for FMI 3.0. Attributes and elements the master
//! does not use are ignored, as FMI allows tools to do.

use anyhow::{bail, Context, Result};

use crate::ssp::xml::{self, Element};
use crate::variables::{Causality, Value, VarInfo, VarType};

/// What the master reads of an FMI 3.0 model description.
#[derive(Debug, Clone, PartialEq)]
pub struct Md3 {
    pub fmi_version: String,
    pub model_name: String,
    pub instantiation_token: String,
    pub co_simulation: Option<Cs3>,
    pub vars: Vec<VarInfo>,
}

/// The `<CoSimulation>` element.
#[derive(Debug, Clone, PartialEq)]
pub struct Cs3 {
    pub model_identifier: String,
    pub can_handle_variable_communication_step_size: bool,
}

/// The element types FMI 3.0 allows in `<ModelVariables>`.
const TYPES: [&str; 14] = [
    "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
    "Boolean", "String", "Binary", "Clock",
];

pub fn parse(text: &str) -> Result<Md3> {
    let root = xml::parse(text)?;
    if !root.is("", "fmiModelDescription") {
        bail!(
            "{}: the root element is not <fmiModelDescription>",
            root.at()
        );
    }
    let co_simulation = match root.child("", "CoSimulation")? {
        None => None,
        Some(cs) => Some(Cs3 {
            model_identifier: cs.required("modelIdentifier")?.to_owned(),
            can_handle_variable_communication_step_size: boolean_attr(
                cs,
                "canHandleVariableCommunicationStepSize",
            )?
            .unwrap_or(false),
        }),
    };
    let mut vars = Vec::new();
    if let Some(list) = root.child("", "ModelVariables")? {
        for v in &list.children {
            vars.push(variable(v)?);
        }
    }
    Ok(Md3 {
        fmi_version: root.required("fmiVersion")?.to_owned(),
        model_name: root.required("modelName")?.to_owned(),
        instantiation_token: root.required("instantiationToken")?.to_owned(),
        co_simulation,
        vars,
    })
}

fn boolean_attr(e: &Element, name: &str) -> Result<Option<bool>> {
    match e.attr(name).map(str::trim) {
        None => Ok(None),
        Some("true" | "1") => Ok(Some(true)),
        Some("false" | "0") => Ok(Some(false)),
        Some(other) => bail!(
            "{}: {name}=\"{}\" is not a Boolean (true, false, 1 or 0)",
            e.at(),
            other.escape_debug()
        ),
    }
}

/// One variable: `<Float64>`, `<Int32>`, `<Boolean>` are Real, Integer, Boolean; every other
/// type, and an array (a `<Dimension>` child), is Other.
fn variable(v: &Element) -> Result<VarInfo> {
    if !v.ns.is_empty() || !TYPES.contains(&v.name.as_str()) {
        bail!("{}: not a variable type of FMI 3.0", v.at());
    }
    let name = v.required("name")?;
    let at = || format!("{} '{}'", v.at(), name.escape_debug());
    let vr = v.required("valueReference")?;
    let vr: u32 = vr.trim().parse().with_context(|| {
        format!(
            "{}: valueReference=\"{vr}\" is not a 32-bit unsigned integer",
            at()
        )
    })?;
    let causality = match v.attr("causality").unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        // A parameter the master never sets (it fixes array sizes).
        "structuralParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => bail!(
            "{}: causality=\"{}\" is not one of FMI 3.0's",
            at(),
            other.escape_debug()
        ),
    };
    let array = v.children.iter().any(|c| c.is("", "Dimension"));
    let ty = match v.name.as_str() {
        _ if array => VarType::Other,
        "Float64" => VarType::Real,
        "Int32" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        _ => VarType::Other,
    };
    let start = match (ty, v.attr("start")) {
        (VarType::Other, _) | (_, None) => None,
        (ty, Some(text)) => Some(
            Value::parse(ty, text)
                .with_context(|| format!("{}: start=\"{}\"", at(), text.escape_debug()))?,
        ),
    };
    Ok(VarInfo {
        name: name.to_owned(),
        vr,
        ty,
        causality,
        start,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{g}">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true" mightReturnEarlyFromDoStep="true"/>
  <UnitDefinitions><Unit name="A"><BaseUnit A="1"/></Unit><Unit name="rad"><BaseUnit rad="1"/></Unit></UnitDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="9" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="1.5" unit="rad"/>
    <Int32 name="n" valueReference="1" causality="parameter" variability="fixed" start="-3"/>
    <Boolean name="b" valueReference="2" causality="input" variability="discrete" start="true"/>
    <Float32 name="f" valueReference="3" causality="input" variability="continuous" start="1"/>
    <Float64 name="v" valueReference="4" causality="parameter" variability="fixed" start="1 2"><Dimension start="2"/></Float64>
    <Float64 name="c" valueReference="5" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="l" valueReference="6"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="0"/></ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn float64_int32_boolean_are_real_integer_boolean_and_the_rest_other() {
        let md = parse(XML).unwrap();
        assert_eq!(
            (
                md.fmi_version.as_str(),
                md.model_name.as_str(),
                md.instantiation_token.as_str()
            ),
            ("3.0", "m", "{g}")
        );
        assert_eq!(
            md.co_simulation,
            Some(Cs3 {
                model_identifier: "M".into(),
                can_handle_variable_communication_step_size: true
            })
        );
        let got: Vec<_> = md
            .vars
            .iter()
            .map(|v| (v.name.as_str(), v.vr, v.ty, v.causality, v.start))
            .collect();
        use Causality as C;
        assert_eq!(
            got,
            [
                ("time", 9, VarType::Real, C::Independent, None),
                ("x", 0, VarType::Real, C::Output, Some(Value::Real(1.5))),
                (
                    "n",
                    1,
                    VarType::Integer,
                    C::Parameter,
                    Some(Value::Integer(-3))
                ),
                (
                    "b",
                    2,
                    VarType::Boolean,
                    C::Input,
                    Some(Value::Boolean(true))
                ),
                ("f", 3, VarType::Other, C::Input, None),
                ("v", 4, VarType::Other, C::Parameter, None),
                ("c", 5, VarType::Real, C::CalculatedParameter, None),
                ("l", 6, VarType::Real, C::Local, None),
            ]
        );
    }

    #[test]
    fn bad_descriptions_are_refused_by_element_and_rule() {
        let cases = [
            (
                XML.replace(r#"valueReference="1""#, r#"valueReference="-1""#),
                "'n': valueReference=\"-1\" is not a 32-bit unsigned integer",
            ),
            (
                XML.replace(
                    r#"causality="input" variability="discrete""#,
                    r#"causality="in""#,
                ),
                "'b': causality=\"in\" is not one of FMI 3.0's",
            ),
            (
                XML.replace(r#"start="-3""#, r#"start="x""#),
                "'n': start=\"x\"",
            ),
            (
                XML.replace("<Float64 name=\"l\"", "<Real name=\"l\""),
                "<Real> (line 13): not a variable type of FMI 3.0",
            ),
            (
                XML.replace(r#" instantiationToken="{g}""#, ""),
                "the attribute instantiationToken is required",
            ),
            (
                XML.replace(
                    r#" canHandleVariableCommunicationStepSize="true""#,
                    r#" canHandleVariableCommunicationStepSize="yes""#,
                ),
                "canHandleVariableCommunicationStepSize=\"yes\" is not a Boolean",
            ),
            (
                XML.replace(r#"name="x" valueReference="0""#, r#"valueReference="0""#),
                "the attribute name is required",
            ),
        ];
        for (xml, message) in cases {
            let e = format!("{:#}", parse(&xml).unwrap_err());
            assert!(e.contains(message), "wanted '{message}' in: {e}");
        }
    }
}
