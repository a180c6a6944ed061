//! The Model Exchange state machine of the three FMUs (FMI 2.0.4, section 3.2.3): the standard
//! lifecycle, every ME function in every state against the independent table of
//! `conformance::phase::ME_FUNCTIONS`, functions of one interface refused in an instance of the
//! other by name, and an fmuType that is neither interface refused by name.
#![forbid(unsafe_code)]

use conformance::me::*;
use conformance::phase::{Phase, CS_ONLY_FUNCTIONS, ME_FUNCTIONS, ME_TERMINABLE, MODEL_EXCHANGE};
use conformance::*;

#[test]
fn a_model_exchange_instance_goes_through_the_standard_lifecycle() {
    for id in ME_FMUS {
        let api = api(id);
        let (nx, ni) = counts(&api);
        let (vars, inst) = me_instance_in(id, "lifecycle", Phase::EventMode);
        // Event iteration at the start: nothing discrete, no time event, no stop.
        let (s, info) = inst.new_discrete_states();
        expect(&inst, s, Status::Ok, "fmi2NewDiscreteStates");
        assert_eq!(
            info,
            EventInfo::default(),
            "{id}: fmi2EventInfo after initialization"
        );
        expect(
            &inst,
            inst.enter_continuous_time_mode(),
            Status::Ok,
            "fmi2EnterContinuousTimeMode",
        );
        let mut x = vec![f64::NAN; nx];
        expect(
            &inst,
            inst.get_continuous_states(&mut x),
            Status::Ok,
            "fmi2GetContinuousStates",
        );
        assert!(x.iter().all(|v| v.is_finite()), "{id}: x = {x:?}");
        // One explicit Euler step of 1 ms, as an integrator would take it.
        let mut dx = vec![f64::NAN; nx];
        expect(
            &inst,
            inst.get_derivatives(&mut dx),
            Status::Ok,
            "fmi2GetDerivatives",
        );
        let x1: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + 1e-3 * d).collect();
        expect(&inst, inst.set_time(1e-3), Status::Ok, "fmi2SetTime");
        expect(
            &inst,
            inst.set_continuous_states(&x1),
            Status::Ok,
            "fmi2SetContinuousStates",
        );
        let mut z = vec![f64::NAN; ni];
        expect(
            &inst,
            inst.get_event_indicators(&mut z),
            Status::Ok,
            "fmi2GetEventIndicators",
        );
        assert!(
            z.iter().all(|v| *v > 0.0),
            "{id}: upright, the indicators are > 0: {z:?}"
        );
        let (s, end) = inst.completed_integrator_step(true);
        expect(&inst, s, Status::Ok, "fmi2CompletedIntegratorStep");
        assert_eq!(end, StepEnd::default(), "{id}: no event, no stop");
        let mut back = vec![f64::NAN; nx];
        expect(
            &inst,
            inst.get_continuous_states(&mut back),
            Status::Ok,
            "states read back",
        );
        assert_eq!(
            bits(&back),
            bits(&x1),
            "{id}: the states set are the states read"
        );
        if nx > 0 {
            let theta = inst.reals(&[vars.vr("theta")]).expect("theta");
            assert_eq!(theta[0], x1[0], "{id}: the first state is the output theta");
        }
        // A second event, then continuous time again, then the end.
        expect(
            &inst,
            inst.enter_event_mode(),
            Status::Ok,
            "fmi2EnterEventMode",
        );
        let (s, info) = inst.new_discrete_states();
        expect(&inst, s, Status::Ok, "fmi2NewDiscreteStates at an event");
        assert!(
            !info.terminate_simulation && !info.new_discrete_states_needed,
            "{id}: {info:?}"
        );
        expect(
            &inst,
            inst.enter_continuous_time_mode(),
            Status::Ok,
            "back to continuous time",
        );
        expect(
            &inst,
            inst.terminate(),
            Status::Ok,
            "fmi2Terminate from ContinuousTimeMode",
        );
        // Terminated: states and derivatives stay readable; nothing moves any more.
        expect(
            &inst,
            inst.get_derivatives(&mut dx),
            Status::Ok,
            "fmi2GetDerivatives, terminated",
        );
        assert_eq!(
            inst.set_time(2e-3),
            Status::Error,
            "{id}: fmi2SetTime after fmi2Terminate"
        );
        assert_eq!(inst.terminate(), Status::Error, "{id}: fmi2Terminate twice");
        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset");
        initialize(&inst);
        expect(
            &inst,
            inst.enter_continuous_time_mode(),
            Status::Ok,
            "after reset: ME again",
        );
        assert_log_clean(&inst);
    }
}

/// The state names in the runtime's message "(allowed in: [A, B])", parsed.
fn allowed_in(message: &str) -> Vec<String> {
    let list = message
        .split("(allowed in: [")
        .nth(1)
        .and_then(|t| t.split(']').next())
        .unwrap_or_else(|| panic!("no allowed list in {message:?}"));
    list.split(", ")
        .filter(|s| !s.is_empty())
        .map(String::from)
        .collect()
}

#[test]
fn every_model_exchange_function_in_every_state_follows_the_standards_table() {
    let mut refused = 0;
    let mut answered = 0;
    // Every disagreement with the standard, reported together.
    let mut wrong = Vec::new();
    for id in ME_FMUS {
        let api = api(id);
        let (nx, ni) = counts(&api);
        for &phase in MODEL_EXCHANGE {
            if phase == Phase::Error && id != "UnicyclePlant" {
                continue; // no admissible values make the controller's initialization fail
            }
            for (name, allowed) in ME_FUNCTIONS {
                // A fresh instance per call: a legal call may change the state.
                let (vars, inst) = me_instance_in(id, "table", phase);
                let sink = inst.log().unwrap().clone();
                sink.clear();
                let s = call_me_function(&inst, name, nx, ni, &vars);
                let what = format!("{id}: {name} in {phase:?}");
                if allowed.contains(&phase) {
                    if s == Status::Error {
                        wrong.push(format!("{what}: refused: {:?}", last_error(&inst)));
                    }
                    answered += 1;
                    continue;
                }
                if s != Status::Error {
                    wrong.push(format!("{what}: answered {s:?}, not refused"));
                    continue;
                }
                let message = last_error(&inst);
                if !message.starts_with(&format!("{name} is not allowed in state {phase:?}")) {
                    wrong.push(format!("{what}: message {message:?}"));
                }
                if name != "fmi2GetDirectionalDerivative" && phase == Phase::Instantiated {
                    // The runtime's own list of legal states equals the standard's.
                    let mut want: Vec<String> = allowed.iter().map(|p| format!("{p:?}")).collect();
                    let mut got = allowed_in(&message);
                    want.sort();
                    got.sort();
                    if got != want {
                        wrong.push(format!(
                            "{id}: {name}: the runtime allows {got:?}, the standard {want:?}"
                        ));
                    }
                }
                refused += 1;
                // A refusal changes nothing: the instance still answers in its state.
                if phase == Phase::EventMode {
                    expect(&inst, inst.enter_continuous_time_mode(), Status::Ok, &what);
                }
            }
        }
        // fmi2Terminate: only from EventMode and ContinuousTimeMode.
        for &phase in MODEL_EXCHANGE {
            if phase == Phase::Error && id != "UnicyclePlant" {
                continue;
            }
            let (_, inst) = me_instance_in(id, "terminate", phase);
            let s = inst.terminate();
            let want = if ME_TERMINABLE.contains(&phase) {
                Status::Ok
            } else {
                Status::Error
            };
            if s != want {
                let m = last_error(&inst);
                wrong.push(format!("{id}: fmi2Terminate in {phase:?}: {s:?}, {m:?}"));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} disagreements with FMI 2.0.4 section 3.2.3:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    println!("{answered} legal calls answered, {refused} illegal ones refused");
    assert!(
        answered > 40 && refused > 60,
        "{answered} answered, {refused} refused"
    );
}

/// The message the runtime gives for a function of `only` called in an instance of `instance`.
fn assert_wrong_interface(inst: &Instance, s: Status, name: &str, only: &str, instance: &str) {
    assert_eq!(s, Status::Error, "{name} in a {instance} instance");
    let m = last_error(inst);
    assert!(
        m.contains(name) && m.contains(&format!("{only} only")) && m.contains(instance),
        "{name} in a {instance} instance: {m:?}"
    );
}

#[test]
fn a_function_of_one_interface_is_refused_in_an_instance_of_the_other() {
    for id in ME_FMUS {
        let (vars, inst) = me_instance_in(id, "me", Phase::EventMode);
        let out = vars.real_outputs()[0];
        let input = real_inputs(&vars)[0];
        for name in CS_ONLY_FUNCTIONS {
            let s = match name {
                "fmi2SetRealInputDerivatives" => {
                    inst.set_real_input_derivatives(&[input], &[1], &[0.5])
                }
                "fmi2GetRealOutputDerivatives" => {
                    inst.get_real_output_derivatives(&[out], &[1], &mut [0.0])
                }
                "fmi2DoStep" => inst.do_step(0.0, 1e-3, true),
                "fmi2CancelStep" => inst.cancel_step(),
                "fmi2GetStatus" => inst.get_status(0).0,
                "fmi2GetRealStatus" => inst.get_real_status(2).0,
                "fmi2GetIntegerStatus" => inst.get_integer_status(0).0,
                "fmi2GetBooleanStatus" => inst.get_boolean_status(3).0,
                "fmi2GetStringStatus" => inst.get_string_status(0).0,
                other => panic!("{other}"),
            };
            assert_wrong_interface(&inst, s, name, "CoSimulation", "ModelExchange");
        }
        // Still in EventMode and usable.
        expect(
            &inst,
            inst.enter_continuous_time_mode(),
            Status::Ok,
            "after the refusals",
        );
    }
    for (id, _) in FMUS {
        let (vars, inst) = initialized_instance(id, "cs");
        let api = api(id);
        let (nx, ni) = counts(&api);
        for (name, _) in ME_FUNCTIONS {
            if name == "fmi2GetDirectionalDerivative" {
                continue; // common to both interfaces
            }
            let s = call_me_function(&inst, name, nx, ni, &vars);
            assert_wrong_interface(&inst, s, name, "ModelExchange", "CoSimulation");
        }
        expect(
            &inst,
            inst.do_step(0.0, 1e-3, true),
            Status::Ok,
            "a step after the refusals",
        );
        assert_log_clean(&inst);
    }
}

#[test]
fn an_fmu_type_of_neither_interface_is_refused() {
    // fmuType neither 0 nor 1 is refused by every FMU, naming the value.
    for (id, _) in FMUS {
        let api = api(id);
        let guid = api.guid();
        let sink = LogSink::new();
        let inst = api.instantiate(InstantiateArgs {
            instance_name: Some("two"),
            fmu_type: 2,
            guid: Some(&guid),
            resource_location: None,
            callbacks: Callbacks::Recording(sink.clone()),
            visible: false,
            logging_on: false,
        });
        assert!(inst.is_none(), "{id}: fmuType 2 accepted");
        assert!(
            sink.records()
                .iter()
                .any(|r| r.message.contains("fmuType = 2")),
            "{id}: {:?}",
            sink.records()
        );
    }
}
