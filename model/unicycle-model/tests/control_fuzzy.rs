//! Tests of the fuzzy basis functions.

use unicycle_model::control::fuzzy::{FuzzyLayout, FuzzySystem};

fn layouts() -> Vec<FuzzyLayout> {
    vec![
        FuzzyLayout::even([5, 5], [0.3, 3.0]),
        FuzzyLayout::even([7, 3], [1.0, 10.0]),
        FuzzyLayout::even([1, 4], [0.0, 2.0]),
        FuzzyLayout {
            offset: [0.2, -1.0], // a partition centred off zero
            ..FuzzyLayout::even([4, 5], [0.3, 2.0])
        },
        FuzzyLayout {
            sets: [3, 9],
            span: [0.5, 4.0],
            sigma: [0.01, 0.2], // narrow sets: memberships underflow between centres
            offset: [0.0; 2],
        },
        FuzzyLayout {
            sets: [2, 2],
            span: [1.0, 1.0],
            sigma: [5.0, 5.0], // wide, strongly overlapping
            offset: [0.0; 2],
        },
    ]
}

fn probe_points() -> Vec<f64> {
    let mut v = vec![
        0.0, 1e-3, -0.17, 0.3, 2.9, -3.1, 7.5, -12.0, 100.0, -1e3, 1e6, -1e10,
    ];
    v.extend([1e100, -1e200, 1e300, f64::MAX, -f64::MAX, f64::MIN_POSITIVE]);
    v
}

/// The textbook formula, for comparison where it does not underflow.
fn naive(layout: &FuzzyLayout, x: [f64; 2]) -> Vec<f64> {
    let mut num = Vec::new();
    for l in 0..layout.rules() {
        let c = layout.rule_centre(l);
        let mut p = 1.0;
        for j in 0..2 {
            let z = (x[j] - c[j]) / layout.sigma[j];
            p *= (-0.5 * z * z).exp();
        }
        num.push(p);
    }
    let d: f64 = num.iter().sum();
    num.iter().map(|v| v / d).collect()
}

#[test]
fn basis_sums_to_one_is_nonnegative_and_finite_everywhere() {
    for layout in layouts() {
        let f = FuzzySystem::new(layout).unwrap();
        let mut b = vec![0.0; f.rules()];
        let pts = probe_points();
        for &x0 in &pts {
            for &x1 in &pts {
                f.basis([x0, x1], &mut b).unwrap();
                let sum: f64 = b.iter().sum();
                assert!(
                    (sum - 1.0).abs() < 1e-12,
                    "{layout:?} at ({x0}, {x1}): sum {sum}"
                );
                assert!(b.iter().all(|v| v.is_finite() && *v >= 0.0), "{b:?}");
            }
        }
    }
}

#[test]
fn far_away_the_outermost_rule_takes_all_the_weight() {
    let layout = FuzzyLayout::even([5, 5], [0.3, 3.0]);
    let f = FuzzySystem::new(layout).unwrap();
    let mut b = vec![0.0; 25];
    f.basis([1e6, -1e6], &mut b).unwrap();
    // Set 4 of input 0 (+0.3) and set 0 of input 1 (−3): rule 4·5 + 0 = 20.
    assert_eq!(b[20], 1.0);
    assert_eq!(b.iter().filter(|v| **v != 0.0).count(), 1);
}

#[test]
fn basis_matches_the_textbook_formula_near_the_centres() {
    for layout in layouts() {
        let f = FuzzySystem::new(layout).unwrap();
        let mut b = vec![0.0; f.rules()];
        for k in 0..200 {
            let x = [
                layout.span[0] * 1.5 * ((k as f64) * 0.37).sin(),
                layout.span[1] * 1.5 * ((k as f64) * 0.91).cos(),
            ];
            let reference = naive(&layout, x);
            if reference.iter().any(|v| !v.is_finite()) {
                continue; // the textbook formula underflowed (0/0)
            }
            f.basis(x, &mut b).unwrap();
            for (a, r) in b.iter().zip(&reference) {
                assert!((a - r).abs() < 1e-12, "{layout:?} at {x:?}: {a} vs {r}");
            }
        }
    }
}

#[test]
fn basis_peaks_at_rule_centres() {
    for layout in layouts() {
        let f = FuzzySystem::new(layout).unwrap();
        let mut b = vec![0.0; f.rules()];
        for l in 0..f.rules() {
            let c = layout.rule_centre(l);
            f.basis(c, &mut b).unwrap();
            let argmax = (0..b.len()).max_by(|&i, &j| b[i].total_cmp(&b[j])).unwrap();
            assert_eq!(argmax, l, "{layout:?}: rule {l} at {c:?}: {b:?}");
            // The normalized basis of a rule is not in general maximal exactly at its centre
            // (neighbours on one side only shift it), but for the middle set of an odd partition
            // symmetry makes it so: moving away lowers the value.
            let at_centre = b[l];
            let idx = [l / layout.sets[1], l % layout.sets[1]];
            let middle = |j: usize| layout.sets[j] % 2 == 1 && 2 * idx[j] + 1 == layout.sets[j];
            for d in [
                [1e-3, 0.0],
                [-1e-3, 0.0],
                [0.0, 1e-3],
                [0.0, -1e-3],
                [-1e-3, 2e-3],
            ] {
                if (0..2).any(|j| d[j] != 0.0 && (!middle(j) || layout.sets[j] == 1)) {
                    continue;
                }
                let x = [c[0] + d[0] * layout.sigma[0], c[1] + d[1] * layout.sigma[1]];
                f.basis(x, &mut b).unwrap();
                assert!(b[l] <= at_centre, "{layout:?}, rule {l}, step {d:?}");
            }
        }
    }
}

#[test]
fn centres_are_evenly_spread() {
    let layout = FuzzyLayout::even([5, 3], [0.4, 2.0]);
    let c0: Vec<f64> = (0..5).map(|i| layout.centre(0, i)).collect();
    let c1: Vec<f64> = (0..3).map(|i| layout.centre(1, i)).collect();
    assert_eq!(c0, vec![-0.4, -0.2, 0.0, 0.2, 0.4]);
    assert_eq!(c1, vec![-2.0, 0.0, 2.0]);
    assert_eq!(layout.sigma, [0.2, 2.0]);
    assert_eq!(FuzzyLayout::even([1, 1], [0.0, 0.0]).centre(0, 0), 0.0);
    // Rule order: l = i0 · n1 + i1.
    assert_eq!(layout.rule_centre(7), [0.0, 0.0]);
    assert_eq!(layout.rule_centre(14), [0.4, 2.0]);
}

#[test]
fn evaluate_is_the_weighted_sum() {
    let layout = FuzzyLayout::even([3, 3], [1.0, 1.0]);
    let f = FuzzySystem::new(layout).unwrap();
    let theta: Vec<f64> = (0..9).map(|l| l as f64).collect();
    let mut scratch = vec![0.0; 9];
    // A constant consequent reproduces the constant.
    let ones = vec![2.5; 9];
    assert!((f.evaluate(&ones, [0.3, -0.8], &mut scratch).unwrap() - 2.5).abs() < 1e-14);
    let y = f.evaluate(&theta, [0.1, 0.2], &mut scratch).unwrap();
    let manual: f64 = scratch.iter().zip(&theta).map(|(a, b)| a * b).sum();
    assert_eq!(y, manual);
    assert!(f.evaluate(&theta[..8], [0.0, 0.0], &mut scratch).is_err());
}
