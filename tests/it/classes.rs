//! The IK class of every shipped robot's main chain, against the table in robots/README.md:
//! a change in classification is a change in behaviour and must be deliberate. The test robots
//! of `tests/robots/` reach the README's classes that no shipped robot has.

use kinc_tests::{robot_files, workspace_root};

/// Robot file → the class of its main chain.
const EXPECTED: &[(&str, &str)] = &[
    ("cobra600.urdf", "scara"),
    (
        "gen3.yaml",
        "free-joint/spherical-wrist/intersecting-shoulder",
    ),
    ("gp7.yaml", "spherical-wrist/parallel-elbow"),
    ("gp8.yaml", "spherical-wrist/parallel-elbow"),
    (
        "iiwa14.yaml",
        "free-joint/spherical-wrist/intersecting-shoulder",
    ),
    (
        "iiwa7.yaml",
        "free-joint/spherical-wrist/intersecting-shoulder",
    ),
    ("irb120.yaml", "spherical-wrist/parallel-elbow"),
    ("irb2400.yaml", "spherical-wrist/parallel-elbow"),
    ("irb4600.yaml", "spherical-wrist/parallel-elbow"),
    ("irb6640.yaml", "spherical-wrist/parallel-elbow"),
    ("kr16.yaml", "spherical-wrist/parallel-elbow"),
    ("kr6r900_2.yaml", "spherical-wrist/parallel-elbow"),
    ("kr6r900sixx.yaml", "spherical-wrist/parallel-elbow"),
    ("lite6.yaml", "spherical-wrist/parallel-elbow"),
    ("lrmate200id.yaml", "spherical-wrist/parallel-elbow"),
    ("m10ia.yaml", "spherical-wrist/parallel-elbow"),
    ("open_manipulator_x.yaml", "pan-pitch"),
    (
        "panda.yaml",
        "free-joint/spherical-shoulder/intersecting-shoulder",
    ),
    ("planar_1r.yaml", "planar-R"),
    ("planar_2p.yaml", "planar-PP"),
    ("planar_2r.yaml", "planar-RR"),
    ("planar_3r.yaml", "planar-RRR"),
    ("planar_pr.yaml", "planar-PR"),
    ("puma560.yaml", "spherical-wrist/parallel-elbow"),
    ("rizon4.yaml", "free-joint/search/offset-wrist/reversed"),
    ("roger.yaml", "planar-RR"),
    ("rx160.yaml", "spherical-wrist/parallel-elbow"),
    ("stanford.yaml", "spherical-wrist/prismatic-reach"),
    ("stereo_head.yaml", "planar-R"),
    ("tx2_60.yaml", "spherical-wrist/parallel-elbow"),
    ("tx90.yaml", "spherical-wrist/parallel-elbow"),
    ("ur10.yaml", "three-parallel"),
    ("ur10e.yaml", "three-parallel"),
    ("ur16e.yaml", "three-parallel"),
    ("ur3.yaml", "three-parallel"),
    ("ur3e.yaml", "three-parallel"),
    ("ur5.yaml", "three-parallel"),
    ("ur5e.yaml", "three-parallel"),
    ("xarm6.yaml", "search/offset-wrist/reversed"),
    ("youbot.yaml", "pan-pitch-roll"),
];

/// Chains solved numerically on purpose, with the words their reason must contain.
const NUMERIC: &[(&str, &str, &str)] = &[
    ("roger.yaml", "world:left_eye", "redundant"),
    ("roger.yaml", "world:right_eye", "redundant"),
    ("roger.yaml", "world:left_forearm", "redundant"),
    ("roger.yaml", "world:right_forearm", "redundant"),
];

#[test]
fn every_robot_has_its_expected_ik_class() {
    let files = robot_files();
    assert_eq!(
        files.len(),
        EXPECTED.len(),
        "a robot was added or removed: update EXPECTED and robots/README.md"
    );
    for path in files {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        let expected = EXPECTED
            .iter()
            .find(|(file, _)| *file == name)
            .map(|(_, class)| *class);
        let model = kinc::front::load(&path).model.expect("valid robot");
        let chain = model.main_chain().expect("a main chain");
        let analysis = kinc::ik::Analysis::of(&chain);
        assert_eq!(Some(analysis.class_id().as_str()), expected, "{name}");
        for chain in model.principal_chains() {
            let analysis = kinc::ik::Analysis::of(&chain);
            let label = chain.label();
            match NUMERIC
                .iter()
                .find(|(file, c, _)| *file == name && *c == label)
            {
                Some((_, _, why)) => {
                    assert!(
                        analysis.plan.is_none(),
                        "{name} {label} was expected to be numeric"
                    );
                    let reason = analysis.reason.unwrap_or_default();
                    assert!(reason.contains(why), "{name} {label}: {reason}");
                }
                None => assert!(
                    analysis.plan.is_some() || analysis.search.is_some(),
                    "{name} {label} lost its closed form (or search class): {:?}",
                    analysis.reason
                ),
            }
        }
    }
}

#[test]
fn the_robot_table_lists_every_class() {
    let table = std::fs::read_to_string(workspace_root().join("robots/README.md"))
        .expect("robots/README.md");
    for (file, class) in EXPECTED {
        let row = table
            .lines()
            .find(|l| l.starts_with(&format!("| `{file}`")))
            .unwrap_or_default();
        assert!(
            row.contains(&format!("`{class}`")),
            "robots/README.md: the row of {file} should name `{class}`"
        );
    }
}

/// Test robot in `tests/robots/` → the class of its main chain. Together with [`EXPECTED`] this
/// reaches every closed-form class of the README's IK table.
const TEST_ROBOTS: &[(&str, &str)] = &[
    ("hostile_names.yaml", "planar-RR"),
    ("puma560_calibrated.yaml", "spherical-wrist/parallel-elbow"),
    ("ur5e_calibrated.yaml", "three-parallel"),
    (
        "wrist_intersecting_shoulder.yaml",
        "spherical-wrist/intersecting-shoulder",
    ),
    (
        "wrist_parallel_shoulder.yaml",
        "spherical-wrist/parallel-shoulder",
    ),
    (
        "wrist_intersecting_elbow.yaml",
        "spherical-wrist/intersecting-elbow",
    ),
    (
        "shoulder_parallel_elbow.yaml",
        "spherical-shoulder/parallel-elbow",
    ),
    (
        "shoulder_intersecting_shoulder.yaml",
        "spherical-shoulder/intersecting-shoulder",
    ),
    (
        "shoulder_parallel_shoulder.yaml",
        "spherical-shoulder/parallel-shoulder",
    ),
    (
        "shoulder_intersecting_elbow.yaml",
        "spherical-shoulder/intersecting-elbow",
    ),
    (
        "shoulder_prismatic_reach.yaml",
        "spherical-shoulder/prismatic-reach",
    ),
    ("three_parallel_reversed.yaml", "three-parallel/reversed"),
    (
        "position_intersecting_shoulder.yaml",
        "position/intersecting-shoulder",
    ),
    (
        "position_parallel_shoulder.yaml",
        "position/parallel-shoulder",
    ),
    (
        "position_intersecting_elbow.yaml",
        "position/intersecting-elbow",
    ),
    ("position_prismatic_reach.yaml", "position/prismatic-reach"),
];

#[test]
fn every_test_robot_reaches_its_class() {
    let dir = workspace_root().join("tests/robots");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("tests/robots")
        .flatten()
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .filter(|name| name.ends_with(".yaml"))
        .collect();
    files.sort();
    let mut listed: Vec<String> = TEST_ROBOTS.iter().map(|(f, _)| f.to_string()).collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "a test robot was added or removed: update TEST_ROBOTS"
    );
    for (file, class) in TEST_ROBOTS {
        let model = kinc::front::load(dir.join(file))
            .model
            .expect("valid robot");
        let chain = model.main_chain().expect("a main chain");
        let analysis = kinc::ik::Analysis::of(&chain);
        assert_eq!(
            analysis.class_id(),
            *class,
            "{file}: {:?}",
            analysis.relations
        );
        assert!(analysis.plan.is_some(), "{file}: {:?}", analysis.reason);
    }
}
