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
