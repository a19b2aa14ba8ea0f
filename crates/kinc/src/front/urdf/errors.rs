//! Malformed XML mapped to located diagnostics with hints.

use super::XACRO_HINT;
use super::xml::{XmlError, XmlErrorKind};
use crate::diag::{Code, Diagnostic, SourceFile};

pub(super) fn xml_error(source: &SourceFile, error: &XmlError) -> Diagnostic {
    use XmlErrorKind as K;
    let span = match &error.kind {
        // The text stops too early: point at its last character, where the file stops.
        K::EndOfText(_) => {
            let end = source.text.trim_end().len();
            source.span(end.saturating_sub(1), end)
        }
        _ => source.span(error.at, error.at.saturating_add(1)),
    };
    let (message, hint) = match &error.kind {
        // Only a declaration, comments or a DTD: nothing to read.
        K::NoRoot => return crate::front::empty::empty_file(source, "holds no XML element"),
        K::EndOfText(what) => (
            what.clone(),
            "the file ends early: is it truncated? Every element must be closed, ending with </robot>".to_string(),
        ),
        K::MismatchedEnd { expected, found } => (
            format!("</{found}> closes <{expected}>"),
            format!(
                "close <{expected}> (with </{expected}> or by ending its start tag with `/>`) before </{found}>"
            ),
        ),
        K::UnknownPrefix(prefix) if prefix == "xacro" => {
            return Diagnostic::error(
                Code::Syntax,
                format!("`{}` uses xacro, which is not URDF", source.path),
                span,
            )
            .with_hint(XACRO_HINT);
        }
        K::UnknownPrefix(prefix) => (
            format!("the prefix `{prefix}` is not declared"),
            format!("declare the prefix on <robot>: xmlns:{prefix}=\"...\""),
        ),
        K::BadReference(name) if name.is_empty() => (
            "a `&` that starts no entity or character reference".to_string(),
            "write a literal `&` as `&amp;`".to_string(),
        ),
        K::BadReference(name) => (
            format!("the entity `&{name};` is not declared"),
            "write a literal `&` as `&amp;`".to_string(),
        ),
        K::LessThanInValue => (
            "a `<` in an attribute value".to_string(),
            "write a literal `<` as `&lt;`".to_string(),
        ),
        K::DuplicateAttribute(name) => (
            format!("the attribute `{name}` appears twice"),
            format!("remove one of the two `{name}`"),
        ),
        K::BadComment => (
            "`--` inside a comment".to_string(),
            "a comment cannot contain `--`".to_string(),
        ),
        K::SecondRoot => (
            "a second root element".to_string(),
            "a file holds one <robot>: put every <link> and <joint> inside it".to_string(),
        ),
        K::TextOutsideRoot => (
            "text outside the root element".to_string(),
            "remove it, or put it in a comment <!-- ... -->".to_string(),
        ),
        K::EntityLoop(name) => (
            format!("the entity `&{name};` refers to itself or nests too deep"),
            "write the text out: robot files need no nested entities".to_string(),
        ),
        K::MarkupEntity(name) => (
            format!("the entity `&{name};` holds elements, which kinc does not expand"),
            "write the elements out, or generate them with xacro macros".to_string(),
        ),
        K::TooDeep => (
            format!("elements nested more than {} deep", super::xml::MAX_NESTING),
            "robot files nest a few levels: is this the right file?".to_string(),
        ),
        K::Other(message) => (
            message.clone(),
            "check the XML here: every element closed, every attribute value quoted, and every `<?...?>` and `<!--...-->` ended".to_string(),
        ),
    };
    Diagnostic::error(Code::Syntax, format!("malformed XML: {message}"), span).with_hint(hint)
}
