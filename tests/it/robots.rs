//! The robot library in `robots/`: every file loads cleanly, and every robot's forward
//! kinematics is checked against an independent statement of its published parameters.
//!
//! * The seed chapter's mechanisms against the chapter's own equations (4.4, 4.5, 4.13, the 3R
//!   example of Section 4.8) and Roger-the-Crab's simulator constants.
//! * The OPW arms against the OPW forward kinematics, implemented here from the paper
//!   (Brandstötter, Angerer, Hofbaur 2014; parameter semantics of `opw_kinematics`), with the
//!   parameters re-typed from `robot-parameters.md` section (a2).
//! * The DH arms' published limits (their forward kinematics: `dh_arms.rs`).
//! * Published reference poses (zero poses, ready poses) against the numbers of their sources.
//! * Where a vendor's real URDF is a fixture (`tests/data/urdf/`), our file against it.

use kinc::chain::Chain;
use kinc::eval::fk;
use kinc::geom::Frame;
use kinc::model::Model;
use kinc_tests::{fixture, random_configuration, rng, robot_files, workspace_root};
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI};

/// Configurations tried per robot in the randomized checks.
const SAMPLES: usize = 200;

/// Loads `robots/<file>`, failing on any diagnostic.
fn robot(file: &str) -> Model {
    let path = workspace_root().join("robots").join(file);
    let loaded = kinc::front::load(&path);
    assert!(
        loaded.diagnostics.is_empty(),
        "{file}:\n{}",
        loaded.render(false)
    );
    loaded.model.expect("a model")
}

/// The default chain of `robots/<file>`, with its variables named as expected.
fn main_chain(file: &str, names: &[&str]) -> Chain {
    let chain = robot(file).main_chain().expect("a main chain");
    let got: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(got, names, "{file}: chain variables");
    chain
}

fn position_error(pose: &Frame, expected: [f64; 3]) -> f64 {
    (pose.translation - Vector3::from(expected)).abs().max()
}

// ---------------------------------------------------------------------------------------------
// The library as a whole
// ---------------------------------------------------------------------------------------------

#[test]
fn every_robot_file_loads_without_diagnostics() {
    let files = robot_files();
    let mut robots = 0;
    for path in &files {
        let loaded = kinc::front::load(path);
        let shown = path.display();
        assert!(
            loaded.diagnostics.is_empty(),
            "{shown}:\n{}",
            loaded.render(false)
        );
        let model = loaded.model.expect("a model");
        robots += 1;
        if model.dof() >= 4 {
            let is_yaml = path.extension().is_some_and(|e| e == "yaml");
            if is_yaml {
                assert!(
                    model.robot().default_chain.is_some(),
                    "{shown}: {} DOF and no default chain",
                    model.dof()
                );
            }
            // URDF cannot declare a chain: it must have a single leaf instead.
            let chain = model.main_chain().expect("a main chain");
            assert!(chain.dof() >= 1, "{shown}: empty main chain");
        }
    }
    assert!(robots >= 30, "only {robots} robots in robots/");
}

#[test]
fn every_yaml_file_has_the_schema_modeline_and_a_source_comment() {
    for path in robot_files() {
        if path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some("# yaml-language-server: $schema=../schemas/kinc-robot.schema.json"),
            "{}",
            path.display()
        );
        let header: String = lines
            .take_while(|l| l.starts_with('#'))
            .collect::<Vec<_>>()
            .join("\n");
        assert!(
            header.contains("Source"),
            "{}: no source comment",
            path.display()
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The seed chapter's mechanisms
// ---------------------------------------------------------------------------------------------

#[test]
fn planar_mechanisms_match_the_chapter_equations() {
    let mut rng = rng(1);
    let (l1, l2, l3) = (1.0, 1.0, 1.0);
    let cases: [(&str, &[&str]); 5] = [
        ("planar_1r.yaml", &["joint1"]),
        ("planar_2p.yaml", &["q1", "q2"]),
        ("planar_pr.yaml", &["q1", "q2"]),
        ("planar_2r.yaml", &["shoulder", "elbow"]),
        ("planar_3r.yaml", &["joint1", "joint2", "joint3"]),
    ];
    for (file, names) in cases {
        let chain = main_chain(file, names);
        for _ in 0..SAMPLES {
            let q = random_configuration(&chain, &mut rng);
            // Exercise 4 and Equations 4.4, 4.5 and the 3R example of Section 4.8:
            // (x, y, orientation of the endpoint).
            let (x, y, phi) = match file {
                "planar_1r.yaml" => (l1 * q[0].cos(), l1 * q[0].sin(), q[0]),
                "planar_2p.yaml" => (q[0], q[1], 0.0),
                "planar_pr.yaml" => (q[0] + l2 * q[1].cos(), l2 * q[1].sin(), q[1]),
                "planar_2r.yaml" => (
                    l1 * q[0].cos() + l2 * (q[0] + q[1]).cos(),
                    l1 * q[0].sin() + l2 * (q[0] + q[1]).sin(),
                    q[0] + q[1],
                ),
                _ => (
                    l1 * q[0].cos() + l2 * (q[0] + q[1]).cos() + l3 * (q[0] + q[1] + q[2]).cos(),
                    l1 * q[0].sin() + l2 * (q[0] + q[1]).sin() + l3 * (q[0] + q[1] + q[2]).sin(),
                    q[0] + q[1] + q[2],
                ),
            };
            let expected = Frame::new(
                Matrix3::new(
                    phi.cos(),
                    -phi.sin(),
                    0.0,
                    phi.sin(),
                    phi.cos(),
                    0.0,
                    0.0,
                    0.0,
                    1.0,
                ),
                Vector3::new(x, y, 0.0),
            );
            let got = fk(&chain, &q);
            assert!(
                got.max_difference(&expected) < 1e-12,
                "{file} at {q:?}: {got:?}"
            );
        }
    }
    // The PR slide stays within 0 <= q1 <= l1.
    let pr = robot("planar_pr.yaml").main_chain().expect("chain");
    assert_eq!(
        (pr.variables[0].lower, pr.variables[0].upper),
        (Some(0.0), Some(l1))
    );
    assert_eq!(pr.variables[1].lower, None);
}

/// Roger-the-Crab's simulator constants (roger.h): L_ARM1 = L_ARM2 = 0.5 m, ARM_OFFSET = 0.18 m,
/// BASELINE = 0.08 m, FOCAL_LENGTH = 64 pixels, NPIXELS = 128.
#[test]
fn roger_matches_the_simulator_geometry() {
    let (l1, l2, arm_offset, baseline) = (0.5, 0.5, 0.18, 0.08);
    let model = robot("roger.yaml");
    assert_eq!(model.dof(), 9, "x, y, theta0, two eyes and two 2R arms");

    // Default chain: the left arm from the base to E1. Zero pose: stretched along base x.
    let chain = model.main_chain().expect("chain");
    let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["left_shoulder", "left_elbow"]);
    assert!(position_error(&fk(&chain, &[0.0, 0.0]), [l1 + l2, arm_offset, 0.0]) < 1e-15);

    // World to each endpoint through the mobile base, against the 2R equations.
    let mut rng = rng(2);
    for (tip, side) in [("left_endpoint", 1.0), ("right_endpoint", -1.0)] {
        let chain = model.chain("world", tip).expect("chain");
        let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
        let arm = if side > 0.0 { "left" } else { "right" };
        assert_eq!(
            names,
            [
                "mobile_base_x",
                "mobile_base_y",
                "mobile_base_theta",
                &format!("{arm}_shoulder"),
                &format!("{arm}_elbow"),
            ]
        );
        for _ in 0..SAMPLES {
            let q = random_configuration(&chain, &mut rng);
            let (x, y, t0, t1, t2) = (q[0], q[1], q[2], q[3], q[4]);
            let bx = l1 * t1.cos() + l2 * (t1 + t2).cos();
            let by = side * arm_offset + l1 * t1.sin() + l2 * (t1 + t2).sin();
            let expected = [
                x + t0.cos() * bx - t0.sin() * by,
                y + t0.sin() * bx + t0.cos() * by,
                0.0,
            ];
            assert!(
                position_error(&fk(&chain, &q), expected) < 1e-12,
                "{tip} {q:?}"
            );
        }
    }

    // The eyes: pan about z at (0, +-BASELINE), +-pi/2, camera looking along base x at zero.
    for (eye, side) in [("left", 1.0), ("right", -1.0)] {
        let chain = model
            .chain("base", &format!("{eye}_camera"))
            .expect("chain");
        assert_eq!(chain.variables.len(), 1);
        let v = &chain.variables[0];
        assert_eq!(v.name, format!("{eye}_eye_pan"));
        assert_eq!((v.lower, v.upper), (Some(-FRAC_PI_2), Some(FRAC_PI_2)));
        let pose = fk(&chain, &[0.0]);
        assert!(
            pose.max_difference(&Frame::translation(Vector3::new(0.0, side * baseline, 0.0)))
                < 1e-15
        );
        let camera = model
            .robot()
            .cameras
            .iter()
            .find(|c| c.name == format!("{eye}_camera"))
            .expect("camera");
        assert_eq!(
            (camera.focal_length, camera.width, camera.height),
            (64.0, 128.0, 1.0)
        );
    }
}

/// The pinhole model of Section 4.5.1 in a camera frame: u = -f y / x.
fn image_u(camera: &Frame, f: f64, p: &Vector3<f64>) -> f64 {
    let local = camera.inverse().apply(p);
    -f * local.y / local.x
}

#[test]
fn stereo_head_triangulates_as_equations_4_12_and_4_13() {
    let (d, f) = (0.08, 64.0);
    let model = robot("stereo_head.yaml");
    assert_eq!(model.dof(), 2);
    let left = model.chain("head", "left_camera").expect("chain");
    let right = model.chain("head", "right_camera").expect("chain");
    assert_eq!(left.variables[0].name, "left_pan");
    assert_eq!(right.variables[0].name, "right_pan");

    // Parallel gazes (Figure 4.14): depth from disparity, x = 2 d f / (u_L - u_R).
    let (cam_l, cam_r) = (fk(&left, &[0.0]), fk(&right, &[0.0]));
    for p in [
        Vector3::new(1.0, 0.2, 0.0),
        Vector3::new(2.5, -0.4, 0.0),
        Vector3::new(0.6, 0.0, 0.0),
    ] {
        let (ul, ur) = (image_u(&cam_l, f, &p), image_u(&cam_r, f, &p));
        assert!((ul - (-f * (p.y - d) / p.x)).abs() < 1e-12);
        assert!((ur - (-f * (p.y + d) / p.x)).abs() < 1e-12);
        assert!((2.0 * d * f / (ul - ur) - p.x).abs() < 1e-12);
    }

    // Verging cameras (Figure 4.15): a feature at both image centres (phi = 0, gamma = pan)
    // lies where the optical axes cross, Equation 4.13.
    let mut rng = rng(3);
    for _ in 0..SAMPLES {
        let gl = rng_angle(&mut rng, -1.2, 0.4);
        let gr = rng_angle(&mut rng, gl + 0.05, 1.2);
        let x = 2.0 * d * gr.cos() * gl.cos() / (gr - gl).sin();
        let y = d + 2.0 * d * gr.cos() * gl.sin() / (gr - gl).sin();
        let p = Vector3::new(x, y, 0.0);
        let (cam_l, cam_r) = (fk(&left, &[gl]), fk(&right, &[gr]));
        assert!(image_u(&cam_l, f, &p).abs() < 1e-9, "left {gl} {gr}");
        assert!(image_u(&cam_r, f, &p).abs() < 1e-9, "right {gl} {gr}");
        assert!(cam_l.inverse().apply(&p).x > 0.0 && cam_r.inverse().apply(&p).x > 0.0);
    }
}

fn rng_angle(rng: &mut impl rand::Rng, lo: f64, hi: f64) -> f64 {
    use rand::RngExt;
    rng.random_range(lo..hi)
}

// ---------------------------------------------------------------------------------------------
// OPW arms
// ---------------------------------------------------------------------------------------------

/// An OPW parameter set: geometry (m), offsets (rad) and sign corrections, with
/// `q_paper = q * sign - offset`.
struct Opw {
    file: &'static str,
    joints: [&'static str; 6],
    a1: f64,
    a2: f64,
    b: f64,
    c1: f64,
    c2: f64,
    c3: f64,
    c4: f64,
    offsets: [f64; 6],
    signs: [f64; 6],
}

const ABB_OFFSETS: [f64; 6] = [0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, 0.0];
const ABB_SIGNS: [f64; 6] = [1.0; 6];
const KUKA_OFFSETS: [f64; 6] = [0.0, -FRAC_PI_2, 0.0, 0.0, 0.0, 0.0];
const KUKA_SIGNS: [f64; 6] = [-1.0, 1.0, 1.0, -1.0, 1.0, -1.0];
const FANUC_OFFSETS: [f64; 6] = [0.0, 0.0, -FRAC_PI_2, 0.0, 0.0, PI];
const FANUC_SIGNS: [f64; 6] = [1.0, 1.0, -1.0, -1.0, -1.0, -1.0];
const STAUBLI_OFFSETS: [f64; 6] = [0.0; 6];
const STAUBLI_SIGNS: [f64; 6] = [1.0; 6];

const JOINTS: [&str; 6] = [
    "joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6",
];
const KUKA_JOINTS: [&str; 6] = [
    "joint_a1", "joint_a2", "joint_a3", "joint_a4", "joint_a5", "joint_a6",
];
const MOTOMAN_JOINTS: [&str; 6] = [
    "joint_1_s",
    "joint_2_l",
    "joint_3_u",
    "joint_4_r",
    "joint_5_b",
    "joint_6_t",
];

#[allow(clippy::too_many_arguments)]
const fn opw(
    file: &'static str,
    joints: [&'static str; 6],
    [a1, a2, b, c1, c2, c3, c4]: [f64; 7],
    offsets: [f64; 6],
    signs: [f64; 6],
) -> Opw {
    Opw {
        file,
        joints,
        a1,
        a2,
        b,
        c1,
        c2,
        c3,
        c4,
        offsets,
        signs,
    }
}

/// robot-parameters.md section (a2): [a1, a2, b, c1, c2, c3, c4], offsets, sign corrections.
const OPW_ROBOTS: [Opw; 14] = [
    opw(
        "irb120.yaml",
        JOINTS,
        [0.0, -0.07, 0.0, 0.29, 0.27, 0.302, 0.072],
        ABB_OFFSETS,
        ABB_SIGNS,
    ),
    opw(
        "irb2400.yaml",
        JOINTS,
        [0.1, -0.135, 0.0, 0.615, 0.705, 0.755, 0.085],
        ABB_OFFSETS,
        ABB_SIGNS,
    ),
    opw(
        "irb4600.yaml",
        JOINTS,
        [0.175, -0.175, 0.0, 0.495, 0.9, 0.96, 0.135],
        ABB_OFFSETS,
        ABB_SIGNS,
    ),
    opw(
        "irb6640.yaml",
        JOINTS,
        [0.32, -0.2, 0.0, 0.78, 1.075, 1.392, 0.2],
        ABB_OFFSETS,
        ABB_SIGNS,
    ),
    opw(
        "kr6r900_2.yaml",
        KUKA_JOINTS,
        [0.025, -0.025, 0.0, 0.4, 0.455, 0.42, 0.09],
        KUKA_OFFSETS,
        KUKA_SIGNS,
    ),
    opw(
        "kr6r900sixx.yaml",
        KUKA_JOINTS,
        [0.025, -0.035, 0.0, 0.4, 0.455, 0.42, 0.08],
        KUKA_OFFSETS,
        KUKA_SIGNS,
    ),
    opw(
        "kr16.yaml",
        KUKA_JOINTS,
        [0.26, 0.035, 0.0, 0.675, 0.68, 0.67, 0.158],
        KUKA_OFFSETS,
        KUKA_SIGNS,
    ),
    opw(
        "lrmate200id.yaml",
        JOINTS,
        [0.05, -0.035, 0.0, 0.33, 0.33, 0.335, 0.08],
        FANUC_OFFSETS,
        FANUC_SIGNS,
    ),
    opw(
        "m10ia.yaml",
        JOINTS,
        [0.15, -0.2, 0.0, 0.45, 0.6, 0.64, 0.1],
        FANUC_OFFSETS,
        FANUC_SIGNS,
    ),
    opw(
        "gp7.yaml",
        MOTOMAN_JOINTS,
        [0.04, -0.04, 0.0, 0.33, 0.445, 0.44, 0.08],
        FANUC_OFFSETS,
        FANUC_SIGNS,
    ),
    opw(
        "gp8.yaml",
        MOTOMAN_JOINTS,
        [0.04, -0.04, 0.0, 0.33, 0.345, 0.34, 0.08],
        FANUC_OFFSETS,
        FANUC_SIGNS,
    ),
    opw(
        "tx2_60.yaml",
        JOINTS,
        [0.0, 0.0, 0.02, 0.375, 0.29, 0.31, 0.07],
        STAUBLI_OFFSETS,
        STAUBLI_SIGNS,
    ),
    opw(
        "tx90.yaml",
        JOINTS,
        [0.05, 0.0, 0.05, 0.478, 0.425, 0.425, 0.1],
        STAUBLI_OFFSETS,
        STAUBLI_SIGNS,
    ),
    opw(
        "rx160.yaml",
        JOINTS,
        [0.15, 0.0, 0.0, 0.55, 0.825, 0.625, 0.11],
        STAUBLI_OFFSETS,
        STAUBLI_SIGNS,
    ),
];

/// OPW forward kinematics, as defined in the paper (and `opw_kinematics::forward`): the wrist
/// centre `C` from the arm angles, the orientation `R_0c · R_ce`, and the flange
/// `u = C + c4 · R · ẑ`.
fn opw_forward(p: &Opw, q_robot: &[f64]) -> Frame {
    let q: [f64; 6] = std::array::from_fn(|i| q_robot[i] * p.signs[i] - p.offsets[i]);
    let psi3 = p.a2.atan2(p.c3);
    let k = (p.a2 * p.a2 + p.c3 * p.c3).sqrt();
    let cx1 = p.c2 * q[1].sin() + k * (q[1] + q[2] + psi3).sin() + p.a1;
    let cy1 = p.b;
    let cz1 = p.c2 * q[1].cos() + k * (q[1] + q[2] + psi3).cos();
    let (s1, c1) = q[0].sin_cos();
    let centre = Vector3::new(cx1 * c1 - cy1 * s1, cx1 * s1 + cy1 * c1, cz1 + p.c1);
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let (s4, c4) = q[3].sin_cos();
    let (s5, c5) = q[4].sin_cos();
    let (s6, c6) = q[5].sin_cos();
    #[rustfmt::skip]
    let r_0c = Matrix3::new(
        c1 * c2 * c3 - c1 * s2 * s3, -s1, c1 * c2 * s3 + c1 * s2 * c3,
        s1 * c2 * c3 - s1 * s2 * s3, c1, s1 * c2 * s3 + s1 * s2 * c3,
        -s2 * c3 - c2 * s3, 0.0, -s2 * s3 + c2 * c3,
    );
    #[rustfmt::skip]
    let r_ce = Matrix3::new(
        c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5,
        s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5,
        -s5 * c6, s5 * s6, c5,
    );
    let r = r_0c * r_ce;
    Frame::new(r, centre + p.c4 * (r * Vector3::z()))
}

#[test]
fn opw_arms_match_the_opw_forward_kinematics() {
    let mut rng = rng(4);
    for p in &OPW_ROBOTS {
        let chain = main_chain(p.file, &p.joints);
        assert_eq!(
            (chain.base.as_str(), chain.tip.as_str()),
            ("base_link", "tool0")
        );
        let zero = [0.0; 6];
        assert!(
            fk(&chain, &zero).max_difference(&opw_forward(p, &zero)) < 1e-12,
            "{} at zero",
            p.file
        );
        for _ in 0..SAMPLES {
            let q = random_configuration(&chain, &mut rng);
            let (got, expected) = (fk(&chain, &q), opw_forward(p, &q));
            assert!(
                got.max_difference(&expected) < 1e-9,
                "{} at {q:?}:\n{got:?}\n{expected:?}",
                p.file
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// DH arms (their forward kinematics against a textbook oracle: tests/it/dh_arms.rs)
// ---------------------------------------------------------------------------------------------

#[test]
fn dh_rows_carry_the_published_limits() {
    let deg = PI / 180.0;
    let check = |file: &str, expected: &[(Option<f64>, Option<f64>)]| {
        let chain = robot(file).main_chain().expect("chain");
        let got: Vec<(Option<f64>, Option<f64>)> =
            chain.variables.iter().map(|v| (v.lower, v.upper)).collect();
        assert_eq!(got.len(), expected.len(), "{file}");
        for (g, e) in got.iter().zip(expected) {
            let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-12,
                (None, None) => true,
                _ => false,
            };
            assert!(close(g.0, e.0) && close(g.1, e.1), "{file}: {got:?}");
        }
    };
    let lim = |lo: f64, hi: f64| (Some(lo * deg), Some(hi * deg));
    check(
        "puma560.yaml",
        &[
            lim(-160., 160.),
            lim(-45., 225.),
            lim(-225., 45.),
            lim(-110., 170.),
            lim(-100., 100.),
            lim(-266., 266.),
        ],
    );
    check(
        "stanford.yaml",
        &[
            lim(-170., 170.),
            lim(-170., 170.),
            (Some(0.3048), Some(1.27)),
            lim(-170., 170.),
            lim(-90., 90.),
            lim(-170., 170.),
        ],
    );
    check(
        "panda.yaml",
        &[
            (Some(-2.8973), Some(2.8973)),
            (Some(-1.7628), Some(1.7628)),
            (Some(-2.8973), Some(2.8973)),
            (Some(-3.0718), Some(-0.0698)),
            (Some(-2.8973), Some(2.8973)),
            (Some(-0.0175), Some(3.7525)),
            (Some(-2.8973), Some(2.8973)),
        ],
    );
    check(
        "gen3.yaml",
        &[
            (None, None),
            lim(-128.9, 128.9),
            (None, None),
            lim(-147.8, 147.8),
            (None, None),
            lim(-120.3, 120.3),
            (None, None),
        ],
    );
}

// ---------------------------------------------------------------------------------------------
// Pan-pitch arms: the closed-form FK of a base pan and parallel pitch joints
// ---------------------------------------------------------------------------------------------

/// A rotation by `angle` about the unit axis `axis`.
fn about(axis: Vector3<f64>, angle: f64) -> Matrix3<f64> {
    *nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle).matrix()
}

/// Checks the whole pose of `file`'s main chain against `oracle` (rotation, position) at random
/// configurations.
fn check_closed_form(
    file: &str,
    seed: u64,
    oracle: impl Fn(&[f64]) -> (Matrix3<f64>, Vector3<f64>),
) {
    let chain = robot(file).main_chain().expect("a main chain");
    let mut rng = rng(seed);
    for _ in 0..SAMPLES {
        let q = random_configuration(&chain, &mut rng);
        let got = fk(&chain, &q);
        let (rotation, position) = oracle(&q);
        let e = (got.rotation - rotation)
            .abs()
            .max()
            .max((got.translation - position).abs().max());
        assert!(
            e < 1e-12,
            "{file} at {q:?}: differs by {e:e}\n{got:?}\n{rotation}{position}"
        );
    }
}

#[test]
fn open_manipulator_x_matches_its_pan_pitch_closed_form() {
    // open_manipulator_x.urdf.xacro: pan about z at (0.012, 0, 0.017); the pitch joints turn
    // about y, so their angles add: the upper arm (0.024, 0, 0.128) at q2, the forearm
    // (0.124, 0, 0) at q2 + q3, the tool (0.126, 0, 0) at q2 + q3 + q4; shoulder 0.0595 up.
    let (y, z) = (Vector3::y(), Vector3::z());
    check_closed_form("open_manipulator_x.yaml", 8, |q| {
        let pan = about(z, q[0]);
        let (b2, b3, b4) = (q[1], q[1] + q[2], q[1] + q[2] + q[3]);
        let arm = about(y, b2) * Vector3::new(0.024, 0.0, 0.128)
            + about(y, b3) * Vector3::new(0.124, 0.0, 0.0)
            + about(y, b4) * Vector3::new(0.126, 0.0, 0.0);
        let position =
            Vector3::new(0.012, 0.0, 0.017) + pan * (Vector3::new(0.0, 0.0, 0.0595) + arm);
        (pan * about(y, b4), position)
    });
}

#[test]
fn youbot_matches_its_pan_pitch_roll_closed_form() {
    // youbot_description arm.urdf.xacro: joints 1 and 5 turn about −z (so the yaw is
    // 170° − q1 and the roll 167.5° − q5, the roll's sign being the one under test), joints
    // 2–4 about +y from the origin pitches −65°, +146°, −102.5° (the pitches add).
    let deg = PI / 180.0;
    let (y, z) = (Vector3::y(), Vector3::z());
    check_closed_form("youbot.yaml", 9, |q| {
        let yaw = about(z, 170.0 * deg - q[0]);
        let b2 = q[1] - 65.0 * deg;
        let b3 = b2 + q[2] + 146.0 * deg;
        let b4 = b3 + q[3] - 102.5 * deg;
        let arm = Vector3::new(0.033, 0.0, 0.019)
            + about(y, b2) * Vector3::new(0.0, 0.0, 0.155)
            + about(y, b3) * Vector3::new(0.0, 0.0, 0.135)
            + about(y, b4) * Vector3::new(-0.002, 0.0, 0.130);
        let position = Vector3::new(0.024, 0.0, 0.096) + yaw * arm;
        let rotation = yaw * about(y, b4) * about(z, 167.5 * deg - q[4]);
        (rotation, position)
    });
}

// ---------------------------------------------------------------------------------------------
// Published reference poses
// ---------------------------------------------------------------------------------------------

/// A published pose: file, chain base, chain tip, q, tool position (m), source.
type ReferencePose = (
    &'static str,
    &'static str,
    &'static str,
    Vec<f64>,
    [f64; 3],
    &'static str,
);

#[test]
fn published_reference_poses() {
    let deg = PI / 180.0;
    // (file, chain base, chain tip, q, tool position, tolerance, source)
    let cases: Vec<ReferencePose> = vec![
        // Corke, "Robotics, Vision and Control" / RTB mdl_puma560: p560.fkine(qz) = transl(0.4521,
        // -0.1500, 0.4318); a2 + a3 = 0.4521, -d3 = -0.15005, d4 = 0.4318.
        (
            "puma560.yaml",
            "base_link",
            "flange",
            vec![0.0; 6],
            [0.4521, -0.15005, 0.4318],
            "Corke qz",
        ),
        // The same model's READY pose qr = [0, 90, -90, 0, 0, 0] deg: arm straight up.
        (
            "puma560.yaml",
            "base_link",
            "flange",
            vec![0.0, 90.0 * deg, -90.0 * deg, 0.0, 0.0, 0.0],
            [0.0203, -0.15005, 0.8636],
            "Corke qr",
        ),
        // UR zero position (UR DH article): arm stretched along -x of UR's base frame:
        // x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
        (
            "ur3.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-0.4569, -0.19425, 0.06655],
            "UR3 zero",
        ),
        (
            "ur5.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-0.81725, -0.19145, -0.005491],
            "UR5 zero",
        ),
        (
            "ur10.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-1.1843, -0.256141, 0.0116],
            "UR10 zero",
        ),
        (
            "ur3e.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-0.45675, -0.22315, 0.0665],
            "UR3e zero",
        ),
        (
            "ur5e.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-0.8172, -0.2329, 0.0628],
            "UR5e zero",
        ),
        (
            "ur10e.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-1.18425, -0.2907, 0.06085],
            "UR10e zero",
        ),
        (
            "ur16e.yaml",
            "base",
            "tool0",
            vec![0.0; 6],
            [-0.8384, -0.2907, 0.06085],
            "UR16e zero",
        ),
        // ROS-Industrial irb2400.urdf zero pose: tool0 at the sum of the joint origins.
        (
            "irb2400.yaml",
            "base_link",
            "tool0",
            vec![0.0; 6],
            [0.94, 0.0, 1.455],
            "irb2400.urdf",
        ),
        // ROS-Industrial kr16_2.urdf zero pose.
        (
            "kr16.yaml",
            "base_link",
            "tool0",
            vec![0.0; 6],
            [1.768, 0.0, 0.64],
            "kr16_2.urdf",
        ),
        // iiwa_stack xacros: the arm straight up at zero, flange at the sum of the link lengths.
        (
            "iiwa14.yaml",
            "iiwa_link_0",
            "iiwa_link_ee",
            vec![0.0; 7],
            [0.0, 0.0, 1.306],
            "iiwa14.xacro",
        ),
        (
            "iiwa7.yaml",
            "iiwa_link_0",
            "iiwa_link_ee",
            vec![0.0; 7],
            [0.0, 0.0, 1.266],
            "iiwa7.xacro",
        ),
        // UFACTORY xArm 6 user manual: the zero position's TCP is (207, 0, 112) mm.
        (
            "xarm6.yaml",
            "link_base",
            "link_eef",
            vec![0.0; 6],
            [0.207, 0.0, 0.112],
            "xArm manual",
        ),
        // youBot candle (arm straight up): the offsets of svenschneider/youbot-manipulation's
        // analytic IK; arm_link_5 above the shoulder, the 0.031 m joint-2 and wrist offsets
        // turned by the 1° between joint 1's 170° origin and the candle's 169°.
        (
            "youbot.yaml",
            "arm_link_0",
            "arm_link_5",
            vec![
                169.0 * deg,
                65.0 * deg,
                -146.0 * deg,
                102.5 * deg,
                167.5 * deg,
            ],
            [
                0.024 + 0.031 * deg.cos(),
                0.031 * deg.sin(),
                0.096 + 0.019 + 0.155 + 0.135 + 0.130,
            ],
            "youBot candle",
        ),
        // OpenManipulator-X zero pose: upper arm up, forearm and wrist along +x.
        (
            "open_manipulator_x.yaml",
            "link1",
            "end_effector_link",
            vec![0.0; 4],
            [0.286, 0.0, 0.2045],
            "open_manipulator_x.urdf.xacro",
        ),
        // Roger-the-Crab: left arm stretched along base x, shoulder at y = ARM_OFFSET.
        (
            "roger.yaml",
            "base",
            "left_endpoint",
            vec![0.0; 2],
            [1.0, 0.18, 0.0],
            "roger.h",
        ),
    ];
    for (file, base, tip, q, expected, source) in cases {
        let chain = robot(file).chain(base, tip).expect("chain");
        let got = fk(&chain, &q);
        assert!(
            position_error(&got, expected) < 1e-9,
            "{file} ({source}): {:?}, expected {expected:?}",
            got.translation
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Against the vendors' real URDFs (fixtures)
// ---------------------------------------------------------------------------------------------

/// Compares our chain with the real URDF's, joint by joint name, at random configurations.
fn compare_with_reference_urdf(
    ours: &str,
    urdf: &str,
    ends: &[(&str, &str)],
    position_tolerance: f64,
    rotation_tolerance: Option<f64>,
) {
    let path = fixture(&format!("urdf/{urdf}"));
    let loaded = kinc::front::load(&path);
    assert!(
        !loaded.has_errors(),
        "{}:\n{}",
        path.display(),
        loaded.render(false)
    );
    let theirs = loaded.model.expect("a model");
    let model = robot(ours);
    let mut rng = rng(6);
    for &(base, tip) in ends {
        let our_chain = model.chain(base, tip).expect("our chain");
        let their_chain = theirs.chain(base, tip).expect("their chain");
        for _ in 0..SAMPLES {
            let q = random_configuration(&our_chain, &mut rng);
            let by_name: HashMap<&str, f64> = our_chain
                .variables
                .iter()
                .map(|v| v.name.as_str())
                .zip(q.iter().copied())
                .collect();
            let their_q: Vec<f64> = their_chain
                .variables
                .iter()
                .map(|v| by_name[v.name.as_str()])
                .collect();
            let (a, b) = (fk(&our_chain, &q), fk(&their_chain, &their_q));
            let dp = (a.translation - b.translation).norm();
            assert!(
                dp < position_tolerance,
                "{ours} {base}:{tip} at {q:?}: {dp}"
            );
            if let Some(tolerance) = rotation_tolerance {
                let dr = (a.rotation - b.rotation).abs().max();
                assert!(
                    dr < tolerance,
                    "{ours} {base}:{tip} at {q:?}: rotation {dr}"
                );
            }
        }
    }
}

#[test]
fn irb2400_matches_the_ros_industrial_urdf() {
    // robot-parameters.md (a2): "OK" = position and orientation identical to 1e-9.
    compare_with_reference_urdf(
        "irb2400.yaml",
        "abb_irb2400.urdf",
        &[("base_link", "tool0")],
        1e-9,
        Some(1e-9),
    );
}

#[test]
fn kr16_matches_the_ros_industrial_urdf() {
    compare_with_reference_urdf(
        "kr16.yaml",
        "kuka_kr16_2.urdf",
        &[("base_link", "tool0")],
        1e-9,
        Some(1e-9),
    );
}

#[test]
fn panda_matches_the_example_robot_data_urdf() {
    // robot-parameters.md: the MDH table equals panda.urdf to 1e-15 (link0 -> link8); we allow
    // 1e-12 for the summation order, and check the hand TCP too.
    compare_with_reference_urdf(
        "panda.yaml",
        "erd_panda.urdf",
        &[
            ("panda_link0", "panda_link8"),
            ("panda_link0", "panda_hand_tcp"),
        ],
        1e-12,
        Some(1e-12),
    );
}

#[test]
fn gen3_matches_the_kortex_urdf() {
    // robot-parameters.md pitfall 7: the guide's DH and the URDF agree to <= 0.7 mm.
    compare_with_reference_urdf(
        "gen3.yaml",
        "kinova_gen3_7dof_novision.urdf",
        &[("base_link", "end_effector_link")],
        0.7e-3,
        None,
    );
}

#[test]
fn rizon4_matches_the_vendor_urdf() {
    // Ours writes the URDF's rounded pi (3.141592654, 4e-10 off) exactly.
    compare_with_reference_urdf(
        "rizon4.yaml",
        "offset-wrist/rizon4.urdf",
        &[("base_link", "flange")],
        1e-9,
        Some(1e-8),
    );
}
