//! The consistent model (docs/spec/consistent-model.md): structure, energy, equilibrium and
//! linearization.

mod common;

use common::{maps_at_test_point, Lcg};
use nalgebra::{SMatrix, SVector, Vector2, Vector4};
use unicycle_model::consistent;
use unicycle_model::params::RobotParams;
use unicycle_model::robot::{Robot, Variant, BETA, PSI, THETA, XI};

type X = SVector<f64, 8>;

fn robot() -> Robot {
    Robot::new(Variant::Consistent, RobotParams::default())
}

fn total_energy(p: &RobotParams, x: &X) -> f64 {
    let (t, v) = consistent::energy(
        p,
        &x.fixed_rows::<4>(0).into(),
        &x.fixed_rows::<4>(4).into(),
    );
    t + v
}

fn free_derivative(rb: &Robot, x: &X) -> X {
    let q: Vector4<f64> = x.fixed_rows::<4>(0).into();
    let qd: Vector4<f64> = x.fixed_rows::<4>(4).into();
    let qdd = rb
        .equations()
        .accelerations(&q, &qd, &Vector2::zeros())
        .unwrap();
    let mut dx = X::zeros();
    dx.fixed_rows_mut::<4>(0).copy_from(&qd);
    dx.fixed_rows_mut::<4>(4).copy_from(&qdd);
    dx
}

fn rk4(rb: &Robot, x: &X, dt: f64) -> X {
    let k1 = free_derivative(rb, x);
    let k2 = free_derivative(rb, &(x + k1 * (dt / 2.0)));
    let k3 = free_derivative(rb, &(x + k2 * (dt / 2.0)));
    let k4 = free_derivative(rb, &(x + k3 * dt));
    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_matches_kinetic_energy() {
    let rb = robot();
    let p = rb.params;
    let mut rng = Lcg(99);
    for _ in 0..500 {
        let q = rng.vec4(3.2);
        let qd = rng.vec4(5.0);
        let m = rb.mass_matrix(&q);
        assert!((m - m.transpose()).amax() == 0.0, "{m}");
        assert!(m.cholesky().is_some(), "not positive definite at {q}: {m}");
        assert!(m.symmetric_eigen().eigenvalues.min() > 0.0);
        // T computed from the body velocities equals ½ q̇ᵀ M q̇.
        let (t, _) = consistent::energy(&p, &q, &qd);
        let tm = 0.5 * qd.dot(&(m * qd));
        assert!((t - tm).abs() <= 1e-12 * t.max(1.0), "{t} vs {tm}");
        assert_eq!(consistent::mass_matrix(&p, &q), m);
        let (m2, h2) = consistent::mass_matrix_and_bias(&p, &q, &qd);
        assert_eq!(m2, m);
        assert_eq!(h2, rb.bias(&q, &qd));
    }
}

/// h = Ṁ q̇ − ∂T/∂q + ∂V/∂q, with T and V from `energy` (body kinematics) and finite differences
/// only: independent of the hand-derived mass matrix and bias.
#[test]
fn bias_follows_from_lagrange_equations_of_the_energy() {
    let rb = robot();
    let p = rb.params;
    let kin = |q: &Vector4<f64>, qd: &Vector4<f64>| consistent::energy(&p, q, qd).0;
    let pot = |q: &Vector4<f64>| consistent::energy(&p, q, &Vector4::zeros()).1;
    // ∂T/∂q̇ (exact for a quadratic form with a unit step).
    let momentum = |q: &Vector4<f64>, qd: &Vector4<f64>| {
        let mut out = Vector4::zeros();
        for i in 0..4 {
            let mut e = Vector4::zeros();
            e[i] = 1.0;
            out[i] = 0.5 * (kin(q, &(qd + e)) - kin(q, &(qd - e)));
        }
        out
    };
    let mut rng = Lcg(7);
    let eps = 1e-5;
    for _ in 0..100 {
        let q = rng.vec4(1.5);
        let qd = rng.vec4(3.0);
        let mut h = Vector4::zeros();
        for k in 0..4 {
            let mut e = Vector4::zeros();
            e[k] = eps;
            // Ṁ q̇ = Σ_k ∂(M q̇)/∂q_k q̇_k.
            h += (momentum(&(q + e), &qd) - momentum(&(q - e), &qd)) / (2.0 * eps) * qd[k];
            h[k] -= (kin(&(q + e), &qd) - kin(&(q - e), &qd)) / (2.0 * eps);
            h[k] += (pot(&(q + e)) - pot(&(q - e))) / (2.0 * eps);
        }
        let got = rb.bias(&q, &qd);
        let err = (got - h).amax();
        assert!(
            err < 1e-6 * (1.0 + h.amax()),
            "bias {got} vs Lagrange {h} at q={q} qd={qd}"
        );
    }
}

#[test]
fn energy_is_conserved_in_free_motion() {
    let rb = robot();
    let p = rb.params;
    let deg = std::f64::consts::PI / 180.0;
    let starts = [
        X::from_column_slice(&[0.0, 0.0, 2.0 * deg, 2.0 * deg, 1.0, -2.0, 0.0, 0.0]),
        X::from_column_slice(&[0.3, -1.0, -3.0 * deg, 1.0 * deg, -2.0, 3.0, 0.1, -0.2]),
    ];
    for x0 in &starts {
        let e0 = total_energy(&p, x0);
        let mut x = *x0;
        let dt = 1e-4;
        let mut worst: f64 = 0.0;
        for _ in 0..5000 {
            x = rk4(&rb, &x, dt);
            worst = worst.max((total_energy(&p, &x) - e0).abs() / e0.abs());
        }
        // The robot really moved (it falls) and kept its energy.
        assert!(x[BETA].abs() + x[XI].abs() > 0.2, "{x}");
        assert!(worst < 1e-9, "relative energy drift {worst:e}");
        println!("start {x0:?}: end {x:?}, worst relative drift {worst:e}");
    }
}

#[test]
fn upright_is_an_equilibrium_for_any_wheel_motion() {
    let rb = robot();
    let mut rng = Lcg(2024);
    for _ in 0..200 {
        let q = Vector4::new(rng.next(-10.0, 10.0), rng.next(-10.0, 10.0), 0.0, 0.0);
        let qd = Vector4::new(rng.next(-20.0, 20.0), rng.next(-20.0, 20.0), 0.0, 0.0);
        let qdd = rb
            .equations()
            .accelerations(&q, &qd, &Vector2::zeros())
            .unwrap();
        assert!(qdd.amax() < 1e-14, "q̈ = {qdd} at q={q} qd={qd}");
    }
}

#[test]
fn linearization_at_upright_has_one_unstable_pole_in_pitch_and_one_in_roll() {
    let rb = robot();
    let p = rb.params;
    let f = |x: &X| free_derivative(&rb, x);
    let eps = 1e-6;
    let mut a = SMatrix::<f64, 8, 8>::zeros();
    for j in 0..8 {
        let mut e = X::zeros();
        e[j] = eps;
        a.set_column(j, &((f(&e) - f(&-e)) / (2.0 * eps)));
    }
    // Pitch (θ, ξ) and roll (ψ, β) decouple at upright.
    let pitch = [THETA, XI, 4 + THETA, 4 + XI];
    let roll = [PSI, BETA, 4 + PSI, 4 + BETA];
    for &i in &pitch {
        for &j in &roll {
            assert!(a[(i, j)].abs() < 1e-6 && a[(j, i)].abs() < 1e-6, "{a}");
        }
    }
    let unstable = |idx: [usize; 4]| -> Vec<f64> {
        let sub = SMatrix::<f64, 4, 4>::from_fn(|i, j| a[(idx[i], idx[j])]);
        sub.complex_eigenvalues()
            .iter()
            .filter(|l| l.re > 1e-3)
            .map(|l| {
                assert!(l.im.abs() < 1e-6, "complex unstable pole {l}");
                l.re
            })
            .collect()
    };
    let up = unstable(pitch);
    let ur = unstable(roll);
    assert_eq!(up.len(), 1, "pitch poles {up:?}");
    assert_eq!(ur.len(), 1, "roll poles {ur:?}");
    let all = a.complex_eigenvalues();
    println!("eigenvalues of the 8x8 linearization: {:?}", all.as_slice());
    assert_eq!(all.iter().filter(|l| l.re > 1e-3).count(), 2, "{all}");

    // Analytic inverted-pendulum poles from M and V at upright (docs/spec/consistent-model.md).
    let m_w = p.M + 32.0 * p.m;
    let m_b = p.m_s;
    let m_t = m_w + m_b;
    let rho = p.R - p.r;
    let m_tt = p.I_Bz + m_t * p.R * p.R;
    let m_tx = m_b * p.R * p.L;
    let m_xx = p.I_Sx + m_b * p.L * p.L;
    let lp = (m_b * p.g * p.L / (m_xx - m_tx * m_tx / m_tt)).sqrt();
    let h0 = m_w * rho + m_b * (rho + p.L);
    let m_pp = p.I_wx + m_t * p.r * p.r;
    let m_pb = p.r * h0;
    let m_bb = p.I_Bx + p.I_Sz + m_w * rho * rho + m_b * (rho + p.L) * (rho + p.L);
    let lr = (p.g * h0 / (m_bb - m_pb * m_pb / m_pp)).sqrt();
    println!(
        "pitch pole {} (analytic {lp}), roll pole {} (analytic {lr})",
        up[0], ur[0]
    );
    assert!((up[0] - lp).abs() < 1e-5 * lp, "{} vs {lp}", up[0]);
    assert!((ur[0] - lr).abs() < 1e-5 * lr, "{} vs {lr}", ur[0]);
    assert!((lp - 8.087).abs() < 1e-2, "{lp}");
    assert!((lr - 4.754).abs() < 1e-2, "{lr}");
}

#[test]
fn torque_and_motor_maps() {
    let rb = robot();
    let (tau, w) = maps_at_test_point(&rb);
    assert_eq!(tau, Vector4::new(3.0, 5.0, -5.0, -3.0));
    assert_eq!(w, Vector2::new(2.0 - 3.0, 1.0 - 4.0)); // (ψ̇ − β̇, θ̇ − ξ̇)
                                                       // Here B = Wᵀ P: each motor torque does work on the relative angle it turns.
    let b = rb.torque_matrix();
    let wm = rb.motor_rate_map();
    assert_eq!(b.column(0), wm.row(1).transpose());
    assert_eq!(b.column(1), wm.row(0).transpose());
}

#[test]
fn nominal_inertias_are_m_bb_and_m_xx_at_upright() {
    let p = RobotParams::default();
    let (b, x) = robot().nominal_roll_pitch_inertia();
    let m_w = p.M + 32.0 * p.m;
    let rho = p.R - p.r;
    let m_bb = p.I_Bx + p.I_Sz + m_w * rho * rho + p.m_s * (rho + p.L).powi(2);
    assert!((b - m_bb).abs() < 1e-13, "{b} vs {m_bb}");
    assert!((x - (p.I_Sx + p.m_s * p.L * p.L)).abs() < 1e-13, "{x}");
}
