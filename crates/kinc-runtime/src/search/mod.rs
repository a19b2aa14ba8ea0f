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
//! decomposition of IK-Geo (Elias and Wen, 2022).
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
//! };
//! let q = [0.3, -0.4, 0.9, 0.5, -1.1, 0.7];
//! let target = arm.poe.fk(&q);
//! let mut found = Candidates::<6, 32>::new();
//! offset_wrist(&arm, &target, &mut found);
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
/// (until it is full). Non-finite targets give none.
pub fn offset_wrist<const CAP: usize>(
    arm: &OffsetWrist,
    target: &[[f64; 4]; 4],
    out: &mut Candidates<6, CAP>,
) {
    if target.iter().flatten().any(|x| !x.is_finite()) {
        return;
    }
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
        let mut q = [0.0; 6];
        let mut sin = [0.0; 6];
        let mut cos = [0.0; 6];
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
