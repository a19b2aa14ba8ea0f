//! `kinc generate FILE [--chain BASE:TIP] [--name NAME] [-o OUT]`

use crate::{Failure, args};
use kinc::back::NamedChain;
use std::path::PathBuf;

/// Arguments of `kinc generate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A robot file.
    file: PathBuf,
    /// One chain, as BASE:TIP (default: the default chain and every root-to-leaf chain).
    #[arg(long)]
    chain: Option<String>,
    /// The generated type's name (with --chain; default: derived from the robot and tip).
    #[arg(long)]
    name: Option<String>,
    /// Write to this file instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Prints (or writes) the generated Rust module.
pub fn run(a: &Args) -> Result<(), Failure> {
    let model = crate::load_model(&a.file)?;
    let chains = match &a.chain {
        Some(spec) => {
            let chain = args::chain(&model, Some(spec))?;
            let type_name = a.name.clone().unwrap_or_else(|| {
                format!(
                    "{}{}",
                    kinc::back::type_name(model.name()),
                    kinc::back::type_name(&chain.tip)
                )
            });
            if !is_type_name(&type_name) {
                return Err(Failure::Usage(format!(
                    "--name `{type_name}` is not a Rust type name"
                )));
            }
            vec![NamedChain { chain, type_name }]
        }
        None if a.name.is_some() => return Err(Failure::Usage("--name needs --chain".into())),
        None => kinc::back::named_chains(&model),
    };
    let source = a.file.display().to_string().replace('\\', "/");
    let code = kinc::back::rust::generate(&model, &source, &chains);
    match &a.output {
        Some(path) => args::write(path, &code),
        None => {
            say_raw!("{code}");
            Ok(())
        }
    }
}

fn is_type_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}
