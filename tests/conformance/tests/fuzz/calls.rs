//! The fuzzer's life-cycle calls and the random choice of the next call, each judged against the
//! oracle of main.rs.

use super::*;

impl Fuzzer<'_> {
    /// Compares the status with the expectation and checks that an error was logged; returns
    /// whether the call was as expected.
    pub(crate) fn judge(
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

    pub(crate) fn expected(legal: bool) -> &'static [Status] {
        if legal {
            &[Status::Ok]
        } else {
            &[Status::Error]
        }
    }

    pub(crate) fn compute_fails(&self) -> Option<bool> {
        self.model.now.compute_fails(self.fmu, self.model.vars)
    }

    /// The statuses a legal computing call may answer: fmi2OK, fmi2Error when the computation
    /// fails, either when that is unknown.
    pub(crate) fn computing(fails: Option<bool>, ok: &'static [Status]) -> &'static [Status] {
        match fails {
            Some(false) => ok,
            Some(true) => &[Status::Error],
            None => &[Status::Ok, Status::Error],
        }
    }

    /// The model's initialization ran (ExitInitializationMode, or a getter in
    /// InitializationMode) and answered `got`: on failure the instance is in Error.
    pub(crate) fn initialized(&mut self, got: Status) -> bool {
        if got == Status::Error {
            self.model.now.phase = Error;
            false
        } else {
            self.model.now.outputs_current = true;
            true
        }
    }

    // -- life cycle ------------------------------------------------------------------------

    pub(crate) fn setup(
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

    pub(crate) fn enter(&mut self, check: &mut Check<'_>) -> bool {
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

    pub(crate) fn exit(&mut self, check: &mut Check<'_>) -> bool {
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

    pub(crate) fn do_step(&mut self, check: &mut Check<'_>, t: f64, h: f64) -> bool {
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
            if matches!(got, Status::Ok | Status::Discard) {
                // A step leaves its outputs computed.
                self.model.now.outputs_current = true;
            }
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

    pub(crate) fn terminate(&mut self, check: &mut Check<'_>) -> bool {
        let legal = matches!(self.model.now.phase, StepComplete | StepFailed);
        let got = self.inst.terminate();
        let ok = self.judge(check, "fmi2Terminate", "", got, Self::expected(legal));
        if ok && legal {
            self.model.now.phase = Terminated;
        }
        ok
    }

    pub(crate) fn reset(&mut self, check: &mut Check<'_>) -> bool {
        let got = self.inst.reset();
        let ok = self.judge(check, "fmi2Reset", "", got, &[Status::Ok]);
        if ok {
            self.model.now = Model::fresh_snapshot(self.model.vars);
        }
        ok
    }

    /// The call that moves the state machine on, with valid arguments.
    pub(crate) fn natural(&mut self, check: &mut Check<'_>) -> bool {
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
            // The fuzzer drives co-simulation instances only; the Model Exchange states are
            // checked by me_lifecycle.rs.
            EventMode | ContinuousTimeMode => {
                unreachable!("a co-simulation instance in {:?}", self.model.now.phase)
            }
        }
    }

    /// One random call. Returns false when the model may have lost track of the instance (a
    /// violation of a state-changing call was recorded).
    pub(crate) fn step(&mut self, check: &mut Check<'_>, null: &Instance) -> bool {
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
}
