//! The libm build of `kinc-no-std` (as built for a `#![no_std]` target) gives the same FK,
//! Jacobian and IK as its std build, to 1e-12, on random configurations of the UR5e, the
//! IRB 2400 and the Panda.

use kinc_no_std::{Evaluation, evaluate_irb2400, evaluate_panda, evaluate_ur5e};
use kinc_no_std_agreement::{Case, IRB2400, PANDA, UR5E};

/// Largest difference allowed between the two builds (pose entries in metres or unitless,
/// Jacobian entries, joint values in radians).
const TOLERANCE: f64 = 1e-12;

#[test]
fn the_crate_under_test_uses_libm() {
    assert_eq!(kinc_no_std::MATH_LIBRARY, "libm");
}

#[test]
fn ur5e_libm_equals_std() {
    let worst = compare("ur5e", UR5E, evaluate_ur5e);
    println!(
        "ur5e: {} configurations, largest difference {worst:.1e}",
        UR5E.len()
    );
}

#[test]
fn irb2400_libm_equals_std() {
    let worst = compare("irb2400", IRB2400, evaluate_irb2400);
    println!(
        "irb2400: {} configurations, largest difference {worst:.1e}",
        IRB2400.len()
    );
}

#[test]
fn panda_libm_equals_std() {
    let worst = compare("panda", PANDA, evaluate_panda);
    println!(
        "panda: {} configurations, largest difference {worst:.1e}",
        PANDA.len()
    );
}

/// Checks every case and returns the largest difference seen.
fn compare<const N: usize>(
    robot: &str,
    cases: &[Case<N>],
    evaluate: fn(&[f64; N]) -> Evaluation<N>,
) -> f64 {
    assert!(!cases.is_empty(), "{robot}: no reference cases");
    let mut worst: f64 = 0.0;
    let mut solved = 0;
    for case in cases {
        let (libm, std) = (evaluate(&case.q), &case.reference);
        let pose = largest_difference(std.pose.as_flattened(), libm.pose.as_flattened());
        let jacobian =
            largest_difference(std.jacobian.as_flattened(), libm.jacobian.as_flattened());
        assert!(
            pose <= TOLERANCE && jacobian <= TOLERANCE,
            "{robot} at {:?}: FK differs by {pose:.1e}, Jacobian by {jacobian:.1e}",
            case.q
        );
        assert_eq!(
            libm.count, std.count,
            "{robot} at {:?}: {} IK solutions with libm, {} with std",
            case.q, libm.count, std.count
        );
        // Every std solution has a libm one within the tolerance (angles compared modulo 2π:
        // all joints of the three robots are revolute).
        for reference in &std.solutions[..std.count] {
            let nearest = libm.solutions[..libm.count]
                .iter()
                .map(|s| largest_angle_difference(reference, s))
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest <= TOLERANCE,
                "{robot} at {:?}: the std solution {reference:?} is {nearest:.1e} from every libm one",
                case.q
            );
            worst = worst.max(nearest);
        }
        solved += usize::from(std.count > 0);
        worst = worst.max(pose).max(jacobian);
    }
    // The configurations are reachable by construction: IK must find them.
    assert_eq!(
        solved,
        cases.len(),
        "{robot}: IK found no solution for some configurations"
    );
    worst
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn largest_angle_difference(a: &[f64], b: &[f64]) -> f64 {
    let tau = std::f64::consts::TAU;
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let d = (x - y).rem_euclid(tau);
            d.min(tau - d)
        })
        .fold(0.0, f64::max)
}
