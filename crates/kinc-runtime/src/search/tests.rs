extern crate std;

use super::*;
use crate::poe::IDENTITY;
use core::f64::consts::TAU;
use std::time::Instant;

/// The FANUC CRX-10iA's geometry (its URDF): z, y, y, x, y, x axes; axes 4 and 5 meet, and
/// the wrist pair meets 0.15 m to the side.
fn crx() -> OffsetWrist {
    let (x, y, z) = ([-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    OffsetWrist {
        poe: Poe6 {
            h: [z, y, [0.0, -1.0, 0.0], x, [0.0, -1.0, 0.0], x],
            p: [
                [0.0, 0.0, 0.245],
                [0.0; 3],
                [0.0, 0.0, 0.54],
                [0.0; 3],
                [0.54, 0.0, 0.0],
                [0.0, -0.15, 0.0],
                [0.16, 0.0, 0.0],
            ],
            tip_rotation: IDENTITY,
        },
        wrist: [0.54, -0.15, 0.785],
        shoulder: [0.0, 0.0, 0.245],
        search: Search::Fourth,
        invert_target: false,
        outputs: [(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0), (4, 1.0), (5, 1.0)],
        given: None,
    }
}

/// The UFactory xArm 6 as kinc solves it (reversed: the search fixes its last joint), from
/// `robots/xarm6.yaml`.
fn xarm6() -> OffsetWrist {
    let (y, z) = ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0]);
    OffsetWrist {
        poe: Poe6 {
            h: [z, y, z, y, y, [0.0, 0.0, -1.0]],
            p: [
                [0.0, 0.0, -0.097],
                [-0.076, 0.0, 0.0],
                [0.0; 3],
                [-0.0775, 0.0, -0.3425],
                [-0.0535, 0.0, 0.2845],
                [0.0; 3],
                [0.0, 0.0, 0.267],
            ],
            tip_rotation: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        },
        wrist: [-0.207, 0.0, -0.155],
        shoulder: [-0.076, 0.0, -0.097],
        search: Search::First,
        invert_target: false,
        outputs: [(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0), (4, 1.0), (5, 1.0)],
        given: None,
    }
}

struct Lcg(u64);

impl Lcg {
    fn angle(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * core::f64::consts::TAU
    }
}

fn max_difference(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    (0..3)
        .flat_map(|r| (0..4).map(move |c| (r, c)))
        .map(|(r, c)| (a[r][c] - b[r][c]).abs())
        .fold(0.0, f64::max)
}

/// Recovery of random source configurations (angles uniform over a turn, then changed by
/// `sample`) among the candidates, before the caller's polish.
fn recovery(arm: &OffsetWrist, trips: usize, sample: impl Fn(&mut [f64; 6])) -> (f64, f64) {
    let mut random = Lcg(7);
    let mut recovered = 0;
    let start = Instant::now();
    for _ in 0..trips {
        let mut q: [f64; 6] = core::array::from_fn(|_| random.angle());
        sample(&mut q);
        let target = arm.poe.fk(&q);
        let mut found = Candidates::<6, 32>::new();
        offset_wrist(arm, &target, 0.0, &mut found);
        // A root at a branch's end is ill-conditioned (the branch varies like a square root
        // there): its candidate can be 1e-9 off, and the caller's polish on the exact model
        // makes it exact.
        let hit = found.as_slice().iter().any(|c| {
            max_difference(&arm.poe.fk(c), &target) < 1e-8
                && c.iter()
                    .zip(&q)
                    .all(|(a, b)| crate::subproblem::wrap(a - b).abs() < 1e-6)
        });
        recovered += usize::from(hit);
    }
    let micros = start.elapsed().as_secs_f64() * 1e6 / trips as f64;
    (recovered as f64 / trips as f64, micros)
}

#[test]
fn the_crx_geometry_recovers_random_configurations() {
    let (rate, micros) = recovery(&crx(), 2_000, |_| {});
    std::eprintln!("search/offset-wrist (CRX-10iA): recovered {rate:.4}, {micros:.1} µs per call");
    assert!(rate >= 0.999, "recovered {rate}");
}

/// Near the stretched elbow (the xArm 6's joint 3 between -2.85 and -2.6 rad, within 0.2 rad
/// of straight) the branches end within a grid step of their roots, and root pairs sit
/// between the last grid point and a branch's end: the scan looks past the end for them.
#[test]
fn the_xarm_geometry_recovers_configurations_near_the_stretched_elbow() {
    // The reversed chain's fourth joint is the xArm's joint 3, negated.
    let (rate, micros) = recovery(&xarm6(), 4_000, |q| q[3] = 2.6 + 0.25 * (q[3] / TAU + 0.5));
    std::eprintln!(
        "search/offset-wrist (xArm 6, elbow near straight): recovered {rate:.4}, {micros:.1} µs per call"
    );
    assert!(rate >= 0.999, "recovered {rate}");
}

#[test]
fn non_finite_targets_give_no_candidates() {
    let mut target = crx().poe.fk(&[0.1; 6]);
    target[0][3] = f64::NAN;
    let mut found = Candidates::<6, 32>::new();
    offset_wrist(&crx(), &target, 0.0, &mut found);
    assert!(found.is_empty());
}

/// With the elbow exactly at full stretch the root lies at the end of its branch's domain,
/// which the scan locates only to within `WIDTH`, where the branch still moves like the root
/// of the distance: the scan extrapolates it to the boundary (this pose's source was missed).
#[test]
fn a_root_at_the_end_of_a_branch_is_found() {
    let arm = xarm6();
    // robots/xarm6.yaml joint values, the elbow exactly stretched; the reversed chain's
    // angles are their negatives in reverse order.
    let q = [
        0.016903015106473518,
        1.776311475628884,
        -2.733184269114748,
        5.209438641256392,
        0.9037220912842308,
        0.9671282953355487,
    ];
    let source: [f64; 6] = core::array::from_fn(|j| -q[5 - j]);
    let target = arm.poe.fk(&source);
    let mut found = Candidates::<6, 32>::new();
    offset_wrist(&arm, &target, 0.0, &mut found);
    let nearest = found
        .as_slice()
        .iter()
        .map(|c| {
            c.iter()
                .zip(&source)
                .map(|(a, b)| crate::subproblem::wrap(a - b).abs())
                .fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min);
    // The caller's polish on the exact model takes the candidate home from there.
    assert!(nearest < 1e-6, "nearest candidate {nearest:e} away");
}
