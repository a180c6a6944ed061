//! `AdaptiveFuzzy::output_tangent` and `adaptation_rates_tangent`: the value is `output` bit for
//! bit, the tangents are the central differences of `output` and `adaptation_rates` along every
//! direction of (s, ṡ, s_ref) and along random directions of the consequents (through
//! `set_f_hat`), at seeded random controllers and points, for both fuzzy input kinds, the default
//! and a 3 × 7 layout with offset centres, with a saturated loop, the freeze gate and the
//! projection; and they are linear in the seed.

mod common;

use common::Lcg;
use unicycle_model::control::adaptive_fuzzy::{
    AdaptiveFuzzy, AfOutput, AfSeed, AfTangent, FuzzyInputs, LoopConfig,
};
use unicycle_model::control::fuzzy::FuzzyLayout;

/// 3 × 7 sets, offset centres, widths not the spacing.
fn odd_layout() -> FuzzyLayout {
    FuzzyLayout {
        sets: [3, 7],
        span: [0.4, 2.0],
        sigma: [0.25, 0.9],
        offset: [0.05, -0.5],
    }
}

const LAYOUTS: [fn() -> FuzzyLayout; 2] = [LoopConfig::default_layout, odd_layout];
const INPUTS: [FuzzyInputs; 2] = [FuzzyInputs::AngleRate, FuzzyInputs::ErrorRate];

/// A point (s, ṡ, s_ref).
type Point = [[f64; 2]; 3];

/// An owned seed: (s, ṡ, s_ref) and the consequents' directions.
#[derive(Clone)]
struct Dir {
    p: Point,
    f: [Vec<f64>; 2],
}

impl Dir {
    fn seed(&self) -> AfSeed<'_> {
        AfSeed {
            s: self.p[0],
            s_dot: self.p[1],
            s_ref: self.p[2],
            f_hat: [&self.f[0], &self.f[1]],
        }
    }
    fn combine(a: f64, x: &Dir, b: f64, y: &Dir) -> Dir {
        let p = std::array::from_fn(|k| std::array::from_fn(|i| a * x.p[k][i] + b * y.p[k][i]));
        let f = std::array::from_fn(|i| {
            x.f[i]
                .iter()
                .zip(&y.f[i])
                .map(|(u, v)| a * u + b * v)
                .collect()
        });
        Dir { p, f }
    }
}

struct Case {
    af: AdaptiveFuzzy,
    p: Point,
    /// Consequents the projection holds at ±bound (their f̂ direction stays 0: a corner).
    pinned: [Vec<bool>; 2],
}

/// A random controller (gains, γ, g, consequents) and point. `projection`: bound 15 with some
/// consequents at ±15; `freeze`: both loops frozen when saturated.
fn case(rng: &mut Lcg, layout: FuzzyLayout, inputs: FuzzyInputs, robust: bool) -> Case {
    let mut cfg = || LoopConfig {
        kp: rng.next(100.0, 500.0),
        kd: rng.next(10.0, 50.0),
        gamma: rng.next(10.0, 1000.0),
        g: rng.next(1.0, 10.0),
        inputs,
        layout,
        projection_bound: robust.then_some(15.0),
        freeze_when_saturated: robust,
        ..LoopConfig::paper(1.0, 1.0)
    };
    let cfg = [cfg(), cfg()];
    let mut af = AdaptiveFuzzy::new(cfg, f64::INFINITY).unwrap();
    let mut pinned = [vec![], vec![]];
    for (l, pin) in af.loops.iter_mut().zip(&mut pinned) {
        let f: Vec<f64> = (0..l.rules())
            .map(|_| match rng.next(0.0, 1.0) {
                u if robust && u < 0.2 => 15.0,
                u if robust && u < 0.4 => -15.0,
                _ => rng.next(-14.0, 14.0),
            })
            .collect();
        *pin = f.iter().map(|v| v.abs() == 15.0).collect();
        l.set_f_hat(&f).unwrap();
    }
    let p = [
        [rng.next(-0.4, 0.4), rng.next(-0.4, 0.4)],
        [rng.next(-4.0, 4.0), rng.next(-4.0, 4.0)],
        [rng.next(-0.2, 0.2), rng.next(-0.2, 0.2)],
    ];
    Case { af, p, pinned }
}

/// The six unit directions of (s, ṡ, s_ref), two random directions of the consequents (0 on
/// the pinned ones) and one random direction of everything.
fn directions(rng: &mut Lcg, c: &Case) -> Vec<Dir> {
    let zero = |c: &Case| [0, 1].map(|i| vec![0.0; c.af.loops[i].rules()]);
    let mut out = vec![];
    for k in 0..3 {
        for i in 0..2 {
            let mut p = [[0.0; 2]; 3];
            p[k][i] = 1.0;
            out.push(Dir { p, f: zero(c) });
        }
    }
    let random_f = |rng: &mut Lcg| {
        [0, 1].map(|i| {
            c.pinned[i]
                .iter()
                .map(|&pin| if pin { 0.0 } else { rng.next(-1.0, 1.0) })
                .collect::<Vec<f64>>()
        })
    };
    for _ in 0..2 {
        let f = random_f(rng);
        out.push(Dir {
            p: [[0.0; 2]; 3],
            f,
        });
    }
    let p = std::array::from_fn(|_| [rng.next(-1.0, 1.0), rng.next(-1.0, 1.0)]);
    let f = random_f(rng);
    out.push(Dir { p, f });
    out
}

/// `output` and `adaptation_rates` at c.p + t·d (f̂ through `set_f_hat`), f̂ restored after.
fn eval(c: &mut Case, d: &Dir, t: f64) -> (AfOutput, [Vec<f64>; 2]) {
    let f0 = [0, 1].map(|i| c.af.loops[i].f_hat().to_vec());
    for ((l, f0), df) in c.af.loops.iter_mut().zip(&f0).zip(&d.f) {
        let f: Vec<f64> = f0.iter().zip(df).map(|(a, b)| a + t * b).collect();
        l.set_f_hat(&f).unwrap();
    }
    let q: Point = std::array::from_fn(|k| std::array::from_fn(|i| c.p[k][i] + t * d.p[k][i]));
    let out = c.af.output(q[0], q[1], q[2]).unwrap();
    let mut r = [0, 1].map(|i| vec![0.0; c.af.loops[i].rules()]);
    let [a, b] = &mut r;
    c.af.adaptation_rates(q[0], q[1], q[2], [a, b]).unwrap();
    for (l, f) in c.af.loops.iter_mut().zip(&f0) {
        l.set_f_hat(f).unwrap();
    }
    (out, r)
}

/// All Real outputs and rates as one vector: v_sat, v_unsat, F̂, then the rates of both loops.
fn flatten(o: &AfOutput, r: &[Vec<f64>; 2]) -> Vec<f64> {
    let mut v = [o.v_sat, o.v_unsat, o.f_hat].concat();
    v.extend(r.iter().flatten());
    v
}

/// Five-point central difference along d.
fn central_difference(c: &mut Case, d: &Dir, h: f64) -> Vec<f64> {
    let f = |c: &mut Case, k: f64| {
        let (o, r) = eval(c, d, k * h);
        flatten(&o, &r)
    };
    let (a, b, m, n) = (f(c, 2.0), f(c, 1.0), f(c, -1.0), f(c, -2.0));
    (0..a.len())
        .map(|k| (-a[k] + 8.0 * b[k] - 8.0 * m[k] + n[k]) / (12.0 * h))
        .collect()
}

/// The value and both tangents along d, flattened as [`flatten`].
fn tangent(c: &mut Case, d: &Dir) -> (AfOutput, Vec<f64>) {
    let [s, s_dot, s_ref] = c.p;
    let (o, t) = c.af.output_tangent(s, s_dot, s_ref, &d.seed()).unwrap();
    let mut r = [0, 1].map(|i| vec![f64::NAN; c.af.loops[i].rules()]);
    let [a, b] = &mut r;
    c.af.adaptation_rates_tangent(s, s_dot, s_ref, &d.seed(), [a, b])
        .unwrap();
    let AfTangent {
        v_sat,
        v_unsat,
        f_hat,
    } = t;
    let mut v = [v_sat, v_unsat, f_hat].concat();
    v.extend(r.iter().flatten());
    (o, v)
}

/// Runs every layout × input kind over `cases` random cases; `setup` may pick v_max (None: skip
/// the case). Returns the worst |tangent − difference| / max(|tangent|, 1).
fn check(seed: u64, robust: bool, setup: impl Fn(&mut Case) -> Option<()>) -> f64 {
    let mut rng = Lcg(seed);
    let mut worst = 0.0f64;
    let mut checked = 0;
    for layout in LAYOUTS.map(|l| l()) {
        for inputs in INPUTS {
            for _ in 0..60 {
                let mut c = case(&mut rng, layout, inputs, robust);
                if setup(&mut c).is_none() {
                    continue;
                }
                checked += 1;
                for d in directions(&mut rng, &c) {
                    let (o, t) = tangent(&mut c, &d);
                    assert_eq!(o, c.af.output(c.p[0], c.p[1], c.p[2]).unwrap());
                    let cd = central_difference(&mut c, &d, 1e-5);
                    for (k, (a, b)) in t.iter().zip(&cd).enumerate() {
                        let err = (a - b).abs() / a.abs().max(1.0);
                        assert!(
                            err <= 1e-6,
                            "{layout:?} {inputs:?} entry {k}: tangent {a:e}, difference {b:e} \
                             (relative {err:e}) at {:?} along {:?}",
                            c.p,
                            d.p
                        );
                        worst = worst.max(err);
                    }
                }
            }
        }
    }
    assert!(checked >= 100, "only {checked} cases checked");
    worst
}

#[test]
fn tangents_match_central_differences() {
    let worst = check(0xaf1, false, |_| Some(()));
    println!("no limit: worst relative error {worst:.2e}");
}

/// v_max between the two loops' |v_unsat| (at least 10 % from both): the larger saturates; with
/// `robust` (freeze and projection) its rates are gated to 0.
fn between(c: &mut Case) -> Option<()> {
    let o = c.af.output(c.p[0], c.p[1], c.p[2]).unwrap();
    let (lo, hi) = (
        o.v_unsat[0].abs().min(o.v_unsat[1].abs()),
        o.v_unsat[0].abs().max(o.v_unsat[1].abs()),
    );
    if hi < 1.25 * lo {
        return None;
    }
    c.af.v_max = 0.5 * (lo + hi);
    Some(())
}

#[test]
fn tangents_match_with_saturation() {
    let worst = check(0xaf2, false, between);
    println!("one loop saturated: worst relative error {worst:.2e}");
}

#[test]
fn tangents_match_with_freeze_and_projection() {
    // Factors near 0 would flip the projection's gate within the difference's steps.
    let away = |c: &mut Case| {
        between(c)?;
        let [s, s_dot, s_ref] = c.p;
        let k = [0, 1].map(|i| c.af.loops[i].adaptation_factor(s[i], s_dot[i], s_ref[i]));
        (k[0].abs() > 1.0 && k[1].abs() > 1.0).then_some(())
    };
    let worst = check(0xaf3, true, away);
    println!("freeze and projection: worst relative error {worst:.2e}");
}

#[test]
fn gated_and_projected_rates_have_zero_tangents() {
    let mut rng = Lcg(0xaf4);
    let (mut frozen, mut projected) = (0, 0);
    for _ in 0..100 {
        let mut c = case(&mut rng, LoopConfig::default_layout(), INPUTS[0], true);
        if between(&mut c).is_none() {
            continue;
        }
        let [s, s_dot, s_ref] = c.p;
        let sat = c.af.output(s, s_dot, s_ref).unwrap().saturated;
        let d = directions(&mut rng, &c).pop().unwrap();
        let (o, t) = tangent(&mut c, &d);
        let n0 = c.af.loops[0].rules();
        let (r0, r1) = t[6..].split_at(n0);
        for (i, (dr, sat)) in [r0, r1].into_iter().zip(sat).enumerate() {
            if sat {
                assert_eq!(o.v_sat[i].abs(), c.af.v_max);
                assert_eq!(t[i], 0.0, "v_sat of a saturated loop");
                assert!(dr.iter().all(|v| *v == 0.0), "loop {i} frozen: {dr:?}");
                frozen += 1;
                continue;
            }
            let k = c.af.loops[i].adaptation_factor(s[i], s_dot[i], s_ref[i]);
            for (l, v) in dr.iter().enumerate() {
                let f = c.af.loops[i].f_hat()[l];
                if f * k.signum() == 15.0 {
                    assert_eq!(*v, 0.0, "loop {i} rule {l} projected");
                    projected += 1;
                } else {
                    assert!(*v != 0.0, "loop {i} rule {l}: tangent 0 but not gated");
                }
            }
        }
    }
    assert!(
        frozen > 20 && projected > 100,
        "{frozen} frozen, {projected} projected"
    );
}

#[test]
fn tangents_are_linear_in_the_seed() {
    let mut rng = Lcg(0xaf5);
    for layout in LAYOUTS {
        for inputs in INPUTS {
            for _ in 0..30 {
                let mut c = case(&mut rng, layout(), inputs, false);
                let ds = directions(&mut rng, &c);
                let (x, y) = (&ds[ds.len() - 1], &ds[ds.len() - 2]);
                let (a, b) = (rng.next(-3.0, 3.0), rng.next(-3.0, 3.0));
                let (_, tx) = tangent(&mut c, x);
                let (_, ty) = tangent(&mut c, y);
                let (_, txy) = tangent(&mut c, &Dir::combine(a, x, b, y));
                for k in 0..txy.len() {
                    let want = a * tx[k] + b * ty[k];
                    let scale = (a * tx[k]).abs() + (b * ty[k]).abs() + 1.0;
                    assert!(
                        (txy[k] - want).abs() <= 1e-12 * scale,
                        "entry {k}: {} against {want}",
                        txy[k]
                    );
                }
            }
        }
    }
}

#[test]
fn seeds_of_the_wrong_length_are_refused() {
    let mut af = AdaptiveFuzzy::new(
        [LoopConfig::paper(1000.0, 2.0), LoopConfig::paper(20.0, 2.0)],
        50.0,
    )
    .unwrap();
    let (f0, f1) = (vec![0.0; 25], vec![0.0; 24]);
    let seed = AfSeed {
        s: [1.0, 0.0],
        s_dot: [0.0; 2],
        s_ref: [0.0; 2],
        f_hat: [&f0, &f1],
    };
    let err = af
        .output_tangent([0.0; 2], [0.0; 2], [0.0; 2], &seed)
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the seed's f_hat has 24 entries, the fuzzy system has 25 rules"
    );
    let (mut a, mut b) = (vec![0.0; 25], vec![0.0; 25]);
    let err = af
        .adaptation_rates_tangent([0.0; 2], [0.0; 2], [0.0; 2], &seed, [&mut a, &mut b])
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the seed's f_hat has 24 entries, the fuzzy system has 25 rules"
    );
    let seed = AfSeed {
        f_hat: [&f0, &f0],
        ..seed
    };
    let mut b = vec![0.0; 3];
    let err = af
        .adaptation_rates_tangent([0.0; 2], [0.0; 2], [0.0; 2], &seed, [&mut a, &mut b])
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "d_rates has 3 entries, the fuzzy system has 25 rules"
    );
}
