//! IK at the edges: singular and unreachable poses, non-finite input, calibrated (nearly
//! ideal) robots, completeness against a multi-start numeric search, and `ik_nearest`.

use kinc::chain::Chain;
use kinc::geom::Frame;
use kinc::ik::{Analysis, Solver};
use kinc_runtime::__private::ExactChain;
use kinc_runtime::ik::{Sink, Solutions};
use kinc_tests::robots::{
    irb2400::Irb2400, panda::Panda, planar_2r::Planar2r, puma560::Puma560, ur5e::Ur5e,
};
use kinc_tests::{conditioning, random_configuration, rng, workspace_root};
use std::f64::consts::{FRAC_PI_2, TAU};

fn chain_of(file: &str) -> Chain {
    let model = kinc::front::load(workspace_root().join(file))
        .model
        .expect("valid robot");
    model.main_chain().expect("main chain")
}

fn fk_error(chain: &Chain, q: &[f64], target: &Frame) -> f64 {
    kinc::eval::fk(chain, q).max_difference(target)
}

#[test]
fn wrist_singularity_gives_flagged_representatives() {
    // θ5 = 0 aligns joints 4 and 6 of a spherical wrist (and of the UR wrist).
    for (file, q) in [
        ("robots/irb2400.yaml", [0.3, 0.2, -0.4, 0.7, 0.0, -0.5]),
        ("robots/puma560.yaml", [0.3, 0.2, -0.4, 0.7, 0.0, -0.5]),
        ("robots/ur5e.yaml", [0.3, -1.2, 1.4, 0.7, 0.0, -0.5]),
    ] {
        let chain = chain_of(file);
        let target = kinc::eval::fk(&chain, &q);
        let iso = target.to_isometry();
        let solutions: Vec<([f64; 6], bool)> = match file {
            "robots/irb2400.yaml" => Irb2400::ik(&iso).iter().map(|(q, s)| (*q, s)).collect(),
            "robots/puma560.yaml" => Puma560::ik(&iso).iter().map(|(q, s)| (*q, s)).collect(),
            _ => Ur5e::ik(&iso).iter().map(|(q, s)| (*q, s)).collect(),
        };
        assert!(!solutions.is_empty(), "{file}");
        assert!(
            solutions.iter().any(|(_, singular)| *singular),
            "{file}: no solution flagged singular"
        );
        for (s, _) in &solutions {
            assert!(s.iter().all(|x| x.is_finite()), "{file}: {s:?}");
            assert!(fk_error(&chain, s, &target) < 1e-10, "{file}: {s:?}");
        }
    }
}

/// A 6R elbow arm without shoulder offset: its wrist centre can sit on the first axis.
const ELBOW_ARM: &str = r#"
name: elbow_arm
dh:
  convention: standard
  rows:
    - {d: 0.4, alpha: pi/2, limits: {lower: -pi, upper: pi}}
    - {a: 0.5, limits: {lower: -pi, upper: pi}}
    - {alpha: pi/2, limits: {lower: -pi, upper: pi}}
    - {d: 0.5, alpha: -pi/2, limits: {lower: -pi, upper: pi}}
    - {alpha: pi/2, limits: {lower: -pi, upper: pi}}
    - {d: 0.1, limits: {lower: -pi, upper: pi}}
chain: {base: base_link, tip: flange}
"#;

#[test]
fn wrist_centre_on_the_first_axis_and_full_extension() {
    let model = kinc::front::load_str("elbow_arm.yaml", ELBOW_ARM)
        .model
        .expect("valid");
    let chain = model.main_chain().expect("chain");
    let analysis = Analysis::of(&chain);
    assert_eq!(analysis.class_id(), "spherical-wrist/parallel-elbow");
    let solver = Solver::new(&chain, &analysis);
    // Wrist centre at (0, 0, 0.7), on axis 1: θ1 is free, a representative is flagged.
    let on_axis = Frame::translation(nalgebra::Vector3::new(0.0, 0.0, 0.8));
    let solutions = solver.solve(&on_axis, None);
    assert!(!solutions.is_empty());
    assert!(
        solutions
            .iter()
            .all(|s| s.singular && fk_error(&chain, &s.q, &on_axis) < 1e-10)
    );
    // Fully stretched up: the elbow's distance equation has a double root.
    let stretched = kinc::eval::fk(&chain, &[0.4, FRAC_PI_2, FRAC_PI_2, 0.3, 0.5, 0.2]);
    let solutions = solver.solve(&stretched, None);
    assert!(!solutions.is_empty() && solutions.iter().all(|s| s.singular));
    assert!(
        solutions
            .iter()
            .all(|s| fk_error(&chain, &s.q, &stretched) < 1e-10)
    );
}

#[test]
fn unreachable_and_non_finite_poses_give_no_solutions() {
    let far = Frame::translation(nalgebra::Vector3::new(5.0, 1.0, 2.0)).to_isometry();
    assert!(Ur5e::ik(&far).is_empty());
    assert!(Irb2400::ik(&far).is_empty());
    assert!(Panda::ik(&far, 0.3).is_empty());
    assert!(Planar2r::ik(&far).is_empty());
    // Outside the limits of the free joint: nothing either.
    let reachable = Panda::fk(&[0.1, 0.2, 0.3, -1.5, 0.5, 1.5, 0.7]);
    assert!(!Panda::ik(&reachable, 0.7).is_empty());
    assert!(Panda::ik(&reachable, 5.0).is_empty());
    let mut nan = [[0.0; 4]; 4];
    nan[0][3] = f64::NAN;
    assert!(Ur5e::ik_matrix(&nan).is_empty());
    assert!(Puma560::ik_matrix(&nan).is_empty());
}

#[test]
fn ik_nearest_orders_by_distance_and_picks_the_nearest_2pi_variant() {
    let q = [0.3, -1.2, 1.4, -0.3, 1.2, 0.2];
    let pose = Ur5e::fk(&q);
    let seed = [0.3, -1.2, 1.4, -0.3, 1.2, 0.2 - TAU];
    let nearest = Ur5e::ik_nearest(&pose, &seed);
    let first = nearest.get(0).expect("a solution");
    // The wrist-3 joint (±2π) comes back as the variant next to the seed.
    assert!(
        first.iter().zip(&seed).all(|(a, b)| (a - b).abs() < 1e-9),
        "{first:?}"
    );
    let distances: Vec<f64> = nearest
        .as_slice()
        .iter()
        .map(|s| s.iter().zip(&seed).map(|(a, b)| (a - b).powi(2)).sum())
        .collect();
    assert!(distances.windows(2).all(|w| w[0] <= w[1]));
    // Every variant of a solution is a solution.
    let variants: Vec<[f64; 6]> = Ur5e::variants(first).collect();
    assert_eq!(variants.len(), 64, "each UR joint fits twice within ±2π");
    for v in variants {
        let p = Ur5e::fk_matrix(&v);
        let t = Ur5e::fk_matrix(first);
        assert!(
            p.iter()
                .flatten()
                .zip(t.iter().flatten())
                .all(|(a, b)| (a - b).abs() < 1e-12)
        );
    }
}

/// Perturbs every joint origin of a robot by rotations and offsets of `size` (rad, m), as a
/// calibration would.
fn perturbed(file: &str, size: f64, seed: u64) -> kinc::model::Model {
    let text = std::fs::read_to_string(workspace_root().join(file)).expect("read");
    let source = kinc::diag::SourceFile::new(file, text);
    let (mut robot, _) = kinc::front::parse(&source).expect("parses");
    let mut random = rng(seed);
    for joint in &mut robot.joints {
        let q = random_configuration_of_size(&mut random, size);
        let tweak = kinc::geom::Frame::xyz_rpy([q[0], q[1], q[2]], [q[3], q[4], q[5]]);
        joint.origin = joint.origin.then(&tweak);
    }
    kinc::valid::validate(robot).model.expect("still valid")
}

fn random_configuration_of_size(random: &mut rand::rngs::StdRng, size: f64) -> [f64; 6] {
    use rand::RngExt;
    std::array::from_fn(|_| random.random_range(-size..size))
}

#[test]
fn calibrated_robots_keep_their_class_and_exact_solutions() {
    for file in [
        "robots/ur5e.yaml",
        "robots/kr16.yaml",
        "robots/puma560.yaml",
        "robots/iiwa14.yaml",
        "robots/youbot.yaml",
    ] {
        let model = perturbed(file, 1e-4, 7);
        let chain = model.main_chain().expect("chain");
        let ideal = Analysis::of(&chain_of(file));
        let analysis = Analysis::of(&chain);
        assert_eq!(analysis.class_id(), ideal.class_id(), "{file}");
        assert!(
            analysis.deviation > 1e-6 && analysis.deviation < 1e-2,
            "{file}: deviation {}",
            analysis.deviation
        );
        let solver = Solver::new(&chain, &analysis);
        let mut random = rng(11);
        let (trials, mut missed, mut missed_near_singular) = (2000, 0, 0);
        for _ in 0..trials {
            let q = random_configuration(&chain, &mut random);
            let target = kinc::eval::fk(&chain, &q);
            let free = analysis.free.map(|f| q[f]);
            let solutions = solver.solve(&target, free);
            for s in &solutions {
                assert!(fk_error(&chain, &s.q, &target) < 1e-11, "{file}");
            }
            if !solutions
                .iter()
                .any(|s| chain.same_configuration(&s.q, &q, 1e-7))
            {
                // Within ~1e-3 of a singularity the ideal model's candidate splits the
                // ill-conditioned joints arbitrarily and refinement may reach only a neighbour.
                if conditioning(&chain, &q, analysis.free, &analysis.task) < 1e-2 {
                    missed_near_singular += 1;
                } else {
                    missed += 1;
                }
            }
        }
        assert_eq!(
            missed, 0,
            "{file}: {missed} configurations away from singularities were not recovered"
        );
        assert!(
            missed_near_singular * 200 <= trials,
            "{file}: {missed_near_singular} near-singular misses"
        );
    }
}

#[test]
fn real_urdfs_with_rounded_angles_solve_exactly() {
    for (file, base, tip) in [
        (
            "kinova_gen3_7dof_novision.urdf",
            "base_link",
            "end_effector_link",
        ),
        ("abb_irb2400.urdf", "base_link", "tool0"),
        ("kuka_kr16_2.urdf", "base_link", "tool0"),
        ("erd_panda.urdf", "panda_link0", "panda_link8"),
    ] {
        let model = kinc::front::load(kinc_tests::fixture(&format!("urdf/{file}")))
            .model
            .expect("loads");
        let chain = model.chain(base, tip).expect("chain");
        let analysis = Analysis::of(&chain);
        assert!(analysis.plan.is_some(), "{file}: {:?}", analysis.reason);
        let solver = Solver::new(&chain, &analysis);
        let mut random = rng(3);
        for _ in 0..200 {
            let q = random_configuration(&chain, &mut random);
            let target = kinc::eval::fk(&chain, &q);
            let solutions = solver.solve(&target, analysis.free.map(|f| q[f]));
            assert!(
                solutions
                    .iter()
                    .any(|s| chain.same_configuration(&s.q, &q, 1e-7)),
                "{file}: {q:?}"
            );
            assert!(
                solutions
                    .iter()
                    .all(|s| fk_error(&chain, &s.q, &target) < 1e-11),
                "{file}"
            );
        }
    }
}

struct Collect<const N: usize>(Vec<[f64; N]>);

impl<const N: usize> Sink<N> for Collect<N> {
    fn push(&mut self, q: [f64; N], _singular: bool) -> bool {
        self.0.push(q);
        true
    }
}

/// Every solution a 96-start numeric search finds for `target` under `task`, with joint `hold`
/// (the caller-given joint of a 7-DOF arm) kept at the value given with it.
fn numeric_search<const N: usize>(
    chain: &Chain,
    task: &kinc_runtime::ik::Task,
    target: &Frame,
    hold: Option<(usize, f64)>,
) -> Vec<Vec<f64>> {
    let fk = |q: &[f64; N]| kinc::eval::fk(chain, q).to_matrix();
    let jacobian = |q: &[f64; N]| {
        let j = kinc::eval::jacobian(chain, q);
        nalgebra::SMatrix::<f64, 6, N>::from_fn(|r, c| j[(r, c)])
    };
    let lower: [f64; N] =
        std::array::from_fn(|i| chain.variables[i].lower.unwrap_or(f64::NEG_INFINITY));
    let upper: [f64; N] =
        std::array::from_fn(|i| chain.variables[i].upper.unwrap_or(f64::INFINITY));
    let revolute: [bool; N] = std::array::from_fn(|i| chain.variables[i].is_rotational());
    let exact = ExactChain {
        fk,
        jacobian,
        task,
        lower: &lower,
        upper: &upper,
        revolute: &revolute,
        hold: hold.map(|(joint, _)| joint),
        idealized: false,
        fk_sincos: None,
    };
    let mut seeds: [[f64; N]; 96] = kinc_runtime::__private::seeds(&lower, &upper, &revolute);
    if let Some((joint, value)) = hold {
        for seed in &mut seeds {
            seed[joint] = value;
        }
    }
    let mut out = Collect::<N>(Vec::new());
    kinc_runtime::__private::numeric::<N, 96, _, _>(&target.to_matrix(), &exact, &seeds, &mut out);
    out.0.into_iter().map(|q| q.to_vec()).collect()
}

/// Poses per chain in the completeness check.
const COMPLETENESS_POSES: usize = 12;

#[test]
fn closed_forms_miss_nothing_a_numeric_search_finds() {
    let mut report = Vec::new();
    for file in [
        "robots/ur5e.yaml",
        "robots/irb2400.yaml",
        "robots/puma560.yaml",
        "robots/kr6r900_2.yaml",
        "robots/stanford.yaml",
        "robots/youbot.yaml",
        "robots/open_manipulator_x.yaml",
        "robots/iiwa14.yaml",
        "robots/panda.yaml",
        "robots/gen3.yaml",
        "tests/robots/wrist_intersecting_shoulder.yaml",
        "tests/robots/wrist_parallel_shoulder.yaml",
        "tests/robots/wrist_intersecting_elbow.yaml",
        "tests/robots/shoulder_parallel_elbow.yaml",
        "tests/robots/shoulder_intersecting_shoulder.yaml",
        "tests/robots/shoulder_parallel_shoulder.yaml",
        "tests/robots/shoulder_intersecting_elbow.yaml",
        "tests/robots/shoulder_prismatic_reach.yaml",
        "tests/robots/three_parallel_reversed.yaml",
        "tests/robots/position_intersecting_shoulder.yaml",
        "tests/robots/position_parallel_shoulder.yaml",
        "tests/robots/position_intersecting_elbow.yaml",
        "tests/robots/position_prismatic_reach.yaml",
    ] {
        report.push(miss_nothing_a_numeric_search_finds(
            file,
            &chain_of(file),
            COMPLETENESS_POSES,
        ));
    }
    println!("{}", report.join("\n"));
}

/// Checks that the solver of `chain` returns every solution a multi-start numeric search
/// finds at `poses` random poses, and returns a line saying how many that was.
pub(crate) fn miss_nothing_a_numeric_search_finds(
    file: &str,
    chain: &Chain,
    poses: usize,
) -> String {
    let analysis = Analysis::of(chain);
    let solver = Solver::new(chain, &analysis);
    let mut random = rng(5);
    let (mut found_by_search, mut sources_found) = (0, 0);
    for _ in 0..poses {
        let q = random_configuration(chain, &mut random);
        let target = kinc::eval::fk(chain, &q);
        let hold = analysis.free.map(|f| (f, q[f]));
        let closed: Vec<Vec<f64>> = solver
            .solve(&target, hold.map(|(_, v)| v))
            .into_iter()
            .map(|s| s.q)
            .collect();
        let task = &analysis.task;
        let found = match chain.dof() {
            3 => numeric_search::<3>(chain, task, &target, hold),
            4 => numeric_search::<4>(chain, task, &target, hold),
            5 => numeric_search::<5>(chain, task, &target, hold),
            6 => numeric_search::<6>(chain, task, &target, hold),
            _ => numeric_search::<7>(chain, task, &target, hold),
        };
        sources_found += usize::from(
            found
                .iter()
                .any(|numeric| chain.same_configuration(numeric, &q, 1e-6)),
        );
        for numeric in found {
            found_by_search += 1;
            assert!(
                closed
                    .iter()
                    .any(|c| chain.same_configuration(c, &numeric, 1e-6)),
                "{file}: the numeric search found {numeric:?}, which the closed form misses ({closed:?})"
            );
        }
    }
    let line = format!(
        "{file}: {found_by_search} solutions found by the search, {sources_found}/{poses} sources"
    );
    // The check is empty unless the search finds solutions: at least one per pose, and
    // the source of a quarter of the poses. A 96-start local search reaches a given one of
    // up to 8 solutions (16 with the ±2π variants) only at some poses: measured 3 to 12
    // sources of 12, and 12 to 73 solutions, over these chains.
    assert!(
        found_by_search >= poses && sources_found * 4 >= poses,
        "{file}: the search found {found_by_search} solutions, the source of {sources_found} of {poses} poses"
    );
    line
}

/// The generated solution container holds every solution: at random poses of arms with up to
/// eight solutions, nothing is truncated and the count equals the interpreter-driven solver's.
macro_rules! check_capacity {
    ($robot:ty, $file:expr) => {{
        let chain = chain_of($file);
        let analysis = Analysis::of(&chain);
        let solver = Solver::new(&chain, &analysis);
        let mut random = rng(17);
        let mut most = 0;
        for _ in 0..500 {
            let q = random_configuration(&chain, &mut random);
            let target = kinc::eval::fk(&chain, &q);
            let s: Solutions<6, { <$robot>::IK_CAPACITY }> = <$robot>::ik(&target.to_isometry());
            assert!(!s.truncated(), "{}: truncated at {q:?}", $file);
            assert_eq!(
                s.len(),
                solver.solve(&target, None).len(),
                "{} at {q:?}",
                $file
            );
            most = most.max(s.len());
        }
        // The container is sized for the most solutions the class has.
        assert!(
            (4..=<$robot>::IK_CAPACITY).contains(&most),
            "{}: {most}",
            $file
        );
    }};
}

#[test]
fn solutions_container_never_overflows_silently() {
    check_capacity!(Ur5e, "robots/ur5e.yaml");
    check_capacity!(Puma560, "robots/puma560.yaml");
    check_capacity!(Irb2400, "robots/irb2400.yaml");
}

/// Small chains not in the library: a spatial 3R elbow arm and a planar RP arm.
const SMALL_ARMS: &[(&str, &str)] = &[
    (
        "position/parallel-elbow",
        r#"
name: elbow_3r
dh:
  convention: standard
  rows:
    - {d: 0.3, alpha: pi/2, limits: {lower: -pi, upper: pi}}
    - {a: 0.4, limits: {lower: -pi, upper: pi}}
    - {a: 0.35, limits: {lower: -pi, upper: pi}}
chain: {base: base_link, tip: flange}
"#,
    ),
    (
        "planar-RP",
        r#"
name: planar_rp
links: [base, arm, slider]
joints:
  - {name: turn, type: continuous, parent: base, child: arm, axis: [0, 0, 1]}
  - {name: reach, type: prismatic, parent: arm, child: slider, origin: {xyz: [0.2, 0.1, 0]}, axis: [1, 0, 0], limits: {lower: 0, upper: 1}}
frames:
  - {name: tip, link: slider, origin: {xyz: [0.1, 0, 0]}}
chain: {base: base, tip: tip}
"#,
    ),
];

#[test]
fn small_spatial_and_planar_arms_round_trip() {
    for (class, text) in SMALL_ARMS {
        let model = kinc::front::load_str("arm.yaml", text)
            .model
            .expect("valid");
        let chain = model.main_chain().expect("chain");
        let analysis = Analysis::of(&chain);
        assert_eq!(analysis.class_id(), *class);
        let solver = Solver::new(&chain, &analysis);
        let mut random = rng(21);
        for _ in 0..500 {
            let q = random_configuration(&chain, &mut random);
            let target = kinc::eval::fk(&chain, &q);
            let solutions = solver.solve(&target, None);
            assert!(
                solutions
                    .iter()
                    .any(|s| chain.same_configuration(&s.q, &q, 1e-7)),
                "{class}: {q:?}"
            );
            for s in &solutions {
                let p = kinc::eval::fk(&chain, &s.q).translation;
                assert!((p - target.translation).norm() < 1e-10, "{class}");
            }
        }
    }
}

/// A chain without joints has one pose: its IK is one empty solution there (not singular: it
/// has no motion to lose), through the interpreter, the executor and a run-time request alike,
/// and nothing at any other position or orientation.
#[test]
fn a_chain_without_joints_solves_its_one_pose_with_the_empty_configuration() {
    let text = "name: welded\nlinks: [base, tool]\njoints:\n  - {name: weld, type: fixed, parent: base, child: tool, origin: {xyz: [0.1, 0, 0.2], rpy: [0, 0.3, 0]}}\nchain: {base: base, tip: tool}\n";
    let chain = kinc::front::load_str("welded.yaml", text)
        .model
        .expect("valid")
        .main_chain()
        .expect("one chain");
    assert_eq!(chain.dof(), 0);
    let analysis = Analysis::of(&chain);
    // The whole pose, its positions measured against the weld's 0.22 m.
    let length = analysis.task.length;
    assert!((length - 0.05f64.sqrt()).abs() < 1e-12, "{length}");
    assert_eq!(
        analysis.task,
        kinc_runtime::ik::Task::POSE.with_length(length)
    );
    let solver = Solver::new(&chain, &analysis);
    let executor = kinc::ik::exec::Executor::new(&chain, &analysis).expect("executes");
    let interpreted = kinc::ik::Interpreted::<0>::new(&solver).expect("0 joints");
    let home = kinc::eval::fk(&chain, &[]);
    let moved = Frame::translation(nalgebra::Vector3::new(0.0, 0.0, 1e-4)).then(&home);
    let turned = home.then(&Frame::rotation(kinc::geom::rot_z(1e-4)));
    for (target, expected) in [(home, 1), (moved, 0), (turned, 0)] {
        let solved = solver.solve(&target, None);
        assert_eq!(solved.len(), expected, "{target:?}");
        assert!(solved.iter().all(|s| s.q.is_empty() && !s.singular));
        let mut executed = Vec::new();
        executor.solve(
            &target.to_matrix(),
            0.0,
            None,
            &mut kinc::ik::exec::Scratch::default(),
            &mut |q, singular| executed.push((q.len(), singular)),
        );
        assert_eq!(executed, vec![(0, false); expected]);
        let mut requested = Solutions::<0, 4>::new();
        let tool = Frame::translation(nalgebra::Vector3::new(0.0, 0.0, 0.1)).to_isometry();
        kinc_runtime::ik::IkRequest::new().tool(tool).solve_on(
            &interpreted,
            &(target.to_isometry() * tool),
            &mut requested,
        );
        assert_eq!(requested.len(), expected);
        assert!((0..requested.len()).all(|i| !requested.is_singular(i)));
    }
}

/// A run-time request flags a solution singular where the plain solve does: a chain shorter
/// than its task (the 4-DOF OpenManipulator-X given whole poses) is not singular everywhere.
#[test]
fn requests_flag_singularities_as_the_plain_solve_does_on_short_chains() {
    use kinc_runtime::ik::IkRequest;
    use kinc_tests::robots::open_manipulator_x::OpenManipulatorX;
    let mut random = rng(404);
    let mut singular = 0;
    for _ in 0..200 {
        let q: [f64; 4] = std::array::from_fn(|i| {
            let (lo, hi) = (OpenManipulatorX::LOWER[i], OpenManipulatorX::UPPER[i]);
            rand::RngExt::random_range(&mut random, lo..hi)
        });
        let pose = OpenManipulatorX::fk(&q);
        let plain = OpenManipulatorX::ik(&pose);
        let requested = IkRequest::new()
            .tool(nalgebra::Isometry3::identity())
            .solve::<OpenManipulatorX, 16>(&pose);
        assert_eq!(plain.len(), requested.len(), "{q:?}");
        for i in 0..plain.len() {
            let j = (0..requested.len())
                .find(|&j| {
                    (0..4)
                        .all(|k| (plain.as_slice()[i][k] - requested.as_slice()[j][k]).abs() < 1e-9)
                })
                .expect("the same solutions");
            assert_eq!(plain.is_singular(i), requested.is_singular(j), "{q:?}");
            singular += usize::from(plain.is_singular(i));
        }
    }
    assert!(
        singular < 20,
        "{singular} singular solutions at random poses"
    );
}
