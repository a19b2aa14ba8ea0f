//! The last stage of every IK solve: candidates checked on the exact model, refined when
//! needed, brought within the joint limits, and kept once each.

use super::limits::{within_limits, within_limits_by};
use super::refine::{ExactChain, REFINE_ITERATIONS, refine};
use super::solutions::{Candidates, Sink, Solutions};
use super::task::Task;
use crate::__private::tolerance::{ACCEPT, DUPLICATE, EXACT, PREFILTER, RANK, SINGULAR_DUPLICATE};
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
        let residual = if exact {
            0.0
        } else {
            refine(&mut q, target, chain, REFINE_ITERATIONS)
        };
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
        let singular = singular && !well_conditioned(&q, chain);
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

/// Whether the task Jacobian at `q` has full rank with room to spare: its smallest singular
/// value above 1e-6 of the largest ([`RANK`]), with the position rows divided by the chain's
/// reach at `q` (the largest lever arm of a joint), so that metres and radians weigh alike
/// whatever the robot's size.
fn well_conditioned<const N: usize, F, J>(q: &[f64; N], chain: &ExactChain<'_, N, F, J>) -> bool
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let mut j = (chain.jacobian)(q);
    let reach = (0..N)
        .map(|c| j.fixed_view::<3, 1>(0, c).norm())
        .fold(0.0, f64::max);
    if reach > 0.0 {
        j.fixed_rows_mut::<3>(0).scale_mut(1.0 / reach);
    }
    let count = chain.task.count;
    let mut rows = SMatrix::<f64, 6, N>::zeros();
    for (r, row) in chain.task.rows[..count].iter().enumerate() {
        for c in 0..N {
            if chain.hold != Some(c) {
                rows[(r, c)] = (0..6).map(|k| row[k] * j[(k, c)]).sum();
            }
        }
    }
    let free = N - usize::from(chain.hold.is_some());
    let rank_needed = count.min(free);
    // The eigenvalues of J·Jᵀ (6×6 whatever N) are the squared singular values of J.
    let jjt: nalgebra::Matrix6<f64> = rows * rows.transpose();
    let mut sorted: [f64; 6] = jjt.symmetric_eigenvalues().into();
    sorted.sort_unstable_by(|a: &f64, b: &f64| b.total_cmp(a));
    // Without joints (or a task) there is no direction to lose.
    rank_needed == 0 || sorted[rank_needed - 1] > RANK * sorted[0].max(f64::MIN_POSITIVE)
}

/// Whether every entry of `actual` that the task constrains matches `target` within [`EXACT`]
/// (a full pose compares all twelve entries; a partial task falls back to the residual).
fn matches(actual: &[[f64; 4]; 4], target: &[[f64; 4]; 4], task: &Task) -> bool {
    if task.count == 6 {
        (0..3).all(|r| (0..4).all(|c| (actual[r][c] - target[r][c]).abs() <= EXACT))
    } else {
        let (p, r) = task.residual(target, actual);
        p <= EXACT && r <= EXACT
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
