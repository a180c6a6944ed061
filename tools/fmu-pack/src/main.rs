//! `cargo run --release -p fmu-pack [-- --all-platforms]`: builds every FMU crate of the
//! workspace (each cdylib that depends on the `fmi-export` runtime) and writes
//! target/fmu/<modelIdentifier>.fmu (FMI 2.0) and target/fmu/fmi3/<modelIdentifier>.fmu (FMI 3.0,
//! the same libraries) with modelDescription.xml and documentation/index.html (printed
//! by the crate's own `*-describe` program from its declarations) and one stripped library per
//! platform. By default only the host platform (fast); `--all-platforms` cross-builds linux64
//! (glibc 2.17), win64, darwin64, aarch64-darwin and aarch64-linux (see platforms.rs), and writes
//! target/fmu/aarch64-linux-fmi2/ (the aarch64 library under binaries/linux64, where FMI 2.0
//! importers on aarch64 Linux look). target/fmu/platforms.json records what was built and why a
//! platform was skipped, for the tests.
#![forbid(unsafe_code)]

mod archive;
mod cargo_build;
mod describe;
mod macos_sdk;
mod platforms;
mod ssp;
mod universal;
mod workspace;

use std::path::{Path, PathBuf};

use archive::{Binary, Version};
use model_description::ssp::Interface;
use platforms::Platform;
use workspace::Workspace;

/// A platform's outcome: the folder holding its built libraries, or why it was skipped.
#[derive(Clone)]
struct Built {
    platform: Platform,
    result: Result<PathBuf, String>,
    /// Why the host's own build stands in for the cross build of the same platform.
    fallback: Option<String>,
}

const USAGE: &str = "usage: fmu-pack [--all-platforms]";

fn all_platforms_requested() -> Result<bool, String> {
    let mut all = false;
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--all-platforms" => all = true,
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other}; {USAGE}")),
        }
    }
    Ok(all)
}

/// Every platform; where a cross tool is missing the platform is skipped, except the host's,
/// whose native build (newer glibc) stands in so the FMUs still load here.
fn build_all(ws: &Workspace, host: Built) -> Result<Vec<Built>, String> {
    let mut built = Vec::new();
    for p in platforms::ALL {
        let b = match cargo_build::missing_tool(ws, &p) {
            None => Built {
                platform: p,
                result: Ok(cargo_build::build_target(ws, &p)?),
                fallback: None,
            },
            Some(reason) if p.folder == host.platform.folder => Built {
                fallback: Some(reason),
                ..host.clone()
            },
            Some(reason) => Built {
                platform: p,
                result: Err(reason),
                fallback: None,
            },
        };
        built.push(b);
    }
    Ok(built)
}

/// The library built for `folder`'s platform, if it was built.
fn library_of(built: &[Built], folder: &str, c: &workspace::FmuCrate) -> Option<PathBuf> {
    let b = built.iter().find(|b| b.platform.folder == folder)?;
    Some(cargo_build::library(
        b.result.as_ref().ok()?,
        &b.platform,
        c,
    ))
}

fn binaries(
    ws: &Workspace,
    built: &[Built],
    c: &workspace::FmuCrate,
    id: &str,
) -> Result<Vec<Binary>, String> {
    let arm64 = library_of(built, "aarch64-darwin", c);
    let mut out = Vec::new();
    for b in built {
        let Ok(dir) = &b.result else {
            continue;
        };
        let file = cargo_build::library(dir, &b.platform, c);
        let file = match (b.platform.folder, &arm64) {
            ("darwin64", Some(arm64)) => universal_dylib(ws, id, &file, arm64)?,
            _ => file,
        };
        out.push(Binary {
            entry: b.platform.entry(id),
            file,
        });
    }
    Ok(out)
}

/// The libraries of an FMI 3.0 archive: one per platform under its <arch>-<sys> folder, the
/// macOS ones thin (FMI 3.0 has a folder for each architecture).
fn binaries_fmi3(built: &[Built], c: &workspace::FmuCrate, id: &str) -> Vec<Binary> {
    built
        .iter()
        .filter_map(|b| {
            Some(Binary {
                entry: b.platform.entry_fmi3(id),
                file: cargo_build::library(b.result.as_ref().ok()?, &b.platform, c),
            })
        })
        .collect()
}

/// binaries/darwin64 holds x86_64 and arm64 in one file (target/universal/<id>.dylib), so FMI
/// 2.0 importers on Apple silicon, which look only there, load it natively.
fn universal_dylib(
    ws: &Workspace,
    id: &str,
    x86_64: &Path,
    arm64: &Path,
) -> Result<PathBuf, String> {
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let (x, a) = (read(x86_64)?, read(arm64)?);
    let (xn, an) = (x86_64.display().to_string(), arm64.display().to_string());
    let fat = universal::universal(&[(&xn, &x), (&an, &a)])?;
    let dir = ws.target.join("universal");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{id}.dylib"));
    std::fs::write(&path, fat).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// The aarch64 library again under binaries/linux64, for FMI 2.0 importers on aarch64 Linux.
fn aarch64_linux_fmi2(built: &[Built], c: &workspace::FmuCrate, id: &str) -> Option<Vec<Binary>> {
    Some(vec![Binary {
        entry: format!("binaries/linux64/{id}.so"),
        file: library_of(built, "aarch64-linux", c)?,
    }])
}

fn write_manifest(out_dir: &Path, built: &[Built]) -> Result<(), String> {
    let mut m = serde_json::Map::new();
    for b in built {
        let entry = match &b.result {
            Ok(_) => serde_json::json!({
                "built": true,
                "target": b.platform.target_arg(),
                "fallback": b.fallback,
            }),
            Err(reason) => serde_json::json!({"built": false, "reason": reason}),
        };
        m.insert(b.platform.folder.to_string(), entry);
    }
    let path = out_dir.join("platforms.json");
    let text = serde_json::to_string_pretty(&m).map_err(|e| e.to_string())?;
    std::fs::write(&path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))
}

fn report(built: &[Built]) {
    for b in built {
        if let Some(reason) = &b.fallback {
            eprintln!(
                "fmu-pack: WARNING: {} IS THE HOST BUILD ({}), NOT THE CROSS BUILD: {reason}",
                b.platform.folder,
                b.platform.target_arg()
            );
        }
        if let Err(reason) = &b.result {
            eprintln!(
                "fmu-pack: WARNING: {} NOT BUILT, the .fmu files lack binaries/{}: {reason}",
                b.platform.folder, b.platform.folder
            );
        }
    }
}

/// Writes the .fmu files; returns each FMU's interface (for the SSP files).
fn pack(ws: &Workspace, host_dir: &Path, built: &[Built]) -> Result<Vec<Interface>, String> {
    let out_dir = ws.target.join("fmu");
    let variant_dir = out_dir.join("aarch64-linux-fmi2");
    let fmi3_dir = out_dir.join("fmi3");
    std::fs::create_dir_all(&fmi3_dir).map_err(|e| e.to_string())?;
    let mut interfaces = Vec::new();
    for c in &ws.crates {
        let texts = describe::texts(host_dir, c)?;
        let id = texts.model_identifier.clone();
        let path = out_dir.join(format!("{id}.fmu"));
        let icon = c.dir.join("doc").join("model.png");
        archive::write_fmu(
            &path,
            Version::Fmi2,
            &texts,
            &icon,
            &binaries(ws, built, c, &id)?,
        )?;
        println!("fmu-pack: {} -> {}", c.package, path.display());
        let path3 = fmi3_dir.join(format!("{id}.fmu"));
        archive::write_fmu(
            &path3,
            Version::Fmi3,
            &texts,
            &icon,
            &binaries_fmi3(built, c, &id),
        )?;
        println!("fmu-pack: {} (FMI 3.0) -> {}", c.package, path3.display());
        if let Some(bins) = aarch64_linux_fmi2(built, c, &id) {
            std::fs::create_dir_all(&variant_dir).map_err(|e| e.to_string())?;
            let path = variant_dir.join(format!("{id}.fmu"));
            archive::write_fmu(&path, Version::Fmi2, &texts, &icon, &bins)?;
            println!(
                "fmu-pack: {} (aarch64 Linux, FMI 2.0 importers) -> {}",
                c.package,
                path.display()
            );
        }
        interfaces.push(texts.interface);
    }
    write_manifest(&out_dir, built)?;
    Ok(interfaces)
}

fn run() -> Result<(), String> {
    let all = all_platforms_requested()?;
    let ws = workspace::discover()?;
    let host_dir = cargo_build::build_host(&ws)?;
    let host = Built {
        platform: platforms::host()?,
        result: Ok(host_dir.clone()),
        fallback: None,
    };
    let built = if all {
        build_all(&ws, host)?
    } else {
        vec![host]
    };
    let interfaces = pack(&ws, &host_dir, &built)?;
    ssp::write_ssp_files(&ws.target, &interfaces)?;
    report(&built);
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-pack: {e}");
        std::process::exit(1);
    }
}
