//! `kinc analyze FILE [--chain B:T] [--q ...] [--task pose|position|planar|gaze|x,y,...]
//! [--velocity V1,...]`: kinematic conditioning at one configuration (seed chapter, Sections
//! 4.7 and 4.8), the inverse or pseudoinverse of the task Jacobian, and the joint velocity for
//! a task velocity.

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, AxisReport, FormatArg, Name, Num, nums, plural, shown, shown_list};
use kinc::eval;
use kinc::geom;
use kinc_analysis::conditioning::{Conditioning, TaskSpace, encoder_tick};
use kinc_analysis::redundancy::{self, Inversion};
use serde::Serialize;
use std::fmt;

/// `kinc analyze` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// Joint values in the chain's variable order (rad or m); expressions such as pi/4 are
    /// allowed [default: 0, or the nearest limit].
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    q: Option<String>,
    /// Task rows: pose (6), position (3), planar (x, y), gaze (wz: the heading about the base
    /// z axis, exercise 10's gaze task) or rows chosen from x, y, z, wx, wy, wz such as x,y
    /// [default: planar for planar chains, pose for 6+ variables, position otherwise].
    #[arg(long, value_name = "TASK")]
    task: Option<TaskSpace>,
    /// A task velocity (one value per task row) to compute joint velocities for: q̇ = J⁻¹v
    /// where J is square and regular, J#v where it is redundant, damped otherwise.
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    velocity: Option<String>,
    /// An endpoint force (one value per task row) to compute joint torques τ = Jᵀf for.
    #[arg(long, value_name = "F1,F2,...", allow_hyphen_values = true)]
    force: Option<String>,
    /// Project the resolution of an encoder with this many bits per turn to Cartesian space.
    #[arg(long, value_name = "BITS", value_parser = clap::value_parser!(u32).range(1..=64))]
    encoder_bits: Option<u32>,
    #[command(flatten)]
    format: FormatArg,
}

/// The conditioning of a chain at one configuration.
#[derive(Debug, Serialize)]
struct AnalyzeReport {
    chain: Name,
    condition_number: Num,
    #[serde(skip_serializing_if = "Option::is_none")]
    determinant: Option<Num>,
    eigenvalues: Vec<Num>,
    eigenvectors: Vec<Vec<Num>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    encoder: Option<Encoder>,
    force_ellipsoid: Vec<AxisReport>,
    frames: Vec<FrameReport>,
    jacobian: Vec<Vec<Num>>,
    manipulability: Num,
    null_space: Vec<Vec<Num>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pseudoinverse: Option<Pseudoinverse>,
    q: Vec<Num>,
    rank: usize,
    redundant: bool,
    robot: Name,
    rows: Vec<&'static str>,
    singular: bool,
    singular_values: Vec<Num>,
    singularity_distance: Num,
    task: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    torques: Option<Torques>,
    variables: Vec<Name>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity: Option<Velocity>,
    velocity_ellipsoid: Vec<AxisReport>,
    /// The chain's base frame, which the frames are in.
    #[serde(skip)]
    base: Name,
}

/// Joint torques `τ = Jᵀf` for an endpoint force.
#[derive(Debug, Serialize)]
struct Torques {
    force: Vec<Num>,
    tau: Vec<Num>,
}

/// The inverse of a square regular task Jacobian, or the right pseudoinverse
/// `J# = Jᵀ(JJᵀ)⁻¹` of one with fewer rows than columns and full row rank (Equation 4.28).
#[derive(Debug, Serialize)]
struct Pseudoinverse {
    /// `inverse` or `right pseudoinverse`.
    kind: &'static str,
    /// Its rows, one per joint variable.
    matrix: Vec<Vec<Num>>,
}

/// Joint velocities for a task velocity.
#[derive(Debug, Serialize)]
struct Velocity {
    /// The task velocity `Jq̇` the joint velocities make.
    achieved: Vec<Num>,
    /// The damping `λ` of the damped pseudoinverse, when it was used.
    damping: Option<Num>,
    /// `inverse`, `right pseudoinverse` or `damped pseudoinverse`.
    method: &'static str,
    /// The joint velocities.
    qdot: Vec<Num>,
    /// The task velocity asked for.
    task_velocity: Vec<Num>,
}

/// An encoder's resolution projected to Cartesian space.
#[derive(Debug, Serialize)]
struct Encoder {
    bits: u32,
    resolution: Vec<AxisReport>,
    tick: f64,
}

/// A link or frame's pose in the chain's base frame.
#[derive(Debug, Serialize)]
struct FrameReport {
    name: Name,
    rpy: Vec<Num>,
    xyz: Vec<Num>,
}

/// Prints the analysis.
pub fn run(request: &Args) -> Result<(), Failure> {
    let (model, chain) = request.chain.load()?;
    if chain.dof() == 0 {
        return Err(Failure::Usage(format!(
            "chain {} has no moving joints: nothing to analyse",
            chain.label()
        )));
    }
    let q = match request.q.as_deref() {
        Some(text) => args::configuration(&chain, text)?,
        None => args::zero_configuration(&chain),
    };
    let task = request
        .task
        .unwrap_or_else(|| TaskSpace::default_for(&chain));
    let c = Conditioning::at(&chain, &q, task).map_err(|e| Failure::Usage(e.to_string()))?;
    let torques = match request.force.as_deref() {
        Some(text) => {
            let f = args::values(text).map_err(|e| Failure::Usage(format!("--force: {e}")))?;
            let tau = c
                .joint_torques(&f)
                .map_err(|e| Failure::Usage(format!("--force: {e}")))?;
            Some(Torques {
                force: nums(f),
                tau: nums(tau.iter().copied()),
            })
        }
        None => None,
    };
    let velocity = match request.velocity.as_deref() {
        Some(text) => Some(velocity(&c.jacobian, text)?),
        None => None,
    };
    let null = redundancy::null_space(&c.jacobian);
    let mut frames = vec![FrameReport {
        name: Name(chain.base.clone()),
        rpy: nums([0.0; 3]),
        xyz: nums([0.0; 3]),
    }];
    for (segment, frame) in chain.segments.iter().zip(eval::link_frames(&chain, &q)) {
        frames.push(FrameReport {
            name: Name(segment.link.clone()),
            rpy: nums(geom::to_rpy(&frame.rotation)),
            xyz: nums(frame.translation.iter().copied()),
        });
    }
    let report = AnalyzeReport {
        chain: Name(chain.label()),
        condition_number: Num(c.condition_number()),
        determinant: c.determinant().map(Num),
        eigenvalues: nums(c.eigenvalues.iter().copied()),
        eigenvectors: (0..c.rows())
            .map(|i| nums(c.eigenvectors.column(i).iter().copied()))
            .collect(),
        encoder: request.encoder_bits.map(|bits| {
            let tick = encoder_tick(bits);
            Encoder {
                bits,
                resolution: AxisReport::all(&c.encoder_resolution(tick)),
                tick,
            }
        }),
        force_ellipsoid: AxisReport::all(&c.force_ellipsoid()),
        frames,
        jacobian: (0..c.rows())
            .map(|r| nums(c.jacobian.row(r).iter().copied()))
            .collect(),
        manipulability: Num(c.manipulability()),
        null_space: (0..null.ncols())
            .map(|i| nums(null.column(i).iter().copied()))
            .collect(),
        pseudoinverse: pseudoinverse(&c),
        q: nums(q),
        rank: c.rank,
        redundant: c.is_redundant(),
        robot: Name(model.name().to_string()),
        rows: task.row_names(),
        singular: c.is_singular(),
        singular_values: nums(c.singular_values.iter().copied()),
        singularity_distance: Num(c.singularity_distance()),
        task: task.name(),
        torques,
        variables: output::variable_names(&chain),
        velocity,
        velocity_ellipsoid: AxisReport::all(&c.velocity_ellipsoid()),
        base: Name(chain.base.clone()),
    };
    output::print(&report, request.format.format)
}

/// `J⁻¹` or `J#` where the task Jacobian has full row rank and no more rows than columns.
fn pseudoinverse(c: &Conditioning) -> Option<Pseudoinverse> {
    if c.is_singular() || c.rows() > c.columns() {
        return None;
    }
    let matrix = redundancy::right_pseudoinverse(&c.jacobian).ok()?;
    Some(Pseudoinverse {
        kind: if c.rows() == c.columns() {
            "inverse"
        } else {
            "right pseudoinverse"
        },
        matrix: (0..matrix.nrows())
            .map(|r| nums(matrix.row(r).iter().copied()))
            .collect(),
    })
}

/// The joint velocities for `--velocity`.
fn velocity(jacobian: &nalgebra::DMatrix<f64>, text: &str) -> Result<Velocity, Failure> {
    let v = args::values(text).map_err(|e| Failure::Usage(format!("--velocity: {e}")))?;
    let solved = redundancy::joint_velocity(jacobian, &v).map_err(|e| match e {
        redundancy::RedundancyError::WrongLength { expected, got, .. } => Failure::Usage(format!(
            "--velocity has {got} value{} but the task has {expected} row{}",
            plural(got),
            plural(expected)
        )),
        e => Failure::Usage(format!("--velocity: {e}")),
    })?;
    let (method, damping) = match solved.inversion {
        Inversion::Inverse => ("inverse", None),
        Inversion::RightPseudoinverse => ("right pseudoinverse", None),
        Inversion::Damped { damping } => ("damped pseudoinverse", Some(Num(damping))),
    };
    Ok(Velocity {
        achieved: nums(solved.achieved.iter().copied()),
        damping,
        method,
        qdot: nums(solved.qdot.iter().copied()),
        task_velocity: nums(v),
    })
}

/// A JSON number as text, `0` where the JSON has `null`.
fn or_zero(x: Num) -> String {
    output::text(if x.0.is_finite() { x.0 } else { 0.0 })
}

impl fmt::Display for AnalyzeReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names = &self.variables;
        let rows = &self.rows;
        writeln!(f, "robot    {}", self.robot)?;
        writeln!(f, "chain    {} ({} DOF)", self.chain, names.len())?;
        let assignments: Vec<String> = names
            .iter()
            .zip(&self.q)
            .map(|(n, v)| format!("{n} = {}", shown(*v)))
            .collect();
        writeln!(f, "q        {}", assignments.join(", "))?;
        writeln!(f, "task     {} (rows {})", self.task, rows.join(", "))?;

        writeln!(f, "\njacobian")?;
        let header: String = names.iter().map(|n| format!("{n:>11.11}")).collect();
        writeln!(f, "    {header}")?;
        for (name, row) in rows.iter().zip(&self.jacobian) {
            let line: String = row.iter().map(|x| format!("{:>11}", shown(*x))).collect();
            writeln!(f, "  {name:<2}{line}")?;
        }

        let rank_note = if self.singular {
            " (singular: some task velocities cannot be made)".to_string()
        } else if self.redundant {
            let n = names.len() - rows.len();
            format!(
                " (redundant: {} variables for {} task row{}, {n} internal motion{})",
                names.len(),
                rows.len(),
                plural(rows.len()),
                plural(n)
            )
        } else {
            String::new()
        };
        writeln!(
            f,
            "\nrank                 {} of {}{rank_note}",
            self.rank,
            rows.len()
        )?;
        if let Some(det) = self.determinant {
            writeln!(
                f,
                "determinant          {} (det J; its sign tells the configuration branches apart)",
                or_zero(det)
            )?;
        }
        writeln!(f, "manipulability       {}", or_zero(self.manipulability))?;
        let condition = if self.condition_number.0.is_finite() {
            output::text(self.condition_number.0)
        } else {
            "∞ (singular)".to_string()
        };
        writeln!(f, "condition number     {condition}")?;
        writeln!(
            f,
            "singularity distance {} (smallest singular value)",
            or_zero(self.singularity_distance)
        )?;

        writeln!(
            f,
            "\neigenvalues of JJᵀ and eigenvectors (over rows {})",
            rows.join(", ")
        )?;
        for (lambda, v) in self.eigenvalues.iter().zip(&self.eigenvectors) {
            writeln!(f, "  λ = {:<10} e = {}", shown(*lambda), shown_list(v))?;
        }
        for (title, axes, formula) in [
            ("velocity ellipsoid", &self.velocity_ellipsoid, "√λ"),
            ("force ellipsoid", &self.force_ellipsoid, "1/√λ"),
        ] {
            let lengths: Vec<String> = axes.iter().map(|a| shown(a.length)).collect();
            writeln!(
                f,
                "{title:<20} semi-axes {formula} = {}",
                lengths.join(", ")
            )?;
        }
        if let Some(p) = &self.pseudoinverse {
            let (title, formula) = if p.kind == "inverse" {
                ("inverse", "J⁻¹")
            } else {
                ("right pseudoinverse", "J# = Jᵀ(JJᵀ)⁻¹")
            };
            writeln!(f, "\n{title} {formula} (a row per variable)")?;
            let width = names
                .iter()
                .map(|n| n.to_string().chars().count())
                .max()
                .unwrap_or(0);
            let header: String = rows.iter().map(|n| format!("{n:>11.11}")).collect();
            writeln!(f, "  {:<width$}{header}", "")?;
            for (name, row) in names.iter().zip(&p.matrix) {
                let line: String = row.iter().map(|x| format!("{:>11}", shown(*x))).collect();
                writeln!(f, "  {name:<width$}{line}")?;
            }
        }
        if let Some(v) = &self.velocity {
            let qdot: Vec<String> = names
                .iter()
                .zip(&v.qdot)
                .map(|(n, x)| format!("{n} = {}", shown(*x)))
                .collect();
            let how = match (v.method, v.damping) {
                ("inverse", _) => "q̇ = J⁻¹v".to_string(),
                ("right pseudoinverse", _) => "q̇ = J#v, the smallest q̇ that makes v".to_string(),
                (_, damping) => format!(
                    "J is not invertible here: damped pseudoinverse q̇ = Jᵀ(JJᵀ + λ²I)⁻¹v, λ = {}, makes {}",
                    damping.map_or("?".to_string(), shown),
                    shown_list(&v.achieved)
                ),
            };
            writeln!(
                f,
                "\njoint velocities for v = {} ({how})\n  {}",
                shown_list(&v.task_velocity),
                qdot.join(", ")
            )?;
        }
        if let Some(t) = &self.torques {
            let tau: Vec<String> = names
                .iter()
                .zip(&t.tau)
                .map(|(n, v)| format!("{n} = {}", shown(*v)))
                .collect();
            writeln!(
                f,
                "\njoint torques τ = Jᵀf for f = {}\n  {}",
                shown_list(&t.force),
                tau.join(", ")
            )?;
        }
        if let Some(e) = &self.encoder {
            let lengths: Vec<String> = e.resolution.iter().map(|a| or_zero(a.length)).collect();
            writeln!(
                f,
                "\nencoder resolution   {} bits = {} rad/tick -> {} per tick along the eigenvectors",
                e.bits,
                output::text(e.tick),
                lengths.join(", ")
            )?;
        }
        if self.redundant || !self.null_space.is_empty() {
            let n = self.null_space.len();
            writeln!(
                f,
                "\nnull space ({n} dimension{}: joint velocities that leave the task still)",
                plural(n)
            )?;
            for v in &self.null_space {
                writeln!(f, "  {}", shown_list(v))?;
            }
        } else {
            writeln!(f, "\nnull space           none")?;
        }
        writeln!(f, "\nframes (in {})", self.base)?;
        for frame in &self.frames {
            writeln!(
                f,
                "  {:<22} xyz {}  rpy {}",
                frame.name,
                shown_list(&frame.xyz),
                shown_list(&frame.rpy)
            )?;
        }
        Ok(())
    }
}
