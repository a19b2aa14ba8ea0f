//! Every tolerance of the compiler, in one place: when axes count as parallel or
//! intersecting, angles as right angles, vectors as zero, and generated constants as the
//! short decimals they are rounding noise of. (The generated code's own tolerances, shared
//! with kinc's interpreter, are the runtime's: `kinc_runtime::__private::tolerance`.)
//!
//! # Example
//!
//! ```
//! use kinc::tolerance;
//! // A calibrated robot's axes, off by 1e-4 rad, still count as parallel.
//! assert!(1e-4 < tolerance::PARALLEL && tolerance::PARALLEL < tolerance::NOT_PARALLEL);
//! ```

/// Axes within this angle (rad) count as parallel: for the IK classes, and for planar chains
/// (every revolute axis along the plane's normal, every prismatic axis across it).
pub const PARALLEL: f64 = 1e-3;

/// Axes that a class needs apart must be at least this far from parallel (rad), so that a
/// chain near the boundary is not classified one way and idealized the other.
pub const NOT_PARALLEL: f64 = 10.0 * PARALLEL;

/// Axes within this distance of a common point, relative to the chain's reach, count as
/// intersecting.
pub const INTERSECTING: f64 = 1e-3;

/// The smallest length scale a chain is given (m): a chain whose joint points and tip all
/// coincide (a bare wrist) has no length of its own. Distance tolerances are relative to the
/// chain's size above it, so a 0.1 mm arm is judged as a 1 m arm is.
pub const MIN_REACH: f64 = 1e-6;

/// A chain whose axes move less than this (rad or m) onto the ideal geometry of its class is
/// that geometry (the rest is rounding in the file's numbers); beyond it the class solves an
/// idealized geometry ([`crate::ik::Analysis::idealized`]).
pub const IDEALIZED: f64 = 1e-12;

/// Two lines whose directions' cross product is shorter than this are parallel when their
/// distance is measured (so the distance is taken across them).
pub const NUMERICALLY_PARALLEL: f64 = 1e-9;

/// A constant vector within this relative distance of a constant rotation axis lies along it,
/// and the rotation leaves it as it is.
pub const ALONG_AXIS: f64 = 1e-15;

/// Angles closer than this to a multiple of π/2 are treated as exactly that multiple
/// ([`crate::geom::sin_cos`]).
pub const RIGHT_ANGLE: f64 = 1e-12;

/// A joint axis (or a quaternion) shorter than this is zero: an error where a direction is
/// needed.
pub const ZERO_LENGTH: f64 = 1e-12;

/// Joint axes whose length differs from 1 by more than this are reported (and normalised).
pub const UNIT_AXIS: f64 = 1e-9;

/// A generated constant within this many units in the last place of a short decimal (or a
/// named constant such as `PI`) is printed as that decimal: the difference is rounding noise of
/// the arithmetic that computed it from the robot file's numbers.
pub const SNAP_ULPS: u64 = 4;

/// A decimal is short when it has at most this many significant digits. Robot files write a
/// few; a computed value (a cosine, say) lands within [`SNAP_ULPS`] of a 12-digit decimal by
/// chance about once in two thousand, and even then moves by only a few ulp.
pub const SNAP_DIGITS: usize = 12;

/// A generated constant smaller than this many units in the last place of its scale (1, or
/// the chain's reach when larger) is rounding noise of an exact zero, and folds to zero.
pub const ZERO_ULPS: f64 = 4.0;
