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
pub mod urdf;
pub mod yaml;

use crate::diag::{Code, Diagnostic, SourceFile, Span};
use crate::geom::Frame;
use crate::ir::{Joint, JointKind, Link, Robot};
use crate::model::Model;
use nalgebra::Vector3;
use std::path::Path;

/// The formats kinc reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// URDF XML.
    Urdf,
    /// kinc YAML (tree or DH form).
    Yaml,
}

impl Format {
    /// The format a path's extension names; `None` for an unknown extension.
    pub fn from_path(path: &str) -> Option<Format> {
        let ext = Path::new(path).extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "urdf" | "xml" => Some(Format::Urdf),
            "yaml" | "yml" => Some(Format::Yaml),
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

/// Reads, parses and validates a robot file.
pub fn load(path: impl AsRef<Path>) -> Loaded {
    let path = path.as_ref();
    let shown = path.display().to_string();
    match std::fs::read(path) {
        Ok(bytes) => load_bytes(&shown, &bytes),
        Err(e) => Loaded {
            source: SourceFile::new(shown.clone(), ""),
            model: None,
            diagnostics: vec![Diagnostic::error(
                Code::Io,
                format!("cannot read `{shown}`: {e}"),
                Span::NONE,
            )],
        },
    }
}

/// Parses and validates a robot file's bytes; `path` picks the format and names the file.
pub fn load_bytes(path: &str, bytes: &[u8]) -> Loaded {
    match std::str::from_utf8(bytes) {
        Ok(text) if !text.contains('\0') => load_str(path, text),
        _ => Loaded {
            source: SourceFile::new(path, ""),
            model: None,
            diagnostics: vec![
                Diagnostic::error(
                    Code::NotText,
                    format!("`{path}` is not a UTF-8 text file"),
                    Span::NONE,
                )
                .with_hint("robot files are URDF (XML) or YAML text"),
            ],
        },
    }
}

/// Parses and validates a robot description given as text; `path` picks the format (by
/// extension; unknown extensions are sniffed) and names the file in diagnostics.
pub fn load_str(path: &str, text: &str) -> Loaded {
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
    if is_blank(body) {
        return Err(vec![
            Diagnostic::error(
                Code::EmptyFile,
                format!("`{}` is empty", source.path),
                Span::NONE,
            )
            .with_hint("a robot file needs a <robot> element (URDF) or a `name:` key (YAML)"),
        ]);
    }
    let format = Format::from_path(&source.path).unwrap_or(if body.trim_start().starts_with('<') {
        Format::Urdf
    } else {
        Format::Yaml
    });
    match format {
        Format::Urdf => urdf::parse(source),
        Format::Yaml => yaml::parse(source),
    }
}

fn is_blank(text: &str) -> bool {
    text.lines().all(|l| {
        let l = l.trim();
        l.is_empty() || l.starts_with('#')
    })
}

/// Expands a URDF `planar` joint (motion in the plane normal to `axis`) into two prismatic
/// joints and one revolute joint, named `{name}_x`, `{name}_y`, `{name}_theta`, with
/// intermediate links `{name}_x_link` and `{name}_y_link`.
///
/// The expanded joints have no position limits: the translations are unbounded and the
/// rotation is continuous.
pub fn expand_planar(joint: &Joint) -> (Vec<Link>, Vec<Joint>) {
    let normal = normalized_or_z(&joint.axis);
    let (u, v) = plane_basis(&normal);
    expand(
        joint,
        &[("x", u, false), ("y", v, false), ("theta", normal, true)],
    )
}

/// Expands a URDF `floating` joint into three prismatic joints along x, y, z and three revolute
/// joints about x, y, z (`{name}_x`, `_y`, `_z`, `_roll`, `_pitch`, `_yaw`): the child pose is
/// `Txyz · Rx(roll) · Ry(pitch) · Rz(yaw)` in the joint frame.
pub fn expand_floating(joint: &Joint) -> (Vec<Link>, Vec<Joint>) {
    let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
    let parts = [
        ("x", x, false),
        ("y", y, false),
        ("z", z, false),
        ("roll", x, true),
        ("pitch", y, true),
        ("yaw", z, true),
    ];
    expand(joint, &parts)
}

fn expand(joint: &Joint, parts: &[(&str, Vector3<f64>, bool)]) -> (Vec<Link>, Vec<Joint>) {
    let mut links = Vec::new();
    let mut joints = Vec::new();
    let mut parent = joint.parent.clone();
    for (i, &(suffix, axis, rotational)) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        let child = if last {
            joint.child.clone()
        } else {
            let name = format!("{}_{suffix}_link", joint.name);
            links.push(Link {
                name: name.clone(),
                span: joint.span,
            });
            name
        };
        let kind = if rotational {
            JointKind::Continuous
        } else {
            JointKind::Prismatic
        };
        let mut part = Joint::new(
            format!("{}_{suffix}", joint.name),
            kind,
            parent,
            child.clone(),
        );
        part.origin = if i == 0 {
            joint.origin
        } else {
            Frame::identity()
        };
        part.axis = axis;
        part.span = joint.span;
        part.spans = joint.spans;
        part.limits.velocity = joint.limits.velocity;
        part.limits.effort = joint.limits.effort;
        joints.push(part);
        parent = child;
    }
    (links, joints)
}

fn normalized_or_z(axis: &Vector3<f64>) -> Vector3<f64> {
    let n = axis.norm();
    if n > 1e-12 { axis / n } else { Vector3::z() }
}

/// Two unit vectors spanning the plane normal to `n`, exact for axis-aligned normals
/// (z gives x and y).
fn plane_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = (helper - n * n.dot(&helper)).normalize();
    let v = n.cross(&u);
    (u, v)
}
