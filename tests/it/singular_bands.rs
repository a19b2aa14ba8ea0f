//! IK at and near singularities, poses built deliberately in the bands where closed forms lose
//! precision: a wrist joint at `±{0, 1e-12, …, 1e-6}`, the wrist centre `1e-12…1e-3` m off axis
//! 1 (shoulder singularity), the elbow at or near full stretch. Both the interpreter and the
//! generated code must solve every pose, every solution must be exact by FK, and at poses that
//! are not exactly singular the source configuration must be among the solutions (up to what
//! the conditioning allows: a joint pair that is nearly aligned is determined only to
//! `ε / σ_min`).

use kinc::chain::Chain;
use kinc_runtime::InverseKinematics;
use kinc_tests::{ChainVisitor, conditioning, random_configuration, rng, workspace_root};
use nalgebra::Vector3;

/// The arms probed, with the index of their wrist joint (the one whose zero aligns two axes).
const ARMS: [(&str, usize); 7] = [
    ("robots/ur5e.yaml", 4),
    ("robots/irb2400.yaml", 4),
    ("robots/puma560.yaml", 4),
    ("robots/iiwa14.yaml", 5),
    ("robots/gen3.yaml", 5),
    // The search classes: joint 5 at 0 turns the xArm's axes 4 and 6 parallel, joint 6 at 0
    // the Rizon's 5 and 7.
    ("robots/xarm6.yaml", 4),
    ("robots/rizon4.yaml", 5),
];
/// Distances from the singularity: joint angles (rad) for the wrist and elbow bands.
const ANGLE_BANDS: [f64; 7] = [0.0, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6];
/// Distances of the wrist centre from axis 1 (m).
const OFFSET_BANDS: [f64; 7] = [0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3];
/// Random configurations per band value and sign.
const POSES: usize = 30;
/// Poses (interpreter and generated counted apart) still lost in the known gaps named in the
/// test: 26 in the Gen3's shoulder band (was 1385 (135 empty, 1250 missed) before subproblems
/// resolved near-degenerate cases, 75 before a subproblem that every angle solves tried more
/// than one representative, and 65 before flagged candidates that stalled next to a solution
/// (or were refined only to 1e-12..1e-10) were walked along their valley), and 29 of the
/// search arms' 1620 elbow-band solves (xArm 6 14, Rizon 4 15; 320 before the scan
/// extrapolated a branch to its domain's boundary, where a stretched elbow puts its root).
const KNOWN_LOST: usize = 55;
/// Answers with an unflagged singular solution in the known gap named in the test; was 271.
const KNOWN_UNFLAGGED: usize = 9;
/// Calibrated poses at and near q5 = 0 (of 2700 per arm) without a solution (the known gap
/// named in `calibrated_ur_wrists_at_and_near_q5_zero`): measured 3 on the UR5e (one each at
/// q5 = 0, 1e-12 and -1e-9, two of them with the elbow within 0.1 rad of straight, where no
/// representative of q6 reaches) and 1 on the Puma 560. The UR5e lost 20 of its 300 at
/// q5 = 0 before uncertain angles tried representatives and stalled candidates were walked
/// along their valley.
const KNOWN_CALIBRATED_LOST: usize = 3;
/// Largest accepted FK error of a solution (m, rad).
const FK_TOLERANCE: f64 = 1e-10;

#[derive(Default, Clone, Copy)]
struct Tally {
    poses: usize,
    empty: usize,
    missed: usize,
    inexact: usize,
    duplicates: usize,
    unflagged: usize,
}

impl Tally {
    fn add(&mut self, other: Tally) {
        self.poses += other.poses;
        self.empty += other.empty;
        self.missed += other.missed;
        self.inexact += other.inexact;
        self.duplicates += other.duplicates;
        self.unflagged += other.unflagged;
    }

    fn lost(&self) -> usize {
        self.empty + self.missed + self.inexact
    }
}

#[derive(Default)]
struct Probe {
    rows: Vec<String>,
    failures: Vec<String>,
    total: Tally,
}

/// What a solver returned for one pose: solutions and their singular flags (the generated
/// `InverseKinematics::Solutions` type exposes no flags; they come from the same `finish`).
type Answer = Vec<(Vec<f64>, Option<bool>)>;

struct Arm<'a> {
    chain: &'a Chain,
    free: Option<usize>,
    task: &'a kinc_runtime::ik::Task,
}

impl Arm<'_> {
    fn residual(&self, q: &[f64], target: &[[f64; 4]; 4]) -> f64 {
        let actual = kinc::eval::fk(self.chain, q).to_matrix();
        let (p, r) = self.task.residual(target, &actual);
        p.max(r)
    }

    /// Checks one answer for the pose of `source` (exactly singular when `exact`: its source
    /// is one of infinitely many configurations and need not be returned).
    fn check(&self, source: &[f64], answer: &Answer, exact: bool) -> Tally {
        let target = kinc::eval::fk(self.chain, source).to_matrix();
        let mut tally = Tally {
            poses: 1,
            ..Tally::default()
        };
        if answer.is_empty() {
            tally.empty = 1;
            return tally;
        }
        if answer
            .iter()
            .any(|(s, _)| self.residual(s, &target) > FK_TOLERANCE)
        {
            tally.inexact = 1;
        }
        let c = conditioning(self.chain, source, self.free, self.task);
        // A nearly aligned joint pair is determined to about ε/σ_min by a pose rounded to ε.
        let tolerance = (1e-13 / c.max(1e-300)).max(1e-7);
        if !exact
            && !answer
                .iter()
                .any(|(s, _)| self.chain.same_configuration(s, source, tolerance))
        {
            tally.missed = 1;
        }
        for (i, (a, _)) in answer.iter().enumerate() {
            if answer[..i]
                .iter()
                .any(|(b, _)| self.chain.same_configuration(a, b, 1e-6))
            {
                tally.duplicates = 1;
            }
        }
        // A solution at a singularity (its own Jacobian rank-deficient) must say so.
        if answer.iter().any(|(s, singular)| {
            *singular == Some(false) && conditioning(self.chain, s, self.free, self.task) < 1e-9
        }) {
            tally.unflagged = 1;
        }
        tally
    }
}

/// The line of joint `i`'s axis at `q`: a point on it and its direction (from the Jacobian:
/// a revolute column is `(ω × (tip − c), ω)`, so `tip + ω × v` lies on the axis).
fn axis(chain: &Chain, q: &[f64], i: usize) -> (Vector3<f64>, Vector3<f64>) {
    let j = kinc::eval::jacobian(chain, q);
    let tip = kinc::eval::fk(chain, q).translation;
    let v = Vector3::new(j[(0, i)], j[(1, i)], j[(2, i)]);
    let w = Vector3::new(j[(3, i)], j[(4, i)], j[(5, i)]);
    let w = w / w.norm();
    (tip + w.cross(&v), w)
}

/// The point of line `a` nearest line `b`.
fn nearest_point(a: (Vector3<f64>, Vector3<f64>), b: (Vector3<f64>, Vector3<f64>)) -> Vector3<f64> {
    let (p, u) = a;
    let (r, v) = b;
    let w = p - r;
    let (uu, uv, vv) = (u.dot(&u), u.dot(&v), v.dot(&v));
    let (uw, vw) = (u.dot(&w), v.dot(&w));
    let det = uu * vv - uv * uv;
    if det.abs() < 1e-12 {
        return p;
    }
    p + u * ((uv * vw - vv * uw) / det)
}

/// The part of `x − line point` perpendicular to the line.
fn perpendicular(line: (Vector3<f64>, Vector3<f64>), x: Vector3<f64>) -> Vector3<f64> {
    let d = x - line.0;
    d - line.1 * line.1.dot(&d)
}

/// The wrist centre: the point of the first wrist axis nearest the second.
fn wrist_centre(chain: &Chain, q: &[f64], first_wrist_axis: usize) -> Vector3<f64> {
    nearest_point(
        axis(chain, q, first_wrist_axis),
        axis(chain, q, first_wrist_axis + 1),
    )
}

/// Moves the shoulder and elbow joints of `q` so that the wrist centre is `offset` from axis 1
/// (Gauss–Newton on the perpendicular offset); `None` when the arm cannot (a shoulder offset).
fn place_wrist_centre(chain: &Chain, q: &[f64], wrist: usize, offset: f64) -> Option<Vec<f64>> {
    let moved = if chain.dof() == 7 { [1, 3] } else { [1, 2] };
    let first_wrist_axis = if chain.dof() == 7 { 4 } else { 3 };
    let base = axis(chain, q, 0);
    let start = perpendicular(base, wrist_centre(chain, q, first_wrist_axis));
    let goal = start.normalize() * offset;
    let mut q = q.to_vec();
    let error = |q: &[f64]| perpendicular(base, wrist_centre(chain, q, first_wrist_axis)) - goal;
    for _ in 0..60 {
        let e = error(&q);
        if e.norm() <= 1e-3 * offset.max(1e-13) {
            break;
        }
        let mut jac = nalgebra::Matrix3x2::zeros();
        for (c, &i) in moved.iter().enumerate() {
            let h = 1e-7;
            let mut plus = q.clone();
            plus[i] += h;
            let mut minus = q.clone();
            minus[i] -= h;
            jac.set_column(c, &((error(&plus) - error(&minus)) / (2.0 * h)));
        }
        let step = jac.svd(true, true).solve(&e, 1e-12).ok()?;
        for (c, &i) in moved.iter().enumerate() {
            q[i] -= step[c].clamp(-0.3, 0.3);
        }
    }
    let reached = perpendicular(base, wrist_centre(chain, &q, first_wrist_axis)).norm();
    let _ = wrist;
    ((reached - offset).abs() <= 1e-3 * offset + 1e-13 && within_limits(chain, &q)).then_some(q)
}

/// The elbow angles (within the limits) at which the arm is fully stretched or folded: zeros
/// of the derivative of the squared distance from axis 2 (6R) or the shoulder point (7R) to the
/// wrist centre, found by bisection to the last bit.
fn stretched_elbows(chain: &Chain, q: &[f64]) -> Vec<f64> {
    let seven = chain.dof() == 7;
    let elbow = if seven { 3 } else { 2 };
    let first_wrist_axis = if seven { 4 } else { 3 };
    let slope = |x: f64| {
        let mut q = q.to_vec();
        q[elbow] = x;
        let w = wrist_centre(chain, &q, first_wrist_axis);
        let (c, k) = axis(chain, &q, elbow);
        let moving = k.cross(&(w - c));
        let g = if seven {
            w - nearest_point(axis(chain, &q, 0), axis(chain, &q, 1))
        } else {
            perpendicular(axis(chain, &q, 1), w)
        };
        let along = if seven {
            moving
        } else {
            perpendicular((Vector3::zeros(), axis(chain, &q, 1).1), moving)
        };
        g.dot(&along)
    };
    let v = &chain.variables[elbow];
    let (lo, hi) = (
        v.lower.unwrap_or(-std::f64::consts::PI),
        v.upper.unwrap_or(std::f64::consts::PI),
    );
    let mut roots = Vec::new();
    let steps = 720;
    for i in 0..steps {
        let (mut a, mut b) = (
            lo + (hi - lo) * i as f64 / steps as f64,
            lo + (hi - lo) * (i + 1) as f64 / steps as f64,
        );
        let (mut fa, fb) = (slope(a), slope(b));
        if fa == 0.0 {
            roots.push(a);
            continue;
        }
        if fa * fb >= 0.0 {
            continue;
        }
        for _ in 0..80 {
            let m = 0.5 * (a + b);
            let fm = slope(m);
            if m <= a || m >= b {
                break;
            }
            if (fm < 0.0) == (fa < 0.0) {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        roots.push(0.5 * (a + b));
    }
    roots
}

fn within_limits(chain: &Chain, q: &[f64]) -> bool {
    chain.variables.iter().zip(q).all(|(v, x)| {
        v.lower.is_none_or(|lo| *x >= lo + 1e-9) && v.upper.is_none_or(|hi| *x <= hi - 1e-9)
    })
}

impl ChainVisitor for Probe {
    fn visit<K: InverseKinematics<N>, const N: usize>(&mut self, robot_file: &str) {
        let Some(&(_, wrist)) = ARMS.iter().find(|(file, _)| *file == robot_file) else {
            return;
        };
        if N < 6 {
            return;
        }
        let model = kinc::front::load(workspace_root().join(robot_file))
            .model
            .expect("valid robot");
        let chain = model.chain(K::BASE, K::TIP).expect("chain exists");
        let analysis = kinc::ik::Analysis::of(&chain);
        let solver = kinc::ik::Solver::new(&chain, &analysis);
        let arm = Arm {
            chain: &chain,
            free: analysis.free,
            task: &analysis.task,
        };
        let label = format!("{robot_file} [{}]", analysis.class_id());
        let mut random = rng(0x5eed ^ robot_file.len() as u64);
        // (band name, distance, source configuration, exactly singular)
        let mut poses: Vec<(&str, f64, Vec<f64>, bool)> = Vec::new();
        let signs = |d: f64| if d == 0.0 { vec![0.0] } else { vec![d, -d] };
        for &d in &ANGLE_BANDS {
            for x in signs(d) {
                for _ in 0..POSES {
                    let mut q = random_configuration(&chain, &mut random);
                    q[wrist] = x;
                    if within_limits(&chain, &q) {
                        poses.push(("wrist", d, q, d == 0.0));
                    }
                }
            }
        }
        for &d in &OFFSET_BANDS {
            for _ in 0..POSES {
                let q = random_configuration(&chain, &mut random);
                if let Some(q) = place_wrist_centre(&chain, &q, wrist, d) {
                    poses.push(("shoulder", d, q, d == 0.0));
                }
            }
        }
        for &d in &ANGLE_BANDS {
            for x in signs(d) {
                for _ in 0..POSES {
                    let q = random_configuration(&chain, &mut random);
                    let elbow = if N == 7 { 3 } else { 2 };
                    for stretched in stretched_elbows(&chain, &q) {
                        let mut q = q.clone();
                        q[elbow] = stretched + x;
                        if within_limits(&chain, &q) {
                            poses.push(("elbow", d, q, d == 0.0));
                        }
                    }
                }
            }
        }
        let mut rows: Vec<(String, Tally, Tally)> = Vec::new();
        for (band, d, q, exact) in &poses {
            let free = analysis.free.map_or(0.0, |f| q[f]);
            let target = kinc::eval::fk(&chain, q);
            let interpreted: Answer = solver
                .solve(&target, Some(free))
                .into_iter()
                .map(|s| (s.q, Some(s.singular)))
                .collect();
            let generated = K::ik_with(&target.to_isometry(), free);
            let generated: Answer = generated
                .as_ref()
                .iter()
                .map(|s| (s.to_vec(), None))
                .collect();
            let (ti, tg) = (
                arm.check(q, &interpreted, *exact),
                arm.check(q, &generated, *exact),
            );
            for (what, t) in [("interpreter", ti), ("generated", tg)] {
                if t.lost() > 0 && self.failures.len() < 40 {
                    self.failures.push(format!(
                        "{label} {band} {d:e} ({what}): {} solutions, q = {q:?}",
                        if what == "generated" {
                            generated.len()
                        } else {
                            interpreted.len()
                        }
                    ));
                }
            }
            let key = format!("{band} {d:e}");
            match rows.iter_mut().find(|(k, _, _)| *k == key) {
                Some((_, a, b)) => {
                    a.add(ti);
                    b.add(tg);
                }
                None => rows.push((key, ti, tg)),
            }
            self.total.add(ti);
            self.total.add(tg);
        }
        for (key, ti, tg) in rows {
            self.rows.push(format!(
                "{label} {key:>16}: {:>4} poses | interpreter empty {:>3} missed {:>3} inexact {:>3} dup {:>3} unflagged {:>3} | generated empty {:>3} missed {:>3} inexact {:>3} dup {:>3} unflagged {:>3}",
                ti.poses, ti.empty, ti.missed, ti.inexact, ti.duplicates, ti.unflagged,
                tg.empty, tg.missed, tg.inexact, tg.duplicates, tg.unflagged,
            ));
        }
    }
}

#[test]
fn singular_and_near_singular_poses_lose_no_solution() {
    let mut probe = Probe::default();
    kinc_tests::robots::visit_all(&mut probe);
    println!("{}", probe.rows.join("\n"));
    let t = probe.total;
    println!(
        "total: {} solves, {} empty, {} missed, {} inexact, {} with duplicates, {} exact-singular unflagged",
        t.poses, t.empty, t.missed, t.inexact, t.duplicates, t.unflagged
    );
    assert!(t.poses > 1000, "{} poses", t.poses);
    // Known gap: 9 iiwa solutions in the shoulder band (1e-6…1e-4 m) whose Jacobian is
    // rank-deficient though no subproblem was near-degenerate (not yet flagged).
    assert!(
        t.inexact == 0 && t.duplicates == 0 && t.unflagged <= KNOWN_UNFLAGGED,
        "inexact, duplicated or unflagged solutions"
    );
    // Known gaps (issue 10, item 4), measured, not yet resolved: the Gen3's shoulder band (the
    // probe reaches it with joint 2 near 0, which aligns axis 1 with the caller-given joint 3,
    // so the remaining 6R is itself near-singular in its subproblem 2), and the search arms'
    // elbow within 1e-12..1e-6 rad of full stretch (the root then lies within rounding of the
    // end of its branch's domain). Everything else, UR wrists at q5 = 0 included, loses
    // nothing.
    assert!(t.lost() <= KNOWN_LOST, "{}", probe.failures.join("\n"));
}

/// Checks `K` (a 6R arm whose joint 5 aligns joints 4 and 6 at 0) at 300 random
/// configurations with joint 5 at `q5`: at 0 the wrist is exactly singular (on a UR only
/// q2 + q3 + q4 + q6 is determined), near it nearly. Every solution returned meets the pose,
/// and with the source as the seed the source comes back first. Returns how many poses had no
/// solution, and at how many the seed did not come back.
fn wrist_poses_lost<K: InverseKinematics<6>>(seed: u64, q5: f64) -> (usize, usize) {
    let mut random = rng(seed);
    let (mut lost, mut seed_missed) = (0, 0);
    for _ in 0..300 {
        let mut q: [f64; 6] = std::array::from_fn(|j| {
            let (lo, hi) = (K::LOWER[j].max(-6.2), K::UPPER[j].min(6.2));
            lo + (hi - lo) * rand::RngExt::random::<f64>(&mut random)
        });
        q[4] = q5;
        let pose = K::fk(&q);
        let solutions = K::ik_with(&pose, 0.0);
        if solutions.as_ref().is_empty() {
            lost += 1;
            continue;
        }
        for s in solutions.as_ref() {
            let fk = K::fk(s);
            let error = (fk.translation.vector - pose.translation.vector).norm()
                + fk.rotation.angle_to(&pose.rotation);
            assert!(
                error < FK_TOLERANCE,
                "{}: {s:?} for {q:?}",
                std::any::type_name::<K>()
            );
        }
        let seeded = kinc_runtime::ik::IkRequest::new()
            .seed(q)
            .solve::<K, 16>(&pose);
        let first = seeded.as_slice()[0];
        let apart = first
            .iter()
            .zip(&q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if apart > 1e-7 {
            seed_missed += 1;
            if seed_missed <= 2 {
                println!("{}: seed {q:?} gave {first:?}", std::any::type_name::<K>());
            }
        }
    }
    (lost, seed_missed)
}

#[test]
fn ur_wrists_at_q5_zero_lose_no_pose() {
    use kinc_tests::robots::{
        ur3::Ur3, ur3e::Ur3e, ur5::Ur5, ur5e::Ur5e, ur10::Ur10, ur10e::Ur10e, ur16e::Ur16e,
    };
    // Before the representatives: 114 of 3000 UR5e poses at q5 = 0 or 1e-12 had none.
    let lost = [
        wrist_poses_lost::<Ur3>(1, 0.0),
        wrist_poses_lost::<Ur3e>(2, 0.0),
        wrist_poses_lost::<Ur5>(3, 0.0),
        wrist_poses_lost::<Ur5e>(4, 0.0),
        wrist_poses_lost::<Ur10>(5, 0.0),
        wrist_poses_lost::<Ur10e>(6, 0.0),
        wrist_poses_lost::<Ur16e>(7, 0.0),
    ];
    println!("(lost, seed missed) per arm: {lost:?}");
    assert!(
        lost.iter().all(|&(empty, _)| empty == 0),
        "poses without a solution: {lost:?}"
    );
    // Every seed comes back first (437 of 2100 did not when only the slide along the
    // self-motion looked for the seed's split).
    let missed: usize = lost.iter().map(|&(_, missed)| missed).sum();
    assert_eq!(missed, 0, "seeds not returned");
}

/// Joint 5 values at and near the wrist singularity that calibrated arms are tried at.
const CALIBRATED_WRISTS: [f64; 9] = [0.0, 1e-12, -1e-9, 1e-7, -1e-6, 1e-5, -1e-4, 1e-3, -1e-2];

/// Checks `K` over [`CALIBRATED_WRISTS`], 300 poses each: at most [`KNOWN_CALIBRATED_LOST`]
/// poses without a solution, and the source comes back first whenever it is the seed (276 of
/// 300 calibrated UR5e seeds at q5 = 0 did not before the seed was refined onto the solutions).
fn check_calibrated_wrists<K: InverseKinematics<6>>(seed: u64) {
    let (mut lost, mut missed) = (0, 0);
    for (i, q5) in CALIBRATED_WRISTS.into_iter().enumerate() {
        let (band_lost, band_missed) = wrist_poses_lost::<K>(seed + 100 * i as u64, q5);
        println!(
            "{}: q5 = {q5:e}: {band_lost} of 300 lost, {band_missed} seeds not returned",
            std::any::type_name::<K>()
        );
        (lost, missed) = (lost + band_lost, missed + band_missed);
    }
    assert!(lost <= KNOWN_CALIBRATED_LOST, "{lost} lost");
    assert_eq!(missed, 0, "seeds not returned");
}

/// Known gap, measured: on the calibrated UR5e q5 = 0 is only nearly singular on the real
/// geometry, and the ideal model's q6 there is the calibration's noise. Uncertain angles try
/// representatives and stalled candidates are walked along the valley (`refine_in_valley`):
/// of the 2700 poses at and near q5 = 0, KNOWN_CALIBRATED_LOST still get no solution from the
/// plain `ik` (20 of the 300 at q5 = 0 did before).
#[test]
fn calibrated_ur_wrists_at_and_near_q5_zero() {
    check_calibrated_wrists::<kinc_tests::robots::ur5e_calibrated::Ur5eCalibrated>(8);
}

/// The same class of pose on another calibrated arm: a Puma 560 (spherical wrist), with its
/// wrist at and near alignment on the calibrated geometry.
#[test]
fn calibrated_puma_wrists_at_and_near_q5_zero() {
    check_calibrated_wrists::<kinc_tests::robots::puma560_calibrated::Puma560Calibrated>(9);
}
