//! Refinement on the exact model: damped least squares (Levenberg–Marquardt) over the task
//! rows, for closed-form candidates on nearly ideal geometry and for the numeric fallback.

use super::task::{Task, pose_error};
use crate::__private::tolerance::CONVERGED;
use nalgebra::{SMatrix, SVector};

/// The most Gauss–Newton steps spent refining one candidate.
pub const REFINE_ITERATIONS: usize = 20;

/// The normal equations `(JᵀJ, Jᵀe)` of the task at `q`, with the column of the held joint
/// (if any) zeroed so that steps never move it.
fn normal_equations<const N: usize, F, J>(
    q: &[f64; N],
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
) -> (SMatrix<f64, N, N>, SVector<f64, N>)
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let e = pose_error(target, &(chain.fk)(q));
    let j = (chain.jacobian)(q);
    let mut jtj = SMatrix::<f64, N, N>::zeros();
    let mut jte = SVector::<f64, N>::zeros();
    let rows = &chain.task.rows[..chain.task.count];
    for (row, er) in rows.iter().zip(chain.task.components(&e)) {
        let mut jr = SVector::<f64, N>::zeros();
        for c in 0..N {
            if chain.hold != Some(c) {
                jr[c] = (0..6).map(|k| row[k] * j[(k, c)]).sum();
            }
        }
        jtj += jr * jr.transpose();
        jte += jr * er;
    }
    (jtj, jte)
}

/// What damped least squares decreases step by step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Objective {
    /// The task error ([`Task::error`]: the largest component, positions relative to the
    /// chain's size), towards a solution.
    Solve,
    /// The sum of the squared task components (metres and radians), towards the nearest pose
    /// the chain reaches when the target is out of reach.
    Nearest,
}

/// `objective` at `q`.
fn cost<const N: usize, F, J>(
    q: &[f64; N],
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
    objective: Objective,
) -> f64
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let actual = (chain.fk)(q);
    match objective {
        Objective::Solve => chain.task.error(target, &actual),
        Objective::Nearest => chain
            .task
            .components(&pose_error(target, &actual))
            .map(|x| x * x)
            .sum(),
    }
}

/// Refinement on the exact model: Levenberg–Marquardt steps that start as plain Gauss–Newton
/// (negligible damping, so a good candidate converges quadratically) and damp only when a step
/// fails, so near-singular configurations still converge. Moves `q` (never the held joint)
/// until the task residual is at most [`CONVERGED`] or `iterations` steps were taken. Returns
/// the final residual, the larger of the rotation error (rad) and the position error relative
/// to the chain's size ([`Task::error`]); NaN for a non-finite target.
pub fn refine<const N: usize, F, J>(
    q: &mut [f64; N],
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
    iterations: usize,
) -> f64
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    damped_least_squares(q, target, chain, iterations, 1e-12, false, Objective::Solve)
}

/// Forward kinematics from joint values and their sines and cosines (see
/// [`ExactChain::fk_sincos`]).
pub type FkSinCos<const N: usize> = fn(&[f64; N], &[f64; N], &[f64; N]) -> [[f64; 4]; 4];

/// A chain's exact kinematics, task and limits, as generated code passes them to
/// [`finish`](crate::__private::finish) and [`numeric`](crate::__private::numeric).
pub struct ExactChain<'a, const N: usize, F, J>
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    /// Tip pose.
    pub fk: F,
    /// Geometric Jacobian.
    pub jacobian: J,
    /// Constrained components.
    pub task: &'a Task,
    /// Lower limits (`-inf` where unbounded).
    pub lower: &'a [f64; N],
    /// Upper limits (`+inf` where unbounded).
    pub upper: &'a [f64; N],
    /// Which joints are angles (wrapped, with ±2π variants).
    pub revolute: &'a [bool; N],
    /// A joint that refinement must not move (the caller-given joint of a 7-DOF arm).
    pub hold: Option<usize>,
    /// The tip pose from joint values and their sines and cosines (generated code's
    /// `fk_matrix_sc`): when given, a candidate that is already a solution is accepted without
    /// refinement or trigonometry.
    pub fk_sincos: Option<FkSinCos<N>>,
}

/// Damped least squares with an adaptive damping factor starting at `lambda`, optionally
/// keeping every joint within its limits, each step decreasing `objective`; returns its final
/// value.
pub(crate) fn damped_least_squares<const N: usize, F, J>(
    q: &mut [f64; N],
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
    iterations: usize,
    mut lambda: f64,
    clamp: bool,
    objective: Objective,
) -> f64
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let mut current = cost(q, target, chain, objective);
    let floor = lambda;
    for _ in 0..iterations {
        if current.is_nan() || current <= CONVERGED {
            break;
        }
        let (jtj, jte) = normal_equations(q, target, chain);
        let mut improved = false;
        for _ in 0..12 {
            let mut damped = jtj;
            for i in 0..N {
                damped[(i, i)] += lambda * (1.0 + jtj[(i, i)]);
            }
            let Some(step) = damped.cholesky().map(|c| c.solve(&jte)) else {
                lambda *= 10.0;
                continue;
            };
            let mut next = *q;
            for i in 0..N {
                next[i] += step[i];
                if clamp {
                    next[i] = next[i].clamp(chain.lower[i], chain.upper[i]);
                }
            }
            let next_cost = cost(&next, target, chain, objective);
            if next_cost < current {
                *q = next;
                current = next_cost;
                lambda = (lambda * 0.1).max(floor);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    current
}
