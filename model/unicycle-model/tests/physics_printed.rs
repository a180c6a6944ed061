//! The printed model (docs/spec/printed-model.md) against values worked out independently of
//! the implementation.
#![allow(non_snake_case)]

mod common;

use common::{maps_at_test_point, Lcg};
use nalgebra::{Matrix4, Vector2, Vector4};
use unicycle_model::params::RobotParams;
use unicycle_model::printed;
use unicycle_model::robot::{DynamicsError, Robot, Variant, BETA, PSI, THETA, XI};

/// The paper's order (θ, β, ξ, ψ) → canonical index.
const PAPER: [usize; 4] = [THETA, BETA, XI, PSI];

fn robot() -> Robot {
    Robot::new(Variant::Printed, RobotParams::default())
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

/// Reference values of every A_ij and h_i at two states (canonical order θ, ψ, β, ξ, θ̇, ψ̇, β̇,
/// ξ̇). They were produced by a separate script (not kept in the repository) that tokenized the
/// printed formula text, the equations of docs/spec/printed-model.md, mechanically (implicit
/// products, ², −) and evaluated it: no shared code or hand transcription with src/printed.rs.
/// Rows/columns in the paper's order (θ, β, ξ, ψ).
struct Reference {
    x: [f64; 8],
    a: [[f64; 4]; 4],
    h: [f64; 4],
}

const REFERENCES: [Reference; 2] = [
    Reference {
        x: [0.7, -0.4, 0.3, -0.2, 1.3, -2.1, 0.8, -0.6],
        a: [
            [
                62.90668926320496,
                -0.08948228742815384,
                2.583320766458799,
                3.0439157909157997,
            ],
            [
                -0.08946412051192168,
                6.901475764011166,
                0.0,
                -3.5876081107517814,
            ],
            [
                2.5833207664587987,
                0.0,
                1.4011330000000002,
                0.0044064805103284565,
            ],
            [
                3.043914732211162,
                -3.5876081107517814,
                0.0044064805103284565,
                55.98892025,
            ],
        ],
        h: [
            89.69696381646389,
            3.1301763498164235,
            41.220569099681065,
            10.195221939973727,
        ],
    },
    Reference {
        x: [-2.3, 1.1, -0.5, 0.45, -0.9, 3.0, -1.4, 1.7],
        a: [
            [
                62.2374378686431,
                -0.25568974840071085,
                2.2856740831783395,
                -4.938012900199893,
            ],
            [
                -0.25571145842254833,
                14.633195088966723,
                0.0,
                -3.5972601917015363,
            ],
            [
                2.2856740831783395,
                0.0,
                1.4011330000000002,
                0.015651279723530746,
            ],
            [
                -4.938011322441796,
                -3.5972601917015363,
                0.015651279723530746,
                55.98892025,
            ],
        ],
        h: [
            -97.89670460187702,
            -22.60983074167909,
            -12.888445682652428,
            11.666308809596229,
        ],
    },
];

fn split(x: &[f64; 8]) -> (Vector4<f64>, Vector4<f64>) {
    (
        Vector4::new(x[0], x[1], x[2], x[3]),
        Vector4::new(x[4], x[5], x[6], x[7]),
    )
}

#[test]
fn every_entry_matches_the_spec_text_at_two_states() {
    let p = RobotParams::default();
    for rf in &REFERENCES {
        let (q, qd) = split(&rf.x);
        let m = printed::mass_matrix(&p, &q);
        let h = printed::bias(&p, &q, &qd);
        for i in 0..4 {
            for j in 0..4 {
                let got = m[(PAPER[i], PAPER[j])];
                assert!(
                    close(got, rf.a[i][j], 1e-12),
                    "A{}{} = {got}, spec {}",
                    i + 1,
                    j + 1,
                    rf.a[i][j]
                );
            }
            let got = h[PAPER[i]];
            assert!(
                close(got, rf.h[i], 1e-12),
                "h{} = {got}, spec {}",
                i + 1,
                rf.h[i]
            );
        }
        // The combined functions and the Robot dispatch give the same numbers.
        let (m2, h2) = printed::mass_matrix_and_bias(&p, &q, &qd);
        assert_eq!(m, m2);
        assert_eq!(h, h2);
        assert_eq!(robot().mass_matrix(&q), m);
        assert_eq!(robot().bias(&q, &qd), h);
    }
}

/// A few entries of the first reference state, written out by hand from the printed equations
/// (docs/spec/printed-model.md).
#[test]
fn hand_worked_entries() {
    let p = RobotParams::default();
    let (th, ps, be, xi) = (0.7f64, -0.4f64, 0.3f64, -0.2f64);
    let (td, pd, bd, xd) = (1.3f64, -2.1f64, 0.8f64, -0.6f64);
    let q = Vector4::new(th, ps, be, xi);
    let qd = Vector4::new(td, pd, bd, xd);
    let m = printed::mass_matrix(&p, &q);
    let h = printed::bias(&p, &q, &qd);

    // Parameters by value, as in Table 1.
    let (M, mm, ms, R, r, L) = (15.02, 0.1, 17.87, 0.25, 0.015, 0.28);
    let (IBz, IBx, Iwx, Iwz, ISx, ISz, g) = (0.15, 0.13, 1.76, 1.74, 0.000125, 0.000625, 9.81);
    let (sth, cth) = (th.sin(), th.cos());
    let (sb, cb) = (be.sin(), be.cos());
    let (sx, cx) = (xi.sin(), xi.cos());
    let P = sth * cth + cth * cth;
    let N = sth * cth - cth * cth;

    // A12 (11.71) and A21 (11.7): the printed model is not symmetric.
    let a12 = sb
        * (-11.71 * mm * R * R * P * cb * cb + 31.0 * mm * R * r * N - 0.38 * mm * R * R
            + 33.13 * mm * R * R * N * cb
            + 5.85 * mm * R * R * P
            + ms * L * R * sx);
    let a21 = sb
        * (ms * L * R * sx + 31.0 * mm * R * r * N + 33.13 * mm * R * R * N * cb
            - 0.38 * mm * R * R
            + 5.85 * mm * R * R * P
            - 11.7 * mm * R * R * P * cb * cb);
    assert!(close(m[(THETA, BETA)], a12, 1e-13));
    assert!(close(m[(BETA, THETA)], a21, 1e-13));
    assert!((m[(THETA, BETA)] - m[(BETA, THETA)]).abs() > 1e-6);

    // A14 (paper row θ, column ψ) and A41.
    let a14 = sb * (11.71 * mm * R * r * cb + 5.85 * Iwx);
    let a41 = sb * (11.7 * mm * R * r * cb + 5.85 * Iwx);
    assert!(close(m[(THETA, PSI)], a14, 1e-13));
    assert!(close(m[(PSI, THETA)], a41, 1e-13));

    // A22, A24 (row β), A34 (row ξ, column ψ), A44.
    let a22 = sb * sb * (IBz + 31.0 * Iwz + mm * R * R * (66.26 * cth * cth + 4.26 * sth * cth))
        + (M + 15.96 * mm + ms) * R * R;
    let a24 = (M + 2.13 * mm + ms) * R * r * cb - 2.13 * Iwz;
    let a34 = -ms * L * r * sx * sb;
    let a44 = r * r * (M + 32.0 * mm + ms) + 16.96 * Iwz + 15.04 * Iwx;
    assert!(close(m[(BETA, BETA)], a22, 1e-13));
    assert!(close(m[(BETA, PSI)], a24, 1e-13));
    assert!(close(m[(XI, PSI)], a34, 1e-13));
    assert!(close(m[(PSI, PSI)], a44, 1e-13));
    assert_eq!(m[(BETA, XI)], 0.0);
    assert_eq!(m[(XI, BETA)], 0.0);

    // A11, term by term.
    let a11 = cb
        * (2.0 * M * R * r + 66.26 * mm * R * r + 2.0 * ms * R * r + 2.0 * ms * L * r * cx)
        + cb * cb * (ISx - ISz + IBx - IBz)
        + cb * R * R * (M + 51.22 * mm + ms)
        + cb * (ms * L * L * cx * cx + 2.0 * ms * L * R * cx)
        + (IBz + 32.0 * Iwx + ISz + 15.0 * mm * R * R)
        + r * r * (M + 32.0 * mm + ms)
        + ms * L * L * (1.0 - cx * cx);
    assert!(close(m[(THETA, THETA)], a11, 1e-13));

    // h3 (pitch equation), term by term.
    let h3 = -(2.0 * ms * L * R * cx + ms * L * L + ISx) * bd * td * sb
        - ms * L * L * td * td * sx * cx * sb * sb
        + ms * L * td * td * sx * cb * (r + R * cb)
        - ms * L * r * pd * bd * sx * cb
        + ms * g * L * (cx * cth - sx * cb * sth);
    assert!(close(h[XI], h3, 1e-13));

    // h4 (ψ equation).
    let mRr = mm * R * r;
    let h4 = -(M + 2.13 * mm + ms) * R * r * bd * bd * sb
        - ms * L * r * xd * xd * cx * sb
        - ms * L * r * bd * xd * sx * cb
        + (23.42 * mRr * cb * cb - 11.7 * mRr + 5.85 * Iwx * cb) * bd * td;
    assert!(close(h[PSI], h4, 1e-13));

    // Gravity part of h2 (β equation): zero rates leave only it.
    let h2_grav = -(M + 32.0 * mm + ms) * g * R * sth * sb - ms * g * L * cx * sb * sth;
    let h0 = printed::bias(&p, &q, &Vector4::zeros());
    assert!(close(h0[BETA], h2_grav, 1e-13));
    // Gravity part of h1.
    let h1_grav = ms * g * L * cx * cb * cth + (M + 32.0 * mm + ms) * g * (R * cth * cb + r * cth)
        - ms * g * L * sx * sth;
    assert!(close(h0[THETA], h1_grav, 1e-13));
}

#[test]
fn mass_matrix_at_rest_is_symmetric_positive_definite() {
    let m = robot().mass_matrix(&Vector4::zeros());
    assert!((m - m.transpose()).amax() < 1e-14, "{m}");
    assert!(m.cholesky().is_some(), "not positive definite: {m}");
    let eig = m.symmetric_eigen().eigenvalues;
    assert!(eig.min() > 0.5, "{eig}");
    // The β–ψ and θ–ξ blocks decouple at rest.
    assert_eq!(m[(THETA, BETA)], 0.0);
    assert_eq!(m[(THETA, PSI)], 0.0);
    assert_eq!(m[(XI, PSI)], 0.0);
    assert!(close(m[(BETA, PSI)], -3.58206375, 1e-12));
}

/// Upright at rest with zero torque: only the θ–ξ block is excited, by the gravity terms h1, h3.
#[test]
fn pitch_falls_at_rest_upright_with_zero_torque() {
    let qdd = robot()
        .equations()
        .accelerations(&Vector4::zeros(), &Vector4::zeros(), &Vector2::zeros())
        .unwrap();
    assert!(qdd[BETA].abs() < 1e-14 && qdd[PSI].abs() < 1e-14, "{qdd}");
    // ξ̈ ≈ −33.44, θ̈ ≈ −0.82, from the mechanically parsed formula text (as REFERENCES; the
    // transcription in tests/printed_literal.rs checks every term elsewhere).
    assert!(close(qdd[XI], -33.441443074855776, 1e-12), "{}", qdd[XI]);
    assert!(
        close(qdd[THETA], -0.8175047368118856, 1e-12),
        "{}",
        qdd[THETA]
    );
}

#[test]
fn accelerations_satisfy_the_equations_at_random_states() {
    let rb = robot();
    let b = rb.torque_matrix();
    let mut rng = Lcg(12345);
    for _ in 0..500 {
        let q = rng.vec4(3.0);
        let qd = rng.vec4(4.0);
        let t = rng.vec2(50.0);
        let qdd = rb.equations().accelerations(&q, &qd, &t).unwrap();
        let m = rb.mass_matrix(&q);
        let res = m * qdd + rb.bias(&q, &qd) - b * t;
        let scale = m.amax() * qdd.amax() + 1.0;
        assert!(
            res.amax() < 1e-12 * scale,
            "residual {res} at q={q} qd={qd}"
        );
    }
}

#[test]
fn torque_and_motor_maps() {
    let (tau, w) = maps_at_test_point(&robot());
    // Printed: eq1 (θ) T_θ, eq2 (β) −T_ψ, eq3 (ξ) −T_θ, eq4 (ψ) T_ψ.
    assert_eq!(tau, Vector4::new(3.0, 5.0, -5.0, -3.0));
    assert_eq!(w, Vector2::new(2.0, 1.0)); // (ψ̇, θ̇)
}

#[test]
fn nominal_inertias_are_a22_and_a33_at_rest() {
    let (b, x) = robot().nominal_roll_pitch_inertia();
    // A22 = (M + 15.96 m + m_s) R², A33 = m_s L² + I_Sx.
    assert!(close(b, (15.02 + 1.596 + 17.87) * 0.0625, 1e-14), "{b}");
    assert!(close(x, 17.87 * 0.0784 + 0.000125, 1e-14), "{x}");
}

#[test]
fn errors_are_reported() {
    let rb = robot();
    let nan = Vector4::new(f64::NAN, 0.0, 0.0, 0.0);
    assert!(matches!(
        rb.equations()
            .accelerations(&nan, &Vector4::zeros(), &Vector2::zeros()),
        Err(DynamicsError::NonFinite(_))
    ));
    let inf_rate = Vector4::new(0.0, 0.0, f64::INFINITY, 0.0);
    assert!(matches!(
        rb.equations().accelerations(
            &Vector4::new(0.1, 0.0, 0.2, 0.0),
            &inf_rate,
            &Vector2::zeros()
        ),
        Err(DynamicsError::NonFinite(_))
    ));
    let singular = Matrix4::new(
        1.0, 2.0, 0.0, 0.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    );
    assert_eq!(
        unicycle_model::robot::solve_accelerations(&singular, &Vector4::zeros()),
        Err(DynamicsError::SingularMassMatrix)
    );
}
