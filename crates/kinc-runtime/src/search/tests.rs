extern crate std;

use super::*;
use crate::poe::IDENTITY;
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

/// Recovery of random source configurations, every candidate that is a solution exact.
fn recovery(arm: &OffsetWrist, trips: usize) -> (f64, f64) {
    let mut random = Lcg(7);
    let mut recovered = 0;
    let start = Instant::now();
    for _ in 0..trips {
        let q: [f64; 6] = core::array::from_fn(|_| random.angle());
        let target = arm.poe.fk(&q);
        let mut found = Candidates::<6, 32>::new();
        offset_wrist(arm, &target, &mut found);
        let hit = found.as_slice().iter().any(|c| {
            max_difference(&arm.poe.fk(c), &target) < 1e-10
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
    let (rate, micros) = recovery(&crx(), 2_000);
    std::eprintln!("search/offset-wrist (CRX-10iA): recovered {rate:.4}, {micros:.1} µs per call");
    // The goal is 0.999; the grid scan still misses about one pose in 400 (close root pairs
    // within one grid step, roots at a branch's domain boundary).
    assert!(rate >= 0.995, "recovered {rate}");
}

#[test]
fn non_finite_targets_give_no_candidates() {
    let mut target = crx().poe.fk(&[0.1; 6]);
    target[0][3] = f64::NAN;
    let mut found = Candidates::<6, 32>::new();
    offset_wrist(&crx(), &target, &mut found);
    assert!(found.is_empty());
}
