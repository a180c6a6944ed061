//! fmi2SetReal's usual case as a table, built once per instance from the declarations: for each
//! value reference, the setter, the closed interval of admitted values and the states it may be
//! set in. A value is then checked with two comparisons and a bit test; whatever the table does
//! not accept goes to the general path (`Instance::set`), which refuses it by name.

use model_description::{Access, Description};

use crate::machine::Phase;

struct RealSetter<M> {
    set: fn(&mut M, f64),
    lo: f64,
    hi: f64,
    /// Bit `p` set: settable in `Phase::ALL[p]`.
    phases: u8,
}

pub(crate) struct RealSetters<M>(Vec<Option<RealSetter<M>>>);

impl<M> RealSetters<M> {
    /// `settable(var, phase)`: the general path's rule, so both paths accept the same calls.
    pub(crate) fn of(
        description: &Description<M>,
        settable: impl Fn(&model_description::Var<M>, Phase) -> bool,
    ) -> Self {
        RealSetters(
            description
                .variables
                .iter()
                .map(|var| {
                    let (Access::Real { set, .. }, Some((lo, hi))) =
                        (&var.access, var.real_interval())
                    else {
                        return None;
                    };
                    let phases = Phase::ALL
                        .iter()
                        .filter(|&&p| settable(var, p))
                        .fold(0u8, |m, &p| m | 1 << p as u8);
                    Some(RealSetter {
                        set: *set,
                        lo,
                        hi,
                        phases,
                    })
                })
                .collect(),
        )
    }

    /// Writes every value and returns true, or writes none and returns false.
    pub(crate) fn apply(&self, phase: Phase, model: &mut M, vrs: &[u32], values: &[f64]) -> bool {
        let bit = 1 << phase as u8;
        let admitted = vrs.iter().zip(values).all(|(&vr, &x)| {
            matches!(self.0.get(vr as usize), Some(Some(s)) if s.phases & bit != 0 && s.lo <= x && x <= s.hi)
        });
        if admitted {
            for (&vr, &x) in vrs.iter().zip(values) {
                if let Some(Some(s)) = self.0.get(vr as usize) {
                    (s.set)(model, x);
                }
            }
        }
        admitted
    }
}
