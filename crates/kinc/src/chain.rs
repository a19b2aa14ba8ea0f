//! Serial chains: the path between two frames of a robot, as a list of segments.
//!
//! A chain is what FK, the Jacobian and IK are computed for. It is a list of [`Segment`]s, each
//! `fixed_before · motion(q) · fixed_after`, and each ending at a named link or frame, so the
//! pose of every link along the chain is known. Joint variables are the chain's independent
//! [`Variable`]s: a mimic joint contributes through its leader.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
//! assert_eq!(names, ["shoulder", "elbow"]);
//! ```

use crate::geom::Frame;
use crate::ir::{JointId, JointKind};
use nalgebra::Vector3;

/// How a segment moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionKind {
    /// Rotation about the axis.
    Rotate,
    /// Translation along the axis.
    Translate,
}

/// The motion of one joint within a chain: by `scale · q[variable] + offset` about or along
/// `axis` (in the frame reached by `fixed_before`).
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// Name of the joint that moves.
    pub joint: String,
    /// Rotation or translation.
    pub kind: MotionKind,
    /// Unit axis.
    pub axis: Vector3<f64>,
    /// Index into [`Chain::variables`].
    pub variable: usize,
    /// Gain on the variable: the mimic multiplier, negated when the chain climbs the joint.
    pub scale: f64,
    /// Offset added: the mimic offset, negated when the chain climbs the joint.
    pub offset: f64,
}

impl Motion {
    /// The joint displacement (rad or m) for the chain's variables `q`.
    pub fn displacement(&self, q: &[f64]) -> f64 {
        self.scale * q[self.variable] + self.offset
    }

    /// The transform of the motion for the chain's variables `q`.
    pub fn transform(&self, q: &[f64]) -> Frame {
        let d = self.displacement(q);
        match self.kind {
            MotionKind::Rotate => Frame::rotation(crate::geom::rot_axis(&self.axis, d)),
            MotionKind::Translate => Frame::translation(self.axis * d),
        }
    }
}

/// One step along a chain, ending at a link or frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Constant transform before the motion.
    pub fixed_before: Frame,
    /// The joint motion, if the step crosses a moving joint.
    pub motion: Option<Motion>,
    /// Constant transform after the motion.
    pub fixed_after: Frame,
    /// The link or frame the segment ends at.
    pub link: String,
}

/// An independent joint variable of a chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// The joint it belongs to.
    pub joint: JointId,
    /// The joint's name.
    pub name: String,
    /// The joint's type.
    pub kind: JointKind,
    /// Lowest position, or `None` (continuous joints).
    pub lower: Option<f64>,
    /// Highest position, or `None` (continuous joints).
    pub upper: Option<f64>,
    /// Largest speed, when known.
    pub velocity: Option<f64>,
    /// Largest effort, when known.
    pub effort: Option<f64>,
}

impl Variable {
    /// Whether the variable is an angle.
    pub fn is_rotational(&self) -> bool {
        self.kind.is_rotational()
    }

    /// The range to sample from: the limits, or `[-π, π]` for an unbounded angle.
    pub fn sample_range(&self) -> (f64, f64) {
        use std::f64::consts::PI;
        (self.lower.unwrap_or(-PI), self.upper.unwrap_or(PI))
    }
}

/// A serial chain from `base` to `tip`.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// The link or frame the chain is expressed in.
    pub base: String,
    /// The link or frame at the end.
    pub tip: String,
    /// The steps from base to tip.
    pub segments: Vec<Segment>,
    /// The independent joint variables, in the order they are first met from the base.
    pub variables: Vec<Variable>,
}

impl Chain {
    pub(crate) fn new(base: &str, tip: &str) -> Chain {
        Chain {
            base: base.to_string(),
            tip: tip.to_string(),
            segments: Vec::new(),
            variables: Vec::new(),
        }
    }

    pub(crate) fn push(
        &mut self,
        fixed_before: Frame,
        motion: Option<Motion>,
        fixed_after: Frame,
        link: &str,
    ) {
        self.segments.push(Segment {
            fixed_before,
            motion,
            fixed_after,
            link: link.to_string(),
        });
    }

    /// Number of independent variables.
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// The moving joints along the chain, in order.
    pub fn motions(&self) -> impl Iterator<Item = &Motion> {
        self.segments.iter().filter_map(|s| s.motion.as_ref())
    }

    /// Whether some joint of the chain follows another (mimic) or one variable drives several
    /// joints.
    pub fn has_couplings(&self) -> bool {
        self.motions().count() != self.variables.len()
            || self
                .motions()
                .any(|m| m.scale.abs() != 1.0 || m.offset != 0.0)
    }

    /// Whether configurations `a` and `b` are the same within `tolerance`, revolute joints
    /// compared modulo 2π.
    ///
    /// ```
    /// # let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
    /// # let chain = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap().main_chain().unwrap();
    /// assert!(chain.same_configuration(&[0.5, 1.0], &[0.5 + std::f64::consts::TAU, 1.0], 1e-12));
    /// ```
    pub fn same_configuration(&self, a: &[f64], b: &[f64], tolerance: f64) -> bool {
        use std::f64::consts::{PI, TAU};
        a.len() == b.len()
            && self
                .variables
                .iter()
                .zip(a.iter().zip(b))
                .all(|(v, (x, y))| {
                    let d = if v.is_rotational() {
                        (x - y + PI).rem_euclid(TAU) - PI
                    } else {
                        x - y
                    };
                    d.abs() <= tolerance
                })
    }

    /// `"base:tip"`: how messages name the chain.
    pub fn label(&self) -> String {
        format!("{}:{}", self.base, self.tip)
    }
}

/// Why a chain could not be formed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ChainError {
    /// A name that is neither a link, a frame nor a camera.
    #[error("no link or frame named `{name}`{}", suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownFrame {
        /// The name asked for.
        name: String,
        /// The closest existing name.
        suggestion: Option<String>,
    },
    /// Base and tip are the same.
    #[error("the chain starts and ends at `{name}`")]
    SameEnds {
        /// The name given for both ends.
        name: String,
    },
    /// No default chain, and several root-to-leaf chains tie for the most joints.
    #[error("the robot has no default chain, and the chains to {} have equally many joints: name one by its base and tip", leaves.join(", "))]
    Ambiguous {
        /// The leaves at the end of the tied chains.
        leaves: Vec<String>,
    },
}
