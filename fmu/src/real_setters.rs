//! fmi2SetReal's usual case as tables, built once per instance from the declarations: for each
//! state and value reference settable in it, the setter and the closed interval of admitted
//! values. A value is then checked with two comparisons; whatever the tables do not accept goes
//! to the general path (`Instance::set`), which refuses it by name.

use model_description::{Access, Description};

use crate::machine::Phase;

type Setter<M> = fn(&mut M, f64);

struct RealSetter<M> {
    set: Setter<M>,
    lo: f64,
    hi: f64,
}

/// One table per phase (`Phase::ALL[p]`), holding only the variables settable in it, so a value
/// is checked with one lookup and two comparisons.
pub(crate) struct RealSetters<M>(Vec<Vec<Option<RealSetter<M>>>>);

impl<M> RealSetters<M> {
    /// `settable(var, phase)`: the general path's rule, so both paths accept the same calls.
    pub(crate) fn of(
        description: &Description<M>,
        settable: impl Fn(&model_description::Var<M>, Phase) -> bool,
    ) -> Self {
        let table = |phase: Phase| {
            description
                .variables
                .iter()
                .map(|var| match (&var.access, var.check.real_interval()) {
                    (Access::Real { set, .. }, Some((lo, hi))) if settable(var, phase) => {
                        Some(RealSetter { set: *set, lo, hi })
                    }
                    _ => None,
                })
                .collect()
        };
        RealSetters(Phase::ALL.into_iter().map(table).collect())
    }

    /// Writes every value and returns true, or writes none and returns false.
    pub(crate) fn apply(&self, phase: Phase, model: &mut M, vrs: &[u32], values: &[f64]) -> bool {
        let table = &self.0[phase as usize];
        let admitted = |vr: u32, x: f64| match table.get(vr as usize) {
            Some(Some(s)) if s.lo <= x && x <= s.hi => Some(s.set),
            _ => None,
        };
        if vrs.len() <= BATCH {
            // The usual call: the setters found while checking are kept, so that writing is one
            // indirect call per value.
            let mut setters: [Option<Setter<M>>; BATCH] = [None; BATCH];
            for ((set, &vr), &x) in setters.iter_mut().zip(vrs).zip(values) {
                *set = admitted(vr, x);
                if set.is_none() {
                    return false;
                }
            }
            for (set, &x) in setters.iter().zip(values) {
                if let Some(set) = set {
                    set(model, x);
                }
            }
            return true;
        }
        if !vrs
            .iter()
            .zip(values)
            .all(|(&vr, &x)| admitted(vr, x).is_some())
        {
            return false;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Some(set) = admitted(vr, x) {
                set(model, x);
            }
        }
        true
    }
}

/// Calls of at most this many values keep their setters on the stack between check and write.
const BATCH: usize = 8;
