//! Validation: one pass over the IR, whatever front-end produced it.
//!
//! [`validate`] checks names, references, tree structure, axes, limits, mimics, cameras and the
//! default chain, normalises joint axes, and builds the [`Model`] when there is no error.
//!
//! # Example
//!
//! ```
//! use kinc::ir::{Joint, JointKind, Link, Robot};
//! let mut robot = Robot::new("bad");
//! robot.links.push(Link::new("base"));
//! robot.joints.push(Joint::new("j1", JointKind::Fixed, "base", "missing"));
//! let v = kinc::valid::validate(robot);
//! assert!(v.model.is_none());
//! assert_eq!(v.diagnostics[0].code, kinc::diag::Code::UnknownLink);
//! ```

use crate::diag::{Code, Diagnostic, Span, did_you_mean};
use crate::ir::{JointKind, Robot};
use crate::model::Model;
use crate::tolerance;
use std::collections::HashMap;

/// The outcome of validation.
#[derive(Debug)]
pub struct Validated {
    /// The checked model, when there were no errors.
    pub model: Option<Model>,
    /// Errors and warnings, in the order found.
    pub diagnostics: Vec<Diagnostic>,
}

/// Validates a robot description and builds its model.
pub fn validate(mut robot: Robot) -> Validated {
    let mut out = Vec::new();
    check_names(&robot, &mut out);
    check_references(&robot, &mut out);
    check_structure(&robot, &mut out);
    check_joints(&mut robot, &mut out);
    check_mimics(&robot, &mut out);
    check_attachments(&robot, &mut out);
    let model = if crate::diag::has_errors(&out) {
        None
    } else {
        Model::build(robot)
    };
    if let Some(model) = &model {
        check_default_chain(model, &mut out);
    }
    let model = model.filter(|_| !crate::diag::has_errors(&out));
    Validated {
        model,
        diagnostics: out,
    }
}

fn check_names(robot: &Robot, out: &mut Vec<Diagnostic>) {
    if robot.links.is_empty() {
        out.push(
            Diagnostic::error(
                Code::NoLinks,
                format!("robot `{}` has no links", robot.name),
                robot.span,
            )
            .with_hint("a robot needs at least one link"),
        );
    }
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for link in &robot.links {
        if let Some(first) = seen.insert(&link.name, link.span) {
            out.push(
                Diagnostic::error(
                    Code::DuplicateLink,
                    format!("link `{}` is defined twice{}", link.name, first_at(first)),
                    link.span,
                )
                .with_hint("rename one of the links"),
            );
        }
    }
    let mut joints: HashMap<&str, Span> = HashMap::new();
    for joint in &robot.joints {
        if let Some(first) = joints.insert(&joint.name, joint.span) {
            out.push(
                Diagnostic::error(
                    Code::DuplicateJoint,
                    format!("joint `{}` is defined twice{}", joint.name, first_at(first)),
                    joint.span,
                )
                .with_hint("rename one of the joints"),
            );
        }
    }
    let attached = robot
        .frames
        .iter()
        .map(|f| (&f.name, f.span, "frame"))
        .chain(robot.cameras.iter().map(|c| (&c.name, c.span, "camera")));
    for (name, span, what) in attached {
        if let Some(first) = seen.insert(name, span) {
            out.push(
                Diagnostic::error(
                    Code::DuplicateName,
                    format!(
                        "{what} `{name}` reuses a name already taken{}",
                        first_at(first)
                    ),
                    span,
                )
                .with_hint("links, frames and cameras share one namespace; pick another name"),
            );
        }
    }
}

/// At most [`LISTED`] names joined by `separator`, then how many more there are: messages
/// about huge robots stay readable.
fn listed(names: &[&str], separator: &str) -> String {
    let mut text = names[..names.len().min(LISTED)].join(separator);
    if names.len() > LISTED {
        text.push_str(&format!("{separator}... ({} more)", names.len() - LISTED));
    }
    text
}

/// How many names a message lists.
const LISTED: usize = 12;

fn first_at(span: Span) -> String {
    if span.is_known() {
        format!(" (first at line {}, column {})", span.line, span.column)
    } else {
        String::new()
    }
}

/// How many unknown references get a did-you-mean search: each search reads every link
/// name, so a file with thousands of bad references would take quadratic time.
const SUGGESTED_REFERENCES: usize = 32;

fn unknown_link(
    name: &str,
    span: Span,
    role: &str,
    robot: &Robot,
    suggested: &mut usize,
) -> Diagnostic {
    let d = Diagnostic::error(
        Code::UnknownLink,
        format!("{role} refers to link `{name}`, which does not exist"),
        span,
    );
    *suggested += 1;
    let suggestion = (*suggested <= SUGGESTED_REFERENCES)
        .then(|| did_you_mean(name, robot.links.iter().map(|l| l.name.as_str())))
        .flatten();
    match suggestion {
        Some(s) => d.with_hint(format!("did you mean `{s}`?")),
        None => d.with_hint(format!("add a link named `{name}`, or fix the name")),
    }
}

fn check_references(robot: &Robot, out: &mut Vec<Diagnostic>) {
    let mut suggested = 0;
    let links: std::collections::HashSet<&str> =
        robot.links.iter().map(|l| l.name.as_str()).collect();
    for joint in &robot.joints {
        if !links.contains(joint.parent.as_str()) {
            let role = format!("joint `{}`'s parent", joint.name);
            out.push(unknown_link(
                &joint.parent,
                joint.spans.parent,
                &role,
                robot,
                &mut suggested,
            ));
        }
        if !links.contains(joint.child.as_str()) {
            let role = format!("joint `{}`'s child", joint.name);
            out.push(unknown_link(
                &joint.child,
                joint.spans.child,
                &role,
                robot,
                &mut suggested,
            ));
        }
        if joint.parent == joint.child {
            out.push(
                Diagnostic::error(
                    Code::SelfLoop,
                    format!(
                        "joint `{}` connects link `{}` to itself",
                        joint.name, joint.parent
                    ),
                    joint.spans.child,
                )
                .with_hint("a joint's child must be a different link from its parent"),
            );
        }
    }
}

fn check_structure(robot: &Robot, out: &mut Vec<Diagnostic>) {
    // A name refers to its first link; a later link of the same name is reported by
    // `check_names` and left out here, so that it is not counted again as a root.
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, link) in robot.links.iter().enumerate() {
        index.entry(link.name.as_str()).or_insert(i);
    }
    let duplicate = |l: usize| index.get(robot.links[l].name.as_str()) != Some(&l);
    let mut parent: Vec<Option<usize>> = vec![None; robot.links.len()];
    // Children of joints whose parent link does not exist: `check_references` reports the
    // joint, and the child is not reported again as a second root.
    let mut orphaned = vec![false; robot.links.len()];
    for (j, joint) in robot.joints.iter().enumerate() {
        let Some(&c) = index.get(joint.child.as_str()) else {
            continue;
        };
        let Some(&p) = index.get(joint.parent.as_str()) else {
            orphaned[c] = true;
            continue;
        };
        if p == c {
            continue;
        }
        match parent[c] {
            Some(first) => out.push(
                Diagnostic::error(
                    Code::TwoParents,
                    format!(
                        "link `{}` is the child of both `{}` and `{}`",
                        joint.child, robot.joints[first].name, joint.name
                    ),
                    joint.spans.child,
                )
                .with_hint("a link has one parent joint; closed loops are not supported"),
            ),
            None => parent[c] = Some(j),
        }
    }
    let parent_link =
        |l: usize| parent[l].and_then(|j| index.get(robot.joints[j].parent.as_str()).copied());
    // Links that never reach a parentless link lie on a cycle (or hang below one). Each link
    // is walked once: a walk stops at a link an earlier walk finished, and a walk that meets
    // its own path has found a cycle (each cycle is found by exactly one walk).
    let mut state = vec![Walk::Unseen; robot.links.len()];
    let mut path = Vec::new();
    for start in 0..robot.links.len() {
        path.clear();
        let mut l = start;
        let entry = loop {
            match state[l] {
                Walk::Done => break None,
                Walk::OnPath => break Some(l),
                Walk::Unseen => {}
            }
            state[l] = Walk::OnPath;
            path.push(l);
            match parent_link(l) {
                Some(p) => l = p,
                None => break None,
            }
        };
        for &m in &path {
            state[m] = Walk::Done;
        }
        let Some(entry) = entry else { continue };
        let first = path.iter().position(|&m| m == entry).unwrap_or(0);
        let cycle = &path[first..];
        // Reported at the cycle's joint that comes first in the file.
        let at = (0..cycle.len())
            .min_by_key(|&i| parent[cycle[i]])
            .unwrap_or(0);
        let names: Vec<&str> = cycle[at..]
            .iter()
            .chain(&cycle[..at])
            .rev()
            .map(|&c| robot.links[c].name.as_str())
            .collect();
        let joint = parent[cycle[at]].map(|j| &robot.joints[j]);
        out.push(
            Diagnostic::error(
                Code::Cycle,
                format!(
                    "the joints form a cycle: {} -> {}",
                    listed(&names, " -> "),
                    names[0]
                ),
                joint.map_or(Span::NONE, |j| j.span),
            )
            .with_hint("a robot is a tree; remove one joint of the cycle"),
        );
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent[l].is_none() && !orphaned[l] && !duplicate(l))
        .collect();
    if roots.len() > 1 {
        let names: Vec<&str> = roots
            .iter()
            .map(|&r| robot.links[r].name.as_str())
            .collect();
        let second = &robot.links[roots[1]];
        out.push(
            Diagnostic::error(
                Code::MultipleRoots,
                format!(
                    "the robot has {} root links ({}); link `{}` is not connected to `{}`",
                    roots.len(),
                    listed(&names, ", "),
                    second.name,
                    names[0]
                ),
                second.span,
            )
            .with_hint(format!(
                "add a joint with child `{}`, or remove the link",
                second.name
            )),
        );
    }
}

/// How far the cycle search has walked a link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Walk {
    /// Not yet walked.
    Unseen,
    /// On the path of the walk under way.
    OnPath,
    /// Walked: it reaches a root, or a cycle already reported.
    Done,
}

fn check_joints(robot: &mut Robot, out: &mut Vec<Diagnostic>) {
    for joint in &mut robot.joints {
        let numbers = joint
            .origin
            .rotation
            .iter()
            .chain(joint.origin.translation.iter())
            .chain(joint.axis.iter());
        let limits = [
            joint.limits.lower,
            joint.limits.upper,
            joint.limits.velocity,
            joint.limits.effort,
        ];
        if numbers
            .copied()
            .chain(limits.iter().flatten().copied())
            .any(|x| !x.is_finite())
        {
            out.push(
                Diagnostic::error(
                    Code::NonFinite,
                    format!("joint `{}` has a NaN or infinite value", joint.name),
                    joint.span,
                )
                .with_hint("write finite numbers in its origin, axis and limits"),
            );
            continue;
        }
        if joint.kind.is_moving() {
            // When the squares overflow (`1e200 1e200 0`), scaled by the largest component
            // first: the direction is still well defined.
            let plain = joint.axis.norm();
            let scale = if plain.is_finite() {
                1.0
            } else {
                joint.axis.amax()
            };
            let direction = joint.axis / scale;
            let norm = scale * direction.norm();
            if norm < tolerance::ZERO_LENGTH {
                out.push(
                    Diagnostic::error(
                        Code::ZeroAxis,
                        format!(
                            "{} joint `{}` has a zero axis",
                            joint.kind.as_str(),
                            joint.name
                        ),
                        joint.spans.axis,
                    )
                    .with_hint(
                        "give the direction of motion as a non-zero vector: `<axis xyz=\"0 0 1\"/>` in URDF, `axis: [0, 0, 1]` in YAML",
                    ),
                );
            } else {
                if (norm - 1.0).abs() > tolerance::UNIT_AXIS {
                    out.push(
                        Diagnostic::warning(
                            Code::AxisNotUnit,
                            format!(
                                "joint `{}` has an axis of length {}; it is normalised",
                                joint.name,
                                shown_length(norm)
                            ),
                            joint.spans.axis,
                        )
                        .with_hint("write a unit vector to silence this warning"),
                    );
                }
                joint.axis = direction / direction.norm();
            }
        }
        check_limits(joint, out);
    }
}

/// A length as a person reads it: fixed-point when moderate, scientific when not.
fn shown_length(length: f64) -> String {
    if (1e-3..1e6).contains(&length) {
        format!("{length:.6}")
    } else {
        format!("{length:e}")
    }
}

fn check_limits(joint: &crate::ir::Joint, out: &mut Vec<Diagnostic>) {
    let l = &joint.limits;
    let span = joint.spans.limits;
    if let (Some(lo), Some(hi)) = (l.lower, l.upper)
        && lo > hi
        && joint.kind != JointKind::Continuous
    {
        let unit = if joint.kind == JointKind::Prismatic {
            "m"
        } else {
            "rad"
        };
        out.push(
            Diagnostic::error(
                Code::LimitsInverted,
                format!(
                    "joint `{}` has lower limit {lo} {unit} above upper limit {hi} {unit}",
                    joint.name
                ),
                span,
            )
            .with_hint("swap lower and upper"),
        );
    }
    for (what, value) in [("velocity", l.velocity), ("effort", l.effort)] {
        if value.is_some_and(|v| v < 0.0) {
            out.push(
                Diagnostic::error(
                    Code::BadValue,
                    format!("joint `{}` has a negative {what} limit", joint.name),
                    span,
                )
                .with_hint(format!("{what} limits are magnitudes; write a value >= 0")),
            );
        }
    }
}

fn check_mimics(robot: &Robot, out: &mut Vec<Diagnostic>) {
    let index: HashMap<&str, usize> = robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    let mut followers = Vec::new();
    let mut suggested = 0;
    for (start, joint) in robot.joints.iter().enumerate() {
        let Some(mimic) = &joint.mimic else { continue };
        let span = joint.spans.mimic;
        if !(mimic.multiplier.is_finite() && mimic.offset.is_finite()) {
            out.push(
                Diagnostic::error(
                    Code::NonFinite,
                    format!(
                        "joint `{}` has a NaN or infinite mimic multiplier or offset",
                        joint.name
                    ),
                    span,
                )
                .with_hint("write a finite multiplier and offset"),
            );
        }
        if joint.kind == JointKind::Fixed {
            out.push(
                Diagnostic::error(
                    Code::BadValue,
                    format!("fixed joint `{}` cannot mimic another joint", joint.name),
                    span,
                )
                .with_hint("remove the mimic, or give the joint a moving type"),
            );
            continue;
        }
        let Some(&leader) = index.get(mimic.joint.as_str()) else {
            let d = Diagnostic::error(
                Code::UnknownJoint,
                format!(
                    "joint `{}` mimics joint `{}`, which does not exist",
                    joint.name, mimic.joint
                ),
                span,
            );
            suggested += 1;
            let hint = (suggested <= SUGGESTED_REFERENCES)
                .then(|| did_you_mean(&mimic.joint, robot.joints.iter().map(|j| j.name.as_str())))
                .flatten()
                .map_or_else(
                    || "name an existing joint".to_string(),
                    |s| format!("did you mean `{s}`?"),
                );
            out.push(d.with_hint(hint));
            continue;
        };
        if robot.joints[leader].kind == JointKind::Fixed {
            out.push(
                Diagnostic::error(
                    Code::MimicFixed,
                    format!(
                        "joint `{}` mimics fixed joint `{}`",
                        joint.name, mimic.joint
                    ),
                    span,
                )
                .with_hint("a mimic joint must follow a moving joint"),
            );
            continue;
        }
        followers.push(start);
    }
    check_mimic_cycles(robot, &index, &followers, out);
}

/// Reports each cycle of mimic references once, at its first joint in file order. `followers`
/// are the mimic joints whose own mimic is otherwise sound. Each joint is walked once.
fn check_mimic_cycles(
    robot: &Robot,
    index: &HashMap<&str, usize>,
    followers: &[usize],
    out: &mut Vec<Diagnostic>,
) {
    let leader = |j: usize| {
        let mimic = robot.joints[j].mimic.as_ref()?;
        index.get(mimic.joint.as_str()).copied()
    };
    let mut sound = vec![false; robot.joints.len()];
    for &j in followers {
        sound[j] = true;
    }
    let mut state = vec![Walk::Unseen; robot.joints.len()];
    let mut path = Vec::new();
    for &start in followers {
        path.clear();
        let mut j = start;
        let entry = loop {
            match state[j] {
                Walk::Done => break None,
                Walk::OnPath => break Some(j),
                Walk::Unseen => {}
            }
            state[j] = Walk::OnPath;
            path.push(j);
            match leader(j) {
                Some(next) => j = next,
                None => break None,
            }
        };
        for &m in &path {
            state[m] = Walk::Done;
        }
        let Some(entry) = entry else { continue };
        let cycle = &path[path.iter().position(|&m| m == entry).unwrap_or(0)..];
        let Some(first) = (0..cycle.len()).min_by_key(|&i| cycle[i]) else {
            continue;
        };
        let first_joint = cycle[first];
        if !sound[first_joint] {
            continue;
        }
        let names: Vec<&str> = cycle[first..]
            .iter()
            .chain(&cycle[..first])
            .map(|&j| robot.joints[j].name.as_str())
            .collect();
        out.push(
            Diagnostic::error(
                Code::MimicCycle,
                format!(
                    "mimic joints follow each other in a cycle: {} -> {}",
                    listed(&names, " -> "),
                    names[0]
                ),
                robot.joints[first_joint].spans.mimic,
            )
            .with_hint("one joint of the cycle must be independent; remove its mimic"),
        );
    }
}

fn check_attachments(robot: &Robot, out: &mut Vec<Diagnostic>) {
    let mut suggested = 0;
    let links: std::collections::HashSet<&str> =
        robot.links.iter().map(|l| l.name.as_str()).collect();
    for frame in &robot.frames {
        if !links.contains(frame.link.as_str()) {
            out.push(unknown_link(
                &frame.link,
                frame.span,
                &format!("frame `{}`", frame.name),
                robot,
                &mut suggested,
            ));
        }
        if frame
            .origin
            .rotation
            .iter()
            .chain(frame.origin.translation.iter())
            .any(|x| !x.is_finite())
        {
            out.push(
                Diagnostic::error(
                    Code::NonFinite,
                    format!("frame `{}` has a NaN or infinite value", frame.name),
                    frame.span,
                )
                .with_hint("write finite numbers in its origin"),
            );
        }
    }
    for camera in &robot.cameras {
        if !links.contains(camera.link.as_str()) {
            out.push(unknown_link(
                &camera.link,
                camera.span,
                &format!("camera `{}`", camera.name),
                robot,
                &mut suggested,
            ));
        }
        for (what, value) in [
            ("focal length", camera.focal_length),
            ("image width", camera.width),
            ("image height", camera.height),
        ] {
            if !(value.is_finite() && value > 0.0) {
                out.push(
                    Diagnostic::error(
                        Code::BadCamera,
                        format!("camera `{}` has {what} {value}", camera.name),
                        camera.span,
                    )
                    .with_hint(format!("the {what} must be a positive number of pixels")),
                );
            }
        }
    }
}

fn check_default_chain(model: &Model, out: &mut Vec<Diagnostic>) {
    let Some(spec) = &model.robot().default_chain else {
        return;
    };
    let result = model.chain(&spec.base, &spec.tip);
    if let Err(crate::chain::ChainError::UnknownFrame { name, suggestion }) = &result {
        let end = if *name == spec.base { "base" } else { "tip" };
        let hint = suggestion.as_ref().map_or_else(
            || "name a link, frame or camera of this robot".to_string(),
            |s| format!("did you mean `{s}`?"),
        );
        out.push(
            Diagnostic::error(
                Code::UnknownFrame,
                format!(
                    "the default chain's {end} `{name}` is not a link, frame or camera of this robot"
                ),
                spec.span,
            )
            .with_hint(hint),
        );
    } else if let Err(e) = result {
        out.push(
            Diagnostic::error(
                Code::BadChain,
                format!("the default chain is invalid: {e}"),
                spec.span,
            )
            .with_hint("give `base` and `tip` two different links or frames of this robot"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::{ChainSpec, Joint, Link};

    fn codes(robot: Robot) -> Vec<Code> {
        validate(robot).diagnostics.iter().map(|d| d.code).collect()
    }

    fn two_links() -> Robot {
        let mut robot = Robot::new("r");
        robot.links.push(Link::new("a"));
        robot.links.push(Link::new("b"));
        robot
            .joints
            .push(Joint::new("j", JointKind::Continuous, "a", "b"));
        robot
    }

    #[test]
    fn a_duplicate_link_is_not_also_a_second_root() {
        let mut robot = two_links();
        robot.links.push(Link::new("b"));
        assert_eq!(codes(robot), [Code::DuplicateLink]);
    }

    #[test]
    fn the_child_of_an_unknown_parent_is_not_also_a_second_root() {
        let mut robot = two_links();
        robot.joints[0].parent = "nope".into();
        assert_eq!(codes(robot), [Code::UnknownLink]);
        // A link that no joint names is still a second root.
        let mut robot = two_links();
        robot.links.push(Link::new("c"));
        assert_eq!(codes(robot), [Code::MultipleRoots]);
    }

    #[test]
    fn default_chain_ends_must_exist() {
        let mut robot = two_links();
        robot.default_chain = Some(ChainSpec {
            base: "a".into(),
            tip: "bb".into(),
            span: Span::NONE,
        });
        let v = validate(robot);
        assert!(v.model.is_none());
        let d = &v.diagnostics[0];
        assert_eq!(d.code, Code::UnknownFrame);
        assert!(d.message.contains("tip `bb`"), "{d}");
        assert_eq!(d.hint.as_deref(), Some("did you mean `b`?"));
        let mut robot = two_links();
        robot.default_chain = Some(ChainSpec {
            base: "b".into(),
            tip: "b".into(),
            span: Span::NONE,
        });
        assert_eq!(codes(robot), [Code::BadChain]);
    }
}
