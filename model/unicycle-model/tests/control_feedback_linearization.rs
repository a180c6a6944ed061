//! Tests of the feedback-linearization controller (docs/spec/controllers.md).

mod common;

use common::tilted_moving_state;
use nalgebra::Vector2;
use unicycle_model::control::feedback_linearization::{torque, FlError, FlGains};
use unicycle_model::integrator::{Dopri5, DopriConfig, Stats};
use unicycle_model::params::RobotParams;
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{DynamicsError, Robot, Variant, BETA, THETA, XI};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];

fn robot(variant: Variant) -> Robot {
    Robot::new(variant, RobotParams::default())
}

#[test]
fn the_law_imposes_the_linear_output_dynamics() {
    let gains = FlGains::default();
    let reference = [0.05, -0.1];
    for variant in VARIANTS {
        let r = robot(variant);
        let x = tilted_moving_state();
        let t = torque(&r.equations(), &x, reference, &gains, None).unwrap();
        let q = x.fixed_rows::<4>(0).into_owned();
        let qd = x.fixed_rows::<4>(4).into_owned();
        let qdd = r.equations().accelerations(&q, &qd, &t).unwrap();
        for (i, k) in [BETA, XI].into_iter().enumerate() {
            let v = gains.kd[i] * (0.0 - x[4 + k]) + gains.kp[i] * (reference[i] - x[k]);
            assert!(
                (qdd[k] - v).abs() < 1e-9 * (1.0 + v.abs()),
                "{variant:?} row {k}: {} vs {v}",
                qdd[k]
            );
        }
        println!("{variant:?}: T = {t:?}");
    }
}

#[test]
fn torque_limit_clamps_each_torque() {
    let r = robot(Variant::Printed);
    let x = tilted_moving_state();
    let free = torque(&r.equations(), &x, [0.0, 0.0], &FlGains::default(), None).unwrap();
    let limit = 0.5 * free.amax();
    let t = torque(
        &r.equations(),
        &x,
        [0.0, 0.0],
        &FlGains::default(),
        Some(limit),
    )
    .unwrap();
    for i in 0..2 {
        assert_eq!(t[i], free[i].clamp(-limit, limit));
    }
    let same = torque(
        &r.equations(),
        &x,
        [0.0, 0.0],
        &FlGains::default(),
        Some(f64::INFINITY),
    )
    .unwrap();
    assert_eq!(same, free);
    assert_eq!(
        torque(
            &r.equations(),
            &x,
            [0.0, 0.0],
            &FlGains::default(),
            Some(-1.0)
        ),
        Err(FlError::InvalidLimit)
    );
}

#[test]
fn bad_inputs_are_errors() {
    let r = robot(Variant::Printed);
    let mut x = tilted_moving_state();
    let g = FlGains::default();
    assert_eq!(
        torque(&r.equations(), &x, [f64::NAN, 0.0], &g, None),
        Err(FlError::NonFinite("reference"))
    );
    let bad_gains = FlGains {
        kp: [f64::INFINITY, 1.0],
        ..g
    };
    assert_eq!(
        torque(&r.equations(), &x, [0.0; 2], &bad_gains, None),
        Err(FlError::NonFinite("gains"))
    );
    x[4 + XI] = f64::NAN;
    assert_eq!(
        torque(&r.equations(), &x, [0.0; 2], &g, None),
        Err(FlError::NonFinite("state"))
    );

    // A massless robot has a zero mass matrix.
    let massless = RobotParams {
        M: 0.0,
        m: 0.0,
        m_s: 0.0,
        I_Bz: 0.0,
        I_Bx: 0.0,
        I_wx: 0.0,
        I_wz: 0.0,
        I_Sx: 0.0,
        I_Sz: 0.0,
        ..RobotParams::default()
    };
    for variant in VARIANTS {
        let r = Robot::new(variant, massless);
        assert_eq!(
            torque(&r.equations(), &tilted_moving_state(), [0.0; 2], &g, None),
            Err(FlError::Singular),
            "{variant:?}"
        );
    }
}

#[derive(Debug)]
#[allow(dead_code)] // the fields are read through Debug in failure messages
enum LoopError {
    Control(FlError),
    Plant(DynamicsError),
}

/// Experiment 5-1: the torque-controlled plant with the controller evaluated continuously
/// follows β(t) = β0 (1 + 9t) e^(−9t), ξ(t) = ξ0 (1 + 8t) e^(−8t).
#[test]
fn closed_loop_matches_the_analytic_response() {
    let gains = FlGains::default();
    let s0 = 22.5_f64.to_radians();
    for variant in VARIANTS {
        let plant = Plant {
            robot: robot(variant),
            ..Plant::default()
        };
        let mut x = State::zeros();
        x[BETA] = s0;
        x[XI] = s0;
        let mut integ = Dopri5::new(DopriConfig::with_tolerances(1e-11, 1e-12));
        let mut stats = Stats::default();
        let (mut err_beta, mut err_xi, mut t_max, mut theta_range) =
            (0.0_f64, 0.0_f64, 0.0_f64, (0.0_f64, 0.0_f64));
        let dt = 0.01;
        for k in 0..300 {
            let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
            stats += integ
                .integrate(t0, t1, &mut x, |_t, x: &State| {
                    let t = torque(&plant.robot.equations(), x, [0.0, 0.0], &gains, None)
                        .map_err(LoopError::Control)?;
                    plant
                        .derivative(x, &Actuation::Torque(t))
                        .map_err(LoopError::Plant)
                })
                .unwrap_or_else(|e| panic!("{variant:?} at t = {t0}: {e:?}"));
            let beta = s0 * (1.0 + 9.0 * t1) * (-9.0 * t1).exp();
            let xi = s0 * (1.0 + 8.0 * t1) * (-8.0 * t1).exp();
            err_beta = err_beta.max((x[BETA] - beta).abs());
            err_xi = err_xi.max((x[XI] - xi).abs());
            let t = torque(&plant.robot.equations(), &x, [0.0, 0.0], &gains, None).unwrap();
            t_max = t_max.max(t.amax());
            theta_range = (theta_range.0.min(x[THETA]), theta_range.1.max(x[THETA]));
        }
        println!(
            "{variant:?}: max |β − β_exact| = {err_beta:.2e}, max |ξ − ξ_exact| = {err_xi:.2e} rad over 3 s; \
             max |T| = {t_max:.2} N m, θ in [{:.3}, {:.3}] rad; {stats:?}",
            theta_range.0, theta_range.1
        );
        assert!(
            err_beta < 1e-6 && err_xi < 1e-6,
            "{variant:?}: {err_beta:e}, {err_xi:e}"
        );
    }
}

#[test]
fn default_gains_are_the_papers() {
    let g = FlGains::default();
    assert_eq!(g.kp, [81.0, 64.0]);
    assert_eq!(g.kd, [18.0, 16.0]);
    let _ = Vector2::new(0.0, 0.0);
}
