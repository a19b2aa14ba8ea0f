//! The DH arms of `robots/` against an oracle that shares no code with kinc: the standard and
//! modified Denavit-Hartenberg link transforms written out as plain 4×4 matrix products from
//! their textbook definitions, over each robot's published table re-typed here.
//!
//! The tables are those of `shared/reference/robot-parameters.md` section (a) (its sources:
//! Universal Robots' DH article for the UR family, Corke's `mdl_puma560.m` and `mdl_stanford.m`,
//! Franka's `control_parameters.rst`, the iiwa_stack xacros, the Kinova Gen3 user guide, the
//! UFACTORY xArm 6 DH page and the fitted Lite 6 table), and Corke's `mdl_cobra600.m` for the
//! Cobra 600 SCARA. The comparison is of full poses (position and orientation), at the zero
//! pose and at random configurations within the limits; the oracle itself is anchored to tool
//! poses worked out by hand from the published numbers.

use kinc::eval::fk;
use kinc_tests::{random_configuration, rng, workspace_root};
use nalgebra::Matrix4;
use std::f64::consts::{FRAC_PI_2, PI};

/// Configurations tried per robot.
const SAMPLES: usize = 200;
/// Largest accepted difference between a pose entry of kinc and of the oracle (m, unitless).
const TOLERANCE: f64 = 1e-12;

/// Which textbook convention a table follows.
#[derive(Clone, Copy, Debug)]
enum Convention {
    /// Distal (Denavit-Hartenberg 1955, Paul): `A_i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)`.
    Standard,
    /// Proximal (Craig): `A_i = Rx(α_{i-1})·Tx(a_{i-1})·Rz(θ_i)·Tz(d_i)`; the row's `a` and `α`
    /// are `a_{i-1}` and `α_{i-1}`.
    Modified,
}

/// How a row moves: its joint variable adds to θ (revolute), to d (prismatic), or to nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Joint {
    Revolute,
    Prismatic,
    Fixed,
}
use Joint::{Fixed as F, Prismatic as P, Revolute as R};

/// One table row as published: joint, θ offset, d, a, α (metres, radians).
type Row = (Joint, f64, f64, f64, f64);

/// A published DH table, with the fixed transforms before its first and after its last row.
struct Table {
    file: &'static str,
    convention: Convention,
    base: Matrix4<f64>,
    rows: Vec<Row>,
    tool: Matrix4<f64>,
}

fn rot_z(angle: f64) -> Matrix4<f64> {
    let (s, c) = angle.sin_cos();
    Matrix4::new(
        c, -s, 0.0, 0.0, //
        s, c, 0.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    )
}

fn rot_x(angle: f64) -> Matrix4<f64> {
    let (s, c) = angle.sin_cos();
    Matrix4::new(
        1.0, 0.0, 0.0, 0.0, //
        0.0, c, -s, 0.0, //
        0.0, s, c, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    )
}

fn trans(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new(
        1.0, 0.0, 0.0, x, //
        0.0, 1.0, 0.0, y, //
        0.0, 0.0, 1.0, z, //
        0.0, 0.0, 0.0, 1.0,
    )
}

impl Table {
    /// The pose of the tool in the base frame at joint values `q` (one per moving row).
    fn forward(&self, q: &[f64]) -> Matrix4<f64> {
        let mut values = q.iter();
        let mut pose = self.base;
        for &(joint, theta0, d0, a, alpha) in &self.rows {
            let (theta, d) = match joint {
                R => (theta0 + values.next().expect("a value per joint"), d0),
                P => (theta0, d0 + values.next().expect("a value per joint")),
                F => (theta0, d0),
            };
            let link = match self.convention {
                Convention::Standard => {
                    rot_z(theta) * trans(0.0, 0.0, d) * trans(a, 0.0, 0.0) * rot_x(alpha)
                }
                Convention::Modified => {
                    rot_x(alpha) * trans(a, 0.0, 0.0) * rot_z(theta) * trans(0.0, 0.0, d)
                }
            };
            pose *= link;
        }
        assert!(
            values.next().is_none(),
            "{}: more values than joints",
            self.file
        );
        pose * self.tool
    }
}

/// The UR rows from d1, a2, a3, d4, d5, d6 (every UR has α = π/2, 0, 0, π/2, −π/2, 0).
fn ur_rows([d1, a2, a3, d4, d5, d6]: [f64; 6]) -> Vec<Row> {
    vec![
        (R, 0.0, d1, 0.0, FRAC_PI_2),
        (R, 0.0, 0.0, a2, 0.0),
        (R, 0.0, 0.0, a3, 0.0),
        (R, 0.0, d4, 0.0, FRAC_PI_2),
        (R, 0.0, d5, 0.0, -FRAC_PI_2),
        (R, 0.0, d6, 0.0, 0.0),
    ]
}

/// d1, a2, a3, d4, d5, d6 of each UR (Universal Robots' DH article).
const UR: [(&str, [f64; 6]); 7] = [
    (
        "ur3.yaml",
        [0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819],
    ),
    (
        "ur5.yaml",
        [0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823],
    ),
    (
        "ur10.yaml",
        [0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922],
    ),
    (
        "ur3e.yaml",
        [0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921],
    ),
    (
        "ur5e.yaml",
        [0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996],
    ),
    (
        "ur10e.yaml",
        [0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655],
    ),
    (
        "ur16e.yaml",
        [0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655],
    ),
];

/// Every DH robot of `robots/`, with its published table.
fn tables() -> Vec<Table> {
    let identity = Matrix4::identity();
    let mut out = Vec::new();
    for (file, dims) in UR {
        // DH frame 0 is the URDF's base_link_inertia, base rotated by π about z.
        out.push(Table {
            file,
            convention: Convention::Standard,
            base: rot_z(PI),
            rows: ur_rows(dims),
            tool: identity,
        });
    }
    out.push(Table {
        file: "puma560.yaml",
        convention: Convention::Standard,
        base: identity,
        rows: vec![
            (R, 0.0, 0.0, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.4318, 0.0),
            (R, 0.0, 0.15005, 0.0203, -FRAC_PI_2),
            (R, 0.0, 0.4318, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, -FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, 0.0),
        ],
        tool: identity,
    });
    out.push(Table {
        file: "stanford.yaml",
        convention: Convention::Standard,
        base: identity,
        rows: vec![
            (R, 0.0, 0.412, 0.0, -FRAC_PI_2),
            (R, 0.0, 0.154, 0.0, FRAC_PI_2),
            (P, -FRAC_PI_2, 0.0, 0.0203, 0.0),
            (R, 0.0, 0.0, 0.0, -FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, 0.0),
        ],
        tool: trans(0.0, 0.0, 0.263),
    });
    out.push(Table {
        file: "panda.yaml",
        convention: Convention::Modified,
        base: identity,
        rows: vec![
            (R, 0.0, 0.333, 0.0, 0.0),
            (R, 0.0, 0.0, 0.0, -FRAC_PI_2),
            (R, 0.0, 0.316, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.0825, FRAC_PI_2),
            (R, 0.0, 0.384, -0.0825, -FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.088, FRAC_PI_2),
            (F, 0.0, 0.107, 0.0, 0.0),
        ],
        tool: identity,
    });
    for (file, d1, d3, d5) in [
        ("iiwa14.yaml", 0.36, 0.42, 0.4),
        ("iiwa7.yaml", 0.34, 0.4, 0.4),
    ] {
        out.push(Table {
            file,
            convention: Convention::Standard,
            base: identity,
            rows: vec![
                (R, 0.0, d1, 0.0, -FRAC_PI_2),
                (R, 0.0, 0.0, 0.0, FRAC_PI_2),
                (R, 0.0, d3, 0.0, FRAC_PI_2),
                (R, 0.0, 0.0, 0.0, -FRAC_PI_2),
                (R, 0.0, d5, 0.0, -FRAC_PI_2),
                (R, 0.0, 0.0, 0.0, FRAC_PI_2),
                (R, 0.0, 0.126, 0.0, 0.0),
            ],
            tool: identity,
        });
    }
    // Gen3: the user guide's frame 0 is the base frame turned by π about x.
    out.push(Table {
        file: "gen3.yaml",
        convention: Convention::Standard,
        base: rot_x(PI),
        rows: vec![
            (R, 0.0, -0.2848, 0.0, FRAC_PI_2),
            (R, PI, -0.0118, 0.0, FRAC_PI_2),
            (R, PI, -0.4208, 0.0, FRAC_PI_2),
            (R, PI, -0.0128, 0.0, FRAC_PI_2),
            (R, PI, -0.3143, 0.0, FRAC_PI_2),
            (R, PI, 0.0, 0.0, FRAC_PI_2),
            (R, PI, -0.1674, 0.0, PI),
        ],
        tool: identity,
    });
    // xArm 6: the maker's table in mm; a2 and the θ offsets from their definitions.
    let a2 = (284.5f64.powi(2) + 53.5f64.powi(2)).sqrt() / 1000.0;
    let t2 = -(284.5f64 / 53.5).atan();
    out.push(Table {
        file: "xarm6.yaml",
        convention: Convention::Standard,
        base: identity,
        rows: vec![
            (R, 0.0, 0.267, 0.0, -FRAC_PI_2),
            (R, t2, 0.0, a2, 0.0),
            (R, -t2, 0.0, 0.0775, -FRAC_PI_2),
            (R, 0.0, 0.3425, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0, 0.076, -FRAC_PI_2),
            (R, 0.0, 0.097, 0.0, 0.0),
        ],
        tool: identity,
    });
    out.push(Table {
        file: "lite6.yaml",
        convention: Convention::Modified,
        base: identity,
        rows: vec![
            (R, 0.0, 0.2435, 0.0, 0.0),
            (R, -FRAC_PI_2, 0.0, 0.0, -FRAC_PI_2),
            (R, -FRAC_PI_2, 0.0, 0.2002, PI),
            (R, 0.0, 0.22761, 0.087, FRAC_PI_2),
            (R, 0.0, 0.0, 0.0, FRAC_PI_2),
            (R, 0.0, 0.0625, 0.0, -FRAC_PI_2),
        ],
        tool: identity,
    });
    // Adept Cobra 600 (a SCARA, robots/cobra600.urdf): Corke's mdl_cobra600.m, standard DH.
    out.push(Table {
        file: "cobra600.urdf",
        convention: Convention::Standard,
        base: identity,
        rows: vec![
            (R, 0.0, 0.387, 0.325, 0.0),
            (R, 0.0, 0.0, 0.275, PI),
            (P, 0.0, 0.0, 0.0, 0.0),
            (R, 0.0, 0.0, 0.0, 0.0),
        ],
        tool: identity,
    });
    out
}

/// The main chain of `robots/<file>`.
fn main_chain(file: &str) -> kinc::chain::Chain {
    let loaded = kinc::front::load(workspace_root().join("robots").join(file));
    assert!(
        loaded.diagnostics.is_empty(),
        "{file}:\n{}",
        loaded.render(false)
    );
    loaded
        .model
        .expect("a model")
        .main_chain()
        .expect("a main chain")
}

/// Largest entry difference between kinc's pose and the oracle's.
fn difference(kinc: &kinc::geom::Frame, oracle: &Matrix4<f64>) -> f64 {
    let m = kinc.to_matrix();
    (0..4)
        .flat_map(|r| (0..4).map(move |c| (r, c)))
        .map(|(r, c)| (m[r][c] - oracle[(r, c)]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn dh_arms_match_the_textbook_dh_product_of_their_published_tables() {
    let mut random = rng(5);
    let tables = tables();
    assert_eq!(
        tables.len(),
        16,
        "UR ×7, PUMA, Stanford, Panda, iiwa ×2, Gen3, xArm 6, Lite 6, Cobra 600"
    );
    for table in &tables {
        let chain = main_chain(table.file);
        let moving = table.rows.iter().filter(|row| row.0 != F).count();
        assert_eq!(chain.dof(), moving, "{}", table.file);
        let mut configurations = vec![vec![0.0; moving]];
        configurations.extend((0..SAMPLES).map(|_| random_configuration(&chain, &mut random)));
        for q in configurations {
            let (got, expected) = (fk(&chain, &q), table.forward(&q));
            let e = difference(&got, &expected);
            assert!(
                e < TOLERANCE,
                "{} at {q:?}: differs by {e:e}\nkinc {got:?}\noracle {expected}",
                table.file
            );
        }
    }
}

/// The oracle itself, against tool positions worked out by hand from the published numbers at
/// documented configurations (so a sign slip in `Table::forward` cannot hide).
#[test]
fn the_dh_oracle_reproduces_hand_worked_poses() {
    let find = |file: &str| {
        tables()
            .into_iter()
            .find(|t| t.file == file)
            .expect("a table")
    };
    let check = |file: &str, q: &[f64], position: [f64; 3], z_axis: [f64; 3]| {
        let pose = find(file).forward(q);
        for i in 0..3 {
            assert!(
                (pose[(i, 3)] - position[i]).abs() < 1e-12,
                "{file} at {q:?}: position {pose}"
            );
            assert!(
                (pose[(i, 2)] - z_axis[i]).abs() < 1e-12,
                "{file} at {q:?}: tool z axis {pose}"
            );
        }
    };
    // PUMA 560 qz (Corke's L pose): p560.fkine(qz) = transl(a2 + a3, −d3, d4), no rotation.
    check(
        "puma560.yaml",
        &[0.0; 6],
        [0.4318 + 0.0203, -0.15005, 0.4318],
        [0.0, 0.0, 1.0],
    );
    // UR5e zero (UR's article): the arm stretched along −x of UR's base frame, x = a2 + a3,
    // y = −(d4 + d6), z = d1 − d5, the tool z axis along −y; the chain starts at base_link,
    // which is that frame turned by π about z.
    check(
        "ur5e.yaml",
        &[0.0; 6],
        [0.425 + 0.3922, 0.1333 + 0.0996, 0.1625 - 0.0997],
        [0.0, 1.0, 0.0],
    );
    // Stanford at q = 0 (Corke's model, the boom at d3 = 0): the shoulder offset d2 along +y
    // less the boom offset a3 (x3 points along −y at θ3 = −90°), the tool straight up at
    // d1 + tool.
    check(
        "stanford.yaml",
        &[0.0; 6],
        [0.0, 0.154 - 0.0203, 0.412 + 0.263],
        [0.0, 0.0, 1.0],
    );
    // Panda zero (Franka's DH table): flange at (a7, 0, d1 + d3 + d5 − d_F), pointing down.
    check(
        "panda.yaml",
        &[0.0; 7],
        [0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107],
        [0.0, 0.0, -1.0],
    );
    // Gen3 zero (user guide): the arm straight up, the lateral offsets d2 and d4 on one side.
    check(
        "gen3.yaml",
        &[0.0; 7],
        [0.0, -(0.0118 + 0.0128), 0.2848 + 0.4208 + 0.3143 + 0.1674],
        [0.0, 0.0, 1.0],
    );
    // iiwa 14 zero: straight up, flange at d1 + d3 + d5 + d7.
    check(
        "iiwa14.yaml",
        &[0.0; 7],
        [0.0, 0.0, 0.36 + 0.42 + 0.4 + 0.126],
        [0.0, 0.0, 1.0],
    );
    // xArm 6 zero (UFACTORY manual): TCP at (207, 0, 112) mm, pointing down.
    check(
        "xarm6.yaml",
        &[0.0; 6],
        [0.207, 0.0, 0.112],
        [0.0, 0.0, -1.0],
    );
    // Cobra 600 qz (Corke): the arm stretched along x, a1 + a2 = 0.6, tool 0.387 m up and
    // pointing down (α2 = π).
    check(
        "cobra600.urdf",
        &[0.0; 4],
        [0.6, 0.0, 0.387],
        [0.0, 0.0, -1.0],
    );
    // Lite 6 zero: the upper arm a2 up, the forearm d4 back down and out by a3, the flange d6
    // below the wrist, pointing down.
    check(
        "lite6.yaml",
        &[0.0; 6],
        [0.087, 0.0, 0.2435 + 0.2002 - 0.22761 - 0.0625],
        [0.0, 0.0, -1.0],
    );
}
