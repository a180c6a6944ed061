//! The `fmi` crate's parsed model descriptions (FMI 2.0 and 3.0), reduced to what the master
//! uses.

use fmi::fmi2::schema as md;
use fmi::fmi3::schema as md3;
use md3::{AbstractVariableTrait, ArrayableVariableTrait, InitializableVariableTrait};

use crate::variables::{Causality, FmuInfo, Value, VarInfo, VarType};

pub fn fmu_info(instance: &str, description: &md::Fmi2ModelDescription) -> FmuInfo {
    FmuInfo {
        instance: instance.to_owned(),
        vars: description.get_model_variables().map(variable).collect(),
    }
}

fn variable(sv: &md::ScalarVariable) -> VarInfo {
    let (ty, start) = match &sv.elem {
        md::ScalarVariableElement::Real(r) => (VarType::Real, r.start.map(Value::Real)),
        md::ScalarVariableElement::Integer(i) => (VarType::Integer, i.start.map(Value::Integer)),
        md::ScalarVariableElement::Boolean(b) => (VarType::Boolean, b.start.map(Value::Boolean)),
        md::ScalarVariableElement::String | md::ScalarVariableElement::Enumeration => {
            (VarType::Other, None)
        }
    };
    let causality = match sv.causality {
        md::Causality::Parameter => Causality::Parameter,
        md::Causality::CalculatedParameter => Causality::CalculatedParameter,
        md::Causality::Input => Causality::Input,
        md::Causality::Output => Causality::Output,
        md::Causality::Local => Causality::Local,
        md::Causality::Independent => Causality::Independent,
    };
    VarInfo {
        name: sv.name.clone(),
        vr: sv.value_reference,
        ty,
        causality,
        start,
    }
}

/// The variables of an FMI 3.0 model description: `<Float64>`, `<Int32>` and `<Boolean>` are the
/// master's Real, Integer and Boolean; every other type, and an array (a `<Dimension>`), is
/// listed as Other (never connected, not settable). The `independent` variable (time) keeps
/// its causality, which no connection, `--set` or output column accepts.
pub fn fmu_info3(instance: &str, description: &md3::Fmi3ModelDescription) -> FmuInfo {
    FmuInfo {
        instance: instance.to_owned(),
        vars: {
            let variables = &description.model_variables;
            let all = variables.variables.iter().zip(variables.iter_abstract());
            all.map(|(v, a)| variable3(v, a)).collect()
        },
    }
}

fn variable3(v: &md3::Variable, a: &dyn AbstractVariableTrait) -> VarInfo {
    fn first<T: Copy>(start: Option<&[T]>) -> Option<T> {
        start.and_then(|s| s.first().copied())
    }
    let (ty, start, scalar) = match v {
        md3::Variable::Float64(x) => (
            VarType::Real,
            first(x.start()).map(Value::Real),
            x.dimensions().is_empty(),
        ),
        md3::Variable::Int32(x) => (
            VarType::Integer,
            first(x.start()).map(Value::Integer),
            x.dimensions().is_empty(),
        ),
        md3::Variable::Boolean(x) => (
            VarType::Boolean,
            first(x.start()).map(Value::Boolean),
            x.dimensions().is_empty(),
        ),
        _ => (VarType::Other, None, true),
    };
    let (ty, start) = if scalar {
        (ty, start)
    } else {
        (VarType::Other, None)
    };
    let causality = match a.causality() {
        md3::Causality::Parameter => Causality::Parameter,
        md3::Causality::CalculatedParameter => Causality::CalculatedParameter,
        md3::Causality::Input => Causality::Input,
        md3::Causality::Output => Causality::Output,
        md3::Causality::Local | md3::Causality::Dependent => Causality::Local,
        md3::Causality::Independent => Causality::Independent,
        // structuralParameter: a parameter the master never sets (arrays' sizes).
        md3::Causality::StructuralParameter => Causality::CalculatedParameter,
    };
    VarInfo {
        name: a.name().to_owned(),
        vr: a.value_reference(),
        ty,
        causality,
        start,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi::schema::traits::FmiModelDescription;

    #[test]
    fn fmi3_float64_int32_boolean_are_real_integer_boolean_and_the_rest_other() {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{g}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <Float64 name="time" valueReference="9" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="1.5"/>
    <Int32 name="n" valueReference="1" causality="parameter" variability="fixed" start="-3"/>
    <Boolean name="b" valueReference="2" causality="input" variability="discrete" start="true"/>
    <Float32 name="f" valueReference="3" causality="input" variability="continuous" start="1"/>
    <Float64 name="v" valueReference="4" causality="parameter" variability="fixed" start="1 2"><Dimension start="2"/></Float64>
    <Float64 name="c" valueReference="5" causality="calculatedParameter" variability="fixed"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="0"/></ModelStructure>
</fmiModelDescription>
"#;
        let md = md3::Fmi3ModelDescription::deserialize(xml).unwrap();
        let info = fmu_info3("inst", &md);
        assert_eq!(info.instance, "inst");
        let got: Vec<_> = info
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
            ]
        );
    }
}
