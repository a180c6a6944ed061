//! The generalized coordinates q = (θ, ψ, β, ξ) in the paper's state order: the index of each in
//! q (and, offset by 4, of its rate in the state x = (q, q̇)). Their own module so that the model
//! variants and the interface over them all depend on it, not on each other (the same for
//! [`MassBias`], the shape of their equations, and `RollPitch`, the sines and cosines of the
//! roll β and the pitch ξ both variants need once per evaluation).

use nalgebra::Vector4;

use crate::dual::Scalar;

/// Wheel (big wheel) angle θ.
pub const THETA: usize = 0;
/// Small-wheel (roller) angle ψ.
pub const PSI: usize = 1;
/// Roll angle β.
pub const BETA: usize = 2;
/// Pitch angle ξ.
pub const XI: usize = 3;

/// M(q) and h(q, q̇), the mass matrix and the bias vector, as the equations return them.
pub type MassBias = (nalgebra::Matrix4<f64>, nalgebra::Vector4<f64>);

/// Over f64 or, for derivatives, dual numbers ([`Scalar`]).
#[derive(Clone, Copy)]
pub(crate) struct RollPitch<S = f64> {
    pub sb: S,
    pub cb: S,
    pub sx: S,
    pub cx: S,
}

impl<S: Scalar> RollPitch<S> {
    #[inline(always)]
    pub fn new(q: &Vector4<S>) -> Self {
        let (sb, cb) = Scalar::sin_cos(q[BETA]);
        let (sx, cx) = Scalar::sin_cos(q[XI]);
        Self { sb, cb, sx, cx }
    }
}
