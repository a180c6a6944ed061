//! The master on the project's FMUs (target/fmu/*.fmu, or $COSIM_FMU_DIR). A missing FMU fails
//! the test with the command that builds it.
//! tests/test_masters_agree.py compares this master with an fmpy loop (the independent oracle).

mod common;

use std::path::PathBuf;

use common::{project_fmu, simulate, Csv, STATES};

/// The plant alone, open loop from beta = 0.1, until `stop`.
fn open_loop(dir: &str, stop: &str) -> (i32, String, String, PathBuf) {
    let plant = project_fmu("UnicyclePlant");
    let plant = plant.to_str().unwrap();
    let run = simulate(
        dir,
        &[plant],
        "0.001",
        stop,
        &["--set", "UnicyclePlant.beta=0.1"],
    );
    println!("exit {}\n{}\n{}", run.0, run.1, run.2);
    run
}

#[test]
fn plant_open_loop() {
    let (code, _, stderr, out) = open_loop("project-open-loop", "0.3");
    // The printed model's pitch falls at t = 0.325 s (plant_fall_is_reported_as_discard): 0.3 s
    // stays before it.
    assert_eq!(code, 0, "{stderr}");
    let csv = Csv::read(&out);
    for s in STATES
        .iter()
        .chain(&["T_theta_applied", "T_psi_applied", "i1", "i2"])
    {
        csv.col(&format!("UnicyclePlant.{s}"));
    }
    for s in ["T_theta", "T_psi", "v1", "v2", "d1", "d2"] {
        csv.col(&format!("UnicyclePlant.{s}"));
    }
    assert_eq!(
        csv.col("UnicyclePlant.beta")[0],
        0.1,
        "initial beta not applied"
    );
    assert_eq!(csv.col("time")[0], 0.0);
    println!(
        "open loop: {} rows, last t = {}, beta = {}, xi = {}",
        csv.rows.len(),
        csv.col("time").last().unwrap(),
        csv.col("UnicyclePlant.beta").last().unwrap(),
        csv.col("UnicyclePlant.xi").last().unwrap()
    );
}

#[test]
fn plant_fall_is_reported_as_discard() {
    // Open loop the printed model's pitch falls within about a third of a second.
    let (code, _, stderr, out) = open_loop("project-fall", "2");
    assert_eq!(
        code, 3,
        "a fall must end the run with fmi2Discard: {stderr}"
    );
    assert!(
        stderr.contains("returned fmi2Discard; last successful time = "),
        "{stderr}"
    );
    let csv = Csv::read(&out);
    let t_end = *csv.col("time").last().unwrap();
    let xi_end = *csv.col("UnicyclePlant.xi").last().unwrap();
    println!(
        "fell: last row t = {t_end}, xi = {} deg",
        xi_end.to_degrees()
    );
    assert!(t_end < 2.0);
    assert!(
        xi_end.abs() > 1.0,
        "last row before the fall should be far from upright"
    );
}

fn closed_loop_5_1(algorithm: &str, stop: &str) -> (i32, Csv, String) {
    let ctrl = project_fmu("FeedbackLinearization");
    let plant = project_fmu("UnicyclePlant");
    let b0 = 22.5f64.to_radians().to_string();
    let (code, stdout, stderr, out) = simulate(
        &format!("project-5-1-{algorithm}"),
        &[ctrl.to_str().unwrap(), plant.to_str().unwrap()],
        "0.001",
        stop,
        &[
            "--algorithm",
            algorithm,
            "--set",
            "UnicyclePlant.actuation=1",
            &format!("UnicyclePlant.beta={b0}"),
            &format!("UnicyclePlant.xi={b0}"),
            "FeedbackLinearization.kp1=81",
            "FeedbackLinearization.kd1=18",
            "FeedbackLinearization.kp2=64",
            "FeedbackLinearization.kd2=16",
        ],
    );
    println!("exit {code}\n{stdout}\n{stderr}");
    assert!(
        stdout.contains("FeedbackLinearization.T_theta -> UnicyclePlant.T_theta"),
        "{stdout}"
    );
    for s in STATES {
        assert!(
            stdout.contains(&format!("UnicyclePlant.{s} -> FeedbackLinearization.{s}")),
            "{s} not connected:\n{stdout}"
        );
    }
    (code, Csv::read(&out), stderr)
}

/// Max deviation (rad) of beta and xi from the analytic responses over the rows with t <= t_max.
fn deviation(csv: &Csv, t_max: f64) -> (f64, f64) {
    let b0 = 22.5f64.to_radians();
    let t = csv.col("time");
    let b = csv.col("UnicyclePlant.beta");
    let x = csv.col("UnicyclePlant.xi");
    let (mut db, mut dx) = (0.0f64, 0.0f64);
    for k in 0..t.len() {
        if t[k] > t_max {
            break;
        }
        let ab = b0 * (1.0 + 9.0 * t[k]) * (-9.0 * t[k]).exp();
        let ax = b0 * (1.0 + 8.0 * t[k]) * (-8.0 * t[k]).exp();
        db = db.max((b[k] - ab).abs());
        dx = dx.max((x[k] - ax).abs());
    }
    (db, dx)
}

/// Experiment 5-1 until `stop` s must exit 0: (CSV rows, max deviation of beta and of xi from
/// the analytic responses in degrees).
fn deviation_5_1_deg(algorithm: &str, stop: f64) -> (usize, f64, f64) {
    let (code, csv, stderr) = closed_loop_5_1(algorithm, &stop.to_string());
    assert_eq!(code, 0, "{stderr}");
    let (db, dx) = deviation(&csv, stop);
    let (db, dx) = (db.to_degrees(), dx.to_degrees());
    println!("5-1 {algorithm} over {stop} s: max |beta - analytic| = {db:.4} deg, max |xi - analytic| = {dx:.4} deg");
    (csv.rows.len(), db, dx)
}

#[test]
fn feedback_linearization_follows_the_analytic_response() {
    let (rows, db, dx) = deviation_5_1_deg("gauss-seidel", 1.0);
    assert_eq!(rows, 1001);
    // Sample-and-hold of the torque over 1 ms adds a small error; 0.5 degree is generous.
    assert!(db < 0.5 && dx < 0.5);
}

#[test]
fn feedback_linearization_jacobi_runs() {
    let (_, db, dx) = deviation_5_1_deg("jacobi", 0.5);
    assert!(db < 2.0 && dx < 2.0);
}

#[test]
fn adaptive_fuzzy_closed_loop_runs() {
    let ctrl = project_fmu("AdaptiveFuzzy");
    let plant = project_fmu("UnicyclePlant");
    let b0 = 11f64.to_radians().to_string();
    let (code, stdout, stderr, out) = simulate(
        "project-5-2",
        &[ctrl.to_str().unwrap(), plant.to_str().unwrap()],
        "0.001",
        "1",
        &[
            "--set",
            "UnicyclePlant.actuation=2",
            &format!("UnicyclePlant.beta={b0}"),
            &format!("UnicyclePlant.xi={b0}"),
            "UnicyclePlant.d_amplitude=10",
        ],
    );
    println!("exit {code}\n{stdout}\n{stderr}");
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("AdaptiveFuzzy.v1 -> UnicyclePlant.v1"),
        "{stdout}"
    );
    assert!(
        stdout.contains("AdaptiveFuzzy.v2 -> UnicyclePlant.v2"),
        "{stdout}"
    );
    let csv = Csv::read(&out);
    for c in [
        "AdaptiveFuzzy.F1_hat",
        "AdaptiveFuzzy.F2_hat",
        "AdaptiveFuzzy.v1",
    ] {
        csv.col(c);
    }
    let vmax = csv
        .col("AdaptiveFuzzy.v1")
        .iter()
        .chain(&csv.col("AdaptiveFuzzy.v2"))
        .fold(0.0f64, |m, v| m.max(v.abs()));
    println!("5-2 over {} rows: max |v| = {vmax}", csv.rows.len());
    assert!(vmax <= 50.0 + 1e-9, "voltage above v_max: {vmax}");
}
