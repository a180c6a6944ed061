//! A minimal XML tree (the model descriptions are small and machine-written).

#[derive(Clone, Debug, Default)]
pub struct Element {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
}

impl Element {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// Parses `xml` into its root element.
pub fn parse_xml(xml: &str) -> Result<Element, String> {
    use xmlparser::{ElementEnd, Token, Tokenizer};
    let mut stack: Vec<Element> = vec![Element::default()];
    for token in Tokenizer::from(xml) {
        match token.map_err(|e| e.to_string())? {
            Token::ElementStart { local, .. } => stack.push(Element {
                name: local.to_string(),
                ..Element::default()
            }),
            Token::Attribute { local, value, .. } => {
                let top = stack.last_mut().ok_or("attribute outside an element")?;
                top.attrs
                    .push((local.to_string(), unescape(value.as_str())));
            }
            Token::ElementEnd { end, .. } => match end {
                ElementEnd::Open => {}
                ElementEnd::Empty | ElementEnd::Close(..) => {
                    let done = stack.pop().ok_or("unbalanced XML")?;
                    if let ElementEnd::Close(_, name) = end {
                        if name.as_str() != done.name {
                            return Err(format!("</{}> closes <{}>", name.as_str(), done.name));
                        }
                    }
                    stack
                        .last_mut()
                        .ok_or("unbalanced XML")?
                        .children
                        .push(done);
                }
            },
            _ => {}
        }
    }
    let mut doc = stack.pop().ok_or("unbalanced XML")?;
    if !stack.is_empty() || doc.children.len() != 1 {
        return Err("the document must have exactly one root element".into());
    }
    Ok(doc.children.remove(0))
}
