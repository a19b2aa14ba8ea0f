//! The xacro options every command takes (`--arg NAME=VALUE`, `--package NAME=DIR`,
//! `--package-path DIR`, `--allow-env`), how robot files are loaded with them, and
//! `kinc expand`.

use crate::Failure;
use kinc::front::Loaded;
use kinc::front::xacro::Options;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// How xacro files are expanded; global, so that every command takes them.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct XacroArgs {
    /// A xacro arg, `$(arg NAME)` (repeatable).
    #[arg(long = "arg", value_name = "NAME=VALUE", global = true)]
    args: Vec<String>,
    /// Where a package is, for `$(find NAME)` (repeatable).
    #[arg(long = "package", value_name = "NAME=DIR", global = true)]
    packages: Vec<String>,
    /// A directory searched for packages by their package.xml (repeatable; ROS_PACKAGE_PATH
    /// and AMENT_PREFIX_PATH are searched too).
    #[arg(long = "package-path", value_name = "DIR", global = true)]
    package_paths: Vec<PathBuf>,
    /// Let xacro files read environment variables with $(env) and $(optenv).
    #[arg(long, global = true)]
    allow_env: bool,
    /// The largest robot file read, in bytes [default: 67108864 (64 MiB); xacro files and
    /// their includes: 16 MiB each]. A larger file fails with exit status 3.
    #[arg(long, value_name = "BYTES", global = true)]
    max_input_bytes: Option<u64>,
}

/// The options of the command line, set once in `main`.
static OPTIONS: OnceLock<Options> = OnceLock::new();

/// The largest robot file read (`--max-input-bytes`), set once in `main`.
static MAX_INPUT_BYTES: OnceLock<u64> = OnceLock::new();

impl XacroArgs {
    /// Checks the options and makes them the ones every load uses.
    pub fn install(&self) -> Result<(), Failure> {
        let mut options = Options::from_environment();
        for arg in &self.args {
            let (name, value) = split(arg, "--arg", "NAME=VALUE")?;
            options.arg(name, value);
        }
        for package in &self.packages {
            let (name, dir) = split(package, "--package", "NAME=DIR")?;
            options.package(name, dir);
        }
        for dir in &self.package_paths {
            options.package_path(dir);
        }
        options.allow_env(self.allow_env);
        if let Some(bytes) = self.max_input_bytes {
            let mut limits = kinc::front::xacro::Limits::default();
            limits.file_bytes = usize::try_from(bytes).unwrap_or(usize::MAX);
            options.limits(limits);
        }
        let _ = OPTIONS.set(options);
        let _ = MAX_INPUT_BYTES.set(
            self.max_input_bytes
                .unwrap_or(kinc::front::DEFAULT_MAX_INPUT_BYTES),
        );
        Ok(())
    }
}

fn split<'a>(text: &'a str, flag: &str, form: &str) -> Result<(&'a str, &'a str), Failure> {
    match text.split_once('=') {
        Some((name, value)) if !name.trim().is_empty() => Ok((name.trim(), value)),
        _ => Err(Failure::Usage(format!(
            "{flag} expects {form}, got `{text}`"
        ))),
    }
}

fn options() -> &'static Options {
    OPTIONS.get_or_init(Options::from_environment)
}

fn is_xacro(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xacro"))
}

/// Loads a robot file; xacro files are expanded with the command line's options.
pub fn load(path: &Path) -> Loaded {
    if is_xacro(path) {
        kinc::front::xacro::load(path, options())
    } else {
        let max = MAX_INPUT_BYTES
            .get()
            .copied()
            .unwrap_or(kinc::front::DEFAULT_MAX_INPUT_BYTES);
        kinc::front::load_limited(path, max)
    }
}

/// `kinc expand FILE.xacro`: prints the expanded URDF, or the located diagnostics.
pub fn expand(file: &Path) -> Result<(), Failure> {
    use std::io::IsTerminal;
    let expansion = kinc::front::xacro::expand(file, options());
    if !expansion.diagnostics.is_empty() {
        let rendered = kinc::diag::render(
            &expansion.source,
            &expansion.diagnostics,
            std::io::stderr().is_terminal(),
        );
        eprint!("{rendered}");
    }
    match &expansion.urdf {
        Some(urdf) if !expansion.has_errors() => crate::emit_document(urdf),
        _ => Err(Failure::Reported),
    }
}
