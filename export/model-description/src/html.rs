//! documentation/index.html: the model's text, its variables and where its source lives.

use std::fmt::Write;

use crate::xml::escape;
use crate::Description;

pub fn documentation_html<S>(d: &Description<S>) -> String {
    let info = &d.info;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style></head><body>\n\
         <h1>{0}</h1>\n<p>{1}</p>\n<p>FMI 2.0 co-simulation, modelIdentifier <code>{2}</code>, GUID <code>{3}</code>, version {4}.</p>\n",
        escape(info.model_name),
        escape(info.description),
        info.model_identifier,
        d.guid,
        escape(info.version)
    );
    h.push_str(info.documentation);
    h.push_str("\n<h2>Variables</h2>\n<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n");
    for (vr, v) in d.variables.iter().enumerate() {
        let start = if v.has_start() {
            v.get(&d.defaults).to_string()
        } else {
            String::new()
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{start}</td><td>{}</td></tr>",
            escape(v.name),
            v.causality.fmi_name(),
            v.variability.fmi_name(),
            v.unit.unwrap_or(""),
            escape(v.description)
        );
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
