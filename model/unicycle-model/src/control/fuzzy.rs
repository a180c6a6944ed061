//! A fuzzy system on two inputs with Gaussian membership functions, product inference and the
//! centre-average defuzzifier (docs/spec/controllers.md#the-fuzzy-system): it provides the
//! normalized fuzzy basis functions
//!
//! ```text
//! ξ^l(x) = Π_j μ_j^l(x_j) / Σ_l Π_j μ_j^l(x_j),   μ(x) = exp(−½ ((x − c) / σ)²)
//! ```
//!
//! so that a fuzzy system with consequent centres `θ` outputs `θᵀ ξ(x)`.
//!
//! Layout: input j has `n_j` sets with centres evenly spread on `[−span_j, span_j]` (a single set
//! sits at 0) and a common width `σ_j`. The rules are all `n_0 · n_1` combinations; rule
//! `l = i_0 · n_1 + i_1` combines set `i_0` of input 0 with set `i_1` of input 1.
//!
//! Because every combination is a rule, the denominator factorizes,
//! `Σ_l Π_j μ_j^l = Π_j Σ_i μ_{j,i}`, so `ξ^l = Π_j w_{j,i_j}` with per-input normalized
//! memberships `w_{j,i} = μ_{j,i} / Σ_k μ_{j,k}`. Each `w_{j,i}` is evaluated relative to the
//! nearest centre, `w_{j,i} ∝ exp(−½ (z_i² − z_near²))`, which is exactly 1 for the nearest set, so
//! the basis stays finite and sums to 1 even far away from every centre (where every μ
//! underflows to 0).
//!
//! [`FuzzySystem::basis`] writes into a caller-provided slice and never allocates.

use serde::{Deserialize, Serialize};

/// Largest number of sets per input.
pub const MAX_SETS: usize = 64;

/// Shape of the fuzzy partition. Serializable; validated by [`FuzzySystem::new`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FuzzyLayout {
    /// Number of Gaussian sets per input (1..=MAX_SETS).
    pub sets: [usize; 2],
    /// Centres are spread evenly on [offset_j − span_j, offset_j + span_j] (span ≥ 0).
    pub span: [f64; 2],
    /// Width σ_j of the Gaussians of input j (> 0).
    pub sigma: [f64; 2],
    /// Centre of the partition of input j (0 = symmetric about zero).
    #[serde(default)]
    pub offset: [f64; 2],
}

impl FuzzyLayout {
    /// `n` sets per input spread on ±span with σ equal to the spacing of the centres (a
    /// smooth partition: neighbouring sets cross at μ = e^(−1/8) ≈ 0.88 of their peak).
    pub fn even(sets: [usize; 2], span: [f64; 2]) -> Self {
        let sigma = [0, 1].map(|j| {
            if sets[j] > 1 && span[j] > 0.0 {
                2.0 * span[j] / (sets[j] - 1) as f64
            } else {
                1.0_f64.max(span[j])
            }
        });
        Self {
            sets,
            span,
            sigma,
            offset: [0.0; 2],
        }
    }

    /// Number of rules n_0 · n_1.
    pub fn rules(&self) -> usize {
        self.sets[0] * self.sets[1]
    }

    /// Centre of set `i` of input `j`.
    pub fn centre(&self, j: usize, i: usize) -> f64 {
        let n = self.sets[j];
        if n <= 1 {
            self.offset[j]
        } else {
            // span · (2i − (n − 1)) / (n − 1): exactly symmetric, exact offset in the middle.
            let m = (n - 1) as f64;
            self.offset[j] + self.span[j] * (2.0 * i as f64 - m) / m
        }
    }

    /// Centre (c_0, c_1) of rule `l`.
    pub fn rule_centre(&self, l: usize) -> [f64; 2] {
        let n1 = self.sets[1];
        [self.centre(0, l / n1), self.centre(1, l % n1)]
    }

    pub fn validate(&self) -> Result<(), FuzzyError> {
        for j in 0..2 {
            if self.sets[j] == 0 || self.sets[j] > MAX_SETS {
                return Err(FuzzyError::InvalidLayout("number of sets out of 1..=64"));
            }
            if !(self.span[j].is_finite() && self.span[j] >= 0.0) {
                return Err(FuzzyError::InvalidLayout("span must be finite and >= 0"));
            }
            if !(self.sigma[j].is_finite() && self.sigma[j] > 0.0) {
                return Err(FuzzyError::InvalidLayout("sigma must be finite and > 0"));
            }
            if !self.offset[j].is_finite() {
                return Err(FuzzyError::InvalidLayout("offset must be finite"));
            }
        }
        Ok(())
    }
}

/// Problems with a fuzzy system or its inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FuzzyError {
    InvalidLayout(&'static str),
    /// An input is NaN or infinite.
    NonFiniteInput,
    /// A slice does not have one entry per rule.
    WrongLength(WrongLength),
}

impl std::fmt::Display for FuzzyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::InvalidLayout(why) => write!(f, "invalid fuzzy layout: {why}"),
            Self::NonFiniteInput => write!(f, "non-finite input to the fuzzy system"),
            Self::WrongLength(e) => std::fmt::Display::fmt(e, f),
        }
    }
}

/// A slice (`what`: the basis, the consequents, the adapted parameters) whose length is not
/// the fuzzy system's number of rules; the fuzzy system's and the adaptive loop's error alike.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WrongLength {
    pub what: &'static str,
    pub expected: usize,
    pub got: usize,
}

impl std::fmt::Display for WrongLength {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Self {
            what,
            expected,
            got,
        } = self;
        write!(
            f,
            "{what} has {got} entries, the fuzzy system has {expected} rules"
        )
    }
}

impl std::error::Error for FuzzyError {}

/// A validated fuzzy system (the layout with precomputed centres).
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzySystem {
    layout: FuzzyLayout,
    centres: [Vec<f64>; 2],
}

/// Per-input normalized memberships: w_i = r_i / Σ_k r_k with the relative memberships
/// r_i = exp(−½ (z_i² − z_near²)) against the nearest centre, each exponential computed once.
struct InputNorm {
    inv_sigma: f64,
    n: usize,
    w: [f64; MAX_SETS],
}

impl InputNorm {
    fn new(x: f64, centres: &[f64], sigma: f64) -> Self {
        let inv_sigma = 1.0 / sigma;
        // Centres are sorted. Outside their range the nearest is the outermost one (decided
        // without subtracting, which would round every distance to |x| for huge x).
        let (first, last) = (centres[0], centres[centres.len() - 1]);
        let near = if x <= first {
            first
        } else if x >= last {
            last
        } else {
            let mut near = first;
            for &c in centres {
                if (x - c).abs() < (x - near).abs() {
                    near = c;
                }
            }
            near
        };
        let n = centres.len();
        let mut w = [0.0; MAX_SETS];
        for (r, &c) in w.iter_mut().zip(centres) {
            *r = relative(x, near, c, inv_sigma);
        }
        let sum: f64 = w[..n].iter().sum(); // >= 1 (the nearest centre contributes exactly 1)
        let inv_sum = 1.0 / sum;
        for r in &mut w[..n] {
            *r *= inv_sum;
        }
        Self { inv_sigma, n, w }
    }

    /// The normalized memberships, one per centre.
    fn weights(&self) -> &[f64] {
        &self.w[..self.n]
    }
}

/// exp(−½ (z_c² − z_near²)) with z = (x − c)/σ, written as a product of a difference and a sum
/// so that it neither overflows nor loses the leading term far from the centres.
fn relative(x: f64, near: f64, c: f64, inv_sigma: f64) -> f64 {
    let d = (near - c) * inv_sigma; // z_c − z_near
    let s = (2.0 * x - c - near) * inv_sigma; // z_c + z_near
    let a = -0.5 * d * s;
    if a == 0.0 || a.is_nan() {
        // a == 0: the nearest set (or a tie); NaN only from 0 · inf, which is the nearest set.
        1.0
    } else {
        a.exp()
    }
}

impl FuzzySystem {
    /// Validate the layout and precompute the centres (the only allocation).
    pub fn new(layout: FuzzyLayout) -> Result<Self, FuzzyError> {
        layout.validate()?;
        let centres = [0, 1].map(|j| (0..layout.sets[j]).map(|i| layout.centre(j, i)).collect());
        Ok(Self { layout, centres })
    }

    pub fn layout(&self) -> &FuzzyLayout {
        &self.layout
    }

    /// Number of rules (length of the basis vector).
    pub fn rules(&self) -> usize {
        self.layout.rules()
    }

    /// The normalized fuzzy basis functions ξ^l(x), l = 0..rules, into `out`. No allocation.
    /// The result is nonnegative, finite and sums to 1 (up to rounding) for every finite input.
    pub fn basis(&self, x: [f64; 2], out: &mut [f64]) -> Result<(), FuzzyError> {
        let (n0, n1) = (self.layout.sets[0], self.layout.sets[1]);
        let x = self.clamped_input(x, out.len())?;
        let w0 = InputNorm::new(x[0], &self.centres[0], self.layout.sigma[0]);
        let w1 = InputNorm::new(x[1], &self.centres[1], self.layout.sigma[1]);
        // Normalized memberships of input 1 into out[..n1], then expand in place backwards:
        // out[i0 · n1 + i1] = w0(i0) · w1(i1); rows i0 ≥ 1 never overwrite out[..n1], and row 0
        // overwrites entry i1 only after reading it.
        out[..n1].copy_from_slice(w1.weights());
        for i0 in (0..n0).rev() {
            let a = w0.weights()[i0];
            for i1 in (0..n1).rev() {
                out[i0 * n1 + i1] = a * out[i1];
            }
        }
        Ok(())
    }

    /// The checks of [`basis`](Self::basis) (`len` the basis slice's length); the input clamped.
    fn clamped_input(&self, x: [f64; 2], len: usize) -> Result<[f64; 2], FuzzyError> {
        if len != self.rules() {
            return Err(FuzzyError::WrongLength(WrongLength {
                what: "the basis slice",
                expected: self.rules(),
                got: len,
            }));
        }
        if !(x[0].is_finite() && x[1].is_finite()) {
            return Err(FuzzyError::NonFiniteInput);
        }
        // Far beyond every centre the nearest (outermost) set takes all the weight anyway;
        // clamping keeps 2x − c − c_near finite near f64::MAX.
        Ok([x[0].clamp(-1e300, 1e300), x[1].clamp(-1e300, 1e300)])
    }

    /// [`basis`](Self::basis) into `out` (bit for bit) and its directional derivative along
    /// `dx` into `d_out`. By hand rather than over dual numbers (the basis needs `exp`, a division
    /// and the choice of the nearest centre, none of which [`crate::dual::Scalar`] has, and the
    /// plain path stays untouched): with w_i = μ_i / Σ_k μ_k and ∂μ_i/∂x = −μ_i (x − c_i)/σ²,
    ///
    /// ```text
    /// ∂w_i/∂x = w_i (c_i − c̄) / σ²,   c̄ = Σ_k w_k c_k,
    /// dξ^l    = w'_{0,i0} dx_0 · w_{1,i1} + w_{0,i0} · w'_{1,i1} dx_1,
    /// ```
    ///
    /// written with the centres rather than z = (x − c)/σ, so no difference of large numbers
    /// appears far from the centres (there w is one-hot, c̄ is the nearest centre and the tangent
    /// is exactly 0). Beyond the clamp at ±1e300 the tangent is 0. No allocation.
    pub fn basis_tangent(
        &self,
        x: [f64; 2],
        dx: [f64; 2],
        out: &mut [f64],
        d_out: &mut [f64],
    ) -> Result<(), FuzzyError> {
        let xc = self.clamped_input(x, out.len())?;
        if d_out.len() != out.len() {
            return Err(FuzzyError::WrongLength(WrongLength {
                what: "the basis tangent slice",
                expected: out.len(),
                got: d_out.len(),
            }));
        }
        // Per input: the normalized memberships (as `basis` computes them) and their tangents.
        let mut w = [[0.0; MAX_SETS]; 2];
        let mut dw = [[0.0; MAX_SETS]; 2];
        for j in 0..2 {
            let n = self.layout.sets[j];
            let centres = &self.centres[j];
            let xj = xc[j];
            let norm = InputNorm::new(xj, centres, self.layout.sigma[j]);
            w[j][..n].copy_from_slice(norm.weights());
            let dxj = if xj == x[j] { dx[j] } else { 0.0 };
            let mean: f64 = w[j][..n].iter().zip(centres).map(|(a, c)| a * c).sum();
            let k = dxj * norm.inv_sigma * norm.inv_sigma;
            for i in 0..n {
                dw[j][i] = w[j][i] * (centres[i] - mean) * k;
            }
        }
        let n1 = self.layout.sets[1];
        // The same products as `basis`: out[i0 · n1 + i1] = w0(i0) · w1(i1).
        for (l, (o, d)) in out.iter_mut().zip(d_out.iter_mut()).enumerate() {
            let (i0, i1) = (l / n1, l % n1);
            *o = w[0][i0] * w[1][i1];
            *d = dw[0][i0] * w[1][i1] + w[0][i0] * dw[1][i1];
        }
        Ok(())
    }

    /// `θᵀ ξ(x)` for consequent centres `theta` (one per rule), using `scratch` for the basis.
    pub fn evaluate(
        &self,
        theta: &[f64],
        x: [f64; 2],
        scratch: &mut [f64],
    ) -> Result<f64, FuzzyError> {
        if theta.len() != self.rules() {
            return Err(FuzzyError::WrongLength(WrongLength {
                what: "theta",
                expected: self.rules(),
                got: theta.len(),
            }));
        }
        self.basis(x, scratch)?;
        Ok(theta.iter().zip(scratch.iter()).map(|(a, b)| a * b).sum())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_set_is_constant_one() {
        let f = FuzzySystem::new(FuzzyLayout {
            sets: [1, 1],
            span: [0.0, 0.0],
            sigma: [1.0, 1.0],
            offset: [0.0; 2],
        })
        .unwrap();
        let mut b = [0.0];
        f.basis([123.0, -4.0], &mut b).unwrap();
        assert_eq!(b, [1.0]);
    }

    #[test]
    fn rejects_bad_input() {
        let f = FuzzySystem::new(FuzzyLayout::even([3, 2], [1.0, 1.0])).unwrap();
        let mut b = [0.0; 6];
        assert_eq!(
            f.basis([f64::NAN, 0.0], &mut b),
            Err(FuzzyError::NonFiniteInput)
        );
        let err = f.basis([0.0, 0.0], &mut b[..5]).unwrap_err();
        assert!(matches!(err, FuzzyError::WrongLength(_)), "{err:?}");
        assert_eq!(
            err.to_string(),
            format!(
                "the basis slice has 5 entries, the fuzzy system has {} rules",
                f.rules()
            )
        );
        let err = f.evaluate(&[1.0; 3], [0.0, 0.0], &mut b).unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "theta has 3 entries, the fuzzy system has {} rules",
                f.rules()
            )
        );
        // Each bad layout differs from a good one in one field.
        let good = FuzzyLayout::even([2, 2], [1.0, 1.0]);
        assert!(FuzzySystem::new(good).is_ok());
        for bad in [
            FuzzyLayout {
                sets: [0, 2],
                ..good
            },
            FuzzyLayout {
                sigma: [0.0, 1.0],
                ..good
            },
            FuzzyLayout {
                offset: [f64::NAN, 0.0],
                ..good
            },
        ] {
            assert!(FuzzySystem::new(bad).is_err(), "{bad:?}");
        }
    }
}
