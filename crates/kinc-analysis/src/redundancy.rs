//! Kinematic redundancy (seed chapter, Section 4.8): pseudoinverses, null spaces, secondary
//! objectives and the self-motion manifold.
//!
//! A task Jacobian `J` (m×n, m < n, full rank) leaves an (n − m)-dimensional null space of joint
//! velocities that do not move the task. [`right_pseudoinverse`] is Equation 4.28,
//! `J# = Jᵀ(JJᵀ)⁻¹`, the minimum-norm solution of `ṙ = Jq̇`; [`weighted_pseudoinverse`]
//! minimises `q̇ᵀWq̇` instead (exercise 10); [`resolve`] adds a secondary joint velocity
//! projected into the null space; [`self_motion`] traces the configurations that hold the task
//! fixed (Figure 4.25).
//!
//! # Example
//!
//! Exercise 10's gaze task `θ_gaze = θ_base + θ_eye`: the right pseudoinverse shares a gaze
//! error equally between base and eye.
//!
//! ```
//! use nalgebra::DMatrix;
//! let j = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
//! let pinv = kinc_analysis::redundancy::right_pseudoinverse(&j).unwrap();
//! assert_eq!(pinv.as_slice(), &[0.5, 0.5]);
//! let null = kinc_analysis::redundancy::null_space(&j);
//! assert_eq!(null.ncols(), 1); // one internal motion: turn the base one way, the eye the other
//! assert!((null[(0, 0)] + null[(1, 0)]).abs() < 1e-15);
//! ```

use crate::conditioning::{self, ConditioningError, TaskSpace};
use crate::tolerance;
use kinc::chain::Chain;
use kinc::eval;
use kinc::geom::Frame;
use nalgebra::{DMatrix, DVector, Vector3};

/// The largest of `singular_values` that counts as zero ([`tolerance::zero_singular_value`]).
fn zero(singular_values: &DVector<f64>) -> f64 {
    tolerance::zero_singular_value(singular_values.max())
}

fn check_finite(j: &DMatrix<f64>) -> Result<(), RedundancyError> {
    if j.is_empty() {
        return Err(RedundancyError::Empty);
    }
    if j.iter().any(|v| !v.is_finite()) {
        return Err(RedundancyError::NotFinite);
    }
    Ok(())
}

/// The right pseudoinverse `J# = Jᵀ(JJᵀ)⁻¹` (Equation 4.28) of a full-rank m×n Jacobian with
/// m ≤ n: `q̇ = J#ṙ` is the smallest joint velocity that makes task velocity `ṙ`.
///
/// Fails when `J` has more rows than columns or has lost rank (a singular configuration).
///
/// ```
/// use nalgebra::DMatrix;
/// let j = DMatrix::from_row_slice(2, 3, &[1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
/// let pinv = kinc_analysis::redundancy::right_pseudoinverse(&j).unwrap();
/// assert!((&j * &pinv - DMatrix::identity(2, 2)).norm() < 1e-15);
/// let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
/// assert!(kinc_analysis::redundancy::right_pseudoinverse(&singular).is_err());
/// ```
pub fn right_pseudoinverse(j: &DMatrix<f64>) -> Result<DMatrix<f64>, RedundancyError> {
    weighted_pseudoinverse(j, &DMatrix::identity(j.ncols(), j.ncols()))
}

/// The weighted right pseudoinverse `W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹`: `q̇ = J#_W ṙ` makes task velocity `ṙ`
/// with the least `q̇ᵀWq̇` (weighted least squares). `weights` is n×n symmetric positive
/// definite; a large weight makes its joint move less.
///
/// ```
/// use nalgebra::DMatrix;
/// // Exercise 10 with a base ten times as costly to move as the eye.
/// let j = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
/// let w = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![10.0, 1.0]));
/// let pinv = kinc_analysis::redundancy::weighted_pseudoinverse(&j, &w).unwrap();
/// assert!((pinv[0] - 1.0 / 11.0).abs() < 1e-15 && (pinv[1] - 10.0 / 11.0).abs() < 1e-15);
/// ```
pub fn weighted_pseudoinverse(
    j: &DMatrix<f64>,
    weights: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RedundancyError> {
    check_finite(j)?;
    let (m, n) = j.shape();
    if m > n {
        return Err(RedundancyError::OverConstrained {
            rows: m,
            columns: n,
        });
    }
    if weights.shape() != (n, n) || weights.iter().any(|v| !v.is_finite()) {
        return Err(RedundancyError::BadWeights { columns: n });
    }
    let w_inv = weights
        .clone()
        .cholesky()
        .ok_or(RedundancyError::BadWeights { columns: n })?
        .inverse();
    let sigma = j.singular_values();
    let tol = zero(&sigma);
    if sigma.iter().filter(|&&s| s > tol).count() < m {
        return Err(RedundancyError::Singular);
    }
    let jwjt = j * &w_inv * j.transpose();
    let inverse = jwjt.try_inverse().ok_or(RedundancyError::Singular)?;
    Ok(w_inv * j.transpose() * inverse)
}

/// The least-squares pseudoinverse by singular value decomposition, defined for every `J`
/// (singular values below the tolerance are dropped): at a singularity it gives the
/// minimum-norm joint velocity that best approximates the task velocity.
///
/// ```
/// use nalgebra::DMatrix;
/// let singular = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
/// let p = kinc_analysis::redundancy::pseudoinverse(&singular).unwrap();
/// assert!((&singular * &p * &singular - &singular).norm() < 1e-12);
/// ```
pub fn pseudoinverse(j: &DMatrix<f64>) -> Result<DMatrix<f64>, RedundancyError> {
    check_finite(j)?;
    let svd = nalgebra::linalg::SVD::try_new(
        j.clone(),
        true,
        true,
        tolerance::DECOMPOSITION,
        tolerance::DECOMPOSITION_ITERATIONS,
    )
    .ok_or(RedundancyError::NoConvergence)?;
    let tol = zero(&svd.singular_values);
    svd.pseudo_inverse(tol)
        .map_err(|_| RedundancyError::NoConvergence)
}

/// An orthonormal basis of the null space of `J` as columns (n × (n − rank)): the joint
/// velocities that leave the task still. Each column is signed so that its largest entry is
/// positive.
///
/// ```
/// use nalgebra::DMatrix;
/// let j = DMatrix::from_row_slice(2, 3, &[1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
/// let n = kinc_analysis::redundancy::null_space(&j);
/// assert_eq!(n.shape(), (3, 1));
/// assert!((&j * &n).norm() < 1e-15);
/// ```
pub fn null_space(j: &DMatrix<f64>) -> DMatrix<f64> {
    let n = j.ncols();
    if j.iter().any(|v| !v.is_finite()) {
        return DMatrix::zeros(n, 0);
    }
    // I − VᵣVᵣᵀ projects onto the null space; its eigenvalues are 0 and 1, well separated.
    let projector = null_space_projector(j);
    let Some(eigen) = nalgebra::linalg::SymmetricEigen::try_new(
        projector,
        tolerance::DECOMPOSITION,
        tolerance::DECOMPOSITION_ITERATIONS,
    ) else {
        return DMatrix::zeros(n, 0);
    };
    let columns: Vec<DVector<f64>> = (0..n)
        .filter(|&i| eigen.eigenvalues[i] > 0.5)
        .map(|i| {
            let mut v = eigen.eigenvectors.column(i).into_owned();
            conditioning::orient(&mut v);
            v
        })
        .collect();
    if columns.is_empty() {
        DMatrix::zeros(n, 0)
    } else {
        DMatrix::from_columns(&columns)
    }
}

/// The null-space projector `I − J⁺J` (n×n): it removes from a joint velocity the part that
/// would move the task.
///
/// ```
/// use nalgebra::{DMatrix, DVector};
/// let j = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
/// let p = kinc_analysis::redundancy::null_space_projector(&j);
/// let qdot = &p * DVector::from_vec(vec![1.0, 0.0]);
/// assert!((qdot[0] - 0.5).abs() < 1e-15 && (qdot[1] + 0.5).abs() < 1e-15);
/// ```
pub fn null_space_projector(j: &DMatrix<f64>) -> DMatrix<f64> {
    let n = j.ncols();
    match pseudoinverse(j) {
        Ok(p) => {
            let mut projector = DMatrix::identity(n, n) - p * j;
            projector = (&projector + projector.transpose()) * 0.5;
            projector
        }
        Err(_) => DMatrix::zeros(n, n),
    }
}

/// The joint velocity `q̇ = J#ṙ + (I − J#J)q̇₀` that makes task velocity `ṙ` and, among all
/// that do, follows the secondary joint velocity `q̇₀` (for instance a gradient that keeps
/// joints away from their limits) as closely as possible.
///
/// ```
/// use nalgebra::{DMatrix, DVector};
/// let j = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
/// // Gaze 0.2 rad to the left while the secondary objective asks the base to stay still.
/// let q = kinc_analysis::redundancy::resolve(&j, &[0.2], &[-0.1, 0.1]).unwrap();
/// assert!((q[0] + q[1] - 0.2).abs() < 1e-15);   // the task is met
/// assert!((q[0] - 0.0).abs() < 1e-15);           // and the base does not move
/// ```
pub fn resolve(
    j: &DMatrix<f64>,
    task_velocity: &[f64],
    secondary: &[f64],
) -> Result<DVector<f64>, RedundancyError> {
    let (m, n) = j.shape();
    if task_velocity.len() != m {
        return Err(RedundancyError::WrongLength {
            what: "task velocity",
            expected: m,
            got: task_velocity.len(),
        });
    }
    if secondary.len() != n {
        return Err(RedundancyError::WrongLength {
            what: "secondary joint velocity",
            expected: n,
            got: secondary.len(),
        });
    }
    if task_velocity
        .iter()
        .chain(secondary)
        .any(|v| !v.is_finite())
    {
        return Err(RedundancyError::NotFinite);
    }
    let pinv = right_pseudoinverse(j)?;
    let rdot = DVector::from_column_slice(task_velocity);
    let q0 = DVector::from_column_slice(secondary);
    let projector = DMatrix::identity(n, n) - &pinv * j;
    Ok(&pinv * rdot + projector * q0)
}

/// How [`joint_velocity`] inverted the task Jacobian.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Inversion {
    /// `J` is square and regular: `q̇ = J⁻¹v` (Equation 4.19).
    Inverse,
    /// `J` has fewer rows than columns and full row rank: `q̇ = J#v` with the right
    /// pseudoinverse `J# = Jᵀ(JJᵀ)⁻¹` (Equation 4.28), the smallest `q̇` that makes `v`.
    RightPseudoinverse,
    /// `J` has lost rank, or has more rows than columns: the damped pseudoinverse
    /// `q̇ = Jᵀ(JJᵀ + λ²I)⁻¹v`, which makes `v` only approximately (see
    /// [`JointVelocity::achieved`]) but stays bounded.
    Damped {
        /// `λ` ([`tolerance::VELOCITY_DAMPING`]).
        damping: f64,
    },
}

/// The joint velocity for a task velocity ([`joint_velocity`]).
#[derive(Debug, Clone, PartialEq)]
pub struct JointVelocity {
    /// `q̇`, one entry per joint variable.
    pub qdot: DVector<f64>,
    /// How `J` was inverted.
    pub inversion: Inversion,
    /// The task velocity `Jq̇` this joint velocity makes (the one asked for, but for
    /// [`Inversion::Damped`]).
    pub achieved: DVector<f64>,
}

/// The joint velocity that makes task velocity `v` (Equation 4.19, exercise 5(a)i): `J⁻¹v`
/// where `J` is square and regular, `J#v` where it is redundant (fewer rows than columns,
/// full row rank), and the damped pseudoinverse otherwise.
///
/// ```
/// use kinc_analysis::redundancy::{Inversion, joint_velocity};
/// use nalgebra::DMatrix;
/// let j = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
/// let q = joint_velocity(&j, &[1.0, 0.0]).unwrap();
/// assert_eq!(q.inversion, Inversion::Inverse);
/// assert!((q.qdot[1] + 0.5).abs() < 1e-15);
/// let singular = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 0.0, 0.0]);
/// let q = joint_velocity(&singular, &[0.0, 1.0]).unwrap();
/// assert!(matches!(q.inversion, Inversion::Damped { .. }));
/// assert!(q.qdot.norm() < 1e-12); // no joint velocity moves the tip along y here
/// ```
pub fn joint_velocity(
    j: &DMatrix<f64>,
    task_velocity: &[f64],
) -> Result<JointVelocity, RedundancyError> {
    check_finite(j)?;
    let (m, n) = j.shape();
    if task_velocity.len() != m {
        return Err(RedundancyError::WrongLength {
            what: "task velocity",
            expected: m,
            got: task_velocity.len(),
        });
    }
    if task_velocity.iter().any(|v| !v.is_finite()) {
        return Err(RedundancyError::NotFinite);
    }
    let v = DVector::from_column_slice(task_velocity);
    let sigma = j.singular_values();
    let rank = sigma.iter().filter(|&&s| s > zero(&sigma)).count();
    let exact = if rank < m {
        None
    } else if m == n {
        j.clone()
            .lu()
            .solve(&v)
            .map(|qdot| (qdot, Inversion::Inverse))
    } else if m < n {
        right_pseudoinverse(j)
            .ok()
            .map(|pinv| (pinv * &v, Inversion::RightPseudoinverse))
    } else {
        None
    };
    let (qdot, inversion) = match exact {
        Some(found) => found,
        None => {
            let damping = tolerance::VELOCITY_DAMPING;
            let damped = j * j.transpose() + DMatrix::identity(m, m) * (damping * damping);
            let y = damped
                .cholesky()
                .ok_or(RedundancyError::NoConvergence)?
                .solve(&v);
            (j.transpose() * y, Inversion::Damped { damping })
        }
    };
    let achieved = j * &qdot;
    Ok(JointVelocity {
        qdot,
        inversion,
        achieved,
    })
}

/// Why a redundancy computation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RedundancyError {
    /// An empty Jacobian.
    #[error("the Jacobian is empty")]
    Empty,
    /// A NaN or infinite entry.
    #[error("the input holds a value that is not a finite number")]
    NotFinite,
    /// More task rows than joint variables: no right pseudoinverse.
    #[error(
        "the Jacobian has {rows} rows and {columns} columns; a right pseudoinverse needs no more rows than columns"
    )]
    OverConstrained {
        /// Rows.
        rows: usize,
        /// Columns.
        columns: usize,
    },
    /// `JJᵀ` cannot be inverted: the configuration is singular for the task.
    #[error("the Jacobian has lost rank (a singular configuration): JJᵀ cannot be inverted")]
    Singular,
    /// The weights are not an n×n symmetric positive definite matrix.
    #[error("the weights must be a {columns}×{columns} symmetric positive definite matrix")]
    BadWeights {
        /// n.
        columns: usize,
    },
    /// A vector of the wrong length.
    #[error("the {what} has {got} entries, {expected} expected")]
    WrongLength {
        /// What it is.
        what: &'static str,
        /// Length wanted.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// The chain is not redundant for the task at the starting configuration.
    #[error(
        "the chain is not redundant for the {task} task here ({columns} variables, rank {rank} of {rows} task rows)"
    )]
    NotRedundant {
        /// The task.
        task: TaskSpace,
        /// TaskSpace rows.
        rows: usize,
        /// Variables.
        columns: usize,
        /// Rank of the task Jacobian.
        rank: usize,
    },
    /// The configuration could not be used.
    #[error(transparent)]
    Configuration(#[from] ConditioningError),
    /// A decomposition did not converge.
    #[error("the decomposition did not converge")]
    NoConvergence,
}

/// How [`self_motion`] steps along the manifold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfMotionOptions {
    /// Length of one step in joint space (rad or m).
    pub step: f64,
    /// Most steps taken.
    pub max_steps: usize,
}

impl Default for SelfMotionOptions {
    /// Steps of 0.02, at most 5000 of them.
    fn default() -> Self {
        SelfMotionOptions {
            step: 0.02,
            max_steps: 5000,
        }
    }
}

/// Why tracing stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum SelfMotionEnd {
    /// The path came back to its start: the manifold is a closed loop.
    Closed,
    /// The next step would leave the limits of this variable.
    JointLimit(String),
    /// The task Jacobian lost rank or the corrector did not converge.
    Singular,
    /// [`SelfMotionOptions::max_steps`] were taken.
    MaxSteps,
}

/// A path on the self-motion manifold: configurations that all put the task where it is at the
/// first one.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotion {
    /// The configurations, in order, starting with the given one. Angles are not wrapped, so
    /// the path is continuous.
    pub configurations: Vec<Vec<f64>>,
    /// The task pose held fixed (the tip in the chain's base frame at the first configuration).
    pub target: Frame,
    /// Largest task error along the path (m, or rad for orientation rows).
    pub max_error: f64,
    /// Why tracing stopped.
    pub end: SelfMotionEnd,
}

impl SelfMotion {
    /// The endpoint drift along the path: the largest task error of any of its
    /// configurations against [`SelfMotion::target`], evaluated afresh by forward kinematics
    /// (m, or rad for orientation rows).
    ///
    /// ```
    /// use kinc_analysis::{conditioning::TaskSpace, redundancy};
    /// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_3r.yaml")).unwrap();
    /// let model = kinc::front::load_str("planar_3r.yaml", &text).model.unwrap();
    /// let chain = model.main_chain().unwrap();
    /// let path = redundancy::self_motion(&chain, &[0.5, 1.0, 1.0], TaskSpace::Planar, Default::default()).unwrap();
    /// assert!(path.drift(&chain, TaskSpace::Planar) < 1e-9);
    /// ```
    pub fn drift(&self, chain: &Chain, task: TaskSpace) -> f64 {
        self.configurations
            .iter()
            .map(|q| task_error(chain, q, &self.target, task).norm())
            .fold(0.0, f64::max)
    }
}

/// Traces the self-motion manifold through `q0` (Section 4.8, Figure 4.25): steps along the
/// null space of the task Jacobian, keeping the direction of travel, and pulls each step back
/// onto the task with Newton iterations, until the path closes, meets a joint limit or a
/// singularity, or `max_steps` are taken.
///
/// ```
/// use kinc_analysis::{conditioning::TaskSpace, redundancy::{self, SelfMotionEnd}};
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_3r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_3r.yaml", &text).model.unwrap();
/// let chain = model.main_chain().unwrap();
/// let path = redundancy::self_motion(&chain, &[0.5, 1.0, 1.0], TaskSpace::Planar, Default::default()).unwrap();
/// assert_eq!(path.end, SelfMotionEnd::Closed);
/// assert!(path.max_error < 1e-9);
/// ```
pub fn self_motion(
    chain: &Chain,
    q0: &[f64],
    task: TaskSpace,
    options: SelfMotionOptions,
) -> Result<SelfMotion, RedundancyError> {
    conditioning::check_configuration(chain, q0)?;
    let step = if options.step.is_finite() && options.step > 0.0 {
        options.step
    } else {
        SelfMotionOptions::default().step
    };
    let target = eval::fk(chain, q0);
    let j0 = task.select(&eval::jacobian(chain, q0))?;
    let basis = null_space(&j0);
    let sigma = j0.singular_values();
    let rank = sigma.iter().filter(|&&s| s > zero(&sigma)).count();
    if basis.ncols() == 0 || rank < j0.nrows() {
        return Err(RedundancyError::NotRedundant {
            task,
            rows: j0.nrows(),
            columns: j0.ncols(),
            rank,
        });
    }
    let mut direction: DVector<f64> = basis.column(0).into_owned();
    let mut q = DVector::from_column_slice(q0);
    let mut path = vec![q0.to_vec()];
    let mut max_error = 0.0f64;
    let mut travelled = 0.0;
    let end = loop {
        if path.len() > options.max_steps {
            break SelfMotionEnd::MaxSteps;
        }
        let j = task.select(&eval::jacobian(chain, q.as_slice()))?;
        let basis = null_space(&j);
        if basis.ncols() == 0 {
            break SelfMotionEnd::Singular;
        }
        // Keep going the way we were going: project the last direction into the null space.
        let mut next = &basis * (basis.transpose() * &direction);
        if next.norm() < tolerance::NULL_DIRECTION {
            next = basis.column(0).into_owned();
            if next.dot(&direction) < 0.0 {
                next.neg_mut();
            }
        }
        direction = next.normalize();
        let mut trial = &q + &direction * step;
        let Some(error) = correct(chain, &mut trial, &target, task) else {
            break SelfMotionEnd::Singular;
        };
        if let Some(v) = chain.variables.iter().enumerate().find_map(|(i, v)| {
            let outside = v
                .lower
                .is_some_and(|lo| trial[i] < lo - tolerance::LIMIT_SLACK)
                || v.upper
                    .is_some_and(|hi| trial[i] > hi + tolerance::LIMIT_SLACK);
            outside.then_some(v)
        }) {
            break SelfMotionEnd::JointLimit(v.name.clone());
        }
        travelled += (&trial - &q).norm();
        max_error = max_error.max(error);
        q = trial;
        path.push(q.as_slice().to_vec());
        if travelled > 4.0 * step && wrapped_distance(chain, q.as_slice(), q0) < 0.75 * step {
            break SelfMotionEnd::Closed;
        }
    };
    Ok(SelfMotion {
        configurations: path,
        target,
        max_error,
        end,
    })
}

/// Joint-space distance with rotational differences taken modulo 2π.
fn wrapped_distance(chain: &Chain, a: &[f64], b: &[f64]) -> f64 {
    use std::f64::consts::{PI, TAU};
    chain
        .variables
        .iter()
        .zip(a.iter().zip(b))
        .map(|(v, (x, y))| {
            let d = x - y;
            let d = if v.is_rotational() {
                (d + PI).rem_euclid(TAU) - PI
            } else {
                d
            };
            d * d
        })
        .sum::<f64>()
        .sqrt()
}

/// The task error (target minus current, in task rows) at `q`.
fn task_error(chain: &Chain, q: &[f64], target: &Frame, task: TaskSpace) -> DVector<f64> {
    let pose = eval::fk(chain, q);
    let dp = target.translation - pose.translation;
    let rotation = target.rotation * pose.rotation.transpose();
    let dw: Vector3<f64> = nalgebra::Rotation3::from_matrix_unchecked(rotation).scaled_axis();
    let full = [dp.x, dp.y, dp.z, dw.x, dw.y, dw.z];
    DVector::from_iterator(task.rows().len(), task.rows().iter().map(|&r| full[r]))
}

/// Newton iterations `q ← q + J⁺e` until the task error is below
/// [`tolerance::SELF_MOTION_CONVERGED`]; returns the final error,
/// or `None` when they do not converge.
fn correct(chain: &Chain, q: &mut DVector<f64>, target: &Frame, task: TaskSpace) -> Option<f64> {
    for _ in 0..50 {
        let e = task_error(chain, q.as_slice(), target, task);
        if e.norm() < tolerance::SELF_MOTION_CONVERGED {
            return Some(e.norm());
        }
        let j = task.select(&eval::jacobian(chain, q.as_slice())).ok()?;
        let dq = right_pseudoinverse(&j).ok()? * e;
        *q += dq;
        if q.iter().any(|v| !v.is_finite()) {
            return None;
        }
    }
    let e = task_error(chain, q.as_slice(), target, task).norm();
    (e < tolerance::SELF_MOTION_ACCEPT).then_some(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::chain;

    #[test]
    fn null_space_of_3r_is_the_seed_direction() {
        let chain = chain("planar_3r");
        let q = [0.4, 1.1, -0.7];
        let j = TaskSpace::Planar
            .select(&eval::jacobian(&chain, &q))
            .expect("6 rows");
        let n = null_space(&j);
        assert_eq!(n.ncols(), 1);
        let (s2, s3, s23) = (q[1].sin(), q[2].sin(), (q[1] + q[2]).sin());
        let seed = DVector::from_vec(vec![s3, -s3 - s23, s2 + s23]).normalize();
        assert!((n.column(0).dot(&seed).abs() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn projector_and_resolve() {
        let chain = chain("planar_3r");
        let q = [0.4, 1.1, -0.7];
        let j = TaskSpace::Planar
            .select(&eval::jacobian(&chain, &q))
            .expect("6 rows");
        let p = null_space_projector(&j);
        assert!((&j * &p).norm() < 1e-12);
        assert!((&p * &p - &p).norm() < 1e-12);
        let qdot = resolve(&j, &[0.1, -0.2], &[1.0, 2.0, 3.0]).expect("full rank");
        assert!((&j * &qdot - DVector::from_vec(vec![0.1, -0.2])).norm() < 1e-12);
        assert!(resolve(&j, &[0.1], &[1.0, 2.0, 3.0]).is_err());
        // The pseudoinverse is the minimum-norm solution: it has no null-space component.
        let pinv = right_pseudoinverse(&j).expect("full rank");
        assert!((p * pinv).norm() < 1e-12);
    }

    #[test]
    fn over_constrained_and_singular_are_errors() {
        let tall = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
        assert!(matches!(
            right_pseudoinverse(&tall),
            Err(RedundancyError::OverConstrained { .. })
        ));
        let chain = chain("planar_2r");
        let j = TaskSpace::Planar
            .select(&eval::jacobian(&chain, &[0.2, 0.0]))
            .expect("6 rows");
        assert_eq!(right_pseudoinverse(&j), Err(RedundancyError::Singular));
        assert!(self_motion(&chain, &[0.2, 1.0], TaskSpace::Planar, Default::default()).is_err());
    }

    #[test]
    fn self_motion_holds_the_tip() {
        let chain = chain("planar_3r");
        let q0 = [0.2, 0.8, 0.9];
        let path =
            self_motion(&chain, &q0, TaskSpace::Planar, Default::default()).expect("redundant");
        assert_eq!(path.end, SelfMotionEnd::Closed);
        assert!(path.configurations.len() > 50);
        let tip = eval::fk(&chain, &q0).translation;
        for q in &path.configurations {
            let p = eval::fk(&chain, q).translation;
            assert!((p - tip).xy().norm() < 1e-9);
        }
    }
}
