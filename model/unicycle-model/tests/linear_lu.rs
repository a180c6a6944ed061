//! `solve4` and `Lu4` (src/linear.rs) against nalgebra's `LU`: bit for bit whenever they
//! factorize, on random, badly scaled, ill-conditioned, pivoting and mass-matrix systems; and what
//! each of them answers for singular matrices and non-finite entries.

mod common;

use common::Lcg;
use nalgebra::{Matrix4, Vector4};
use unicycle_model::linear::{solve4, Lu4, Singular, SINGULAR_PIVOT};
use unicycle_model::robot::{Robot, Variant};

fn bits(v: &Vector4<f64>) -> [u64; 4] {
    [0, 1, 2, 3].map(|i| v[i].to_bits())
}

fn random_matrix(rng: &mut Lcg) -> Matrix4<f64> {
    Matrix4::from_fn(|_, _| rng.next(-1.0, 1.0))
}

/// A random orthogonal matrix (the Q of a random matrix).
fn random_orthogonal(rng: &mut Lcg) -> Matrix4<f64> {
    random_matrix(rng).qr().q()
}

/// How a system came out: solve4's answer, Lu4's, nalgebra's.
struct Outcome {
    fused: Result<Vector4<f64>, Singular>,
    lu: Result<Vector4<f64>, Singular>,
    nalgebra: Option<Vector4<f64>>,
}

fn solve_all(a: &Matrix4<f64>, b: &Vector4<f64>) -> Outcome {
    Outcome {
        fused: solve4(a, b),
        lu: Lu4::factor(a).map(|lu| lu.solve(b)),
        nalgebra: a.lu().solve(b),
    }
}

/// solve4 and Lu4 agree (the same error, or the same bits); when they factorize, nalgebra's LU
/// gives the same bits. `Some(solution)` when they factorized.
fn assert_agree(a: &Matrix4<f64>, b: &Vector4<f64>) -> Option<Vector4<f64>> {
    let o = solve_all(a, b);
    match (o.fused, o.lu) {
        (Ok(x), Ok(y)) => {
            assert_eq!(
                bits(&x),
                bits(&y),
                "solve4 {x} vs Lu4 {y} for a = {a}, b = {b}"
            );
            let n = o
                .nalgebra
                .unwrap_or_else(|| panic!("nalgebra found {a} singular, solve4 solved it"));
            assert_eq!(
                bits(&x),
                bits(&n),
                "solve4 {x} vs nalgebra {n} for a = {a}, b = {b}"
            );
            Some(x)
        }
        (Err(Singular), Err(Singular)) => None,
        (x, y) => panic!("solve4 {x:?} but Lu4 {y:?} for a = {a}"),
    }
}

#[test]
fn solve4_and_lu4_equal_nalgebra_lu_bit_for_bit_on_random_systems() {
    let mut rng = Lcg(0x11_0001);
    let mut swaps = 0;
    for _ in 0..10_000 {
        let a = random_matrix(&mut rng);
        let b = rng.vec4(10.0);
        assert!(assert_agree(&a, &b).is_some(), "{a}");
        // Rows and columns scaled over twelve orders of magnitude.
        let s = Matrix4::from_fn(|i, j| a[(i, j)] * 10f64.powi((i * 7 + j * 3) as i32 % 13 - 6));
        assert!(assert_agree(&s, &b).is_some(), "{s}");
        swaps += a.lu().p().len();
    }
    assert!(swaps > 5_000, "random matrices pivot: {swaps} swaps");
}

#[test]
fn solve4_and_lu4_equal_nalgebra_lu_bit_for_bit_on_ill_conditioned_systems() {
    let mut rng = Lcg(0x11_0002);
    let (mut solved, mut refused) = (0, 0);
    for k in 0..10_000 {
        // Singular values 1 down to 10^-e, e up to 14: condition numbers beyond the pivot
        // threshold, so both answers of solve4 occur.
        let e = (k % 15) as f64;
        let s = Matrix4::from_diagonal(&Vector4::new(
            1.0,
            10f64.powf(-e * rng.next(0.0, 1.0)),
            10f64.powf(-e * rng.next(0.0, 1.0)),
            10f64.powf(-e),
        ));
        let a = random_orthogonal(&mut rng) * s * random_orthogonal(&mut rng);
        let b = rng.vec4(1.0);
        match assert_agree(&a, &b) {
            Some(_) => solved += 1,
            None => {
                refused += 1;
                // Refused only with a pivot at most SINGULAR_PIVOT of the largest entry.
                assert!(e >= 11.0, "condition 1e{e} refused: {a}");
            }
        }
    }
    assert!(
        solved > 7_500 && refused > 50,
        "{solved} solved, {refused} refused"
    );
    eprintln!("ill-conditioned: {solved} solved bit for bit as nalgebra, {refused} refused");
}

#[test]
fn solve4_and_lu4_equal_nalgebra_lu_on_the_mass_matrices_they_solve() {
    let mut rng = Lcg(0x11_0003);
    for _ in 0..5_000 {
        for variant in [Variant::Printed, Variant::Consistent] {
            let q = rng.vec4(3.0);
            let m = Robot::new(variant, Default::default()).mass_matrix(&q);
            let b = rng.vec4(50.0);
            assert!(assert_agree(&m, &b).is_some(), "{variant:?}: {m}");
        }
    }
}

#[test]
fn pivoting_row_swaps_and_ties_follow_nalgebra() {
    let mut rng = Lcg(0x11_0004);
    // Every row permutation of a matrix whose largest column entries force a swap at each step.
    let base = Matrix4::new(
        1.0, 2.0, 3.0, 40.0, //
        2.0, 3.0, 30.0, 4.0, //
        3.0, 20.0, 4.0, 5.0, //
        10.0, 4.0, 5.0, 6.0,
    );
    let mut perms = vec![];
    permutations(&mut vec![0, 1, 2, 3], 0, &mut perms);
    assert_eq!(perms.len(), 24);
    for p in &perms {
        let a = Matrix4::from_fn(|i, j| base[(p[i], j)]);
        let b = rng.vec4(1.0);
        let x = assert_agree(&a, &b).unwrap();
        assert!((a * x - b).amax() < 1e-14, "{a}: {x}");
    }
    // Ties in |pivot|: the first of the equal entries is the pivot in both (±, equal magnitude).
    let ties = Matrix4::new(
        1.0, 2.0, -1.0, 1.0, //
        -1.0, 1.0, 2.0, 3.0, //
        1.0, -3.0, 1.0, -1.0, //
        -1.0, 2.0, 1.0, 2.0,
    );
    for _ in 0..100 {
        let b = rng.vec4(1.0);
        assert!(assert_agree(&ties, &b).is_some());
        assert!(assert_agree(&ties.transpose(), &b).is_some());
    }
    // Permutation matrices and zeros off the pivots (−0.0 as well).
    for p in &perms {
        let a = Matrix4::from_fn(|i, j| if p[i] == j { 2.0 } else { -0.0 });
        let b = Vector4::new(1.0, -2.0, 3.0, -0.0);
        let x = assert_agree(&a, &b).unwrap();
        assert_eq!(a * x, b);
    }
}

fn permutations(v: &mut Vec<usize>, k: usize, out: &mut Vec<Vec<usize>>) {
    if k == v.len() {
        out.push(v.clone());
    }
    for i in k..v.len() {
        v.swap(k, i);
        permutations(v, k + 1, out);
        v.swap(k, i);
    }
}

/// Below the threshold solve4 and Lu4 answer `Err(Singular)` where nalgebra's LU still gives a
/// solution (its pivots are only required to be nonzero); an exactly zero pivot makes nalgebra
/// answer `None` too.
#[test]
fn singular_matrices_what_each_answers() {
    let b = Vector4::new(1.0, 2.0, 3.0, 4.0);
    let mut rng = Lcg(0x11_0005);
    let o = solve_all(&Matrix4::zeros(), &b);
    assert_eq!(
        (o.fused, o.lu.map(|_| ()), o.nalgebra),
        (Err(Singular), Err(Singular), None)
    );

    // A zero column: an exact zero pivot.
    let mut a = random_matrix(&mut rng);
    a.set_column(2, &Vector4::zeros());
    let o = solve_all(&a, &b);
    assert_eq!(
        (o.fused, o.lu.map(|_| ()), o.nalgebra),
        (Err(Singular), Err(Singular), None)
    );

    // Two equal rows: the elimination leaves a pivot of rounding size or zero.
    let mut refused = 0;
    for _ in 0..1000 {
        let mut a = random_matrix(&mut rng);
        let r = a.row(0).into_owned();
        a.set_row(3, &r);
        let o = solve_all(&a, &b);
        assert_eq!(o.fused, Err(Singular), "{a}");
        assert!(Lu4::factor(&a).is_err());
        // nalgebra: None or a meaningless huge solution.
        if let Some(x) = o.nalgebra {
            assert!(x.amax() > 1e10 || !x.iter().all(|v| v.is_finite()), "{x}");
        }
        refused += 1;
    }
    assert_eq!(refused, 1000);

    // The threshold is relative to the largest entry and a pivot equal to it is refused.
    for scale in [1e-200, 1e-3, 1.0, 1e5, 1e200] {
        let d = |last: f64| Matrix4::from_diagonal(&Vector4::new(1.0, 0.5, 0.25, last)) * scale;
        for a in [d(SINGULAR_PIVOT), d(SINGULAR_PIVOT / 2.0)] {
            let o = solve_all(&a, &b);
            assert_eq!(o.fused, Err(Singular), "{a}");
            assert!(Lu4::factor(&a).is_err());
            assert!(o.nalgebra.is_some());
        }
        assert!(assert_agree(&d(SINGULAR_PIVOT * 2.0), &b).is_some());
    }
}

/// A NaN or infinite entry anywhere in the matrix is `Err(Singular)` for solve4 and Lu4 (an
/// infinite entry makes the threshold infinite, a NaN reaches a pivot); nalgebra's LU answers
/// with a NaN solution for a NaN, and for an infinity with a non-finite or even a finite one.
/// Non-finite entries of b give the same non-finite entries as nalgebra (their NaN bits may
/// differ: the sums are the same but the operand order is not).
#[test]
fn non_finite_entries_what_each_answers() {
    let mut rng = Lcg(0x11_0006);
    let mut finite_from_infinite = 0;
    for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..16 {
            for _ in 0..20 {
                let mut a = random_matrix(&mut rng);
                a[(k / 4, k % 4)] = bad;
                let b = rng.vec4(1.0);
                let o = solve_all(&a, &b);
                assert_eq!(o.fused, Err(Singular), "{a}");
                assert!(Lu4::factor(&a).is_err(), "{a}");
                let n = o.nalgebra.expect("nalgebra solves");
                if bad.is_nan() {
                    assert!(n.iter().any(|v| v.is_nan()), "{n}");
                } else if n.iter().all(|v| v.is_finite()) {
                    finite_from_infinite += 1;
                }
            }
        }
        for k in 0..4 {
            let a = random_matrix(&mut rng);
            let mut b = rng.vec4(1.0);
            b[k] = bad;
            let o = solve_all(&a, &b);
            let (x, y, n) = (o.fused.unwrap(), o.lu.unwrap(), o.nalgebra.unwrap());
            for i in 0..4 {
                assert_eq!(x[i].is_finite(), n[i].is_finite(), "{x} vs {n}");
                assert_eq!(x[i].is_nan(), n[i].is_nan(), "{x} vs {n}");
                assert_eq!(x[i].to_bits(), y[i].to_bits(), "{x} vs {y}");
                if x[i].is_finite() {
                    assert_eq!(x[i].to_bits(), n[i].to_bits());
                }
            }
            assert!(x.iter().any(|v| !v.is_finite()));
        }
    }
    // An infinite pivot makes its multipliers 0 and its unknown 0: nalgebra can then answer with
    // a finite, wrong solution (solve4 refuses).
    assert!(finite_from_infinite > 0);
    eprintln!("nalgebra: {finite_from_infinite} of 1280 finite answers with an infinite entry");
}
