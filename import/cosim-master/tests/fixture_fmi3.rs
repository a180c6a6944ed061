//! FMI 3.0 on the fixture FMUs (tests/fixture/fixture3.c: the Plant and Gain of fixture.c, the
//! same arithmetic, as FMI 3.0 co-simulation FMUs under the same modelIdentifiers): a run of
//! them equals the FMI 2.0 run bit for bit, alone and mixed with FMI 2.0; Int32 and Boolean
//! values; start time; Discard with lastSuccessfulTime; `time` is not a variable of the run.

mod common;

use common::{fixture_fmu, run, scratch, simulate, Csv};

fn path(name: &str) -> String {
    fixture_fmu(name).to_string_lossy().into_owned()
}

/// The CSV of a run of `fmus` that must complete.
fn completed(dir: &str, fmus: &[&str], step: &str, stop: &str, extra: &[&str]) -> Csv {
    let fmus: Vec<String> = fmus.iter().map(|f| path(f)).collect();
    let fmus: Vec<&str> = fmus.iter().map(String::as_str).collect();
    let (code, stdout, stderr, out) = simulate(dir, &fmus, step, stop, extra);
    assert_eq!(code, 0, "{fmus:?}\nstdout:\n{stdout}\nstderr:\n{stderr}");
    Csv::read(&out)
}

fn assert_bit_identical(a: &Csv, b: &Csv, what: &str) {
    assert_eq!(a.header, b.header, "{what}");
    assert_eq!(a.rows.len(), b.rows.len(), "{what}");
    for (k, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
        for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{what}: row {k}, column {}: {x} vs {y}",
                a.header[c]
            );
        }
    }
}

const SETS: [&str; 5] = [
    "--set",
    "Plant.a=0.5",
    "Plant.substeps=4",
    "Gain.g=2",
    "--set=Plant.x=-0.25",
];

#[test]
fn fmi3_closed_loops_equal_fmi2_bit_for_bit_also_mixed() {
    for algorithm in ["gauss-seidel", "jacobi"] {
        let mut extra = SETS.to_vec();
        extra.extend(["--algorithm", algorithm, "--quiet"]);
        let two = completed("fmi3-two", &["Gain", "Plant"], "0.01", "0.5", &extra);
        let three = completed("fmi3-three", &["Gain3", "Plant3"], "0.01", "0.5", &extra);
        let mixed = completed("fmi3-mixed", &["Gain", "Plant3"], "0.01", "0.5", &extra);
        let mixed2 = completed("fmi3-mixed2", &["Gain3", "Plant"], "0.01", "0.5", &extra);
        // Not a trivial run: the sets took effect and x moved.
        assert_eq!(two.rows.len(), 51);
        let x = two.col("Plant.x");
        assert_eq!(x[0], -0.25);
        assert!(x[50].abs() < 0.25 * 0.7, "{}", x[50]);
        // Boolean output of FMI 3.0 read as in FMI 2.0 (x < 0 all along).
        assert!(three.col("Plant.negative").iter().all(|&b| b == 1.0));
        assert_bit_identical(&two, &three, algorithm);
        assert_bit_identical(&two, &mixed, algorithm);
        assert_bit_identical(&two, &mixed2, algorithm);
    }
}

#[test]
fn fmi3_loads_with_its_own_names_and_time_is_not_a_column() {
    let dir = scratch("fmi3-names");
    let out = dir.join("out.csv");
    let (gain, plant) = (path("Gain3"), path("Plant3"));
    let (code, stdout, stderr) = run(&[
        "--fmu",
        &gain,
        "--fmu",
        &plant,
        "--step",
        "0.1",
        "--stop",
        "0.7",
        "--start",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    assert!(stdout.contains("Gain.u -> Plant.u (Real)"), "{stdout}");
    assert!(stdout.contains("Plant.x -> Gain.x (Real)"), "{stdout}");
    // The FMI 3.0 logger: no variadic message, the instance named from the environment, the
    // resource path with its trailing separator (fixture3.c refuses one without).
    assert!(
        stderr.contains("[Plant] fmi3OK [logStatusOK]: Plant instantiated (resources /"),
        "{stderr}"
    );
    assert!(!stderr.contains("componentEnvironment"), "{stderr}");
    let csv = Csv::read(&out);
    assert!(
        !csv.header.iter().any(|h| h.ends_with(".time")),
        "{:?}",
        csv.header
    );
    // --start reached fmi3EnterInitializationMode: fixture3.c refuses a step from another time.
    assert_eq!(csv.col("time"), [0.5, 0.6, 0.7]);
    // `time` cannot be set.
    let (code, _, stderr) = run(&[
        "--fmu",
        &plant,
        "--step",
        "0.1",
        "--stop",
        "0.2",
        "--set",
        "Plant.time=3",
        "--out",
        dir.join("no.csv").to_str().unwrap(),
    ]);
    assert_ne!(code, 0, "{stderr}");
    assert!(stderr.contains("Plant.time"), "{stderr}");
    assert!(stderr.contains("independent"), "{stderr}");
}

#[test]
fn fmi3_discard_is_reported_with_the_same_last_successful_time() {
    let extra = ["--set", "Plant.a=-3", "Plant.limit=1.5"];
    let mut seen = Vec::new();
    for (fixture, v) in [("Plant", 2), ("Plant3", 3)] {
        let plant = path(fixture);
        let (code, stdout, stderr, out) =
            simulate(&format!("fmi3-discard-{v}"), &[&plant], "0.01", "1", &extra);
        assert_eq!(code, 3, "{stdout}\n{stderr}");
        let (call, status) = (
            format!("Plant: fmi{v}DoStep(t = 0.13, h = 0.01"),
            format!(") returned fmi{v}Discard; last successful time = "),
        );
        assert!(stderr.contains(&call), "{call} in:\n{stderr}");
        assert!(stderr.contains(&status), "{status} in:\n{stderr}");
        assert!(
            stderr.contains(&format!("[Plant] fmi{v}Discard [logStatusDiscard]: |x| = ")),
            "{stderr}"
        );
        let last = stderr
            .split("last successful time = ")
            .nth(1)
            .and_then(|s| s.split(';').next())
            .unwrap_or_else(|| panic!("no last successful time in {stderr}"))
            .to_owned();
        let csv = Csv::read(&out);
        seen.push((
            last,
            csv.col("time").len(),
            *csv.col("time").last().unwrap(),
        ));
    }
    assert_eq!(seen[0], seen[1], "FMI 2.0 vs FMI 3.0");
    let (last, rows, t) = &seen[0];
    let last: f64 = last.parse().unwrap();
    assert!((0.13..0.14).contains(&last), "{last}");
    assert_eq!((*rows, *t), (14, 0.13));
}

#[test]
fn fmi3_initial_values_are_the_fmi2_ones() {
    let mut files = Vec::new();
    for (gain, plant) in [("Gain", "Plant"), ("Gain3", "Plant3")] {
        let dir = scratch(&format!("fmi3-initial-{plant}"));
        let iv = dir.join("initial.csv");
        let (g, p) = (path(gain), path(plant));
        let mut args = vec!["--fmu", &g, "--fmu", &p, "--step", "0.1", "--stop", "0.2"];
        args.extend(SETS);
        let (out, iv_s) = (dir.join("out.csv"), iv.to_str().unwrap().to_owned());
        args.extend(["--out", out.to_str().unwrap(), "--initial-values", &iv_s]);
        let (code, stdout, stderr) = run(&args);
        assert_eq!(code, 0, "{stdout}\n{stderr}");
        files.push(std::fs::read_to_string(&iv).unwrap());
    }
    // Every parameter and --set variable, with the value the FMU reports.
    for line in [
        "Plant.a,parameter,0.5,0.5",
        "Plant.substeps,parameter,4,4",
        "Plant.x,output,-0.25,-0.25",
        "Gain.g,parameter,2.0,2.0",
        "Plant.limit,parameter,,1000000000.0",
    ] {
        assert!(
            files[0].lines().any(|l| l == line),
            "no {line} in:\n{}",
            files[0]
        );
    }
    assert_eq!(files[0], files[1]);
    assert!(!files[1].contains(".time,"), "{}", files[1]);
}
