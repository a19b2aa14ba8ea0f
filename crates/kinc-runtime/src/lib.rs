//! # kinc-runtime
//!
//! The traits that kinc-generated robot types implement, so code can be generic over robots,
//! and the small helpers generated code calls. No dependency beyond nalgebra; nothing here
//! allocates or panics.
//!
//! Generated code is usually produced by `kinc-build` in a build script and pulled in with
//! [`include_kinematics!`]:
//!
//! ```ignore
//! kinc_runtime::include_kinematics!("ur5e");
//! use kinc_runtime::Kinematics;
//! let pose = Ur5e::fk(&[0.0; 6]);
//! ```
//!
//! # Example
//!
//! Code generic over any 2-DOF chain:
//!
//! ```
//! use kinc_runtime::Kinematics;
//! fn reach<K: Kinematics<2>>(q: &[f64; 2]) -> f64 {
//!     K::fk(q).translation.vector.norm()
//! }
//! # struct TwoR;
//! # impl Kinematics<2> for TwoR {
//! #     const BASE: &'static str = "base";
//! #     const TIP: &'static str = "tool";
//! #     const JOINT_NAMES: [&'static str; 2] = ["a", "b"];
//! #     const LOWER: [f64; 2] = [f64::NEG_INFINITY; 2];
//! #     const UPPER: [f64; 2] = [f64::INFINITY; 2];
//! #     type LinkFrames = [[[f64; 4]; 4]; 1];
//! #     fn fk_matrix(q: &[f64; 2]) -> [[f64; 4]; 4] {
//! #         let (x, y) = (q[0].cos() + (q[0] + q[1]).cos(), q[0].sin() + (q[0] + q[1]).sin());
//! #         [[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, y], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
//! #     }
//! #     fn link_frames(q: &[f64; 2]) -> Self::LinkFrames { [Self::fk_matrix(q)] }
//! #     fn jacobian(_q: &[f64; 2]) -> nalgebra::SMatrix<f64, 6, 2> { nalgebra::SMatrix::zeros() }
//! # }
//! assert!((reach::<TwoR>(&[0.3, 0.0]) - 2.0).abs() < 1e-12);
//! ```

#![no_std]

pub mod ik;
pub mod subproblem;

pub use nalgebra;
use nalgebra::{Isometry3, Matrix3, Rotation3, SMatrix, Translation3, UnitQuaternion};

/// Forward kinematics and Jacobian of one serial chain with `N` joint variables.
///
/// Conventions: positions in metres and radians, in the order of
/// [`Kinematics::JOINT_NAMES`]; poses of the tip in the chain's base frame; the Jacobian is
/// the geometric one with linear velocity rows over angular velocity rows, both in the base
/// frame, reference point at the tip origin.
pub trait Kinematics<const N: usize> {
    /// The link or frame the chain is expressed in.
    const BASE: &'static str;
    /// The link or frame at the end of the chain.
    const TIP: &'static str;
    /// Names of the joint variables.
    const JOINT_NAMES: [&'static str; N];
    /// Lower position limits (`-inf` where unbounded).
    const LOWER: [f64; N];
    /// Upper position limits (`+inf` where unbounded).
    const UPPER: [f64; N];
    /// The poses of the links along the chain, as 4×4 row-major matrices.
    type LinkFrames: AsRef<[[[f64; 4]; 4]]>;

    /// The tip pose as a 4×4 row-major homogeneous matrix.
    fn fk_matrix(q: &[f64; N]) -> [[f64; 4]; 4];

    /// The pose of every link (and frame) along the chain, tip last.
    fn link_frames(q: &[f64; N]) -> Self::LinkFrames;

    /// The 6×N geometric Jacobian.
    fn jacobian(q: &[f64; N]) -> SMatrix<f64, 6, N>;

    /// The tip pose as an isometry.
    fn fk(q: &[f64; N]) -> Isometry3<f64> {
        isometry_from_matrix(&Self::fk_matrix(q))
    }

    /// Tip poses of many configurations; writes `min(qs.len(), out.len())` results.
    fn fk_batch(qs: &[[f64; N]], out: &mut [[[f64; 4]; 4]]) {
        for (q, pose) in qs.iter().zip(out.iter_mut()) {
            *pose = Self::fk_matrix(q);
        }
    }

    /// Whether every position is within the limits.
    fn within_limits(q: &[f64; N]) -> bool {
        (0..N).all(|i| q[i] >= Self::LOWER[i] && q[i] <= Self::UPPER[i])
    }
}

/// The isometry of a 4×4 row-major homogeneous matrix whose rotation part is orthonormal.
///
/// ```
/// let m = [[0.0, -1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0.0, 0.0, 0.0, 1.0]];
/// let iso = kinc_runtime::isometry_from_matrix(&m);
/// assert!((iso.rotation.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// assert_eq!(iso.translation.vector.z, 3.0);
/// ```
#[inline]
pub fn isometry_from_matrix(m: &[[f64; 4]; 4]) -> Isometry3<f64> {
    let r = Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    );
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Isometry3::from_parts(Translation3::new(m[0][3], m[1][3], m[2][3]), rotation)
}

/// The 4×4 row-major homogeneous matrix of an isometry.
///
/// ```
/// let iso = nalgebra::Isometry3::translation(1.0, 2.0, 3.0);
/// assert_eq!(kinc_runtime::matrix_from_isometry(&iso)[1][3], 2.0);
/// ```
#[inline]
pub fn matrix_from_isometry(pose: &Isometry3<f64>) -> [[f64; 4]; 4] {
    let r = pose.rotation.to_rotation_matrix();
    let t = &pose.translation.vector;
    [
        [r[(0, 0)], r[(0, 1)], r[(0, 2)], t.x],
        [r[(1, 0)], r[(1, 1)], r[(1, 2)], t.y],
        [r[(2, 0)], r[(2, 1)], r[(2, 2)], t.z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// Includes the kinematics that `kinc-build` generated for a robot file into the current
/// module: `include_kinematics!("ur5e")` includes `$OUT_DIR/ur5e.rs`.
#[macro_export]
macro_rules! include_kinematics {
    ($name:literal) => {
        include!(concat!(env!("OUT_DIR"), "/", $name, ".rs"));
    };
}
