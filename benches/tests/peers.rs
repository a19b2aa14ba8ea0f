//! Every peer is checked against kinc before it is timed: a benchmark of a wrong peer is
//! worthless. The generated code is the reference (it is itself tested against the evaluator
//! in the tests crate; checked again here on the benchmark inputs).

use kinc_bench::generated::{Irb2400, Irb6640, Kr6r9002, Panda, Planar3r, Ur5, Ur5e, Xarm6};
use kinc_bench::ik;
use kinc_bench::k_peer::{self, KChain};
use kinc_bench::opw_peer::{self, Opw};
use kinc_bench::{floor, inputs, max_difference, robots, run};
use kinc_runtime::Kinematics;

/// Configurations checked per robot.
const CHECKED: usize = 256;

/// `k`'s FK and Jacobian, and the evaluator's, equal the generated code on the benchmark
/// inputs.
fn check_fk_and_jacobian<R: Kinematics<N>, const N: usize>(label: &str, file: &str) {
    let chain = robots::chain(file);
    let k = KChain::new(&chain);
    assert_eq!(k.arm.dof(), N, "{label}: k chain DOF");
    let configs = inputs::benchmark_configurations::<N>(&chain, label);
    let mut worst_fk = 0.0_f64;
    let mut worst_jacobian = 0.0_f64;
    for q in configs.iter().take(CHECKED) {
        let generated = R::fk_matrix(q);
        worst_fk = worst_fk.max(max_difference(&k.fk_matrix(q), &generated));
        let eval = kinc::eval::fk(&chain, q).to_matrix();
        assert!(
            max_difference(&eval, &generated) < 1e-12,
            "{label}: eval vs generated"
        );

        let j = R::jacobian(q);
        let kj = k.jacobian_rows(q);
        assert_eq!((kj.len(), kj[0].len()), (6, N), "{label}: k Jacobian shape");
        let ej = kinc::eval::jacobian(&chain, q);
        for r in 0..6 {
            for c in 0..N {
                worst_jacobian = worst_jacobian.max((kj[r][c] - j[(r, c)]).abs());
                assert!(
                    (ej[(r, c)] - j[(r, c)]).abs() < 1e-12,
                    "{label}: eval Jacobian"
                );
            }
        }
    }
    assert!(worst_fk < 1e-12, "{label}: k FK differs by {worst_fk:e}");
    assert!(
        worst_jacobian < 1e-12,
        "{label}: k Jacobian differs by {worst_jacobian:e}"
    );
}

#[test]
fn k_fk_and_jacobian_equal_generated() {
    check_fk_and_jacobian::<Ur5e, 6>("ur5e", "ur5e.yaml");
    check_fk_and_jacobian::<Panda, 7>("panda", "panda.yaml");
    check_fk_and_jacobian::<Planar3r, 3>("planar_3r", "planar_3r.yaml");
    check_fk_and_jacobian::<Irb2400, 6>("irb2400", "irb2400.yaml");
    check_fk_and_jacobian::<Kr6r9002, 6>("kr6r900_2", "kr6r900_2.yaml");
    check_fk_and_jacobian::<Irb6640, 6>("irb6640", "irb6640.yaml");
    check_fk_and_jacobian::<Ur5, 6>("ur5", "ur5.yaml");
}

#[test]
fn floor_makes_exactly_the_generated_trig_calls() {
    for (label, file) in robots::FK_ROBOTS {
        let dof = robots::chain(file).dof();
        assert_eq!(floor::generated_trig_calls(file), dof, "{label}");
    }
}

/// `rs-opw-kinematics`' FK with our parameter sets equals the generated FK of the same robot
/// file, so its IK is timed on the same robot; and its IK solutions reach the poses.
fn check_opw<R: Kinematics<6>>(label: &str, file: &str) {
    let opw = Opw::for_robot(label).expect("an OPW parameter set");
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<6>(&chain, label);
    for q in configs.iter().take(CHECKED) {
        let d = max_difference(&opw.fk_matrix(q), &R::fk_matrix(q));
        assert!(d < 1e-9, "{label}: OPW FK differs by {d:e} at {q:?}");
    }
    let stats = ik::accuracy(&configs[..CHECKED], R::fk_matrix, |_, pose| {
        opw.ik_native(&opw_peer::pose_from_matrix(pose))
    });
    assert!(stats.max_position_error < 1e-8, "{label}: {stats:?}");
    assert!(stats.max_rotation_error < 1e-8, "{label}: {stats:?}");
    assert!(stats.recovered >= CHECKED * 99 / 100, "{label}: {stats:?}");
}

#[test]
fn opw_fk_equals_generated_and_ik_reaches_the_poses() {
    check_opw::<Irb2400>("irb2400", "irb2400.yaml");
    check_opw::<Kr6r9002>("kr6r900_2", "kr6r900_2.yaml");
}

/// `k`'s IK, from the seeds it is timed with, reaches the poses of `file`.
fn check_k_ik<R: Kinematics<6>>(label: &str, file: &str) {
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<6>(&chain, label);
    let k = KChain::new(&chain);
    let solver = k_peer::ik_solver();
    let seeds = inputs::nearby_seeds(&configs, run::K_IK_SEED_RADIUS);
    let stats = ik::accuracy(&configs[..64], R::fk_matrix, |i, pose| {
        let target = k_peer::isometry_from_matrix(pose);
        k.ik(&solver, &seeds[i], &target).into_iter().collect()
    });
    // A local solver from seeds within 0.1 rad: it converges from nearly every seed; its
    // tolerance is k's own (1e-5).
    assert!(stats.solutions >= 60, "{label}: {stats:?}");
    assert!(
        stats.max_position_error < 1e-5 && stats.max_rotation_error < 1e-5,
        "{label}: {stats:?}"
    );
}

#[test]
fn k_ik_converges_to_the_poses_of_every_ik_robot() {
    check_k_ik::<Irb2400>("irb2400", "irb2400.yaml");
    check_k_ik::<Kr6r9002>("kr6r900_2", "kr6r900_2.yaml");
    check_k_ik::<Irb6640>("irb6640", "irb6640.yaml");
    check_k_ik::<Ur5>("ur5", "ur5.yaml");
    check_k_ik::<Xarm6>("xarm6", "xarm6.yaml");
    assert_eq!(
        robots::IK_ROBOTS.len(),
        5,
        "a robot was added to the IK group: check it here"
    );
}

/// IK-Geo's FK equals the generated code on the benchmark inputs, so its IK is timed on the
/// same robot; returns its IK accuracy over them.
#[cfg(feature = "ik-geo")]
fn check_ik_geo<R: Kinematics<6>>(label: &str, file: &str) -> ik::IkAccuracy {
    let geo = kinc_bench::ikgeo_peer::IkGeo::for_robot(label).expect("an ik-geo robot");
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<6>(&chain, label);
    for q in configs.iter().take(CHECKED) {
        let d = max_difference(&geo.fk_matrix(q), &R::fk_matrix(q));
        assert!(d < 1e-9, "{label}: ik-geo FK differs by {d:e} at {q:?}");
    }
    ik::accuracy(&configs[..CHECKED], R::fk_matrix, |_, pose| {
        geo.exact_solutions(pose)
    })
}

#[cfg(feature = "ik-geo")]
#[test]
fn ik_geo_fk_equals_generated_and_ik_reaches_the_poses() {
    for stats in [
        check_ik_geo::<Ur5>("ur5", "ur5.yaml"),
        check_ik_geo::<Irb6640>("irb6640", "irb6640.yaml"),
    ] {
        assert!(stats.max_position_error < 1e-6, "{stats:?}");
        assert!(stats.max_rotation_error < 1e-6, "{stats:?}");
        assert!(stats.recovered >= CHECKED * 95 / 100, "{stats:?}");
    }
    // ik-geo 0.1's 1-D search (`two_intersecting`) does not refine its zeros: on the xArm 6
    // it flags nearly every solution least-squares (FK errors about 1e-5), so it reaches
    // almost no pose exactly. Its FK is checked above; the report shows its accuracy.
    let xarm6 = check_ik_geo::<Xarm6>("xarm6", "xarm6.yaml");
    assert!(
        xarm6.recovered < CHECKED / 10,
        "ik-geo's search improved: {xarm6:?}"
    );
}

/// kinc's own IK (the generated `ik_matrix`) on the IK robots: every solution reaches its
/// pose and the source configuration of at least `recovered` of the poses is among them.
fn check_kinc_ik<R: Kinematics<6>, S: AsRef<[[f64; 6]]>>(
    label: &str,
    file: &str,
    recovered: usize,
    kinc_ik: impl Fn(&kinc_bench::Matrix4) -> S,
) {
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<6>(&chain, label);
    let stats = ik::accuracy(&configs[..CHECKED], R::fk_matrix, |_, pose| {
        kinc_ik(pose).as_ref().to_vec()
    });
    assert!(stats.max_position_error < 1e-10, "{label}: {stats:?}");
    assert!(stats.max_rotation_error < 1e-10, "{label}: {stats:?}");
    assert!(stats.recovered >= recovered, "{label}: {stats:?}");
}

#[test]
fn kinc_ik_reaches_the_poses() {
    check_kinc_ik::<Irb2400, _>("irb2400", "irb2400.yaml", CHECKED, Irb2400::ik_matrix);
    check_kinc_ik::<Kr6r9002, _>("kr6r900_2", "kr6r900_2.yaml", CHECKED, Kr6r9002::ik_matrix);
    check_kinc_ik::<Irb6640, _>("irb6640", "irb6640.yaml", CHECKED, Irb6640::ik_matrix);
    check_kinc_ik::<Ur5, _>("ur5", "ur5.yaml", CHECKED, Ur5::ik_matrix);
    // The offset wrist's search misses a root now and then (issue 10: 254 of 256 here, 98.8
    // to 99.8% in tests/it/search.rs): at least 99% of the source configurations.
    check_kinc_ik::<Xarm6, _>("xarm6", "xarm6.yaml", CHECKED * 99 / 100, Xarm6::ik_matrix);
}

#[test]
fn ik_robots_have_closed_form_ik() {
    for (class, method) in [
        (Irb2400::IK_CLASS, Irb2400::IK_METHOD),
        (Kr6r9002::IK_CLASS, Kr6r9002::IK_METHOD),
        (Irb6640::IK_CLASS, Irb6640::IK_METHOD),
        (Ur5::IK_CLASS, Ur5::IK_METHOD),
    ] {
        assert_eq!(method, "closed-form", "{class}");
    }
    // The offset wrist has no closed form: a complete 1-D search (issue 10).
    assert_eq!(Xarm6::IK_METHOD, "search", "{}", Xarm6::IK_CLASS);
}
