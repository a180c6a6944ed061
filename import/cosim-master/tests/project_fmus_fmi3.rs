//! The master on the project's FMI 3.0 FMUs (target/fmu/fmi3/*.fmu, or $COSIM_FMU_DIR/fmi3)
//! against the FMI 2.0 ones (target/fmu/*.fmu): the same model code under the same master loop,
//! so experiments 5-1 and 5-2 (the generated .ssp files of target/ssp, and the `--fmu ... --set`
//! runs of tests/project_fmus.rs) give the same rows whatever the version of each FMU, and a
//! fall the same Discard and last successful time. A missing FMU fails the test with the
//! command that builds it.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use common::{fmu_dir, project_fmu, run, scratch, simulate, Csv};

/// Path of a project FMI 3.0 FMU; the test fails, naming the command that builds it, if missing.
fn fmi3_fmu(name: &str) -> PathBuf {
    let p = fmu_dir().join("fmi3").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} not found: build the FMUs first with `cargo run --release -p fmu-pack` (or point \
         $COSIM_FMU_DIR at a folder that holds them)",
        p.display()
    );
    // Really FMI 3.0 (not an FMI 2.0 archive in the wrong folder, which would pass trivially).
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&p).unwrap()).unwrap();
    let mut xml = String::new();
    let mut md = zip.by_name("modelDescription.xml").unwrap();
    md.read_to_string(&mut xml).unwrap();
    assert!(
        xml.contains("fmiVersion=\"3.0\""),
        "{}: not an FMI 3.0 archive",
        p.display()
    );
    p
}

/// The FMU of `name` in FMI version `v`.
fn fmu(name: &str, v: u8) -> String {
    let p = if v == 3 {
        fmi3_fmu(name)
    } else {
        project_fmu(name)
    };
    p.to_string_lossy().into_owned()
}

/// The generated system file `target/ssp/<name>.ssp`.
fn project_ssp(name: &str) -> PathBuf {
    let p = fmu_dir().join("../ssp").join(format!("{name}.ssp"));
    assert!(
        p.is_file(),
        "{} not found: build it first with `cargo run --release -p fmu-pack`",
        p.display()
    );
    p
}

/// `ssp` rewritten at `out` with each `resources/<name>.fmu` of `replace` holding that FMU's
/// FMI 3.0 archive instead (every other entry as it was).
fn ssp_with_fmi3(ssp: &Path, replace: &[&str], out: &Path) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    let mut w = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    let mut replaced = 0;
    for i in 0..zip.len() {
        let mut e = zip.by_index(i).unwrap();
        let name = e.name().to_owned();
        let mut data = Vec::new();
        e.read_to_end(&mut data).unwrap();
        for r in replace {
            if name == format!("resources/{r}.fmu") {
                data = std::fs::read(fmi3_fmu(r)).unwrap();
                replaced += 1;
            }
        }
        w.start_file(name, opts).unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap();
    assert_eq!(
        replaced,
        replace.len(),
        "{replace:?} not all in {}",
        ssp.display()
    );
}

/// `--ssp` of `ssp` with the FMUs `fmi3` as FMI 3.0: the CSV of a completed run.
fn run_ssp(ssp: &str, fmi3: &[&str], tag: &str, extra: &[&str]) -> Csv {
    let dir = scratch(&format!("project-fmi3-{ssp}-{tag}"));
    let file = dir.join(format!("{ssp}.ssp"));
    ssp_with_fmi3(&project_ssp(ssp), fmi3, &file);
    let out = dir.join("out.csv");
    let mut args = vec![
        "--ssp",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    let (code, stdout, stderr) = run(&args);
    assert_eq!(code, 0, "{ssp} {tag}:\n{stdout}\n{stderr}");
    Csv::read(&out)
}

/// The angles of the robot's state in the result columns of every instance.
fn angle_columns(csv: &Csv) -> Vec<usize> {
    let angles = ["theta", "psi", "beta", "xi"];
    let cols: Vec<usize> = (0..csv.header.len())
        .filter(|&c| {
            let h = &csv.header[c];
            angles.iter().any(|a| h.ends_with(&format!(".{a}")))
        })
        .collect();
    assert!(cols.len() >= 4, "no angle columns in {:?}", csv.header);
    cols
}

/// Rows and columns as `a`'s, every angle within 1e-12 rad; returns (max angle difference, number
/// of values in all columns that are not bit-identical).
fn compare(a: &Csv, b: &Csv, what: &str) -> (f64, usize) {
    assert_eq!(a.header, b.header, "{what}");
    assert_eq!(a.rows.len(), b.rows.len(), "{what}");
    assert!(a.rows.len() > 100, "{what}: {} rows", a.rows.len());
    let mut worst = 0.0f64;
    for c in angle_columns(a) {
        for (k, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
            let d = (ra[c] - rb[c]).abs();
            assert!(
                d <= 1e-12,
                "{what}: row {k}, {}: {} vs {}",
                a.header[c],
                ra[c],
                rb[c]
            );
            worst = worst.max(d);
        }
    }
    let differing = a
        .rows
        .iter()
        .zip(&b.rows)
        .flat_map(|(ra, rb)| ra.iter().zip(rb))
        .filter(|(x, y)| x.to_bits() != y.to_bits())
        .count();
    println!(
        "{what}: {} rows x {} columns, max angle difference {worst:e} rad, {differing} values \
         not bit-identical",
        a.rows.len(),
        a.header.len()
    );
    (worst, differing)
}

#[test]
fn experiments_5_1_and_5_2_from_the_ssp_files_equal_fmi2_also_mixed() {
    let systems = [
        ("5-1-printed", "FeedbackLinearization"),
        ("5-2-printed", "AdaptiveFuzzy"),
    ];
    for (ssp, controller) in systems {
        let two = run_ssp(ssp, &[], "fmi2", &[]);
        // The run is the experiment, not a trivial one: the lean was corrected.
        let beta = two.col("Plant.beta");
        assert!(beta[0].abs() > 0.1, "{ssp}: beta(0) = {}", beta[0]);
        assert!(beta.last().unwrap().abs() < 0.1 * beta[0].abs(), "{ssp}");
        let three = run_ssp(ssp, &["UnicyclePlant", controller], "fmi3", &[]);
        let mixed = run_ssp(ssp, &["UnicyclePlant"], "mixed", &[]);
        let mixed2 = run_ssp(ssp, &[controller], "mixed2", &[]);
        for (csv, what) in [
            (&three, "FMI 3.0"),
            (&mixed, "FMI 3.0 plant"),
            (&mixed2, "FMI 3.0 controller"),
        ] {
            let (_, differing) = compare(&two, csv, &format!("{ssp}: {what} vs FMI 2.0"));
            assert_eq!(
                differing, 0,
                "{ssp}: {what}: same code, same loop: bit for bit"
            );
        }
    }
}

/// Experiment 5-1 as tests/project_fmus.rs runs it (`--fmu ... --set`), the plant and the
/// controller in FMI versions `vp` and `vc`.
fn closed_loop_5_1(vp: u8, vc: u8, algorithm: &str) -> Csv {
    let b0 = 22.5f64.to_radians().to_string();
    let (ctrl, plant) = (fmu("FeedbackLinearization", vc), fmu("UnicyclePlant", vp));
    let (code, stdout, stderr, out) = simulate(
        &format!("project-fmi3-5-1-{vp}{vc}-{algorithm}"),
        &[&ctrl, &plant],
        "0.001",
        "1",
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
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    assert!(
        stdout.contains("FeedbackLinearization.T_theta -> UnicyclePlant.T_theta"),
        "{stdout}"
    );
    assert!(
        !stdout.contains(".time ->"),
        "time is not connectable:\n{stdout}"
    );
    Csv::read(&out)
}

#[test]
fn experiment_5_1_with_sets_equals_fmi2_whatever_the_version_of_each_fmu() {
    for algorithm in ["gauss-seidel", "jacobi"] {
        let two = closed_loop_5_1(2, 2, algorithm);
        assert_eq!(two.rows.len(), 1001);
        for (vp, vc) in [(3, 3), (3, 2), (2, 3)] {
            let other = closed_loop_5_1(vp, vc, algorithm);
            let what = format!("5-1 {algorithm}, plant FMI {vp}.0, controller FMI {vc}.0");
            let (_, differing) = compare(&two, &other, &what);
            assert_eq!(differing, 0, "{what}");
        }
    }
}

/// The plant alone, open loop from beta = 0.1 (it falls at about 0.325 s).
fn fall(v: u8) -> (String, Csv) {
    let plant = fmu("UnicyclePlant", v);
    let (code, stdout, stderr, out) = simulate(
        &format!("project-fmi3-fall-{v}"),
        &[&plant],
        "0.001",
        "2",
        &["--set", "UnicyclePlant.beta=0.1"],
    );
    assert_eq!(
        code, 3,
        "a fall ends the run with Discard:\n{stdout}\n{stderr}"
    );
    let wanted = format!(") returned fmi{v}Discard; last successful time = ");
    let line = stderr
        .lines()
        .find(|l| l.starts_with(&format!("UnicyclePlant: fmi{v}DoStep(")) && l.contains(&wanted))
        .unwrap_or_else(|| panic!("no '{wanted}' in:\n{stderr}"));
    println!("FMI {v}.0: {line}");
    (line.replace("fmi3", "fmi2"), Csv::read(&out))
}

#[test]
fn a_fall_of_the_fmi3_plant_is_the_same_discard_at_the_same_time() {
    let (line2, csv2) = fall(2);
    let (line3, csv3) = fall(3);
    // The same step, the same last successful time (terminated may differ: FMI 3.0 answers it
    // from fmi3DoStep's terminateSimulation, FMI 2.0 from fmi2GetBooleanStatus).
    let upto = |l: &str| l.split("; terminated").next().unwrap().to_owned();
    assert_eq!(upto(&line2), upto(&line3));
    let last: f64 = upto(&line2).rsplit("= ").next().unwrap().parse().unwrap();
    assert!((0.2..1.0).contains(&last), "{last}");
    let (_, differing) = compare(&csv2, &csv3, "open-loop fall, FMI 3.0 vs FMI 2.0");
    assert_eq!(differing, 0);
}
