//! Writing one .fmu: modelDescription.xml, documentation/index.html and one library per platform.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::describe::Texts;

/// A library to put into the archive under `entry` (binaries/<folder>/<id>.<ext>).
pub struct Binary {
    pub entry: String,
    pub file: PathBuf,
}

pub fn write_fmu(path: &Path, texts: &Texts, binaries: &[Binary]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let text = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, bytes: &[u8], options| -> Result<(), String> {
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", texts.xml.as_bytes(), text)?;
    add("documentation/index.html", texts.html.as_bytes(), text)?;
    for b in binaries {
        let bytes = std::fs::read(&b.file).map_err(|e| format!("{}: {e}", b.file.display()))?;
        add(&b.entry, &bytes, text.unix_permissions(0o755))?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}
