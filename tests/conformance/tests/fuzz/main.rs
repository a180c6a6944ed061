//! A call-sequence fuzzer: for every FMU, SEQUENCES seeded random sequences of CALLS fmi2 calls
//! (legal and illegal, with valid and invalid arguments) checked against a model of the FMI 2.0
//! co-simulation state machine as this runtime implements it (export/fmi-export/src/engine.rs and shims.rs):
//!
//! | call                                  | allowed in                                    | moves to          |
//! |---------------------------------------|-----------------------------------------------|-------------------|
//! | SetupExperiment                       | Instantiated                                  |                   |
//! | EnterInitializationMode               | Instantiated                                  | InitializationMode|
//! | ExitInitializationMode                | InitializationMode                            | StepComplete      |
//! | DoStep (h > 0, t = time, t+h <= stop) | StepComplete                                  | (StepFailed)      |
//! | Terminate                             | StepComplete, StepFailed                      | Terminated        |
//! | Reset, SetDebugLogging, *FMUstate*    | every state                                   | (Reset: Instantiated; SetFMUstate: the saved one) |
//! | Get*                                  | InitializationMode, StepComplete, StepFailed, Terminated, Error | |
//! | Set* (per variable: see `Var::settable_*`) | Instantiated, InitializationMode, StepComplete | |
//! | Get*Status                            | StepComplete, StepFailed, Terminated          |                   |
//! | CancelStep, derivatives               | never (unsupported)                           |                   |
//!
//! This table (with tests/conformance/src/phase.rs) is a deliberate independent oracle of the
//! runtime's own table (export/fmi-export/src/legal.rs): written from the standard, not derived from the code it
//! checks.
//!
//! A refused call answers fmi2Error, logs a message and changes nothing; only failed computations
//! (fmi2ExitInitializationMode or a step) move to Error; a read in initialization mode whose
//! outputs cannot be computed yet is refused and leaves the instance in initialization mode. The values the fuzzer calls "valid" are chosen so that
//! the computations succeed, so a legal call with valid arguments must succeed; `Fuzzer::poison`
//! sets admissible values that make the next computation fail (or the plant fall), and the model
//! predicts that failure.
//!
//! Asserted: no crash; every illegal call and every call with an unknown value reference, a NULL
//! array with nvr > 0, a non-finite or out-of-range value answers fmi2Error (with a logged
//! message); legal calls succeed; getters return what was set; after each sequence fmi2Reset plus
//! a legal run gives the outputs of a fresh instance. All violations are collected and reported
//! by class with the seed and call index that reproduce them (FUZZ_SEED=<seed> reruns one).
#![forbid(unsafe_code)]

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write;

use conformance::*;

mod calls;
mod state;
mod values;

const SEQUENCES: u64 = 300;
const CALLS: usize = 40;
const MAX_STATES: usize = 4;

// The states and the tables: an independent oracle of export/fmi-export/src/legal.rs, kept apart on purpose
// (tests/conformance/src/phase.rs).
use conformance::phase::{Arrays, Phase, READABLE, SETTABLE, STATUS};
use Phase::*;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Val {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Val {
    /// The Real value, or 0 if it is of another type.
    fn real(&self) -> f64 {
        if let Val::Real(x) = self {
            *x
        } else {
            0.0
        }
    }

    /// The Integer value, or 0 if it is of another type.
    fn integer(&self) -> i32 {
        if let Val::Integer(x) = self {
            *x
        } else {
            0
        }
    }

    /// The Boolean value as an fmi2Boolean: 1 if true, 0 if false or of another type.
    fn boolean(&self) -> i32 {
        i32::from(matches!(self, Val::Boolean(true)))
    }
}

/// What the model knows about the instance; saved along with each FMU state.
#[derive(Clone, Debug)]
struct Snapshot {
    phase: Phase,
    /// The FMU's time; None when unknown (after a discarded step).
    time: Option<f64>,
    /// The stopTime of fmi2SetupExperiment, if defined: stepping past it is an error (FMI 2.0,
    /// fmi2SetupExperiment: "if the environment tries to compute past stopTime the FMU has to
    /// return fmi2Error").
    stop: Option<f64>,
    terminated: bool,
    /// After a discarded step: the step's interval (fmi2LastSuccessfulTime lies in it).
    discarded: Option<(f64, f64)>,
    /// During initialization: whether the model's initialization ran since the last change
    /// (a getter with nvr > 0 runs it first, engine.rs `get`).
    outputs_current: bool,
    /// Values the getters must return (parameters, inputs and initial = exact outputs while
    /// they are not computed).
    known: HashMap<u32, Val>,
}

struct Model<'a> {
    vars: &'a Vars,
    now: Snapshot,
    saved: Vec<(Option<FmuState>, Snapshot)>,
}

impl<'a> Model<'a> {
    fn fresh_snapshot(vars: &Vars) -> Snapshot {
        let mut known = HashMap::new();
        // An output with initial="approx" starts from a guess the FMU replaces in initialization
        // (FMI 2.0.4): its value is not known from what was set.
        for v in vars
            .list
            .iter()
            .filter(|v| v.start.is_some() && !v.is_approx_output())
        {
            let val = match v.ty {
                Type::Real => Val::Real(v.start_real()),
                Type::Integer => Val::Integer(v.start_integer()),
                Type::Boolean => Val::Boolean(v.start_boolean()),
                Type::String => continue,
            };
            known.insert(v.vr, val);
        }
        Snapshot {
            phase: Instantiated,
            time: Some(0.0),
            terminated: false,
            discarded: None,
            stop: None,
            outputs_current: false,
            known,
        }
    }
}

impl Snapshot {
    fn real(&self, vars: &Vars, name: &str) -> f64 {
        match self.known.get(&vars.vr(name)) {
            Some(Val::Real(x)) => *x,
            other => panic!("{name} is not a known Real: {other:?}"),
        }
    }

    /// Whether the model's computations (initialization, and for FeedbackLinearization also a
    /// step) fail with the values set: Some(true) for the poisoned configurations of
    /// `Fuzzer::poison`, Some(false) for the valid values, None when FeedbackLinearization's
    /// state inputs are only partly poisoned (the law may or may not overflow).
    fn compute_fails(&self, fmu: &str, vars: &Vars) -> Option<bool> {
        match fmu {
            "UnicyclePlant" => Some(
                self.known.get(&vars.vr("equations")) == Some(&Val::Integer(2))
                    && self.real(vars, "r") >= self.real(vars, "R"),
            ),
            "AdaptiveFuzzy" => {
                let (q11, q12, q22) = (
                    self.real(vars, "Q11"),
                    self.real(vars, "Q12"),
                    self.real(vars, "Q22"),
                );
                Some(q11 * q22 - q12 * q12 <= 0.0)
            }
            _ => {
                let state = fl_state(vars);
                let poisoned = state
                    .iter()
                    .filter(
                        |vr| matches!(self.known.get(vr), Some(Val::Real(x)) if x.abs() > 1e100),
                    )
                    .count();
                match poisoned {
                    0 => Some(false),
                    n if n == state.len() => Some(true),
                    _ => None,
                }
            }
        }
    }
}

/// FeedbackLinearization's state inputs: its Real inputs but the references.
fn fl_state(vars: &Vars) -> Vec<u32> {
    real_inputs(vars)
        .into_iter()
        .filter(|&vr| !vars.by_vr(vr).is_some_and(|v| v.name.ends_with("_ref")))
        .collect()
}

#[derive(Clone, Debug)]
struct Violation {
    fmu: &'static str,
    seed: u64,
    call_index: usize,
    class: String,
    detail: String,
}

/// One call's outcome check.
struct Check<'v> {
    fmu: &'static str,
    seed: u64,
    index: usize,
    violations: &'v mut Vec<Violation>,
}

impl Check<'_> {
    fn fail(&mut self, class: String, detail: String) {
        self.violations.push(Violation {
            fmu: self.fmu,
            seed: self.seed,
            call_index: self.index,
            class,
            detail,
        });
    }
}

/// Random value references of type `ty` (mostly valid, some of another type, some unknown).
/// One call in ten is long (17 to 24 values, past the 8 whose setters the FMU keeps on the
/// stack), with fewer wrong references so that some of them succeed.
fn random_vrs(rng: &mut Rng, vars: &Vars, ty: Type) -> Vec<u32> {
    let long = rng.chance(0.1);
    let (n, right) = if long {
        (rng.below(8) + 17, 0.98)
    } else {
        (rng.below(4) + 1, 0.8)
    };
    let of_type: Vec<&Var> = vars.list.iter().filter(|v| v.ty == ty).collect();
    let other: Vec<&Var> = vars.list.iter().filter(|v| v.ty != ty).collect();
    (0..n)
        .map(|_| {
            let r = rng.unit();
            if r < right && !of_type.is_empty() {
                rng.pick(&of_type).vr
            } else if r < (1.0 + right) / 2.0 && !other.is_empty() {
                rng.pick(&other).vr
            } else if rng.chance(0.5) {
                vars.unknown_vr() + rng.below(5) as u32
            } else {
                u32::MAX
            }
        })
        .collect()
}

/// A value of the variable's type: valid (inside its range, and such that the models compute
/// without trouble) or, when `valid` is false, refused (non-finite or out of range). None when
/// the variable has no invalid value (a Boolean, an unbounded Integer).
fn random_value(rng: &mut Rng, v: &Var, valid: bool) -> Option<Val> {
    match v.ty {
        Type::Real => Some(Val::Real(if valid {
            if let (true, Some(lo), Some(hi)) = (v.causality == "parameter", v.min, v.max) {
                // Bounded parameters (fall_angle, tolerances) anywhere in their range: a small
                // fall_angle lets the plant discard steps (StepFailed).
                if rng.chance(0.3) {
                    return Some(Val::Real(rng.range(lo, hi)));
                }
            }
            if v.causality == "parameter" {
                let s = v.start_real();
                let x = s * rng.range(0.9, 1.1);
                match (v.min, v.max) {
                    (Some(lo), Some(hi)) => x.clamp(lo, hi),
                    _ => x,
                }
            } else {
                rng.range(-0.2, 0.2)
            }
        } else {
            let mut options = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            if let Some(lo) = v.min {
                options.push(lo - 1.0 - lo.abs());
            }
            if let Some(hi) = v.max {
                options.push(hi + 1.0 + hi.abs());
            }
            *rng.pick(&options)
        })),
        Type::Integer => {
            if valid {
                // Integer outputs (the plant's integrator counters) have no start value.
                let mut options = vec![if v.start.is_some() {
                    v.start_integer()
                } else {
                    0
                }];
                options.extend(v.min.map(|m| m as i32));
                options.extend(v.max.map(|m| m as i32));
                Some(Val::Integer(*rng.pick(&options)))
            } else {
                let mut options = Vec::new();
                options.extend(v.min.map(|m| m as i32 - 1));
                options.extend(v.max.map(|m| m as i32 + 1));
                (!options.is_empty()).then(|| Val::Integer(*rng.pick(&options)))
            }
        }
        Type::Boolean => valid.then(|| Val::Boolean(rng.chance(0.5))),
        Type::String => None,
    }
}

fn random_arrays(rng: &mut Rng) -> Arrays {
    match rng.below(20) {
        0 | 1 => Arrays::Empty,
        2 => Arrays::NullVr,
        3 => Arrays::NullValues,
        _ => Arrays::Normal,
    }
}

#[derive(Default)]
struct Stats {
    calls: BTreeMap<&'static str, [usize; 2]>,
    phases: BTreeMap<Phase, usize>,
}

struct Fuzzer<'a> {
    fmu: &'static str,
    inst: &'a Instance,
    model: Model<'a>,
    rng: Rng,
    categories: Vec<String>,
    stats: &'a mut Stats,
}

/// The outputs of the legal sequence (setup, init, 10 steps) on an instance.
fn legal_run(inst: &Instance, vars: &Vars) -> Result<Vec<Vec<u64>>, String> {
    let step = |what: &str, s: Status| {
        if s == Status::Ok {
            Ok(())
        } else {
            Err(format!("{what}: {s:?}"))
        }
    };
    step(
        "fmi2SetupExperiment",
        inst.setup_experiment(None, 0.0, None),
    )?;
    step(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    step(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    let (inputs, outputs) = (real_inputs(vars), vars.real_outputs());
    let mut rows = Vec::new();
    let mut t = 0.0;
    for _ in 0..10 {
        let u: Vec<f64> = (0..inputs.len()).map(|k| input_signal(k, t)).collect();
        step("fmi2SetReal", inst.set_real(&inputs, &u))?;
        step("fmi2DoStep", inst.do_step(t, 1e-3, false))?;
        t += 1e-3;
        rows.push(bits(
            &inst
                .reals(&outputs)
                .map_err(|s| format!("fmi2GetReal: {s:?}"))?,
        ));
    }
    Ok(rows)
}

fn fuzz_sequence(
    id: &'static str,
    seed: u64,
    reference: &[Vec<u64>],
    stats: &mut Stats,
) -> Vec<Violation> {
    let (api, vars) = api_and_vars(id);
    let root = parse_xml(api.model_description()).unwrap();
    let categories: Vec<String> = root
        .child("LogCategories")
        .unwrap()
        .children_named("Category")
        .map(|c| c.attr("name").unwrap().to_string())
        .collect();
    let inst = instantiate(&api, &format!("fuzz{seed}"));
    let null = api.null_instance();
    let mut violations = Vec::new();
    let mut fuzzer = Fuzzer {
        fmu: id,
        inst: &inst,
        model: Model {
            vars: &vars,
            now: Model::fresh_snapshot(&vars),
            saved: Vec::new(),
        },
        rng: Rng::new(seed ^ ((id.len() as u64) << 32)),
        categories,
        stats,
    };
    for index in 0..CALLS {
        let mut check = Check {
            fmu: id,
            seed,
            index,
            violations: &mut violations,
        };
        if !fuzzer.step(&mut check, &null) {
            break; // the model may have lost track of the instance: go to the reset check
        }
    }
    let mut check = Check {
        fmu: id,
        seed,
        index: CALLS,
        violations: &mut violations,
    };
    for (mut state, _) in std::mem::take(&mut fuzzer.model.saved) {
        let s = inst.free_fmu_state(&mut state);
        if s != Status::Ok {
            check.fail(format!("fmi2FreeFMUstate at the end: {s:?}"), String::new());
        }
    }
    if inst.reset() != Status::Ok {
        check.fail("fmi2Reset at the end failed".into(), String::new());
    }
    match legal_run(&inst, &vars) {
        Ok(rows) if rows == reference => {}
        Ok(_) => check.fail(
            "after fmi2Reset the outputs differ from a fresh instance".into(),
            String::new(),
        ),
        Err(e) => check.fail(
            format!("after fmi2Reset a legal run fails: {e}"),
            String::new(),
        ),
    }
    let bad_logging = inst.log().unwrap().violations();
    if !bad_logging.is_empty() {
        check.fail("logger rule violations".into(), format!("{bad_logging:?}"));
    }
    violations
}

fn fuzz(id: &'static str) {
    let (api, vars) = api_and_vars(id);
    let reference = {
        let inst = instantiate(&api, "reference");
        legal_run(&inst, &vars).expect("the legal run works on a fresh instance")
    };
    let seeds: Vec<u64> = match std::env::var("FUZZ_SEED") {
        Ok(s) => vec![s.parse().expect("FUZZ_SEED is a number")],
        Err(_) => (1..=SEQUENCES).collect(),
    };
    let mut stats = Stats::default();
    let mut all = Vec::new();
    for &seed in &seeds {
        all.extend(fuzz_sequence(id, seed, &reference, &mut stats));
    }
    let strays = stray_log_messages();
    assert!(
        strays.is_empty(),
        "{id}: messages with a foreign componentEnvironment: {strays:?}"
    );
    let total: usize = stats.calls.values().map(|c| c[0] + c[1]).sum();
    let mut summary = format!(
        "{id}: {} sequences, {total} calls; (ok-or-other, error) per function:",
        seeds.len()
    );
    for (call, [ok, err]) in &stats.calls {
        let _ = write!(summary, " {call} {ok}/{err};");
    }
    let _ = write!(summary, " calls per model state: {:?}", stats.phases);
    println!("{summary}");
    if all.is_empty() {
        return;
    }
    let mut classes: BTreeMap<&str, Vec<&Violation>> = BTreeMap::new();
    for v in &all {
        classes.entry(&v.class).or_default().push(v);
    }
    let mut report = format!(
        "{id}: {} violations in {} classes:\n",
        all.len(),
        classes.len()
    );
    for (class, vs) in &classes {
        let first = vs[0];
        let _ = writeln!(
            report,
            "  [{}x] {class}\n        first: seed {} call {}: {} (rerun: FUZZ_SEED={} cargo test -p conformance --test fuzz {})",
            vs.len(),
            first.seed,
            first.call_index,
            first.detail,
            first.seed,
            first.fmu.to_lowercase()
        );
    }
    panic!("{report}");
}

#[test]
fn unicycleplant() {
    fuzz("UnicyclePlant");
}

#[test]
fn feedbacklinearization() {
    fuzz("FeedbackLinearization");
}

#[test]
fn adaptivefuzzy() {
    fuzz("AdaptiveFuzzy");
}
