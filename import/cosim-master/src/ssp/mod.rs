//! `--ssp FILE`: run a system file directly, as libcosim and OMSimulator do. The .ssp (a zip)
//! holds SystemStructure.ssd, the FMUs (`resources/*.fmu`) and .ssv parameter sets:
//!
//! * components: the .ssd's `ssd:Component`s, in document order (the Gauss-Seidel order), each
//!   instantiated under its own name, so one FMU may appear twice under two names;
//! * connections: the .ssd's `ssd:Connection`s (not the connect-by-name rule); each end must be
//!   a connector the component declares, declared as its FMU declares the variable (kind =
//!   causality, type), from an output to an input of the same type and, where both give one,
//!   unit (no unit conversion);
//! * start values: every `ssd:ParameterBinding` (a .ssv in the archive or inline), in document
//!   order, a later value of the same variable winning; `--parameter-set NAME` keeps only the
//!   sets of those names; `--set` then applies on top;
//! * grid: `ssd:DefaultExperiment` startTime / stopTime and the OSP annotation's
//!   `FixedStepAlgorithm baseStepSize`; `--start`, `--stop`, `--step` override them.
//!
//! The embedded FMUs are extracted (names checked: nothing may leave the run's directory) into a
//! temporary directory that lives as long as the run.

mod ssd;
pub(crate) mod xml;

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use anyhow::{bail, Context, Result};

use crate::connect::Connection;
use crate::fmu::{extract_entry, read_text, Archive, Budget, FmuSlave, LoadOptions};
use crate::sets::StartValue;
use crate::variables::{Causality, FmuInfo, Value, VarType};
use ssd::Kind;

/// A system read from an .ssp, its FMUs loaded and instantiated.
pub struct System {
    pub slaves: Vec<FmuSlave>,
    pub fmus: Vec<FmuInfo>,
    pub connections: Vec<Connection>,
    /// The parameter bindings as start values, in the order they apply.
    pub starts: Vec<StartValue>,
    /// The time grid the .ssd gives.
    pub experiment: crate::cli::GivenGrid,
    /// Where the FMUs were extracted; after `slaves`, so it is removed after they are freed.
    dir: tempfile::TempDir,
}

impl System {
    /// The instances, and the directory their FMUs were extracted to (to drop after them).
    pub fn into_slaves(self) -> (Vec<FmuSlave>, tempfile::TempDir) {
        (self.slaves, self.dir)
    }
}

/// A path inside the archive as the .ssd names it: relative, '/'-separated, no `..`.
fn entry_name(source: &str) -> Option<String> {
    let s = source.strip_prefix("./").unwrap_or(source);
    let parts: Vec<&str> = s.split('/').collect();
    let bad = s.contains('\\')
        || s.contains(':')
        || parts
            .iter()
            .any(|p| p.is_empty() || *p == "." || *p == "..");
    (!bad).then(|| s.to_owned())
}

fn var_type(kind: Kind) -> Option<VarType> {
    match kind {
        Kind::Real => Some(VarType::Real),
        Kind::Integer => Some(VarType::Integer),
        Kind::Boolean => Some(VarType::Boolean),
        _ => None,
    }
}

fn causality_name(kind: &str) -> Option<Causality> {
    Some(match kind {
        "input" => Causality::Input,
        "output" => Causality::Output,
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        _ => return None,
    })
}

/// Check every declared connector against the FMU's variable of that name.
fn check_connectors(c: &ssd::Component, info: &FmuInfo) -> Result<()> {
    for k in &c.connectors {
        let var = info.find(&k.name).map(|i| &info.vars[i]).with_context(|| {
            format!(
                "{}: component {} has no variable '{}' in its FMU {}",
                k.at, c.name, k.name, c.source
            )
        })?;
        let kind = causality_name(&k.kind).with_context(|| {
            format!(
                "{}: kind=\"{}\" is not supported (input, output, parameter, calculatedParameter)",
                k.at, k.kind
            )
        })?;
        if kind != var.causality {
            bail!(
                "{}: connector {}.{} is declared {} but the FMU declares it {}",
                k.at,
                c.name,
                k.name,
                k.kind,
                var.causality
            );
        }
        if var_type(k.ty) != Some(var.ty) {
            bail!(
                "{}: connector {}.{} is declared {:?} but the FMU declares it {}",
                k.at,
                c.name,
                k.name,
                k.ty,
                var.ty
            );
        }
    }
    Ok(())
}

/// One end of a connection: (component index, variable index, its connector).
fn end<'a>(
    d: &'a ssd::Ssd,
    fmus: &[FmuInfo],
    at: &str,
    element: &str,
    connector: &str,
) -> Result<(usize, usize, &'a ssd::Connector)> {
    let Some(ci) = d.components.iter().position(|c| c.name == element) else {
        let known: Vec<&str> = d.components.iter().map(|c| c.name.as_str()).collect();
        bail!(
            "{at}: no component named '{element}' (components: {})",
            known.join(", ")
        );
    };
    let c = &d.components[ci];
    let Some(k) = c.connectors.iter().find(|k| k.name == connector) else {
        bail!("{at}: component {element} declares no connector '{connector}'");
    };
    let var = fmus[ci].find(connector).expect("connectors were checked");
    Ok((ci, var, k))
}

fn connections(d: &ssd::Ssd, fmus: &[FmuInfo]) -> Result<Vec<Connection>> {
    let mut out: Vec<Connection> = Vec::new();
    for k in &d.connections {
        let (from_fmu, from_var, start) =
            end(d, fmus, &k.at, &k.start_element, &k.start_connector)?;
        let (to_fmu, to_var, stop) = end(d, fmus, &k.at, &k.end_element, &k.end_connector)?;
        let what = format!(
            "{}.{} -> {}.{}",
            k.start_element, k.start_connector, k.end_element, k.end_connector
        );
        if start.kind != "output" || stop.kind != "input" {
            bail!(
                "{}: {what}: the start connector is of kind {}, the end one of kind {}: a connection goes from an output to an input",
                k.at,
                start.kind,
                stop.kind
            );
        }
        if from_fmu == to_fmu {
            bail!("{}: {what} connects a component to itself", k.at);
        }
        let ty = fmus[from_fmu].vars[from_var].ty;
        if ty != fmus[to_fmu].vars[to_var].ty || ty == VarType::Other {
            bail!(
                "{}: {what}: types differ or are unsupported ({} -> {})",
                k.at,
                ty,
                fmus[to_fmu].vars[to_var].ty
            );
        }
        if let (Some(a), Some(b)) = (&start.unit, &stop.unit) {
            if a != b {
                bail!(
                    "{}: {what}: units differ ({a} -> {b}) and cosim-master does not convert units",
                    k.at
                );
            }
        }
        if out.iter().any(|c| (c.to_fmu, c.to_var) == (to_fmu, to_var)) {
            bail!(
                "{}: {}.{} already has a connection (an input takes one)",
                k.at,
                k.end_element,
                k.end_connector
            );
        }
        out.push(Connection {
            from_fmu,
            from_var,
            to_fmu,
            to_var,
            ty,
        });
    }
    Ok(out)
}

/// A parameter's value as the start value of the component's variable.
fn start_value(
    p: &ssd::Parameter,
    fmu: usize,
    info: &FmuInfo,
    set: &str,
    file: &str,
) -> Result<StartValue> {
    let here = format!("{file}: {} (parameter set {set})", p.at);
    let var = info.find(&p.name).with_context(|| {
        format!(
            "{here}: component {} has no variable '{}'",
            info.instance, p.name
        )
    })?;
    let v = &info.vars[var];
    crate::sets::check_settable(
        v.causality,
        format_args!("{here}: {}.{}", info.instance, p.name),
    )?;
    if var_type(p.ty) != Some(v.ty) {
        bail!(
            "{here}: {}.{} is declared {}, the set gives it a value of type {:?}",
            info.instance,
            p.name,
            v.ty,
            p.ty
        );
    }
    let value = Value::parse(v.ty, &p.value)
        .with_context(|| format!("{here}: {}.{}", info.instance, p.name))?;
    Ok(StartValue { fmu, var, value })
}

/// Open `file` and load its system; `parameter_sets` empty: every binding applies. What is
/// unpacked from the .ssp (the .ssd, .ssv files and FMUs) counts against one
/// `options.unpack_limit`, and each FMU's own unpacking against another.
pub fn load(
    file: &Path,
    parameter_sets: &[String],
    quiet: bool,
    options: &LoadOptions,
) -> Result<System> {
    load_parts(file, parameter_sets, quiet, options).with_context(|| file.display().to_string())
}

fn load_parts(
    file: &Path,
    parameter_sets: &[String],
    quiet: bool,
    options: &LoadOptions,
) -> Result<System> {
    if !file.is_file() {
        bail!("no such file");
    }
    let f = File::open(file).context("cannot open")?;
    let mut zip: Archive = zip::ZipArchive::new(BufReader::new(f))
        .context("not a zip archive (an .ssp file is one)")?;
    const SSD_NAME: &str = "SystemStructure.ssd";
    let mut budget = Budget::new(options.unpack_limit);
    let text = read_text(&mut zip, SSD_NAME, &mut budget)?;
    let d = xml::parse(&text)
        .and_then(|root| ssd::system_structure(&root))
        .context(SSD_NAME)?;
    if d.components.is_empty() {
        bail!("{SSD_NAME}: the system has no components");
    }
    let dir = tempfile::Builder::new()
        .prefix("cosim-master-ssp")
        .tempdir()
        .context("cannot create a temporary directory")?;
    let mut slaves: Vec<FmuSlave> = Vec::new();
    for (i, c) in d.components.iter().enumerate() {
        let here = format!("{SSD_NAME}: {}", c.at);
        if c.name.is_empty() || c.name.contains(['.', ',', '=']) || c.name.trim() != c.name {
            bail!(
                "{here}: component name '{}' cannot name an instance (no '.', ',', '=' or surrounding blanks: results are INSTANCE.VAR)",
                c.name
            );
        }
        if d.components[..i].iter().any(|o| o.name == c.name) {
            bail!("{here}: a second component named '{}'", c.name);
        }
        let name = entry_name(&c.source).with_context(|| {
            format!(
                "{here}: source=\"{}\" must be a relative path inside the .ssp without '..'",
                c.source
            )
        })?;
        if zip.index_for_name(&name).is_none() {
            bail!(
                "{here}: source=\"{}\": no such entry in the archive",
                c.source
            );
        }
        let fmu = dir.path().join(&name);
        if !fmu.is_file() {
            extract_entry(&mut zip, &name, dir.path(), &mut budget)
                .with_context(|| here.clone())?;
        }
        let slave = FmuSlave::load_with(&fmu, Some(&c.name), options)
            .with_context(|| format!("{here}: {}", c.source))?;
        check_connectors(c, &slave.info).with_context(|| SSD_NAME.to_owned())?;
        if !quiet {
            println!(
                "loaded {} (model '{}', {} variables) from {}",
                c.name,
                slave.model_name,
                slave.info.vars.len(),
                c.source
            );
        }
        slaves.push(slave);
    }
    let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.info.clone()).collect();
    let connections = connections(&d, &fmus).context(SSD_NAME)?;
    let starts = bindings(&d, &fmus, &mut zip, &mut budget, parameter_sets)?;
    Ok(System {
        slaves,
        fmus,
        connections,
        starts,
        experiment: d.experiment,
        dir,
    })
}

/// Every bound parameter set (those named by `wanted`, if any) as start values.
fn bindings(
    d: &ssd::Ssd,
    fmus: &[FmuInfo],
    zip: &mut Archive,
    budget: &mut Budget,
    wanted: &[String],
) -> Result<Vec<StartValue>> {
    const SSD_NAME: &str = "SystemStructure.ssd";
    // (component, set, the file that holds it)
    let mut sets: Vec<(usize, ssd::ParameterSet, String)> = Vec::new();
    for (ci, c) in d.components.iter().enumerate() {
        for b in &c.bindings {
            match &b.source {
                ssd::Source::Inline(set) => sets.push((ci, set.clone(), SSD_NAME.to_owned())),
                ssd::Source::File(source) => {
                    let name = entry_name(source).with_context(|| {
                        format!(
                            "{SSD_NAME}: {}: source=\"{source}\" must be a relative path inside the .ssp without '..'",
                            b.at
                        )
                    })?;
                    let text = read_text(zip, &name, budget)
                        .with_context(|| format!("{SSD_NAME}: {}", b.at))?;
                    let set = xml::parse(&text)
                        .and_then(|root| ssd::parameter_set(&root))
                        .with_context(|| name.clone())?;
                    sets.push((ci, set, name));
                }
            }
        }
    }
    for w in wanted {
        if !sets.iter().any(|(_, s, _)| &s.name == w) {
            let mut known: Vec<&str> = sets.iter().map(|(_, s, _)| s.name.as_str()).collect();
            known.dedup();
            bail!(
                "--parameter-set {w}: no parameter set of that name is bound in the .ssd (bound: {})",
                if known.is_empty() { "none".to_owned() } else { known.join(", ") }
            );
        }
    }
    let mut out = Vec::new();
    for (ci, set, file) in &sets {
        if !wanted.is_empty() && !wanted.contains(&set.name) {
            continue;
        }
        for p in &set.parameters {
            out.push(start_value(p, *ci, &fmus[*ci], &set.name, file)?);
        }
    }
    Ok(out)
}

/// `given` where given, else the file's value, else an error naming what to pass.
pub fn grid_value(
    given: Option<f64>,
    from_file: Option<f64>,
    option: &str,
    what: &str,
    file: &Path,
) -> Result<f64> {
    given.or(from_file).with_context(|| {
        format!(
            "{}: SystemStructure.ssd gives no {what}: pass {option}",
            file.display()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_names_stay_inside_the_archive() {
        assert_eq!(
            entry_name("resources/A.fmu").as_deref(),
            Some("resources/A.fmu")
        );
        assert_eq!(
            entry_name("./resources/A.fmu").as_deref(),
            Some("resources/A.fmu")
        );
        for bad in [
            "../A.fmu",
            "resources/../../A.fmu",
            "/tmp/A.fmu",
            "file:///tmp/A.fmu",
            "C:\\A.fmu",
            "resources//A.fmu",
            "",
        ] {
            assert_eq!(entry_name(bad), None, "{bad}");
        }
    }
}
