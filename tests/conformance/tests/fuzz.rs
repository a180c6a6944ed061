//! A call-sequence fuzzer: for every FMU, SEQUENCES seeded random sequences of CALLS fmi2 calls
//! (legal and illegal, with valid and invalid arguments) checked against a model of the FMI 2.0
//! co-simulation state machine as this runtime implements it (fmu/src/engine.rs and shims.rs):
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
//! This table is a deliberate independent oracle of the runtime's own table (fmu/src/legal.rs):
//! written from the standard, not derived from the code it checks.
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

const SEQUENCES: u64 = 300;
const CALLS: usize = 40;
const MAX_STATES: usize = 4;

// Independent oracle of fmu/src/engine.rs's Phase and fmu/src/legal.rs's tables: kept apart on
// purpose.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

use Phase::*;

// The tables of fmu/src/legal.rs, written again from the standard: kept apart on purpose.
const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Val {
    Real(f64),
    Integer(i32),
    Boolean(bool),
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
                self.known.get(&vars.vr("model")) == Some(&Val::Integer(2))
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

/// How the value-reference and value arrays are passed.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Arrays {
    Normal,
    /// nvr = 0 with NULL arrays.
    Empty,
    NullVr,
    NullValues,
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

impl Fuzzer<'_> {
    /// Compares the status with the expectation and checks that an error was logged; returns
    /// whether the call was as expected.
    fn judge(
        &mut self,
        check: &mut Check<'_>,
        call: &'static str,
        desc: &str,
        got: Status,
        want: &[Status],
    ) -> bool {
        let phase = self.model.now.phase;
        *self.stats.phases.entry(phase).or_default() += 1;
        let e = self.stats.calls.entry(call).or_default();
        e[usize::from(got == Status::Error)] += 1;
        if !want.contains(&got) {
            check.fail(
                format!("{call} in {phase:?}: expected {want:?}, got {got:?}"),
                desc.to_string(),
            );
            return false;
        }
        if got == Status::Error && call != "NULL instance" {
            let log = self.inst.log().unwrap().records();
            if !log
                .iter()
                .any(|r| r.status == 3 && r.category == "logStatusError" && !r.message.is_empty())
            {
                check.fail(
                    format!("{call} in {phase:?}: fmi2Error without a logged message"),
                    desc.to_string(),
                );
            }
        }
        true
    }

    fn expected(legal: bool) -> &'static [Status] {
        if legal {
            &[Status::Ok]
        } else {
            &[Status::Error]
        }
    }

    fn compute_fails(&self) -> Option<bool> {
        self.model.now.compute_fails(self.fmu, self.model.vars)
    }

    /// The statuses a legal computing call may answer: fmi2OK, fmi2Error when the computation
    /// fails, either when that is unknown.
    fn computing(fails: Option<bool>, ok: &'static [Status]) -> &'static [Status] {
        match fails {
            Some(false) => ok,
            Some(true) => &[Status::Error],
            None => &[Status::Ok, Status::Error],
        }
    }

    /// The model's initialization ran (ExitInitializationMode, or a getter in
    /// InitializationMode) and answered `got`: on failure the instance is in Error.
    fn initialized(&mut self, got: Status) -> bool {
        if got == Status::Error {
            self.model.now.phase = Error;
            false
        } else {
            self.model.now.outputs_current = true;
            true
        }
    }

    // -- life cycle ------------------------------------------------------------------------

    fn setup(
        &mut self,
        check: &mut Check<'_>,
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> bool {
        let valid = start.is_finite()
            && tol.is_none_or(|t| t.is_finite() && t > 0.0)
            && stop.is_none_or(|s| s.is_finite() && s >= start);
        let legal = self.model.now.phase == Instantiated && valid;
        let got = self.inst.setup_experiment(tol, start, stop);
        let ok = self.judge(
            check,
            "fmi2SetupExperiment",
            &format!("({tol:?}, {start}, {stop:?})"),
            got,
            Self::expected(legal),
        );
        if ok && legal {
            self.model.now.time = Some(start);
            self.model.now.stop = stop;
            if tol.is_some() && self.fmu == "UnicyclePlant" {
                // The master's tolerance sets the plant's rtol and atol.
                for name in ["rtol", "atol"] {
                    self.model.now.known.remove(&self.model.vars.vr(name));
                }
            }
        }
        ok
    }

    fn enter(&mut self, check: &mut Check<'_>) -> bool {
        let legal = self.model.now.phase == Instantiated;
        let got = self.inst.enter_initialization_mode();
        let ok = self.judge(
            check,
            "fmi2EnterInitializationMode",
            "",
            got,
            Self::expected(legal),
        );
        if ok && legal {
            self.model.now.phase = InitializationMode;
            self.model.now.outputs_current = false;
        }
        ok
    }

    fn exit(&mut self, check: &mut Check<'_>) -> bool {
        let legal = self.model.now.phase == InitializationMode;
        let fails = self.compute_fails();
        let want = if legal {
            Self::computing(fails, &[Status::Ok])
        } else {
            &[Status::Error]
        };
        let got = self.inst.exit_initialization_mode();
        let ok = self.judge(
            check,
            "fmi2ExitInitializationMode",
            &format!("initialization fails: {fails:?}"),
            got,
            want,
        );
        if ok && legal && self.initialized(got) {
            self.model.now.phase = StepComplete;
        }
        ok
    }

    fn do_step(&mut self, check: &mut Check<'_>, t: f64, h: f64) -> bool {
        let time = self.model.now.time;
        let within_stop = self
            .model
            .now
            .stop
            .is_none_or(|stop| t + h <= stop + 1e-9 * stop.abs().max(1.0));
        let legal = self.model.now.phase == StepComplete
            && h.is_finite()
            && h > 0.0
            && t.is_finite()
            && time.is_some_and(|now| (t - now).abs() <= 1e-9 * now.abs().max(1.0))
            && within_stop;
        // Only FeedbackLinearization computes from inputs that may be poisoned.
        let fails = if self.fmu == "FeedbackLinearization" {
            self.compute_fails()
        } else {
            Some(false)
        };
        let want: &[Status] = if !legal {
            &[Status::Error]
        } else if self.fmu == "UnicyclePlant" {
            &[Status::Ok, Status::Discard] // the robot may fall
        } else {
            Self::computing(fails, &[Status::Ok])
        };
        let got = self.inst.do_step(t, h, self.rng.chance(0.5));
        let desc = format!(
            "({t}, {h}) at time {time:?}, stopTime {:?}, step fails: {fails:?}",
            self.model.now.stop
        );
        let ok = self.judge(check, "fmi2DoStep", &desc, got, want);
        if ok && legal {
            let vars = self.model.vars;
            // Outputs with initial = exact are computed from now on.
            self.model
                .now
                .known
                .retain(|vr, _| vars.by_vr(*vr).is_some_and(|v| !v.is_output()));
            match got {
                Status::Ok => self.model.now.time = Some(t + h),
                Status::Discard => {
                    self.model.now.phase = StepFailed;
                    self.model.now.terminated = true;
                    self.model.now.time = None;
                    self.model.now.discarded = Some((t, t + h));
                }
                _ => self.model.now.phase = Error,
            }
        }
        ok
    }

    fn terminate(&mut self, check: &mut Check<'_>) -> bool {
        let legal = matches!(self.model.now.phase, StepComplete | StepFailed);
        let got = self.inst.terminate();
        let ok = self.judge(check, "fmi2Terminate", "", got, Self::expected(legal));
        if ok && legal {
            self.model.now.phase = Terminated;
        }
        ok
    }

    fn reset(&mut self, check: &mut Check<'_>) -> bool {
        let got = self.inst.reset();
        let ok = self.judge(check, "fmi2Reset", "", got, &[Status::Ok]);
        if ok {
            self.model.now = Model::fresh_snapshot(self.model.vars);
        }
        ok
    }

    /// The call that moves the state machine on, with valid arguments.
    fn natural(&mut self, check: &mut Check<'_>) -> bool {
        match self.model.now.phase {
            Instantiated if self.rng.chance(0.5) => self.setup(check, None, 0.0, None),
            Instantiated => self.enter(check),
            InitializationMode => self.exit(check),
            StepComplete => {
                let t = self.model.now.time.unwrap_or(0.0);
                self.do_step(check, t, 1e-3)
            }
            StepFailed => self.terminate(check),
            Terminated | Error => self.reset(check),
        }
    }

    /// One random call. Returns false when the model may have lost track of the instance (a
    /// violation of a state-changing call was recorded).
    fn step(&mut self, check: &mut Check<'_>, null: &Instance) -> bool {
        if let Some(sink) = self.inst.log() {
            sink.clear();
        }
        if self.rng.chance(0.25) {
            return self.natural(check);
        }
        let phase = self.model.now.phase;
        let vars = self.model.vars;
        let inst = self.inst;
        match self.rng.below(100) {
            0..=5 => {
                let tol = *self.rng.pick(&[
                    None,
                    None,
                    Some(1e-6),
                    Some(0.0),
                    Some(-1.0),
                    Some(f64::NAN),
                ]);
                let start = *self
                    .rng
                    .pick(&[0.0, 0.0, 0.25, -1.5, 1e3, f64::NAN, f64::INFINITY]);
                let stop = *self.rng.pick(&[
                    None,
                    Some(start + 1.0),
                    Some(start),
                    Some(start - 1.0),
                    Some(f64::NAN),
                ]);
                self.setup(check, tol, start, stop)
            }
            6..=9 => self.enter(check),
            10..=13 => self.exit(check),
            14..=29 => {
                let now = self.model.now.time.unwrap_or(0.0);
                let t = if self.rng.chance(0.8) {
                    now
                } else {
                    *self
                        .rng
                        .pick(&[now + 0.5, f64::NAN, f64::INFINITY, now - 1.0])
                };
                let h = if self.rng.chance(0.8) {
                    *self.rng.pick(&[1e-3, 1e-2, 1e-4])
                } else {
                    *self
                        .rng
                        .pick(&[0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY])
                };
                self.do_step(check, t, h)
            }
            30..=32 => self.terminate(check),
            33..=35 => self.reset(check),
            36..=47 => {
                let ty = *self
                    .rng
                    .pick(&[Type::Real, Type::Real, Type::Integer, Type::Boolean]);
                self.get(check, ty)
            }
            48..=63 => {
                let ty = *self.rng.pick(&[
                    Type::Real,
                    Type::Real,
                    Type::Real,
                    Type::Integer,
                    Type::Boolean,
                ]);
                let arrays = random_arrays(&mut self.rng);
                let vrs = random_vrs(&mut self.rng, vars, ty);
                self.set(check, ty, arrays, vrs, None)
            }
            64..=66 => self.poison(check),
            67..=68 => {
                let arrays = random_arrays(&mut self.rng);
                let vrs = random_vrs(&mut self.rng, vars, Type::Real);
                let n = if arrays == Arrays::Empty {
                    0
                } else {
                    vrs.len()
                };
                let mut out = vec![None; vrs.len()];
                let vr = (arrays != Arrays::NullVr && n > 0).then_some(&vrs[..]);
                let (got, name, allowed) = if self.rng.chance(0.5) {
                    let o = (arrays != Arrays::NullValues && n > 0).then_some(&mut out[..]);
                    (inst.get_string_raw(vr, n, o), "fmi2GetString", READABLE)
                } else {
                    let values = vec!["x"; vrs.len()];
                    let v = (arrays != Arrays::NullValues && n > 0).then_some(&values[..]);
                    (inst.set_string_raw(vr, n, v), "fmi2SetString", SETTABLE)
                };
                // There are no String variables: only nvr = 0 is a legal call.
                let legal = n == 0 && allowed.contains(&phase);
                self.judge(
                    check,
                    name,
                    &format!("{vrs:?} n = {n} {arrays:?}"),
                    got,
                    Self::expected(legal),
                );
                true
            }
            69..=71 => {
                let known = self.rng.pick(&self.categories).clone();
                let on = self.rng.chance(0.5);
                let (got, legal, desc) = match self.rng.below(6) {
                    0 => (inst.set_debug_logging(on, &[]), true, "all".to_string()),
                    1 => (
                        inst.set_debug_logging(on, &[known.as_str()]),
                        true,
                        known.clone(),
                    ),
                    2 => (
                        inst.set_debug_logging(on, &[known.as_str(), "logNoSuchThing"]),
                        false,
                        "unknown".into(),
                    ),
                    3 => (
                        inst.set_debug_logging_raw(on, Some(&[Some(known.as_str()), None]), 2),
                        false,
                        "NULL entry".into(),
                    ),
                    4 => (
                        inst.set_debug_logging_raw(on, None, 2),
                        false,
                        "NULL array".into(),
                    ),
                    _ => (
                        inst.set_debug_logging_raw(on, None, 0),
                        true,
                        "NULL array, n = 0".into(),
                    ),
                };
                self.judge(
                    check,
                    "fmi2SetDebugLogging",
                    &desc,
                    got,
                    Self::expected(legal),
                );
                true
            }
            72..=75 => self.get_state(check),
            76..=78 => self.set_state(check),
            79..=80 => self.free_state(check),
            81..=82 => self.serialize_round_trip(check),
            83..=88 => {
                self.status(check);
                true
            }
            89..=91 => {
                let out = vars.real_outputs()[0];
                let got = match self.rng.below(4) {
                    0 => inst.cancel_step(),
                    1 => inst.get_directional_derivative(&[out], &[0], &[1.0], &mut [0.0]),
                    2 => inst.set_real_input_derivatives(&[0], &[1], &[1.0]),
                    _ => inst.get_real_output_derivatives(&[out], &[1], &mut [0.0]),
                };
                self.judge(check, "unsupported", "", got, &[Status::Error]);
                true
            }
            _ => {
                let got = match self.rng.below(10) {
                    0 => null.do_step(0.0, 1e-3, true),
                    1 => null.get_real(&[0], &mut [0.0]),
                    2 => null.set_real(&[0], &[0.0]),
                    3 => null.reset(),
                    4 => null.enter_initialization_mode(),
                    5 => null.setup_experiment(None, 0.0, None),
                    6 => null.get_fmu_state(&mut None),
                    7 => null.set_debug_logging(true, &[]),
                    8 => null.get_status(0).0,
                    _ => {
                        null.api().free_instance_null();
                        return true;
                    }
                };
                self.judge(check, "NULL instance", "", got, &[Status::Error]);
                true
            }
        }
    }

    /// Sets values that are admissible one by one but make the next computation fail (see
    /// `Snapshot::compute_fails`).
    fn poison(&mut self, check: &mut Check<'_>) -> bool {
        let vars = self.model.vars;
        match self.fmu {
            // Model 2 with r > R; or a robot that has fallen at its first step (StepFailed).
            "UnicyclePlant" if self.rng.chance(0.5) => {
                self.set(
                    check,
                    Type::Integer,
                    Arrays::Normal,
                    vec![vars.vr("model")],
                    Some(vec![Val::Integer(2)]),
                ) && self.set(
                    check,
                    Type::Real,
                    Arrays::Normal,
                    vec![vars.vr("r")],
                    Some(vec![Val::Real(0.3)]),
                )
            }
            "UnicyclePlant" => {
                let vrs = vec![vars.vr("fall_angle"), vars.vr("beta")];
                self.set(
                    check,
                    Type::Real,
                    Arrays::Normal,
                    vrs,
                    Some(vec![Val::Real(0.01), Val::Real(0.05)]),
                )
            }
            "AdaptiveFuzzy" => self.set(
                check,
                Type::Real,
                Arrays::Normal,
                vec![vars.vr("Q12")],
                Some(vec![Val::Real(1e3)]),
            ),
            _ => {
                let vrs = fl_state(vars);
                let poison = vec![Val::Real(1e200); vrs.len()];
                self.set(check, Type::Real, Arrays::Normal, vrs, Some(poison))
            }
        }
    }

    fn get(&mut self, check: &mut Check<'_>, ty: Type) -> bool {
        let (vars, inst, phase) = (self.model.vars, self.inst, self.model.now.phase);
        let arrays = random_arrays(&mut self.rng);
        let vrs = random_vrs(&mut self.rng, vars, ty);
        let n = if arrays == Arrays::Empty {
            0
        } else {
            vrs.len()
        };
        let all_valid = vrs
            .iter()
            .all(|vr| vars.by_vr(*vr).is_some_and(|v| v.ty == ty));
        // In InitializationMode a getter with nvr > 0 (and non-NULL arrays) first initializes.
        let initializes = phase == InitializationMode
            && n > 0
            && arrays == Arrays::Normal
            && !self.model.now.outputs_current;
        let fails = if initializes {
            self.compute_fails()
        } else {
            Some(false)
        };
        let legal =
            READABLE.contains(&phase) && (n == 0 || (arrays == Arrays::Normal && all_valid));
        if !legal && fails.is_none() {
            // fmi2Error either way: whether the instance went to Error could not be told.
            return true;
        }
        let vr = (arrays != Arrays::NullVr && n > 0).then_some(&vrs[..]);
        let (got, values, name): (Status, Vec<Val>, &'static str) = match ty {
            Type::Real => {
                let mut out = vec![f64::NAN; vrs.len()];
                let o = (arrays != Arrays::NullValues && n > 0).then_some(&mut out[..]);
                (
                    inst.get_real_raw(vr, n, o),
                    out.into_iter().map(Val::Real).collect(),
                    "fmi2GetReal",
                )
            }
            Type::Integer => {
                let mut out = vec![i32::MIN; vrs.len()];
                let o = (arrays != Arrays::NullValues && n > 0).then_some(&mut out[..]);
                (
                    inst.get_integer_raw(vr, n, o),
                    out.into_iter().map(Val::Integer).collect(),
                    "fmi2GetInteger",
                )
            }
            _ => {
                let mut out = vec![-7; vrs.len()];
                let o = (arrays != Arrays::NullValues && n > 0).then_some(&mut out[..]);
                let got = inst.get_boolean_raw(vr, n, o);
                if got == Status::Ok && n > 0 && out.iter().any(|&b| b != 0 && b != 1) {
                    check.fail(
                        "fmi2GetBoolean: value other than fmi2True/fmi2False".into(),
                        format!("{out:?}"),
                    );
                }
                (
                    got,
                    out.into_iter().map(|b| Val::Boolean(b != 0)).collect(),
                    "fmi2GetBoolean",
                )
            }
        };
        let desc =
            format!("{vrs:?} n = {n} {arrays:?}, initializes: {initializes}, fails: {fails:?}");
        let want = if legal {
            Self::computing(fails, &[Status::Ok])
        } else {
            &[Status::Error]
        };
        let ok = self.judge(check, name, &desc, got, want);
        if ok && initializes && READABLE.contains(&phase) {
            // Initialization ran before the value references were checked; a read that cannot
            // be computed leaves the instance in initialization mode, outputs still pending.
            let init_failed = fails == Some(true) || (fails.is_none() && got == Status::Error);
            if !init_failed {
                self.initialized(Status::Ok);
            }
        }
        if ok && legal && n > 0 && got == Status::Ok {
            for (vr, got) in vrs.iter().zip(&values) {
                if let Some(want) = self.model.now.known.get(vr) {
                    let same = match (want, got) {
                        (Val::Real(a), Val::Real(b)) => a.to_bits() == b.to_bits(),
                        (a, b) => a == b,
                    };
                    if !same {
                        let var = &vars.by_vr(*vr).unwrap().name;
                        check.fail(
                            format!("{var} reads back a different value than was set"),
                            format!("got {got:?}, expected {want:?} in {phase:?}"),
                        );
                        return false;
                    }
                }
                if let Val::Real(x) = got {
                    if matches!(phase, StepComplete | StepFailed | Terminated) && !x.is_finite() {
                        check.fail(
                            format!("{name}: non-finite value"),
                            format!("vr {vr} = {x}"),
                        );
                    }
                }
            }
        }
        ok
    }

    /// A setter call; `forced` values instead of random ones (all valid then).
    fn set(
        &mut self,
        check: &mut Check<'_>,
        ty: Type,
        arrays: Arrays,
        vrs: Vec<u32>,
        forced: Option<Vec<Val>>,
    ) -> bool {
        let (vars, inst, phase) = (self.model.vars, self.inst, self.model.now.phase);
        let n = if arrays == Arrays::Empty {
            0
        } else {
            vrs.len()
        };
        let mut legal = SETTABLE.contains(&phase) && (n == 0 || arrays == Arrays::Normal);
        let mut values: Vec<Val> = Vec::new();
        for (i, &vr) in vrs.iter().enumerate() {
            let var = vars.by_vr(vr).filter(|v| v.ty == ty);
            let settable = var.is_some_and(|v| match phase {
                Instantiated => v.settable_instantiated(),
                InitializationMode => v.settable_initialization(),
                _ => v.settable_stepping(),
            });
            let value = if let Some(f) = &forced {
                f[i]
            } else {
                let valid = self.rng.chance(0.85);
                match (var.and_then(|v| random_value(&mut self.rng, v, valid)), var) {
                    (Some(x), _) => {
                        legal &= valid || n == 0;
                        x
                    }
                    (None, Some(v)) => random_value(&mut self.rng, v, true).expect("a valid value"),
                    (None, None) => match ty {
                        Type::Real => Val::Real(0.0),
                        Type::Integer => Val::Integer(1),
                        _ => Val::Boolean(false),
                    },
                }
            };
            legal &= n == 0 || settable;
            values.push(value);
        }
        let vr = (arrays != Arrays::NullVr && n > 0).then_some(&vrs[..]);
        let nulls = arrays == Arrays::NullValues && n > 0;
        let (got, name) = match ty {
            Type::Real => {
                let v: Vec<f64> = values
                    .iter()
                    .map(|x| if let Val::Real(x) = x { *x } else { 0.0 })
                    .collect();
                (
                    inst.set_real_raw(vr, n, (!nulls).then_some(&v[..])),
                    "fmi2SetReal",
                )
            }
            Type::Integer => {
                let v: Vec<i32> = values
                    .iter()
                    .map(|x| if let Val::Integer(x) = x { *x } else { 0 })
                    .collect();
                (
                    inst.set_integer_raw(vr, n, (!nulls).then_some(&v[..])),
                    "fmi2SetInteger",
                )
            }
            _ => {
                let v: Vec<i32> = values
                    .iter()
                    .map(|x| i32::from(matches!(x, Val::Boolean(true))))
                    .collect();
                (
                    inst.set_boolean_raw(vr, n, (!nulls).then_some(&v[..])),
                    "fmi2SetBoolean",
                )
            }
        };
        let desc = format!("{vrs:?} = {values:?} n = {n} {arrays:?}");
        let ok = self.judge(check, name, &desc, got, Self::expected(legal));
        if ok && legal {
            for (vr, v) in vrs.iter().zip(values).take(n) {
                if !vars.by_vr(*vr).is_some_and(|v| v.is_approx_output()) {
                    self.model.now.known.insert(*vr, v);
                }
            }
            if phase == InitializationMode {
                self.model.now.outputs_current = false;
            }
        }
        ok
    }

    // -- FMU state -------------------------------------------------------------------------

    fn get_state(&mut self, check: &mut Check<'_>) -> bool {
        if self.rng.chance(0.1) {
            let got = self.inst.get_fmu_state_null();
            return self.judge(
                check,
                "fmi2GetFMUstate",
                "NULL FMUstate*",
                got,
                &[Status::Error],
            );
        }
        let snapshot = self.model.now.clone();
        let saved = &mut self.model.saved;
        if !saved.is_empty() && (saved.len() >= MAX_STATES || self.rng.chance(0.3)) {
            let k = self.rng.below(saved.len());
            let mut state = saved[k].0.take();
            let got = self.inst.get_fmu_state(&mut state);
            saved[k] = (state, snapshot);
            self.judge(check, "fmi2GetFMUstate", "overwrite", got, &[Status::Ok])
        } else {
            let mut state = None;
            let got = self.inst.get_fmu_state(&mut state);
            if state.is_some() {
                saved.push((state, snapshot));
            }
            self.judge(check, "fmi2GetFMUstate", "new", got, &[Status::Ok])
        }
    }

    fn set_state(&mut self, check: &mut Check<'_>) -> bool {
        if self.model.saved.is_empty() || self.rng.chance(0.1) {
            let got = self.inst.set_fmu_state_null();
            return self.judge(check, "fmi2SetFMUstate", "NULL", got, &[Status::Error]);
        }
        let k = self.rng.below(self.model.saved.len());
        let got = self
            .inst
            .set_fmu_state(self.model.saved[k].0.as_ref().unwrap());
        let ok = self.judge(
            check,
            "fmi2SetFMUstate",
            &format!("saved #{k}"),
            got,
            &[Status::Ok],
        );
        if ok {
            self.model.now = self.model.saved[k].1.clone();
        }
        ok
    }

    fn free_state(&mut self, check: &mut Check<'_>) -> bool {
        match self.rng.below(5) {
            0 => {
                let got = self.inst.free_fmu_state_null();
                self.judge(
                    check,
                    "fmi2FreeFMUstate",
                    "NULL FMUstate*",
                    got,
                    &[Status::Error],
                )
            }
            1 => {
                let got = self.inst.free_fmu_state(&mut None);
                self.judge(
                    check,
                    "fmi2FreeFMUstate",
                    "*FMUstate = NULL",
                    got,
                    &[Status::Ok],
                )
            }
            _ if !self.model.saved.is_empty() => {
                let k = self.rng.below(self.model.saved.len());
                let (mut state, snapshot) = self.model.saved.remove(k);
                let got = self.inst.free_fmu_state(&mut state);
                let ok = self.judge(
                    check,
                    "fmi2FreeFMUstate",
                    &format!("saved #{k}"),
                    got,
                    &[Status::Ok],
                );
                if state.is_some() {
                    check.fail(
                        "fmi2FreeFMUstate did not clear the pointer".into(),
                        String::new(),
                    );
                    self.model.saved.push((state, snapshot));
                    return false;
                }
                ok
            }
            _ => true,
        }
    }

    fn serialize_round_trip(&mut self, check: &mut Check<'_>) -> bool {
        if self.model.saved.is_empty() || self.model.saved.len() >= MAX_STATES {
            return true;
        }
        let k = self.rng.below(self.model.saved.len());
        let snapshot = self.model.saved[k].1.clone();
        let bytes = match self
            .inst
            .serialize_fmu_state(self.model.saved[k].0.as_ref().unwrap())
        {
            Ok(b) => b,
            Err(s) => return self.judge(check, "fmi2SerializeFMUstate", "", s, &[Status::Ok]),
        };
        let (got, state) = self.inst.deserialize_fmu_state(&bytes);
        if state.is_some() {
            self.model.saved.push((state, snapshot));
        }
        self.judge(check, "fmi2DeSerializeFMUstate", "", got, &[Status::Ok])
    }

    // -- status ----------------------------------------------------------------------------

    fn status(&mut self, check: &mut Check<'_>) {
        let (inst, phase) = (self.inst, self.model.now.phase);
        let allowed = STATUS.contains(&phase);
        let kind = *self.rng.pick(&[0, 1, 2, 3, 99, -1]);
        let desc = format!("kind {kind}");
        // Only fmi2LastSuccessfulTime (2, Real) and fmi2Terminated (3, Boolean) exist; every other
        // kind of every type answers fmi2Discard.
        let want = |exists: bool| -> &'static [Status] {
            match (allowed, exists) {
                (false, _) => &[Status::Error],
                (true, true) => &[Status::Ok],
                (true, false) => &[Status::Discard],
            }
        };
        match self.rng.below(6) {
            0 => {
                let (got, _) = inst.get_status(kind);
                self.judge(check, "fmi2GetStatus", &desc, got, want(false));
            }
            1 => {
                let (got, _) = inst.get_integer_status(kind);
                self.judge(check, "fmi2GetIntegerStatus", &desc, got, want(false));
            }
            2 => {
                let (got, _) = inst.get_string_status(kind);
                self.judge(check, "fmi2GetStringStatus", &desc, got, want(false));
            }
            3 => {
                if self.rng.chance(0.1) {
                    let got = inst.get_real_status_null(kind);
                    self.judge(
                        check,
                        "fmi2GetRealStatus",
                        "NULL value",
                        got,
                        &[Status::Error],
                    );
                    return;
                }
                let (got, value) = inst.get_real_status(kind);
                let ok = self.judge(check, "fmi2GetRealStatus", &desc, got, want(kind == 2));
                if ok && got == Status::Ok {
                    let right = match (self.model.now.time, self.model.now.discarded) {
                        (Some(t), _) => t.to_bits() == value.to_bits(),
                        (None, Some((a, b))) => (a..=b).contains(&value),
                        (None, None) => true,
                    };
                    if !right {
                        check.fail(
                            "fmi2GetRealStatus(fmi2LastSuccessfulTime): wrong time".into(),
                            format!("{value}, model time {:?}", self.model.now.time),
                        );
                    }
                }
            }
            _ => {
                if self.rng.chance(0.1) {
                    let got = inst.get_boolean_status_null(kind);
                    self.judge(
                        check,
                        "fmi2GetBooleanStatus",
                        "NULL value",
                        got,
                        &[Status::Error],
                    );
                    return;
                }
                let (got, value) = inst.get_boolean_status(kind);
                let ok = self.judge(check, "fmi2GetBooleanStatus", &desc, got, want(kind == 3));
                if ok && got == Status::Ok && value != i32::from(self.model.now.terminated) {
                    check.fail(
                        "fmi2GetBooleanStatus(fmi2Terminated): wrong value".into(),
                        format!("{value}"),
                    );
                }
            }
        }
    }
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
