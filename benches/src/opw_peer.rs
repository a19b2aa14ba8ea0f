//! The `rs-opw-kinematics` 3 peer: analytic all-solution IK for ortho-parallel arms with a
//! spherical wrist.
//!
//! The parameter sets are the OPW table of `shared/reference/robot-parameters.md`, section
//! (a2), with the `opw_kinematics` semantics `q_paper = q · sign − offset`. They describe the
//! same robots as `robots/irb2400.yaml` and `robots/kr6r900_2.yaml` (the tests check that
//! the peer's FK equals the generated FK), so the IK timings are on the same robot. Poses
//! cross as plain numbers into the crate's `glam` types.
//!
//! ```
//! use kinc_bench::{generated::Irb2400, opw_peer};
//! use kinc_runtime::Kinematics;
//! let opw = opw_peer::Opw::irb2400();
//! let q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
//! assert!(kinc_bench::max_difference(&opw.fk_matrix(&q), &Irb2400::fk_matrix(&q)) < 1e-9);
//! ```

use crate::Matrix4;
use rs_opw_kinematics::glam::{DMat3, DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::{Kinematics, Pose, Solutions};
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;
use std::f64::consts::FRAC_PI_2;

/// An `rs-opw-kinematics` solver for one robot.
pub struct Opw {
    /// The solver (no joint constraints: it returns every solution).
    pub kinematics: OPWKinematics,
}

impl std::fmt::Debug for Opw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Opw")
    }
}

impl Opw {
    /// ABB IRB 2400-10: a1 = 0.1, a2 = −0.135, b = 0, c1 = 0.615, c2 = 0.705, c3 = 0.755,
    /// c4 = 0.085; offsets [0, 0, −π/2, 0, 0, 0]; signs all +1.
    pub fn irb2400() -> Opw {
        Opw::new(Parameters {
            a1: 0.1,
            a2: -0.135,
            b: 0.0,
            c1: 0.615,
            c2: 0.705,
            c3: 0.755,
            c4: 0.085,
            offsets: [0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0],
            sign_corrections: [1, 1, 1, 1, 1, 1],
            dof: 6,
        })
    }

    /// KUKA KR 6 R900-2: a1 = 0.025, a2 = −0.025, b = 0, c1 = 0.4, c2 = 0.455, c3 = 0.42,
    /// c4 = 0.09; offsets [0, −π/2, 0, 0, 0, 0]; signs [−1, 1, 1, −1, 1, −1].
    pub fn kr6r900_2() -> Opw {
        Opw::new(Parameters {
            a1: 0.025,
            a2: -0.025,
            b: 0.0,
            c1: 0.4,
            c2: 0.455,
            c3: 0.42,
            c4: 0.09,
            offsets: [0.0, -FRAC_PI_2, 0.0, 0.0, 0.0, 0.0],
            sign_corrections: [-1, 1, 1, -1, 1, -1],
            dof: 6,
        })
    }

    /// The solver for a parameter set, without joint constraints.
    pub fn new(parameters: Parameters) -> Opw {
        Opw {
            kinematics: OPWKinematics::new(parameters),
        }
    }

    /// The solver for a robot label of [`crate::robots::IK_ROBOTS`], if this peer has it.
    pub fn for_robot(label: &str) -> Option<Opw> {
        match label {
            "irb2400" => Some(Opw::irb2400()),
            "kr6r900_2" => Some(Opw::kr6r900_2()),
            _ => None,
        }
    }

    /// The peer's FK, as a row-major matrix.
    pub fn fk_matrix(&self, q: &[f64; 6]) -> Matrix4 {
        matrix_from_pose(&self.kinematics.forward(q))
    }

    /// All IK solutions, as benchmarked.
    #[inline]
    pub fn ik_native(&self, pose: &Pose) -> Solutions {
        self.kinematics.inverse(pose)
    }
}

/// A row-major 4×4 matrix as the crate's `Pose` (translation and unit quaternion).
pub fn pose_from_matrix(m: &Matrix4) -> Pose {
    let rotation = DMat3::from_cols(
        DVec3::new(m[0][0], m[1][0], m[2][0]),
        DVec3::new(m[0][1], m[1][1], m[2][1]),
        DVec3::new(m[0][2], m[1][2], m[2][2]),
    );
    Pose::from_parts(
        DVec3::new(m[0][3], m[1][3], m[2][3]),
        DQuat::from_mat3(&rotation),
    )
}

/// The crate's `Pose` as a row-major 4×4 matrix.
pub fn matrix_from_pose(pose: &Pose) -> Matrix4 {
    let r = DMat3::from_quat(pose.rotation);
    let t = pose.translation;
    [
        [r.x_axis.x, r.y_axis.x, r.z_axis.x, t.x],
        [r.x_axis.y, r.y_axis.y, r.z_axis.y, t.y],
        [r.x_axis.z, r.y_axis.z, r.z_axis.z, t.z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}
