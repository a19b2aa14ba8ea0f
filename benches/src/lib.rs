//! # kinc-bench
//!
//! Benchmarks of kinc-generated kinematics against kinc's own numeric evaluator and against
//! peer libraries, all in one run and on the same inputs, and the report that turns the
//! measured medians into `docs/BENCHMARKS.md`.
//!
//! * `cargo test -p kinc-bench` checks every peer against kinc first (a benchmark of a wrong
//!   peer is worthless): `k`'s FK and Jacobian, `rs-opw-kinematics`' FK, and (with the
//!   `ik-geo` feature) IK-Geo's FK equal the generated code on random configurations.
//! * `cargo bench -p kinc-bench` times everything with criterion and writes
//!   `target/criterion/kinc-bench-run.json` (machine, load, IK accuracy).
//! * `cargo run -p kinc-bench --release --bin report` writes `docs/BENCHMARKS.md`.
//!
//! The robots are compiled by `build.rs` through `kinc-build`, exactly as a downstream crate
//! does; [`generated`] holds the generated types.
//!
//! # Example
//!
//! ```
//! use kinc_bench::{generated::Ur5e, inputs, k_peer::KChain, robots};
//! use kinc_runtime::Kinematics;
//! let chain = robots::chain("ur5e.yaml");
//! let k = KChain::new(&chain);
//! let q = inputs::configurations::<6>(&chain, 1, 7)[0];
//! let d = kinc_bench::max_difference(&k.fk_matrix(&q), &Ur5e::fk_matrix(&q));
//! assert!(d < 1e-12);
//! ```

pub mod floor;
pub mod ik;
#[cfg(feature = "ik-geo")]
pub mod ikgeo_peer;
pub mod inputs;
pub mod k_peer;
pub mod opw_peer;
pub mod robots;
pub mod run;

/// The kinematics that `build.rs` generated with `kinc-build`, one module per robot file.
#[allow(missing_docs, clippy::all)]
pub mod generated {
    kinc_runtime::include_kinematics!("ur5e");
    kinc_runtime::include_kinematics!("panda");
    kinc_runtime::include_kinematics!("planar_3r");
    kinc_runtime::include_kinematics!("irb2400");
    kinc_runtime::include_kinematics!("kr6r900_2");
    kinc_runtime::include_kinematics!("ur5");
    kinc_runtime::include_kinematics!("irb6640");
    kinc_runtime::include_kinematics!("xarm6");
}

/// A 4×4 row-major homogeneous matrix, the exchange format between libraries here.
pub type Matrix4 = [[f64; 4]; 4];

/// Largest absolute difference between the entries of two 4×4 matrices.
///
/// ```
/// let mut a = [[0.0; 4]; 4];
/// let b = a;
/// a[1][3] = 0.5;
/// assert_eq!(kinc_bench::max_difference(&a, &b), 0.5);
/// ```
pub fn max_difference(a: &Matrix4, b: &Matrix4) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The distance between the origins of two poses (m).
///
/// ```
/// let mut a = [[0.0; 4]; 4];
/// let b = a;
/// a[0][3] = 3.0;
/// a[1][3] = 4.0;
/// assert_eq!(kinc_bench::position_error(&a, &b), 5.0);
/// ```
pub fn position_error(a: &Matrix4, b: &Matrix4) -> f64 {
    (0..3)
        .map(|r| (a[r][3] - b[r][3]).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The angle of the rotation between two poses (rad), computed stably from the Frobenius
/// distance of the rotation parts: `‖Ra − Rb‖_F = 2√2 · sin(θ/2)`.
///
/// ```
/// let (s, c) = 0.25_f64.sin_cos();
/// let a = [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
/// let mut b = a;
/// (b[0][0], b[0][1], b[1][0], b[1][1]) = (1.0, 0.0, 0.0, 1.0);
/// assert!((kinc_bench::rotation_error(&a, &b) - 0.25).abs() < 1e-12);
/// ```
pub fn rotation_error(a: &Matrix4, b: &Matrix4) -> f64 {
    let frobenius = (0..3)
        .flat_map(|r| (0..3).map(move |c| (r, c)))
        .map(|(r, c)| (a[r][c] - b[r][c]).powi(2))
        .sum::<f64>()
        .sqrt();
    2.0 * (frobenius / (2.0 * std::f64::consts::SQRT_2))
        .min(1.0)
        .asin()
}
