//! Tests of the URDF front-end: located errors, defaults, tolerance of ROS extras.

use super::*;
use crate::diag::{Code, Span};
use crate::front::load_str;
use crate::geom::Frame;
use crate::ir::{JointKind, Limits};
use nalgebra::{Matrix3, Vector3};

/// A one-joint robot with `joint` (the text of a `<joint>` element) between links a and b.
fn robot_with(joint: &str) -> String {
    format!("<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n{joint}\n</robot>\n")
}

fn errors(text: &str) -> Vec<Diagnostic> {
    match parse(&SourceFile::new("t.urdf", text)) {
        Ok((_, warnings)) => panic!("expected errors, got a robot (warnings {warnings:?})"),
        Err(e) => e.into_iter().filter(Diagnostic::is_error).collect(),
    }
}

/// The single error of `text`, checked for code, line and column.
fn error_at(text: &str, code: Code, line: u32, column: u32) -> Diagnostic {
    let errors = errors(text);
    assert_eq!(errors.len(), 1, "{errors:#?}");
    let d = errors.into_iter().next().expect("one error");
    assert_eq!(d.code, code, "{d}");
    assert_eq!((d.span.line, d.span.column), (line, column), "{d}");
    assert!(d.hint.is_some(), "{d}: no hint");
    d
}

fn parsed(text: &str) -> (Robot, Vec<Diagnostic>) {
    match parse(&SourceFile::new("t.urdf", text)) {
        Ok(r) => r,
        Err(e) => panic!("expected a robot, got {e:#?}"),
    }
}

fn revolute(inner: &str) -> String {
    robot_with(&format!(
        "<joint name=\"j\" type=\"revolute\">\n<parent link=\"a\"/>\n<child link=\"b\"/>\n{inner}\n</joint>"
    ))
}

const LIMIT: &str = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";

#[test]
fn reads_a_joint_with_its_locations() {
    let text = revolute(&format!(
        "<origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/>\n<axis xyz=\"0 1 0\"/>\n{LIMIT}\n<mimic joint=\"k\"/>"
    ));
    let (robot, warnings) = parsed(&text);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(robot.name, "r");
    assert_eq!((robot.span.line, robot.span.column), (1, 14));
    let j = &robot.joints[0];
    assert_eq!(j.kind, JointKind::Revolute);
    assert_eq!(j.origin.translation, Vector3::new(1.0, 2.0, 3.0));
    assert_eq!(j.origin.rotation[(0, 1)], -1.0);
    assert_eq!(j.axis, Vector3::y());
    assert_eq!(j.limits.lower, Some(-1.0));
    assert_eq!(j.limits.velocity, Some(1.0));
    let mimic = j.mimic.as_ref().expect("mimic");
    assert_eq!((mimic.multiplier, mimic.offset), (1.0, 0.0));
    assert_eq!((j.span.line, j.span.column), (4, 1));
    assert_eq!(
        &text[j.span.range()],
        "<joint name=\"j\" type=\"revolute\">"
    );
    assert_eq!((j.spans.parent.line, j.spans.parent.column), (5, 15));
    assert_eq!(&text[j.spans.child.range()], "b");
    assert_eq!((j.spans.axis.line, j.spans.axis.column), (8, 12));
    assert_eq!(j.spans.limits.line, 9);
    assert_eq!(j.spans.mimic.line, 10);
    assert_eq!(
        (robot.links[1].span.line, robot.links[1].span.column),
        (3, 1)
    );
}

#[test]
fn syntax_errors_are_located() {
    let d = error_at(
        "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n",
        Code::Syntax,
        3,
        1,
    );
    assert!(d.message.contains("</robot> closes <link>"), "{d}");
    // A truncated file points at its last character.
    let d = error_at(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name",
        Code::Syntax,
        3,
        12,
    );
    assert!(d.hint.as_deref().unwrap_or("").contains("truncated"), "{d}");
    // A file that stops at the end of a line.
    let d = error_at(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n",
        Code::Syntax,
        2,
        18,
    );
    assert!(!d.message.contains(" at "), "{d}");
}

#[test]
fn malformed_documents_are_located_with_advice() {
    // (text, line, column, words of the message, words of the hint)
    let cases = [
        (
            "<robot name=\"r\"/>\n<robot name=\"s\"/>\n",
            2,
            1,
            "second root",
            "one <robot>",
        ),
        (
            "hello\n<robot name=\"r\"/>\n",
            1,
            1,
            "text outside",
            "comment",
        ),
        (
            "<robot name=\"r\"/>\ntrailing words\n",
            2,
            1,
            "text outside",
            "comment",
        ),
        (
            "<robot name=\"r\">\n  <p:link name=\"a\"/>\n</robot>\n",
            2,
            3,
            "`p` is not declared",
            "xmlns:p",
        ),
        (
            "<robot name=\"r\" name=\"s\"/>\n",
            1,
            17,
            "`name` appears twice",
            "remove one",
        ),
        (
            "<robot name=\"a<b\"/>\n",
            1,
            15,
            "`<` in an attribute",
            "&lt;",
        ),
        (
            "<robot name=\"r\">\n<!-- a -- b -->\n</robot>\n",
            2,
            8,
            "`--`",
            "`--`",
        ),
        (
            "<robot name=\"r\">\n  <link name=\"&nope;\"/>\n</robot>\n",
            2,
            15,
            "`&nope;` is not declared",
            "&amp;",
        ),
        // A reference on the second line of a value written with CRLF line ends.
        (
            "<robot name=\"r\">\r\n  <link name=\"a\r\n&nope;\"/>\r\n</robot>\r\n",
            3,
            1,
            "`&nope;`",
            "&amp;",
        ),
        (
            "<robot name=\"r\">\n  &nope;\n</robot>\n",
            2,
            3,
            "`&nope;` is not declared",
            "&amp;",
        ),
        (
            "<!DOCTYPE robot [<!ENTITY a \"&b;\"><!ENTITY b \"&a;\">]>\n<robot name=\"&a;\"/>\n",
            1,
            47,
            "refers to itself",
            "write the text out",
        ),
        (
            "<!DOCTYPE robot [<!ENTITY l \"<link name='a'/>\">]>\n<robot name=\"r\">&l;</robot>\n",
            2,
            17,
            "holds elements",
            "xacro",
        ),
    ];
    for (text, line, column, message, hint) in cases {
        let d = error_at(text, Code::Syntax, line, column);
        assert!(d.message.contains(message), "{text:?}: {d}");
        assert!(
            d.hint.as_deref().unwrap_or("").contains(hint),
            "{text:?}: {d}"
        );
    }
}

#[test]
fn entities_and_references_expand_in_values() {
    let text = "<!DOCTYPE robot [\n  <!ENTITY up \"0 0 1\">\n  <!ENTITY arm \"a&#x72;m\">\n  <!ENTITY tip \"&arm;_tip\">\n]>\n<robot name=\"&arm;\">\n<link name=\"a\"/>\n<link name=\"&tip;\"/>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"&tip;\"/><axis xyz=\"&up;\"/></joint>\n</robot>\n";
    let (robot, warnings) = parsed(text);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(robot.name, "arm");
    assert_eq!(robot.links[1].name, "arm_tip");
    assert_eq!(robot.joints[0].axis, Vector3::z());
    // Predefined entities and character references, and white space read as spaces.
    let (robot, _) = parsed("<robot name=\"a&amp;b&#10;c\td\"><link name=\"x\"/></robot>");
    assert_eq!(robot.name, "a&b\nc d");
    // `&lt;` is a `<` as text, directly or through an entity; markup in an entity is not.
    let (robot, _) = parsed(
        "<!DOCTYPE robot [<!ENTITY lt2 \"&lt;\">]><robot name=\"a&lt;b&lt2;\"><link name=\"x\"/></robot>",
    );
    assert_eq!(robot.name, "a<b<");
    let d = error_at(
        "<!DOCTYPE robot [<!ENTITY m \"<b/>\">]>\n<robot name=\"&m;\"/>",
        Code::Syntax,
        2,
        14,
    );
    assert!(d.message.contains("`<` in an attribute"), "{d}");
}

#[test]
fn deep_nesting_inside_a_link_is_streamed_past() {
    // 1000 nested elements in a <visual>: checked and dropped as they pass, never held.
    let depth = 1000;
    let text = format!(
        "<robot name=\"r\"><link name=\"a\"><visual>{}{}</visual></link></robot>",
        "<g>".repeat(depth),
        "</g>".repeat(depth)
    );
    let (robot, warnings) = parsed(&text);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(robot.links[0].name, "a");
    // An error deep inside is still found and located.
    let text = text.replacen("<g>", "<g x='&nope;'>", 1000);
    let d = error_at(&text, Code::Syntax, 1, 46);
    assert!(d.message.contains("&nope;"), "{d}");
    // Deeper than any robot file: an error at the element too deep (quick-xml would overflow
    // its nesting count at 65536).
    let text = format!(
        "<robot name=\"r\"><link name=\"a\">{}",
        "<g>".repeat(100_000)
    );
    // The 1023rd <g> would be the 1025th level, under <robot>, <link> and 1022 others.
    let d = error_at(&text, Code::Syntax, 1, 16 + 15 + 3 * 1022 + 1);
    assert!(d.message.contains("nested more than 1024 deep"), "{d}");
}

#[test]
fn elements_in_another_namespace_are_not_read() {
    let text = "<robot name=\"r\" xmlns:g=\"http://example.com/gazebo\">\n<link name=\"a\"/>\n<g:link name=\"b\"/>\n<link name=\"c\" g:colour=\"red\"/>\n</robot>";
    let (robot, warnings) = parsed(text);
    assert!(warnings.is_empty(), "{warnings:?}");
    let names: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["a", "c"]);
}

#[test]
fn root_must_be_robot() {
    let d = error_at(
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n",
        Code::NotARobot,
        2,
        1,
    );
    assert!(d.hint.as_deref().unwrap_or("").contains("SDFormat"), "{d}");
    error_at("<model/>", Code::NotARobot, 1, 1);
}

#[test]
fn names_are_required() {
    let d = error_at(
        "<robot>\n<link name=\"a\"/>\n</robot>",
        Code::MissingAttribute,
        1,
        1,
    );
    assert!(d.message.contains("name"), "{d}");
    error_at(
        "<robot name=\"r\">\n  <link/>\n</robot>",
        Code::MissingAttribute,
        2,
        3,
    );
    error_at(
        "<robot name=\"r\">\n  <link name=\"\"/>\n</robot>",
        Code::MissingAttribute,
        2,
        9,
    );
    let text = robot_with("<joint type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>");
    error_at(&text, Code::MissingAttribute, 4, 1);
}

#[test]
fn joint_type_is_required_and_known() {
    let text = robot_with("<joint name=\"j\"><parent link=\"a\"/><child link=\"b\"/></joint>");
    let d = error_at(&text, Code::MissingAttribute, 4, 1);
    assert!(d.hint.as_deref().unwrap_or("").contains("revolute"), "{d}");
    let text = robot_with(
        "<joint name=\"j\" type=\"revolut\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    let d = error_at(&text, Code::UnknownJointType, 4, 23);
    assert_eq!(d.hint.as_deref(), Some("did you mean `revolute`?"));
    let text = robot_with(
        "<joint name=\"j\" type=\"spherical\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    );
    let d = error_at(&text, Code::UnknownJointType, 4, 23);
    assert!(
        d.hint.as_deref().unwrap_or("").contains("continuous"),
        "{d}"
    );
}

#[test]
fn parent_and_child_are_required() {
    let text = robot_with("<joint name=\"j\" type=\"fixed\">\n  <child link=\"b\"/>\n</joint>");
    let d = error_at(&text, Code::MissingAttribute, 4, 1);
    assert!(d.message.contains("<parent>"), "{d}");
    assert!(
        d.hint.as_deref().unwrap_or("").contains("<parent link="),
        "{d}"
    );
    let text = robot_with("<joint name=\"j\" type=\"fixed\">\n  <parent link=\"a\"/>\n</joint>");
    let d = error_at(&text, Code::MissingAttribute, 4, 1);
    assert!(d.message.contains("<child>"), "{d}");
    let text = robot_with(
        "<joint name=\"j\" type=\"fixed\">\n  <parent/>\n  <child link=\"b\"/>\n</joint>",
    );
    error_at(&text, Code::MissingAttribute, 5, 3);
}

#[test]
fn bad_numbers_point_at_the_token() {
    let text = revolute(&format!("<origin xyz=\"1 2 3 foo\"/>\n{LIMIT}"));
    let d = error_at(&text, Code::BadNumber, 7, 20);
    assert!(
        d.message.contains("`foo`") && d.message.contains("joint `j`"),
        "{d}"
    );
    let text = revolute(&format!("<origin rpy=\"0,0,1\"/>\n{LIMIT}"));
    let d = error_at(&text, Code::BadNumber, 7, 14);
    assert!(d.hint.as_deref().unwrap_or("").contains("spaces"), "{d}");
    let text = revolute(&format!("<origin xyz=\"${{x}} 0 0\"/>\n{LIMIT}"));
    let d = error_at(&text, Code::BadNumber, 7, 14);
    assert!(d.hint.as_deref().unwrap_or("").contains("xacro"), "{d}");
    let text = revolute("<limit lower=\"-1\" upper=\"one\" effort=\"1\" velocity=\"1\"/>");
    error_at(&text, Code::BadNumber, 7, 26);
}

#[test]
fn non_finite_numbers_are_errors() {
    let text = revolute(&format!("<origin xyz=\"0 NaN 0\"/>\n{LIMIT}"));
    error_at(&text, Code::NonFinite, 7, 16);
    let text = revolute("<limit lower=\"-inf\" upper=\"1\"/>");
    error_at(&text, Code::NonFinite, 7, 15);
    let text = revolute(&format!("<axis xyz=\"1e999 0 0\"/>\n{LIMIT}"));
    let d = error_at(&text, Code::NonFinite, 7, 12);
    assert!(d.message.contains("too large"), "{d}");
    let text = revolute(&format!(
        "{LIMIT}\n<mimic joint=\"k\" multiplier=\"infinity\"/>"
    ));
    error_at(&text, Code::NonFinite, 8, 30);
}

#[test]
fn vectors_need_three_components() {
    let text = revolute(&format!("<axis xyz=\"0 1\"/>\n{LIMIT}"));
    let d = error_at(&text, Code::WrongCount, 7, 12);
    assert!(d.message.contains("2 numbers; it needs 3"), "{d}");
    let text = revolute(&format!("<origin xyz=\"\"/>\n{LIMIT}"));
    error_at(&text, Code::WrongCount, 7, 9);
    let text = revolute("<limit lower=\"-1 0\" upper=\"1\"/>");
    let d = error_at(&text, Code::WrongCount, 7, 15);
    assert!(d.message.contains("it needs one number"), "{d}");
}

#[test]
fn numbers_accept_xml_whitespace_and_scientific_notation() {
    let text = revolute(&format!(
        "<origin xyz=\" 1E-3\t2.5e+1\n  -3 \" rpy=\"3.1416 2.7629E-18 -4.9305E-36\"/>\n{LIMIT}"
    ));
    let (robot, _) = parsed(&text);
    assert_eq!(
        robot.joints[0].origin.translation,
        Vector3::new(1e-3, 25.0, -3.0)
    );
}

#[test]
fn defaults_follow_the_urdf_specification() {
    // No origin, no axis: identity and x.
    let (robot, _) = parsed(&revolute(LIMIT));
    let j = &robot.joints[0];
    assert_eq!(j.origin, Frame::identity());
    assert_eq!(j.axis, Vector3::x());
    // Origin with only rpy; limit without lower and upper on a continuous joint.
    let text = robot_with(
        "<joint name=\"j\" type=\"continuous\"><origin rpy=\"0 0 0\"/><parent link=\"a\"/><child link=\"b\"/><limit effort=\"3\" velocity=\"2\"/></joint>",
    );
    let (robot, warnings) = parsed(&text);
    assert!(warnings.is_empty(), "{warnings:?}");
    let j = &robot.joints[0];
    assert_eq!(j.origin.translation, Vector3::zeros());
    assert_eq!(
        j.limits,
        Limits {
            lower: None,
            upper: None,
            velocity: Some(2.0),
            effort: Some(3.0)
        }
    );
    // Lower and upper given on a continuous joint are ignored.
    let text = robot_with(
        "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><limit lower=\"-1\" upper=\"1\"/></joint>",
    );
    assert_eq!(parsed(&text).0.joints[0].limits, Limits::default());
    // A revolute limit without lower/upper defaults to 0 (with a warning); effort and
    // velocity may be absent.
    let (robot, warnings) = parsed(&revolute("<limit effort=\"1\"/>"));
    assert_eq!(robot.joints[0].limits.lower, Some(0.0));
    assert_eq!(robot.joints[0].limits.upper, Some(0.0));
    assert_eq!(robot.joints[0].limits.velocity, None);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(warnings[0].code, Code::MissingLimits);
    assert_eq!(warnings[0].span.line, 7);
    let (robot, warnings) = parsed(&revolute("<limit upper=\"2\"/>"));
    assert!(warnings.is_empty());
    assert_eq!(robot.joints[0].limits.lower, Some(0.0));
}

#[test]
fn urdf_1_2_limits_default_to_unbounded() {
    let text = revolute("<limit effort=\"1\" velocity=\"1\"/>")
        .replace("<robot name=\"r\">", "<robot name=\"r\" version=\"1.2\">");
    let (robot, warnings) = parsed(&text);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(robot.joints[0].limits.lower, None);
    assert_eq!(robot.joints[0].limits.upper, None);
}

#[test]
fn revolute_and_prismatic_joints_need_limits() {
    let d = error_at(&revolute(""), Code::MissingLimits, 4, 1);
    assert!(
        d.hint.as_deref().unwrap_or("").contains("<limit lower="),
        "{d}"
    );
    assert!(
        d.hint.as_deref().unwrap_or("").contains("continuous"),
        "{d}"
    );
    let text = revolute("").replace("revolute", "prismatic");
    error_at(&text, Code::MissingLimits, 4, 1);
}

#[test]
fn mimic_needs_a_joint_and_defaults_its_gain() {
    let text = revolute(&format!("{LIMIT}\n<mimic multiplier=\"2\"/>"));
    error_at(&text, Code::MissingAttribute, 8, 1);
    let text = revolute(&format!(
        "{LIMIT}\n<mimic joint=\"k\" multiplier=\"-2\" offset=\"0.5\"/>"
    ));
    let (robot, _) = parsed(&text);
    let mimic = robot.joints[0].mimic.as_ref().expect("mimic");
    assert_eq!((mimic.multiplier, mimic.offset), (-2.0, 0.5));
    // Planar and floating joints cannot follow another joint.
    let text = robot_with(
        "<joint name=\"p\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/>\n<mimic joint=\"q\"/></joint>",
    );
    error_at(&text, Code::BadValue, 5, 1);
}

#[test]
fn fixed_joints_accept_zero_axes_and_ignore_limits() {
    let text = robot_with(
        "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 0\"/><limit lower=\"1\" upper=\"-1\"/></joint>",
    );
    let loaded = load_str("t.urdf", &text);
    assert!(loaded.diagnostics.is_empty(), "{:?}", loaded.diagnostics);
    assert_eq!(loaded.model.expect("valid").dof(), 0);
    // Their numbers are still read strictly.
    let text = robot_with(
        "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0\"/></joint>",
    );
    error_at(&text, Code::WrongCount, 4, 76);
}

#[test]
fn ros_extras_are_ignored() {
    let text = r#"<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:gz="http://gazebosim.org">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="world"/>
  <link name="a">
<visual><geometry><mesh filename="package://nowhere/meshes/a.dae"/></geometry></visual>
<collision><geometry><mesh filename="package://nowhere/meshes/a.stl" scale="0.001 0.001 0.001"/></geometry></collision>
<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="a"/></joint>
  <link name="b"/>
  <joint name="j" type="revolute" gz:extra="1">
<parent link="a"/><child link="b"/>
<axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/>
<safety_controller k_position="100" k_velocity="40" soft_lower_limit="-1" soft_upper_limit="1"/>
<dynamics damping="0.1" friction="0" D="1" K="7000"/>
<calibration rising="0.0"/>
<something_else/>
  </joint>
  <gazebo reference="a"><material>Gazebo/Blue</material></gazebo>
  <transmission name="t"><type>transmission_interface/SimpleTransmission</type></transmission>
  <gz:plugin name="p"/>
</robot>
"#;
    let loaded = load_str("t.urdf", text);
    assert!(loaded.diagnostics.is_empty(), "{}", loaded.render(false));
    let model = loaded.model.expect("valid");
    assert_eq!(model.root().name, "world");
    assert_eq!(model.dof(), 1);
}

#[test]
fn a_default_namespace_on_robot_is_accepted() {
    let text = "<robot name=\"r\" xmlns=\"http://www.ros.org\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>";
    let loaded = load_str("t.urdf", text);
    assert!(loaded.diagnostics.is_empty(), "{:?}", loaded.diagnostics);
    assert_eq!(loaded.model.expect("valid").dof(), 1);
}

#[test]
fn xacro_files_are_reported_once() {
    let text = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:include filename=\"x.xacro\"/>\n  <xacro:arm prefix=\"\"/>\n</robot>\n";
    let d = error_at(text, Code::Syntax, 2, 3);
    assert!(d.message.contains("<xacro:include>"), "{d}");
    assert_eq!(d.hint.as_deref(), Some(XACRO_HINT));
    // Without the namespace declaration the XML itself is malformed; same advice.
    let text = "<robot name=\"r\">\n  <xacro:property name=\"pi\" value=\"3.14\"/>\n</robot>\n";
    let d = error_at(text, Code::Syntax, 2, 3);
    assert_eq!(d.hint.as_deref(), Some(XACRO_HINT));
}

#[test]
fn misspellings_of_read_elements_and_attributes_warn() {
    let text = revolute(&format!(
        "<orgin xyz=\"1 0 0\"/>\n<axis xzy=\"0 0 1\"/>\n{LIMIT}"
    ));
    let (_, warnings) = parsed(&text);
    let found: Vec<(Code, u32, u32)> = warnings
        .iter()
        .map(|w| (w.code, w.span.line, w.span.column))
        .collect();
    assert_eq!(
        found,
        [(Code::UnknownKey, 7, 1), (Code::UnknownKey, 8, 7)],
        "{warnings:?}"
    );
    assert_eq!(warnings[0].hint.as_deref(), Some("did you mean <origin>?"));
    assert_eq!(warnings[1].hint.as_deref(), Some("did you mean `xyz`?"));
}

#[test]
fn quaternions_need_urdf_1_1() {
    let joint = "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><origin quat_xyzw=\"0 0 0.7071067811865476 0.7071067811865476\"/></joint>";
    let (robot, warnings) = parsed(&robot_with(joint));
    assert_eq!(warnings.len(), 1);
    assert_eq!(robot.joints[0].origin.rotation, Matrix3::identity());
    let text = robot_with(joint).replace("name=\"r\"", "name=\"r\" version=\"1.1\"");
    let (robot, warnings) = parsed(&text);
    assert!(warnings.is_empty(), "{warnings:?}");
    let r = robot.joints[0].origin.rotation;
    assert!(
        (r[(1, 0)] - 1.0).abs() < 1e-15 && r[(0, 0)].abs() < 1e-15,
        "{r}"
    );
}

#[test]
fn validation_errors_point_at_the_file() {
    // Unknown child link: at the `link` value of <child>.
    let text = robot_with(
        "<joint name=\"j\" type=\"fixed\">\n  <parent link=\"a\"/>\n  <child link=\"c\"/>\n</joint>",
    );
    let loaded = load_str("t.urdf", &text);
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::UnknownLink);
    assert_eq!((d.span.line, d.span.column), (6, 16));
    // Zero axis on a moving joint: at the axis value.
    let loaded = load_str(
        "t.urdf",
        &revolute(&format!("<axis xyz=\"0 0 0\"/>\n{LIMIT}")),
    );
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::ZeroAxis);
    assert_eq!((d.span.line, d.span.column), (7, 12));
    // Inverted limits: at <limit>.
    let loaded = load_str("t.urdf", &revolute("<limit lower=\"1\" upper=\"-1\"/>"));
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::LimitsInverted);
    assert_eq!((d.span.line, d.span.column), (7, 1));
    // Duplicate links: at the second link.
    let loaded = load_str(
        "t.urdf",
        "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"a\"/>\n</robot>",
    );
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::DuplicateLink);
    assert_eq!(d.span.line, 3);
    // Mimic of an unknown joint: at <mimic>.
    let loaded = load_str(
        "t.urdf",
        &revolute(&format!("{LIMIT}\n<mimic joint=\"nope\"/>")),
    );
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::UnknownJoint);
    assert_eq!(d.span.line, 8);
}

#[test]
fn planar_and_floating_joints_expand() {
    let text = "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>
      <joint name=\"p\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>
      <joint name=\"f\" type=\"floating\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>";
    let loaded = load_str("t.urdf", text);
    assert!(loaded.diagnostics.is_empty(), "{:?}", loaded.diagnostics);
    let model = loaded.model.expect("valid");
    assert_eq!(model.dof(), 9);
    assert_eq!(model.chain("a", "b").expect("chain").dof(), 3);
    assert_eq!(model.chain("b", "c").expect("chain").dof(), 6);
}

#[test]
fn a_byte_order_mark_keeps_columns() {
    let text = "\u{feff}<robot name=\"r\"><link name=\"a\"/><link name=\"a\"/></robot>";
    let loaded = load_str("t.urdf", text);
    let d = &loaded.diagnostics[0];
    assert_eq!(d.code, Code::DuplicateLink);
    assert_eq!(&text[d.span.range()], "<link name=\"a\"/>");
}

#[test]
fn from_urdf_rs_matches_parse() {
    let text = revolute(&format!(
        "<origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/>\n<axis xyz=\"0 1 0\"/>\n{LIMIT}"
    ));
    let urdf = urdf_rs::read_from_string(&text).expect("urdf-rs reads it");
    let ours = parsed(&text).0;
    let theirs = from_urdf_rs(&urdf);
    assert_eq!(ours.joints.len(), theirs.joints.len());
    let (a, b) = (&ours.joints[0], &theirs.joints[0]);
    assert_eq!((a.origin, a.axis, a.limits), (b.origin, b.axis, b.limits));
    assert_eq!(b.span, Span::NONE);
    // urdf-rs's "no <limit>" and URDF 1.2 infinities are "no limits".
    let mut urdf = urdf;
    urdf.joints[0].limit = urdf_rs::JointLimit::default();
    assert_eq!(from_urdf_rs(&urdf).joints[0].limits, Limits::default());
    urdf.joints[0].limit.lower = f64::NEG_INFINITY;
    urdf.joints[0].limit.upper = 2.0;
    let limits = from_urdf_rs(&urdf).joints[0].limits;
    assert_eq!((limits.lower, limits.upper), (None, Some(2.0)));
    // A spherical joint becomes three rotations.
    urdf.joints[0].joint_type = urdf_rs::JointType::Spherical;
    let model = crate::valid::validate(from_urdf_rs(&urdf))
        .model
        .expect("valid");
    assert_eq!(model.dof(), 3);
}

#[test]
fn hostile_inputs_do_not_panic() {
    let deep = "<a>".repeat(20_000);
    let closed = format!(
        "<robot name='r'><link name='a'>{}{}</link></robot>",
        "<b>".repeat(20_000),
        "</b>".repeat(20_000)
    );
    let inputs = [
        "",
        "<",
        "<robot",
        "<robot name='r'><joint name='j' type='fixed'><parent link='a'",
        "<robot name='&amp;'><link name='&#x41;'/><joint name='j' type='revolute'><origin xyz='1&#x20;2 &#9;3'/></joint></robot>",
        "<robot name='r'><link name='a'/><joint name='j' type='continuous'><parent link='a'/><child link='a'/><axis xyz='\u{e9}\u{e9} 1 2'/></joint></robot>",
        "<!DOCTYPE robot [<!ENTITY x '1 2 3'>]><robot name='r'><link name='a'/><link name='b'/><joint name='j' type='fixed'><parent link='a'/><child link='b'/><origin xyz='&x;'/></joint></robot>",
        &deep,
        &closed,
    ];
    for text in inputs {
        let _ = load_str("t.urdf", text);
    }
}
