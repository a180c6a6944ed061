//! The Model Exchange face of the plant against bad input (NULL arrays, wrong counts, non-finite
//! values, a bad time, NULL out-pointers, bad directional-derivative references: each refused by
//! name, nothing written, the instance usable after) and for its behaviour: the derivatives are
//! the right-hand side at the states set, the event indicators are the fall margins, the fall
//! stops the simulation with a message, inputs act in continuous time, FMU states round-trip in
//! EventMode and ContinuousTimeMode and do not cross to a co-simulation instance.
#![forbid(unsafe_code)]

use conformance::me::*;
use conformance::phase::Phase;
use conformance::*;

const PLANT: &str = "UnicyclePlant";

#[track_caller]
fn refused(inst: &Instance, s: Status, parts: &[&str]) {
    assert_eq!(s, Status::Error, "not refused ({parts:?})");
    let m = last_error(inst);
    for p in parts {
        assert!(m.contains(p), "{m:?} does not name {p:?}");
    }
}

/// The derivatives, asserted fmi2OK.
#[track_caller]
fn derivatives(inst: &Instance, nx: usize) -> Vec<f64> {
    let mut dx = vec![f64::NAN; nx];
    expect(
        inst,
        inst.get_derivatives(&mut dx),
        Status::Ok,
        "fmi2GetDerivatives",
    );
    dx
}

#[track_caller]
fn states(inst: &Instance, nx: usize) -> Vec<f64> {
    let mut x = vec![f64::NAN; nx];
    expect(
        inst,
        inst.get_continuous_states(&mut x),
        Status::Ok,
        "fmi2GetContinuousStates",
    );
    x
}

#[test]
fn bad_arrays_counts_values_and_times_are_refused_by_name() {
    let api = api(PLANT);
    let (nx, ni) = counts(&api);
    assert_eq!((nx, ni), (8, 2));
    let (state_vrs, _) = states_and_derivatives(&api);
    let (vars, inst) = me_instance_in(PLANT, "bad", Phase::ContinuousTimeMode);
    let x0 = states(&inst, nx);
    let d0 = derivatives(&inst, nx);
    let name = |i: usize| vars.by_vr(state_vrs[i]).expect("a state").name.clone();

    refused(
        &inst,
        inst.set_continuous_states_raw(None, nx),
        &["fmi2SetContinuousStates"],
    );
    refused(
        &inst,
        inst.get_derivatives_raw(None, nx),
        &["fmi2GetDerivatives"],
    );
    refused(
        &inst,
        inst.get_event_indicators_raw(None, ni),
        &["fmi2GetEventIndicators"],
    );
    refused(
        &inst,
        inst.get_continuous_states_raw(None, nx),
        &["fmi2GetContinuousStates"],
    );
    let nominals = inst.get_nominals_of_continuous_states_raw(None, nx);
    refused(&inst, nominals, &["fmi2GetNominalsOfContinuousStates"]);
    // Wrong counts: the message names the count given and the one expected.
    refused(&inst, inst.get_derivatives(&mut [0.0; 7]), &["nx = 7", "8"]);
    refused(
        &inst,
        inst.set_continuous_states(&[0.0; 9]),
        &["nx = 9", "8"],
    );
    refused(
        &inst,
        inst.get_event_indicators(&mut [0.0; 3]),
        &["ni = 3", "2"],
    );
    refused(
        &inst,
        inst.get_continuous_states(&mut [0.0; 1]),
        &["nx = 1", "8"],
    );
    // Non-finite states: refused by index and name, nothing written.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut x = x0.clone();
        x[0] = 0.25;
        x[2] = bad;
        let s = inst.set_continuous_states(&x);
        refused(&inst, s, &["fmi2SetContinuousStates", "x[2]", &name(2)]);
        assert_eq!(
            bits(&states(&inst, nx)),
            bits(&x0),
            "x[0] was written with x[2] = {bad}"
        );
    }
    // Time: finite and not before startTime (0).
    for t in [f64::NAN, f64::INFINITY, -1e-3] {
        refused(&inst, inst.set_time(t), &["fmi2SetTime", "startTime"]);
    }
    // NULL out-pointers.
    let s = inst.completed_integrator_step_null(true, false);
    refused(&inst, s, &["fmi2CompletedIntegratorStep", "NULL"]);
    let s = inst.completed_integrator_step_null(false, true);
    refused(&inst, s, &["fmi2CompletedIntegratorStep", "NULL"]);
    expect(
        &inst,
        inst.enter_event_mode(),
        Status::Ok,
        "fmi2EnterEventMode",
    );
    let s = inst.new_discrete_states_null();
    refused(&inst, s, &["fmi2NewDiscreteStates", "fmi2EventInfo"]);
    // Still usable, and unchanged.
    assert_eq!(bits(&derivatives(&inst, nx)), bits(&d0));
    assert_eq!(inst.new_discrete_states().0, Status::Ok);
    assert_log_clean(&inst);
}

#[test]
fn bad_directional_derivative_references_are_refused_by_name() {
    let api = api(PLANT);
    let (state_vrs, der_vrs) = states_and_derivatives(&api);
    let (vars, inst) = me_instance_in(PLANT, "dd", Phase::ContinuousTimeMode);
    let dd = |unknown: u32, known: u32, seed: f64| {
        inst.get_directional_derivative(&[unknown], &[known], &[seed], &mut [0.0])
    };
    let unknown_vr = vars.unknown_vr();
    let (d, x) = (der_vrs[4], state_vrs[0]);
    refused(
        &inst,
        dd(d, unknown_vr, 1.0),
        &[&format!("vKnown_ref[0] = {unknown_vr}")],
    );
    refused(
        &inst,
        dd(unknown_vr, x, 1.0),
        &[&format!("vUnknown_ref[0] = {unknown_vr}")],
    );
    refused(&inst, dd(d, vars.vr("M"), 1.0), &["vKnown_ref[0]", "(M)"]);
    refused(
        &inst,
        dd(vars.vr("n_steps"), x, 1.0),
        &["vUnknown_ref[0]", "(n_steps)"],
    );
    refused(
        &inst,
        dd(vars.vr("fall_angle"), x, 1.0),
        &["vUnknown_ref[0]", "(fall_angle)"],
    );
    for seed in [f64::NAN, f64::INFINITY] {
        refused(&inst, dd(d, x, seed), &["dvKnown[0]", "theta"]);
    }
    let s = inst.get_directional_derivative_raw(None, 1, Some(&[x]), 1, Some(&[1.0]), None);
    refused(&inst, s, &["fmi2GetDirectionalDerivative"]);
    // Usable after the refusals.
    let mut out = [f64::NAN];
    let s = inst.get_directional_derivative(&[vars.vr("theta")], &[x], &[1.0], &mut out);
    expect(&inst, s, Status::Ok, "DD after the refusals");
    assert_eq!(out[0], 1.0);
    // In co-simulation the knowns are the inputs only: a state is refused by name.
    let (_, cs) = initialized_instance(PLANT, "dd-cs");
    let s = cs.get_directional_derivative(&[vars.vr("i1")], &[x], &[1.0], &mut [0.0]);
    refused(&cs, s, &["vKnown_ref[0]", "(theta)", "input"]);
}

#[test]
fn the_derivatives_and_indicators_are_the_plants_at_the_states_set() {
    let api = api(PLANT);
    let (nx, ni) = counts(&api);
    let (vars, inst) = me_instance_in(PLANT, "rhs", Phase::ContinuousTimeMode);
    let fall = inst.reals(&[vars.vr("fall_angle")]).unwrap()[0];
    let mut rng = Rng::new(7);
    for k in 0..5 {
        // theta, psi, beta, xi, then their rates.
        let x: Vec<f64> = (0..nx)
            .map(|i| {
                if i < 4 {
                    rng.range(-0.3, 0.3)
                } else {
                    rng.range(-1.0, 1.0)
                }
            })
            .collect();
        let t = 0.01 * k as f64;
        expect(&inst, inst.set_time(t), Status::Ok, "fmi2SetTime");
        expect(
            &inst,
            inst.set_continuous_states(&x),
            Status::Ok,
            "fmi2SetContinuousStates",
        );
        let dx = derivatives(&inst, nx);
        assert_eq!(
            bits(&dx[..4]),
            bits(&x[4..]),
            "der(angle) = rate set, at {x:?}"
        );
        assert!(
            dx[4..].iter().all(|a| a.is_finite()),
            "accelerations {dx:?}"
        );
        let mut z = vec![f64::NAN; ni];
        expect(
            &inst,
            inst.get_event_indicators(&mut z),
            Status::Ok,
            "indicators",
        );
        assert_eq!(
            z,
            [fall - x[2].abs(), fall - x[3].abs()],
            "at beta {}, xi {}",
            x[2],
            x[3]
        );
        let outs = inst.reals(&[vars.vr("beta"), vars.vr("xi_dot")]).unwrap();
        assert_eq!(outs, [x[2], x[7]], "the outputs are the states set");
    }
    // An input set in continuous time changes the next derivatives.
    let before = derivatives(&inst, nx);
    expect(
        &inst,
        inst.set_real(&[vars.vr("T_theta")], &[2.0]),
        Status::Ok,
        "T_theta",
    );
    let after = derivatives(&inst, nx);
    assert_eq!(bits(&after[..4]), bits(&before[..4]));
    assert_ne!(
        after[4], before[4],
        "der(theta_dot) ignores T_theta set in ContinuousTimeMode"
    );
    // Integer and Boolean values change only at events.
    let s = inst.set_integer(&[vars.vr("equations")], &[2]);
    refused(&inst, s, &["fmi2SetInteger", "ContinuousTimeMode"]);
    let b = vars
        .list
        .iter()
        .find(|v| v.ty == Type::Boolean)
        .expect("a Boolean")
        .vr;
    refused(
        &inst,
        inst.set_boolean(&[b], &[true]),
        &["fmi2SetBoolean", "ContinuousTimeMode"],
    );
    assert_eq!(
        bits(&derivatives(&inst, nx)),
        bits(&after),
        "refused sets changed nothing"
    );
}

#[test]
fn the_fall_terminates_the_simulation_with_a_message() {
    let api = api(PLANT);
    let (nx, _) = counts(&api);
    let (vars, inst) = me_instance_in(PLANT, "fall", Phase::ContinuousTimeMode);
    let fall = inst.reals(&[vars.vr("fall_angle")]).unwrap()[0];
    let sink = inst.log().unwrap().clone();
    let mut x = states(&inst, nx);
    x[3] = fall - 1e-3; // xi just short of the fall: no stop
    expect(&inst, inst.set_time(0.5), Status::Ok, "fmi2SetTime");
    expect(
        &inst,
        inst.set_continuous_states(&x),
        Status::Ok,
        "xi short of the fall",
    );
    let (s, end) = inst.completed_integrator_step(true);
    expect(&inst, s, Status::Ok, "fmi2CompletedIntegratorStep");
    assert!(!end.terminate_simulation, "stopped short of the fall");
    x[3] = -fall; // |xi| = fall_angle
    expect(
        &inst,
        inst.set_continuous_states(&x),
        Status::Ok,
        "xi at the fall",
    );
    let (s, end) = inst.completed_integrator_step(true);
    expect(
        &inst,
        s,
        Status::Ok,
        "fmi2CompletedIntegratorStep at the fall",
    );
    assert!(
        end.terminate_simulation,
        "no terminateSimulation at |xi| = fall_angle"
    );
    let log = sink.records();
    let m = log
        .iter()
        .find(|r| r.category == "logStatusDiscard")
        .unwrap_or_else(|| panic!("no logStatusDiscard message: {log:?}"));
    for part in [
        "fmi2CompletedIntegratorStep",
        "t = 0.5",
        "terminateSimulation",
        "xi",
    ] {
        assert!(m.message.contains(part), "{:?} lacks {part:?}", m.message);
    }
    println!("{}", m.message);
    expect(
        &inst,
        inst.enter_event_mode(),
        Status::Ok,
        "fmi2EnterEventMode",
    );
    let (s, info) = inst.new_discrete_states();
    expect(&inst, s, Status::Ok, "fmi2NewDiscreteStates");
    assert!(info.terminate_simulation, "{info:?}");
    expect(&inst, inst.terminate(), Status::Ok, "fmi2Terminate");
}

#[test]
fn fmu_states_round_trip_in_both_modes_and_stay_in_their_interface() {
    let api = api(PLANT);
    let (nx, _) = counts(&api);
    for phase in [Phase::EventMode, Phase::ContinuousTimeMode] {
        let (vars, inst) = me_instance_in(PLANT, "state", phase);
        if phase == Phase::ContinuousTimeMode {
            let mut x = states(&inst, nx);
            x[6] = 0.4;
            expect(&inst, inst.set_continuous_states(&x), Status::Ok, "x");
            expect(&inst, inst.set_time(0.2), Status::Ok, "t");
        }
        let d0 = derivatives(&inst, nx);
        let mut state = Some(new_state(&inst));
        let bytes = inst
            .serialize_fmu_state(state.as_ref().unwrap())
            .expect("serialize");
        // Move away, then back, both ways.
        expect(
            &inst,
            inst.set_real(&[vars.vr("T_psi")], &[3.0]),
            Status::Ok,
            "T_psi",
        );
        assert_ne!(
            bits(&derivatives(&inst, nx)),
            bits(&d0),
            "{phase:?}: nothing moved"
        );
        restore(&inst, &state, "fmi2SetFMUstate");
        assert_eq!(
            bits(&derivatives(&inst, nx)),
            bits(&d0),
            "{phase:?}: after restore"
        );
        expect(
            &inst,
            inst.set_real(&[vars.vr("T_psi")], &[-3.0]),
            Status::Ok,
            "T_psi",
        );
        let mut again = restore_serialized(&inst, &bytes, "deserialized");
        assert_eq!(
            bits(&derivatives(&inst, nx)),
            bits(&d0),
            "{phase:?}: deserialized"
        );
        // The restored phase is the one saved: EventMode admits fmi2NewDiscreteStates only.
        let s = inst.new_discrete_states().0;
        assert_eq!(
            s == Status::Ok,
            phase == Phase::EventMode,
            "{phase:?}: {s:?}"
        );
        free_state(&inst, &mut state);
        free_state(&inst, &mut again);
        // A co-simulation instance refuses a state of a Model Exchange instance.
        let (_, cs) = initialized_instance(PLANT, "cs");
        let (s, st) = cs.deserialize_fmu_state(&bytes);
        assert_eq!(
            s,
            Status::Error,
            "{phase:?}: an ME state deserialized into CS"
        );
        assert!(st.is_none());
        let m = last_error(&cs);
        assert!(
            m.contains(&format!("{phase:?}")),
            "{m:?} does not name the phase"
        );
        expect(&cs, cs.do_step(0.0, 1e-3, true), Status::Ok, "CS steps on");
    }
}
