//! A streaming XML reader: the text is read once, front to back, and each element under the
//! root is handed over as a small tree of its own, then dropped.
//!
//! A tree of the whole document costs several times the text (over 300 MB for a 44 MB file of
//! 400k links), and it would be alive together with the robot read from it; one top-level
//! element at a time holds no more than the largest `<link>` or `<joint>`. The tokens come from
//! `quick-xml`, which checks tags, end tags, attribute syntax, comments and namespace prefixes;
//! this layer adds what a document needs beyond its tokens (one root element, no text outside
//! it, declared entities, no `<` in attribute values, attribute values normalised as XML says)
//! and keeps the byte ranges that diagnostics point at.

use super::entities::Expansion;
use quick_xml::NsReader;
use quick_xml::errors::{Error as QuickError, IllFormedError, SyntaxError};
use quick_xml::escape::EscapeError;
use quick_xml::events::attributes::AttrError;
use quick_xml::events::{BytesStart, Event};
use quick_xml::name::ResolveResult;
use std::borrow::Cow;
use std::collections::HashMap;
use std::ops::Range;

/// An element with its attributes and child elements.
#[derive(Debug)]
pub(super) struct Element<'t> {
    /// The local name: `joint` for `<joint>` and for `<x:joint>`.
    pub(super) name: &'t str,
    /// The namespace URI the element is in, if any.
    pub(super) namespace: Option<String>,
    /// From the `<` to one past the `>` of the start tag.
    pub(super) tag: Range<usize>,
    /// The attributes, namespace declarations (`xmlns`, `xmlns:p`) left out.
    pub(super) attributes: Vec<Attribute<'t>>,
    /// The child elements, in file order.
    pub(super) children: Vec<Element<'t>>,
}

/// An attribute with its value as XML reads it.
#[derive(Debug)]
pub(super) struct Attribute<'t> {
    /// The local name.
    pub(super) name: &'t str,
    /// Whether the name has a prefix (`xacro:name`, `xml:lang`): such attributes are not URDF's.
    pub(super) namespaced: bool,
    /// The value with references expanded and line ends and tabs read as spaces.
    pub(super) value: Cow<'t, str>,
    /// The value as written, between the quotes.
    pub(super) raw: Range<usize>,
    /// The name, as written with its prefix.
    pub(super) qualified: Range<usize>,
}

impl<'t> Element<'t> {
    /// The attribute `name` in no namespace.
    pub(super) fn attribute(&self, name: &str) -> Option<&Attribute<'t>> {
        self.attributes
            .iter()
            .find(|a| !a.namespaced && a.name == name)
    }

    /// The child elements in this element's own namespace.
    pub(super) fn elements(&self) -> impl Iterator<Item = &Element<'t>> {
        self.children
            .iter()
            .filter(move |c| c.namespace == self.namespace)
    }

    /// The first child element called `name`, in this element's namespace.
    pub(super) fn first_element(&self, name: &str) -> Option<&Element<'t>> {
        self.elements().find(|e| e.name == name)
    }
}

impl Attribute<'_> {
    /// The local name.
    pub(super) fn name(&self) -> &str {
        self.name
    }

    /// The value as XML reads it.
    pub(super) fn value(&self) -> &str {
        &self.value
    }

    /// The whole attribute, from its name to its closing quote.
    pub(super) fn range(&self) -> Range<usize> {
        self.qualified.start..self.raw.end + 1
    }
}

/// What the stream hands over, in file order.
pub(super) enum Visit<'t> {
    /// The root element, without its children.
    Root(Element<'t>),
    /// An element directly under the root, with everything inside it.
    Child(Element<'t>),
}

/// What the whole document showed, once read without errors.
#[derive(Debug, Default)]
pub(super) struct Document {
    /// The start tag of the first element, at any depth, in a namespace the caller watches
    /// for (see [`read`]).
    pub(super) watched: Option<Range<usize>>,
}

/// Why the text is not a well-formed XML document, and where.
#[derive(Debug)]
pub(super) struct XmlError {
    pub(super) kind: XmlErrorKind,
    /// The byte offset the error is reported at.
    pub(super) at: usize,
}

/// The kinds of malformed XML that get their own advice.
#[derive(Debug)]
pub(super) enum XmlErrorKind {
    /// No element at all: only a declaration, comments, a DTD or nothing.
    NoRoot,
    /// The text ends inside an element, a tag, a comment or a declaration.
    EndOfText(String),
    /// `</found>` where `</expected>` closes the open element.
    MismatchedEnd { expected: String, found: String },
    /// An element prefix no `xmlns:prefix` declares.
    UnknownPrefix(String),
    /// `&name;` for an entity that is not declared, or a `&` that starts no reference.
    BadReference(String),
    /// A `<` inside an attribute value.
    LessThanInValue,
    /// One attribute twice in a start tag.
    DuplicateAttribute(String),
    /// `--` inside a comment.
    BadComment,
    /// A second element after the root element closed.
    SecondRoot,
    /// Text other than white space before or after the root element.
    TextOutsideRoot,
    /// An entity whose text refers to itself, directly or through others, or nests too deep.
    EntityLoop(String),
    /// A reference to an entity whose text holds markup, which kinc does not expand.
    MarkupEntity(String),
    /// Elements nested more than [`MAX_NESTING`] deep.
    TooDeep,
    /// Anything else the tokenizer reports, in its words.
    Other(String),
}

impl XmlError {
    fn new(kind: XmlErrorKind, at: usize) -> XmlError {
        XmlError { kind, at }
    }
}

/// How deep below the root elements are kept: the root's children (`<link>`, `<joint>`) and
/// theirs (`<origin>`, `<axis>`, ...), all a URDF reader reads. Deeper elements (the
/// geometry of a `<visual>`) are checked as they stream past and not kept, so that deep
/// nesting costs no memory.
const KEPT_DEPTH: usize = 2;

/// How deeply elements may nest. Robot files nest a few levels; `quick-xml` counts nesting in
/// 16 bits (and overflows past 65535), so the reader stops well before.
pub(super) const MAX_NESTING: usize = 1024;

/// Reads `text` as one XML document, calling `visit` with the root element and then with each
/// element directly under it, complete (down to [`KEPT_DEPTH`]), as soon as it ends. `entities`
/// maps each declared entity to what it stands for (see [`super::entities::expansions`]);
/// [`Document::watched`] is the first element whose namespace URI `watch` picks out.
pub(super) fn read<'t>(
    text: &'t str,
    entities: &HashMap<&str, Expansion>,
    watch: impl Fn(&str) -> bool,
    mut visit: impl FnMut(Visit<'t>),
) -> Result<Document, XmlError> {
    // Positions are the reader's offsets in the text after a byte order mark.
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    let base = text.len() - body.len();
    let mut reader = NsReader::from_str(body);
    reader.config_mut().check_comments = true;
    let in_text = |offset: u64| usize::try_from(offset).map_or(text.len(), |p| base + p);
    let mut document = Document::default();
    let mut root_open = false;
    let mut root_seen = false;
    // The open elements below the root that are kept, and how many open below those.
    let mut open: Vec<Element<'t>> = Vec::new();
    let mut open_below: usize = 0;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| tokenizer_error(e, in_text(reader.error_position()), text))?;
        match event {
            Event::Start(ref start) | Event::Empty(ref start) => {
                let tag_start = offset_in(text, start).saturating_sub(1);
                if root_seen && !root_open {
                    return Err(XmlError::new(XmlErrorKind::SecondRoot, tag_start));
                }
                // The root, the kept elements, those below them, and this one.
                if 1 + open.len() + open_below >= MAX_NESTING {
                    return Err(XmlError::new(XmlErrorKind::TooDeep, tag_start));
                }
                let tag = tag_start..in_text(reader.buffer_position());
                let element = element(&reader, start, tag, text, entities)?;
                if element.namespace.as_deref().is_some_and(&watch) {
                    document.watched.get_or_insert_with(|| element.tag.clone());
                }
                let empty = matches!(event, Event::Empty(_));
                if !root_seen {
                    root_seen = true;
                    root_open = !empty;
                    visit(Visit::Root(element));
                } else if open.len() >= KEPT_DEPTH || open_below > 0 {
                    open_below += usize::from(!empty);
                } else if empty {
                    deliver(element, &mut open, &mut visit);
                } else {
                    open.push(element);
                }
            }
            Event::End(_) if open_below > 0 => open_below -= 1,
            Event::End(_) => match open.pop() {
                Some(element) => deliver(element, &mut open, &mut visit),
                // quick-xml checks that end tags match, so this closes the root.
                None => root_open = false,
            },
            Event::Text(ref t) if !root_open && !t.iter().all(u8::is_ascii_whitespace) => {
                let at =
                    offset_in(text, t) + t.iter().take_while(|b| b.is_ascii_whitespace()).count();
                return Err(XmlError::new(XmlErrorKind::TextOutsideRoot, at));
            }
            Event::CData(ref t) if !root_open => {
                return Err(XmlError::new(
                    XmlErrorKind::TextOutsideRoot,
                    offset_in(text, t),
                ));
            }
            Event::GeneralRef(ref r) => {
                let at = offset_in(text, r).saturating_sub(1);
                if !root_open {
                    return Err(XmlError::new(XmlErrorKind::TextOutsideRoot, at));
                }
                let name = String::from_utf8_lossy(r);
                if r.is_char_ref() {
                    if r.resolve_char_ref().is_err() {
                        return Err(XmlError::new(
                            XmlErrorKind::BadReference(name.into_owned()),
                            at,
                        ));
                    }
                } else if quick_xml::escape::resolve_predefined_entity(&name).is_none() {
                    match entities.get(name.as_ref()) {
                        Some(entity) if entity.markup => {
                            return Err(XmlError::new(
                                XmlErrorKind::MarkupEntity(name.into_owned()),
                                at,
                            ));
                        }
                        Some(_) => {}
                        None => {
                            return Err(XmlError::new(
                                XmlErrorKind::BadReference(name.into_owned()),
                                at,
                            ));
                        }
                    }
                }
            }
            Event::Eof if root_open => {
                return Err(XmlError::new(
                    XmlErrorKind::EndOfText("the root element is not closed".into()),
                    text.len(),
                ));
            }
            Event::Eof if !root_seen => return Err(XmlError::new(XmlErrorKind::NoRoot, 0)),
            Event::Eof => return Ok(document),
            _ => {}
        }
    }
}

/// Hands a finished element to its parent, or to `visit` when it is directly under the root.
fn deliver<'t>(element: Element<'t>, open: &mut [Element<'t>], visit: &mut impl FnMut(Visit<'t>)) {
    match open.last_mut() {
        Some(parent) => parent.children.push(element),
        None => visit(Visit::Child(element)),
    }
}

/// The element of a start tag spanning `tag`, with its attributes read.
fn element<'t>(
    reader: &NsReader<&'t [u8]>,
    start: &BytesStart<'t>,
    tag: Range<usize>,
    text: &'t str,
    entities: &HashMap<&str, Expansion>,
) -> Result<Element<'t>, XmlError> {
    let content = tag.start + 1;
    let (resolved, local) = reader.resolver().resolve_element(start.name());
    let namespace = match resolved {
        ResolveResult::Unbound => None,
        ResolveResult::Bound(uri) => Some(String::from_utf8_lossy(uri.as_ref()).into_owned()),
        ResolveResult::Unknown(prefix) => {
            let prefix = String::from_utf8_lossy(&prefix).into_owned();
            return Err(XmlError::new(
                XmlErrorKind::UnknownPrefix(prefix),
                tag.start,
            ));
        }
    };
    let mut attributes = Vec::new();
    for attribute in start.attributes() {
        let attribute = attribute.map_err(|e| attribute_error(e, content, text))?;
        if attribute.key.as_namespace_binding().is_some() {
            continue;
        }
        let qualified = range_in(text, attribute.key.as_ref());
        let (resolved, local) = reader.resolver().resolve_attribute(attribute.key);
        if let ResolveResult::Unknown(prefix) = resolved {
            let prefix = String::from_utf8_lossy(&prefix).into_owned();
            return Err(XmlError::new(
                XmlErrorKind::UnknownPrefix(prefix),
                qualified.start,
            ));
        }
        let raw = range_in(text, &attribute.value);
        let value = attribute_value(text, raw.clone(), entities)?;
        attributes.push(Attribute {
            name: text_of(text, local.as_ref()),
            namespaced: attribute.key.prefix().is_some(),
            value,
            raw,
            qualified,
        });
    }
    Ok(Element {
        name: text_of(text, local.as_ref()),
        namespace,
        tag,
        attributes,
        children: Vec::new(),
    })
}

/// An attribute value as XML reads it: white space characters written literally become spaces
/// (a line end `\r\n` one space), then references are replaced by what they stand for.
fn attribute_value<'t>(
    text: &'t str,
    raw: Range<usize>,
    entities: &HashMap<&str, Expansion>,
) -> Result<Cow<'t, str>, XmlError> {
    let written = text.get(raw.clone()).unwrap_or("");
    if let Some(i) = written.find('<') {
        return Err(XmlError::new(XmlErrorKind::LessThanInValue, raw.start + i));
    }
    let normalised: Cow<str> = if written.contains(['\t', '\r', '\n']) {
        Cow::Owned(
            written
                .replace("\r\n", " ")
                .replace(['\t', '\r', '\n'], " "),
        )
    } else {
        Cow::Borrowed(written)
    };
    // An entity whose text holds markup puts a `<` in the value (an `&lt;` does not).
    let mut markup = false;
    let resolve = |name: &str| {
        quick_xml::escape::resolve_predefined_entity(name).or_else(|| {
            let entity = entities.get(name)?;
            markup |= entity.markup;
            Some(entity.text.as_str())
        })
    };
    let unescaped = quick_xml::escape::unescape_with(&normalised, resolve).map_err(|e| {
        let (kind, in_value) = reference_error(e, &normalised);
        XmlError::new(kind, raw.start + raw_offset(written, in_value))
    })?;
    if markup {
        return Err(XmlError::new(XmlErrorKind::LessThanInValue, raw.start));
    }
    Ok(match unescaped {
        // Nothing was replaced, nor normalised: the value is the text as written.
        Cow::Borrowed(_) if matches!(normalised, Cow::Borrowed(_)) => Cow::Borrowed(written),
        value => Cow::Owned(value.into_owned()),
    })
}

/// The error of a bad reference found while expanding `value` (an attribute value or an
/// entity's text), and the byte offset in `value` of its `&`.
pub(super) fn reference_error(error: EscapeError, value: &str) -> (XmlErrorKind, usize) {
    match error {
        EscapeError::UnrecognizedEntity(range, name) => (
            XmlErrorKind::BadReference(name),
            range.start.saturating_sub(1),
        ),
        EscapeError::UnterminatedEntity(range) => {
            (XmlErrorKind::BadReference(String::new()), range.start)
        }
        EscapeError::InvalidCharRef(_) => (
            XmlErrorKind::BadReference(String::new()),
            value.find("&#").unwrap_or(0),
        ),
    }
}

/// The byte offset in `written` of byte `index` of its normalised form, in which each `\r\n`
/// became one space.
fn raw_offset(written: &str, index: usize) -> usize {
    let bytes = written.as_bytes();
    let mut raw = 0;
    for _ in 0..index {
        if raw >= bytes.len() {
            break;
        }
        raw += if bytes[raw..].starts_with(b"\r\n") {
            2
        } else {
            1
        };
    }
    raw
}

/// quick-xml's error at byte `at` as an [`XmlError`].
fn tokenizer_error(error: QuickError, at: usize, text: &str) -> XmlError {
    let at = at.min(text.len());
    let kind = match &error {
        QuickError::Syntax(
            SyntaxError::UnclosedTag
            | SyntaxError::UnclosedComment
            | SyntaxError::UnclosedDoctype
            | SyntaxError::UnclosedCData
            | SyntaxError::UnclosedPI
            | SyntaxError::UnclosedXmlDecl
            | SyntaxError::UnclosedSingleQuotedAttributeValue
            | SyntaxError::UnclosedDoubleQuotedAttributeValue,
        ) => return XmlError::new(XmlErrorKind::EndOfText(error.to_string()), text.len()),
        QuickError::IllFormed(IllFormedError::MismatchedEndTag { expected, found }) => {
            XmlErrorKind::MismatchedEnd {
                expected: expected.clone(),
                found: found.clone(),
            }
        }
        QuickError::IllFormed(IllFormedError::DoubleHyphenInComment) => XmlErrorKind::BadComment,
        QuickError::IllFormed(IllFormedError::UnclosedReference) => {
            XmlErrorKind::BadReference(String::new())
        }
        QuickError::InvalidAttr(e) => return attribute_error(e.clone(), at, text),
        _ => XmlErrorKind::Other(error.to_string()),
    };
    XmlError::new(kind, at)
}

/// An attribute syntax error of the start tag whose name begins at byte `content`.
fn attribute_error(error: AttrError, content: usize, text: &str) -> XmlError {
    let at = |offset: usize| (content + offset).min(text.len());
    match error {
        AttrError::Duplicated(offset, _) => {
            let name: String = text
                .get(at(offset)..)
                .unwrap_or("")
                .chars()
                .take_while(|&c| !(c == '=' || c.is_whitespace()))
                .take(100)
                .collect();
            XmlError::new(XmlErrorKind::DuplicateAttribute(name), at(offset))
        }
        AttrError::ExpectedEq(offset)
        | AttrError::ExpectedValue(offset)
        | AttrError::UnquotedValue(offset)
        | AttrError::ExpectedQuote(offset, _) => {
            XmlError::new(XmlErrorKind::Other(error.to_string()), at(offset))
        }
    }
}

/// The byte offset of `part` in `text`; `part` is a slice of it, as every slice quick-xml
/// hands out for a text it was given whole.
fn offset_in(text: &str, part: &[u8]) -> usize {
    let start = text.as_ptr() as usize;
    (part.as_ptr() as usize)
        .checked_sub(start)
        .filter(|&offset| offset <= text.len())
        .unwrap_or(0)
}

/// The byte range of `part` in `text`.
fn range_in(text: &str, part: &[u8]) -> Range<usize> {
    let start = offset_in(text, part);
    start..(start + part.len()).min(text.len())
}

/// `part` (a slice of `text` on character boundaries, as names are) as text.
fn text_of<'t>(text: &'t str, part: &[u8]) -> &'t str {
    text.get(range_in(text, part)).unwrap_or("")
}
