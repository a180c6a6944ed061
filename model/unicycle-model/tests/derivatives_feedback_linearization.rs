//! `feedback_linearization::torque_tangent`: its value is `torque` bit for bit, its tangent the
//! central difference of `torque` along every direction of the state and of the references, at
//! seeded random robots, states and references, without and with a torque limit (a clamped
//! torque has the tangent 0 exactly), and linear in the seed.

mod common;
#[path = "common/literal.rs"]
mod literal;

use common::Lcg;
use literal::case_params;
use nalgebra::Vector2;
use unicycle_model::control::feedback_linearization::{torque, torque_tangent, FlGains};
use unicycle_model::plant::State;
use unicycle_model::robot::{Equations, Robot, Variant};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];

/// One random case: equations, state (leans within ±0.6 rad, rates ±3 rad/s), references, gains.
fn case(rng: &mut Lcg, k: usize, variant: Variant) -> (Equations, State, [f64; 2], FlGains) {
    let p = case_params(rng, k);
    let mut x = rng.state(0.6, 3.0);
    x[0] = rng.next(-20.0, 20.0);
    x[1] = rng.next(-20.0, 20.0);
    let refs = [rng.next(-0.2, 0.2), rng.next(-0.2, 0.2)];
    let gains = FlGains {
        kp: [rng.next(10.0, 100.0), rng.next(10.0, 100.0)],
        kd: [rng.next(5.0, 20.0), rng.next(5.0, 20.0)],
    };
    (Robot::new(variant, p).equations(), x, refs, gains)
}

/// Every unit seed: the 8 state directions, then the 2 references.
fn seeds() -> Vec<(String, State, [f64; 2])> {
    let mut out: Vec<_> = (0..8)
        .map(|k| {
            let mut dx = State::zeros();
            dx[k] = 1.0;
            (format!("x[{k}]"), dx, [0.0; 2])
        })
        .collect();
    out.push(("ref[0]".into(), State::zeros(), [1.0, 0.0]));
    out.push(("ref[1]".into(), State::zeros(), [0.0, 1.0]));
    out
}

/// Five-point central difference of `torque` along (dx, drefs).
fn central_difference(
    (eq, x, refs, gains): (&Equations, &State, [f64; 2], &FlGains),
    limit: Option<f64>,
    (dx, drefs): (&State, [f64; 2]),
    s: f64,
) -> Vector2<f64> {
    let f = |k: f64| {
        let r = [refs[0] + k * s * drefs[0], refs[1] + k * s * drefs[1]];
        torque(eq, &(x + dx * (k * s)), r, gains, limit).unwrap()
    };
    (-f(2.0) + f(1.0) * 8.0 - f(-1.0) * 8.0 + f(-2.0)) / (12.0 * s)
}

fn check_against_differences(limited: bool) {
    for variant in VARIANTS {
        let mut rng = Lcg(0xf1 + variant as u64 + 2 * u64::from(limited));
        let (mut worst, mut clamped, mut cases) = (0.0f64, 0, 0);
        for k in 0..2_000 {
            let (eq, x, refs, gains) = case(&mut rng, k, variant);
            let Ok(t) = torque(&eq, &x, refs, &gains, None) else {
                continue;
            };
            // With a limit: between the two torques' sizes, at least 10 % from both, so that
            // the larger one is clamped and the differences never cross the limit.
            let limit = if limited {
                let (lo, hi) = (t[0].abs().min(t[1].abs()), t[0].abs().max(t[1].abs()));
                if hi < 1.25 * lo {
                    continue;
                }
                Some(0.5 * (lo + hi))
            } else {
                None
            };
            cases += 1;
            for (name, dx, drefs) in seeds() {
                let (value, tangent) =
                    torque_tangent(&eq, &x, refs, &gains, limit, &dx, drefs).unwrap();
                let plain = torque(&eq, &x, refs, &gains, limit).unwrap();
                assert_eq!(
                    value.map(f64::to_bits),
                    plain.map(f64::to_bits),
                    "at x = {x}"
                );
                // A step that keeps the differences on one side of the limit.
                let (_, free) = torque_tangent(&eq, &x, refs, &gains, None, &dx, drefs).unwrap();
                let margin = limit.map_or(f64::INFINITY, |l| {
                    (t[0].abs() - l).abs().min((t[1].abs() - l).abs())
                });
                let step = 1e-4f64.min(0.1 * margin / free.amax().max(1.0));
                let fd = central_difference((&eq, &x, refs, &gains), limit, (&dx, drefs), step);
                for i in 0..2 {
                    if let Some(l) = limit {
                        if t[i].abs() > l {
                            clamped += 1;
                            assert_eq!(tangent[i].to_bits(), 0.0f64.to_bits(), "clamped {i}");
                            assert!(fd[i].abs() <= 1e-6, "clamped {i}: difference {}", fd[i]);
                            continue;
                        }
                    }
                    let e = (tangent[i] - fd[i]).abs() / fd[i].abs().max(1.0);
                    worst = worst.max(e);
                    assert!(
                        e <= 1e-6,
                        "{variant:?}, limit {limit:?}: T[{i}] along {name}: exact {:e}, \
                         central difference {:e} (error {e:.2e}) at x = {x}, refs {refs:?}",
                        tangent[i],
                        fd[i]
                    );
                }
            }
        }
        assert!(cases > 500, "{variant:?}: only {cases} cases");
        assert!(!limited || clamped >= cases * 10, "{clamped} clamped");
        eprintln!(
            "{variant:?}, limited {limited}: {cases} cases, worst error / max(|derivative|, 1) \
             {worst:.2e}, {clamped} clamped tangents"
        );
    }
}

#[test]
fn tangents_equal_central_differences_of_torque() {
    check_against_differences(false);
}

#[test]
fn with_a_limit_a_clamped_torque_has_the_tangent_zero() {
    check_against_differences(true);
}

#[test]
fn the_tangent_is_linear_in_the_seed() {
    for variant in VARIANTS {
        let mut rng = Lcg(0x1e + variant as u64);
        for k in 0..1_000 {
            let (eq, x, refs, gains) = case(&mut rng, k, variant);
            if torque(&eq, &x, refs, &gains, None).is_err() {
                continue;
            }
            let (dx1, dx2) = (rng.state(1.0, 1.0), rng.state(1.0, 1.0));
            let (r1, r2) = ([rng.next(-1.0, 1.0), 0.5], [-0.25, rng.next(-1.0, 1.0)]);
            let (a, b) = (rng.next(-3.0, 3.0), rng.next(-3.0, 3.0));
            let t = |dx: &State, dr: [f64; 2]| {
                torque_tangent(&eq, &x, refs, &gains, None, dx, dr)
                    .unwrap()
                    .1
            };
            let r12 = [a * r1[0] + b * r2[0], a * r1[1] + b * r2[1]];
            let (t1, t2, t12) = (t(&dx1, r1), t(&dx2, r2), t(&(dx1 * a + dx2 * b), r12));
            for i in 0..2 {
                let scale = (a * t1[i]).abs() + (b * t2[i]).abs();
                assert!(
                    (t12[i] - (a * t1[i] + b * t2[i])).abs() <= 1e-12 * scale,
                    "{variant:?} T[{i}]: {} vs {}",
                    t12[i],
                    a * t1[i] + b * t2[i]
                );
            }
        }
    }
}

#[test]
fn errors_are_torques() {
    let eq = Robot::default().equations();
    let gains = FlGains::default();
    let mut x = State::zeros();
    x[2] = 0.1;
    let z = State::zeros();
    let nan_x = State::from_element(f64::NAN);
    assert_eq!(
        torque_tangent(&eq, &nan_x, [0.0; 2], &gains, None, &z, [0.0; 2]).unwrap_err(),
        torque(&eq, &nan_x, [0.0; 2], &gains, None).unwrap_err()
    );
    assert_eq!(
        torque_tangent(&eq, &x, [0.0; 2], &gains, Some(-1.0), &z, [0.0; 2]).unwrap_err(),
        torque(&eq, &x, [0.0; 2], &gains, Some(-1.0)).unwrap_err()
    );
    let err = torque_tangent(&eq, &x, [0.0; 2], &gains, None, &nan_x, [0.0; 2]).unwrap_err();
    assert_eq!(err.to_string(), "direction is not finite");
}
