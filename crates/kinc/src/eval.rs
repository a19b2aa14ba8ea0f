//! The numeric evaluator: kinematics computed straight from a chain, the slow obvious way.
//!
//! This is the oracle that generated code and IK plans are tested against. It multiplies
//! 4×4-equivalent transforms segment by segment and builds the Jacobian column by column from
//! joint axes, with nothing precomputed.
//!
//! **Jacobian convention.** [`jacobian`] returns the 6×n geometric Jacobian with the linear
//! velocity rows (0–2) over the angular velocity rows (3–5), both expressed in the chain's base
//! frame, with the tip origin as the reference point: `[v; ω] = J · q̇`.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let pose = kinc::eval::fk(&chain, &[0.0, std::f64::consts::FRAC_PI_2]);
//! assert!((pose.translation.x - 1.0).abs() < 1e-15 && (pose.translation.y - 1.0).abs() < 1e-15);
//! ```

use crate::chain::{Chain, MotionKind};
use crate::geom::Frame;
use crate::model::Model;
use nalgebra::{DMatrix, Vector3};
use std::collections::HashMap;

/// The pose of the chain's tip in its base frame at variables `q`.
///
/// `q` must hold one value per chain variable.
pub fn fk(chain: &Chain, q: &[f64]) -> Frame {
    link_frames(chain, q)
        .last()
        .copied()
        .unwrap_or_else(Frame::identity)
}

/// The pose of every segment end (each link or frame along the chain, tip last) in the base
/// frame.
pub fn link_frames(chain: &Chain, q: &[f64]) -> Vec<Frame> {
    let mut pose = Frame::identity();
    chain
        .segments
        .iter()
        .map(|segment| {
            pose = pose.then(&segment.fixed_before);
            if let Some(motion) = &segment.motion {
                pose = pose.then(&motion.transform(q));
            }
            pose = pose.then(&segment.fixed_after);
            pose
        })
        .collect()
}

/// The 6×n geometric Jacobian (linear rows over angular rows, base frame, reference point at
/// the tip origin). A mimic joint adds its multiplier times its own column to its leader's.
pub fn jacobian(chain: &Chain, q: &[f64]) -> DMatrix<f64> {
    let mut columns = DMatrix::zeros(6, chain.dof());
    let tip = fk(chain, q).translation;
    let mut pose = Frame::identity();
    for segment in &chain.segments {
        pose = pose.then(&segment.fixed_before);
        if let Some(motion) = &segment.motion {
            let axis: Vector3<f64> = pose.rotation * motion.axis;
            let (linear, angular) = match motion.kind {
                MotionKind::Rotate => (axis.cross(&(tip - pose.translation)), axis),
                MotionKind::Translate => (axis, Vector3::zeros()),
            };
            for r in 0..3 {
                columns[(r, motion.variable)] += motion.scale * linear[r];
                columns[(r + 3, motion.variable)] += motion.scale * angular[r];
            }
            pose = pose.then(&motion.transform(q));
        }
        pose = pose.then(&segment.fixed_after);
    }
    columns
}

/// The Jacobian by central finite differences of [`fk`] with step `h`: the linear rows from
/// the tip position, the angular rows from the skew part of `Ṙ·Rᵀ`. Used to check
/// [`jacobian`] and generated Jacobians.
pub fn jacobian_by_differences(chain: &Chain, q: &[f64], h: f64) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(6, chain.dof());
    let rotation_t = fk(chain, q).rotation.transpose();
    let mut qp = q.to_vec();
    for c in 0..chain.dof() {
        qp[c] = q[c] + h;
        let plus = fk(chain, &qp);
        qp[c] = q[c] - h;
        let minus = fk(chain, &qp);
        qp[c] = q[c];
        let dp = (plus.translation - minus.translation) / (2.0 * h);
        let w_hat = (plus.rotation - minus.rotation) / (2.0 * h) * rotation_t;
        let w = Vector3::new(
            w_hat[(2, 1)] - w_hat[(1, 2)],
            w_hat[(0, 2)] - w_hat[(2, 0)],
            w_hat[(1, 0)] - w_hat[(0, 1)],
        ) / 2.0;
        for r in 0..3 {
            j[(r, c)] = dp[r];
            j[(r + 3, c)] = w[r];
        }
    }
    j
}

/// The transform from frame `from` to frame `to` for a whole-robot configuration given by
/// joint name (missing joints are at 0; mimic joints follow their leaders).
pub fn transform(
    model: &Model,
    from: &str,
    to: &str,
    positions: &HashMap<String, f64>,
) -> Result<Frame, crate::chain::ChainError> {
    if from == to {
        return Ok(Frame::identity());
    }
    let chain = model.chain(from, to)?;
    let q: Vec<f64> = chain
        .variables
        .iter()
        .map(|v| positions.get(&v.name).copied().unwrap_or(0.0))
        .collect();
    Ok(fk(&chain, &q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::front::load_str;

    const ARM: &str = r#"
name: spatial
links: [base, l1, l2, l3, tip]
joints:
  - {name: j1, type: revolute, parent: base, child: l1, axis: [0, 0, 1], limits: {lower: -3, upper: 3}}
  - {name: j2, type: revolute, parent: l1, child: l2, origin: {xyz: [0, 0, 0.3], rpy: [1.5707963267948966, 0, 0]}, axis: [0, 0, 1], limits: {lower: -3, upper: 3}}
  - {name: j3, type: prismatic, parent: l2, child: l3, origin: {xyz: [0.4, 0, 0]}, axis: [1, 0, 0], limits: {lower: 0, upper: 1}}
  - {name: j4, type: revolute, parent: l3, child: tip, origin: {xyz: [0.1, 0.2, 0], rpy: [0.3, 0.2, 0.1]}, axis: [0, 0.6, 0.8], limits: {lower: -3, upper: 3}, mimic: {joint: j2, multiplier: 0.5, offset: 0.1}}
"#;

    #[test]
    fn jacobian_matches_finite_differences_including_mimic_and_reverse_chains() {
        let model = load_str("arm.yaml", ARM).model.expect("valid");
        for (base, tip) in [
            ("base", "tip"),
            ("tip", "base"),
            ("l2", "base"),
            ("l1", "tip"),
        ] {
            let chain = model.chain(base, tip).expect("chain");
            let q: Vec<f64> = (0..chain.dof()).map(|i| 0.3 + 0.2 * i as f64).collect();
            let analytic = jacobian(&chain, &q);
            let numeric = jacobian_by_differences(&chain, &q, 1e-6);
            assert!(
                (&analytic - &numeric).abs().max() < 1e-8,
                "{base}:{tip}\n{analytic}\n{numeric}"
            );
        }
    }

    #[test]
    fn reverse_chain_is_the_inverse() {
        let model = load_str("arm.yaml", ARM).model.expect("valid");
        let forward = model.chain("base", "tip").expect("chain");
        let backward = model.chain("tip", "base").expect("chain");
        let by_name = |chain: &Chain| -> Vec<f64> {
            let value = |name: &str| match name {
                "j1" => 0.4,
                "j2" => -0.9,
                _ => 0.25,
            };
            chain.variables.iter().map(|v| value(&v.name)).collect()
        };
        let a = fk(&forward, &by_name(&forward));
        let b = fk(&backward, &by_name(&backward));
        assert!(a.then(&b).max_difference(&Frame::identity()) < 1e-14);
    }
}
