//! End-to-end tests of the README's commands that `cli.rs` does not reach: `kinc project`,
//! `kinc triangulate`, `kinc schema`, `generate --chain/--name`, `analyze --force` and
//! `--encoder-bits`, `ellipsoids` with several `--q`, `check` on several robots, the README's pictures (redrawn and
//! rendered by a real SVG renderer), and the shipped
//! pose file through `ik --poses` and `path`. Every
//! number is compared with a formula written out here (the seed chapter's equations).

use serde_json::Value;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use std::process::Command;

/// The workspace root: robot paths are relative to it.
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// Runs `kinc ARGS...` from the workspace root: exit status, stdout, stderr.
fn kinc(args: &[&str]) -> (Option<i32>, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_kinc"))
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap_or_else(|e| panic!("cannot run kinc {args:?}: {e}"));
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Runs `kinc ARGS...`, which must succeed, and parses its standard output as JSON.
fn json(args: &[&str]) -> Value {
    let (code, stdout, stderr) = kinc(args);
    assert_eq!(code, Some(0), "kinc {args:?}:\n{stdout}\n{stderr}");
    serde_json::from_str(&stdout)
        .unwrap_or_else(|e| panic!("kinc {args:?}: not JSON ({e}):\n{stdout}"))
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

fn number(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn close(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
}

/// The stereo head's camera `side` (pinhole at y = ±0.08, turned by `pan` about z): the point
/// `p` of the head frame in camera coordinates (x along the optical axis).
fn in_camera(p: [f64; 3], y0: f64, pan: f64) -> [f64; 3] {
    let (s, c) = pan.sin_cos();
    let (x, y, z) = (p[0], p[1] - y0, p[2]);
    [c * x + s * y, -s * x + c * y, z]
}

/// Equations 4.12 and 4.13 with f = 64: u = −f·y/x, v = −f·z/x.
fn pixel(local: [f64; 3]) -> (f64, f64) {
    (-64.0 * local[1] / local[0], -64.0 * local[2] / local[0])
}

#[test]
fn project_follows_the_pinhole_equations() {
    let p = [1.0, 0.2, 0.1];
    let report = json(&[
        "project",
        "robots/stereo_head.yaml",
        "--camera",
        "left_camera",
        "--point",
        "1.0,0.2,0.1",
        "--joint",
        "left_pan=0.1",
        "--format",
        "json",
    ]);
    let local = in_camera(p, 0.08, 0.1);
    let (u, v) = pixel(local);
    assert!(
        close(&numbers(&report["camera_coordinates"]), &local, 1e-12),
        "{report}"
    );
    assert!((number(&report["u"]) - u).abs() < 1e-12, "{report}");
    assert!((number(&report["v"]) - v).abs() < 1e-12, "{report}");
    // The image is 128 px wide: |u| ≤ 64.
    assert_eq!(report["in_image"], Value::Bool(u.abs() <= 64.0), "{report}");
}

#[test]
fn triangulate_recovers_a_projected_point() {
    let p = [1.2, -0.15, 0.05];
    let (left, right) = (0.1, -0.05);
    let (ul, vl) = pixel(in_camera(p, 0.08, left));
    let (ur, vr) = pixel(in_camera(p, -0.08, right));
    let pixels = format!("{ul}:{vl},{ur}:{vr}");
    let report = json(&[
        "triangulate",
        "robots/stereo_head.yaml",
        "--cameras",
        "left_camera,right_camera",
        "--pixels",
        &pixels,
        "--joint",
        &format!("left_pan={left}"),
        "--joint",
        &format!("right_pan={right}"),
        "--format",
        "json",
    ]);
    assert!(close(&numbers(&report["point"]), &p, 1e-9), "{report}");
    assert!(number(&report["gap"]).abs() < 1e-9, "{report}");
    // Each range is the pinhole's distance to the point.
    let distance = |y0: f64| ((p[0]).powi(2) + (p[1] - y0).powi(2) + p[2].powi(2)).sqrt();
    assert!(
        close(
            &numbers(&report["ranges"]),
            &[distance(0.08), distance(-0.08)],
            1e-9
        ),
        "{report}"
    );
    // The localizability bound: k = atan(pixel error / f), one pixel by default.
    assert!(
        (number(&report["k"]) - (1.0f64 / 64.0).atan()).abs() < 1e-15,
        "{report}"
    );
}

#[test]
fn schema_prints_the_committed_json_schema() {
    let printed = json(&["schema"]);
    let committed: Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{ROOT}/schemas/kinc-robot.schema.json"))
            .expect("schemas/kinc-robot.schema.json"),
    )
    .expect("the committed schema is JSON");
    assert_eq!(
        printed, committed,
        "kinc schema and schemas/kinc-robot.schema.json differ"
    );
}

#[test]
fn generate_names_the_chain_it_is_asked_for() {
    let (code, code_text, stderr) = kinc(&[
        "generate",
        "robots/roger.yaml",
        "--chain",
        "base:left_endpoint",
        "--name",
        "LeftArm",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(code_text.contains("pub struct LeftArm;"), "{code_text}");
    assert!(
        code_text.contains("const BASE: &'static str = \"base\";"),
        "{code_text}"
    );
    assert!(
        code_text.contains("const TIP: &'static str = \"left_endpoint\";"),
        "{code_text}"
    );
    assert_eq!(
        code_text.matches("pub struct ").count(),
        1,
        "one chain only"
    );
    // --name without --chain, and a name that is not a Rust type name: usage errors.
    let (code, _, stderr) = kinc(&["generate", "robots/roger.yaml", "--name", "LeftArm"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("--name needs --chain"), "{stderr}");
    let (code, _, stderr) = kinc(&[
        "generate",
        "robots/roger.yaml",
        "--chain",
        "base:left_endpoint",
        "--name",
        "left arm",
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("not a Rust type name"), "{stderr}");
}

#[test]
fn analyze_gives_torques_and_encoder_resolution() {
    // Exercise 5 and Section 4.7.2 on the planar 2R (l1 = l2 = 1) at θ = (π/4, π/2).
    let report = json(&[
        "analyze",
        "robots/planar_2r.yaml",
        "--q",
        "pi/4,pi/2",
        "--force",
        "0,-1",
        "--encoder-bits",
        "8",
        "--format",
        "json",
    ]);
    let (q1, q12) = (FRAC_PI_4, FRAC_PI_4 + FRAC_PI_2);
    // τ = Jᵀf for f = (0, −1): −(row y of J) = (−(l1c1 + l2c12), −l2c12).
    let tau = numbers(&report["torques"]["tau"]);
    assert!(
        close(&tau, &[-(q1.cos() + q12.cos()), -q12.cos()], 1e-12),
        "{tau:?}"
    );
    assert!(close(
        &numbers(&report["torques"]["force"]),
        &[0.0, -1.0],
        0.0
    ));
    // One tick is 2π/2⁸ and maps to √λᵢ·tick along eigenvector i, λ = (3 ± √5)/2.
    let tick = 2.0 * PI / 256.0;
    assert!((number(&report["encoder"]["tick"]) - tick).abs() < 1e-18);
    assert_eq!(report["encoder"]["bits"], 8);
    let s5 = 5f64.sqrt();
    let lengths: Vec<f64> = report["encoder"]["resolution"]
        .as_array()
        .expect("axes")
        .iter()
        .map(|axis| number(&axis["length"]))
        .collect();
    let expected = [
        ((3.0 + s5) / 2.0).sqrt() * tick,
        ((3.0 - s5) / 2.0).sqrt() * tick,
    ];
    assert!(close(&lengths, &expected, 1e-15), "{lengths:?}");
}

#[test]
fn ellipsoids_report_every_configuration_given() {
    let configurations = [[0.3, 1.2], [-0.5, 0.8], [1.0, -2.0]];
    let mut args = vec!["ellipsoids", "robots/planar_2r.yaml", "--format", "json"];
    let texts: Vec<String> = configurations
        .iter()
        .map(|q| format!("{},{}", q[0], q[1]))
        .collect();
    for text in &texts {
        args.extend(["--q", text]);
    }
    let report = json(&args);
    let reported = report["configurations"].as_array().expect("configurations");
    assert_eq!(reported.len(), configurations.len(), "{report}");
    for (q, entry) in configurations.iter().zip(reported) {
        assert!(close(&numbers(&entry["q"]), q, 0.0), "{entry}");
        let (c1, s1) = (q[0].cos(), q[0].sin());
        let (c12, s12) = ((q[0] + q[1]).cos(), (q[0] + q[1]).sin());
        assert!(
            close(&numbers(&entry["tip"]), &[c1 + c12, s1 + s12, 0.0], 1e-12),
            "{entry}"
        );
        // JJᵀ of the unit 2R: trace 3 + 2cos θ2, determinant sin² θ2.
        let (trace, det) = (3.0 + 2.0 * q[1].cos(), q[1].sin().powi(2));
        let root = (trace * trace - 4.0 * det).sqrt();
        let lambda = [(trace + root) / 2.0, (trace - root) / 2.0];
        assert!(
            close(&numbers(&entry["eigenvalues"]), &lambda, 1e-12),
            "{entry}"
        );
        for (i, axis) in entry["velocity"]
            .as_array()
            .expect("axes")
            .iter()
            .enumerate()
        {
            assert!(
                (number(&axis["length"]) - lambda[i].sqrt()).abs() < 1e-12,
                "{entry}"
            );
        }
        for (i, axis) in entry["force"].as_array().expect("axes").iter().enumerate() {
            assert!(
                (number(&axis["length"]) - 1.0 / lambda[i].sqrt()).abs() < 1e-9,
                "{entry}"
            );
        }
    }
}

#[test]
fn check_passes_on_robots_of_every_kind() {
    for (file, class) in [
        ("robots/ur5e.yaml", "three-parallel"),
        ("robots/puma560.yaml", "spherical-wrist/parallel-elbow"),
        ("robots/stanford.yaml", "spherical-wrist/prismatic-reach"),
        (
            "robots/panda.yaml",
            "free-joint/spherical-shoulder/intersecting-shoulder",
        ),
        ("robots/youbot.yaml", "pan-pitch-roll"),
        ("robots/cobra600.urdf", "scara"),
        ("robots/planar_3r.yaml", "planar-RRR"),
    ] {
        let report = json(&["check", file, "--samples", "50", "--format", "json"]);
        let chains = report.as_array().expect("one entry per chain");
        assert!(!chains.is_empty(), "{file}");
        let main = &chains[0];
        assert_eq!(main["ik_class"], class, "{file}: {main}");
        for chain in chains {
            assert_eq!(chain["passed"], true, "{file}: {chain}");
            assert!(number(&chain["fk_error"]) <= 1e-12, "{file}: {chain}");
            assert!(number(&chain["ik_worst_error"]) <= 1e-10, "{file}: {chain}");
        }
    }
}

#[test]
fn the_shipped_pose_file_solves_and_its_path_crosses_one_singularity() {
    let file = "examples/poses/ur5e_wrist.csv";
    let (code, stdout, stderr) = kinc(&["ik", "robots/ur5e.yaml", "--poses", file]);
    assert_eq!(code, Some(0), "{stderr}");
    let lines: Vec<Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect();
    assert_eq!(lines.len(), 21);
    assert!(
        lines
            .iter()
            .all(|l| !l["solutions"].as_array().expect("solutions").is_empty())
    );
    let report = json(&[
        "path",
        "robots/ur5e.yaml",
        "--poses",
        file,
        "--seed",
        "0.3,-1.2,1.4,0.3,0.2,0.5",
        "--format",
        "json",
    ]);
    assert_eq!(report["solved"], 21);
    let events = report["events"].as_array().expect("events");
    assert_eq!(events.len(), 1, "{events:?}");
    assert_eq!(events[0]["kind"], "singular");
    assert_eq!(events[0]["line"], 14);
    // The seed's branch, q5 falling by 0.02 a pose.
    for (i, step) in report["path"].as_array().expect("path").iter().enumerate() {
        let q = numbers(&step["q"]);
        let q5 = if i == 10 { 0.0 } else { 0.2 - 0.02 * i as f64 };
        assert!((q[4] - q5).abs() < 1e-9, "pose {i}: {q:?}");
    }
}

/// The README's pictures: its commands draw the committed files byte for byte, and a real SVG
/// renderer (librsvg's `rsvg-convert`, which `.ci/run` installs) draws each without a warning,
/// at the figure's size, with its content inside a blank margin (nothing cut off at an edge).
#[test]
fn readme_pictures_are_what_its_commands_draw_and_render_whole() {
    let readme = std::fs::read_to_string(format!("{ROOT}/README.md")).expect("README.md");
    let commands: Vec<String> = readme
        .replace("\\\n", " ")
        .lines()
        .filter(|line| line.starts_with("kinc ") && line.contains("--svg docs/images/"))
        .map(str::to_string)
        .collect();
    let linked = readme.matches("](docs/images/").count();
    assert!(commands.len() == 3 && linked == 3, "{commands:?}");

    let scratch = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("readme-pictures");
    std::fs::create_dir_all(&scratch).expect("a scratch folder");
    for command in &commands {
        let words: Vec<&str> = command.split_whitespace().skip(1).collect();
        let committed = words
            .iter()
            .find(|w| w.starts_with("docs/images/"))
            .expect("the picture's path");
        let drawn = scratch.join(committed.trim_start_matches("docs/images/"));
        let drawn_str = drawn.to_str().expect("a UTF-8 path");
        let args: Vec<&str> = words
            .iter()
            .map(|w| if w == committed { drawn_str } else { w })
            .collect();
        let (code, stdout, stderr) = kinc(&args);
        assert_eq!(code, Some(0), "{command}:\n{stdout}\n{stderr}");
        let svg = std::fs::read_to_string(&drawn).expect("the drawn picture");
        let committed_svg =
            std::fs::read_to_string(format!("{ROOT}/{committed}")).expect("the README's picture");
        assert!(
            svg == committed_svg,
            "{committed} is stale: run `{command}`"
        );

        let png = drawn.with_extension("png");
        let rendered = Command::new("rsvg-convert")
            .arg(&drawn)
            .arg("-o")
            .arg(&png)
            .output()
            .expect("rsvg-convert (apt-get install librsvg2-bin) renders the README's pictures");
        let warnings = String::from_utf8_lossy(&rendered.stderr);
        assert!(
            rendered.status.success() && warnings.is_empty(),
            "{committed}: {warnings}"
        );
        check_rendered(committed, &svg, &png);
    }
}

/// A rendered picture (8-bit RGB or RGBA) has the SVG's size, a blank margin of 3 pixels all
/// round, and drawn content over at least a twentieth of its area.
fn check_rendered(name: &str, svg: &str, png: &std::path::Path) {
    let document = roxmltree::Document::parse(svg).expect("SVG");
    let size = |key: &str| -> u32 {
        let value: f64 = document
            .root_element()
            .attribute(key)
            .and_then(|v| v.parse().ok())
            .expect("the figure's size");
        value.ceil() as u32
    };
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png).expect("the rendered picture"),
    ));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut pixels = vec![0; reader.output_buffer_size().expect("a PNG size")];
    let frame = reader.next_frame(&mut pixels).expect("a PNG frame");
    assert_eq!(frame.bit_depth, png::BitDepth::Eight, "{name}");
    let (width, height) = (frame.width, frame.height);
    assert_eq!((width, height), (size("width"), size("height")), "{name}");
    let channels = frame.line_size / width as usize;
    // Blank: white, or nothing at all (the last row of a figure whose height is not a whole
    // number of pixels is only partly covered by its white background).
    let white = |x: u32, y: u32| {
        let at = y as usize * frame.line_size + x as usize * channels;
        let pixel = &pixels[at..at + channels];
        pixel[..3].iter().all(|&c| c == 255) || (channels == 4 && pixel[3] == 0)
    };
    let margin = 3;
    for y in 0..height {
        for x in 0..width {
            let edge = x < margin || y < margin || x >= width - margin || y >= height - margin;
            assert!(!edge || white(x, y), "{name}: drawn at its edge ({x}, {y})");
        }
    }
    let drawn = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .filter(|&(x, y)| !white(x, y))
        .count();
    assert!(
        drawn * 20 >= (width * height) as usize,
        "{name}: only {drawn} drawn pixels"
    );
}
