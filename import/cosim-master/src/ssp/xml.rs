//! A small element tree over the `xmlparser` tokenizer (already in the dependency tree through
//! the `fmi` crate), enough for SSP files: elements with resolved namespaces, attributes with
//! the predefined and character entities expanded, and each element's line for messages. Text
//! content, comments and processing instructions are skipped; a DTD is refused (SSP files have
//! none, and entity declarations are a way to make a parser expand unbounded text).

use anyhow::{bail, Result};
use xmlparser::{ElementEnd, Token, Tokenizer};

pub const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const OSP: &str = "https://opensimulationplatform.com/xsd/OspModelDescription";

/// Deeper than any SSP file; a bound keeps a hostile file from exhausting the stack of the
/// recursive readers.
const MAX_DEPTH: usize = 64;

#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// The namespace URI ("" for none).
    pub ns: String,
    /// The local name.
    pub name: String,
    /// The name as written (`ssd:Component`), for messages.
    pub qname: String,
    /// (local name, value) of every attribute but the namespace declarations.
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the start tag.
    pub line: usize,
}

impl Element {
    pub fn is(&self, ns: &str, name: &str) -> bool {
        self.ns == ns && self.name == name
    }

    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// Where this element is, for messages: `<ssd:Connection> (line 40)`.
    pub fn at(&self) -> String {
        format!("<{}> (line {})", self.qname, self.line)
    }

    /// The required attribute `name`.
    pub fn required(&self, name: &str) -> Result<&str> {
        match self.attr(name) {
            Some(v) => Ok(v),
            None => bail!("{}: the attribute {name} is required", self.at()),
        }
    }

    /// The children in namespace `ns` called `name`.
    pub fn children_named<'a>(
        &'a self,
        ns: &'a str,
        name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.is(ns, name))
    }

    /// The one child `name` of namespace `ns`, if any (a second one is refused).
    pub fn child(&self, ns: &str, name: &str) -> Result<Option<&Element>> {
        let mut found = self.children.iter().filter(|c| c.is(ns, name));
        let first = found.next();
        if let Some(second) = found.next() {
            bail!(
                "{}: a second <{}> in {} (one is allowed)",
                second.at(),
                second.qname,
                self.at()
            );
        }
        Ok(first)
    }
}

fn line_of(text: &str, offset: usize) -> usize {
    1 + text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// `text` with `&lt;` `&gt;` `&amp;` `&quot;` `&apos;` and `&#N;` `&#xN;` expanded.
fn unescape(text: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find('&') {
        out.push_str(&rest[..i]);
        let tail = &rest[i + 1..];
        let end = tail
            .find(';')
            .ok_or_else(|| format!("'&' without ';' in \"{text}\""))?;
        let entity = &tail[..end];
        let c = match entity {
            "lt" => '<',
            "gt" => '>',
            "amp" => '&',
            "quot" => '"',
            "apos" => '\'',
            _ => {
                let code = if let Some(hex) = entity.strip_prefix("#x") {
                    u32::from_str_radix(hex, 16).ok()
                } else if let Some(dec) = entity.strip_prefix('#') {
                    dec.parse().ok()
                } else {
                    None
                };
                code.and_then(char::from_u32)
                    .ok_or_else(|| format!("unknown entity &{entity}; in \"{text}\""))?
            }
        };
        out.push(c);
        rest = &tail[end + 1..];
    }
    out.push_str(rest);
    Ok(out)
}

/// An element whose start tag is being read or whose children are being read.
struct Open {
    prefix: String,
    element: Element,
    /// Namespace declarations of this element: (prefix, URI), "" for the default namespace.
    scope: Vec<(String, String)>,
}

fn resolve(stack: &[Open], current: &[(String, String)], prefix: &str) -> Option<String> {
    let find = |scope: &[(String, String)]| {
        scope
            .iter()
            .rev()
            .find(|(p, _)| p == prefix)
            .map(|(_, u)| u.clone())
    };
    find(current)
        .or_else(|| stack.iter().rev().find_map(|o| find(&o.scope)))
        .or_else(|| match prefix {
            "" => Some(String::new()),
            "xml" => Some("http://www.w3.org/XML/1998/namespace".into()),
            _ => None,
        })
}

/// Parse a whole document into its root element; errors name the line and what is wrong.
pub fn parse(text: &str) -> Result<Element> {
    let mut stack: Vec<Open> = Vec::new();
    let mut root = None;
    for token in Tokenizer::from(text) {
        let token = match token {
            Ok(t) => t,
            Err(e) => bail!("not well-formed XML: {e}"),
        };
        match token {
            Token::ElementStart {
                prefix,
                local,
                span,
            } => {
                if stack.len() >= MAX_DEPTH {
                    bail!(
                        "line {}: elements nested deeper than {MAX_DEPTH}",
                        line_of(text, span.start())
                    );
                }
                let qname = span.as_str().trim_start_matches('<').to_owned();
                stack.push(Open {
                    prefix: prefix.as_str().to_owned(),
                    element: Element {
                        ns: String::new(),
                        name: local.as_str().to_owned(),
                        qname,
                        attrs: Vec::new(),
                        children: Vec::new(),
                        line: line_of(text, span.start()),
                    },
                    scope: Vec::new(),
                });
            }
            Token::Attribute {
                prefix,
                local,
                value,
                span,
            } => {
                let open = stack.last_mut().expect("attributes follow a start tag");
                let value = unescape(value.as_str())
                    .map_err(|e| anyhow::anyhow!("line {}: {e}", line_of(text, span.start())))?;
                match (prefix.as_str(), local.as_str()) {
                    ("xmlns", p) => open.scope.push((p.to_owned(), value)),
                    ("", "xmlns") => open.scope.push((String::new(), value)),
                    (_, name) => open.element.attrs.push((name.to_owned(), value)),
                }
            }
            Token::ElementEnd { end, span } => {
                let line = line_of(text, span.start());
                if let ElementEnd::Open = end {
                    // The start tag is complete: its namespace can be resolved.
                    let n = stack.len() - 1;
                    let (done, open) = stack.split_at_mut(n);
                    let o = &mut open[0];
                    o.element.ns = resolve(done, &o.scope, &o.prefix).ok_or_else(|| {
                        anyhow::anyhow!(
                            "line {}: undeclared namespace prefix '{}'",
                            o.element.line,
                            o.prefix
                        )
                    })?;
                    continue;
                }
                let mut o = stack.pop().expect("an end follows a start");
                if let ElementEnd::Empty = end {
                    o.element.ns = resolve(&stack, &o.scope, &o.prefix).ok_or_else(|| {
                        anyhow::anyhow!(
                            "line {}: undeclared namespace prefix '{}'",
                            o.element.line,
                            o.prefix
                        )
                    })?;
                } else if let ElementEnd::Close(prefix, local) = end {
                    if prefix.as_str() != o.prefix || local.as_str() != o.element.name {
                        bail!(
                            "line {line}: </{}> closes <{}>",
                            span.as_str().trim_start_matches("</").trim_end_matches('>'),
                            o.element.qname
                        );
                    }
                }
                match stack.last_mut() {
                    Some(parent) => parent.element.children.push(o.element),
                    None => root = Some(o.element),
                }
            }
            Token::DtdStart { span, .. } | Token::EmptyDtd { span, .. } => {
                bail!(
                    "line {}: a DTD is not allowed in an SSP file",
                    line_of(text, span.start())
                )
            }
            _ => {}
        }
    }
    root.ok_or_else(|| anyhow::anyhow!("no root element (empty or truncated XML)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn namespaces_entities_and_lines() {
        let doc = "<?xml version=\"1.0\"?>\n<a:R xmlns:a=\"urn:a\" xmlns=\"urn:d\" t=\"x &amp; &lt;&#65;&#x42;\">\n  <C/>\n  <a:C n=\"1\"></a:C>\n</a:R>\n";
        let r = parse(doc).unwrap();
        assert!(r.is("urn:a", "R"));
        assert_eq!(r.attr("t"), Some("x & <AB"));
        assert_eq!(r.children.len(), 2);
        assert!(r.children[0].is("urn:d", "C"));
        assert_eq!(r.children[0].line, 3);
        assert!(r.children[1].is("urn:a", "C"));
        assert_eq!(r.children[1].at(), "<a:C> (line 4)");
        let e = r.child("urn:d", "C").unwrap().unwrap();
        assert_eq!(e.line, 3);
    }

    #[test]
    fn bad_documents_are_refused_by_line() {
        for (doc, want) in [
            ("<a><b></a>", "closes <b>"),
            ("<x:a/>", "undeclared namespace prefix 'x'"),
            ("<a t=\"&foo;\"/>", "unknown entity &foo;"),
            ("<!DOCTYPE a [<!ENTITY e \"x\">]><a/>", "DTD is not allowed"),
            ("", "no root element"),
            ("<a>", "no root element"),
            ("<a/><b/>", "not well-formed XML: unknown token at 1:5"),
            ("<a b=1/>", "not well-formed XML"),
        ] {
            let e = format!("{:#}", parse(doc).unwrap_err());
            assert!(e.contains(want), "{doc}: {e}");
        }
    }
}
