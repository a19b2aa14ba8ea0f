//! Shared helpers for kinc's integration tests: where the robots and reference files are, and
//! seeded random joint configurations.

use kinc::chain::Chain;
use rand::{Rng, RngExt, SeedableRng};
use std::path::{Path, PathBuf};

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every robot file shipped in `robots/` (recursively), sorted.
pub fn robot_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    collect(&workspace_root().join("robots"), &mut files);
    files.sort();
    files
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, out);
        } else if matches!(
            path.extension().and_then(|e| e.to_str()),
            Some("yaml" | "urdf")
        ) {
            out.push(path);
        }
    }
}

/// The shared reference folder (`../shared/reference` next to the checkout), when it exists.
/// Tests that need it skip themselves when it does not.
pub fn reference_dir() -> Option<PathBuf> {
    let dir = workspace_root().join("../shared/reference");
    dir.is_dir().then_some(dir)
}

/// A seeded random generator, so failures reproduce.
pub fn rng(seed: u64) -> rand::rngs::StdRng {
    rand::rngs::StdRng::seed_from_u64(seed)
}

/// A random configuration of `chain` within its limits (±π for unbounded angles).
pub fn random_configuration(chain: &Chain, rng: &mut impl Rng) -> Vec<f64> {
    chain
        .variables
        .iter()
        .map(|v| {
            let (lo, hi) = v.sample_range();
            if hi > lo {
                rng.random_range(lo..hi)
            } else {
                lo
            }
        })
        .collect()
}
