//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The robot's state names, in the order the FMUs declare them.
pub const STATES: [&str; 8] = [
    "theta",
    "psi",
    "beta",
    "xi",
    "theta_dot",
    "psi_dot",
    "beta_dot",
    "xi_dot",
];

/// The master binary built by cargo for these tests.
pub fn master() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cosim-master"))
}

/// Run the master, returning (exit code, stdout, stderr).
pub fn run(args: &[&str]) -> (i32, String, String) {
    let Output {
        status,
        stdout,
        stderr,
    } = master()
        .args(args)
        .output()
        .expect("cannot run cosim-master");
    (
        status.code().unwrap_or(-1),
        String::from_utf8_lossy(&stdout).into_owned(),
        String::from_utf8_lossy(&stderr).into_owned(),
    )
}

/// Run the master on `fmus` (`--fmu` each) with `--step`, `--stop`, then `extra`, writing its CSV
/// into a fresh scratch directory `dir`: (exit code, stdout, stderr, CSV path).
pub fn simulate(
    dir: &str,
    fmus: &[&str],
    step: &str,
    stop: &str,
    extra: &[&str],
) -> (i32, String, String, PathBuf) {
    let out = scratch(dir).join("out.csv");
    let mut args: Vec<&str> = fmus.iter().flat_map(|f| ["--fmu", f]).collect();
    args.extend(["--step", step, "--stop", stop]);
    args.extend(extra);
    args.extend(["--out", out.to_str().unwrap()]);
    let (code, stdout, stderr) = run(&args);
    (code, stdout, stderr, out)
}

/// A scratch directory under target/ (removed first if it exists).
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A parsed result CSV.
pub struct Csv {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Csv {
    pub fn read(path: &Path) -> Csv {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .expect("empty CSV")
            .split(',')
            .map(str::to_owned)
            .collect();
        let rows: Vec<Vec<f64>> = lines
            .map(|l| {
                l.split(',')
                    .map(|x| {
                        x.parse::<f64>()
                            .unwrap_or_else(|_| panic!("bad number '{x}'"))
                    })
                    .collect()
            })
            .collect();
        for r in &rows {
            assert_eq!(r.len(), header.len(), "row width differs from header");
        }
        Csv { header, rows }
    }

    pub fn col(&self, name: &str) -> Vec<f64> {
        let i = self
            .header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

/// The directory where fmu-pack writes the project's FMUs (override: COSIM_FMU_DIR).
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("COSIM_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"))
}

/// Path of a project FMU; the test fails, naming the command that builds it, if it is missing.
pub fn project_fmu(name: &str) -> PathBuf {
    let p = fmu_dir().join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} not found: build the FMUs first with `cargo run --release -p fmu-pack` (or point \
         $COSIM_FMU_DIR at a folder that holds them)",
        p.display()
    );
    p
}

const PLANT_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fixture plant" guid="{fixture-Plant}" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Plant" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="2" causality="parameter" variability="fixed" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="limit" valueReference="3" causality="parameter" variability="fixed"><Real start="1e9"/></ScalarVariable>
    <ScalarVariable name="substeps" valueReference="10" causality="parameter" variability="fixed"><Integer start="10"/></ScalarVariable>
    <ScalarVariable name="negative" valueReference="20" causality="output" variability="discrete"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/><Unknown index="6" dependencies=""/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

const GAIN_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fixture gain" guid="{fixture-Gain}" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Gain" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="g" valueReference="2" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

/// PLANT_XML as FMI 3.0 (the same names and value references, plus the independent `time`).
const PLANT3_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="fixture plant" instantiationToken="{fixture-Plant}" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Plant" canHandleVariableCommunicationStepSize="true" mightReturnEarlyFromDoStep="true"/>
  <ModelVariables>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="1"/>
    <Float64 name="u" valueReference="1" causality="input" variability="continuous" start="0"/>
    <Float64 name="a" valueReference="2" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="limit" valueReference="3" causality="parameter" variability="fixed" start="1e9"/>
    <Int32 name="substeps" valueReference="10" causality="parameter" variability="fixed" start="10"/>
    <Boolean name="negative" valueReference="20" causality="output" variability="discrete"/>
    <Float64 name="time" valueReference="30" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/><Output valueReference="20"/>
  </ModelStructure>
</fmiModelDescription>
"#;

/// GAIN_XML as FMI 3.0.
const GAIN3_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="fixture gain" instantiationToken="{fixture-Gain}" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Gain" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="30" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="input" variability="continuous" start="0"/>
    <Float64 name="u" valueReference="1" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="g" valueReference="2" causality="parameter" variability="fixed" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>
"#;

/// The names of [`odd_names_xml`]'s variables x, u, negative and a, in that order.
pub const ODD_NAMES: [&str; 4] = ["A[1,2]", "say \"hi\"", "two\nlines", "a,b"];

/// PLANT_XML with the variables x, u, negative and a renamed to [`ODD_NAMES`].
fn odd_names_xml() -> String {
    PLANT_XML
        .replace("name=\"x\"", "name=\"A[1,2]\"")
        .replace("name=\"u\"", "name=\"say &quot;hi&quot;\"")
        .replace("name=\"negative\"", "name=\"two&#10;lines\"")
        .replace("name=\"a\"", "name=\"a,b\"")
}

/// Build the fixture FMU `Plant`, `OddNames` (Plant's, see [`ODD_NAMES`]), `Gain` or
/// `GainWithoutDoStep` (Gain's library without fmi2DoStep) from tests/fixture/fixture.c, or
/// `Plant3` and `Gain3` (the same as FMI 3.0 FMUs, modelIdentifiers Plant and Gain) from
/// tests/fixture/fixture3.c, with the system C compiler (`cc`), once per test process; a test fails if it cannot be built
/// (scripts/setup.sh installs gcc).
pub fn fixture_fmu(name: &str) -> PathBuf {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    // Tests run in parallel threads: build each fixture once, never while another test reads it.
    static BUILT: OnceLock<Mutex<HashMap<String, PathBuf>>> = OnceLock::new();
    let mut built = BUILT.get_or_init(Default::default).lock().unwrap();
    built
        .entry(name.to_owned())
        .or_insert_with(|| build_fixture(name))
        .clone()
}

fn build_fixture(name: &str) -> PathBuf {
    let fmi3 = name.ends_with('3');
    // (defines, modelDescription.xml, model identifier)
    let (defines, xml, id): (&[&str], _, _) = match name {
        "Plant3" => (&["FIXTURE_PLANT"], PLANT3_XML.to_owned(), "Plant"),
        "Gain3" => (&["FIXTURE_GAIN"], GAIN3_XML.to_owned(), "Gain"),
        "Plant" => (&["FIXTURE_PLANT"], PLANT_XML.to_owned(), "Plant"),
        // Plant's library under names a CSV must quote.
        "OddNames" => (&["FIXTURE_PLANT"], odd_names_xml(), "Plant"),
        "Gain" => (&["FIXTURE_GAIN"], GAIN_XML.to_owned(), "Gain"),
        "GainWithoutDoStep" => (
            &["FIXTURE_GAIN", "FIXTURE_NO_DO_STEP"],
            GAIN_XML.to_owned(),
            "Gain",
        ),
        _ => panic!("unknown fixture {name}"),
    };
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fixture-fmus");
    std::fs::create_dir_all(&dir).unwrap();
    // Unique temporary names, renamed into place: safe if two test processes build at once.
    let pid = std::process::id();
    let so = dir.join(format!("{name}.{pid}.so"));
    let source = if fmi3 { "fixture3.c" } else { "fixture.c" };
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixture")
        .join(source);
    let status = Command::new("cc")
        .args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden"])
        .args(defines.iter().map(|d| format!("-D{d}")))
        .arg(format!("-DFIXTURE_NAME=\"{id}\""))
        .arg("-o")
        .arg(&so)
        .arg(&src)
        .arg("-lm")
        .status();
    match status {
        Ok(s) if s.success() => {}
        other => panic!(
            "cannot compile the fixture FMU {name} from {} with cc ({other:?}): a C compiler is \
             needed (scripts/setup.sh installs it)",
            src.display()
        ),
    }
    let fmu = dir.join(format!("{name}.fmu"));
    let tmp = dir.join(format!("{name}.{pid}.fmu.tmp"));
    let file = std::fs::File::create(&tmp).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    zip.start_file("modelDescription.xml", opts).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    // FMI 2.0's platform folder, or FMI 3.0's platform tuple.
    let platform = if fmi3 { "x86_64-linux" } else { "linux64" };
    zip.start_file(format!("binaries/{platform}/{id}.so"), opts)
        .unwrap();
    zip.write_all(&std::fs::read(&so).unwrap()).unwrap();
    zip.finish().unwrap();
    let _ = std::fs::remove_file(&so);
    std::fs::rename(&tmp, &fmu).unwrap();
    fmu
}
