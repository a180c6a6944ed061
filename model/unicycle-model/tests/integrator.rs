//! Tests of the Dormand–Prince 5(4) integrator.

mod common;

use common::{assert_serde, Lcg};
use nalgebra::{SVector, Vector1, Vector2};
use unicycle_model::integrator::{Dopri5, DopriConfig, IntegratorError, IntegratorState, Stats};

type Never = std::convert::Infallible;

fn dopri(rtol: f64, atol: f64) -> Dopri5 {
    Dopri5::new(DopriConfig::with_tolerances(rtol, atol))
}

fn decay(_t: f64, y: &Vector1<f64>) -> Result<Vector1<f64>, Never> {
    Ok(-y)
}

fn oscillator(omega: f64) -> impl FnMut(f64, &Vector2<f64>) -> Result<Vector2<f64>, Never> {
    move |_t, y| Ok(Vector2::new(y[1], -omega * omega * y[0]))
}

#[test]
fn lands_exactly_on_t1_for_irregular_steps() {
    let mut integ = dopri(1e-10, 1e-12);
    let mut y = Vector1::new(1.0);
    let mut rng = Lcg(42);
    let mut t = 0.0_f64;
    let mut total = Stats::default();
    let mut calls = 0;
    while t < 3.0 {
        // Steps from 1e-9 to 0.1, spread over eight decades, some of them not representable.
        let dt = 10f64.powf(-9.0 + 8.0 * rng.next(0.0, 1.0)) * (1.0 + 1.0 / 3.0);
        let t1 = t + dt;
        let mut t_max = f64::NEG_INFINITY;
        let mut t_last = f64::NAN;
        let stats = integ
            .integrate(t, t1, &mut y, |s, y| {
                t_max = t_max.max(s);
                t_last = s;
                decay(s, y)
            })
            .unwrap();
        // The last evaluation (FSAL at the end of the last step) is at t1, bit for bit, and no
        // evaluation happened beyond t1.
        assert_eq!(t_last.to_bits(), t1.to_bits());
        assert!(t_max <= t1);
        total += stats;
        t = t1;
        calls += 1;
    }
    let exact = (-t).exp();
    let err = (y[0] - exact).abs();
    println!("{calls} irregular calls to t = {t}: error {err:.3e}, {total:?}");
    assert!(calls > 100);
    assert!(err < 1e-9, "error {err}");
}

#[test]
fn tiny_and_long_intervals() {
    // t1 = the next float after t0: one step of the whole (tiny) interval.
    let mut integ = Dopri5::default();
    let mut y = Vector1::new(1.0);
    let t0 = 1.0_f64;
    let t1 = f64::from_bits(t0.to_bits() + 1);
    let s = integ.integrate(t0, t1, &mut y, decay).unwrap();
    assert_eq!(s.accepted, 1);
    assert!((y[0] - (-(t1 - t0)).exp()).abs() < 1e-15);

    // A long interval after the tiny one: the proposal is not spoiled by the tiny step.
    let mut y = Vector1::new(1.0);
    let s = integ.integrate(t1, t1 + 20.0, &mut y, decay).unwrap();
    assert!((y[0] - (-20.0_f64).exp()).abs() < 1e-10, "{}", y[0]);
    assert!(s.accepted < 400, "{s:?}");
}

#[test]
fn exponential_decay_error_shrinks_with_tolerance() {
    let mut errs = Vec::new();
    for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12] {
        let mut integ = dopri(tol, tol * 1e-2);
        let mut y = Vector1::new(1.0);
        let s = integ.integrate(0.0, 5.0, &mut y, decay).unwrap();
        let err = ((y[0] - (-5.0_f64).exp()) / (-5.0_f64).exp()).abs();
        println!("y' = -y, tol {tol:.0e}: relative error {err:.3e}, {s:?}");
        assert!(err < 50.0 * tol, "tol {tol}: error {err}");
        errs.push(err);
    }
    assert!(errs[1] > 10.0 * errs[3], "{errs:?}");
}

#[test]
fn harmonic_oscillator_error_shrinks_with_tolerance() {
    let omega = 2.0 * std::f64::consts::PI * 1.3;
    let t1 = 2.7;
    let exact = Vector2::new((omega * t1).cos(), -omega * (omega * t1).sin());
    let mut errs = Vec::new();
    for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let mut integ = dopri(tol, tol);
        let mut y = Vector2::new(1.0, 0.0);
        let s = integ.integrate(0.0, t1, &mut y, oscillator(omega)).unwrap();
        let err = (y[0] - exact[0]).abs().max((y[1] - exact[1]).abs() / omega);
        println!("oscillator, tol {tol:.0e}: error {err:.3e}, {s:?}");
        errs.push(err);
    }
    assert!(errs[0] > 10.0 * errs[2], "{errs:?}");
    assert!(errs[1] > 10.0 * errs[3], "{errs:?}");
    assert!(errs[3] < 1e-10, "{errs:?}");
}

/// Arithmetic–geometric mean.
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..60 {
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        a = an;
        b = bn;
    }
    a
}

#[test]
fn nonlinear_pendulum_period() {
    // θ'' = −(g/l) sin θ released from rest at θ0 = 2.5 rad (large amplitude): after one period
    // T = 2π / (ω0 · AGM(1, cos(θ0/2))) it is back at θ0 with zero rate.
    let w2: f64 = 9.81 / 0.7;
    let theta0 = 2.5_f64;
    let period = 2.0 * std::f64::consts::PI / (w2.sqrt() * agm(1.0, (theta0 / 2.0).cos()));
    let mut errs = Vec::new();
    for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let mut integ = dopri(tol, tol);
        let mut y = Vector2::new(theta0, 0.0);
        // Several communication steps per period, as an FMU master would do.
        let n = 37;
        let mut stats = Stats::default();
        for k in 0..n {
            let (a, b) = (
                period * k as f64 / n as f64,
                period * (k + 1) as f64 / n as f64,
            );
            stats += integ
                .integrate(a, b, &mut y, |_t, y: &Vector2<f64>| {
                    Ok::<_, Never>(Vector2::new(y[1], -w2 * y[0].sin()))
                })
                .unwrap();
        }
        let err = (y[0] - theta0).abs().max(y[1].abs() / w2.sqrt());
        println!("pendulum, tol {tol:.0e}: error after one period {err:.3e}, {stats:?}");
        errs.push(err);
    }
    assert!(errs[0] > 10.0 * errs[2], "{errs:?}");
    assert!(errs[1] > 10.0 * errs[3], "{errs:?}");
    assert!(errs[3] < 1e-9, "{errs:?}");
}

#[test]
fn default_tolerances_meet_the_accuracy_target() {
    // Pendulum of the robot's pitch size (L = 0.28 m) from 22.5°, over 0.3 s and over 3 s:
    // the default tolerances must stay well below 1e-7 rad against a tight reference.
    let w2: f64 = 9.81 / 0.28;
    let f = |_t: f64, y: &Vector2<f64>| Ok::<_, Never>(Vector2::new(y[1], -w2 * y[0].sin()));
    for t1 in [0.3, 3.0] {
        let y0 = Vector2::new(22.5_f64.to_radians(), 1.0);
        let mut reference = y0;
        dopri(1e-13, 1e-15)
            .integrate(0.0, t1, &mut reference, f)
            .unwrap();
        let mut y = y0;
        let mut integ = Dopri5::default();
        let mut stats = Stats::default();
        for k in 0..(t1 / 0.01).round() as usize {
            let a = k as f64 * 0.01;
            let b = if (a + 0.01 - t1).abs() < 1e-9 {
                t1
            } else {
                a + 0.01
            };
            stats += integ.integrate(a, b, &mut y, f).unwrap();
        }
        let err = (y[0] - reference[0]).abs();
        println!("default tolerances, pendulum to {t1} s in 10 ms steps: angle error {err:.3e}, {stats:?}");
        assert!(err < 1e-8, "error {err}");
    }
}

#[test]
fn remembers_step_size_between_calls() {
    let mut integ = dopri(1e-9, 1e-12);
    assert_eq!(integ.state, IntegratorState::default());
    let mut y = Vector2::new(1.0, 0.0);
    let first = integ.integrate(0.0, 0.5, &mut y, oscillator(3.0)).unwrap();
    let h = integ.state.h_proposal.expect("a proposal after a call");
    assert!(h > 0.0);
    // Ten short calls of 1 ms each: one step per call (the interval is shorter than the
    // proposal), 6 evaluations per step + 1 initial, and the proposal survives.
    for k in 0..10 {
        let (a, b) = (0.5 + k as f64 * 1e-3, 0.5 + (k + 1) as f64 * 1e-3);
        let s = integ.integrate(a, b, &mut y, oscillator(3.0)).unwrap();
        assert_eq!((s.accepted, s.rejected, s.rhs_evals), (1, 0, 7), "{s:?}");
    }
    assert!(
        integ.state.h_proposal.unwrap() >= h * 0.5,
        "{:?} vs {h}",
        integ.state
    );
    // A fresh integrator spends more evaluations on the same interval (starting step search).
    let mut fresh = dopri(1e-9, 1e-12);
    let mut y2 = Vector2::new(1.0, 0.0);
    let f = fresh.integrate(0.0, 0.5, &mut y2, oscillator(3.0)).unwrap();
    assert_eq!(f, first);
    integ.reset();
    assert_eq!(integ.state, IntegratorState::default());
}

fn pendulum(_t: f64, y: &Vector2<f64>) -> Result<Vector2<f64>, Never> {
    Ok(Vector2::new(y[1], -20.0 * y[0].sin()))
}

#[test]
fn saved_state_reproduces_run_bit_for_bit() {
    assert_serde::<Dopri5>();
    assert_serde::<IntegratorState>();
    assert_serde::<DopriConfig>();
    let mut a = Dopri5::default();
    let mut ya = Vector2::new(0.4, 0.0);
    for k in 0..20 {
        a.integrate(k as f64 * 0.05, (k + 1) as f64 * 0.05, &mut ya, pendulum)
            .unwrap();
    }
    // Save (state + integrator), run on, restore, run again: identical bits. `run` is a function,
    // not a closure: rustc 1.95 miscompiles a closure that mutates a by-value argument passed by
    // pointer when the caller uses the variable again (rust-lang/rust#155241, fixed by #155343):
    // the second call then starts from the state the first one left.
    fn run(mut integ: Dopri5, mut y: Vector2<f64>) -> (Dopri5, Vector2<f64>) {
        for k in 20..40 {
            integ
                .integrate(k as f64 * 0.05, (k + 1) as f64 * 0.05, &mut y, pendulum)
                .unwrap();
        }
        (integ, y)
    }
    let (saved, saved_y) = (a, ya);
    let (i1, y1) = run(saved, saved_y);
    let (i2, y2) = run(saved, saved_y);
    assert_eq!(y1.map(f64::to_bits), y2.map(f64::to_bits));
    assert_eq!(i1, i2);
    // Rebuilding the state from its fields (as a deserializer does) is equally exact.
    let rebuilt = Dopri5 {
        config: saved.config,
        state: IntegratorState {
            h_proposal: saved.state.h_proposal.map(|h| f64::from_bits(h.to_bits())),
            err_old: f64::from_bits(saved.state.err_old.to_bits()),
        },
    };
    let (_, y3) = run(rebuilt, saved_y);
    assert_eq!(y1.map(f64::to_bits), y3.map(f64::to_bits));
}

#[derive(Debug, PartialEq)]
struct Boom(f64);

#[test]
fn rhs_errors_propagate() {
    let mut integ = Dopri5::default();
    let mut y = Vector1::new(1.0);
    let r = integ.integrate(0.0, 1.0, &mut y, |t, y: &Vector1<f64>| {
        if t > 0.5 {
            Err(Boom(t))
        } else {
            Ok(-y)
        }
    });
    match r {
        Err(IntegratorError::Rhs { t, error: Boom(tb) }) => {
            assert_eq!(t, tb);
            assert!(t > 0.5 && t <= 1.0);
        }
        other => panic!("expected an Rhs error, got {other:?}"),
    }
    // y holds an accepted state at some time ≤ 0.5 + one step: still on the solution curve.
    assert!(y[0] < 1.0 && y[0] > (-1.0_f64).exp());
    assert_eq!(
        integ.state.h_proposal, None,
        "no proposal recorded after a failed call"
    );
}

#[test]
fn non_finite_rhs_is_an_error() {
    let mut integ = Dopri5::default();
    let mut y = Vector1::new(1.0);
    let r = integ.integrate(0.0, 1.0, &mut y, |t, y: &Vector1<f64>| {
        Ok::<_, Never>(if t > 0.3 { Vector1::new(f64::NAN) } else { -y })
    });
    assert!(
        matches!(r, Err(IntegratorError::NonFiniteErrorEstimate { .. })),
        "{r:?}"
    );
    assert!(y[0].is_finite());
}

#[test]
fn step_size_underflow_and_step_limit() {
    // y' = y², y(0) = 1 blows up at t = 1.
    let mut integ = Dopri5::default();
    let mut y = Vector1::new(1.0);
    let r = integ.integrate(0.0, 2.0, &mut y, |_t, y: &Vector1<f64>| {
        Ok::<_, Never>(Vector1::new(y[0] * y[0]))
    });
    println!("blow-up: {r:?}, y = {}", y[0]);
    assert!(
        matches!(
            r,
            Err(IntegratorError::StepSizeUnderflow { t, .. }) | Err(IntegratorError::NonFiniteErrorEstimate { t, .. })
                if (t - 1.0).abs() < 1e-3
        ),
        "{r:?}"
    );

    let mut integ = Dopri5::new(DopriConfig {
        max_steps: 5,
        ..DopriConfig::default()
    });
    let mut y = Vector2::new(1.0, 0.0);
    let r = integ.integrate(0.0, 10.0, &mut y, oscillator(10.0));
    assert!(
        matches!(r, Err(IntegratorError::TooManySteps { steps: 5, .. })),
        "{r:?}"
    );
}

#[test]
fn invalid_arguments() {
    let mut integ = Dopri5::default();
    let mut y = Vector1::new(1.0);
    for (a, b) in [
        (1.0, 1.0),
        (1.0, 0.5),
        (f64::NAN, 1.0),
        (0.0, f64::INFINITY),
    ] {
        assert!(matches!(
            integ.integrate(a, b, &mut y, decay),
            Err(IntegratorError::InvalidInterval { .. })
        ));
    }
    let mut bad = Vector1::new(f64::NAN);
    assert_eq!(
        integ.integrate(0.0, 1.0, &mut bad, decay),
        Err(IntegratorError::NonFiniteInitialState)
    );
    let mut bad_cfg = Dopri5::new(DopriConfig {
        rtol: -1.0,
        ..DopriConfig::default()
    });
    assert_eq!(
        bad_cfg.integrate(0.0, 1.0, &mut y, decay),
        Err(IntegratorError::InvalidConfig)
    );
}

#[test]
fn max_step_is_respected() {
    let mut integ = Dopri5::new(DopriConfig {
        h_max: Some(0.01),
        ..DopriConfig::default()
    });
    let mut y = Vector1::new(1.0);
    let mut last_t = 0.0;
    let mut max_gap = 0.0_f64;
    let s = integ
        .integrate(0.0, 1.0, &mut y, |t, y: &Vector1<f64>| {
            if t > last_t {
                max_gap = max_gap.max(t - last_t);
                last_t = t;
            }
            decay(t, y)
        })
        .unwrap();
    assert!(s.accepted >= 100, "{s:?}");
    assert!(max_gap <= 0.01 * 1.0000001, "{max_gap}");
}

#[test]
fn larger_systems() {
    // N = 12: six uncoupled oscillators with different frequencies.
    let f = |_t: f64, y: &SVector<f64, 12>| {
        let mut d = SVector::<f64, 12>::zeros();
        for i in 0..6 {
            let w = 1.0 + i as f64;
            d[2 * i] = y[2 * i + 1];
            d[2 * i + 1] = -w * w * y[2 * i];
        }
        Ok::<_, Never>(d)
    };
    let mut y = SVector::<f64, 12>::zeros();
    for i in 0..6 {
        y[2 * i] = 1.0;
    }
    dopri(1e-11, 1e-13).integrate(0.0, 2.0, &mut y, f).unwrap();
    for i in 0..6 {
        let w = 1.0 + i as f64;
        assert!((y[2 * i] - (2.0 * w).cos()).abs() < 1e-9);
    }
}

#[test]
fn an_event_is_located_on_the_dense_output() {
    // y = (cos t, -sin t): y0 crosses zero at t = pi/2; stop when -y0 > 0, whatever the interval.
    let event = |y: &Vector2<f64>| -y[0];
    for t1 in [2.0, 10.0, 1e6] {
        let mut integ = dopri(1e-8, 1e-10);
        let mut y = Vector2::new(1.0, 0.0);
        let finish = integ
            .integrate_until(0.0, t1, &mut y, &mut None, oscillator(1.0), event)
            .unwrap();
        let t = finish.event.expect("the crossing is found");
        println!(
            "t1 = {t1}: crossing at {t} (pi/2 + {:.3e}), y = {y:?}, {:?}",
            t - std::f64::consts::FRAC_PI_2,
            finish.stats
        );
        assert!((t - std::f64::consts::FRAC_PI_2).abs() < 1e-8);
        assert!(event(&y) > 0.0 && y[0] > -1e-8, "{y:?}");
        assert!(
            (y[1] + 1.0).abs() < 1e-7,
            "the dense output at the crossing: {y:?}"
        );
    }
}

#[test]
fn the_event_time_does_not_depend_on_how_the_interval_is_cut() {
    let f = |_t: f64, y: &Vector2<f64>| -> Result<Vector2<f64>, Never> {
        Ok(Vector2::new(y[1], -y[0].sin()))
    };
    let event = |y: &Vector2<f64>| y[0].abs() - 1.0;
    // The crossing is located to 1e-10 s on each run's own trajectory; the two runs take
    // different steps, so their trajectories differ by the global error, about 1.6e-9 s in the
    // crossing time at rtol = 1e-8: a 1e-9 s agreement needs a tighter tolerance.
    let run = |h: f64| {
        let mut integ = dopri(1e-10, 1e-12);
        let mut y = Vector2::new(0.1, 1.2);
        let mut k = 0u32;
        loop {
            let t0 = f64::from(k) * h;
            let r = integ
                .integrate_until(t0, t0 + h, &mut y, &mut None, f, event)
                .unwrap();
            if let Some(t) = r.event {
                return t;
            }
            k += 1;
        }
    };
    let (fine, coarse) = (run(1e-3), run(1e6));
    println!(
        "h = 1 ms: {fine}; h = 1e6 s: {coarse}; difference {:.3e}",
        coarse - fine
    );
    assert!((fine - coarse).abs() < 1e-9);
}

#[test]
fn fsal_passed_back_saves_one_evaluation_and_changes_nothing() {
    let mut a = dopri(1e-9, 1e-12);
    let mut b = a;
    let (mut ya, mut yb) = (Vector2::new(1.0, 0.0), Vector2::new(1.0, 0.0));
    let mut fsal = None;
    let (mut na, mut nb) = (0, 0);
    for k in 0..50 {
        let (t0, t1) = (f64::from(k) * 0.01, f64::from(k + 1) * 0.01);
        na += a
            .integrate(t0, t1, &mut ya, oscillator(2.0))
            .unwrap()
            .rhs_evals;
        let r = b
            .integrate_until(t0, t1, &mut yb, &mut fsal, oscillator(2.0), |_| -1.0)
            .unwrap();
        assert!(fsal.is_some());
        nb += r.stats.rhs_evals;
        assert_eq!(ya, yb, "bit for bit");
    }
    println!("evaluations without reuse {na}, with {nb}");
    assert_eq!(na - nb, 49);
}

#[test]
fn a_failure_reports_the_last_accepted_state_and_its_time() {
    // The right-hand side turns NaN for t > 0.3: the integration stops at the last accepted
    // state, before 0.3 and after the start, and says when.
    let mut integ = dopri(1e-8, 1e-10);
    let mut y = Vector1::new(1.0);
    let r = integ.integrate_until(
        0.0,
        1e6,
        &mut y,
        &mut None,
        |t, y: &Vector1<f64>| Ok::<_, Never>(if t > 0.3 { Vector1::new(f64::NAN) } else { -y }),
        |_| -1.0,
    );
    let failure = r.unwrap_err();
    println!(
        "stopped at t = {}, y = {}, {:?}",
        failure.t, y[0], failure.error
    );
    assert!(0.0 < failure.t && failure.t <= 0.3, "{}", failure.t);
    assert!(
        (y[0] - (-failure.t).exp()).abs() < 1e-7,
        "y is the state at failure.t"
    );
    assert!(matches!(
        failure.error,
        IntegratorError::NonFiniteErrorEstimate { .. }
    ));
}
