//! `kinc check FILE [--chain BASE:TIP] [--samples N] [--seed S] [--format json]`
//!
//! Checks a robot numerically, chain by chain: the symbolic kinematics that code generation
//! emits against the numeric evaluator (FK, every link frame, the Jacobian, and the Jacobian
//! against finite differences), and IK round trips (`ik(fk(q))` must contain `q`, and every
//! solution must reproduce the pose) at random configurations within the limits.

use crate::Failure;
use crate::args::{self, ChainsArgs};
use crate::output::{self, FormatArg, Name};
use crate::progress::Progress;
use kinc::compile::CompiledChain;
use kinc::sample::{SplitMix64, random_configuration};
use kinc::symbolic::SymbolicKinematics;
use serde::Serialize;
use std::fmt;

/// Arguments of `kinc check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chains: ChainsArgs,
    /// Random configurations per chain.
    #[arg(long, default_value_t = 500)]
    samples: usize,
    /// Seed of the random configurations.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    format: FormatArg,
}

/// Largest accepted difference between generated expressions and the evaluator.
const EXACT: f64 = 1e-12;
/// Largest accepted difference between the Jacobian and its finite differences.
const DIFFERENCES: f64 = 1e-6;
/// Largest accepted FK error of an IK solution (m, rad).
const SOLVED: f64 = 1e-10;

/// What was measured on every chain.
#[derive(Debug, Serialize)]
#[serde(transparent)]
struct CheckReport(Vec<ChainCheck>);

/// What was measured on one chain.
#[derive(Debug, Serialize)]
struct ChainCheck {
    chain: Name,
    dof: usize,
    fk_error: f64,
    ik_class: String,
    ik_recovered: usize,
    ik_solved: usize,
    ik_worst_error: f64,
    jacobian_error: f64,
    jacobian_vs_differences: f64,
    passed: bool,
    /// Poses IK was checked at.
    samples: usize,
    /// Whether the chain has more joints than its task constrains (any solution will do).
    #[serde(skip)]
    redundant: bool,
}

/// Runs the checks and prints a line (or object) per chain; fails when a check fails.
pub fn run(a: &Args) -> Result<(), Failure> {
    let model = crate::load_model(&a.chains.file)?;
    let chains = match &a.chains.chain {
        Some(spec) => vec![args::chain(&model, Some(spec))?],
        None => model.principal_chains().collect(),
    };
    let mut random = SplitMix64::new(a.seed);
    let samples = a.samples.max(1);
    let mut progress = Progress::new(samples * chains.len(), "samples");
    let report = CheckReport(
        (chains.into_iter().enumerate())
            .map(|(k, c)| {
                let done = k * samples;
                let compiled = CompiledChain::new(c);
                check(&compiled, samples, &mut random, |i| {
                    progress.update(done + i)
                })
            })
            .collect(),
    );
    progress.finish();
    output::print(&report, a.format.format)?;
    if report.0.iter().all(|c| c.passed) {
        Ok(())
    } else {
        Err(Failure::Reported)
    }
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for r in &self.0 {
            let verdict = if r.passed { "ok" } else { "FAILED" };
            writeln!(
                f,
                "{verdict:<6} {} ({} DOF), IK {}",
                r.chain, r.dof, r.ik_class
            )?;
            writeln!(
                f,
                "       generated vs evaluator: FK {:.1e}, Jacobian {:.1e}; Jacobian vs differences {:.1e}",
                r.fk_error, r.jacobian_error, r.jacobian_vs_differences
            )?;
            let recovered = if r.redundant {
                String::from("redundant: any solution")
            } else {
                format!("{}/{} recovered", r.ik_recovered, r.samples)
            };
            writeln!(
                f,
                "       IK: {}/{} solved, {recovered}, worst FK error {:.1e}",
                r.ik_solved, r.samples, r.ik_worst_error
            )?;
        }
        Ok(())
    }
}

/// The checks of one chain; `done(i)` is called after each of its `samples` samples.
fn check(
    compiled: &CompiledChain,
    samples: usize,
    random: &mut SplitMix64,
    mut done: impl FnMut(usize),
) -> ChainCheck {
    let (chain, analysis) = (&compiled.chain, &compiled.analysis);
    let kinematics = SymbolicKinematics::build(chain);
    let solver = compiled.solver();
    let closed_form = analysis.plan.is_some();
    let mut report = ChainCheck {
        chain: Name(chain.label()),
        dof: chain.dof(),
        fk_error: 0.0,
        ik_class: analysis.class_id(),
        ik_recovered: 0,
        ik_solved: 0,
        ik_worst_error: 0.0,
        jacobian_error: 0.0,
        jacobian_vs_differences: 0.0,
        passed: false,
        // The numeric solver runs many restarts: check fewer poses with it.
        samples: if closed_form {
            samples
        } else {
            samples.min(50)
        },
        redundant: analysis.task.count < chain.dof(),
    };
    for i in 0..samples {
        let q = random_configuration(chain, random);
        let frames = kinc::eval::link_frames(chain, &q);
        for (symbolic, frame) in kinematics.frames.iter().zip(&frames) {
            let values = kinematics.dag.evaluate(&q, &symbolic.entries());
            let m = frame.to_matrix();
            for (n, v) in values.iter().enumerate() {
                report.fk_error = report.fk_error.max((v - m[n / 4][n % 4]).abs());
            }
        }
        let j = kinc::eval::jacobian(chain, &q);
        for (c, column) in kinematics.jacobian.iter().enumerate() {
            for (r, v) in kinematics.dag.evaluate(&q, column).iter().enumerate() {
                report.jacobian_error = report.jacobian_error.max((v - j[(r, c)]).abs());
            }
        }
        if i % 10 == 0 {
            let d = kinc::eval::jacobian_by_differences(chain, &q, 1e-6);
            report.jacobian_vs_differences =
                report.jacobian_vs_differences.max((&d - &j).abs().max());
        }
        if i < report.samples {
            let target = kinc::eval::fk(chain, &q);
            let solutions = solver.solve(&target, analysis.free.map(|f| q[f]));
            report.ik_solved += usize::from(!solutions.is_empty());
            let matrix = target.to_matrix();
            for s in &solutions {
                let (p, r) = analysis
                    .task
                    .residual(&matrix, &kinc::eval::fk(chain, &s.q).to_matrix());
                report.ik_worst_error = report.ik_worst_error.max(p.max(r));
            }
            if solutions
                .iter()
                .any(|s| chain.same_configuration(&s.q, &q, 1e-7))
            {
                report.ik_recovered += 1;
            }
        }
        done(i + 1);
    }
    let exact = report.fk_error <= EXACT
        && report.jacobian_error <= EXACT
        && report.jacobian_vs_differences <= DIFFERENCES;
    let ik = report.ik_worst_error <= SOLVED
        && (!closed_form || report.redundant || report.ik_recovered == report.samples)
        && (closed_form || report.ik_solved * 10 >= report.samples * 9);
    report.passed = exact && ik;
    report
}
