//! IK along a path: one branch followed through a sequence of poses, with the places where it
//! changes branch, passes a singularity or meets a limit reported as they happen.
//!
//! ```
//! # use kinc_runtime::{InverseKinematics, ik::{IkRequest, PathEvent, PathOptions}};
//! # use nalgebra::Isometry3;
//! fn follow<R: InverseKinematics<6>>(poses: &[Isometry3<f64>], seed: [f64; 6]) -> usize {
//!     let mut joints = vec![[0.0; 6]; poses.len()];
//!     let mut singular_at = Vec::new();
//!     IkRequest::new().seed(seed).follow::<R, 16>(poses, &PathOptions::default(), &mut joints, |event| {
//!         if let PathEvent::Singular { index, .. } = event {
//!             singular_at.push(index);
//!         }
//!     });
//!     singular_at.len()
//! }
//! ```

use super::nullspace::{singular_values, task_jacobian};
use super::request::{Generated, IkChain, IkRequest};
use super::solutions::Solutions;
use crate::InverseKinematics;
use nalgebra::Isometry3;

/// What [`IkRequest::follow`] reports along a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathEvent {
    /// No solution within the limits at pose `index`; the joints stay where they were.
    Unreachable {
        /// The pose.
        index: usize,
    },
    /// The nearest solution at pose `index` is `jump` rad (largest joint change) from the
    /// previous one: the path left its branch (or the poses are too far apart).
    BranchChange {
        /// The pose.
        index: usize,
        /// The largest joint change.
        jump: f64,
    },
    /// The path passed near a singularity: pose `index` is where the task Jacobian's
    /// smallest singular value, relative to its largest, was lowest (`sigma_min`) within a
    /// stretch below [`PathOptions::singular_below`].
    Singular {
        /// The pose.
        index: usize,
        /// The smallest relative singular value along the stretch.
        sigma_min: f64,
    },
    /// Joint `joint` reached a limit at pose `index` (within [`PathOptions::limit_margin`]).
    LimitHit {
        /// The pose.
        index: usize,
        /// The joint.
        joint: usize,
    },
}

/// Thresholds of [`IkRequest::follow`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathOptions {
    /// A larger joint change (rad or m) between consecutive poses is a branch change.
    pub max_jump: f64,
    /// A stretch of poses whose relative smallest singular value is below this is reported
    /// as one singularity.
    pub singular_below: f64,
    /// A joint this near a limit has hit it.
    pub limit_margin: f64,
}

impl Default for PathOptions {
    fn default() -> Self {
        PathOptions {
            max_jump: 0.5,
            singular_below: 1e-2,
            limit_margin: 1e-6,
        }
    }
}

impl<const N: usize> IkRequest<N> {
    /// Follows one branch of the generated chain `R` through `poses` (see
    /// [`IkRequest::follow_on`]).
    pub fn follow<R: InverseKinematics<N>, const CAP: usize>(
        &self,
        poses: &[Isometry3<f64>],
        options: &PathOptions,
        joints: &mut [[f64; N]],
        on_event: impl FnMut(PathEvent),
    ) -> usize {
        self.follow_on::<CAP>(&Generated::<R>::new(), poses, options, joints, on_event)
    }

    /// Follows one branch of `chain` through `poses`: at each pose the solution nearest the previous one
    /// (the first is nearest the request's seed, or the first solution without one), written
    /// to `joints` (`min(poses.len(), joints.len())` of them). `on_event` hears each
    /// [`PathEvent`] in order. Returns how many poses had a solution.
    pub fn follow_on<const CAP: usize>(
        &self,
        chain: &impl IkChain<N>,
        poses: &[Isometry3<f64>],
        options: &PathOptions,
        joints: &mut [[f64; N]],
        mut on_event: impl FnMut(PathEvent),
    ) -> usize {
        let (lower, upper) = self.limits(chain);
        let task = chain.task();
        let mut solutions = Solutions::<N, CAP>::new();
        let mut previous = self.seed;
        let mut solved = 0;
        let mut band: Option<(usize, f64)> = None;
        let mut at_limit = [false; N];
        for (index, (pose, out)) in poses.iter().zip(joints.iter_mut()).enumerate() {
            let mut request = *self;
            request.seed = previous;
            request.solve_on(chain, pose, &mut solutions);
            let Some(q) = solutions.get(0).copied() else {
                on_event(PathEvent::Unreachable { index });
                if let Some(p) = previous {
                    *out = p;
                }
                continue;
            };
            solved += 1;
            if let Some(p) = previous {
                let jump = q
                    .iter()
                    .zip(&p)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                if jump > options.max_jump {
                    on_event(PathEvent::BranchChange { index, jump });
                }
            }
            let a = task_jacobian(&chain.jacobian(&q), &task, chain.free_joint());
            let (smallest, largest) = singular_values(&a, &task);
            let relative = if largest > 0.0 {
                smallest / largest
            } else {
                0.0
            };
            if relative < options.singular_below {
                if band.is_none_or(|(_, lowest)| relative < lowest) {
                    band = Some((index, relative));
                }
            } else if let Some((at, sigma_min)) = band.take() {
                on_event(PathEvent::Singular {
                    index: at,
                    sigma_min,
                });
            }
            for joint in 0..N {
                let hit = q[joint] <= lower[joint] + options.limit_margin
                    || q[joint] >= upper[joint] - options.limit_margin;
                if hit && !at_limit[joint] {
                    on_event(PathEvent::LimitHit { index, joint });
                }
                at_limit[joint] = hit;
            }
            *out = q;
            previous = Some(q);
        }
        if let Some((at, sigma_min)) = band {
            on_event(PathEvent::Singular {
                index: at,
                sigma_min,
            });
        }
        solved
    }
}
