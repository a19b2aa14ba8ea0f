//! Front-ends: robot files to [`Robot`] IR, with every element located.
//!
//! * [`urdf`]: URDF (XML), strict about numbers, tolerant of everything ROS files carry.
//! * [`yaml`]: kinc's own YAML format, in tree form or as a DH table.
//! * [`dh`]: Denavit–Hartenberg tables (standard and modified) converted exactly to the tree.
//!
//! [`load`] and [`load_str`] pick the front-end from the file name, run it, and validate.
//!
//! # Example
//!
//! ```
//! let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
//!   <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
//! let loaded = kinc::front::load_str("r.urdf", urdf);
//! assert!(loaded.diagnostics.is_empty());
//! assert_eq!(loaded.model.unwrap().dof(), 1);
//! ```

pub mod dh;
mod empty;
pub mod expand;
pub mod urdf;
pub mod xacro;
pub mod yaml;

use crate::diag::{Code, Diagnostic, SourceFile, Span};
use crate::ir::Robot;
use crate::model::Model;
use std::path::Path;

/// The formats kinc reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// URDF XML.
    Urdf,
    /// kinc YAML (tree or DH form).
    Yaml,
    /// xacro (expanded to URDF by [`xacro`]).
    Xacro,
}

impl Format {
    /// The format a path's extension names; `None` for an unknown extension.
    pub fn from_path(path: &str) -> Option<Format> {
        let ext = Path::new(path).extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "urdf" | "xml" => Some(Format::Urdf),
            "yaml" | "yml" => Some(Format::Yaml),
            "xacro" => Some(Format::Xacro),
            _ => None,
        }
    }
}

/// A robot file after parsing and validation.
#[derive(Debug)]
pub struct Loaded {
    /// The file, for rendering diagnostics.
    pub source: SourceFile,
    /// The validated model, when there were no errors.
    pub model: Option<Model>,
    /// Errors and warnings from parsing and validation.
    pub diagnostics: Vec<Diagnostic>,
}

impl Loaded {
    /// Whether any diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        crate::diag::has_errors(&self.diagnostics)
    }

    /// The diagnostics rendered rustc-style.
    pub fn render(&self, color: bool) -> String {
        crate::diag::render(&self.source, &self.diagnostics, color)
    }
}

/// The largest robot file read by default, in bytes (64 MiB): far above any real robot,
/// small enough that a wrong path (`/dev/zero`, a disk image) fails at once.
pub const DEFAULT_MAX_INPUT_BYTES: u64 = 64 << 20;

/// Reads, parses and validates a robot file of at most [`DEFAULT_MAX_INPUT_BYTES`].
pub fn load(path: impl AsRef<Path>) -> Loaded {
    load_limited(path, DEFAULT_MAX_INPUT_BYTES)
}

/// Reads, parses and validates a robot file of at most `max_bytes` bytes; a larger file is
/// [`Code::TooLarge`] (and is never read past the limit).
///
/// ```
/// let path = std::env::temp_dir().join("kinc-doc-limited.urdf");
/// std::fs::write(&path, "<robot name=\"r\"><link name=\"a\"/></robot>").unwrap();
/// assert!(kinc::front::load_limited(&path, 1 << 20).model.is_some());
/// let loaded = kinc::front::load_limited(&path, 10);
/// assert_eq!(loaded.diagnostics[0].code, kinc::diag::Code::TooLarge);
/// ```
pub fn load_limited(path: impl AsRef<Path>, max_bytes: u64) -> Loaded {
    let path = path.as_ref();
    let shown = path.display().to_string();
    match read_limited(path, max_bytes) {
        // Text without NUL bytes is handed over, not copied: a big file is held once.
        Ok(bytes) => match String::from_utf8(bytes) {
            Ok(text) if !text.contains('\0') => load_text(&shown, text),
            Ok(text) => load_bytes(&shown, text.as_bytes()),
            Err(e) => load_bytes(&shown, e.as_bytes()),
        },
        Err(d) => Loaded {
            source: SourceFile::new(shown, ""),
            model: None,
            diagnostics: vec![d],
        },
    }
}

/// The bytes of a file of at most `max_bytes` bytes, read with that limit (so a device or a
/// growing file is never read past it); otherwise the [`Code::Io`] or [`Code::TooLarge`]
/// diagnostic saying why not.
#[allow(clippy::result_large_err)] // one diagnostic per file read, returned once
pub fn read_limited(path: &Path, max_bytes: u64) -> Result<Vec<u8>, Diagnostic> {
    use std::io::Read;
    let shown = path.display();
    let io = |e: std::io::Error| {
        Diagnostic::error(Code::Io, format!("cannot read `{shown}`: {e}"), Span::NONE)
            .with_hint("check the path and the file's permissions")
    };
    let file = std::fs::File::open(path).map_err(io)?;
    // Sized from the file's length where it has one (not for devices and pipes), so that the
    // buffer is not grown by doubling past it.
    let expected = file.metadata().map_or(0, |m| m.len()).min(max_bytes);
    let mut bytes = Vec::with_capacity(usize::try_from(expected).unwrap_or(0).saturating_add(1));
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > max_bytes {
        return Err(Diagnostic::error(
            Code::TooLarge,
            format!("`{shown}` is larger than {max_bytes} bytes, the most a robot file may be"),
            Span::NONE,
        )
        .with_hint(
            "is this the right file? Raise the limit if a robot file really is this large",
        ));
    }
    Ok(bytes)
}

/// Parses and validates a robot file's bytes; `path` picks the format and names the file.
///
/// Bytes that are not UTF-8 text, or that hold a NUL byte, are [`Code::NotText`], located at
/// the first offending byte.
pub fn load_bytes(path: &str, bytes: &[u8]) -> Loaded {
    let (offset, what) = match std::str::from_utf8(bytes) {
        Ok(text) => match text.find('\0') {
            None => return load_str(path, text),
            Some(nul) => (nul, "a NUL byte".to_string()),
        },
        Err(e) => {
            let at = e.valid_up_to();
            let byte = bytes.get(at).copied().unwrap_or(0);
            (at, format!("byte 0x{byte:02X}, which is not UTF-8"))
        }
    };
    let source = SourceFile::new(path, shown_text(bytes));
    let end = source
        .text
        .get(offset..)
        .and_then(|rest| rest.chars().next())
        .map_or(offset, |c| offset + c.len_utf8());
    let span = source.span(offset, end);
    Loaded {
        diagnostics: vec![
            Diagnostic::error(
                Code::NotText,
                format!("`{path}` is not a text file: it holds {what}"),
                span,
            )
            .with_hint(
                "robot files are URDF (XML) or YAML text in UTF-8; is this a binary file, or text saved in another encoding?",
            ),
        ],
        source,
        model: None,
    }
}

/// The text shown for a file that is not text: invalid UTF-8 replaced, and ASCII control
/// characters (NUL among them) shown as `?` so that rendering prints nothing a terminal obeys.
/// Offsets up to the first invalid byte are those of the file.
fn shown_text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes)
        .chars()
        .map(|c| {
            if c.is_ascii_control() && !matches!(c, '\n' | '\t' | '\r') {
                '?'
            } else {
                c
            }
        })
        .collect()
}

/// Parses and validates a robot description given as text; `path` picks the format (by
/// extension; unknown extensions are sniffed) and names the file in diagnostics.
///
/// A xacro file (`.xacro`, `.urdf.xacro`) is expanded with the packages of the environment
/// ([`xacro::Options::from_environment`]); [`xacro::load`] takes explicit options.
pub fn load_str(path: &str, text: &str) -> Loaded {
    load_text(path, text.to_string())
}

/// [`load_str`] of a text it may keep.
fn load_text(path: &str, text: String) -> Loaded {
    if Format::from_path(path) == Some(Format::Xacro) {
        return xacro::load_str(path, &text, &xacro::Options::from_environment());
    }
    let source = SourceFile::new(path, text);
    let parsed = parse(&source);
    let (model, diagnostics) = match parsed {
        Ok((robot, mut diagnostics)) => {
            let validated = crate::valid::validate(robot);
            diagnostics.extend(validated.diagnostics);
            (validated.model, diagnostics)
        }
        Err(diagnostics) => (None, diagnostics),
    };
    Loaded {
        source,
        model,
        diagnostics,
    }
}

/// Parses a file into IR without validating it. Returns the robot plus any warnings, or the
/// errors that stopped parsing.
pub fn parse(source: &SourceFile) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
    let body = source.text.trim_start_matches('\u{feff}');
    let format = Format::from_path(&source.path).unwrap_or(if body.trim_start().starts_with('<') {
        Format::Urdf
    } else {
        Format::Yaml
    });
    // YAML comments are seen here; a URDF holding only XML comments is found by the XML
    // parser (it has no root element).
    let blank = match format {
        Format::Urdf | Format::Xacro => body.trim().is_empty(),
        Format::Yaml => empty::is_blank(body),
    };
    if blank {
        let what = if body.trim().is_empty() {
            "is empty"
        } else {
            "holds only comments"
        };
        return Err(vec![empty::empty_file(source, what)]);
    }
    match format {
        Format::Urdf => urdf::parse(source),
        Format::Yaml => yaml::parse(source),
        Format::Xacro => xacro::parse(source, &xacro::Options::from_environment()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn only(loaded: &Loaded) -> &Diagnostic {
        assert_eq!(loaded.diagnostics.len(), 1, "{:?}", loaded.diagnostics);
        assert!(loaded.model.is_none());
        &loaded.diagnostics[0]
    }

    #[test]
    fn bytes_that_are_not_text_are_located_at_the_first_bad_byte() {
        let loaded = load_bytes("r.urdf", b"<robot name=\"r\">\n  <link name=\"\xff\"/>\n");
        let d = only(&loaded);
        assert_eq!(d.code, Code::NotText);
        assert_eq!((d.span.line, d.span.column), (2, 15));
        assert!(d.message.contains("0xFF"), "{d}");
        assert!(loaded.render(false).contains("--> r.urdf:2:15"));
        let loaded = load_bytes("r.yaml", b"name: r\n\x00\x1b[2J\n");
        let d = only(&loaded);
        assert_eq!((d.code, d.span.line, d.span.column), (Code::NotText, 2, 1));
        assert!(d.message.contains("NUL"), "{d}");
        // Control characters are not echoed to the terminal.
        assert!(!loaded.render(false).contains('\u{1b}'));
    }

    #[test]
    fn empty_files_point_at_their_start() {
        for (path, text, what) in [
            ("e.urdf", "", "is empty"),
            ("e.urdf", " \n\t\n", "is empty"),
            ("e.yaml", "# nothing\n\n", "holds only comments"),
            (
                "e.urdf",
                "<?xml version=\"1.0\"?>\n<!-- nothing -->\n",
                "holds no XML element",
            ),
        ] {
            let loaded = load_str(path, text);
            let d = only(&loaded);
            assert_eq!(d.code, Code::EmptyFile, "{path}: {d}");
            assert!(d.message.contains(what), "{d}");
            assert_eq!((d.span.line, d.span.column), (1, 1));
            assert!(loaded.render(false).contains(&format!("--> {path}:1:1")));
        }
        // `#` starts no comment in XML.
        assert_eq!(only(&load_str("x.urdf", "# x\n")).code, Code::Syntax);
    }
}
