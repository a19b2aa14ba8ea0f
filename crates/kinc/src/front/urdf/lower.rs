//! Lowering: `urdf_rs` values (plus, when read from a file, their locations) to kinc's IR.

use super::read::JointLocation;
use crate::diag::Span;
use crate::front::expand;
use crate::geom::Frame;
use crate::ir::{Joint, JointKind, Limits, Link, Mimic, Robot};
use nalgebra::Vector3;

/// A robot held as `urdf_rs` values, with no locations.
pub(super) fn lower(urdf: &urdf_rs::Robot) -> Robot {
    let mut robot = Robot::new(urdf.name.clone());
    robot.links.reserve_exact(urdf.links.len());
    robot.joints.reserve_exact(urdf.joints.len());
    for link in &urdf.links {
        robot.links.push(Link {
            name: link.name.clone(),
            span: Span::NONE,
        });
    }
    for joint in &urdf.joints {
        lower_joint(joint, None, &mut robot);
    }
    robot
}

/// Adds a joint (several, for a planar or floating joint, with the links between them) to
/// `robot`, located when read from a file.
pub(super) fn lower_joint(
    urdf: &urdf_rs::Joint,
    location: Option<&JointLocation>,
    robot: &mut Robot,
) {
    use urdf_rs::JointType as T;
    let kind = match urdf.joint_type {
        T::Revolute => JointKind::Revolute,
        T::Continuous => JointKind::Continuous,
        T::Prismatic => JointKind::Prismatic,
        // Planar, floating and spherical joints are expanded below; the placeholder kind
        // keeps position limits off the joint the expansion copies.
        T::Fixed | T::Planar | T::Floating | T::Spherical => JointKind::Fixed,
    };
    let mut joint = Joint::new(
        urdf.name.clone(),
        kind,
        urdf.parent.link.clone(),
        urdf.child.link.clone(),
    );
    let xyz = urdf.origin.xyz.0;
    joint.origin = match location.and_then(|l| l.rotation.as_deref()) {
        Some(&rotation) => Frame::new(rotation, Vector3::from(xyz)),
        None => Frame::xyz_rpy(xyz, urdf.origin.rpy.0),
    };
    joint.axis = Vector3::from(urdf.axis.xyz.0);
    let has_limit = match location {
        Some(l) => l.limit.is_some(),
        None => urdf.limit != urdf_rs::JointLimit::default(),
    };
    if has_limit {
        joint.limits = lower_limits(urdf.joint_type.clone(), &urdf.limit);
    }
    if let Some(l) = location {
        joint.span = l.element;
        joint.spans.parent = l.parent;
        joint.spans.child = l.child;
        joint.spans.axis = l.axis.unwrap_or(l.element);
        joint.spans.limits = l.limit.unwrap_or(l.element);
        joint.spans.mimic = l.mimic.unwrap_or(l.element);
    }
    let expanded = match urdf.joint_type {
        T::Planar => Some(expand::expand_planar(&joint)),
        T::Floating => Some(expand::expand_floating(&joint)),
        T::Spherical => Some(expand::expand_spherical(&joint)),
        _ => None,
    };
    match expanded {
        Some((links, joints)) => {
            robot.links.extend(links);
            robot.joints.extend(joints);
        }
        None => {
            joint.mimic = urdf.mimic.as_ref().map(|m| Mimic {
                joint: m.joint.clone(),
                multiplier: m.multiplier.unwrap_or(1.0),
                offset: m.offset.unwrap_or(0.0),
            });
            robot.joints.push(joint);
        }
    }
}

/// The IR limits of a `<limit>` element; infinities mean "no limit". NaN is kept so that
/// validation reports it.
fn lower_limits(joint_type: urdf_rs::JointType, limit: &urdf_rs::JointLimit) -> Limits {
    use urdf_rs::JointType as T;
    let value = |v: f64| (!v.is_infinite()).then_some(v);
    let motion = Limits {
        lower: None,
        upper: None,
        velocity: value(limit.velocity),
        effort: value(limit.effort),
    };
    match joint_type {
        T::Revolute | T::Prismatic => Limits {
            lower: value(limit.lower),
            upper: value(limit.upper),
            ..motion
        },
        T::Fixed => Limits::default(),
        T::Continuous | T::Planar | T::Floating | T::Spherical => motion,
    }
}
