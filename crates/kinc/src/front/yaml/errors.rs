//! serde-saphyr's errors mapped to located diagnostics with stable codes and hints.

use super::location_span;
use crate::diag::{Code, Diagnostic, SourceFile, Span, did_you_mean};

/// Converts a serde-saphyr error into a located diagnostic with a stable code.
pub(super) fn from_serde_error(source: &SourceFile, error: &serde_saphyr::Error) -> Diagnostic {
    let span = error
        .location()
        .map_or(Span::NONE, |l| location_span(source, &l));
    let inner = error.without_snippet();
    match inner {
        serde_saphyr::Error::Budget { breach, .. } => return budget(source, span, breach),
        serde_saphyr::Error::NullIntoString { .. } => {
            return Diagnostic::error(Code::WrongType, "expected a name here, found `null`", span)
                .with_hint("write the name; quote it (`\"null\"`) if it really is called null");
        }
        serde_saphyr::Error::AliasReplayLimitExceeded { .. } => {
            return Diagnostic::error(
                Code::ExpansionTooLarge,
                "the YAML's aliases (`*name`) repeat more than can be read",
                span,
            )
            .with_hint("write the values out instead of repeating aliases of large anchors");
        }
        _ => {}
    }
    // serde-saphyr's number and expression evaluator reports its errors as hook errors.
    if let serde_saphyr::Error::HookError { msg, .. } = inner {
        return bad_number(source, span, Some(msg));
    }
    let raw = first_line(&inner.to_string());
    let (code, message, hint) = classify(&raw);
    if code == Code::BadNumber {
        return bad_number(source, span, None);
    }
    let hint = match (code, hint) {
        (_, Some(h)) => h,
        (Code::Syntax, None) => syntax_hint(&raw).to_string(),
        (_, None) => "see schemas/kinc-robot.schema.json for what each key holds".to_string(),
    };
    Diagnostic::error(code, message, span).with_hint(hint)
}

/// A breach of the parser's budget, said in a person's terms.
fn budget(
    source: &SourceFile,
    span: Span,
    breach: &serde_saphyr::budget::BudgetBreach,
) -> Diagnostic {
    use serde_saphyr::budget::BudgetBreach as B;
    let (code, message, hint) = match breach {
        B::Nodes { .. } | B::Events { .. } => (
            Code::ExpansionTooLarge,
            "the YAML holds more nodes than its text spells out: its aliases expand it too far"
                .to_string(),
            "write the values out instead of repeating aliases (`*name`) of large anchors",
        ),
        B::Aliases { aliases } => (
            Code::ExpansionTooLarge,
            format!(
                "the YAML uses more than {} aliases (`*name`)",
                aliases.saturating_sub(1)
            ),
            "write the values out instead of repeating aliases",
        ),
        B::Anchors { anchors } => (
            Code::ExpansionTooLarge,
            format!(
                "the YAML defines more than {} anchors (`&name`)",
                anchors.saturating_sub(1)
            ),
            "a robot file needs few anchors; write the values out",
        ),
        B::AliasAnchorRatio { aliases, anchors } => (
            Code::ExpansionTooLarge,
            format!("the YAML repeats {anchors} anchors through {aliases} aliases"),
            "write the values out instead of repeating aliases",
        ),
        B::RecordedAnchorEvents { .. } | B::RecordedAnchorBytes { .. } => (
            Code::ExpansionTooLarge,
            "the YAML's anchors hold more than can be repeated".to_string(),
            "write the values out instead of anchoring large parts of the file",
        ),
        B::Depth { depth } => (
            Code::ExpansionTooLarge,
            format!("the YAML is nested {depth} levels deep"),
            "a robot file nests a few levels; flatten the lists and mappings",
        ),
        B::ScalarBytes { .. } | B::InputBytes { .. } => (
            Code::TooLarge,
            "the YAML's text values are too large".to_string(),
            "is this the right file? Robot files hold short names and numbers",
        ),
        _ => (
            Code::ExpansionTooLarge,
            "the YAML exceeds a bound on its size or structure".to_string(),
            "is this the right file? Robot files are small and plainly structured",
        ),
    };
    // The parser stops where it breaches without saying where: point at the file's start.
    let span = if span.is_known() {
        span
    } else {
        source.span(0, 1)
    };
    Diagnostic::error(code, message, span).with_hint(hint)
}

/// A value that is not a number, named by its text and, when it has one, its key.
fn bad_number(source: &SourceFile, span: Span, reason: Option<&str>) -> Diagnostic {
    let written = source
        .text
        .get(span.range())
        .and_then(|t| t.lines().next())
        .unwrap_or("")
        .trim();
    let written: String = written.chars().take(40).collect();
    let mut message = match (written.is_empty(), key_of(&source.text, span.start)) {
        (true, _) => "this is not a number".to_string(),
        (false, Some((key, false))) => {
            format!("`{written}` (the value of `{key}`) is not a number")
        }
        (false, Some((key, true))) => format!("`{written}` in the list `{key}` is not a number"),
        (false, None) => format!("`{written}` is not a number"),
    };
    if let Some(reason) = reason {
        message.push_str(": ");
        message.push_str(reason);
    }
    // `0.1m`, `90deg`, `1.5 rad`: a number followed by a unit.
    let unit_suffix = written.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.')
        && written.ends_with(|c: char| c.is_ascii_alphabetic());
    let hint = if unit_suffix {
        "write the number alone: units are set for the whole file, e.g. `units: {length: mm, angle: deg}`"
    } else {
        "write a number, or an expression such as `pi/2` or `-0.5*pi`"
    };
    Diagnostic::error(Code::BadNumber, message, span).with_hint(hint)
}

/// The key whose value starts at byte `offset` (`upper` in `{lower: 0, upper: x}`), and
/// whether the value is an item of a flow list under that key (`xyz` in `xyz: [0, x, 0]`).
pub(super) fn key_of(text: &str, offset: usize) -> Option<(&str, bool)> {
    let before = text.get(..offset)?;
    let line = &before[before.rfind('\n').map_or(0, |i| i + 1)..];
    let (head, in_list) = match line.trim_end().strip_suffix(':') {
        Some(head) => (head, false),
        None => {
            let open = line.rfind('[')?;
            if line[open..].contains(']') {
                return None;
            }
            (line[..open].trim_end().strip_suffix(':')?, true)
        }
    };
    let start = head
        .char_indices()
        .rev()
        .find(|&(_, c)| !(c.is_alphanumeric() || c == '_'))
        .map_or(0, |(i, c)| i + c.len_utf8());
    let key = &head[start..];
    (!key.is_empty()).then_some((key, in_list))
}

/// What to try for a YAML syntax error, by the parser's message.
fn syntax_hint(raw: &str) -> &'static str {
    if raw.contains("tab") {
        "indent with spaces: YAML does not allow tabs in indentation"
    } else if raw.contains("unclosed") || raw.contains("end of") {
        "close every `[`, `{` and quote; if the file ends early, it may be truncated"
    } else if raw.contains("mapping values are not allowed") {
        "check the indentation (the keys of one mapping line up), and quote a value that holds `: `"
    } else {
        "check the indentation, and that every `[`, `{` and quote is closed"
    }
}

fn first_line(text: &str) -> String {
    let line = text.lines().next().unwrap_or("").trim();
    // serde-saphyr appends " at line L column C"; the span carries that already.
    match line.rfind(" at line ") {
        Some(i) => line[..i].to_string(),
        None => line.to_string(),
    }
}

/// Picks a code, a user-facing message and a hint for a serde error message.
fn classify(raw: &str) -> (Code, String, Option<String>) {
    let names = backticked(raw);
    if raw.starts_with("unknown field") {
        let (unknown, expected) = names.split_first().map_or(("", &[][..]), |(u, e)| (*u, e));
        let hint = did_you_mean(unknown, expected.iter().copied())
            .map(|s| format!("did you mean `{s}`?"))
            .or_else(|| {
                (!expected.is_empty())
                    .then(|| format!("keys allowed here: {}", expected.join(", ")))
            });
        return (Code::UnknownKey, format!("unknown key `{unknown}`"), hint);
    }
    if raw.starts_with("missing field") {
        let key = names.first().copied().unwrap_or("?");
        return (
            Code::MissingAttribute,
            format!("missing key `{key}`"),
            Some(format!("add `{key}: ...`")),
        );
    }
    if raw.contains("unknown identifier")
        || raw.contains("invalid float")
        || raw.contains("expected number")
    {
        let hint = "write a number, or an expression such as `pi/2` or `-0.5*pi`";
        return (
            Code::BadNumber,
            "this is not a number".into(),
            Some(hint.into()),
        );
    }
    if let Some(rest) = raw.strip_prefix("duplicate mapping key: ") {
        let key = rest.split(',').next().unwrap_or(rest).trim();
        return (
            Code::Syntax,
            format!("key `{key}` appears twice in one mapping"),
            Some("remove one of the two: each key may appear once".into()),
        );
    }
    if raw.starts_with("multiple YAML documents") {
        return (
            Code::Syntax,
            "the file holds more than one YAML document".into(),
            Some("keep one robot per file".into()),
        );
    }
    if raw.starts_with("invalid length") {
        return (
            Code::WrongCount,
            raw.to_string(),
            Some("give as many values as the key needs (three for a vector)".into()),
        );
    }
    let wanted = [
        (
            "expected sequence start",
            "expected a list here",
            "write `[a, b, c]` or one `- item` per line",
        ),
        (
            "expected string scalar",
            "expected a string here",
            "write a plain name",
        ),
        (
            "expected mapping start",
            "expected a mapping here",
            "write `key: value` pairs",
        ),
    ];
    for (pattern, message, hint) in wanted {
        if raw.contains(pattern) {
            return (Code::WrongType, message.into(), Some(hint.into()));
        }
    }
    if raw.starts_with("invalid type")
        || raw.starts_with("invalid value")
        || raw.starts_with("expected")
    {
        return (Code::WrongType, raw.to_string(), None);
    }
    (Code::Syntax, raw.to_string(), None)
}

fn backticked(message: &str) -> Vec<&str> {
    message.split('`').skip(1).step_by(2).collect()
}
