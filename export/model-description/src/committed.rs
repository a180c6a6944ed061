//! The committed modelDescription.xml of every FMU lives in this crate's folder (FMI 2.0) and
//! in its `fmi3` folder (FMI 3.0); the drift test of each FMU compares both with the XML its code
//! generates.

use std::path::PathBuf;

use crate::Description;

/// export/model-description/<modelIdentifier>.xml.
pub fn committed_path(model_identifier: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("{model_identifier}.xml"))
}

/// export/model-description/fmi3/<modelIdentifier>.xml.
pub fn committed_path_fmi3(model_identifier: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fmi3")
        .join(format!("{model_identifier}.xml"))
}

/// Compares the FMI 2.0 and FMI 3.0 XML of `d` with the committed files; with
/// UPDATE_MODEL_DESCRIPTION=1 in the environment it rewrites the committed files instead (then
/// review and commit the diff).
pub fn check_committed<S>(d: &Description<S>) -> Result<(), String> {
    let id = d.info.model_identifier;
    check_file(committed_path(id), &d.xml())?;
    check_file(committed_path_fmi3(id), &d.xml_fmi3())
}

fn check_file(path: PathBuf, generated: &str) -> Result<(), String> {
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some_and(|v| v == "1") {
        return std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "{}: {e} (run the tests with UPDATE_MODEL_DESCRIPTION=1 to create it)",
            path.display()
        )
    })?;
    if committed == generated {
        return Ok(());
    }
    let line = committed
        .lines()
        .zip(generated.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| committed.lines().count().min(generated.lines().count()));
    Err(format!(
        "{} differs from the XML the code generates, first at line {}:\n  committed: {}\n  generated: {}\n\
         If the interface change is intended, rerun with UPDATE_MODEL_DESCRIPTION=1 and commit the file.",
        path.display(),
        line + 1,
        committed.lines().nth(line).unwrap_or("<end of file>"),
        generated.lines().nth(line).unwrap_or("<end of file>")
    ))
}
