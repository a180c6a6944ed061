//! Pure tests of argument parsing and of the connection rule (no FMU needed), plus the binary's
//! usage behaviour.

mod common;

use common::STATES;

use std::path::PathBuf;

use cosim_master::cli::{parse, Algorithm, Args, Command, ConnectionsStart};
use cosim_master::connect::connect;
use cosim_master::sets::{resolve_sets, SetRequest};
use cosim_master::variables::{Causality, FmuInfo, Value, VarInfo, VarType};

fn args(cmd: &str) -> anyhow::Result<Command> {
    parse(cmd.split_whitespace())
}

fn run_args(cmd: &str) -> Args {
    match args(cmd).unwrap() {
        Command::Run(a) => a,
        Command::Help => panic!("help"),
    }
}

#[test]
fn full_command_line() {
    let a = run_args(
        "--fmu a/FeedbackLinearization.fmu --fmu b/UnicyclePlant.fmu --step 0.001 --stop 5 \
         --start 0.5 --algorithm jacobi --set UnicyclePlant.beta=0.39269908169872414 \
         UnicyclePlant.actuation=1 --set FeedbackLinearization.kp1=81 --out r.csv --quiet",
    );
    assert_eq!(
        a.fmus,
        [
            PathBuf::from("a/FeedbackLinearization.fmu"),
            PathBuf::from("b/UnicyclePlant.fmu")
        ]
    );
    assert_eq!((a.step, a.stop, a.start), (0.001, 5.0, 0.5));
    assert_eq!(a.algorithm, Algorithm::Jacobi);
    assert!(a.quiet);
    assert_eq!(a.out, PathBuf::from("r.csv"));
    assert_eq!(
        a.sets,
        [
            SetRequest {
                instance: "UnicyclePlant".into(),
                var: "beta".into(),
                value: "0.39269908169872414".into()
            },
            SetRequest {
                instance: "UnicyclePlant".into(),
                var: "actuation".into(),
                value: "1".into()
            },
            SetRequest {
                instance: "FeedbackLinearization".into(),
                var: "kp1".into(),
                value: "81".into()
            },
        ]
    );
}

#[test]
fn defaults_and_equals_form() {
    let a = run_args("--fmu=x.fmu --step=0.01 --stop=1 --out=o.csv --set=P.v=-2e-3");
    assert_eq!(a.start, 0.0);
    assert_eq!(a.algorithm, Algorithm::GaussSeidel);
    assert!(!a.quiet);
    assert_eq!(a.sets[0].value, "-2e-3");
}

#[test]
fn the_choices_are_read_in_any_case() {
    let base = "--fmu x.fmu --step 0.1 --stop 1 --out o";
    let algorithms = [
        ("Gauss-Seidel", Algorithm::GaussSeidel),
        ("GAUSSSEIDEL", Algorithm::GaussSeidel),
        ("gauss_seidel", Algorithm::GaussSeidel),
        ("gs", Algorithm::GaussSeidel),
        ("Jacobi", Algorithm::Jacobi),
    ];
    for (spelling, want) in algorithms {
        let a = run_args(&format!("{base} --algorithm {spelling}"));
        assert_eq!(a.algorithm, want, "--algorithm {spelling}");
    }
    let starts = [
        ("INITIAL", ConnectionsStart::Initial),
        ("zero", ConnectionsStart::Zero),
    ];
    for (spelling, want) in starts {
        let a = run_args(&format!("{base} --connections-start {spelling}"));
        assert_eq!(a.connections_start, want, "--connections-start {spelling}");
    }
}

#[test]
fn usage_errors() {
    let cases = [
        ("--step 0.1 --stop 1 --out o.csv", "--fmu"),
        ("--fmu x.fmu --stop 1 --out o.csv", "--step is required"),
        ("--fmu x.fmu --step 0.1 --out o.csv", "--stop is required"),
        ("--fmu x.fmu --step 0.1 --stop 1", "--out is required"),
        (
            "--fmu x.fmu --step 0 --stop 1 --out o",
            "--step must be > 0",
        ),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --start 1 --out o",
            "greater than --start",
        ),
        ("--fmu x.fmu --step abc --stop 1 --out o", "not a number"),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --out o --algorithm rk4",
            "unknown algorithm 'rk4' (use gauss-seidel or jacobi)",
        ),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --out o --connections-start First",
            "unknown --connections-start 'First' (use initial or zero)",
        ),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --out o --set beta=1",
            "INSTANCE.VAR=VALUE",
        ),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --out o --set P.beta",
            "INSTANCE.VAR=VALUE",
        ),
        (
            "--fmu x.fmu --step 0.1 --stop 1 --out o --frobnicate",
            "unknown argument",
        ),
        (
            "--fmu x.fmu --step 0.1 0.2 --stop 1 --out o",
            "exactly one value",
        ),
        (
            "--fmu x.fmu --step 0.1 --step 0.2 --stop 1 --out o",
            "given twice",
        ),
    ];
    for (cmd, msg) in cases {
        let err = format!("{:#}", args(cmd).expect_err(cmd));
        assert!(err.contains(msg), "{cmd}: '{err}' lacks '{msg}'");
    }
    assert_eq!(args("--fmu x --help").unwrap(), Command::Help);
}

fn var(name: &str, vr: u32, ty: VarType, c: Causality) -> VarInfo {
    VarInfo::new(name, vr, ty, c)
}

/// The variable-name contract of the project's FMUs (a subset).
fn contract() -> Vec<FmuInfo> {
    use Causality::*;
    use VarType::*;
    let mut ctrl: Vec<VarInfo> = STATES
        .iter()
        .enumerate()
        .map(|(i, n)| var(n, i as u32, Real, Input))
        .collect();
    ctrl.push(var("beta_ref", 8, Real, Input));
    ctrl.push(var("xi_ref", 9, Real, Input));
    ctrl.push(var("T_theta", 10, Real, Output));
    ctrl.push(var("T_psi", 11, Real, Output));
    ctrl.push(var("kp1", 12, Real, Parameter));
    ctrl.push(var("equations", 13, Integer, Parameter));
    let mut plant: Vec<VarInfo> = STATES
        .iter()
        .enumerate()
        .map(|(i, n)| var(n, 100 + i as u32, Real, Output))
        .collect();
    for (i, n) in ["T_theta", "T_psi", "v1", "v2", "d1", "d2"]
        .iter()
        .enumerate()
    {
        plant.push(var(n, 200 + i as u32, Real, Input));
    }
    plant.push(var("T_theta_applied", 300, Real, Output));
    plant.push(var("actuation", 301, Integer, Parameter));
    plant.push(var("fallen", 302, Boolean, Output));
    vec![
        FmuInfo {
            instance: "FeedbackLinearization".into(),
            vars: ctrl,
        },
        FmuInfo {
            instance: "UnicyclePlant".into(),
            vars: plant,
        },
    ]
}

#[test]
fn connection_rule_on_the_contract() {
    let fmus = contract();
    let w = connect(&fmus).unwrap();
    assert!(w.warnings.is_empty());
    let names: Vec<String> = w
        .connections
        .iter()
        .map(|c| {
            format!(
                "{}.{}->{}.{}",
                fmus[c.from_fmu].instance,
                fmus[c.from_fmu].vars[c.from_var].name,
                fmus[c.to_fmu].instance,
                fmus[c.to_fmu].vars[c.to_var].name
            )
        })
        .collect();
    let mut want: Vec<String> = STATES
        .iter()
        .map(|s| format!("UnicyclePlant.{s}->FeedbackLinearization.{s}"))
        .collect();
    want.push("FeedbackLinearization.T_theta->UnicyclePlant.T_theta".into());
    want.push("FeedbackLinearization.T_psi->UnicyclePlant.T_psi".into());
    assert_eq!(names, want);
    // beta_ref, xi_ref, v1, v2, d1, d2 stay unconnected; T_theta_applied is not an input.
}

#[test]
fn set_resolution_uses_declared_types() {
    let fmus = contract();
    let sets = [
        SetRequest::parse("UnicyclePlant.actuation=2").unwrap(),
        SetRequest::parse("UnicyclePlant.beta=0.1").unwrap(),
        SetRequest::parse("FeedbackLinearization.equations=2").unwrap(),
    ];
    let r = resolve_sets(&fmus, &sets).unwrap();
    assert_eq!(r[0].value, Value::Integer(2));
    assert_eq!(r[1].value, Value::Real(0.1));
    assert_eq!((r[2].fmu, r[2].value), (0, Value::Integer(2)));
    let bad = resolve_sets(
        &fmus,
        &[SetRequest::parse("UnicyclePlant.actuation=1.5").unwrap()],
    );
    assert!(bad.is_err());
    let bad = resolve_sets(&fmus, &[SetRequest::parse("UnicyclePlant.nope=1").unwrap()]);
    assert!(format!("{:#}", bad.unwrap_err()).contains("no variable named 'nope'"));
}

#[test]
fn binary_help_and_usage_errors() {
    let (code, stdout, _) = common::run(&["--help"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("--algorithm") && stdout.contains("EXIT CODES"));
    assert!(
        stdout.contains("FMI 2.0 and FMI 3.0 co-simulation master"),
        "{stdout}"
    );
    let (code, _, stderr) = common::run(&["--step", "0.1"]);
    assert_eq!(code, 2);
    assert!(stderr.starts_with("error: "), "{stderr}");
    let (code, _, stderr) = common::run(&[
        "--fmu",
        "/nonexistent/X.fmu",
        "--step",
        "0.1",
        "--stop",
        "1",
        "--out",
        "/tmp/x.csv",
    ]);
    assert_eq!(code, 1);
    assert!(stderr.contains("no such file"), "{stderr}");
}

#[test]
fn time_grids_that_do_not_advance_or_are_not_finite_are_usage_errors() {
    let base = "--fmu x.fmu --out o.csv";
    let cases = [
        // Near 1e16 the floats are 2 apart: 1e16 + 1 rounds back to 1e16.
        (
            "--start 1e16 --step 1 --stop 1.0000000000000002e16",
            "--step 1 does not advance time in floating point: t_0 = 10000000000000000, t_1 = \
             10000000000000000 (t_k = --start + k * --step), a step of 0 for fmi2DoStep",
        ),
        (
            "--start 1e16 --step 2 --stop 1.00000004e16",
            "--step 2 is too small for times up to 10000000400000000 over 200000000 steps: \
             consecutive points --start + k * --step may round to the same float",
        ),
        (
            "--step 0.0009765625 --stop 2e9",
            "too many communication steps: (--stop - --start) / --step = (2000000000 - 0) / \
             0.0009765625 = 2.048e12, more than 1e12",
        ),
        ("--step nan --stop 1", "--step: 'nan' is not finite"),
        ("--step inf --stop 1", "--step: 'inf' is not finite"),
        ("--step -0.1 --stop 1", "--step must be > 0 (got -0.1)"),
        ("--step 0.1 --stop NaN", "--stop: 'NaN' is not finite"),
        (
            "--step 0.1 --stop 1 --start -inf",
            "--start: '-inf' is not finite",
        ),
        (
            "--step 0.1 --stop -1",
            "--stop (-1) must be greater than --start (0)",
        ),
        (
            "--step 0.1 --stop 1 --output-interval -0.2",
            "--output-interval must be > 0 (got -0.2)",
        ),
        (
            "--step 0.1 --stop 1 --output-interval nan",
            "--output-interval: 'nan' is not finite",
        ),
    ];
    for (grid, msg) in cases {
        let cmd = format!("{base} {grid}");
        let err = format!("{:#}", args(&cmd).expect_err(&cmd));
        assert!(
            err.starts_with(msg),
            "{cmd}: '{err}' does not start with '{msg}'"
        );
    }
    // Exact grids far from 0 pass: every point is later than the one before.
    let a = run_args(&format!(
        "{base} --start 1e16 --step 2 --stop 1.0000000000000008e16"
    ));
    let g = cosim_master::cli::Grid::new(a.start, a.step, a.stop).unwrap();
    assert_eq!(g.n, 4);
    assert!((0..4).all(|k| g.time(k + 1) - g.time(k) == 2.0));
    // Refused before any FMU is opened (there is none), with the usage exit code.
    let (code, stdout, stderr) = common::run(&[
        "--fmu",
        "/nonexistent/X.fmu",
        "--start",
        "1e16",
        "--step",
        "1",
        "--stop",
        "1.0000000000000002e16",
        "--out",
        "/nonexistent/x.csv",
    ]);
    assert_eq!((code, stdout.as_str()), (2, ""), "{stderr}");
    assert!(
        stderr.starts_with("error: --step 1 does not advance time in floating point: t_0 = "),
        "{stderr}"
    );
}

#[test]
fn an_output_that_is_the_ssp_file_is_a_usage_error() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = dir.path().join("system.ssp");
    std::fs::write(&ssp, b"not read").unwrap();
    let ssp = ssp.to_str().unwrap();
    for cmd in [
        format!("--ssp {ssp} --out {ssp}"),
        format!("--ssp {ssp} --out r.csv --initial-values {ssp}"),
    ] {
        let e = args(&cmd).unwrap_err().to_string();
        assert!(
            e.ends_with(&format!(
                "is the same file as --ssp {ssp}: an output may not overwrite an input"
            )),
            "{cmd}: {e}"
        );
    }
    assert_eq!(std::fs::read(ssp).unwrap(), b"not read");
}
