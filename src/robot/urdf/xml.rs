//! The bounded, non-recursive first pass over URDF text.
//!
//! urdf-rs parses with recursive code (its tree conversion recurses once per nesting level, and
//! so do its printer and deserializer): a file nested 20,000 levels deep overflows the stack of
//! the importer's process, and 500 levels are enough on a 256 KB worker thread. Its cost is also
//! about 12 µs and 1.3 KB of memory per element. So before urdf-rs sees anything, this pass
//! streams the text through quick-xml's tokenizer (a loop, no recursion) and enforces
//!
//! - size ≤ [`MAX_URDF_BYTES`], nesting depth ≤ [`MAX_DEPTH`], at most [`MAX_ELEMENTS`]
//!   elements and [`MAX_ATTRIBUTES`] attributes, attribute values ≤ [`MAX_ATTRIBUTE_BYTES`];
//! - well-formed XML with one root element `<robot>`, no DOCTYPE (URDFs have none, and a DTD
//!   is where two parsers disagree most about where markup ends);
//!
//! and writes a canonical copy: elements and attributes only, names checked against a strict
//! name syntax, values re-escaped, comments, processing instructions and text dropped (URDF
//! carries everything in attributes; urdf-rs reads no text). urdf-rs then parses that copy, so
//! it sees exactly the tree that was checked: no difference between two parsers' ideas of a
//! comment or a CDATA section can smuggle unchecked nesting past the limits.
//!
//! Error messages never quote the file: they give a byte offset and what is wrong.

use std::fmt::Write as _;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::error::{Error, Result};

/// Largest URDF accepted (16 MiB). The default robot is 4 KB; a detailed real robot with
/// visuals, collisions and sensor plugins is a few hundred KB.
pub const MAX_URDF_BYTES: usize = 16 << 20;
/// Deepest element nesting accepted. Real URDFs nest 5–8 levels (robot → link → visual →
/// geometry → mesh; gazebo plugin blocks a few more); 32 leaves room and keeps urdf-rs's
/// recursion far from the end of a 256 KB thread stack (tested).
pub const MAX_DEPTH: usize = 32;
/// Most elements accepted: 100 × the default robot's 93, enough for a 100-link robot with
/// visuals, collisions and transmissions. urdf-rs needs about 12 µs and 1.3 KB per element, so
/// the worst accepted file costs about 0.1 s and tens of MB, not seconds and gigabytes.
pub const MAX_ELEMENTS: usize = 10_000;
/// Most attributes accepted in the whole file (4 per element on average; the default has 86).
pub const MAX_ATTRIBUTES: usize = 40_000;
/// Longest attribute value accepted (a mesh path or a name; 4 KiB is PATH_MAX on Linux).
pub const MAX_ATTRIBUTE_BYTES: usize = 4096;

/// Checks `text` against the limits and the URDF shape and returns the canonical copy that
/// urdf-rs may parse. `file` names the source in errors.
pub(crate) fn canonical(text: &str, file: &str) -> Result<String> {
    let xml = |reason: String| Error::urdf(file, "XML", reason);
    if text.len() > MAX_URDF_BYTES {
        return Err(Error::urdf(file, "file", too_large(text.len())));
    }
    let mut reader = Reader::from_str(text);
    {
        let c = reader.config_mut();
        c.check_end_names = true;
        c.expand_empty_elements = false;
        c.trim_text(false);
    }
    let mut out = String::with_capacity(text.len().min(1 << 20));
    let mut depth = 0usize;
    let mut elements = 0usize;
    let mut attributes = 0usize;
    let mut root_seen = false;
    let mut root_done = false;
    loop {
        let at = reader.buffer_position();
        let event = match reader.read_event() {
            Ok(e) => e,
            Err(e) => {
                return Err(xml(format!("malformed URDF (XML) at byte {}: {}", reader.error_position(), describe(&e))))
            }
        };
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let empty = matches!(event, Event::Empty(_));
                if root_done {
                    return Err(xml(format!(
                        "malformed URDF (XML) at byte {at}: a second element after the root element"
                    )));
                }
                let name = element_name(e)
                    .ok_or_else(|| xml(format!("malformed URDF (XML) at byte {at}: invalid element name")))?;
                if !root_seen {
                    if name != "robot" {
                        return Err(not_a_urdf(file, "the root element is not <robot>"));
                    }
                    root_seen = true;
                }
                elements += 1;
                if elements > MAX_ELEMENTS {
                    return Err(xml(format!("more than {MAX_ELEMENTS} elements (the limit; byte {at})")));
                }
                out.push('<');
                out.push_str(name);
                for a in e.attributes() {
                    let a =
                        a.map_err(|e| xml(format!("malformed URDF (XML) at byte {at}: {}", describe(&e.into()))))?;
                    attributes += 1;
                    if attributes > MAX_ATTRIBUTES {
                        return Err(xml(format!("more than {MAX_ATTRIBUTES} attributes (the limit; byte {at})")));
                    }
                    let key = std::str::from_utf8(a.key.as_ref())
                        .ok()
                        .filter(|k| is_name(k))
                        .ok_or_else(|| xml(format!("malformed URDF (XML) at byte {at}: invalid attribute name")))?;
                    if a.value.len() > MAX_ATTRIBUTE_BYTES {
                        return Err(xml(format!(
                            "an attribute value at byte {at} is {} bytes long, more than the limit of {MAX_ATTRIBUTE_BYTES}",
                            a.value.len()
                        )));
                    }
                    let value = a.decode_and_unescape_value(reader.decoder()).map_err(|e| {
                        xml(format!("malformed URDF (XML) at byte {at}: attribute value: {}", describe(&e)))
                    })?;
                    // `write!` to a String cannot fail.
                    let _ = write!(out, " {key}=\"{}\"", quick_xml::escape::escape(value.as_ref()));
                }
                if empty {
                    out.push_str("/>");
                    if depth == 0 {
                        root_done = true;
                    }
                } else {
                    out.push('>');
                    depth += 1;
                    if depth > MAX_DEPTH {
                        return Err(xml(format!(
                            "elements nested deeper than {MAX_DEPTH} levels (the limit; byte {at})"
                        )));
                    }
                }
            }
            Event::End(ref e) => {
                // quick-xml has checked that the name matches the start tag's.
                let qname = e.name();
                let name = std::str::from_utf8(qname.as_ref())
                    .ok()
                    .filter(|n| is_name(n))
                    .ok_or_else(|| xml(format!("malformed URDF (XML) at byte {at}: invalid element name")))?;
                out.push_str("</");
                out.push_str(name);
                out.push('>');
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    root_done = true;
                }
            }
            Event::Text(ref t) => {
                if depth == 0 && !t.iter().all(u8::is_ascii_whitespace) {
                    return Err(not_a_urdf(file, "text outside the root element"));
                }
            }
            Event::CData(_) => {
                if depth == 0 {
                    return Err(not_a_urdf(file, "CDATA outside the root element"));
                }
            }
            Event::GeneralRef(ref r) => {
                if depth == 0 {
                    return Err(not_a_urdf(file, "text outside the root element"));
                }
                let known = match r.resolve_char_ref() {
                    Ok(Some(_)) => true,
                    Ok(None) => matches!(r.as_ref(), b"lt" | b"gt" | b"amp" | b"apos" | b"quot"),
                    Err(_) => false,
                };
                if !known {
                    return Err(xml(format!(
                        "malformed URDF (XML) at byte {at}: unknown entity or character reference"
                    )));
                }
            }
            Event::DocType(_) => {
                return Err(xml(format!("a DOCTYPE declaration at byte {at}: not allowed in a URDF")));
            }
            Event::Decl(_) | Event::PI(_) | Event::Comment(_) => {}
            Event::Eof => break,
        }
    }
    if !root_seen {
        return Err(not_a_urdf(file, "no <robot> element"));
    }
    if depth != 0 {
        return Err(xml(format!("malformed URDF (XML): {depth} element(s) not closed at the end of the file")));
    }
    Ok(out)
}

pub(crate) fn too_large(len: usize) -> String {
    format!("{len} bytes, more than the limit of {MAX_URDF_BYTES} bytes (16 MiB)")
}

fn not_a_urdf(file: &str, why: &str) -> Error {
    Error::urdf(file, "XML", format!("not a URDF: {why}"))
}

/// The element's name if it has the strict name syntax of [`is_name`].
fn element_name<'a>(e: &'a BytesStart<'_>) -> Option<&'a str> {
    let n = std::str::from_utf8(e.name().into_inner()).ok()?;
    is_name(n).then_some(n)
}

/// A conservative XML name: a letter, `_` or `:` first, then letters, digits, `-`, `.`, `_`,
/// `:` (letters and digits in the Unicode sense). Anything else is rejected, so the canonical
/// copy cannot be read differently by another parser.
fn is_name(n: &str) -> bool {
    let mut chars = n.chars();
    let first_ok = matches!(chars.next(), Some(c) if c.is_alphabetic() || c == '_' || c == ':');
    first_ok
        && n.len() <= MAX_ATTRIBUTE_BYTES
        && chars.all(|c| c.is_alphanumeric() || matches!(c, '-' | '.' | '_' | ':'))
}

/// What a quick-xml error says, without quoting the document (some of its messages name tags).
fn describe(e: &quick_xml::Error) -> String {
    use quick_xml::errors::IllFormedError as I;
    use quick_xml::Error as E;
    match e {
        E::Syntax(s) => s.to_string(),
        E::IllFormed(I::MismatchedEndTag { .. }) => "an end tag does not match its start tag".into(),
        E::IllFormed(I::UnmatchedEndTag(_)) => "an end tag without a start tag".into(),
        E::IllFormed(I::MissingEndTag(_)) => "an element is not closed".into(),
        E::IllFormed(I::MissingDeclVersion(_)) => "the XML declaration has no version".into(),
        E::IllFormed(I::MissingDoctypeName) => "a DOCTYPE without a name".into(),
        E::IllFormed(I::DoubleHyphenInComment) => "'--' in a comment".into(),
        E::IllFormed(I::UnclosedReference) => "an entity reference without ';'".into(),
        E::InvalidAttr(_) => "an invalid attribute (duplicate, unquoted or without a value)".into(),
        E::Encoding(_) => "not valid UTF-8".into(),
        E::Escape(_) => "an invalid entity or character reference".into(),
        E::Namespace(_) => "an invalid namespace prefix".into(),
        E::Io(_) => "read error".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(text: &str) -> Result<String> {
        canonical(text, "t.urdf")
    }

    /// The error text, or a short panic (never the whole accepted document).
    fn e(text: &str) -> String {
        match c(text) {
            Err(e) => e.to_string(),
            Ok(out) => panic!("accepted a {}-byte document that should fail", out.len()),
        }
    }

    #[test]
    fn canonical_copy_keeps_elements_and_attributes_only() {
        let text = "<?xml version=\"1.0\"?>\n<!-- c <a><a> -->\n<robot name=\"r&amp;&#x41;\">\n  <link name='a'>some text<![CDATA[<x><x>]]><?pi <y>?></link>\n</robot>\n";
        assert_eq!(c(text).unwrap(), "<robot name=\"r&amp;A\"><link name=\"a\"></link></robot>");
    }

    #[test]
    fn limits_and_shape() {
        let deep = format!("<robot>{}{}</robot>", "<a>".repeat(MAX_DEPTH), "</a>".repeat(MAX_DEPTH));
        assert!(e(&deep).contains("nested deeper than 32"));
        let ok = format!("<robot>{}{}</robot>", "<a>".repeat(MAX_DEPTH - 1), "</a>".repeat(MAX_DEPTH - 1));
        assert!(c(&ok).is_ok());
        let many = format!("<robot>{}</robot>", "<a/>".repeat(MAX_ELEMENTS));
        assert!(e(&many).contains("more than 10000 elements"));
        let at_limit = format!(
            "<robot>{}</robot>",
            "<a b='1' c='2' d='3' e='4' f='5' g='6' h='7' i='8'/>".repeat(MAX_ATTRIBUTES / 8)
        );
        assert!(c(&at_limit).is_ok());
        let attrs = format!(
            "<robot x='1'>{}</robot>",
            "<a b='1' c='2' d='3' e='4' f='5' g='6' h='7' i='8'/>".repeat(MAX_ATTRIBUTES / 8)
        );
        assert!(e(&attrs).contains("more than 40000 attributes"));
        let long = format!("<robot name='{}'/>", "x".repeat(MAX_ATTRIBUTE_BYTES + 1));
        assert!(e(&long).contains("4097 bytes long"));
        for (text, needle) in [
            ("", "not a URDF: no <robot>"),
            ("root:x:0:0:secret", "not a URDF: text outside"),
            ("<html><robot/></html>", "not a URDF: the root element is not <robot>"),
            ("<robot/><robot/>", "a second element"),
            ("<robot><a></b></robot>", "does not match"),
            ("<robot><a>", "not closed"),
            ("<robot a='1' a='2'/>", "invalid attribute"),
            ("<robot>&bogus;</robot>", "unknown entity"),
            ("<!DOCTYPE r [<!ENTITY x 'y'>]><robot/>", "DOCTYPE"),
        ] {
            let m = e(text);
            assert!(m.contains(needle), "{text:?}: {m}");
        }
    }

    #[test]
    fn errors_do_not_quote_the_file() {
        for text in ["secret-token-123", "<secret-token-123/>", "<robot><secret-token-123></x></robot>"] {
            let m = e(text);
            assert!(!m.contains("secret"), "{m}");
        }
    }
}
