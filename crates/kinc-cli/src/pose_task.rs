//! Which pose components an IK task uses, and what a target pose asks for outside them.
//!
//! An IK task constrains some unit rows over the pose error `[Δp; Δω]` (`kinc::ik::Analysis`
//! has them): all six for a 6-DOF arm, `x, y` (and the rotation about `z`) for a planar
//! chain. `kinc ik` and `kinc info` say which; `kinc ik` warns when a planar chain is given a
//! pose off its plane or turned off its normal, which its solutions cannot follow.

use kinc::chain::Chain;
use kinc::geom::Frame;
use nalgebra::Vector3;

/// A pose component outside a planar task larger than this (m or rad) is worth a warning:
/// solutions are accepted at errors far below it.
const OUTSIDE: f64 = 1e-9;

/// The pose components a task uses and ignores, for text and JSON.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Components {
    /// The components ignored (`z`, `the orientation`, `rotation about x, y`); empty for the
    /// full pose.
    pub ignored: Vec<String>,
    /// The components used (`x`, `y`, `rotation about z`).
    pub used: Vec<String>,
}

impl Components {
    /// The components of a task given by its rows.
    pub fn of(rows: &[[f64; 6]]) -> Components {
        let (position, rotation) = split(rows);
        let used = position
            .iter()
            .map(axis_name)
            .chain(
                rotation
                    .iter()
                    .map(|d| format!("rotation about {}", axis_name(d))),
            )
            .collect();
        let mut ignored = Vec::new();
        match position[..] {
            [] => ignored.push("the position".to_string()),
            [a] => ignored.push(format!("position across {}", axis_name(&a))),
            [a, b] => ignored.push(axis_name(&a.cross(&b))),
            _ => {}
        }
        match rotation[..] {
            [] => ignored.push("the orientation".to_string()),
            [a] => ignored.push(format!("rotation about {}", across(&a))),
            [a, b] => ignored.push(format!("rotation about {}", axis_name(&a.cross(&b)))),
            _ => {}
        }
        Components { ignored, used }
    }

    /// `x, y, rotation about z (z and rotation about x, y not used)`, or `the full pose`.
    pub fn summary(&self) -> String {
        if self.ignored.is_empty() {
            return "the full pose (position and orientation)".to_string();
        }
        format!(
            "{} ({} not used)",
            self.used.join(", "),
            self.ignored.join(" and ")
        )
    }
}

/// The axes across a direction: `x, y` across `z`, or `axes across [a, b, c]`.
fn across(d: &Vector3<f64>) -> String {
    let name = axis_name(d);
    match name.trim_start_matches('-') {
        "x" => "y, z".into(),
        "y" => "x, z".into(),
        "z" => "x, y".into(),
        _ => format!("axes across {name}"),
    }
}

/// Warnings for a target pose that a planar task (two position rows) cannot follow: a
/// position off the chain's plane, a rotation that turns the plane's normal. Other tasks get
/// none.
pub fn outside(rows: &[[f64; 6]], chain: &Chain, target: &Frame) -> Vec<String> {
    let (position, _) = split(rows);
    let [e1, e2] = position[..] else {
        return Vec::new();
    };
    let normal = e1.cross(&e2).normalize();
    let name = axis_name(&normal);
    let zero = kinc::eval::fk(chain, &crate::args::zero_configuration(chain));
    let mut warnings = Vec::new();
    let height = normal.dot(&zero.translation);
    let off = normal.dot(&target.translation) - height;
    if off.abs() > OUTSIDE {
        warnings.push(format!(
            "the pose is {} m off the chain's plane ({name} = {} there); the task uses {} only, so the solutions stay in the plane",
            crate::output::text(off),
            crate::output::text(height),
            Components::of(rows).used.join(", ")
        ));
    }
    // Every orientation a planar chain reaches is its zero-pose orientation turned about the
    // normal: the target's turn from it must keep the normal where it is.
    let turned = target.rotation * zero.rotation.transpose() * normal;
    // As an atan2, accurate near zero (an arccosine of a dot product rounds a tilt of zero
    // up to about 1e-8 rad, above the threshold).
    let tilt = turned.cross(&normal).norm().atan2(turned.dot(&normal));
    if tilt > OUTSIDE {
        warnings.push(format!(
            "the pose's rotation tilts the plane's normal {name} by {} rad; a planar chain only turns about {name}, so the solutions ignore the tilt",
            crate::output::text(tilt)
        ));
    }
    warnings
}

/// The position and rotation directions of a task's rows.
fn split(rows: &[[f64; 6]]) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let mut position = Vec::new();
    let mut rotation = Vec::new();
    for row in rows {
        let p = Vector3::new(row[0], row[1], row[2]);
        let w = Vector3::new(row[3], row[4], row[5]);
        if p.norm() > w.norm() {
            position.push(p);
        } else {
            rotation.push(w);
        }
    }
    (position, rotation)
}

/// `x`, `-z`, or the direction as a list when it is not a base axis.
fn axis_name(d: &Vector3<f64>) -> String {
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        if (d[i].abs() - 1.0).abs() < OUTSIDE {
            return if d[i] < 0.0 {
                format!("-{name}")
            } else {
                name.to_string()
            };
        }
    }
    crate::output::text_list(d.iter().copied())
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: [f64; 6] = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    const Y: [f64; 6] = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    const Z: [f64; 6] = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    const WZ: [f64; 6] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];

    #[test]
    fn components_of_the_common_tasks() {
        let planar = Components::of(&[X, Y]);
        assert_eq!(planar.used, ["x", "y"]);
        assert_eq!(planar.ignored, ["z", "the orientation"]);
        let planar_3r = Components::of(&[X, Y, WZ]);
        assert_eq!(
            planar_3r.summary(),
            "x, y, rotation about z (z and rotation about x, y not used)"
        );
        assert_eq!(Components::of(&[X, Y, Z]).ignored, ["the orientation"]);
        let pose = [
            X,
            Y,
            Z,
            [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            WZ,
        ];
        assert_eq!(
            Components::of(&pose).summary(),
            "the full pose (position and orientation)"
        );
    }
}
