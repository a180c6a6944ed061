//! SystemStructure.ssd and .ssv parameter sets read into plain structures (no FMU involved):
//! the subset of SSP 1.0 a flat system of FMUs uses. What this master cannot honour (nested
//! systems, signal dictionaries, parameter mappings, connections to the system's own
//! connectors, transformations on connections, parameter bindings of the system itself,
//! non-FMU components) is refused by element.

use anyhow::{bail, Result};

use super::xml::{Element, OSP, SSC, SSD, SSV};
use crate::cli::GivenGrid;

/// The type of a connector or parameter value as the file gives it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
    Binary,
}

impl Kind {
    fn of(e: &Element, ns: &str) -> Option<Kind> {
        if e.ns != ns {
            return None;
        }
        Some(match e.name.as_str() {
            "Real" => Kind::Real,
            "Integer" => Kind::Integer,
            "Boolean" => Kind::Boolean,
            "String" => Kind::String,
            "Enumeration" => Kind::Enumeration,
            "Binary" => Kind::Binary,
            _ => return None,
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    /// input, output, parameter, calculatedParameter or inout.
    pub kind: String,
    pub ty: Kind,
    pub unit: Option<String>,
    pub at: String,
}

/// Where a parameter set comes from: a .ssv in the archive or inline in the .ssd.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    File(String),
    Inline(ParameterSet),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Binding {
    pub source: Source,
    pub at: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU's path inside the .ssp.
    pub source: String,
    pub connectors: Vec<Connector>,
    pub bindings: Vec<Binding>,
    pub at: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub at: String,
}

/// A parameter value as written (parsed against the variable's type later).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub ty: Kind,
    pub value: String,
    pub at: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub parameters: Vec<Parameter>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ssd {
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// The ssd:DefaultExperiment.
    pub experiment: GivenGrid,
}

fn number(e: &Element, attr: &str) -> Result<Option<f64>> {
    let Some(text) = e.attr(attr) else {
        return Ok(None);
    };
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(Some(x)),
        _ => bail!("{}: {attr}=\"{text}\" is not a finite number", e.at()),
    }
}

/// Refuse children of `e` that are not in `allowed` ((namespace, name) pairs), except
/// annotations, which every SSP element may carry and a tool may ignore.
fn only(e: &Element, allowed: &[(&str, &str)]) -> Result<()> {
    for c in &e.children {
        let known = allowed.iter().any(|(ns, n)| c.is(ns, n));
        if !known && !c.is(SSD, "Annotations") {
            bail!(
                "{}: <{}> inside {} is not supported by cosim-master",
                c.at(),
                c.qname,
                e.at()
            );
        }
    }
    Ok(())
}

/// The `item` children of `e`'s optional `list` child, which holds nothing else, each read by
/// `read`; none if there is no list.
fn listed<'a, T>(
    e: &'a Element,
    list: &str,
    item: &'a str,
    read: impl Fn(&'a Element) -> Result<T>,
) -> Result<Vec<T>> {
    let Some(l) = e.child(SSD, list)? else {
        return Ok(Vec::new());
    };
    only(l, &[(SSD, item)])?;
    l.children_named(SSD, item).map(read).collect()
}

fn connector(e: &Element) -> Result<Connector> {
    let name = e.required("name")?.to_owned();
    let kind = e.required("kind")?.to_owned();
    let types: Vec<&Element> = e.children.iter().filter(|c| c.ns == SSC).collect();
    let ty = match types.as_slice() {
        [] => bail!(
            "{}: connector {name} has no type element (ssc:Real, ssc:Integer, ...)",
            e.at()
        ),
        [t] => *t,
        _ => bail!(
            "{}: connector {name} has more than one type element",
            e.at()
        ),
    };
    let kind_of = Kind::of(ty, SSC)
        .ok_or_else(|| anyhow::anyhow!("{}: unknown connector type <{}>", ty.at(), ty.qname))?;
    Ok(Connector {
        name,
        kind,
        ty: kind_of,
        unit: ty.attr("unit").map(str::to_owned),
        at: e.at(),
    })
}

/// An .ssv document (or the inline ssv:ParameterSet of a binding).
pub fn parameter_set(root: &Element) -> Result<ParameterSet> {
    if !root.is(SSV, "ParameterSet") {
        bail!(
            "{}: the root element must be ssv:ParameterSet ({SSV})",
            root.at()
        );
    }
    let name = root.required("name")?.to_owned();
    let mut parameters = Vec::new();
    if let Some(ps) = root.child(SSV, "Parameters")? {
        only(ps, &[(SSV, "Parameter")])?;
        for p in ps.children_named(SSV, "Parameter") {
            let pname = p.required("name")?.to_owned();
            let values: Vec<&Element> = p.children.iter().filter(|c| c.ns == SSV).collect();
            let v = match values.as_slice() {
                [v] => *v,
                _ => bail!(
                    "{}: parameter {pname} needs exactly one value element (ssv:Real, ssv:Integer, ssv:Boolean, ...)",
                    p.at()
                ),
            };
            let ty = Kind::of(v, SSV).ok_or_else(|| {
                anyhow::anyhow!("{}: unknown parameter type <{}>", v.at(), v.qname)
            })?;
            let value = match ty {
                Kind::Binary => String::new(),
                _ => v.required("value")?.to_owned(),
            };
            parameters.push(Parameter {
                name: pname,
                ty,
                value,
                at: p.at(),
            });
        }
    }
    Ok(ParameterSet { name, parameters })
}

fn binding(b: &Element) -> Result<Binding> {
    only(b, &[(SSD, "ParameterValues")])?;
    let ty = b.attr("type").unwrap_or("application/x-ssp-parameter-set");
    if ty != "application/x-ssp-parameter-set" {
        bail!(
            "{}: type=\"{ty}\" is not supported (only application/x-ssp-parameter-set)",
            b.at()
        );
    }
    if b.attr("prefix").is_some_and(|p| !p.is_empty()) {
        bail!("{}: the prefix attribute is not supported", b.at());
    }
    let inline = b.child(SSD, "ParameterValues")?;
    let source = match (b.attr("source"), inline) {
        (Some(_), Some(_)) => bail!(
            "{}: a binding has either a source or inline ssd:ParameterValues, not both",
            b.at()
        ),
        (Some(s), None) => Source::File(s.to_owned()),
        (None, Some(values)) => {
            let sets: Vec<&Element> = values.children.iter().collect();
            match sets.as_slice() {
                [set] => Source::Inline(parameter_set(set)?),
                _ => bail!(
                    "{}: ssd:ParameterValues must hold one ssv:ParameterSet",
                    values.at()
                ),
            }
        }
        (None, None) => bail!(
            "{}: a binding needs a source or inline ssd:ParameterValues",
            b.at()
        ),
    };
    Ok(Binding { source, at: b.at() })
}

fn component(e: &Element) -> Result<Component> {
    let name = e.required("name")?.to_owned();
    let ty = e.attr("type").unwrap_or("application/x-fmu-sharedlibrary");
    if ty != "application/x-fmu-sharedlibrary" {
        bail!(
            "{}: component {name} has type=\"{ty}\": only FMUs (application/x-fmu-sharedlibrary) are supported",
            e.at()
        );
    }
    if let Some(i) = e.attr("implementation") {
        if !matches!(i, "CoSimulation" | "any") {
            bail!(
                "{}: implementation=\"{i}\": this master runs co-simulation FMUs only",
                e.at()
            );
        }
    }
    only(
        e,
        &[
            (SSD, "Connectors"),
            (SSD, "ParameterBindings"),
            (SSD, "ElementGeometry"),
        ],
    )?;
    let connectors = listed(e, "Connectors", "Connector", connector)?;
    Ok(Component {
        name,
        source: e.required("source")?.to_owned(),
        connectors,
        bindings: listed(e, "ParameterBindings", "ParameterBinding", binding)?,
        at: e.at(),
    })
}

fn connection(c: &Element) -> Result<Connection> {
    only(c, &[(SSD, "ConnectionGeometry")])?;
    let Some(start_element) = c.attr("startElement") else {
        bail!(
            "{}: a connection from the system's own connectors (no startElement) is not supported",
            c.at()
        );
    };
    let Some(end_element) = c.attr("endElement") else {
        bail!(
            "{}: a connection to the system's own connectors (no endElement) is not supported",
            c.at()
        );
    };
    Ok(Connection {
        start_element: start_element.to_owned(),
        start_connector: c.required("startConnector")?.to_owned(),
        end_element: end_element.to_owned(),
        end_connector: c.required("endConnector")?.to_owned(),
        at: c.at(),
    })
}

/// The OSP step size annotation of the DefaultExperiment, if any.
fn osp_step(de: &Element) -> Result<Option<f64>> {
    let Some(annotations) = de.child(SSD, "Annotations")? else {
        return Ok(None);
    };
    for a in annotations.children_named(SSC, "Annotation") {
        if a.attr("type") != Some("com.opensimulationplatform") {
            continue;
        }
        for alg in a.children_named(OSP, "Algorithm") {
            if let Some(fixed) = alg.child(OSP, "FixedStepAlgorithm")? {
                let h = number(fixed, "baseStepSize")?.ok_or_else(|| {
                    anyhow::anyhow!("{}: the attribute baseStepSize is required", fixed.at())
                })?;
                return Ok(Some(h));
            }
        }
    }
    Ok(None)
}

/// Read a parsed SystemStructure.ssd.
pub fn system_structure(root: &Element) -> Result<Ssd> {
    if !root.is(SSD, "SystemStructureDescription") {
        bail!(
            "{}: the root element must be ssd:SystemStructureDescription ({SSD})",
            root.at()
        );
    }
    let system = root
        .child(SSD, "System")?
        .ok_or_else(|| anyhow::anyhow!("{}: there is no ssd:System element", root.at()))?;
    only(
        system,
        &[
            (SSD, "Connectors"),
            (SSD, "Elements"),
            (SSD, "Connections"),
            (SSD, "ElementGeometry"),
            (SSD, "SystemGeometry"),
            (SSD, "GraphicalElements"),
        ],
    )?;
    let components = listed(system, "Elements", "Component", component)?;
    let connections = listed(system, "Connections", "Connection", connection)?;
    let mut experiment = GivenGrid::default();
    if let Some(de) = root.child(SSD, "DefaultExperiment")? {
        experiment = GivenGrid {
            start: number(de, "startTime")?,
            stop: number(de, "stopTime")?,
            step: osp_step(de)?,
        };
    }
    Ok(Ssd {
        components,
        connections,
        experiment,
    })
}
