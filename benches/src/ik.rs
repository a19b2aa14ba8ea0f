//! How IK results are judged: every solution a solver returns for a pose is put through the
//! generated FK and compared with the pose.
//!
//! The poses are the generated FK of the benchmark configurations, so every pose is
//! reachable and the configuration it came from is a known solution; an all-solution solver
//! should return it ("recovered", up to 2π per joint).
//!
//! ```
//! use kinc_bench::{generated::Irb2400, ik, opw_peer::{self, Opw}};
//! use kinc_runtime::Kinematics;
//! let opw = Opw::irb2400();
//! let configs = [[0.1, 0.2, -0.3, 0.4, 0.5, 0.6]];
//! let stats = ik::accuracy(&configs, Irb2400::fk_matrix, |_, pose| {
//!     opw.ik_native(&opw_peer::pose_from_matrix(pose))
//! });
//! assert!(stats.recovered == 1 && stats.max_position_error < 1e-9);
//! ```

use crate::{Matrix4, position_error, rotation_error};
use serde_json::{Value, json};

/// How close (rad or m, per joint) a solution must be to the source configuration to count
/// as recovering it. Loose enough for a numeric solver that stops at a 1e-6 pose tolerance,
/// tight enough that another branch never counts.
pub const RECOVERED_TOLERANCE: f64 = 1e-4;

/// What a solver returned over a set of reachable poses.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct IkAccuracy {
    /// Poses tried.
    pub poses: usize,
    /// Solutions returned, over all poses.
    pub solutions: usize,
    /// Poses with no solution.
    pub failures: usize,
    /// Poses whose source configuration is among the solutions (up to 2π per joint, within
    /// [`RECOVERED_TOLERANCE`]).
    pub recovered: usize,
    /// Largest tip position error of any solution (m).
    pub max_position_error: f64,
    /// Largest tip orientation error of any solution (rad).
    pub max_rotation_error: f64,
}

impl IkAccuracy {
    /// Solutions per pose, on average.
    pub fn mean_solutions(&self) -> f64 {
        self.solutions as f64 / self.poses.max(1) as f64
    }

    /// The figures as JSON, for the run file.
    pub fn to_json(&self) -> Value {
        json!({
            "poses": self.poses,
            "solutions": self.solutions,
            "failures": self.failures,
            "recovered": self.recovered,
            "max_position_error": self.max_position_error,
            "max_rotation_error": self.max_rotation_error,
        })
    }

    /// The figures from [`IkAccuracy::to_json`]'s output.
    pub fn from_json(value: &Value) -> Option<IkAccuracy> {
        let count = |key: &str| value.get(key)?.as_u64().map(|n| n as usize);
        let real = |key: &str| value.get(key)?.as_f64();
        Some(IkAccuracy {
            poses: count("poses")?,
            solutions: count("solutions")?,
            failures: count("failures")?,
            recovered: count("recovered")?,
            max_position_error: real("max_position_error")?,
            max_rotation_error: real("max_rotation_error")?,
        })
    }
}

/// Whether two configurations are equal up to whole turns, to `tolerance` per joint.
pub fn same_configuration(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    use std::f64::consts::TAU;
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| {
            let d = (x - y).rem_euclid(TAU);
            d.min(TAU - d) <= tolerance
        })
}

/// Runs `solve(index, pose)` on the FK pose of every configuration and judges the solutions
/// with `fk` (the generated FK).
pub fn accuracy<const N: usize, S: AsRef<[f64]>>(
    configs: &[[f64; N]],
    fk: impl Fn(&[f64; N]) -> Matrix4,
    mut solve: impl FnMut(usize, &Matrix4) -> Vec<S>,
) -> IkAccuracy {
    let mut stats = IkAccuracy {
        poses: configs.len(),
        ..IkAccuracy::default()
    };
    for (index, q) in configs.iter().enumerate() {
        let target = fk(q);
        let solutions = solve(index, &target);
        stats.solutions += solutions.len();
        stats.failures += usize::from(solutions.is_empty());
        let mut recovered = false;
        for solution in &solutions {
            let solution = solution.as_ref();
            let Ok(array) = <[f64; N]>::try_from(solution) else {
                stats.max_position_error = f64::INFINITY;
                continue;
            };
            let reached = fk(&array);
            stats.max_position_error =
                worst(stats.max_position_error, position_error(&reached, &target));
            stats.max_rotation_error =
                worst(stats.max_rotation_error, rotation_error(&reached, &target));
            recovered |= same_configuration(solution, q, RECOVERED_TOLERANCE);
        }
        stats.recovered += usize::from(recovered);
    }
    stats
}

/// The larger error, with NaN (a solution that is not a number) counted as infinite.
fn worst(so_far: f64, error: f64) -> f64 {
    if error.is_nan() {
        f64::INFINITY
    } else {
        so_far.max(error)
    }
}
