//! Recognition of the search classes: 6R chains with no closed form that a complete
//! one-dimensional search solves (the runtime's `__private::search`), and their constant
//! tables.

use super::geometry::{Line, ZeroPose};
use super::{Analysis, Class, joint_label, labels};
use crate::chain::{Chain, MotionKind};
use crate::tolerance;
use kinc_runtime::__private::Candidates;
use kinc_runtime::__private::search::{OffsetWrist, Search};
use kinc_runtime::ik::Task;
use kinc_runtime::poe::Poe6;
use nalgebra::Vector3;

/// An offset-wrist 6R: axes 5 and 6 meet, and either axes 1 and 2 (the fourth joint is
/// searched) or axes 2 and 3 (the first is) meet; tried forward, then reversed (axes 1 and 2
/// meeting at the base).
pub(super) fn offset_wrist(chain: &Chain, zero: &ZeroPose) -> Option<Analysis> {
    if zero.len() != 6 || zero.lines.iter().any(|l| l.kind != MotionKind::Rotate) {
        return None;
    }
    let tolerance = tolerance::INTERSECTING * zero.reach();
    for reversed in [false, true] {
        let oriented = if reversed {
            zero.reversed()
        } else {
            zero.clone()
        };
        let Some((wrist, wrist_gap)) = oriented.intersect(&[4, 5], tolerance) else {
            continue;
        };
        for (search, pair) in [(Search::Fourth, [0, 1]), (Search::First, [1, 2])] {
            let Some((shoulder, shoulder_gap)) = oriented.intersect(&pair, tolerance) else {
                continue;
            };
            let mut ideal = oriented.clone();
            ideal.make_intersect(&[4, 5], wrist);
            ideal.make_intersect(&pair, shoulder);
            let variable = |j: usize| if reversed { 5 - j } else { j };
            let to_base = |p: Vector3<f64>| if reversed { zero.tip.apply(&p) } else { p };
            let meet = |set: [usize; 2], point: Vector3<f64>, gap: f64| {
                let point = to_base(point);
                format!(
                    "joints {} meet at [{:.4}, {:.4}, {:.4}], within {gap:.1e} m",
                    labels(chain, &set.map(variable)),
                    point.x,
                    point.y,
                    point.z
                )
            };
            let searched = match search {
                Search::Fourth => 3,
                Search::First => 0,
            };
            let relations = vec![
                meet([4, 5], wrist, wrist_gap),
                meet(pair, shoulder, shoulder_gap),
                format!(
                    "no closed form: joint {} is found by a complete one-dimensional search, the other five in closed form for each of its values",
                    joint_label(chain, variable(searched))
                ),
            ];
            let table = OffsetWrist {
                poe: poe(&ideal),
                wrist: wrist.into(),
                shoulder: shoulder.into(),
                search,
                invert_target: reversed,
                outputs: std::array::from_fn(|j| (variable(j), ideal.lines[j].sign)),
            };
            return Some(Analysis {
                class: Some(Class::OffsetWrist { reversed }),
                task: Task::POSE,
                relations,
                deviation: wrist_gap.max(shoulder_gap),
                free: None,
                plan: None,
                search: Some(table),
                reason: None,
            });
        }
    }
    None
}

/// The product-of-exponentials form of a six-line zero pose: each axis through its line's
/// point, offsets between consecutive points.
fn poe(zero: &ZeroPose) -> Poe6 {
    let lines: &[Line] = &zero.lines;
    let point = |i: usize| {
        if i == 0 {
            Vector3::zeros()
        } else if i <= 6 {
            lines[i - 1].point
        } else {
            zero.tip.translation
        }
    };
    let r = &zero.tip.rotation;
    Poe6 {
        h: std::array::from_fn(|i| lines[i].direction.into()),
        p: std::array::from_fn(|i| (point(i + 1) - point(i)).into()),
        tip_rotation: std::array::from_fn(|row| std::array::from_fn(|col| r[(row, col)])),
    }
}

/// The search's candidates for the 4×4 tip pose `target`, as candidates of a chain of `N`
/// variables (a search chain has 6): for the interpreter and the executor alike.
pub(super) fn candidates<const N: usize, const CAP: usize>(
    table: &OffsetWrist,
    target: &[[f64; 4]; 4],
) -> Candidates<N, CAP> {
    let mut found = Candidates::<6, CAP>::new();
    kinc_runtime::__private::search::offset_wrist(table, target, &mut found);
    let array =
        |v: &[f64; 6]| -> [f64; N] { std::array::from_fn(|i| v.get(i).copied().unwrap_or(0.0)) };
    let mut raw = Candidates::<N, CAP>::new();
    for (q, sin, cos, singular) in found.iter() {
        raw.push(array(q), array(sin), array(cos), singular);
    }
    raw
}
