//! `kinc diff OLD NEW [--chain BASE:TIP] [--samples N] [--format json]`: what changed between
//! two robot files, kinematically — joints added and removed, each joint's origin, axis, type
//! and limits, the IK class of the chain, and how far the tip moves over sampled
//! configurations (the questions a reviewer of a calibration update or a new vendor file asks).

use crate::Failure;
use crate::output::{self, FormatArg, Name, Num, nums, text, text_nums};
use kinc::chain::Chain;
use kinc::compile::CompiledChain;
use kinc::geom::Frame;
use kinc::ir::Joint;
use kinc::model::Model;
use kinc::sample::{SplitMix64, random_configuration};
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// Arguments of `kinc diff`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The robot file before (URDF, xacro or kinc YAML).
    old: PathBuf,
    /// The robot file after.
    new: PathBuf,
    /// The chain to compare, as BASE:TIP in both files [default: each file's main chain].
    #[arg(long, value_name = "BASE:TIP")]
    chain: Option<String>,
    /// Configurations (within the old file's limits) at which the tip poses are compared.
    #[arg(long, default_value_t = 1000)]
    samples: usize,
    #[command(flatten)]
    format: FormatArg,
}

/// Differences below these are not reported (m, rad, and the limits' units).
const SAME: f64 = 1e-12;

/// The most configurations `--samples` takes.
const MAX_SAMPLES: usize = 1_000_000;

/// What changed between two robot files.
#[derive(Debug, Serialize)]
struct DiffReport {
    chain: ChainDiff,
    /// Joints whose origin, axis, type or limits differ.
    changed: Vec<JointChange>,
    joints_added: Vec<Name>,
    joints_removed: Vec<Name>,
}

/// One joint present in both files, as it changed.
#[derive(Debug, Serialize)]
struct JointChange {
    /// The angle between the old and new axis (rad), when it changed.
    #[serde(skip_serializing_if = "Option::is_none")]
    axis_angle: Option<f64>,
    joint: Name,
    /// Old and new type, when it changed.
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<[&'static str; 2]>,
    /// Old and new `[lower, upper]` (null: none), when they changed.
    #[serde(skip_serializing_if = "Option::is_none")]
    limits: Option<[[Num; 2]; 2]>,
    /// How far the origin's rotation turned (rad), when it changed.
    #[serde(skip_serializing_if = "Option::is_none")]
    origin_rotation: Option<f64>,
    /// How far the origin moved (m), when it moved.
    #[serde(skip_serializing_if = "Option::is_none")]
    origin_translation: Option<f64>,
}

/// The compared chain in both files.
#[derive(Debug, Serialize)]
struct ChainDiff {
    ik_class_new: String,
    ik_class_old: String,
    label_new: Name,
    label_old: Name,
    /// The tip poses compared, when both chains have the same joints in the same order.
    tip: Option<TipDiff>,
}

/// The largest tip-pose difference over the sampled configurations.
#[derive(Debug, Serialize)]
struct TipDiff {
    /// Where the position differs most.
    at: Vec<Num>,
    position: f64,
    rotation: f64,
    samples: usize,
}

/// Compares the two files and prints what changed.
pub fn run(a: &Args) -> Result<(), Failure> {
    if a.samples == 0 || a.samples > MAX_SAMPLES {
        return Err(Failure::Usage(format!(
            "--samples takes 1 to {MAX_SAMPLES} configurations, got {}",
            a.samples
        )));
    }
    let old = crate::load_model(&a.old)?;
    let new = crate::load_model(&a.new)?;
    let old_chain = crate::args::chain(&old, a.chain.as_deref())?;
    let new_chain = crate::args::chain(&new, a.chain.as_deref())?;
    let joints =
        |m: &Model| -> Vec<String> { m.robot().joints.iter().map(|j| j.name.clone()).collect() };
    let (old_names, new_names) = (joints(&old), joints(&new));
    let report = DiffReport {
        chain: chain_diff(&old_chain, &new_chain, a.samples),
        changed: old
            .robot()
            .joints
            .iter()
            .filter_map(|j| {
                let other = new.robot().joints.iter().find(|n| n.name == j.name)?;
                joint_change(j, other)
            })
            .collect(),
        joints_added: new_names
            .iter()
            .filter(|n| !old_names.contains(n))
            .cloned()
            .map(Name)
            .collect(),
        joints_removed: old_names
            .iter()
            .filter(|n| !new_names.contains(n))
            .cloned()
            .map(Name)
            .collect(),
    };
    output::print(&report, a.format.format)
}

/// How joint `a` became `b`, or `None` when nothing changed.
fn joint_change(a: &Joint, b: &Joint) -> Option<JointChange> {
    let (moved, turned) = distance(&a.origin, &b.origin);
    let axis = a.axis.angle(&b.axis);
    let limits = |j: &Joint| {
        [
            Num(j.limits.lower.unwrap_or(f64::NEG_INFINITY)),
            Num(j.limits.upper.unwrap_or(f64::INFINITY)),
        ]
    };
    let same_limit = |x: Option<f64>, y: Option<f64>| match (x, y) {
        (Some(x), Some(y)) => (x - y).abs() <= SAME,
        (None, None) => true,
        _ => false,
    };
    let limits_changed =
        !same_limit(a.limits.lower, b.limits.lower) || !same_limit(a.limits.upper, b.limits.upper);
    let change = JointChange {
        axis_angle: (axis > SAME).then_some(axis),
        joint: Name(a.name.clone()),
        kind: (a.kind != b.kind).then_some([a.kind.as_str(), b.kind.as_str()]),
        limits: limits_changed.then(|| [limits(a), limits(b)]),
        origin_rotation: (turned > SAME).then_some(turned),
        origin_translation: (moved > SAME).then_some(moved),
    };
    let changed = change.axis_angle.is_some()
        || change.kind.is_some()
        || change.limits.is_some()
        || change.origin_rotation.is_some()
        || change.origin_translation.is_some();
    changed.then_some(change)
}

/// How far apart two frames are: the distance between their origins (m) and the angle of the
/// rotation between them (rad).
fn distance(a: &Frame, b: &Frame) -> (f64, f64) {
    let e = kinc_runtime::ik::pose_error(&b.to_matrix(), &a.to_matrix());
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (norm(&e[..3]), norm(&e[3..]))
}

/// The chains' IK classes and, when their joints match, the largest tip-pose difference.
fn chain_diff(old: &Chain, new: &Chain, samples: usize) -> ChainDiff {
    let names = |c: &Chain| -> Vec<String> { c.variables.iter().map(|v| v.name.clone()).collect() };
    let tip = (names(old) == names(new)).then(|| {
        let mut rng = SplitMix64::new(0x6b69_6e63);
        let mut worst = TipDiff {
            at: Vec::new(),
            position: 0.0,
            rotation: 0.0,
            samples,
        };
        for _ in 0..samples {
            let q = random_configuration(old, &mut rng);
            let (position, rotation) = distance(&kinc::eval::fk(old, &q), &kinc::eval::fk(new, &q));
            if position >= worst.position {
                worst.position = position;
                worst.at = nums(q.iter().copied());
            }
            worst.rotation = worst.rotation.max(rotation);
        }
        worst
    });
    let class = |c: &Chain| CompiledChain::new(c.clone()).analysis.class_id();
    ChainDiff {
        ik_class_new: class(new),
        ik_class_old: class(old),
        label_new: Name(new.label()),
        label_old: Name(old.label()),
        tip,
    }
}

impl fmt::Display for DiffReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let c = &self.chain;
        if c.label_old == c.label_new {
            writeln!(f, "chain   {}", c.label_old)?;
        } else {
            writeln!(f, "chain   {} -> {}", c.label_old, c.label_new)?;
        }
        if c.ik_class_old == c.ik_class_new {
            writeln!(f, "ik      {} (unchanged)", c.ik_class_old)?;
        } else {
            writeln!(f, "ik      {} -> {}", c.ik_class_old, c.ik_class_new)?;
        }
        match &c.tip {
            Some(tip) => writeln!(
                f,
                "tip     moves up to {:.3e} m and {:.3e} rad over {} configurations (most at {})",
                tip.position,
                tip.rotation,
                tip.samples,
                text_nums(&tip.at)
            )?,
            None => writeln!(f, "tip     not compared: the chains' joints differ")?,
        }
        for name in &self.joints_added {
            writeln!(f, "added   {name}")?;
        }
        for name in &self.joints_removed {
            writeln!(f, "removed {name}")?;
        }
        for change in &self.changed {
            let mut parts = Vec::new();
            if let Some(m) = change.origin_translation {
                parts.push(format!("origin moved {m:.3e} m"));
            }
            if let Some(r) = change.origin_rotation {
                parts.push(format!("origin turned {r:.3e} rad"));
            }
            if let Some(r) = change.axis_angle {
                parts.push(format!("axis turned {r:.3e} rad"));
            }
            if let Some([a, b]) = change.kind {
                parts.push(format!("type {a} -> {b}"));
            }
            if let Some([a, b]) = &change.limits {
                let shown = |l: &[Num; 2]| format!("[{}, {}]", text(l[0].0), text(l[1].0));
                parts.push(format!("limits {} -> {}", shown(a), shown(b)));
            }
            writeln!(f, "changed {}: {}", change.joint, parts.join(", "))?;
        }
        if self.joints_added.is_empty() && self.joints_removed.is_empty() && self.changed.is_empty()
        {
            writeln!(f, "joints  the same")?;
        }
        Ok(())
    }
}
