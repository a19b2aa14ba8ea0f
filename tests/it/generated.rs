//! Generated FK, link frames and Jacobians against the numeric evaluator, for every chain of
//! every shipped robot.

use kinc::geom::Frame;
use kinc_runtime::InverseKinematics;
use kinc_tests::{ChainVisitor, random_configuration, rng, workspace_root};

/// Random configurations per chain.
const CONFIGURATIONS: usize = 1000;
/// Largest allowed difference between generated code and the evaluator (m, dimensionless).
const TOLERANCE: f64 = 1e-12;

fn max_matrix_difference(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[derive(Default)]
struct NumericCheck {
    chains: usize,
    failures: Vec<String>,
}

impl NumericCheck {
    fn fail(&mut self, what: String) {
        if self.failures.len() < 20 {
            self.failures.push(what);
        }
    }
}

impl ChainVisitor for NumericCheck {
    fn visit<K: InverseKinematics<N>, const N: usize>(&mut self, robot_file: &str) {
        self.chains += 1;
        let model = kinc::front::load(workspace_root().join(robot_file))
            .model
            .expect("valid robot");
        let chain = model.chain(K::BASE, K::TIP).expect("chain exists");
        let label = format!("{robot_file} {}:{}", K::BASE, K::TIP);
        let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(K::JOINT_NAMES.as_slice(), names.as_slice(), "{label}");
        let mut random = rng(robot_file.len() as u64 * 7919 + K::TIP.len() as u64);
        let mut batch_in = Vec::new();
        for step in 0..CONFIGURATIONS {
            let q: [f64; N] = match random_configuration(&chain, &mut random).try_into() {
                Ok(q) => q,
                Err(_) => panic!("{label}: wrong number of variables"),
            };
            let expected = kinc::eval::fk(&chain, &q).to_matrix();
            let got = K::fk_matrix(&q);
            let d = max_matrix_difference(&expected, &got);
            if d > TOLERANCE {
                self.fail(format!("{label}: fk differs by {d:e} at {q:?}"));
            }
            let iso = Frame::from_isometry(&K::fk(&q)).to_matrix();
            if max_matrix_difference(&iso, &got) > TOLERANCE {
                self.fail(format!(
                    "{label}: fk isometry differs from fk_matrix at {q:?}"
                ));
            }
            let frames = kinc::eval::link_frames(&chain, &q);
            let generated = K::link_frames(&q);
            if frames.len() != generated.as_ref().len() {
                self.fail(format!(
                    "{label}: {} link frames, expected {}",
                    generated.as_ref().len(),
                    frames.len()
                ));
            }
            for (e, g) in frames.iter().zip(generated.as_ref()) {
                let d = max_matrix_difference(&e.to_matrix(), g);
                if d > TOLERANCE {
                    self.fail(format!("{label}: link frame differs by {d:e} at {q:?}"));
                }
            }
            let j = K::jacobian(&q);
            let je = kinc::eval::jacobian(&chain, &q);
            let d = (0..6)
                .flat_map(|r| (0..N).map(move |c| (r, c)))
                .map(|(r, c)| (j[(r, c)] - je[(r, c)]).abs())
                .fold(0.0, f64::max);
            if d > TOLERANCE {
                self.fail(format!(
                    "{label}: jacobian differs from the evaluator by {d:e} at {q:?}"
                ));
            }
            if step % 10 == 0 {
                let jd = kinc::eval::jacobian_by_differences(&chain, &q, 1e-6);
                let d = (0..6)
                    .flat_map(|r| (0..N).map(move |c| (r, c)))
                    .map(|(r, c)| (j[(r, c)] - jd[(r, c)]).abs())
                    .fold(0.0, f64::max);
                if d > 1e-7 {
                    self.fail(format!(
                        "{label}: jacobian differs from finite differences by {d:e} at {q:?}"
                    ));
                }
            }
            if step < 37 {
                batch_in.push(q);
            }
        }
        let mut batch_out = vec![[[0.0; 4]; 4]; batch_in.len()];
        K::fk_batch(&batch_in, &mut batch_out);
        for (q, pose) in batch_in.iter().zip(&batch_out) {
            let d = max_matrix_difference(pose, &K::fk_matrix(q));
            if d > TOLERANCE {
                self.fail(format!(
                    "{label}: fk_batch differs from fk_matrix by {d:e} at {q:?}"
                ));
            }
        }
    }
}

#[test]
fn generated_kinematics_equal_the_evaluator() {
    let mut check = NumericCheck::default();
    kinc_tests::robots::visit_all(&mut check);
    assert!(
        check.chains >= 30,
        "only {} chains were generated",
        check.chains
    );
    assert!(check.failures.is_empty(), "{}", check.failures.join("\n"));
}

/// The generated constants of a few robots against their robot files' published numbers, typed
/// here from `shared/reference/robot-parameters.md` (UR5e: UR's joint_limits.yaml, ±360°,
/// 180°/s, 150/28 N·m; Panda: Franka's control-parameters-joint-panda.csv), not read back
/// through kinc.
#[test]
fn generated_constants_equal_the_published_limits_task_and_relations() {
    use kinc_runtime::ik::Task;
    use kinc_tests::robots::{panda::Panda, ur5e::Ur5e, xarm6::Xarm6};
    use std::f64::consts::PI;
    let deg = PI / 180.0;
    let close = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    };
    let some = |v: &[Option<f64>]| -> Vec<f64> {
        v.iter().map(|x| x.expect("a published value")).collect()
    };

    assert!(close(&Ur5e::LOWER, &[-2.0 * PI; 6]) && close(&Ur5e::UPPER, &[2.0 * PI; 6]));
    assert!(close(&some(&Ur5e::VELOCITY), &[180.0 * deg; 6]));
    assert!(close(
        &some(&Ur5e::EFFORT),
        &[150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
    ));
    assert_eq!(Ur5e::TASK, Task::POSE);
    assert_eq!(Ur5e::IK_CLASS, "three-parallel");
    assert_eq!(Ur5e::IK_REASON, "");
    // Joints 5 and 6 meet at (a2 + a3, d4, d1 − d5) in base_link (UR's base turned by π).
    assert!(
        Ur5e::IK_RELATIONS.contains(
            "joints 2 (shoulder_lift_joint), 3 (elbow_joint), 4 (wrist_1_joint) are parallel"
        ) && Ur5e::IK_RELATIONS.contains(
            "joints 5 (wrist_2_joint), 6 (wrist_3_joint) meet at [0.8172, 0.1333, 0.0628]"
        ),
        "{}",
        Ur5e::IK_RELATIONS
    );

    let panda_upper = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
    let panda_lower = [
        -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973,
    ];
    assert!(close(&Panda::LOWER, &panda_lower) && close(&Panda::UPPER, &panda_upper));
    assert!(close(
        &some(&Panda::VELOCITY),
        &[2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
    ));
    assert!(close(
        &some(&Panda::EFFORT),
        &[87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]
    ));
    assert_eq!(Panda::TASK, Task::POSE);
    assert_eq!(
        Panda::FREE_JOINT,
        Some(6),
        "the Panda's last joint is the caller's"
    );

    // xArm 6 (offset wrist): no closed form, a 1-D search.
    assert_eq!(Xarm6::IK_CLASS, "search/offset-wrist/reversed");
    assert_eq!(Xarm6::IK_METHOD, "search");
}
