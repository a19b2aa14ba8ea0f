//! The last stage of every IK solve: candidates checked on the exact model, refined when
//! needed, brought within the joint limits, and kept once each.

use super::limits::{within_limits, within_limits_by};
use super::nullspace::lost_rank;
use super::refine::{ExactChain, REFINE_ITERATIONS, refine, refine_in_valley};
use super::solutions::{Candidates, Sink, Solutions};
use super::task::Task;
use crate::__private::tolerance::{
    ACCEPT, DUPLICATE, EXACT, POLISHED, PREFILTER, SINGULAR_DUPLICATE, VALLEY_START,
};
use crate::subproblem::wrap;
use nalgebra::SMatrix;

/// Checks and refines candidate solutions, brings them within the limits, and passes each
/// distinct one to `out`.
pub fn finish<const N: usize, const RAW: usize, F, J>(
    raw: &Candidates<N, RAW>,
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
    out: &mut impl Sink<N>,
) where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    if target.iter().flatten().any(|x| !x.is_finite()) {
        return;
    }
    let mut accepted = Solutions::<N, RAW>::new();
    for (q, sin, cos, singular) in raw.iter() {
        let mut q = *q;
        // A candidate far outside the limits cannot be refined into them: skip its checks.
        let mut limited = q;
        let inside = within_limits(&mut limited, chain);
        if !inside && !within_limits_by(&mut q.clone(), chain, PREFILTER) {
            continue;
        }
        let exact = chain
            .fk_sincos
            .is_some_and(|fk| matches(&fk(&q, sin, cos), target, chain.task));
        let mut residual = if exact {
            0.0
        } else {
            refine(&mut q, target, chain, REFINE_ITERATIONS)
        };
        // A candidate that refinement could not bring home may lie on a nearly singular valley
        // of the exact model: any candidate, anywhere along it, for an idealized geometry (a
        // calibrated arm, whose wrist the ideal model may place 0.02 rad off near a folded
        // elbow); a flagged one next to its solution on an exact geometry.
        let on_valley = chain.idealized || (singular && residual <= VALLEY_START);
        if residual > POLISHED && on_valley {
            residual = refine_in_valley(&mut q, target, chain).unwrap_or(residual);
        }
        // Written so that a NaN residual (from a non-finite target) is rejected too.
        if residual.is_nan() || residual > ACCEPT || q.iter().any(|x| !x.is_finite()) {
            continue;
        }
        // An exact candidate was already brought within the limits; a refined one moved.
        if exact && inside {
            q = limited;
        } else if !within_limits(&mut q, chain) {
            continue;
        }
        // A candidate flagged by its subproblems (a degenerate case, a double root, or a
        // least-squares answer that refinement turned into a solution) is singular only if the
        // task Jacobian at the solution has lost rank.
        let singular = singular && lost_rank(&(chain.jacobian)(&q), chain.task, chain.hold);
        // A double root (full stretch) or an exact singularity's representatives, refined from
        // two candidates on a rank-deficient Jacobian, meet only to about the square root of
        // rounding: there they are one solution within `SINGULAR_DUPLICATE`.
        let duplicate = |i: usize, other: &[f64; N]| {
            let tolerance = if singular && accepted.is_singular(i) {
                SINGULAR_DUPLICATE
            } else {
                DUPLICATE
            };
            same(other, &q, chain.revolute, tolerance)
        };
        if let Some(i) = accepted
            .as_slice()
            .iter()
            .enumerate()
            .position(|(i, other)| duplicate(i, other))
        {
            if singular {
                accepted.mark_singular(i);
            }
            continue;
        }
        accepted.push(q, singular);
    }
    for (q, singular) in accepted.iter() {
        if !out.push(*q, singular) {
            return;
        }
    }
}

/// Whether every entry of `actual` that the task constrains matches `target` within [`EXACT`]
/// (positions relative to the chain's size; a full pose compares all twelve entries, a
/// partial task falls back to its error).
fn matches(actual: &[[f64; 4]; 4], target: &[[f64; 4]; 4], task: &Task) -> bool {
    if task.count == 6 {
        let position = EXACT * task.length;
        (0..3).all(|r| {
            (0..3).all(|c| (actual[r][c] - target[r][c]).abs() <= EXACT)
                && (actual[r][3] - target[r][3]).abs() <= position
        })
    } else {
        task.error(target, actual) <= EXACT
    }
}

fn same<const N: usize>(a: &[f64; N], b: &[f64; N], revolute: &[bool; N], tolerance: f64) -> bool {
    (0..N).all(|i| {
        let d = a[i] - b[i];
        // Both are already within the limits; only a difference near 2π needs wrapping.
        let d = if revolute[i] && d.abs() > core::f64::consts::PI {
            wrap(d)
        } else {
            d
        };
        d.abs() <= tolerance
    })
}
