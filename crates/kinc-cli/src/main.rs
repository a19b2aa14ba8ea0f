//! `kinc`: validate robot files, inspect their chains, generate and check kinematics.
//!
//! ```text
//! kinc validate robots/ur5e.yaml robots/panda.yaml
//! kinc info robots/ur5e.yaml --format json
//! kinc generate robots/ur5e.yaml -o src/ur5e.rs
//! kinc ik robots/ur5e.yaml --pose 0.4,0.1,0.3,1,0,0,0
//! kinc validate ur.urdf.xacro --arg ur_type=ur5e --arg name=ur5e --package-path vendor/
//! kinc expand ur.urdf.xacro --arg ur_type=ur5e --arg name=ur5e --package ur_description=vendor/ur
//! ```
//!
//! Exit status: 0 on success, 1 when a robot file has an error, 2 on a usage error.

/// Prints a line of command output; a closed pipe (`kinc … | head`) ends the command quietly.
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::emit(::std::format_args!($($arg)*), true)?
    };
}

/// Prints command output without a newline (see [`say!`]).
macro_rules! say_raw {
    ($($arg:tt)*) => {
        $crate::emit(::std::format_args!($($arg)*), false)?
    };
}

mod analyze;
mod args;
mod check;
mod ellipsoids;
mod fk;
mod generate;
mod ik;
mod info;
mod output;
mod pose_task;
mod selfmotion;
mod validate;
mod vision;
mod workspace;
mod xacro;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// A robot kinematics compiler.
#[derive(Debug, Parser)]
#[command(name = "kinc", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    xacro: xacro::XacroArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check robot files and report every problem with its location.
    Validate(validate::Args),
    /// Show a robot's tree, joints, chains, frames and cameras.
    Info(info::Args),
    /// Generate specialised Rust kinematics (FK, Jacobian, IK) for a robot's chains.
    Generate(generate::Args),
    /// Check a robot numerically: generated expressions against the evaluator, IK round trips.
    Check(check::Args),
    /// Forward kinematics of a chain at a configuration (numeric evaluator).
    Fk(fk::Args),
    /// Every inverse kinematics solution of a pose (closed form where one exists).
    Ik(ik::Args),
    /// Expand a xacro file and print the URDF (no ROS needed).
    Expand {
        /// A xacro file.
        file: std::path::PathBuf,
    },
    /// Print the JSON Schema of kinc's YAML robot format.
    Schema,
    /// Kinematic conditioning at a configuration: JJᵀ eigen-axes, manipulability, condition
    /// number, ellipsoids, null space and frame poses.
    Analyze(analyze::Args),
    /// Trace the self-motion of a redundant chain (joint motion that holds the task still);
    /// report the endpoint drift and draw the arm along the path as SVG.
    Selfmotion(selfmotion::Args),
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
    let result = cli.xacro.install().and_then(|()| match cli.command {
        Command::Validate(a) => validate::run(&a),
        Command::Info(a) => info::run(&a),
        Command::Generate(a) => generate::run(&a),
        Command::Check(a) => check::run(&a),
        Command::Fk(a) => fk::run(&a),
        Command::Ik(a) => ik::run(&a),
        Command::Schema => emit(format_args!("{}", kinc::front::yaml::json_schema()), false),
        Command::Analyze(a) => analyze::run(&a),
        Command::Selfmotion(a) => selfmotion::run(&a),
        Command::Workspace(a) => workspace::run(&a),
        Command::Ellipsoids(a) => ellipsoids::run(&a),
        Command::Project(a) => vision::project(&a),
        Command::Triangulate(a) => vision::triangulate(&a),
        Command::Expand { file } => xacro::expand(&file),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Reported) => ExitCode::from(1),
        Err(Failure::Closed) => ExitCode::SUCCESS,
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
    /// Standard output was closed by its reader; stop quietly.
    Closed,
}

/// Writes command output to standard output.
fn emit(args: std::fmt::Arguments<'_>, newline: bool) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let written = out.write_fmt(args).and_then(|()| {
        if newline {
            out.write_all(b"\n")
        } else {
            Ok(())
        }
    });
    match written {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(Failure::Closed),
        Err(e) => {
            eprintln!("error: cannot write the output: {e}");
            Err(Failure::Reported)
        }
    }
}

/// Loads a robot file, printing its diagnostics to stderr; fails when it has errors.
fn load_model(file: &std::path::Path) -> Result<kinc::model::Model, Failure> {
    let loaded = xacro::load(file);
    if !loaded.diagnostics.is_empty() {
        use std::io::IsTerminal;
        eprint!("{}", loaded.render(std::io::stderr().is_terminal()));
    }
    loaded.model.ok_or(Failure::Reported)
}
