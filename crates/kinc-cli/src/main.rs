//! `kinc`: validate robot files, inspect their chains, generate and check kinematics.
//!
//! ```text
//! kinc validate robots/ur5e.yaml robots/panda.yaml
//! kinc info robots/ur5e.yaml --format json
//! kinc generate robots/ur5e.yaml -o src/ur5e.rs
//! kinc init my_arm --dir robots
//! kinc ik robots/ur5e.yaml --pose 0.4,0.1,0.3,1,0,0,0
//! kinc validate ur.urdf.xacro --arg ur_type=ur5e --arg name=ur5e --package-path vendor/
//! kinc expand ur.urdf.xacro --arg ur_type=ur5e --arg name=ur5e --package ur_description=vendor/ur
//! ```
//!
//! Exit status: 0 on success, 1 when a robot file has an error, 2 on a usage error, 3 when a
//! file cannot be read or written (or is larger than `--max-input-bytes`).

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
mod diff;
mod ellipsoids;
mod fk;
mod generate;
mod ik;
mod info;
mod init;
mod output;
mod path;
mod pose_task;
mod poses;
mod progress;
mod selfmotion;
mod validate;
mod vision;
mod workspace;
mod xacro;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// The exit codes, as `kinc --help` shows them.
const EXIT_STATUS: &str = "Exit status:
  0  success
  1  a robot file is invalid (its located diagnostics are printed)
  2  usage error (a wrong command line)
  3  I/O error: a file cannot be read or written, or is larger than --max-input-bytes";

/// A robot kinematics compiler.
#[derive(Debug, Parser)]
#[command(name = "kinc", version, about, long_about = None, after_help = EXIT_STATUS)]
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
    /// Follow one IK branch through a file of poses; report branch changes, singularities,
    /// limits and unreachable poses.
    Path(path::Args),
    /// What changed between two robot files: joints, origins, axes, limits, the IK class, and
    /// how far the tip moves.
    Diff(diff::Args),
    /// Expand a xacro file and print the URDF (no ROS needed).
    Expand {
        /// A xacro file.
        file: std::path::PathBuf,
    },
    /// Print (or write) the JSON Schema of kinc's YAML robot format.
    Schema(init::SchemaArgs),
    /// Write a starter robot file NAME.yaml and the schema its first line names.
    Init(init::InitArgs),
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
        Command::Diff(a) => diff::run(&a),
        Command::Path(a) => path::run(&a),
        Command::Schema(a) => init::schema(&a),
        Command::Init(a) => init::init(&a),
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
            eprintln!("error: {}", kinc::escape::lines(&message));
            ExitCode::from(2)
        }
        Err(Failure::IoReported) => ExitCode::from(3),
        Err(Failure::Io(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(3)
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
    /// A file could not be read or written (exit 3).
    Io(String),
    /// A robot file could not be read, and its diagnostic was printed (exit 3).
    IoReported,
}

impl Failure {
    /// The failure of a robot file that was loaded: an I/O failure when it could not be
    /// read at all, else an invalid robot.
    fn of(loaded: &kinc::front::Loaded) -> Failure {
        use kinc::diag::Code;
        let unread = loaded.diagnostics.iter().any(|d| {
            d.is_error() && matches!(d.code, Code::Io | Code::TooLarge) && !d.span.is_known()
        });
        if unread {
            Failure::IoReported
        } else {
            Failure::Reported
        }
    }
}

/// Writes command output to standard output, control and bidi characters from robot files
/// shown escaped ([`kinc::escape::lines`]) so that they cannot drive the terminal.
fn emit(args: std::fmt::Arguments<'_>, newline: bool) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = Escaped::stdout();
    let written = out.write_fmt(args).and_then(|()| match newline {
        true => out.write_all(b"\n"),
        false => Ok(()),
    });
    written.and_then(|()| out.finish()).map_err(output_failure)
}

/// Writes `report` to standard output as pretty JSON, escaped as [`emit`] escapes text.
fn emit_json(report: &impl serde::Serialize) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = Escaped::stdout();
    let written = serde_json::to_writer_pretty(&mut out, report)
        .map_err(std::io::Error::from)
        .and_then(|()| out.write_all(b"\n"));
    written.and_then(|()| out.finish()).map_err(output_failure)
}

/// What a failure to write the output means: a closed pipe (`kinc … | head`) ends the
/// command quietly.
fn output_failure(e: std::io::Error) -> Failure {
    match e.kind() {
        std::io::ErrorKind::BrokenPipe => Failure::Closed,
        _ => Failure::Io(format!("cannot write the output: {e}")),
    }
}

/// Standard output, buffered, with every unsafe character of what is written escaped
/// ([`kinc::escape::lines`]): a large report goes out as it is formatted, never held whole.
struct Escaped {
    out: std::io::BufWriter<std::io::StdoutLock<'static>>,
    /// The first bytes of a character cut between two writes.
    pending: Vec<u8>,
}

impl Escaped {
    fn stdout() -> Escaped {
        Escaped {
            out: std::io::BufWriter::new(std::io::stdout().lock()),
            pending: Vec::new(),
        }
    }

    /// Writes what is left and flushes.
    fn finish(mut self) -> std::io::Result<()> {
        use std::io::Write;
        let rest = std::mem::take(&mut self.pending);
        let text = String::from_utf8_lossy(&rest);
        self.out.write_all(kinc::escape::lines(&text).as_bytes())?;
        self.out.flush()
    }
}

impl std::io::Write for Escaped {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        if self.pending.is_empty()
            && let Ok(text) = std::str::from_utf8(bytes)
        {
            self.out.write_all(kinc::escape::lines(text).as_bytes())?;
            return Ok(bytes.len());
        }
        self.pending.extend_from_slice(bytes);
        let complete = match std::str::from_utf8(&self.pending) {
            Ok(_) => self.pending.len(),
            // A character cut between two writes waits for the rest of its bytes.
            Err(e) if e.error_len().is_none() => e.valid_up_to(),
            Err(_) => self.pending.len(),
        };
        let text = String::from_utf8_lossy(&self.pending[..complete]);
        self.out.write_all(kinc::escape::lines(&text).as_bytes())?;
        self.pending.drain(..complete);
        Ok(bytes.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

/// Writes a document (generated code, an expanded URDF) to standard output as it is.
fn emit_document(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    std::io::stdout()
        .lock()
        .write_all(text.as_bytes())
        .map_err(output_failure)
}

/// Loads a robot file, printing its diagnostics to stderr; fails when it has errors.
fn load_model(file: &std::path::Path) -> Result<kinc::model::Model, Failure> {
    let loaded = xacro::load(file);
    if !loaded.diagnostics.is_empty() {
        use std::io::IsTerminal;
        eprint!("{}", loaded.render(std::io::stderr().is_terminal()));
    }
    let failure = Failure::of(&loaded);
    loaded.model.ok_or(failure)
}
