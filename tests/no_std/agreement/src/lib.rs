//! The reference results of the std build of `kinc-no-std`, written by `build.rs` for random
//! configurations of each robot; `tests/agreement.rs` compares the libm build with them.

use kinc_no_std::Evaluation;

/// One configuration and what the std build computed for it.
#[derive(Debug)]
pub struct Case<const N: usize> {
    /// The configuration.
    pub q: [f64; N],
    /// The std build's FK, Jacobian and IK at `q`.
    pub reference: Evaluation<N>,
}

include!(concat!(env!("OUT_DIR"), "/reference.rs"));
