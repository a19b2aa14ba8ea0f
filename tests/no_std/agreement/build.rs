//! Runs the std build of `kinc-no-std` on seeded random configurations of each robot and
//! writes its results, exactly (`{:?}` of an `f64` reads back to the same value), as
//! `$OUT_DIR/reference.rs`.

use kinc::sample::SplitMix64;
use kinc_no_std::{evaluate_irb2400, evaluate_panda, evaluate_ur5e, irb2400, panda, ur5e};
use std::fmt::Write;

/// Configurations per robot.
const CASES: usize = 300;

fn main() {
    assert_eq!(
        kinc_no_std::MATH_LIBRARY,
        "std",
        "the reference build uses std's math"
    );
    let mut rng = SplitMix64::new(13);
    let mut code = String::from("// Written by build.rs: the std build's results.\n\n");
    cases(
        &mut code,
        "UR5E",
        &mut rng,
        &ur5e::Ur5e::LOWER,
        &ur5e::Ur5e::UPPER,
        evaluate_ur5e,
    );
    cases(
        &mut code,
        "IRB2400",
        &mut rng,
        &irb2400::Irb2400::LOWER,
        &irb2400::Irb2400::UPPER,
        evaluate_irb2400,
    );
    cases(
        &mut code,
        "PANDA",
        &mut rng,
        &panda::Panda::LOWER,
        &panda::Panda::UPPER,
        evaluate_panda,
    );
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    std::fs::write(out.join("reference.rs"), code).expect("write reference.rs");
}

/// Writes `pub const NAME: &[Case<N>]`: configurations drawn uniformly within the limits
/// (within ±π where a joint is unbounded), each with the std build's evaluation.
fn cases<const N: usize>(
    code: &mut String,
    name: &str,
    rng: &mut SplitMix64,
    lower: &[f64; N],
    upper: &[f64; N],
    evaluate: fn(&[f64; N]) -> kinc_no_std::Evaluation<N>,
) {
    let _ = writeln!(
        code,
        "/// The std build's results for random configurations."
    );
    let _ = writeln!(code, "pub const {name}: &[Case<{N}>] = &[");
    for _ in 0..CASES {
        let q: [f64; N] = std::array::from_fn(|i| {
            let pi = std::f64::consts::PI;
            rng.uniform(lower[i].max(-pi), upper[i].min(pi))
        });
        let _ = writeln!(
            code,
            "    Case {{ q: {q:?}, reference: kinc_no_std::{:?} }},",
            evaluate(&q)
        );
    }
    let _ = writeln!(code, "];");
}
