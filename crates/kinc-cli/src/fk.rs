//! `kinc fk FILE [--chain BASE:TIP] --q v1,v2,... [--format json]`

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, FormatArg, Name, Num, nums, text_nums};
use kinc::geom;
use serde::Serialize;
use std::fmt;

/// Arguments of `kinc fk`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// Joint values in the chain's variable order (rad, m); expressions like `pi/2` allowed.
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    #[command(flatten)]
    format: FormatArg,
}

/// The tip pose at a configuration.
#[derive(Debug, Serialize)]
struct FkReport {
    chain: Name,
    #[serde(skip)]
    dof: usize,
    pose: Vec<Vec<Num>>,
    position: Vec<Num>,
    q: Vec<Num>,
    /// The rotation as a unit quaternion, in the order x, y, z, w (as `--pose` takes it).
    quaternion_xyzw: Vec<Num>,
    rpy: Vec<Num>,
}

/// Prints the tip pose computed by the numeric evaluator.
pub fn run(a: &Args) -> Result<(), Failure> {
    let (_, chain) = a.chain.load()?;
    let q = args::configuration(&chain, &a.q)?;
    let pose = kinc::eval::fk(&chain, &q);
    let report = FkReport {
        chain: Name(chain.label()),
        dof: chain.dof(),
        pose: pose.to_matrix().iter().map(|row| nums(*row)).collect(),
        position: nums(pose.translation.iter().copied()),
        q: nums(q),
        quaternion_xyzw: nums(pose.to_isometry().rotation.coords.iter().copied()),
        rpy: nums(geom::to_rpy(&pose.rotation)),
    };
    output::print(&report, a.format.format)
}

impl fmt::Display for FkReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "chain     {} ({} DOF)", self.chain, self.dof)?;
        writeln!(f, "q         {}", text_nums(&self.q))?;
        writeln!(f, "position  {} m", text_nums(&self.position))?;
        writeln!(f, "rpy       {} rad", text_nums(&self.rpy))?;
        writeln!(f, "quat xyzw {}", text_nums(&self.quaternion_xyzw))?;
        writeln!(f, "pose")?;
        for row in &self.pose {
            writeln!(f, "  {}", text_nums(row))?;
        }
        Ok(())
    }
}
