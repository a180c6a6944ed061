//! The `fmi` crate's parsed FMI 2.0 model description, reduced to what the master uses (FMI
//! 3.0: [`super::md3`]).

use fmi::fmi2::schema as md;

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
