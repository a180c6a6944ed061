//! The files a run writes: never an input FMU or each other, however spelled (a usage error
//! before anything is loaded or written); variable names quoted as RFC 4180 says; errors that
//! name the file at fault. Runs the fixture FMUs of tests/fixture/fixture.c.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use common::{fixture_fmu, master, scratch, ODD_NAMES};

/// Run the master in `dir`: (exit code, stdout, stderr).
fn run_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let Output {
        status,
        stdout,
        stderr,
    } = master().current_dir(dir).args(args).output().unwrap();
    (
        status.code().unwrap_or(-1),
        String::from_utf8_lossy(&stdout).into_owned(),
        String::from_utf8_lossy(&stderr).into_owned(),
    )
}

/// A private copy of the fixture `name` in a fresh scratch directory: (directory, FMU path).
fn fixture_copy(dir: &str, name: &str) -> (PathBuf, PathBuf) {
    let fixture = fixture_fmu(name);
    let dir = scratch(dir);
    let fmu = dir.join("Plant.fmu");
    std::fs::copy(fixture, &fmu).unwrap();
    (dir, fmu)
}

#[test]
fn an_output_that_is_an_input_fmu_or_the_other_output_is_a_usage_error() {
    let (dir, fmu) = fixture_copy("outputs-alias", "Plant");
    let bytes = std::fs::read(&fmu).unwrap();
    std::fs::create_dir(dir.join("sub")).unwrap();
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("Plant.fmu", dir.join("link.csv")).unwrap();
        std::fs::hard_link(&fmu, dir.join("hard.csv")).unwrap();
        // A dangling link: creating it would create r.csv.
        std::os::unix::fs::symlink("sub/../r.csv", dir.join("r-link.csv")).unwrap();
    }
    let abs = fmu.to_str().unwrap();
    let dotted = dir.join("sub/../Plant.fmu");
    // (--out, --initial-values, what stderr must say); run in `dir`, --fmu given absolute.
    let mut cases = vec![
        (
            "Plant.fmu",
            None,
            "--out Plant.fmu is the same file as --fmu",
        ),
        (abs, None, "is the same file as --fmu"),
        (dotted.to_str().unwrap(), None, "is the same file as --fmu"),
        (
            "./r.csv",
            Some("Plant.fmu"),
            "--initial-values Plant.fmu is the same file as --fmu",
        ),
        (
            "r.csv",
            Some("sub/../r.csv"),
            "--initial-values sub/../r.csv is the same file as --out r.csv",
        ),
    ];
    if cfg!(unix) {
        cases.extend([
            ("link.csv", None, "--out link.csv is the same file as --fmu"),
            ("hard.csv", None, "--out hard.csv is the same file as --fmu"),
            (
                "r.csv",
                Some("hard.csv"),
                "--initial-values hard.csv is the same file as --fmu",
            ),
            (
                "r-link.csv",
                Some("r.csv"),
                "--initial-values r.csv is the same file as --out",
            ),
        ]);
    }
    for (out, iv, message) in cases {
        let mut args = vec!["--fmu", abs, "--step", "0.1", "--stop", "1", "--out", out];
        args.extend(iv.iter().flat_map(|iv| ["--initial-values", iv]));
        let (code, stdout, stderr) = run_in(&dir, &args);
        let case = format!("--out {out} --initial-values {iv:?}");
        assert_eq!(code, 2, "{case}: stdout:\n{stdout}\nstderr:\n{stderr}");
        assert!(stderr.starts_with("error: "), "{case}: {stderr}");
        assert!(stderr.contains(message), "{case}: {stderr}");
        assert!(stdout.is_empty(), "{case}: loaded something: {stdout}");
        assert_eq!(
            std::fs::read(&fmu).unwrap(),
            bytes,
            "{case}: the FMU changed"
        );
        assert!(!dir.join("r.csv").exists(), "{case}: wrote r.csv");
    }
    // Distinct files next to it are fine.
    let (code, stdout, stderr) = run_in(
        &dir,
        &[
            "--fmu",
            abs,
            "--step",
            "0.1",
            "--stop",
            "1",
            "--out",
            "r.csv",
            "--initial-values",
            "sub/iv.csv",
        ],
    );
    assert_eq!(code, 0, "stdout:\n{stdout}\nstderr:\n{stderr}");
    assert_eq!(std::fs::read(&fmu).unwrap(), bytes);
}

/// The fields of an RFC 4180 file (LF or CRLF line ends), quotes removed.
fn rfc4180(text: &str) -> Vec<Vec<String>> {
    let (mut rows, mut row, mut field) = (Vec::new(), Vec::new(), String::new());
    let (mut quoted, mut chars) = (false, text.chars().peekable());
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') if field.is_empty() => quoted = true,
            (false, ',') => row.push(std::mem::take(&mut field)),
            (false, '\r') if chars.peek() == Some(&'\n') => {}
            (false, '\n') => {
                row.push(std::mem::take(&mut field));
                rows.push(std::mem::take(&mut row));
            }
            (false, c) => field.push(c),
        }
    }
    assert!(
        !quoted && field.is_empty() && row.is_empty(),
        "unterminated: {text:?}"
    );
    rows
}

#[test]
fn variable_names_with_commas_quotes_and_newlines_are_quoted_in_both_files() {
    let (dir, fmu) = fixture_copy("outputs-odd-names", "OddNames");
    let (out, iv) = (dir.join("r.csv"), dir.join("iv.csv"));
    let set = format!("Plant.{}=-0.25", ODD_NAMES[0]);
    let args = [
        "--fmu",
        fmu.to_str().unwrap(),
        "--step",
        "0.1",
        "--stop",
        "0.3",
        "--quiet",
        "--set",
        &set,
        "--out",
        out.to_str().unwrap(),
        "--initial-values",
        iv.to_str().unwrap(),
    ];
    let (code, stdout, stderr) = run_in(&dir, &args);
    assert_eq!(code, 0, "stdout:\n{stdout}\nstderr:\n{stderr}");
    let [x, u, negative, a] = ODD_NAMES.map(|n| format!("Plant.{n}"));
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with("time,\"Plant.A[1,2]\",\"Plant.two\nlines\",\"Plant.say \"\"hi\"\"\"\n"),
        "{text}"
    );
    let rows = rfc4180(&text);
    assert_eq!(rows[0], ["time", &x, &negative, &u]);
    assert_eq!(rows.len(), 5, "{text}");
    for row in &rows[1..] {
        assert_eq!(row.len(), 4, "{row:?}");
        // Numbers stay bare numbers, negative ones with their '-'.
        let x: f64 = row[1].parse().unwrap();
        assert!(
            row[1].starts_with('-') && x < 0.0 && row[2] == "1",
            "{row:?}"
        );
    }
    let text = std::fs::read_to_string(&iv).unwrap();
    let rows = rfc4180(&text);
    assert_eq!(rows[0], ["variable", "causality", "set", "value"]);
    let listed: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(listed, [&x, &a, "Plant.limit", "Plant.substeps"], "{text}");
    assert_eq!(rows[1][1..], ["output", "-0.25", "-0.25"]);
}

#[test]
fn a_bad_initial_values_path_is_named_and_out_is_left_alone() {
    let (dir, fmu) = fixture_copy("outputs-bad-iv", "Plant");
    let out = dir.join("r.csv");
    std::fs::write(&out, "an earlier result\n").unwrap();
    let iv = dir.join("no-such-dir/iv.csv");
    let run = |iv: &str| {
        run_in(
            &dir,
            &[
                "--fmu",
                fmu.to_str().unwrap(),
                "--step",
                "0.1",
                "--stop",
                "1",
                "--quiet",
                "--out",
                out.to_str().unwrap(),
                "--initial-values",
                iv,
            ],
        )
    };
    let (code, _, stderr) = run(iv.to_str().unwrap());
    assert_eq!(code, 1, "{stderr}");
    let want = format!(
        "error: cannot create {}: No such file or directory",
        iv.display()
    );
    assert!(stderr.contains(&want), "{stderr}");
    assert!(!stderr.contains("r.csv"), "{stderr}");
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "an earlier result\n"
    );
    // A file that cannot be written (the disk is full): named as well.
    if cfg!(target_os = "linux") {
        let (code, _, stderr) = run("/dev/full");
        assert_eq!(code, 1, "{stderr}");
        assert!(
            stderr.contains("error: cannot write /dev/full: No space left on device"),
            "{stderr}"
        );
        assert!(!stderr.contains("r.csv"), "{stderr}");
    }
}
