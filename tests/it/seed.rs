//! The seed chapter's worked figures ("Kinematic Systems", Sections 4.3–4.8 and the exercises),
//! reproduced with kinc's analysis modules; and the analysis commands' library calls on every
//! shipped robot.

use kinc::chain::Chain;
use kinc::model::Model;
use kinc::{eval, geom::Frame};
use kinc_analysis::conditioning::{Conditioning, TaskSpace, encoder_tick};
use kinc_analysis::plot::{self, EllipsoidPicture, WorkspacePicture};
use kinc_analysis::redundancy::{self, Inversion, SelfMotionEnd, SelfMotionOptions};
use kinc_analysis::vision::{self, CameraView, planar};
use kinc_analysis::workspace::{self, Options, Plane};
use kinc_tests::{random_configuration, rng, robot_files, workspace_root};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use rand::RngExt;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

fn model(name: &str) -> Model {
    let path = workspace_root().join("robots").join(format!("{name}.yaml"));
    let loaded = kinc::front::load(&path);
    assert!(!loaded.has_errors(), "{}", loaded.render(false));
    loaded.model.expect("valid robot")
}

fn chain(name: &str) -> Chain {
    model(name).main_chain().expect("main chain")
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Exercise 3 (a) and (b): the world, A, B, camera and fingertip frames as a robot file.
const EXERCISE_3: &str = r#"
name: exercise_3
links: [world]
frames:
  - {name: A, link: world, origin: {xyz: [-3, 4, 0]}}
  - {name: B, link: world, origin: {xyz: [3, 4, 0]}}
  - {name: fing, link: world, origin: {xyz: [5, 1, 0]}}
cameras:
  # W_T_cam = [[1, 0, 0, 4], [0, 0, -1, 4], [0, 1, 0, 0]]: a quarter turn about x.
  - {name: cam, link: world, origin: {xyz: [4, 4, 0], rpy: [pi/2, 0, 0]}, focal_length: 64, width: 128, height: 128}
"#;

#[test]
fn exercise_3_transforms() {
    let loaded = kinc::front::load_str("exercise_3.yaml", EXERCISE_3);
    assert!(!loaded.has_errors(), "{}", loaded.render(false));
    let model = loaded.model.expect("valid");
    let none = HashMap::new();
    // W_T_cam as the exercise gives it.
    let w_t_cam = eval::transform(&model, "world", "cam", &none).expect("frames");
    let expected = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
    assert_eq!(w_t_cam.rotation, expected);

    // (a) A_T_B = (W_T_A)⁻¹ W_T_B: a pure translation of 6 along x.
    let a_t_b = eval::transform(&model, "A", "B", &none).expect("frames");
    assert!(a_t_b.max_difference(&Frame::translation(Vector3::new(6.0, 0.0, 0.0))) < 1e-15);
    // r_B = (-1, 1.5, 0) is r_A = (5, 1.5, 0).
    let r_b = Vector3::new(-1.0, 1.5, 0.0);
    let r_a = vision::locate(&model, &r_b, "B", "A", &none).expect("frames");
    assert!((r_a - Vector3::new(5.0, 1.5, 0.0)).norm() < 1e-15, "{r_a}");

    // (b) cam_T_fing = (W_T_cam)⁻¹ W_T_fing.
    let cam_t_fing = eval::transform(&model, "cam", "fing", &none).expect("frames");
    let expected = Frame::new(
        Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0),
        Vector3::new(1.0, 0.0, 3.0),
    );
    assert!(
        cam_t_fing.max_difference(&expected) < 1e-15,
        "{cam_t_fing:?}"
    );
    // The fingertip in camera coordinates: (1, 0, 3).
    let tip = vision::locate(&model, &Vector3::zeros(), "fing", "cam", &none).expect("frames");
    assert!((tip - Vector3::new(1.0, 0.0, 3.0)).norm() < 1e-15);
    // It is 1 m in front of the pinhole and 3 m "up" the image: v = -f·z/x = -192 px, off the
    // 128-pixel image.
    let view = CameraView::new(&model, "cam", "world", &none).expect("camera");
    let pixel = view.project(&w_t_cam.apply(&tip)).expect("in front");
    assert!(close(pixel.u, 0.0, 1e-12) && close(pixel.v, -192.0, 1e-12));
    assert!(!view.sees(pixel));
}

#[test]
fn exercise_5_planar_2r_eigenvalues_torques_and_inverse() {
    let chain = chain("planar_2r");
    // JJᵀ at θ = (π/4, π/2), l1 = l2 = 1: eigenvalues (3 ± √5)/2.
    let q = [FRAC_PI_4, FRAC_PI_2];
    let c = Conditioning::at(&chain, &q, TaskSpace::default_for(&chain)).expect("ok");
    assert_eq!(c.rows(), 2, "planar chains default to the planar task");
    let s5 = 5f64.sqrt();
    assert!(close(c.eigenvalues[0], (3.0 + s5) / 2.0, 1e-12)); // 2.618034
    assert!(close(c.eigenvalues[1], (3.0 - s5) / 2.0, 1e-12)); // 0.381966
    // JJᵀ = [[5/2, 1/2], [1/2, 1/2]]; its major eigenvector is (1, √5 − 2) normalised.
    let major = DVector::from_vec(vec![1.0, s5 - 2.0]).normalize();
    assert!((c.eigenvectors.column(0) - &major).norm() < 1e-12);
    assert!(close(c.manipulability(), 1.0, 1e-12)); // l1 l2 sin θ2, Eq. 4.18

    let mut r = rng(405);
    for _ in 0..50 {
        let q = random_configuration(&chain, &mut r);
        let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
        let (s2, s12) = (q[1].sin(), (q[0] + q[1]).sin());
        let c = Conditioning::at(&chain, &q, TaskSpace::Planar).expect("ok");
        // 5(a)ii: τ for 1 N in -y is -(row y of J) = (-(l1c1 + l2c12), -l2c12).
        let tau = c.joint_torques(&[0.0, -1.0]).expect("two rows");
        assert!(close(tau[0], -(c1 + c12), 1e-12) && close(tau[1], -c12, 1e-12));
        // 5(a)i and Eq. 4.19: θ̇ = J⁻¹[1, 0]ᵀ = [l2c12, -l1c1 - l2c12] / (l1 l2 s2).
        if s2.abs() > 0.05 {
            let inverse = redundancy::right_pseudoinverse(&c.jacobian).expect("regular");
            let qdot = inverse * DVector::from_vec(vec![1.0, 0.0]);
            assert!(close(qdot[0], c12 / s2, 1e-9) && close(qdot[1], -(c1 + c12) / s2, 1e-9));
        }
        assert!(close(c.manipulability(), s2.abs(), 1e-12));
        // Eq. 4.17, row x of J: (-(l1s1 + l2s12), -l2s12).
        let (s1, jx) = (q[0].sin(), c.jacobian.row(0));
        assert!(close(jx[0], -(s1 + s12), 1e-12) && close(jx[1], -s12, 1e-12));
    }
}

#[test]
fn eight_bit_encoder_resolution() {
    // Section 4.7.2: 2π/2⁸ rad per tick, mapped to √λᵢ · 2π/256 m along the eigenvectors.
    let tick = encoder_tick(8);
    assert!(close(tick, 2.0 * PI / 256.0, 1e-18));
    let c = Conditioning::at(
        &chain("planar_2r"),
        &[FRAC_PI_4, FRAC_PI_2],
        TaskSpace::Planar,
    )
    .expect("ok");
    let res = c.encoder_resolution(tick);
    let s5 = 5f64.sqrt();
    assert!(close(
        res[0].length,
        ((3.0 + s5) / 2.0).sqrt() * tick,
        1e-15
    )); // 0.039713 m
    assert!(close(
        res[1].length,
        ((3.0 - s5) / 2.0).sqrt() * tick,
        1e-15
    )); // 0.015169 m
}

#[test]
fn velocity_ellipse_picture_matches_exercise_5() {
    let chain = chain("planar_2r");
    let poses = [vec![FRAC_PI_4, FRAC_PI_2]];
    let text = plot::ellipsoid_figure(&EllipsoidPicture {
        title: "exercise 5".into(),
        chain: &chain,
        task: TaskSpace::Planar,
        plane: Plane::Xy,
        poses: &poses,
    })
    .expect("figure");
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let velocity = doc
        .descendants()
        .find(|n| n.has_tag_name("ellipse") && n.attribute("class") == Some("velocity"))
        .expect("a velocity ellipse");
    let number = |name: &str| -> f64 {
        velocity
            .attribute(name)
            .and_then(|v| v.parse().ok())
            .expect("numeric attribute")
    };
    // Semi-axes in the ratio √λ1 : √λ2 = 1.618 : 0.618, the major axis (1, √5 − 2) at
    // atan(√5 − 2) = 13.28° above x (SVG turns clockwise, so -13.28).
    let ratio = number("rx") / number("ry");
    assert!(close(ratio, 2.618034, 0.02), "{ratio}");
    let transform = velocity.attribute("transform").expect("rotation");
    let angle: f64 = transform
        .trim_start_matches("rotate(")
        .split(' ')
        .next()
        .and_then(|a| a.parse().ok())
        .expect("angle");
    assert!(
        close(angle, -(5f64.sqrt() - 2.0).atan().to_degrees(), 0.01),
        "{angle}"
    );
}

#[test]
fn three_r_null_space_is_equation_4_27() {
    let chain = chain("planar_3r");
    let mut r = rng(427);
    for _ in 0..100 {
        let q = random_configuration(&chain, &mut r);
        let j = TaskSpace::Planar
            .select(&eval::jacobian(&chain, &q))
            .expect("6 rows");
        let null = redundancy::null_space(&j);
        let (s2, s3, s23) = (q[1].sin(), q[2].sin(), (q[1] + q[2]).sin());
        // Eq. 4.27 with l1 = l2 = l3 = 1.
        let seed = DVector::from_vec(vec![s3, -s3 - s23, s2 + s23]);
        if seed.norm() < 1e-3 {
            continue; // a singular configuration: the formula vanishes
        }
        assert_eq!(null.ncols(), 1);
        let cosine = null.column(0).dot(&seed.normalize());
        assert!(close(cosine.abs(), 1.0, 1e-10), "{q:?}: {cosine}");
        assert!((&j * &seed).norm() < 1e-12);
    }
}

#[test]
fn three_r_self_motion_manifold_of_figure_4_25() {
    // Figure 4.25: l1 = l2 = l3 = 1 with the endpoint fixed at (-1, √2). Start from the
    // configuration whose last link points straight up (φ = π/2), by planar 2R inverse
    // kinematics of the wrist (Eqs. 4.6–4.11).
    let chain = chain("planar_3r");
    let target = (-1.0, 2f64.sqrt());
    let phi = FRAC_PI_2;
    let (wx, wy) = (target.0 - phi.cos(), target.1 - phi.sin());
    let c2: f64 = (wx * wx + wy * wy - 2.0) / 2.0;
    let t2 = c2.acos();
    let t1 = wy.atan2(wx) - t2.sin().atan2(1.0 + c2);
    let q0 = [t1, t2, phi - t1 - t2];
    let tip = eval::fk(&chain, &q0).translation;
    assert!(close(tip.x, target.0, 1e-12) && close(tip.y, target.1, 1e-12));

    let path =
        redundancy::self_motion(&chain, &q0, TaskSpace::Planar, SelfMotionOptions::default())
            .expect("redundant");
    assert_eq!(path.end, SelfMotionEnd::Closed);
    assert!(path.configurations.len() > 100);
    assert!(path.max_error < 1e-9);
    let mut orientations = Vec::new();
    for q in &path.configurations {
        let p = eval::fk(&chain, q).translation;
        assert!(close(p.x, target.0, 1e-9) && close(p.y, target.1, 1e-9));
        orientations.push(q.iter().sum::<f64>());
    }
    // The wrist stays within l1 + l2 = 2 of the shoulder, so the last link sweeps the arc of
    // orientations where |target − (cos φ, sin φ)| ≤ 2, and the loop covers it back and forth.
    let (lo, hi) = orientations
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &o| {
            (a.min(o), b.max(o))
        });
    let reachable = |o: f64| (target.0 - o.cos()).hypot(target.1 - o.sin()) <= 2.0 + 1e-9;
    assert!(reachable(lo) && reachable(hi));
    assert!(!reachable(lo - 0.05) && !reachable(hi + 0.05), "{lo} {hi}");
    // The endpoint drift, evaluated afresh by forward kinematics, and the figure's poses.
    assert!(path.drift(&chain, TaskSpace::Planar) < 1e-9);
    let svg = plot::self_motion_figure(&plot::SelfMotionPicture {
        title: "Figure 4.25".into(),
        chain: &chain,
        path: &path,
        plane: Plane::Xy,
        poses: 10,
    });
    check_svg(
        &svg,
        "polyline",
        10 + 2,
        "10 arms and the traces of the 2 elbows",
    );
}

#[test]
fn equations_4_18_and_4_19_determinant_and_inverse_velocity() {
    let chain = chain("planar_2r");
    let mut r = rng(419);
    for _ in 0..100 {
        let q = random_configuration(&chain, &mut r);
        let (c1, c12, s2) = (q[0].cos(), (q[0] + q[1]).cos(), q[1].sin());
        let c = Conditioning::at(&chain, &q, TaskSpace::Planar).expect("ok");
        // Eq. 4.18: det J = l1 l2 s2, signed: positive with the elbow bent one way.
        let det = c.determinant().expect("square");
        assert!(close(det, s2, 1e-12), "{q:?}: {det}");
        assert!(close(c.manipulability(), det.abs(), 1e-15));
        // Eq. 4.19: θ̇ = J⁻¹[1, 0]ᵀ = [l2c12, -l1c1 - l2c12] / (l1 l2 s2).
        let v = redundancy::joint_velocity(&c.jacobian, &[1.0, 0.0]).expect("finite");
        if s2.abs() > 0.05 {
            assert_eq!(v.inversion, Inversion::Inverse);
            assert!(close(v.qdot[0], c12 / s2, 1e-9) && close(v.qdot[1], -(c1 + c12) / s2, 1e-9));
            assert!(close(v.achieved[0], 1.0, 1e-9) && close(v.achieved[1], 0.0, 1e-9));
        }
    }
    // Fully extended (θ2 = 0) J⁻¹ does not exist and Eq. 4.19 asks for infinite joint speeds;
    // the damped pseudoinverse stays bounded and makes only the part of v the arm can make.
    let c = Conditioning::at(&chain, &[0.0, 0.0], TaskSpace::Planar).expect("ok");
    assert_eq!(c.determinant(), Some(0.0));
    let v = redundancy::joint_velocity(&c.jacobian, &[0.0, 1.0]).expect("finite");
    assert!(matches!(v.inversion, Inversion::Damped { .. }));
    assert!(v.qdot.iter().all(|x| x.is_finite() && x.abs() < 1.0));
    assert!(close(v.achieved[1], 1.0, 1e-3));
    let radial = redundancy::joint_velocity(&c.jacobian, &[-1.0, 0.0]).expect("finite");
    assert!(
        radial.qdot.norm() < 1e-12,
        "no joint velocity withdraws the extended arm"
    );
}

#[test]
fn exercise_10_gaze_right_pseudoinverse() {
    // θ_gaze = θ_base + θ_eye: J = [1 1] over (θ_base, θ_eye), J# = [1/2, 1/2]ᵀ. Roger's
    // world → left eye chain has the base's x and y as well, which do not turn the gaze.
    let model = model("roger");
    let eye = model.chain("world", "left_eye").expect("chain");
    let names: Vec<&str> = eye.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "mobile_base_x",
            "mobile_base_y",
            "mobile_base_theta",
            "left_eye_pan"
        ]
    );
    let gaze: TaskSpace = "gaze".parse().expect("a task");
    let mut r = rng(10);
    for _ in 0..20 {
        let q = random_configuration(&eye, &mut r);
        let c = Conditioning::at(&eye, &q, gaze).expect("ok");
        assert_eq!(c.jacobian.shape(), (1, 4));
        assert!(
            (&c.jacobian - DMatrix::from_row_slice(1, 4, &[0.0, 0.0, 1.0, 1.0])).norm() < 1e-12
        );
        assert_eq!(c.rank, 1);
        assert!(c.is_redundant() && !c.is_singular());
        let pinv = redundancy::right_pseudoinverse(&c.jacobian).expect("full rank");
        assert!((pinv - DMatrix::from_column_slice(4, 1, &[0.0, 0.0, 0.5, 0.5])).norm() < 1e-12);
        let dq = redundancy::joint_velocity(&c.jacobian, &[0.2]).expect("finite");
        assert_eq!(dq.inversion, Inversion::RightPseudoinverse);
        assert!(close(dq.qdot[2], 0.1, 1e-12) && close(dq.qdot[3], 0.1, 1e-12));
    }
    // Rows chosen by name: x,y is the planar task; on the 3R arm J# = Jᵀ(JJᵀ)⁻¹ by the formula.
    assert_eq!("x,y".parse::<TaskSpace>(), Ok(TaskSpace::Planar));
    let three = chain("planar_3r");
    let q = [0.4, 1.1, -0.7];
    let c = Conditioning::at(&three, &q, "x,y".parse().expect("rows")).expect("ok");
    let j = &c.jacobian;
    let formula = j.transpose() * (j * j.transpose()).try_inverse().expect("regular");
    let pinv = redundancy::right_pseudoinverse(j).expect("full rank");
    assert!((pinv - formula).norm() < 1e-12);
    assert!(c.is_redundant());
}

#[test]
fn equation_4_27_is_not_a_unit_vector() {
    // The chapter asks for θ̇ᵀθ̇ = 1, but its Eq. 4.27 is the cross product of the rows of J:
    // its length is √det(JJᵀ). kinc's null space is the unit vector along it.
    let chain = chain("planar_3r");
    let q = [0.4f64, 1.1, -0.7];
    let (s2, s3, s23) = (q[1].sin(), q[2].sin(), (q[1] + q[2]).sin());
    let printed = DVector::from_vec(vec![s3, -s3 - s23, s2 + s23]);
    let j = TaskSpace::Planar
        .select(&eval::jacobian(&chain, &q))
        .expect("6 rows");
    let det = (&j * j.transpose()).determinant();
    assert!(close(printed.norm(), det.sqrt(), 1e-12));
    assert!(close(printed.norm(), 1.456002, 1e-6));
    let null = redundancy::null_space(&j);
    assert!(close(null.column(0).norm(), 1.0, 1e-12));
    assert!(close(
        null.column(0).dot(&printed).abs(),
        printed.norm(),
        1e-12
    ));
}

#[test]
fn figure_4_12_needs_atan2() {
    // Figure 4.12 as printed, with tan⁻¹(y/x), for the target (−1, −1): the arm lands at (1, 1).
    let chain = chain("planar_2r");
    let (x, y) = (-1.0f64, -1.0f64);
    let c2 = (x * x + y * y - 2.0) / 2.0;
    let s2 = (1.0 - c2 * c2).sqrt();
    let t2 = s2.atan2(c2);
    let alpha = s2.atan2(1.0 + c2);
    let printed = [(y / x).atan() - alpha, t2];
    let tip = eval::fk(&chain, &printed).translation;
    assert!(close(tip.x, 1.0, 1e-12) && close(tip.y, 1.0, 1e-12));
    // kinc's planar-RR class uses atan2: both of its solutions reach (−1, −1).
    let compiled = kinc::compile::CompiledChain::new(chain);
    let target = Frame::translation(Vector3::new(x, y, 0.0));
    let solutions = compiled.solver().solve(&target, None);
    assert_eq!(solutions.len(), 2);
    for s in &solutions {
        let tip = eval::fk(&compiled.chain, &s.q).translation;
        assert!(
            close(tip.x, x, 1e-12) && close(tip.y, y, 1e-12),
            "{:?}",
            s.q
        );
    }
}

#[test]
fn roger_pixel_error_bound() {
    // Section 4.7.3: f = 64 px, 1-pixel features: k = atan(1/64), printed as 0.01562379 rad.
    // The seed's last digit is off: atan(1/64) = 1/64 − 1/(3·64³) + … = 0.0156237286; the two
    // agree to 7 decimals (6e-8 apart).
    let model = model("roger");
    let f = model.robot().cameras[0].focal_length;
    let k = vision::pixel_error_bound(f, 1.0);
    assert!(close(k, 0.01562379, 1e-7), "{k}");
    assert_eq!(format!("{k:.7}"), "0.0156237");
    let series = 1.0 / 64.0 - 1.0 / (3.0 * 64f64.powi(3)) + 1.0 / (5.0 * 64f64.powi(5));
    assert!(close(k, series, 1e-13));
}

#[test]
fn stereo_round_trips() {
    for (name, reference, joints) in [
        ("stereo_head", "head", ["left_pan", "right_pan"]),
        ("roger", "base", ["left_eye_pan", "right_eye_pan"]),
    ] {
        let model = model(name);
        let d = 0.08;
        let mut r = rng(413);
        let mut tested = 0;
        while tested < 200 {
            let pans = [r.random_range(-0.6..0.6), r.random_range(-0.6..0.6)];
            let q = HashMap::from([
                (joints[0].to_string(), pans[0]),
                (joints[1].to_string(), pans[1]),
            ]);
            let l = CameraView::new(&model, "left_camera", reference, &q).expect("camera");
            let rt = CameraView::new(&model, "right_camera", reference, &q).expect("camera");
            let p = Vector3::new(r.random_range(0.2..3.0), r.random_range(-1.0..1.0), 0.0);
            let (Ok(ul), Ok(ur)) = (l.project(&p), rt.project(&p)) else {
                continue;
            };
            if !(l.sees(ul) && rt.sees(ur)) {
                continue;
            }
            tested += 1;
            let found = vision::triangulate(&l, ul, &rt, ur).expect("converging rays");
            assert!(
                (found.point - p).norm() < 1e-9 * p.norm().max(1.0),
                "{name}: {found:?} {p}"
            );
            // Eq. 4.13 with γ = θ + φ (pan axes through the pinholes).
            let gl = pans[0] + l.angles(ul).0;
            let gr = pans[1] + rt.angles(ur).0;
            let seed = planar::triangulate(d, gl, gr).expect("converging");
            assert!((seed - p.xy()).norm() < 1e-9, "{name}: {seed} {p}");
            // Eq. 4.24 against the numeric oculomotor Jacobian.
            let j = vision::oculomotor_jacobian(&l, ul, &rt, ur).expect("converging");
            let js = planar::oculomotor_jacobian(d, gl, gr).expect("converging");
            assert!(
                (j.fixed_view::<2, 2>(0, 0) - js).abs().max() < 1e-5 * js.abs().max().max(1.0),
                "{name}: {j} {js}"
            );
        }
        // Eq. 4.12, parallel gaze: x = 2df / (u_L − u_R).
        let q = HashMap::from([(joints[0].to_string(), 0.0), (joints[1].to_string(), 0.0)]);
        let l = CameraView::new(&model, "left_camera", reference, &q).expect("camera");
        let rt = CameraView::new(&model, "right_camera", reference, &q).expect("camera");
        let p = Vector3::new(1.3, 0.2, 0.0);
        let (ul, ur) = (
            l.project(&p).expect("front"),
            rt.project(&p).expect("front"),
        );
        let x = planar::range_from_disparity(d, 64.0, ul.u, ur.u).expect("disparity");
        assert!(close(x, 1.3, 1e-12));
    }
}

#[test]
fn roger_localizability_is_poorest_in_range() {
    // Section 4.7.3 / Figure 4.23: lateral error is small, radial error large; axes k·√λ.
    let model = model("roger");
    let q = HashMap::new();
    let l = CameraView::new(&model, "left_camera", "base", &q).expect("camera");
    let r = CameraView::new(&model, "right_camera", "base", &q).expect("camera");
    let p = Vector3::new(0.8, 0.0, 0.0);
    let (ul, ur) = (l.project(&p).expect("front"), r.project(&p).expect("front"));
    let e = vision::localizability(&l, ul, &r, ur, 1.0).expect("converging");
    assert!(close(e.k, (1.0f64 / 64.0).atan(), 1e-15));
    assert!(
        e.axes[0].direction[0].abs() > 0.999,
        "the long axis is the range"
    );
    assert!(e.axes[0].length > 5.0 * e.axes[1].length);
    let (gl, gr) = planar::gammas(0.08, p.x, p.y);
    let js = planar::oculomotor_jacobian(0.08, gl, gr).expect("converging");
    let seed = Conditioning::new(&DMatrix::from_column_slice(2, 2, js.as_slice())).expect("ok");
    assert!(close(
        e.axes[0].length,
        e.k * seed.eigenvalues[0].sqrt(),
        1e-6 * e.axes[0].length
    ));
    // Nearer and straight ahead the ellipse is rounder ("closest to the eyes ... maximised").
    let near = Vector3::new(0.12, 0.0, 0.0);
    let (nl, nr) = (
        l.project(&near).expect("front"),
        r.project(&near).expect("front"),
    );
    let en = vision::localizability(&l, nl, &r, nr, 1.0).expect("converging");
    assert!(en.axes[0].length / en.axes[1].length < e.axes[0].length / e.axes[1].length);
}

#[test]
fn figure_4_8_workspace_of_the_planar_2r_arm() {
    let chain = chain("planar_2r");
    let ws = workspace::dexterous_planar(
        &chain,
        &Options {
            samples: 40_000,
            seed: 48,
        },
        30,
        8,
    )
    .expect("planar");
    // The disk of radius l1 + l2 = 2 is reachable; dexterity only at the shoulder.
    assert!(ws.reachable.contains(1.2, -1.2) && ws.reachable.contains(0.0, 1.9));
    assert!(!ws.reachable.contains(1.6, 1.6)); // 2.26 m out
    assert!(ws.dexterous.contains(0.0, 0.0));
    assert_eq!(ws.dexterous.count(), 1);
    // The darker region: the human shoulder/elbow ranges −π/4 ≤ θ1 ≤ 5π/4, 0 ≤ θ2 ≤ π.
    // With the elbow bent one way only, θ1 = α − θ2/2 for a point at bearing α, so the arm
    // reaches up (α = π/2) but not straight down (α = −π/2, beyond θ1 ≥ −π/4).
    let human = workspace::with_ranges(
        &chain,
        &[
            ("shoulder", -FRAC_PI_4, 5.0 * FRAC_PI_4),
            ("elbow", 0.0, PI),
        ],
    )
    .expect("joints exist");
    let options = Options {
        samples: 40_000,
        seed: 48,
    };
    let limited = ws.reachable.with_points(
        workspace::reachable(&human, &options)
            .expect("sampled")
            .points
            .iter()
            .map(|p| [p.x, p.y]),
    );
    assert!(limited.contains(0.0, 1.9) && limited.contains(1.2, 0.5));
    assert!(!limited.contains(0.0, -1.9) && !limited.contains(0.3, -1.6));
    // At every distance the shoulder's 3π/2 range sweeps three quarters of the circle: the
    // region is 3/4 of the disk (up to the cells on the rims).
    let ratio = limited.area() / ws.reachable.area();
    assert!((ratio - 0.75).abs() < 0.05, "{ratio}");
    let picture = plot::workspace_figure(&WorkspacePicture {
        title: "Figure 4.8".into(),
        chain: &chain,
        reachable: &ws.reachable,
        limited: Some((&limited, "human shoulder and elbow ranges".into())),
        dexterous: Some(&ws.dexterous),
        poses: &workspace::spread_configurations(&human, 3),
    });
    assert!(picture.contains("class=\"limited\"") && picture.contains("human shoulder"));
}

/// The figures of `c` against their definitions, from an SVD of its Jacobian computed here:
/// the eigenvalues of JJᵀ are the squared singular values (zero past the rank), with unit
/// eigenvectors; the manipulability is their product's square root (Eq. 4.18); the velocity
/// ellipsoid's half-lengths are √λ and the force ellipsoid's 1/√λ, infinite where λ = 0
/// (Eq. 4.22).
fn check_conditioning(c: &Conditioning, what: &str) {
    let (m, n) = c.jacobian.shape();
    let mut sigma: Vec<f64> = c
        .jacobian
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    sigma.sort_by(|a, b| b.total_cmp(a));
    sigma.resize(m, 0.0);
    let scale = 1.0 + sigma[0] * sigma[0];
    let jjt = &c.jacobian * c.jacobian.transpose();
    assert_eq!(c.eigenvalues.len(), m, "{what}");
    for (i, &lambda) in c.eigenvalues.iter().enumerate() {
        assert!(
            (lambda - sigma[i] * sigma[i]).abs() < 1e-9 * scale,
            "{what}: λ{i} = {lambda}, σ{i}² = {}",
            sigma[i] * sigma[i]
        );
        let v = c.eigenvectors.column(i);
        assert!((v.norm() - 1.0).abs() < 1e-9, "{what}: eigenvector {i}");
        assert!(
            (&jjt * v - v * lambda).norm() < 1e-9 * scale,
            "{what}: eigenvector {i} of λ = {lambda}"
        );
    }
    let expected = if m <= n { sigma.iter().product() } else { 0.0 };
    assert!(
        (c.manipulability() - expected).abs() < 1e-9 * (1.0 + expected),
        "{what}: manipulability {} vs {expected}",
        c.manipulability()
    );
    let (velocity, force) = (c.velocity_ellipsoid(), c.force_ellipsoid());
    for (i, (v, f)) in velocity.iter().zip(&force).enumerate() {
        let lambda = c.eigenvalues[i];
        assert!(
            (v.length - lambda.sqrt()).abs() < 1e-12 * scale,
            "{what}: velocity axis {i}"
        );
        if lambda > 0.0 {
            assert!(
                (f.length * v.length - 1.0).abs() < 1e-9,
                "{what}: force axis {i}"
            );
        } else {
            assert_eq!(f.length, f64::INFINITY, "{what}: force axis {i} at λ = 0");
        }
    }
}

/// What `kinc analyze`, `kinc workspace` and `kinc ellipsoids` compute, on every principal
/// chain of every shipped robot: figures equal to their definitions and well-formed pictures.
#[test]
fn analysis_commands_work_on_every_shipped_robot() {
    let mut r = rng(2024);
    let mut chains = 0;
    for file in robot_files() {
        let loaded = kinc::front::load(&file);
        let model = loaded.model.expect("shipped robots are valid");
        let name = file.display();
        for chain in model.principal_chains() {
            if chain.dof() == 0 {
                continue;
            }
            chains += 1;
            // analyze
            let q = random_configuration(&chain, &mut r);
            let task = TaskSpace::default_for(&chain);
            let c = Conditioning::at(&chain, &q, task).expect("analysable");
            check_conditioning(&c, &format!("{name} {}", chain.label()));
            let null = redundancy::null_space(&c.jacobian);
            assert!(
                (&c.jacobian * &null).norm() < 1e-9,
                "{name} {}",
                chain.label()
            );

            // workspace
            let ws = workspace::reachable(
                &chain,
                &Options {
                    samples: 300,
                    seed: 1,
                },
            )
            .expect("sampled");
            let plane = Plane::default_for(&chain);
            let grid = ws.grid(plane, 40);
            let poses = workspace::spread_configurations(&chain, 3);
            let picture = plot::workspace_figure(&WorkspacePicture {
                title: format!("{} {}", model.name(), chain.label()),
                chain: &chain,
                reachable: &grid,
                limited: None,
                dexterous: None,
                poses: &poses,
            });
            check_svg(&picture, "polyline", 3, &format!("{name} workspace"));
            assert!(picture.contains("class=\"reachable\""));

            // ellipsoids
            let task = if task == TaskSpace::Planar {
                TaskSpace::Planar
            } else {
                TaskSpace::Position
            };
            let plane = if task == TaskSpace::Planar {
                Plane::Xy
            } else {
                plane
            };
            let picture = plot::ellipsoid_figure(&EllipsoidPicture {
                title: format!("{} {}", model.name(), chain.label()),
                chain: &chain,
                task,
                plane,
                poses: &poses,
            })
            .expect("drawn");
            check_svg(&picture, "ellipse", 6, &format!("{name} ellipsoids"));
        }
    }
    assert!(chains >= 37, "{chains}");
}

fn check_svg(text: &str, element: &str, count: usize, what: &str) {
    let doc = roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("{what}: {e}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg", "{what}");
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.w3.org/2000/svg"),
        "{what}"
    );
    let found = doc
        .descendants()
        .filter(|n| n.has_tag_name(element))
        .count();
    assert_eq!(found, count, "{what}: <{element}>");
    assert!(
        doc.descendants().any(|n| n.has_tag_name("text")),
        "{what}: axes"
    );
    assert!(!text.contains("NaN"), "{what}");
}
