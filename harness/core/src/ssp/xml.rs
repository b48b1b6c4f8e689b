//! A small namespace-resolved XML tree for reading SSD and SSV files, and the element writer
//! the SSD and OSP-IS writers share.
//!
//! SSP files are matched by namespace and local name (a tool may bind `ssd` to any prefix), and
//! every element keeps the byte range of its start tag so that an import error, or a later
//! scenario check, can point at `SystemStructure.ssd:line:col`. Text content is dropped: SSP 1.0
//! keeps everything this importer reads in attributes.

use anyhow::{anyhow, Result};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::name::ResolveResult;
use quick_xml::NsReader;
use std::ops::Range;

/// One element: namespace URI, local name, the name as written, attributes, children.
#[derive(Debug, Clone)]
pub struct Element {
    pub ns: String,
    pub name: String,
    /// The name as written (`ssd:Component`), for messages.
    pub qname: String,
    /// Attribute local names (or the qualified name for namespaced ones) and unescaped values.
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// Byte range of the start tag in the parsed text.
    pub span: Range<usize>,
}

impl Element {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// Is this `{ns}name`?
    pub fn is(&self, ns: &str, name: &str) -> bool {
        self.ns == ns && self.name == name
    }

    /// Children `{ns}name`, in document order.
    pub fn children_named<'a>(
        &'a self,
        ns: &'a str,
        name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.is(ns, name))
    }

    /// The first child `{ns}name`.
    pub fn child(&self, ns: &str, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.is(ns, name))
    }
}

/// Parse `text` into its root element.
pub fn parse(text: &str) -> Result<Element> {
    let mut reader = NsReader::from_str(text);
    let mut stack: Vec<Element> = Vec::new();
    loop {
        let start = reader.buffer_position() as usize;
        let (ns, event) = match reader.read_resolved_event() {
            Ok((ResolveResult::Bound(n), ev)) => {
                (String::from_utf8_lossy(n.as_ref()).into_owned(), ev)
            }
            Ok((_, ev)) => (String::new(), ev),
            Err(e) => return Err(anyhow!("XML error at byte {start}: {e}")),
        };
        let end = reader.buffer_position() as usize;
        match event {
            Event::Start(e) => stack.push(element(&reader, ns, &e, start..end)?),
            Event::Empty(e) => {
                let el = element(&reader, ns, &e, start..end)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => return Ok(el),
                }
            }
            Event::End(_) => {
                let el = stack.pop().ok_or_else(|| anyhow!("unbalanced end tag"))?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => return Ok(el),
                }
            }
            Event::Eof => return Err(anyhow!("the document has no root element")),
            _ => {}
        }
    }
}

fn element(
    reader: &NsReader<&[u8]>,
    ns: String,
    e: &BytesStart,
    span: Range<usize>,
) -> Result<Element> {
    let qname = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| anyhow!("<{qname}>: bad attribute: {err}"))?;
        let key = a.key;
        if key.as_ref().starts_with(b"xmlns") {
            continue;
        }
        let (bound, local) = reader.resolve_attribute(key);
        let k = match bound {
            ResolveResult::Unbound => String::from_utf8_lossy(local.as_ref()).into_owned(),
            _ => String::from_utf8_lossy(key.as_ref()).into_owned(),
        };
        let v = a
            .unescape_value()
            .map_err(|err| anyhow!("<{qname}> attribute {k}: {err}"))?;
        attrs.push((k, v.into_owned()));
    }
    Ok(Element {
        ns,
        name,
        qname,
        attrs,
        children: Vec::new(),
        span,
    })
}

/// An XML document written element by element through quick-xml, which escapes every
/// attribute value and text: the SSD and OSP-IS writers build their files with it, indented by
/// two spaces, after an XML declaration.
pub struct Writer {
    w: quick_xml::Writer<Vec<u8>>,
}

impl Writer {
    pub fn new() -> Result<Self> {
        let mut w = quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        Ok(Self { w })
    }

    fn tag<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
        let mut start = BytesStart::new(name);
        for &attr in attrs {
            start.push_attribute(attr);
        }
        start
    }

    /// `<name attrs.../>`.
    pub fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<()> {
        Ok(self.w.write_event(Event::Empty(Self::tag(name, attrs)))?)
    }

    /// `<name attrs...>`, closed by [`Writer::end`].
    pub fn start(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<()> {
        Ok(self.w.write_event(Event::Start(Self::tag(name, attrs)))?)
    }

    /// `</name>`.
    pub fn end(&mut self, name: &str) -> Result<()> {
        Ok(self.w.write_event(Event::End(BytesEnd::new(name)))?)
    }

    /// `<name attrs...>` … `</name>` around what `body` writes.
    pub fn element(
        &mut self,
        name: &str,
        attrs: &[(&str, &str)],
        body: impl FnOnce(&mut Self) -> Result<()>,
    ) -> Result<()> {
        self.start(name, attrs)?;
        body(self)?;
        self.end(name)
    }

    /// `<name>text</name>`.
    pub fn text(&mut self, name: &str, text: &str) -> Result<()> {
        self.start(name, &[])?;
        self.w.write_event(Event::Text(BytesText::new(text)))?;
        self.end(name)
    }

    /// `<name>` around one `item(self, x)` per item; nothing when there are none (SSP and OSP
    /// refuse empty connection and parameter lists).
    pub fn list<T>(
        &mut self,
        name: &str,
        items: &[T],
        mut item: impl FnMut(&mut Self, &T) -> Result<()>,
    ) -> Result<()> {
        if items.is_empty() {
            return Ok(());
        }
        self.element(name, &[], |w| items.iter().try_for_each(|x| item(w, x)))
    }

    /// The document's text, ending in a newline.
    pub fn finish(self) -> Result<String> {
        let mut text = String::from_utf8(self.w.into_inner())?;
        text.push('\n');
        Ok(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn namespaces_and_spans() {
        let text = "<?xml version=\"1.0\"?>\n<a:Root xmlns:a=\"urn:a\" x=\"1 &amp; 2\">\n  <a:Kid name=\"k\"/>\n</a:Root>";
        let root = parse(text).unwrap();
        assert!(root.is("urn:a", "Root"));
        assert_eq!(root.attr("x"), Some("1 & 2"));
        let kid = root.child("urn:a", "Kid").unwrap();
        assert_eq!(kid.qname, "a:Kid");
        assert_eq!(&text[kid.span.clone()], "<a:Kid name=\"k\"/>");
    }

    #[test]
    fn the_writer_escapes_and_reads_back() {
        let mut w = Writer::new().unwrap();
        w.element(
            "a:Root",
            &[("xmlns:a", "urn:a"), ("x", "1 & \"2\" <3>")],
            |w| {
                w.list("a:Kids", &["k", "l"], |w, k| {
                    w.empty("a:Kid", &[("name", k)])
                })?;
                w.list::<&str>("a:None", &[], |_, _| unreachable!())?;
                w.text("a:T", "x < y")
            },
        )
        .unwrap();
        let text = w.finish().unwrap();
        assert!(text.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a:Root"));
        assert!(!text.contains("a:None"));
        let root = parse(&text).unwrap();
        assert_eq!(root.attr("x"), Some("1 & \"2\" <3>"));
        let kids = root.child("urn:a", "Kids").unwrap();
        assert_eq!(kids.children_named("urn:a", "Kid").count(), 2);
    }
}
