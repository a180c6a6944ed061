//! The master on two tiny C FMUs built from tests/fixture/fixture.c (always available where a C
//! compiler is): closed loop, parameters of all three types, Discard, Jacobi, logger.

mod common;

use std::path::PathBuf;

use common::{fixture_fmu, run, scratch, simulate, Csv};

fn fixtures() -> (String, String) {
    let gain = fixture_fmu("Gain");
    let plant = fixture_fmu("Plant");
    (
        gain.to_string_lossy().into_owned(),
        plant.to_string_lossy().into_owned(),
    )
}

/// Gain and Plant in a loop (`simulate` with both).
fn closed_loop(
    dir: &str,
    step: &str,
    stop: &str,
    extra: &[&str],
) -> (i32, String, String, PathBuf) {
    let (gain, plant) = fixtures();
    simulate(dir, &[&gain, &plant], step, stop, extra)
}

/// Expected closed loop: u_k = -g x_k (Gauss-Seidel, no delay), then n Euler substeps of
/// x' = -a x + u over h.
fn expected_gs(x0: f64, a: f64, g: f64, n: i32, h: f64, steps: usize) -> Vec<f64> {
    let mut x = x0;
    let mut out = vec![x];
    for _ in 0..steps {
        let u = -g * x;
        let dt = h / n as f64;
        for _ in 0..n {
            x += dt * (-a * x + u);
        }
        out.push(x);
    }
    out
}

#[test]
fn closed_loop_gauss_seidel_with_sets() {
    let extra = &[
        "--set",
        "Plant.a=0.5",
        "Plant.substeps=4",
        "Gain.g=2",
        "--set=Plant.x=-0.25",
    ];
    let (code, stdout, stderr, out) = closed_loop("fixture-gs", "0.01", "0.5", extra);
    assert_eq!(code, 0, "stdout:\n{stdout}\nstderr:\n{stderr}");
    assert!(stdout.contains("Gain.u -> Plant.u (Real)"), "{stdout}");
    assert!(stdout.contains("Plant.x -> Gain.x (Real)"), "{stdout}");
    // The logger: instance, status and category, message expanded from "%s ... %s".
    assert!(
        stderr.contains("[Plant] fmi2OK [logStatusOK]: Plant instantiated (resources file:"),
        "{stderr}"
    );
    assert!(!stderr.contains("componentEnvironment"), "{stderr}");

    let csv = Csv::read(&out);
    assert_eq!(
        csv.header,
        [
            "time",
            "Gain.u",
            "Gain.x",
            "Plant.x",
            "Plant.negative",
            "Plant.u"
        ]
    );
    assert_eq!(csv.rows.len(), 51);
    let t = csv.col("time");
    for (k, &tk) in t.iter().enumerate() {
        let want = if k == 50 { 0.5 } else { k as f64 * 0.01 };
        assert_eq!(tk, want, "row {k}");
    }
    let x = csv.col("Plant.x");
    let want = expected_gs(-0.25, 0.5, 2.0, 4, 0.01, 50);
    for (k, (a, b)) in x.iter().zip(&want).enumerate() {
        assert!((a - b).abs() <= 1e-15, "row {k}: {a} vs {b}");
    }
    assert!(csv.col("Plant.negative").iter().all(|&b| b == 1.0));
    // The controller's input columns show what was set into it.
    let gx = csv.col("Gain.x");
    assert_eq!(gx[1], x[0]);
}

#[test]
fn jacobi_delays_by_one_step() {
    let extra = &["--algorithm", "jacobi", "--set=Plant.substeps=1", "--quiet"];
    let (code, stdout, stderr, out) = closed_loop("fixture-jacobi", "0.1", "1", extra);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    assert!(stdout.is_empty(), "--quiet printed: {stdout}");
    let csv = Csv::read(&out);
    // u used in step k is the Gain output read at t_k, computed from x_(k-1); at t0 it is the
    // Gain's answer to the plant's initial state, propagated during initialization: -x0.
    let (mut x, mut u) = (1.0f64, -1.0f64);
    for (k, &xk) in csv.col("Plant.x").iter().enumerate() {
        assert!((xk - x).abs() < 1e-15, "row {k}: {xk} vs {x}");
        let u_next = -x;
        x += 0.1 * (-x + u);
        u = u_next;
    }
}

#[test]
fn discard_is_reported_with_exit_code_3() {
    let (_, plant) = fixtures();
    // Open loop, unstable: x' = 3x from x = 1 exceeds 1.5 after ~0.135 s.
    let (code, stdout, stderr, out) = simulate(
        "fixture-discard",
        &[&plant],
        "0.01",
        "1",
        &["--set", "Plant.a=-3", "Plant.limit=1.5"],
    );
    assert_eq!(code, 3, "{stdout}\n{stderr}");
    assert!(stderr.contains("fmi2Discard"), "{stderr}");
    assert!(
        stderr.contains("[Plant] fmi2Discard [logStatusDiscard]: |x| = "),
        "{stderr}"
    );
    assert!(stderr.contains("last successful time = 0.13"), "{stderr}");
    let csv = Csv::read(&out);
    let t = csv.col("time");
    assert_eq!(*t.last().unwrap(), 0.13);
    assert_eq!(t.len(), 14);
}

#[test]
fn bad_sets_are_clean_errors() {
    let (gain, plant) = fixtures();
    let dir = scratch("fixture-bad");
    let out = dir.join("b.csv");
    let out = out.to_str().unwrap();
    let cases: [(&str, &str); 4] = [
        ("Plant.bogus=1", "Plant has no variable named 'bogus'"),
        ("Nobody.x=1", "unknown instance 'Nobody'"),
        ("Plant.substeps=2.5", "is not an Integer"),
        ("Plant.a=fast", "is not a Real"),
    ];
    for (set, msg) in cases {
        let (code, _, stderr) = run(&[
            "--fmu", &gain, "--fmu", &plant, "--step", "0.1", "--stop", "1", "--set", set, "--out",
            out,
        ]);
        assert_eq!(code, 1, "{set}: {stderr}");
        assert!(stderr.contains(msg), "{set}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    // The same FMU twice.
    let (code, _, stderr) = run(&[
        "--fmu", &plant, &plant, "--step", "0.1", "--stop", "1", "--out", out,
    ]);
    assert_eq!(code, 1);
    assert!(stderr.contains("used twice"), "{stderr}");
}

#[test]
fn a_library_without_fmi2dostep_is_refused_at_load_by_name() {
    let (broken, plant) = (fixture_fmu("GainWithoutDoStep"), fixture_fmu("Plant"));
    let (broken, plant) = (broken.to_string_lossy(), plant.to_string_lossy());
    let (code, stdout, stderr, _) =
        simulate("fixture-no-step", &[&broken, &plant], "0.1", "1", &[]);
    assert_ne!(code, 0, "stdout:\n{stdout}\nstderr:\n{stderr}");
    assert!(
        stderr.contains("the library of Gain does not export fmi2DoStep"),
        "stderr:\n{stderr}"
    );
    assert!(!stderr.contains("panicked"), "stderr:\n{stderr}");
}
