//! Writing one .fmu: modelDescription.xml, the icon (FMI 2.0: model.png; FMI 3.0:
//! terminalsAndIcons/icon.png and terminalsAndIcons.xml, the terminals), documentation/index.html and one library per platform.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::describe::Texts;

/// A library to put into the archive under `entry` (binaries/<folder>/<id>.<ext>).
pub struct Binary {
    pub entry: String,
    pub file: PathBuf,
}

/// Which standard's archive: its modelDescription.xml and where its icon goes.
#[derive(Clone, Copy)]
pub enum Version {
    Fmi2,
    Fmi3,
}

pub fn write_fmu(
    path: &Path,
    version: Version,
    texts: &Texts,
    icon_file: &Path,
    binaries: &[Binary],
) -> Result<(), String> {
    let icon = read_icon(icon_file)?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let text = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, bytes: &[u8], options| -> Result<(), String> {
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    match version {
        Version::Fmi2 => {
            add("modelDescription.xml", texts.xml.as_bytes(), text)?;
            add("model.png", &icon, text)?;
        }
        Version::Fmi3 => {
            add("modelDescription.xml", texts.xml3.as_bytes(), text)?;
            add("terminalsAndIcons/icon.png", &icon, text)?;
            if let Some(terminals) = &texts.terminals {
                add(
                    "terminalsAndIcons/terminalsAndIcons.xml",
                    terminals.as_bytes(),
                    text,
                )?;
            }
        }
    }
    add("documentation/index.html", texts.html.as_bytes(), text)?;
    for b in binaries {
        let bytes = std::fs::read(&b.file).map_err(|e| format!("{}: {e}", b.file.display()))?;
        add(&b.entry, &bytes, text.unix_permissions(0o755))?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// The FMU's icon: the bytes of a PNG file, or why not, naming the file.
fn read_icon(path: &Path) -> Result<Vec<u8>, String> {
    let icon =
        std::fs::read(path).map_err(|e| format!("the FMU's icon {}: {e}", path.display()))?;
    if !icon.starts_with(b"\x89PNG\r\n\x1a\n") {
        return Err(format!("the FMU's icon {}: not a PNG file", path.display()));
    }
    Ok(icon)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_icon_that_is_missing_or_not_a_png_is_refused_by_name() {
        let dir = std::env::temp_dir().join(format!("fmu-pack-icon-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (png, jpeg, none) = (dir.join("a.png"), dir.join("b.png"), dir.join("c.png"));
        std::fs::write(&png, b"\x89PNG\r\n\x1a\nrest").unwrap();
        std::fs::write(&jpeg, b"\xff\xd8\xff\xe0JFIF").unwrap();
        assert_eq!(read_icon(&png).unwrap(), b"\x89PNG\r\n\x1a\nrest");
        let e = read_icon(&jpeg).unwrap_err();
        assert_eq!(
            e,
            format!("the FMU's icon {}: not a PNG file", jpeg.display())
        );
        let e = read_icon(&none).unwrap_err();
        assert!(
            e.starts_with(&format!("the FMU's icon {}: ", none.display())),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
