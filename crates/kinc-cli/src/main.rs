//! `kinc`: validate robot files, inspect their chains, generate and check kinematics.
//!
//! ```text
//! kinc validate robots/ur5e.yaml robots/panda.yaml
//! kinc info robots/ur5e.yaml --format json
//! ```
//!
//! Exit status: 0 on success, 1 when a robot file has an error, 2 on a usage error.

mod analyze;
mod args;
mod ellipsoids;
mod info;
mod validate;
mod vision;
mod workspace;

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

/// A robot kinematics compiler.
#[derive(Debug, Parser)]
#[command(name = "kinc", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Output format of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check robot files and report every problem with its location.
    Validate {
        /// Robot files (URDF or kinc YAML).
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// `json` prints one JSON object per diagnostic.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Show a robot's tree, joints, chains, frames and cameras.
    Info {
        /// A robot file.
        file: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Print the JSON Schema of kinc's YAML robot format.
    Schema,
    /// Kinematic conditioning at a configuration: JJᵀ eigen-axes, manipulability, condition
    /// number, ellipsoids, null space and frame poses.
    Analyze(analyze::Args),
    /// Sample the reachable (and, for planar chains, dexterous) workspace; draw it as SVG.
    Workspace(workspace::Args),
    /// Velocity and force ellipsoids at one or more configurations; draw them as SVG.
    Ellipsoids(ellipsoids::Args),
    /// Project a point into one of the robot's cameras (u = -f·y/x, v = -f·z/x).
    Project(vision::ProjectArgs),
    /// Triangulate a feature seen by two of the robot's cameras; its localizability ellipsoid.
    Triangulate(vision::TriangulateArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Validate { files, format } => validate::run(&files, format),
        Command::Info { file, format } => info::run(&file, format),
        Command::Schema => {
            print!("{}", kinc::front::yaml::json_schema());
            Ok(())
        }
        Command::Analyze(a) => analyze::run(&a),
        Command::Workspace(a) => workspace::run(&a),
        Command::Ellipsoids(a) => ellipsoids::run(&a),
        Command::Project(a) => vision::project(&a),
        Command::Triangulate(a) => vision::triangulate(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Reported) => ExitCode::from(1),
        Err(Failure::Usage(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

/// Why a command failed.
#[derive(Debug)]
enum Failure {
    /// Problems were found and printed.
    Reported,
    /// The command line was wrong (exit 2).
    Usage(String),
}

/// Loads a robot file, printing its diagnostics to stderr; fails when it has errors.
fn load_model(file: &std::path::Path) -> Result<kinc::model::Model, Failure> {
    let loaded = kinc::front::load(file);
    if !loaded.diagnostics.is_empty() {
        use std::io::IsTerminal;
        eprint!("{}", loaded.render(std::io::stderr().is_terminal()));
    }
    loaded.model.ok_or(Failure::Reported)
}
