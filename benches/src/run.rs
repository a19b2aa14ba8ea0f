//! What the benchmark run and the report share: benchmark names, where criterion writes,
//! and the run file with the machine's state and the IK accuracy figures.
//!
//! ```
//! let dir = kinc_bench::run::criterion_dir();
//! assert!(dir.ends_with("criterion"));
//! ```

use serde_json::Value;
use std::path::PathBuf;

/// Criterion group of single tip FK calls.
pub const GROUP_FK: &str = "fk";
/// Criterion group of Jacobians.
pub const GROUP_JACOBIAN: &str = "jacobian";
/// Criterion group of batch FK over all the benchmark configurations.
pub const GROUP_BATCH: &str = "batch_fk";
/// Criterion group of all-solution (or, for `k`, local) IK.
pub const GROUP_IK: &str = "ik";

/// The `sin_cos` calls alone ([`crate::floor::sin_cos_floor`]).
pub const FLOOR: &str = "sin_cos floor";
/// kinc-generated code.
pub const GENERATED: &str = "kinc generated";
/// kinc's numeric evaluator (`kinc::eval`).
pub const EVAL: &str = "kinc eval";
/// `k` 0.32 (FK via `update_transforms`, Jacobian via `k::jacobian`).
pub const K: &str = "k 0.32";
/// `rs-opw-kinematics` 3, all solutions.
pub const OPW: &str = "rs-opw-kinematics 3";
/// `ik-geo` 0.1, all solutions.
pub const IK_GEO: &str = "ik-geo 0.1";
/// `k` 0.32's `JacobianIkSolver`, one solution from a nearby seed.
pub const K_IK: &str = "k 0.32 JacobianIkSolver";

/// The IK solvers in report order, with whether each returns all solutions. kinc's own
/// ([`GENERATED`], the generated `ik_matrix`) comes first.
pub const IK_SOLVERS: [(&str, bool); 4] = [
    (GENERATED, true),
    (OPW, true),
    (IK_GEO, true),
    (K_IK, false),
];

/// How far (rad, per joint) `k`'s IK seed is from the configuration the pose came from.
pub const K_IK_SEED_RADIUS: f64 = 0.1;

/// The target directory: `$CARGO_TARGET_DIR`, or `target/` in the workspace.
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::robots::workspace_root().join("target"))
}

/// Where criterion writes its estimates.
pub fn criterion_dir() -> PathBuf {
    std::env::var_os("CRITERION_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| target_dir().join("criterion"))
}

/// The run file the benchmark writes beside criterion's estimates.
pub fn run_file() -> PathBuf {
    criterion_dir().join("kinc-bench-run.json")
}

/// The 1-, 5- and 15-minute load averages (`/proc/loadavg`).
pub fn load_average() -> Option<[f64; 3]> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    let mut fields = text.split_whitespace().map(str::parse::<f64>);
    Some([
        fields.next()?.ok()?,
        fields.next()?.ok()?,
        fields.next()?.ok()?,
    ])
}

/// The CPU model (`/proc/cpuinfo`) and the number of logical CPUs.
pub fn cpu() -> (String, usize) {
    let text = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = text
        .lines()
        .find_map(|l| l.strip_prefix("model name"))
        .and_then(|l| l.split_once(':'))
        .map_or_else(|| "unknown".to_string(), |(_, m)| m.trim().to_string());
    let count = text.lines().filter(|l| l.starts_with("processor")).count();
    (model, count)
}

/// The output of a command, trimmed, or `None` when it cannot be run.
pub fn command_output(program: &str, args: &[&str]) -> Option<String> {
    let out = std::process::Command::new(program)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Reads the run file, when a run wrote one.
pub fn read_run_file() -> Option<Value> {
    let text = std::fs::read_to_string(run_file()).ok()?;
    serde_json::from_str(&text).ok()
}

/// CPU time of the whole machine and of this process, in clock ticks, to tell afterwards how
/// busy the other processes kept the machine during the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CpuTicks {
    /// Ticks of all CPUs together (busy and idle).
    pub total: u64,
    /// Busy ticks of all CPUs together (everything but idle and iowait).
    pub busy: u64,
    /// Ticks this process spent (user and system).
    pub own: u64,
}

impl CpuTicks {
    /// Reads `/proc/stat` and `/proc/self/stat`.
    pub fn now() -> Option<CpuTicks> {
        let stat = std::fs::read_to_string("/proc/stat").ok()?;
        let fields: Vec<u64> = stat
            .lines()
            .next()?
            .split_whitespace()
            .skip(1)
            .take(8)
            .map(str::parse)
            .collect::<Result<_, _>>()
            .ok()?;
        let total: u64 = fields.iter().sum();
        let idle = fields.get(3)? + fields.get(4)?;
        let own_stat = std::fs::read_to_string("/proc/self/stat").ok()?;
        // The fields after the parenthesised command name; utime and stime are 14 and 15.
        let after = own_stat.rsplit_once(')')?.1;
        let own_fields: Vec<&str> = after.split_whitespace().collect();
        let own =
            own_fields.get(11)?.parse::<u64>().ok()? + own_fields.get(12)?.parse::<u64>().ok()?;
        Some(CpuTicks {
            total,
            busy: total - idle,
            own,
        })
    }

    /// How many CPUs' worth of work other processes did on average between `self` and
    /// `later`, on a machine with `cpus` CPUs.
    pub fn others_load(&self, later: &CpuTicks, cpus: usize) -> f64 {
        let elapsed = later.total.saturating_sub(self.total) as f64 / cpus.max(1) as f64;
        let others =
            later.busy.saturating_sub(self.busy) as f64 - later.own.saturating_sub(self.own) as f64;
        if elapsed > 0.0 {
            (others / elapsed).max(0.0)
        } else {
            0.0
        }
    }
}
