//! `cargo run --release -p fmu-pack`: builds every FMU crate of the workspace (each cdylib that
//! depends on the `fmu` runtime) in release mode and writes target/fmu/<modelIdentifier>.fmu with
//! modelDescription.xml (taken from the built library itself, so binary and XML cannot disagree),
//! binaries/linux64/<modelIdentifier>.so and documentation/index.html.
#![forbid(unsafe_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use fmu_host::Library;

mod ssp;

struct FmuCrate {
    package: String,
    lib_name: String,
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn metadata() -> Result<(Vec<FmuCrate>, PathBuf), String> {
    let out = Command::new(cargo())
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?;
    let target = PathBuf::from(
        meta["target_directory"]
            .as_str()
            .ok_or("no target_directory")?,
    );
    let mut crates = Vec::new();
    for p in meta["packages"].as_array().ok_or("no packages")? {
        let uses_runtime = p["dependencies"]
            .as_array()
            .is_some_and(|d| d.iter().any(|d| d["name"] == "fmu"));
        let cdylib = p["targets"].as_array().and_then(|ts| {
            ts.iter().find(|t| {
                t["crate_types"]
                    .as_array()
                    .is_some_and(|c| c.iter().any(|c| c == "cdylib"))
            })
        });
        if let (true, Some(t)) = (uses_runtime, cdylib) {
            crates.push(FmuCrate {
                package: p["name"].as_str().unwrap_or_default().to_string(),
                lib_name: t["name"].as_str().unwrap_or_default().replace('-', "_"),
            });
        }
    }
    crates.sort_by(|a, b| a.package.cmp(&b.package));
    Ok((crates, target))
}

fn model_identifier(xml: &str) -> Result<String, String> {
    let key = "modelIdentifier=\"";
    let start = xml
        .find(key)
        .ok_or("no modelIdentifier in the model description")?
        + key.len();
    let end = xml[start..]
        .find('"')
        .ok_or("unterminated modelIdentifier")?
        + start;
    Ok(xml[start..end].to_string())
}

fn write_fmu(path: &Path, id: &str, xml: &str, html: &str, library: &Path) -> Result<(), String> {
    let binary = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{id}.so"), &binary),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (name, bytes) in entries {
        let opts = if name.ends_with(".so") {
            options.unix_permissions(0o755)
        } else {
            options
        };
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn run() -> Result<(), String> {
    let (crates, target) = metadata()?;
    if crates.is_empty() {
        return Err("no FMU crates found in the workspace".into());
    }
    let mut build = Command::new(cargo());
    build.args(["build", "--release", "--lib"]);
    for c in &crates {
        build.args(["-p", &c.package]);
    }
    let status = build
        .status()
        .map_err(|e| format!("cannot run cargo build: {e}"))?;
    if !status.success() {
        return Err("cargo build of the FMU crates failed".into());
    }
    let out_dir = target.join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    for c in &crates {
        let library = target.join("release").join(format!("lib{}.so", c.lib_name));
        let lib = Library::open(&library)?;
        let xml = lib.call_text_function("unicycle_fmu_model_description")?;
        let html = lib.call_text_function("unicycle_fmu_documentation")?;
        let id = model_identifier(&xml)?;
        let path = out_dir.join(format!("{id}.fmu"));
        write_fmu(&path, &id, &xml, &html, &library)?;
        println!("fmu-pack: {} -> {}", c.package, path.display());
    }
    ssp::write_ssp_files(&target)?;
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-pack: {e}");
        std::process::exit(1);
    }
}
