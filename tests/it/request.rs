//! IK as callers ask for it at run time ([`IkRequest`]): tool and base frames against FK
//! composition, limits tighter than the robot's, seeds at singularities, free-joint policies
//! and intervals, batches, paths through singularities, and velocity IK against finite differences.

use kinc_runtime::ik::{FreeJoint, IkRequest, PathEvent, PathOptions, Solutions};
use kinc_runtime::{InverseKinematics, Kinematics};
use kinc_tests::rng;
use kinc_tests::robots::{iiwa7::Iiwa7, puma560::Puma560, ur5e::Ur5e};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::RngExt;

fn random_isometry(rng: &mut impl rand::Rng) -> Isometry3<f64> {
    let axis = Vector3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    );
    Isometry3::from_parts(
        Translation3::new(
            rng.random_range(-0.2..0.2),
            rng.random_range(-0.2..0.2),
            rng.random_range(-0.2..0.2),
        ),
        UnitQuaternion::from_scaled_axis(axis),
    )
}

fn random_q<const N: usize, K: Kinematics<N>>(rng: &mut impl rand::Rng) -> [f64; N] {
    core::array::from_fn(|i| {
        let (lo, hi) = (K::LOWER[i].max(-3.0), K::UPPER[i].min(3.0));
        rng.random_range(lo..hi)
    })
}

/// The largest difference between two poses' matrices.
fn pose_difference(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).abs().max()
}

fn max_difference<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn tool_and_base_frames_compose_with_fk() {
    let mut rng = rng(41);
    for _ in 0..200 {
        let (tool, base) = (random_isometry(&mut rng), random_isometry(&mut rng));
        let q = random_q::<6, Ur5e>(&mut rng);
        let pose = base * Ur5e::fk(&q) * tool;
        let request = IkRequest::new().tool(tool).base(base).seed(q);
        let solutions = request.solve::<Ur5e, 16>(&pose);
        assert!(!solutions.is_empty(), "{q:?}");
        for s in solutions.as_slice() {
            let reached = base * Ur5e::fk(s) * tool;
            assert!(pose_difference(&reached, &pose) < 1e-9, "{s:?}");
        }
        // The seed is the source configuration: it comes first.
        assert!(max_difference(&solutions.as_slice()[0], &q) < 1e-7, "{q:?}");
    }
}

#[test]
fn request_limits_are_applied_on_top_of_the_robots() {
    let mut rng = rng(42);
    for _ in 0..200 {
        let q = random_q::<6, Ur5e>(&mut rng);
        let pose = Ur5e::fk(&q);
        let all = Ur5e::ik(&pose);
        let request =
            IkRequest::new()
                .limit(1, q[1] - 0.1, q[1] + 0.1)
                .limit(2, q[2] - 0.1, q[2] + 0.1);
        let limited = request.solve::<Ur5e, 16>(&pose);
        assert!(limited.len() <= all.len());
        assert!(
            limited
                .as_slice()
                .iter()
                .any(|s| max_difference(s, &q) < 1e-7 || wrapped_equal(s, &q)),
            "{q:?}: the source configuration is within the limits but was not returned"
        );
        for s in limited.as_slice() {
            assert!((s[1] - q[1]).abs() <= 0.1 + 1e-12 && (s[2] - q[2]).abs() <= 0.1 + 1e-12);
            assert!(pose_difference(&Ur5e::fk(s), &pose) < 1e-9);
        }
    }
    // Limits that exclude everything, and inverted limits, give nothing.
    let pose = Ur5e::fk(&[0.1, -1.0, 1.0, 0.2, 0.3, 0.4]);
    assert!(
        IkRequest::new()
            .limit(2, 3.0, 3.1)
            .solve::<Ur5e, 16>(&pose)
            .is_empty()
    );
    assert!(
        IkRequest::new()
            .limit(0, 1.0, -1.0)
            .solve::<Ur5e, 16>(&pose)
            .is_empty()
    );
}

fn wrapped_equal<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) < 1e-7
    })
}

#[test]
fn a_seed_at_a_wrist_singularity_is_returned_itself() {
    // q5 = 0 aligns joints 4 and 6: only q4 + q6 is determined. A seed that is itself a
    // solution must come back, not the representative with q6 = 0.
    for q in [
        [0.3, -1.2, 1.4, 0.3, 0.0, 0.5],
        [-2.0, -0.7, -1.9, -1.1, 0.0, 2.5],
        // Here the representative q2 + q3 + q4 = 0 puts the elbow out of reach: another
        // representative of the continuum must be found first.
        [1.0, -2.0, 0.5, 2.9, 0.0, -2.9],
    ] {
        let pose = Ur5e::fk(&q);
        let solutions = IkRequest::new().seed(q).solve::<Ur5e, 16>(&pose);
        let first = solutions.as_slice()[0];
        assert!(max_difference(&first, &q) < 1e-8, "{q:?} gave {first:?}");
        assert!(solutions.is_singular(0));
        assert!(pose_difference(&Ur5e::fk(&first), &pose) < 1e-10);
    }
    // PUMA: a spherical wrist at q5 = 0.
    let q = [0.3, 0.2, -0.4, 0.7, 0.0, -0.5];
    let pose = Puma560::fk(&q);
    let first = IkRequest::new()
        .seed(q)
        .solve::<Puma560, 16>(&pose)
        .as_slice()[0];
    assert!(max_difference(&first, &q) < 1e-8, "{first:?}");
}

#[test]
fn a_singular_representative_is_moved_within_the_request_limits() {
    // q4 + q6 = 0.8 at q5 = 0; allow only q6 in [0.5, 0.6]: the representative must split
    // the sum so that q6 is inside.
    let q = [0.3, -1.2, 1.4, 0.3, 0.0, 0.5];
    let pose = Ur5e::fk(&q);
    let solutions = IkRequest::new().limit(5, 0.5, 0.6).solve::<Ur5e, 16>(&pose);
    assert!(!solutions.is_empty());
    for s in solutions.as_slice() {
        assert!((0.5..=0.6).contains(&s[5]), "{s:?}");
        assert!(pose_difference(&Ur5e::fk(s), &pose) < 1e-10);
    }
}

#[test]
fn free_joint_nearest_and_sweep() {
    let mut rng = rng(43);
    let free = Iiwa7::FREE_JOINT.expect("iiwa7 has a free joint");
    for _ in 0..20 {
        let q = random_q::<7, Iiwa7>(&mut rng);
        let pose = Iiwa7::fk(&q);
        // Nearest, with the source as the seed: the source itself.
        let nearest = IkRequest::new()
            .seed(q)
            .free(FreeJoint::Nearest)
            .solve::<Iiwa7, 16>(&pose);
        assert!(max_difference(&nearest.as_slice()[0], &q) < 1e-7, "{q:?}");
        // Nearest, with a seed away from the source: a solution at least as near as the source.
        let mut seed = q;
        seed[free] += 0.3;
        let near = IkRequest::new()
            .seed(seed)
            .free(FreeJoint::Nearest)
            .solve::<Iiwa7, 16>(&pose);
        let best = near.as_slice()[0];
        assert!(pose_difference(&Iiwa7::fk(&best), &pose) < 1e-9);
        let d = |a: &[f64; 7]| {
            a.iter()
                .zip(&seed)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
        };
        assert!(
            d(&best) <= d(&q) + 1e-9,
            "{best:?} is further from the seed than {q:?}"
        );
    }
    // A sweep: solutions across the free joint's range, each a solution.
    let q = [0.4, 0.6, -0.3, -1.2, 0.5, 0.8, 0.1];
    let pose = Iiwa7::fk(&q);
    let swept = IkRequest::new()
        .free(FreeJoint::Sweep(0.1))
        .solve::<Iiwa7, 1024>(&pose);
    assert!(!swept.truncated());
    let values: Vec<f64> = swept.as_slice().iter().map(|s| s[free]).collect();
    let spread = values.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - values.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(spread > 1.0, "the sweep covers {spread} rad");
    for s in swept.as_slice() {
        assert!(pose_difference(&Iiwa7::fk(s), &pose) < 1e-9, "{s:?}");
    }
    // A bad step gives nothing rather than looping.
    assert!(
        IkRequest::new()
            .free(FreeJoint::Sweep(0.0))
            .solve::<Iiwa7, 16>(&pose)
            .is_empty()
    );
    assert!(
        IkRequest::new()
            .free(FreeJoint::Sweep(f64::NAN))
            .solve::<Iiwa7, 16>(&pose)
            .is_empty()
    );
}

/// Whether `pose` at free value `value` is at the edge of what the arm can do: some joint of
/// some solution within 1e-6 of a limit, or the reach of the other six joints ending there (a
/// solution flagged singular, or two solutions about to meet in a double root: within 1e-3,
/// about the square root of the 1e-9 the end is found to).
fn at_an_edge(pose: &Isometry3<f64>, value: f64) -> bool {
    let solutions = IkRequest::new()
        .free(FreeJoint::Value(value))
        .solve::<Iiwa7, 16>(pose);
    let at_limit = |s: &[f64; 7]| {
        (0..7).any(|j| s[j] - Iiwa7::LOWER[j] < 1e-6 || Iiwa7::UPPER[j] - s[j] < 1e-6)
    };
    let all = solutions.as_slice();
    solutions
        .iter()
        .any(|(s, singular)| singular || at_limit(s))
        || all
            .iter()
            .enumerate()
            .any(|(i, a)| all[i + 1..].iter().any(|b| max_difference(a, b) < 1e-3))
}

#[test]
fn free_joint_intervals_hold_the_source_and_end_at_limits_or_the_reach() {
    let mut rng = rng(47);
    let free = Iiwa7::FREE_JOINT.expect("iiwa7 has a free joint");
    let solvable = |pose: &Isometry3<f64>, value: f64| {
        !IkRequest::new()
            .free(FreeJoint::Value(value))
            .solve::<Iiwa7, 16>(pose)
            .is_empty()
    };
    let mut inner_ends = 0;
    for _ in 0..20 {
        let q = random_q::<7, Iiwa7>(&mut rng);
        let pose = Iiwa7::fk(&q);
        let mut intervals = [(0.0, 0.0); 16];
        let count = IkRequest::new().free_intervals::<Iiwa7>(&pose, &mut intervals);
        let intervals = &intervals[..count];
        // The source's value of the free joint is in an interval.
        assert!(
            intervals
                .iter()
                .any(|&(lo, hi)| lo - 1e-9 <= q[free] && q[free] <= hi + 1e-9),
            "{q:?}: {intervals:?}"
        );
        for &(lo, hi) in intervals {
            assert!(lo <= hi);
            for (end, outward) in [(lo, -1.0), (hi, 1.0)] {
                if end <= Iiwa7::LOWER[free] || end >= Iiwa7::UPPER[free] {
                    continue; // the joint's own limit
                }
                inner_ends += 1;
                // Solvable at the end, not just outside, and tight: a joint at its limit or the
                // reach's end.
                assert!(solvable(&pose, end), "{q:?} at {end}");
                assert!(!solvable(&pose, end + outward * 1e-6), "{q:?} past {end}");
                assert!(at_an_edge(&pose, end), "{q:?} at {end}");
            }
        }
    }
    assert!(
        inner_ends > 5,
        "only {inner_ends} interval ends inside the range"
    );
    // No free joint, no intervals; an unreachable pose, none.
    let mut intervals = [(0.0, 0.0); 4];
    let far = Isometry3::translation(5.0, 0.0, 0.0);
    assert_eq!(
        IkRequest::new().free_intervals::<Iiwa7>(&far, &mut intervals),
        0
    );
    let ur = Ur5e::fk(&[0.1, -1.0, 1.0, 0.2, 0.3, 0.4]);
    let mut ur_intervals = [(0.0, 0.0); 4];
    assert_eq!(
        IkRequest::new().free_intervals::<Ur5e>(&ur, &mut ur_intervals),
        0
    );
}

#[test]
fn batch_ik_equals_single_calls() {
    let mut rng = rng(44);
    let poses: Vec<Isometry3<f64>> = (0..100)
        .map(|_| Ur5e::fk(&random_q::<6, Ur5e>(&mut rng)))
        .collect();
    let mut out = vec![Solutions::<6, 8>::new(); poses.len()];
    Ur5e::ik_batch(&poses, 0.0, &mut out);
    for (pose, batch) in poses.iter().zip(&out) {
        assert_eq!(batch, &Ur5e::ik(pose));
    }
}

#[test]
fn a_path_through_a_wrist_singularity_reports_it_and_keeps_its_branch() {
    // The wrist passes q5 = 0 half-way; the joints move smoothly, so following the nearest
    // solution must stay on the source path.
    let start = [0.3, -1.2, 1.4, 0.3, 0.2, 0.5];
    let end = [0.5, -1.0, 1.2, 0.6, -0.2, 0.9];
    let steps = 101;
    let path: Vec<[f64; 6]> = (0..steps)
        .map(|k| {
            let t = k as f64 / (steps - 1) as f64;
            core::array::from_fn(|i| start[i] + t * (end[i] - start[i]))
        })
        .collect();
    let poses: Vec<Isometry3<f64>> = path.iter().map(Ur5e::fk).collect();
    let mut joints = vec![[0.0; 6]; steps];
    let mut events = Vec::new();
    let solved = IkRequest::new().seed(start).follow::<Ur5e, 16>(
        &poses,
        &PathOptions::default(),
        &mut joints,
        |e| events.push(e),
    );
    assert_eq!(solved, steps);
    let singular: Vec<_> = events
        .iter()
        .filter_map(|e| match e {
            PathEvent::Singular { index, sigma_min } => Some((*index, *sigma_min)),
            _ => None,
        })
        .collect();
    assert_eq!(singular.len(), 1, "{events:?}");
    assert_eq!(singular[0].0, 50, "{events:?}");
    assert!(singular[0].1 < 1e-6, "{events:?}");
    assert!(
        !events
            .iter()
            .any(|e| matches!(e, PathEvent::BranchChange { .. })),
        "{events:?}"
    );
    for (k, (q, source)) in joints.iter().zip(&path).enumerate() {
        assert!(pose_difference(&Ur5e::fk(q), &poses[k]) < 1e-10);
        // At the singular pose the split of q4 + q6 is the seed's (the previous pose's),
        // which differs from the source by a tiny step; elsewhere the source itself.
        assert!(max_difference(q, source) < 2e-2, "{k}: {q:?} vs {source:?}");
    }
}

#[test]
fn a_path_reports_limits_and_unreachable_poses() {
    let start = [0.3, -1.2, 1.4, 0.3, 0.5, 0.5];
    let poses: Vec<Isometry3<f64>> = (0..11)
        .map(|k| {
            let mut q = start;
            q[0] += 0.05 * k as f64;
            Ur5e::fk(&q)
        })
        .chain([Isometry3::translation(10.0, 0.0, 0.0)])
        .collect();
    let mut joints = vec![[0.0; 6]; poses.len()];
    let mut events = Vec::new();
    IkRequest::new()
        .seed(start)
        .limit(0, -1.0, 0.6)
        .follow::<Ur5e, 16>(&poses, &PathOptions::default(), &mut joints, |e| {
            events.push(e)
        });
    assert!(
        events.contains(&PathEvent::Unreachable { index: 11 }),
        "{events:?}"
    );
    assert!(
        events
            .iter()
            .any(|e| matches!(e, PathEvent::Unreachable { index } if *index > 6 && *index < 11)),
        "q0 > 0.6 is outside the request's limits: {events:?}"
    );
}

#[test]
fn velocity_ik_matches_finite_differences() {
    let mut rng = rng(45);
    let h = 1e-6;
    for _ in 0..50 {
        let q = random_q::<6, Ur5e>(&mut rng);
        let twist: [f64; 6] = core::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let Some(qdot) = Ur5e::velocity_ik(&q, &twist, 0.0, None) else {
            continue; // a singular configuration
        };
        // The tip twist of q + h q̇ and q - h q̇, by central differences.
        let plus: [f64; 6] = core::array::from_fn(|i| q[i] + h * qdot[i]);
        let minus: [f64; 6] = core::array::from_fn(|i| q[i] - h * qdot[i]);
        let (a, b) = (Ur5e::fk(&plus), Ur5e::fk(&minus));
        let v = (a.translation.vector - b.translation.vector) / (2.0 * h);
        let w = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
        for i in 0..3 {
            assert!((v[i] - twist[i]).abs() < 1e-5, "{v:?} vs {twist:?}");
            assert!((w[i] - twist[3 + i]).abs() < 1e-5, "{w:?} vs {twist:?}");
        }
    }
}

#[test]
fn velocity_ik_of_a_redundant_arm_keeps_the_task_with_a_null_space_motion() {
    let mut rng = rng(46);
    for _ in 0..50 {
        let q = random_q::<7, Iiwa7>(&mut rng);
        let twist: [f64; 6] = core::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let z: [f64; 7] = core::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let (Some(plain), Some(with_null)) = (
            Iiwa7::velocity_ik(&q, &twist, 0.0, None),
            Iiwa7::velocity_ik(&q, &twist, 0.0, Some(&z)),
        ) else {
            continue;
        };
        let j = Iiwa7::jacobian(&q);
        for qdot in [plain, with_null] {
            let v = j * nalgebra::SVector::<f64, 7>::from(qdot);
            for i in 0..6 {
                assert!((v[i] - twist[i]).abs() < 1e-8, "{v:?} vs {twist:?}");
            }
        }
        // The pseudo-inverse is the least-norm solution: adding null motion never shortens it.
        let norm = |x: &[f64; 7]| x.iter().map(|v| v * v).sum::<f64>();
        assert!(norm(&plain) <= norm(&with_null) + 1e-12);
    }
    // Damping keeps a singular configuration finite.
    let singular = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let twist = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert!(Iiwa7::velocity_ik(&singular, &twist, 0.0, None).is_none());
    let damping = 1e-2;
    let damped = Iiwa7::velocity_ik(&singular, &twist, damping, None).expect("damped");
    // q̇ = Jᵀ(JJᵀ + λ²I)⁻¹v, written out here with nalgebra's general inverse.
    let j = nalgebra::DMatrix::from_fn(6, 7, |r, c| Iiwa7::jacobian(&singular)[(r, c)]);
    let inner = &j * j.transpose() + nalgebra::DMatrix::identity(6, 6) * (damping * damping);
    let expected = j.transpose()
        * inner.try_inverse().expect("damped is regular")
        * nalgebra::DVector::from_column_slice(&twist);
    assert!(
        (0..7).all(|i| (damped[i] - expected[i]).abs() < 1e-9 * expected.amax().max(1.0)),
        "{damped:?} against {expected:?}"
    );
}
