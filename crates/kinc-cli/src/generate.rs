//! `kinc generate FILE [--chain BASE:TIP] [--name NAME] [-o OUT]`

use crate::Failure;
use crate::args::{self, ChainsArgs};
use kinc::compile::{ChainRequest, Selection, SelectionError};
use std::path::PathBuf;

/// Arguments of `kinc generate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chains: ChainsArgs,
    /// The generated type's name (with --chain; default: derived from the robot and tip).
    #[arg(long)]
    name: Option<String>,
    /// Write to this file instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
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
    let generated = kinc::generate(&model, &a.chains.file.display().to_string(), &selection)
        .map_err(|e| match e {
            SelectionError::TypeName { .. } => Failure::Usage(format!("--name: {e}")),
            e => Failure::Usage(e.to_string()),
        })?;
    for renamed in generated.chains.iter().filter_map(|c| c.renamed.as_ref()) {
        eprintln!("warning: {renamed}");
    }
    match &a.output {
        Some(path) => args::write(path, &generated.code, &a.chains.file),
        None => crate::emit_document(&generated.code),
    }
}
