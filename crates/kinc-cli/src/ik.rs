//! `kinc ik FILE [--chain BASE:TIP] --pose x,y,z,qx,qy,qz,qw [--free JOINT=VALUE] [--format json]`

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, FormatArg, Num, nums, text, text_nums};
use crate::pose_task::{self, Components};
use kinc::chain::Chain;
use kinc::compile::CompiledChain;
use kinc::geom::Frame;
use nalgebra::{Quaternion, Translation3, UnitQuaternion};
use serde::Serialize;
use std::fmt;

/// Arguments of `kinc ik`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// The tip pose: position (m) and unit quaternion `x,y,z,qx,qy,qz,qw` in the base frame.
    /// A chain's task may use only some of it (`kinc info` and the output say which): a planar
    /// chain uses the position in its plane (x, y for a chain in the base x-y plane) and, from
    /// 3 joints, the rotation about the plane's normal; a warning says when the pose has
    /// components outside the task (z off the plane, a rotation that tilts the normal).
    #[arg(long, allow_hyphen_values = true)]
    pose: String,
    /// The value of the joint the caller gives (7-DOF arms), as `JOINT=VALUE`.
    #[arg(long)]
    free: Option<String>,
    #[command(flatten)]
    format: FormatArg,
}

/// Every IK solution of a pose.
#[derive(Debug, Serialize)]
struct IkReport {
    chain: String,
    class: String,
    #[serde(skip)]
    dof: usize,
    free: Option<Free>,
    joints: Vec<String>,
    method: &'static str,
    solutions: Vec<SolutionReport>,
    /// The pose components the chain's task uses and ignores.
    task: Components,
    /// What the pose asks for outside the task.
    warnings: Vec<String>,
}

/// The joint the caller gave (7-DOF arms).
#[derive(Debug, Serialize)]
struct Free {
    joint: String,
    value: Option<f64>,
}

#[derive(Debug, Serialize)]
struct SolutionReport {
    position_error: f64,
    q: Vec<Num>,
    rotation_error: f64,
    singular: bool,
}

/// Prints every IK solution of the pose.
pub fn run(a: &Args) -> Result<(), Failure> {
    let (_, chain) = a.chain.load()?;
    let target = pose(&a.pose)?;
    let (compiled, free) = compiled(chain, a.free.as_deref())?;
    let solutions = compiled.solver().solve(&target, free);
    let (chain, analysis) = (&compiled.chain, &compiled.analysis);
    let matrix = target.to_matrix();
    let names: Vec<String> = chain.variables.iter().map(|v| v.name.clone()).collect();
    let task_rows = &analysis.task.rows[..analysis.task.count];
    let report = IkReport {
        chain: chain.label(),
        class: analysis.class_id(),
        dof: chain.dof(),
        free: analysis.free.map(|f| Free {
            joint: names[f].clone(),
            value: free,
        }),
        joints: names,
        method: analysis.method(),
        solutions: solutions
            .iter()
            .map(|s| {
                let fk = kinc::eval::fk(chain, &s.q).to_matrix();
                let (position_error, rotation_error) = analysis.task.residual(&matrix, &fk);
                SolutionReport {
                    position_error,
                    q: nums(s.q.iter().copied()),
                    rotation_error,
                    singular: s.singular,
                }
            })
            .collect(),
        task: Components::of(task_rows),
        warnings: pose_task::outside(task_rows, chain, &target),
    };
    output::print(&report, a.format.format)
}

impl fmt::Display for IkReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "chain   {} ({} DOF): {}",
            self.chain,
            self.dof,
            self.joints.join(", ")
        )?;
        writeln!(f, "ik      {} ({})", self.class, self.method)?;
        writeln!(f, "task    {}", self.task.summary())?;
        for warning in &self.warnings {
            writeln!(f, "warning: {warning}")?;
        }
        if let Some(Free {
            joint,
            value: Some(value),
        }) = &self.free
        {
            writeln!(f, "free    {joint} = {}", text(*value))?;
        }
        if self.solutions.is_empty() {
            writeln!(
                f,
                "no solution: the pose is out of reach (or outside the joint limits)"
            )?;
        }
        for (i, s) in self.solutions.iter().enumerate() {
            let flag = if s.singular { "  singular" } else { "" };
            writeln!(
                f,
                "{:>3}  {}  error {:.1e} m {:.1e} rad{flag}",
                i + 1,
                text_nums(&s.q),
                s.position_error,
                s.rotation_error
            )?;
        }
        Ok(())
    }
}

/// `x,y,z,qx,qy,qz,qw` as a frame.
fn pose(text: &str) -> Result<Frame, Failure> {
    let v = args::values(text).map_err(|e| Failure::Usage(format!("--pose: {e}")))?;
    let [x, y, z, qx, qy, qz, qw] = v[..] else {
        return Err(Failure::Usage(format!(
            "--pose needs 7 values x,y,z,qx,qy,qz,qw; got {}",
            v.len()
        )));
    };
    let q = Quaternion::new(qw, qx, qy, qz);
    if q.norm() < 1e-9 {
        return Err(Failure::Usage("--pose: the quaternion is zero".into()));
    }
    let iso = nalgebra::Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_quaternion(q),
    );
    Ok(Frame::from_isometry(&iso))
}

/// The chain with its analysis, with the `--free JOINT=VALUE` joint given when asked.
fn compiled(chain: Chain, free: Option<&str>) -> Result<(CompiledChain, Option<f64>), Failure> {
    let Some(spec) = free else {
        let compiled = CompiledChain::new(chain);
        // Without --free, a free joint sits at 0 (or its nearest limit).
        let value = (compiled.analysis.free).map(|f| args::zero_configuration(&compiled.chain)[f]);
        return Ok((compiled, value));
    };
    let Some((name, value)) = spec.split_once('=') else {
        return Err(Failure::Usage(format!(
            "--free expects JOINT=VALUE, got `{spec}`"
        )));
    };
    let value =
        args::expression(value.trim()).map_err(|e| Failure::Usage(format!("--free: {e}")))?;
    let Some(index) = chain.variables.iter().position(|v| v.name == name.trim()) else {
        let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
        return Err(Failure::Usage(format!(
            "--free: chain {} has no joint `{}` (joints: {})",
            chain.label(),
            name.trim(),
            names.join(", ")
        )));
    };
    let label = chain.label();
    let compiled = CompiledChain::with_free(chain, index).ok_or_else(|| {
        Failure::Usage(format!(
            "--free: giving `{}` leaves no closed form for chain {label}",
            name.trim()
        ))
    })?;
    Ok((compiled, Some(value)))
}
