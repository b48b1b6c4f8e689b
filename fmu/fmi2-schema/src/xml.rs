//! Reading and writing a model-description document with serde and quick-xml, for every FMI
//! version's document type (`fmi3-schema` uses the same functions).
//!
//! - [`read`] deserializes, and a failure names where in the document it happened
//!   (`ModelVariables/ScalarVariable[3]/Real/@start: ...`), since a third-party FMU's XML is
//!   bad input that must be pointed at, not a panic or a bare "invalid type".
//! - [`write`](fn@write) serializes with two-space indentation and every special character
//!   escaped, so no caller escapes by hand.
//! - [`decode`] turns the bytes of a file into text per its XML declaration; [`root_attribute`]
//!   reads one attribute of the root element (the `fmiVersion`) before the document is typed.
//! - [`XsValue`] writes numbers as `xs:double` / `xs:float` / integers: floats keep a decimal
//!   point (`0.0`, `1500.0`) and infinities are `INF`, as the schema spells them; the `opt`,
//!   `list` and `opt_list` functions apply it in `serialize_with`.

use quick_xml::events::Event;
use serde::de::DeserializeOwned;
use serde::{Serialize, Serializer};
use std::fmt;

/// A document that could not be read or written: where, and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct XmlError {
    /// The element path (`ModelVariables/Float64[2]/@start`); empty at the root.
    pub path: String,
    pub message: String,
}

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

impl std::error::Error for XmlError {}

/// The document `T` from its XML text.
pub fn read<T: DeserializeOwned>(xml: &str) -> Result<T, XmlError> {
    let mut de = quick_xml::de::Deserializer::from_str(xml);
    serde_path_to_error::deserialize(&mut de).map_err(|e| XmlError {
        path: element_path(e.path()),
        message: e.into_inner().to_string(),
    })
}

/// A serde path as the elements a reader finds in the file: `$value` (the anonymous list of
/// mixed child elements) disappears, a list index becomes 1-based, and an item of a mixed list
/// is named by its element (`ModelVariables/Float64[2]`).
fn element_path(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut parts: Vec<String> = Vec::new();
    let (mut mixed, mut index) = (false, None);
    for segment in path.iter() {
        match segment {
            Segment::Map { key } if key == "$value" => mixed = true,
            Segment::Seq { index: i } if mixed => (mixed, index) = (false, Some(i + 1)),
            Segment::Seq { index: i } => {
                if let Some(last) = parts.last_mut() {
                    last.push_str(&format!("[{}]", i + 1));
                }
            }
            Segment::Enum { variant } => match index.take() {
                Some(i) => parts.push(format!("{variant}[{i}]")),
                None => parts.push(variant.clone()),
            },
            Segment::Map { key } => parts.push(key.clone()),
            Segment::Unknown => parts.push("?".into()),
        }
    }
    parts.join("/")
}

/// The XML text of `doc` as the root element `root`, with the XML declaration, two-space
/// indentation and a final newline.
pub fn write<T: Serialize>(root: &str, doc: &T) -> Result<String, XmlError> {
    let mut text = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut ser =
        quick_xml::se::Serializer::with_root(&mut text, Some(root)).map_err(|e| XmlError {
            path: String::new(),
            message: e.to_string(),
        })?;
    ser.indent(' ', 2);
    ser.set_quote_level(quick_xml::se::QuoteLevel::Full);
    doc.serialize(ser).map_err(|e| XmlError {
        path: root.to_string(),
        message: e.to_string(),
    })?;
    text.push('\n');
    Ok(text)
}

/// The value of attribute `name` of the root element, unescaped; `None` when the text has no
/// root element or the root has no such attribute.
pub fn root_attribute(xml: &str, name: &str) -> Option<String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event().ok()? {
            Event::Start(e) | Event::Empty(e) => {
                let a = e.try_get_attribute(name).ok()??;
                return a.unescape_value().ok().map(|v| v.into_owned());
            }
            Event::Eof => return None,
            _ => {}
        }
    }
}

/// The text of an XML document in the encoding its declaration names: UTF-8 (also when it
/// names none, as XML 1.0 says) or ISO-8859-1, which maps each byte to the code point of the
/// same number. Tools such as Dymola have written the latter. `what` names the file in errors.
pub fn decode(bytes: &[u8], what: &str) -> Result<String, XmlError> {
    let fail = |message: String| XmlError {
        path: String::new(),
        message,
    };
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let declared = declared_encoding(bytes);
    match declared.as_deref().map(str::to_ascii_uppercase).as_deref() {
        None | Some("UTF-8" | "UTF8" | "US-ASCII" | "ASCII") => String::from_utf8(bytes.to_vec())
            .map_err(|e| {
                fail(format!(
                    "{what} is not valid UTF-8 (byte {}) and its XML declaration names no other encoding",
                    e.utf8_error().valid_up_to()
                ))
            }),
        Some("ISO-8859-1" | "ISO8859-1" | "ISO_8859-1" | "LATIN1" | "LATIN-1" | "L1") => {
            Ok(bytes.iter().map(|&b| char::from(b)).collect())
        }
        Some(_) => Err(fail(format!(
            "{what} is encoded as '{}'; only UTF-8 and ISO-8859-1 can be read",
            declared.unwrap_or_default()
        ))),
    }
}

/// The `encoding` of an `<?xml ...?>` declaration at the start of `bytes`, if there is one.
fn declared_encoding(bytes: &[u8]) -> Option<String> {
    let head = bytes.strip_prefix(b"<?xml")?;
    let decl = &head[..head.windows(2).position(|w| w == b"?>")?];
    let decl = std::str::from_utf8(decl).ok()?;
    let rest = decl[decl.find("encoding")? + "encoding".len()..].trim_start();
    let rest = rest.strip_prefix('=')?.trim_start();
    let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    let value = &rest[1..];
    Some(value[..value.find(quote)?].to_string())
}

/// A value of an XSD number type as the schema spells it.
pub trait XsValue {
    fn xs(&self) -> String;
}

macro_rules! xs_float {
    ($($t:ty),*) => {$(
        impl XsValue for $t {
            /// Rust's shortest round-trip form, which keeps `.0` on integral values, with the
            /// XSD spellings of the non-finite values.
            fn xs(&self) -> String {
                if self.is_nan() {
                    "NaN".into()
                } else if self.is_infinite() {
                    if *self > 0.0 { "INF".into() } else { "-INF".into() }
                } else {
                    format!("{self:?}")
                }
            }
        }
    )*};
}

macro_rules! xs_display {
    ($($t:ty),*) => {$(
        impl XsValue for $t {
            fn xs(&self) -> String {
                self.to_string()
            }
        }
    )*};
}

xs_float!(f32, f64);
xs_display!(i8, u8, i16, u16, i32, u32, i64, u64, bool);

/// `serialize_with` for an optional number attribute (with `skip_serializing_if`).
pub fn opt<T: XsValue, S: Serializer>(v: &Option<T>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(x) => s.serialize_str(&x.xs()),
        None => s.serialize_none(),
    }
}

/// `serialize_with` for an `xs:list` of numbers (`start="1.0 2.0"`).
pub fn list<T: XsValue, S: Serializer>(v: &[T], s: S) -> Result<S::Ok, S::Error> {
    let items: Vec<String> = v.iter().map(XsValue::xs).collect();
    s.serialize_str(&items.join(" "))
}

/// `serialize_with` for an optional `xs:list` (`dependencies=""` differs from no attribute).
pub fn opt_list<T: XsValue, S: Serializer>(v: &Option<Vec<T>>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(items) => list(items, s),
        None => s.serialize_none(),
    }
}

/// `deserialize_with` for an element that is read past (`<Annotations>`): it must have a field,
/// or a mixed-content `$value` beside it would take it for its own.
pub fn skip<'de, D: serde::Deserializer<'de>>(d: D) -> Result<(), D::Error> {
    <serde::de::IgnoredAny as serde::Deserialize>::deserialize(d).map(|_| ())
}
