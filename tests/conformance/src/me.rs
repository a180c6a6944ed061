//! Shortcuts for the Model Exchange tests: an ME instance driven to a state of the standard's
//! state machine, the counts nx and ni from the model description, each ME function called with
//! well-formed arguments, and the last error message an instance logged.

use std::sync::Arc;

use crate::phase::Phase;
use crate::{
    api_and_vars, enter_initialization, expect, parse_xml, Fmi2Api, Instance, LogSink, Status, Vars,
};

/// The FMUs with a Model Exchange face: all three.
pub const ME_FMUS: [&str; 3] = ["UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy"];

/// A Model Exchange instance (fmuType 0) with the right GUID and a fresh recording logger.
pub fn instantiate_me(api: &Arc<Fmi2Api>, name: &str) -> Instance {
    let sink = LogSink::new();
    api.instantiate_model_exchange(name, &sink)
        .unwrap_or_else(|| {
            panic!(
                "fmi2Instantiate({name}, fmi2ModelExchange) returned NULL: {:?}",
                sink.records()
            )
        })
}

/// (nx, ni): the number of state derivatives in ModelStructure and numberOfEventIndicators.
pub fn counts(api: &Fmi2Api) -> (usize, usize) {
    let root = parse_xml(api.model_description()).expect("the library's XML parses");
    let nx = root
        .child("ModelStructure")
        .and_then(|s| s.child("Derivatives"))
        .map_or(0, |d| d.children_named("Unknown").count());
    let ni = root.attr("numberOfEventIndicators").map_or(0, |n| {
        n.parse().expect("numberOfEventIndicators is a number")
    });
    (nx, ni)
}

/// The value references of the continuous states, in the order of ModelStructure/Derivatives
/// (the variable each derivative's `derivative` attribute names), and of the derivatives.
pub fn states_and_derivatives(api: &Fmi2Api) -> (Vec<u32>, Vec<u32>) {
    let root = parse_xml(api.model_description()).expect("the library's XML parses");
    let svs: Vec<_> = root
        .child("ModelVariables")
        .expect("ModelVariables")
        .children_named("ScalarVariable")
        .collect();
    let vr = |index: usize| -> u32 {
        svs[index - 1]
            .attr("valueReference")
            .and_then(|v| v.parse().ok())
            .expect("a valueReference")
    };
    let mut states = Vec::new();
    let mut derivatives = Vec::new();
    if let Some(d) = root
        .child("ModelStructure")
        .and_then(|s| s.child("Derivatives"))
    {
        for u in d.children_named("Unknown") {
            let index: usize = u.attr("index").and_then(|i| i.parse().ok()).expect("index");
            let state: usize = svs[index - 1]
                .child("Real")
                .and_then(|r| r.attr("derivative"))
                .and_then(|s| s.parse().ok())
                .expect("a derivative attribute");
            derivatives.push(vr(index));
            states.push(vr(state));
        }
    }
    (states, derivatives)
}

/// The variables of an ME FMU and a Model Exchange instance of it in `phase` (Terminated from
/// EventMode; Error by an initialization that fails, the plant only: equations 2 with r > R).
/// The plant leans (beta 0.05, xi -0.03) so that its derivatives are not all zero.
pub fn me_instance_in(id: &str, name: &str, phase: Phase) -> (Vars, Instance) {
    let (api, vars) = api_and_vars(id);
    let inst = instantiate_me(&api, name);
    if phase == Phase::Instantiated {
        return (vars, inst);
    }
    if id == "UnicyclePlant" {
        let vr = [vars.vr("beta"), vars.vr("xi")];
        expect(
            &inst,
            inst.set_real(&vr, &[0.05, -0.03]),
            Status::Ok,
            "lean",
        );
    }
    enter_initialization(&inst);
    match phase {
        Phase::InitializationMode => return (vars, inst),
        Phase::Error => {
            assert_eq!(id, "UnicyclePlant", "only the plant can be made to fail");
            expect(
                &inst,
                inst.set_integer(&[vars.vr("equations")], &[2]),
                Status::Ok,
                "equations = 2",
            );
            expect(
                &inst,
                inst.set_real(&[vars.vr("r")], &[0.3]),
                Status::Ok,
                "r = 0.3",
            );
            expect(
                &inst,
                inst.exit_initialization_mode(),
                Status::Error,
                "fmi2ExitInitializationMode with r > R",
            );
            return (vars, inst);
        }
        _ => {}
    }
    expect(
        &inst,
        inst.exit_initialization_mode(),
        Status::Ok,
        "fmi2ExitInitializationMode",
    );
    match phase {
        Phase::EventMode => {}
        Phase::ContinuousTimeMode => expect(
            &inst,
            inst.enter_continuous_time_mode(),
            Status::Ok,
            "fmi2EnterContinuousTimeMode",
        ),
        Phase::Terminated => expect(&inst, inst.terminate(), Status::Ok, "fmi2Terminate"),
        p => panic!("{p:?} is not a state of Model Exchange"),
    }
    (vars, inst)
}

/// Calls the Model Exchange function `name` (an entry of `phase::ME_FUNCTIONS`) with
/// well-formed arguments of the right counts: SetTime to the start time 0, SetContinuousStates
/// to the states the instance reports (or zeros), DD of the first derivative or output along the
/// first state or input.
pub fn call_me_function(inst: &Instance, name: &str, nx: usize, ni: usize, vars: &Vars) -> Status {
    let mut x = vec![0.0; nx];
    let mut z = vec![0.0; ni];
    match name {
        "fmi2EnterEventMode" => inst.enter_event_mode(),
        "fmi2NewDiscreteStates" => inst.new_discrete_states().0,
        "fmi2EnterContinuousTimeMode" => inst.enter_continuous_time_mode(),
        "fmi2CompletedIntegratorStep" => inst.completed_integrator_step(true).0,
        "fmi2SetTime" => inst.set_time(0.0),
        "fmi2SetContinuousStates" => inst.set_continuous_states(&x),
        "fmi2GetEventIndicators" => inst.get_event_indicators(&mut z),
        "fmi2GetContinuousStates" => inst.get_continuous_states(&mut x),
        "fmi2GetDerivatives" => inst.get_derivatives(&mut x),
        "fmi2GetNominalsOfContinuousStates" => inst.get_nominals_of_continuous_states(&mut x),
        "fmi2GetDirectionalDerivative" => {
            let (states, derivatives) = states_and_derivatives(inst.api());
            let unknown = derivatives
                .first()
                .copied()
                .unwrap_or(vars.real_outputs()[0]);
            let known = states.first().copied().unwrap_or_else(|| {
                vars.list
                    .iter()
                    .find(|v| v.causality == "input")
                    .expect("an input")
                    .vr
            });
            inst.get_directional_derivative(&[unknown], &[known], &[1.0], &mut [0.0])
        }
        other => panic!("{other} is not a Model Exchange function"),
    }
}

/// The last logStatusError message of `inst` ("" if none).
pub fn last_error(inst: &Instance) -> String {
    inst.log()
        .and_then(|s| {
            s.records()
                .into_iter()
                .rev()
                .find(|r| r.category == "logStatusError")
        })
        .map(|r| r.message)
        .unwrap_or_default()
}
