//! Every tolerance of the analyses, in one place: when a singular value is zero, a
//! decomposition has converged, a correction has reached its task, two rays are parallel.
//!
//! # Example
//!
//! ```
//! // A Jacobian singular value of 1e-11 (at a scale of 1) counts as zero.
//! assert!(1e-11 <= kinc_analysis::tolerance::RANK);
//! ```

/// Singular values at or below this fraction of the largest (or of 1, when that is larger)
/// count as zero ([`zero_singular_value`]): they set the rank, the null space and the
/// pseudoinverses.
pub const RANK: f64 = 1e-10;

/// The largest singular value that counts as zero beside a largest singular value `largest`.
///
/// ```
/// assert_eq!(kinc_analysis::tolerance::zero_singular_value(0.5), 1e-10);
/// ```
pub fn zero_singular_value(largest: f64) -> f64 {
    RANK * largest.max(1.0)
}

/// The convergence threshold handed to nalgebra's SVD and symmetric eigendecomposition.
pub const DECOMPOSITION: f64 = 1e-15;

/// The most iterations those decompositions may take before they count as not converging.
pub const DECOMPOSITION_ITERATIONS: usize = 10_000;

/// A self-motion step is corrected back onto its task until the task error is below this
/// (m and rad), and accepted when it ends below [`SELF_MOTION_ACCEPT`].
pub const SELF_MOTION_CONVERGED: f64 = 1e-12;

/// A corrected self-motion step whose task error is below this is on the task.
pub const SELF_MOTION_ACCEPT: f64 = 1e-9;

/// The damping `λ` of the damped pseudoinverse `Jᵀ(JJᵀ + λ²I)⁻¹` that turns a task velocity
/// into joint velocities where `J` has lost rank (units of `J`: m/rad for a position row).
/// Directions the arm can move in with singular values much above `λ` are followed almost
/// exactly; near-singular ones are given up rather than demanding unbounded joint speeds.
pub const VELOCITY_DAMPING: f64 = 0.01;

/// A null-space direction shorter than this (after projecting the previous direction) is
/// replaced by a basis vector.
pub const NULL_DIRECTION: f64 = 1e-9;

/// How far beyond a joint limit a self-motion may go before it stops there.
pub const LIMIT_SLACK: f64 = 1e-12;

/// Entries within this of the largest are ties when an axis is oriented for reproducible
/// output.
pub const TIE: f64 = 1e-12;

/// Two rays whose directions' `1 − cos²` (or whose angles' sine) is below this are parallel,
/// and meet nowhere.
pub const PARALLEL_RAYS: f64 = 1e-14;
