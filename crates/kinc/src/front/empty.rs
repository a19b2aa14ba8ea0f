//! Files that describe no robot: empty, or only comments.

use crate::diag::{Code, Diagnostic, SourceFile};

/// The error for a file that describes no robot; `what` says why (`is empty`).
pub(crate) fn empty_file(source: &SourceFile, what: &str) -> Diagnostic {
    Diagnostic::error(
        Code::EmptyFile,
        format!("`{}` {what}: it describes no robot", source.path),
        source.span(0, 0),
    )
    .with_hint("a robot file needs a <robot> element (URDF) or a `name:` key (YAML)")
}

/// Whether `text` holds nothing but blank lines and comments. Lines end at `\n`, `\r\n` or a
/// lone `\r` (YAML's three line breaks), so that a file saved with old Mac line endings is
/// not one long comment.
pub(crate) fn is_blank(text: &str) -> bool {
    text.split(['\n', '\r']).all(|l| {
        let l = l.trim();
        l.is_empty() || l.starts_with('#')
    })
}
