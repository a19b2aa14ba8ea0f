//! Text from robot files made safe to show: every name, path and message that reaches a
//! terminal, a comment or doc comment of generated code, or a `cargo:` directive goes through
//! here, so that a name cannot start a new line of code or a new directive, move the cursor,
//! ring the bell or reorder what a reader sees.
//!
//! Unsafe characters ([`is_unsafe`]) are control characters (C0, DEL, C1), bidirectional
//! formatting (`U+202A`–`U+202E`, `U+2066`–`U+2069`, the marks), line and paragraph separators,
//! zero-width characters and the byte order mark. They are shown as Rust writes them:
//! `\n`, `\r`, `\t`, `\u{202e}`.
//!
//! ```
//! use kinc::escape;
//! assert_eq!(escape::line("arm\npub fn injected() {}"), "arm\\npub fn injected() {}");
//! assert_eq!(escape::line("evil\u{202e}cod"), "evil\\u{202e}cod");
//! assert_eq!(escape::lines("two\nlines\u{1b}[2J"), "two\nlines\\u{1b}[2J");
//! assert_eq!(escape::line("ur5e"), "ur5e");
//! ```

use std::borrow::Cow;
use std::fmt::Write;

/// Whether `c` must not reach a reader raw: a control character, a bidirectional formatting
/// character, a line or paragraph separator, a zero-width character or the byte order mark.
///
/// ```
/// assert!(kinc::escape::is_unsafe('\u{1b}') && kinc::escape::is_unsafe('\u{2067}'));
/// assert!(!kinc::escape::is_unsafe('é') && !kinc::escape::is_unsafe(' '));
/// ```
pub fn is_unsafe(c: char) -> bool {
    c.is_control()
        || matches!(c,
            '\u{061c}' // Arabic letter mark
            | '\u{200b}'..='\u{200f}' // zero-width space, joiners, LRM, RLM
            | '\u{2028}'..='\u{202e}' // line and paragraph separators, embeddings, overrides
            | '\u{2060}'..='\u{2069}' // word joiner, invisible operators, isolates
            | '\u{feff}' // byte order mark
        )
}

/// `text` on one line: every unsafe character, newlines included, written as an escape.
/// For names in comments, doc text, `cargo:` directives and one-line terminal messages.
pub fn line(text: &str) -> Cow<'_, str> {
    escape(text, |_| false)
}

/// `text` for a terminal, its line breaks kept (`\n`, and the `\t` of aligned columns): every
/// other unsafe character written as an escape.
pub fn lines(text: &str) -> Cow<'_, str> {
    escape(text, |c| c == '\n' || c == '\t')
}

/// Source text for an excerpt under a diagnostic: each unsafe character other than the line
/// breaks and tabs replaced by one character of the same length in bytes (`?`, `¿` or
/// `U+FFFD`), so that byte spans and columns into the original text still point at the same
/// characters.
///
/// ```
/// let shown = kinc::escape::excerpt("name: \"a\u{1b}b\u{93}c\u{202e}d\"\n");
/// assert_eq!(shown, "name: \"a?b¿c\u{fffd}d\"\n");
/// ```
pub fn excerpt(text: &str) -> Cow<'_, str> {
    if !text.chars().any(|c| is_unsafe(c) && !is_layout(c)) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if !is_unsafe(c) || is_layout(c) {
            out.push(c);
        } else {
            // One character of the same length in bytes, so that byte spans and columns
            // both still agree with the original text.
            out.push(match c.len_utf8() {
                1 => '?',
                2 => '\u{bf}',
                _ => '\u{fffd}',
            });
        }
    }
    Cow::Owned(out)
}

/// The characters that lay out source text: kept in excerpts.
fn is_layout(c: char) -> bool {
    matches!(c, '\n' | '\r' | '\t')
}

fn escape(text: &str, keep: impl Fn(char) -> bool) -> Cow<'_, str> {
    if !text.chars().any(|c| is_unsafe(c) && !keep(c)) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match c {
            c if !is_unsafe(c) || keep(c) => out.push(c),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c => {
                let _ = write!(out, "\\u{{{:x}}}", u32::from(c));
            }
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaped_text_has_no_unsafe_character() {
        let hostile =
            "a\nb\rc\td\u{7}e\u{1b}[31mf\u{85}g\u{9b}h\u{202e}i\u{2066}j\u{2028}k\u{feff}";
        assert!(!line(hostile).chars().any(is_unsafe));
        assert_eq!(
            line(hostile),
            "a\\nb\\rc\\td\\u{7}e\\u{1b}[31mf\\u{85}g\\u{9b}h\\u{202e}i\\u{2066}j\\u{2028}k\\u{feff}"
        );
        assert!(
            !lines(hostile)
                .chars()
                .any(|c| is_unsafe(c) && c != '\n' && c != '\t')
        );
        let shown = excerpt(hostile);
        assert_eq!(shown.len(), hostile.len());
        assert!(!shown.chars().any(|c| is_unsafe(c) && !is_layout(c)));
    }

    #[test]
    fn safe_text_is_borrowed() {
        assert!(matches!(line("left arm é"), Cow::Borrowed(_)));
        assert!(matches!(excerpt("a\nb\r\n"), Cow::Borrowed(_)));
    }
}
