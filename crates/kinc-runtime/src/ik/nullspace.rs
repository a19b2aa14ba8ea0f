//! The task Jacobian's conditioning and its null space: how singular a configuration is, and
//! the self-motion that moves the joints without moving the task.
//!
//! Everything here works on the task rows of the geometric Jacobian (`Task::rows · J`),
//! embedded in a 6×N matrix whose unused rows are zero, so that every chain, of any task,
//! uses the same fixed-size 6×6 algebra and nothing allocates.

use super::task::Task;
use crate::__private::tolerance::RANK;
use nalgebra::{Matrix6, SMatrix, SVector, SymmetricEigen};

/// A configuration is singular when the task Jacobian's smallest singular value is below this
/// fraction of its largest. Position rows are in metres per radian and rotation rows in
/// radians per radian, so for arms of about a metre's reach both count alike.
pub const SINGULAR: f64 = 1e-6;

/// The task rows of a Jacobian (`task.rows · j`, rows beyond `task.count` zero), with the
/// column of the joint `hold` zeroed.
pub fn task_jacobian<const N: usize>(
    j: &SMatrix<f64, 6, N>,
    task: &Task,
    hold: Option<usize>,
) -> SMatrix<f64, 6, N> {
    let mut a = SMatrix::<f64, 6, N>::zeros();
    for (r, row) in task.rows[..task.count].iter().enumerate() {
        for c in 0..N {
            if hold != Some(c) {
                a[(r, c)] = (0..6).map(|k| row[k] * j[(k, c)]).sum();
            }
        }
    }
    a
}

/// `A·Aᵀ + damping²·I` over the task rows, with 1 on the diagonal of the unused rows so that
/// the matrix is regular whenever the task rows are.
fn gram<const N: usize>(a: &SMatrix<f64, 6, N>, task: &Task, damping: f64) -> Matrix6<f64> {
    let mut m = a * a.transpose();
    for i in 0..6 {
        m[(i, i)] += if i < task.count {
            damping * damping
        } else {
            1.0
        };
    }
    m
}

/// The smallest and largest singular values of the task Jacobian `a` (from
/// [`task_jacobian`]).
///
/// ```
/// use kinc_runtime::ik::{Task, nullspace::{singular_values, task_jacobian}};
/// let mut j = nalgebra::SMatrix::<f64, 6, 2>::zeros();
/// j[(0, 0)] = 2.0;
/// j[(1, 1)] = 0.5;
/// let a = task_jacobian(&j, &Task::POSITION, None);
/// let (smallest, largest) = singular_values(&a, &Task::POSITION);
/// // Three position rows, two joints: the z row is never reached.
/// assert_eq!((smallest, largest), (0.0, 2.0));
/// ```
pub fn singular_values<const N: usize>(a: &SMatrix<f64, 6, N>, task: &Task) -> (f64, f64) {
    let eigen = SymmetricEigen::new(a * a.transpose());
    let mut smallest = f64::INFINITY;
    let mut largest: f64 = 0.0;
    // The eigenvalues of the task rows are those of A·Aᵀ on its first `count` rows; the
    // unused rows are zero and add zero eigenvalues, which are not the task's.
    let mut values = [0.0; 6];
    for (i, v) in eigen.eigenvalues.iter().enumerate() {
        values[i] = v.max(0.0);
    }
    values.sort_unstable_by(|x, y| y.total_cmp(x));
    for v in &values[..task.count] {
        smallest = smallest.min(crate::math::sqrt(*v));
        largest = largest.max(crate::math::sqrt(*v));
    }
    if task.count == 0 {
        smallest = 0.0;
    }
    (smallest, largest)
}

/// Whether the task Jacobian `a` is singular: its smallest singular value below [`SINGULAR`]
/// times its largest.
pub fn is_singular<const N: usize>(a: &SMatrix<f64, 6, N>, task: &Task) -> bool {
    let (smallest, largest) = singular_values(a, task);
    smallest <= SINGULAR * largest
}

/// Whether a solution is singular: the task rows of the geometric `jacobian` (without the
/// column of the held joint `hold`) have fewer than `min(task rows, joints that move)` singular
/// values above 1e-6 of the largest ([`RANK`] on their squares), with the position rows divided
/// by the chain's reach at the solution (its largest lever arm), so that metres and radians
/// weigh alike whatever the robot's size. A chain shorter than its task (a 4-DOF arm given
/// whole poses) is singular only where it loses one of its own directions; a chain without
/// joints never is. The plain solve and run-time requests both flag solutions with it.
///
/// ```
/// use kinc_runtime::ik::{Task, nullspace::lost_rank};
/// let mut j = nalgebra::SMatrix::<f64, 6, 2>::zeros();
/// j[(0, 0)] = 2.0;
/// j[(1, 1)] = 0.5;
/// // Two joints for a three-row task: both of their directions are there.
/// assert!(!lost_rank(&j, &Task::POSITION, None));
/// j[(1, 1)] = 0.0;
/// assert!(lost_rank(&j, &Task::POSITION, None));
/// ```
pub fn lost_rank<const N: usize>(
    jacobian: &SMatrix<f64, 6, N>,
    task: &Task,
    hold: Option<usize>,
) -> bool {
    let mut j = *jacobian;
    let reach = (0..N)
        .map(|c| j.fixed_view::<3, 1>(0, c).norm())
        .fold(0.0, f64::max);
    if reach > 0.0 {
        j.fixed_rows_mut::<3>(0).scale_mut(1.0 / reach);
    }
    let rank_needed = task.count.min(N - usize::from(hold.is_some()));
    if rank_needed == 0 {
        return false;
    }
    let rows = task_jacobian(&j, task, hold);
    // The eigenvalues of A·Aᵀ (6×6 whatever N) are the squared singular values of A.
    let mut sorted: [f64; 6] = (rows * rows.transpose()).symmetric_eigenvalues().into();
    sorted.sort_unstable_by(|a, b| b.total_cmp(a));
    sorted[rank_needed - 1] <= RANK * sorted[0].max(f64::MIN_POSITIVE)
}

/// The part of the joint motion `dq` that does not move the task to first order: `dq` minus
/// its projection onto the row space of `a`, with a tiny damping so that directions the task
/// barely sees (at and near a singularity) count as self-motion.
pub fn self_motion<const N: usize>(a: &SMatrix<f64, 6, N>, task: &Task, dq: &[f64; N]) -> [f64; N] {
    let (_, largest) = singular_values(a, task);
    let damping = 1e-7 * largest.max(f64::MIN_POSITIVE);
    let dq = SVector::<f64, N>::from_column_slice(dq);
    let Some(solved) = gram(a, task, damping)
        .cholesky()
        .map(|c| c.solve(&(a * dq)))
    else {
        return [0.0; N];
    };
    let moved = dq - a.transpose() * solved;
    core::array::from_fn(|i| moved[i])
}

/// Joint velocities for the task twist `twist` (`[v; ω]` in the base frame, only the task's
/// components used) by damped least squares, `q̇ = Aᵀ(AAᵀ + λ²I)⁻¹v`, plus the projection of
/// `null_velocity` onto the task's null space when given (the seed chapter's Eq 4.28 with a
/// secondary motion). With `damping = 0` this is the pseudo-inverse (`J⁻¹` for a square
/// regular Jacobian); `None` when the Jacobian is singular and `damping` is zero.
///
/// ```
/// use kinc_runtime::ik::{Task, nullspace::velocity_ik};
/// // A planar 2R arm with unit links at q = (0, π/2): J = [[-1, -1], [1, 0]] on x, y.
/// let mut j = nalgebra::SMatrix::<f64, 6, 2>::zeros();
/// j[(0, 0)] = -1.0;
/// j[(0, 1)] = -1.0;
/// j[(1, 0)] = 1.0;
/// let task = Task { rows: [[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0, 0.0, 0.0], [0.0; 6], [0.0; 6], [0.0; 6], [0.0; 6]], count: 2, length: 1.0 };
/// let qdot = velocity_ik(&j, &task, &[0.0, 1.0, 0.0, 0.0, 0.0, 0.0], 0.0, None).unwrap();
/// assert!((qdot[0] - 1.0).abs() < 1e-12 && (qdot[1] + 1.0).abs() < 1e-12);
/// ```
pub fn velocity_ik<const N: usize>(
    jacobian: &SMatrix<f64, 6, N>,
    task: &Task,
    twist: &[f64; 6],
    damping: f64,
    null_velocity: Option<&[f64; N]>,
) -> Option<[f64; N]> {
    if !damping.is_finite() || twist.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let a = task_jacobian(jacobian, task, None);
    if damping == 0.0 && is_singular(&a, task) {
        return None;
    }
    let mut v = SVector::<f64, 6>::zeros();
    for (r, row) in task.rows[..task.count].iter().enumerate() {
        v[r] = row.iter().zip(twist).map(|(a, b)| a * b).sum();
    }
    let cholesky = gram(&a, task, damping).cholesky()?;
    let mut qdot = a.transpose() * cholesky.solve(&v);
    if let Some(z) = null_velocity {
        let z = SVector::<f64, N>::from_column_slice(z);
        qdot += z - a.transpose() * cholesky.solve(&(a * z));
    }
    let out: [f64; N] = core::array::from_fn(|i| qdot[i]);
    out.iter().all(|x| x.is_finite()).then_some(out)
}
