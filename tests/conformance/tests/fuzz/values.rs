//! The fuzzer's get and set calls, and the admissible values that make the next computation fail.

use super::*;

impl Fuzzer<'_> {
    /// Sets values that are admissible one by one but make the next computation fail (see
    /// `Snapshot::compute_fails`).
    pub(crate) fn poison(&mut self, check: &mut Check<'_>) -> bool {
        let vars = self.model.vars;
        match self.fmu {
            // Model 2 with r > R; or a robot that has fallen at its first step (StepFailed).
            "UnicyclePlant" if self.rng.chance(0.5) => {
                self.set(
                    check,
                    Type::Integer,
                    Arrays::Normal,
                    vec![vars.vr("equations")],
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

    pub(crate) fn get(&mut self, check: &mut Check<'_>, ty: Type) -> bool {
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
        // A getter with nvr > 0 (and non-NULL arrays) that reads a computed value after a set
        // first computes: in InitializationMode by initializing (a copy), while stepping by
        // evaluating the model at the inputs set.
        let reads_computed = vrs.iter().any(|&vr| vars.computed(vr));
        let computes = n > 0
            && arrays == Arrays::Normal
            && !self.model.now.outputs_current
            && reads_computed
            && matches!(phase, InitializationMode | StepComplete);
        let initializes = computes && phase == InitializationMode;
        let fails = match (computes, phase) {
            (false, _) => Some(false),
            (true, InitializationMode) => self.compute_fails(),
            // Only the feedback law's poisoned inputs are known to fail an evaluation; the
            // plant's response to the fuzzer's extreme inputs may or may not be finite.
            (true, _) => match self.fmu {
                "FeedbackLinearization" => self.compute_fails(),
                "AdaptiveFuzzy" => Some(false),
                _ => None,
            },
        };
        let legal =
            READABLE.contains(&phase) && (n == 0 || (arrays == Arrays::Normal && all_valid));
        if !legal && fails.is_none() {
            // fmi2Error either way: whether the instance went to Error could not be told.
            return true;
        }
        let vr = (arrays != Arrays::NullVr && n > 0).then_some(&vrs[..]);
        let null_out = arrays == Arrays::NullValues || n == 0;
        let len = vrs.len();
        let (got, values, name): (Status, Vec<Val>, &'static str) = match ty {
            Type::Real => {
                let (got, out) = read_raw(f64::NAN, len, null_out, |o| inst.get_real_raw(vr, n, o));
                (got, out.into_iter().map(Val::Real).collect(), "fmi2GetReal")
            }
            Type::Integer => {
                let get = |o: Option<&mut [i32]>| inst.get_integer_raw(vr, n, o);
                let (got, out) = read_raw(i32::MIN, len, null_out, get);
                let values = out.into_iter().map(Val::Integer).collect();
                (got, values, "fmi2GetInteger")
            }
            _ => {
                let get = |o: Option<&mut [i32]>| inst.get_boolean_raw(vr, n, o);
                let (got, out) = read_raw(-7, len, null_out, get);
                if got == Status::Ok && n > 0 && out.iter().any(|&b| b != 0 && b != 1) {
                    check.fail(
                        "fmi2GetBoolean: value other than fmi2True/fmi2False".into(),
                        format!("{out:?}"),
                    );
                }
                let values = out.into_iter().map(|b| Val::Boolean(b != 0)).collect();
                (got, values, "fmi2GetBoolean")
            }
        };
        let desc = format!("{vrs:?} n = {n} {arrays:?}, computes: {computes}, fails: {fails:?}");
        let want = if legal {
            Self::computing(fails, &[Status::Ok])
        } else {
            &[Status::Error]
        };
        let ok = self.judge(check, name, &desc, got, want);
        if ok && computes && phase == StepComplete && got == Status::Ok {
            self.model.now.outputs_current = true;
        }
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
    pub(crate) fn set(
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
        // A value of another type than the call's is sent as 0 (false).
        let typed = match ty {
            Type::Real => SetValues::Real(values.iter().map(Val::real).collect()),
            Type::Integer => SetValues::Integer(values.iter().map(Val::integer).collect()),
            _ => SetValues::Boolean(values.iter().map(Val::boolean).collect()),
        };
        let (got, name) = (typed.set_raw(inst, vr, n, nulls), typed.function());
        let desc = format!("{vrs:?} = {values:?} n = {n} {arrays:?}");
        let ok = self.judge(check, name, &desc, got, Self::expected(legal));
        if ok && legal {
            for (vr, v) in vrs.iter().zip(values).take(n) {
                if !vars.by_vr(*vr).is_some_and(|v| v.is_approx_output()) {
                    self.model.now.known.insert(*vr, v);
                }
            }
            // A set makes the computed values stale in every state (they are recomputed at the
            // next read of one of them).
            if n > 0 {
                self.model.now.outputs_current = false;
            }
        }
        ok
    }
}

/// A raw fmi2Get<Type> by `get` into `len` elements filled with `fill` first, to see what the
/// call wrote (`null`: a NULL value array instead): the status and the elements.
fn read_raw<T: Copy>(
    fill: T,
    len: usize,
    null: bool,
    get: impl FnOnce(Option<&mut [T]>) -> Status,
) -> (Status, Vec<T>) {
    let mut out = vec![fill; len];
    let got = get((!null).then_some(&mut out[..]));
    (got, out)
}
