//! The `k` 0.32 peer: a `k::SerialChain` built node by node from a kinc chain.
//!
//! `k` walks its tree of nodes at run time and allocates its Jacobians. It pins nalgebra 0.30,
//! a different crate from the workspace's nalgebra, so every value crosses between the two as
//! plain arrays; the two sets of types never meet.
//!
//! ```
//! use kinc_bench::{generated::Ur5e, k_peer::KChain, robots};
//! use kinc_runtime::Kinematics;
//! let k = KChain::new(&robots::chain("ur5e.yaml"));
//! let q = [0.1, -1.2, 1.4, -0.3, 1.57, 0.2];
//! assert!(kinc_bench::max_difference(&k.fk_matrix(&q), &Ur5e::fk_matrix(&q)) < 1e-12);
//! ```

use crate::Matrix4;
use k::nalgebra as na30;
use kinc::chain::{Chain, MotionKind};
use kinc::geom::Frame;

/// A `k` serial chain equal to a kinc chain.
pub struct KChain {
    /// The chain, tip last.
    pub arm: k::SerialChain<f64>,
}

impl std::fmt::Debug for KChain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "KChain({} DOF)", self.arm.dof())
    }
}

/// A kinc frame as a nalgebra-0.30 isometry, through arrays.
fn isometry(frame: &Frame) -> na30::Isometry3<f64> {
    let r = &frame.rotation;
    let t = &frame.translation;
    let rotation = na30::Matrix3::new(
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
    na30::Isometry3::from_parts(
        na30::Translation3::new(t[0], t[1], t[2]),
        na30::UnitQuaternion::from_rotation_matrix(&na30::Rotation3::from_matrix_unchecked(
            rotation,
        )),
    )
}

/// A row-major 4×4 matrix as a nalgebra-0.30 isometry.
pub fn isometry_from_matrix(m: &Matrix4) -> na30::Isometry3<f64> {
    let rotation = na30::Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    );
    na30::Isometry3::from_parts(
        na30::Translation3::new(m[0][3], m[1][3], m[2][3]),
        na30::UnitQuaternion::from_rotation_matrix(&na30::Rotation3::from_matrix_unchecked(
            rotation,
        )),
    )
}

/// A nalgebra-0.30 isometry as a row-major 4×4 matrix.
pub fn matrix_from_isometry(pose: &na30::Isometry3<f64>) -> Matrix4 {
    let h = pose.to_homogeneous();
    std::array::from_fn(|r| std::array::from_fn(|c| h[(r, c)]))
}

impl KChain {
    /// Builds the `k` chain of a kinc chain: each moving segment becomes a node whose origin is
    /// the constant transform since the previous joint and whose axis is the joint's; the tip
    /// is a fixed node holding what remains.
    ///
    /// # Panics
    ///
    /// When the chain has couplings (mimic joints, or variables not in joint order): `k` has
    /// mimic joints, but the benchmarked chains have none, so they are not translated.
    pub fn new(chain: &Chain) -> KChain {
        assert!(
            !chain.has_couplings(),
            "{}: couplings are not translated to k",
            chain.label()
        );
        let mut nodes: Vec<k::Node<f64>> = Vec::new();
        let mut pending = Frame::identity();
        for (index, motion) in chain.motions().enumerate() {
            assert_eq!(motion.variable, index, "variables out of joint order");
        }
        for segment in &chain.segments {
            pending = pending.then(&segment.fixed_before);
            if let Some(motion) = &segment.motion {
                let axis = na30::Unit::new_normalize(na30::Vector3::new(
                    motion.axis[0],
                    motion.axis[1],
                    motion.axis[2],
                ));
                let joint_type = match motion.kind {
                    MotionKind::Rotate => k::JointType::Rotational { axis },
                    MotionKind::Translate => k::JointType::Linear { axis },
                };
                nodes.push(
                    k::NodeBuilder::new()
                        .name(&motion.joint)
                        .joint_type(joint_type)
                        .origin(isometry(&pending))
                        .into_node(),
                );
                pending = Frame::identity();
            }
            pending = pending.then(&segment.fixed_after);
        }
        nodes.push(
            k::NodeBuilder::new()
                .name(&chain.tip)
                .joint_type(k::JointType::Fixed)
                .origin(isometry(&pending))
                .into_node(),
        );
        for pair in nodes.windows(2) {
            pair[1].set_parent(&pair[0]);
        }
        let tip = nodes.last().expect("the tip node was just pushed");
        KChain {
            arm: k::SerialChain::from_end(tip),
        }
    }

    /// `k`'s FK as benchmarked: set the positions, `update_transforms`, take the tip.
    #[inline]
    pub fn fk_native(&self, q: &[f64]) -> Option<na30::Isometry3<f64>> {
        self.arm.set_joint_positions_unchecked(q);
        self.arm.update_transforms().last().copied()
    }

    /// `k`'s Jacobian as benchmarked: set the positions, `k::jacobian`.
    #[inline]
    pub fn jacobian_native(&self, q: &[f64]) -> na30::DMatrix<f64> {
        self.arm.set_joint_positions_unchecked(q);
        k::jacobian(&self.arm)
    }

    /// The tip pose, as a row-major matrix.
    pub fn fk_matrix(&self, q: &[f64]) -> Matrix4 {
        self.fk_native(q)
            .map_or([[f64::NAN; 4]; 4], |pose| matrix_from_isometry(&pose))
    }

    /// The 6×n Jacobian (linear over angular rows, base frame, tip origin), as rows.
    pub fn jacobian_rows(&self, q: &[f64]) -> Vec<Vec<f64>> {
        let j = self.jacobian_native(q);
        (0..j.nrows())
            .map(|r| (0..j.ncols()).map(|c| j[(r, c)]).collect())
            .collect()
    }

    /// `k`'s `JacobianIkSolver` from `seed` towards `target`: the joint positions when it
    /// converged.
    pub fn ik(
        &self,
        solver: &k::JacobianIkSolver<f64>,
        seed: &[f64],
        target: &na30::Isometry3<f64>,
    ) -> Option<Vec<f64>> {
        use k::InverseKinematicsSolver;
        self.arm.set_joint_positions_unchecked(seed);
        solver
            .solve(&self.arm, target)
            .ok()
            .map(|()| self.arm.joint_positions())
    }
}

/// The `JacobianIkSolver` settings benchmarked: `k`'s default gain (0.5) with a tolerance of
/// 1e-6 m and 1e-6 rad and up to 100 iterations.
pub fn ik_solver() -> k::JacobianIkSolver<f64> {
    k::JacobianIkSolver::new(1e-6, 1e-6, 0.5, 100)
}
