//! Forward-mode derivatives: the scalar the equations of motion are written over ([`Scalar`]),
//! implemented by `f64` (the integrator's path) and by [`Dual`], a dual number a + b ε with
//! ε² = 0, whose ε part carries the directional derivative through the same arithmetic.
//!
//! An own type rather than a crate's (num-dual): the value part of every operation here is
//! exactly the `f64` operation the plain path performs (no reciprocal in place of a division, no
//! reordering), and sin and cos take their value from [`crate::trig::sin_cos`], so the value of an
//! evaluation over duals is bit for bit the plain evaluation's; only the few operations the
//! equations use are needed.

use std::ops::{Add, Mul, Neg, Sub};

/// What the equations of motion compute with: `f64`, or [`Dual`] for a derivative along one
/// direction. Mixed operations with `f64` constants exist in both orders (`c * x`, `x + c`):
/// the generic functions also require `f64: Add<S> + Sub<S> + Mul<S>`, see [`F64Ops`].
pub trait Scalar:
    nalgebra::Scalar
    + Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
{
    /// The constant c (zero derivative).
    fn constant(c: f64) -> Self;
    /// (sin x, cos x), the value part by [`crate::trig::sin_cos`].
    fn sin_cos(self) -> (Self, Self);
}

/// `f64 op S` for a [`Scalar`] S: a bound the generic functions state (a trait's `where` clause on
/// `f64` would not carry over to its users).
pub trait F64Ops<S>: Add<S, Output = S> + Sub<S, Output = S> + Mul<S, Output = S> {}
impl<S, T: Add<S, Output = S> + Sub<S, Output = S> + Mul<S, Output = S>> F64Ops<S> for T {}

impl Scalar for f64 {
    #[inline(always)]
    fn constant(c: f64) -> Self {
        c
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        crate::trig::sin_cos(self)
    }
}

/// a + b ε with ε² = 0: `re` the value, `eps` the derivative along the seeded direction.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    pub re: f64,
    pub eps: f64,
}

impl Dual {
    #[inline(always)]
    pub fn new(re: f64, eps: f64) -> Self {
        Self { re, eps }
    }
}

impl Scalar for Dual {
    #[inline(always)]
    fn constant(c: f64) -> Self {
        Self::new(c, 0.0)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = crate::trig::sin_cos(self.re);
        (Self::new(s, c * self.eps), Self::new(c, -(s * self.eps)))
    }
}

impl Add for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.eps + o.eps)
    }
}

impl Sub for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.eps - o.eps)
    }
}

impl Mul for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, self.re * o.eps + self.eps * o.re)
    }
}

impl Neg for Dual {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.re, -self.eps)
    }
}

impl Add<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, c: f64) -> Self {
        Self::new(self.re + c, self.eps)
    }
}

impl Sub<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, c: f64) -> Self {
        Self::new(self.re - c, self.eps)
    }
}

impl Mul<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, c: f64) -> Self {
        Self::new(self.re * c, self.eps * c)
    }
}

impl Add<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn add(self, x: Dual) -> Dual {
        Dual::new(self + x.re, x.eps)
    }
}

impl Sub<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn sub(self, x: Dual) -> Dual {
        Dual::new(self - x.re, -x.eps)
    }
}

impl Mul<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn mul(self, x: Dual) -> Dual {
        Dual::new(self * x.re, self * x.eps)
    }
}

#[cfg(test)]
mod tests {
    use super::{Dual, Scalar};

    #[test]
    fn the_derivatives_of_the_operations() {
        let (x, y) = (Dual::new(0.7, 1.0), Dual::new(-1.3, 0.5));
        assert_eq!(x * y, Dual::new(0.7 * -1.3, 0.7 * 0.5 + -1.3));
        assert_eq!(2.0 - x, Dual::new(1.3, -1.0));
        assert_eq!(-(x + y) * 3.0, Dual::new(-(0.7 + -1.3) * 3.0, -4.5));
        let (s, c) = x.sin_cos();
        assert_eq!((s.re, c.re), crate::trig::sin_cos(0.7));
        assert_eq!((s.eps, c.eps), (c.re, -s.re));
    }
}
