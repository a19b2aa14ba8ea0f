//! The search classes on real offset-wrist arms (FANUC CRX-10iA, UFactory xArm 6, Rokae xMate
//! CR7, the shipped xArm 6) and on a 7-DOF arm that is not SRS with one joint given (Flexiv
//! Rizon 4, its URDF and the shipped file): recognised, and complete: the source
//! configuration of random poses recovered, every solution exact by FK, nothing a multi-start
//! numeric search finds missed.

use kinc::chain::Chain;
use kinc::ik::{Analysis, Solver};
use kinc_tests::{fixture, random_configuration, rng, workspace_root};

/// The offset-wrist fixtures: file, base and tip links, and the class each must get.
const ARMS: &[(&str, &str, &str, &str)] = &[
    (
        "urdf/offset-wrist/fanuc_crx10ia.urdf",
        "base_link",
        "tool0",
        "search/offset-wrist",
    ),
    (
        "urdf/offset-wrist/xarm6.urdf",
        "link_base",
        "link_eef",
        "search/offset-wrist/reversed",
    ),
    (
        "urdf/offset-wrist/xmatecr7_ik.urdf",
        "xMateCR7_base",
        "xMateCR7_link6",
        "search/offset-wrist",
    ),
    (
        "urdf/offset-wrist/rizon4.urdf",
        "base_link",
        "flange",
        "free-joint/search/offset-wrist/reversed",
    ),
];

/// The shipped robots with a search class, and the class each must get.
const SHIPPED: &[(&str, &str)] = &[
    ("robots/xarm6.yaml", "search/offset-wrist/reversed"),
    (
        "robots/rizon4.yaml",
        "free-joint/search/offset-wrist/reversed",
    ),
];

/// Random configurations per arm (the interpreter refines on the evaluator, slow in debug).
const ROUND_TRIPS: usize = 1_000;
/// Required fraction of poses whose source configuration is among the solutions: the
/// issue's goal. Measured over 1000 configurations: 1.000 on all four arms (0.999, 0.999,
/// 0.997 and 0.996 with the earlier uniform 256-point grid, before the scan sorted coarse
/// steps by the branches' bend and refined single crossings straight away).
const RECOVERY: f64 = 0.999;
/// Random poses per arm checked against a multi-start numeric search.
const COMPLETENESS_POSES: usize = 40;
/// Largest accepted FK error of a solution (m, rad).
const FK_TOLERANCE: f64 = 1e-10;
/// A solution matches the source configuration within this (rad).
const SAME: f64 = 1e-6;

fn load(path: &std::path::Path, ends: Option<(&str, &str)>) -> Chain {
    let model = kinc::front::load(path).model.expect("valid robot");
    match ends {
        Some((base, tip)) => model.chain(base, tip).expect("the chain"),
        None => model.main_chain().expect("a main chain"),
    }
}

fn residual(chain: &Chain, q: &[f64], target: &kinc::geom::Frame) -> f64 {
    let actual = kinc::eval::fk(chain, q).to_matrix();
    let (p, r) = kinc_runtime::ik::Task::POSE.residual(&target.to_matrix(), &actual);
    p.max(r)
}

fn same(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) <= SAME
    })
}

/// Source recovery and FK exactness over random configurations; returns the recovery rate.
fn round_trips(label: &str, chain: &Chain, analysis: &Analysis, trips: usize) -> f64 {
    let solver = Solver::new(chain, analysis);
    let mut random = rng(0x5ea5c4 ^ label.len() as u64);
    let mut recovered = 0;
    for _ in 0..trips {
        let q = random_configuration(chain, &mut random);
        let target = kinc::eval::fk(chain, &q);
        // A 7-DOF arm's given joint at the source's value.
        let solutions = solver.solve(&target, analysis.free.map(|f| q[f]));
        for s in &solutions {
            let e = residual(chain, &s.q, &target);
            assert!(
                e <= FK_TOLERANCE,
                "{label}: q {:?} solution {:?} off by {e:e}",
                q,
                s.q
            );
        }
        recovered += usize::from(solutions.iter().any(|s| same(&s.q, &q)));
    }
    recovered as f64 / trips as f64
}

#[test]
fn offset_wrist_arms_are_search_classes_and_recover_every_configuration() {
    let mut report = Vec::new();
    let mut low = Vec::new();
    let files = ARMS
        .iter()
        .map(|(file, base, tip, class)| (fixture(file), Some((*base, *tip)), *class))
        .chain(
            SHIPPED
                .iter()
                .map(|(file, class)| (workspace_root().join(file), None, *class)),
        );
    for (path, ends, class) in files {
        let label = path.display().to_string();
        let chain = load(&path, ends);
        let analysis = Analysis::of(&chain);
        assert_eq!(analysis.class_id(), class, "{label}: {:?}", analysis.reason);
        assert_eq!(analysis.method(), "search", "{label}");
        let rate = round_trips(&label, &chain, &analysis, ROUND_TRIPS);
        report.push(format!("{label}: recovered {rate:.4}"));
        if rate < RECOVERY {
            low.push(format!("{label}: recovered only {rate:.4}"));
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(low.is_empty(), "{}", low.join("\n"));
}

#[test]
fn offset_wrist_arms_miss_nothing_a_numeric_search_finds() {
    let mut report = Vec::new();
    for (file, base, tip, _) in ARMS {
        let chain = load(&fixture(file), Some((base, tip)));
        report.push(crate::ik_cases::miss_nothing_a_numeric_search_finds(
            file,
            &chain,
            COMPLETENESS_POSES,
        ));
    }
    for (shipped, _) in SHIPPED {
        let chain = load(&workspace_root().join(shipped), None);
        report.push(crate::ik_cases::miss_nothing_a_numeric_search_finds(
            shipped,
            &chain,
            COMPLETENESS_POSES,
        ));
    }
    eprintln!("{}", report.join("\n"));
}
