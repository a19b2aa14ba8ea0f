//! `kinc validate FILE...`

use crate::Failure;
use crate::output::{FormatArg, OutputFormat, plural};
use std::io::IsTerminal;
use std::path::PathBuf;

/// Arguments of `kinc validate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Robot files (URDF, xacro or kinc YAML).
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// `json` prints one JSON object per diagnostic.
    #[command(flatten)]
    format: FormatArg,
}

/// Validates every file; fails when any has an error (exit 1), or cannot be read (exit 3).
pub fn run(a: &Args) -> Result<(), Failure> {
    let color = std::io::stdout().is_terminal();
    let mut failed = None;
    for file in &a.files {
        let loaded = crate::xacro::load(file);
        if loaded.has_errors() {
            // An unreadable file (exit 3) outranks an invalid one (exit 1).
            failed = match (failed, crate::Failure::of(&loaded)) {
                (Some(Failure::IoReported), _) | (_, Failure::IoReported) => {
                    Some(Failure::IoReported)
                }
                _ => Some(Failure::Reported),
            };
        }
        match a.format.format {
            OutputFormat::Json => {
                for d in &loaded.diagnostics {
                    say!("{}", d.to_json(&loaded.source.path));
                }
            }
            OutputFormat::Text => {
                say_raw!("{}", loaded.render(color));
                let warnings = loaded.diagnostics.iter().filter(|d| !d.is_error()).count();
                let errors = loaded.diagnostics.len() - warnings;
                let status = match &loaded.model {
                    Some(model) => format!("ok ({} DOF", model.dof()),
                    None => format!("failed ({errors} error{}", plural(errors)),
                };
                say!(
                    "{}: {status}, {warnings} warning{})",
                    loaded.source.path,
                    plural(warnings)
                );
            }
        }
    }
    failed.map_or(Ok(()), Err)
}
