//! `kinc ellipsoids FILE [--chain B:T] [--q ...]... [--svg OUT]`: velocity and force
//! ellipsoids at one or more configurations (seed chapter, Section 4.7.2, Figure 4.21).

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, AxisReport, FormatArg, Name, Num, nums, shown, shown_list};
use kinc_analysis::conditioning::{Conditioning, TaskSpace};
use kinc_analysis::plot::{self, EllipsoidPicture};
use kinc_analysis::workspace::{self, Plane};
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// `kinc ellipsoids` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// Joint values in the chain's variable order (rad or m; pi/4 allowed). Repeat for several
    /// configurations [default: three configurations spread over the joint ranges].
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    q: Vec<String>,
    /// Task rows: position or planar [default: planar for planar chains, else position].
    #[arg(long)]
    task: Option<TaskSpace>,
    /// Plane to draw: xy, xz or yz [default: xy for planar chains, xz otherwise].
    #[arg(long)]
    plane: Option<Plane>,
    /// Write the picture (SVG) here.
    #[arg(long, value_name = "OUT")]
    svg: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArg,
}

/// The ellipsoids of a chain at several configurations.
#[derive(Debug, Serialize)]
struct EllipsoidsReport {
    chain: Name,
    configurations: Vec<Configuration>,
    plane: &'static str,
    robot: Name,
    rows: Vec<&'static str>,
    svg: Option<String>,
    task: String,
    variables: Vec<Name>,
}

/// The ellipsoids at one configuration.
#[derive(Debug, Serialize)]
struct Configuration {
    eigenvalues: Vec<Num>,
    force: Vec<AxisReport>,
    q: Vec<Num>,
    singular: bool,
    tip: Vec<Num>,
    velocity: Vec<AxisReport>,
}

/// Computes, prints and draws the ellipsoids.
pub fn run(request: &Args) -> Result<(), Failure> {
    let (model, chain) = request.chain.load()?;
    if chain.dof() == 0 {
        return Err(Failure::Usage(format!(
            "chain {} has no moving joints: it has no ellipsoids",
            chain.label()
        )));
    }
    let poses: Vec<Vec<f64>> = if request.q.is_empty() {
        workspace::spread_configurations(&chain, 3)
    } else {
        request
            .q
            .iter()
            .map(|q| args::configuration(&chain, q))
            .collect::<Result<_, _>>()?
    };
    let task = match request.task {
        Some(TaskSpace::Pose) => {
            return Err(Failure::Usage(
                "ellipsoids show the endpoint's velocity and force: use --task position or planar"
                    .into(),
            ));
        }
        Some(task) => task,
        None if kinc_analysis::conditioning::is_planar(&chain) => TaskSpace::Planar,
        None => TaskSpace::Position,
    };
    let plane = request.plane.unwrap_or(if task == TaskSpace::Planar {
        Plane::Xy
    } else {
        Plane::default_for(&chain)
    });
    let mut configurations = Vec::new();
    for q in &poses {
        let c = Conditioning::at(&chain, q, task).map_err(|e| Failure::Usage(e.to_string()))?;
        let tip = kinc::eval::fk(&chain, q).translation;
        configurations.push(Configuration {
            eigenvalues: nums(c.eigenvalues.iter().copied()),
            force: AxisReport::all(&c.force_ellipsoid()),
            q: nums(q.iter().copied()),
            singular: c.is_singular(),
            tip: nums(tip.iter().copied()),
            velocity: AxisReport::all(&c.velocity_ellipsoid()),
        });
    }
    if let Some(path) = &request.svg {
        let picture = plot::ellipsoid_figure(&EllipsoidPicture {
            title: format!(
                "{} {}: velocity and force ellipsoids ({} task)",
                model.name(),
                chain.label(),
                task
            ),
            chain: &chain,
            task,
            plane,
            poses: &poses,
        })
        .map_err(|e| Failure::Usage(e.to_string()))?;
        args::write_output(path, &picture, &request.chain.file)?;
    }
    let report = EllipsoidsReport {
        chain: Name(chain.label()),
        configurations,
        plane: plane.as_str(),
        robot: Name(model.name().to_string()),
        rows: task.row_names(),
        svg: request.svg.as_ref().map(|p| p.display().to_string()),
        task: task.name(),
        variables: output::variable_names(&chain),
    };
    output::print(&report, request.format.format)
}

impl fmt::Display for EllipsoidsReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "robot  {}", self.robot)?;
        writeln!(f, "chain  {}", self.chain)?;
        writeln!(f, "task   {} (rows {})", self.task, self.rows.join(", "))?;
        for c in &self.configurations {
            writeln!(
                f,
                "\nq = {}  tip at {}{}",
                shown_list(&c.q),
                shown_list(&c.tip),
                if c.singular { "  (singular)" } else { "" }
            )?;
            writeln!(f, "  eigenvalues of JJᵀ  {}", shown_list(&c.eigenvalues))?;
            for (title, axes) in [("velocity", &c.velocity), ("force   ", &c.force)] {
                for (i, a) in axes.iter().enumerate() {
                    writeln!(
                        f,
                        "  {} axis {}  {:>10} along {}",
                        if i == 0 { title } else { "        " },
                        i + 1,
                        shown(a.length),
                        shown_list(&a.direction)
                    )?;
                }
            }
        }
        if let Some(path) = &self.svg {
            writeln!(f, "\nwrote {path}")?;
        }
        Ok(())
    }
}
