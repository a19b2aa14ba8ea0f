//! `kinc fk FILE [--chain BASE:TIP] --q v1,v2,... [--format json]`

use crate::{Failure, Format, args};
use kinc::geom;
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `kinc fk`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A robot file.
    file: PathBuf,
    /// The chain, as BASE:TIP (default: the file's default chain, or root to the only leaf).
    #[arg(long)]
    chain: Option<String>,
    /// Joint values in the chain's variable order (rad, m); expressions like `pi/2` allowed.
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

/// Prints the tip pose computed by the numeric evaluator.
pub fn run(a: &Args) -> Result<(), Failure> {
    let model = crate::load_model(&a.file)?;
    let chain = args::chain(&model, a.chain.as_deref())?;
    let q = args::configuration(&chain, &a.q)?;
    let pose = kinc::eval::fk(&chain, &q);
    let matrix = pose.to_matrix();
    let iso = pose.to_isometry();
    let quaternion = iso.rotation.coords;
    let rpy = geom::to_rpy(&pose.rotation);
    match a.format {
        Format::Json => {
            let report = json!({
                "chain": chain.label(),
                "q": args::json_list(q.iter().copied()),
                "pose": matrix.iter().map(|row| args::json_list(row.iter().copied())).collect::<Vec<_>>(),
                "position": args::json_list(pose.translation.iter().copied()),
                "quaternion": args::json_list(quaternion.iter().copied()),
                "rpy": args::json_list(rpy),
            });
            say!(
                "{}",
                serde_json::to_string_pretty(&report).unwrap_or_default()
            );
        }
        Format::Text => {
            say!("chain     {} ({} DOF)", chain.label(), chain.dof());
            say!("q         {}", args::text_list(q.iter().copied()));
            say!(
                "position  {} m",
                args::text_list(pose.translation.iter().copied())
            );
            say!("rpy       {} rad", args::text_list(rpy));
            say!("quat xyzw {}", args::text_list(quaternion.iter().copied()));
            say!("pose");
            for row in matrix {
                say!("  {}", args::text_list(row));
            }
        }
    }
    Ok(())
}
