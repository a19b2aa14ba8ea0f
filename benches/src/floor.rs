//! The `sin_cos` floor: the cost of exactly the trigonometric calls a chain's FK must make.
//!
//! Generated FK calls `sin_cos` once per revolute joint and otherwise only multiplies and
//! adds, so the floor tells how close the generated code is to the least it can cost.
//! [`generated_trig_calls`] counts the calls in the generated `fk_matrix`, and the tests
//! check that the floor makes exactly as many.
//!
//! ```
//! assert_eq!(kinc_bench::floor::generated_trig_calls("ur5e.yaml"), 6);
//! let floor = kinc_bench::floor::sin_cos_floor(&[0.0_f64, 1.0]);
//! assert_eq!(floor[1], 1.0_f64.sin_cos());
//! ```

/// One `sin_cos` per joint variable: the floor of an all-revolute chain's FK.
#[inline]
pub fn sin_cos_floor<const N: usize>(q: &[f64; N]) -> [(f64, f64); N] {
    std::array::from_fn(|i| q[i].sin_cos())
}

/// The number of `sin_cos`, `sin` and `cos` calls in the generated `fk_matrix` of a shipped
/// robot's default chain (generated here with `kinc::back::rust::generate`, as `kinc-build`
/// does).
pub fn generated_trig_calls(file: &str) -> usize {
    let model = crate::robots::model(file);
    let chains: Vec<_> = kinc::compile::named_chains(&model)
        .into_iter()
        .take(1)
        .collect();
    let code = kinc::back::rust::generate(&model, file, &chains);
    let start = code.find("pub fn fk_matrix").unwrap_or(0);
    let rest = &code[start..];
    let end = rest[1..].find("pub fn ").map_or(rest.len(), |i| i + 1);
    let fk = &rest[..end];
    ["math::sin_cos(", "math::sin(", "math::cos("]
        .iter()
        .map(|call| fk.matches(call).count())
        .sum()
}
