//! The floating-point functions that are not in `core`: with the `std` feature (the default)
//! they are the standard library's, with `libm` (and `std` off) the `libm` crate's, so the
//! runtime and generated code build for `#![no_std]` targets. Everything in kinc that needs a
//! square root or a trigonometric function calls it through here, never through `f64::`
//! methods (which need `std`).
//!
//! # Example
//!
//! ```
//! use kinc_runtime::math;
//! let (s, c) = math::sin_cos(0.5);
//! assert!((s * s + c * c - 1.0).abs() < 1e-15);
//! assert_eq!(math::sqrt(9.0), 3.0);
//! ```

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("kinc-runtime needs the `std` feature or the `libm` feature for its math");

/// Which library the functions come from in this build: `"std"` or `"libm"`.
///
/// ```
/// assert_eq!(kinc_runtime::math::LIBRARY, "std");
/// ```
pub const LIBRARY: &str = if cfg!(feature = "std") { "std" } else { "libm" };

macro_rules! unary {
    ($($(#[$doc:meta])* $name:ident => $libm:ident;)*) => {$(
        $(#[$doc])*
        #[inline(always)]
        pub fn $name(x: f64) -> f64 {
            #[cfg(feature = "std")]
            {
                x.$name()
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$libm(x)
            }
        }
    )*};
}

unary! {
    /// The square root.
    sqrt => sqrt;
    /// The sine (radians).
    sin => sin;
    /// The cosine (radians).
    cos => cos;
    /// The tangent (radians).
    tan => tan;
    /// The arc cosine, in `[0, π]`.
    acos => acos;
    /// The arc sine, in `[-π/2, π/2]`.
    asin => asin;
    /// The largest integer not above `x`.
    floor => floor;
    /// `x` rounded to the nearest integer, halves away from zero.
    round => round;
}

/// `(sin x, cos x)`.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(feature = "std")]
    {
        x.sin_cos()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sincos(x)
    }
}

/// The four-quadrant arc tangent of `y/x`, in `(-π, π]` (the library's; see
/// [`crate::subproblem::atan2`] for the faster one generated IK uses).
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        y.atan2(x)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::atan2(y, x)
    }
}

/// `√(x² + y²)` without undue overflow.
#[inline(always)]
pub fn hypot(x: f64, y: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.hypot(y)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::hypot(x, y)
    }
}
