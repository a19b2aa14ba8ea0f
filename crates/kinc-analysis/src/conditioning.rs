//! Kinematic conditioning (seed chapter, Section 4.7): how well a mechanism turns joint
//! velocities into Cartesian velocities and joint torques into endpoint forces.
//!
//! Everything here works on a Jacobian given as a [`DMatrix`], so it serves the evaluator's
//! [`kinc::eval::jacobian`] and generated `SMatrix<f64, 6, N>` Jacobians alike (convert with
//! `DMatrix::from_column_slice(6, N, j.as_slice())`). A [`TaskSpace`] picks the rows that matter: the
//! full pose, the tip position, or the `x`, `y` rows of a planar mechanism.
//!
//! For the task Jacobian `J` (m×n), [`Conditioning`] gives the eigenvalues and eigenvectors of
//! `JJᵀ`, the manipulability (`|det J|` when square, `√det(JJᵀ)` otherwise), the condition
//! number, the velocity ellipsoid (axes along the eigenvectors, lengths `√λᵢ`, Equation 4.20),
//! the force ellipsoid (same axes, lengths `1/√λᵢ`, Equation 4.22), joint torques for an
//! endpoint force (`τ = Jᵀf`, Equation 4.21) and encoder resolution projected to Cartesian
//! space.
//!
//! # Example
//!
//! The planar 2R arm of exercise 5 at `θ = (π/4, π/2)`: `JJᵀ` has eigenvalues `(3 ± √5)/2`.
//!
//! ```
//! use kinc_analysis::conditioning::{Conditioning, TaskSpace};
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! assert_eq!(TaskSpace::default_for(&chain), TaskSpace::Planar);
//! let q = [std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2];
//! let c = Conditioning::at(&chain, &q, TaskSpace::Planar).unwrap();
//! assert!((c.eigenvalues[0] - (3.0 + 5f64.sqrt()) / 2.0).abs() < 1e-12);
//! assert!((c.eigenvalues[1] - (3.0 - 5f64.sqrt()) / 2.0).abs() < 1e-12);
//! assert!((c.manipulability() - 1.0).abs() < 1e-12); // l1 l2 sin θ2
//! ```

use crate::tolerance;
use kinc::chain::Chain;
use kinc::eval;
use kinc::ik::geometry;
use nalgebra::{DMatrix, DVector, Vector3};
use std::fmt;
use std::str::FromStr;

/// Which rows of the 6×n geometric Jacobian a task constrains.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TaskSpace {
    /// Position and orientation of the tip: all six rows (`x, y, z, ωx, ωy, ωz`).
    Pose,
    /// Position of the tip: the three linear rows (`x, y, z`).
    Position,
    /// Position of the tip in the base `x`-`y` plane: rows `x, y` (the seed's planar arms).
    Planar,
    /// The tip's heading about the base `z` axis: the one row `ωz`. For a camera frame of
    /// Roger this is the gaze direction of exercise 10, `θ_gaze = θ_base + θ_eye`.
    Gaze,
    /// Rows chosen by name (`x,y,wz`), in the order given.
    Rows(TaskRows),
}

/// Names of the six rows of the geometric Jacobian.
pub const ROW_NAMES: [&str; 6] = ["x", "y", "z", "wx", "wy", "wz"];

/// Rows of the geometric Jacobian chosen by the user: each of `0..6` at most once, in the
/// order given (what `x,y,wz` reads as).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TaskRows {
    rows: [usize; 6],
    len: usize,
}

impl TaskRows {
    /// The rows as indices into [`ROW_NAMES`].
    pub fn as_slice(&self) -> &[usize] {
        &self.rows[..self.len]
    }
}

impl TaskSpace {
    /// The task spaces with a name.
    pub const ALL: [TaskSpace; 4] = [
        TaskSpace::Pose,
        TaskSpace::Position,
        TaskSpace::Planar,
        TaskSpace::Gaze,
    ];

    /// The rows of the 6×n geometric Jacobian the task keeps.
    ///
    /// ```
    /// use kinc_analysis::conditioning::TaskSpace;
    /// assert_eq!(TaskSpace::Planar.rows(), &[0, 1]);
    /// assert_eq!(TaskSpace::Pose.rows().len(), 6);
    /// let rows: TaskSpace = "y,wz".parse().unwrap();
    /// assert_eq!(rows.rows(), &[1, 5]);
    /// ```
    pub fn rows(&self) -> &[usize] {
        match self {
            TaskSpace::Pose => &[0, 1, 2, 3, 4, 5],
            TaskSpace::Position => &[0, 1, 2],
            TaskSpace::Planar => &[0, 1],
            TaskSpace::Gaze => &[5],
            TaskSpace::Rows(rows) => rows.as_slice(),
        }
    }

    /// Names of the task's rows (`x`, `y`, `z`, `wx`, `wy`, `wz`).
    ///
    /// ```
    /// assert_eq!(kinc_analysis::conditioning::TaskSpace::Position.row_names(), ["x", "y", "z"]);
    /// ```
    pub fn row_names(&self) -> Vec<&'static str> {
        self.rows().iter().map(|&r| ROW_NAMES[r]).collect()
    }

    /// The task space's name: `pose`, `position`, `planar`, `gaze`, or its rows (`x,wz`):
    /// what [`FromStr`] reads.
    ///
    /// ```
    /// use kinc_analysis::conditioning::TaskSpace;
    /// assert_eq!(TaskSpace::Planar.name(), "planar");
    /// assert_eq!("x,wz".parse::<TaskSpace>().unwrap().name(), "x,wz");
    /// ```
    pub fn name(&self) -> String {
        match self {
            TaskSpace::Pose => "pose".into(),
            TaskSpace::Position => "position".into(),
            TaskSpace::Planar => "planar".into(),
            TaskSpace::Gaze => "gaze".into(),
            TaskSpace::Rows(_) => self.row_names().join(","),
        }
    }

    /// The task's rows of a 6×n geometric Jacobian.
    ///
    /// ```
    /// use kinc_analysis::conditioning::TaskSpace;
    /// let j = nalgebra::DMatrix::from_fn(6, 2, |r, c| (10 * r + c) as f64);
    /// let planar = TaskSpace::Planar.select(&j).unwrap();
    /// assert_eq!(planar.shape(), (2, 2));
    /// assert_eq!(planar[(1, 1)], 11.0);
    /// ```
    pub fn select(&self, jacobian: &DMatrix<f64>) -> Result<DMatrix<f64>, ConditioningError> {
        if jacobian.nrows() != 6 {
            return Err(ConditioningError::NotGeometric {
                rows: jacobian.nrows(),
            });
        }
        Ok(jacobian.select_rows(self.rows()))
    }

    /// The task a chain is analysed for when none is named: [`TaskSpace::Planar`] for planar chains
    /// ([`is_planar`]), [`TaskSpace::Pose`] for chains with six or more variables, and
    /// [`TaskSpace::Position`] otherwise.
    ///
    /// ```
    /// use kinc_analysis::conditioning::TaskSpace;
    /// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5e.yaml")).unwrap();
    /// let model = kinc::front::load_str("ur5e.yaml", &text).model.unwrap();
    /// assert_eq!(TaskSpace::default_for(&model.main_chain().unwrap()), TaskSpace::Pose);
    /// ```
    pub fn default_for(chain: &Chain) -> TaskSpace {
        if is_planar(chain) {
            TaskSpace::Planar
        } else if chain.dof() >= 6 {
            TaskSpace::Pose
        } else {
            TaskSpace::Position
        }
    }
}

impl fmt::Display for TaskSpace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for TaskSpace {
    type Err = ConditioningError;

    /// Parses `pose`, `position`, `planar`, `gaze`, or comma-separated row names (`x,y`,
    /// `z,wx`). Rows that are exactly those of a named task are that task (`x,y` is `planar`,
    /// `wz` is `gaze`).
    fn from_str(s: &str) -> Result<TaskSpace, ConditioningError> {
        if let Some(named) = TaskSpace::ALL.into_iter().find(|t| t.name() == s) {
            return Ok(named);
        }
        let mut rows = TaskRows {
            rows: [0; 6],
            len: 0,
        };
        for part in s.split(',').map(str::trim) {
            let Some(row) = ROW_NAMES.iter().position(|&name| name == part) else {
                return Err(ConditioningError::UnknownTask {
                    name: s.to_string(),
                });
            };
            if rows.as_slice().contains(&row) {
                return Err(ConditioningError::RepeatedTaskRow {
                    row: ROW_NAMES[row],
                });
            }
            rows.rows[rows.len] = row;
            rows.len += 1;
        }
        Ok(TaskSpace::ALL
            .into_iter()
            .find(|t| t.rows() == rows.as_slice())
            .unwrap_or(TaskSpace::Rows(rows)))
    }
}

/// Whether a chain moves its tip in the base `x`-`y` plane only: every revolute joint turns
/// about an axis parallel to the base `z` axis and every prismatic joint slides perpendicular to
/// it (the seed's planar mechanisms: 1R, 2R, 3R, 2P, PR and Roger's arms), within kinc's
/// tolerance for parallel axes ([`kinc::ik::geometry::moves_in_plane`], the test the planar IK
/// classes use).
///
/// Joint axes are compared at `q = 0`; rotations about parallel axes keep them parallel, so
/// the answer holds at every configuration.
///
/// ```
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_3r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_3r.yaml", &text).model.unwrap();
/// assert!(kinc_analysis::conditioning::is_planar(&model.main_chain().unwrap()));
/// ```
pub fn is_planar(chain: &Chain) -> bool {
    let axes = geometry::zero_axes(chain);
    !axes.is_empty() && geometry::moves_in_plane(axes, &Vector3::z())
}

/// Checks that `q` has one finite value per chain variable.
pub(crate) fn check_configuration(chain: &Chain, q: &[f64]) -> Result<(), ConditioningError> {
    if q.len() != chain.dof() {
        return Err(ConditioningError::WrongVariableCount {
            chain: chain.label(),
            expected: chain.dof(),
            got: q.len(),
        });
    }
    if let Some(index) = q.iter().position(|v| !v.is_finite()) {
        return Err(ConditioningError::NotFinite {
            what: format!(
                "joint value {} (`{}`)",
                index + 1,
                chain.variables[index].name
            ),
        });
    }
    Ok(())
}

/// One principal axis of an ellipsoid: a unit direction in task space and a half-length.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Unit direction, one entry per task row. Its sign is chosen so that its largest entry
    /// is positive.
    pub direction: DVector<f64>,
    /// Half-length along the direction; `f64::INFINITY` for an unbounded force axis at a
    /// singularity.
    pub length: f64,
}

/// Conditioning of a task Jacobian `J` (m task rows × n joint variables).
#[derive(Debug, Clone, PartialEq)]
pub struct Conditioning {
    /// The task Jacobian analysed.
    pub jacobian: DMatrix<f64>,
    /// Singular values of `J`, descending (`min(m, n)` of them).
    pub singular_values: Vec<f64>,
    /// Eigenvalues of `JJᵀ`, descending, never negative (`m` of them). Those past the rank are
    /// exactly zero.
    pub eigenvalues: Vec<f64>,
    /// Unit eigenvectors of `JJᵀ` as columns (m×m), in the order of
    /// [`Conditioning::eigenvalues`].
    pub eigenvectors: DMatrix<f64>,
    /// Numerical rank of `J`: singular values above [`Conditioning::tolerance`].
    pub rank: usize,
    /// Singular values at or below this are taken as zero: `1e-10 · max(1, σ₁)`.
    pub tolerance: f64,
}

impl Conditioning {
    /// Analyses a task Jacobian (any m×n with m, n ≥ 1 and finite entries).
    ///
    /// ```
    /// use kinc_analysis::conditioning::Conditioning;
    /// let j = nalgebra::DMatrix::from_row_slice(1, 2, &[1.0, 1.0]); // exercise 10's gaze task
    /// let c = Conditioning::new(&j).unwrap();
    /// assert_eq!(c.eigenvalues, vec![2.0]);
    /// assert!((c.manipulability() - 2f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn new(jacobian: &DMatrix<f64>) -> Result<Conditioning, ConditioningError> {
        let (m, n) = jacobian.shape();
        if m == 0 || n == 0 {
            return Err(ConditioningError::Empty {
                rows: m,
                columns: n,
            });
        }
        if jacobian.iter().any(|v| !v.is_finite()) {
            return Err(ConditioningError::NotFinite {
                what: "the Jacobian".into(),
            });
        }
        let svd = nalgebra::linalg::SVD::try_new(
            jacobian.clone(),
            false,
            false,
            tolerance::DECOMPOSITION,
            tolerance::DECOMPOSITION_ITERATIONS,
        )
        .ok_or(ConditioningError::NoConvergence)?;
        let singular_values: Vec<f64> = svd.singular_values.iter().copied().collect();
        let largest = singular_values.first().copied().unwrap_or(0.0);
        let zero = tolerance::zero_singular_value(largest);
        let rank = singular_values.iter().filter(|&&s| s > zero).count();

        let jjt = jacobian * jacobian.transpose();
        let eigen = nalgebra::linalg::SymmetricEigen::try_new(
            jjt,
            tolerance::DECOMPOSITION,
            tolerance::DECOMPOSITION_ITERATIONS,
        )
        .ok_or(ConditioningError::NoConvergence)?;
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
        let eigenvalues: Vec<f64> = order
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                if i < rank {
                    eigen.eigenvalues[k].max(0.0)
                } else {
                    0.0
                }
            })
            .collect();
        let mut eigenvectors = DMatrix::zeros(m, m);
        for (i, &k) in order.iter().enumerate() {
            let mut v = eigen.eigenvectors.column(k).into_owned();
            orient(&mut v);
            eigenvectors.set_column(i, &v);
        }
        Ok(Conditioning {
            jacobian: jacobian.clone(),
            singular_values,
            eigenvalues,
            eigenvectors,
            rank,
            tolerance: zero,
        })
    }

    /// Analyses a chain at configuration `q` for a task, from the evaluator's Jacobian.
    ///
    /// ```
    /// use kinc_analysis::conditioning::{Conditioning, TaskSpace};
    /// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
    /// let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
    /// let chain = model.main_chain().unwrap();
    /// let c = Conditioning::at(&chain, &[0.3, 0.0], TaskSpace::Planar).unwrap(); // elbow straight
    /// assert!(c.is_singular() && c.condition_number().is_infinite());
    /// assert!(Conditioning::at(&chain, &[0.3], TaskSpace::Planar).is_err()); // one value short
    /// ```
    pub fn at(
        chain: &Chain,
        q: &[f64],
        task: TaskSpace,
    ) -> Result<Conditioning, ConditioningError> {
        check_configuration(chain, q)?;
        if chain.dof() == 0 {
            return Err(ConditioningError::NoVariables {
                chain: chain.label(),
            });
        }
        Conditioning::new(&task.select(&eval::jacobian(chain, q))?)
    }

    /// Number of task rows `m`.
    pub fn rows(&self) -> usize {
        self.jacobian.nrows()
    }

    /// Number of joint variables `n`.
    pub fn columns(&self) -> usize {
        self.jacobian.ncols()
    }

    /// Whether `J` has lost rank for the task (rank < m): some task velocity cannot be made.
    pub fn is_singular(&self) -> bool {
        self.rank < self.rows()
    }

    /// Whether the chain has more variables than the task has rows and `J` is full rank
    /// (Section 4.8), so it can move without moving the task.
    pub fn is_redundant(&self) -> bool {
        self.columns() > self.rows() && !self.is_singular()
    }

    /// Manipulability: `|det J|` for square `J`, `√det(JJᵀ)` otherwise (zero when `J` has
    /// fewer columns than rows).
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let c = kinc_analysis::conditioning::Conditioning::new(&j).unwrap();
    /// assert_eq!(c.manipulability(), 6.0);
    /// ```
    pub fn manipulability(&self) -> f64 {
        let (m, n) = self.jacobian.shape();
        if m == n {
            self.jacobian.clone().lu().determinant().abs()
        } else if m < n {
            let jjt = &self.jacobian * self.jacobian.transpose();
            jjt.lu().determinant().max(0.0).sqrt()
        } else {
            0.0
        }
    }

    /// The signed determinant `det J` of a square `J` (Equation 4.18: `l₁l₂ sin θ₂` for the
    /// planar 2R arm), `None` otherwise. Its magnitude is the manipulability; its sign tells the
    /// two elbow configurations of a 2R arm apart (positive for `0 < θ₂ < π`), and in general
    /// which side of the singular surface `det J = 0` the configuration is on.
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let c = kinc_analysis::conditioning::Conditioning::new(&j).unwrap();
    /// assert_eq!(c.determinant(), Some(6.0));
    /// let wide = nalgebra::DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
    /// assert_eq!(kinc_analysis::conditioning::Conditioning::new(&wide).unwrap().determinant(), None);
    /// ```
    pub fn determinant(&self) -> Option<f64> {
        let (m, n) = self.jacobian.shape();
        (m == n).then(|| self.jacobian.clone().lu().determinant() + 0.0)
    }

    /// The condition number `σ₁/σₘ` of `J` (≥ 1), or `f64::INFINITY` at a singularity.
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let c = kinc_analysis::conditioning::Conditioning::new(&j).unwrap();
    /// assert!((c.condition_number() - 1.5).abs() < 1e-15);
    /// ```
    pub fn condition_number(&self) -> f64 {
        if self.is_singular() {
            f64::INFINITY
        } else {
            self.singular_values[0] / self.singular_values[self.rows() - 1]
        }
    }

    /// Distance to the nearest singularity: the smallest task singular value `σₘ`, which is the
    /// 2-norm distance from `J` to the nearest Jacobian that has lost rank (zero at a
    /// singularity, and when `J` has fewer columns than rows).
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let c = kinc_analysis::conditioning::Conditioning::new(&j).unwrap();
    /// assert!((c.singularity_distance() - 2.0).abs() < 1e-15);
    /// ```
    pub fn singularity_distance(&self) -> f64 {
        if self.is_singular() {
            0.0
        } else {
            self.singular_values[self.rows() - 1]
        }
    }

    /// The velocity (manipulability) ellipsoid, Equation 4.20: the task velocities reached by
    /// joint velocities `q̇ᵀq̇ ≤ 1`. Axes along the eigenvectors of `JJᵀ`, half-lengths `√λᵢ`,
    /// largest first.
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let axes = kinc_analysis::conditioning::Conditioning::new(&j).unwrap().velocity_ellipsoid();
    /// assert!((axes[0].length - 3.0).abs() < 1e-12 && (axes[0].direction[1] - 1.0).abs() < 1e-12);
    /// ```
    pub fn velocity_ellipsoid(&self) -> Vec<Axis> {
        self.axes(|lambda| lambda.sqrt())
    }

    /// The force ellipsoid, Equation 4.22: the endpoint forces produced by joint torques
    /// `τᵀτ ≤ 1`. Same axes as the velocity ellipsoid, half-lengths `1/√λᵢ` (infinite where
    /// `λᵢ = 0`: at a singularity the structure carries a load along that axis without torque).
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let axes = kinc_analysis::conditioning::Conditioning::new(&j).unwrap().force_ellipsoid();
    /// assert!((axes[0].length - 1.0 / 3.0).abs() < 1e-12);
    /// ```
    pub fn force_ellipsoid(&self) -> Vec<Axis> {
        self.axes(|lambda| {
            if lambda > 0.0 {
                1.0 / lambda.sqrt()
            } else {
                f64::INFINITY
            }
        })
    }

    /// The Cartesian displacement per encoder tick along each principal axis (Section 4.7.2):
    /// a joint resolution of `tick` (rad or m) maps to `√λᵢ · tick` along eigenvector `i`. The
    /// smallest is the direction the joint sensors resolve most finely.
    ///
    /// ```
    /// use kinc_analysis::conditioning::{Conditioning, encoder_tick};
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let res = Conditioning::new(&j).unwrap().encoder_resolution(encoder_tick(8));
    /// assert!((res[1].length - 2.0 * 2.0 * std::f64::consts::PI / 256.0).abs() < 1e-15);
    /// ```
    pub fn encoder_resolution(&self, tick: f64) -> Vec<Axis> {
        self.axes(|lambda| lambda.sqrt() * tick.abs())
    }

    /// Joint torques (or forces) that hold an endpoint force, Equation 4.21: `τ = Jᵀf`, with
    /// one entry of `force` per task row (a wrench `[f; m]` for [`TaskSpace::Pose`]).
    ///
    /// ```
    /// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
    /// let c = kinc_analysis::conditioning::Conditioning::new(&j).unwrap();
    /// let tau = c.joint_torques(&[0.0, -1.0]).unwrap();
    /// assert_eq!(tau.as_slice(), &[-3.0, 0.0]);
    /// assert!(c.joint_torques(&[1.0]).is_err());
    /// ```
    pub fn joint_torques(&self, force: &[f64]) -> Result<DVector<f64>, ConditioningError> {
        if force.len() != self.rows() {
            return Err(ConditioningError::WrongForceLength {
                expected: self.rows(),
                got: force.len(),
            });
        }
        if force.iter().any(|v| !v.is_finite()) {
            return Err(ConditioningError::NotFinite {
                what: "the force".into(),
            });
        }
        Ok(self.jacobian.transpose() * DVector::from_column_slice(force))
    }

    fn axes(&self, length: impl Fn(f64) -> f64) -> Vec<Axis> {
        self.eigenvalues
            .iter()
            .enumerate()
            .map(|(i, &lambda)| Axis {
                direction: self.eigenvectors.column(i).into_owned(),
                length: length(lambda),
            })
            .collect()
    }
}

/// The joint resolution of an encoder with `bits` bits over one turn: `2π / 2^bits` rad per
/// tick (the seed's 8-bit example: `2π/256`).
///
/// ```
/// assert_eq!(kinc_analysis::conditioning::encoder_tick(8), 2.0 * std::f64::consts::PI / 256.0);
/// ```
pub fn encoder_tick(bits: u32) -> f64 {
    std::f64::consts::TAU / 2f64.powi(bits.min(1023) as i32)
}

/// Flips `v` so that its entry of largest magnitude is positive, for reproducible output.
pub(crate) fn orient(v: &mut DVector<f64>) {
    let mut best = 0.0f64;
    let mut sign = 1.0;
    for &x in v.iter() {
        if x.abs() > best + tolerance::TIE {
            best = x.abs();
            sign = x.signum();
        }
    }
    if sign < 0.0 {
        v.neg_mut();
    }
    for x in v.iter_mut() {
        *x += 0.0; // no negative zeros
    }
}

/// Why conditioning could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ConditioningError {
    /// The configuration has the wrong number of values.
    #[error("chain {chain} has {expected} joint variable{}, but {got} value{} were given", plural(*expected), plural(*got))]
    WrongVariableCount {
        /// The chain, as `base:tip`.
        chain: String,
        /// Its number of variables.
        expected: usize,
        /// The number of values given.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("{what} is not a finite number")]
    NotFinite {
        /// What was not finite.
        what: String,
    },
    /// The chain has no joint variables to analyse.
    #[error("chain {chain} has no moving joints")]
    NoVariables {
        /// The chain, as `base:tip`.
        chain: String,
    },
    /// A task Jacobian with no rows or no columns.
    #[error("the Jacobian is {rows}×{columns}; it needs at least one row and one column")]
    Empty {
        /// Rows given.
        rows: usize,
        /// Columns given.
        columns: usize,
    },
    /// TaskSpace rows were asked of a matrix that is not a 6×n geometric Jacobian.
    #[error("a geometric Jacobian has 6 rows, this one has {rows}")]
    NotGeometric {
        /// Rows given.
        rows: usize,
    },
    /// The endpoint force has the wrong number of entries.
    #[error("the task has {expected} row{}, but the force has {got} entr{}", plural(*expected), if *got == 1 { "y" } else { "ies" })]
    WrongForceLength {
        /// TaskSpace rows.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// An unknown task name.
    #[error(
        "unknown task `{name}` (expected pose, position, planar, gaze, or rows from x, y, z, wx, wy, wz such as x,y)"
    )]
    UnknownTask {
        /// The name given.
        name: String,
    },
    /// A task row named twice.
    #[error("the task names row {row} twice")]
    RepeatedTaskRow {
        /// The row.
        row: &'static str,
    },
    /// The eigen or singular value decomposition did not converge.
    #[error("the decomposition of the Jacobian did not converge")]
    NoConvergence,
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::model;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    #[test]
    fn planar_2r_matches_the_seed() {
        let model = model("planar_2r");
        let chain = model.main_chain().expect("chain");
        let c = Conditioning::at(&chain, &[FRAC_PI_4, FRAC_PI_2], TaskSpace::Planar).expect("ok");
        let s5 = 5f64.sqrt();
        assert!((c.eigenvalues[0] - (3.0 + s5) / 2.0).abs() < 1e-12);
        assert!((c.eigenvalues[1] - (3.0 - s5) / 2.0).abs() < 1e-12);
        // Eigenvectors of JJᵀ diagonalise it.
        let jjt = &c.jacobian * c.jacobian.transpose();
        for i in 0..2 {
            let v = c.eigenvectors.column(i);
            assert!((&jjt * v - v * c.eigenvalues[i]).norm() < 1e-12);
        }
        // |det J| = l1 l2 |sin θ2|; condition number λ1/λ2 under the square root.
        assert!((c.manipulability() - 1.0).abs() < 1e-12);
        let expected = ((3.0 + s5) / (3.0 - s5)).sqrt();
        assert!((c.condition_number() - expected).abs() < 1e-12);
        let v = c.velocity_ellipsoid();
        let f = c.force_ellipsoid();
        for (a, b) in v.iter().zip(&f) {
            assert!((a.length * b.length - 1.0).abs() < 1e-12);
            assert_eq!(a.direction, b.direction);
        }
    }

    #[test]
    fn singular_configurations_give_no_nan() {
        let model = model("planar_2r");
        let chain = model.main_chain().expect("chain");
        for q2 in [0.0, PI, -PI] {
            let c = Conditioning::at(&chain, &[0.7, q2], TaskSpace::Planar).expect("ok");
            assert!(c.is_singular());
            assert_eq!(c.singularity_distance(), 0.0);
            assert!(c.manipulability() < 1e-12);
            assert!(c.eigenvalues.iter().all(|v| v.is_finite()));
            assert!(c.force_ellipsoid()[1].length.is_infinite());
            assert_eq!(c.velocity_ellipsoid()[1].length, 0.0);
        }
        // A 2-DOF arm cannot make a 6-D pose velocity: singular everywhere, but no NaN.
        let c = Conditioning::at(&chain, &[0.7, 1.0], TaskSpace::Pose).expect("ok");
        assert_eq!(c.rank, 2);
        assert!(c.is_singular() && c.manipulability() == 0.0);
        assert!(c.eigenvalues.iter().all(|v| v.is_finite() && *v >= 0.0));
    }

    #[test]
    fn bad_input_is_an_error() {
        let model = model("planar_2r");
        let chain = model.main_chain().expect("chain");
        let err = Conditioning::at(&chain, &[0.0, 0.0, 0.0], TaskSpace::Planar)
            .expect_err("three values");
        assert_eq!(
            err.to_string(),
            "chain base:tool has 2 joint variables, but 3 values were given"
        );
        assert!(Conditioning::at(&chain, &[f64::NAN, 0.0], TaskSpace::Planar).is_err());
        assert!(Conditioning::new(&DMatrix::zeros(0, 3)).is_err());
        assert!("twist".parse::<TaskSpace>().is_err());
        assert_eq!("position".parse::<TaskSpace>(), Ok(TaskSpace::Position));
    }

    #[test]
    fn planar_detection() {
        for (name, planar) in [
            ("planar_1r", true),
            ("planar_2r", true),
            ("planar_3r", true),
            ("planar_2p", true),
            ("planar_pr", true),
            ("roger", true),
            ("ur5e", false),
            ("puma560", false),
        ] {
            let chain = model(name).main_chain().expect("chain");
            assert_eq!(is_planar(&chain), planar, "{name}");
        }
    }

    #[test]
    fn redundant_3r_has_a_well_defined_manipulability() {
        let chain = model("planar_3r").main_chain().expect("chain");
        let q = [0.3, 0.9, -0.4];
        let c = Conditioning::at(&chain, &q, TaskSpace::Planar).expect("ok");
        assert!(c.is_redundant());
        let product: f64 = c.singular_values.iter().product();
        assert!((c.manipulability() - product).abs() < 1e-12);
    }
}
