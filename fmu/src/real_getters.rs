//! fmi2GetReal's usual case as a table, built once per instance from the declarations: each
//! value reference's getter, or None where the variable is not a Real. A call the table cannot
//! answer goes to the general path (`Instance::get`), which refuses it by name.

use model_description::{Access, Description};

type Getter<M> = fn(&M) -> f64;

pub(crate) struct RealGetters<M>(Vec<Option<Getter<M>>>);

impl<M> RealGetters<M> {
    pub(crate) fn of(description: &Description<M>) -> Self {
        RealGetters(
            description
                .variables
                .iter()
                .map(|var| match var.access {
                    Access::Real { get, .. } => Some(get),
                    _ => None,
                })
                .collect(),
        )
    }

    /// Reads every value and returns true, or returns false at the first vr that is not a Real
    /// (`out` then holds a partial answer the general path overwrites or refuses).
    pub(crate) fn read(&self, model: &M, vrs: &[u32], out: &mut [f64]) -> bool {
        for (x, &vr) in out.iter_mut().zip(vrs) {
            match self.0.get(vr as usize) {
                Some(Some(get)) => *x = get(model),
                _ => return false,
            }
        }
        true
    }
}
