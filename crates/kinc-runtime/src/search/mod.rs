//! Complete IK by a one-dimensional search, for 6R arms without a closed form whose last two
//! axes meet (the "offset wrist" of the FANUC CRX, Rokae xMate, UFactory xArm and similar
//! cobots; a chain whose first two axes meet is solved reversed).
//!
//! Fixing one joint (the first or the fourth) leaves three joints that place the wrist point,
//! two of them meeting in a shoulder point, in closed form (subproblems 3 and 2: four
//! branches), and one scalar equation per branch that the wrist pair imposes
//! ([`branches`]). Each branch's zeros over a grid of the search joint are bracketed and
//! refined ([`scan`]), and every zero gives one candidate; the caller checks and polishes the
//! candidates on the exact model, as for the closed forms. The approach is the subproblem
//! decomposition of IK-Geo (Elias and Wen, 2022). A 7-DOF arm that is not SRS (the Flexiv
//! Rizon) is solved the same way with one joint given by the caller, when its other six are
//! such a 6R for every value of it ([`GivenJoint`]).
//!
//! # Example
//!
//! ```
//! use kinc_runtime::__private::search::{OffsetWrist, Search, offset_wrist};
//! use kinc_runtime::__private::Candidates;
//! use kinc_runtime::poe::{IDENTITY, Poe6};
//! // A CRX-like arm: z, y, y, x, y, x axes; the fourth and fifth meet, the wrist pair meets
//! // 0.15 m to the side.
//! let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
//! let arm = OffsetWrist {
//!     poe: Poe6 {
//!         h: [z, y, y, x, y, x],
//!         p: [[0.0, 0.0, 0.2], [0.0; 3], [0.0, 0.0, 0.5], [0.0; 3], [0.5, 0.0, 0.0], [0.0, -0.15, 0.0], [0.1, 0.0, 0.0]],
//!         tip_rotation: IDENTITY,
//!     },
//!     wrist: [0.5, -0.15, 0.7],
//!     shoulder: [0.0, 0.0, 0.2],
//!     search: Search::Fourth,
//!     invert_target: false,
//!     outputs: [(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0), (4, 1.0), (5, 1.0)],
//!     given: None,
//! };
//! let q = [0.3, -0.4, 0.9, 0.5, -1.1, 0.7];
//! let target = arm.poe.fk(&q);
//! let mut found = Candidates::<6, 32>::new();
//! offset_wrist(&arm, &target, 0.0, &mut found);
//! let hit = found.as_slice().iter().any(|c| c.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
//! assert!(hit);
//! ```

pub(crate) mod branches;
mod lane;
pub(crate) mod scan;

use crate::ik::solutions::Candidates;
use crate::poe::{Poe6, Vec3};
use branches::Geometry;
use lane::LANES;
use nalgebra::{Matrix3, Vector3};

/// Which joint the search fixes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Search {
    /// Joint 1; joints 2 and 3 meet in the shoulder point, joint 4 sets the reach.
    First,
    /// Joint 4; joints 1 and 2 meet in the shoulder point, joint 3 sets the reach.
    Fourth,
}

/// An offset-wrist 6R chain, as generated code passes it (a constant): the idealized geometry
/// in product-of-exponentials form, axes 5 and 6 meeting exactly in `wrist`, and the
/// shoulder pair of the position joints meeting exactly in `shoulder`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OffsetWrist {
    /// The chain as solved (reversed when the analysis reversed it).
    pub poe: Poe6,
    /// Where axes 5 and 6 meet, in the zero configuration.
    pub wrist: Vec3,
    /// Where the two intersecting position axes meet.
    pub shoulder: Vec3,
    /// The search joint.
    pub search: Search,
    /// Whether the target is inverted first (a reversed chain).
    pub invert_target: bool,
    /// For each solved joint, the chain variable it gives and the sign (`q = sign · θ`).
    pub outputs: [(usize, f64); 6],
    /// The joint the caller gives, for a 7-DOF chain solved with one joint given.
    pub given: Option<GivenJoint>,
}

/// The joint of a 7-DOF chain that the caller gives, as [`OffsetWrist`] holds it: the table's
/// geometry is the chain's with this joint at zero, and a call turns the solved joints after it
/// (and the tip) about its axis first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GivenJoint {
    /// Its unit axis in the zero configuration (in the solved chain's frame).
    pub axis: Vec3,
    /// A point on its axis.
    pub point: Vec3,
    /// How many of the six solved joints come before it (those after it move with it).
    pub before: usize,
    /// The chain variable it is, and the sign (`q = sign · θ`).
    pub output: (usize, f64),
}

impl OffsetWrist {
    /// The six-joint table with the given joint turned by `theta`: the solved joints after it,
    /// the wrist or shoulder point when its pair is after it, and the tip moved about its axis.
    fn turned(&self, given: &GivenJoint, theta: f64) -> OffsetWrist {
        let v = |a: &Vec3| Vector3::new(a[0], a[1], a[2]);
        let axis = v(&given.axis);
        let centre = v(&given.point);
        let rotation =
            nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(axis), theta);
        let moved = |p: Vector3<f64>| centre + rotation * (p - centre);
        // Absolute joint points (and the tip's) from the offsets, moved after the given joint.
        let mut points = [Vector3::zeros(); 7];
        let mut point = Vector3::zeros();
        for (i, offset) in self.poe.p.iter().enumerate() {
            point += v(offset);
            points[i] = if i >= given.before {
                moved(point)
            } else {
                point
            };
        }
        let mut table = *self;
        for i in given.before..6 {
            table.poe.h[i] = (rotation * v(&self.poe.h[i])).into();
        }
        for i in 0..7 {
            let before = if i == 0 {
                Vector3::zeros()
            } else {
                points[i - 1]
            };
            table.poe.p[i] = (points[i] - before).into();
        }
        let tip = nalgebra::Matrix3::from_fn(|r, c| self.poe.tip_rotation[r][c]);
        let tip = rotation.matrix() * tip;
        table.poe.tip_rotation = core::array::from_fn(|r| core::array::from_fn(|c| tip[(r, c)]));
        if given.before <= 4 {
            table.wrist = moved(v(&self.wrist)).into();
        }
        let shoulder_pair = match self.search {
            Search::Fourth => 0,
            Search::First => 1,
        };
        if given.before <= shoulder_pair {
            table.shoulder = moved(v(&self.shoulder)).into();
        }
        table.given = None;
        table
    }
}

/// The branch functions of one target.
struct TargetBranches<'a> {
    geometry: &'a Geometry,
    goal: &'a branches::Goal,
}

impl scan::Branches for TargetBranches<'_> {
    fn all(&self, t: &[f64; LANES]) -> [[branches::Value; scan::BRANCHES]; LANES] {
        self.geometry.values(self.goal, t, None)
    }

    fn one_at(&self, t: &[f64; LANES], b: usize) -> [branches::Value; LANES] {
        self.geometry
            .values(self.goal, t, Some(b))
            .map(|values| values[b])
    }

    fn one(&self, t: f64, b: usize) -> branches::Value {
        self.geometry.values(self.goal, &[t], Some(b))[0][b]
    }
}

/// Candidates closer than this in every joint are pushed once (the caller deduplicates the
/// polished solutions again; this only saves it work).
const SAME_CANDIDATE: f64 = 1e-7;

/// Every candidate solution of `arm` for the 4×4 row-major tip pose `target`, into `out`
/// (until it is full), with the given joint (if the arm has one) at `given`. Non-finite
/// targets give none.
pub fn offset_wrist<const N: usize, const CAP: usize>(
    arm: &OffsetWrist,
    target: &[[f64; 4]; 4],
    given: f64,
    out: &mut Candidates<N, CAP>,
) {
    if target.iter().flatten().any(|x| !x.is_finite()) || !given.is_finite() {
        return;
    }
    let given_joint = arm.given;
    let turned;
    let arm = match &arm.given {
        Some(joint) => {
            turned = arm.turned(joint, joint.output.1 * given);
            &turned
        }
        None => arm,
    };
    let mut rotation = Matrix3::from_fn(|r, c| target[r][c]);
    let mut position = Vector3::new(target[0][3], target[1][3], target[2][3]);
    if arm.invert_target {
        rotation = rotation.transpose();
        position = -(rotation * position);
    }
    let geometry = Geometry::new(arm);
    let goal = geometry.goal(arm, &rotation, &position);
    let f = TargetBranches {
        geometry: &geometry,
        goal: &goal,
    };
    scan::zeros(&f, &mut |t, branch, singular| {
        let turns = geometry.angles(&goal, t, branch);
        let mut q = [0.0; N];
        let mut sin = [0.0; N];
        let mut cos = [0.0; N];
        if let Some(joint) = &given_joint {
            let (s, c) = crate::math::sin_cos(given);
            (q[joint.output.0], sin[joint.output.0], cos[joint.output.0]) = (given, s, c);
        }
        for (turn, &(variable, sign)) in turns.iter().zip(&arm.outputs) {
            q[variable] = sign * turn.angle();
            sin[variable] = sign * turn.s;
            cos[variable] = turn.c;
        }
        let repeat = out.as_slice().iter().any(|other| {
            other
                .iter()
                .zip(&q)
                .all(|(a, b)| crate::subproblem::wrap(a - b).abs() <= SAME_CANDIDATE)
        });
        if !repeat {
            out.push(q, sin, cos, singular);
        }
    });
}

#[cfg(test)]
mod tests;
