//! Dense output of one Dormand–Prince step (Hairer's `CONTD5`, a continuous extension of order 4)
//! and the location of a sign change of an event function on it.

use nalgebra::SVector;

// Coefficients of the continuous extension (Hairer, DOPRI5), of k1 and k3..k7 like the
// tableau's error weights in mod.rs.
#[rustfmt::skip]
const D: [f64; 6] = [
    -12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0, -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0,
];

/// The interpolating polynomial of one accepted step from (t, y0) to (t + h, y1).
pub struct DenseStep<const N: usize> {
    pub t: f64,
    pub h: f64,
    r1: SVector<f64, N>,
    r2: SVector<f64, N>,
    r3: SVector<f64, N>,
    r4: SVector<f64, N>,
    r5: SVector<f64, N>,
}

impl<const N: usize> DenseStep<N> {
    /// From the step's stages k1, k3..k7 (k2 does not enter).
    pub fn new(
        t: f64,
        h: f64,
        y0: &SVector<f64, N>,
        y1: &SVector<f64, N>,
        k: [&SVector<f64, N>; 6],
    ) -> Self {
        let [k1, k3, k4, k5, k6, k7] = k;
        let ydiff = y1 - y0;
        let bspl = k1 * h - ydiff;
        Self {
            t,
            h,
            r1: *y0,
            r2: ydiff,
            r3: bspl,
            r4: ydiff - k7 * h - bspl,
            r5: (k1 * D[0] + k3 * D[1] + k4 * D[2] + k5 * D[3] + k6 * D[4] + k7 * D[5]) * h,
        }
    }

    /// The state at θ = (t' − t) / h ∈ [0, 1]; exact y0 at 0 and y1 at 1 (up to rounding).
    pub fn at(&self, theta: f64) -> SVector<f64, N> {
        let theta1 = 1.0 - theta;
        self.r1 + (self.r2 + (self.r3 + (self.r4 + self.r5 * theta1) * theta) * theta1) * theta
    }

    /// The first θ in (0, 1] where `g` changes from ≤ 0 to > 0, given g(y0) ≤ 0 < g(y1), to
    /// within `dt` in time: the Illinois variant of regula falsi, falling back on bisection
    /// so that the bracket shrinks by at least half every second iteration. Returns the θ at
    /// which g > 0 (the first state past the crossing), so a caller that stops there sees the
    /// condition hold.
    pub fn locate(&self, g: impl Fn(&SVector<f64, N>) -> f64, g0: f64, g1: f64, dt: f64) -> f64 {
        let (mut a, mut ga, mut b, mut gb) = (0.0f64, g0, 1.0f64, g1);
        let tol = (dt / self.h).max(f64::EPSILON);
        let mut side = 0i8;
        let mut iterations = 0;
        while b - a > tol && iterations < 200 {
            iterations += 1;
            let secant = a + (b - a) * (ga / (ga - gb));
            // Bisect when the secant leaves the bracket or every third iteration.
            let c = if secant > a && secant < b && iterations % 3 != 0 {
                secant
            } else {
                0.5 * (a + b)
            };
            let gc = g(&self.at(c));
            if gc > 0.0 || gc.is_nan() {
                b = c;
                gb = if gc.is_nan() { f64::MAX } else { gc };
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            } else {
                a = c;
                ga = gc;
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            }
        }
        b
    }
}
