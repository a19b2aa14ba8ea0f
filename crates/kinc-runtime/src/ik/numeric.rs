//! The numeric fallback for chains without a closed form: damped least squares from
//! deterministic restart seeds spread over the joint limits.

use super::finish::finish;
use super::refine::{ExactChain, Objective, damped_least_squares};
use super::solutions::{Candidates, Sink};
use crate::__private::tolerance::ACCEPT;
use nalgebra::SMatrix;

/// Numeric IK: Levenberg–Marquardt style Gauss–Newton from each seed, for chains without a
/// closed form. Converged results go through the same checks as closed-form ones.
pub fn numeric<const N: usize, const RAW: usize, F, J>(
    target: &[[f64; 4]; 4],
    chain: &ExactChain<'_, N, F, J>,
    seeds: &[[f64; N]],
    out: &mut impl Sink<N>,
) where
    F: Fn(&[f64; N]) -> [[f64; 4]; 4],
    J: Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
{
    let mut raw = Candidates::<N, RAW>::new();
    // A chain without joints has one configuration, the empty one: a solution when its fixed
    // tip pose is the target.
    let only = [[0.0; N]];
    let seeds = if N == 0 { &only[..] } else { seeds };
    for seed in seeds {
        let mut q = *seed;
        let residual =
            damped_least_squares(&mut q, target, chain, 100, 1e-3, true, Objective::Solve);
        if residual <= ACCEPT && q.iter().all(|x| x.is_finite()) {
            // Flagged, so that `finish` checks every numeric solution's Jacobian for a
            // singularity (numeric solves are slow anyway; closed forms check only flagged ones).
            raw.push(q, [0.0; N], [1.0; N], true);
        }
    }
    finish(&raw, target, chain, out);
}

/// Deterministic restart seeds within the limits: the configuration nearest zero, then points
/// of a Halton sequence (bases 2, 3, 5, …) over the limits (`±π` for unbounded angles,
/// `±1 m` for unbounded translations). A `const fn`, so generated code computes its seed table
/// at compile time from its limits.
///
/// ```
/// const SEEDS: [[f64; 2]; 3] = kinc_runtime::__private::seeds(&[-1.0, 0.0], &[1.0, f64::INFINITY], &[true, false]);
/// assert_eq!(SEEDS[0], [0.0, 0.0]);
/// // Then Halton points: 1/2 along the first range, 1/3 along the second.
/// assert_eq!(SEEDS[1], [0.0, 1.0 / 3.0]);
/// ```
pub const fn seeds<const N: usize, const S: usize>(
    lower: &[f64; N],
    upper: &[f64; N],
    revolute: &[bool; N],
) -> [[f64; N]; S] {
    const PRIMES: [u32; 8] = [2, 3, 5, 7, 11, 13, 17, 19];
    let mut out = [[0.0; N]; S];
    let mut s = 0;
    while s < S {
        let mut i = 0;
        while i < N {
            let default = if revolute[i] {
                core::f64::consts::PI
            } else {
                1.0
            };
            let lo = if lower[i].is_finite() {
                lower[i]
            } else {
                -default
            };
            let hi = if upper[i].is_finite() {
                upper[i]
            } else {
                default
            };
            out[s][i] = if s == 0 {
                // 0 clamped into [lo, hi].
                if 0.0 < lo {
                    lo
                } else if 0.0 > hi {
                    hi
                } else {
                    0.0
                }
            } else {
                lo + (hi - lo) * halton(s as u32, PRIMES[i % PRIMES.len()])
            };
            i += 1;
        }
        s += 1;
    }
    out
}

const fn halton(mut index: u32, base: u32) -> f64 {
    let mut f = 1.0;
    let mut r = 0.0;
    while index > 0 {
        f /= base as f64;
        r += f * (index % base) as f64;
        index /= base;
    }
    r
}
