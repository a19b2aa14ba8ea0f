//! Property tests of the IK subproblems: every returned root satisfies its equation, flagged
//! singular or not, and the angle that generated a solvable instance is among the roots unless
//! the instance is degenerate (a whole family of angles solves it: then the flag is set and the
//! representative returned is exact). The degenerate and tangent cases have their own tests.

use kinc_runtime::__private::subproblem::{line_sphere, rotate, sp1, sp2, sp3, sp4, wrap};
use kinc_runtime::nalgebra::Vector3;
use proptest::prelude::*;

fn vector() -> impl Strategy<Value = Vector3<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn axis() -> impl Strategy<Value = Vector3<f64>> {
    vector()
        .prop_filter("non-zero axis", |v| v.norm() > 0.1)
        .prop_map(|v| v.normalize())
}

fn angle() -> impl Strategy<Value = f64> {
    -std::f64::consts::PI..std::f64::consts::PI
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn sp1_recovers_the_rotation(p in vector(), k in axis(), theta in angle()) {
        // Away from the axis, the angle is unique.
        prop_assume!((p - k * k.dot(&p)).norm() > 1e-3);
        let root = sp1(&p, &rotate(&k, theta, &p), &k).single();
        prop_assert!(wrap(root.value - theta).abs() < 1e-9);
        prop_assert!((root.sin - theta.sin()).abs() < 1e-9 && (root.cos - theta.cos()).abs() < 1e-9);
    }

    #[test]
    fn sp2_roots_satisfy_and_contain_the_source(p1 in vector(), k1 in axis(), k2 in axis(), a in angle(), b in angle()) {
        prop_assume!(k1.cross(&k2).norm() > 1e-2 && (p1 - k1 * k1.dot(&p1)).norm() > 1e-3);
        let image = rotate(&k1, a, &p1);
        let p2 = rotate(&k2, -b, &image);
        prop_assume!((p2 - k2 * k2.dot(&p2)).norm() > 1e-3);
        let pairs = sp2(&p1, &p2, &k1, &k2);
        prop_assert!(!pairs.is_empty());
        let mut found = false;
        for [ra, rb] in pairs.as_slice() {
            let residual = (rotate(&k1, ra.value, &p1) - rotate(&k2, rb.value, &p2)).norm();
            prop_assert!(residual < 1e-6, "residual {} (singular {})", residual, pairs.singular);
            found |= wrap(ra.value - a).abs() < 1e-5 && wrap(rb.value - b).abs() < 1e-5;
        }
        // Both points are off their axes and the axes are not parallel, so the pairs are
        // isolated: the source is among them, even at a (flagged) double root.
        prop_assert!(found, "source ({}, {}) not among {:?}", a, b, pairs.as_slice());
    }

    #[test]
    fn sp3_roots_satisfy_and_contain_the_source(p1 in vector(), p2 in vector(), k in axis(), theta in angle()) {
        prop_assume!((p1 - k * k.dot(&p1)).norm() > 1e-3);
        let d = (rotate(&k, theta, &p1) - p2).norm();
        let roots = sp3(&p1, &p2, &k, d);
        prop_assert!(!roots.is_empty());
        for r in roots.as_slice() {
            prop_assert!(((rotate(&k, r.value, &p1) - p2).norm() - d).abs() < 1e-6);
        }
        // The equation is A cos θ + B sin θ = C; with A = B = 0 (p2 on the axis) every angle
        // solves it and a representative is returned, flagged.
        let degenerate = roots.singular && (p2 - k * k.dot(&p2)).norm() < 1e-6;
        prop_assert!(degenerate || roots.as_slice().iter().any(|r| wrap(r.value - theta).abs() < 1e-4));
    }

    #[test]
    fn sp4_roots_satisfy_and_contain_the_source(h in vector(), p in vector(), k in axis(), theta in angle()) {
        let d = h.dot(&rotate(&k, theta, &p));
        let roots = sp4(&h, &p, &k, d);
        prop_assert!(!roots.is_empty());
        for r in roots.as_slice() {
            prop_assert!((h.dot(&rotate(&k, r.value, &p)) - d).abs() < 1e-6);
            prop_assert!(r.value.is_finite() && r.sin.is_finite() && r.cos.is_finite());
        }
        // hᵀR(k, θ)p is constant in θ when h or the part of p off the axis is parallel to k:
        // then every angle solves it and a representative is returned, flagged.
        let p_off = p - k * k.dot(&p);
        let constant = h.cross(&k).norm() * p_off.norm() < 1e-9 * (1.0 + h.norm() * p.norm());
        prop_assert!(constant || roots.as_slice().iter().any(|r| wrap(r.value - theta).abs() < 1e-4),
            "source {} not among {:?}", theta, roots.as_slice());
    }

    #[test]
    fn line_sphere_roots_lie_on_the_sphere(a in vector(), h in axis(), t in -2.0..2.0f64) {
        let d = (a + h * t).norm();
        let roots = line_sphere(&a, &h, d);
        // A line meets a sphere in isolated points: the source is always among them.
        prop_assert!(roots.as_slice().iter().any(|r| (r.value - t).abs() < 1e-6));
        for r in roots.as_slice() {
            prop_assert!(((a + h * r.value).norm() - d).abs() < 1e-9);
        }
    }

    #[test]
    fn subproblems_never_return_nan(p1 in vector(), p2 in vector(), k in vector(), d in -5.0..5.0f64) {
        for roots in [sp1(&p1, &p2, &k), sp3(&p1, &p2, &k, d), sp4(&p1, &p2, &k, d), line_sphere(&p1, &k, d)] {
            for r in roots.as_slice() {
                prop_assert!(r.value.is_finite() && r.sin.is_finite() && r.cos.is_finite());
            }
        }
        for [a, b] in sp2(&p1, &p2, &k, &p2).as_slice() {
            prop_assert!(a.value.is_finite() && b.value.is_finite());
        }
    }
}

/// Degenerate and tangent instances: the flag is set and every returned value is exact.
#[test]
fn singular_instances_are_flagged_and_exact() {
    let z = Vector3::z();
    // SP1 with the point on the axis: every angle works; 0 is returned, flagged.
    let on_axis = sp1(&(z * 0.7), &(z * 0.7), &z);
    assert!(on_axis.singular);
    assert_eq!(on_axis.single().value, 0.0);
    // SP4 tangent: cos θ = 1 has the one root θ = 0.
    let tangent = sp4(&Vector3::x(), &Vector3::x(), &z, 1.0);
    assert!(tangent.singular && tangent.len() == 1, "{tangent:?}");
    assert!(tangent.first().abs() < 1e-15);
    // SP4 with a constant left side equal to d: every angle works, flagged.
    let constant = sp4(&z, &(z * 2.0), &z, 2.0);
    assert!(constant.singular && constant.len() == 1);
    assert!((z.dot(&rotate(&z, constant.first(), &(z * 2.0))) - 2.0).abs() < 1e-15);
    // SP3 tangent: the circle of radius 1 about z touches the sphere of radius 1 about (2, 0, 0).
    let touching = sp3(&Vector3::x(), &(Vector3::x() * 2.0), &z, 1.0);
    assert!(touching.singular && touching.len() == 1, "{touching:?}");
    assert!(touching.first().abs() < 1e-12);
    // SP2 at a double root: about x and y, the circles of p1 = (0.6, 0, 0.8) and
    // p2 = (0, 0.8, 0.6) touch at their one common point (0.6, 0.8, 0).
    let (k1, k2) = (Vector3::x(), Vector3::y());
    let (p1, p2) = (Vector3::new(0.6, 0.0, 0.8), Vector3::new(0.0, 0.8, 0.6));
    let pairs = sp2(&p1, &p2, &k1, &k2);
    assert!(pairs.singular && pairs.len() == 1, "{pairs:?}");
    let [a, b] = pairs.as_slice()[0];
    let image = Vector3::new(0.6, 0.8, 0.0);
    assert!((rotate(&k1, a.value, &p1) - image).norm() < 1e-12);
    assert!((rotate(&k2, b.value, &p2) - image).norm() < 1e-12);
    // A line touching a sphere: x = 1 meets the unit sphere only at t = 0.
    let grazing = line_sphere(&Vector3::x(), &Vector3::y(), 1.0);
    assert!(grazing.singular && grazing.len() == 1);
    assert!(grazing.first().abs() < 1e-15);
}
