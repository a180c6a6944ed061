//! The same get and set calls, with and without logCalls, give the same answers to the bit: for
//! every FMU, seeded sequences of calls (all three types, valid and refused values, edge values
//! such as -0, 5e-324, the infinities, NaN, i32::MIN and MAX, unknown value references, variables
//! of another type, NULL arrays, nvr = 0) interleaved with the lifecycle calls that move an
//! instance through every state (Instantiated, InitializationMode, StepComplete, StepFailed,
//! Terminated, Error) are made on two instances, one of which logs its calls
//! (fmi2SetDebugLogging(logCalls)). Compared after every call: the status, every value read back
//! (bits) and every message apart from the logCalls ones, which the logging instance must add.
//! DIFF_SEED=<seed> reruns one sequence.
#![forbid(unsafe_code)]

use std::sync::Arc;

use conformance::phase::{Arrays, Phase};
use conformance::*;

const SEQUENCES: u64 = 24;
const CALLS: usize = 500;

/// The two instances: `plain` does not log calls, `logging` does.
struct Twins<'a> {
    id: &'static str,
    vars: &'a Vars,
    plain: Instance,
    logging: Instance,
    rng: Rng,
    phase: Phase,
    time: f64,
    /// Each phase a call was made in, and how many get/set calls answered fmi2OK and fmi2Error.
    seen: std::collections::BTreeSet<Phase>,
    ok: usize,
    refused: usize,
}

/// A value for a Real variable: mostly an ordinary one (near its start value, inside its range),
/// else on or just past a bound, or an edge value.
fn real_value(rng: &mut Rng, v: Option<&Var>) -> f64 {
    let (lo, hi) = v.map_or((None, None), |v| (v.min, v.max));
    let start = v.filter(|v| v.start.is_some()).map(Var::start_real);
    let mut ordinary = vec![rng.range(-0.2, 0.2)];
    ordinary.extend(start.map(|s| s * rng.range(0.9, 1.1)));
    if let (Some(lo), Some(hi)) = (lo, hi) {
        ordinary.push(rng.range(lo, hi));
    }
    if rng.chance(0.6) {
        return *rng.pick(&ordinary);
    }
    let mut edges = vec![
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        f64::MAX,
        -f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        1e200,
    ];
    for b in [lo, hi].into_iter().flatten() {
        edges.extend([b, b.next_down(), b.next_up()]);
    }
    *rng.pick(&edges)
}

fn integer_value(rng: &mut Rng, v: Option<&Var>) -> i32 {
    let mut options = vec![0, 1, 2, 3, -1, i32::MIN, i32::MAX, rng.below(100) as i32];
    if let Some(v) = v {
        if v.start.is_some() {
            options.push(v.start_integer());
        }
        for b in [v.min, v.max].into_iter().flatten() {
            let b = b as i32;
            options.extend([b, b.saturating_sub(1), b.saturating_add(1)]);
        }
    }
    *rng.pick(&options)
}

/// Raw fmi2Boolean values: any non-zero one is true.
fn boolean_value(rng: &mut Rng) -> i32 {
    *rng.pick(&[0, 1, 1, 0, 2, -1, i32::MIN])
}

impl Twins<'_> {
    /// Runs `call` on both instances and compares what they answered and logged; `what` names
    /// the call in a failure.
    fn both<T: PartialEq + std::fmt::Debug>(
        &mut self,
        what: &str,
        get_set: Option<&str>,
        call: impl Fn(&Instance) -> (Status, T),
    ) -> Status {
        self.seen.insert(self.phase);
        let (a, a_out) = call(&self.plain);
        let (b, b_out) = call(&self.logging);
        let a_log = self.plain.log().unwrap().take();
        let b_log = self.logging.log().unwrap().take();
        let (b_calls, b_rest): (Vec<_>, Vec<_>) =
            b_log.into_iter().partition(|r| r.category == "logCalls");
        let place = format!("{} in {:?}: {what}", self.id, self.phase);
        assert_eq!(a, b, "{place}: status");
        assert_eq!(a_out, b_out, "{place}: values read back (bits)");
        assert_eq!(a_log, b_rest, "{place}: messages");
        assert!(
            a_log.iter().all(|r| r.category != "logCalls"),
            "{place}: the plain instance logged calls: {a_log:?}"
        );
        if let Some(function) = get_set {
            assert!(
                b_calls.iter().any(|r| r.message.starts_with(function)),
                "{place}: the logging instance did not log the call: {b_calls:?}"
            );
            assert!(
                a == Status::Ok || !a_log.is_empty(),
                "{place}: {a:?} without a message"
            );
            match a {
                Status::Ok => self.ok += 1,
                _ => self.refused += 1,
            }
        }
        a
    }

    fn arrays(&mut self) -> Arrays {
        match self.rng.below(16) {
            0 => Arrays::Empty,
            1 => Arrays::NullVr,
            2 => Arrays::NullValues,
            _ => Arrays::Normal,
        }
    }

    /// 1 to 12 value references: mostly of type `ty`, some of another type, some unknown.
    fn vrs(&mut self, ty: Type) -> Vec<u32> {
        let vars = self.vars;
        let of_type: Vec<u32> = vars
            .list
            .iter()
            .filter(|v| v.ty == ty)
            .map(|v| v.vr)
            .collect();
        let most = if self.rng.chance(0.6) { 3 } else { 12 };
        let n = 1 + self.rng.below(most);
        (0..n)
            .map(|_| match self.rng.below(20) {
                0 => vars.unknown_vr() + self.rng.below(3) as u32,
                1 => u32::MAX,
                2 | 3 => self.rng.pick(&vars.list).vr,
                _ if !of_type.is_empty() => *self.rng.pick(&of_type),
                _ => self.rng.pick(&vars.list).vr,
            })
            .collect()
    }

    fn get(&mut self, ty: Type) {
        let (arrays, vrs) = (self.arrays(), self.vrs(ty));
        let n = if arrays == Arrays::Empty {
            0
        } else {
            vrs.len()
        };
        let vr = (arrays != Arrays::NullVr || n == 0).then_some(&vrs[..]);
        let nulls = arrays == Arrays::NullValues && n > 0;
        let what = format!("get {ty:?} {vrs:?} n = {n} {arrays:?}");
        match ty {
            Type::Real => self.both(&what, Some("fmi2GetReal"), |inst| {
                // NaN-free filler with a distinct pattern, so that a value left unwritten shows.
                let mut out = vec![-1.25e-7; vrs.len()];
                let s = inst.get_real_raw(vr, n, (!nulls).then_some(&mut out[..]));
                (s, bits(&out))
            }),
            Type::Integer => self.both(&what, Some("fmi2GetInteger"), |inst| {
                let mut out = vec![-7; vrs.len()];
                let s = inst.get_integer_raw(vr, n, (!nulls).then_some(&mut out[..]));
                (s, out)
            }),
            _ => self.both(&what, Some("fmi2GetBoolean"), |inst| {
                let mut out = vec![-7; vrs.len()];
                let s = inst.get_boolean_raw(vr, n, (!nulls).then_some(&mut out[..]));
                (s, out)
            }),
        };
    }

    fn set(&mut self, ty: Type) {
        let (arrays, vrs) = (self.arrays(), self.vrs(ty));
        self.set_these(ty, arrays, vrs);
    }

    fn set_these(&mut self, ty: Type, arrays: Arrays, vrs: Vec<u32>) {
        let vars = self.vars;
        let n = if arrays == Arrays::Empty {
            0
        } else {
            vrs.len()
        };
        let vr = (arrays != Arrays::NullVr || n == 0).then_some(&vrs[..]);
        let nulls = arrays == Arrays::NullValues && n > 0;
        // The variable the value is for, if it is of the call's type.
        let var = |vr: u32| vars.by_vr(vr).filter(|v| v.ty == ty);
        let rng = &mut self.rng;
        let values = match ty {
            Type::Real => SetValues::Real(vrs.iter().map(|&r| real_value(rng, var(r))).collect()),
            Type::Integer => {
                SetValues::Integer(vrs.iter().map(|&r| integer_value(rng, var(r))).collect())
            }
            _ => SetValues::Boolean(vrs.iter().map(|_| boolean_value(rng)).collect()),
        };
        let what = format!("set {ty:?} {vrs:?} = {values:?} n = {n} {arrays:?}");
        self.both(&what, Some(values.function()), |inst| {
            (values.set_raw(inst, vr, n, nulls), ())
        });
    }

    /// Every variable of every type read in one call per type.
    fn read_everything(&mut self) {
        for ty in [Type::Real, Type::Integer, Type::Boolean] {
            let vrs: Vec<u32> = self
                .vars
                .list
                .iter()
                .filter(|v| v.ty == ty)
                .map(|v| v.vr)
                .collect();
            if !vrs.is_empty() {
                let what = format!("read every {ty:?}");
                self.both(&what, None, |inst| match ty {
                    Type::Real => {
                        let mut out = vec![0.0; vrs.len()];
                        (inst.get_real(&vrs, &mut out), bits(&out))
                    }
                    Type::Integer => {
                        let mut out = vec![0; vrs.len()];
                        let s = inst.get_integer(&vrs, &mut out);
                        (s, out.into_iter().map(|x| x as u64).collect())
                    }
                    _ => {
                        let mut out = vec![false; vrs.len()];
                        let s = inst.get_boolean(&vrs, &mut out);
                        (s, out.into_iter().map(u64::from).collect())
                    }
                });
            }
        }
    }

    /// Admissible values that make the next computation fail or the plant fall (as the fuzzer's
    /// `poison`): how the twins reach StepFailed and Error.
    fn poison(&mut self) {
        let vars = self.vars;
        let real = |names: &[&str]| names.iter().map(|n| vars.vr(n)).collect::<Vec<_>>();
        let (ty, vrs, values): (Type, Vec<u32>, Vec<f64>) = match self.id {
            "UnicyclePlant" if self.rng.chance(0.5) => {
                let what = "poison: equations 2";
                let vr = [vars.vr("equations")];
                self.both(what, Some("fmi2SetInteger"), |inst| {
                    (inst.set_integer(&vr, &[2]), ())
                });
                (Type::Real, real(&["r"]), vec![0.3])
            }
            "UnicyclePlant" => (Type::Real, real(&["fall_angle", "beta"]), vec![0.01, 0.05]),
            "AdaptiveFuzzy" => (Type::Real, real(&["Q12"]), vec![1e3]),
            _ => {
                let vrs = real_inputs(vars);
                let n = vrs.len();
                (Type::Real, vrs, vec![1e200; n])
            }
        };
        let what = format!("poison {ty:?} {vrs:?} = {values:?}");
        self.both(&what, Some("fmi2SetReal"), |inst| {
            (inst.set_real(&vrs, &values), ())
        });
    }

    fn lifecycle(&mut self) {
        let h = 1e-3;
        match self.rng.below(7) {
            0 => {
                let s = self.both("setup", None, |i| {
                    (i.setup_experiment(None, 0.0, Some(1.0)), ())
                });
                if s == Status::Ok {
                    self.time = 0.0;
                }
            }
            1 => {
                if self.both("enter", None, |i| (i.enter_initialization_mode(), ())) == Status::Ok {
                    self.phase = Phase::InitializationMode;
                }
            }
            2 => match self.both("exit", None, |i| (i.exit_initialization_mode(), ())) {
                Status::Ok => self.phase = Phase::StepComplete,
                _ if self.phase == Phase::InitializationMode => self.phase = Phase::Error,
                _ => {}
            },
            3 | 4 => {
                let t = self.time;
                match self.both("step", None, |i| (i.do_step(t, h, false), ())) {
                    Status::Ok => self.time = t + h,
                    Status::Discard => self.phase = Phase::StepFailed,
                    _ if self.phase == Phase::StepComplete && t + h <= 1.0 => {
                        self.phase = Phase::Error
                    }
                    _ => {}
                }
            }
            5 => {
                if self.both("terminate", None, |i| (i.terminate(), ())) == Status::Ok {
                    self.phase = Phase::Terminated;
                }
            }
            _ => {
                if self.both("reset", None, |i| (i.reset(), ())) == Status::Ok {
                    self.phase = Phase::Instantiated;
                    self.time = 0.0;
                }
            }
        }
    }

    fn step(&mut self) {
        let ty = *self.rng.pick(&[Type::Real, Type::Integer, Type::Boolean]);
        match self.rng.below(40) {
            0..=13 => self.get(ty),
            14..=29 => self.set(ty),
            30 => self.poison(),
            31 | 32 => self.read_everything(),
            _ => self.lifecycle(),
        }
    }
}

fn twin(api: &Arc<Fmi2Api>, logs: bool) -> Instance {
    let inst = instantiate(api, "twin");
    if logs {
        expect(
            &inst,
            inst.set_debug_logging(true, &["logCalls"]),
            Status::Ok,
            "fmi2SetDebugLogging(logCalls)",
        );
    }
    inst.log().unwrap().clear();
    inst
}

#[test]
fn get_and_set_answer_the_same_with_and_without_log_calls() {
    let seeds: Vec<u64> = match std::env::var("DIFF_SEED") {
        Ok(s) => vec![s.parse().expect("DIFF_SEED is a number")],
        Err(_) => (0..SEQUENCES).collect(),
    };
    for (id, _) in FMUS {
        let (api, vars) = api_and_vars(id);
        let (mut ok, mut refused) = (0, 0);
        let mut seen = std::collections::BTreeSet::new();
        for &seed in &seeds {
            let mut t = Twins {
                id,
                vars: &vars,
                plain: twin(&api, false),
                logging: twin(&api, true),
                rng: Rng::new(seed ^ 0xd1ff),
                phase: Phase::Instantiated,
                time: 0.0,
                seen: Default::default(),
                ok: 0,
                refused: 0,
            };
            for _ in 0..CALLS {
                t.step();
            }
            assert_log_clean(&t.plain);
            assert_log_clean(&t.logging);
            ok += t.ok;
            refused += t.refused;
            seen.extend(t.seen);
        }
        println!("{id}: {ok} get/set calls answered fmi2OK, {refused} refused; states {seen:?}");
        // Not vacuous: both kinds of answers, in every state (one sequence run alone may not
        // reach them all).
        assert!(
            ok > 100 && refused > 100,
            "{id}: {ok} OK, {refused} refused"
        );
        if seeds.len() > 1 {
            // Only the plant discards steps (it falls); the controllers never do.
            let missing: Vec<_> = conformance::phase::CO_SIMULATION
                .iter()
                .filter(|&&p| {
                    !seen.contains(&p) && (p != Phase::StepFailed || id == "UnicyclePlant")
                })
                .collect();
            assert!(missing.is_empty(), "{id}: no call made in {missing:?}");
        }
    }
}
