//! The located pass: the elements of the XML stream (see [`super::xml`]) read one by one into
//! `urdf_rs` values, each lowered into the IR robot at once with where it and its parts are,
//! and a located diagnostic for every problem.

use super::XACRO_HINT;
use super::lower;
use super::xml::{Attribute, Document, Element, Visit};
use crate::diag::{Code, Diagnostic, SourceFile, Span, did_you_mean};
use crate::front::expand::JOINT_TYPES;
use crate::ir::{Link, Robot};
use crate::tolerance;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion};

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
    diagnostics: Vec<Diagnostic>,
    /// The URDF version declared on `<robot>` (1.0 when absent).
    version: (u32, u32),
    /// The robot read so far.
    robot: Robot,
    /// The namespace of `<robot>`, when the root is one: its children in it are read.
    robot_namespace: Option<Option<String>>,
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
            robot: Robot::new(String::new()),
            robot_namespace: None,
        }
    }

    /// Reads one element of the stream.
    pub(super) fn visit(&mut self, visit: Visit) {
        match visit {
            Visit::Root(root) if root.name == "robot" => self.robot(&root),
            Visit::Root(root) => self.not_a_robot(&root),
            Visit::Child(child) if self.robot_namespace.as_ref() == Some(&child.namespace) => {
                match child.name {
                    "link" => self.link(&child),
                    "joint" => self.joint(&child),
                    _ => self.unknown_element(&child, "robot", &["link", "joint"]),
                }
            }
            Visit::Child(_) => {}
        }
    }

    /// The robot, or every error found; a xacro file's one error is reported alone.
    pub(super) fn finish(
        mut self,
        document: Document,
    ) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
        if let Some(tag) = document.watched {
            let span = self.source.span(tag.start, tag.end);
            let name = qualified_name(&self.source.text, tag.start);
            let error = Diagnostic::error(
                Code::Syntax,
                format!(
                    "<{name}> is a xacro instruction: `{}` is a xacro file that has not been expanded",
                    self.source.path
                ),
                span,
            )
            .with_hint(XACRO_HINT);
            return Err(vec![error]);
        }
        // Report in file order, whatever order the checks ran in.
        self.diagnostics.sort_by_key(|d| d.span.start);
        if self.robot_namespace.is_none() || crate::diag::has_errors(&self.diagnostics) {
            return Err(self.diagnostics);
        }
        self.robot.links.shrink_to_fit();
        self.robot.joints.shrink_to_fit();
        Ok((self.robot, self.diagnostics))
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
    fn tag_span(&self, element: &Element) -> Span {
        self.source.span(element.tag.start, element.tag.end)
    }

    /// The span of an attribute's value (the whole attribute when the value is empty).
    fn value_span(&self, attribute: &Attribute) -> Span {
        let range = &attribute.raw;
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
        let range = &attribute.raw;
        if self.source.text.get(range.clone()) == Some(attribute.value()) {
            let start = range.start.saturating_add(offset);
            self.source.span(start, start.saturating_add(len))
        } else {
            self.value_span(attribute)
        }
    }

    /// Reports a root element other than `<robot>`.
    fn not_a_robot(&mut self, root: &Element) {
        let span = self.tag_span(root);
        let found = qualified_name(&self.source.text, root.tag.start);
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
    }

    /// Reads `<robot>`'s attributes; its children follow one by one.
    fn robot(&mut self, root: &Element) {
        let tag = self.tag_span(root);
        self.robot_namespace = Some(root.namespace.clone());
        self.robot.span = tag;
        match root.attribute("name") {
            Some(name) if !name.value().is_empty() => {
                self.robot.name = name.value().to_string();
                self.robot.span = self.value_span(name);
            }
            Some(name) => {
                let span = self.value_span(name);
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
        if let Some(version) = root.attribute("version") {
            match parse_version(version.value()) {
                Some(v) => self.version = v,
                None => {
                    let span = self.value_span(version);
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
        // Sized once, from a count of the tags in the text (a few more when comments or
        // transmissions hold some): a robot of many links would otherwise be copied by doubling.
        let text = &self.source.text[root.tag.end..];
        self.robot
            .links
            .reserve_exact(text.matches("<link").count());
        self.robot
            .joints
            .reserve_exact(text.matches("<joint").count());
    }

    fn link(&mut self, node: &Element) {
        let span = self.tag_span(node);
        self.unknown_attributes(node, "link", &["name"]);
        let Some(name) = self.name(node, "link", span) else {
            return;
        };
        self.robot.links.push(Link { name, span });
    }

    /// The required, non-empty `name` of a link or joint.
    fn name(&mut self, node: &Element, element: &str, span: Span) -> Option<String> {
        match node.attribute("name") {
            Some(name) if !name.value().is_empty() => Some(name.value().to_string()),
            Some(name) => {
                let at = self.value_span(name);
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

    fn joint(&mut self, node: &Element) {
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
        if let Some(element) = node.first_element("origin") {
            let rotation;
            (origin, rotation) = self.origin(element, &owner);
            location.rotation = rotation.map(Box::new);
        }
        let mut axis = urdf_rs::Axis::default();
        if let Some(element) = node.first_element("axis") {
            self.unknown_attributes(element, "axis", &["xyz"]);
            location.axis = Some(self.tag_span(element));
            if let Some(xyz) = element.attribute("xyz") {
                location.axis = Some(self.value_span(xyz));
                let what = format!("<axis xyz> of {owner}");
                if let Some(v) = self.vector3(xyz, &what, "0 0 1") {
                    axis.xyz = urdf_rs::Vec3(v);
                }
            }
        }
        let mimic = node.first_element("mimic").and_then(|element| {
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
        match node.first_element("limit") {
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
        for child in node.elements() {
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
            if !known.contains(&child.name) {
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
        let joint = urdf_rs::Joint {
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
        };
        lower::lower_joint(&joint, Some(&location), &mut self.robot);
    }

    fn joint_type(
        &mut self,
        node: &Element,
        owner: &str,
        span: Span,
    ) -> Option<urdf_rs::JointType> {
        use urdf_rs::JointType as T;
        let Some(kind) = node.attribute("type") else {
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
                let at = self.value_span(kind);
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
        joint: &Element,
        element: &str,
        owner: &str,
        span: Span,
    ) -> Option<(String, Span)> {
        let Some(node) = joint.first_element(element) else {
            self.error(
                Code::MissingAttribute,
                format!("{owner} has no <{element}> element"),
                span,
                format!("add <{element} link=\"...\"/> inside the <joint>"),
            );
            return None;
        };
        self.unknown_attributes(node, element, &["link"]);
        match node.attribute("link") {
            Some(link) if !link.value().is_empty() => {
                Some((link.value().to_string(), self.value_span(link)))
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
    fn origin(&mut self, node: &Element, owner: &str) -> (urdf_rs::Pose, Option<Matrix3<f64>>) {
        self.unknown_attributes(node, "origin", &["xyz", "rpy", "quat_xyzw"]);
        let mut pose = urdf_rs::Pose::default();
        if let Some(xyz) = node.attribute("xyz") {
            let what = format!("<origin xyz> of {owner}");
            if let Some(v) = self.vector3(xyz, &what, "0 0 0.1") {
                pose.xyz = urdf_rs::Vec3(v);
            }
        }
        let rpy = node.attribute("rpy");
        if let Some(rpy) = &rpy {
            let what = format!("<origin rpy> of {owner}");
            if let Some(v) = self.vector3(rpy, &what, "0 0 1.5708") {
                pose.rpy = urdf_rs::Vec3(v);
            }
        }
        let Some(quat) = node.attribute("quat_xyzw") else {
            return (pose, None);
        };
        let span = self.value_span(quat);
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
        let Some(q) = self.numbers(quat, &what, 4, "0 0 0 1") else {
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
        node: &Element,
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
            let attr = node.attribute(name)?;
            reader.scalar(attr, &format!("<limit {name}> of {owner}"))
        };
        let lower = scalar(self, "lower");
        let upper = scalar(self, "upper");
        let present = |name| node.attribute(name).is_some();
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

    fn mimic(&mut self, node: &Element, owner: &str) -> Option<urdf_rs::Mimic> {
        self.unknown_attributes(node, "mimic", &["joint", "multiplier", "offset"]);
        let multiplier = node
            .attribute("multiplier")
            .and_then(|a| self.scalar(a, &format!("<mimic multiplier> of {owner}")));
        let offset = node
            .attribute("offset")
            .and_then(|a| self.scalar(a, &format!("<mimic offset> of {owner}")));
        match node.attribute("joint") {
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
    fn repeated_elements(&mut self, joint: &Element, owner: &str) {
        const ONCE: [&str; 6] = ["parent", "child", "origin", "axis", "limit", "mimic"];
        let mut first: [Option<Span>; 6] = [None; 6];
        for child in joint.elements() {
            let Some(i) = ONCE.iter().position(|&n| n == child.name) else {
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
    fn unknown_element(&mut self, node: &Element, parent: &str, read: &[&str]) {
        let name = node.name;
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
    fn unknown_attributes(&mut self, node: &Element, element: &str, read: &[&str]) {
        for attr in &node.attributes {
            if attr.namespaced || read.contains(&attr.name()) {
                continue;
            }
            if let Some(suggestion) = suggestion(attr.name(), read) {
                let span = self.source.span(attr.qualified.start, attr.qualified.end);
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

/// Whether a namespace URI is xacro's (`http://www.ros.org/wiki/xacro` and its variants).
pub(super) fn is_xacro(uri: &str) -> bool {
    uri.contains("xacro")
}

/// Parses `major.minor`.
fn parse_version(text: &str) -> Option<(u32, u32)> {
    let (major, minor) = text.trim().split_once('.')?;
    Some((major.parse().ok()?, minor.parse().ok()?))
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
