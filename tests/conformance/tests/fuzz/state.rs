//! The fuzzer's FMU-state calls (get, set, free, serialize round trip) and the status getters.

use super::*;

impl Fuzzer<'_> {
    // -- FMU state -------------------------------------------------------------------------

    pub(crate) fn get_state(&mut self, check: &mut Check<'_>) -> bool {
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

    pub(crate) fn set_state(&mut self, check: &mut Check<'_>) -> bool {
        if self.model.saved.is_empty() || self.rng.chance(0.1) {
            let got = self.inst.set_fmu_state_null();
            return self.judge(check, "fmi2SetFMUstate", "NULL", got, &[Status::Error]);
        }
        let k = self.rng.below(self.model.saved.len());
        let got = self
            .inst
            .set_fmu_state(self.model.saved[k].0.as_ref().unwrap());
        let saved = format!("saved #{k}");
        let ok = self.judge(check, "fmi2SetFMUstate", &saved, got, &[Status::Ok]);
        if ok {
            self.model.now = self.model.saved[k].1.clone();
        }
        ok
    }

    pub(crate) fn free_state(&mut self, check: &mut Check<'_>) -> bool {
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
                let saved = format!("saved #{k}");
                let ok = self.judge(check, "fmi2FreeFMUstate", &saved, got, &[Status::Ok]);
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

    pub(crate) fn serialize_round_trip(&mut self, check: &mut Check<'_>) -> bool {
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

    pub(crate) fn status(&mut self, check: &mut Check<'_>) {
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
        let which = self.rng.below(6);
        // The Real and the Boolean one, now and then with a NULL value pointer.
        if which >= 3 && self.rng.chance(0.1) {
            let (got, function) = match which {
                3 => (inst.get_real_status_null(kind), "fmi2GetRealStatus"),
                _ => (inst.get_boolean_status_null(kind), "fmi2GetBooleanStatus"),
            };
            self.judge(check, function, "NULL value", got, &[Status::Error]);
            return;
        }
        match which {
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
