//! Lowering: a YAML robot file (tree form, DH form, or both) to kinc's IR, in metres and
//! radians, with every element located.

use super::format::*;
use super::location_span;
use crate::diag::{Code, Diagnostic, SourceFile, Span, did_you_mean};
use crate::front::dh::{Convention, DhRow, DhTable};
use crate::front::expand::JOINT_TYPES;
use crate::geom::Frame;
use crate::ir::{
    AngleUnit, Camera, ChainSpec, Joint, JointKind, Limits, Link, Mimic, NamedFrame, Robot,
};
use nalgebra::Vector3;
use serde_saphyr::Spanned;

/// Scale factors from file units to metres and radians.
#[derive(Debug, Clone, Copy)]
struct Units {
    length: f64,
    angle: f64,
}

impl Units {
    const METRES_RADIANS: Units = Units {
        length: 1.0,
        angle: 1.0,
    };

    fn length(&self, x: f64) -> f64 {
        // Divide rather than multiply by 0.001 so `162.5 mm` gives exactly `0.1625`.
        if self.length == 1.0 {
            x
        } else {
            x / (1.0 / self.length)
        }
    }

    fn angle(&self, x: f64) -> f64 {
        x * self.angle
    }

    /// The scale of a joint position: angle for rotations, length for translations.
    fn position(&self, kind: JointKind, x: f64) -> f64 {
        if kind == JointKind::Prismatic {
            self.length(x)
        } else {
            self.angle(x)
        }
    }
}

/// The state of lowering one file: its unit scales and the errors found so far.
pub(super) struct Lowering<'a> {
    source: &'a SourceFile,
    units: Units,
    /// Every error (and warning) found so far.
    pub(super) errors: Vec<Diagnostic>,
}

impl<'a> Lowering<'a> {
    /// Lowering of `source`, in metres and radians until its `units` say otherwise.
    pub(super) fn new(source: &'a SourceFile) -> Lowering<'a> {
        Lowering {
            source,
            units: Units::METRES_RADIANS,
            errors: Vec::new(),
        }
    }

    fn span<T>(&self, spanned: &Spanned<T>) -> Span {
        location_span(self.source, &spanned.referenced)
    }

    pub(super) fn robot(&mut self, file: RobotFile) -> Robot {
        if let Some(units) = &file.units {
            self.units = self.parse_units(units);
        }
        let mut robot = Robot::new(file.name.value.clone());
        robot.span = self.span(&file.name);
        if self.units.angle != 1.0 {
            robot.angle_unit = AngleUnit::Degree;
        }
        if let Some(dh) = &file.dh
            && let Some(table) = self.dh_table(dh)
        {
            table.append_to(&mut robot);
        }
        for link in &file.links {
            robot.links.push(Link {
                name: link.value.clone(),
                span: self.span(link),
            });
        }
        for entry in &file.joints {
            self.joint(entry, &mut robot);
        }
        for entry in &file.frames {
            let span = self.span(entry);
            let owner = format!("frame `{}`", entry.value.name.value);
            let origin = self.origin(entry.value.origin.as_ref(), &owner);
            robot.frames.push(NamedFrame {
                name: entry.value.name.value.clone(),
                link: entry.value.link.value.clone(),
                origin,
                span,
            });
        }
        for entry in &file.cameras {
            let c = &entry.value;
            let owner = format!("camera `{}`", c.name.value);
            let height = c
                .height
                .as_ref()
                .map_or(1.0, |h| self.finite(h, &format!("the height of {owner}")));
            let camera = Camera {
                name: c.name.value.clone(),
                link: c.link.value.clone(),
                origin: self.origin(c.origin.as_ref(), &owner),
                focal_length: self.finite(&c.focal_length, &format!("the focal length of {owner}")),
                width: self.finite(&c.width, &format!("the width of {owner}")),
                height,
                span: self.span(entry),
            };
            robot.cameras.push(camera);
        }
        if let Some(chain) = &file.chain {
            robot.default_chain = Some(ChainSpec {
                base: chain.value.base.value.clone(),
                tip: chain.value.tip.value.clone(),
                span: self.span(chain),
            });
        }
        robot
    }

    fn parse_units(&mut self, units: &UnitsEntry) -> Units {
        let mut out = Units::METRES_RADIANS;
        if let Some(length) = &units.length {
            match length.value.as_str() {
                "m" => {}
                "mm" => out.length = 1e-3,
                _ => self.unknown_unit(length, "length", &["m", "mm"]),
            }
        }
        if let Some(angle) = &units.angle {
            match angle.value.as_str() {
                "rad" => {}
                "deg" => out.angle = std::f64::consts::PI / 180.0,
                _ => self.unknown_unit(angle, "angle", &["rad", "deg"]),
            }
        }
        out
    }

    fn unknown_unit(&mut self, at: &Name, quantity: &str, known: &[&str]) {
        let span = self.span(at);
        let unit = at.value.as_str();
        let hint = match did_you_mean(unit, known.iter().copied()) {
            Some(s) => format!("did you mean `{s}`?"),
            None => {
                let choices: Vec<String> =
                    known.iter().map(|k| format!("`{quantity}: {k}`")).collect();
                format!("write {}", choices.join(" or "))
            }
        };
        self.errors.push(
            Diagnostic::error(
                Code::UnknownUnit,
                format!("unknown {quantity} unit `{unit}`"),
                span,
            )
            .with_hint(hint),
        );
    }

    /// In a file whose angles are in degrees, an angle written with `pi`, `tau`, `deg(..)` or
    /// `rad(..)` is an error: it is evaluated in radians and would be scaled again.
    fn reject_radian_expression(&mut self, span: Span, what: &str) {
        if self.units.angle == 1.0 || !span.is_known() {
            return;
        }
        let rest = &self.source.text[span.start..];
        let end = if rest.starts_with('[') {
            rest.find(']').map_or(rest.len(), |i| i + 1)
        } else {
            (span.end - span.start).max(1)
        };
        let written = rest[..end.min(rest.len())].lines().next().unwrap_or("");
        let radian_words = ["pi", "tau", "deg(", "rad("];
        if radian_words.iter().any(|w| written.contains(w)) {
            self.errors.push(
                Diagnostic::error(
                    Code::BadValue,
                    format!("{what} `{written}` is a radian expression, but this file's angles are in degrees"),
                    span,
                )
                .with_hint("write the angle in degrees (e.g. 90), or set `units: {angle: rad}`"),
            );
        }
    }

    /// In a file whose angles are in radians, an angle of more than a full turn (`alpha:
    /// 90`) was almost certainly written in degrees: a warning.
    fn warn_degrees(&mut self, value: f64, span: Span, what: &str) {
        if self.units.angle != 1.0 || value.abs() <= std::f64::consts::TAU + 1e-9 {
            return;
        }
        self.errors.push(
            Diagnostic::warning(
                Code::LooksLikeDegrees,
                format!("{what} is {value} rad, more than a full turn: is it in degrees?"),
                span,
            )
            .with_hint("this file's angles are in radians: write the angle in radians (e.g. `pi/2`), or set `units: {angle: deg}`"),
        );
    }

    fn finite(&mut self, value: &Num, what: &str) -> f64 {
        if !value.value.is_finite() {
            let span = self.span(value);
            self.errors.push(
                Diagnostic::error(Code::NonFinite, format!("{what} is {}", value.value), span)
                    .with_hint("write a finite number"),
            );
            return 0.0;
        }
        value.value
    }

    fn vector(&mut self, value: &Spanned<Vec<f64>>, what: &str) -> [f64; 3] {
        let span = self.span(value);
        if value.value.len() != 3 {
            self.errors.push(
                Diagnostic::error(
                    Code::WrongCount,
                    format!("{what} has {} components; it needs 3", value.value.len()),
                    span,
                )
                .with_hint("write [x, y, z]"),
            );
            return [0.0; 3];
        }
        if value.value.iter().any(|x| !x.is_finite()) {
            self.errors.push(
                Diagnostic::error(
                    Code::NonFinite,
                    format!("{what} has a NaN or infinite component"),
                    span,
                )
                .with_hint("write finite numbers"),
            );
            return [0.0; 3];
        }
        [value.value[0], value.value[1], value.value[2]]
    }

    /// The frame of an `origin`; `owner` names what it belongs to (`joint \`j\``).
    fn origin(&mut self, origin: Option<&OriginEntry>, owner: &str) -> Frame {
        let Some(origin) = origin else {
            return Frame::identity();
        };
        let xyz = origin.xyz.as_ref().map_or([0.0; 3], |v| {
            self.vector(v, &format!("the origin `xyz` of {owner}"))
        });
        let rpy = origin.rpy.as_ref().map_or([0.0; 3], |v| {
            let span = self.span(v);
            self.reject_radian_expression(span, "rpy");
            let what = format!("the origin `rpy` of {owner}");
            let rpy = self.vector(v, &what);
            if let Some(&angle) = rpy.iter().max_by(|a, b| a.abs().total_cmp(&b.abs())) {
                self.warn_degrees(angle, span, &what);
            }
            rpy
        });
        Frame::xyz_rpy(
            xyz.map(|x| self.units.length(x)),
            rpy.map(|x| self.units.angle(x)),
        )
    }

    fn joint_kind(&mut self, at: &Name, allowed: &[&str], owner: &str) -> Option<JointTypeName> {
        let kind = match at.value.as_str() {
            "revolute" => JointTypeName::Simple(JointKind::Revolute),
            "continuous" => JointTypeName::Simple(JointKind::Continuous),
            "prismatic" => JointTypeName::Simple(JointKind::Prismatic),
            "fixed" => JointTypeName::Simple(JointKind::Fixed),
            "planar" => JointTypeName::Planar,
            "floating" => JointTypeName::Floating,
            _ => JointTypeName::Unknown,
        };
        if kind == JointTypeName::Unknown || !allowed.contains(&at.value.as_str()) {
            let span = self.span(at);
            let hint = match did_you_mean(&at.value, allowed.iter().copied()) {
                Some(s) => format!("did you mean `{s}`?"),
                None => format!("use one of: {}", allowed.join(", ")),
            };
            self.errors.push(
                Diagnostic::error(
                    Code::UnknownJointType,
                    format!("{owner} has unknown type `{}`", at.value),
                    span,
                )
                .with_hint(hint),
            );
            return None;
        }
        Some(kind)
    }

    fn limits(
        &mut self,
        kind: JointKind,
        entry: Option<&Spanned<LimitsEntry>>,
        owner: &str,
        at: Span,
    ) -> (Limits, Span) {
        let span = entry.map_or(at, |e| self.span(e));
        let Some(entry) = entry else {
            if matches!(kind, JointKind::Revolute | JointKind::Prismatic) {
                self.missing_limits(kind, owner, span);
            }
            return (Limits::default(), span);
        };
        let l = &entry.value;
        if kind != JointKind::Prismatic {
            for (value, what) in [(&l.lower, "lower limit"), (&l.upper, "upper limit")] {
                if let Some(value) = value {
                    let span = self.span(value);
                    self.reject_radian_expression(span, what);
                }
            }
        }
        let units = self.units;
        let mut value = |v: &Option<Num>, what: &str| {
            v.as_ref()
                .map(|v| self.finite(v, &format!("the {what} of joint `{owner}`")))
        };
        let limits = Limits {
            lower: value(&l.lower, "lower limit").map(|x| units.position(kind, x)),
            upper: value(&l.upper, "upper limit").map(|x| units.position(kind, x)),
            velocity: value(&l.velocity, "velocity limit").map(|x| units.position(kind, x)),
            effort: value(&l.effort, "effort limit"),
        };
        if matches!(kind, JointKind::Revolute | JointKind::Prismatic)
            && (limits.lower.is_none() || limits.upper.is_none())
        {
            self.missing_limits(kind, owner, span);
        }
        (limits, span)
    }

    fn missing_limits(&mut self, kind: JointKind, owner: &str, span: Span) {
        self.errors.push(
            Diagnostic::error(
                Code::MissingLimits,
                format!("{} joint `{owner}` has no lower and upper limits", kind.as_str()),
                span,
            )
            .with_hint("add `limits: {lower: ..., upper: ...}`, or use type `continuous` for an unbounded rotation"),
        );
    }

    fn joint(&mut self, entry: &Spanned<JointEntry>, robot: &mut Robot) {
        let j = &entry.value;
        let span = self.span(entry);
        let owner = format!("joint `{}`", j.name.value);
        let Some(kind) = self.joint_kind(&j.kind, &JOINT_TYPES, &owner) else {
            return;
        };
        let simple = match kind {
            JointTypeName::Simple(k) => k,
            _ => JointKind::Fixed,
        };
        let mut joint = Joint::new(
            j.name.value.clone(),
            simple,
            j.parent.value.clone(),
            j.child.value.clone(),
        );
        joint.span = span;
        joint.spans.parent = self.span(&j.parent);
        joint.spans.child = self.span(&j.child);
        joint.origin = self.origin(j.origin.as_ref(), &owner);
        if let Some(axis) = &j.axis {
            joint.spans.axis = self.span(axis);
            joint.axis = Vector3::from(self.vector(axis, &format!("the axis of {owner}")));
        } else {
            joint.spans.axis = span;
        }
        let limits_kind = if kind == JointTypeName::Simple(JointKind::Fixed) {
            JointKind::Fixed
        } else {
            simple
        };
        let needs_limits = matches!(kind, JointTypeName::Simple(_)) && j.mimic.is_none();
        let (limits, limits_span) = if needs_limits {
            self.limits(limits_kind, j.limits.as_ref(), &j.name.value, span)
        } else {
            self.limits(JointKind::Fixed, j.limits.as_ref(), &j.name.value, span)
        };
        joint.limits = limits;
        joint.spans.limits = limits_span;
        if let Some(mimic) = &j.mimic {
            joint.spans.mimic = self.span(mimic);
            let m = &mimic.value;
            let multiplier = m.multiplier.as_ref().map_or(1.0, |v| {
                self.finite(v, &format!("the mimic multiplier of {owner}"))
            });
            let offset = m.offset.as_ref().map_or(0.0, |v| {
                self.finite(v, &format!("the mimic offset of {owner}"))
            });
            joint.mimic = Some(Mimic {
                joint: m.joint.value.clone(),
                multiplier,
                offset: self.units.position(simple, offset),
            });
        }
        match kind {
            JointTypeName::Planar => {
                let (links, joints) = crate::front::expand::expand_planar(&joint);
                robot.links.extend(links);
                robot.joints.extend(joints);
            }
            JointTypeName::Floating => {
                let (links, joints) = crate::front::expand::expand_floating(&joint);
                robot.links.extend(links);
                robot.joints.extend(joints);
            }
            _ => robot.joints.push(joint),
        }
    }

    fn dh_table(&mut self, entry: &Spanned<DhEntry>) -> Option<DhTable> {
        let dh = &entry.value;
        let convention = match dh.convention.value.as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                let span = self.span(&dh.convention);
                let hint = match did_you_mean(other, ["standard", "modified"]) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "use `standard` (distal) or `modified` (Craig)".to_string(),
                };
                self.errors.push(
                    Diagnostic::error(
                        Code::BadValue,
                        format!("unknown DH convention `{other}`"),
                        span,
                    )
                    .with_hint(hint),
                );
                return None;
            }
        };
        let mut table = DhTable::new(convention);
        table.span = self.span(entry);
        table.base_span = table.span;
        table.flange_span = table.span;
        table.tool_span = table.span;
        if let Some(base_link) = &dh.base_link {
            table.base_link = base_link.value.clone();
            table.base_span = self.span(base_link);
        }
        table.base = self.origin(dh.base.as_ref(), "the DH base");
        if let Some(flange) = &dh.flange {
            table.flange = flange.value.clone();
            table.flange_span = self.span(flange);
        }
        for (i, row) in dh.rows.iter().enumerate() {
            let r = &row.value;
            let span = self.span(row);
            let joint = r
                .joint
                .as_ref()
                .map_or_else(|| format!("joint{}", i + 1), |n| n.value.clone());
            let owner = format!("DH row {} (joint `{joint}`)", i + 1);
            let kind = match &r.kind {
                Some(k) => {
                    let allowed = ["revolute", "continuous", "prismatic", "fixed"];
                    match self.joint_kind(k, &allowed, &owner) {
                        Some(JointTypeName::Simple(kind)) => kind,
                        _ => continue,
                    }
                }
                None => JointKind::Revolute,
            };
            for (value, what) in [(&r.theta, "theta"), (&r.alpha, "alpha")] {
                if let Some(value) = value {
                    let span = self.span(value);
                    self.reject_radian_expression(span, what);
                }
            }
            let mut num = |v: &Option<Num>, what: &str| {
                v.as_ref()
                    .map_or(0.0, |v| self.finite(v, &format!("`{what}` of {owner}")))
            };
            let (theta, d, a, alpha) = (
                num(&r.theta, "theta"),
                num(&r.d, "d"),
                num(&r.a, "a"),
                num(&r.alpha, "alpha"),
            );
            for (value, angle, what) in [(&r.theta, theta, "theta"), (&r.alpha, alpha, "alpha")] {
                if let Some(value) = value {
                    let span = self.span(value);
                    self.warn_degrees(angle, span, &format!("`{what}` of {owner}"));
                }
            }
            let mut dh_row = DhRow::new(
                joint.clone(),
                r.link
                    .as_ref()
                    .map_or_else(|| format!("link{}", i + 1), |n| n.value.clone()),
                kind,
                self.units.angle(theta),
                self.units.length(d),
                self.units.length(a),
                self.units.angle(alpha),
            );
            dh_row.span = span;
            dh_row.limits = self.limits(kind, r.limits.as_ref(), &joint, span).0;
            table.rows.push(dh_row);
        }
        if let Some(tool) = &dh.tool {
            let owner = format!("tool `{}`", tool.value.name.value);
            let origin = self.origin(tool.value.origin.as_ref(), &owner);
            table.tool = Some((tool.value.name.value.clone(), origin));
            table.tool_span = self.span(&tool.value.name);
        }
        Some(table)
    }
}

/// A joint type as written: one kinc models directly, one it expands, or none it knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum JointTypeName {
    Simple(JointKind),
    Planar,
    Floating,
    Unknown,
}
