//! What goes into an .fmu besides binaries, and each FMU's interface for the SSP files, asked
//! from the FMU crate's own `*-describe` program (built for the host from the same declarations
//! as the libraries), so the packer neither loads a library, nor links an FMU crate, nor reads
//! XML.

use std::path::Path;
use std::process::Command;

use model_description::ssp::Interface;

use crate::workspace::FmuCrate;

pub struct Texts {
    pub model_identifier: String,
    pub xml: String,
    /// The FMI 3.0 modelDescription.xml of the same declarations.
    pub xml3: String,
    /// FMI 3.0's terminalsAndIcons.xml, if the FMU has terminals.
    pub terminals: Option<String>,
    pub html: String,
    pub interface: Interface,
}

fn ask(program: &Path, what: &str) -> Result<String, String> {
    let out = Command::new(program)
        .arg(what)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", program.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} {what} failed: {}",
            program.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    String::from_utf8(out.stdout).map_err(|_| format!("{} {what}: not UTF-8", program.display()))
}

/// The texts of FMU crate `c`, whose describe program lies in `host_dir`.
pub fn texts(host_dir: &Path, c: &FmuCrate) -> Result<Texts, String> {
    let program = host_dir.join(format!(
        "{}{}",
        c.describe_bin,
        std::env::consts::EXE_SUFFIX
    ));
    Ok(Texts {
        model_identifier: ask(&program, "model-identifier")?,
        xml: ask(&program, "model-description")?,
        xml3: ask(&program, "model-description-fmi3")?,
        terminals: Some(ask(&program, "terminals-and-icons")?).filter(|t| !t.is_empty()),
        html: ask(&program, "documentation")?,
        // Leaked: the interface's names borrow from the text, for the packer's whole run.
        interface: Interface::from_json(ask(&program, "interface")?.leak())
            .map_err(|e| format!("{} interface: {e}", program.display()))?,
    })
}
