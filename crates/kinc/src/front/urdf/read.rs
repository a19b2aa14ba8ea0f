//! The located pass: the XML tree (from `roxmltree`, which keeps byte ranges) read into
//! `urdf_rs` values, with a side table of where each link and joint and its parts are, and a
//! located diagnostic for every problem.

use super::XACRO_HINT;
use crate::diag::{Code, Diagnostic, SourceFile, Span, did_you_mean};
use crate::front::expand::JOINT_TYPES;
use crate::tolerance;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion};
use roxmltree::{Attribute, Document, Node};

/// Where the parts of a robot are, parallel to the vectors of a `urdf_rs::Robot`.
#[derive(Debug, Default)]
pub(super) struct Located {
    pub(super) robot: Span,
    pub(super) links: Vec<Span>,
    pub(super) joints: Vec<JointLocation>,
}

/// Where the parts of one joint are, and what `urdf_rs::Joint` cannot say.
#[derive(Debug, Default)]
pub(super) struct JointLocation {
    /// The `<joint ...>` start tag.
    pub(super) element: Span,
    /// The `link` value of `<parent>`.
    pub(super) parent: Span,
    /// The `link` value of `<child>`.
    pub(super) child: Span,
    /// The `xyz` value of `<axis>` (or `<axis>` itself), when there is one.
    pub(super) axis: Option<Span>,
    /// The `<limit>` start tag, when there is one.
    pub(super) limit: Option<Span>,
    /// The `<mimic>` start tag, when there is one.
    pub(super) mimic: Option<Span>,
    /// The exact rotation given by `quat_xyzw` (the `Pose` holds its rpy); boxed, as few
    /// joints have one.
    pub(super) rotation: Option<Box<Matrix3<f64>>>,
}

pub(super) struct Reader<'s> {
    source: &'s SourceFile,
    /// Every problem found so far.
    pub(super) diagnostics: Vec<Diagnostic>,
    /// The URDF version declared on `<robot>` (1.0 when absent).
    version: (u32, u32),
}

/// What kind of joint the located pass found, before it becomes a `urdf_rs::JointType`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Moving {
    /// Revolute or prismatic: needs limits.
    Bounded,
    /// Continuous, planar or floating.
    Unbounded,
    /// Fixed.
    Fixed,
}

impl<'s> Reader<'s> {
    /// A reader of `source`, assuming URDF 1.0 until `<robot version>` says otherwise.
    pub(super) fn new(source: &'s SourceFile) -> Reader<'s> {
        Reader {
            source,
            diagnostics: Vec::new(),
            version: (1, 0),
        }
    }

    fn error(&mut self, code: Code, message: String, span: Span, hint: impl Into<String>) {
        self.diagnostics
            .push(Diagnostic::error(code, message, span).with_hint(hint));
    }

    fn warning(&mut self, code: Code, message: String, span: Span, hint: impl Into<String>) {
        self.diagnostics
            .push(Diagnostic::warning(code, message, span).with_hint(hint));
    }

    /// The span of an element's start tag (`<joint name="j" type="fixed">`).
    fn tag_span(&self, node: Node) -> Span {
        let range = node.range();
        let end = start_tag_end(&self.source.text, range.start, range.end);
        self.source.span(range.start, end)
    }

    /// The span of an attribute's value (the whole attribute when the value is empty).
    fn value_span(&self, attribute: &Attribute) -> Span {
        let range = attribute.range_value();
        if range.is_empty() {
            let whole = attribute.range();
            self.source.span(whole.start, whole.end)
        } else {
            self.source.span(range.start, range.end)
        }
    }

    /// The span of the token at byte `offset` (of `len` bytes) within an attribute's value,
    /// when the source text is the value as read (no entities or line ends normalised).
    fn token_span(&self, attribute: &Attribute, offset: usize, len: usize) -> Span {
        let range = attribute.range_value();
        if self.source.text.get(range.clone()) == Some(attribute.value()) {
            let start = range.start.saturating_add(offset);
            self.source.span(start, start.saturating_add(len))
        } else {
            self.value_span(attribute)
        }
    }

    pub(super) fn document(&mut self, document: &Document) -> Option<(urdf_rs::Robot, Located)> {
        let root = document.root_element();
        if let Some(xacro) = document
            .descendants()
            .find(|n| n.is_element() && n.tag_name().namespace().is_some_and(is_xacro))
        {
            let span = self.tag_span(xacro);
            let name = qualified_name(&self.source.text, xacro.range().start);
            self.error(
                Code::Syntax,
                format!(
                    "<{name}> is a xacro instruction: `{}` is a xacro file that has not been expanded",
                    self.source.path
                ),
                span,
                XACRO_HINT,
            );
            return None;
        }
        if root.tag_name().name() != "robot" {
            let span = self.tag_span(root);
            let found = qualified_name(&self.source.text, root.range().start);
            let hint = if found == "sdf" {
                "this is an SDFormat file; kinc reads URDF, whose root element is <robot name=\"...\">"
            } else {
                "a URDF file's root element is <robot name=\"...\">"
            };
            self.error(
                Code::NotARobot,
                format!("the root element is <{found}>, not <robot>"),
                span,
                hint,
            );
            return None;
        }
        Some(self.robot(root))
    }

    fn robot(&mut self, root: Node) -> (urdf_rs::Robot, Located) {
        let tag = self.tag_span(root);
        let mut located = Located {
            robot: tag,
            ..Located::default()
        };
        let mut robot = urdf_rs::Robot {
            name: String::new(),
            version: None,
            links: Vec::new(),
            joints: Vec::new(),
            materials: Vec::new(),
        };
        match attribute(root, "name") {
            Some(name) if !name.value().is_empty() => {
                robot.name = name.value().to_string();
                located.robot = self.value_span(&name);
            }
            Some(name) => {
                let span = self.value_span(&name);
                self.error(
                    Code::MissingAttribute,
                    "<robot> has an empty `name`".into(),
                    span,
                    "name the robot: <robot name=\"my_robot\">",
                );
            }
            None => self.error(
                Code::MissingAttribute,
                "<robot> has no `name` attribute".into(),
                tag,
                "name the robot: <robot name=\"my_robot\">",
            ),
        }
        if let Some(version) = attribute(root, "version") {
            robot.version = Some(version.value().to_string());
            match parse_version(version.value()) {
                Some(v) => self.version = v,
                None => {
                    let span = self.value_span(&version);
                    self.warning(
                        Code::BadValue,
                        format!(
                            "unrecognised URDF version `{}`; reading it as 1.0",
                            version.value()
                        ),
                        span,
                        "write version=\"1.0\" (or 1.1, 1.2), or leave it out",
                    );
                }
            }
        }
        self.unknown_attributes(root, "robot", &["name", "version"]);
        // Sized once: a robot of many links would otherwise be copied by doubling.
        let count = |tag: &str| elements(root).filter(|e| e.has_tag_name(tag)).count();
        let (links, joints) = (count("link"), count("joint"));
        robot.links.reserve_exact(links);
        located.links.reserve_exact(links);
        robot.joints.reserve_exact(joints);
        located.joints.reserve_exact(joints);
        for child in elements(root) {
            match child.tag_name().name() {
                "link" => self.link(child, &mut robot, &mut located),
                "joint" => self.joint(child, &mut robot, &mut located),
                _ => self.unknown_element(child, "robot", &["link", "joint"]),
            }
        }
        (robot, located)
    }

    fn link(&mut self, node: Node, robot: &mut urdf_rs::Robot, located: &mut Located) {
        let span = self.tag_span(node);
        self.unknown_attributes(node, "link", &["name"]);
        let Some(name) = self.name(node, "link", span) else {
            return;
        };
        robot.links.push(urdf_rs::Link {
            name,
            inertial: urdf_rs::Inertial::default(),
            visual: Vec::new(),
            collision: Vec::new(),
        });
        located.links.push(span);
    }

    /// The required, non-empty `name` of a link or joint.
    fn name(&mut self, node: Node, element: &str, span: Span) -> Option<String> {
        match attribute(node, "name") {
            Some(name) if !name.value().is_empty() => Some(name.value().to_string()),
            Some(name) => {
                let at = self.value_span(&name);
                self.error(
                    Code::MissingAttribute,
                    format!("<{element}> has an empty `name`"),
                    at,
                    format!("give the {element} a unique name: <{element} name=\"...\">"),
                );
                None
            }
            None => {
                self.error(
                    Code::MissingAttribute,
                    format!("<{element}> has no `name` attribute"),
                    span,
                    format!("give the {element} a unique name: <{element} name=\"...\">"),
                );
                None
            }
        }
    }

    fn joint(&mut self, node: Node, robot: &mut urdf_rs::Robot, located: &mut Located) {
        let span = self.tag_span(node);
        self.unknown_attributes(node, "joint", &["name", "type"]);
        let name = self.name(node, "joint", span);
        let owner = match &name {
            Some(n) => format!("joint `{n}`"),
            None => format!("the <joint> at line {}", span.line),
        };
        let joint_type = self.joint_type(node, &owner, span);
        let moving = match joint_type {
            Some(urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic) => Moving::Bounded,
            Some(urdf_rs::JointType::Fixed) => Moving::Fixed,
            _ => Moving::Unbounded,
        };
        let mut location = JointLocation {
            element: span,
            ..JointLocation::default()
        };
        let parent = self.link_reference(node, "parent", &owner, span);
        let child = self.link_reference(node, "child", &owner, span);
        let mut origin = urdf_rs::Pose::default();
        if let Some(element) = first_element(node, "origin") {
            let rotation;
            (origin, rotation) = self.origin(element, &owner);
            location.rotation = rotation.map(Box::new);
        }
        let mut axis = urdf_rs::Axis::default();
        if let Some(element) = first_element(node, "axis") {
            self.unknown_attributes(element, "axis", &["xyz"]);
            location.axis = Some(self.tag_span(element));
            if let Some(xyz) = attribute(element, "xyz") {
                location.axis = Some(self.value_span(&xyz));
                let what = format!("<axis xyz> of {owner}");
                if let Some(v) = self.vector3(&xyz, &what, "0 0 1") {
                    axis.xyz = urdf_rs::Vec3(v);
                }
            }
        }
        let mimic = first_element(node, "mimic").and_then(|element| {
            location.mimic = Some(self.tag_span(element));
            self.mimic(element, &owner)
        });
        if mimic.is_some() && joint_type.as_ref().is_some_and(is_expanded) {
            let kind = joint_type.as_ref().map_or("", joint_type_name);
            self.error(
                Code::BadValue,
                format!("{kind} {owner} cannot mimic another joint"),
                location.mimic.unwrap_or(span),
                "remove <mimic>; only revolute, continuous and prismatic joints can follow another joint",
            );
        }
        let mut limit = no_limit();
        match first_element(node, "limit") {
            Some(element) => {
                location.limit = Some(self.tag_span(element));
                limit = self.limit(element, &owner, moving, mimic.is_some());
            }
            None if moving == Moving::Bounded => {
                let kind = joint_type.as_ref().map_or("", joint_type_name);
                let hint = if kind == "revolute" {
                    "add <limit lower=\"..\" upper=\"..\" effort=\"..\" velocity=\"..\"/>, or use type=\"continuous\" for an unbounded rotation"
                } else {
                    "add <limit lower=\"..\" upper=\"..\" effort=\"..\" velocity=\"..\"/>"
                };
                self.error(
                    Code::MissingLimits,
                    format!("{kind} {owner} has no <limit> element; URDF requires one"),
                    span,
                    hint,
                );
            }
            None => {}
        }
        self.repeated_elements(node, &owner);
        for child in elements(node) {
            let known = [
                "origin",
                "parent",
                "child",
                "axis",
                "limit",
                "mimic",
                "calibration",
                "dynamics",
                "safety_controller",
            ];
            if !known.contains(&child.tag_name().name()) {
                self.unknown_element(
                    child,
                    "joint",
                    &["origin", "parent", "child", "axis", "limit", "mimic"],
                );
            }
        }
        let (Some(name), Some(joint_type), Some((parent, parent_span)), Some((child, child_span))) =
            (name, joint_type, parent, child)
        else {
            return;
        };
        location.parent = parent_span;
        location.child = child_span;
        robot.joints.push(urdf_rs::Joint {
            name,
            joint_type,
            origin,
            parent: urdf_rs::LinkName { link: parent },
            child: urdf_rs::LinkName { link: child },
            axis,
            limit,
            calibration: None,
            dynamics: None,
            mimic,
            safety_controller: None,
        });
        located.joints.push(location);
    }

    fn joint_type(&mut self, node: Node, owner: &str, span: Span) -> Option<urdf_rs::JointType> {
        use urdf_rs::JointType as T;
        let Some(kind) = attribute(node, "type") else {
            self.error(
                Code::MissingAttribute,
                format!("{owner} has no `type` attribute"),
                span,
                format!("add type=\"...\": one of {}", JOINT_TYPES.join(", ")),
            );
            return None;
        };
        match kind.value() {
            "revolute" => Some(T::Revolute),
            "continuous" => Some(T::Continuous),
            "prismatic" => Some(T::Prismatic),
            "fixed" => Some(T::Fixed),
            "planar" => Some(T::Planar),
            "floating" => Some(T::Floating),
            other => {
                let at = self.value_span(&kind);
                let hint = match did_you_mean(other, JOINT_TYPES) {
                    Some(s) if s != other => format!("did you mean `{s}`?"),
                    _ if other == "spherical" => format!(
                        "URDF has no spherical joint; write three continuous joints about x, y and z (types: {})",
                        JOINT_TYPES.join(", ")
                    ),
                    _ => format!("use one of: {}", JOINT_TYPES.join(", ")),
                };
                self.error(
                    Code::UnknownJointType,
                    format!("{owner} has unknown type `{other}`"),
                    at,
                    hint,
                );
                None
            }
        }
    }

    /// The `link` of a joint's `<parent>` or `<child>`, with the span of its value.
    fn link_reference(
        &mut self,
        joint: Node,
        element: &str,
        owner: &str,
        span: Span,
    ) -> Option<(String, Span)> {
        let Some(node) = first_element(joint, element) else {
            self.error(
                Code::MissingAttribute,
                format!("{owner} has no <{element}> element"),
                span,
                format!("add <{element} link=\"...\"/> inside the <joint>"),
            );
            return None;
        };
        self.unknown_attributes(node, element, &["link"]);
        match attribute(node, "link") {
            Some(link) if !link.value().is_empty() => {
                Some((link.value().to_string(), self.value_span(&link)))
            }
            _ => {
                let at = self.tag_span(node);
                self.error(
                    Code::MissingAttribute,
                    format!("the <{element}> of {owner} names no link"),
                    at,
                    format!("write <{element} link=\"...\"/> with the name of a <link>"),
                );
                None
            }
        }
    }

    /// An `<origin>`: its pose, and the exact rotation when given as `quat_xyzw`.
    fn origin(&mut self, node: Node, owner: &str) -> (urdf_rs::Pose, Option<Matrix3<f64>>) {
        self.unknown_attributes(node, "origin", &["xyz", "rpy", "quat_xyzw"]);
        let mut pose = urdf_rs::Pose::default();
        if let Some(xyz) = attribute(node, "xyz") {
            let what = format!("<origin xyz> of {owner}");
            if let Some(v) = self.vector3(&xyz, &what, "0 0 0.1") {
                pose.xyz = urdf_rs::Vec3(v);
            }
        }
        let rpy = attribute(node, "rpy");
        if let Some(rpy) = &rpy {
            let what = format!("<origin rpy> of {owner}");
            if let Some(v) = self.vector3(rpy, &what, "0 0 1.5708") {
                pose.rpy = urdf_rs::Vec3(v);
            }
        }
        let Some(quat) = attribute(node, "quat_xyzw") else {
            return (pose, None);
        };
        let span = self.value_span(&quat);
        if self.version < (1, 1) {
            self.warning(
                Code::UnknownKey,
                format!("`quat_xyzw` on the <origin> of {owner} is ignored before URDF 1.1"),
                span,
                "declare <robot version=\"1.1\"> to use it, or write rpy=\"...\"",
            );
            return (pose, None);
        }
        let what = format!("<origin quat_xyzw> of {owner}");
        let Some(q) = self.numbers(&quat, &what, 4, "0 0 0 1") else {
            return (pose, None);
        };
        if rpy.is_some() {
            self.error(
                Code::BadValue,
                format!("the <origin> of {owner} has both `rpy` and `quat_xyzw`"),
                span,
                "give the rotation once: remove `rpy` or `quat_xyzw`",
            );
            return (pose, None);
        }
        let quaternion = Quaternion::new(q[3], q[0], q[1], q[2]);
        let norm = quaternion.norm();
        if !(norm.is_finite() && norm > tolerance::ZERO_LENGTH) {
            self.error(
                Code::BadValue,
                format!("{what} is not a rotation (its length is {norm})"),
                span,
                "write a unit quaternion x y z w, e.g. quat_xyzw=\"0 0 0 1\"",
            );
            return (pose, None);
        }
        let rotation = *UnitQuaternion::from_quaternion(quaternion)
            .to_rotation_matrix()
            .matrix();
        pose.rpy = urdf_rs::Vec3(crate::geom::to_rpy(&rotation));
        (pose, Some(rotation))
    }

    fn limit(
        &mut self,
        node: Node,
        owner: &str,
        moving: Moving,
        is_mimic: bool,
    ) -> urdf_rs::JointLimit {
        let mut known = vec!["lower", "upper", "effort", "velocity"];
        let v1_2 = self.version >= (1, 2);
        if v1_2 {
            known.extend(["acceleration", "deceleration", "jerk"]);
        }
        self.unknown_attributes(node, "limit", &known);
        let mut limit = no_limit();
        let scalar = |reader: &mut Self, name: &str| {
            let attr = attribute(node, name)?;
            reader.scalar(&attr, &format!("<limit {name}> of {owner}"))
        };
        let lower = scalar(self, "lower");
        let upper = scalar(self, "upper");
        let present = |name| attribute(node, name).is_some();
        if !v1_2 {
            // URDF before 1.2: absent position limits are 0.
            limit.lower = 0.0;
            limit.upper = 0.0;
            if moving == Moving::Bounded && !is_mimic && !present("lower") && !present("upper") {
                let span = self.tag_span(node);
                self.warning(
                    Code::MissingLimits,
                    format!(
                        "{owner} has no `lower` or `upper` limit, so both are 0 and the joint cannot move"
                    ),
                    span,
                    "add lower=\"..\" upper=\"..\", or use type=\"continuous\" for an unbounded rotation",
                );
            }
        }
        if let Some(v) = lower {
            limit.lower = v;
        }
        if let Some(v) = upper {
            limit.upper = v;
        }
        if let Some(v) = scalar(self, "effort") {
            limit.effort = v;
        }
        if let Some(v) = scalar(self, "velocity") {
            limit.velocity = v;
        }
        if v1_2 {
            if let Some(v) = scalar(self, "acceleration") {
                limit.acceleration = v;
                limit.deceleration = v;
            }
            if let Some(v) = scalar(self, "deceleration") {
                limit.deceleration = v;
            }
            if let Some(v) = scalar(self, "jerk") {
                limit.jerk = v;
            }
        }
        limit
    }

    fn mimic(&mut self, node: Node, owner: &str) -> Option<urdf_rs::Mimic> {
        self.unknown_attributes(node, "mimic", &["joint", "multiplier", "offset"]);
        let multiplier = attribute(node, "multiplier")
            .and_then(|a| self.scalar(&a, &format!("<mimic multiplier> of {owner}")));
        let offset = attribute(node, "offset")
            .and_then(|a| self.scalar(&a, &format!("<mimic offset> of {owner}")));
        match attribute(node, "joint") {
            Some(joint) if !joint.value().is_empty() => Some(urdf_rs::Mimic {
                joint: joint.value().to_string(),
                multiplier,
                offset,
            }),
            _ => {
                let span = self.tag_span(node);
                self.error(
                    Code::MissingAttribute,
                    format!("the <mimic> of {owner} names no joint to follow"),
                    span,
                    "write <mimic joint=\"...\"/> with the name of the leading joint (multiplier and offset are optional)",
                );
                None
            }
        }
    }

    fn vector3(&mut self, attr: &Attribute, what: &str, example: &str) -> Option<[f64; 3]> {
        let v = self.numbers(attr, what, 3, example)?;
        match v.as_slice() {
            &[x, y, z] => Some([x, y, z]),
            _ => None,
        }
    }

    fn scalar(&mut self, attr: &Attribute, what: &str) -> Option<f64> {
        let v = self.numbers(attr, what, 1, "0.5")?;
        v.first().copied()
    }

    /// The `count` numbers of an attribute value, or `None` after reporting why not.
    fn numbers(
        &mut self,
        attr: &Attribute,
        what: &str,
        count: usize,
        example: &str,
    ) -> Option<Vec<f64>> {
        let value = attr.value();
        let example = format!("{}=\"{example}\"", attr.name());
        let mut out = Vec::new();
        let tokens = tokens(value);
        for &(offset, token) in &tokens {
            match token.parse::<f64>() {
                Ok(x) if x.is_finite() => out.push(x),
                Ok(_) => {
                    let span = self.token_span(attr, offset, token.len());
                    let looks_like = if token.bytes().any(|b| b.is_ascii_digit()) {
                        "a number too large for a 64-bit float"
                    } else {
                        "not a finite number"
                    };
                    self.error(
                        Code::NonFinite,
                        format!("`{token}` in {what} is {looks_like}"),
                        span,
                        format!("write a finite number, e.g. {example}"),
                    );
                    return None;
                }
                Err(_) => {
                    let span = self.token_span(attr, offset, token.len());
                    let hint = if token.contains("${") || token.contains("$(") {
                        format!("this is a xacro expression; {XACRO_HINT}")
                    } else if token.contains(',') {
                        format!(
                            "separate numbers with spaces and write decimals with `.`, e.g. {example}"
                        )
                    } else {
                        format!("write decimal numbers separated by spaces, e.g. {example}")
                    };
                    self.error(
                        Code::BadNumber,
                        format!("`{token}` in {what} is not a number"),
                        span,
                        hint,
                    );
                    return None;
                }
            }
        }
        if out.len() != count {
            let span = self.value_span(attr);
            let needs = match count {
                1 => "one number".to_string(),
                n => format!("{n} numbers"),
            };
            let found = match out.len() {
                0 => "no numbers".to_string(),
                1 => "1 number".to_string(),
                n => format!("{n} numbers"),
            };
            self.error(
                Code::WrongCount,
                format!("{what} has {found}; it needs {needs}"),
                span,
                format!("write {needs} separated by spaces, e.g. {example}"),
            );
            return None;
        }
        Some(out)
    }

    /// Reports a second `<parent>`, `<child>`, `<origin>`, `<axis>`, `<limit>` or `<mimic>` of
    /// one joint: URDF allows one, and reading only the first would hide the others.
    fn repeated_elements(&mut self, joint: Node, owner: &str) {
        const ONCE: [&str; 6] = ["parent", "child", "origin", "axis", "limit", "mimic"];
        let mut first: [Option<Span>; 6] = [None; 6];
        for child in elements(joint) {
            let Some(i) = ONCE.iter().position(|&n| n == child.tag_name().name()) else {
                continue;
            };
            let span = self.tag_span(child);
            match first[i] {
                None => first[i] = Some(span),
                Some(at) => {
                    let name = ONCE[i];
                    self.error(
                        Code::DuplicateElement,
                        format!(
                            "{owner} has a second <{name}> (the first is at line {}, column {})",
                            at.line, at.column
                        ),
                        span,
                        format!("a joint has one <{name}>; remove one of the two"),
                    );
                }
            }
        }
    }

    /// Warns about a child element that looks like a misspelling of one kinc reads.
    fn unknown_element(&mut self, node: Node, parent: &str, read: &[&str]) {
        let name = node.tag_name().name();
        if let Some(suggestion) = suggestion(name, read) {
            let span = self.tag_span(node);
            self.warning(
                Code::UnknownKey,
                format!("<{name}> is not a URDF element of <{parent}> and is ignored"),
                span,
                format!("did you mean <{suggestion}>?"),
            );
        }
    }

    /// Warns about attributes that look like misspellings of the ones kinc reads.
    fn unknown_attributes(&mut self, node: Node, element: &str, read: &[&str]) {
        for attr in node.attributes() {
            if attr.namespace().is_some() || read.contains(&attr.name()) {
                continue;
            }
            if let Some(suggestion) = suggestion(attr.name(), read) {
                let range = attr.range_qname();
                let span = self.source.span(range.start, range.end);
                self.warning(
                    Code::UnknownKey,
                    format!(
                        "`{}` is not an attribute of <{element}> and is ignored",
                        attr.name()
                    ),
                    span,
                    format!("did you mean `{suggestion}`?"),
                );
            }
        }
    }
}

/// An absent `<limit>`: no limit on anything.
fn no_limit() -> urdf_rs::JointLimit {
    urdf_rs::JointLimit {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        effort: f64::INFINITY,
        velocity: f64::INFINITY,
        ..urdf_rs::JointLimit::default()
    }
}

fn is_expanded(joint_type: &urdf_rs::JointType) -> bool {
    matches!(
        joint_type,
        urdf_rs::JointType::Planar | urdf_rs::JointType::Floating | urdf_rs::JointType::Spherical
    )
}

fn joint_type_name(joint_type: &urdf_rs::JointType) -> &'static str {
    use urdf_rs::JointType as T;
    match joint_type {
        T::Revolute => "revolute",
        T::Continuous => "continuous",
        T::Prismatic => "prismatic",
        T::Fixed => "fixed",
        T::Planar => "planar",
        T::Floating => "floating",
        T::Spherical => "spherical",
    }
}

/// A known name that `name` is probably a misspelling of: close by Jaro–Winkler, or the same
/// letters in another order (`xzy` for `xyz`).
fn suggestion<'a>(name: &str, known: &[&'a str]) -> Option<&'a str> {
    if known.contains(&name) {
        return None;
    }
    did_you_mean(name, known.iter().copied()).or_else(|| {
        let sorted = |s: &str| {
            let mut c: Vec<char> = s.chars().collect();
            c.sort_unstable();
            c
        };
        let letters = sorted(name);
        known.iter().copied().find(|k| sorted(k) == letters)
    })
}

/// Whether a namespace URI is xacro's (`http://www.ros.org/wiki/xacro` and its variants).
fn is_xacro(uri: &str) -> bool {
    uri.contains("xacro")
}

/// The element children of `node` in its own namespace.
fn elements<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    let namespace = node.tag_name().namespace();
    node.children()
        .filter(move |n| n.is_element() && n.tag_name().namespace() == namespace)
}

/// The first element child called `name`.
fn first_element<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    elements(node).find(|n| n.tag_name().name() == name)
}

/// The attribute `name` (in no namespace).
fn attribute<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
    node.attributes()
        .find(|a| a.namespace().is_none() && a.name() == name)
}

/// The whitespace-separated tokens of an attribute value, with their byte offsets.
fn tokens(value: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in value.char_indices() {
        let space = matches!(c, ' ' | '\t' | '\n' | '\r');
        match (space, start) {
            (true, Some(s)) => {
                out.extend(value.get(s..i).map(|t| (s, t)));
                start = None;
            }
            (false, None) => start = Some(i),
            _ => {}
        }
    }
    if let Some(s) = start {
        out.extend(value.get(s..).map(|t| (s, t)));
    }
    out
}

/// Parses `major.minor`.
fn parse_version(text: &str) -> Option<(u32, u32)> {
    let (major, minor) = text.trim().split_once('.')?;
    Some((major.parse().ok()?, minor.parse().ok()?))
}

/// One past the `>` that ends the start tag beginning at `start` (quotes respected), or `end`.
fn start_tag_end(text: &str, start: usize, end: usize) -> usize {
    let Some(bytes) = text.as_bytes().get(start..end.min(text.len())) else {
        return end;
    };
    let mut quote = None;
    for (i, &b) in bytes.iter().enumerate() {
        match (quote, b) {
            (None, b'"' | b'\'') => quote = Some(b),
            (Some(q), _) if q == b => quote = None,
            (None, b'>') => return start + i + 1,
            _ => {}
        }
    }
    end
}

/// The qualified name of the element whose `<` is at `start` (`xacro:macro`, `robot`).
fn qualified_name(text: &str, start: usize) -> String {
    text.get(start.saturating_add(1)..)
        .unwrap_or("")
        .chars()
        .take_while(|&c| !(c.is_whitespace() || c == '>' || c == '/'))
        .take(100)
        .collect()
}
