//! LU factorization of the 4×4 (mass) matrices with partial pivoting, written out for the
//! hot path of the right-hand side. It performs the same operations in the same order as
//! nalgebra's `LU` (reciprocal of the pivot, row-wise updates, then forward and backward
//! substitution), so whenever it factorizes the solutions are bit for bit those of
//! `Matrix4::lu().solve` (tests/linear_lu.rs), at a fraction of the instructions: no generic
//! views, no permutation sequence, the singularity check while factorizing. It refuses more than
//! nalgebra, which skips only exactly zero pivots: a pivot at most [`SINGULAR_PIVOT`] of the
//! largest entry, and any NaN or infinite entry (nalgebra answers those with a NaN, an infinite or
//! even a finite wrong solution). The printed mass matrix is not symmetric, so Cholesky would
//! not serve both variants.

use nalgebra::{Matrix4, Vector4};

/// Relative size of an LU pivot (against the largest entry) below which the matrix counts as
/// singular.
pub const SINGULAR_PIVOT: f64 = 1e-12;

/// The matrix is numerically singular (or all zero).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Singular;

// The scan and the pivot search that solve4 and Lu4::factor share, as macros: the same code at
// both places, written once; a helper function instead cost about 110 instructions more per
// plant step (callgrind, inlined or not).

/// `let mut $u` = the rows of `$a`; `let $tiny` = [`SINGULAR_PIVOT`] times its largest |entry|.
macro_rules! rows_and_threshold {
    ($a:expr => $u:ident, $tiny:ident) => {
        let mut $u = [[0.0; 4]; 4];
        let mut scale = 0.0f64;
        for (i, row) in $u.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = $a[(i, j)];
                // Plain comparison (not f64::max): NaN entries are caught by the pivot test.
                let m = v.abs();
                if m > scale {
                    scale = m;
                }
            }
        }
        let $tiny = SINGULAR_PIVOT * scale;
    };
}

/// The pivot row of column `$i`: the largest |entry| on or below the diagonal. Returns
/// `Err(Singular)` from the enclosing function when that pivot is at most `$tiny` or NaN.
macro_rules! pivot_row {
    ($u:ident, $i:expr, $tiny:expr) => {{
        let mut piv = $i;
        for r in $i + 1..4 {
            if $u[r][$i].abs() > $u[piv][$i].abs() {
                piv = r;
            }
        }
        let pivot = $u[piv][$i].abs();
        if pivot <= $tiny || pivot.is_nan() {
            return Err(Singular);
        }
        piv
    }};
}

/// The solution x of `a x = b` by Gaussian elimination with partial pivoting on `[a | b]`: the
/// operations of [`Lu4::factor`] followed by [`Lu4::solve`], in the same order on the same
/// numbers (the row swaps and the forward substitution applied to `b` as each column is
/// eliminated), so bit for bit their result, without storing L or the permutation (the plant's
/// right-hand side solves one system per factorization). `Err(Singular)` as [`Lu4::factor`].
pub fn solve4(a: &Matrix4<f64>, b: &Vector4<f64>) -> Result<Vector4<f64>, Singular> {
    rows_and_threshold!(a => u, tiny);
    let mut x = [b[0], b[1], b[2], b[3]];
    #[allow(clippy::needless_range_loop)] // index loops unroll; iterator chains cost more here
    for i in 0..4 {
        let piv = pivot_row!(u, i, tiny);
        if piv != i {
            u.swap(i, piv);
            x.swap(i, piv);
        }
        let inv = 1.0 / u[i][i];
        let c = x[i];
        for r in i + 1..4 {
            let l = u[r][i] * inv;
            for k in i + 1..4 {
                u[r][k] += -u[i][k] * l;
            }
            x[r] += -c * l;
        }
    }
    for i in (0..4).rev() {
        let c = x[i] / u[i][i];
        x[i] = c;
        for r in 0..i {
            x[r] += -c * u[r][i];
        }
    }
    Ok(Vector4::new(x[0], x[1], x[2], x[3]))
}

/// `P A = L U`, L unit lower triangular, stored in one array (row-major).
#[derive(Clone, Copy, Debug)]
pub struct Lu4 {
    lu: [[f64; 4]; 4],
    /// Row swapped with row i at step i.
    swap: [usize; 4],
}

impl Lu4 {
    /// Factorize `a`; `Err(Singular)` when a pivot is at most [`SINGULAR_PIVOT`] times the largest
    /// |a_ij| (so an all-zero matrix is singular too). NaN and infinite entries give
    /// `Err(Singular)` as well (a NaN reaches a pivot, an infinity makes the threshold infinite).
    pub fn factor(a: &Matrix4<f64>) -> Result<Self, Singular> {
        rows_and_threshold!(a => lu, tiny);
        let mut swap = [0; 4];
        #[allow(clippy::needless_range_loop)] // index loops unroll; iterator chains cost more here
        for i in 0..4 {
            let piv = pivot_row!(lu, i, tiny);
            lu.swap(i, piv);
            swap[i] = piv;
            let inv = 1.0 / lu[i][i];
            for r in i + 1..4 {
                lu[r][i] *= inv;
                let l = lu[r][i];
                for k in i + 1..4 {
                    lu[r][k] += -lu[i][k] * l;
                }
            }
        }
        Ok(Self { lu, swap })
    }

    /// The solution x of `a x = b`.
    pub fn solve(&self, b: &Vector4<f64>) -> Vector4<f64> {
        let lu = &self.lu;
        let mut x = [b[0], b[1], b[2], b[3]];
        for (i, &s) in self.swap.iter().enumerate() {
            if s != i {
                x.swap(i, s);
            }
        }
        for i in 0..3 {
            let c = x[i];
            for r in i + 1..4 {
                x[r] += -c * lu[r][i];
            }
        }
        for i in (0..4).rev() {
            let c = x[i] / lu[i][i];
            x[i] = c;
            for r in 0..i {
                x[r] += -c * lu[r][i];
            }
        }
        Vector4::new(x[0], x[1], x[2], x[3])
    }
}
