//! URDF front-end (placeholder while the located parser is written).

use crate::diag::{Code, Diagnostic, SourceFile, Span};
use crate::ir::Robot;

/// Parses a URDF file into IR.
pub fn parse(source: &SourceFile) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
    Err(vec![Diagnostic::error(
        Code::UnknownFormat,
        format!("URDF is not read yet: {}", source.path),
        Span::NONE,
    )])
}
