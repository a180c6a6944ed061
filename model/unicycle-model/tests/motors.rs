//! The DC motors of the voltage strategy (docs/spec/motors.md), solved together with
//! the mechanics.

mod common;

use common::Lcg;
use nalgebra::{Matrix2x4, SVector, Vector2, Vector4};
use unicycle_model::consistent;
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{Robot, Variant};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];

fn plant(variant: Variant) -> Plant {
    Plant {
        robot: Robot::new(variant, RobotParams::default()),
        motors: MotorParams::default(),
    }
}

/// The plant of `variant`, its motors, their gear ratio and the motor-rate map.
fn motorized(variant: Variant) -> (Plant, MotorParams, f64, Matrix2x4<f64>) {
    let pl = plant(variant);
    let mp = pl.motors;
    (pl, mp, mp.n_gear, rate_map(variant))
}

fn split(x: &State) -> (Vector4<f64>, Vector4<f64>) {
    (x.fixed_rows::<4>(0).into(), x.fixed_rows::<4>(4).into())
}

/// The motor rates (motor 1, motor 2) written out per variant, independently of the crate.
fn rate_map(variant: Variant) -> Matrix2x4<f64> {
    match variant {
        // (ψ̇, θ̇)
        Variant::Printed => Matrix2x4::new(0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        // (ψ̇ − β̇, θ̇ − ξ̇)
        Variant::Consistent => Matrix2x4::new(0.0, 1.0, -1.0, 0.0, 1.0, 0.0, 0.0, -1.0),
    }
}

/// `count` random cases per variant, the same sequence for each: a state (angles within ±1 rad,
/// rates within ±`rate`), an input (voltages or torques) within ±`input` and disturbance
/// voltages within ±10 V.
fn random_cases(
    seed: u64,
    count: usize,
    rate: f64,
    input: f64,
) -> impl Iterator<Item = (Variant, State, Vector2<f64>, Vector2<f64>)> {
    VARIANTS.into_iter().flat_map(move |variant| {
        let mut rng = Lcg(seed);
        (0..count).map(move |_| {
            let x = rng.state(1.0, rate);
            let u = rng.vec2(input);
            (variant, x, u, rng.vec2(10.0))
        })
    })
}

const ZERO_V: Actuation = Actuation::Voltage {
    v: Vector2::new(0.0, 0.0),
    d: Vector2::new(0.0, 0.0),
};

/// Each motor equation k_m i_k = J_m ω̇_k + B_m ω_k + n U_k, U = (−T_ψ, −T_θ), the current law and
/// the mechanics M q̈ + h = B T hold for what `respond` returns, at random states and voltages.
#[test]
fn motor_and_mechanical_equations_hold_together() {
    for (variant, x, v, d) in random_cases(31, 300, 4.0, 50.0) {
        let (pl, mp, n, w) = motorized(variant);
        let r = pl.respond(&x, &Actuation::Voltage { v, d }).unwrap();
        let (q, qd) = split(&x);
        let omega = -(w * qd) / n;
        let omega_dot = -(w * r.qdd) / n;
        assert_eq!(pl.motor_speeds(&x), omega);
        let u = Vector2::new(-r.wheel_torque[1], -r.wheel_torque[0]);
        for k in 0..2 {
            let i = (v[k] - mp.k_b * omega[k] - d[k]) / mp.R_a;
            assert!((r.current[k] - i).abs() < 1e-12, "current {k}");
            let lhs = mp.k_m * r.current[k];
            let rhs = mp.J_m * omega_dot[k] + mp.B_m * omega[k] + n * u[k];
            assert!(
                (lhs - rhs).abs() < 1e-10,
                "{variant:?} motor {k}: {lhs} vs {rhs}"
            );
        }
        let rb = pl.robot;
        let res =
            rb.mass_matrix(&q) * r.qdd + rb.bias(&q, &qd) - rb.torque_matrix() * r.wheel_torque;
        assert!(res.amax() < 1e-9, "{variant:?} residual {res}");
    }
}

/// At rest (ω = 0) the current is v / R_a and the torque is k_m i / n, less what it takes to
/// accelerate the rotors.
#[test]
fn stalled_motors() {
    for variant in VARIANTS {
        let (pl, _, n, w) = motorized(variant);
        for x in [
            State::zeros(),
            State::from_column_slice(&[0.4, -0.3, 0.1, -0.05, 0.0, 0.0, 0.0, 0.0]),
        ] {
            let v = Vector2::new(1.0, 2.0);
            let r = pl
                .respond(
                    &x,
                    &Actuation::Voltage {
                        v,
                        d: Vector2::zeros(),
                    },
                )
                .unwrap();
            assert!((r.current[0] - 1.0 / 1.6).abs() < 1e-15, "{}", r.current);
            assert!((r.current[1] - 2.0 / 1.6).abs() < 1e-15, "{}", r.current);
            // U_k = (k_m i_k − J_m ω̇_k) / n with ω̇ = −W q̈ / n; T = (−U_2, −U_1).
            let wq = w * r.qdd;
            let u1 = (0.26 * r.current[0] + 2e-5 * wq[0] / n) / n;
            let u2 = (0.26 * r.current[1] + 2e-5 * wq[1] / n) / n;
            assert!(
                (r.wheel_torque[0] + u2).abs() < 1e-12,
                "{variant:?} {}",
                r.wheel_torque
            );
            assert!(
                (r.wheel_torque[1] + u1).abs() < 1e-12,
                "{variant:?} {}",
                r.wheel_torque
            );
            // Without the rotor term (T_θ, T_ψ) = −(k_m / n)(i_2, i_1) = −(1.25, 0.625) N m,
            // since k_m = n = 0.26 here; the rotor inertia changes that only a little.
            assert!(
                (r.wheel_torque[0] + 1.25).abs() < 0.05,
                "{}",
                r.wheel_torque
            );
            assert!(
                (r.wheel_torque[1] + 0.625).abs() < 0.05,
                "{}",
                r.wheel_torque
            );
        }
    }
}

/// Choosing the voltages that produce a given torque reproduces torque mode exactly.
#[test]
fn voltage_mode_reproduces_torque_mode() {
    for (variant, x, t, d) in random_cases(5, 200, 3.0, 40.0) {
        let (pl, mp, n, w) = motorized(variant);
        let rt = pl.respond(&x, &Actuation::Torque(t)).unwrap();
        assert_eq!(rt.wheel_torque, t);
        assert_eq!(rt.current, Vector2::zeros());
        let (_, qd) = split(&x);
        let omega = -(w * qd) / n;
        let omega_dot = -(w * rt.qdd) / n;
        let u = Vector2::new(-t[1], -t[0]);
        let i = (omega_dot * mp.J_m + omega * mp.B_m + u * n) / mp.k_m;
        let v = i * mp.R_a + omega * mp.k_b + d;
        let rv = pl.respond(&x, &Actuation::Voltage { v, d }).unwrap();
        assert!(
            (rv.qdd - rt.qdd).amax() < 1e-9 * (1.0 + rt.qdd.amax()),
            "{variant:?}"
        );
        assert!((rv.wheel_torque - t).amax() < 1e-9, "{variant:?}");
        assert!((rv.current - i).amax() < 1e-9, "{variant:?}");
    }
}

/// With v = d = 0 the motors only take energy out. The power the two gear shafts deliver to the
/// mechanism is n U·ω = T_θ (W q̇)_2 + T_ψ (W q̇)_1; together with the power that goes into the
/// rotors' kinetic energy, J_m ω·ω̇, it equals −(k_m k_b / R_a + B_m) |ω|² ≤ 0.
#[test]
fn unpowered_motors_only_dissipate() {
    for variant in VARIANTS {
        let (pl, mp, n, w) = motorized(variant);
        let c = mp.k_m * mp.k_b / mp.R_a + mp.B_m;
        let mut rng = Lcg(77);
        let mut positive_tau_power = 0;
        for _ in 0..500 {
            let x = rng.state(1.2, 5.0);
            let (_, qd) = split(&x);
            let r = pl.respond(&x, &ZERO_V).unwrap();
            let wq = w * qd;
            let omega = -wq / n;
            let omega_dot = -(w * r.qdd) / n;
            let shaft = r.wheel_torque[0] * wq[1] + r.wheel_torque[1] * wq[0];
            let total = shaft + mp.J_m * omega.dot(&omega_dot);
            let dissipation = c * omega.norm_squared();
            assert!(dissipation > 0.0);
            assert!(
                (total + dissipation).abs() < 1e-9 * (1.0 + dissipation),
                "{variant:?}: {total} vs −{dissipation}"
            );
            assert!(total <= 0.0);
            // Power into the robot's coordinates, τ·q̇ = (B T)·q̇.
            let tau_power = (pl.robot.torque_matrix() * r.wheel_torque).dot(&qd);
            match variant {
                // Each torque works on the angle its motor turns: τ·q̇ is the shaft power.
                Variant::Consistent => {
                    assert!((tau_power - shaft).abs() < 1e-9 * (1.0 + dissipation))
                }
                // Printed: the motors turn with ψ̇, θ̇ but their torques work on ψ̇ − β̇, θ̇ − ξ̇
                // (τ = (T_θ, T_ψ, −T_ψ, −T_θ)), so τ·q̇ = shaft power − T_θ ξ̇ − T_ψ β̇.
                Variant::Printed => {
                    let expect = shaft - r.wheel_torque[0] * qd[3] - r.wheel_torque[1] * qd[2];
                    assert!((tau_power - expect).abs() < 1e-9 * (1.0 + dissipation));
                }
            }
            if tau_power + mp.J_m * omega.dot(&omega_dot) > 0.0 {
                positive_tau_power += 1;
            }
        }
        match variant {
            Variant::Consistent => assert_eq!(positive_tau_power, 0),
            // The printed model's generalized power can be positive: not a passive actuator.
            Variant::Printed => {
                println!("printed: τ·q̇ + rotor power > 0 at {positive_tau_power} of 500 states");
                assert!(positive_tau_power > 0);
            }
        }
        // Without rotor inertia the consistent variant's τ·q̇ itself is ≤ 0.
        if variant == Variant::Consistent {
            let mut pl0 = pl;
            pl0.motors.J_m = 0.0;
            for _ in 0..500 {
                let x = rng.state(1.2, 5.0);
                let (_, qd) = split(&x);
                let r = pl0.respond(&x, &ZERO_V).unwrap();
                let tau_power = (pl0.robot.torque_matrix() * r.wheel_torque).dot(&qd);
                let omega = -(w * qd) / n;
                assert!(tau_power <= 0.0);
                assert!((tau_power + c * omega.norm_squared()).abs() < 1e-9);
            }
        }
    }
}

/// Consistent variant, v = 0: robot energy plus rotor kinetic energy decreases, by exactly the
/// dissipated energy, over a free fall with the wheels turning.
#[test]
fn unpowered_consistent_plant_loses_energy_by_the_dissipation() {
    let pl = plant(Variant::Consistent);
    let mp = pl.motors;
    let c = mp.k_m * mp.k_b / mp.R_a + mp.B_m;
    let energy = |x: &State| {
        let (q, qd) = split(x);
        let (t, v) = consistent::energy(&pl.robot.params, &q, &qd);
        let om = pl.motor_speeds(x);
        t + v + 0.5 * mp.J_m * om.norm_squared()
    };
    // Augmented state: x and the dissipated energy.
    type Aug = SVector<f64, 9>;
    let f = |y: &Aug| {
        let x: State = y.fixed_rows::<8>(0).into();
        let dx = pl.derivative(&x, &ZERO_V).unwrap();
        let mut dy = Aug::zeros();
        dy.fixed_rows_mut::<8>(0).copy_from(&dx);
        dy[8] = c * pl.motor_speeds(&x).norm_squared();
        dy
    };
    let x0 = State::from_column_slice(&[0.0, 0.0, 0.03, -0.02, 2.0, -3.0, 0.0, 0.1]);
    let mut y = Aug::zeros();
    y.fixed_rows_mut::<8>(0).copy_from(&x0);
    let e0 = energy(&x0);
    let dt = 1e-4;
    let mut last = e0;
    for _ in 0..5000 {
        let k1 = f(&y);
        let k2 = f(&(y + k1 * (dt / 2.0)));
        let k3 = f(&(y + k2 * (dt / 2.0)));
        let k4 = f(&(y + k3 * dt));
        y += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        let x: State = y.fixed_rows::<8>(0).into();
        let e = energy(&x);
        assert!(e <= last + 1e-10, "energy rose: {last} -> {e}");
        last = e;
        assert!(
            (e + y[8] - e0).abs() < 1e-9 * e0.abs(),
            "balance {}",
            e + y[8] - e0
        );
    }
    assert!(y[8] > 1e-3, "too little dissipated: {}", y[8]);
}
