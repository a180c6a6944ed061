//! Tests of the indirect adaptive fuzzy controller (docs/spec/controllers.md).

mod common;

use common::assert_serde;
use nalgebra::{Matrix2, SVector, Vector2};
use unicycle_model::control::adaptive_fuzzy::{
    nominal_gains, AdaptiveFuzzy, AdaptiveLoop, AdaptiveLoopState, AfError, LoopConfig,
};
use unicycle_model::control::fuzzy::FuzzyLayout;
use unicycle_model::control::lyapunov;
use unicycle_model::integrator::{Dopri5, DopriConfig};
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{Robot, Variant, BETA, THETA, XI};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];

/// The sign convention of V = F + G z̈ against the plant in voltage mode: raising v_i must
/// raise s̈_i (loop 0: v_1 → β̈, loop 1: v_2 → ξ̈), the direction in which the nominal g_i > 0.
#[test]
fn voltage_raises_the_acceleration_of_its_own_angle() {
    let motors = MotorParams::default();
    for variant in VARIANTS {
        let plant = Plant {
            robot: Robot::new(variant, RobotParams::default()),
            motors,
        };
        let g = nominal_gains(&plant.robot, &motors);
        assert!(g[0] > 0.0 && g[1] > 0.0, "{g:?}");
        let mut tilted = State::zeros();
        tilted[BETA] = 11_f64.to_radians();
        tilted[XI] = 11_f64.to_radians();
        tilted[THETA] = 0.3;
        tilted[4 + THETA] = 1.0;
        tilted[4 + BETA] = -0.5;
        for (name, x) in [("upright", State::zeros()), ("tilted", tilted)] {
            let acc = |v: [f64; 2]| {
                plant
                    .respond(
                        &x,
                        &Actuation::Voltage {
                            v: Vector2::new(v[0], v[1]),
                            d: Vector2::zeros(),
                        },
                    )
                    .unwrap()
                    .qdd
            };
            let a0 = acc([0.0, 0.0]);
            let a1 = acc([1.0, 0.0]) - a0;
            let a2 = acc([0.0, 1.0]) - a0;
            println!(
                "{variant:?} {name}: per volt, v_1: Δβ̈ = {:+.4}, Δξ̈ = {:+.4}; v_2: Δβ̈ = {:+.4}, Δξ̈ = {:+.4}; \
                 nominal 1/g = ({:.4}, {:.4})",
                a1[BETA],
                a1[XI],
                a2[BETA],
                a2[XI],
                1.0 / g[0],
                1.0 / g[1]
            );
            assert!(a1[BETA] > 0.0, "{variant:?} {name}: v_1 lowers β̈");
            assert!(a2[XI] > 0.0, "{variant:?} {name}: v_2 lowers ξ̈");
            // The cross-couplings are small against the direct effect.
            assert!(a1[XI].abs() < 0.05 * a1[BETA] && a2[BETA].abs() < 0.05 * a2[XI]);
        }
    }
}

#[test]
fn nominal_gains_use_the_upright_mass_matrix() {
    let motors = MotorParams::default();
    for variant in VARIANTS {
        let robot = Robot::new(variant, RobotParams::default());
        let m = robot.mass_matrix(&nalgebra::Vector4::zeros());
        let k = motors.R_a / motors.k_m * motors.n_gear;
        let g = nominal_gains(&robot, &motors);
        assert!((g[0] - k * m[(BETA, BETA)]).abs() < 1e-12 * g[0]);
        assert!((g[1] - k * m[(XI, XI)]).abs() < 1e-12 * g[1]);
        println!("{variant:?}: g = {g:?} V/(rad/s²)");
    }
}

/// The synthetic plant s̈ = (v − F(s, ṡ)) / g.
fn synthetic_f(s: f64, s_dot: f64) -> f64 {
    3.0 * s.sin() + 0.5 * s_dot
}

fn synthetic_config(gamma: f64, g: f64) -> LoopConfig {
    LoopConfig {
        kp: 25.0,
        kd: 10.0,
        gamma,
        // A small q22 makes S b nearly parallel to (k_d, 1): with a large γ the adaptation pulls
        // the error onto e s12 + ė s22 = 0, along which e decays at the rate s12/s22 (8 /s here).
        q: [[2000.0, 0.0], [0.0, 20.0]],
        g,
        inputs: Default::default(),
        layout: FuzzyLayout::even([5, 5], [1.0, 3.0]),
        f_hat_init: 0.0,
        projection_bound: None,
        freeze_when_saturated: false,
    }
}

struct Run {
    /// Mean |e| over the last second of each reference segment.
    tail_error: Vec<f64>,
    /// |F̂ − F| at the end of each segment.
    f_error: Vec<f64>,
}

/// Sampled closed loop, as an FMU runs it: every dt the controller reads (s, ṡ), outputs v,
/// the plant integrates over dt with v held, and the loop adapts over the same dt with its
/// inputs held.
fn run_synthetic(gamma: f64) -> Run {
    let g = 2.0;
    let mut lp = AdaptiveLoop::new(synthetic_config(gamma, g)).unwrap();
    let mut basis = vec![0.0; lp.rules()];
    let mut y = Vector2::new(0.0, 0.0);
    let mut integ = Dopri5::new(DopriConfig::with_tolerances(1e-10, 1e-12));
    let dt = 1e-3;
    let segment = 4.0;
    let refs = [0.5, -0.3, 0.8, 0.2, 0.6];
    let steps = (segment / dt) as usize;
    let mut run = Run {
        tail_error: vec![],
        f_error: vec![],
    };
    let mut k = 0usize;
    for &s_ref in &refs {
        let mut tail = 0.0;
        let mut n_tail = 0;
        for i in 0..steps {
            let t0 = k as f64 * dt;
            let (s, s_dot) = (y[0], y[1]);
            let out = lp.control(s, s_dot, s_ref, &mut basis).unwrap();
            let v = out.v_unsat;
            integ
                .integrate(t0, t0 + dt, &mut y, |_t, y: &Vector2<f64>| {
                    Ok::<_, std::convert::Infallible>(Vector2::new(
                        y[1],
                        (v - synthetic_f(y[0], y[1])) / g,
                    ))
                })
                .unwrap();
            lp.adapt(s, s_dot, s_ref, dt).unwrap();
            if (i as f64) * dt >= segment - 1.0 {
                tail += (s_ref - y[0]).abs();
                n_tail += 1;
            }
            k += 1;
        }
        let out = lp.control(y[0], y[1], s_ref, &mut basis).unwrap();
        run.tail_error.push(tail / n_tail as f64);
        run.f_error
            .push((out.f_hat - synthetic_f(y[0], y[1])).abs());
    }
    run
}

/// Adaptation gain of the synthetic tracking test.
const GAMMA: f64 = 200.0;

#[test]
fn adaptation_removes_the_tracking_error_of_an_unknown_nonlinearity() {
    let fixed = run_synthetic(0.0);
    let adaptive = run_synthetic(GAMMA);
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.2e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "γ = 0:  tail |e| per segment [{}], |F̂ − F| [{}]",
        fmt(&fixed.tail_error),
        fmt(&fixed.f_error)
    );
    println!(
        "γ = {GAMMA}: tail |e| per segment [{}], |F̂ − F| [{}]",
        fmt(&adaptive.tail_error),
        fmt(&adaptive.f_error)
    );
    let last = fixed.tail_error.len() - 1;
    // Without adaptation the steady error is F/(g k_p) ≈ 3 sin(0.6)/50 ≈ 0.034.
    assert!(fixed.tail_error[last] > 0.02);
    assert!(
        adaptive.tail_error[last] < 0.02 * fixed.tail_error[last],
        "adaptive {:e} vs fixed {:e}",
        adaptive.tail_error[last],
        fixed.tail_error[last]
    );
    // F̂ approaches F along the trajectory (at the end of every segment after the first).
    for i in 1..adaptive.f_error.len() {
        assert!(adaptive.f_error[i] < 0.05 * fixed.f_error[i], "segment {i}");
    }
}

/// With F exactly representable (F = θ*ᵀξ(x)), V = EᵀSE + |f̂ − θ*|²/(2γ) obeys
/// V̇ = −EᵀQE along the continuous closed loop: V never increases and V(t) + ∫EᵀQE = V(0).
#[test]
fn lyapunov_function_does_not_increase() {
    const R: usize = 9; // 3 × 3 rules
    const N: usize = 2 + R + 1; // s, ṡ, f̂, ∫EᵀQE
    let g = 1.5;
    let gamma = 50.0;
    let mut cfg = synthetic_config(gamma, g);
    cfg.layout = FuzzyLayout::even([3, 3], [0.5, 2.0]);
    cfg.q = [[40.0, 2.0], [2.0, 8.0]];
    let lp = AdaptiveLoop::new(cfg).unwrap();
    let s_mat = *lp.s_matrix();
    let q = Matrix2::new(cfg.q[0][0], cfg.q[0][1], cfg.q[1][0], cfg.q[1][1]);
    let theta_star: Vec<f64> = (0..R).map(|l| 2.0 * (l as f64 * 1.7).sin() + 1.0).collect();
    let s_ref = 0.3;
    let e_of = |y: &SVector<f64, N>| Vector2::new(s_ref - y[0], -y[1]);
    let lyap = |y: &SVector<f64, N>| {
        let e = e_of(y);
        let phi2: f64 = (0..R).map(|l| (y[2 + l] - theta_star[l]).powi(2)).sum();
        (e.transpose() * s_mat * e)[0] + phi2 / (2.0 * gamma)
    };

    let mut work = lp.clone();
    let mut basis = [0.0; R];
    let mut rhs = |_t: f64, y: &SVector<f64, N>| -> Result<SVector<f64, N>, AfError> {
        work.set_f_hat(&y.as_slice()[2..2 + R])?;
        let (s, s_dot) = (y[0], y[1]);
        let out = work.control(s, s_dot, s_ref, &mut basis)?;
        let f_true: f64 = theta_star.iter().zip(&basis).map(|(a, b)| a * b).sum();
        let factor = work.adaptation_factor(s, s_dot, s_ref);
        let mut d = SVector::<f64, N>::zeros();
        d[0] = s_dot;
        d[1] = (out.v_unsat - f_true) / g;
        for l in 0..R {
            d[2 + l] = factor * basis[l];
        }
        let e = e_of(y);
        d[N - 1] = (e.transpose() * q * e)[0];
        Ok(d)
    };

    let mut y = SVector::<f64, N>::zeros();
    y[0] = -0.2;
    y[1] = 0.5;
    let v0 = lyap(&y);
    let mut integ = Dopri5::new(DopriConfig::with_tolerances(1e-12, 1e-14));
    let mut v_prev = v0;
    let mut max_rise = 0.0_f64;
    let mut max_balance = 0.0_f64;
    for k in 0..2000 {
        let (a, b) = (k as f64 * 5e-3, (k + 1) as f64 * 5e-3);
        integ.integrate(a, b, &mut y, &mut rhs).unwrap();
        let v = lyap(&y);
        max_rise = max_rise.max(v - v_prev);
        max_balance = max_balance.max((v + y[N - 1] - v0).abs());
        v_prev = v;
    }
    println!(
        "V(0) = {v0:.6}, V(10 s) = {v_prev:.3e}; largest rise between samples {max_rise:.2e}, \
         largest |V + ∫EᵀQE − V(0)| = {max_balance:.2e}; final e = {:.2e}",
        s_ref - y[0]
    );
    assert!(max_rise <= 1e-10 * v0, "V rose by {max_rise:e}");
    assert!(
        max_balance < 1e-8 * v0,
        "energy balance off by {max_balance:e}"
    );
    assert!(v_prev < 0.5 * v0);
}

#[test]
fn adapt_is_the_exact_integral_with_held_inputs() {
    let mut lp = AdaptiveLoop::new(LoopConfig::paper(1000.0, 3.0)).unwrap();
    let (s, s_dot, s_ref) = (0.1, -0.4, 0.0);
    let mut basis = vec![0.0; lp.rules()];
    lp.control(s, s_dot, s_ref, &mut basis).unwrap();
    let s_mat =
        lyapunov::solve_companion(400.0, 40.0, &Matrix2::new(2000.0, 10.0, 10.0, 398.0)).unwrap();
    assert_eq!(*lp.s_matrix(), s_mat);
    let (e, e_dot) = (s_ref - s, -s_dot);
    let factor = 2.0 * 1000.0 * (e * s_mat[(0, 1)] + e_dot * s_mat[(1, 1)]) / 3.0;
    assert!((lp.adaptation_factor(s, s_dot, s_ref) - factor).abs() < 1e-12 * factor.abs());
    let dt = 1e-3;
    lp.adapt(s, s_dot, s_ref, dt).unwrap();
    for (f, b) in lp.f_hat().iter().zip(&basis) {
        assert!((f - dt * factor * b).abs() < 1e-15 * (1.0 + f.abs()));
    }
    // v = F̂ + g (k_d ė + k_p e).
    let out = lp.control(s, s_dot, s_ref, &mut basis).unwrap();
    let f_hat: f64 = lp.f_hat().iter().zip(&basis).map(|(a, b)| a * b).sum();
    assert!((out.f_hat - f_hat).abs() < 1e-15);
    assert!((out.v_unsat - (f_hat + 3.0 * (40.0 * e_dot + 400.0 * e))).abs() < 1e-12);
    // dt = 0 changes nothing; negative dt and NaN inputs are errors.
    let before = lp.f_hat().to_vec();
    lp.adapt(s, s_dot, s_ref, 0.0).unwrap();
    assert_eq!(lp.f_hat(), &before[..]);
    assert_eq!(
        lp.adapt(s, s_dot, s_ref, -1.0),
        Err(AfError::NonFinite("dt"))
    );
    assert_eq!(
        lp.adapt(f64::NAN, s_dot, s_ref, dt),
        Err(AfError::NonFinite("s"))
    );
    lp.reset();
    assert!(lp.f_hat().iter().all(|v| *v == 0.0));
}

#[test]
fn robust_modifications() {
    // Projection keeps every f̂_l within the bound.
    let mut cfg = LoopConfig::paper(1000.0, 2.0);
    cfg.projection_bound = Some(0.5);
    let mut lp = AdaptiveLoop::new(cfg).unwrap();
    for _ in 0..1000 {
        lp.adapt(-0.2, 0.0, 0.0, 1e-2).unwrap();
    }
    assert!(lp.f_hat().iter().all(|v| v.abs() <= 0.5));
    assert!(lp.f_hat().contains(&0.5), "{:?}", lp.f_hat());

    // Freezing: no adaptation while saturated.
    let mut cfg = LoopConfig::paper(1000.0, 2.0);
    cfg.freeze_when_saturated = true;
    let mut af = AdaptiveFuzzy::new([cfg, cfg], 1.0).unwrap();
    let out = af.output([0.2, 0.0], [0.0, 0.0], [0.0, 0.0]).unwrap();
    assert_eq!(out.saturated, [true, false]);
    assert_eq!(out.v_sat[0], -1.0);
    assert!(out.v_unsat[0] < -1.0);
    af.adapt([0.2, 0.0], [0.0, 0.0], [0.0, 0.0], 1e-3).unwrap();
    assert!(
        af.loops[0].f_hat().iter().all(|v| *v == 0.0),
        "loop 0 adapted while saturated"
    );
    // Below the limit it adapts.
    af.adapt([1e-5, 0.0], [0.0, 0.0], [0.0, 0.0], 1e-3).unwrap();
    assert!(af.loops[0].f_hat().iter().any(|v| *v != 0.0));
    // Off by default.
    let d = LoopConfig::paper(1.0, 1.0);
    assert_eq!(d.projection_bound, None);
    assert!(!d.freeze_when_saturated);
}

#[test]
fn two_loop_output_saturates_at_v_max() {
    let motors = MotorParams::default();
    for variant in VARIANTS {
        let robot = Robot::new(variant, RobotParams::default());
        let mut af = AdaptiveFuzzy::paper(&robot, &motors);
        assert_eq!(af.v_max, 50.0);
        assert_eq!(af.loops[0].config().gamma, 1000.0);
        assert_eq!(af.loops[1].config().gamma, 20.0);
        let g = nominal_gains(&robot, &motors);
        let s0 = 11_f64.to_radians();
        let out = af.output([s0, s0], [0.0, 0.0], [0.0, 0.0]).unwrap();
        for (i, g) in g.iter().enumerate() {
            assert!((out.v_unsat[i] - g * 400.0 * (-s0)).abs() < 1e-9);
            assert_eq!(out.f_hat[i], 0.0);
            assert_eq!(out.saturated[i], out.v_unsat[i].abs() > 50.0);
            assert_eq!(out.v_sat[i], out.v_unsat[i].clamp(-50.0, 50.0));
        }
        println!(
            "{variant:?}: at 11° the unsaturated voltages are {:?} V",
            out.v_unsat
        );
    }
}

#[test]
fn state_round_trips() {
    assert_serde::<AdaptiveLoop>();
    assert_serde::<AdaptiveFuzzy>();
    assert_serde::<LoopConfig>();
    let mut lp = AdaptiveLoop::new(LoopConfig::paper(1000.0, 2.0)).unwrap();
    lp.adapt(0.1, 0.2, 0.0, 1e-2).unwrap();
    let state: AdaptiveLoopState = lp.clone().into();
    let back = AdaptiveLoop::try_from(state.clone()).unwrap();
    assert_eq!(back, lp);
    assert_eq!(
        back.f_hat().iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        lp.f_hat().iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    // A state with the wrong number of parameters is rejected.
    let mut bad = state;
    bad.f_hat.pop();
    let rules = lp.rules();
    let err = AdaptiveLoop::try_from(bad).unwrap_err();
    assert!(matches!(err, AfError::WrongLength(_)), "{err:?}");
    assert_eq!(
        err.to_string(),
        format!(
            "f_hat has {} entries, the fuzzy system has {rules} rules",
            rules - 1
        )
    );
    // Invalid configurations are rejected.
    let mut cfg = LoopConfig::paper(1.0, 1.0);
    cfg.kd = 0.0;
    assert!(matches!(AdaptiveLoop::new(cfg), Err(AfError::Lyapunov(_))));
    cfg = LoopConfig::paper(1.0, -1.0);
    assert!(matches!(
        AdaptiveLoop::new(cfg),
        Err(AfError::InvalidConfig(_))
    ));
}

#[test]
fn error_inputs_evaluate_the_fuzzy_system_at_the_tracking_error() {
    use unicycle_model::control::adaptive_fuzzy::FuzzyInputs;
    let angle = LoopConfig::paper(100.0, 2.0);
    let error = LoopConfig {
        inputs: FuzzyInputs::ErrorRate,
        ..angle
    };
    let mut a = AdaptiveLoop::new(angle).unwrap();
    let mut e = AdaptiveLoop::new(error).unwrap();
    // Consequents without symmetry, so that the point of evaluation shows in F̂.
    let f: Vec<f64> = (0..a.rules()).map(|l| (0.37 * l as f64).sin()).collect();
    a.set_f_hat(&f).unwrap();
    e.set_f_hat(&f).unwrap();
    let (s, s_dot, s_ref) = (0.05, 0.3, 0.2);
    let at_error = e.evaluate(s, s_dot, s_ref).unwrap().f_hat;
    assert_eq!(at_error, a.evaluate(s_ref - s, -s_dot, 0.0).unwrap().f_hat);
    assert!((at_error - a.evaluate(s, s_dot, s_ref).unwrap().f_hat).abs() > 1e-3);
    assert_eq!(e.fuzzy_input(s, s_dot, s_ref), [s_ref - s, -s_dot]);
}

/// Each loop keeps the basis of the last fuzzy input it evaluated (the law, the adaptation and
/// the rates of one co-simulation step read it at the same inputs). Kept or computed afresh, the
/// outputs, the rates and f̂ are the same bits, over an interleaving of calls at repeated, new
/// and signed-zero inputs, with the projection and the saturation gate on.
#[test]
fn the_kept_basis_gives_the_bits_of_a_basis_computed_afresh() {
    let plant = Plant::default();
    let paper = AdaptiveFuzzy::paper(&plant.robot, &plant.motors);
    let mut configs = [*paper.loops[0].config(), *paper.loops[1].config()];
    configs[0].freeze_when_saturated = true;
    configs[1].projection_bound = Some(0.05);
    let mut kept = AdaptiveFuzzy::new(configs, 20.0).unwrap();
    // A twin with nothing kept: the same configuration and f̂, built anew before each call.
    let fresh = |af: &AdaptiveFuzzy| {
        let mut twin = AdaptiveFuzzy::new(configs, 20.0).unwrap();
        for (t, l) in twin.loops.iter_mut().zip(&af.loops) {
            t.set_f_hat(l.f_hat()).unwrap();
        }
        twin
    };
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let mut seed = 0x2026_u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut inputs: Vec<([f64; 2], [f64; 2])> = vec![
        ([0.0, 0.0], [0.0, 0.0]),
        ([-0.0, 0.0], [0.0, -0.0]),
        ([-0.0, 0.0], [0.0, -0.0]),
    ];
    for _ in 0..40 {
        let x = ([0.6 * next(), 0.6 * next()], [6.0 * next(), 6.0 * next()]);
        inputs.extend([x, x]); // a step's inputs, then the same inputs again
    }
    let (mut r, mut q) = (vec![0.0; 25], vec![0.0; 25]);
    let (mut r_twin, mut q_twin) = (r.clone(), q.clone());
    for (k, &(s, s_dot)) in inputs.iter().enumerate() {
        let refs = [0.0, 0.01];
        let mut twin = fresh(&kept);
        match k % 3 {
            0 => {
                let (a, b) = (kept.output(s, s_dot, refs), twin.output(s, s_dot, refs));
                let (a, b) = (a.unwrap(), b.unwrap());
                assert_eq!(
                    bits(&a.v_unsat),
                    bits(&b.v_unsat),
                    "output at {s:?} {s_dot:?}"
                );
                assert_eq!(bits(&a.f_hat), bits(&b.f_hat), "F̂ at {s:?} {s_dot:?}");
                assert_eq!(a.saturated, b.saturated);
            }
            1 => {
                kept.adapt(s, s_dot, refs, 1e-3).unwrap();
                twin.adapt(s, s_dot, refs, 1e-3).unwrap();
            }
            _ => {
                kept.adaptation_rates(s, s_dot, refs, [&mut r, &mut q])
                    .unwrap();
                twin.adaptation_rates(s, s_dot, refs, [&mut r_twin, &mut q_twin])
                    .unwrap();
                assert_eq!((bits(&r), bits(&q)), (bits(&r_twin), bits(&q_twin)));
            }
        }
        for (a, b) in kept.loops.iter().zip(&twin.loops) {
            assert_eq!(bits(a.f_hat()), bits(b.f_hat()), "f̂ after call {k}");
        }
    }
    assert!(kept
        .loops
        .iter()
        .all(|l| l.f_hat().iter().any(|v| *v != 0.0)));
}
