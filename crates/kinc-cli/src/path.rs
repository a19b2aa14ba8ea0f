//! `kinc path FILE [--chain BASE:TIP] --poses FILE.csv [--seed q...] [--tool POSE] [--base POSE]
//! [--limit JOINT=LO:HI]... [--free [JOINT=]VALUE] [--max-jump RAD] [--format json]`: one IK
//! branch followed through a file of poses, with where it changes branch, passes a
//! singularity, meets a limit or cannot reach a pose.

use crate::Failure;
use crate::args::ChainArgs;
use crate::ik::{FullRequest, Request, RequestArgs, with_dof};
use crate::output::{self, FormatArg, Name, Num, nums, text_nums};
use crate::poses;
use kinc_runtime::ik::{PathEvent, PathOptions};
use nalgebra::Isometry3;
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// Arguments of `kinc path`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// The poses, one `x,y,z,qx,qy,qz,qw` per line (blank lines, `#` comments and a header
    /// line `x,y,z,qx,qy,qz,qw` are skipped).
    #[arg(long)]
    poses: PathBuf,
    #[command(flatten)]
    request: RequestArgs,
    /// A larger joint change (rad, or m for a slide) between consecutive poses is reported as
    /// a branch change.
    #[arg(long, default_value_t = PathOptions::default().max_jump)]
    max_jump: f64,
    /// A stretch of poses whose task Jacobian's smallest singular value, relative to its
    /// largest, is below this is reported as one singularity (at its lowest).
    #[arg(long, default_value_t = PathOptions::default().singular_below)]
    singular_below: f64,
    #[command(flatten)]
    format: FormatArg,
}

/// The joint path through a pose file.
#[derive(Debug, Serialize)]
struct PathReport {
    chain: Name,
    events: Vec<EventReport>,
    joints: Vec<Name>,
    path: Vec<Step>,
    /// How many poses had a solution.
    solved: usize,
}

/// One pose of the path.
#[derive(Debug, Serialize)]
struct Step {
    /// The pose's line in the file.
    line: usize,
    q: Vec<Num>,
    /// Whether the pose had a solution (else the joints stay where they were).
    reached: bool,
}

/// A [`PathEvent`], with the pose's line in the file and the joint's name.
#[derive(Debug, Serialize)]
struct EventReport {
    /// `unreachable`, `branch-change`, `singular` or `limit`.
    kind: &'static str,
    /// The pose (0-based).
    pose: usize,
    line: usize,
    /// The largest joint change (branch changes).
    #[serde(skip_serializing_if = "Option::is_none")]
    jump: Option<f64>,
    /// The smallest relative singular value along the stretch (singularities).
    #[serde(skip_serializing_if = "Option::is_none")]
    sigma_min: Option<f64>,
    /// The joint at its limit (limits).
    #[serde(skip_serializing_if = "Option::is_none")]
    joint: Option<Name>,
}

/// Follows one branch through the poses and prints the path and its events.
pub fn run(a: &Args) -> Result<(), Failure> {
    for (flag, value) in [
        ("--max-jump", a.max_jump),
        ("--singular-below", a.singular_below),
    ] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(Failure::Usage(format!(
                "{flag} needs a positive number, got {value}"
            )));
        }
    }
    let (_, chain) = a.chain.load()?;
    let (compiled, request) = Request::load(chain, &a.request)?;
    let chain = &compiled.chain;
    let poses = poses::read(&a.poses)?;
    let targets: Vec<Isometry3<f64>> = poses.iter().map(|(_, p)| p.to_isometry()).collect();
    let options = PathOptions {
        max_jump: a.max_jump,
        singular_below: a.singular_below,
        ..PathOptions::default()
    };
    let full = request.to_full();
    let solver = compiled.solver();
    let (joints, events) = with_dof!(
        chain.dof(),
        "kinc path",
        full.follow(&solver, &targets, &options)
    )?;
    let names: Vec<String> = chain.variables.iter().map(|v| v.name.clone()).collect();
    let mut reached = vec![true; poses.len()];
    for event in &events {
        if let PathEvent::Unreachable { index } = event {
            reached[*index] = false;
        }
    }
    let report = PathReport {
        chain: Name(chain.label()),
        events: events
            .iter()
            .map(|e| EventReport::of(e, &poses, &names))
            .collect(),
        path: joints
            .iter()
            .zip(&poses)
            .enumerate()
            .map(|(i, (q, (line, _)))| Step {
                line: *line,
                q: nums(q.iter().copied()),
                reached: reached[i],
            })
            .collect(),
        solved: reached.iter().filter(|r| **r).count(),
        joints: output::names(&names),
    };
    output::print(&report, a.format.format)
}

impl FullRequest {
    /// The joints at each pose and the events along the way.
    fn follow<const N: usize>(
        &self,
        solver: &kinc::ik::Solver<'_>,
        poses: &[Isometry3<f64>],
        options: &PathOptions,
    ) -> (Vec<Vec<f64>>, Vec<PathEvent>) {
        let Some(chain) = kinc::ik::Interpreted::<N>::new(solver) else {
            return (Vec::new(), Vec::new());
        };
        let mut joints = vec![[0.0; N]; poses.len()];
        let mut events = Vec::new();
        self.request::<N>()
            .follow_on::<64>(&chain, poses, options, &mut joints, |e| events.push(e));
        (joints.iter().map(|q| q.to_vec()).collect(), events)
    }
}

impl EventReport {
    fn of(event: &PathEvent, poses: &[(usize, kinc::geom::Frame)], names: &[String]) -> Self {
        let (kind, pose, jump, sigma_min, joint) = match *event {
            PathEvent::Unreachable { index } => ("unreachable", index, None, None, None),
            PathEvent::BranchChange { index, jump } => {
                ("branch-change", index, Some(jump), None, None)
            }
            PathEvent::Singular { index, sigma_min } => {
                ("singular", index, None, Some(sigma_min), None)
            }
            PathEvent::LimitHit { index, joint } => {
                ("limit", index, None, None, names.get(joint).cloned())
            }
        };
        EventReport {
            kind,
            pose,
            line: poses.get(pose).map_or(0, |(line, _)| *line),
            jump,
            sigma_min,
            joint: joint.map(Name),
        }
    }
}

impl fmt::Display for PathReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "chain   {}: {}",
            self.chain,
            crate::output::joined(&self.joints, ", ")
        )?;
        writeln!(f, "solved  {} of {} poses", self.solved, self.path.len())?;
        for event in &self.events {
            let what = match (event.kind, event.jump, event.sigma_min, &event.joint) {
                ("branch-change", Some(jump), _, _) => {
                    format!("branch change: a joint moves {jump:.3}")
                }
                ("singular", _, Some(sigma), _) => {
                    format!("singular: smallest relative singular value {sigma:.1e}")
                }
                ("limit", _, _, Some(joint)) => format!("{joint} at its limit"),
                _ => "unreachable: the joints stay where they were".to_string(),
            };
            writeln!(
                f,
                "event   pose {} (line {}): {what}",
                event.pose + 1,
                event.line
            )?;
        }
        for (i, step) in self.path.iter().enumerate() {
            let mark = if step.reached { "" } else { "  unreachable" };
            writeln!(f, "{:>5}  {}{mark}", i + 1, text_nums(&step.q))?;
        }
        Ok(())
    }
}
