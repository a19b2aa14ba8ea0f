//! A chain's joint axes as lines in its zero pose, and the relations between them.
//!
//! In the zero pose every joint `j` is a line through `point` with unit `direction` in the
//! base frame; the chain's pose at `θ` is then the product of exponentials
//! `T(θ) = e^{ξ1 θ1} ⋯ e^{ξn θn} · T_tip(0)`. Closed-form IK classes are decided by which
//! lines intersect and which are parallel, within a tolerance, so a calibrated robot whose axes
//! are off by 1e-4 still falls into its ideal class; [`ZeroPose::make_parallel`] and
//! [`ZeroPose::make_intersect`] move the lines onto the assumed geometry.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let zero = kinc::ik::geometry::ZeroPose::of(&model.main_chain().unwrap()).unwrap();
//! assert!(zero.parallel(0, 1) < 1e-15);
//! ```

use crate::chain::{Chain, MotionKind};
use crate::geom::Frame;
use crate::tolerance;
use nalgebra::{Matrix3, Vector3};

/// One joint of the zero pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// Rotation or translation.
    pub kind: MotionKind,
    /// Unit direction in the base frame.
    pub direction: Vector3<f64>,
    /// A point on the axis (revolute) or the joint origin (prismatic), in the base frame.
    pub point: Vector3<f64>,
    /// `θ = sign · q`: `-1` where the chain climbs the joint.
    pub sign: f64,
}

/// The zero-pose form of a chain.
#[derive(Debug, Clone, PartialEq)]
pub struct ZeroPose {
    /// One line per chain variable, from the base.
    pub lines: Vec<Line>,
    /// The tip pose at `q = 0`.
    pub tip: Frame,
}

impl ZeroPose {
    /// The zero pose of `chain`. Fails (with the reason) when a variable drives several joints,
    /// or a joint follows its variable with a gain other than ±1 or an offset (mimic joints).
    pub fn of(chain: &Chain) -> Result<ZeroPose, String> {
        let motions: Vec<_> = chain.motions().collect();
        if motions.len() != chain.dof() {
            return Err("a joint variable drives several joints (mimic joints)".into());
        }
        if let Some(m) = motions
            .iter()
            .find(|m| m.scale.abs() != 1.0 || m.offset != 0.0)
        {
            return Err(format!(
                "joint `{}` is coupled to another joint with a gain or offset (mimic)",
                m.joint
            ));
        }
        let mut pose = Frame::identity();
        let mut lines = Vec::with_capacity(motions.len());
        for segment in &chain.segments {
            pose = pose.then(&segment.fixed_before);
            if let Some(m) = &segment.motion {
                lines.push(Line {
                    kind: m.kind,
                    direction: (pose.rotation * m.axis).normalize(),
                    point: pose.translation,
                    sign: m.scale,
                });
            }
            pose = pose.then(&segment.fixed_after);
        }
        Ok(ZeroPose { lines, tip: pose })
    }

    /// Number of joints.
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether the chain has no joints.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// A length scale of the chain: the sum of the distances between consecutive joint points
    /// and to the tip, used to make distance tolerances relative. It is at least
    /// [`MIN_REACH`](tolerance::MIN_REACH) (1 µm), so that a chain whose points all coincide
    /// still has a scale; any real arm, a 0.1 mm one included, is measured by its own size.
    pub fn reach(&self) -> f64 {
        let mut points: Vec<Vector3<f64>> = vec![Vector3::zeros()];
        points.extend(self.lines.iter().map(|l| l.point));
        points.push(self.tip.translation);
        points
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .sum::<f64>()
            .max(tolerance::MIN_REACH)
    }

    /// The angle (rad) between the directions of joints `a` and `b`, ignoring sense.
    pub fn parallel(&self, a: usize, b: usize) -> f64 {
        let (u, v) = (self.lines[a].direction, self.lines[b].direction);
        u.cross(&v).norm().atan2(u.dot(&v).abs())
    }

    /// The distance between the axis lines of joints `a` and `b` (for parallel lines, the
    /// distance between them).
    pub fn gap(&self, a: usize, b: usize) -> f64 {
        let (la, lb) = (&self.lines[a], &self.lines[b]);
        let n = la.direction.cross(&lb.direction);
        let d = lb.point - la.point;
        if n.norm() < tolerance::NUMERICALLY_PARALLEL {
            (d - la.direction * la.direction.dot(&d)).norm()
        } else {
            d.dot(&n).abs() / n.norm()
        }
    }

    /// The least-squares common point of the axes `joints` (at least two, not all parallel),
    /// and the largest distance from it to one of them.
    pub fn common_point(&self, joints: &[usize]) -> (Vector3<f64>, f64) {
        let mut a = Matrix3::zeros();
        let mut b = Vector3::zeros();
        for &j in joints {
            let l = &self.lines[j];
            let projector = Matrix3::identity() - l.direction * l.direction.transpose();
            a += projector;
            b += projector * l.point;
        }
        let point = a
            .try_inverse()
            .map_or(self.lines[joints[0]].point, |inv| inv * b);
        let worst = joints
            .iter()
            .map(|&j| {
                let l = &self.lines[j];
                let d = point - l.point;
                (d - l.direction * l.direction.dot(&d)).norm()
            })
            .fold(0.0, f64::max);
        (point, worst)
    }

    /// Whether the revolute axes `joints` meet in one point within `tolerance` (m); returns the
    /// point and the largest distance.
    pub fn intersect(&self, joints: &[usize], tolerance: f64) -> Option<(Vector3<f64>, f64)> {
        if joints
            .iter()
            .any(|&j| self.lines[j].kind != MotionKind::Rotate)
        {
            return None;
        }
        // At least two directions must differ (parallel axes only meet at infinity; two of
        // three may be collinear, as wrist axes 4 and 6 are in most zero poses).
        let distinct = joints.iter().any(|&a| {
            joints
                .iter()
                .any(|&b| self.parallel(a, b) > tolerance::PARALLEL)
        });
        if !distinct {
            return None;
        }
        let (point, worst) = self.common_point(joints);
        (worst <= tolerance).then_some((point, worst))
    }

    /// Whether the directions of `joints` are parallel within `tolerance` (rad); returns the
    /// largest angle.
    pub fn all_parallel(&self, joints: &[usize], tolerance: f64) -> Option<f64> {
        let worst = joints
            .iter()
            .map(|&j| self.parallel(joints[0], j))
            .fold(0.0, f64::max);
        (worst <= tolerance).then_some(worst)
    }

    /// Moves the axes `joints` to pass through `point` exactly (their directions unchanged).
    pub fn make_intersect(&mut self, joints: &[usize], point: Vector3<f64>) {
        for &j in joints {
            self.lines[j].point = point;
        }
    }

    /// Makes the directions of `joints` exactly parallel (to their sense-aligned mean); each
    /// axis keeps its point nearest the old line's first point.
    pub fn make_parallel(&mut self, joints: &[usize]) {
        let reference = self.lines[joints[0]].direction;
        let mut mean = Vector3::zeros();
        for &j in joints {
            let d = self.lines[j].direction;
            mean += if d.dot(&reference) < 0.0 { -d } else { d };
        }
        let mean = mean.normalize();
        for &j in joints {
            let d = self.lines[j].direction;
            self.lines[j].direction = if d.dot(&reference) < 0.0 { -mean } else { mean };
        }
    }

    /// The chain taken backwards: its base is this chain's tip frame (at the zero pose), its
    /// joints come in reverse order with negated variables, and its tip is this chain's base.
    /// IK of the reversed chain at `T⁻¹` gives this chain's joint values (reversed, negated).
    pub fn reversed(&self) -> ZeroPose {
        let inverse = self.tip.inverse();
        let lines = self
            .lines
            .iter()
            .rev()
            .map(|l| Line {
                kind: l.kind,
                direction: inverse.rotation * l.direction,
                point: inverse.apply(&l.point),
                sign: -l.sign,
            })
            .collect();
        ZeroPose {
            lines,
            tip: inverse,
        }
    }

    /// The pose at joint displacements `theta` (θ, not q), by the product of exponentials.
    pub fn forward(&self, theta: &[f64]) -> Frame {
        let mut pose = Frame::identity();
        for (line, &t) in self.lines.iter().zip(theta) {
            pose = pose.then(&line_motion(line, t));
        }
        pose.then(&self.tip)
    }
}

/// Whether joints with these motions and unit directions move in the plane normal to
/// `normal`: every revolute axis parallel to it and every prismatic axis across it, within
/// [`tolerance::PARALLEL`]. This is kinc's one planarity test: the planar IK classes use it,
/// and so do the planar tasks of the analyses (`kinc-analysis`).
///
/// ```
/// use kinc::chain::MotionKind::{Rotate, Translate};
/// use nalgebra::Vector3;
/// let axes = [(Rotate, Vector3::z()), (Translate, Vector3::x())];
/// assert!(kinc::ik::geometry::moves_in_plane(axes, &Vector3::z()));
/// assert!(!kinc::ik::geometry::moves_in_plane(axes, &Vector3::x()));
/// ```
pub fn moves_in_plane(
    axes: impl IntoIterator<Item = (MotionKind, Vector3<f64>)>,
    normal: &Vector3<f64>,
) -> bool {
    axes.into_iter().all(|(kind, direction)| match kind {
        MotionKind::Rotate => direction.cross(normal).norm() <= tolerance::PARALLEL,
        MotionKind::Translate => direction.dot(normal).abs() <= tolerance::PARALLEL,
    })
}

/// Every joint's motion and unit axis in the chain's base frame at `q = 0` (for any chain,
/// coupled joints included, unlike [`ZeroPose::of`]).
///
/// ```
/// # let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// # let chain = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap().main_chain().unwrap();
/// let axes = kinc::ik::geometry::zero_axes(&chain);
/// assert_eq!(axes[1].1, nalgebra::Vector3::z());
/// ```
pub fn zero_axes(chain: &Chain) -> Vec<(MotionKind, Vector3<f64>)> {
    let zeros = vec![0.0; chain.dof()];
    let mut pose = Frame::identity();
    let mut axes = Vec::new();
    for segment in &chain.segments {
        pose = pose.then(&segment.fixed_before);
        if let Some(motion) = &segment.motion {
            axes.push((motion.kind, pose.rotation * motion.axis));
            pose = pose.then(&motion.transform(&zeros));
        }
        pose = pose.then(&segment.fixed_after);
    }
    axes
}

/// The rigid motion of a joint line by `theta`, as a transform of the base frame.
pub fn line_motion(line: &Line, theta: f64) -> Frame {
    match line.kind {
        MotionKind::Rotate => {
            let r = crate::geom::rot_axis(&line.direction, theta);
            Frame::new(r, line.point - r * line.point)
        }
        MotionKind::Translate => Frame::translation(line.direction * theta),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::front::load_str;

    const ARM: &str = r#"
name: arm
links: [base, l1, l2, l3]
joints:
  - {name: j1, type: revolute, parent: base, child: l1, origin: {xyz: [0.1, 0, 0.2]}, axis: [0, 0, 1], limits: {lower: -3, upper: 3}}
  - {name: j2, type: revolute, parent: l1, child: l2, origin: {xyz: [0, 0.3, 0.4], rpy: [0.3, 0, 0]}, axis: [1, 0, 0], limits: {lower: -3, upper: 3}}
  - {name: j3, type: prismatic, parent: l2, child: l3, origin: {xyz: [0, 0, 0.5]}, axis: [0, 1, 0], limits: {lower: 0, upper: 1}}
frames:
  - {name: tip, link: l3, origin: {xyz: [0.1, 0.1, 0.1], rpy: [0.1, 0.2, 0.3]}}
"#;

    #[test]
    fn product_of_exponentials_equals_the_chain_both_ways() {
        let model = load_str("arm.yaml", ARM).model.expect("valid");
        for (base, tip) in [("base", "tip"), ("tip", "base")] {
            let chain = model.chain(base, tip).expect("chain");
            let zero = ZeroPose::of(&chain).expect("zero pose");
            let q = [0.3, -0.7, 0.2];
            let theta: Vec<f64> = zero.lines.iter().zip(q).map(|(l, q)| l.sign * q).collect();
            let expected = crate::eval::fk(&chain, &q);
            assert!(
                zero.forward(&theta).max_difference(&expected) < 1e-14,
                "{base}:{tip}"
            );
        }
        let chain = model.chain("base", "tip").expect("chain");
        let zero = ZeroPose::of(&chain).expect("zero pose");
        let reversed = zero.reversed();
        let theta = [0.3, -0.7, 0.2];
        let back: Vec<f64> = theta.iter().rev().map(|t| -t).collect();
        let product = zero.forward(&theta).then(&reversed.forward(&back));
        assert!(product.max_difference(&Frame::identity()) < 1e-14);
    }
}
