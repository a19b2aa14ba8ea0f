//! URDF front-end: strict about numbers, tolerant of everything ROS files carry.
//!
//! Reading happens in two steps that share one data model, `urdf_rs` values:
//!
//! 1. **The located pass** reads the XML as a stream (`xml`, over `quick-xml`): each element
//!    under `<robot>` is handed over as a small tree of its own, filled into a `urdf_rs` value,
//!    and lowered at once, so the file is never held as a whole-document tree. Every problem
//!    it finds is a [`Diagnostic`] with the file, line and column of the element or
//!    attribute, and a hint.
//! 2. **The lowering** turns each `urdf_rs` link and joint into kinc's [`Robot`] IR, carrying
//!    the spans of the joint and its `<parent>`, `<child>`, `<axis>`, `<limit>` and `<mimic>`
//!    along so that [`crate::valid::validate`] (duplicates, unknown links, cycles, zero axes,
//!    inverted limits, mimic problems) points at the right line. [`from_urdf_rs`] runs the
//!    same lowering, without locations, for robots already held as [`urdf_rs::Robot`].
//!
//! The stream is in `xml`, the located pass in `read`, the lowering in `lower`, the
//! diagnostics of malformed XML in `errors`; this module holds the two entry points.
//!
//! # What is checked here
//!
//! * Internal entities may expand to at most [`entities::MAX_ENTITY_EXPANSION`] bytes in all
//!   ([`Code::ExpansionTooLarge`](crate::diag::Code::ExpansionTooLarge), at the declaration).
//! * The XML must be well formed ([`Code::Syntax`](crate::diag::Code::Syntax), at the position the XML parser reports).
//! * The root element must be `<robot>` ([`Code::NotARobot`](crate::diag::Code::NotARobot)) with a `name`; `<link>` needs a
//!   `name`; `<joint>` needs `name`, `type`, `<parent link>` and `<child link>`
//!   ([`Code::MissingAttribute`](crate::diag::Code::MissingAttribute)).
//! * Joint types are `revolute`, `continuous`, `prismatic`, `fixed`, `planar` and `floating`
//!   ([`Code::UnknownJointType`](crate::diag::Code::UnknownJointType) otherwise, with a did-you-mean hint). Planar and floating
//!   joints are expanded with [`expand_planar`](crate::front::expand::expand_planar) and [`expand_floating`](crate::front::expand::expand_floating).
//! * Numbers are strict: each attribute value is split on XML whitespace, and every token must
//!   be a finite decimal number (scientific notation is fine). Text that is not a number is
//!   [`Code::BadNumber`](crate::diag::Code::BadNumber), NaN and infinities are [`Code::NonFinite`](crate::diag::Code::NonFinite), and a vector with other
//!   than three components is [`Code::WrongCount`](crate::diag::Code::WrongCount), each located at the attribute value.
//! * `revolute` and `prismatic` joints need a `<limit>` element ([`Code::MissingLimits`](crate::diag::Code::MissingLimits)).
//!   In it, `lower` and `upper` default to 0 (URDF 1.0 and 1.1) or to "no limit" (URDF 1.2,
//!   declared by `<robot version="1.2">`); `effort` and `velocity` may be absent. A joint whose
//!   limits both default to 0 gets a warning, as it cannot move.
//! * A file with `xacro:` elements has not been expanded: it is reported once, with the
//!   ways to expand it (kinc expands files named `.xacro`, see [`crate::front::xacro`]).
//!
//! # What is read and what is ignored
//!
//! An absent `<origin>` (or `xyz`, `rpy`) is zero; a moving joint without `<axis>` turns about
//! or slides along x, as the URDF specification says. `<mimic>` defaults to `multiplier="1"`
//! and `offset="0"`. `quat_xyzw` on `<origin>` is read for URDF 1.1 and later. Everything
//! else, such as `<visual>`, `<collision>`, `<inertial>`, `<material>`, `<gazebo>`,
//! `<transmission>`, `<calibration>`, `<dynamics>`, `<safety_controller>`, unknown elements
//! and attributes and namespaced attributes, is skipped. Mesh files are never opened. An
//! unknown element or attribute that looks like a misspelling of one kinc reads (`<orgin>`,
//! `xzy`) gets a warning.
//!
//! # Example
//!
//! ```
//! use kinc::diag::{Code, SourceFile};
//!
//! let text = r#"<robot name="arm">
//!   <link name="base"/>
//!   <link name="upper"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/>
//!     <child link="upper"/>
//!     <origin xyz="0 0 0.3" rpy="0 0 1.5707963267948966"/>
//!     <axis xyz="0 1 0"/>
//!     <limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>
//!   </joint>
//! </robot>"#;
//! let (robot, warnings) = kinc::front::urdf::parse(&SourceFile::new("arm.urdf", text)).expect("valid");
//! assert!(warnings.is_empty());
//! assert_eq!(robot.joints[0].limits.upper, Some(1.5));
//! assert_eq!(robot.joints[0].spans.child.line, 6);
//!
//! // A stray word in a vector is an error at its line and column.
//! let bad = text.replace("0 1 0", "0 1 0 x");
//! let errors = kinc::front::urdf::parse(&SourceFile::new("arm.urdf", bad)).expect_err("invalid");
//! assert_eq!(errors[0].code, Code::BadNumber);
//! assert_eq!((errors[0].span.line, errors[0].span.column), (8, 22));
//! ```

pub mod entities;
mod errors;
mod lower;
mod read;
#[cfg(test)]
mod tests;
mod xml;

use crate::diag::{Diagnostic, SourceFile};
use crate::ir::Robot;

/// The `urdf-rs` crate kinc uses as its URDF data model, re-exported so that callers of
/// [`from_urdf_rs`] use the same version.
pub use urdf_rs;

/// The hint for a file that still holds xacro instructions. A `.urdf` file is read as the
/// flat, self-contained file its name promises: it is not expanded here, since expanding
/// reads other files and packages and takes args that a URDF reader is never given. kinc
/// expands it when it is named as xacro (see [`crate::front::xacro`]).
const XACRO_HINT: &str = "name it .urdf.xacro and kinc expands it (with --package and --arg as needed), or expand it with `kinc expand FILE`";

/// Parses a URDF file into IR, without validating it.
///
/// Returns the robot and any warnings, or every error found (with the warnings among them).
///
/// ```
/// use kinc::diag::{Code, SourceFile};
/// let text = r#"<robot name="r">
///   <link name="a"/>
///   <link name="b"/>
///   <joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint>
/// </robot>"#;
/// let errors = kinc::front::urdf::parse(&SourceFile::new("r.urdf", text)).expect_err("bad type");
/// assert_eq!(errors[0].code, Code::UnknownJointType);
/// assert_eq!((errors[0].span.line, errors[0].span.column), (4, 25));
/// assert_eq!(errors[0].hint.as_deref(), Some("use one of: revolute, continuous, prismatic, fixed, planar, floating"));
/// ```
pub fn parse(source: &SourceFile) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
    let declarations = entities::check(source).map_err(|d| vec![d])?;
    let malformed = |e: xml::XmlError| vec![errors::xml_error(source, &e)];
    let expansions = entities::expansions(&declarations).map_err(malformed)?;
    let mut reader = read::Reader::new(source);
    let document = xml::read(&source.text, &expansions, read::is_xacro, |visit| {
        reader.visit(visit)
    })
    .map_err(malformed)?;
    reader.finish(document)
}

/// Lowers a robot already read by `urdf-rs` into IR, with no source locations.
///
/// The lowering is the one [`parse`] uses, so a file gives the same joints either way. Since a
/// `urdf_rs::Robot` cannot say what the file left out, three readings apply:
///
/// * a `JointLimit` equal to `JointLimit::default()` (all zero, which is what `urdf-rs` fills
///   in when `<limit>` is absent) means "no limits";
/// * an infinite limit (`urdf-rs`'s "no limit" for URDF 1.2) becomes `None`;
/// * a `spherical` joint (which `urdf-rs` accepts although URDF does not define it) becomes three
///   continuous joints `{name}_roll`, `{name}_pitch`, `{name}_yaw` about x, y and z, and a
///   mimic on a planar, floating or spherical joint is dropped.
///
/// Problems the located pass reports (such as a revolute joint without limits) are left for
/// [`crate::valid::validate`] where it checks them, and are otherwise accepted as `urdf-rs`
/// read them.
///
/// ```
/// use kinc::front::urdf::{from_urdf_rs, urdf_rs};
/// let text = r#"<robot name="r"><link name="a"/><link name="b"/>
///   <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
///     <axis xyz="0 0 1"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint></robot>"#;
/// let urdf = urdf_rs::read_from_string(text).expect("urdf-rs reads it");
/// let robot = from_urdf_rs(&urdf);
/// assert_eq!(robot.joints[0].limits.upper, Some(0.5));
/// assert!(!robot.joints[0].span.is_known());
/// let model = kinc::valid::validate(robot).model.expect("valid");
/// assert_eq!(model.dof(), 1);
/// ```
pub fn from_urdf_rs(robot: &urdf_rs::Robot) -> Robot {
    lower::lower(robot)
}
