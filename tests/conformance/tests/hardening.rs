//! A hostile master: stale, freed and foreign handles, communication times far from 0,
//! steps that do not advance time, forged FMU-state buffers, reads that cannot be computed yet,
//! number formatting and logCalls. Each test failed on the runtime before the fix (run with
//! UNICYCLE_FMU_LIB_DIR pointing at an older build to see it). The memory side of the handle
//! checks runs under valgrind in tests/handles_valgrind.rs.
//! tests/test_bad_values.py repeats the refusals through fmpy, the independent importer (the
//! oracle for what a third-party master sees).
#![forbid(unsafe_code)]

use conformance::*;

const H: f64 = 1e-3;

/// The tests of this file run one at a time: a freed component's address must not be reused by
/// an instance another test creates meanwhile.
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// An instance set up at `start` and initialized (fmi2OK asserted).
fn ready_at(id: &str, start: f64) -> Instance {
    let inst = instantiate(&api(id), "hostile");
    initialize_over(&inst, start, None);
    inst
}

/// An instance ready at 0 ([`ready_at`]) and a state of it, to free or to forge from.
fn ready_with_a_state(id: &str) -> (Instance, Option<FmuState>) {
    let inst = ready_at(id, 0.0);
    let state = Some(new_state(&inst));
    (inst, state)
}

/// The error messages logged since the last call of this function.
fn errors(inst: &Instance) -> Vec<String> {
    inst.log()
        .unwrap()
        .take()
        .into_iter()
        .filter(|r| r.category == "logStatusError")
        .map(|r| r.message)
        .collect()
}

#[track_caller]
fn refused_saying(inst: &Instance, got: Status, words: &[&str], what: &str) {
    let log = errors(inst);
    assert_eq!(got, Status::Error, "{what}: accepted; log {log:?}");
    assert!(
        log.iter().any(|m| words.iter().all(|w| m.contains(w))),
        "{what}: no error message containing {words:?}: {log:?}"
    );
    println!("{what}: {}", log.last().unwrap());
}

fn other(id: &str) -> &'static str {
    FMUS.iter().map(|(i, _)| *i).find(|i| *i != id).unwrap()
}

// -- handles: freed and foreign FMU states and components ------------------------------------

#[test]
fn freed_and_foreign_fmu_states_are_refused_with_a_message() {
    let _serial = serial();
    for (id, _) in FMUS {
        let (inst, mut state) = ready_with_a_state(id);
        let address = state.as_ref().unwrap().address();
        free_state(&inst, &mut state);
        let freed = FmuState::forge(address, &inst);
        let words = ["not a state this instance handed out"];
        refused_saying(
            &inst,
            inst.set_fmu_state(&freed),
            &words,
            "set a freed state",
        );
        let mut again = Some(FmuState::forge(address, &inst));
        refused_saying(&inst, inst.free_fmu_state(&mut again), &words, "free twice");
        refused_saying(
            &inst,
            inst.serialized_fmu_state_size(&freed).0,
            &words,
            "size of a freed state",
        );
        // A state of another FMU, and one of another instance of this FMU.
        for (owner, what) in [
            (ready_at(other(id), 0.0), "another FMU's state"),
            (ready_at(id, 0.0), "a sibling's state"),
        ] {
            let mut theirs = Some(new_state(&owner));
            let forged = FmuState::forge(theirs.as_ref().unwrap().address(), &inst);
            refused_saying(&inst, inst.set_fmu_state(&forged), &words, what);
            free_state(&owner, &mut theirs);
        }
        // Everything still works.
        expect(
            &inst,
            inst.do_step(0.0, H, true),
            Status::Ok,
            "fmi2DoStep after",
        );
        assert_log_clean(&inst);
    }
}

#[test]
fn freed_and_foreign_components_are_refused_without_touching_them() {
    let _serial = serial();
    for (id, _) in FMUS {
        let api = api(id);
        let foreign = ready_at(other(id), 0.0);
        let forged = api.forged_instance(foreign.address());
        assert_eq!(forged.do_step(0.0, H, true), Status::Error, "{id}");
        assert_eq!(forged.terminate(), Status::Error, "{id}");
        assert_eq!(forged.reset(), Status::Error, "{id}");
        forged.free_forged();
        // The other FMU's instance was neither freed nor logged to.
        assert!(foreign.log().unwrap().take().is_empty(), "{id}");
        expect(
            &foreign,
            foreign.do_step(0.0, H, true),
            Status::Ok,
            "foreign still steps",
        );

        let freed = ready_at(id, 0.0);
        let address = freed.address();
        drop(freed);
        let stale = api.forged_instance(address);
        assert_eq!(stale.do_step(0.0, H, true), Status::Error, "{id}: freed");
        assert_eq!(
            stale.get_real(&[0], &mut [0.0]),
            Status::Error,
            "{id}: freed"
        );
        assert_eq!(
            stale.enter_initialization_mode(),
            Status::Error,
            "{id}: freed"
        );
        stale.free_forged();
        println!("{id}: foreign and freed components answered fmi2Error");
    }
}

// -- communication time ----------------------------------------------------------------------

#[test]
fn the_communication_point_must_match_to_a_few_ulps_at_any_time() {
    let _serial = serial();
    for (id, _) in FMUS {
        for (t0, bad) in [
            (3.15e7, vec![3.15e7 + 5e-3, 3.15e7 - 9e-3]),
            (1.7e9, vec![1.7e9 + 0.5]),
        ] {
            let inst = ready_at(id, t0);
            for t in bad {
                refused_saying(
                    &inst,
                    inst.do_step(t, H, true),
                    &["currentCommunicationPoint", "differs from the FMU's time"],
                    &format!("{id}: fmi2DoStep({t}, 1e-3) at time {t0}"),
                );
            }
            expect(
                &inst,
                inst.do_step(t0, H, true),
                Status::Ok,
                "the right time",
            );
        }
    }
}

#[test]
fn a_hundred_thousand_millisecond_steps_are_accepted() {
    let _serial = serial();
    // The controllers are cheap to step; both ways of computing t a master uses.
    for id in ["FeedbackLinearization", "AdaptiveFuzzy"] {
        let inst = ready_at(id, 0.0);
        let mut t = 0.0f64;
        for k in 0..100_000u32 {
            expect(&inst, inst.do_step(t, H, true), Status::Ok, "sum");
            t = if k % 2 == 0 {
                t + H
            } else {
                f64::from(k + 1) * H
            };
        }
        println!("{id}: 1e5 steps to t = {t}");
    }
}

// -- steps that do not advance time ----------------------------------------------------------

#[test]
fn a_step_that_does_not_advance_or_overflows_time_is_an_error_and_harmless() {
    let _serial = serial();
    for (id, _) in FMUS {
        for (t0, h, words) in [
            (0.01, 1e-300, vec!["1e-300", "does not advance time"]),
            (1e300, 1.0, vec!["1e300", "does not advance time"]),
            (1e308, 1e308, vec!["1e308", "is not finite"]),
        ] {
            let inst = ready_at(id, t0);
            refused_saying(
                &inst,
                inst.do_step(t0, h, true),
                &words,
                &format!("{id}: fmi2DoStep({t0:e}, {h:e})"),
            );
            let (s, last) = inst.get_real_status(2);
            assert_eq!((s, last), (Status::Ok, t0), "{id}: LastSuccessfulTime");
            // Still usable: reads, a legal step where one exists, terminate.
            let outputs = Vars::of(&api(id)).real_outputs();
            assert!(inst.reals(&outputs).is_ok(), "{id}");
            if t0 == 0.01 {
                expect(
                    &inst,
                    inst.do_step(t0, H, true),
                    Status::Ok,
                    "a real step after",
                );
            }
            expect(&inst, inst.terminate(), Status::Ok, "fmi2Terminate after");
        }
    }
}

// -- FMU-state buffers -----------------------------------------------------------------------

#[test]
fn deserializing_into_an_existing_state_reuses_it() {
    let _serial = serial();
    for (id, _) in FMUS {
        let inst = ready_at(id, 0.0);
        let mut state = new_state(&inst);
        let bytes = inst.serialize_fmu_state(&state).unwrap();
        let address = state.address();
        for _ in 0..100 {
            let s = inst.deserialize_fmu_state_into(&bytes, &mut state);
            expect(&inst, s, Status::Ok, "fmi2DeSerializeFMUstate into a state");
        }
        assert_eq!(state.address(), address, "{id}: a new state was allocated");
        expect(&inst, inst.set_fmu_state(&state), Status::Ok, "restore it");
        expect(
            &inst,
            inst.free_fmu_state(&mut Some(state)),
            Status::Ok,
            "free",
        );
    }
}

/// FNV-1a 64, written here from its definition (an independent oracle of the state format).
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `bytes` with its trailing checksum recomputed, as a forger would.
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = fnv1a64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

/// The serialized state of an initialized instance after one step, with `name` set to `marker`
/// before initialization (after `equations`, if given), and that buffer with the marker replaced by
/// `forged` and the checksum recomputed.
fn forge(id: &str, equations: Option<i32>, name: &str, marker: f64, forged: f64) -> Vec<u8> {
    let (api, vars) = api_and_vars(id);
    let inst = instantiate(&api, "forger");
    if let Some(m) = equations {
        let s = inst.set_integer(&[vars.vr("equations")], &[m]);
        expect(&inst, s, Status::Ok, "equations");
    }
    let s = inst.set_real(&[vars.vr(name)], &[marker]);
    expect(&inst, s, Status::Ok, name);
    initialize(&inst);
    expect(&inst, inst.do_step(0.0, H, true), Status::Ok, "one step");
    let mut state = Some(new_state(&inst));
    let mut bytes = inst.serialize_fmu_state(state.as_ref().unwrap()).unwrap();
    let pattern = marker.to_le_bytes();
    let at: Vec<usize> = (0..bytes.len() - 8)
        .filter(|&i| bytes[i..i + 8] == pattern)
        .collect();
    assert_eq!(
        at.len(),
        1,
        "{id}: marker {marker} for {name} found at {at:?}"
    );
    bytes[at[0]..at[0] + 8].copy_from_slice(&forged.to_le_bytes());
    inst.free_fmu_state(&mut state);
    resealed(bytes)
}

#[test]
fn forged_state_buffers_with_inadmissible_values_are_refused_naming_the_variable() {
    let _serial = serial();
    let cases: &[(&str, &str, f64, f64)] = &[
        ("UnicyclePlant", "M", 7.321_987_654_321, -15.0),
        ("UnicyclePlant", "R_a", 2.718_123_456_789, 0.0),
        ("UnicyclePlant", "fall_angle", 1.314_159_265_1, f64::NAN),
        ("FeedbackLinearization", "M", 7.321_987_654_321, -15.0),
        ("AdaptiveFuzzy", "M", 7.321_987_654_321, -15.0),
        ("AdaptiveFuzzy", "R_a", 2.718_123_456_789, 0.0),
    ];
    for &(id, name, marker, forged) in cases {
        let inst = instantiate(&api(id), "victim");
        // Control: the buffer with the marker itself is accepted.
        let honest = forge(id, None, name, marker, marker);
        let (s, mut st) = inst.deserialize_fmu_state(&honest);
        expect(&inst, s, Status::Ok, "the honest buffer");
        inst.free_fmu_state(&mut st);
        let bytes = forge(id, None, name, marker, forged);
        let (s, st) = inst.deserialize_fmu_state(&bytes);
        assert!(st.is_none(), "{id}: a state came back with {s:?}");
        let value = format!(
            "{name} = {}",
            if forged.is_nan() {
                "NaN".into()
            } else {
                forged.to_string()
            }
        );
        refused_saying(
            &inst,
            s,
            &["fmi2DeSerializeFMUstate", &value],
            &format!("{id}: {value}"),
        );
    }
    // Admissible one by one, inconsistent together: the model's own check refuses it.
    let inst = instantiate(&api("UnicyclePlant"), "victim");
    let bytes = forge("UnicyclePlant", Some(2), "r", 0.123_456_789_012, 0.5);
    let (s, _) = inst.deserialize_fmu_state(&bytes);
    refused_saying(
        &inst,
        s,
        &["fmi2DeSerializeFMUstate", "r < R"],
        "plant: equations 2, r = 0.5",
    );
}

#[test]
fn an_undecodable_payload_is_refused_in_the_fmus_own_words() {
    let _serial = serial();
    for (id, _) in FMUS {
        let (inst, mut state) = ready_with_a_state(id);
        let mut bytes = inst.serialize_fmu_state(state.as_ref().unwrap()).unwrap();
        inst.free_fmu_state(&mut state);
        // The payload starts after magic, version, GUID length, GUID and payload length; its
        // first field is the phase, an enum index (u32): 7 names no phase.
        let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        let payload = 16 + guid_len + 8;
        bytes[payload..payload + 4].copy_from_slice(&7u32.to_le_bytes());
        let (s, _) = inst.deserialize_fmu_state(&resealed(bytes));
        let log = errors(&inst);
        assert_eq!(s, Status::Error, "{id}");
        assert!(!log.is_empty(), "{id}: no message");
        for m in &log {
            for internal in ["variant", "invalid value", "expected", "bincode", "serde"] {
                assert!(!m.contains(internal), "{id}: serializer text in {m:?}");
            }
        }
        println!("{id}: {}", log[0]);
    }
}

// -- a read during initialization ------------------------------------------------------------

#[test]
fn a_read_that_cannot_be_computed_yet_leaves_the_instance_in_initialization_mode() {
    let _serial = serial();
    let (vars, inst) = vars_and_instance("UnicyclePlant", "early reader");
    expect(
        &inst,
        inst.set_integer(&[vars.vr("equations")], &[2]),
        Status::Ok,
        "equations = 2",
    );
    expect(
        &inst,
        inst.set_real(&[vars.vr("r")], &[0.5]),
        Status::Ok,
        "r = 0.5",
    );
    enter_initialization(&inst);
    let beta = vars.vr("beta");
    refused_saying(
        &inst,
        inst.get_real(&[vars.vr("i1")], &mut [0.0]),
        &["cannot be computed yet", "r = 0.5", "R = 0.25"],
        "read in initialization mode",
    );
    // The master corrects r and goes on.
    expect(
        &inst,
        inst.set_real(&[vars.vr("r")], &[0.1]),
        Status::Ok,
        "r = 0.1",
    );
    assert!(inst.reals(&[beta]).is_ok());
    expect(&inst, inst.exit_initialization_mode(), Status::Ok, "exit");
    expect(&inst, inst.do_step(0.0, H, true), Status::Ok, "step");
}

// -- numbers in messages ---------------------------------------------------------------------

#[test]
fn messages_write_reals_shortest_with_an_exponent() {
    let _serial = serial();
    let cases: &[(f64, &str)] = &[
        (-1e308, "-1e308"),
        (-1e-300, "-1e-300"),
        (-5e-324, "-5e-324"),
    ];
    for (id, _) in FMUS {
        let (api, vars) = api_and_vars(id);
        let inst = instantiate(&api, "numbers");
        for &(x, text) in cases {
            let got = inst.set_real(&[vars.vr("M")], &[x]);
            refused_saying(&inst, got, &[&format!("M = {text} refused")], id);
            let got = inst.setup_experiment(Some(x), 0.0, None);
            refused_saying(&inst, got, &[&format!("tolerance = {text}")], id);
        }
        for r in inst.log().unwrap().records() {
            let longest = r
                .message
                .split(|c: char| !c.is_ascii_digit())
                .map(str::len)
                .max()
                .unwrap_or(0);
            assert!(longest <= 20, "{id}: {longest} digits in {:?}", r.message);
        }
    }
}

// -- logCalls --------------------------------------------------------------------------------

#[test]
fn log_calls_shows_the_arguments() {
    let _serial = serial();
    let (vars, inst) = vars_and_instance("UnicyclePlant", "chatty");
    let beta = vars.vr("beta");
    expect(
        &inst,
        inst.set_debug_logging(true, &["logCalls"]),
        Status::Ok,
        "logCalls on",
    );
    expect(
        &inst,
        inst.set_real(&[beta], &[0.25]),
        Status::Ok,
        "set beta",
    );
    initialize(&inst);
    assert_eq!(inst.reals(&[beta]).unwrap(), vec![0.25]);
    expect(&inst, inst.do_step(0.0, 0.001, true), Status::Ok, "step");
    let calls: Vec<String> = inst
        .log()
        .unwrap()
        .records()
        .into_iter()
        .filter(|r| r.category == "logCalls")
        .map(|r| r.message)
        .collect();
    for want in [
        format!("fmi2SetReal(beta [vr {beta}] = 0.25)"),
        format!("fmi2GetReal returns beta [vr {beta}] = 0.25"),
        "fmi2DoStep(currentCommunicationPoint = 0, communicationStepSize = 0.001, noSetFMUStatePriorToCurrentPoint = true)".into(),
        "fmi2SetupExperiment(tolerance = undefined, startTime = 0, stopTime = undefined)".into(),
    ] {
        assert!(calls.contains(&want), "{want:?} not logged: {calls:#?}");
    }
    println!("{}", calls.join("\n"));
}
