//! A forged FMU-state buffer (checksum recomputed) whose every value passes its own check but
//! whose values together are a state the state machine never produces (time before startTime or
//! after stopTime, lastSuccessfulTime apart from time, `terminated` against the phase, negative
//! or impossible integrator counters, counters in a phase before initialization, a saved
//! integrator stage that the equations do not give) is refused with fmi2Error and a message
//! naming the field, its value and the rule; the instance and its FMU states stay as they were.
#![forbid(unsafe_code)]

use conformance::*;

const H: f64 = 1e-3;
const START: f64 = 0.5;
const STOP: f64 = 1.0;
const STEPS: usize = 10;

/// Phases as the buffer numbers them (the order of the state machine's states).
const INITIALIZATION_MODE: u32 = 1;
const STEP_FAILED: u32 = 3;
const TERMINATED: u32 = 4;

/// A serialized state, decoded as far as this test changes it. The format: "UCFMUSTA", version
/// (u32), GUID length (u32), GUID, payload length (u64), payload, FNV-1a 64 of all before. The
/// payload is the engine's state: the phase (u32) first, the model, then time, startTime,
/// stopTime (Option: tag byte and f64), lastSuccessfulTime, terminated, outputs_current last.
#[derive(Clone)]
struct Decoded {
    bytes: Vec<u8>,
    payload: usize,
    /// Where the plant's n_steps, n_rejected, n_rhs (i32 each) are.
    counters: Option<usize>,
    /// Where the plant's saved last stage f(t, x) starts (8 f64).
    derivative: Option<usize>,
}

impl Decoded {
    fn end(&self) -> usize {
        self.bytes.len() - 8
    }
    fn f64_at(&self, at: usize) -> f64 {
        f64::from_le_bytes(self.bytes[at..at + 8].try_into().unwrap())
    }
    fn put_f64(&mut self, at: usize, x: f64) {
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
    }
    // Offsets of the fields after the model, counted from the payload's end (stopTime defined).
    fn time_at(&self) -> usize {
        self.end() - 35
    }
    fn start_at(&self) -> usize {
        self.end() - 27
    }
    fn stop_at(&self) -> usize {
        self.end() - 18
    }
    fn last_at(&self) -> usize {
        self.end() - 10
    }
    fn terminated_at(&self) -> usize {
        self.end() - 2
    }
    fn set_phase(&mut self, phase: u32) {
        let p = self.payload;
        self.bytes[p..p + 4].copy_from_slice(&phase.to_le_bytes());
    }
    fn set_terminated(&mut self, terminated: bool) {
        let at = self.terminated_at();
        self.bytes[at] = u8::from(terminated);
    }
    fn set_times(&mut self, t: f64) {
        let (a, b) = (self.time_at(), self.last_at());
        self.put_f64(a, t);
        self.put_f64(b, t);
    }
    fn set_counter(&mut self, k: usize, n: i32) {
        let at = self.counters.expect("the plant's counters") + 4 * k;
        self.bytes[at..at + 4].copy_from_slice(&n.to_le_bytes());
    }
    /// The buffer with its checksum recomputed, as a forger would.
    fn sealed(&self) -> Vec<u8> {
        let mut b = self.bytes.clone();
        let n = b.len() - 8;
        let sum = b[..n].iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &x| {
            (h ^ u64::from(x)).wrapping_mul(0x0000_0100_0000_01b3)
        });
        b[n..].copy_from_slice(&sum.to_le_bytes());
        b
    }
}

/// The positions of `pattern` in `bytes`.
fn find(bytes: &[u8], pattern: &[u8]) -> Vec<usize> {
    (0..=bytes.len() - pattern.len())
        .filter(|&i| bytes[i..i + pattern.len()] == *pattern)
        .collect()
}

/// Decodes `bytes` of `inst`'s current state, checking each field against what the FMU reports.
fn decode(inst: &Instance, vars: &Vars, bytes: Vec<u8>) -> Decoded {
    assert_eq!(&bytes[..8], b"UCFMUSTA");
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let payload = 16 + guid_len + 8;
    let len = u64::from_le_bytes(bytes[payload - 8..payload].try_into().unwrap()) as usize;
    assert_eq!(payload + len + 8, bytes.len(), "payload length");
    let mut d = Decoded {
        bytes,
        payload,
        counters: None,
        derivative: None,
    };
    let (s, time) = inst.get_real_status(2);
    assert_eq!(s, Status::Ok);
    assert_eq!(d.f64_at(d.time_at()), time, "time");
    assert_eq!(d.f64_at(d.last_at()), time, "lastSuccessfulTime");
    assert_eq!(d.f64_at(d.start_at()), START, "startTime");
    assert_eq!(d.bytes[d.stop_at() - 1], 1, "stopTime defined");
    assert_eq!(d.f64_at(d.stop_at()), STOP, "stopTime");
    assert_eq!(d.bytes[d.terminated_at()], 0, "terminated");
    assert_eq!(
        d.bytes[payload..payload + 4],
        2u32.to_le_bytes(),
        "phase StepComplete"
    );
    if inst.api().model_identifier() == "UnicyclePlant" {
        let names = ["n_steps", "n_rejected", "n_rhs"];
        let mut n = [0; 3];
        let vrs = names.map(|name| vars.vr(name));
        expect(inst, inst.get_integer(&vrs, &mut n), Status::Ok, "counters");
        let pattern: Vec<u8> = n.iter().flat_map(|k| k.to_le_bytes()).collect();
        let at = find(&d.bytes, &pattern);
        assert_eq!(at.len(), 1, "the counters {n:?} found at {at:?}");
        d.counters = Some(at[0]);
        // The saved last stage: Some, its time, the state it was evaluated at, the inputs, then
        // the derivative, whose first four entries are the state's rates.
        // The state in the plant's order: the coordinates, then their rates.
        let coordinates = ["theta", "psi", "beta", "xi"];
        let rates = coordinates.map(|c| format!("{c}_dot"));
        let state = coordinates
            .into_iter()
            .chain(rates.iter().map(String::as_str));
        let x = inst
            .reals(&state.map(|name| vars.vr(name)).collect::<Vec<_>>())
            .unwrap();
        let mut pattern = vec![1u8];
        pattern.extend(time.to_le_bytes());
        pattern.extend(x.iter().flat_map(|v| v.to_le_bytes()));
        let at = find(&d.bytes, &pattern);
        assert!(at.len() <= 1, "the saved last stage found at {at:?}");
        d.derivative = at.first().map(|at| at + pattern.len() + 6 * 8);
        if let Some(at) = d.derivative {
            for k in 0..4 {
                assert_eq!(d.f64_at(at + 8 * k), x[4 + k], "derivative {k}");
            }
        }
    }
    d
}

/// An instance set up over [START, STOP], initialized and stepped STEPS times.
fn stepped(id: &str) -> (Instance, Vars) {
    let (api, vars) = api_and_vars(id);
    let inst = instantiate(&api, "victim");
    if id == "UnicyclePlant" {
        let s = inst.set_real(&[vars.vr("beta")], &[0.05]);
        expect(&inst, s, Status::Ok, "beta");
    }
    initialize_over(&inst, START, Some(STOP));
    run_steps(
        &inst,
        &real_inputs(&vars),
        &vars.real_outputs(),
        START,
        H,
        STEPS,
    );
    (inst, vars)
}

/// Everything the master can read of the instance: outputs and the step status.
fn observed(inst: &Instance, vars: &Vars) -> (Vec<u64>, f64, i32) {
    let outputs = bits(&inst.reals(&vars.real_outputs()).unwrap());
    (
        outputs,
        inst.get_real_status(2).1,
        inst.get_boolean_status(3).1,
    )
}

type Change = Box<dyn Fn(&mut Decoded)>;

fn cases(id: &str, time: f64, d: &Decoded) -> Vec<(String, Change, Vec<String>)> {
    let t = |x: f64| format!("{x}");
    let mut list: Vec<(String, Change, Vec<String>)> = vec![
        (
            "time before startTime".into(),
            Box::new(|d| d.set_times(0.4)),
            vec!["time = 0.4".into(), format!("startTime = {START}")],
        ),
        (
            "lastSuccessfulTime beyond time".into(),
            Box::new(move |d| d.put_f64(d.last_at(), time + H)),
            vec![
                format!("lastSuccessfulTime = {}", t(time + H)),
                format!("time = {}", t(time)),
            ],
        ),
        (
            "time beyond stopTime".into(),
            Box::new(|d| d.set_times(1.5)),
            vec!["time = 1.5".into(), format!("stopTime = {STOP}")],
        ),
        (
            "stopTime before startTime".into(),
            Box::new(|d| d.put_f64(d.stop_at(), 0.25)),
            vec!["stopTime = 0.25".into(), format!("startTime = {START}")],
        ),
        (
            "terminated in StepComplete".into(),
            Box::new(|d| d.set_terminated(true)),
            vec!["terminated = true".into(), "in state StepComplete".into()],
        ),
        (
            "StepFailed without terminated".into(),
            Box::new(|d| d.set_phase(STEP_FAILED)),
            vec!["terminated = false".into(), "in state StepFailed".into()],
        ),
        (
            "time moved on in initialization mode".into(),
            Box::new(|d| d.set_phase(INITIALIZATION_MODE)),
            vec![
                format!("time = {}", t(time)),
                "in state InitializationMode".into(),
            ],
        ),
    ];
    if id == "UnicyclePlant" {
        let at = d.counters.unwrap();
        let n_steps = i32::from_le_bytes(d.bytes[at..at + 4].try_into().unwrap());
        for (k, name) in ["n_steps", "n_rejected", "n_rhs"].into_iter().enumerate() {
            let n = -1 - k as i32;
            list.push((
                format!("negative {name}"),
                Box::new(move |d| d.set_counter(k, n)),
                vec![format!("{name} = {n}"), "negative".into()],
            ));
        }
        list.push((
            "counters in initialization mode".into(),
            Box::new(|d| {
                d.set_phase(INITIALIZATION_MODE);
                d.set_times(START);
            }),
            vec![
                format!("n_steps = {n_steps}"),
                "before initialization".into(),
            ],
        ));
        list.push((
            "fewer evaluations than steps need".into(),
            Box::new(|d| d.set_counter(2, 5)),
            vec!["n_rhs = 5".into(), "6 (n_steps + n_rejected)".into()],
        ));
        list.push((
            "a saved last stage one ulp off".into(),
            Box::new(|d| {
                let at = d
                    .derivative
                    .expect("the plant's state holds its last stage")
                    + 5 * 8;
                let x = d.f64_at(at);
                d.put_f64(at, f64::from_bits(x.to_bits() + 1));
            }),
            vec!["saved last stage".into(), format!("t = {}", t(time))],
        ));
    }
    list
}

#[test]
fn forged_states_with_impossible_relations_are_refused_naming_field_value_and_rule() {
    for (id, _) in FMUS {
        let (inst, vars) = stepped(id);
        let mut keep = Some(new_state(&inst));
        let bytes = inst.serialize_fmu_state(keep.as_ref().unwrap()).unwrap();
        let honest = decode(&inst, &vars, bytes.clone());
        let time = honest.f64_at(honest.time_at());
        let before = observed(&inst, &vars);
        // Controls: the decoded buffer, resealed unchanged, is accepted; so is a reachable
        // combination (a discarded step, then fmi2Terminate).
        let mut reachable = honest.clone();
        reachable.set_phase(TERMINATED);
        reachable.set_terminated(true);
        for (what, b) in [
            ("unchanged", honest.sealed()),
            ("Terminated", reachable.sealed()),
        ] {
            let (s, mut st) = inst.deserialize_fmu_state(&b);
            expect(&inst, s, Status::Ok, &format!("{id}: {what}"));
            free_state(&inst, &mut st);
        }
        for (what, change, words) in cases(id, time, &honest) {
            let mut forged = honest.clone();
            change(&mut forged);
            let forged = forged.sealed();
            let sink = inst.log().unwrap();
            sink.clear();
            let (s, st) = inst.deserialize_fmu_state(&forged);
            assert!(st.is_none(), "{id}: {what}: a state came back");
            assert_eq!(s, Status::Error, "{id}: {what}: accepted");
            // Into an existing state: refused, and the state keeps what it held.
            let s = inst.deserialize_fmu_state_into(&forged, keep.as_mut().unwrap());
            assert_eq!(s, Status::Error, "{id}: {what}: accepted into a state");
            let errors: Vec<String> = sink
                .take()
                .into_iter()
                .filter(|r| r.category == "logStatusError")
                .map(|r| r.message)
                .collect();
            assert_eq!(errors.len(), 2, "{id}: {what}: {errors:?}");
            for m in &errors {
                assert!(
                    m.contains("fmi2DeSerializeFMUstate") && words.iter().all(|w| m.contains(w)),
                    "{id}: {what}: {m:?} does not say {words:?}"
                );
            }
            println!("{id}: {what}: {}", errors[0]);
            assert_eq!(
                observed(&inst, &vars),
                before,
                "{id}: {what}: the instance changed"
            );
        }
        // The kept state still restores the instant it was taken, and the instance goes on.
        run_steps(&inst, &real_inputs(&vars), &vars.real_outputs(), time, H, 3);
        expect(
            &inst,
            inst.set_fmu_state(keep.as_ref().unwrap()),
            Status::Ok,
            "restore",
        );
        assert_eq!(
            observed(&inst, &vars),
            before,
            "{id}: the kept state changed"
        );
        run_steps(&inst, &real_inputs(&vars), &vars.real_outputs(), time, H, 3);
        free_state(&inst, &mut keep);
        assert_log_clean(&inst);
    }
}
