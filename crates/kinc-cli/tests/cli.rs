//! End-to-end tests of the `kinc` command: each test runs the real binary from the workspace
//! root (so robot paths read `robots/…` and diagnostics `tests/corpus/…`) and checks the exit
//! status, the messages and the numbers it prints against what `--help`, `main.rs` and the
//! README document.
//!
//! Exit statuses: 0 on success, 1 when a robot file has an error, 2 on a usage error, 3 when a
//! file cannot be read or written.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion};
use serde_json::Value;
use std::f64::consts::{PI, TAU};
use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// The workspace root: robot and corpus paths are relative to it.
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// What one run of `kinc` gave.
struct Run {
    code: Option<i32>,
    stdout: Vec<u8>,
    stderr: String,
}

impl Run {
    fn stdout(&self) -> String {
        String::from_utf8_lossy(&self.stdout).into_owned()
    }

    /// Fails the test unless the command exited with `code`.
    fn expect_code(self, code: i32, what: &str) -> Self {
        assert_eq!(
            self.code,
            Some(code),
            "{what}: expected exit status {code}\n--- stdout\n{}\n--- stderr\n{}",
            self.stdout(),
            self.stderr
        );
        self
    }

    /// Fails unless the command succeeded, then parses its standard output as one JSON value.
    fn json(self, what: &str) -> Value {
        let run = self.expect_code(0, what);
        serde_json::from_slice(&run.stdout)
            .unwrap_or_else(|e| panic!("{what}: stdout is not JSON ({e}):\n{}", run.stdout()))
    }
}

fn command(args: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_kinc"));
    command.args(args).current_dir(ROOT);
    command
}

/// Runs `kinc ARGS...` from the workspace root.
fn kinc(args: &[&str]) -> Run {
    let output = command(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run kinc {args:?}: {e}"));
    Run {
        code: output.status.code(),
        stdout: output.stdout,
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    }
}

/// A path for a temporary output, unique to this test process.
fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("kinc-cli-test-{}-{name}", std::process::id()))
}

/// A JSON array of numbers.
fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

/// A 4×4 row-major nested JSON array.
fn matrix4(v: &Value) -> [[f64; 4]; 4] {
    let rows = v.as_array().expect("pose is an array");
    assert_eq!(rows.len(), 4, "pose has 4 rows: {v}");
    let mut m = [[0.0; 4]; 4];
    for (r, row) in rows.iter().enumerate() {
        let row = numbers(row);
        assert_eq!(row.len(), 4, "pose row {r} has 4 columns: {v}");
        m[r].copy_from_slice(&row);
    }
    m
}

fn max_difference(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// A comma-separated list for `--q` / `--pose` (shortest round-trip decimals).
fn list(xs: &[f64]) -> String {
    xs.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// `kinc fk FILE --q Q --format json`: the 4×4 tip pose and the whole report.
fn fk(file: &str, q: &[f64]) -> ([[f64; 4]; 4], Value) {
    let report = kinc(&["fk", file, "--q", &list(q), "--format", "json"]).json("kinc fk");
    (matrix4(&report["pose"]), report)
}

/// A homogeneous transform as `x,y,z,qx,qy,qz,qw`.
fn pose_argument(m: &[[f64; 4]; 4]) -> (String, [f64; 4]) {
    let r = Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    );
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    let [qx, qy, qz, qw] = [q.i, q.j, q.k, q.w];
    (
        list(&[m[0][3], m[1][3], m[2][3], qx, qy, qz, qw]),
        [qx, qy, qz, qw],
    )
}

/// Whether two configurations are equal joint by joint, modulo 2π.
fn same_angles(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| {
            let d = (x - y).rem_euclid(TAU);
            d.min(TAU - d) <= tolerance
        })
}

/// The diagnostics tests/corpus/expected.txt lists for `file` (under tests/corpus/):
/// (severity, code, line, column).
fn expected(file: &str) -> Vec<(String, String, u64, u64)> {
    let text = std::fs::read_to_string(format!("{ROOT}/tests/corpus/expected.txt"))
        .expect("tests/corpus/expected.txt is readable");
    let found: Vec<_> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .filter_map(|l| {
            let parts: Vec<&str> = l.split_whitespace().collect();
            let [path, severity, code, location] = parts[..] else {
                return None;
            };
            if path != file {
                return None;
            }
            let (line, column) = location.split_once(':').expect("line:column");
            Some((
                severity.to_string(),
                code.to_string(),
                line.parse().expect("a line number"),
                column.parse().expect("a column number"),
            ))
        })
        .collect();
    assert!(!found.is_empty(), "expected.txt lists nothing for {file}");
    found
}

#[test]
fn validate_reports_located_errors_and_exit_codes() {
    let good = kinc(&["validate", "robots/ur5e.yaml", "robots/planar_2r.yaml"])
        .expect_code(0, "validate good files");
    assert!(
        good.stdout().contains("robots/ur5e.yaml: ok (6 DOF"),
        "{}",
        good.stdout()
    );

    // A bad file: exit 1, a rustc-style report on standard output.
    let file = "urdf/bad_number.urdf";
    let [(_, code, line, column)] = &expected(file)[..] else {
        panic!("one diagnostic expected for {file}");
    };
    let bad = kinc(&["validate", &format!("tests/corpus/{file}")]).expect_code(1, "validate bad");
    let out = bad.stdout();
    let location = format!("--> tests/corpus/{file}:{line}:{column}");
    assert!(out.contains(&location), "no `{location}` in:\n{out}");
    assert!(
        out.contains(&format!("error[{code}]")),
        "no code in:\n{out}"
    );
    assert!(out.contains("failed (1 error, 0 warnings)"), "{out}");

    // Usage errors: exit 2.
    let missing = kinc(&["validate"]).expect_code(2, "validate without files");
    assert!(missing.stderr.contains("required"), "{}", missing.stderr);
    let unknown = kinc(&["validate", "--bogus", "robots/ur5e.yaml"]).expect_code(2, "unknown flag");
    assert!(unknown.stderr.contains("--bogus"), "{}", unknown.stderr);

    // JSON: one object per diagnostic and line, matching expected.txt.
    let files = [
        "urdf/bad_number.urdf",
        "urdf/cycle.urdf",
        "urdf/unknown_child_link.urdf",
        "yaml/cycle.yaml",
        "yaml/unknown_key_joint.yaml",
        "dh/duplicate_link.yaml",
    ];
    let paths: Vec<String> = files.iter().map(|f| format!("tests/corpus/{f}")).collect();
    let mut args = vec!["validate", "--format", "json"];
    args.extend(paths.iter().map(String::as_str));
    let run = kinc(&args).expect_code(1, "validate --format json");
    let mut diagnostics: Vec<Value> = Vec::new();
    for text in run.stdout().lines() {
        let d: Value = serde_json::from_str(text)
            .unwrap_or_else(|e| panic!("line is not one JSON object ({e}): {text}"));
        for key in ["severity", "code", "message", "file", "line", "column"] {
            assert!(d.get(key).is_some(), "no `{key}` in {text}");
        }
        assert!(d["message"].as_str().is_some_and(|m| !m.is_empty()));
        diagnostics.push(d);
    }
    for (file, path) in files.iter().zip(&paths) {
        let mut got: Vec<_> = diagnostics
            .iter()
            .filter(|d| d["file"] == path.as_str())
            .map(|d| {
                (
                    d["severity"].as_str().unwrap_or_default().to_string(),
                    d["code"].as_str().unwrap_or_default().to_string(),
                    d["line"].as_u64().unwrap_or_default(),
                    d["column"].as_u64().unwrap_or_default(),
                )
            })
            .collect();
        let mut want = expected(file);
        got.sort();
        want.sort();
        assert_eq!(got, want, "diagnostics of {file}");
    }
}

#[test]
fn io_failures_exit_3_and_the_robot_file_is_never_overwritten() {
    let help = kinc(&["--help"]).expect_code(0, "--help");
    for line in [
        "0  success",
        "1  a robot file is invalid",
        "2  usage error",
        "3  I/O error",
    ] {
        assert!(
            help.stdout().contains(line),
            "no `{line}` in:\n{}",
            help.stdout()
        );
    }

    let missing = kinc(&["validate", "no/such/robot.urdf"]).expect_code(3, "a missing file");
    assert!(
        missing.stdout().contains("error[io]"),
        "{}",
        missing.stdout()
    );
    // An unreadable file outranks an invalid one.
    kinc(&["validate", "tests/corpus/urdf/cycle.urdf", "no/such.yaml"])
        .expect_code(3, "an invalid and a missing file");
    kinc(&["info", "no/such/robot.yaml"]).expect_code(3, "info of a missing file");

    // Files over the limit are not read past it: /dev/zero fails at once.
    let limited = kinc(&["validate", "--max-input-bytes", "100", "robots/ur5e.yaml"])
        .expect_code(3, "a file over --max-input-bytes");
    assert!(
        limited.stdout().contains("error[too-large]"),
        "{}",
        limited.stdout()
    );
    #[cfg(target_os = "linux")]
    {
        let started = std::time::Instant::now();
        kinc(&["validate", "/dev/zero.urdf"]).expect_code(3, "a path that does not exist");
        let zero = kinc(&["validate", "--max-input-bytes", "1000000", "/dev/zero"])
            .expect_code(3, "/dev/zero");
        assert!(
            zero.stdout().contains("larger than 1000000 bytes"),
            "{}",
            zero.stdout()
        );
        assert!(started.elapsed().as_secs() < 30);
    }

    // `-o` onto the robot file is a usage error, and the file is left as it was.
    let robot = temp_path("robot.yaml");
    let text = std::fs::read_to_string(format!("{ROOT}/robots/planar_2r.yaml")).expect("robot");
    std::fs::write(&robot, &text).expect("copy");
    let shown = robot.display().to_string();
    let refused = kinc(&["generate", &shown, "-o", &shown]).expect_code(2, "-o onto the input");
    assert!(
        refused.stderr.contains("refusing to overwrite"),
        "{}",
        refused.stderr
    );
    assert_eq!(std::fs::read_to_string(&robot).expect("still there"), text);
    // Writing into a directory that cannot be created is an I/O error.
    let blocked = format!("{shown}/sub/out.rs");
    kinc(&["generate", &shown, "-o", &blocked]).expect_code(3, "-o under a file");
    let _ = std::fs::remove_file(&robot);
}

#[test]
fn info_describes_joints_chains_and_ik_class() {
    let r = kinc(&["info", "robots/ur5e.yaml", "--format", "json"]).json("kinc info ur5e");
    for key in ["name", "dof", "root", "joints", "chains"] {
        assert!(r.get(key).is_some(), "no `{key}` in info");
    }
    assert_eq!(r["name"], "ur5e");
    assert_eq!(r["dof"], 6);
    assert_eq!(r["root"], "base_link");
    let moving: Vec<&str> = r["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .filter(|j| j["type"] != "fixed")
        .map(|j| j["name"].as_str().expect("a joint name"))
        .collect();
    assert_eq!(
        moving,
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    let chains = r["chains"].as_array().expect("chains");
    let main = &r["default_chain"];
    assert!(
        chains
            .iter()
            .any(|c| c["base"] == main["base"] && c["tip"] == main["tip"]),
        "the default chain {main} is among the chains"
    );
    for c in chains {
        assert_eq!(c["dof"], 6, "{c}");
        assert_eq!(c["ik"]["class"], "three-parallel", "{c}");
        assert_eq!(c["ik"]["method"], "closed-form", "{c}");
    }

    let text = kinc(&["info", "robots/ur5e.yaml"]).expect_code(0, "info ur5e text");
    assert!(
        text.stdout().contains("ik: three-parallel (closed-form"),
        "{}",
        text.stdout()
    );
    let youbot = kinc(&["info", "robots/youbot.yaml"]).expect_code(0, "info youbot");
    assert!(
        youbot.stdout().contains("pan-pitch-roll"),
        "{}",
        youbot.stdout()
    );
}

#[test]
fn fk_of_planar_2r() {
    let (pose, report) = fk("robots/planar_2r.yaml", &[0.3, 1.2]);
    let (x, y) = (0.3f64.cos() + 1.5f64.cos(), 0.3f64.sin() + 1.5f64.sin());
    for (i, want) in [x, y, 0.0].into_iter().enumerate() {
        assert!(
            (pose[i][3] - want).abs() < 1e-12,
            "translation {i}: {pose:?}"
        );
    }
    let (c, s) = (1.5f64.cos(), 1.5f64.sin());
    let rotation = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    for (r, row) in rotation.iter().enumerate() {
        for (k, want) in row.iter().enumerate() {
            assert!((pose[r][k] - want).abs() < 1e-12, "rotation: {pose:?}");
        }
    }
    assert_eq!(pose[3], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(numbers(&report["q"]), [0.3, 1.2]);

    for q in ["0.3", "0.3,1.2,0.5"] {
        let run = kinc(&["fk", "robots/planar_2r.yaml", "--q", q]).expect_code(2, "fk bad --q");
        assert!(
            run.stderr.contains("has 2 variables (shoulder, elbow)"),
            "--q {q}: {}",
            run.stderr
        );
    }
}

/// `kinc ik` of the pose `kinc fk` gives at `q`: the solutions, each checked against the pose.
fn ik_round_trip(file: &str, q: &[f64], free: Option<&str>) -> Vec<Vec<f64>> {
    let (pose, report) = fk(file, q);
    let (argument, quaternion) = pose_argument(&pose);
    // The hand conversion agrees with the quaternion fk reports (up to sign).
    let reported = numbers(&report["quaternion_xyzw"]);
    let dot: f64 = quaternion.iter().zip(&reported).map(|(a, b)| a * b).sum();
    assert!(
        (dot.abs() - 1.0).abs() < 1e-12,
        "{quaternion:?} vs {reported:?}"
    );

    let mut args = vec!["ik", file, "--pose", &argument, "--format", "json"];
    if let Some(free) = free {
        args.extend(["--free", free]);
    }
    let r = kinc(&args).json("kinc ik");
    let solutions = r["solutions"].as_array().expect("solutions");
    assert!(!solutions.is_empty(), "no solution for the pose of {q:?}");
    let mut found = Vec::new();
    for s in solutions {
        assert!(s["singular"].is_boolean(), "{s}");
        let qs = numbers(&s["q"]);
        assert_eq!(qs.len(), q.len(), "{s}");
        let (back, _) = fk(file, &qs);
        let error = max_difference(&back, &pose);
        assert!(error < 1e-9, "fk of solution {qs:?} is off by {error}");
        found.push(qs);
    }
    assert!(
        found.iter().any(|s| same_angles(s, q, 1e-7)),
        "{q:?} is not among the solutions {found:?}"
    );
    found
}

#[test]
fn ik_recovers_fk_poses() {
    let solutions = ik_round_trip("robots/ur5e.yaml", &[0.4, -1.1, 1.3, -0.7, 1.1, 0.5], None);
    assert!(solutions.len() <= 8, "{solutions:?}");

    // Out of reach: no solution, and that is not an error.
    let far = kinc(&[
        "ik",
        "robots/ur5e.yaml",
        "--pose",
        "10,0,0,0,0,0,1",
        "--format",
        "json",
    ])
    .json("kinc ik out of reach");
    assert_eq!(far["solutions"], Value::Array(Vec::new()), "{far}");

    // 7 DOF: the caller gives joint 7, and every solution keeps it.
    let panda = ik_round_trip(
        "robots/panda.yaml",
        &[0.2, -0.4, 0.3, -1.8, 0.4, 1.6, 0.3],
        Some("panda_joint7=0.3"),
    );
    for s in &panda {
        assert!((s[6] - 0.3).abs() < 1e-12, "joint 7 moved: {s:?}");
    }
}

/// A 5-DOF arm reaches a 5-D set of poses: a full pose rounded to 0.1 mm is out of its reach,
/// and `--closest` answers with the solutions of the nearest pose it reaches.
#[test]
fn ik_closest_solves_the_nearest_reachable_pose() {
    let q = [1.2, 0.8, -1.4, 1.9, 2.1];
    let (mut pose, _) = fk("robots/youbot.yaml", &q);
    for row in pose.iter_mut().take(3) {
        row[3] = (row[3] * 1e4).round() / 1e4 + 3e-5;
    }
    let (rounded, _) = pose_argument(&pose);
    let ask = |argument: &str, closest: bool| {
        let mut args = vec![
            "ik",
            "robots/youbot.yaml",
            "--pose",
            argument,
            "--format",
            "json",
        ];
        if closest {
            args.push("--closest");
        }
        kinc(&args).json("kinc ik youbot")
    };
    let plain = ask(&rounded, false);
    assert_eq!(plain["solutions"], Value::Array(Vec::new()), "{plain}");
    assert_eq!(plain["nearest"], Value::Bool(false), "{plain}");
    let nearest = ask(&rounded, true);
    assert_eq!(nearest["nearest"], Value::Bool(true), "{nearest}");
    let solutions = nearest["solutions"].as_array().expect("solutions");
    assert!(!solutions.is_empty(), "{nearest}");
    for s in solutions {
        // About as far as the pose was moved, and no further.
        let p = s["position_error"].as_f64().expect("position error");
        let r = s["rotation_error"].as_f64().expect("rotation error");
        assert!(p > 1e-7 && p < 1e-4 && r < 1e-3, "{s}");
    }
    let found: Vec<Vec<f64>> = solutions.iter().map(|s| numbers(&s["q"])).collect();
    assert!(
        found.iter().any(|s| same_angles(s, &q, 1e-3)),
        "{q:?} is not near any of {found:?}"
    );
    // A pose within reach is answered exactly, as without the flag.
    let (exact, _) = fk("robots/youbot.yaml", &q);
    let r = ask(&pose_argument(&exact).0, true);
    assert_eq!(r["nearest"], Value::Bool(false), "{r}");
    assert!(
        !r["solutions"].as_array().expect("solutions").is_empty(),
        "{r}"
    );
}

/// The product of two 4×4 row-major matrices.
fn multiply(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

#[test]
fn ik_requests_tool_base_limits_seed_and_free_policies() {
    // A seed at the UR5e wrist singularity (q5 = 0) comes back itself, not the q6 = 0
    // representative.
    let q = [0.3, -1.2, 1.4, 0.3, 0.0, 0.5];
    let (pose, _) = fk("robots/ur5e.yaml", &q);
    let (argument, _) = pose_argument(&pose);
    let seeded = kinc(&[
        "ik",
        "robots/ur5e.yaml",
        "--pose",
        &argument,
        "--seed",
        &list(&q),
        "--format",
        "json",
    ])
    .json("kinc ik --seed");
    let first = numbers(&seeded["solutions"][0]["q"]);
    assert!(same_angles(&first, &q, 1e-8), "{first:?}");
    assert_eq!(seeded["solutions"][0]["singular"], true);

    // Tool and base: the pose given is the tool's, in the world.
    let tool = [
        [0.0, -1.0, 0.0, 0.01],
        [1.0, 0.0, 0.0, 0.02],
        [0.0, 0.0, 1.0, 0.15],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let base = [
        [1.0, 0.0, 0.0, 0.5],
        [0.0, 1.0, 0.0, -0.2],
        [0.0, 0.0, 1.0, 0.8],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let q = [0.4, -1.1, 1.3, -0.7, 1.1, 0.5];
    let (tip, _) = fk("robots/ur5e.yaml", &q);
    let world = multiply(&multiply(&base, &tip), &tool);
    let (world_argument, _) = pose_argument(&world);
    let (tool_argument, _) = pose_argument(&tool);
    let (base_argument, _) = pose_argument(&base);
    let r = kinc(&[
        "ik",
        "robots/ur5e.yaml",
        "--pose",
        &world_argument,
        "--tool",
        &tool_argument,
        "--base",
        &base_argument,
        "--format",
        "json",
    ])
    .json("kinc ik --tool --base");
    let solutions = r["solutions"].as_array().expect("solutions");
    assert!(
        solutions
            .iter()
            .any(|s| same_angles(&numbers(&s["q"]), &q, 1e-7)),
        "{r}"
    );
    for s in solutions {
        let (tip, _) = fk("robots/ur5e.yaml", &numbers(&s["q"]));
        let reached = multiply(&multiply(&base, &tip), &tool);
        assert!(max_difference(&reached, &world) < 1e-9, "{s}");
        assert!(s["position_error"].as_f64().expect("error") < 1e-9, "{s}");
    }

    // Limits: only the solutions with the elbow in the range remain.
    let (pose, _) = fk("robots/ur5e.yaml", &q);
    let (argument, _) = pose_argument(&pose);
    let limited = kinc(&[
        "ik",
        "robots/ur5e.yaml",
        "--pose",
        &argument,
        "--limit",
        "elbow_joint=1.2:1.4",
        "--format",
        "json",
    ])
    .json("kinc ik --limit");
    let limited = limited["solutions"].as_array().expect("solutions");
    assert!(!limited.is_empty());
    for s in limited {
        let e = numbers(&s["q"])[2];
        assert!((1.2..=1.4).contains(&e), "{s}");
    }

    // A sweep of the Panda's free joint gives solutions across its range.
    let q = [0.2, -0.4, 0.3, -1.8, 0.4, 1.6, 0.3];
    let (pose, _) = fk("robots/panda.yaml", &q);
    let (argument, _) = pose_argument(&pose);
    let swept = kinc(&[
        "ik",
        "robots/panda.yaml",
        "--pose",
        &argument,
        "--free",
        "panda_joint7=sweep:0.25",
        "--format",
        "json",
    ])
    .json("kinc ik --free sweep");
    let values: Vec<f64> = swept["solutions"]
        .as_array()
        .expect("solutions")
        .iter()
        .map(|s| numbers(&s["q"])[6])
        .collect();
    let spread = values.iter().cloned().fold(f64::MIN, f64::max)
        - values.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread > 1.0, "{values:?}");
    // Nearest, with the source as the seed: the source first.
    let nearest = kinc(&[
        "ik",
        "robots/panda.yaml",
        "--pose",
        &argument,
        "--free",
        "panda_joint7=nearest",
        "--seed",
        &list(&q),
        "--format",
        "json",
    ])
    .json("kinc ik --free nearest");
    assert!(
        same_angles(&numbers(&nearest["solutions"][0]["q"]), &q, 1e-7),
        "{nearest}"
    );

    // Bad requests are usage errors.
    for bad in [
        vec!["--limit", "elbow_joint=2:1"],
        vec!["--limit", "nope=0:1"],
        vec!["--seed", "1,2"],
        vec!["--tool", "0,0,0,0,0,0,0"],
    ] {
        let mut args = vec!["ik", "robots/ur5e.yaml", "--pose", &argument];
        args.extend(bad.iter().copied());
        kinc(&args).expect_code(2, &format!("{bad:?}"));
    }
    // A quaternion scaled by 1e200 is the same rotation (its norm does not overflow).
    let scaled = kinc(&[
        "ik",
        "robots/ur5e.yaml",
        "--pose",
        "0.4,0.2,0.3,1e200,0,0,0",
    ]);
    let plain = kinc(&["ik", "robots/ur5e.yaml", "--pose", "0.4,0.2,0.3,1,0,0,0"]);
    let scaled = scaled.expect_code(0, "a quaternion of norm 1e200");
    assert_eq!(
        scaled.stdout(),
        plain.expect_code(0, "a unit quaternion").stdout()
    );
    assert!(
        scaled.stderr.contains("norm 1.000e200"),
        "{}",
        scaled.stderr
    );
    // Giving the elbow of an arm with a spherical shoulder and wrist leaves it redundant: an
    // error saying so, not "no solution".
    for robot in ["robots/iiwa14.yaml", "robots/iiwa7.yaml"] {
        let elbow = kinc(&[
            "ik",
            robot,
            "--pose",
            "0.5,0.1,0.6,0,1,0,0",
            "--free",
            "iiwa_joint_4=0.3",
        ]);
        let elbow = elbow.expect_code(2, "--free at the elbow");
        assert!(elbow.stderr.contains("still redundant"), "{}", elbow.stderr);
    }
}

#[test]
fn generate_is_deterministic() {
    let first = kinc(&["generate", "robots/planar_2r.yaml"]).expect_code(0, "generate");
    let code = first.stdout();
    assert!(code.contains("@generated"), "no @generated header");
    assert!(code.contains("pub struct Planar2r;"), "no Planar2r type");
    let second = kinc(&["generate", "robots/planar_2r.yaml"]).expect_code(0, "generate again");
    assert!(first.stdout == second.stdout, "two runs differ");

    let path = temp_path("planar_2r.rs");
    let out = path.to_str().expect("a UTF-8 temporary path");
    let written = kinc(&["generate", "robots/planar_2r.yaml", "-o", out]).expect_code(0, "-o");
    assert!(written.stdout.is_empty(), "-o also printed to stdout");
    let file = std::fs::read(&path).expect("generate -o wrote the file");
    let _ = std::fs::remove_file(&path);
    assert!(file == first.stdout, "-o wrote other bytes than stdout");
}

#[test]
fn analyze_eigenvalues_of_planar_2r() {
    let r = kinc(&[
        "analyze",
        "robots/planar_2r.yaml",
        "--q",
        "0.7853981633974483,1.5707963267948966",
        "--format",
        "json",
    ])
    .json("kinc analyze");
    assert_eq!(r["task"], "planar");
    let mut eigenvalues = numbers(&r["eigenvalues"]);
    eigenvalues.sort_by(f64::total_cmp);
    let root5 = 5f64.sqrt();
    let want = [(3.0 - root5) / 2.0, (3.0 + root5) / 2.0];
    assert_eq!(eigenvalues.len(), 2, "{eigenvalues:?}");
    for (got, want) in eigenvalues.iter().zip(want) {
        assert!((got - want).abs() < 1e-9, "{eigenvalues:?} vs {want:?}");
    }
    // det(JJᵀ) = sin²θ2 = 1: manipulability √det = 1.
    let manipulability = r["manipulability"].as_f64().expect("manipulability");
    assert!((manipulability - 1.0).abs() < 1e-9, "{manipulability}");
}

#[test]
fn workspace_of_planar_2r_with_ranges() {
    let svg = temp_path("workspace.svg");
    let out = svg.to_str().expect("a UTF-8 temporary path");
    // 20000 samples over the default 150-cell grid leave about half the cells near r = √2
    // empty (≈0.7 samples per cell), so the area would come out a third too small; a 50-cell
    // grid holds enough samples per cell for the area to converge.
    let run = kinc(&[
        "workspace",
        "robots/planar_2r.yaml",
        "--samples",
        "20000",
        "--resolution",
        "50",
        "--range",
        "shoulder=-pi/4:5*pi/4",
        "--range",
        "elbow=0:pi",
        "--format",
        "json",
        "--svg",
        out,
    ]);
    // Enough samples per cell: no sampling warning.
    assert!(!run.stderr.contains("warning:"), "{}", run.stderr);
    let r = run.json("kinc workspace");
    let picture = std::fs::read_to_string(&svg).expect("workspace --svg wrote the file");
    let _ = std::fs::remove_file(&svg);

    // The reachable workspace is the disk of radius l1 + l2 = 2.
    let reachable = r["reachable_area"].as_f64().expect("reachable_area");
    assert!(
        (reachable / (4.0 * PI) - 1.0).abs() < 0.15,
        "reachable area {reachable}, expected about 4π"
    );
    // With the ranges, each circle r = 2 cos(θ2/2) is covered over 3/4 of its directions.
    let limited = r["ranges"]["area"].as_f64().expect("ranges.area");
    let ratio = limited / reachable;
    assert!(
        (ratio - 0.75).abs() < 0.05,
        "ranges cover {ratio} of the area"
    );

    assert!(
        picture.starts_with("<?xml") || picture.starts_with("<svg"),
        "not an SVG: {}",
        &picture[..picture.len().min(80)]
    );
    assert!(picture.contains(r#"class="limited""#), "no limited layer");

    let bad = kinc(&[
        "workspace",
        "robots/planar_2r.yaml",
        "--samples",
        "100",
        "--range",
        "knee=0:1",
    ])
    .expect_code(2, "workspace --range of an unknown joint");
    for name in ["knee", "shoulder", "elbow"] {
        assert!(bad.stderr.contains(name), "no `{name}` in: {}", bad.stderr);
    }

    // Too few samples for the grid: the areas come out low, and the command says how to fix it.
    let sparse = kinc(&["workspace", "robots/planar_2r.yaml", "--samples", "20000"])
        .expect_code(0, "workspace with sparse samples");
    assert!(
        sparse.stderr.contains("warning:") && sparse.stderr.contains("--resolution"),
        "no sampling warning in: {}",
        sparse.stderr
    );
}

#[test]
fn ellipsoids_draw_an_svg() {
    let svg = temp_path("ellipsoids.svg");
    let out = svg.to_str().expect("a UTF-8 temporary path");
    let r = kinc(&[
        "ellipsoids",
        "robots/planar_2r.yaml",
        "--q",
        "0.3,1.2",
        "--svg",
        out,
        "--format",
        "json",
    ])
    .json("kinc ellipsoids");
    let picture = std::fs::read_to_string(&svg).expect("ellipsoids --svg wrote the file");
    let _ = std::fs::remove_file(&svg);
    assert!(picture.starts_with("<?xml") || picture.starts_with("<svg"));
    assert!(picture.contains("<ellipse"), "no <ellipse in the SVG");

    // JJᵀ of the planar 2R: trace 3 + 2 cos θ2, determinant sin² θ2.
    let configurations = r["configurations"].as_array().expect("configurations");
    assert_eq!(configurations.len(), 1);
    let lambda = numbers(&configurations[0]["eigenvalues"]);
    assert_eq!(lambda.len(), 2, "{lambda:?}");
    let trace = 3.0 + 2.0 * 1.2f64.cos();
    let det = 1.2f64.sin().powi(2);
    assert!((lambda[0] + lambda[1] - trace).abs() < 1e-9, "{lambda:?}");
    assert!((lambda[0] * lambda[1] - det).abs() < 1e-9, "{lambda:?}");
}

#[test]
fn check_recovers_ik_round_trips() {
    let text =
        kinc(&["check", "robots/planar_3r.yaml", "--samples", "200"]).expect_code(0, "kinc check");
    let out = text.stdout();
    assert!(out.contains("200/200 recovered"), "{out}");
    assert!(!out.contains("FAILED"), "{out}");

    let r = kinc(&[
        "check",
        "robots/planar_3r.yaml",
        "--samples",
        "200",
        "--format",
        "json",
    ])
    .json("kinc check --format json");
    let chains = r.as_array().expect("one object per chain");
    assert!(!chains.is_empty());
    for c in chains {
        assert_eq!(c["passed"], true, "{c}");
        assert_eq!(c["samples"], 200, "{c}");
        assert_eq!(c["ik_recovered"], 200, "{c}");
        assert!(
            c["ik_worst_error"].as_f64().is_some_and(|e| e <= 1e-10),
            "{c}"
        );
    }
}

#[test]
fn closed_pipe_does_not_panic() {
    // Close the reader at once (`kinc info … | true`), and after one byte of a long output
    // (`kinc generate … | head -c 1`), which is sure to write into the closed pipe.
    for (args, read) in [
        (&["info", "robots/roger.yaml"][..], 0),
        (&["generate", "robots/roger.yaml"][..], 1),
    ] {
        let mut child = command(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("kinc starts");
        let mut stdout = child.stdout.take().expect("piped stdout");
        if read > 0 {
            let mut byte = [0u8; 1];
            stdout.read_exact(&mut byte).expect("one byte of output");
        }
        drop(stdout);
        let output = child.wait_with_output().expect("kinc ends");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_ne!(
            output.status.code(),
            Some(101),
            "{args:?} panicked: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        // main.rs: a closed pipe ends the command quietly, with success.
        assert_eq!(output.status.code(), Some(0), "{args:?}: {stderr}");
    }
}

#[test]
fn xacro_files_expand_validate_and_report_with_notes() {
    let abb = "tests/data/xacro/abb/abb_irb2400_support/urdf/irb2400.xacro";
    let out = kinc(&["expand", abb, "--package-path", "tests/data/xacro/abb"])
        .expect_code(0, "kinc expand")
        .stdout();
    assert!(out.contains("<robot name=\"abb_irb2400\""), "{out}");
    assert!(
        out.contains("<joint name=\"joint_6-tool0\" type=\"fixed\">"),
        "{out}"
    );
    let info = kinc(&["info", abb, "--package-path", "tests/data/xacro/abb"])
        .expect_code(0, "kinc info")
        .stdout();
    assert!(info.contains("dof    6"), "{info}");
    // UR needs its args, as with ROS's xacro; a missing one is a located error (exit 1).
    let ur = "tests/data/xacro/ur_description/urdf/ur.urdf.xacro";
    let package = "ur_description=tests/data/xacro/ur_description";
    kinc(&[
        "validate",
        ur,
        "--package",
        package,
        "--arg",
        "ur_type=ur5e",
        "--arg",
        "name=ur5e",
    ])
    .expect_code(0, "kinc validate ur5e");
    let run = kinc(&[
        "validate",
        ur,
        "--package",
        package,
        "--arg",
        "ur_type=ur5e",
    ])
    .expect_code(1, "no name");
    assert!(
        run.stdout()
            .contains("error[bad-arg]: the arg `name` is not set"),
        "{}",
        run.stdout()
    );
    assert!(
        run.stdout().contains(&format!("--> {ur}:2:54")),
        "{}",
        run.stdout()
    );
    // An error in a macro body carries the call as a note; JSON has it too.
    let bad = "tests/corpus/xacro/unknown_link_in_macro.urdf.xacro";
    let run = kinc(&["validate", bad]).expect_code(1, "bad xacro");
    assert!(
        run.stdout().contains("note: in macro `segment` called at"),
        "{}",
        run.stdout()
    );
    let run = kinc(&["validate", bad, "--format", "json"]).expect_code(1, "bad xacro json");
    let json: Value =
        serde_json::from_str(run.stdout().lines().next().unwrap_or("")).expect("json");
    assert_eq!(json["code"], "unknown-link");
    assert!(
        json["notes"][0]
            .as_str()
            .is_some_and(|n| n.starts_with("in macro `segment`")),
        "{json}"
    );
    // A malformed option is a usage error.
    kinc(&["validate", ur, "--arg", "novalue"]).expect_code(2, "bad --arg");
}

#[test]
fn generate_check_passes_a_fresh_file_and_diffs_a_stale_one() {
    let path = temp_path("check.rs");
    let out = path.to_str().expect("a UTF-8 temp path");
    kinc(&["generate", "robots/planar_2r.yaml", "-o", out]).expect_code(0, "generate -o");
    let fresh = kinc(&["generate", "robots/planar_2r.yaml", "-o", out, "--check"]);
    let fresh = fresh.expect_code(0, "--check of a fresh file");
    assert!(fresh.stdout.is_empty(), "{}", fresh.stdout());
    // `./robots/…` names the same file: the header does not change with how the path is typed.
    kinc(&["generate", "./robots/planar_2r.yaml", "-o", out, "--check"])
        .expect_code(0, "--check with ./ in the robot path");

    let text = std::fs::read_to_string(&path).expect("the generated file");
    std::fs::write(
        &path,
        text.replace("pub struct Planar2r;", "pub struct Old;"),
    )
    .expect("edit the file");
    let stale = kinc(&["generate", "robots/planar_2r.yaml", "-o", out, "--check"]);
    let stale = stale.expect_code(1, "--check of a stale file");
    let diff = stale.stdout();
    assert!(
        diff.contains("-pub struct Old;") && diff.contains("+pub struct Planar2r;"),
        "{diff}"
    );
    assert!(stale.stderr.contains("is stale"), "{}", stale.stderr);
    let after = std::fs::read_to_string(&path).expect("the file");
    assert!(after.contains("pub struct Old;"), "--check wrote the file");
    let _ = std::fs::remove_file(&path);

    let missing = kinc(&["generate", "robots/planar_2r.yaml", "--check"]);
    missing.expect_code(2, "--check without -o");
}

#[test]
fn generate_lang_c_writes_a_header_and_a_source_into_a_folder() {
    let dir = temp_path("c-out");
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.to_str().expect("a UTF-8 temp path");
    let run = kinc(&["generate", "--lang", "c", "robots/ur5e.yaml", "-o", out]);
    let run = run.expect_code(0, "generate --lang c");
    assert!(run.stderr.contains("created folder"), "{}", run.stderr);
    let header = std::fs::read_to_string(dir.join("ur5e.h")).expect("ur5e.h");
    let source = std::fs::read_to_string(dir.join("ur5e.c")).expect("ur5e.c");
    assert!(
        header.contains("void ur5e_fk(const double *q, double *pose);"),
        "{header}"
    );
    assert!(source.contains("#include \"ur5e.h\""), "{source}");
    let check = || {
        kinc(&[
            "generate",
            "--lang",
            "c",
            "robots/ur5e.yaml",
            "-o",
            out,
            "--check",
        ])
    };
    check().expect_code(0, "--check of fresh C files");
    std::fs::write(dir.join("ur5e.c"), source.replace("ur5e_fk(", "old_fk(")).expect("edit");
    let stale = check();
    let stale = stale.expect_code(1, "--check of a stale C file");
    assert!(
        stale.stdout().contains("+void ur5e_fk("),
        "{}",
        stale.stdout()
    );
    assert!(stale.stderr.contains("ur5e.c is stale"), "{}", stale.stderr);
    // The C files go into a folder: there is no standard-output form.
    kinc(&["generate", "--lang", "c", "robots/ur5e.yaml"]).expect_code(2, "--lang c without -o");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn schema_output_and_init_write_a_working_starter() {
    let dir = temp_path("init");
    let _ = std::fs::remove_dir_all(&dir);
    let shown = dir.to_str().expect("a UTF-8 temp path");
    let run = kinc(&["init", "my_arm", "--dir", shown]).expect_code(0, "kinc init");
    assert!(run.stderr.contains("created folder"), "{}", run.stderr);
    let robot = dir.join("my_arm.yaml");
    let text = std::fs::read_to_string(&robot).expect("kinc init wrote my_arm.yaml");
    assert!(
        text.starts_with("# yaml-language-server: $schema=kinc-robot.schema.json\n"),
        "{text}"
    );
    let schema =
        std::fs::read_to_string(dir.join("kinc-robot.schema.json")).expect("the schema next to it");
    let printed = kinc(&["schema"]).expect_code(0, "kinc schema");
    assert_eq!(schema, printed.stdout());
    let robot_path = robot.to_str().expect("a UTF-8 path");
    kinc(&["validate", robot_path]).expect_code(0, "the starter validates");
    let info = kinc(&["info", robot_path, "--format", "json"]).json("info of the starter");
    assert_eq!(info["chains"][0]["ik"]["method"], "closed-form", "{info}");
    // Never overwrites a robot file.
    let again = kinc(&["init", "my_arm", "--dir", shown]).expect_code(2, "init twice");
    assert!(again.stderr.contains("exists already"), "{}", again.stderr);
    kinc(&["init", "not a name", "--dir", shown]).expect_code(2, "a bad name");

    let out = dir.join("schemas/robot.schema.json");
    let written = kinc(&["schema", "-o", out.to_str().expect("a UTF-8 path")]);
    let written = written.expect_code(0, "kinc schema -o");
    assert!(
        written.stderr.contains("$schema=robot.schema.json"),
        "{}",
        written.stderr
    );
    assert_eq!(
        std::fs::read_to_string(&out).expect("schema -o wrote the file"),
        printed.stdout()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_main_chain_of_a_urdf_with_a_base_leaf_is_the_arm() {
    // ROS-Industrial URDFs hang a fixed `base` frame off the root next to the arm.
    let file = "tests/data/urdf/abb_irb2400.urdf";
    let info = kinc(&["info", file, "--format", "json"]).json("info irb2400");
    assert_eq!(info["main_chain"]["tip"], "tool0", "{info}");
    assert_eq!(
        info["main_chain"]["why"], "the root-to-leaf chain with the most joints",
        "{info}"
    );
    let text = kinc(&["info", file]).expect_code(0, "info text");
    assert!(text.stdout().contains("main   "), "{}", text.stdout());
    kinc(&["fk", file, "--q", "0,0,0,0,0,0"]).expect_code(0, "fk without --chain");
}

#[test]
fn info_says_exactly_for_ideal_geometry() {
    let text = kinc(&["info", "robots/planar_2r.yaml"]).expect_code(0, "info planar_2r");
    let out = text.stdout();
    assert!(!out.contains("0.0e0"), "{out}");
    assert!(out.contains("exactly"), "{out}");
    let numeric = kinc(&["info", "robots/xarm6.yaml"]).expect_code(0, "info xarm6");
    assert!(
        !numeric.stdout().contains("numeric (numeric)"),
        "{}",
        numeric.stdout()
    );
}

#[test]
fn analyze_inverts_the_jacobian_for_a_velocity() {
    // Exercise 5(a)i, Eq. 4.19 at θ = (π/4, π/2): θ̇ = [l2c12, −l1c1 − l2c12]/(l1 l2 s2) for
    // v = (1, 0), that is (−√2/2, 0); Eq. 4.18: det J = l1 l2 s2 = 1.
    let r = kinc(&[
        "analyze",
        "robots/planar_2r.yaml",
        "--q",
        "pi/4,pi/2",
        "--velocity",
        "1,0",
        "--format",
        "json",
    ])
    .json("kinc analyze --velocity");
    assert_eq!(r["velocity"]["method"], "inverse");
    let qdot = numbers(&r["velocity"]["qdot"]);
    assert!(
        (qdot[0] + 0.5f64.sqrt()).abs() < 1e-12 && qdot[1].abs() < 1e-12,
        "{qdot:?}"
    );
    let det = r["determinant"].as_f64().expect("determinant");
    assert!((det - 1.0).abs() < 1e-12, "{det}");
    assert_eq!(r["pseudoinverse"]["kind"], "inverse");

    // The other elbow: det J = sin θ2 < 0.
    let text = kinc(&["analyze", "robots/planar_2r.yaml", "--q", "0.3,-1.2"])
        .expect_code(0, "kinc analyze")
        .stdout();
    let want = format!("determinant          {:.6}", (-1.2f64).sin());
    assert!(text.contains(&want), "no `{want}` in:\n{text}");

    // Fully extended, J has no inverse: the damped pseudoinverse, and the command says so.
    let singular = kinc(&[
        "analyze",
        "robots/planar_2r.yaml",
        "--q",
        "0,0",
        "--velocity",
        "0,1",
    ])
    .expect_code(0, "kinc analyze --velocity at a singularity")
    .stdout();
    assert!(
        singular.contains("damped pseudoinverse") && singular.contains("λ = 0.01"),
        "{singular}"
    );
    let bad = kinc(&["analyze", "robots/planar_2r.yaml", "--velocity", "1"])
        .expect_code(2, "--velocity with one value for two rows");
    assert!(
        bad.stderr.contains("1 value but the task has 2 rows"),
        "{}",
        bad.stderr
    );
}

#[test]
fn analyze_task_rows_and_the_gaze_pseudoinverse() {
    // Exercise 10(a): θ_gaze = θ_base + θ_eye, J = [1 1], J# = Jᵀ(JJᵀ)⁻¹ = [1/2, 1/2]ᵀ; the
    // chain world → left_eye also has the base's x and y, which do not turn the gaze.
    let r = kinc(&[
        "analyze",
        "robots/roger.yaml",
        "--chain",
        "world:left_eye",
        "--task",
        "gaze",
        "--velocity",
        "0.2",
        "--format",
        "json",
    ])
    .json("kinc analyze --task gaze");
    assert_eq!(r["task"], "gaze");
    assert_eq!(r["rows"], serde_json::json!(["wz"]));
    assert_eq!(numbers(&r["jacobian"][0]), [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(r["pseudoinverse"]["kind"], "right pseudoinverse");
    let pinv: Vec<f64> = (0..4)
        .flat_map(|i| numbers(&r["pseudoinverse"]["matrix"][i]))
        .collect();
    assert_eq!(pinv, [0.0, 0.0, 0.5, 0.5]);
    assert_eq!(r["rank"], 1);
    assert_eq!(r["redundant"], true);
    assert_eq!(r["singular"], false);
    assert_eq!(r["velocity"]["method"], "right pseudoinverse");
    assert_eq!(numbers(&r["velocity"]["qdot"]), [0.0, 0.0, 0.1, 0.1]);
    let text = kinc(&[
        "analyze",
        "robots/roger.yaml",
        "--chain",
        "world:left_eye",
        "--task",
        "gaze",
    ])
    .expect_code(0, "kinc analyze --task gaze")
    .stdout();
    assert!(
        text.contains("rank                 1 of 1 (redundant"),
        "{text}"
    );
    assert!(!text.contains("(singular"), "{text}");
    assert!(
        text.contains("right pseudoinverse J# = Jᵀ(JJᵀ)⁻¹"),
        "{text}"
    );

    // Rows by name; x,y is the planar task.
    let r = kinc(&[
        "analyze",
        "robots/planar_3r.yaml",
        "--q",
        "0.4,1.1,-0.7",
        "--task",
        "x,y",
        "--format",
        "json",
    ])
    .json("kinc analyze --task x,y");
    assert_eq!(r["task"], "planar");
    assert_eq!(r["redundant"], true);
    let bad = kinc(&["analyze", "robots/planar_3r.yaml", "--task", "x,x"])
        .expect_code(2, "a row named twice");
    assert!(bad.stderr.contains("twice"), "{}", bad.stderr);
}

#[test]
fn selfmotion_holds_the_tip_of_figure_4_25() {
    // Figure 4.25: the 3R arm (l = 1) with its tip at (−1, √2), from the pose whose last link
    // points straight up.
    let (wx, wy) = (-1.0, 2f64.sqrt() - 1.0);
    let c2: f64 = (wx * wx + wy * wy - 2.0) / 2.0;
    let t2 = c2.acos();
    let t1 = f64::atan2(wy, wx) - t2.sin().atan2(1.0 + c2);
    let q0 = [t1, t2, PI / 2.0 - t1 - t2];
    let svg = temp_path("selfmotion.svg");
    let out = svg.to_str().expect("a UTF-8 temporary path");
    let r = kinc(&[
        "selfmotion",
        "robots/planar_3r.yaml",
        "--q",
        &list(&q0),
        "--poses",
        "8",
        "--svg",
        out,
        "--format",
        "json",
    ])
    .json("kinc selfmotion");
    let picture = std::fs::read_to_string(&svg).expect("selfmotion --svg wrote the file");
    let _ = std::fs::remove_file(&svg);
    assert_eq!(r["end"], "closed");
    let target = numbers(&r["target"]);
    assert!((target[0] + 1.0).abs() < 1e-12 && (target[1] - 2f64.sqrt()).abs() < 1e-12);
    let drift = r["drift"].as_f64().expect("drift");
    assert!(drift < 1e-9, "{drift}");
    assert!(r["steps"].as_u64().expect("steps") > 100);
    assert_eq!(r["poses"].as_array().map(Vec::len), Some(8));
    assert_eq!(picture.matches("class=\"robot\"").count(), 8);

    let text = kinc(&[
        "selfmotion",
        "robots/planar_3r.yaml",
        "--q",
        &list(&q0),
        "--steps",
        "20",
    ])
    .expect_code(0, "kinc selfmotion --steps")
    .stdout();
    assert!(
        text.contains("path     20 steps") && text.contains("--steps"),
        "{text}"
    );
    let bad = kinc(&["selfmotion", "robots/planar_2r.yaml", "--q", "0.2,1"])
        .expect_code(2, "selfmotion of a chain that is not redundant");
    assert!(bad.stderr.contains("not redundant"), "{}", bad.stderr);
}

#[test]
fn planar_ik_says_which_pose_components_it_uses() {
    let run = kinc(&["ik", "robots/planar_2r.yaml", "--pose", "1,1,0.5,0,0,0,1"])
        .expect_code(0, "kinc ik off the plane");
    let text = run.stdout();
    assert!(
        text.contains("task    x, y (z and the orientation not used)"),
        "{text}"
    );
    assert!(
        text.contains("warning: the pose is 0.5 m off the chain's plane"),
        "{text}"
    );
    let r = kinc(&[
        "ik",
        "robots/planar_2r.yaml",
        "--pose",
        "1,1,0,0.7071067811865476,0,0,0.7071067811865476",
        "--format",
        "json",
    ])
    .json("kinc ik with a tilted rotation");
    assert_eq!(r["task"]["used"], serde_json::json!(["x", "y"]));
    // The orientation is not solved for, so it has no error to report (not an error of 0).
    for s in r["solutions"].as_array().expect("solutions") {
        assert!(s["rotation_error"].is_null(), "{s}");
        assert!(
            s["position_error"].as_f64().is_some_and(|e| e < 1e-12),
            "{s}"
        );
    }
    assert!(
        text.contains("error") && text.contains("m (orientation free)"),
        "{text}"
    );
    let warnings = r["warnings"].as_array().expect("warnings");
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0]
            .as_str()
            .is_some_and(|w| w.contains("tilts the plane's normal z by 1.570796 rad"))
    );
    let r = kinc(&[
        "ik",
        "robots/planar_3r.yaml",
        "--pose",
        "1,1,0,0,0,0.3826834323650898,0.9238795325112867",
        "--format",
        "json",
    ])
    .json("kinc ik in the plane");
    assert_eq!(r["warnings"], serde_json::json!([]));
    for s in r["solutions"].as_array().expect("solutions") {
        assert!(
            s["rotation_error"].as_f64().is_some_and(|e| e < 1e-12),
            "{s}"
        );
    }
    assert_eq!(
        r["task"]["used"],
        serde_json::json!(["x", "y", "rotation about z"])
    );

    let info = kinc(&["info", "robots/planar_2r.yaml"])
        .expect_code(0, "kinc info")
        .stdout();
    assert!(
        info.contains("task: x, y (z and the orientation not used)"),
        "{info}"
    );
    let help = kinc(&["ik", "--help"])
        .expect_code(0, "kinc ik --help")
        .stdout();
    assert!(
        help.contains("a planar chain uses the position in its plane"),
        "{help}"
    );
}

/// A UR5e pose file through the wrist singularity: q5 from 0.2 to -0.2 (exactly 0 at the 11th
/// pose), with a header, a comment and a blank line; the configurations it came from.
fn wrist_path_file(name: &str) -> (PathBuf, Vec<[f64; 6]>) {
    let mut text = String::from("x,y,z,qx,qy,qz,qw\n# q5 from 0.2 to -0.2\n\n");
    let mut configurations = Vec::new();
    for i in 0..21 {
        let q5 = if i == 10 { 0.0 } else { 0.2 - 0.02 * i as f64 };
        let q = [0.3, -1.2, 1.4, 0.3, q5, 0.5];
        let (pose, _) = fk("robots/ur5e.yaml", &q);
        text.push_str(&pose_argument(&pose).0);
        text.push('\n');
        configurations.push(q);
    }
    let path = temp_path(name);
    std::fs::write(&path, text).expect("write the pose file");
    (path, configurations)
}

#[test]
fn ik_poses_writes_one_json_line_per_pose() {
    let (path, configurations) = wrist_path_file("wrist_path_ik.csv");
    let ik_poses = |file: &PathBuf| {
        let file = file.to_str().expect("a UTF-8 temporary path");
        kinc(&["ik", "robots/ur5e.yaml", "--poses", file])
    };
    let out = ik_poses(&path).expect_code(0, "kinc ik --poses").stdout();
    let lines: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect();
    assert_eq!(lines.len(), configurations.len());
    for (i, (line, q)) in lines.iter().zip(&configurations).enumerate() {
        // Header, comment and blank line first: the poses are on lines 4 to 24.
        assert_eq!(line["line"], i + 4);
        let solutions = line["solutions"].as_array().expect("solutions");
        assert!(!solutions.is_empty(), "pose {i}");
        for s in solutions {
            assert!(s["position_error"].as_f64().expect("an error") < 1e-9);
        }
        // Away from the singularity the source configuration is among the solutions.
        if q[4] != 0.0 {
            assert!(
                solutions
                    .iter()
                    .any(|s| same_angles(&numbers(&s["q"]), q, 1e-7)),
                "pose {i}"
            );
        }
    }
    // A bad line is named with its file and line.
    let bad = temp_path("bad_poses.csv");
    std::fs::write(&bad, "0,0,0.5,0,0,0,1\n0,0,0.5,0,0\n").expect("write");
    let err = ik_poses(&bad).expect_code(2, "a short pose line").stderr;
    assert!(
        err.contains("bad_poses.csv:2") && err.contains("7 values"),
        "{err}"
    );
    let empty = temp_path("no_poses.csv");
    std::fs::write(&empty, "# nothing\n").expect("write");
    ik_poses(&empty).expect_code(2, "a file without poses");
}

#[test]
fn path_follows_one_branch_and_reports_the_wrist_singularity() {
    let (path, configurations) = wrist_path_file("wrist_path.csv");
    let seed = list(&configurations[0]);
    let path_json = |file: &PathBuf, what: &str| {
        let file = file.to_str().expect("a UTF-8 temporary path");
        let args = ["path", "robots/ur5e.yaml", "--poses", file, "--seed", &seed];
        kinc(&[&args[..], &["--format", "json"]].concat()).json(what)
    };
    let report = path_json(&path, "kinc path");
    assert_eq!(report["solved"], 21);
    let steps = report["path"].as_array().expect("path");
    assert_eq!(steps.len(), 21);
    // The branch of the seed all the way: each pose's own configuration, and at the
    // singularity the split of q4 + q6 the path came with.
    for (step, q) in steps.iter().zip(&configurations) {
        assert_eq!(step["reached"], true);
        assert!(
            same_angles(&numbers(&step["q"]), q, 1e-6),
            "{step} vs {q:?}"
        );
    }
    let events = report["events"].as_array().expect("events");
    let singular: Vec<&Value> = events.iter().filter(|e| e["kind"] == "singular").collect();
    assert_eq!(singular.len(), 1, "{events:?}");
    assert_eq!(singular[0]["pose"], 10);
    assert_eq!(singular[0]["line"], 14);
    assert!(singular[0]["sigma_min"].as_f64().expect("sigma_min") < 1e-6);
    assert!(
        events.iter().all(|e| e["kind"] != "branch-change"),
        "{events:?}"
    );
    // An unreachable pose in the middle is reported and the joints stay.
    let far = temp_path("far_path.csv");
    let text = std::fs::read_to_string(&path).expect("read");
    let mut lines: Vec<&str> = text.lines().collect();
    lines.insert(8, "5,5,5,0,0,0,1");
    std::fs::write(&far, lines.join("\n")).expect("write");
    let report = path_json(&far, "kinc path with a far pose");
    assert_eq!(report["solved"], 21);
    let unreachable: Vec<&Value> = report["events"]
        .as_array()
        .expect("events")
        .iter()
        .filter(|e| e["kind"] == "unreachable")
        .collect();
    assert_eq!(unreachable.len(), 1);
    assert_eq!(unreachable[0]["line"], 9);
    let text = kinc(&[
        "path",
        "robots/ur5e.yaml",
        "--poses",
        far.to_str().expect("a UTF-8 temporary path"),
        "--seed",
        &seed,
    ])
    .expect_code(0, "kinc path text")
    .stdout();
    assert!(text.contains("solved  21 of 22 poses"), "{text}");
    assert!(text.contains("unreachable"), "{text}");
}

#[test]
fn diff_reports_joint_changes_the_ik_class_and_the_tip_motion() {
    let original = std::fs::read_to_string(format!("{ROOT}/robots/ur5e.yaml")).expect("ur5e");
    // The base joint's offset 1 mm higher: the whole arm, and so the tip, moves 1 mm up.
    let raised = original.replacen("d: 0.1625", "d: 0.1635", 1);
    assert_ne!(raised, original);
    let raised_path = temp_path("ur5e_raised.yaml");
    std::fs::write(&raised_path, raised).expect("write");
    let raised_arg = raised_path.to_str().expect("a UTF-8 temporary path");
    let report = kinc(&[
        "diff",
        "robots/ur5e.yaml",
        raised_arg,
        "--samples",
        "200",
        "--format",
        "json",
    ])
    .json("kinc diff");
    assert_eq!(report["joints_added"], serde_json::json!([]));
    assert_eq!(report["joints_removed"], serde_json::json!([]));
    let changed = report["changed"].as_array().expect("changed");
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert_eq!(changed[0]["joint"], "shoulder_lift_joint");
    let moved = changed[0]["origin_translation"].as_f64().expect("moved");
    assert!((moved - 1e-3).abs() < 1e-12, "{moved}");
    assert_eq!(report["chain"]["ik_class_old"], "three-parallel");
    assert_eq!(report["chain"]["ik_class_new"], "three-parallel");
    let tip = &report["chain"]["tip"];
    let position = tip["position"].as_f64().expect("position");
    assert!((position - 1e-3).abs() < 1e-9, "{tip}");
    assert!(tip["rotation"].as_f64().expect("rotation") < 1e-12, "{tip}");

    // A file against itself: nothing changed.
    let same = kinc(&[
        "diff",
        "robots/ur5e.yaml",
        "robots/ur5e.yaml",
        "--samples",
        "10",
    ])
    .expect_code(0, "kinc diff of a file with itself")
    .stdout();
    assert!(same.contains("joints  the same"), "{same}");
    assert!(same.contains("(unchanged)"), "{same}");

    // A renamed joint: one removed, one added, and the tips are not compared.
    let renamed = original.replace("wrist_3_joint", "flange_joint");
    let renamed_path = temp_path("ur5e_renamed.yaml");
    std::fs::write(&renamed_path, renamed).expect("write");
    let report = kinc(&[
        "diff",
        "robots/ur5e.yaml",
        renamed_path.to_str().expect("a UTF-8 temporary path"),
        "--format",
        "json",
    ])
    .json("kinc diff, renamed");
    assert_eq!(report["joints_added"], serde_json::json!(["flange_joint"]));
    assert_eq!(
        report["joints_removed"],
        serde_json::json!(["wrist_3_joint"])
    );
    assert!(report["chain"]["tip"].is_null());
    kinc(&["diff", "robots/ur5e.yaml", raised_arg, "--samples", "0"]).expect_code(2, "no samples");
}
