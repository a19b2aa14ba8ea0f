//! Tests of refinement, limits and the numeric fallback on a planar 2R arm.

extern crate std;
use super::finish::finish;
use super::numeric::{numeric, seeds};
use super::refine::ExactChain;
use super::task::pose_error;
use super::{IkChain, IkRequest, Reach, Sink, Solutions, Task, Variants, nearest_variant};
use crate::ik::solutions::Candidates;
use core::f64::consts::{PI, TAU};
use nalgebra::{Isometry3, SMatrix};
use std::vec::Vec;

fn planar_2r(q: &[f64; 2]) -> [[f64; 4]; 4] {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    [
        [c12, -s12, 0.0, c1 + c12],
        [s12, c12, 0.0, s1 + s12],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn planar_2r_jacobian(q: &[f64; 2]) -> SMatrix<f64, 6, 2> {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    SMatrix::<f64, 6, 2>::from_column_slice(&[
        -s1 - s12,
        c1 + c12,
        0.0,
        0.0,
        0.0,
        1.0,
        -s12,
        c12,
        0.0,
        0.0,
        0.0,
        1.0,
    ])
}

const XY: Task = Task {
    rows: [
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        [0.0; 6],
        [0.0; 6],
        [0.0; 6],
        [0.0; 6],
    ],
    count: 2,
    length: 1.0,
};

#[test]
fn finish_refines_dedups_and_applies_limits() {
    let target = planar_2r(&[0.4, 1.1]);
    let chain = ExactChain {
        fk: planar_2r,
        jacobian: planar_2r_jacobian,
        task: &XY,
        lower: &[-TAU, -1.0],
        upper: &[TAU, 2.0],
        revolute: &[true, true],
        hold: None,
        idealized: false,
        fk_sincos: None,
    };
    let mut raw = Candidates::<2, 4>::new();
    let trig = |q: [f64; 2]| (q.map(f64::sin), q.map(f64::cos));
    for q in [[0.4 + 1e-4, 1.1 - 2e-4], [0.4 + TAU, 1.1], [3.0, 3.0]] {
        // Nearly right: refined; the same solution wrapped: merged; wrong: dropped.
        let (s, c) = trig(q);
        raw.push(q, s, c, false);
    }
    let mut out = Solutions::<2, 8>::new();
    finish(&raw, &target, &chain, &mut out);
    assert_eq!(out.len(), 1, "{:?}", out.as_slice());
    let q = out.get(0).copied().unwrap_or_default();
    assert!(XY.residual(&target, &planar_2r(&q)).0 < 1e-12);
    // q1 = 0.4 also fits as 0.4 - 2π; q2 = 1.1 only as itself within [-1, 2].
    let variants: Vec<[f64; 2]> =
        Variants::new(&q, chain.lower, chain.upper, chain.revolute).collect();
    assert_eq!(variants.len(), 2);
    let near = nearest_variant(&q, &[-6.0, 0.0], chain.lower, chain.upper, chain.revolute);
    assert!((near[0] - (q[0] - TAU)).abs() < 1e-15);
}

#[test]
fn numeric_finds_both_elbows() {
    let target = planar_2r(&[0.4, 1.1]);
    let chain = ExactChain {
        fk: planar_2r,
        jacobian: planar_2r_jacobian,
        task: &XY,
        lower: &[-3.2, -3.2],
        upper: &[3.2, 3.2],
        revolute: &[true, true],
        hold: None,
        idealized: false,
        fk_sincos: None,
    };
    let seeds: [[f64; 2]; 12] = seeds(chain.lower, chain.upper, chain.revolute);
    let mut out = Solutions::<2, 16>::new();
    numeric::<2, 16, _, _>(&target, &chain, &seeds, &mut out);
    assert!(out.iter().any(|(q, _)| (q[1] - 1.1).abs() < 1e-9));
    assert!(out.iter().any(|(q, _)| (q[1] + 1.1).abs() < 1e-9));
}

#[test]
fn pose_error_is_exact_for_large_rotations() {
    let a = planar_2r(&[0.0, 0.0]);
    let b = planar_2r(&[0.0, 2.5]);
    let e = pose_error(&b, &a);
    assert!((e[5] - 2.5).abs() < 1e-12);
}

#[test]
fn pose_error_sees_half_turns() {
    let identity = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    // Exactly π about z (the skew part is exactly zero), and about (1, 1, 0)/√2.
    let about_z = [
        [-1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let about_xy = [
        [0.0, 1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, -1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let e = pose_error(&about_z, &identity);
    assert!((e[5].abs() - core::f64::consts::PI).abs() < 1e-12, "{e:?}");
    let e = pose_error(&about_xy, &identity);
    let h = core::f64::consts::PI / 2f64.sqrt();
    assert!(
        (e[3].abs() - h).abs() < 1e-12 && (e[4].abs() - h).abs() < 1e-12,
        "{e:?}"
    );
    assert!(e[3] * e[4] > 0.0, "{e:?}");
    // Just short of a half turn the skew part still sets the sign.
    let a = core::f64::consts::PI - 1e-6;
    let (s, c) = f64::sin_cos(a);
    let near = [
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let e = pose_error(&near, &identity);
    assert!((e[5] - a).abs() < 1e-9, "{e:?}");
}

/// The planar 2R arm as a request chain, solved numerically.
struct Planar2r;

impl IkChain<2> for Planar2r {
    fn lower(&self) -> [f64; 2] {
        [-PI; 2]
    }
    fn upper(&self) -> [f64; 2] {
        [PI; 2]
    }
    fn revolute(&self) -> [bool; 2] {
        [true; 2]
    }
    fn task(&self) -> Task {
        XY
    }
    fn free_joint(&self) -> Option<usize> {
        None
    }
    fn fk_matrix(&self, q: &[f64; 2]) -> [[f64; 4]; 4] {
        planar_2r(q)
    }
    fn jacobian(&self, q: &[f64; 2]) -> SMatrix<f64, 6, 2> {
        planar_2r_jacobian(q)
    }
    fn solutions(&self, target: &[[f64; 4]; 4], _free: f64, out: &mut dyn Sink<2>) {
        let chain = ExactChain {
            fk: planar_2r,
            jacobian: planar_2r_jacobian,
            task: &XY,
            lower: &self.lower(),
            upper: &self.upper(),
            revolute: &self.revolute(),
            hold: None,
            idealized: false,
            fk_sincos: None,
        };
        let starts: [[f64; 2]; 16] = seeds(&self.lower(), &self.upper(), &self.revolute());
        let mut found = Solutions::<2, 8>::new();
        numeric::<2, 16, _, _>(target, &chain, &starts, &mut found);
        for (q, singular) in found.iter() {
            out.push(*q, singular);
        }
    }
}

#[test]
fn closest_solves_the_nearest_reachable_pose() {
    // 3 m out along 0.5 rad, a metre beyond the reach of two 1 m links: the nearest pose the
    // arm reaches is 2 m out, stretched.
    let (s, c) = 0.5f64.sin_cos();
    let pose = Isometry3::translation(3.0 * c, 3.0 * s, 0.0);
    let mut out = Solutions::<2, 8>::new();
    let plain = IkRequest::new();
    assert_eq!(plain.solve_on(&Planar2r, &pose, &mut out), Reach::Exact);
    assert!(out.is_empty());
    let closest = plain.closest();
    assert_eq!(closest.solve_on(&Planar2r, &pose, &mut out), Reach::Nearest);
    assert!(!out.is_empty());
    for (q, _) in out.iter() {
        // The stretched arm is a double root: least squares meets it to about 1e-6.
        assert!((q[0] - 0.5).abs() < 1e-5 && q[1].abs() < 1e-5, "{q:?}");
        let reached = planar_2r(q);
        assert!((reached[0][3] - 2.0 * c).abs() < 1e-9 && (reached[1][3] - 2.0 * s).abs() < 1e-9);
    }
    // A pose that is not one has no nearest pose either.
    let mut broken = pose;
    broken.translation.x = f64::NAN;
    assert_eq!(closest.solve_on(&Planar2r, &broken, &mut out), Reach::Exact);
    assert!(out.is_empty());
    // A pose within reach is solved as asked, both elbows.
    let reachable = Isometry3::translation(1.0, 1.0, 0.0);
    assert_eq!(
        closest.solve_on(&Planar2r, &reachable, &mut out),
        Reach::Exact
    );
    assert_eq!(out.len(), 2);
}
