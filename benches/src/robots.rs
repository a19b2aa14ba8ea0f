//! The benchmarked robots: where their files are and their chains, loaded with kinc.
//!
//! ```
//! let chain = kinc_bench::robots::chain("planar_3r.yaml");
//! assert_eq!(chain.dof(), 3);
//! ```

use kinc::chain::Chain;
use kinc::model::Model;
use std::path::{Path, PathBuf};

/// The workspace root (the folder holding `robots/` and `docs/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The path of a shipped robot file, e.g. `robot_path("ur5e.yaml")`.
pub fn robot_path(file: &str) -> PathBuf {
    workspace_root().join("robots").join(file)
}

/// The model of a shipped robot file.
///
/// # Panics
///
/// When the file does not load: the benchmarks only use shipped, tested robots, so that is a
/// broken checkout.
pub fn model(file: &str) -> Model {
    let loaded = kinc::front::load(robot_path(file));
    match loaded.model {
        Some(model) if !loaded.has_errors() => model,
        _ => panic!("{file} does not load:\n{}", loaded.render(false)),
    }
}

/// The default chain of a shipped robot file, the one `kinc-build` names after the robot.
///
/// # Panics
///
/// As [`model`], and when the file has no default chain.
pub fn chain(file: &str) -> Chain {
    model(file)
        .main_chain()
        .unwrap_or_else(|e| panic!("{file}: no default chain: {e}"))
}

/// The robots of the FK, Jacobian and batch-FK groups: `(label, file)`.
pub const FK_ROBOTS: [(&str, &str); 3] = [
    ("ur5e", "ur5e.yaml"),
    ("panda", "panda.yaml"),
    ("planar_3r", "planar_3r.yaml"),
];

/// The robots of the IK group: `(label, file, class)`. The class decides which IK target
/// applies (see docs/BENCHMARKS.md).
pub const IK_ROBOTS: [(&str, &str, IkClass); 5] = [
    ("irb2400", "irb2400.yaml", IkClass::SphericalWrist),
    ("kr6r900_2", "kr6r900_2.yaml", IkClass::SphericalWrist),
    ("irb6640", "irb6640.yaml", IkClass::SphericalWrist),
    ("ur5", "ur5.yaml", IkClass::UrClass),
    ("xarm6", "xarm6.yaml", IkClass::OffsetWrist),
];

/// Which IK target a robot falls under.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkClass {
    /// A 6R arm with a spherical wrist (OPW arms).
    SphericalWrist,
    /// A UR-class arm: three parallel axes, no spherical wrist.
    UrClass,
    /// A 6R arm whose last two axes meet away from the fourth (no closed form: a 1-D search).
    OffsetWrist,
}

impl IkClass {
    /// How the class is named in the report.
    pub fn describe(self) -> &'static str {
        match self {
            IkClass::SphericalWrist => "6R spherical wrist",
            IkClass::UrClass => "UR-class (3 parallel axes)",
            IkClass::OffsetWrist => "offset-wrist 6R (1-D search)",
        }
    }

    /// The median time target of the class's all-solution IK, in nanoseconds (issue 10 for
    /// the offset wrist).
    pub fn latency_target_ns(self) -> f64 {
        match self {
            IkClass::SphericalWrist | IkClass::UrClass => 1_500.0,
            IkClass::OffsetWrist => 20_000.0,
        }
    }

    /// How many times faster than the fastest all-solution peer the class is to be.
    pub fn speedup_target(self) -> f64 {
        match self {
            IkClass::SphericalWrist | IkClass::UrClass => 2.0,
            IkClass::OffsetWrist => 1.0,
        }
    }
}

/// The IK class kinc gave the generated type of an IK robot's label.
pub fn kinc_ik_class(label: &str) -> &'static str {
    use crate::generated::{Irb2400, Irb6640, Kr6r9002, Ur5, Xarm6};
    match label {
        "irb2400" => Irb2400::IK_CLASS,
        "kr6r900_2" => Kr6r9002::IK_CLASS,
        "irb6640" => Irb6640::IK_CLASS,
        "ur5" => Ur5::IK_CLASS,
        "xarm6" => Xarm6::IK_CLASS,
        _ => "unknown",
    }
}
