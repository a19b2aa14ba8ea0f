//! Diagnostics: located errors and warnings, as values.
//!
//! Every problem kinc finds in a robot file becomes a [`Diagnostic`]: a severity, a stable
//! [`Code`], a message, the [`Span`] of the offending element or attribute and, where one
//! exists, a hint saying what would fix it. Diagnostics are rendered rustc-style by
//! [`render`] (with `--> path:line:col`) or as JSON objects by [`Diagnostic::to_json`].
//!
//! # Example
//!
//! ```
//! use kinc::diag::{Code, Diagnostic, SourceFile, Span};
//!
//! let file = SourceFile::new("arm.urdf", "<robot name=\"arm\">\n  <link/>\n</robot>\n");
//! let span = file.span(21, 28);
//! let d = Diagnostic::error(Code::MissingAttribute, "<link> has no `name` attribute", span)
//!     .with_hint("add name=\"...\"");
//! let text = kinc::diag::render(&file, &[d], false);
//! assert!(text.contains("--> arm.urdf:2:3"));
//! ```

use crate::escape;
use std::fmt;
use std::ops::Range;
use std::sync::Arc;

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// The file is usable; something looks suspicious.
    Warning,
    /// The file cannot be used as it is.
    Error,
}

impl Severity {
    /// The lowercase name used in rendered and JSON output.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Warning => "warning",
            Severity::Error => "error",
        }
    }
}

macro_rules! codes {
    ($($(#[$doc:meta])* $variant:ident => $text:literal,)*) => {
        /// A stable, machine-readable identifier of a kind of problem.
        ///
        /// The kebab-case text (see [`Code::as_str`]) is part of kinc's interface: scripts may
        /// match on it, and it never changes meaning.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[non_exhaustive]
        pub enum Code {
            $($(#[$doc])* $variant,)*
        }

        impl Code {
            /// The stable kebab-case text of the code.
            pub fn as_str(self) -> &'static str {
                match self {
                    $(Code::$variant => $text,)*
                }
            }

            /// Every code, in declaration order.
            pub const ALL: &'static [Code] = &[$(Code::$variant,)*];
        }
    };
}

codes! {
    /// The file could not be read.
    Io => "io",
    /// The file is empty or holds only whitespace and comments.
    EmptyFile => "empty-file",
    /// The file is not UTF-8 text.
    NotText => "not-text",
    /// The file is larger than the input size limit, or holds more YAML nodes than a robot
    /// of its size could need.
    TooLarge => "too-large",
    /// The file extension names no format kinc reads.
    UnknownFormat => "unknown-format",
    /// The XML or YAML is malformed.
    Syntax => "syntax",
    /// The root XML element is not `<robot>`.
    NotARobot => "not-a-robot",
    /// A required attribute or key is absent.
    MissingAttribute => "missing-attribute",
    /// An element or key given twice where one is allowed (two `<axis>` in one joint).
    DuplicateElement => "duplicate-element",
    /// A key that the format does not define.
    UnknownKey => "unknown-key",
    /// A value of the wrong type (a list where a number belongs, say).
    WrongType => "wrong-type",
    /// Text that is not a number where a number belongs.
    BadNumber => "bad-number",
    /// A vector with the wrong number of components.
    WrongCount => "wrong-count",
    /// NaN or an infinity.
    NonFinite => "non-finite",
    /// A unit kinc does not know.
    UnknownUnit => "unknown-unit",
    /// A joint type kinc does not know.
    UnknownJointType => "unknown-joint-type",
    /// A value outside its allowed range (a negative velocity limit, say).
    BadValue => "bad-value",
    /// The robot has no links.
    NoLinks => "no-links",
    /// Two links share a name.
    DuplicateLink => "duplicate-link",
    /// Two joints share a name.
    DuplicateJoint => "duplicate-joint",
    /// A frame or camera reuses a name taken by a link, frame or camera.
    DuplicateName => "duplicate-name",
    /// A reference to a link that does not exist.
    UnknownLink => "unknown-link",
    /// A reference to a joint that does not exist.
    UnknownJoint => "unknown-joint",
    /// A reference to a link or frame that does not exist.
    UnknownFrame => "unknown-frame",
    /// A link is the child of two joints.
    TwoParents => "two-parents",
    /// A joint's parent and child are the same link.
    SelfLoop => "self-loop",
    /// The joints form a cycle.
    Cycle => "cycle",
    /// More than one link has no parent.
    MultipleRoots => "multiple-roots",
    /// A moving joint with a zero axis.
    ZeroAxis => "zero-axis",
    /// An angle in a file in radians that is more than a full turn (`alpha: 90`): probably
    /// written in degrees.
    LooksLikeDegrees => "looks-like-degrees",
    /// A joint axis that is not of unit length (it is normalised).
    AxisNotUnit => "axis-not-unit",
    /// A revolute or prismatic joint without position limits.
    MissingLimits => "missing-limits",
    /// A lower limit above the upper limit.
    LimitsInverted => "limits-inverted",
    /// A mimic joint that follows itself through a chain of mimics.
    MimicCycle => "mimic-cycle",
    /// A mimic joint that follows a fixed joint.
    MimicFixed => "mimic-fixed",
    /// A camera with a non-positive focal length or image size.
    BadCamera => "bad-camera",
    /// The default chain does not connect its base and tip.
    BadChain => "bad-chain",
    /// A xacro macro call names no macro that is defined.
    UnknownMacro => "unknown-macro",
    /// A xacro macro call lacks a parameter or block that has no default.
    MissingParameter => "missing-parameter",
    /// A xacro macro call passes a parameter or block the macro does not take.
    UnknownParameter => "unknown-parameter",
    /// A xacro expression names a property (or block) that is not defined.
    UndefinedProperty => "undefined-property",
    /// A xacro property is defined in terms of itself.
    CircularProperty => "circular-property",
    /// A xacro expression or substitution is malformed or fails to evaluate.
    BadExpression => "bad-expression",
    /// A xacro condition is not a boolean.
    BadCondition => "bad-condition",
    /// A file named by `xacro:include` or `xacro.load_yaml` does not exist.
    IncludeNotFound => "include-not-found",
    /// A file outside the directories the user allowed.
    FileNotAllowed => "file-not-allowed",
    /// `$(find)` names a package that is not found.
    UnknownPackage => "unknown-package",
    /// `$(arg)` names an arg that is not set, or an environment variable is not set.
    BadArg => "bad-arg",
    /// `$(env)` or `$(optenv)` without permission to read the environment.
    EnvNotAllowed => "env-not-allowed",
    /// Macro calls or includes recurse too deeply, or an include includes itself.
    RecursionTooDeep => "recursion-too-deep",
    /// A xacro expansion, or what a URDF's entity references or a YAML file's aliases expand
    /// to, exceeds a bound on its size, nesting or work.
    ExpansionTooLarge => "expansion-too-large",
    /// A xacro feature kinc does not read.
    UnsupportedXacro => "unsupported-xacro",
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A location in a source file: a byte range plus its 1-based line and column.
///
/// `line == 0` means "no location" (for robots built in code rather than read from a file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// Byte offset of the first byte.
    pub start: usize,
    /// Byte offset one past the last byte.
    pub end: usize,
    /// 1-based line of `start`; 0 when unknown.
    pub line: u32,
    /// 1-based column (in characters) of `start`; 0 when unknown.
    pub column: u32,
}

impl Span {
    /// The span of something with no source location.
    pub const NONE: Span = Span {
        start: 0,
        end: 0,
        line: 0,
        column: 0,
    };

    /// Whether this span points into a file.
    pub fn is_known(&self) -> bool {
        self.line > 0
    }

    /// The byte range of the span.
    pub fn range(&self) -> Range<usize> {
        self.start..self.end
    }
}

/// The UTF-8 byte order mark some editors write at the start of a file.
const BOM: &str = "\u{feff}";

/// A source file's path and text, used to locate and render diagnostics.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SourceFile {
    /// The path as given by the user (shown in `-->` lines).
    pub path: String,
    /// The whole text of the file.
    pub text: String,
    line_starts: Vec<usize>,
}

impl SourceFile {
    /// Wraps a path and its text.
    ///
    /// Lines end at `\n`, `\r\n` or a lone `\r` (old Mac files); a UTF-8 byte order mark
    /// at the start is not counted as a column.
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> Self {
        let text = text.into();
        let mut line_starts = vec![0];
        let bytes = text.as_bytes();
        line_starts.extend(
            bytes
                .iter()
                .enumerate()
                .filter(|&(i, &b)| b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n')))
                .map(|(i, _)| i + 1),
        );
        SourceFile {
            path: path.into(),
            text,
            line_starts,
        }
    }

    /// The span of bytes `start..end`, with line and column computed from the text.
    ///
    /// Offsets past the end are clamped, and offsets inside a UTF-8 sequence are moved back to
    /// its first byte, so any pair of offsets gives a valid span. A span starting at the end
    /// of a non-empty file starts at its last character instead: that is where a renderer
    /// shows it, so the line and column given agree with the `-->` line of [`render`]; a
    /// final `\r\n` counts as one character, so the column does not depend on line endings.
    pub fn span(&self, start: usize, end: usize) -> Span {
        let mut start = self.floor_char_boundary(start.min(self.text.len()));
        if start == self.text.len() && start > 0 {
            start = self.floor_char_boundary(start - 1);
            if self.text.ends_with("\r\n") && start > 0 {
                start -= 1;
            }
        }
        let end = self.floor_char_boundary(end.clamp(start, self.text.len()));
        let line_index = match self.line_starts.binary_search(&start) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let mut line_start = self.line_starts[line_index];
        if line_start == 0 && self.text.starts_with(BOM) {
            line_start = BOM.len().min(start);
        }
        let column = self.text[line_start..start].chars().count() + 1;
        Span {
            start,
            end,
            line: line_index as u32 + 1,
            column: column as u32,
        }
    }

    /// The span starting at 1-based `line` and `column` (in characters), `len` bytes long.
    pub fn span_at(&self, line: usize, column: usize, len: usize) -> Span {
        let Some(&line_start) = self.line_starts.get(line.saturating_sub(1)) else {
            return self.span(self.text.len(), self.text.len());
        };
        let line_start = if line_start == 0 && self.text.starts_with(BOM) {
            BOM.len()
        } else {
            line_start
        };
        let offset = self.text[line_start..]
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(self.text.len(), |(i, _)| line_start + i);
        self.span(offset, offset + len)
    }

    fn floor_char_boundary(&self, mut i: usize) -> usize {
        while i > 0 && !self.text.is_char_boundary(i) {
            i -= 1;
        }
        i
    }
}

/// One problem found in a robot file.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Stable identifier of the kind of problem.
    pub code: Code,
    /// What is wrong, naming the element.
    pub message: String,
    /// Where it is.
    pub span: Span,
    /// A short label shown under the highlighted source.
    pub label: Option<String>,
    /// What would fix it.
    pub hint: Option<String>,
    /// Where the diagnostic was raised from: "in macro `arm` called at robot.xacro:5:2".
    pub notes: Vec<String>,
    /// The file `span` points into, when it is not the file being read (a file that the
    /// file being read includes).
    pub file: Option<Arc<SourceFile>>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(code: Code, message: impl Into<String>, span: Span) -> Self {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            span,
            label: None,
            hint: None,
            notes: Vec::new(),
            file: None,
        }
    }

    /// A warning at `span`.
    pub fn warning(code: Code, message: impl Into<String>, span: Span) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message, span)
        }
    }

    /// Adds a hint saying what would fix the problem.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }

    /// Adds a label shown under the highlighted source.
    pub fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// Adds a note saying where the diagnostic was raised from.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// The path of the file the diagnostic points into: its own [`Diagnostic::file`], or
    /// `read` (the file being read).
    pub fn path<'a>(&'a self, read: &'a str) -> &'a str {
        self.file.as_ref().map_or(read, |f| f.path.as_str())
    }

    /// Whether this is an error (rather than a warning).
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// The diagnostic as a JSON object with `severity, code, message, file, line, column`
    /// (and `hint` when there is one, `notes` when there are some). `file` is the file read
    /// unless the diagnostic is in another one ([`Diagnostic::file`]). `line` and `column`
    /// are `null` when unknown.
    pub fn to_json(&self, file: &str) -> serde_json::Value {
        let known = self.span.is_known();
        let mut json = serde_json::json!({
            "severity": self.severity.as_str(),
            "code": self.code.as_str(),
            "message": self.message,
            "file": self.path(file),
            "line": known.then_some(self.span.line),
            "column": known.then_some(self.span.column),
            "hint": self.hint,
        });
        if !self.notes.is_empty() {
            json["notes"] = serde_json::json!(self.notes);
        }
        json
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}[{}]: {}",
            self.severity.as_str(),
            self.code,
            escape::line(&self.message)
        )?;
        match (&self.file, self.span.is_known()) {
            (Some(file), true) => write!(
                f,
                " ({}, line {}, column {})",
                escape::line(&file.path),
                self.span.line,
                self.span.column
            )?,
            (None, true) => write!(f, " (line {}, column {})", self.span.line, self.span.column)?,
            _ => {}
        }
        Ok(())
    }
}

/// Whether any diagnostic in the list is an error.
pub fn has_errors(diagnostics: &[Diagnostic]) -> bool {
    diagnostics.iter().any(Diagnostic::is_error)
}

/// Renders diagnostics rustc-style, each with a `--> path:line:col` line and the source
/// excerpt, then its notes and hint. A diagnostic in another file than `file`
/// ([`Diagnostic::file`]) is shown in that file. `color` adds ANSI colours.
pub fn render(file: &SourceFile, diagnostics: &[Diagnostic], color: bool) -> String {
    use annotate_snippets::{AnnotationKind, Group, Level, Renderer, Snippet};

    let renderer = if color {
        Renderer::styled()
    } else {
        Renderer::plain()
    };
    let mut out = String::new();
    for d in diagnostics {
        let level = match d.severity {
            Severity::Error => Level::ERROR,
            Severity::Warning => Level::WARNING,
        };
        // Names in messages and the source itself may hold control or bidi characters: shown
        // escaped, or (in the excerpt, whose byte spans must hold) as `?`.
        let message = escape::line(&d.message);
        let mut group = Group::with_title(level.primary_title(&*message).id(d.code.as_str()));
        let file = d.file.as_deref().unwrap_or(file);
        let path = escape::line(&file.path);
        let (text, skipped) = shown_source(&file.text);
        if d.span.is_known() {
            let range = d.span.start.saturating_sub(skipped)..d.span.end.saturating_sub(skipped);
            let mut annotation = AnnotationKind::Primary.span(range);
            if let Some(label) = &d.label {
                annotation = annotation.label(escape::line(label));
            }
            group = group.element(
                Snippet::source(escape::excerpt(text.as_ref()))
                    .path(path)
                    .annotation(annotation),
            );
        } else {
            group = group.element(annotate_snippets::Origin::path(path));
        }
        for note in &d.notes {
            group = group.element(Level::NOTE.message(escape::line(note)));
        }
        if let Some(hint) = &d.hint {
            group = group.element(Level::HELP.message(escape::line(hint)));
        }
        out.push_str(&renderer.render(&[group]));
        out.push_str("\n\n");
    }
    out
}

/// A file's text as the renderer is given it, with the bytes skipped at its start: lines as
/// [`SourceFile`] counts them (a lone `\r` becomes `\n`, which keeps every offset) and no
/// byte order mark (so that columns agree).
fn shown_source(text: &str) -> (std::borrow::Cow<'_, str>, usize) {
    let skipped = if text.starts_with(BOM) { BOM.len() } else { 0 };
    let text = &text[skipped..];
    if !text.contains('\r') {
        return (std::borrow::Cow::Borrowed(text), skipped);
    }
    let bytes = text.as_bytes();
    let shown: String = text
        .char_indices()
        .map(|(i, c)| {
            if c == '\r' && bytes.get(i + 1) != Some(&b'\n') {
                '\n'
            } else {
                c
            }
        })
        .collect();
    (std::borrow::Cow::Owned(shown), skipped)
}

/// The candidate closest to `name`, when one is close enough to be a likely typo.
///
/// The search is bounded whatever the input: a name longer than [`SUGGESTION_MAX_LEN`] bytes
/// gets no suggestion, candidates of very different length are skipped unscored, and at most
/// [`SUGGESTION_MAX_CANDIDATES`] candidates are scored.
///
/// ```
/// assert_eq!(kinc::diag::did_you_mean("lenght", ["length", "angle"]), Some("length"));
/// assert_eq!(kinc::diag::did_you_mean("xyz", ["length", "angle"]), None);
/// ```
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    if name.len() > SUGGESTION_MAX_LEN {
        return None;
    }
    // Jaro–Winkler above 0.8 needs lengths within about a factor of two of each other.
    let comparable = |c: &&str| c.len() <= 2 * name.len() + 2 && name.len() <= 2 * c.len() + 2;
    candidates
        .into_iter()
        .filter(comparable)
        .take(SUGGESTION_MAX_CANDIDATES)
        .map(|c| (strsim::jaro_winkler(name, c), c))
        .filter(|(score, _)| *score > 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// The longest name (in bytes) [`did_you_mean`] finds a suggestion for.
pub const SUGGESTION_MAX_LEN: usize = 128;

/// How many candidates [`did_you_mean`] scores at most.
pub const SUGGESTION_MAX_CANDIDATES: usize = 2_000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_count_lines_and_characters() {
        let f = SourceFile::new("x", "ab\nçd e\n");
        let s = f.span(6, 7);
        assert_eq!((s.line, s.column), (2, 3));
        assert_eq!(f.span_at(2, 3, 1), s);
        // An offset inside a multi-byte character snaps back to its start.
        assert_eq!(f.span(4, 5).column, 1);
        // Offsets past the end are clamped, to the last character.
        let end = f.span(100, 200);
        assert_eq!((end.range(), end.line, end.column), (8..9, 2, 5));
        assert_eq!(SourceFile::new("e", "").span(3, 4).range(), 0..0);
    }

    #[test]
    fn render_points_at_path_line_column() {
        let f = SourceFile::new("r.urdf", "<robot>\n  <joint name=\"j\"/>\n</robot>\n");
        let d = Diagnostic::error(
            Code::MissingAttribute,
            "joint `j` has no type",
            f.span(10, 27),
        )
        .with_hint("add type=\"revolute\"");
        let text = render(&f, &[d], false);
        assert!(
            text.contains("error[missing-attribute]: joint `j` has no type"),
            "{text}"
        );
        assert!(text.contains("--> r.urdf:2:3"), "{text}");
        assert!(text.contains("help: add type"), "{text}");
    }

    #[test]
    fn diagnostics_in_other_files_render_there_with_notes() {
        let top = SourceFile::new("top.xacro", "<robot>\n  <xacro:arm/>\n</robot>\n");
        let other = Arc::new(SourceFile::new(
            "arm.xacro",
            "<a>\n  <link nme=\"x\"/>\n</a>\n",
        ));
        let mut d = Diagnostic::error(
            Code::MissingAttribute,
            "<link> has no `name`",
            other.span(6, 20),
        )
        .with_note("in macro `arm` called at top.xacro:2:3")
        .with_hint("add name=\"...\"");
        d.file = Some(other);
        let text = render(&top, std::slice::from_ref(&d), false);
        assert!(text.contains("--> arm.xacro:2:3"), "{text}");
        assert!(
            text.contains("note: in macro `arm` called at top.xacro:2:3"),
            "{text}"
        );
        let json = d.to_json("top.xacro");
        assert_eq!(json["file"], "arm.xacro");
        assert_eq!(json["notes"][0], "in macro `arm` called at top.xacro:2:3");
        assert!(
            d.to_string().ends_with("(arm.xacro, line 2, column 3)"),
            "{d}"
        );
    }

    #[test]
    fn codes_are_unique_kebab_case() {
        let mut seen = std::collections::HashSet::new();
        for code in Code::ALL {
            let s = code.as_str();
            assert!(seen.insert(s), "duplicate code {s}");
            assert!(s.chars().all(|c| c.is_ascii_lowercase() || c == '-'), "{s}");
        }
    }
}
