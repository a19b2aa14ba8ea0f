//! The interpreter's solver: a chain's IK run through the plan interpreter (or the numeric
//! solver) and the same checking, refinement and limit handling that generated code uses. It
//! is the oracle generated IK is tested against.

use super::Analysis;
use super::run::Candidate;
use crate::chain::Chain;
use crate::geom::Frame;

/// One IK solution.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Chain variables (rad, m), within the limits.
    pub q: Vec<f64>,
    /// A representative of a singular case.
    pub singular: bool,
}

/// Runs a chain's IK through the plan interpreter (or the numeric solver) and the same
/// checking, refinement and limit handling that generated code uses.
pub struct Solver<'a> {
    chain: &'a Chain,
    analysis: &'a Analysis,
    lower: Vec<f64>,
    upper: Vec<f64>,
    revolute: Vec<bool>,
}

/// Restart seeds for the numeric solver.
pub const NUMERIC_SEEDS: usize = 24;

/// Candidates the search solver of an offset-wrist chain may return (a 6R has at most 16
/// solutions; near-duplicates and spurious near-roots take the rest): the interpreter's,
/// the executor's and generated code's bound.
pub const SEARCH_CANDIDATES: usize = 32;

impl<'a> Solver<'a> {
    /// A solver for `chain` with its `analysis`.
    pub fn new(chain: &'a Chain, analysis: &'a Analysis) -> Solver<'a> {
        Solver {
            chain,
            analysis,
            lower: chain
                .variables
                .iter()
                .map(|v| v.lower.unwrap_or(f64::NEG_INFINITY))
                .collect(),
            upper: chain
                .variables
                .iter()
                .map(|v| v.upper.unwrap_or(f64::INFINITY))
                .collect(),
            revolute: chain.variables.iter().map(|v| v.is_rotational()).collect(),
        }
    }

    /// The plan's raw candidates (no checks, no limits).
    pub fn candidates(&self, target: &Frame, free: Option<f64>) -> Vec<Candidate> {
        match &self.analysis.plan {
            Some(plan) => plan.run(target, free.unwrap_or(0.0)),
            None => Vec::new(),
        }
    }

    /// Every solution for the tip pose `target` (and the free joint's value, for 7-DOF arms;
    /// `0` when not given), checked on the exact model, within the limits, without repeats.
    pub fn solve(&self, target: &Frame, free: Option<f64>) -> Vec<Solution> {
        macro_rules! dispatch {
            ($($n:literal),*) => {
                match self.chain.dof() {
                    $($n => self.solve_n::<$n>(target, free),)*
                    _ => Vec::new(),
                }
            };
        }
        dispatch!(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
    }

    fn solve_n<const N: usize>(&self, target: &Frame, free: Option<f64>) -> Vec<Solution> {
        let chain = self.chain;
        let fk = |q: &[f64; N]| crate::eval::fk(chain, q).to_matrix();
        let jacobian = |q: &[f64; N]| {
            let j = crate::eval::jacobian(chain, q);
            nalgebra::SMatrix::<f64, 6, N>::from_fn(|r, c| j[(r, c)])
        };
        let array = |v: &[f64]| -> [f64; N] { std::array::from_fn(|i| v[i]) };
        let (lower, upper, revolute) = (
            array(&self.lower),
            array(&self.upper),
            std::array::from_fn(|i| self.revolute[i]),
        );
        let exact = kinc_runtime::__private::ExactChain {
            fk,
            jacobian,
            task: &self.analysis.task,
            lower: &lower,
            upper: &upper,
            revolute: &revolute,
            hold: self.analysis.free,
            idealized: self.analysis.idealized(),
            fk_sincos: None,
        };
        let target_matrix = target.to_matrix();
        let mut out = Collect::<N>(Vec::new());
        match (&self.analysis.plan, &self.analysis.search) {
            (None, Some(table)) => {
                let raw = super::search::candidates::<N, SEARCH_CANDIDATES>(
                    table,
                    &target_matrix,
                    free.unwrap_or(0.0),
                );
                kinc_runtime::__private::finish(&raw, &target_matrix, &exact, &mut out);
            }
            (Some(plan), _) => {
                let mut raw = kinc_runtime::__private::Candidates::<N, 64>::new();
                for c in plan.run(target, free.unwrap_or(0.0)) {
                    raw.push(array(&c.q), array(&c.sin), array(&c.cos), c.singular);
                }
                kinc_runtime::__private::finish(&raw, &target_matrix, &exact, &mut out);
            }
            (None, None) => {
                let seeds: [[f64; N]; NUMERIC_SEEDS] =
                    kinc_runtime::__private::seeds(&lower, &upper, &revolute);
                kinc_runtime::__private::numeric::<N, NUMERIC_SEEDS, _, _>(
                    &target_matrix,
                    &exact,
                    &seeds,
                    &mut out,
                );
            }
        }
        out.0
            .into_iter()
            .map(|(q, singular)| Solution {
                q: q.to_vec(),
                singular,
            })
            .collect()
    }
}

/// The interpreter's solver for a chain of `N` joint variables as a
/// [`kinc_runtime::ik::IkChain`], so that run-time requests (tool and base frames, limits,
/// seeds, free-joint policies, paths) are answered by the same code as for generated chains.
///
/// ```
/// # let model = kinc::front::load("../../robots/ur5e.yaml").model.unwrap();
/// let chain = model.main_chain().unwrap();
/// let analysis = kinc::ik::Analysis::of(&chain);
/// let solver = kinc::ik::Solver::new(&chain, &analysis);
/// let interpreted = kinc::ik::Interpreted::<6>::new(&solver).expect("6 joints");
/// let pose = kinc::eval::fk(&chain, &[0.1, -1.0, 1.2, 0.3, 0.0, 0.5]).to_isometry();
/// let seed = [0.1, -1.0, 1.2, 0.3, 0.0, 0.5];
/// let mut out = kinc_runtime::ik::Solutions::<6, 16>::new();
/// kinc_runtime::ik::IkRequest::new().seed(seed).solve_on(&interpreted, &pose, &mut out);
/// assert!((out.as_slice()[0][5] - 0.5).abs() < 1e-8);
/// ```
pub struct Interpreted<'s, 'a, const N: usize> {
    solver: &'s Solver<'a>,
}

impl<'s, 'a, const N: usize> Interpreted<'s, 'a, N> {
    /// The solver as a chain of `N` joint variables; `None` if the chain has another number.
    pub fn new(solver: &'s Solver<'a>) -> Option<Self> {
        (solver.chain.dof() == N).then_some(Interpreted { solver })
    }
}

impl<const N: usize> kinc_runtime::ik::IkChain<N> for Interpreted<'_, '_, N> {
    fn lower(&self) -> [f64; N] {
        std::array::from_fn(|i| self.solver.lower[i])
    }
    fn upper(&self) -> [f64; N] {
        std::array::from_fn(|i| self.solver.upper[i])
    }
    fn revolute(&self) -> [bool; N] {
        std::array::from_fn(|i| self.solver.revolute[i])
    }
    fn task(&self) -> kinc_runtime::ik::Task {
        self.solver.analysis.task
    }
    fn free_joint(&self) -> Option<usize> {
        self.solver.analysis.free
    }
    fn fk_matrix(&self, q: &[f64; N]) -> [[f64; 4]; 4] {
        crate::eval::fk(self.solver.chain, q).to_matrix()
    }
    fn jacobian(&self, q: &[f64; N]) -> nalgebra::SMatrix<f64, 6, N> {
        let j = crate::eval::jacobian(self.solver.chain, q);
        nalgebra::SMatrix::<f64, 6, N>::from_fn(|r, c| j[(r, c)])
    }
    fn solutions(
        &self,
        target: &[[f64; 4]; 4],
        free: f64,
        out: &mut dyn kinc_runtime::ik::Sink<N>,
    ) {
        let pose = kinc_runtime::isometry_from_matrix(target);
        for s in self
            .solver
            .solve_n::<N>(&Frame::from_isometry(&pose), Some(free))
        {
            out.push(std::array::from_fn(|i| s.q[i]), s.singular);
        }
    }
}

struct Collect<const N: usize>(Vec<([f64; N], bool)>);

impl<const N: usize> kinc_runtime::ik::Sink<N> for Collect<N> {
    fn push(&mut self, q: [f64; N], singular: bool) -> bool {
        self.0.push((q, singular));
        true
    }
}
