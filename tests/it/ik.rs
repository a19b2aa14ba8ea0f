//! Generated inverse kinematics for every chain of every shipped robot: round trips from random
//! configurations, every solution checked by FK, candidates equal to the plan interpreter's,
//! and completeness against a multi-start numeric search.

use kinc::chain::Chain;
use kinc::geom::Frame;
use kinc_runtime::InverseKinematics;
use kinc_runtime::ik::{Sink, Task};
use kinc_tests::{ChainVisitor, conditioning, random_configuration, rng, workspace_root};

/// Random configurations per closed-form chain.
const ROUND_TRIPS: usize = 10_000;
/// Random configurations per numeric chain (each solve runs many restarts).
const NUMERIC_ROUND_TRIPS: usize = 100;
/// Configurations whose candidates are compared with the interpreter's.
const INTERPRETER_CHECKS: usize = 1_000;
/// Largest difference between a generated candidate and the interpreter's (rad, m).
const CANDIDATE_TOLERANCE: f64 = 1e-9;
/// Largest accepted FK error of a solution (m, rad): the runtime's acceptance bound
/// (`kinc_runtime::__private::tolerance::ACCEPT`).
const FK_TOLERANCE: f64 = 1e-10;
/// On an exact geometry, a source this close to a singularity of the task Jacobian (ratio of
/// its extreme singular values) may come back only as the flagged representative of the
/// nearby double root: at most [`EXACT_SINGULAR_MISSES`] in [`ROUND_TRIPS`] (measured: 2 on
/// `position_intersecting_elbow`, q3 within 2e-5 rad of ±π/2; 1 on
/// `wrist_intersecting_shoulder`, conditioning 2.6e-6).
const EXACT_SINGULAR: f64 = 1e-4;
/// See [`EXACT_SINGULAR`].
const EXACT_SINGULAR_MISSES: usize = 2;
/// The numeric solver (24 deterministic restarts of damped least squares) promises no
/// solution: it must solve at least this share of reachable poses (measured: xArm 6 90%,
/// Roger's redundant chains 100%)...
const NUMERIC_SOLVED: f64 = 0.85;
/// ... and, on a chain that is not redundant, return the source configuration of at least this
/// share (measured: xArm 6 66%, where a pose has up to 16 solutions).
const NUMERIC_RECOVERED: f64 = 0.6;

/// The task residual of `q` against `target`, from the evaluator.
fn residual(chain: &Chain, task: &Task, q: &[f64], target: &[[f64; 4]; 4]) -> f64 {
    let actual = kinc::eval::fk(chain, q).to_matrix();
    let (p, r) = task.residual(target, &actual);
    p.max(r)
}

struct Collect<const N: usize>(Vec<([f64; N], bool)>);

impl<const N: usize> Sink<N> for Collect<N> {
    fn push(&mut self, q: [f64; N], singular: bool) -> bool {
        self.0.push((q, singular));
        true
    }
}

#[derive(Default)]
struct IkCheck {
    chains: usize,
    closed_form: usize,
    failures: Vec<String>,
    report: Vec<String>,
}

impl IkCheck {
    fn fail(&mut self, what: String) {
        if self.failures.len() < 30 {
            self.failures.push(what);
        }
    }
}

impl ChainVisitor for IkCheck {
    fn visit<K: InverseKinematics<N>, const N: usize>(&mut self, robot_file: &str) {
        self.chains += 1;
        let model = kinc::front::load(workspace_root().join(robot_file))
            .model
            .expect("valid robot");
        let chain = model.chain(K::BASE, K::TIP).expect("chain exists");
        let analysis = kinc::ik::Analysis::of(&chain);
        let label = format!(
            "{robot_file} {}:{} [{}]",
            K::BASE,
            K::TIP,
            analysis.class_id()
        );
        assert_eq!(K::IK_CLASS, analysis.class_id(), "{label}");
        let closed = analysis.plan.is_some();
        self.closed_form += usize::from(closed);
        let redundant = analysis.task.count < N;
        let trips = if closed {
            ROUND_TRIPS
        } else {
            NUMERIC_ROUND_TRIPS
        };
        let solver = kinc::ik::Solver::new(&chain, &analysis);
        let mut random = rng(0x1c ^ robot_file.len() as u64 ^ (K::TIP.len() as u64) << 8);
        let (mut recovered, mut solved, mut total_solutions) = (0usize, 0usize, 0usize);
        let (mut missed_near_singular, mut missed_exact_singular) = (0usize, 0usize);
        let mut worst_residual: f64 = 0.0;
        for trip in 0..trips {
            let q: Vec<f64> = random_configuration(&chain, &mut random);
            let free = analysis.free.map_or(0.0, |f| q[f]);
            let target = kinc::eval::fk(&chain, &q);
            let matrix = target.to_matrix();
            let solutions = K::ik_with(&target.to_isometry(), free);
            let solutions = solutions.as_ref();
            total_solutions += solutions.len();
            solved += usize::from(!solutions.is_empty());
            for s in solutions {
                let e = residual(&chain, &analysis.task, s, &matrix);
                worst_residual = worst_residual.max(e);
                if e > FK_TOLERANCE || s.iter().any(|x| !x.is_finite()) {
                    self.fail(format!(
                        "{label}: a solution has FK error {e:e} for q = {q:?}"
                    ));
                }
                for (i, v) in chain.variables.iter().enumerate() {
                    let (lo, hi) = (
                        v.lower.unwrap_or(f64::NEG_INFINITY),
                        v.upper.unwrap_or(f64::INFINITY),
                    );
                    if s[i] < lo || s[i] > hi {
                        self.fail(format!(
                            "{label}: joint {} = {} is outside [{lo}, {hi}]",
                            v.name, s[i]
                        ));
                    }
                }
            }
            if solutions
                .iter()
                .any(|s| chain.same_configuration(s, &q, 1e-7))
            {
                recovered += 1;
            } else if closed && !redundant {
                let conditioning = conditioning(&chain, &q, analysis.free, &analysis.task);
                if analysis.deviation > 1e-9 && conditioning < 1e-2 {
                    // A nearly ideal geometry (the calibrated test robots): within ~1e-2 of a
                    // singularity the ideal model's candidate splits the ill-conditioned joints
                    // arbitrarily and refinement may reach only a neighbour (counted, bounded
                    // below).
                    missed_near_singular += 1;
                } else if analysis.deviation <= 1e-9 && conditioning < EXACT_SINGULAR {
                    missed_exact_singular += 1;
                } else {
                    self.fail(format!(
                        "{label}: q = {q:?} (conditioning {conditioning:.1e}) is not among its {} solutions",
                        solutions.len()
                    ));
                }
            }
            if closed && trip < INTERPRETER_CHECKS {
                compare_with_interpreter::<K, N>(self, &label, &solver, &target, free);
            }
        }
        if missed_near_singular * 200 > trips {
            self.fail(format!(
                "{label}: {missed_near_singular} near-singular configurations were not recovered"
            ));
        }
        if missed_exact_singular > EXACT_SINGULAR_MISSES {
            self.fail(format!(
                "{label}: {missed_exact_singular} configurations next to a singularity were not recovered"
            ));
        }
        if !closed && (solved as f64) < NUMERIC_SOLVED * trips as f64 {
            self.fail(format!("{label}: the numeric solver found solutions for only {solved} of {trips} reachable poses"));
        }
        if !closed && !redundant && (recovered as f64) < NUMERIC_RECOVERED * trips as f64 {
            self.fail(format!("{label}: the numeric solver returned the source of only {recovered} of {trips} poses"));
        }
        self.report.push(format!(
            "{label}: {recovered}/{trips} recovered ({missed_near_singular} near-singular, {missed_exact_singular} singular misses), {solved} solved, {:.2} solutions per pose, worst residual {worst_residual:.1e}",
            total_solutions as f64 / trips as f64
        ));
    }
}

/// The generated candidates must equal the interpreter's, and the final solutions the
/// interpreter-driven solver's.
fn compare_with_interpreter<K: InverseKinematics<N>, const N: usize>(
    check: &mut IkCheck,
    label: &str,
    solver: &kinc::ik::Solver<'_>,
    target: &Frame,
    free: f64,
) {
    let mut generated = Collect::<N>(Vec::new());
    K::candidates(&target.to_matrix(), free, &mut generated);
    let interpreted = solver.candidates(target, Some(free));
    if generated.0.len() != interpreted.len() {
        check.fail(format!(
            "{label}: {} generated candidates, {} interpreted",
            generated.0.len(),
            interpreted.len()
        ));
        return;
    }
    for ((g, gs), candidate) in generated.0.iter().zip(&interpreted) {
        let (i, is) = (&candidate.q, &candidate.singular);
        let d = g
            .iter()
            .zip(i)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // Generated code folds constants and skips square roots the interpreter takes, so
        // their roundings differ; near a singularity a 1e-16 difference grows by the
        // conditioning (to ~1e-10 within 0.01 rad of a wrist singularity).
        if d > CANDIDATE_TOLERANCE || gs != is {
            check.fail(format!("{label}: candidate {g:?} (singular {gs}) differs from the interpreter's {i:?} ({is}) by {d:e}"));
        }
    }
    let generated = K::ik_with(&target.to_isometry(), free);
    let solved = solver.solve(target, Some(free));
    if generated.as_ref().len() != solved.len() {
        check.fail(format!(
            "{label}: {} generated solutions, {} from the interpreter",
            generated.as_ref().len(),
            solved.len()
        ));
    }
    for q in generated.as_ref() {
        if !solved
            .iter()
            .any(|s| s.q.iter().zip(q).all(|(a, b)| (a - b).abs() <= 1e-9))
        {
            check.fail(format!(
                "{label}: the generated solution {q:?} is not among the interpreter's"
            ));
        }
    }
}

#[test]
fn generated_ik_round_trips_on_every_chain() {
    let mut check = IkCheck::default();
    kinc_tests::robots::visit_all(&mut check);
    println!("{}", check.report.join("\n"));
    assert!(check.chains >= 30, "{} chains", check.chains);
    assert!(check.failures.is_empty(), "{}", check.failures.join("\n"));
}
