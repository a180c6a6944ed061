//! target/ssp/<experiment>.ssp: the paper's experiments (experiments/paper.json) as SSP 1.0
//! files, written from the FMUs' declarations (model_description::ssp) with the .fmu files of
//! target/fmu inside.

use std::io::Write;
use std::path::Path;

use model_description::ssp::{paper_experiments, Interface, System, TIMING};

fn zip_system(path: &Path, system: &System, fmu_dir: &Path) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut entries: Vec<(String, Vec<u8>)> = system
        .files()
        .map_err(|e| format!("{}: {e}", system.name))?
        .into_iter()
        .map(|(name, text)| (name, text.into_bytes()))
        .collect();
    for c in &system.components {
        let fmu = fmu_dir.join(format!("{}.fmu", c.interface.model_identifier));
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((c.source(), bytes));
    }
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// Writes every experiment's .ssp and a README on their timing into `target/ssp`, from the
/// interfaces the FMU crates' describe programs printed.
pub fn write_ssp_files(target: &Path, interfaces: &[Interface]) -> Result<(), String> {
    let out_dir = target.join("ssp");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let of = |id: &str| {
        interfaces
            .iter()
            .find(|i| i.model_identifier == id)
            .cloned()
            .ok_or_else(|| format!("no FMU crate describes {id}"))
    };
    let mut names = Vec::new();
    for system in paper_experiments(&of)? {
        let path = out_dir.join(format!("{}.ssp", system.name));
        zip_system(&path, &system, &target.join("fmu"))?;
        println!("fmu-pack: {} -> {}", system.name, path.display());
        names.push(system.name);
    }
    let readme = format!(
        "# SSP files of the paper's experiments\n\n{}\n\nTiming: {TIMING}\n",
        names
            .iter()
            .map(|n| format!("- `{n}.ssp`"))
            .collect::<Vec<_>>()
            .join("\n")
    );
    std::fs::write(out_dir.join("README.md"), readme).map_err(|e| e.to_string())
}
