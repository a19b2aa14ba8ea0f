//! IK as a caller asks for it at run time: a tool and a base frame, joint limits tighter than
//! the robot's, a seed, and a policy for the free joint of a 7-DOF arm, over any generated
//! chain ([`InverseKinematics`]).
//!
//! The defaults ask nothing more than the generated `ik` does. With a seed, the solutions
//! come nearest first, each revolute joint at the `θ + 2πk` nearest the seed, and at a
//! singularity (where a joint pair is degenerate, as a UR wrist at q5 = 0) the representative
//! is slid along the self-motion towards the seed, and the seed itself refined onto the
//! solutions gives the seed's own split. Without a seed, a singular representative outside
//! the request's limits is slid within them.
//!
//! ```
//! # use kinc_runtime::{InverseKinematics, Kinematics, ik::{IkRequest, FreeJoint}};
//! # use nalgebra::Isometry3;
//! fn solve<R: InverseKinematics<7>>(pose: &Isometry3<f64>, seed: &[f64; 7]) -> usize {
//!     let request = IkRequest::new()
//!         .tool(Isometry3::translation(0.0, 0.0, 0.1))
//!         .limit(0, -1.0, 1.0)
//!         .seed(*seed)
//!         .free(FreeJoint::Nearest);
//!     request.solve::<R, 16>(pose).len()
//! }
//! ```

use super::limits::nearest_variant;
use super::nullspace::{self, lost_rank, task_jacobian};
use super::numeric::seeds;
use super::refine::{ExactChain, Objective, REFINE_ITERATIONS, damped_least_squares, refine};
use super::solutions::{Sink, SolutionSet, Solutions};
use super::task::Task;
use crate::__private::tolerance::{ACCEPT, DUPLICATE};
use crate::{InverseKinematics, isometry_from_matrix, matrix_from_isometry};
use core::f64::consts::PI;
use core::marker::PhantomData;
use nalgebra::{Isometry3, SMatrix};

/// The most free-joint values one sweep solves for.
pub const MAX_SWEEP: usize = 100_000;

/// Linearised steps along the self-motion a singular solution takes towards the seed (a UR
/// wrist at q5 = 0 may have to turn q2 + q3 + q4 by up to π).
const SLIDE_STEPS: usize = 64;

/// Least-squares starts (besides the seed) for the nearest reachable pose
/// ([`IkRequest::closest`]).
const CLOSEST_RESTARTS: usize = 32;

/// Values of the free joint [`IkRequest::free_intervals`] samples across its range.
pub const FREE_SAMPLES: usize = 721;

/// How precisely [`IkRequest::free_intervals`] finds an interval's ends (rad, or m).
pub const FREE_TOLERANCE: f64 = 1e-9;

/// A chain that requests are solved on: generated code (through [`Generated`]) or kinc's
/// interpreter, which implements it too so that the command line answers requests alike.
pub trait IkChain<const N: usize> {
    /// Lower position limits.
    fn lower(&self) -> [f64; N];
    /// Upper position limits.
    fn upper(&self) -> [f64; N];
    /// Which joints are angles.
    fn revolute(&self) -> [bool; N];
    /// The pose components IK constrains.
    fn task(&self) -> Task;
    /// The joint the caller gives, if any.
    fn free_joint(&self) -> Option<usize>;
    /// The tip pose.
    fn fk_matrix(&self, q: &[f64; N]) -> [[f64; 4]; 4];
    /// The geometric Jacobian.
    fn jacobian(&self, q: &[f64; N]) -> SMatrix<f64, 6, N>;
    /// Every solution for a tip target with the free joint at `free`, within the limits.
    fn solutions(&self, target: &[[f64; 4]; 4], free: f64, out: &mut dyn Sink<N>);
}

/// A generated chain type as an [`IkChain`].
pub struct Generated<R>(PhantomData<R>);

impl<R> Generated<R> {
    /// The chain `R`.
    pub const fn new() -> Self {
        Generated(PhantomData)
    }
}

impl<R> Default for Generated<R> {
    fn default() -> Self {
        Self::new()
    }
}

impl<R: InverseKinematics<N>, const N: usize> IkChain<N> for Generated<R> {
    fn lower(&self) -> [f64; N] {
        R::LOWER
    }
    fn upper(&self) -> [f64; N] {
        R::UPPER
    }
    fn revolute(&self) -> [bool; N] {
        R::REVOLUTE
    }
    fn task(&self) -> Task {
        R::TASK
    }
    fn free_joint(&self) -> Option<usize> {
        R::FREE_JOINT
    }
    fn fk_matrix(&self, q: &[f64; N]) -> [[f64; 4]; 4] {
        R::fk_matrix(q)
    }
    fn jacobian(&self, q: &[f64; N]) -> SMatrix<f64, 6, N> {
        R::jacobian(q)
    }
    fn solutions(&self, target: &[[f64; 4]; 4], free: f64, out: &mut dyn Sink<N>) {
        let solutions = R::ik_with(&isometry_from_matrix(target), free);
        for (i, q) in solutions.as_ref().iter().enumerate() {
            out.push(*q, solutions.is_singular(i));
        }
    }
}

/// How the free joint of a 7-DOF arm (the one [`InverseKinematics::FREE_JOINT`] names) is
/// chosen; chains without one ignore it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FreeJoint {
    /// This value.
    Value(f64),
    /// The value whose solutions come nearest the seed (the middle of the limits without a
    /// seed).
    Nearest,
    /// Every value from the lower to the upper limit (`-π` to `π` where unbounded) in steps
    /// of this size, with the solutions of all of them.
    Sweep(f64),
}

/// What a caller asks of one IK solve; built with [`IkRequest::new`] and the setters, solved
/// with [`IkRequest::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkRequest<const N: usize> {
    /// The tool (TCP) frame in the chain's tip frame: the pose given is the tool's.
    pub tool: Option<Isometry3<f64>>,
    /// The chain's base frame in the caller's world frame: the pose given is in the world.
    pub base: Option<Isometry3<f64>>,
    /// Lower limits, applied on top of the robot's (`-inf` for none).
    pub lower: [f64; N],
    /// Upper limits, applied on top of the robot's (`+inf` for none).
    pub upper: [f64; N],
    /// The configuration the solutions should be near.
    pub seed: Option<[f64; N]>,
    /// The free-joint policy.
    pub free: FreeJoint,
    /// For a pose out of reach, solve the nearest pose the chain reaches instead
    /// ([`IkRequest::closest`]).
    pub closest: bool,
}

/// Whether a request's solutions reach the pose asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    /// They do (or there are none).
    Exact,
    /// The pose is out of reach and the request asked for the closest ([`IkRequest::closest`]):
    /// they are every solution of the nearest pose the chain reaches, and their FK shows how
    /// far that is.
    Nearest,
}

impl<const N: usize> Default for IkRequest<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> IkRequest<N> {
    /// No tool, no base, the robot's limits, no seed, free joint at 0.
    pub const fn new() -> Self {
        IkRequest {
            tool: None,
            base: None,
            lower: [f64::NEG_INFINITY; N],
            upper: [f64::INFINITY; N],
            seed: None,
            free: FreeJoint::Value(0.0),
            closest: false,
        }
    }

    /// The tool frame in the tip frame.
    pub fn tool(mut self, tool: Isometry3<f64>) -> Self {
        self.tool = Some(tool);
        self
    }

    /// The base frame in the world frame.
    pub fn base(mut self, base: Isometry3<f64>) -> Self {
        self.base = Some(base);
        self
    }

    /// Limits for joint `joint` (index in `JOINT_NAMES`), on top of the robot's; ignored for
    /// an index out of range.
    pub fn limit(mut self, joint: usize, lower: f64, upper: f64) -> Self {
        if joint < N {
            self.lower[joint] = lower;
            self.upper[joint] = upper;
        }
        self
    }

    /// A seed: solutions nearest it first.
    pub fn seed(mut self, seed: [f64; N]) -> Self {
        self.seed = Some(seed);
        self
    }

    /// The free-joint policy.
    pub fn free(mut self, free: FreeJoint) -> Self {
        self.free = free;
        self
    }

    /// For a pose out of reach (a 5-DOF arm given a full pose rounded to 0.1 mm, a point just
    /// beyond the workspace), the solutions of the nearest pose the chain reaches instead:
    /// nearest by least squares over the task's components (metres and radians), from the
    /// seed and from restarts across the limits, and then solved exactly. [`IkRequest::solve_on`]
    /// says when this happened ([`Reach::Nearest`]). Ignored by a free-joint sweep.
    ///
    /// ```
    /// use kinc_runtime::ik::IkRequest;
    /// assert!(IkRequest::<6>::new().closest().closest);
    /// ```
    pub fn closest(mut self) -> Self {
        self.closest = true;
        self
    }

    /// The tip pose, in the chain's base frame, that puts the tool at `pose` (in the world).
    pub fn tip_target(&self, pose: &Isometry3<f64>) -> Isometry3<f64> {
        let mut target = *pose;
        if let Some(base) = &self.base {
            target = base.inverse() * target;
        }
        if let Some(tool) = &self.tool {
            target *= tool.inverse();
        }
        target
    }

    /// The limits in force: the robot's and the request's, whichever is tighter.
    pub fn limits(&self, chain: &impl IkChain<N>) -> ([f64; N], [f64; N]) {
        let (lower, upper) = (chain.lower(), chain.upper());
        (
            core::array::from_fn(|i| lower[i].max(self.lower[i])),
            core::array::from_fn(|i| upper[i].min(self.upper[i])),
        )
    }

    /// Every solution of the request for the tool pose `pose` on the generated chain `R`, up
    /// to `CAP` (the result says when it was truncated).
    pub fn solve<R: InverseKinematics<N>, const CAP: usize>(
        &self,
        pose: &Isometry3<f64>,
    ) -> Solutions<N, CAP> {
        let mut out = Solutions::new();
        self.solve_on(&Generated::<R>::new(), pose, &mut out);
        out
    }

    /// The intervals of the free joint's values (within its limits) at which the tool pose
    /// `pose` has solutions under the request's limits, on the generated chain `R` (see
    /// [`IkRequest::free_intervals_on`]).
    pub fn free_intervals<R: InverseKinematics<N>>(
        &self,
        pose: &Isometry3<f64>,
        out: &mut [(f64, f64)],
    ) -> usize {
        self.free_intervals_on(&Generated::<R>::new(), pose, out)
    }

    /// The intervals of the free joint's values at which `pose` has solutions under the
    /// request's limits, lowest first, into `out`; returns how many (0 for a chain without a
    /// free joint, or an unreachable pose). The joint's range (its limits, within ±π for a
    /// revolute joint) is sampled at [`FREE_SAMPLES`] values and each change between solvable
    /// and not is bisected to [`FREE_TOLERANCE`]: an interval narrower than a sample step can
    /// be missed. The request's own free-joint policy is not used.
    ///
    /// ```
    /// # use kinc_runtime::{InverseKinematics, ik::IkRequest};
    /// # use nalgebra::Isometry3;
    /// fn widest<R: InverseKinematics<7>>(pose: &Isometry3<f64>) -> Option<(f64, f64)> {
    ///     let mut intervals = [(0.0, 0.0); 8];
    ///     let count = IkRequest::new().free_intervals::<R>(pose, &mut intervals);
    ///     intervals[..count].iter().copied().max_by(|a, b| (a.1 - a.0).total_cmp(&(b.1 - b.0)))
    /// }
    /// ```
    pub fn free_intervals_on(
        &self,
        chain: &impl IkChain<N>,
        pose: &Isometry3<f64>,
        out: &mut [(f64, f64)],
    ) -> usize {
        let Some(free) = chain.free_joint() else {
            return 0;
        };
        let (lower, upper) = self.limits(chain);
        let (from, to) = free_range(lower[free], upper[free], chain.revolute()[free]);
        if from.partial_cmp(&to).is_none_or(|o| o.is_gt()) || !(to - from).is_finite() {
            return 0;
        }
        let request = IkRequest {
            seed: None,
            ..*self
        };
        let solvable = |value: f64| {
            let mut found = Solutions::<N, 64>::new();
            request
                .free(FreeJoint::Value(value))
                .solve_on(chain, pose, &mut found);
            !found.is_empty()
        };
        // The boundary between `inside` (solvable) and `outside`, to FREE_TOLERANCE.
        let edge = |mut inside: f64, mut outside: f64| {
            while (outside - inside).abs() > FREE_TOLERANCE {
                let middle = 0.5 * (inside + outside);
                if solvable(middle) {
                    inside = middle;
                } else {
                    outside = middle;
                }
            }
            inside
        };
        let step = (to - from) / (FREE_SAMPLES - 1) as f64;
        let mut count = 0;
        let mut open: Option<f64> = None;
        let mut previous = from;
        for k in 0..FREE_SAMPLES {
            let value = if k + 1 == FREE_SAMPLES {
                to
            } else {
                from + k as f64 * step
            };
            match (solvable(value), open) {
                (true, None) => open = Some(if k == 0 { value } else { edge(value, previous) }),
                (false, Some(start)) => {
                    if count < out.len() {
                        out[count] = (start, edge(previous, value));
                    }
                    count += 1;
                    open = None;
                }
                _ => {}
            }
            previous = value;
        }
        if let Some(start) = open {
            if count < out.len() {
                out[count] = (start, to);
            }
            count += 1;
        }
        count.min(out.len())
    }

    /// [`IkRequest::solve`] on any [`IkChain`], into a given container (cleared first), and
    /// whether the solutions reach `pose` or, asked for the [closest](IkRequest::closest), the
    /// nearest pose the chain reaches.
    pub fn solve_on<const CAP: usize>(
        &self,
        chain: &impl IkChain<N>,
        pose: &Isometry3<f64>,
        out: &mut Solutions<N, CAP>,
    ) -> Reach {
        *out = Solutions::new();
        let (lower, upper) = self.limits(chain);
        if (0..N).any(|i| lower[i].partial_cmp(&upper[i]).is_none_or(|o| o.is_gt())) {
            return Reach::Exact;
        }
        let solver = Solver {
            chain,
            request: self,
            target: matrix_from_isometry(&self.tip_target(pose)),
            lower,
            upper,
            task: chain.task(),
            revolute: chain.revolute(),
            hold: chain.free_joint(),
        };
        let free = match (solver.hold, self.free) {
            (None, _) => Some(0.0),
            (Some(_), FreeJoint::Value(value)) => Some(value),
            (Some(free), FreeJoint::Sweep(step)) => {
                let (from, to) = free_range(lower[free], upper[free], solver.revolute[free]);
                if step.is_nan() || step <= 0.0 || !(to - from).is_finite() {
                    return Reach::Exact;
                }
                // `as usize` truncates toward zero, which is the floor of this non-negative
                // count (and `f64::floor` is not in `core`).
                let steps = ((to - from) / step).min(MAX_SWEEP as f64) as usize;
                for k in 0..=steps {
                    solver.collect(from + k as f64 * step, out);
                }
                None
            }
            (Some(free), FreeJoint::Nearest) => Some(solver.nearest_free_value(free)),
        };
        let mut reach = Reach::Exact;
        if let Some(free) = free {
            solver.collect(free, out);
            if self.closest && out.is_empty() {
                solver.nearest_reached(free, out);
                if !out.is_empty() {
                    reach = Reach::Nearest;
                }
            }
        }
        if let Some(seed) = &self.seed {
            out.sort_by_distance(seed);
        }
        reach
    }
}

/// The range a free joint is swept or searched over.
fn free_range(lower: f64, upper: f64, revolute: bool) -> (f64, f64) {
    if revolute {
        (lower.max(-PI), upper.min(PI))
    } else {
        (lower, upper)
    }
}

/// One request's solve: the tip target and the limits in force.
struct Solver<'a, C, const N: usize> {
    chain: &'a C,
    request: &'a IkRequest<N>,
    target: [[f64; 4]; 4],
    lower: [f64; N],
    upper: [f64; N],
    task: Task,
    revolute: [bool; N],
    hold: Option<usize>,
}

impl<C: IkChain<N>, const N: usize> Solver<'_, C, N> {
    /// Adds the solutions for one free-joint value to `out`.
    fn collect<const CAP: usize>(&self, free: f64, out: &mut Solutions<N, CAP>) {
        let mut solutions = Solutions::<N, 64>::new();
        self.chain.solutions(&self.target, free, &mut solutions);
        for (q, flagged) in solutions.iter() {
            let goal = self.goal(q, free);
            let mut q = nearest_variant(q, &goal, &self.lower, &self.upper, &self.revolute);
            let singular = flagged || self.is_singular_at(&q);
            if singular {
                self.slide_toward(&mut q, &goal);
            }
            self.push_new(q, singular, out);
        }
        // The seed refined onto the solutions: at a singularity the slide from the
        // representative can stop at a point of the self-motion nearer the seed than its
        // neighbours but not the seed's own split, which this finds (an extra representative
        // of its continuum when the slide found another); near one, the closed form's
        // candidates may refine to other solutions than the seed's. A solution found again is
        // not added twice.
        if let Some(seed) = self.request.seed {
            let mut q = self.goal(&seed, free);
            let residual = refine(&mut q, &self.target, &self.exact(), REFINE_ITERATIONS);
            if residual <= ACCEPT && q.iter().all(|x| x.is_finite()) {
                let singular = self.is_singular_at(&q);
                self.push_new(q, singular, out);
            }
        }
    }

    /// Whether the task Jacobian at `q` has lost rank.
    fn is_singular_at(&self, q: &[f64; N]) -> bool {
        lost_rank(&self.chain.jacobian(q), &self.task, self.hold)
    }

    /// For a target out of reach: every solution of the nearest pose the chain reaches within
    /// the limits (with the free joint at `free`), found by least squares from the seed and
    /// from restarts across the limits, then solved exactly; the least-squares configuration
    /// itself where the exact solve finds none.
    fn nearest_reached<const CAP: usize>(&self, free: f64, out: &mut Solutions<N, CAP>) {
        let restarts: [[f64; N]; CLOSEST_RESTARTS] =
            seeds(&self.lower, &self.upper, &self.revolute);
        let chain = self.exact();
        let mut best: Option<([f64; N], f64)> = None;
        for start in self.request.seed.iter().chain(&restarts) {
            let mut q = *start;
            if let Some(f) = self.hold {
                q[f] = free;
            }
            let error = damped_least_squares(
                &mut q,
                &self.target,
                &chain,
                100,
                1e-3,
                true,
                Objective::Nearest,
            );
            if error.is_finite() && best.is_none_or(|(_, lowest)| error < lowest) {
                best = Some((q, error));
            }
        }
        let Some((q, _)) = best else {
            return;
        };
        let reached = Solver {
            target: self.chain.fk_matrix(&q),
            ..*self
        };
        reached.collect(free, out);
        if out.is_empty() {
            reached.push_new(q, self.is_singular_at(&q), out);
        }
    }

    /// Adds `q` to `out` if it is within the limits and not there yet.
    fn push_new<const CAP: usize>(&self, q: [f64; N], singular: bool, out: &mut Solutions<N, CAP>) {
        let within = (0..N).all(|j| q[j] >= self.lower[j] && q[j] <= self.upper[j]);
        let known = out
            .as_slice()
            .iter()
            .any(|p| p.iter().zip(&q).all(|(a, b)| (a - b).abs() <= DUPLICATE));
        if within && !known {
            out.push(q, singular);
        }
    }

    /// The chain's exact model under the request's limits, for refinement.
    #[allow(clippy::type_complexity)] // closures over `self`: no type alias can name them
    fn exact(
        &self,
    ) -> ExactChain<
        '_,
        N,
        impl Fn(&[f64; N]) -> [[f64; 4]; 4] + '_,
        impl Fn(&[f64; N]) -> SMatrix<f64, 6, N> + '_,
    > {
        ExactChain {
            fk: |q: &[f64; N]| self.chain.fk_matrix(q),
            jacobian: |q: &[f64; N]| self.chain.jacobian(q),
            task: &self.task,
            lower: &self.lower,
            upper: &self.upper,
            revolute: &self.revolute,
            hold: self.hold,
            idealized: false,
            fk_sincos: None,
        }
    }

    /// Where a solution should be moved towards: the seed (with the free joint at its given
    /// value), else the solution itself clamped within the limits.
    fn goal(&self, q: &[f64; N], free: f64) -> [f64; N] {
        let mut goal = match &self.request.seed {
            Some(seed) => *seed,
            None => core::array::from_fn(|i| q[i].clamp(self.lower[i], self.upper[i])),
        };
        if let Some(f) = self.hold {
            goal[f] = free;
        }
        goal
    }

    /// Moves a singular solution along its self-motion towards `goal`, keeping it a solution
    /// of `target` (refined on the exact model); keeps `q` unless the move brings it nearer.
    fn slide_toward(&self, q: &mut [f64; N], goal: &[f64; N]) {
        let chain = self.exact();
        let mut moved = *q;
        for _ in 0..SLIDE_STEPS {
            let a = task_jacobian(&self.chain.jacobian(&moved), &self.task, self.hold);
            let toward: [f64; N] = core::array::from_fn(|i| goal[i] - moved[i]);
            let step = nullspace::self_motion(&a, &self.task, &toward);
            // Along the self-motion, the stretch within the limits, and in it the point
            // nearest the full step.
            let (mut from, mut to) = (f64::NEG_INFINITY, f64::INFINITY);
            for i in 0..N {
                if step[i] != 0.0 {
                    let (a, b) = (
                        (self.lower[i] - moved[i]) / step[i],
                        (self.upper[i] - moved[i]) / step[i],
                    );
                    from = from.max(a.min(b));
                    to = to.min(a.max(b));
                }
            }
            let t = if from <= to {
                1.0f64.clamp(from, to)
            } else {
                1.0
            };
            let size = step.iter().fold(0.0f64, |m, s| m.max((t * s).abs()));
            for i in 0..N {
                moved[i] = (moved[i] + t * step[i]).clamp(self.lower[i], self.upper[i]);
            }
            let residual = refine(&mut moved, &self.target, &chain, REFINE_ITERATIONS);
            if residual.is_nan() || residual > ACCEPT {
                return;
            }
            if size <= 1e-12 {
                break;
            }
        }
        if distance(&moved, goal) < distance(q, goal) {
            *q = moved;
        }
    }

    /// The free-joint value whose solutions come nearest the seed: the seed's own value when
    /// it has solutions, else the best of a coarse scan, refined by golden-section search.
    fn nearest_free_value(&self, free: usize) -> f64 {
        let (from, to) = free_range(self.lower[free], self.upper[free], self.revolute[free]);
        let Some(seed) = self.request.seed else {
            return if (to - from).is_finite() {
                0.5 * (from + to)
            } else {
                0.0
            };
        };
        let cost = |value: f64| -> f64 {
            let mut out = Solutions::<N, 64>::new();
            self.collect(value, &mut out);
            out.as_slice()
                .iter()
                .map(|q| distance(q, &seed))
                .fold(f64::INFINITY, f64::min)
        };
        let own = seed[free].clamp(from, to);
        if cost(own) <= 1e-18 || !(to - from).is_finite() {
            return own;
        }
        const SCAN: usize = 64;
        let width = (to - from) / SCAN as f64;
        let (mut best, mut best_cost) = (own, cost(own));
        for k in 0..=SCAN {
            let value = from + k as f64 * width;
            let c = cost(value);
            if c < best_cost {
                (best, best_cost) = (value, c);
            }
        }
        // Golden-section search around the best sample.
        let ratio = 0.5 * (crate::math::sqrt(5.0) - 1.0);
        let (mut a, mut b) = ((best - width).max(from), (best + width).min(to));
        for _ in 0..40 {
            let x1 = b - ratio * (b - a);
            let x2 = a + ratio * (b - a);
            if cost(x1) <= cost(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        let middle = 0.5 * (a + b);
        if cost(middle) < best_cost {
            middle
        } else {
            best
        }
    }
}

fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}
