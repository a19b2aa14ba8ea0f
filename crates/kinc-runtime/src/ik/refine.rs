//! Refinement on the exact model: damped least squares (Levenberg–Marquardt) over the task
//! rows, for closed-form candidates on nearly ideal geometry and for the numeric fallback.

use super::nullspace::task_jacobian;
use super::task::{Task, pose_error};
use crate::__private::tolerance::{ACCEPT, CONVERGED, POLISHED};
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

/// The most moves of the valley joint in [`refine_in_valley`].
const VALLEY_STEPS: usize = 16;

/// The largest move of the valley joint in one step (rad or m).
const VALLEY_STEP: f64 = 0.5;

/// A move of the valley joint smaller than this ends the search (rad or m).
const VALLEY_MIN_STEP: f64 = 1e-9;

/// Gauss–Newton steps of the other joints after each move of the valley joint.
const VALLEY_FIT: usize = 8;

/// Refinement of a candidate on a nearly singular valley, where [`refine`] crawls.
///
/// A calibrated arm near a singularity of its ideal geometry (a UR wrist with q5 near 0) has
/// exact solutions at the bottom of a long, curved valley of the task error: the ideal model
/// leaves one angle to the calibration's noise, so its candidates land anywhere along the
/// valley, and Gauss–Newton steps, linear in a curved valley, advance a little at a time. Here
/// the joint carrying the task Jacobian's weakest direction is held while the others fit the
/// target (a well-conditioned problem that follows the valley's curve), then moved by the
/// Gauss–Newton step of what the others cannot fit (variable projection), until a plain
/// refinement converges to [`POLISHED`]. Returns the task error reached when it did (`q` is
/// then that solution), and `None` otherwise (`q` unchanged). The chain's held joint (a 7-DOF
/// arm's caller-given joint) stays where it is.
pub fn refine_in_valley<const N: usize, F, J>(
    q: &mut [f64; N],
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
) -> Option<f64>
where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let valley = weakest_joint(&task_jacobian(&(chain.jacobian)(q), chain.task, chain.hold))?;
    // The valley joint held, and the chain's own held joint kept still (a zero column).
    let jacobian = |q: &[f64; N]| task_jacobian(&(chain.jacobian)(q), &Task::POSE, chain.hold);
    let held = ExactChain {
        fk: &chain.fk,
        jacobian,
        task: chain.task,
        lower: chain.lower,
        upper: chain.upper,
        revolute: chain.revolute,
        hold: Some(valley),
        idealized: chain.idealized,
        fk_sincos: None,
    };
    let mut walked = *q;
    let mut best = f64::INFINITY;
    for _ in 0..VALLEY_STEPS {
        // What the other joints cannot fit, and the valley joint's column beyond their span.
        let a = task_jacobian(&(chain.jacobian)(&walked), chain.task, chain.hold);
        let e = SVector::<f64, 6>::from_iterator(
            chain
                .task
                .components(&pose_error(target, &(chain.fk)(&walked)))
                .chain([0.0; 6])
                .take(6),
        );
        let column: SVector<f64, 6> = a.column(valley).into();
        let mut others = a;
        others.column_mut(valley).fill(0.0);
        let mut gram = others.transpose() * others;
        for i in 0..N {
            if gram[(i, i)] == 0.0 {
                gram[(i, i)] = 1.0;
            }
        }
        let Some(fit) = gram.cholesky() else { break };
        let across = column - others * fit.solve(&(others.transpose() * column));
        let step = across.dot(&e) / across.norm_squared();
        // At the bottom of a basin that is no valley (a pose just out of reach) nothing is
        // left for the valley joint to do.
        if !step.is_finite() || step.abs() <= VALLEY_MIN_STEP {
            break;
        }
        walked[valley] += step.clamp(-VALLEY_STEP, VALLEY_STEP);
        refine(&mut walked, target, &held, VALLEY_FIT);
        let mut trial = walked;
        let mut error = refine(&mut trial, target, chain, VALLEY_FIT);
        if error <= ACCEPT {
            // Near home: polished as any candidate is.
            error = refine(&mut trial, target, chain, REFINE_ITERATIONS);
        }
        if error <= POLISHED {
            *q = trial;
            return Some(error);
        }
        // A valley leads somewhere: each move at least halves the error, or the search stops
        // (a candidate that is not on one, such as the least-squares answer for a pose out of
        // reach, costs one step).
        if error.is_nan() || error >= 0.5 * best {
            break;
        }
        best = error;
    }
    None
}

/// The joint with the largest share of the weakest direction of the task Jacobian `a` (from
/// [`task_jacobian`]), by inverse iteration on `AᵀA`; none for a chain with no joints.
fn weakest_joint<const N: usize>(a: &SMatrix<f64, 6, N>) -> Option<usize> {
    let mut ata = a.transpose() * a;
    let shift = 1e-12 * ata.trace().max(f64::MIN_POSITIVE);
    for i in 0..N {
        // A held joint's zero column: regular, and never the weakest.
        ata[(i, i)] += if ata[(i, i)] == 0.0 { 1.0 } else { shift };
    }
    let factor = ata.cholesky()?;
    let mut v = SVector::<f64, N>::from_element(1.0);
    for _ in 0..4 {
        v = factor.solve(&v);
        let norm = v.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        v /= norm;
    }
    (0..N).max_by(|&x, &y| v[x].abs().total_cmp(&v[y].abs()))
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
    /// Whether the candidates come from an idealized geometry that differs from this exact
    /// model (a calibrated file): a candidate that plain refinement cannot bring home
    /// may then lie anywhere along a nearly singular valley (`refine_in_valley`), not only
    /// next to its solution.
    pub idealized: bool,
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
