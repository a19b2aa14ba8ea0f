//! A compiled executor of IK plans, for running kinc's IK without generating code (the Python
//! package, and any caller that loads robots at run time).
//!
//! [`Plan::run`] walks the plan's expression trees and allocates per candidate: it is the
//! oracle, written to be obviously right. [`Program`] compiles the same plan once into a flat
//! instruction list over numbered vector and scalar registers, with every repeated
//! subexpression computed once, and runs it with no allocation per call (its registers live in
//! a reusable [`Scratch`]). [`FlatChain`] is the chain's exact forward kinematics and Jacobian
//! in the same spirit: every joint moves about its own `z`, constant transforms folded between
//! them. [`Executor`] puts them together with [`kinc_runtime::__private::finish`], exactly as
//! generated code does: the candidates are checked on the exact model (reusing the
//! subproblems' sines and cosines), refined, brought within the limits and deduplicated; search
//! classes run [`kinc_runtime::__private::search::offset_wrist`], and other chains without a
//! plan get [`kinc_runtime::__private::numeric`] with the same restart seeds as
//! [`super::Solver`]. It gives the same solutions as [`super::Solver`] (tested for every shipped
//! robot), several times faster.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let analysis = kinc::ik::Analysis::of(&chain);
//! let executor = kinc::ik::exec::Executor::new(&chain, &analysis).unwrap();
//! let target = executor.chain().fk(&[0.3, 1.2]);
//! let mut scratch = kinc::ik::exec::Scratch::default();
//! let mut found = Vec::new();
//! executor.solve(&target, 0.0, None, &mut scratch, &mut |q, _singular| found.push(q.to_vec()));
//! assert_eq!(found.len(), 2); // elbow up and elbow down
//! ```

use super::plan::{Output, Plan, ScalarExpr, Step, VecExpr};
use super::{Analysis, NUMERIC_SEEDS, SEARCH_CANDIDATES};
use crate::chain::{Chain, MotionKind};
use crate::geom::Frame;
use kinc_runtime::__private::search::OffsetWrist;
use kinc_runtime::__private::subproblem::{self, Root, Roots};
use kinc_runtime::__private::{Candidates, ExactChain};
use kinc_runtime::ik::{Solutions, Task};
use nalgebra::{Matrix3, SMatrix, Vector3};
use std::cell::Cell;
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// The most chain variables an [`Executor`] handles (as [`super::Solver`]).
pub const MAX_DOF: usize = 12;

/// The most candidates a plan may produce for an [`Executor`] (the shipped classes produce at
/// most 8).
pub const MAX_CANDIDATES: usize = 16;

/// A 4×4 homogeneous matrix, row-major.
pub type Matrix4 = [[f64; 4]; 4];

/// Why a chain or plan cannot be executed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ExecError {
    /// More variables than [`MAX_DOF`].
    #[error("the chain has {dof} variables; IK handles at most {MAX_DOF}")]
    TooManyVariables {
        /// The chain's variables.
        dof: usize,
    },
    /// A plan that reads a register before writing it, writes one twice, or produces more
    /// than [`MAX_CANDIDATES`] candidates (plans from [`Analysis::of`] never do).
    #[error("the IK plan cannot be compiled: {reason}")]
    Plan {
        /// What is wrong with it.
        reason: String,
    },
}

// ---------------------------------------------------------------------------------------------
// The exact model.

/// A rigid transform as a row-major rotation and a translation.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rigid {
    rotation: [[f64; 3]; 3],
    translation: [f64; 3],
}

/// A constant transform of a [`FlatChain`]: its rotation, kept as a signed permutation when it
/// is one (right-angle rotations, common in DH tables and URDF files), and its translation.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Fixed {
    rotation: FixedRotation,
    /// The translation's nonzero components `(index, value)`: the first `translation_terms`.
    translation: [(usize, f64); 3],
    translation_terms: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum FixedRotation {
    /// Column `c` is `sign[c]` times unit vector `column[c]`: a product with it only picks
    /// and signs columns.
    Permutation { column: [usize; 3], sign: [f64; 3] },
    /// Any other rotation, row-major.
    General([[f64; 3]; 3]),
}

impl Fixed {
    fn of(frame: &Frame) -> Fixed {
        let m = &frame.rotation;
        // Column c as ±(unit vector r), when it is one.
        let unit = |c: usize| {
            let mut found = None;
            for r in 0..3 {
                let x = m[(r, c)];
                if x != 0.0 {
                    if found.is_some() || x.abs() != 1.0 {
                        return None;
                    }
                    found = Some((r, x));
                }
            }
            found
        };
        let rotation = match (unit(0), unit(1), unit(2)) {
            (Some(a), Some(b), Some(c)) => FixedRotation::Permutation {
                column: [a.0, b.0, c.0],
                sign: [a.1, b.1, c.1],
            },
            _ => {
                FixedRotation::General(std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])))
            }
        };
        let mut translation = [(0, 0.0); 3];
        let mut translation_terms = 0;
        for (r, &x) in frame.translation.iter().enumerate() {
            if x != 0.0 {
                translation[translation_terms] = (r, x);
                translation_terms += 1;
            }
        }
        Fixed {
            rotation,
            translation,
            translation_terms,
        }
    }

    /// The transform as a [`Rigid`] (the frame of a chain's first joint).
    fn rigid(&self) -> Rigid {
        Rigid::IDENTITY.then(self)
    }
}

impl Rigid {
    const IDENTITY: Rigid = Rigid {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    /// `self · fixed`.
    fn then(&self, fixed: &Fixed) -> Rigid {
        let a = &self.rotation;
        let rotation = match &fixed.rotation {
            FixedRotation::Permutation { column, sign } => {
                std::array::from_fn(|r| std::array::from_fn(|c| sign[c] * a[r][column[c]]))
            }
            FixedRotation::General(b) => std::array::from_fn(|r| {
                std::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c])
            }),
        };
        let mut translation = self.translation;
        for &(k, x) in fixed.translation.iter().take(fixed.translation_terms) {
            for (t, row) in translation.iter_mut().zip(a) {
                *t += row[k] * x;
            }
        }
        Rigid {
            rotation,
            translation,
        }
    }

    /// `self · Rz(θ)` from `sin θ`, `cos θ`: only the first two columns change.
    fn turn(&mut self, s: f64, c: f64) {
        for row in &mut self.rotation {
            let (x, y) = (row[0], row[1]);
            row[0] = c * x + s * y;
            row[1] = c * y - s * x;
        }
    }

    /// `self · Tz(d)`.
    fn slide(&mut self, d: f64) {
        for (t, row) in self.translation.iter_mut().zip(&self.rotation) {
            *t += d * row[2];
        }
    }

    fn z(&self) -> [f64; 3] {
        std::array::from_fn(|r| self.rotation[r][2])
    }

    fn matrix(&self) -> Matrix4 {
        let (r, t) = (&self.rotation, &self.translation);
        [
            [r[0][0], r[0][1], r[0][2], t[0]],
            [r[1][0], r[1][1], r[1][2], t[1]],
            [r[2][0], r[2][1], r[2][2], t[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

/// One moving joint of a [`FlatChain`]: a constant transform, then a turn about (or a slide
/// along) `z` by `scale · q[variable] + offset`.
#[derive(Debug, Clone, PartialEq)]
struct FlatJoint {
    before: Fixed,
    kind: MotionKind,
    variable: usize,
    scale: f64,
    offset: f64,
}

impl FlatJoint {
    /// Whether the displacement is `±q[variable]`, so its sine and cosine are the variable's.
    fn plain(&self) -> bool {
        self.offset == 0.0 && self.scale.abs() == 1.0
    }
}

/// A chain's exact kinematics flattened for speed: a list of joints, each moving about its own
/// `z` after a constant transform (the chain's fixed transforms, and rotations taking each
/// joint axis onto `z`, folded together), then the constant transform to the tip. Agrees with
/// [`crate::eval`] to rounding (tested for every shipped robot).
///
/// ```
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// let chain = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap().main_chain().unwrap();
/// let flat = kinc::ik::exec::FlatChain::new(&chain);
/// let pose = flat.fk(&[0.0, std::f64::consts::FRAC_PI_2]);
/// assert!((pose[0][3] - 1.0).abs() < 1e-15 && (pose[1][3] - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FlatChain {
    joints: Vec<FlatJoint>,
    tip: Fixed,
    dof: usize,
}

/// A rotation taking `z` onto the unit vector `axis`: columns `(u, axis × u, axis)`, exact
/// (zeros and ones) when `axis` is a coordinate axis.
fn onto_z(axis: &Vector3<f64>) -> Matrix3<f64> {
    if *axis == Vector3::z() {
        return Matrix3::identity();
    }
    let least = (0..3)
        .min_by(|&a, &b| axis[a].abs().total_cmp(&axis[b].abs()))
        .unwrap_or(0);
    let e = Vector3::ith(least, 1.0);
    let u = (e - axis * axis.dot(&e)).normalize();
    Matrix3::from_columns(&[u, axis.cross(&u), *axis])
}

impl FlatChain {
    /// Flattens `chain`.
    pub fn new(chain: &Chain) -> FlatChain {
        let mut joints = Vec::new();
        let mut pending = Frame::identity();
        for segment in &chain.segments {
            pending = pending.then(&segment.fixed_before);
            if let Some(motion) = &segment.motion {
                let basis = onto_z(&motion.axis);
                joints.push(FlatJoint {
                    before: Fixed::of(&pending.then(&Frame::rotation(basis))),
                    kind: motion.kind,
                    variable: motion.variable,
                    scale: motion.scale,
                    offset: motion.offset,
                });
                pending = Frame::rotation(basis.transpose());
            }
            pending = pending.then(&segment.fixed_after);
        }
        FlatChain {
            joints,
            tip: Fixed::of(&pending),
            dof: chain.dof(),
        }
    }

    /// Number of chain variables.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The tip pose at variables `q` (one per chain variable; missing ones read as 0).
    pub fn fk(&self, q: &[f64]) -> Matrix4 {
        self.walk(q, |_, _| {}, trig).matrix()
    }

    /// The tip pose from the variables and their sines and cosines (revolute variables; any
    /// value for prismatic ones): no trigonometry for plain joints.
    pub fn fk_sincos(&self, q: &[f64], sin: &[f64], cos: &[f64]) -> Matrix4 {
        self.walk(
            q,
            |_, _| {},
            |joint, d| match (sin.get(joint.variable), cos.get(joint.variable)) {
                (Some(&s), Some(&c)) if joint.plain() => (joint.scale * s, c),
                _ => trig(joint, d),
            },
        )
        .matrix()
    }

    /// The 6×n geometric Jacobian at `q` (linear rows over angular rows, base frame, reference
    /// point at the tip, as [`crate::eval::jacobian`]), written column by column into
    /// `columns` (one `[f64; 6]` per variable; extra columns are left alone).
    pub fn jacobian_columns(&self, q: &[f64], columns: &mut [[f64; 6]]) {
        for column in columns.iter_mut().take(self.dof) {
            *column = [0.0; 6];
        }
        // A revolute column is Σ scale · [z × (p_tip − o); z]: accumulate Σ scale · [o × z; z]
        // on the way out and add (Σ scale · z) × p_tip once the tip is known.
        let tip = self.walk(
            q,
            |joint, frame| {
                let Some(column) = columns.get_mut(joint.variable) else {
                    return;
                };
                let (z, o) = (frame.z(), frame.translation);
                let k = joint.scale;
                match joint.kind {
                    MotionKind::Rotate => {
                        let oz = cross(&o, &z);
                        for r in 0..3 {
                            column[r] += k * oz[r];
                            column[r + 3] += k * z[r];
                        }
                    }
                    MotionKind::Translate => {
                        for r in 0..3 {
                            column[r] += k * z[r];
                        }
                    }
                }
            },
            trig,
        );
        for column in columns.iter_mut().take(self.dof) {
            let w = [column[3], column[4], column[5]];
            let wp = cross(&w, &tip.translation);
            for r in 0..3 {
                column[r] += wp[r];
            }
        }
    }

    /// The Jacobian as a fixed-size matrix, for chains of `N` variables.
    pub fn jacobian<const N: usize>(&self, q: &[f64; N]) -> SMatrix<f64, 6, N> {
        let mut columns = [[0.0; 6]; N];
        self.jacobian_columns(q, &mut columns);
        SMatrix::<f64, 6, N>::from_fn(|r, c| columns[c][r])
    }

    /// Walks the joints from the base, calling `visit` with each joint's frame before it moves,
    /// and returns the tip pose. `trig` gives a revolute joint's `(sin, cos)` of displacement
    /// `d`.
    #[inline(always)]
    fn walk(
        &self,
        q: &[f64],
        mut visit: impl FnMut(&FlatJoint, &Rigid),
        trig: impl Fn(&FlatJoint, f64) -> (f64, f64),
    ) -> Rigid {
        let mut frame: Option<Rigid> = None;
        for joint in &self.joints {
            let mut here = match &frame {
                Some(f) => f.then(&joint.before),
                None => joint.before.rigid(),
            };
            visit(joint, &here);
            let d = joint.scale * q.get(joint.variable).copied().unwrap_or(0.0) + joint.offset;
            match joint.kind {
                MotionKind::Rotate => {
                    let (s, c) = trig(joint, d);
                    here.turn(s, c);
                }
                MotionKind::Translate => here.slide(d),
            }
            frame = Some(here);
        }
        match &frame {
            Some(f) => f.then(&self.tip),
            None => self.tip.rigid(),
        }
    }
}

fn trig(_joint: &FlatJoint, d: f64) -> (f64, f64) {
    kinc_runtime::math::sin_cos(d)
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

// ---------------------------------------------------------------------------------------------
// The compiled plan.

/// The next [`Program::id`].
static NEXT_PROGRAM: AtomicU64 = AtomicU64::new(0);

/// Vector register 0 holds the target position.
const TARGET_POSITION: usize = 0;

/// One instruction: computes one vector or scalar register from others.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    /// `v[dst] = R_target · v[src]`.
    Rotate { dst: usize, src: usize },
    /// `v[dst] = R_targetᵀ · v[src]`.
    Unrotate { dst: usize, src: usize },
    /// `v[dst] = M[matrix] · v[src]`.
    MatMul {
        dst: usize,
        matrix: usize,
        src: usize,
    },
    /// `v[dst] = R(v[axis], ±θ) · v[src]`.
    Joint {
        dst: usize,
        axis: usize,
        theta: usize,
        inverse: bool,
        src: usize,
    },
    /// `v[dst] = R(±e_axis, ±θ) · v[src]`, a rotation about a coordinate axis: a plane
    /// rotation (`negate` turns by `-θ`).
    Turn {
        dst: usize,
        axis: Axis,
        theta: usize,
        negate: bool,
        src: usize,
    },
    /// `v[dst] = v[a] + v[b]`.
    Add { dst: usize, a: usize, b: usize },
    /// `v[dst] = v[a] − v[b]`.
    Sub { dst: usize, a: usize, b: usize },
    /// `v[dst] = s[scalar] · v[src]`.
    Scale {
        dst: usize,
        scalar: usize,
        src: usize,
    },
    /// `s[dst] = v[a] · v[b]`.
    Dot { dst: usize, a: usize, b: usize },
    /// `s[dst] = ‖v[src]‖`.
    Norm { dst: usize, src: usize },
    /// `s[dst] = θ.value`.
    Theta { dst: usize, theta: usize },
    /// `s[dst] = s[a] + s[b]`.
    ScalarAdd { dst: usize, a: usize, b: usize },
    /// `s[dst] = s[a] − s[b]`.
    ScalarSub { dst: usize, a: usize, b: usize },
    /// `s[dst] = k · s[a]`.
    Times { dst: usize, k: f64, a: usize },
}

/// What a compiled step solves once its instructions have run (operands are registers).
#[derive(Debug, Clone, PartialEq)]
enum Solve {
    /// Nothing (a `Let`: its value is a register).
    Nothing,
    Sp1 {
        theta: usize,
        p1: usize,
        p2: usize,
        k: usize,
    },
    /// Subproblem 1 about `sign · e_axis`: only the components of `p1` and `p2` in the
    /// axis's plane are perpendicular to it.
    Sp1Axis {
        theta: usize,
        p1: usize,
        p2: usize,
        axis: Axis,
        sign: f64,
    },
    Sp2 {
        theta: [usize; 2],
        p1: usize,
        p2: usize,
        k1: usize,
        k2: usize,
    },
    Sp3 {
        theta: usize,
        p1: usize,
        p2: usize,
        k: usize,
        d: usize,
    },
    Sp4 {
        theta: usize,
        h: usize,
        p: usize,
        k: usize,
        d: usize,
    },
    LineSphere {
        theta: usize,
        a: usize,
        h: usize,
        d: usize,
    },
    /// Subproblem 4 with constant vectors, its terms computed once: `hᵀR(k, θ)p = d`, with
    /// `d` read from register `d`, or (subproblem 3) `½(squared_lengths − d²)`.
    Projection {
        theta: usize,
        terms: ProjectionTerms,
        d: usize,
        squared_lengths: Option<f64>,
    },
    /// `θ = wrap(s[value])` (an angle) or `θ = s[value]` (a length).
    Assign {
        theta: usize,
        value: usize,
        angle: bool,
    },
    /// `θ = Σ ±θ_i` by the angle-addition formulas (as generated code does).
    AngleSum {
        theta: usize,
        terms: Vec<(bool, usize)>,
    },
}

/// The constant terms of subproblem 4, `hᵀR(k, θ)p = A cos θ + B sin θ + C`, computed as
/// [`subproblem::sp4`] computes them, so the roots are the same to the last bit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ProjectionTerms {
    a: f64,
    b: f64,
    c: f64,
    /// `‖h‖‖p‖`, for the tolerances.
    size: f64,
}

impl ProjectionTerms {
    fn of(h: &Vector3<f64>, p: &Vector3<f64>, k: &Vector3<f64>) -> ProjectionTerms {
        let kp = k.dot(p);
        ProjectionTerms {
            a: h.dot(&(p - k * kp)),
            b: h.dot(&k.cross(p)),
            c: h.dot(k) * kp,
            size: kinc_runtime::math::sqrt(h.norm_squared() * p.norm_squared()),
        }
    }

    fn roots(&self, d: f64) -> Roots {
        subproblem::sp4_terms(subproblem::Sp4Terms {
            a: self.a,
            b: self.b,
            rhs: d - self.c,
            scale: self.size + d.abs(),
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
struct CompiledStep {
    /// The instructions computing the step's operands: `ops[first..end]`.
    first: usize,
    end: usize,
    solve: Solve,
}

/// An IK plan compiled into a flat instruction list over registers (see the module docs).
#[derive(Debug, Clone)]
pub struct Program {
    /// Distinct for each compiled program (clones share it): which constants a [`Scratch`]
    /// holds.
    id: u64,
    ops: Vec<Op>,
    steps: Vec<CompiledStep>,
    matrices: Vec<Matrix3<f64>>,
    /// Initial vector registers: the constants, zeros for computed ones.
    vectors: Vec<Vector3<f64>>,
    /// Initial scalar registers.
    scalars: Vec<f64>,
    thetas: usize,
    outputs: Vec<Output>,
    invert_target: bool,
    free: Option<Output>,
    max_candidates: usize,
}

/// The registers a [`Program`] runs in, reused from call to call (one per thread). A scratch
/// may be shared by several programs; it grows to the largest once.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// The [`Program::id`] whose constants the registers hold.
    program: Option<u64>,
    vectors: Vec<Vector3<f64>>,
    scalars: Vec<f64>,
    thetas: Vec<Root>,
    rotation: Matrix3<f64>,
}

/// Compiles expressions into instructions, naming each distinct subexpression once.
///
/// Each instruction is placed at the first step where its inputs are known (a value that
/// depends on θ1 only is computed once per θ1 branch, not once per leaf), and runs when the
/// search enters that step.
struct Compiler {
    /// The instructions, each with the step it runs at.
    ops: Vec<(usize, Op)>,
    matrices: Vec<Matrix3<f64>>,
    vectors: Vec<Vector3<f64>>,
    /// Which vector registers hold constants.
    constants: Vec<bool>,
    /// The step from which each vector register is known.
    vector_ready: Vec<usize>,
    scalars: Vec<f64>,
    scalar_ready: Vec<usize>,
    vector_names: HashMap<String, usize>,
    scalar_names: HashMap<String, usize>,
    lets: Vec<Option<usize>>,
    /// The step from which each θ register is known (after the step solving it; 0 for the
    /// free joint), once it is written.
    theta_ready: Vec<Option<usize>>,
    /// The step being compiled.
    step: usize,
}

fn plan_error(reason: impl Into<String>) -> ExecError {
    ExecError::Plan {
        reason: reason.into(),
    }
}

impl Compiler {
    fn vector_register(&mut self, value: Vector3<f64>, constant: bool) -> usize {
        self.vectors.push(value);
        self.constants.push(constant);
        self.vector_ready.push(0);
        self.vectors.len() - 1
    }

    /// The value of vector register `r`, when it is a constant.
    fn constant(&self, r: usize) -> Option<Vector3<f64>> {
        self.constants
            .get(r)
            .copied()
            .unwrap_or(false)
            .then(|| self.vectors[r])
    }

    fn scalar_register(&mut self, value: f64) -> usize {
        self.scalars.push(value);
        self.scalar_ready.push(0);
        self.scalars.len() - 1
    }

    /// The first step at which `op` can run: when all its inputs are known.
    fn ready(&self, op: &Op) -> usize {
        let v = |r: usize| self.vector_ready[r];
        let s = |r: usize| self.scalar_ready[r];
        let t = |r: usize| self.theta_ready[r].unwrap_or(0);
        match *op {
            Op::Rotate { src, .. } | Op::Unrotate { src, .. } | Op::MatMul { src, .. } => v(src),
            Op::Norm { src, .. } => v(src),
            Op::Joint {
                axis, theta, src, ..
            } => v(axis).max(t(theta)).max(v(src)),
            Op::Turn { theta, src, .. } => t(theta).max(v(src)),
            Op::Add { a, b, .. } | Op::Sub { a, b, .. } | Op::Dot { a, b, .. } => v(a).max(v(b)),
            Op::Scale { scalar, src, .. } => s(scalar).max(v(src)),
            Op::Theta { theta, .. } => t(theta),
            Op::ScalarAdd { a, b, .. } | Op::ScalarSub { a, b, .. } => s(a).max(s(b)),
            Op::Times { a, .. } => s(a),
        }
    }

    fn read_theta(&self, theta: usize) -> Result<usize, ExecError> {
        match self.theta_ready.get(theta) {
            Some(Some(_)) => Ok(theta),
            _ => Err(plan_error(format!("θ{theta} is read before it is solved"))),
        }
    }

    /// Marks θ register `theta` solved by the current step (known from the next one on).
    fn write_theta(&mut self, theta: usize) -> Result<usize, ExecError> {
        let ready = self.step + 1;
        self.write_theta_at(theta, ready)
    }

    fn write_theta_at(&mut self, theta: usize, ready: usize) -> Result<usize, ExecError> {
        match self.theta_ready.get_mut(theta) {
            Some(slot @ None) => {
                *slot = Some(ready);
                Ok(theta)
            }
            Some(Some(_)) => Err(plan_error(format!("θ{theta} is solved twice"))),
            None => Err(plan_error(format!("θ{theta} is not a register"))),
        }
    }

    /// The register holding `v`. A subexpression seen before (in this step or an earlier one)
    /// reuses its register: its inputs cannot have changed since, as every θ and `Let`
    /// register is written once before it is read.
    fn vector(&mut self, v: &VecExpr) -> Result<usize, ExecError> {
        let name = match v {
            VecExpr::TargetPosition | VecExpr::Reg(_) => return self.emit(v),
            _ => format!("{v:?}"),
        };
        if let Some(&register) = self.vector_names.get(&name) {
            return Ok(register);
        }
        let register = self.emit(v)?;
        self.vector_names.insert(name, register);
        Ok(register)
    }

    /// Emits the instructions computing `v` (its operands named once) and returns its
    /// register; the target position, `Let` registers and constants need none.
    fn emit(&mut self, v: &VecExpr) -> Result<usize, ExecError> {
        Ok(match v {
            VecExpr::TargetPosition => TARGET_POSITION,
            VecExpr::Reg(r) => self
                .lets
                .get(*r)
                .copied()
                .flatten()
                .ok_or_else(|| plan_error(format!("register {r} is read before it is set")))?,
            VecExpr::Const(x) => self.vector_register(*x, true),
            VecExpr::TargetRotate(src) => {
                self.vector_op(src, |dst, src| Op::Rotate { dst, src })?
            }
            VecExpr::TargetUnrotate(src) => {
                self.vector_op(src, |dst, src| Op::Unrotate { dst, src })?
            }
            VecExpr::MatMul(m, src) => {
                self.matrices.push(*m);
                let matrix = self.matrices.len() - 1;
                self.vector_op(src, |dst, src| Op::MatMul { dst, matrix, src })?
            }
            VecExpr::Joint {
                axis,
                theta,
                inverse,
                v,
            } => {
                let axis = self.vector(axis)?;
                let theta = self.read_theta(*theta)?;
                let inverse = *inverse;
                match self.constant(axis).and_then(|k| coordinate_axis(&k)) {
                    Some((index, negative)) => self.vector_op(v, |dst, src| Op::Turn {
                        dst,
                        axis: Axis::of(index),
                        theta,
                        negate: negative != inverse,
                        src,
                    })?,
                    None => self.vector_op(v, |dst, src| Op::Joint {
                        dst,
                        axis,
                        theta,
                        inverse,
                        src,
                    })?,
                }
            }
            VecExpr::Add(a, b) => {
                let (a, b) = (self.vector(a)?, self.vector(b)?);
                self.emit_vector(|dst| Op::Add { dst, a, b })
            }
            VecExpr::Sub(a, b) => {
                let (a, b) = (self.vector(a)?, self.vector(b)?);
                self.emit_vector(|dst| Op::Sub { dst, a, b })
            }
            VecExpr::Scaled(s, v) => {
                let scalar = self.scalar(s)?;
                self.vector_op(v, |dst, src| Op::Scale { dst, scalar, src })?
            }
        })
    }

    fn vector_op(
        &mut self,
        src: &VecExpr,
        op: impl FnOnce(usize, usize) -> Op,
    ) -> Result<usize, ExecError> {
        let src = self.vector(src)?;
        Ok(self.emit_vector(|dst| op(dst, src)))
    }

    fn emit_vector(&mut self, op: impl FnOnce(usize) -> Op) -> usize {
        let dst = self.vector_register(Vector3::zeros(), false);
        let op = op(dst);
        let ready = self.ready(&op);
        self.vector_ready[dst] = ready;
        self.ops.push((ready, op));
        dst
    }

    fn emit_scalar(&mut self, op: impl FnOnce(usize) -> Op) -> usize {
        let dst = self.scalar_register(0.0);
        let op = op(dst);
        let ready = self.ready(&op);
        self.scalar_ready[dst] = ready;
        self.ops.push((ready, op));
        dst
    }

    fn scalar(&mut self, s: &ScalarExpr) -> Result<usize, ExecError> {
        let name = format!("{s:?}");
        if let Some(&register) = self.scalar_names.get(&name) {
            return Ok(register);
        }
        let register = match s {
            ScalarExpr::Const(x) => self.scalar_register(*x),
            ScalarExpr::Dot(a, b) => {
                let (a, b) = (self.vector(a)?, self.vector(b)?);
                self.emit_scalar(|dst| Op::Dot { dst, a, b })
            }
            ScalarExpr::Norm(v) => {
                let src = self.vector(v)?;
                self.emit_scalar(|dst| Op::Norm { dst, src })
            }
            ScalarExpr::Theta(t) => {
                let theta = self.read_theta(*t)?;
                self.emit_scalar(|dst| Op::Theta { dst, theta })
            }
            ScalarExpr::Add(a, b) => {
                let (a, b) = (self.scalar(a)?, self.scalar(b)?);
                self.emit_scalar(|dst| Op::ScalarAdd { dst, a, b })
            }
            ScalarExpr::Sub(a, b) => {
                let (a, b) = (self.scalar(a)?, self.scalar(b)?);
                self.emit_scalar(|dst| Op::ScalarSub { dst, a, b })
            }
            ScalarExpr::Times(k, a) => {
                let (k, a) = (*k, self.scalar(a)?);
                self.emit_scalar(|dst| Op::Times { dst, k, a })
            }
        };
        self.scalar_names.insert(name, register);
        Ok(register)
    }

    fn step(&mut self, step: &Step) -> Result<Solve, ExecError> {
        Ok(match step {
            Step::Let { reg, value } => {
                let register = self.vector(value)?;
                match self.lets.get_mut(*reg) {
                    Some(slot @ None) => *slot = Some(register),
                    Some(Some(_)) => {
                        return Err(plan_error(format!("register {reg} is set twice")));
                    }
                    None => return Err(plan_error(format!("register {reg} does not exist"))),
                }
                Solve::Nothing
            }
            Step::Sp1 { theta, p1, p2, k } => {
                let (p1, p2, k) = (self.vector(p1)?, self.vector(p2)?, self.vector(k)?);
                let theta = self.write_theta(*theta)?;
                match self.constant(k).and_then(|k| coordinate_axis(&k)) {
                    Some((index, negative)) => Solve::Sp1Axis {
                        theta,
                        p1,
                        p2,
                        axis: Axis::of(index),
                        sign: if negative { -1.0 } else { 1.0 },
                    },
                    None => Solve::Sp1 { theta, p1, p2, k },
                }
            }
            Step::Sp2 {
                theta,
                p1,
                p2,
                k1,
                k2,
            } => {
                let (p1, p2) = (self.vector(p1)?, self.vector(p2)?);
                let (k1, k2) = (self.vector(k1)?, self.vector(k2)?);
                Solve::Sp2 {
                    theta: [self.write_theta(theta[0])?, self.write_theta(theta[1])?],
                    p1,
                    p2,
                    k1,
                    k2,
                }
            }
            Step::Sp3 {
                theta,
                p1,
                p2,
                k,
                d,
            } => {
                let (p1, p2, k) = (self.vector(p1)?, self.vector(p2)?, self.vector(k)?);
                let d = self.scalar(d)?;
                let theta = self.write_theta(*theta)?;
                match (self.constant(p1), self.constant(p2), self.constant(k)) {
                    // As `sp3`: `sp4(p2, p1, k, ½(‖p1‖² + ‖p2‖² − d²))`.
                    (Some(p1), Some(p2), Some(k)) => Solve::Projection {
                        theta,
                        terms: ProjectionTerms::of(&p2, &p1, &k),
                        d,
                        squared_lengths: Some(p1.norm_squared() + p2.norm_squared()),
                    },
                    _ => Solve::Sp3 {
                        theta,
                        p1,
                        p2,
                        k,
                        d,
                    },
                }
            }
            Step::Sp4 { theta, h, p, k, d } => {
                let (h, p, k) = (self.vector(h)?, self.vector(p)?, self.vector(k)?);
                let d = self.scalar(d)?;
                let theta = self.write_theta(*theta)?;
                match (self.constant(h), self.constant(p), self.constant(k)) {
                    (Some(h), Some(p), Some(k)) => Solve::Projection {
                        theta,
                        terms: ProjectionTerms::of(&h, &p, &k),
                        d,
                        squared_lengths: None,
                    },
                    _ => Solve::Sp4 { theta, h, p, k, d },
                }
            }
            Step::LineSphere { theta, a, h, d } => {
                let (a, h, d) = (self.vector(a)?, self.vector(h)?, self.scalar(d)?);
                Solve::LineSphere {
                    theta: self.write_theta(*theta)?,
                    a,
                    h,
                    d,
                }
            }
            Step::Assign {
                theta,
                value,
                angle,
            } => match (angle, value.angle_sum()) {
                (true, Some(terms)) => {
                    for &(_, t) in &terms {
                        self.read_theta(t)?;
                    }
                    Solve::AngleSum {
                        theta: self.write_theta(*theta)?,
                        terms,
                    }
                }
                _ => {
                    let value = self.scalar(value)?;
                    Solve::Assign {
                        theta: self.write_theta(*theta)?,
                        value,
                        angle: *angle,
                    }
                }
            },
        })
    }
}

/// A coordinate axis, for rotations about it: it turns the plane of the other two
/// components, `(y, z)` about x, `(z, x)` about y, `(x, y)` about z.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    fn of(index: usize) -> Axis {
        match index {
            0 => Axis::X,
            1 => Axis::Y,
            _ => Axis::Z,
        }
    }

    /// The two components of `v` in the plane the axis turns, in order.
    #[inline(always)]
    fn plane(self, v: &Vector3<f64>) -> (f64, f64) {
        match self {
            Axis::X => (v.y, v.z),
            Axis::Y => (v.z, v.x),
            Axis::Z => (v.x, v.y),
        }
    }

    /// `R(axis, θ) · v` from `sin θ`, `cos θ`.
    #[inline(always)]
    fn turn(self, sin: f64, cos: f64, v: &Vector3<f64>) -> Vector3<f64> {
        let (a, b) = self.plane(v);
        let (a, b) = (cos * a - sin * b, sin * a + cos * b);
        match self {
            Axis::X => Vector3::new(v.x, a, b),
            Axis::Y => Vector3::new(b, v.y, a),
            Axis::Z => Vector3::new(a, b, v.z),
        }
    }
}

/// `(i, negative)` when `k` is `±e_i` exactly.
fn coordinate_axis(k: &Vector3<f64>) -> Option<(usize, bool)> {
    let i = (0..3).find(|&i| k[i].abs() == 1.0)?;
    let others_zero = (0..3).all(|j| j == i || k[j] == 0.0);
    others_zero.then_some((i, k[i] < 0.0))
}

impl Program {
    /// Compiles `plan`.
    pub fn compile(plan: &Plan) -> Result<Program, ExecError> {
        if plan.max_solutions() > MAX_CANDIDATES {
            return Err(plan_error(format!(
                "it can produce {} candidates (at most {MAX_CANDIDATES} are supported)",
                plan.max_solutions()
            )));
        }
        let mut compiler = Compiler {
            ops: Vec::new(),
            matrices: Vec::new(),
            vectors: vec![Vector3::zeros()],
            constants: vec![false],
            vector_ready: vec![0],
            scalars: Vec::new(),
            scalar_ready: Vec::new(),
            vector_names: HashMap::new(),
            scalar_names: HashMap::new(),
            lets: vec![None; plan.registers],
            theta_ready: vec![None; plan.thetas],
            step: 0,
        };
        if let Some(free) = plan.free {
            compiler.write_theta_at(free.theta, 0)?;
        }
        let mut solves = Vec::with_capacity(plan.steps.len());
        for (index, step) in plan.steps.iter().enumerate() {
            compiler.step = index;
            solves.push(compiler.step(step)?);
        }
        for output in &plan.outputs {
            compiler.read_theta(output.theta)?;
        }
        // Each step's instructions: those ready at it, in the order they were emitted (which
        // puts every instruction after the ones it reads).
        let mut ops = Vec::with_capacity(compiler.ops.len());
        let mut steps = Vec::with_capacity(solves.len());
        for (index, solve) in solves.into_iter().enumerate() {
            let first = ops.len();
            ops.extend(
                compiler
                    .ops
                    .iter()
                    .filter(|(at, _)| *at == index)
                    .map(|(_, op)| *op),
            );
            steps.push(CompiledStep {
                first,
                end: ops.len(),
                solve,
            });
        }
        Ok(Program {
            id: NEXT_PROGRAM.fetch_add(1, Ordering::Relaxed),
            ops,
            steps,
            matrices: compiler.matrices,
            vectors: compiler.vectors,
            scalars: compiler.scalars,
            thetas: plan.thetas,
            outputs: plan.outputs.clone(),
            invert_target: plan.invert_target,
            free: plan.free,
            max_candidates: plan.max_solutions(),
        })
    }

    /// Number of chain variables the program solves.
    pub fn dof(&self) -> usize {
        self.outputs.len()
    }

    /// Number of instructions.
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// Whether the program has no instructions.
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// Runs the program for the tip pose `target` (and the free joint's value `free`, ignored
    /// when the plan has none), pushing every candidate into `out` in the order of
    /// [`Plan::run`]. `N` must be [`Program::dof`] (otherwise nothing is pushed).
    pub fn run<const N: usize, const CAP: usize>(
        &self,
        target: &Matrix4,
        free: f64,
        scratch: &mut Scratch,
        out: &mut Candidates<N, CAP>,
    ) {
        if self.outputs.len() != N {
            return;
        }
        self.prepare(scratch, target, free);
        self.execute(0, scratch, false, out);
    }

    /// Loads the constants, the target and the free joint into `scratch`.
    fn prepare(&self, scratch: &mut Scratch, target: &Matrix4, free: f64) {
        // The constants stay in the registers from one call to the next (nothing writes
        // them), and every other register is written before it is read.
        if scratch.program != Some(self.id) {
            scratch.vectors.clear();
            scratch.vectors.extend_from_slice(&self.vectors);
            scratch.scalars.clear();
            scratch.scalars.extend_from_slice(&self.scalars);
            scratch.thetas.clear();
            scratch.thetas.resize(self.thetas, Root::ZERO);
            scratch.program = Some(self.id);
        }
        let rotation = Matrix3::from_fn(|r, c| target[r][c]);
        let position = Vector3::new(target[0][3], target[1][3], target[2][3]);
        let (rotation, position) = if self.invert_target {
            let rt = rotation.transpose();
            (rt, -(rt * position))
        } else {
            (rotation, position)
        };
        scratch.rotation = rotation;
        scratch.vectors[TARGET_POSITION] = position;
        if let Some(f) = self.free {
            scratch.thetas[f.theta] = Root::angle(f.sign * free);
        }
    }

    fn evaluate(&self, ops: &[Op], s: &mut Scratch) {
        for op in ops {
            match *op {
                Op::Rotate { dst, src } => s.vectors[dst] = s.rotation * s.vectors[src],
                Op::Unrotate { dst, src } => {
                    s.vectors[dst] = s.rotation.tr_mul(&s.vectors[src]);
                }
                Op::MatMul { dst, matrix, src } => {
                    s.vectors[dst] = self.matrices[matrix] * s.vectors[src];
                }
                Op::Joint {
                    dst,
                    axis,
                    theta,
                    inverse,
                    src,
                } => {
                    let t = s.thetas[theta];
                    let sin = if inverse { -t.sin } else { t.sin };
                    s.vectors[dst] =
                        subproblem::rotate_sc(&s.vectors[axis], sin, t.cos, &s.vectors[src]);
                }
                Op::Turn {
                    dst,
                    axis,
                    theta,
                    negate,
                    src,
                } => {
                    let t = s.thetas[theta];
                    let sin = if negate { -t.sin } else { t.sin };
                    s.vectors[dst] = axis.turn(sin, t.cos, &s.vectors[src]);
                }
                Op::Add { dst, a, b } => s.vectors[dst] = s.vectors[a] + s.vectors[b],
                Op::Sub { dst, a, b } => s.vectors[dst] = s.vectors[a] - s.vectors[b],
                Op::Scale { dst, scalar, src } => {
                    s.vectors[dst] = s.vectors[src] * s.scalars[scalar];
                }
                Op::Dot { dst, a, b } => s.scalars[dst] = s.vectors[a].dot(&s.vectors[b]),
                Op::Norm { dst, src } => s.scalars[dst] = s.vectors[src].norm(),
                Op::Theta { dst, theta } => s.scalars[dst] = s.thetas[theta].value,
                Op::ScalarAdd { dst, a, b } => s.scalars[dst] = s.scalars[a] + s.scalars[b],
                Op::ScalarSub { dst, a, b } => s.scalars[dst] = s.scalars[a] - s.scalars[b],
                Op::Times { dst, k, a } => s.scalars[dst] = k * s.scalars[a],
            }
        }
    }

    fn execute<const N: usize, const CAP: usize>(
        &self,
        index: usize,
        s: &mut Scratch,
        singular: bool,
        out: &mut Candidates<N, CAP>,
    ) {
        let Some(step) = self.steps.get(index) else {
            let (mut q, mut sin, mut cos) = ([0.0; N], [0.0; N], [0.0; N]);
            for (i, o) in self.outputs.iter().enumerate().take(N) {
                let r = s.thetas[o.theta];
                (q[i], sin[i], cos[i]) = (o.sign * r.value, o.sign * r.sin, r.cos);
            }
            out.push(q, sin, cos, singular);
            return;
        };
        self.evaluate(&self.ops[step.first..step.end], s);
        let v = |s: &Scratch, r: usize| s.vectors[r];
        let roots = match step.solve {
            Solve::Nothing => return self.execute(index + 1, s, singular, out),
            Solve::Sp1 { theta, p1, p2, k } => {
                let roots = subproblem::sp1(&v(s, p1), &v(s, p2), &v(s, k));
                (theta, roots)
            }
            Solve::Sp1Axis {
                theta,
                p1,
                p2,
                axis,
                sign,
            } => {
                // `sp1` with `a`, `b` the parts of p1, p2 in the plane: the same terms.
                let (p1, p2) = (v(s, p1), v(s, p2));
                let (a, b) = (axis.plane(&p1), axis.plane(&p2));
                let (a, b) = ([a.0, a.1], [b.0, b.1]);
                let roots = subproblem::sp1_terms(subproblem::Sp1Terms {
                    aa: a[0] * a[0] + a[1] * a[1],
                    bb: b[0] * b[0] + b[1] * b[1],
                    size: p1.norm_squared().max(p2.norm_squared()),
                    ab: a[0] * b[0] + a[1] * b[1],
                    kab: sign * (a[0] * b[1] - a[1] * b[0]),
                });
                (theta, roots)
            }
            Solve::Sp3 {
                theta,
                p1,
                p2,
                k,
                d,
            } => {
                let roots = subproblem::sp3(&v(s, p1), &v(s, p2), &v(s, k), s.scalars[d]);
                (theta, roots)
            }
            Solve::Sp4 { theta, h, p, k, d } => {
                let roots = subproblem::sp4(&v(s, h), &v(s, p), &v(s, k), s.scalars[d]);
                (theta, roots)
            }
            Solve::LineSphere { theta, a, h, d } => {
                let roots = subproblem::line_sphere(&v(s, a), &v(s, h), s.scalars[d]);
                (theta, roots)
            }
            Solve::Projection {
                theta,
                ref terms,
                d,
                squared_lengths,
            } => {
                let d = s.scalars[d];
                let value = match squared_lengths {
                    Some(sum) => 0.5 * (sum - d * d),
                    None => d,
                };
                (theta, terms.roots(value))
            }
            Solve::Sp2 {
                theta,
                p1,
                p2,
                k1,
                k2,
            } => {
                let pairs = subproblem::sp2(&v(s, p1), &v(s, p2), &v(s, k1), &v(s, k2));
                for [a, b] in pairs.as_slice() {
                    s.thetas[theta[0]] = *a;
                    s.thetas[theta[1]] = *b;
                    self.execute(index + 1, s, singular || pairs.singular, out);
                }
                return;
            }
            Solve::Assign {
                theta,
                value,
                angle,
            } => {
                let x = s.scalars[value];
                let root = if angle {
                    Root::angle(subproblem::wrap(x))
                } else {
                    Root::length(x)
                };
                (theta, Roots::one(root, false))
            }
            Solve::AngleSum { theta, ref terms } => {
                let mut sum: Option<Root> = None;
                for &(positive, t) in terms {
                    let r = s.thetas[t];
                    sum = Some(match (sum, positive) {
                        (None, true) => r,
                        (None, false) => -r,
                        (Some(total), true) => total.plus(r),
                        (Some(total), false) => total.minus(r),
                    });
                }
                (theta, Roots::one(sum.unwrap_or(Root::ZERO), false))
            }
        };
        let (theta, roots) = roots;
        let before = out.len();
        for root in roots.iter() {
            s.thetas[theta] = root;
            self.execute(index + 1, s, singular || roots.singular, out);
            // Every angle solves the step, or its angle is uncertain: one representative that
            // reaches the tip.
            if roots.first_reaching_only() && out.len() > before {
                break;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The solver.

/// A chain's IK, ready to run: the compiled plan (or the numeric solver), the exact model and
/// the limits, owned (no borrows), so it can be kept and shared between threads.
#[derive(Debug, Clone)]
pub struct Executor {
    chain: Arc<FlatChain>,
    program: Option<Program>,
    /// The search solver's table, for search classes (which have no plan).
    search: Option<OffsetWrist>,
    task: Task,
    lower: Vec<f64>,
    upper: Vec<f64>,
    revolute: Vec<bool>,
    hold: Option<usize>,
    /// Whether the plan solves an idealized geometry ([`Analysis::idealized`]).
    idealized: bool,
    /// The numeric solver's restart seeds, one configuration per `dof` values.
    seeds: Vec<f64>,
}

impl Executor {
    /// The executor for `chain` with its `analysis`.
    pub fn new(chain: &Chain, analysis: &Analysis) -> Result<Executor, ExecError> {
        let dof = chain.dof();
        if dof > MAX_DOF {
            return Err(ExecError::TooManyVariables { dof });
        }
        let program = analysis.plan.as_ref().map(Program::compile).transpose()?;
        if let Some(p) = &program
            && p.dof() != dof
        {
            return Err(plan_error(format!(
                "it solves {} variables of a chain with {dof}",
                p.dof()
            )));
        }
        let lower: Vec<f64> = chain
            .variables
            .iter()
            .map(|v| v.lower.unwrap_or(f64::NEG_INFINITY))
            .collect();
        let upper: Vec<f64> = chain
            .variables
            .iter()
            .map(|v| v.upper.unwrap_or(f64::INFINITY))
            .collect();
        let revolute: Vec<bool> = chain.variables.iter().map(|v| v.is_rotational()).collect();
        let search = analysis.search.filter(|_| program.is_none());
        let seeds = match (&program, &search) {
            (None, None) => numeric_seeds(&lower, &upper, &revolute),
            _ => Vec::new(),
        };
        Ok(Executor {
            chain: Arc::new(FlatChain::new(chain)),
            program,
            search,
            task: analysis.task,
            lower,
            upper,
            revolute,
            hold: analysis.free,
            idealized: analysis.idealized(),
            seeds,
        })
    }

    /// The chain's exact kinematics.
    pub fn chain(&self) -> &FlatChain {
        &self.chain
    }

    /// The compiled plan, or `None` for a numeric chain.
    pub fn program(&self) -> Option<&Program> {
        self.program.as_ref()
    }

    /// Number of chain variables.
    pub fn dof(&self) -> usize {
        self.chain.dof
    }

    /// Every solution for the tip pose `target` (and the free joint's value `free`, for 7-DOF
    /// arms), checked on the exact model, within the limits, without repeats, passed to `out`
    /// with its singular flag: the same solutions as [`super::Solver::solve`]. With a `seed`
    /// (one value per variable), each solution is moved to its `θ + 2πk` variant nearest the
    /// seed and they come nearest first. A non-finite `target` or `free` has no solutions; a
    /// seed of the wrong length is ignored.
    pub fn solve(
        &self,
        target: &Matrix4,
        free: f64,
        seed: Option<&[f64]>,
        scratch: &mut Scratch,
        out: &mut dyn FnMut(&[f64], bool),
    ) {
        if !free.is_finite() {
            return;
        }
        macro_rules! dispatch {
            ($($n:literal),*) => {
                match self.dof() {
                    $($n => self.solve_n::<$n>(target, free, seed, scratch, out),)*
                    _ => {}
                }
            };
        }
        dispatch!(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }

    fn solve_n<const N: usize>(
        &self,
        target: &Matrix4,
        free: f64,
        seed: Option<&[f64]>,
        scratch: &mut Scratch,
        out: &mut dyn FnMut(&[f64], bool),
    ) {
        let limits = self.limits::<N>();
        // The containers are zeroed on every call: the smallest that holds the candidates.
        match &self.program {
            Some(p) if p.max_candidates <= 8 => {
                let mut solutions = Solutions::<N, 8>::new();
                self.closed_form(p, target, free, scratch, &limits, &mut solutions);
                emit(&mut solutions, seed, &limits, out);
            }
            Some(p) => {
                let mut solutions = Solutions::<N, MAX_CANDIDATES>::new();
                self.closed_form(p, target, free, scratch, &limits, &mut solutions);
                emit(&mut solutions, seed, &limits, out);
            }
            None if self.search.is_some() => {
                let mut solutions = Solutions::<N, SEARCH_CANDIDATES>::new();
                self.searched(target, free, &limits, &mut solutions);
                emit(&mut solutions, seed, &limits, out);
            }
            None => {
                let seeds: [[f64; N]; NUMERIC_SEEDS] = std::array::from_fn(|s| {
                    std::array::from_fn(|i| self.seeds.get(s * N + i).copied().unwrap_or(0.0))
                });
                let model = self.model(|q| self.chain.fk(q), &limits);
                let mut solutions = Solutions::<N, NUMERIC_SEEDS>::new();
                kinc_runtime::__private::numeric::<N, NUMERIC_SEEDS, _, _>(
                    target,
                    &model,
                    &seeds,
                    &mut solutions,
                );
                emit(&mut solutions, seed, &limits, out);
            }
        }
    }

    /// Runs the plan and checks its candidates into `solutions`.
    fn closed_form<const N: usize, const CAP: usize>(
        &self,
        program: &Program,
        target: &Matrix4,
        free: f64,
        scratch: &mut Scratch,
        limits: &Limits<N>,
        solutions: &mut Solutions<N, CAP>,
    ) {
        let mut raw = Candidates::<N, CAP>::new();
        program.run(target, free, scratch, &mut raw);
        let mut model = self.model(|q| self.chain.fk(q), limits);
        // A candidate that is a solution as it stands is accepted from its FK by the sines and
        // cosines its subproblems gave, as generated code's are (`fk_matrix_sc`).
        model.fk_sincos = Some(fk_sincos_of_current::<N>);
        CURRENT_CHAIN.set(Some(Arc::clone(&self.chain)));
        kinc_runtime::__private::finish(&raw, target, &model, solutions);
        CURRENT_CHAIN.set(None);
    }

    /// Runs the search solver (with the given joint, if any, at `free`) and checks its
    /// candidates into `solutions`.
    fn searched<const N: usize, const CAP: usize>(
        &self,
        target: &Matrix4,
        free: f64,
        limits: &Limits<N>,
        solutions: &mut Solutions<N, CAP>,
    ) {
        let Some(table) = &self.search else { return };
        let raw = super::search::candidates::<N, CAP>(table, target, free);
        let model = self.model(|q| self.chain.fk(q), limits);
        kinc_runtime::__private::finish(&raw, target, &model, solutions);
    }

    fn limits<const N: usize>(&self) -> Limits<N> {
        let array = |v: &[f64]| -> [f64; N] { std::array::from_fn(|i| v[i]) };
        Limits {
            lower: array(&self.lower),
            upper: array(&self.upper),
            revolute: std::array::from_fn(|i| self.revolute[i]),
        }
    }

    fn model<'a, const N: usize, F: Fn(&[f64; N]) -> Matrix4>(
        &'a self,
        fk: F,
        limits: &'a Limits<N>,
    ) -> ExactChain<'a, N, F, impl Fn(&[f64; N]) -> SMatrix<f64, 6, N> + 'a> {
        ExactChain {
            fk,
            jacobian: |q: &[f64; N]| self.chain.jacobian(q),
            task: &self.task,
            lower: &limits.lower,
            upper: &limits.upper,
            revolute: &limits.revolute,
            hold: self.hold,
            idealized: self.idealized,
            fk_sincos: None,
        }
    }
}

thread_local! {
    /// The chain whose FK [`fk_sincos_of_current`] computes, set by [`Executor`] around its
    /// call to [`kinc_runtime::__private::finish`]: `ExactChain::fk_sincos` is a plain `fn`, which cannot
    /// carry the chain it is for.
    static CURRENT_CHAIN: Cell<Option<Arc<FlatChain>>> = const { Cell::new(None) };
}

/// [`FlatChain::fk_sincos`] of the chain in [`CURRENT_CHAIN`] (NaN, which matches nothing,
/// when there is none).
fn fk_sincos_of_current<const N: usize>(q: &[f64; N], sin: &[f64; N], cos: &[f64; N]) -> Matrix4 {
    let chain = CURRENT_CHAIN.take();
    let pose = match &chain {
        Some(chain) => chain.fk_sincos(q, sin, cos),
        None => [[f64::NAN; 4]; 4],
    };
    CURRENT_CHAIN.set(chain);
    pose
}

/// A chain's joint limits as fixed-size arrays.
struct Limits<const N: usize> {
    lower: [f64; N],
    upper: [f64; N],
    revolute: [bool; N],
}

/// Passes the solutions to `out`; with a `seed`, each moved to its variant nearest the seed,
/// nearest first.
fn emit<const N: usize, const CAP: usize>(
    solutions: &mut Solutions<N, CAP>,
    seed: Option<&[f64]>,
    limits: &Limits<N>,
    out: &mut dyn FnMut(&[f64], bool),
) {
    if let Some(seed) = seed.filter(|s| s.len() == N) {
        let seed: [f64; N] = std::array::from_fn(|i| seed[i]);
        for q in solutions.as_mut_slice() {
            *q = kinc_runtime::ik::nearest_variant(
                q,
                &seed,
                &limits.lower,
                &limits.upper,
                &limits.revolute,
            );
        }
        solutions.sort_by_distance(&seed);
    }
    for (q, singular) in solutions.iter() {
        out(q, singular);
    }
}

/// The numeric solver's restart seeds for joints with these limits, one configuration after
/// another (the seeds generated code computes with the same `const fn`).
fn numeric_seeds(lower: &[f64], upper: &[f64], revolute: &[bool]) -> Vec<f64> {
    fn seeds_n<const N: usize>(lower: &[f64], upper: &[f64], revolute: &[bool]) -> Vec<f64> {
        let lower: [f64; N] = std::array::from_fn(|i| lower[i]);
        let upper: [f64; N] = std::array::from_fn(|i| upper[i]);
        let revolute: [bool; N] = std::array::from_fn(|i| revolute[i]);
        let seeds: [[f64; N]; NUMERIC_SEEDS] =
            kinc_runtime::__private::seeds(&lower, &upper, &revolute);
        seeds.concat()
    }
    macro_rules! dispatch {
        ($($n:literal),*) => {
            match lower.len().min(upper.len()).min(revolute.len()) {
                $($n => seeds_n::<$n>(lower, upper, revolute),)*
                _ => Vec::new(),
            }
        };
    }
    dispatch!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ik::Solver;
    use crate::sample::{SplitMix64, random_configuration};
    use std::path::PathBuf;

    fn robot_files() -> Vec<PathBuf> {
        let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots"));
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .expect("robots/ exists")
            .flatten()
            .map(|e| e.path())
            .filter(|p| {
                matches!(
                    p.extension().and_then(|e| e.to_str()),
                    Some("yaml" | "urdf")
                )
            })
            .collect();
        files.sort();
        assert!(files.len() > 30, "robots/ has the shipped robots");
        files
    }

    /// Every principal chain of every shipped robot, with its file name.
    fn shipped_chains() -> Vec<(String, Chain)> {
        let mut out = Vec::new();
        for path in robot_files() {
            let loaded = crate::front::load(&path);
            let model = loaded.model.expect("shipped robots are valid");
            let name = path.file_name().map(|n| n.to_string_lossy().to_string());
            for chain in model.principal_chains() {
                out.push((name.clone().unwrap_or_default(), chain));
            }
        }
        out
    }

    fn max_matrix_difference(a: &Matrix4, b: &Matrix4) -> f64 {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn flat_chain_matches_the_evaluator() {
        for (file, chain) in shipped_chains() {
            let flat = FlatChain::new(&chain);
            let mut rng = SplitMix64::new(7);
            for _ in 0..200 {
                let q = random_configuration(&chain, &mut rng);
                let expected = crate::eval::fk(&chain, &q).to_matrix();
                let d = max_matrix_difference(&flat.fk(&q), &expected);
                assert!(d < 1e-12, "{file} {}: fk differs by {d:e}", chain.label());
                let sin: Vec<f64> = q.iter().map(|x| x.sin()).collect();
                let cos: Vec<f64> = q.iter().map(|x| x.cos()).collect();
                let d = max_matrix_difference(&flat.fk_sincos(&q, &sin, &cos), &expected);
                assert!(
                    d < 1e-12,
                    "{file} {}: fk_sincos differs by {d:e}",
                    chain.label()
                );
                let mut columns = vec![[0.0; 6]; chain.dof()];
                flat.jacobian_columns(&q, &mut columns);
                let j = crate::eval::jacobian(&chain, &q);
                for (c, column) in columns.iter().enumerate() {
                    for (r, x) in column.iter().enumerate() {
                        let d = (x - j[(r, c)]).abs();
                        assert!(
                            d < 1e-12,
                            "{file} {}: J[{r},{c}] differs by {d:e}",
                            chain.label()
                        );
                    }
                }
            }
        }
    }

    /// A test pose: the configuration it comes from, and whether it is a regular one (random)
    /// or a special one (joints at 0: the wrist, elbow and shoulder singularities of the
    /// shipped arms; joints near 0; out of reach).
    struct Case {
        q: Vec<f64>,
        pose: Matrix4,
        regular: bool,
    }

    fn poses(chain: &Chain, count: usize, seed: u64) -> Vec<Case> {
        let mut rng = SplitMix64::new(seed);
        let mut out = Vec::new();
        for i in 0..count {
            let mut q = random_configuration(chain, &mut rng);
            match i % 8 {
                5 => q.iter_mut().skip(3).step_by(2).for_each(|x| *x = 0.0),
                6 => q.iter_mut().skip(4).for_each(|x| *x = 1e-6),
                7 => q.iter_mut().take(1).for_each(|x| *x = 0.0),
                _ => {}
            }
            let q: Vec<f64> = q
                .iter()
                .zip(&chain.variables)
                .map(|(x, v)| x.clamp(v.lower.unwrap_or(-10.0), v.upper.unwrap_or(10.0)))
                .collect();
            let pose = crate::eval::fk(chain, &q).to_matrix();
            out.push(Case {
                q,
                pose,
                regular: i % 8 < 5,
            });
        }
        let q = vec![0.0; chain.dof()];
        let mut pose = crate::eval::fk(chain, &q).to_matrix();
        pose[0][3] += 100.0;
        out.push(Case {
            q,
            pose,
            regular: false,
        });
        out
    }

    fn frame(pose: &Matrix4) -> Frame {
        Frame::new(
            Matrix3::from_fn(|r, c| pose[r][c]),
            Vector3::new(pose[0][3], pose[1][3], pose[2][3]),
        )
    }

    /// On regular poses the program's candidates are the interpreter's, in order. At a
    /// singular pose rounding decides between branches (a tangent root or two close ones, a
    /// degenerate subproblem or not), and the executor's arithmetic differs from the
    /// interpreter's in the last bits, so there the solutions are compared instead
    /// (`executors_give_the_solvers_solutions`).
    #[test]
    fn programs_give_the_interpreters_candidates() {
        let mut compiled = 0;
        for (file, chain) in shipped_chains() {
            let analysis = Analysis::of(&chain);
            let Some(plan) = &analysis.plan else { continue };
            let program = Program::compile(plan).expect("shipped plans compile");
            compiled += 1;
            let mut scratch = Scratch::default();
            for case in poses(&chain, 300, 11).iter().filter(|c| c.regular) {
                let free = analysis.free.map_or(0.0, |f| case.q[f]);
                let expected = plan.run(&frame(&case.pose), free);
                let got = run_dyn(&program, &case.pose, free, &mut scratch);
                let label = format!("{file} {} at {:?}", chain.label(), case.q);
                assert_eq!(got.len(), expected.len(), "{label}");
                for (g, e) in got.iter().zip(&expected) {
                    let tolerance = tolerance(&chain, &e.q, analysis.free);
                    let close = |a: &[f64], b: &[f64]| {
                        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
                    };
                    assert!(
                        chain.same_configuration(&g.0, &e.q, tolerance),
                        "{label}: q {:?} vs {:?} (tolerance {tolerance:e})",
                        g.0,
                        e.q
                    );
                    assert!(close(&g.1, &e.sin) && close(&g.2, &e.cos), "{label}: trig");
                    assert_eq!(g.3, e.singular, "{label}: singular flag");
                }
            }
        }
        assert!(
            compiled > 30,
            "most shipped chains have a plan ({compiled})"
        );
    }

    type Raw = (Vec<f64>, Vec<f64>, Vec<f64>, bool);

    /// How far two computations of the same solution may differ: 1e-9, plus rounding (1e-15)
    /// amplified by the conditioning of the chain's Jacobian at `q` (the ratio of its smallest
    /// to its largest singular value, without the free joint's column). Near a singularity a
    /// solution moves far along the almost-null direction for a tiny change of the pose, so
    /// the executor's arithmetic (exact plane rotations, terms folded once) and the
    /// interpreter's differ there by more than 1e-9, both being solutions.
    fn tolerance(chain: &Chain, q: &[f64], free: Option<usize>) -> f64 {
        let mut j = crate::eval::jacobian(chain, q);
        if let Some(f) = free {
            j = j.remove_column(f);
        }
        let s = j.singular_values();
        let conditioning = s.min() / s.max().max(f64::MIN_POSITIVE);
        1e-9 + 1e-15 / conditioning.max(1e-12)
    }

    /// [`Program::run`] for any number of variables, as vectors.
    fn run_dyn(program: &Program, pose: &Matrix4, free: f64, scratch: &mut Scratch) -> Vec<Raw> {
        fn run<const N: usize>(p: &Program, t: &Matrix4, f: f64, s: &mut Scratch) -> Vec<Raw> {
            let mut raw = Candidates::<N, MAX_CANDIDATES>::new();
            p.run(t, f, s, &mut raw);
            raw.iter()
                .map(|(q, sin, cos, singular)| (q.to_vec(), sin.to_vec(), cos.to_vec(), singular))
                .collect()
        }
        match program.dof() {
            1 => run::<1>(program, pose, free, scratch),
            2 => run::<2>(program, pose, free, scratch),
            3 => run::<3>(program, pose, free, scratch),
            4 => run::<4>(program, pose, free, scratch),
            5 => run::<5>(program, pose, free, scratch),
            6 => run::<6>(program, pose, free, scratch),
            7 => run::<7>(program, pose, free, scratch),
            n => panic!("no shipped closed-form chain has {n} variables"),
        }
    }

    fn solve(
        executor: &Executor,
        pose: &Matrix4,
        free: f64,
        seed: Option<&[f64]>,
        scratch: &mut Scratch,
    ) -> Vec<(Vec<f64>, bool)> {
        let mut out = Vec::new();
        executor.solve(pose, free, seed, scratch, &mut |q, singular| {
            out.push((q.to_vec(), singular))
        });
        out
    }

    #[test]
    fn executors_give_the_solvers_solutions() {
        for (file, chain) in shipped_chains() {
            let analysis = Analysis::of(&chain);
            let executor = Executor::new(&chain, &analysis).expect("shipped chains execute");
            let solver = Solver::new(&chain, &analysis);
            let mut scratch = Scratch::default();
            // The numeric solver runs 24 restarts of up to 100 steps: fewer poses.
            let count = if analysis.plan.is_some() || analysis.search.is_some() {
                200
            } else {
                8
            };
            let mut solved = 0;
            for case in poses(&chain, count, 23) {
                let free = analysis.free.map(|f| case.q[f]);
                let expected = solver.solve(&frame(&case.pose), free);
                let got = solve(
                    &executor,
                    &case.pose,
                    free.unwrap_or(0.0),
                    None,
                    &mut scratch,
                );
                let label = format!(
                    "{file} {} at {:?}: {got:?} vs {expected:?}",
                    chain.label(),
                    case.q
                );
                for (q, _) in &got {
                    let (p, r) = analysis.task.residual(&case.pose, &executor.chain().fk(q));
                    assert!(p.max(r) <= 1e-10, "{label}: residual {p:e} {r:e}");
                    let inside = q.iter().zip(&chain.variables).all(|(x, v)| {
                        v.lower.is_none_or(|lo| *x >= lo) && v.upper.is_none_or(|hi| *x <= hi)
                    });
                    assert!(inside, "{label}: outside the limits");
                }
                assert_eq!(got.is_empty(), expected.is_empty(), "{label}");
                if case.regular {
                    assert_eq!(got.len(), expected.len(), "{label}");
                    for (g, e) in got.iter().zip(&expected) {
                        let tolerance = tolerance(&chain, &e.q, analysis.free);
                        assert!(
                            chain.same_configuration(&g.0, &e.q, tolerance),
                            "{label} (tolerance {tolerance:e})"
                        );
                        assert_eq!(g.1, e.singular, "{label}: singular flag");
                    }
                }
                solved += usize::from(!got.is_empty());
            }
            assert!(
                solved > count / 2,
                "{file} {}: {solved} of {count}",
                chain.label()
            );
        }
    }

    /// `chain` with every length multiplied by `factor`.
    fn scaled(chain: &Chain, factor: f64) -> Chain {
        let mut out = chain.clone();
        for segment in &mut out.segments {
            segment.fixed_before.translation *= factor;
            segment.fixed_after.translation *= factor;
        }
        for v in out.variables.iter_mut().filter(|v| !v.is_rotational()) {
            v.lower = v.lower.map(|x| x * factor);
            v.upper = v.upper.map(|x| x * factor);
        }
        out
    }

    /// Tolerances are relative to the chain's size: every shipped chain shrunk to a
    /// ten-thousandth (a 0.1 mm planar arm, a UR5e 90 µm long) keeps its class and task, and
    /// its solutions are the full-size chain's.
    #[test]
    fn shrunk_chains_keep_their_class_and_solutions() {
        const FACTOR: f64 = 1e-4;
        for (file, chain) in shipped_chains() {
            let analysis = Analysis::of(&chain);
            if analysis.plan.is_none() && analysis.search.is_none() {
                continue;
            }
            let small = scaled(&chain, FACTOR);
            let small_analysis = Analysis::of(&small);
            let label = format!("{file} {}", chain.label());
            assert_eq!(small_analysis.class, analysis.class, "{label}");
            assert_eq!(
                small_analysis.task,
                analysis.task.with_length(small_analysis.task.length),
                "{label}"
            );
            assert!(
                small_analysis.task.length < 1e-3 * analysis.task.length.max(0.1),
                "{label}"
            );
            if let Some(free) = analysis.free {
                // The caller-given joint's analysis is measured alike.
                let given = Analysis::with_free(&small, free).expect("the same free joint");
                assert_eq!(given.task, small_analysis.task, "{label}");
            }
            let (solver, small_solver) = (
                Solver::new(&chain, &analysis),
                Solver::new(&small, &small_analysis),
            );
            for case in poses(&chain, 40, 31).iter().filter(|c| c.regular) {
                let free = analysis.free.map(|f| case.q[f]);
                let expected = solver.solve(&frame(&case.pose), free);
                // Slides move a ten-thousandth as far; the free joint of the 7-DOF arms turns.
                let to_small = |q: &[f64], factor: f64| -> Vec<f64> {
                    q.iter()
                        .zip(&chain.variables)
                        .map(|(x, v)| if v.is_rotational() { *x } else { x * factor })
                        .collect()
                };
                let small_pose = crate::eval::fk(&small, &to_small(&case.q, FACTOR));
                let got = small_solver.solve(&small_pose, free);
                assert_eq!(
                    got.len(),
                    expected.len(),
                    "{label} at {:?}: {got:?} vs {expected:?}",
                    case.q
                );
                for (g, e) in got.iter().zip(&expected) {
                    let tolerance = tolerance(&chain, &e.q, analysis.free);
                    assert!(
                        chain.same_configuration(&to_small(&g.q, 1.0 / FACTOR), &e.q, tolerance),
                        "{label} at {:?}: {:?} vs {:?}",
                        case.q,
                        g.q,
                        e.q
                    );
                }
            }
        }
    }

    #[test]
    fn a_seed_orders_solutions_by_distance_and_picks_the_nearest_variant() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5e.yaml");
        let model = crate::front::load(path).model.expect("valid");
        let chain = model.main_chain().expect("chain");
        let executor = Executor::new(&chain, &Analysis::of(&chain)).expect("executes");
        let mut scratch = Scratch::default();
        let q = [0.4, -1.1, 1.3, -0.6, 1.2, 0.3];
        let pose = executor.chain().fk(&q);
        // The seed is the source configuration with joint 1 moved by a full turn: the nearest
        // solution is that exact variant.
        let seed = [0.4 - std::f64::consts::TAU, -1.1, 1.3, -0.6, 1.2, 0.3];
        let sorted = solve(&executor, &pose, 0.0, Some(&seed), &mut scratch);
        assert!(sorted.len() > 1);
        assert!((sorted[0].0[0] - seed[0]).abs() < 1e-9, "{:?}", sorted[0]);
        let distance = |a: &[f64]| {
            a.iter()
                .zip(&seed)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
        };
        assert!(
            sorted
                .windows(2)
                .all(|w| distance(&w[0].0) <= distance(&w[1].0))
        );
        let unsorted = solve(&executor, &pose, 0.0, None, &mut scratch);
        assert_eq!(unsorted.len(), sorted.len());
    }

    #[test]
    fn non_finite_input_has_no_solutions() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/panda.yaml");
        let model = crate::front::load(path).model.expect("valid");
        let chain = model.main_chain().expect("chain");
        let executor = Executor::new(&chain, &Analysis::of(&chain)).expect("executes");
        let mut scratch = Scratch::default();
        let q = [0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7];
        let mut pose = executor.chain().fk(&q);
        assert!(!solve(&executor, &pose, 0.7, None, &mut scratch).is_empty());
        assert!(solve(&executor, &pose, f64::NAN, None, &mut scratch).is_empty());
        pose[1][3] = f64::INFINITY;
        assert!(solve(&executor, &pose, 0.7, None, &mut scratch).is_empty());
    }

    #[test]
    fn bad_plans_are_errors() {
        let plan = Plan {
            thetas: 1,
            registers: 0,
            steps: vec![Step::Assign {
                theta: 0,
                value: ScalarExpr::Theta(0),
                angle: true,
            }],
            outputs: vec![Output {
                theta: 0,
                sign: 1.0,
            }],
            invert_target: false,
            free: None,
        };
        assert!(matches!(
            Program::compile(&plan),
            Err(ExecError::Plan { .. })
        ));
    }
}
