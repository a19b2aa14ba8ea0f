//! `kinc generate FILE [--chain BASE:TIP] [--name NAME] [--lang rust|c] [-o OUT [--check]]`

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
    /// The language: `rust` (one module) or `c` (a C99 header and source: FK, link frames,
    /// Jacobian, names and limits; no IK yet).
    #[arg(long, value_enum, default_value_t = Lang::Rust)]
    lang: Lang,
    /// Write to this file instead of standard output (with --lang c: into this folder, as
    /// `<robot>.h` and `<robot>.c`).
    #[arg(short, long, value_name = "PATH", required_if_eq("lang", "c"))]
    output: Option<PathBuf>,
    /// Write nothing: exit 1 and print a unified diff when the -o file is not what would be
    /// generated (for crates that commit their generated code).
    #[arg(long, requires = "output")]
    check: bool,
}

/// A back-end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Lang {
    Rust,
    C,
}

/// Prints (or writes) the generated Rust module, or writes the C files.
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
    let source = args::shown_path(&a.chains.file);
    let selection_error = |e| match e {
        SelectionError::TypeName { .. } => Failure::Usage(format!("--name: {e}")),
        e => Failure::Usage(e.to_string()),
    };
    let files = match a.lang {
        Lang::Rust => {
            let generated = kinc::generate(&model, &source, &selection).map_err(selection_error)?;
            warn_renamed(&generated.chains);
            match &a.output {
                Some(path) => vec![(path.clone(), generated.code)],
                None => return crate::emit_document(&generated.code),
            }
        }
        Lang::C => {
            let generated =
                kinc::generate_c(&model, &source, &selection).map_err(selection_error)?;
            warn_renamed(&generated.chains);
            let dir = a.output.clone().unwrap_or_default();
            let c = generated.files;
            vec![
                (dir.join(format!("{}.h", c.stem)), c.header),
                (dir.join(format!("{}.c", c.stem)), c.source),
            ]
        }
    };
    let mut stale = false;
    for (path, code) in &files {
        if a.check {
            stale |= check(path, code).is_err();
        } else {
            args::write_output(path, code, &a.chains.file)?;
        }
    }
    if stale {
        Err(Failure::Reported)
    } else {
        Ok(())
    }
}

/// Warns about chains whose type names were changed to keep them apart.
fn warn_renamed(chains: &[kinc::compile::NamedChain]) {
    for renamed in chains.iter().filter_map(|c| c.renamed.as_ref()) {
        eprintln!("warning: {renamed}");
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
