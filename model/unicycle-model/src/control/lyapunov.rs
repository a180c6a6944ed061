//! Closed-form solution of the 2×2 continuous Lyapunov equation `Aᵀ S + S A = −Q`
//! (docs/spec/controllers.md, with `A = [[0, 1], [−k_p, −k_d]]`).

use nalgebra::{Matrix2, Matrix3, Vector3};

/// Why the Lyapunov equation has no (unique, positive) solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LyapunovError {
    /// A has an eigenvalue with nonnegative real part (for the companion form: k_p ≤ 0 or k_d ≤ 0).
    NotHurwitz,
    /// Q is not symmetric.
    QNotSymmetric,
    /// An input is NaN or infinite.
    NonFinite,
}

impl std::fmt::Display for LyapunovError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotHurwitz => write!(f, "the matrix A is not Hurwitz"),
            Self::QNotSymmetric => write!(f, "Q is not symmetric"),
            Self::NonFinite => write!(f, "non-finite input to the Lyapunov equation"),
        }
    }
}

impl std::error::Error for LyapunovError {}

/// The error dynamics matrix `A = [[0, 1], [−k_p, −k_d]]` of `ë + k_d ė + k_p e = 0`.
pub fn companion(kp: f64, kd: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 1.0, -kp, -kd)
}

fn check_q(q: &Matrix2<f64>) -> Result<(), LyapunovError> {
    if q.iter().any(|v| !v.is_finite()) {
        return Err(LyapunovError::NonFinite);
    }
    let scale = q.abs().max().max(f64::MIN_POSITIVE);
    if (q[(0, 1)] - q[(1, 0)]).abs() > 1e-12 * scale {
        return Err(LyapunovError::QNotSymmetric);
    }
    Ok(())
}

/// S solving `Aᵀ S + S A = −Q` for `A = [[0, 1], [−k_p, −k_d]]`, in closed form:
///
/// ```text
/// s12 = q11 / (2 k_p)
/// s22 = (s12 + q22 / 2) / k_d
/// s11 = k_p s22 + k_d s12 − q12
/// ```
///
/// `Err(NotHurwitz)` unless `k_p > 0` and `k_d > 0`. S is symmetric; it is positive definite when
/// Q is.
pub fn solve_companion(kp: f64, kd: f64, q: &Matrix2<f64>) -> Result<Matrix2<f64>, LyapunovError> {
    if !(kp.is_finite() && kd.is_finite()) {
        return Err(LyapunovError::NonFinite);
    }
    check_q(q)?;
    if !(kp > 0.0 && kd > 0.0) {
        return Err(LyapunovError::NotHurwitz);
    }
    let q12 = 0.5 * (q[(0, 1)] + q[(1, 0)]);
    let s12 = q[(0, 0)] / (2.0 * kp);
    let s22 = (s12 + 0.5 * q[(1, 1)]) / kd;
    let s11 = kp * s22 + kd * s12 - q12;
    Ok(Matrix2::new(s11, s12, s12, s22))
}

/// S solving `Aᵀ S + S A = −Q` for a general real 2×2 Hurwitz `A` (trace < 0, det > 0), from the
/// 3×3 linear system in (s11, s12, s22).
pub fn solve(a: &Matrix2<f64>, q: &Matrix2<f64>) -> Result<Matrix2<f64>, LyapunovError> {
    if a.iter().any(|v| !v.is_finite()) {
        return Err(LyapunovError::NonFinite);
    }
    check_q(q)?;
    if !(a.trace() < 0.0 && a.determinant() > 0.0) {
        return Err(LyapunovError::NotHurwitz);
    }
    let (a11, a12, a21, a22) = (a[(0, 0)], a[(0, 1)], a[(1, 0)], a[(1, 1)]);
    // (AᵀS + SA)_11 = 2 a11 s11 + 2 a21 s12
    // (AᵀS + SA)_12 = a12 s11 + (a11 + a22) s12 + a21 s22
    // (AᵀS + SA)_22 = 2 a12 s12 + 2 a22 s22
    let m = Matrix3::new(
        2.0 * a11,
        2.0 * a21,
        0.0,
        a12,
        a11 + a22,
        a21,
        0.0,
        2.0 * a12,
        2.0 * a22,
    );
    let rhs = -Vector3::new(q[(0, 0)], 0.5 * (q[(0, 1)] + q[(1, 0)]), q[(1, 1)]);
    // Unique solution for Hurwitz A (no two eigenvalues sum to zero).
    let s = m.lu().solve(&rhs).ok_or(LyapunovError::NotHurwitz)?;
    Ok(Matrix2::new(s[0], s[1], s[1], s[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(a: &Matrix2<f64>, s: &Matrix2<f64>, q: &Matrix2<f64>) -> f64 {
        (a.transpose() * s + s * a + q).abs().max()
    }

    #[test]
    fn paper_values() {
        let q = Matrix2::new(2000.0, 10.0, 10.0, 398.0);
        let s = solve_companion(400.0, 40.0, &q).unwrap();
        let a = companion(400.0, 40.0);
        assert!(
            residual(&a, &s, &q) < 1e-9,
            "residual {}",
            residual(&a, &s, &q)
        );
        assert_eq!(s[(0, 1)], s[(1, 0)]);
        assert!(
            s[(0, 0)] > 0.0 && s.determinant() > 0.0,
            "S not positive definite: {s}"
        );
        // Hand computation: s12 = 2.5, s22 = 5.0375, s11 = 2105.
        assert!((s[(0, 1)] - 2.5).abs() < 1e-12);
        assert!((s[(1, 1)] - 5.0375).abs() < 1e-12);
        assert!((s[(0, 0)] - 2105.0).abs() < 1e-9);
        let s2 = solve(&a, &q).unwrap();
        assert!((s - s2).abs().max() < 1e-9);
    }

    #[test]
    fn many_gains_residual_and_definiteness() {
        for &(kp, kd) in &[
            (81.0, 18.0),
            (64.0, 16.0),
            (1.0, 0.1),
            (1e4, 200.0),
            (0.5, 3.0),
        ] {
            for q in [
                Matrix2::identity(),
                Matrix2::new(3.0, -1.0, -1.0, 2.0),
                Matrix2::new(2000.0, 10.0, 10.0, 398.0),
            ] {
                let a = companion(kp, kd);
                let s = solve_companion(kp, kd, &q).unwrap();
                let scale = q.abs().max() * (1.0 + kp + kd);
                assert!(residual(&a, &s, &q) < 1e-12 * scale);
                assert_eq!(s[(0, 1)], s[(1, 0)]);
                let eig = s.symmetric_eigenvalues();
                assert!(eig.min() > 0.0, "S not PD for kp={kp} kd={kd}: {eig}");
                let s2 = solve(&a, &q).unwrap();
                assert!((s - s2).abs().max() < 1e-9 * s.abs().max());
            }
        }
    }

    #[test]
    fn general_matrix() {
        let a = Matrix2::new(-1.0, 2.0, -3.0, -0.5);
        let q = Matrix2::new(1.0, 0.2, 0.2, 4.0);
        let s = solve(&a, &q).unwrap();
        assert!(residual(&a, &s, &q) < 1e-12);
        assert!(s.symmetric_eigenvalues().min() > 0.0);
    }

    #[test]
    fn rejects_unstable() {
        let q = Matrix2::identity();
        assert_eq!(
            solve_companion(-1.0, 2.0, &q),
            Err(LyapunovError::NotHurwitz)
        );
        assert_eq!(
            solve_companion(1.0, 0.0, &q),
            Err(LyapunovError::NotHurwitz)
        );
        assert_eq!(
            solve_companion(f64::NAN, 1.0, &q),
            Err(LyapunovError::NonFinite)
        );
        assert_eq!(
            solve_companion(1.0, 1.0, &Matrix2::new(1.0, 0.5, 0.0, 1.0)),
            Err(LyapunovError::QNotSymmetric)
        );
        assert_eq!(
            solve(&Matrix2::new(1.0, 0.0, 0.0, -2.0), &q),
            Err(LyapunovError::NotHurwitz)
        );
    }
}
