//! `--ssp FILE` on .ssp files written here around the fixture FMUs (tests/fixture/fixture.c):
//! the .ssd's instance names (one FMU twice), its connections, inline and .ssv bindings,
//! `--parameter-set`, the grid from the file, and every refusal as one line naming the file,
//! the element and the rule.

mod common;

use std::io::Write;
use std::path::PathBuf;

use common::{fixture_fmu, run, scratch, Csv};

const NS: &str = r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="https://opensimulationplatform.com/xsd/OspModelDescription""#;

/// G1 (Gain) -> P (Plant) -> G2 (the same Gain FMU again): G1 closes the loop, G2 watches.
fn ssd() -> String {
    let g1 = gain("G1", r#" type="application/x-fmu-sharedlibrary""#, "g1");
    let g2 = gain("G2", "", "g2");
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="twice">
  <ssd:System name="twice">
    <ssd:Elements>
{g1}      <ssd:Component name="P" source="resources/Plant.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="plant-setup">
                <ssv:Parameters>
                  <ssv:Parameter name="a"><ssv:Real value="0.5"/></ssv:Parameter>
                  <ssv:Parameter name="substeps"><ssv:Integer value="4"/></ssv:Parameter>
                  <ssv:Parameter name="x"><ssv:Real value="-0.25"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
{g2}    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="P" startConnector="x" endElement="G1" endConnector="x"/>
      <ssd:Connection startElement="G1" startConnector="u" endElement="P" endConnector="u"/>
      <ssd:Connection startElement="P" startConnector="x" endElement="G2" endConnector="x"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    )
}

/// A component of the Gain FMU (input x, output u) named `name`, with `attrs` after the name
/// and its gain from parameters/`ssv`.ssv; a line of its own.
fn gain(name: &str, attrs: &str, ssv: &str) -> String {
    format!(
        r#"      <ssd:Component name="{name}"{attrs} source="resources/Gain.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="u" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="parameters/{ssv}.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
"#
    )
}

fn ssv(name: &str, body: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet {NS} version="1.0" name="{name}">
  <ssv:Parameters>
    {body}
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

fn g1() -> String {
    ssv(
        "g1",
        r#"<ssv:Parameter name="g"><ssv:Real value="2"/></ssv:Parameter>"#,
    )
}

fn g2() -> String {
    ssv(
        "g2",
        r#"<ssv:Parameter name="g"><ssv:Real value="3"/></ssv:Parameter>"#,
    )
}

/// An .ssp in scratch directory `dir` with `ssd`, the two fixture FMUs and `files`.
fn archive(dir: &str, ssd: &str, files: &[(&str, String)]) -> PathBuf {
    archive_of(dir, ssd, files, ("Gain", "Plant"))
}

/// [`archive`] with the fixtures `(gain, plant)` as resources/Gain.fmu and resources/Plant.fmu
/// (`Gain3`, `Plant3`: the FMI 3.0 ones).
fn archive_of(dir: &str, ssd: &str, files: &[(&str, String)], fmus: (&str, &str)) -> PathBuf {
    let gain = std::fs::read(fixture_fmu(fmus.0)).unwrap();
    let plant = std::fs::read(fixture_fmu(fmus.1)).unwrap();
    let path = scratch(dir).join("system.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    let mut entries: Vec<(&str, Vec<u8>)> = vec![
        ("SystemStructure.ssd", ssd.as_bytes().to_vec()),
        ("resources/Gain.fmu", gain),
        ("resources/Plant.fmu", plant),
    ];
    entries.extend(files.iter().map(|(n, t)| (*n, t.as_bytes().to_vec())));
    for (name, bytes) in entries {
        zip.start_file(name, opts).unwrap();
        zip.write_all(&bytes).unwrap();
    }
    zip.finish().unwrap();
    path
}

fn standard(dir: &str) -> PathBuf {
    archive(
        dir,
        &ssd(),
        &[("parameters/g1.ssv", g1()), ("parameters/g2.ssv", g2())],
    )
}

/// Run `--ssp path extra... --out dir/out.csv`: (exit code, stdout, stderr, CSV path).
fn run_ssp(path: &std::path::Path, extra: &[&str]) -> (i32, String, String, PathBuf) {
    let out = path.with_file_name("out.csv");
    let mut args = vec!["--ssp", path.to_str().unwrap()];
    args.extend(extra);
    args.extend(["--out", out.to_str().unwrap()]);
    let (code, stdout, stderr) = run(&args);
    (code, stdout, stderr, out)
}

/// u_k = -g x_k then n Euler substeps of x' = -a x + u over h (the Gain first, Gauss-Seidel).
fn expected(x0: f64, a: f64, g: f64, n: i32, h: f64, steps: usize) -> Vec<f64> {
    let mut x = x0;
    let mut out = vec![x];
    for _ in 0..steps {
        let u = -g * x;
        for _ in 0..n {
            x += h / n as f64 * (-a * x + u);
        }
        out.push(x);
    }
    out
}

#[test]
fn a_system_of_fmi3_or_mixed_fmus_gives_the_same_rows_bit_for_bit() {
    let files = [("parameters/g1.ssv", g1()), ("parameters/g2.ssv", g2())];
    let mut results = Vec::new();
    for fmus in [
        ("Gain", "Plant"),
        ("Gain3", "Plant3"),
        ("Gain", "Plant3"),
        ("Gain3", "Plant"),
    ] {
        let dir = format!("ssp-fmi3-{}-{}", fmus.0, fmus.1);
        let path = archive_of(&dir, &ssd(), &files, fmus);
        let (code, stdout, stderr, out) = run_ssp(&path, &[]);
        assert_eq!(code, 0, "{fmus:?}:\n{stdout}\n{stderr}");
        assert!(stdout.contains("  G1.u -> P.u (Real)"), "{stdout}");
        results.push((fmus, std::fs::read_to_string(out).unwrap()));
    }
    let (_, fmi2) = &results[0];
    assert!(fmi2.lines().count() > 10, "{fmi2}");
    for (fmus, csv) in &results[1..] {
        assert_eq!(csv, fmi2, "{fmus:?} against FMI 2.0");
    }
}

#[test]
fn one_fmu_twice_under_two_instance_names() {
    let path = standard("ssp-twice");
    let (code, stdout, stderr, out) = run_ssp(&path, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    for line in [
        "loaded G1 (model 'fixture gain'",
        "loaded P (model 'fixture plant'",
        "loaded G2 (model 'fixture gain'",
        "connections (3):",
        "  P.x -> G1.x (Real)",
        "  G1.u -> P.u (Real)",
        "  P.x -> G2.x (Real)",
        "completed 50 Gauss-Seidel steps of 0.01 s to t = 0.5",
    ] {
        assert!(stdout.contains(line), "no '{line}' in:\n{stdout}");
    }
    // Each instance under its own name, to the FMU's logger too.
    assert!(stderr.contains("[G2] fmi2OK"), "{stderr}");
    let csv = Csv::read(&out);
    assert_eq!(
        csv.header,
        [
            "time",
            "G1.u",
            "G1.x",
            "P.x",
            "P.negative",
            "P.u",
            "G2.u",
            "G2.x"
        ]
    );
    assert_eq!(csv.rows.len(), 51, "stop 0.5 and step 0.01 from the file");
    let x = csv.col("P.x");
    let want = expected(-0.25, 0.5, 2.0, 4, 0.01, 50);
    for (k, (a, b)) in x.iter().zip(&want).enumerate() {
        assert!((a - b).abs() <= 1e-15, "row {k}: P.x {a} vs {b}");
    }
    // G2 (g = 3 from its own set) stepped after P sees x_(k+1); G1 (g = 2) saw x_k.
    let (g1, g2) = (csv.col("G1.u"), csv.col("G2.u"));
    for k in 1..x.len() {
        assert_eq!(g1[k], -2.0 * x[k - 1], "row {k}: G1.u");
        assert_eq!(g2[k], -3.0 * x[k], "row {k}: G2.u");
    }
}

#[test]
fn the_grid_and_the_algorithm_come_from_the_file_unless_given() {
    let path = standard("ssp-grid");
    let rows = |extra: &[&str]| {
        let (code, stdout, stderr, out) = run_ssp(&path, extra);
        assert_eq!(code, 0, "{extra:?}: {stdout}\n{stderr}");
        (stdout, Csv::read(&out))
    };
    let (stdout, _) = rows(&[]);
    assert!(
        stdout.contains("completed 50 Jacobi steps of 0.01 s to t = 0.5"),
        "Jacobi is the default with --ssp:\n{stdout}"
    );
    let (_, csv) = rows(&["--stop", "0.2", "--quiet"]);
    assert_eq!(csv.rows.len(), 21);
    let (_, csv) = rows(&["--step", "0.05", "--start", "0.1", "--quiet"]);
    let want: Vec<f64> = (0..9).map(|k| 0.1 + k as f64 * 0.05).collect();
    assert_eq!(csv.col("time"), want);
}

#[test]
fn parameter_sets_select_bindings_and_set_applies_last() {
    let path = standard("ssp-sets");
    let (code, _, stderr, out) = run_ssp(&path, &["--parameter-set", "g2", "--quiet"]);
    assert_eq!(code, 0, "{stderr}");
    let csv = Csv::read(&out);
    // plant-setup and g1 are left out: x starts at its declared 1, G1 keeps g = 1.
    assert_eq!(csv.col("P.x")[0], 1.0);
    assert_eq!(csv.col("G1.u")[0], -1.0);
    assert_eq!(csv.col("G2.u")[0], -3.0);
    let (code, _, stderr, out) = run_ssp(&path, &["--set", "G2.g=5", "P.x=0.5", "--quiet"]);
    assert_eq!(code, 0, "{stderr}");
    let csv = Csv::read(&out);
    assert_eq!((csv.col("P.x")[0], csv.col("G2.u")[0]), (0.5, -2.5));
}

/// One refusal: the exit code and one error line (beside what the FMUs logged), which must
/// contain every `want`.
fn refused(path: &std::path::Path, extra: &[&str], code: i32, want: &[&str]) {
    let (got, stdout, stderr, out) = run_ssp(path, extra);
    assert_eq!(got, code, "{extra:?}\nstdout: {stdout}\nstderr: {stderr}");
    let errors: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("error: "))
        .collect();
    assert_eq!(errors.len(), 1, "one error line: {stderr}");
    println!("{}", errors[0]);
    for w in want {
        assert!(errors[0].contains(w), "no '{w}' in: {stderr}");
    }
    assert!(!out.exists(), "a refused run wrote {}", out.display());
}

#[test]
fn bad_command_lines_and_files_are_refused() {
    let path = standard("ssp-refusals");
    let p = path.to_str().unwrap();
    refused(
        &path,
        &["--fmu", p],
        2,
        &["--ssp and --fmu exclude each other"],
    );
    refused(
        &path,
        &["--parameter-set", "nope"],
        1,
        &[
            p,
            "--parameter-set nope: no parameter set of that name is bound in the .ssd (bound: g1, plant-setup, g2)",
        ],
    );
    let missing = path.with_file_name("missing.ssp");
    refused(&missing, &[], 1, &["missing.ssp: no such file"]);
    let not_zip = path.with_file_name("text.ssp");
    std::fs::write(&not_zip, "hello").unwrap();
    refused(&not_zip, &[], 1, &["text.ssp: not a zip archive"]);
}

/// Each (what is changed in the standard .ssd, what stderr must say).
#[test]
fn bad_system_structures_are_refused_by_element_and_rule() {
    let cases: &[(&str, &str, &str)] = &[
        (r#"stopTime="0.5">"#, r#"stopTime="0.5"></ssd:Units>"#, "SystemStructure.ssd: line 49: </ssd:Units> closes <ssd:DefaultExperiment>"),
        (r#"startElement="P" startConnector="x" endElement="G1""#, r#"startElement="Q" startConnector="x" endElement="G1""#,
         "SystemStructure.ssd: <ssd:Connection> (line 44): no component named 'Q' (components: G1, P, G2)"),
        (r#"startElement="G1" startConnector="u""#, r#"startElement="G1" startConnector="y""#,
         "<ssd:Connection> (line 45): component G1 declares no connector 'y'"),
        (r#"<ssd:Connector name="u" kind="output"><ssc:Real/></ssd:Connector>"#, r#"<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>"#,
         "<ssd:Connector> (line 8): component G1 has no variable 'y' in its FMU resources/Gain.fmu"),
        (r#"<ssd:Connector name="x" kind="input"><ssc:Real/></ssd:Connector>"#, r#"<ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>"#,
         "<ssd:Connector> (line 7): connector G1.x is declared output but the FMU declares it input"),
        (r#"<ssd:Connector name="u" kind="output"><ssc:Real/></ssd:Connector>"#, r#"<ssd:Connector name="u" kind="output"><ssc:Integer/></ssd:Connector>"#,
         "connector G1.u is declared Integer but the FMU declares it Real"),
        (r#"endElement="G2" endConnector="x""#, r#"endElement="G1" endConnector="x""#,
         "<ssd:Connection> (line 46): G1.x already has a connection (an input takes one)"),
        (r#"startElement="G1" startConnector="u" endElement="P" endConnector="u""#, r#"startElement="G2" startConnector="x" endElement="P" endConnector="u""#,
         "G2.x -> P.u: the start connector is of kind input, the end one of kind input: a connection goes from an output to an input"),
        (r#"name="G2" source="resources/Gain.fmu""#, r#"name="G1" source="resources/Gain.fmu""#,
         "<ssd:Component> (line 33): a second component named 'G1'"),
        (r#"name="G2" source="resources/Gain.fmu""#, r#"name="G2" source="../Gain.fmu""#,
         "<ssd:Component> (line 33): source=\"../Gain.fmu\" must be a relative path inside the .ssp without '..'"),
        (r#"name="G2" source="resources/Gain.fmu""#, r#"name="G2" source="resources/Other.fmu""#,
         "source=\"resources/Other.fmu\": no such entry in the archive"),
        (r#"name="G2" source="resources/Gain.fmu""#, r#"name="G.2" source="resources/Gain.fmu""#,
         "component name 'G.2' cannot name an instance"),
        (r#"<ssd:ParameterBinding source="parameters/g2.ssv"/>"#, r#"<ssd:ParameterBinding source="parameters/g3.ssv"/>"#,
         "<ssd:ParameterBinding> (line 39): parameters/g3.ssv: no such entry in the archive"),
        (r#"<ssd:ParameterBinding source="parameters/g2.ssv"/>"#, r#"<ssd:ParameterBinding source="parameters/g2.ssv" prefix="G2."/>"#,
         "<ssd:ParameterBinding> (line 39): the prefix attribute is not supported"),
        (r#"<ssv:Integer value="4"/>"#, r#"<ssv:Real value="4"/>"#,
         "SystemStructure.ssd: <ssv:Parameter> (line 25) (parameter set plant-setup): P.substeps is declared Integer, the set gives it a value of type Real"),
        (r#"<ssv:Real value="-0.25"/>"#, r#"<ssv:Real value="minus a quarter"/>"#,
         "(parameter set plant-setup): P.x: 'minus a quarter' is not a Real number"),
        (r#"<ssd:Elements>"#, r#"<ssd:Elements><ssd:System name="inner"/>"#,
         "<ssd:System> (line 4): <ssd:System> inside <ssd:Elements> (line 4) is not supported by cosim-master"),
        (r#"<osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>"#, "",
         "SystemStructure.ssd gives no step size (OSP FixedStepAlgorithm baseStepSize): pass --step"),
        (r#"stopTime="0.5""#, r#"stopTime="later""#, "<ssd:DefaultExperiment> (line 49): stopTime=\"later\" is not a finite number"),
    ];
    let mut k = 0;
    for (from, to, want) in cases {
        k += 1;
        let text = ssd();
        assert!(text.contains(from), "case {k}: no '{from}' in the .ssd");
        let bad = text.replacen(from, to, 1);
        let path = archive(
            &format!("ssp-bad-{k}"),
            &bad,
            &[("parameters/g1.ssv", g1()), ("parameters/g2.ssv", g2())],
        );
        refused(&path, &[], 1, &[path.to_str().unwrap(), want]);
    }
}

#[test]
fn bad_parameter_files_are_refused_by_element_and_rule() {
    let cases = [
        (
            ssv("g1", r#"<ssv:Parameter name="k"><ssv:Real value="2"/></ssv:Parameter>"#),
            "parameters/g1.ssv: <ssv:Parameter> (line 4) (parameter set g1): component G1 has no variable 'k'",
        ),
        (
            ssv("g1", r#"<ssv:Parameter name="g"><ssv:Boolean value="true"/></ssv:Parameter>"#),
            "G1.g is declared Real, the set gives it a value of type Boolean",
        ),
        (
            ssv("g1", r#"<ssv:Parameter name="g"><ssv:Real value="2"/>"#),
            "parameters/g1.ssv: line 5: </ssv:Parameters> closes <ssv:Parameter>",
        ),
        (
            g1().replace("ssv:ParameterSet", "ssv:ParameterValues"),
            "parameters/g1.ssv: <ssv:ParameterValues> (line 2): the root element must be ssv:ParameterSet",
        ),
    ];
    for (k, (text, want)) in cases.into_iter().enumerate() {
        let path = archive(
            &format!("ssp-bad-ssv-{k}"),
            &ssd(),
            &[("parameters/g1.ssv", text), ("parameters/g2.ssv", g2())],
        );
        refused(&path, &[], 1, &[want]);
    }
}

#[test]
fn ssp_options_parse() {
    use cosim_master::cli::{parse, Algorithm, Command, GivenGrid, SspArgs};
    let args = |line: &str| match parse(line.split_whitespace()) {
        Ok(Command::Run(a)) => Ok(a),
        Ok(Command::Help) => panic!("help"),
        Err(e) => Err(e.to_string()),
    };
    let a = args("--ssp s.ssp --parameter-set a b --parameter-set=c --stop 2 --out r.csv").unwrap();
    assert_eq!(
        a.ssp.as_deref(),
        Some(&SspArgs {
            file: "s.ssp".into(),
            parameter_sets: vec!["a".into(), "b".into(), "c".into()],
            grid: GivenGrid {
                start: None,
                step: None,
                stop: Some(2.0),
            },
        })
    );
    assert_eq!(
        a.algorithm,
        Algorithm::Jacobi,
        "jacobi by default with --ssp"
    );
    let a = args("--ssp s.ssp --algorithm gs --out r.csv").unwrap();
    assert_eq!(a.algorithm, Algorithm::GaussSeidel);
    let a = args("--fmu a.fmu --step 1 --stop 2 --out r.csv").unwrap();
    assert_eq!((a.ssp, a.algorithm), (None, Algorithm::GaussSeidel));
    for (line, want) in [
        (
            "--ssp s.ssp --fmu a.fmu --out r.csv",
            "--ssp and --fmu exclude each other (the .ssp holds its FMUs)",
        ),
        ("--ssp s.ssp --ssp t.ssp --out r.csv", "--ssp given twice"),
        ("--ssp s.ssp", "--out is required"),
        (
            "--fmu a.fmu --step 1 --stop 2 --parameter-set a --out r.csv",
            "--parameter-set needs --ssp",
        ),
        ("--out r.csv", "at least one --fmu (or --ssp) is required"),
    ] {
        assert_eq!(args(line).unwrap_err(), want, "{line}");
    }
}
