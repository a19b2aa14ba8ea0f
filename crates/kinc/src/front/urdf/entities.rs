//! Internal XML entities: a bound on what they expand to, checked first, and the text each
//! one stands for.
//!
//! Loops and the "billion laughs" nesting are not the only danger: one large entity
//! referenced many times is one too (a 1 MB file whose 600 kB entity is referenced 1500 times
//! expands to nearly 1 GB). `check` reads the `<!ENTITY name "value">` declarations, bounds
//! the text each one expands to (nested references included), and adds that up over every
//! reference in the file, in one pass over the text. Once the total is known to be small,
//! `expansions` expands each declaration for the XML reader.

use super::xml::{XmlError, XmlErrorKind};
use crate::diag::{Code, Diagnostic, SourceFile};
use std::collections::HashMap;

/// The most text, in bytes, that entity references in one URDF file may expand to. Robot
/// files use entities, when at all, for a few short values.
pub const MAX_ENTITY_EXPANSION: usize = 4 << 20;

/// How deeply entity values are followed; [`expansions`] rejects deeper nesting as a loop.
const MAX_DEPTH: usize = 16;

/// The longest entity name looked for after a `&`.
const MAX_NAME: usize = 256;

/// The internal entity declarations of a text, by name.
pub(super) type Declarations<'t> = HashMap<&'t str, Declaration<'t>>;

/// One `<!ENTITY name "value">` declaration.
#[derive(Debug)]
pub(super) struct Declaration<'t> {
    value: &'t str,
    /// Byte offset of the value.
    value_start: usize,
    /// Byte range of the whole declaration.
    start: usize,
    end: usize,
}

/// The entity declarations of `source`, or an error when its entity references expand to
/// more than [`MAX_ENTITY_EXPANSION`] bytes, located at the declaration that contributes most.
#[allow(clippy::result_large_err)] // one diagnostic per file read, returned once
pub(super) fn check(source: &SourceFile) -> Result<Declarations<'_>, Diagnostic> {
    let text = source.text.as_str();
    let declarations = declarations(text);
    if declarations.is_empty() {
        return Ok(declarations);
    }
    let mut sizes: HashMap<&str, usize> = HashMap::new();
    for name in declarations.keys() {
        expanded_size(name, &declarations, &mut sizes, 0);
    }
    // Every reference in the file, declarations included (an over-estimate by their share).
    let mut total = 0usize;
    let mut by_entity: HashMap<&str, (usize, usize)> = HashMap::new();
    for name in references(text) {
        if let Some(&size) = sizes.get(name) {
            total = total.saturating_add(size);
            let entry = by_entity.entry(name).or_default();
            entry.0 = entry.0.saturating_add(size);
            entry.1 += 1;
        }
    }
    if total <= MAX_ENTITY_EXPANSION {
        return Ok(declarations);
    }
    let Some((name, (bytes, count))) = by_entity.into_iter().max_by_key(|&(n, (b, _))| (b, n))
    else {
        return Ok(declarations);
    };
    let span = declarations
        .get(name)
        .map_or(source.span(0, 1), |d| source.span(d.start, d.end));
    Err(Diagnostic::error(
        Code::ExpansionTooLarge,
        format!(
            "entity references expand to {total} bytes, more than the {MAX_ENTITY_EXPANSION} read; `&{name};` alone is referenced {count} times, {bytes} bytes in all"
        ),
        span,
    )
    .with_hint("write the text out, or generate the file with xacro properties: robot files need no large entities"))
}

/// The internal entity declarations of `text` by name (parameter and external entities are
/// left to the XML parser).
fn declarations(text: &str) -> Declarations<'_> {
    let mut out = HashMap::new();
    for (start, _) in text.match_indices("<!ENTITY") {
        let rest = &text[start + "<!ENTITY".len()..];
        let body = rest.trim_start();
        if body.starts_with('%') {
            continue;
        }
        let name_len = body.find(|c: char| c.is_whitespace()).unwrap_or(body.len());
        let (name, after) = body.split_at(name_len);
        let after = after.trim_start();
        let Some(quote) = after.chars().next().filter(|&c| c == '"' || c == '\'') else {
            continue;
        };
        let Some(len) = after[1..].find(quote) else {
            continue;
        };
        let value = &after[1..1 + len];
        let value_start = text.len() - after.len() + 1;
        let end = value_start + len + 1;
        let end = text[end..].find('>').map_or(end, |i| end + i + 1);
        out.entry(name).or_insert(Declaration {
            value,
            value_start,
            start,
            end,
        });
    }
    out
}

/// What an internal entity stands for.
#[derive(Debug)]
pub(super) struct Expansion {
    /// Its text, references inside it expanded.
    pub(super) text: String,
    /// Whether it holds markup: a `<` written in its declaration or in one it refers to (an
    /// `&lt;` is text, not markup).
    pub(super) markup: bool,
}

/// What each of the `declarations` stands for (from [`check`], which bounds the total). An
/// entity that refers to itself, or to an entity that is not declared, is an error at that
/// reference.
pub(super) fn expansions<'t>(
    declarations: &Declarations<'t>,
) -> Result<HashMap<&'t str, Expansion>, XmlError> {
    let mut expanded = HashMap::new();
    // In file order, so that the error reported for a loop is always the same one.
    let mut names: Vec<&str> = declarations.keys().copied().collect();
    names.sort_by_key(|name| declarations[name].start);
    for name in names {
        expand(name, declarations, &mut expanded, &mut Vec::new())?;
    }
    Ok(expanded)
}

/// Expands entity `name` into `expanded`, after the entities it refers to; `active` are the
/// entities being expanded around it.
fn expand<'t>(
    name: &'t str,
    declarations: &Declarations<'t>,
    expanded: &mut HashMap<&'t str, Expansion>,
    active: &mut Vec<&'t str>,
) -> Result<(), XmlError> {
    let Some(declaration) = declarations.get(name) else {
        return Ok(());
    };
    if expanded.contains_key(name) {
        return Ok(());
    }
    let reference_at = |inner: &str| {
        let at = declaration.value.find(&format!("&{inner};")).unwrap_or(0);
        declaration.value_start + at
    };
    let mut markup = declaration.value.contains('<');
    active.push(name);
    for inner in references(declaration.value) {
        if active.contains(&inner) || active.len() > MAX_DEPTH {
            let kind = XmlErrorKind::EntityLoop(inner.to_string());
            return Err(XmlError {
                kind,
                at: reference_at(inner),
            });
        }
        expand(inner, declarations, expanded, active)?;
        markup |= expanded.get(inner).is_some_and(|e| e.markup);
    }
    active.pop();
    let resolve = |inner: &str| {
        quick_xml::escape::resolve_predefined_entity(inner)
            .or_else(|| expanded.get(inner).map(|e| e.text.as_str()))
    };
    let text = quick_xml::escape::unescape_with(declaration.value, resolve)
        .map(|v| v.into_owned())
        .map_err(|e| {
            let (kind, at) = super::xml::reference_error(e, declaration.value);
            XmlError {
                kind,
                at: declaration.value_start + at,
            }
        })?;
    expanded.insert(name, Expansion { text, markup });
    Ok(())
}

/// An upper bound on the bytes entity `name` expands to, memoised in `sizes`.
fn expanded_size<'t>(
    name: &'t str,
    declarations: &Declarations<'t>,
    sizes: &mut HashMap<&'t str, usize>,
    depth: usize,
) -> usize {
    if let Some(&size) = sizes.get(name) {
        return size;
    }
    let Some(declaration) = declarations.get(name) else {
        return 0;
    };
    // In progress: a loop counts nothing more (the XML parser rejects it).
    sizes.insert(name, 0);
    let mut size = declaration.value.len();
    if depth < MAX_DEPTH {
        for inner in references(declaration.value) {
            let inner_size = expanded_size(inner, declarations, sizes, depth + 1);
            size = size.saturating_add(inner_size);
        }
    }
    sizes.insert(name, size);
    size
}

/// The names of the entity references (`&name;`) in `text`, character references excluded.
fn references(text: &str) -> impl Iterator<Item = &str> {
    text.match_indices('&').filter_map(move |(at, _)| {
        let rest = &text[at + 1..];
        // At most MAX_NAME bytes, cut back to a character boundary.
        let mut cut = rest.len().min(MAX_NAME);
        while !rest.is_char_boundary(cut) {
            cut -= 1;
        }
        let window = &rest[..cut];
        let end = window.find(';')?;
        let name = &window[..end];
        (!name.is_empty() && !name.starts_with('#')).then_some(name)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot(entity: &str, references: usize) -> String {
        let mut text = format!(
            "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n  <!ENTITY e \"{entity}\">\n]>\n<robot name=\"r\">\n<link name=\"base\"/>\n"
        );
        for i in 0..references {
            text.push_str(&format!("<link name=\"l{i}&e;\"/>\n"));
        }
        text.push_str("</robot>\n");
        text
    }

    #[test]
    fn a_large_entity_referenced_many_times_is_rejected_at_its_declaration() {
        let text = robot(&"x".repeat(600_000), 1500);
        let source = SourceFile::new("bomb.urdf", text);
        let started = std::time::Instant::now();
        let d = check(&source).expect_err("too large");
        assert!(started.elapsed().as_secs() < 5);
        assert_eq!(d.code, Code::ExpansionTooLarge);
        assert_eq!((d.span.line, d.span.column), (3, 3));
        assert!(d.message.contains("1500 times"), "{d}");
    }

    #[test]
    fn nested_entities_count_what_they_expand_to() {
        let mut text = String::from("<!DOCTYPE robot [\n<!ENTITY a \"aaaaaaaaaa\">\n");
        let mut previous = "a".to_string();
        for level in 0..7 {
            let name = format!("n{level}");
            let value = format!("&{previous};").repeat(10);
            text.push_str(&format!("<!ENTITY {name} \"{value}\">\n"));
            previous = name;
        }
        text.push_str(&format!("]>\n<robot name=\"&{previous};\"/>\n"));
        let d = check(&SourceFile::new("laughs.urdf", text)).expect_err("10^8 bytes");
        assert_eq!(d.code, Code::ExpansionTooLarge);
    }

    #[test]
    fn small_entities_are_fine() {
        assert!(check(&SourceFile::new("ok.urdf", robot("0.1", 100))).is_ok());
        assert!(check(&SourceFile::new("ok.urdf", "<robot name=\"a&amp;b\"/>")).is_ok());
    }
}
