//! FMU state: get/set/free, size, serialize, deserialize. Restoring gives bit-identical outputs,
//! a serialized state continues bit-identically in a separately instantiated instance, and a
//! corrupt, truncated, extended or foreign buffer is refused with fmi2Error.
//! tests/test_fmu_state.py repeats the main cases through fmpy, the independent importer (the
//! oracle for what a third-party master sees); this file is the in-depth check.
#![forbid(unsafe_code)]

use conformance::*;

const H: f64 = 1e-3;
const N1: usize = 40;
const N2: usize = 60;

struct Prepared {
    inst: Instance,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    /// The state after N1 steps, and the FMU's time then (fmi2LastSuccessfulTime).
    state: Option<FmuState>,
    time: f64,
    /// Outputs of steps N1+1 ..= N1+N2 run straight after taking the state.
    reference: Vec<Vec<u64>>,
}

fn prepare(id: &str) -> Prepared {
    let (api, vars) = api_and_vars(id);
    let inputs = real_inputs(&vars);
    let outputs = vars.real_outputs();
    let inst = instantiate(&api, "state");
    lean_if_plant(id, &inst, &vars);
    initialize(&inst);
    run_steps(&inst, &inputs, &outputs, 0.0, H, N1);
    let state = Some(new_state(&inst));
    let (s, time) = inst.get_real_status(2);
    expect(
        &inst,
        s,
        Status::Ok,
        "fmi2GetRealStatus(fmi2LastSuccessfulTime)",
    );
    assert!((time - N1 as f64 * H).abs() < 1e-12, "{id}: time {time}");
    let reference = run_steps(&inst, &inputs, &outputs, N1 as f64 * H, H, N2);
    assert!(
        varies(&reference),
        "{id}: outputs do not change, the comparison would be empty"
    );
    Prepared {
        inst,
        inputs,
        outputs,
        state,
        time,
        reference,
    }
}

fn serialized(p: &Prepared) -> Vec<u8> {
    let st = p.state.as_ref().unwrap();
    let (s, size) = p.inst.serialized_fmu_state_size(st);
    expect(&p.inst, s, Status::Ok, "fmi2SerializedFMUstateSize");
    let bytes = p
        .inst
        .serialize_fmu_state(st)
        .expect("fmi2SerializeFMUstate");
    assert_eq!(bytes.len(), size);
    // Deterministic: the same state serializes to the same bytes.
    assert_eq!(p.inst.serialize_fmu_state(st).unwrap(), bytes);
    println!(
        "{}: serialized FMU state of {} bytes",
        p.inst.api().model_identifier(),
        bytes.len()
    );
    bytes
}

#[test]
fn restoring_a_state_repeats_the_outputs_bit_for_bit() {
    for (id, _) in FMUS {
        let mut p = prepare(id);
        // Restore twice: the state is not consumed by fmi2SetFMUstate.
        for round in 0..2 {
            expect(
                &p.inst,
                p.inst.set_fmu_state(p.state.as_ref().unwrap()),
                Status::Ok,
                "fmi2SetFMUstate",
            );
            let (s, t) = p.inst.get_real_status(2);
            assert_eq!(
                (s, t.to_bits()),
                (Status::Ok, p.time.to_bits()),
                "{id}: time after restore"
            );
            let again = run_steps(&p.inst, &p.inputs, &p.outputs, N1 as f64 * H, H, N2);
            assert_eq!(
                again, p.reference,
                "{id}: round {round}: outputs after fmi2SetFMUstate differ"
            );
        }
        // Overwriting an existing state (non-NULL FMUstate) keeps the handle and updates it.
        expect(
            &p.inst,
            p.inst.get_fmu_state(&mut p.state),
            Status::Ok,
            "fmi2GetFMUstate(existing)",
        );
        let later = run_steps(&p.inst, &p.inputs, &p.outputs, (N1 + N2) as f64 * H, H, 10);
        expect(
            &p.inst,
            p.inst.set_fmu_state(p.state.as_ref().unwrap()),
            Status::Ok,
            "fmi2SetFMUstate",
        );
        assert_eq!(
            run_steps(&p.inst, &p.inputs, &p.outputs, (N1 + N2) as f64 * H, H, 10),
            later,
            "{id}"
        );
        free_state(&p.inst, &mut p.state);
        assert!(
            p.state.is_none(),
            "{id}: fmi2FreeFMUstate left the pointer set"
        );
        // Freeing a NULL state is ignored; a NULL FMUstate* is an error.
        free_state(&p.inst, &mut None);
        expect(
            &p.inst,
            p.inst.free_fmu_state_null(),
            Status::Error,
            "fmi2FreeFMUstate(NULL)",
        );
        expect(
            &p.inst,
            p.inst.get_fmu_state_null(),
            Status::Error,
            "fmi2GetFMUstate(NULL)",
        );
        expect(
            &p.inst,
            p.inst.set_fmu_state_null(),
            Status::Error,
            "fmi2SetFMUstate(NULL)",
        );
        assert_log_clean(&p.inst);
    }
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    for (id, _) in FMUS {
        let mut p = prepare(id);
        let bytes = serialized(&p);
        let api = api(id);
        // Instantiated separately, never initialized: the state brings phase, time and model.
        let other = instantiate(&api, "fresh");
        let (s, restored) = other.deserialize_fmu_state(&bytes);
        expect(&other, s, Status::Ok, "fmi2DeSerializeFMUstate");
        let mut restored = restored;
        let st = restored.as_ref().expect("a state");
        // Serializing the deserialized state gives back the same bytes.
        assert_eq!(
            other.serialize_fmu_state(st).unwrap(),
            bytes,
            "{id}: serialize(deserialize(b)) != b"
        );
        expect(
            &other,
            other.set_fmu_state(st),
            Status::Ok,
            "fmi2SetFMUstate",
        );
        let continued = run_steps(&other, &p.inputs, &p.outputs, N1 as f64 * H, H, N2);
        assert_eq!(
            continued, p.reference,
            "{id}: a deserialized state does not continue bit-identically"
        );
        free_state(&other, &mut restored);
        free_state(&p.inst, &mut p.state);
        assert_log_clean(&other);
    }
}

#[track_caller]
fn refused(inst: &Instance, bytes: &[u8], what: &str) {
    let sink = inst.log().unwrap();
    sink.clear();
    let (s, state) = inst.deserialize_fmu_state(bytes);
    assert_eq!(s, Status::Error, "{what}: accepted");
    assert!(
        state.is_none(),
        "{what}: a state was returned with fmi2Error"
    );
    let log = sink.records();
    assert!(
        log.iter().any(
            |r| r.category == "logStatusError" && r.message.contains("fmi2DeSerializeFMUstate")
        ),
        "{what}: no error message: {log:?}"
    );
}

#[test]
fn corrupt_truncated_and_extended_buffers_are_refused() {
    for (id, _) in FMUS {
        let mut p = prepare(id);
        let bytes = serialized(&p);
        assert!(bytes.len() > 40, "{id}: {} bytes", bytes.len());
        // One flipped byte, at every position (header, GUID, payload, checksum), two patterns.
        for pos in 0..bytes.len() {
            for mask in [0x01u8, 0xff] {
                let mut bad = bytes.clone();
                bad[pos] ^= mask;
                refused(
                    &p.inst,
                    &bad,
                    &format!("{id}: byte {pos} of {} ^ {mask:#x}", bytes.len()),
                );
            }
        }
        for len in [
            0,
            1,
            8,
            16,
            31,
            bytes.len() / 2,
            bytes.len() - 8,
            bytes.len() - 1,
        ] {
            refused(
                &p.inst,
                &bytes[..len],
                &format!("{id}: truncated to {len} of {} bytes", bytes.len()),
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        refused(&p.inst, &longer, &format!("{id}: one trailing byte"));
        // A buffer too small for fmi2SerializeFMUstate is refused too.
        let mut small = vec![0u8; bytes.len() - 1];
        expect(
            &p.inst,
            p.inst
                .serialize_fmu_state_into(p.state.as_ref().unwrap(), &mut small),
            Status::Error,
            "fmi2SerializeFMUstate into a short buffer",
        );
        // The intact buffer still works afterwards.
        let (s, mut ok) = p.inst.deserialize_fmu_state(&bytes);
        expect(&p.inst, s, Status::Ok, "fmi2DeSerializeFMUstate(intact)");
        free_state(&p.inst, &mut ok);
        free_state(&p.inst, &mut p.state);
        assert_log_clean(&p.inst);
    }
}

#[test]
fn a_state_serialized_by_another_fmu_is_refused() {
    let mut all: Vec<(&str, Vec<u8>)> = Vec::new();
    for (id, _) in FMUS {
        let mut p = prepare(id);
        all.push((id, serialized(&p)));
        p.inst.free_fmu_state(&mut p.state);
    }
    for (id, _) in FMUS {
        let inst = instantiate(&api(id), "foreign");
        for (other, bytes) in &all {
            if other == &id {
                continue;
            }
            refused(&inst, bytes, &format!("{id} reading a state of {other}"));
            let log = inst.log().unwrap().records();
            assert!(
                log.iter().any(|r| r.message.contains("another FMU")),
                "{id}: {log:?}"
            );
        }
        assert_log_clean(&inst);
    }
}

#[test]
fn adaptive_fuzzy_estimates_survive_a_restore() {
    // AdaptiveFuzzy alone, beta = 0.1 sin(t) (and its rate) set every step, so f_hat adapts.
    let (api, vars) = api_and_vars("AdaptiveFuzzy");
    let inst = instantiate(&api, "af");
    initialize(&inst);
    let (beta, beta_dot, f1) = (vars.vr("beta"), vars.vr("beta_dot"), vars.vr("F1_hat"));
    let h = 1e-2;
    let run = |t0: f64, n: usize| -> Vec<u64> {
        let mut t = t0;
        let mut out = Vec::new();
        for _ in 0..n {
            expect(
                &inst,
                inst.set_real(&[beta, beta_dot], &[0.1 * t.sin(), 0.1 * t.cos()]),
                Status::Ok,
                "set beta",
            );
            expect(&inst, inst.do_step(t, h, false), Status::Ok, "fmi2DoStep");
            t += h;
            out.push(inst.reals(&[f1]).unwrap()[0].to_bits());
        }
        out
    };
    run(0.0, 50);
    let mut state = Some(new_state(&inst));
    let bytes = inst.serialize_fmu_state(state.as_ref().unwrap()).unwrap();
    let first = run(0.5, 100);
    let distinct: std::collections::BTreeSet<_> = first.iter().collect();
    assert!(
        distinct.len() > 50,
        "F1_hat hardly adapts: {} distinct values in 100 steps",
        distinct.len()
    );
    restore(&inst, &state, "fmi2SetFMUstate");
    assert_eq!(run(0.5, 100), first, "F1_hat differs after fmi2SetFMUstate");
    let mut copy = restore_serialized(&inst, &bytes, "the serialized state");
    assert_eq!(
        run(0.5, 100),
        first,
        "F1_hat differs after a serialized round trip"
    );
    inst.free_fmu_state(&mut copy);
    inst.free_fmu_state(&mut state);
    assert_log_clean(&inst);
}

#[test]
fn a_state_is_restored_whatever_valid_input_the_master_set_after_the_last_step() {
    // The inputs set since the last step are for the next step to judge (it refuses them by
    // name); a state holding them is one this FMU handed out and must restore. A rate of 1e300
    // makes every model's next computation overflow.
    for (id, input) in [
        ("UnicyclePlant", "T_theta"),
        ("FeedbackLinearization", "beta_dot"),
        ("AdaptiveFuzzy", "beta_dot"),
    ] {
        let (api, vars) = api_and_vars(id);
        let inst = instantiate(&api, "wild_input");
        initialize(&inst);
        expect(
            &inst,
            inst.do_step(0.0, 1e-3, false),
            Status::Ok,
            "fmi2DoStep",
        );
        let u = vars.vr(input);
        expect(&inst, inst.set_real(&[u], &[1e300]), Status::Ok, input);
        let mut state = Some(new_state(&inst));
        let bytes = inst.serialize_fmu_state(state.as_ref().unwrap()).unwrap();
        let mut copy = restore_serialized(&inst, &bytes, id);
        assert_eq!(inst.reals(&[u]).unwrap(), vec![1e300], "{id}: {input}");
        // The restored state goes on once the master corrects the input.
        expect(&inst, inst.set_real(&[u], &[0.01]), Status::Ok, input);
        expect(
            &inst,
            inst.do_step(1e-3, 1e-3, false),
            Status::Ok,
            "fmi2DoStep",
        );
        inst.free_fmu_state(&mut copy);
        inst.free_fmu_state(&mut state);
    }
}
