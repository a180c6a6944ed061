//! The `*-describe` program of each FMU crate: prints the FMU's modelIdentifier, its
//! modelDescription.xml, its documentation page or its interface for system files, so fmu-pack
//! takes them from the declarations without loading a library (which it could not do for
//! cross-built binaries), linking the FMU crates or reading XML.

use crate::{documentation_html, Description};

/// `main` of a describe program: one argument, `model-identifier`, `model-description`,
/// `model-description-fmi3`, `terminals-and-icons` (empty without terminals), `documentation` or
/// `interface` (the ports for system files, as JSON); the text goes to stdout.
pub fn describe_main<S>(d: &Description<S>) {
    let text = match std::env::args().nth(1).as_deref() {
        Some("model-identifier") => d.info.model_identifier.to_string(),
        Some("model-description") => d.xml(),
        Some("model-description-fmi3") => d.xml_fmi3(),
        Some("terminals-and-icons") => crate::terminals_and_icons(d).unwrap_or_default(),
        Some("documentation") => documentation_html(d),
        Some("interface") => d.interface().to_json(),
        _ => {
            eprintln!("usage: describe model-identifier|model-description|model-description-fmi3|terminals-and-icons|documentation|interface");
            std::process::exit(2);
        }
    };
    print!("{text}");
}
