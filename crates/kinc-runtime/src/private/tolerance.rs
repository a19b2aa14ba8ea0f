//! Every tolerance of the runtime, in one place: how close is solved, converged, the same, or
//! zero. Generated IK and kinc's interpreter both use these, so they accept the same solutions.

/// A solution is accepted when its task error is at most this (rad, and for positions a
/// fraction of the chain's size up to 1 m: `Task::error`).
pub const ACCEPT: f64 = 1e-10;

/// Refinement stops when the task error (`Task::error`) is at most this.
pub const CONVERGED: f64 = 1e-14;

/// Two solutions closer than this (in every joint) are the same.
pub const DUPLICATE: f64 = 1e-8;

/// Two singular solutions (rank-deficient task Jacobian) closer than this in every joint are
/// the same: a double root or an exact singularity's representative, refined from two
/// candidates, converges only to about the square root of rounding along the lost direction.
pub const SINGULAR_DUPLICATE: f64 = 1e-6;

/// How far beyond a limit a solution may be and still be clamped onto it.
pub const LIMIT_SLACK: f64 = 1e-9;

/// Candidates further than this outside a limit are dropped before they are checked.
pub const PREFILTER: f64 = 1e-2;

/// A candidate whose FK matrix matches the target to this in every entry is a solution as it
/// stands (rotation entries, and positions relative to the chain's size up to 1 m; the task
/// error is then below ~2e-11).
pub const EXACT: f64 = 1e-11;

/// A task Jacobian has full rank when its smallest squared singular value is above this
/// fraction of its largest (singular values above 1e-6 of the largest).
pub const RANK: f64 = 1e-12;

/// Relative size (of a projection, or of a subproblem's coefficients, against the size of its
/// vectors) below which a subproblem is exactly degenerate: every angle solves it and a
/// representative is returned. It is a few hundred rounding errors, so a configuration
/// `1e-12` rad from a singularity still has its own angles (the projections that define them
/// are accurate to rounding in absolute terms, whatever their size).
pub const DEGENERATE: f64 = 1e-13;

/// Relative squared separation below which two roots of a subproblem are one double root
/// (rounding noise: a root pair `1e-9` apart is kept as two).
pub const DOUBLE_ROOT: f64 = 1e-18;

/// Relative size below which a subproblem's answer is flagged as near a singularity, so that
/// the finishing stage checks the task Jacobian (only then: the common path does no extra
/// work) and flags the solution singular when [`RANK`] says so.
pub const NEAR_SINGULAR: f64 = 1e-6;

/// Relative size (of the projections that define an angle, against their vectors) below which
/// subproblem 1's angle is poorly determined when the plan solves an idealized geometry: a
/// robot whose axes are off by up to ~1e-2 rad (a calibrated file) moves those projections by
/// that much, so near a singularity the ideal model's angle can be anything (a calibrated UR
/// with q5 near 0 leaves its q6 to the calibration's noise, and the elbow may then not reach).
/// The caller tries the angle, then the representatives of every angle, and keeps the first
/// that reaches the end of the chain; refinement on the exact model does the rest.
pub const UNCERTAIN: f64 = 1e-2;

/// A candidate refined only to between this task error and [`ACCEPT`] may have
/// stalled on a nearly singular valley short of its solution (along the valley the error is
/// tiny: 1e-10 at 1e-4 rad from the solution on a calibrated Puma 560 at q5 = 0), and is
/// walked along it (`refine_in_valley`); a walk is home when a plain refinement gets below it.
pub const POLISHED: f64 = 1e-12;

/// A flagged candidate on an exact geometry whose refinement stalled within this task error
/// is walked along the nearly singular valley it may lie on (`refine_in_valley`); one that
/// stalled further away is, in practice, the least-squares answer for a pose out of reach, not
/// worth the walk. (On an idealized geometry every stalled candidate is walked.)
pub const VALLEY_START: f64 = 1e-6;

/// How far (relatively) a subproblem may be from solvable for its least-squares solution to be
/// returned, flagged singular, instead of none. Plans solve an idealized geometry; for a robot
/// whose axes are slightly off, a pose near a workspace boundary can be just out of the ideal
/// model's reach but within the real robot's, and the least-squares candidate lets refinement
/// on the exact model find it. Candidates that are not solutions are rejected by the FK check.
pub const SUBPROBLEM_SLACK: f64 = 1e-3;
