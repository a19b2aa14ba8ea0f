//! Recognition of the search classes: 6R chains with no closed form that a complete
//! one-dimensional search solves (the runtime's `__private::search`), and their constant
//! tables.

use super::geometry::{Line, ZeroPose};
use super::{Analysis, Class, joint_label, labels, solved_view};
use crate::chain::{Chain, MotionKind};
use crate::tolerance;
use kinc_runtime::__private::Candidates;
use kinc_runtime::__private::search::{GivenJoint, OffsetWrist, Search};
use kinc_runtime::ik::Task;
use kinc_runtime::poe::Poe6;
use nalgebra::Vector3;

/// An offset-wrist 6R: axes 5 and 6 meet, and either axes 1 and 2 (the fourth joint is
/// searched) or axes 2 and 3 (the first is) meet; tried forward, then reversed (axes 1 and 2
/// meeting at the base). A 7-DOF chain with joint `free` given is one when its six other
/// joints are, for every value of the given one: each meeting pair on one side of it.
pub(super) fn offset_wrist(
    chain: &Chain,
    zero: &ZeroPose,
    free: Option<usize>,
) -> Option<Analysis> {
    let expected = if free.is_some() { 7 } else { 6 };
    if zero.len() != expected || zero.lines.iter().any(|l| l.kind != MotionKind::Rotate) {
        return None;
    }
    let tolerance = tolerance::INTERSECTING * zero.reach();
    let n = zero.len();
    for reversed in [false, true] {
        let oriented = if reversed {
            zero.reversed()
        } else {
            zero.clone()
        };
        let free_line = free.map(|f| if reversed { n - 1 - f } else { f });
        // The six solved lines with the given joint at zero, and at another value.
        let solved = solved_view(&oriented, free_line, 0.0);
        let turned = solved_view(&oriented, free_line, 1.1);
        // Whether a pair of solved joints lies on one side of the given joint.
        let one_side = |pair: [usize; 2]| free_line.is_none_or(|f| pair[1] < f || pair[0] >= f);
        let meet = |pair: [usize; 2]| {
            if !one_side(pair) {
                return None;
            }
            let found = solved.intersect(&pair, tolerance);
            found.filter(|_| turned.intersect(&pair, tolerance).is_some())
        };
        let Some((wrist, wrist_gap)) = meet([4, 5]) else {
            continue;
        };
        for (search, pair) in [(Search::Fourth, [0, 1]), (Search::First, [1, 2])] {
            let Some((shoulder, shoulder_gap)) = meet(pair) else {
                continue;
            };
            let mut ideal = solved.clone();
            ideal.make_intersect(&[4, 5], wrist);
            ideal.make_intersect(&pair, shoulder);
            // The chain variable of solved joint `j` (of line `j`, or the one after it past
            // the given joint).
            let variable = |j: usize| {
                let line = match free_line {
                    Some(f) if j >= f => j + 1,
                    _ => j,
                };
                if reversed { n - 1 - line } else { line }
            };
            let to_base = |p: Vector3<f64>| if reversed { zero.tip.apply(&p) } else { p };
            let described = |set: [usize; 2], point: Vector3<f64>, gap: f64| {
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
            let mut relations = vec![
                described([4, 5], wrist, wrist_gap),
                described(pair, shoulder, shoulder_gap),
                format!(
                    "no closed form: joint {} is found by a complete one-dimensional search, the other five in closed form for each of its values",
                    joint_label(chain, variable(searched))
                ),
            ];
            let given = free_line.zip(free).map(|(line, variable)| {
                relations.push(format!(
                    "joint {} is given by the caller",
                    joint_label(chain, variable)
                ));
                let l = &oriented.lines[line];
                GivenJoint {
                    axis: l.direction.into(),
                    point: l.point.into(),
                    before: line,
                    output: (variable, l.sign),
                }
            });
            let table = OffsetWrist {
                poe: poe(&ideal),
                wrist: wrist.into(),
                shoulder: shoulder.into(),
                search,
                invert_target: reversed,
                outputs: std::array::from_fn(|j| (variable(j), ideal.lines[j].sign)),
                given,
            };
            return Some(Analysis {
                class: Some(Class::OffsetWrist { reversed }),
                task: Task::POSE,
                relations,
                deviation: wrist_gap.max(shoulder_gap),
                free,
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

/// The search's candidates for the 4×4 tip pose `target` (with the given joint, if the
/// chain has one, at `given`), as candidates of a chain of `N` variables: for the
/// interpreter and the executor alike.
pub(super) fn candidates<const N: usize, const CAP: usize>(
    table: &OffsetWrist,
    target: &[[f64; 4]; 4],
    given: f64,
) -> Candidates<N, CAP> {
    let mut raw = Candidates::<N, CAP>::new();
    kinc_runtime::__private::search::offset_wrist(table, target, given, &mut raw);
    raw
}
