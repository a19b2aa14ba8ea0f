//! `kinc selfmotion FILE [--chain B:T] --q ... [--task ...] [--steps N] [--svg OUT]`: the
//! self-motion of a redundant chain through a configuration (seed chapter, Section 4.8,
//! Figure 4.25): joint motions in the null space of the task Jacobian that hold the task still.

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, FormatArg, Name, Num, nums, shown, shown_list};
use kinc_analysis::conditioning::TaskSpace;
use kinc_analysis::plot::{self, SelfMotionPicture};
use kinc_analysis::redundancy::{self, SelfMotionEnd, SelfMotionOptions};
use kinc_analysis::workspace::Plane;
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// `kinc selfmotion` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// The configuration to start from, in the chain's variable order (rad or m; pi/4
    /// allowed). The task is held where the tip is here.
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    q: String,
    /// Task rows held still: pose, position, planar, gaze or rows such as x,y (as for
    /// `kinc analyze`) [default: planar for planar chains, pose for 6+ variables, position
    /// otherwise].
    #[arg(long, value_name = "TASK")]
    task: Option<TaskSpace>,
    /// The most steps to take (each 0.02 rad or m of joint motion) before stopping, when the
    /// path has not closed, met a joint limit or a singularity before.
    #[arg(long, value_name = "N", default_value_t = SelfMotionOptions::default().max_steps,
          value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=1_000_000))]
    steps: usize,
    /// How many poses along the path the picture draws the arm at.
    #[arg(long, value_name = "K", default_value_t = 12,
          value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=1000))]
    poses: usize,
    /// Plane to draw: xy, xz or yz [default: xy for planar chains, xz otherwise].
    #[arg(long)]
    plane: Option<Plane>,
    /// Write the picture (SVG) here.
    #[arg(long, value_name = "OUT")]
    svg: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArg,
}

/// A path on the self-motion manifold.
#[derive(Debug, Serialize)]
struct SelfMotionReport {
    chain: Name,
    /// The largest task error along the path, evaluated by forward kinematics.
    drift: Num,
    /// Why tracing stopped: `closed`, `joint limit`, `singular` or `steps`.
    end: &'static str,
    /// The joint at whose limit the path stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    limit_joint: Option<Name>,
    /// Every configuration along the path.
    path: Vec<Vec<Num>>,
    /// The configurations the picture draws.
    poses: Vec<Vec<Num>>,
    /// Each variable's lowest and highest value along the path.
    ranges: Vec<[Num; 2]>,
    robot: Name,
    rows: Vec<&'static str>,
    steps: usize,
    svg: Option<String>,
    /// The task values held still (the task rows of the tip's position and, for rotation
    /// rows, its rotation vector).
    target: Vec<Num>,
    task: String,
    variables: Vec<Name>,
}

/// Traces, prints and draws the self-motion.
pub fn run(request: &Args) -> Result<(), Failure> {
    let (model, chain) = request.chain.load()?;
    let q0 = args::configuration(&chain, &request.q)?;
    let task = request
        .task
        .unwrap_or_else(|| TaskSpace::default_for(&chain));
    let options = SelfMotionOptions {
        max_steps: request.steps,
        ..SelfMotionOptions::default()
    };
    let path = redundancy::self_motion(&chain, &q0, task, options)
        .map_err(|e| Failure::Usage(e.to_string()))?;
    let plane = request.plane.unwrap_or_else(|| Plane::default_for(&chain));
    if let Some(out) = &request.svg {
        let picture = plot::self_motion_figure(&SelfMotionPicture {
            title: format!(
                "{} {}: self-motion ({} task held)",
                model.name(),
                chain.label(),
                task
            ),
            chain: &chain,
            path: &path,
            plane,
            poses: request.poses,
        });
        args::write(out, &picture)?;
    }
    let ranges = (0..chain.dof())
        .map(|i| {
            let values = path.configurations.iter().map(|q| q[i]);
            let lo = values.clone().fold(f64::INFINITY, f64::min);
            let hi = values.fold(f64::NEG_INFINITY, f64::max);
            [Num(lo), Num(hi)]
        })
        .collect();
    let (end, limit_joint) = match &path.end {
        SelfMotionEnd::Closed => ("closed", None),
        SelfMotionEnd::JointLimit(joint) => ("joint limit", Some(joint.clone())),
        SelfMotionEnd::Singular => ("singular", None),
        SelfMotionEnd::MaxSteps => ("steps", None),
    };
    let pose = &path.target;
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(pose.rotation).scaled_axis();
    let full = [
        pose.translation.x,
        pose.translation.y,
        pose.translation.z,
        rotation.x,
        rotation.y,
        rotation.z,
    ];
    let report = SelfMotionReport {
        chain: Name(chain.label()),
        drift: Num(path.drift(&chain, task)),
        end,
        limit_joint: limit_joint.map(Name),
        path: path
            .configurations
            .iter()
            .map(|q| nums(q.iter().copied()))
            .collect(),
        poses: plot::evenly_spaced(&path.configurations, request.poses)
            .into_iter()
            .map(nums)
            .collect(),
        ranges,
        robot: Name(model.name().to_string()),
        rows: task.row_names(),
        steps: path.configurations.len() - 1,
        svg: request.svg.as_ref().map(|p| p.display().to_string()),
        target: task.rows().iter().map(|&r| Num(full[r])).collect(),
        task: task.name(),
        variables: output::variable_names(&chain),
    };
    output::print(&report, request.format.format)
}

impl fmt::Display for SelfMotionReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "robot    {}", self.robot)?;
        writeln!(f, "chain    {} ({} DOF)", self.chain, self.variables.len())?;
        let held: Vec<String> = self
            .rows
            .iter()
            .zip(&self.target)
            .map(|(r, v)| format!("{r} = {}", shown(*v)))
            .collect();
        writeln!(f, "task     {} held at {}", self.task, held.join(", "))?;
        let end = match (self.end, &self.limit_joint) {
            ("closed", _) => "the path closed into a loop".to_string(),
            (_, Some(joint)) => format!("stopped at a limit of {joint}"),
            ("singular", _) => "stopped at a singularity of the task".to_string(),
            _ => "stopped after the most steps asked for (--steps)".to_string(),
        };
        writeln!(
            f,
            "path     {} steps of {}: {end}",
            self.steps,
            output::text(SelfMotionOptions::default().step)
        )?;
        writeln!(
            f,
            "drift    {} (largest task error along the path, by forward kinematics)",
            output::text(self.drift.0)
        )?;
        writeln!(f, "\njoint ranges along the path")?;
        for (name, [lo, hi]) in self.variables.iter().zip(&self.ranges) {
            writeln!(f, "  {name:<16} {} .. {}", shown(*lo), shown(*hi))?;
        }
        writeln!(f, "\nposes drawn")?;
        for q in &self.poses {
            writeln!(f, "  {}", shown_list(q))?;
        }
        if let Some(path) = &self.svg {
            writeln!(f, "\nwrote {path}")?;
        }
        Ok(())
    }
}
