//! `Plant::respond_tangent`, the exact directional derivative of the plant's response, against
//! central differences of the independent literal transcriptions of the equations
//! (tests/common/printed_terms.rs, tests/common/consistent_terms.rs) with their own solve of the
//! motor equations (nalgebra's LU, matrices B, W, P written out here from docs/spec/motors.md):
//! both variants, both strategies, every direction of x and of the inputs, at seeded random
//! parameters, motors, states and inputs. Also: the value part is `respond_with` bit for bit, the
//! tangent is linear in the seed, and `Plant::jacobian` is made of those tangents.
#![allow(non_snake_case)]

mod common;
#[path = "common/consistent_terms.rs"]
mod consistent_terms;
#[path = "common/literal.rs"]
mod literal;
#[path = "common/printed_terms.rs"]
mod printed_terms;

use common::Lcg;
use literal::{random_case, Mode};
use nalgebra::{Matrix2, Matrix2x4, Matrix4, Matrix4x2, Vector2, Vector4};
use unicycle_model::plant::{Actuation, ActuationTangent, Plant, Response, State};
use unicycle_model::robot::{Variant, BETA, PSI, THETA, XI};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];
const MODES: [Mode; 2] = [Mode::Torque, Mode::Voltage];
/// Allowed |exact − central difference| / max(|central difference|, 1).
const FD_TOL: f64 = 1e-6;
/// Cases per variant and strategy.
const FD_CASES: usize = 300;

/// M(q) and h(q, q̇) of the literal transcription, canonical order (θ, ψ, β, ξ), std's sin_cos.
fn literal_m_h(variant: Variant, plant: &Plant, x: &State) -> (Matrix4<f64>, Vector4<f64>) {
    let p = &plant.robot.params;
    let q: Vector4<f64> = x.fixed_rows::<4>(0).into_owned();
    let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
    let mut m = Matrix4::zeros();
    let mut h = Vector4::zeros();
    match variant {
        Variant::Printed => {
            use printed_terms::PAPER;
            let a = printed_terms::a_printed(p, &q, f64::sin_cos);
            let hp = printed_terms::h_printed(p, &q, &qd, f64::sin_cos);
            for i in 0..4 {
                for j in 0..4 {
                    m[(PAPER[i], PAPER[j])] = a[i][j].v;
                }
                h[PAPER[i]] = hp[i].v;
            }
        }
        Variant::Consistent => {
            let (a, hc) = consistent_terms::m_h_literal(p, &q, &qd, f64::sin_cos);
            for i in 0..4 {
                for j in 0..4 {
                    m[(i, j)] = a[i][j].v;
                }
                h[i] = hc[i].v;
            }
        }
    }
    (m, h)
}

/// The literal response (q̈, wheel torques, currents) as one array of 8.
fn literal_response(variant: Variant, plant: &Plant, x: &State, act: &Actuation) -> [f64; 8] {
    let (m, h) = literal_m_h(variant, plant, x);
    // τ = B T = (T_θ, T_ψ, −T_ψ, −T_θ).
    let mut b = Matrix4x2::zeros();
    b[(THETA, 0)] = 1.0;
    b[(PSI, 1)] = 1.0;
    b[(BETA, 1)] = -1.0;
    b[(XI, 0)] = -1.0;
    let (qdd, t, i) = match act {
        Actuation::Torque(t) => {
            let qdd = m.lu().solve(&(b * t - h)).expect("regular");
            (qdd, *t, Vector2::zeros())
        }
        Actuation::Voltage { v, d } => {
            // Motor rates W q̇: printed (ψ̇, θ̇), consistent (ψ̇ − β̇, θ̇ − ξ̇); P swaps the motors.
            let mut w = Matrix2x4::zeros();
            w[(0, PSI)] = 1.0;
            w[(1, THETA)] = 1.0;
            if variant == Variant::Consistent {
                w[(0, BETA)] = -1.0;
                w[(1, XI)] = -1.0;
            }
            let p = Matrix2::new(0.0, 1.0, 1.0, 0.0);
            let mp = &plant.motors;
            let n = mp.n_gear;
            let qd: Vector4<f64> = x.fixed_rows::<4>(4).into_owned();
            // ω = −W q̇ / n, i = (v − k_b ω − d)/R_a, k_m i = J_m ω̇ + B_m ω + n U, T = −P U.
            let omega = -(w * qd) / n;
            let i = (v - omega * mp.k_b - d) / mp.R_a;
            let u0 = (i * mp.k_m - omega * mp.B_m) / n;
            let j = mp.J_m / (n * n);
            let a = m + b * p * w * j;
            let qdd = a.lu().solve(&(-(b * p * u0) - h)).expect("regular");
            let t = -(p * (u0 + w * qdd * j));
            (qdd, t, i)
        }
    };
    [qdd[0], qdd[1], qdd[2], qdd[3], t[0], t[1], i[0], i[1]]
}

fn strategy(mode: Mode) -> &'static str {
    match mode {
        Mode::Torque => "torque",
        Mode::Voltage => "voltage",
    }
}

fn flat(r: &Response) -> [f64; 8] {
    let (q, t, i) = (r.qdd, r.wheel_torque, r.current);
    [q[0], q[1], q[2], q[3], t[0], t[1], i[0], i[1]]
}

/// The seeds of a case: every unit direction of x, then of the inputs of its strategy, with the
/// perturbed point for a step s along it.
fn directions(act: &Actuation) -> Vec<(String, State, ActuationTangent)> {
    let mut out: Vec<_> = (0..8)
        .map(|k| {
            let mut dx = State::zeros();
            dx[k] = 1.0;
            (format!("x[{k}]"), dx, ActuationTangent::default())
        })
        .collect();
    for k in 0..2 {
        let mut e = Vector2::zeros();
        e[k] = 1.0;
        let mut du = ActuationTangent::default();
        match act {
            Actuation::Torque(_) => {
                du.torque = e;
                out.push((format!("torque[{k}]"), State::zeros(), du));
            }
            Actuation::Voltage { .. } => {
                du.v = e;
                out.push((format!("v[{k}]"), State::zeros(), du));
                let du = ActuationTangent {
                    d: e,
                    ..Default::default()
                };
                out.push((format!("d[{k}]"), State::zeros(), du));
            }
        }
    }
    out
}

/// The point (x + s dx, actuation + s du).
fn moved(
    x: &State,
    act: &Actuation,
    dx: &State,
    du: &ActuationTangent,
    s: f64,
) -> (State, Actuation) {
    let act = match act {
        Actuation::Torque(t) => Actuation::Torque(t + du.torque * s),
        Actuation::Voltage { v, d } => Actuation::Voltage {
            v: v + du.v * s,
            d: d + du.d * s,
        },
    };
    (x + dx * s, act)
}

/// Five-point central difference of the literal response along (dx, du), step s.
fn central_difference(
    variant: Variant,
    plant: &Plant,
    x: &State,
    act: &Actuation,
    (dx, du): (&State, &ActuationTangent),
    s: f64,
) -> [f64; 8] {
    let f = |k: f64| {
        let (x, a) = moved(x, act, dx, du, k * s);
        literal_response(variant, plant, &x, &a)
    };
    let (p2, p1, m1, m2) = (f(2.0), f(1.0), f(-1.0), f(-2.0));
    std::array::from_fn(|i| (-p2[i] + 8.0 * p1[i] - 8.0 * m1[i] + m2[i]) / (12.0 * s))
}

#[test]
fn tangents_equal_central_differences_of_the_literal_equations() {
    for variant in VARIANTS {
        for mode in MODES {
            let mut rng = Lcg(0xd0a1 + variant as u64 * 2 + mode as u64);
            let mut worst = (0.0f64, String::new());
            for case in 0..FD_CASES {
                let c = random_case(&mut rng, case, variant, mode);
                let equations = c.plant.robot.equations();
                for (name, dx, du) in directions(&c.act) {
                    let (_, t) = c
                        .plant
                        .respond_tangent(&equations, &c.x, &c.act, &dx, &du)
                        .unwrap();
                    let fd = central_difference(variant, &c.plant, &c.x, &c.act, (&dx, &du), 1e-4);
                    for (k, (exact, fd)) in flat(&t).into_iter().zip(fd).enumerate() {
                        let e = (exact - fd).abs() / fd.abs().max(1.0);
                        if e > worst.0 {
                            worst = (e, format!("output {k} along {name}"));
                        }
                        assert!(
                            e <= FD_TOL,
                            "{variant:?} {}: output {k} (q̈ 0-3, torque 4-5, current 6-7) \
                             along {name}: exact {exact:e}, central difference {fd:e} \
                             (error {e:.2e}) at x = {}, {:?}, {:?}",
                            strategy(mode),
                            c.x,
                            c.act,
                            c.plant
                        );
                    }
                }
            }
            eprintln!(
                "{variant:?} {}: worst error / max(|derivative|, 1) {:.2e} ({})",
                strategy(mode),
                worst.0,
                worst.1
            );
        }
    }
}

#[test]
fn the_value_is_respond_with_bit_for_bit() {
    for variant in VARIANTS {
        for mode in MODES {
            let mut rng = Lcg(0xb175 + variant as u64 * 2 + mode as u64);
            for case in 0..5_000 {
                let c = random_case(&mut rng, case, variant, mode);
                let equations = c.plant.robot.equations();
                let dx = rng.state(1.0, 1.0);
                let du = ActuationTangent {
                    torque: rng.vec2(1.0),
                    v: rng.vec2(1.0),
                    d: rng.vec2(1.0),
                };
                let (value, _) = c
                    .plant
                    .respond_tangent(&equations, &c.x, &c.act, &dx, &du)
                    .unwrap();
                let plain = c.plant.respond_with(&equations, &c.x, &c.act).unwrap();
                let bits = |r: &Response| flat(r).map(f64::to_bits);
                assert_eq!(bits(&value), bits(&plain), "at x = {}, {:?}", c.x, c.act);
            }
        }
    }
}

/// The same error as `respond_with` where the response cannot be computed, and a NaN seed is
/// refused by name.
#[test]
fn errors_are_respond_withs() {
    let c = random_case(&mut Lcg(7), 0, Variant::Printed, Mode::Torque);
    let eq = c.plant.robot.equations();
    let zero = ActuationTangent::default();
    let mut x = c.x;
    x[BETA] = f64::NAN;
    let expected = c.plant.respond_with(&eq, &x, &c.act).unwrap_err();
    let got = c
        .plant
        .respond_tangent(&eq, &x, &c.act, &State::zeros(), &zero);
    assert_eq!(got.unwrap_err(), expected);
    let mut dx = State::zeros();
    dx[THETA] = f64::NAN;
    let got = c.plant.respond_tangent(&eq, &c.x, &c.act, &dx, &zero);
    assert_eq!(
        got.unwrap_err().to_string(),
        "directional derivative is not finite"
    );
}

#[test]
fn the_tangent_is_linear_in_the_seed() {
    for variant in VARIANTS {
        for mode in MODES {
            let mut rng = Lcg(0x11ea + variant as u64 * 2 + mode as u64);
            let mut worst = 0.0f64;
            for case in 0..2_000 {
                let c = random_case(&mut rng, case, variant, mode);
                let eq = c.plant.robot.equations();
                let seed = |rng: &mut Lcg| {
                    let du = ActuationTangent {
                        torque: rng.vec2(1.0),
                        v: rng.vec2(1.0),
                        d: rng.vec2(1.0),
                    };
                    (rng.state(1.0, 1.0), du)
                };
                let ((dx1, du1), (dx2, du2)) = (seed(&mut rng), seed(&mut rng));
                let (a, b) = (rng.next(-3.0, 3.0), rng.next(-3.0, 3.0));
                let du = ActuationTangent {
                    torque: du1.torque * a + du2.torque * b,
                    v: du1.v * a + du2.v * b,
                    d: du1.d * a + du2.d * b,
                };
                let t = |dx: &State, du: &ActuationTangent| {
                    flat(
                        &c.plant
                            .respond_tangent(&eq, &c.x, &c.act, dx, du)
                            .unwrap()
                            .1,
                    )
                };
                let (t1, t2, t12) = (t(&dx1, &du1), t(&dx2, &du2), t(&(dx1 * a + dx2 * b), &du));
                for k in 0..8 {
                    let sum = a * t1[k] + b * t2[k];
                    let scale = (a * t1[k]).abs() + (b * t2[k]).abs();
                    let e = (t12[k] - sum).abs() / scale.max(f64::MIN_POSITIVE);
                    worst = worst.max(e);
                    assert!(
                        e <= 1e-12,
                        "{variant:?} {}: output {k}: {:e} vs {sum:e} at x = {}",
                        strategy(mode),
                        t12[k],
                        c.x
                    );
                }
            }
            eprintln!("{variant:?} {}: worst {worst:.2e}", strategy(mode));
        }
    }
}

/// `jacobian`'s columns are the tangents along the unit seeds, so J (dx, du) is the tangent of ẋ
/// along any seed.
#[test]
fn the_jacobian_applied_to_a_seed_is_its_tangent() {
    for variant in VARIANTS {
        for mode in MODES {
            let mut rng = Lcg(0x7ac0 + variant as u64 * 2 + mode as u64);
            for case in 0..200 {
                let c = random_case(&mut rng, case, variant, mode);
                let eq = c.plant.robot.equations();
                let (jx, ju) = c.plant.jacobian(&eq, &c.x, &c.act).unwrap();
                let dx = rng.state(1.0, 1.0);
                let (du, u) = match c.act {
                    Actuation::Torque(_) => {
                        let t = rng.vec2(1.0);
                        let du = ActuationTangent {
                            torque: t,
                            ..Default::default()
                        };
                        (du, Vector4::new(t[0], t[1], 0.0, 0.0))
                    }
                    Actuation::Voltage { .. } => {
                        let (v, d) = (rng.vec2(1.0), rng.vec2(1.0));
                        let du = ActuationTangent {
                            v,
                            d,
                            ..Default::default()
                        };
                        (du, Vector4::new(v[0], v[1], d[0], d[1]))
                    }
                };
                let (_, t) = c
                    .plant
                    .respond_tangent(&eq, &c.x, &c.act, &dx, &du)
                    .unwrap();
                let expected = Plant::derivative_from(&dx, &t);
                let got = jx * dx + ju * u;
                for k in 0..8 {
                    let scale = (0..8).map(|j| (jx[(k, j)] * dx[j]).abs()).sum::<f64>()
                        + (0..4).map(|j| (ju[(k, j)] * u[j]).abs()).sum::<f64>();
                    assert!(
                        (got[k] - expected[k]).abs() <= 1e-12 * scale.max(1.0),
                        "row {k}: {} vs {}",
                        got[k],
                        expected[k]
                    );
                }
                if let Actuation::Torque(_) = c.act {
                    assert_eq!(
                        ju.fixed_columns::<2>(2),
                        nalgebra::SMatrix::<f64, 8, 2>::zeros()
                    );
                }
            }
        }
    }
}
