//! The FMU crates of the workspace, from `cargo metadata`: each package with a cdylib that
//! depends on the `fmi-export` runtime, and its `*-describe` program.

use std::path::PathBuf;
use std::process::Command;

pub struct FmuCrate {
    pub package: String,
    /// The library's crate name (underscored): lib<lib_name>.so and friends.
    pub lib_name: String,
    /// The bin that prints the FMU's modelIdentifier, XML and documentation.
    pub describe_bin: String,
    /// The package's folder, where the FMU's icon lies (`model.png` in its `doc` folder).
    pub dir: PathBuf,
}

pub struct Workspace {
    pub root: PathBuf,
    pub target: PathBuf,
    pub crates: Vec<FmuCrate>,
}

fn targets_of<'a>(p: &'a serde_json::Value, kind: &str) -> Vec<&'a serde_json::Value> {
    p["targets"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|t| {
            t["crate_types"]
                .as_array()
                .is_some_and(|c| c.iter().any(|c| c == kind))
        })
        .collect()
}

fn fmu_crate(p: &serde_json::Value) -> Result<Option<FmuCrate>, String> {
    let uses_runtime = p["dependencies"]
        .as_array()
        .is_some_and(|d| d.iter().any(|d| d["name"] == "fmi-export"));
    let Some(lib) = targets_of(p, "cdylib").first().copied() else {
        return Ok(None);
    };
    if !uses_runtime {
        return Ok(None);
    }
    let package = p["name"].as_str().unwrap_or_default().to_string();
    let describe_bin = targets_of(p, "bin")
        .into_iter()
        .filter_map(|t| t["name"].as_str())
        .find(|n| n.ends_with("-describe"))
        .ok_or_else(|| format!("FMU crate {package} has no *-describe bin"))?
        .to_string();
    let dir = p["manifest_path"]
        .as_str()
        .and_then(|m| std::path::Path::new(m).parent())
        .map(PathBuf::from)
        .ok_or_else(|| format!("cargo metadata gave no manifest_path for {package}"))?;
    Ok(Some(FmuCrate {
        dir,
        package,
        lib_name: lib["name"].as_str().unwrap_or_default().replace('-', "_"),
        describe_bin,
    }))
}

pub fn discover() -> Result<Workspace, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?;
    let dir = |key: &str| {
        meta[key]
            .as_str()
            .map(PathBuf::from)
            .ok_or(format!("cargo metadata gave no {key}"))
    };
    let mut crates = Vec::new();
    for p in meta["packages"].as_array().ok_or("no packages")? {
        crates.extend(fmu_crate(p)?);
    }
    if crates.is_empty() {
        return Err("no FMU crates found in the workspace".into());
    }
    crates.sort_by(|a, b| a.package.cmp(&b.package));
    Ok(Workspace {
        root: dir("workspace_root")?,
        target: dir("target_directory")?,
        crates,
    })
}
