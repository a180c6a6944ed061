//! `AdaptiveFuzzy::adaptation_rates`, the continuous-time adaptation law Model Exchange
//! integrates: it is the law whose explicit step `adapt` takes (the increment over a small step is
//! dt times the rate, to rounding), the projection stops a consequent at the bound from moving
//! outward, the saturation gate zeroes a frozen loop's rates, and bad input is refused by name.

mod common;

use common::Lcg;
use unicycle_model::control::adaptive_fuzzy::{AdaptiveFuzzy, AfError, FuzzyInputs, LoopConfig};
use unicycle_model::control::fuzzy::{FuzzyLayout, WrongLength};

/// A non-default partition: 3 × 7 sets, offset centres, widths not the spacing.
pub fn odd_layout() -> FuzzyLayout {
    FuzzyLayout {
        sets: [3, 7],
        span: [0.4, 2.0],
        sigma: [0.25, 0.9],
        offset: [0.05, -0.5],
    }
}

fn config(rng: &mut Lcg, layout: FuzzyLayout, inputs: FuzzyInputs) -> LoopConfig {
    LoopConfig {
        kp: rng.next(100.0, 500.0),
        kd: rng.next(10.0, 50.0),
        gamma: rng.next(10.0, 1000.0),
        g: rng.next(1.0, 10.0),
        inputs,
        layout,
        ..LoopConfig::paper(1.0, 1.0)
    }
}

/// A controller with random gains and consequents, and a random point (s, ṡ, s_ref).
fn case(rng: &mut Lcg, layout: FuzzyLayout, inputs: FuzzyInputs) -> (AdaptiveFuzzy, [[f64; 2]; 3]) {
    let cfg = [config(rng, layout, inputs), config(rng, layout, inputs)];
    let mut af = AdaptiveFuzzy::new(cfg, f64::INFINITY).unwrap();
    for l in &mut af.loops {
        let f: Vec<f64> = (0..l.rules()).map(|_| rng.next(-20.0, 20.0)).collect();
        l.set_f_hat(&f).unwrap();
    }
    let p = [
        [rng.next(-0.4, 0.4), rng.next(-0.4, 0.4)],
        [rng.next(-4.0, 4.0), rng.next(-4.0, 4.0)],
        [rng.next(-0.2, 0.2), rng.next(-0.2, 0.2)],
    ];
    (af, p)
}

fn rates_of(af: &mut AdaptiveFuzzy, [s, s_dot, s_ref]: [[f64; 2]; 3]) -> [Vec<f64>; 2] {
    let mut r = [
        vec![0.0; af.loops[0].rules()],
        vec![0.0; af.loops[1].rules()],
    ];
    let [a, b] = &mut r;
    af.adaptation_rates(s, s_dot, s_ref, [a, b]).unwrap();
    r
}

#[test]
fn the_rate_is_the_increment_of_adapt_per_step() {
    let mut rng = Lcg(0xad);
    let mut worst = 0.0f64;
    for layout in [LoopConfig::default_layout(), odd_layout()] {
        for inputs in [FuzzyInputs::AngleRate, FuzzyInputs::ErrorRate] {
            for _ in 0..200 {
                let (mut af, p) = case(&mut rng, layout, inputs);
                let rates = rates_of(&mut af, p);
                let before = [af.loops[0].f_hat().to_vec(), af.loops[1].f_hat().to_vec()];
                let dt = 1e-6;
                af.adapt(p[0], p[1], p[2], dt).unwrap();
                for i in 0..2 {
                    assert!(rates[i].iter().any(|r| *r != 0.0), "{layout:?} {p:?}");
                    let after = af.loops[i].f_hat();
                    for l in 0..rates[i].len() {
                        let (inc, r) = (after[l] - before[i][l], dt * rates[i][l]);
                        // f̂ + (dt k) ξ against f̂ + dt (k ξ): two roundings of the sum.
                        let tol = 4.0 * f64::EPSILON * (before[i][l].abs() + r.abs());
                        assert!(
                            (inc - r).abs() <= tol,
                            "loop {i} rule {l}: increment {inc:e}, dt * rate {r:e} ({p:?})"
                        );
                        worst = worst.max((inc - r).abs() / tol);
                    }
                }
            }
        }
    }
    println!("worst |increment - dt rate| / (4 eps (|f| + |dt rate|)): {worst:.3}");
}

#[test]
fn the_projection_stops_the_outward_rate_at_the_bound() {
    let b = 0.5;
    let cfg = LoopConfig {
        projection_bound: Some(b),
        ..LoopConfig::paper(1000.0, 2.0)
    };
    let mut af = AdaptiveFuzzy::new([cfg, cfg], f64::INFINITY).unwrap();
    let n = af.loops[0].rules();
    // Every third consequent at +b, every third at −b, the rest inside.
    let f: Vec<f64> = (0..n).map(|l| [b, -b, 0.1][l % 3]).collect();
    for lp in &mut af.loops {
        lp.set_f_hat(&f).unwrap();
    }
    // s = −0.1: e > 0, so the factor is positive in both loops; s = +0.1: negative.
    for (s, sign) in [(-0.1, 1.0), (0.1, -1.0)] {
        let p = [[s, s], [0.0, 0.0], [0.0, 0.0]];
        let rates = rates_of(&mut af, p);
        let k = af.loops[0].adaptation_factor(s, 0.0, 0.0);
        assert_eq!(k.signum(), sign);
        let mut basis = vec![0.0; n];
        af.loops[0].control(s, 0.0, 0.0, &mut basis).unwrap();
        for (l, r) in rates[0].iter().enumerate() {
            let outward = f[l] * sign == b;
            let want = if outward { 0.0 } else { k * basis[l] };
            assert_eq!(*r, want, "rule {l} at f = {}, factor {k}", f[l]);
            assert!(want != 0.0 || outward, "rule {l}: a rate that is 0 anyway");
        }
        assert_eq!(rates[0], rates[1]);
    }
    // A consequent beyond the bound (an importer's integrator may overshoot) does not move
    // further out either, and moves back in.
    let mut g = f.clone();
    g[0] = 2.0 * b;
    g[1] = -2.0 * b;
    af.loops[0].set_f_hat(&g).unwrap();
    let out = rates_of(&mut af, [[-0.1, 0.0], [0.0; 2], [0.0; 2]]);
    assert_eq!(out[0][0], 0.0);
    assert!(out[0][1] > 0.0, "{}", out[0][1]);
    let back = rates_of(&mut af, [[0.1, 0.0], [0.0; 2], [0.0; 2]]);
    assert!(back[0][0] < 0.0 && back[0][1] == 0.0, "{:?}", &back[0][..2]);
}

#[test]
fn a_frozen_saturated_loop_has_zero_rates() {
    let cfg = LoopConfig::paper(1000.0, 2.0);
    let frozen = LoopConfig {
        freeze_when_saturated: true,
        ..cfg
    };
    // At s = 0.2 the law asks for −160 V: loop 0 saturates at 1 V, loop 1 (s = 1e-5) does not.
    let p = [[0.2, 1e-5], [0.0, 0.0], [0.0, 0.0]];
    let mut af = AdaptiveFuzzy::new([frozen, frozen], 1.0).unwrap();
    let out = af.output(p[0], p[1], p[2]).unwrap();
    assert_eq!(out.saturated, [true, false]);
    let rates = rates_of(&mut af, p);
    assert!(rates[0].iter().all(|r| *r == 0.0), "{:?}", rates[0]);
    assert!(rates[1].iter().any(|r| *r != 0.0));
    // The same saturation without the gate adapts.
    let mut free = AdaptiveFuzzy::new([cfg, cfg], 1.0).unwrap();
    let rates = rates_of(&mut free, p);
    assert!(rates[0].iter().any(|r| *r != 0.0));
    // The gate reads v_unsat with the current f̂: consequents that bring it within the limit
    // open it again.
    let n = af.loops[0].rules();
    af.loops[0]
        .set_f_hat(&vec![out.v_sat[0] - out.v_unsat[0]; n])
        .unwrap();
    assert!(!af.output(p[0], p[1], p[2]).unwrap().saturated[0]);
    assert!(rates_of(&mut af, p)[0].iter().any(|r| *r != 0.0));
}

#[test]
fn bad_input_is_refused_by_name() {
    let mut af = AdaptiveFuzzy::new(
        [
            LoopConfig::paper(1000.0, 2.0),
            LoopConfig {
                layout: odd_layout(),
                ..LoopConfig::paper(20.0, 2.0)
            },
        ],
        50.0,
    )
    .unwrap();
    let (mut a, mut b) = (vec![0.0; 25], vec![0.0; 25]);
    let err = af
        .adaptation_rates([0.0; 2], [0.0; 2], [0.0; 2], [&mut a, &mut b])
        .unwrap_err();
    assert_eq!(
        err,
        AfError::WrongLength(WrongLength {
            what: "rates",
            expected: 21,
            got: 25
        })
    );
    assert_eq!(
        err.to_string(),
        "rates has 25 entries, the fuzzy system has 21 rules"
    );
    let mut b = vec![0.0; 21];
    let err = af
        .adaptation_rates([0.0, f64::NAN], [0.0; 2], [0.0; 2], [&mut a, &mut b])
        .unwrap_err();
    assert_eq!(err, AfError::NonFinite("s"));
    let err = af
        .adaptation_rates([0.0; 2], [0.0; 2], [f64::INFINITY, 0.0], [&mut a, &mut b])
        .unwrap_err();
    assert_eq!(err, AfError::NonFinite("s_ref"));
    af.adaptation_rates([0.0; 2], [0.0; 2], [0.0; 2], [&mut a, &mut b])
        .unwrap();
    // A finite angle far out whose adaptation factor 2γ EᵀSb / g overflows: refused, with and
    // without the projection; one just below gives finite rates.
    for bound in [None, Some(1.0)] {
        let mut af = AdaptiveFuzzy::new(
            [LoopConfig {
                projection_bound: bound,
                ..LoopConfig::paper(1000.0, 2.0)
            }; 2],
            50.0,
        )
        .unwrap();
        let (mut a, mut b) = (vec![0.0; 25], vec![0.0; 25]);
        let err = af
            .adaptation_rates([1e307, 0.0], [0.0; 2], [0.0; 2], [&mut a, &mut b])
            .unwrap_err();
        assert_eq!(err, AfError::NonFinite("the adaptation rate"), "{bound:?}");
        af.adaptation_rates([1e300, 0.0], [0.0; 2], [0.0; 2], [&mut a, &mut b])
            .unwrap();
        assert!(a.iter().all(|r| r.is_finite()) && a.iter().any(|r| *r != 0.0));
    }
}
