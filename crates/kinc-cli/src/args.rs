//! Command-line values shared by the commands: the robot file, `--chain BASE:TIP`, `--q
//! v1,v2,...` (numbers or expressions such as `pi/4`), and output files.

use crate::Failure;
use kinc::chain::{Chain, ChainError};
use kinc::model::Model;
use std::path::{Path, PathBuf};

/// A robot file, for the commands about a whole robot.
#[derive(Debug, clap::Args)]
pub struct RobotArg {
    /// A robot file (URDF or kinc YAML).
    pub file: PathBuf,
}

impl RobotArg {
    /// The validated robot (its diagnostics printed to standard error).
    pub fn load(&self) -> Result<Model, Failure> {
        crate::load_model(&self.file)
    }
}

/// A robot file and one of its chains, for the commands about one chain.
#[derive(Debug, clap::Args)]
pub struct ChainArgs {
    /// A robot file (URDF or kinc YAML).
    pub file: PathBuf,
    /// The chain, as BASE:TIP [default: the file's chain, else the root-to-leaf chain with the
    /// most joints].
    #[arg(long, value_name = "BASE:TIP")]
    pub chain: Option<String>,
}

impl ChainArgs {
    /// The validated robot and the chain asked for.
    pub fn load(&self) -> Result<(Model, Chain), Failure> {
        let model = crate::load_model(&self.file)?;
        let chain = chain(&model, self.chain.as_deref())?;
        Ok((model, chain))
    }
}

/// A robot file and one or all of its chains, for the commands that compile.
#[derive(Debug, clap::Args)]
pub struct ChainsArgs {
    /// A robot file (URDF or kinc YAML).
    pub file: PathBuf,
    /// One chain, as BASE:TIP [default: the default chain and every root-to-leaf chain].
    #[arg(long, value_name = "BASE:TIP")]
    pub chain: Option<String>,
}

/// The chain named by `--chain BASE:TIP`, or the robot's main chain.
pub fn chain(model: &Model, spec: Option<&str>) -> Result<Chain, Failure> {
    let result = match spec {
        Some(spec) => {
            let (base, tip) = chain_ends(spec)?;
            model.chain(base, tip)
        }
        None => model.main_chain(),
    };
    result.map_err(|e| match e {
        ChainError::Ambiguous { leaves } => Failure::Usage(format!(
            "the chains to {} have equally many joints; name one with --chain BASE:TIP",
            leaves.join(", ")
        )),
        e => Failure::Usage(e.to_string()),
    })
}

/// The two ends of `--chain BASE:TIP`.
pub fn chain_ends(spec: &str) -> Result<(&str, &str), Failure> {
    match spec.split_once(':') {
        Some((base, tip)) => Ok((base.trim(), tip.trim())),
        None => Err(Failure::Usage(format!(
            "--chain expects BASE:TIP, got `{spec}`"
        ))),
    }
}

/// The values of `--q`, checked against the chain's variables.
pub fn configuration(chain: &Chain, text: &str) -> Result<Vec<f64>, Failure> {
    let values = values(text).map_err(|e| Failure::Usage(format!("--q {text}: {e}")))?;
    if values.len() != chain.dof() {
        let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
        return Err(Failure::Usage(format!(
            "--q has {} value{} but chain {} has {} variable{} ({})",
            values.len(),
            crate::output::plural(values.len()),
            chain.label(),
            chain.dof(),
            crate::output::plural(chain.dof()),
            names.join(", ")
        )));
    }
    Ok(values)
}

/// The configuration used when none is given: every variable at 0, or at the nearest limit
/// when 0 is outside its range.
pub fn zero_configuration(chain: &Chain) -> Vec<f64> {
    chain
        .variables
        .iter()
        .map(|v| {
            let lo = v.lower.unwrap_or(f64::NEG_INFINITY);
            let hi = v.upper.unwrap_or(f64::INFINITY).max(lo);
            0f64.clamp(lo, hi)
        })
        .collect()
}

/// Comma-separated numbers or expressions.
pub fn values(text: &str) -> Result<Vec<f64>, String> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    text.split(',')
        .map(|part| expression(part.trim()))
        .collect()
}

/// Evaluates a number or an arithmetic expression: `0.5`, `pi/4`, `-0.5*pi`, `deg(30)`
/// (serde-saphyr's robotics expressions, the same as in robot files).
pub fn expression(text: &str) -> Result<f64, String> {
    let options = serde_saphyr::options! { angle_conversions: true };
    let value: f64 = serde_saphyr::from_str_with_options(text, options)
        .map_err(|_| format!("`{text}` is not a number (write e.g. 0.5, pi/4 or deg(30))"))?;
    if !value.is_finite() {
        return Err(format!("`{text}` is not a finite number"));
    }
    Ok(value)
}

/// A robot file's path as generated headers name it: as given, without a leading `./`, with
/// `/` separators, and relative to the current folder when it lies inside it (so that
/// `kinc generate ./robots/a.yaml` and a build script's `robots/a.yaml` write the same file).
pub fn shown_path(path: &Path) -> String {
    let current = std::env::current_dir().ok();
    let relative = current
        .as_deref()
        .and_then(|dir| path.strip_prefix(dir).ok())
        .unwrap_or(path);
    let parts: Vec<String> = relative
        .components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    match (relative.has_root(), parts.as_slice()) {
        (true, [root, rest @ ..]) => format!("{root}{}", rest.join("/")),
        _ => parts.join("/"),
    }
}

/// [`write()`] of a command's output: `input` is the robot file read, which is never
/// overwritten (a usage error).
pub fn write_output(path: &Path, contents: &str, input: &Path) -> Result<(), Failure> {
    if same_file(path, input) {
        return Err(Failure::Usage(format!(
            "-o {} is the robot file being read; refusing to overwrite it",
            path.display()
        )));
    }
    write(path, contents)
}

/// Writes a file, creating its folder (and saying so on standard error) when missing, or
/// fails with an I/O error naming it.
pub fn write(path: &Path, contents: &str) -> Result<(), Failure> {
    if let Some(dir) = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty() && !d.exists())
    {
        std::fs::create_dir_all(dir)
            .map_err(|e| Failure::Io(format!("cannot create {}: {e}", dir.display())))?;
        eprintln!("created folder {}", dir.display());
    }
    std::fs::write(path, contents)
        .map_err(|e| Failure::Io(format!("cannot write {}: {e}", path.display())))
}

/// Whether two paths name one existing file (through links and `..` too).
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn expressions() {
        assert_eq!(expression("pi/4"), Ok(PI / 4.0));
        assert_eq!(expression("-0.5*pi"), Ok(-0.5 * PI));
        assert_eq!(expression("3*pi/4"), Ok(3.0 * PI / 4.0));
        assert_eq!(expression("1e-3"), Ok(1e-3));
        assert_eq!(expression("(1+2)*3"), Ok(9.0));
        assert!((expression("deg(90)").unwrap_or(0.0) - PI / 2.0).abs() < 1e-15);
        assert!(expression("pi/0").is_err());
        assert!(expression("x").is_err());
        assert!(expression("1 2").is_err());
        assert_eq!(values("0, pi/2").map(|v| v.len()), Ok(2));
        assert!(values("0,,1").is_err());
    }
}
