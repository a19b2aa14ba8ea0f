//! The `ik-geo` 0.1 peer (feature `ik-geo`): IK by geometric subproblems.
//!
//! IK-Geo describes a robot as a product of exponentials: joint axes `h` and the vectors `p`
//! between points on consecutive axes, all in the base frame at q = 0, with the tool frame
//! parallel to the base there. These are read off the kinc chain at q = 0 (so the peer
//! solves the same robot, not the crate's own hard-coded UR5 and IRB 6640, whose numbers
//! differ), and the tool's rotation at q = 0 is taken off the target before solving. The
//! solver family is the one IK-Geo names for each arm: `three_parallel_two_intersecting`
//! for the UR5, `spherical_two_parallel` for the IRB 6640, and the 1-D search
//! `two_intersecting` for the xArm 6 (taken backwards, [`Axes::reversed`]). It uses nalgebra 0.32 (its own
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
    /// Whether the solver holds the chain taken backwards (see [`Axes::reversed`]): targets
    /// are inverted and solutions reversed.
    pub reversed: bool,
}

impl std::fmt::Debug for IkGeo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("IkGeo")
    }
}

/// A target as IK-Geo takes it: the rotation of the last joint frame and the tip position.
pub type Target = (na32::Matrix3<f64>, na32::Vector3<f64>);

/// A 6R chain at q = 0 in product-of-exponentials form: each joint's axis and a point on it
/// (base frame), and the tip frame.
#[derive(Debug, Clone)]
pub struct Axes {
    /// Unit axis directions.
    pub h: [nalgebra::Vector3<f64>; 6],
    /// A point on each axis.
    pub points: [nalgebra::Vector3<f64>; 6],
    /// The tip frame at q = 0.
    pub tip: Frame,
}

impl Axes {
    /// The axes of a 6R kinc chain at q = 0, each through its joint frame's origin.
    ///
    /// # Panics
    ///
    /// When the chain is not six revolute joints.
    pub fn of(chain: &Chain) -> Axes {
        let mut pose = Frame::identity();
        let mut h = Vec::new();
        let mut points = Vec::new();
        for segment in &chain.segments {
            pose = pose.then(&segment.fixed_before);
            if let Some(motion) = &segment.motion {
                assert_eq!(
                    motion.kind,
                    MotionKind::Rotate,
                    "ik-geo needs revolute joints"
                );
                h.push(pose.rotation * motion.axis);
                points.push(pose.translation);
            }
            pose = pose.then(&segment.fixed_after);
        }
        assert_eq!(h.len(), 6, "ik-geo needs six joints");
        Axes {
            h: std::array::from_fn(|i| h[i]),
            points: std::array::from_fn(|i| points[i]),
            tip: pose,
        }
    }

    /// The chain taken backwards, in the tip frame: `T(q)⁻¹ = T'(q')` with `q'` the joint
    /// values in reverse order (each axis negated, so the values keep their sign).
    pub fn reversed(&self) -> Axes {
        let r_t = self.tip.rotation.transpose();
        let t = self.tip.translation;
        Axes {
            h: std::array::from_fn(|k| -(r_t * self.h[5 - k])),
            points: std::array::from_fn(|k| r_t * (self.points[5 - k] - t)),
            tip: Frame {
                rotation: r_t,
                translation: -(r_t * t),
            },
        }
    }

    /// Moves the points of axes 5 and 6 to where those axes meet (the point of axis 5
    /// nearest axis 6), as IK-Geo's `two_intersecting` takes them.
    pub fn meet_at_wrist(&mut self) {
        let (u, v) = (self.h[4], self.h[5]);
        let w = self.points[4] - self.points[5];
        let (b, d, e) = (u.dot(&v), u.dot(&w), v.dot(&w));
        let meet = self.points[4] + u * ((b * e - d) / (1.0 - b * b));
        self.points[4] = meet;
        self.points[5] = meet;
    }

    /// IK-Geo's kinematics: `h` and `p` (`p_01 … p_56` then `p_6T`).
    fn ik_geo(&self) -> (na32::Matrix3x6<f64>, na32::SMatrix<f64, 3, 7>) {
        let vector = |v: nalgebra::Vector3<f64>| na32::Vector3::new(v[0], v[1], v[2]);
        let h = na32::Matrix3x6::from_columns(&self.h.map(vector));
        let mut p = na32::SMatrix::<f64, 3, 7>::zeros();
        for i in 0..6 {
            let from = if i == 0 {
                nalgebra::Vector3::zeros()
            } else {
                self.points[i - 1]
            };
            p.set_column(i, &vector(self.points[i] - from));
        }
        p.set_column(6, &vector(self.tip.translation - self.points[5]));
        (h, p)
    }
}

impl IkGeo {
    /// The solver for a robot label of [`crate::robots::IK_ROBOTS`], if this peer has it. The
    /// xArm 6's axes 1-2 and 4-5 meet: IK-Geo's `two_intersecting` (axes 5 and 6 meet, a 1-D
    /// search) solves it taken backwards.
    pub fn for_robot(label: &str) -> Option<IkGeo> {
        let chain = crate::robots::chain(match label {
            "ur5" => "ur5.yaml",
            "irb6640" => "irb6640.yaml",
            "xarm6" => "xarm6.yaml",
            _ => return None,
        });
        let forward = Axes::of(&chain);
        let reversed = label == "xarm6";
        let axes = if reversed {
            let mut axes = forward.reversed();
            axes.meet_at_wrist();
            axes
        } else {
            forward
        };
        let (h, p) = axes.ik_geo();
        let robot = match label {
            "ur5" => ik_geo::robot::three_parallel_two_intersecting(h, p),
            "xarm6" => ik_geo::robot::two_intersecting(h, p),
            _ => ik_geo::robot::spherical_two_parallel(h, p),
        };
        let r = &axes.tip.rotation;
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
            reversed,
        })
    }

    /// A tip pose as IK-Geo's target (inverted for a reversed chain, the tool rotation at
    /// q = 0 taken off).
    pub fn target(&self, m: &Matrix4) -> Target {
        let m = if self.reversed { invert(m) } else { *m };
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
        let q = if self.reversed {
            std::array::from_fn(|i| q[5 - i])
        } else {
            *q
        };
        let (r, t) = self.robot.fk(&q);
        let r = r * self.tool_rotation_t.transpose();
        let m = [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)], t[0]],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)], t[1]],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)], t[2]],
            [0.0, 0.0, 0.0, 1.0],
        ];
        if self.reversed { invert(&m) } else { m }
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
            .map(|(q, _)| std::array::from_fn(|i| q[if self.reversed { 5 - i } else { i }]))
            .collect()
    }
}

/// The inverse of a rigid transform.
fn invert(m: &Matrix4) -> Matrix4 {
    let mut out = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = m[j][i];
        }
        out[i][3] = -(0..3).map(|k| m[k][i] * m[k][3]).sum::<f64>();
    }
    out[3][3] = 1.0;
    out
}
