//! Writing one .fmu: modelDescription.xml, the icon model.png, documentation/index.html and one
//! library per platform.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::describe::Texts;

/// A library to put into the archive under `entry` (binaries/<folder>/<id>.<ext>).
pub struct Binary {
    pub entry: String,
    pub file: PathBuf,
}

pub fn write_fmu(
    path: &Path,
    texts: &Texts,
    icon_file: &Path,
    binaries: &[Binary],
) -> Result<(), String> {
    let icon = std::fs::read(icon_file)
        .map_err(|e| format!("the FMU's icon {}: {e}", icon_file.display()))?;
    if !icon.starts_with(b"\x89PNG\r\n\x1a\n") {
        return Err(format!(
            "the FMU's icon {}: not a PNG file",
            icon_file.display()
        ));
    }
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
    add("model.png", &icon, text)?;
    add("documentation/index.html", texts.html.as_bytes(), text)?;
    for b in binaries {
        let bytes = std::fs::read(&b.file).map_err(|e| format!("{}: {e}", b.file.display()))?;
        add(&b.entry, &bytes, text.unix_permissions(0o755))?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}
