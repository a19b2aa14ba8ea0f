//! kinc's YAML robot format, for robots written by hand.
//!
//! A file describes a tree (`links` + `joints`), a DH table (`dh`), or both (a DH arm with a
//! tree-form gripper attached to one of its links). Units are explicit (`units: {length: mm,
//! angle: deg}`; the default is metres and radians), numbers may be written as expressions
//! (`pi/2`, `-pi/4`, `2*pi`), and unknown keys are errors. The JSON Schema in
//! `schemas/kinc-robot.schema.json` is generated from the types in this module
//! ([`json_schema`]).
//!
//! ```yaml
//! # yaml-language-server: $schema=../schemas/kinc-robot.schema.json
//! name: planar_2r
//! links: [base, upper_arm, forearm]
//! joints:
//!   - name: shoulder
//!     type: continuous
//!     parent: base
//!     child: upper_arm
//!     axis: [0, 0, 1]
//!   - name: elbow
//!     type: continuous
//!     parent: upper_arm
//!     child: forearm
//!     origin: {xyz: [1, 0, 0]}
//!     axis: [0, 0, 1]
//! frames:
//!   - {name: tool, link: forearm, origin: {xyz: [1, 0, 0]}}
//! chain: {base: base, tip: tool}
//! ```
//!
//! # Example
//!
//! ```
//! let text = "name: one\nlinks: [a, b]\njoints:\n  - {name: j, type: continuous, parent: a, child: b}\n";
//! let loaded = kinc::front::load_str("one.yaml", text);
//! assert_eq!(loaded.model.unwrap().dof(), 1);
//! ```

mod errors;
mod format;
mod lower;
#[cfg(test)]
mod tests;

pub use format::{
    CameraEntry, ChainEntry, DhEntry, DhRowEntry, FrameEntry, JointEntry, LimitsEntry, MimicEntry,
    OriginEntry, RobotFile, ToolEntry, UnitsEntry,
};

use crate::diag::{Diagnostic, SourceFile, Span};
use crate::ir::Robot;

/// The JSON Schema (draft-07) of the format, as checked in at `schemas/kinc-robot.schema.json`.
pub fn json_schema() -> String {
    let generator = schemars::generate::SchemaSettings::draft07().into_generator();
    let schema = generator.into_root_schema_for::<RobotFile>();
    let mut text = serde_json::to_string_pretty(&schema).unwrap_or_default();
    text.push('\n');
    text
}

/// Parses a YAML robot file into IR.
///
/// The parser's budget grows with the file: a file may hold as many nodes as its text can
/// spell out (a node takes at least two bytes, `0,`), so an ordinary robot of any size is
/// read, while aliases that multiply nodes beyond that are
/// [`Code::ExpansionTooLarge`](crate::diag::Code::ExpansionTooLarge).
pub fn parse(source: &SourceFile) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
    let nodes = budget_nodes(source.text.len());
    let mut budget = serde_saphyr::Budget::default();
    budget.max_nodes = nodes;
    budget.max_events = nodes.saturating_mul(2);
    let options = serde_saphyr::options! { angle_conversions: true, budget: Some(budget) };
    let file: RobotFile = serde_saphyr::from_str_with_options(&source.text, options)
        .map_err(|e| vec![errors::from_serde_error(source, &e)])?;
    let mut lower = lower::Lowering::new(source);
    let robot = lower.robot(file);
    if !crate::diag::has_errors(&lower.errors) {
        Ok((robot, lower.errors))
    } else {
        Err(lower.errors)
    }
}

/// The YAML nodes a file of `bytes` bytes may hold: what its text can spell out, and never
/// fewer than serde-saphyr's default.
fn budget_nodes(bytes: usize) -> usize {
    (bytes / 2).max(MIN_BUDGET_NODES)
}

/// serde-saphyr's default node budget, the least a file gets.
const MIN_BUDGET_NODES: usize = 250_000;

/// The span of a serde-saphyr location in `source`.
fn location_span(source: &SourceFile, location: &serde_saphyr::Location) -> Span {
    if location.line() == 0 {
        return Span::NONE;
    }
    let span = location.span();
    match (span.byte_offset(), span.byte_len()) {
        (Some(offset), Some(len)) => source.span(offset as usize, (offset + len.max(1)) as usize),
        _ => source.span_at(location.line() as usize, location.column() as usize, 1),
    }
}
