//! `kinc workspace FILE [--chain B:T] [--svg OUT]`: the reachable workspace by sampling, and
//! the dexterous workspace of planar chains (seed chapter, Section 4.4.1, Figure 4.8).

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, FormatArg, Name, Num, nums, plural, text};
use crate::progress::Progress;
use kinc::chain::Chain;
use kinc_analysis::plot::{self, WorkspacePicture};
use kinc_analysis::workspace::{self, Grid, Options, Plane, Workspace, WorkspaceError};
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// `kinc workspace` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub chain: ChainArgs,
    /// Write the picture (SVG) here.
    #[arg(long, value_name = "OUT")]
    pub svg: Option<PathBuf>,
    /// Number of configurations sampled within the joint limits.
    #[arg(long, default_value_t = 200_000, value_parser = clap::value_parser!(u64).range(1..=50_000_000))]
    pub samples: u64,
    /// Seed of the sampler (the same seed gives the same workspace).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Plane of the base frame to project onto: xy, xz or yz [default: xy for planar chains,
    /// xz (side view) otherwise].
    #[arg(long)]
    pub plane: Option<Plane>,
    /// Grid cells across the reachable workspace.
    #[arg(long, default_value_t = 150, value_parser = clap::value_parser!(u64).range(4..=2000))]
    pub resolution: u64,
    /// Also sample the workspace with these joint ranges and draw it darker over the first
    /// (repeatable; radians or expressions): `--range shoulder=-pi/4:5*pi/4 --range elbow=0:pi`
    /// is the human arm of the seed's Figure 4.8.
    #[arg(long = "range", value_name = "JOINT=LO:HI")]
    pub ranges: Vec<String>,
    #[command(flatten)]
    pub format: FormatArg,
}

/// The sampled workspace of a chain.
#[derive(Debug, Serialize)]
struct WorkspaceReport {
    cell: Num,
    chain: Name,
    dexterous: Option<Dexterous>,
    #[serde(skip)]
    dof: usize,
    max: Vec<Num>,
    min: Vec<Num>,
    plane: &'static str,
    ranges: Option<Ranges>,
    reach: Num,
    reachable_area: Num,
    robot: Name,
    samples: usize,
    seed: u64,
    svg: Option<String>,
}

/// The workspace reachable with other joint ranges.
#[derive(Debug, Serialize)]
struct Ranges {
    area: Num,
    ranges: String,
}

/// The dexterous workspace (planar chains).
#[derive(Debug, Serialize)]
struct Dexterous {
    area: Num,
    cell: Num,
    cells: usize,
}

/// `JOINT=LO:HI` as its parts.
fn parse_range(text: &str) -> Result<(String, f64, f64), Failure> {
    let usage = || {
        Failure::Usage(format!(
            "`--range {text}`: write JOINT=LO:HI, e.g. --range elbow=0:pi"
        ))
    };
    let (joint, range) = text.split_once('=').ok_or_else(usage)?;
    let (lo, hi) = range.split_once(':').ok_or_else(usage)?;
    let value = |t: &str| {
        args::expression(t.trim()).map_err(|e| Failure::Usage(format!("`--range {text}`: {e}")))
    };
    Ok((joint.trim().to_string(), value(lo)?, value(hi)?))
}

/// The sampling passes of one `kinc workspace` run.
struct Sampled {
    ws: Workspace,
    /// The workspace with the `--range` joint ranges, when some are given.
    limited: Option<Workspace>,
    /// The dexterous cells of a planar chain.
    dexterous: Option<Grid>,
}

/// Samples the workspace, again with `ranges` when there are some, and the dexterous workspace
/// on a grid of `dexterity_cells` when given, with one progress line over all the passes.
fn sample(
    chain: &Chain,
    options: &Options,
    ranges: &[(String, f64, f64)],
    dexterity_cells: Option<usize>,
) -> Result<Sampled, WorkspaceError> {
    let passes = 1 + usize::from(!ranges.is_empty()) + usize::from(dexterity_cells.is_some());
    let mut progress = Progress::new(options.samples * passes, "samples");
    let sampled = sample_passes(chain, options, ranges, dexterity_cells, &mut progress);
    progress.finish();
    sampled
}

/// The passes of [`sample`], one after the other on `progress`.
fn sample_passes(
    chain: &Chain,
    options: &Options,
    ranges: &[(String, f64, f64)],
    dexterity_cells: Option<usize>,
    progress: &mut Progress,
) -> Result<Sampled, WorkspaceError> {
    let ws = workspace::reachable_with_progress(chain, options, &mut |done| progress.update(done))?;
    let mut offset = options.samples;
    let limited = if ranges.is_empty() {
        None
    } else {
        let named: Vec<(&str, f64, f64)> = ranges
            .iter()
            .map(|(j, lo, hi)| (j.as_str(), *lo, *hi))
            .collect();
        let limited_chain = workspace::with_ranges(chain, &named)?;
        let limited = workspace::reachable_with_progress(&limited_chain, options, &mut |done| {
            progress.update(offset + done)
        })?;
        offset += options.samples;
        Some(limited)
    };
    let dexterous = match dexterity_cells {
        Some(cells) => Some(
            workspace::dexterous_planar_with_progress(chain, options, cells, 12, &mut |done| {
                progress.update(offset + done)
            })?
            .dexterous,
        ),
        None => None,
    };
    Ok(Sampled {
        ws,
        limited,
        dexterous,
    })
}

/// Samples, summarises, and draws when asked.
pub fn run(request: &Args) -> Result<(), Failure> {
    let (model, chain) = request.chain.load()?;
    let options = Options {
        samples: request.samples as usize,
        seed: request.seed,
    };
    let ranges = request
        .ranges
        .iter()
        .map(|r| parse_range(r))
        .collect::<Result<Vec<_>, _>>()?;
    let plane = request.plane.unwrap_or_else(|| Plane::default_for(&chain));
    let planar = kinc_analysis::conditioning::is_planar(&chain) && plane == Plane::Xy;
    // Dexterity needs many samples per cell: a coarser grid than the reachable one.
    let dexterity_cells = (request.resolution as usize / 4).max(8);
    let sampled = sample(&chain, &options, &ranges, planar.then_some(dexterity_cells));
    let Sampled {
        ws,
        limited: limited_ws,
        dexterous,
    } = sampled.map_err(|e| Failure::Usage(e.to_string()))?;
    let mut grid = ws.grid(plane, request.resolution as usize);
    grid.fill_pinholes();
    // Random samples leave cells empty when there are few per cell: say so, with the fix.
    let per_cell = ws.points.len() as f64 / grid.count().max(1) as f64;
    if per_cell < 8.0 {
        let resolution = (request.resolution as f64 * (per_cell / 8.0).sqrt())
            .floor()
            .max(4.0);
        eprintln!(
            "warning: {per_cell:.1} samples per reached cell leave cells empty and the areas low: take more samples (--samples {}, or more) or coarser cells (--resolution {resolution})",
            (ws.points.len() as f64 * 8.0 / per_cell).ceil()
        );
    }
    let limited = limited_ws.map(|other| {
        let mut cells = grid.with_points(other.points.iter().map(|p| plane.project(p)));
        cells.fill_pinholes();
        let described: Vec<String> = ranges
            .iter()
            .map(|(j, lo, hi)| format!("{j} ∈ [{lo:.3}, {hi:.3}]"))
            .collect();
        (cells, described.join(", "))
    });
    if let Some(path) = &request.svg {
        let poses = workspace::spread_configurations(&chain, 3);
        let picture = plot::workspace_figure(&WorkspacePicture {
            title: format!(
                "{} {}: workspace ({} samples)",
                model.name(),
                chain.label(),
                ws.points.len()
            ),
            chain: &chain,
            reachable: &grid,
            limited: limited.as_ref().map(|(g, d)| (g, d.clone())),
            dexterous: dexterous.as_ref(),
            poses: &poses,
        });
        args::write_output(path, &picture, &request.chain.file)?;
    }
    let report = WorkspaceReport {
        cell: Num(grid.cell),
        chain: Name(chain.label()),
        dexterous: dexterous.as_ref().map(|d| Dexterous {
            area: Num(d.area()),
            cell: Num(d.cell),
            cells: d.count(),
        }),
        dof: chain.dof(),
        max: nums(ws.max.iter().copied()),
        min: nums(ws.min.iter().copied()),
        plane: plane.as_str(),
        ranges: limited.as_ref().map(|(g, described)| Ranges {
            area: Num(g.area()),
            ranges: described.clone(),
        }),
        reach: Num(ws.reach()),
        reachable_area: Num(grid.area()),
        robot: Name(model.name().to_string()),
        samples: ws.points.len(),
        seed: request.seed,
        svg: request.svg.as_ref().map(|p| p.display().to_string()),
    };
    output::print(&report, request.format.format)
}

impl fmt::Display for WorkspaceReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (min, max) = (&self.min, &self.max);
        writeln!(f, "robot      {}", self.robot)?;
        writeln!(f, "chain      {} ({} DOF)", self.chain, self.dof)?;
        writeln!(f, "samples    {} (seed {})", self.samples, self.seed)?;
        writeln!(
            f,
            "bounds     x [{}, {}]  y [{}, {}]  z [{}, {}] m",
            text(min[0].0),
            text(max[0].0),
            text(min[1].0),
            text(max[1].0),
            text(min[2].0),
            text(max[2].0)
        )?;
        writeln!(
            f,
            "reach      {} m from the base origin",
            text(self.reach.0)
        )?;
        writeln!(
            f,
            "reachable  {} m² in the {} plane ({} m cells)",
            text(self.reachable_area.0),
            self.plane,
            text(self.cell.0)
        )?;
        if let Some(r) = &self.ranges {
            writeln!(
                f,
                "with       {} m² reachable with {}",
                text(r.area.0),
                r.ranges
            )?;
        }
        if let Some(d) = &self.dexterous {
            writeln!(
                f,
                "dexterous  {} m² ({} cell{} of {} m reach every orientation)",
                text(d.area.0),
                d.cells,
                plural(d.cells),
                text(d.cell.0)
            )?;
        }
        if let Some(path) = &self.svg {
            writeln!(f, "wrote      {path}")?;
        }
        Ok(())
    }
}
