//! `kinc generate FILE [--chain BASE:TIP] [--name NAME] [-o OUT [--check]]`

use crate::Failure;
use crate::args::{self, ChainsArgs};
use kinc::compile::{ChainRequest, Selection, SelectionError};
use std::path::{Path, PathBuf};

/// Arguments of `kinc generate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chains: ChainsArgs,
    /// The generated type's name (with --chain; default: derived from the robot and tip).
    #[arg(long)]
    name: Option<String>,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Write nothing: exit 1 and print a unified diff when the -o file is not what would be
    /// generated (for crates that commit their generated code).
    #[arg(long, requires = "output")]
    check: bool,
}

/// Prints (or writes) the generated Rust module.
pub fn run(a: &Args) -> Result<(), Failure> {
    let model = crate::load_model(&a.chains.file)?;
    let selection = match &a.chains.chain {
        Some(spec) => {
            let (base, tip) = args::chain_ends(spec)?;
            let request = ChainRequest::new(base, tip);
            let request = match &a.name {
                Some(name) => request.named(name),
                None => request,
            };
            Selection::Chains(vec![request])
        }
        None if a.name.is_some() => return Err(Failure::Usage("--name needs --chain".into())),
        None => Selection::Principal,
    };
    let generated = kinc::generate(&model, &args::shown_path(&a.chains.file), &selection).map_err(
        |e| match e {
            SelectionError::TypeName { .. } => Failure::Usage(format!("--name: {e}")),
            e => Failure::Usage(e.to_string()),
        },
    )?;
    for renamed in generated.chains.iter().filter_map(|c| c.renamed.as_ref()) {
        eprintln!("warning: {renamed}");
    }
    match &a.output {
        Some(path) if a.check => check(path, &generated.code),
        Some(path) => args::write_output(path, &generated.code, &a.chains.file),
        None => crate::emit_document(&generated.code),
    }
}

/// Compares a committed generated file with what kinc generates now.
fn check(path: &Path, generated: &str) -> Result<(), Failure> {
    let committed = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("error: cannot read {}: {e}", path.display());
            return Err(Failure::Reported);
        }
    };
    if committed == generated {
        return Ok(());
    }
    let shown = path.display().to_string();
    let diff = similar::TextDiff::from_lines(committed.as_str(), generated);
    say_raw!(
        "{}",
        diff.unified_diff()
            .context_radius(3)
            .header(&shown, &format!("{shown} (generated now)"))
    );
    eprintln!("error: {shown} is stale: regenerate it with the same command without --check");
    Err(Failure::Reported)
}
