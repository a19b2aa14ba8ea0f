//! The `ik-geo` 0.1 peer (feature `ik-geo`): IK by geometric subproblems.
//!
//! IK-Geo describes a robot as a product of exponentials: joint axes `h` and the vectors `p`
//! between points on consecutive axes, all in the base frame at q = 0, with the tool frame
//! parallel to the base there. These are read off the kinc chain at q = 0 (so the peer
//! solves the same robot, not the crate's own hard-coded UR5 and IRB 6640, whose numbers
//! differ), and the tool's rotation at q = 0 is taken off the target before solving. The
//! solver family is the one IK-Geo names for each arm: `three_parallel_two_intersecting`
//! for the UR5, `spherical_two_parallel` for the IRB 6640. It uses nalgebra 0.32 (its own
//! re-export): values cross as plain numbers.

use crate::Matrix4;
use ik_geo::nalgebra as na32;
use ik_geo::robot::{IKSolver, Robot};
use kinc::chain::{Chain, MotionKind};
use kinc::geom::Frame;

/// An IK-Geo solver for one robot, with the tool rotation at q = 0.
pub struct IkGeo {
    /// The solver.
    pub robot: Robot,
    /// The tool rotation at q = 0, transposed (taken off every target).
    pub tool_rotation_t: na32::Matrix3<f64>,
}

impl std::fmt::Debug for IkGeo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("IkGeo")
    }
}

/// A target as IK-Geo takes it: the rotation of the last joint frame and the tip position.
pub type Target = (na32::Matrix3<f64>, na32::Vector3<f64>);

/// The axes `h`, the vectors `p` and the tool rotation of a 6R kinc chain at q = 0.
///
/// # Panics
///
/// When the chain is not six revolute joints.
pub fn product_of_exponentials(
    chain: &Chain,
) -> (
    na32::Matrix3x6<f64>,
    na32::Matrix3x6<f64>,
    na32::Vector3<f64>,
    Frame,
) {
    let mut pose = Frame::identity();
    let mut axes = Vec::new();
    let mut points = Vec::new();
    for segment in &chain.segments {
        pose = pose.then(&segment.fixed_before);
        if let Some(motion) = &segment.motion {
            assert_eq!(
                motion.kind,
                MotionKind::Rotate,
                "ik-geo needs revolute joints"
            );
            axes.push(pose.rotation * motion.axis);
            points.push(pose.translation);
        }
        pose = pose.then(&segment.fixed_after);
    }
    assert_eq!(axes.len(), 6, "ik-geo needs six joints");
    let vector = |v: nalgebra::Vector3<f64>| na32::Vector3::new(v[0], v[1], v[2]);
    let h = na32::Matrix3x6::from_columns(&std::array::from_fn::<_, 6, _>(|i| vector(axes[i])));
    // p_01 .. p_56 here; p_6T is returned apart.
    let p = na32::Matrix3x6::from_columns(&std::array::from_fn::<_, 6, _>(|i| {
        vector(if i == 0 {
            points[0]
        } else {
            points[i] - points[i - 1]
        })
    }));
    (h, p, vector(pose.translation - points[5]), pose)
}

impl IkGeo {
    /// The solver for a robot label of [`crate::robots::IK_ROBOTS`], if this peer has it.
    pub fn for_robot(label: &str) -> Option<IkGeo> {
        let chain = crate::robots::chain(match label {
            "ur5" => "ur5.yaml",
            "irb6640" => "irb6640.yaml",
            _ => return None,
        });
        let (h, p6, p_6t, tool) = product_of_exponentials(&chain);
        let mut p = na32::SMatrix::<f64, 3, 7>::zeros();
        for i in 0..6 {
            p.set_column(i, &p6.column(i));
        }
        p.set_column(6, &p_6t);
        let robot = match label {
            "ur5" => ik_geo::robot::three_parallel_two_intersecting(h, p),
            _ => ik_geo::robot::spherical_two_parallel(h, p),
        };
        let r = &tool.rotation;
        let tool_rotation = na32::Matrix3::new(
            r[(0, 0)],
            r[(0, 1)],
            r[(0, 2)],
            r[(1, 0)],
            r[(1, 1)],
            r[(1, 2)],
            r[(2, 0)],
            r[(2, 1)],
            r[(2, 2)],
        );
        Some(IkGeo {
            robot,
            tool_rotation_t: tool_rotation.transpose(),
        })
    }

    /// A tip pose as IK-Geo's target (the tool rotation at q = 0 taken off).
    pub fn target(&self, m: &Matrix4) -> Target {
        let rotation = na32::Matrix3::new(
            m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
        );
        (
            rotation * self.tool_rotation_t,
            na32::Vector3::new(m[0][3], m[1][3], m[2][3]),
        )
    }

    /// The peer's FK (with the tool rotation put back), as a row-major matrix.
    pub fn fk_matrix(&self, q: &[f64; 6]) -> Matrix4 {
        let (r, t) = self.robot.fk(q);
        let r = r * self.tool_rotation_t.transpose();
        [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)], t[0]],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)], t[1]],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)], t[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// All IK solutions with IK-Geo's least-squares flags, as benchmarked.
    #[inline]
    pub fn ik_native(&self, target: &Target) -> Vec<(na32::Vector6<f64>, bool)> {
        self.robot.ik(target.0, target.1)
    }

    /// The exact solutions (least-squares approximations left out), as arrays.
    pub fn exact_solutions(&self, m: &Matrix4) -> Vec<[f64; 6]> {
        self.ik_native(&self.target(m))
            .into_iter()
            .filter(|(_, least_squares)| !least_squares)
            .map(|(q, _)| std::array::from_fn(|i| q[i]))
            .collect()
    }
}
