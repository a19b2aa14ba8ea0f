//! The results of generated inverse kinematics: every solution in a fixed-capacity
//! [`Solutions`] (no heap), the [`Task`] (pose components) a chain's IK constrains, and the
//! `θ + 2πk` variants of a solution that fit the joint limits.
//!
//! Each distinct solution is returned once, every revolute joint at the `θ + 2πk` nearest
//! `θ ∈ (-π, π]` that its limits allow; [`Variants`] enumerates all the other `θ + 2πk`
//! combinations that fit (a UR arm with ±2π limits has up to 2⁶ per solution), and
//! [`nearest_variant`] picks the one nearest a seed. [`IkRequest`] adds what callers ask at
//! run time (tool and base frames, tighter limits, a seed, a free-joint policy, paths with
//! [`IkRequest::follow`]); [`nullspace`] has the task Jacobian's conditioning, self-motion
//! and velocity IK. How solutions are found (candidates
//! checked on the exact model, refined, brought within the limits) is generated code's
//! business, in the hidden `__private` module.
//!
//! # Example
//!
//! ```
//! use kinc_runtime::ik::Solutions;
//! let mut s = Solutions::<2, 4>::new();
//! s.push([0.5, 1.0], false);
//! s.push([0.1, 0.2], true);
//! s.sort_by_distance(&[0.0, 0.0]);
//! assert_eq!(s.get(0), Some(&[0.1, 0.2]));
//! assert!(s.is_singular(0));
//! ```

pub(crate) mod finish;
pub(crate) mod limits;
pub mod nullspace;
pub(crate) mod numeric;
mod path;
pub(crate) mod refine;
mod request;
pub(crate) mod solutions;
pub(crate) mod task;
#[cfg(test)]
mod tests;

pub use limits::{Variants, nearest_variant};
pub use path::{PathEvent, PathOptions};
pub use request::{
    FREE_SAMPLES, FREE_TOLERANCE, FreeJoint, Generated, IkChain, IkRequest, MAX_SWEEP, Reach,
};
pub use solutions::{Sink, SolutionSet, Solutions};
pub use task::{Task, pose_error};
