//! The closed-form classes: how each recognised geometry becomes a plan of subproblem steps.
//!
//! Notation (all in the chain's base frame at the zero pose): joint `j` is the line through
//! `o_j` with unit direction `h_j`; `M_j(θ)` is its motion; `P = T·T_tip(0)⁻¹` is the target
//! divided by the zero-pose tip, so `P = M_0 ⋯ M_{n-1}`. A point `X` lying on the axes of the
//! last joints is moved only by the first ones: `P·X = M_0 M_1 M_2 · X`.

use super::geometry::{Line, ZeroPose};
use super::plan::{Output, Plan, ScalarExpr, Step, VecExpr};
use crate::chain::MotionKind;
use crate::geom::Frame;
use crate::tolerance;
use kinc_runtime::ik::Task;
use nalgebra::Vector3;

/// How the first three joints of a spherical-wrist arm place the wrist centre (or those of a
/// 3-DOF arm its tip).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// Joints 2 and 3 parallel (PUMA, the ortho-parallel industrial arms).
    ParallelElbow,
    /// Joints 1 and 2 intersect (an SRS arm with its elbow joint given, a Stanford-like arm).
    IntersectingShoulder,
    /// Joints 1 and 2 parallel.
    ParallelShoulder,
    /// Joints 2 and 3 intersect.
    IntersectingElbow,
    /// Joints 1 and 2 intersect and joint 3 is prismatic (the Stanford arm).
    PrismaticReach,
}

/// A recognised closed-form geometry.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Class {
    /// Three intersecting revolute axes at the end (Pieper's condition), the first three joints
    /// placing the wrist centre.
    SphericalWrist(Placement),
    /// Three intersecting revolute axes at the base: the chain reversed has a spherical wrist.
    SphericalShoulder(Placement),
    /// Three consecutive parallel axes (2, 3, 4) and intersecting axes 5 and 6: the UR family.
    ThreeParallel,
    /// The same, reversed (parallel axes 3, 4, 5 and intersecting axes 1 and 2).
    ThreeParallelReversed,
    /// A planar chain (all revolute axes parallel, prismatic joints in the plane), given by its
    /// joint letters (`R`, `P`); the task is the planar position (2 joints) or pose (3).
    Planar(String),
    /// A SCARA arm: revolute, revolute, prismatic along the axes, revolute (RRPR).
    Scara,
    /// A base joint, three parallel pitch joints and, with `roll`, a roll joint: a 4- or 5-DOF
    /// arm (the OpenManipulator-X, the youBot) reaching the poses of a 4- or 5-dimensional set.
    PanPitch {
        /// Whether a fifth, roll joint follows the pitch joints.
        roll: bool,
    },
    /// A spatial three-joint arm placing its tip (position task), as the first three joints of
    /// a spherical-wrist arm place the wrist centre.
    Position(Placement),
    /// A 6R arm whose last two axes meet, with two intersecting position axes but no closed
    /// form (an offset wrist: FANUC CRX, xArm 6, Rokae xMate): solved by a complete
    /// one-dimensional search over one joint (`reversed`: the chain taken from its tip).
    OffsetWrist {
        /// Whether the chain is solved from its tip (its first two axes meet).
        reversed: bool,
    },
}

impl Class {
    /// A stable identifier.
    pub fn id(&self) -> String {
        let placement = |p: &Placement| match p {
            Placement::ParallelElbow => "parallel-elbow",
            Placement::IntersectingShoulder => "intersecting-shoulder",
            Placement::ParallelShoulder => "parallel-shoulder",
            Placement::IntersectingElbow => "intersecting-elbow",
            Placement::PrismaticReach => "prismatic-reach",
        };
        match self {
            Class::SphericalWrist(p) => format!("spherical-wrist/{}", placement(p)),
            Class::SphericalShoulder(p) => format!("spherical-shoulder/{}", placement(p)),
            Class::ThreeParallel => "three-parallel".into(),
            Class::ThreeParallelReversed => "three-parallel/reversed".into(),
            Class::Planar(letters) => format!("planar-{letters}"),
            Class::Scara => "scara".into(),
            Class::PanPitch { roll: false } => "pan-pitch".into(),
            Class::PanPitch { roll: true } => "pan-pitch-roll".into(),
            Class::Position(p) => format!("position/{}", placement(p)),
            Class::OffsetWrist { reversed: false } => "search/offset-wrist".into(),
            Class::OffsetWrist { reversed: true } => "search/offset-wrist/reversed".into(),
        }
    }
}

/// The geometry a plan is built over: the solved joints' lines (idealized), the tip, and
/// optionally a free joint whose value the caller gives. Lines after the free joint are moved
/// by it, so their directions and points are expressions of its θ register.
pub(crate) struct Geometry {
    pub lines: Vec<Line>,
    after_free: Vec<bool>,
    free: Option<Line>,
    tip: Frame,
    pub free_register: usize,
}

impl Geometry {
    /// The geometry of `zero` with joint `free` (an index into `zero.lines`) given.
    pub fn new(zero: &ZeroPose, free: Option<usize>) -> Geometry {
        let mut lines = Vec::new();
        let mut after_free = Vec::new();
        for (i, line) in zero.lines.iter().enumerate() {
            if Some(i) == free {
                continue;
            }
            lines.push(*line);
            after_free.push(free.is_some_and(|f| i > f));
        }
        let count = lines.len();
        Geometry {
            lines,
            after_free,
            free: free.map(|f| zero.lines[f]),
            tip: zero.tip,
            free_register: count,
        }
    }

    fn moved(&self, v: VecExpr, after: bool, is_point: bool) -> VecExpr {
        match (&self.free, after) {
            (Some(f), true) => {
                if is_point {
                    // o_f + R_f·(x − o_f)
                    let rel = VecExpr::minus(v, VecExpr::c(f.point));
                    VecExpr::plus(
                        VecExpr::c(f.point),
                        VecExpr::joint(VecExpr::c(f.direction), self.free_register, false, rel),
                    )
                } else {
                    VecExpr::joint(VecExpr::c(f.direction), self.free_register, false, v)
                }
            }
            _ => v,
        }
    }

    /// The direction of solved joint `j`.
    pub fn h(&self, j: usize) -> VecExpr {
        self.moved(
            VecExpr::c(self.lines[j].direction),
            self.after_free[j],
            false,
        )
    }

    /// The point of solved joint `j`.
    pub fn o(&self, j: usize) -> VecExpr {
        self.moved(VecExpr::c(self.lines[j].point), self.after_free[j], true)
    }

    /// A zero-pose point on the same side of the free joint as solved joint `j`.
    pub fn point_on(&self, j: usize, x: Vector3<f64>) -> VecExpr {
        self.moved(VecExpr::c(x), self.after_free[j], true)
    }

    /// A zero-pose point on the tip's side of every joint.
    pub fn tip_side_point(&self, x: Vector3<f64>) -> VecExpr {
        self.moved(VecExpr::c(x), self.free.is_some(), true)
    }

    /// `R_P·v` with `R_P = R_target·R_tip(0)ᵀ` (the free joint's rotation included).
    pub fn rot_p(&self, v: VecExpr) -> VecExpr {
        let v = match &self.free {
            Some(f) => VecExpr::joint(VecExpr::c(f.direction), self.free_register, true, v),
            None => v,
        };
        VecExpr::rotate(VecExpr::mat(self.tip.rotation.transpose(), v))
    }

    /// `R_Pᵀ·v`.
    pub fn unrot_p(&self, v: VecExpr) -> VecExpr {
        let u = VecExpr::mat(self.tip.rotation, VecExpr::unrotate(v));
        match &self.free {
            Some(f) => VecExpr::joint(VecExpr::c(f.direction), self.free_register, false, u),
            None => u,
        }
    }

    /// `P·X` for a zero-pose point `X` (an expression): `p_target + R_P·(X − t_tip(0))`.
    pub fn apply_p(&self, x: VecExpr) -> VecExpr {
        let tip = self.tip_side_point(self.tip.translation);
        VecExpr::plus(VecExpr::TargetPosition, self.rot_p(VecExpr::minus(x, tip)))
    }

    /// The zero-pose tip point.
    pub fn tip_point(&self) -> VecExpr {
        self.tip_side_point(self.tip.translation)
    }
}

/// Collects steps and allocates registers.
pub(crate) struct Builder {
    pub steps: Vec<Step>,
    pub registers: usize,
    pub thetas: usize,
}

impl Builder {
    pub fn new(thetas: usize) -> Builder {
        Builder {
            steps: Vec::new(),
            registers: 0,
            thetas,
        }
    }

    /// Stores a non-constant vector in a register and returns a reference to it.
    pub fn keep(&mut self, value: VecExpr) -> VecExpr {
        if matches!(value, VecExpr::Const(_) | VecExpr::Reg(_)) {
            return value;
        }
        let reg = self.registers;
        self.registers += 1;
        self.steps.push(Step::Let { reg, value });
        VecExpr::Reg(reg)
    }

    /// A fresh θ register for an auxiliary angle.
    pub fn aux(&mut self) -> usize {
        self.thetas += 1;
        self.thetas - 1
    }

    pub fn push(&mut self, step: Step) {
        self.steps.push(step);
    }
}

fn rotated(g: &Geometry, j: usize, inverse: bool, v: VecExpr) -> VecExpr {
    VecExpr::joint(g.h(j), j, inverse, v)
}

/// `M_j⁻¹·x = o_j + R(h_j, −θ_j)·(x − o_j)` for a solved revolute joint `j`.
fn unmove(g: &Geometry, j: usize, x: VecExpr) -> VecExpr {
    VecExpr::plus(g.o(j), rotated(g, j, true, VecExpr::minus(x, g.o(j))))
}

/// `M_j·x`.
fn move_point(g: &Geometry, j: usize, x: VecExpr) -> VecExpr {
    match g.lines[j].kind {
        MotionKind::Rotate => {
            VecExpr::plus(g.o(j), rotated(g, j, false, VecExpr::minus(x, g.o(j))))
        }
        MotionKind::Translate => VecExpr::plus(
            x,
            VecExpr::Scaled(Box::new(ScalarExpr::Theta(j)), Box::new(g.h(j))),
        ),
    }
}

/// Places the wrist centre `W` (zero pose) at `w = P·W` with joints 0, 1, 2.
pub(crate) fn wrist_position(
    g: &Geometry,
    b: &mut Builder,
    placement: Placement,
    wrist: VecExpr,
    w: VecExpr,
) {
    let (h0, h1, h2) = (g.h(0), g.h(1), g.h(2));
    let (o0, o1, o2) = (g.o(0), g.o(1), g.o(2));
    match placement {
        Placement::ParallelElbow => {
            // h1·(M0⁻¹ w) = h1·W  ⇒  h1ᵀ R(−h0, θ0) (w − o0) = h1·(W − o0)
            b.push(Step::Sp4 {
                theta: 0,
                h: h1.clone(),
                p: VecExpr::minus(w.clone(), o0.clone()),
                k: VecExpr::negated(h0),
                d: ScalarExpr::dot(h1.clone(), VecExpr::minus(wrist.clone(), o0)),
            });
            let v = b.keep(unmove(g, 0, w));
            // ‖M2 W − o1‖ = ‖v − o1‖
            b.push(Step::Sp3 {
                theta: 2,
                p1: VecExpr::minus(wrist.clone(), o2.clone()),
                p2: VecExpr::minus(o1.clone(), o2),
                k: h2,
                d: ScalarExpr::norm(VecExpr::minus(v.clone(), o1.clone())),
            });
            let y = b.keep(move_point(g, 2, wrist));
            b.push(Step::Sp1 {
                theta: 1,
                p1: VecExpr::minus(y, o1.clone()),
                p2: VecExpr::minus(v, o1),
                k: h1,
            });
        }
        Placement::IntersectingShoulder | Placement::PrismaticReach => {
            // ‖M2 W − O‖ = ‖w − O‖ with O = o0 = o1.
            let d = ScalarExpr::norm(VecExpr::minus(w.clone(), o0.clone()));
            if placement == Placement::PrismaticReach {
                b.push(Step::LineSphere {
                    theta: 2,
                    a: VecExpr::minus(wrist.clone(), o0.clone()),
                    h: h2,
                    d,
                });
            } else {
                b.push(Step::Sp3 {
                    theta: 2,
                    p1: VecExpr::minus(wrist.clone(), o2.clone()),
                    p2: VecExpr::minus(o0.clone(), o2),
                    k: h2,
                    d,
                });
            }
            let y = b.keep(move_point(g, 2, wrist));
            // R(h1, θ1)(y − O) = R(−h0, θ0)(w − O)
            b.push(Step::Sp2 {
                theta: [1, 0],
                p1: VecExpr::minus(y, o0.clone()),
                p2: VecExpr::minus(w, o0),
                k1: h1,
                k2: VecExpr::negated(h0),
            });
        }
        Placement::ParallelShoulder => {
            // h0·(M2 W) = h0·w
            b.push(Step::Sp4 {
                theta: 2,
                h: h0.clone(),
                p: VecExpr::minus(wrist.clone(), o2.clone()),
                k: h2,
                d: ScalarExpr::dot(h0.clone(), VecExpr::minus(w.clone(), o2)),
            });
            let y = b.keep(move_point(g, 2, wrist));
            b.push(Step::Sp3 {
                theta: 1,
                p1: VecExpr::minus(y.clone(), o1.clone()),
                p2: VecExpr::minus(o0.clone(), o1),
                k: h1,
                d: ScalarExpr::norm(VecExpr::minus(w.clone(), o0.clone())),
            });
            let z = b.keep(move_point(g, 1, y));
            b.push(Step::Sp1 {
                theta: 0,
                p1: VecExpr::minus(z, o0.clone()),
                p2: VecExpr::minus(w, o0),
                k: h0,
            });
        }
        Placement::IntersectingElbow => {
            // ‖M0⁻¹ w − Q‖ = ‖W − Q‖ with Q = o1 = o2.
            b.push(Step::Sp3 {
                theta: 0,
                p1: VecExpr::minus(w.clone(), o0.clone()),
                p2: VecExpr::minus(o1.clone(), o0),
                k: VecExpr::negated(h0),
                d: ScalarExpr::norm(VecExpr::minus(wrist.clone(), o1.clone())),
            });
            let v = b.keep(unmove(g, 0, w));
            // R(h2, θ2)(W − Q) = R(−h1, θ1)(v − Q)
            b.push(Step::Sp2 {
                theta: [2, 1],
                p1: VecExpr::minus(wrist, o1.clone()),
                p2: VecExpr::minus(v, o1),
                k1: h2,
                k2: VecExpr::negated(h1),
            });
        }
    }
}

/// `R_0 R_1 R_2·v` (the rotations of the revolute joints among 0, 1, 2).
fn arm_rotation(g: &Geometry, v: VecExpr, inverse: bool) -> VecExpr {
    let revolute: Vec<usize> = (0..3)
        .filter(|&j| g.lines[j].kind == MotionKind::Rotate)
        .collect();
    if inverse {
        revolute.iter().fold(v, |acc, &j| rotated(g, j, true, acc))
    } else {
        revolute
            .iter()
            .rev()
            .fold(v, |acc, &j| rotated(g, j, false, acc))
    }
}

/// Whether a wrist's axes `first ⟂ middle ⟂ last` (the orthogonal wrists of industrial arms,
/// whose first and last axes align at the wrist singularity).
fn orthogonal_wrist(first: &Vector3<f64>, middle: &Vector3<f64>, last: &Vector3<f64>) -> bool {
    first.dot(middle).abs() <= tolerance::RIGHT_ANGLE
        && middle.dot(last).abs() <= tolerance::RIGHT_ANGLE
}

/// Solves the spherical wrist (joints 3, 4, 5) from `R_3 R_4 R_5 = (R_0 R_1 R_2)ᵀ R_P`.
///
/// An orthogonal wrist is solved as Euler angles, each from an angle between projections
/// (atan2), so configurations down to `1e-12` rad from the wrist singularity keep their own
/// angles: the first joint from the plane the middle joint keeps its image in, then the middle
/// joint, then the last one from a vector across its axis, consistently with the first two
/// (at the singularity, the representative's split of the aligned pair is exact).
pub(crate) fn wrist_orientation(g: &Geometry, b: &mut Builder) {
    let (h3, h4, h5) = (g.h(3), g.h(4), g.h(5));
    // a = R_wrist·h5
    let a = b.keep(arm_rotation(g, g.rot_p(h5.clone()), true));
    let [d3, d4, d5] = [3, 4, 5].map(|j| g.lines[j].direction);
    if orthogonal_wrist(&d3, &d4, &d5) {
        // R(h3, −θ3)·a = R(h4, θ4)·h5 is perpendicular to h4.
        b.push(Step::Sp4 {
            theta: 3,
            h: h4.clone(),
            p: a.clone(),
            k: VecExpr::negated(h3.clone()),
            d: ScalarExpr::Const(0.0),
        });
        b.push(Step::Sp1 {
            theta: 4,
            p1: h5.clone(),
            p2: rotated(g, 3, true, a),
            k: h4.clone(),
        });
        // R(h5, θ5)·x = R(h4, −θ4)·R(h3, −θ3)·R_wrist·x for x = h4, across h5.
        let x = h4;
        let image = arm_rotation(g, g.rot_p(x.clone()), true);
        b.push(Step::Sp1 {
            theta: 5,
            p1: x,
            p2: rotated(g, 4, true, rotated(g, 3, true, image)),
            k: h5,
        });
        return;
    }
    b.push(Step::Sp4 {
        theta: 4,
        h: h3.clone(),
        p: h5.clone(),
        k: h4.clone(),
        d: ScalarExpr::dot(h3.clone(), a.clone()),
    });
    b.push(Step::Sp1 {
        theta: 3,
        p1: rotated(g, 4, false, h5.clone()),
        p2: a,
        k: h3.clone(),
    });
    // R(−h5, θ5)·R(h4, −θ4)·h3 = R_wristᵀ·h3
    let c = b.keep(g.unrot_p(arm_rotation(g, h3.clone(), false)));
    b.push(Step::Sp1 {
        theta: 5,
        p1: rotated(g, 4, true, h3),
        p2: c,
        k: VecExpr::negated(h5),
    });
}

/// The UR-class plan: axes 1, 2, 3 parallel behind a base joint 0, then a wrist of
/// `wrist` joints (0, 1 or 2) whose axes all pass through the zero-pose point `X`: the UR
/// family (two wrist joints meeting at `X`), a pan-and-pitch arm with a roll joint (a 5-DOF
/// arm such as the youBot; `X` on the roll axis) or without (4-DOF; `X` is the tip).
pub(crate) fn three_parallel(g: &Geometry, b: &mut Builder, x_point: VecExpr, wrist: usize) {
    let h = g.h(1);
    let h0 = g.h(0);
    let (o0, o1, o2, o3) = (g.o(0), g.o(1), g.o(2), g.o(3));
    let x = b.keep(g.apply_p(x_point.clone()));
    b.push(Step::Sp4 {
        theta: 0,
        h: h.clone(),
        p: VecExpr::minus(x.clone(), o0.clone()),
        k: VecExpr::negated(h0),
        d: ScalarExpr::dot(h.clone(), VecExpr::minus(x_point.clone(), o0)),
    });
    let phi = match wrist {
        2 if orthogonal_wrist(
            &g.lines[1].direction,
            &g.lines[4].direction,
            &g.lines[5].direction,
        ) =>
        {
            // An orthogonal wrist as Euler angles (see `wrist_orientation`), φ first:
            // a = R_0ᵀ R_P h5 = R(h, φ)·R_4·h5, and R(h, −φ)·a = R_4·h5 is perpendicular to h4.
            let (h4, h5) = (g.h(4), g.h(5));
            let a = b.keep(rotated(g, 0, true, g.rot_p(h5.clone())));
            let phi = b.aux();
            b.push(Step::Sp4 {
                theta: phi,
                h: h4.clone(),
                p: a.clone(),
                k: VecExpr::negated(h.clone()),
                d: ScalarExpr::Const(0.0),
            });
            b.push(Step::Sp1 {
                theta: 4,
                p1: h5.clone(),
                p2: VecExpr::joint(h.clone(), phi, true, a),
                k: h4.clone(),
            });
            // R(h5, θ5)·x = R(h4, −θ4)·R(h, −φ)·R_0ᵀ R_P·x for x = h4, across h5.
            let x = h4;
            let image = VecExpr::joint(
                h.clone(),
                phi,
                true,
                rotated(g, 0, true, g.rot_p(x.clone())),
            );
            b.push(Step::Sp1 {
                theta: 5,
                p1: x,
                p2: rotated(g, 4, true, image),
                k: h5,
            });
            phi
        }
        _ => {
            match wrist {
                2 => {
                    let (h4, h5) = (g.h(4), g.h(5));
                    // hᵀ R_0ᵀ R_P h5 = hᵀ R_4 h5
                    b.push(Step::Sp4 {
                        theta: 4,
                        h: h.clone(),
                        p: h5.clone(),
                        k: h4,
                        d: ScalarExpr::dot(h.clone(), rotated(g, 0, true, g.rot_p(h5.clone()))),
                    });
                    // R(−h5, θ5)·R(h4, −θ4)·h = R_Pᵀ R_0 h
                    b.push(Step::Sp1 {
                        theta: 5,
                        p1: rotated(g, 4, true, h.clone()),
                        p2: g.unrot_p(rotated(g, 0, false, h.clone())),
                        k: VecExpr::negated(h5),
                    });
                }
                1 => {
                    // R(−h4, θ4)·h = R_Pᵀ R_0 h
                    b.push(Step::Sp1 {
                        theta: 4,
                        p1: h.clone(),
                        p2: g.unrot_p(rotated(g, 0, false, h.clone())),
                        k: VecExpr::negated(g.h(4)),
                    });
                }
                _ => {}
            }
            // The wrist's inverse rotation R_wristᵀ·v = R_{last}ᵀ ⋯ R_4ᵀ·v.
            let unwrist = |v: VecExpr| (4..4 + wrist).fold(v, |acc, j| rotated(g, j, true, acc));
            // φ with R(h, φ) = R_0ᵀ R_P R_wristᵀ, from a vector not along h.
            let u = VecExpr::c(least_aligned(&g.lines[1].direction));
            let phi = b.aux();
            b.push(Step::Sp1 {
                theta: phi,
                p1: u.clone(),
                p2: rotated(g, 0, true, g.rot_p(unwrist(u))),
                k: h.clone(),
            });
            phi
        }
    };
    // M_1 M_2 o_3 = M_0⁻¹ x − R(h, φ)(X − o_3)
    let v = unmove(g, 0, x);
    let target = b.keep(VecExpr::minus(
        v,
        VecExpr::joint(h.clone(), phi, false, VecExpr::minus(x_point, o3.clone())),
    ));
    b.push(Step::Sp3 {
        theta: 2,
        p1: VecExpr::minus(o3.clone(), o2.clone()),
        p2: VecExpr::minus(o1.clone(), o2),
        k: g.h(2),
        d: ScalarExpr::norm(VecExpr::minus(target.clone(), o1.clone())),
    });
    let y = b.keep(move_point(g, 2, o3));
    b.push(Step::Sp1 {
        theta: 1,
        p1: VecExpr::minus(y, o1.clone()),
        p2: VecExpr::minus(target, o1),
        k: h,
    });
    // θ3 = σ3 (φ − θ1 − σ2 θ2)
    let reference = g.lines[1].direction;
    let sigma = |j: usize| g.lines[j].direction.dot(&reference).signum();
    let value = ScalarExpr::times(
        sigma(3),
        ScalarExpr::minus(
            ScalarExpr::minus(ScalarExpr::Theta(phi), ScalarExpr::Theta(1)),
            ScalarExpr::times(sigma(2), ScalarExpr::Theta(2)),
        ),
    );
    b.push(Step::Assign {
        theta: 3,
        value,
        angle: true,
    });
}

/// A unit coordinate axis far from parallel to `d`.
pub(crate) fn least_aligned(d: &Vector3<f64>) -> Vector3<f64> {
    let candidates = [Vector3::x(), Vector3::y(), Vector3::z()];
    candidates
        .into_iter()
        .min_by(|a, b| a.dot(d).abs().total_cmp(&b.dot(d).abs()))
        .unwrap_or_else(Vector3::x)
}

/// Positions the zero-pose point `x` at `target` (both in the plane of motion) with planar
/// joints 0 and 1 (any of RR, RP, PR, PP), or joint 0 alone when `joints == 1`.
pub(crate) fn planar_position(
    g: &Geometry,
    b: &mut Builder,
    joints: usize,
    x: VecExpr,
    target: VecExpr,
    normal: &Vector3<f64>,
) {
    let kind = |j: usize| g.lines[j].kind;
    if joints == 1 {
        match kind(0) {
            MotionKind::Rotate => b.push(Step::Sp1 {
                theta: 0,
                p1: VecExpr::minus(x, g.o(0)),
                p2: VecExpr::minus(target, g.o(0)),
                k: g.h(0),
            }),
            MotionKind::Translate => b.push(Step::Assign {
                theta: 0,
                value: ScalarExpr::dot(g.h(0), VecExpr::minus(target, x)),
                angle: false,
            }),
        }
        return;
    }
    let (h0, h1, o0, o1) = (g.h(0), g.h(1), g.o(0), g.o(1));
    match (kind(0), kind(1)) {
        (MotionKind::Rotate, MotionKind::Rotate) => {
            // The seed's Figure 4.12: the elbow from the distance, then the shoulder.
            b.push(Step::Sp3 {
                theta: 1,
                p1: VecExpr::minus(x.clone(), o1.clone()),
                p2: VecExpr::minus(o0.clone(), o1.clone()),
                k: h1,
                d: ScalarExpr::norm(VecExpr::minus(target.clone(), o0.clone())),
            });
            let y = b.keep(move_point(g, 1, x));
            b.push(Step::Sp1 {
                theta: 0,
                p1: VecExpr::minus(y, o0.clone()),
                p2: VecExpr::minus(target, o0),
                k: h0,
            });
        }
        (MotionKind::Translate, MotionKind::Rotate) => {
            // ‖target − h0·t − o1‖ = ‖x − o1‖
            b.push(Step::LineSphere {
                theta: 0,
                a: VecExpr::minus(target.clone(), o1.clone()),
                h: VecExpr::negated(h0.clone()),
                d: ScalarExpr::norm(VecExpr::minus(x.clone(), o1.clone())),
            });
            let reached = VecExpr::minus(
                target,
                VecExpr::Scaled(Box::new(ScalarExpr::Theta(0)), Box::new(h0)),
            );
            b.push(Step::Sp1 {
                theta: 1,
                p1: VecExpr::minus(x, o1.clone()),
                p2: VecExpr::minus(reached, o1),
                k: h1,
            });
        }
        (MotionKind::Rotate, MotionKind::Translate) => {
            // ‖x + h1·t − o0‖ = ‖target − o0‖
            b.push(Step::LineSphere {
                theta: 1,
                a: VecExpr::minus(x.clone(), o0.clone()),
                h: h1.clone(),
                d: ScalarExpr::norm(VecExpr::minus(target.clone(), o0.clone())),
            });
            let slid = VecExpr::plus(
                x,
                VecExpr::Scaled(Box::new(ScalarExpr::Theta(1)), Box::new(h1)),
            );
            b.push(Step::Sp1 {
                theta: 0,
                p1: VecExpr::minus(slid, o0.clone()),
                p2: VecExpr::minus(target, o0),
                k: h0,
            });
        }
        (MotionKind::Translate, MotionKind::Translate) => {
            // Dual basis of (h0, h1) in the plane.
            let (a, c) = (g.lines[0].direction, g.lines[1].direction);
            let d0 = c.cross(normal);
            let d1 = a.cross(normal);
            let d0 = d0 / d0.dot(&a);
            let d1 = d1 / d1.dot(&c);
            let offset = b.keep(VecExpr::minus(target, x));
            b.push(Step::Assign {
                theta: 0,
                value: ScalarExpr::dot(VecExpr::c(d0), offset.clone()),
                angle: false,
            });
            b.push(Step::Assign {
                theta: 1,
                value: ScalarExpr::dot(VecExpr::c(d1), offset),
                angle: false,
            });
        }
    }
}

/// The plane projection of `p` through the zero-pose point `x`: `p − n·(n·(p − x))`.
pub(crate) fn project(p: VecExpr, x: VecExpr, normal: &Vector3<f64>) -> VecExpr {
    let n = VecExpr::c(*normal);
    let offset = ScalarExpr::dot(n.clone(), VecExpr::minus(p.clone(), x));
    VecExpr::minus(p, VecExpr::Scaled(Box::new(offset), Box::new(n)))
}

/// The angle `φ` of `R_P` about `normal`, into a fresh register.
pub(crate) fn planar_angle(g: &Geometry, b: &mut Builder, normal: &Vector3<f64>) -> usize {
    let e = least_aligned(normal);
    let e = e - normal * normal.dot(&e);
    let phi = b.aux();
    b.push(Step::Sp1 {
        theta: phi,
        p1: VecExpr::c(e),
        p2: g.rot_p(VecExpr::c(e)),
        k: VecExpr::c(*normal),
    });
    phi
}

/// `θ_last = σ_last (φ − Σ σ_j θ_j)` over the revolute joints before `last`.
pub(crate) fn angle_remainder(
    g: &Geometry,
    b: &mut Builder,
    phi: usize,
    last: usize,
    normal: &Vector3<f64>,
) {
    let sigma = |j: usize| g.lines[j].direction.dot(normal).signum();
    let mut value = ScalarExpr::Theta(phi);
    for j in 0..last {
        if g.lines[j].kind == MotionKind::Rotate {
            value = ScalarExpr::minus(value, ScalarExpr::times(sigma(j), ScalarExpr::Theta(j)));
        }
    }
    b.push(Step::Assign {
        theta: last,
        value: ScalarExpr::times(sigma(last), value),
        angle: true,
    });
}

/// The task rows of a planar chain: the two in-plane position components and, with
/// `rotation`, the rotation about the normal.
pub fn planar_task(normal: &Vector3<f64>, rotation: bool) -> Task {
    let e1 = least_aligned(normal);
    let e1 = (e1 - normal * normal.dot(&e1)).normalize();
    let e2 = normal.cross(&e1);
    let mut rows = [[0.0; 6]; 6];
    rows[0][..3].copy_from_slice(e1.as_slice());
    rows[1][..3].copy_from_slice(e2.as_slice());
    if rotation {
        rows[2][3..].copy_from_slice(normal.as_slice());
    }
    Task {
        rows,
        count: if rotation { 3 } else { 2 },
        length: 1.0,
    }
}

/// The rotation about `normal` alone (a pan joint whose frame sits on its axis).
pub fn rotation_task(normal: &Vector3<f64>) -> Task {
    let mut rows = [[0.0; 6]; 6];
    rows[0][3..].copy_from_slice(normal.as_slice());
    Task {
        rows,
        count: 1,
        length: 1.0,
    }
}

/// The SCARA task: position and rotation about the axis.
pub fn scara_task(normal: &Vector3<f64>) -> Task {
    let mut rows = Task::POSITION.rows;
    rows[3][3..].copy_from_slice(normal.as_slice());
    Task {
        rows,
        count: 4,
        length: 1.0,
    }
}

/// Finishes a plan: outputs in chain order from the line order (`reversed` chains map line
/// `i` to variable `n − 1 − i`).
pub(crate) fn plan(
    b: Builder,
    geometry: &Geometry,
    zero: &ZeroPose,
    free: Option<usize>,
    reversed: bool,
) -> Plan {
    let n = zero.lines.len();
    let register_of = |line: usize| -> usize {
        match free {
            Some(f) if line == f => geometry.free_register,
            Some(f) if line > f => line - 1,
            _ => line,
        }
    };
    let outputs = (0..n)
        .map(|variable| {
            let line = if reversed { n - 1 - variable } else { variable };
            Output {
                theta: register_of(line),
                sign: zero.lines[line].sign,
            }
        })
        .collect();
    let thetas = b.thetas.max(geometry.free_register + 1);
    Plan {
        thetas,
        registers: b.registers,
        steps: b.steps,
        outputs,
        invert_target: reversed,
        free: free.map(|f| Output {
            theta: geometry.free_register,
            sign: zero.lines[f].sign,
        }),
    }
}
