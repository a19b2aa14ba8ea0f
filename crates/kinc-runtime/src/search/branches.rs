//! The offset-wrist chain with its search joint fixed: the remaining five joints in closed
//! form, branch by branch, and the one scalar equation left over.
//!
//! The last two axes meet in the wrist point `W`, which the target places exactly. With the
//! search joint at `t`, the three position joints (two of them meeting in the shoulder point
//! `O`) put `W` there: subproblem 3 gives the joint after the shoulder pair (the distance from
//! `O`), subproblem 2 the pair. The wrist pair must then turn the last axis onto its target
//! direction, which it can only if that direction keeps its angle with the fifth axis: the
//! difference of the two cosines is the branch's error, zero at a solution.

use super::lane::{self, V, X};
use super::{OffsetWrist, Search};
use crate::math;
use nalgebra::{Matrix3, Vector3};

/// An angle as a unit `(cos, sin)` pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Turn {
    pub c: f64,
    pub s: f64,
}

impl Turn {
    pub(crate) const ZERO: Turn = Turn { c: 1.0, s: 0.0 };

    pub(crate) fn of(angle: f64) -> Turn {
        let (s, c) = math::sin_cos(angle);
        Turn { c, s }
    }

    /// The angle with cosine and sine proportional to `c`, `s` (zero when both vanish).
    fn from_cos_sin(c: f64, s: f64) -> Turn {
        let r = math::sqrt(c * c + s * s);
        if r > f64::MIN_POSITIVE {
            Turn { c: c / r, s: s / r }
        } else {
            Turn::ZERO
        }
    }

    fn negated(self) -> Turn {
        Turn {
            c: self.c,
            s: -self.s,
        }
    }

    pub(crate) fn angle(self) -> f64 {
        math::atan2(self.s, self.c)
    }
}

/// `R(k, turn)·p`.
#[inline(always)]
fn rotate(k: &Vector3<f64>, turn: Turn, p: &Vector3<f64>) -> Vector3<f64> {
    p * turn.c + k.cross(p) * turn.s + k * (k.dot(p) * (1.0 - turn.c))
}

/// The angle turning `from` onto `to` about `k` (their parts across `k`).
#[inline(always)]
fn turn_onto(k: &Vector3<f64>, from: &Vector3<f64>, to: &Vector3<f64>) -> Turn {
    let a = from - k * k.dot(from);
    let b = to - k * k.dot(to);
    Turn::from_cos_sin(a.dot(&b), k.dot(&a.cross(&b)))
}

/// One branch's value at a search angle: its error and how far inside its domain it is
/// (negative outside: a subproblem had no real solution, and the values are the boundary's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Value {
    pub error: f64,
    pub margin: f64,
}

/// The target, reduced to what the search needs.
pub(crate) struct Goal {
    /// Where the target puts the wrist point.
    wrist: Vector3<f64>,
    /// The target orientation with the zero-pose tip rotation taken out (`R₀⋯R₅`).
    rotation: Matrix3<f64>,
    /// `rotation · h₅`: where the last axis must point.
    last_axis: Vector3<f64>,
}

/// Subproblem 3's part of the four branches at `L` search angles.
struct Reach<const L: usize> {
    /// `Y − O`: where the shoulder pair must turn the wrist point, from the shoulder.
    target: V<L>,
    /// The wrist point from the third position joint's axis point.
    p: V<L>,
    /// The fifth axis, turned by the search joint when it comes before it.
    h4: V<L>,
    /// The last axis `L` as the target sets it, turned back by the search joint when it
    /// comes first.
    last: V<L>,
    /// Subproblem 3's margin (negative when it has no real solution).
    margin: X<L>,
    /// The third position joint's two solutions.
    thirds: [lane::Turns<L>; 2],
    /// The target's turn about `h1` ([`Across`]).
    target_across: Across<L>,
}

/// A vector's part across a shoulder axis `k`, for the turns onto and from it: its length
/// along `k`, the squared length of its part across, and `k × v` for the sine.
struct Across<const L: usize> {
    along: X<L>,
    squared: X<L>,
    per_squared: X<L>,
    turned: V<L>,
}

impl<const L: usize> Across<L> {
    fn of(k: &Vector3<f64>, v: &V<L>) -> Across<L> {
        let along = v.dot_with(k);
        let squared = v.norm_squared() - along * along;
        Across {
            along,
            squared,
            per_squared: X::splat(1.0) / squared,
            turned: v.crossed_by(k),
        }
    }

    /// The cosine and sine of the turn about `k` between `other` and this vector (`other`
    /// first when `from_other`), `other` having this vector's part along `k` and a part
    /// across `k` of the same length: `(a⊥·b⊥, k·(a × b)) / ‖b⊥‖²`, no square root.
    fn turn(&self, v: &V<L>, other: &V<L>, from_other: bool) -> lane::Turns<L> {
        let per_squared = self.per_squared;
        // k·(other × v) = other·(v × k) = −other·(k × v).
        let sine = other.dot(&self.turned) * per_squared;
        lane::Turns {
            c: self.squared.above(
                f64::MIN_POSITIVE,
                (other.dot(v) - self.along * self.along) * per_squared,
                X::splat(1.0),
            ),
            s: self.squared.above(
                f64::MIN_POSITIVE,
                if from_other { -sine } else { sine },
                X::splat(0.0),
            ),
        }
    }
}

/// Subproblem 2's part of two branches: the shoulder pair's two solutions, `in_plane ±
/// across`.
struct ShoulderPair<const L: usize> {
    /// The wrist point turned by the third position joint, from the shoulder.
    moved: V<L>,
    /// The common point's part in the plane of the two shoulder axes.
    in_plane: V<L>,
    /// Its part across that plane (along `h1 × h2`).
    across: V<L>,
    /// Both subproblems' margin (see [`Value`]).
    margin: X<L>,
    /// The moved wrist point's turn about `h2` ([`Across`]).
    moved_across: Across<L>,
}

/// The shoulder pair's turns on one branch: `first` turns the common point onto the target
/// about `h1`, `second` the moved wrist point onto the common point about `h2`.
struct ShoulderTurns<const L: usize> {
    first: lane::Turns<L>,
    second: lane::Turns<L>,
}

/// The geometry in vector form, derived once per call from the constant table.
pub(crate) struct Geometry {
    h: [Vector3<f64>; 6],
    c: [Vector3<f64>; 6],
    wrist: Vector3<f64>,
    shoulder: Vector3<f64>,
    search: Search,
    /// `h₄·h₅`: the angle the wrist pair keeps.
    wrist_cosine: f64,
    /// The shoulder pair's axes `h1`, `h2`: their cosine `h1·h2`, `h1 × h2` and `‖h1 × h2‖²`.
    shoulder_cosine: f64,
    shoulder_cross: Vector3<f64>,
    shoulder_sin2: f64,
}

/// The first joint of the three that place the wrist point.
fn first_position_joint(search: Search) -> usize {
    match search {
        Search::First => 1,
        Search::Fourth => 0,
    }
}

impl Geometry {
    pub(crate) fn new(table: &OffsetWrist) -> Geometry {
        let v = |a: &[f64; 3]| Vector3::new(a[0], a[1], a[2]);
        let h = core::array::from_fn(|i| v(&table.poe.h[i]));
        let mut c = [Vector3::zeros(); 6];
        let mut point = Vector3::zeros();
        for (i, ci) in c.iter_mut().enumerate() {
            point += v(&table.poe.p[i]);
            *ci = point;
        }
        let h: [Vector3<f64>; 6] = h;
        let a = first_position_joint(table.search);
        let shoulder_cross = h[a].cross(&h[a + 1]);
        Geometry {
            wrist_cosine: h[4].dot(&h[5]),
            shoulder_cosine: h[a].dot(&h[a + 1]),
            shoulder_sin2: shoulder_cross.norm_squared(),
            shoulder_cross,
            h,
            c,
            wrist: v(&table.wrist),
            shoulder: v(&table.shoulder),
            search: table.search,
        }
    }

    /// The target `(rotation, position)` of the tip, reduced.
    pub(crate) fn goal(
        &self,
        table: &OffsetWrist,
        rotation: &Matrix3<f64>,
        position: &Vector3<f64>,
    ) -> Goal {
        let t = &table.poe.tip_rotation;
        let tip_rotation = Matrix3::new(
            t[0][0], t[0][1], t[0][2], t[1][0], t[1][1], t[1][2], t[2][0], t[2][1], t[2][2],
        );
        let tip_position = self.c[5] + {
            let p = &table.poe.p[6];
            Vector3::new(p[0], p[1], p[2])
        };
        let reduced = rotation * tip_rotation.transpose();
        Goal {
            wrist: position + reduced * (self.wrist - tip_position),
            last_axis: reduced * self.h[5],
            rotation: reduced,
        }
    }

    /// What the four branches at the search angles `t` share: subproblem 3's two solutions
    /// for the third position joint (the joint after the shoulder pair sets the wrist point's
    /// distance from `O`).
    fn reach<const L: usize>(&self, goal: &Goal, t: &[f64; L]) -> Reach<L> {
        let search = lane::Turns::of(t);
        let a = first_position_joint(self.search);
        let (x, y, h4, last) = match self.search {
            Search::Fourth => (
                lane::rotate(&self.h[3], &search, &V::splat(&(self.wrist - self.c[3])))
                    .offset(&self.c[3]),
                V::splat(&goal.wrist),
                lane::rotate(&self.h[3], &search, &V::splat(&self.h[4])),
                V::splat(&goal.last_axis),
            ),
            Search::First => (
                V::splat(&self.wrist),
                lane::rotate(
                    &self.h[0],
                    &search.negated(),
                    &V::splat(&(goal.wrist - self.c[0])),
                )
                .offset(&self.c[0]),
                V::splat(&self.h[4]),
                lane::rotate(&self.h[0], &search.negated(), &V::splat(&goal.last_axis)),
            ),
        };
        let (o, h3, c3) = (self.shoulder, &self.h[a + 2], self.c[a + 2]);
        let p = x.offset(&-c3);
        let q = o - c3;
        let target = y.offset(&-o);
        let kp = p.dot_with(h3);
        let big_a = p.minus(&V::along(h3, kp)).dot_with(&q);
        let big_b = p.crossed_by(h3).dot_with(&q);
        let rhs =
            (p.norm_squared() + q.norm_squared() - target.norm_squared()) * 0.5 - kp * q.dot(h3);
        let r = (big_a * big_a + big_b * big_b).sqrt();
        let inverse = X::splat(1.0) / r;
        let (one, zero) = (X::splat(1.0), X::splat(0.0));
        let phi = lane::Turns {
            c: r.above(f64::MIN_POSITIVE, big_a * inverse, one),
            s: r.above(f64::MIN_POSITIVE, big_b * inverse, zero),
        };
        let cosine = r.above(f64::MIN_POSITIVE, rhs * inverse, X::splat(2.0));
        let cd = cosine.clamp(-1.0, 1.0);
        let sd = (one - cd * cd).max(0.0).sqrt();
        Reach {
            target_across: Across::of(&self.h[a], &target),
            target,
            p,
            h4,
            last,
            margin: one - cosine * cosine,
            thirds: [
                lane::Turns {
                    c: phi.c * cd - phi.s * sd,
                    s: phi.s * cd + phi.c * sd,
                },
                lane::Turns {
                    c: phi.c * cd + phi.s * sd,
                    s: phi.s * cd - phi.c * sd,
                },
            ],
        }
    }

    /// Subproblem 2 for the third position joint's solution `i`: where the shoulder pair
    /// turns the wrist point, `R(h1, θ1)·R(h2, θ2)·(U − O) = Y − O`, for branches `2i` and
    /// `2i + 1` (its two solutions).
    fn shoulder_pair<const L: usize>(&self, reach: &Reach<L>, i: usize) -> ShoulderPair<L> {
        let a = first_position_joint(self.search);
        let (h1, h2, h3) = (&self.h[a], &self.h[a + 1], &self.h[a + 2]);
        let (c3, o, target) = (self.c[a + 2], self.shoulder, &reach.target);
        let moved = lane::rotate(h3, &reach.thirds[i], &reach.p).offset(&(c3 - o));
        let (a1, a2) = (target.dot_with(h1), moved.dot_with(h2));
        let per_sin2 = 1.0 / self.shoulder_sin2;
        let alpha = (a1 - a2 * self.shoulder_cosine) * per_sin2;
        let beta = (a2 - a1 * self.shoulder_cosine) * per_sin2;
        let in_plane = V::along(h1, alpha).plus(&V::along(h2, beta));
        let radius = (target.norm_squared() + moved.norm_squared()) * 0.5;
        let gamma2 = (radius - in_plane.norm_squared()) * per_sin2;
        ShoulderPair {
            moved_across: Across::of(h2, &moved),
            moved,
            in_plane,
            across: V::along(&self.shoulder_cross, gamma2.max(0.0).sqrt()),
            margin: reach
                .margin
                .min(gamma2 * self.shoulder_sin2 / radius.max(f64::MIN_POSITIVE)),
        }
    }

    /// The shoulder pair's turns on the branch of `pair` with `sign` (±1): the common point
    /// has the target's part along `h1` and the moved point's along `h2`, and inside the
    /// domain parts across of the same lengths.
    fn shoulder_turns<const L: usize>(
        reach: &Reach<L>,
        pair: &ShoulderPair<L>,
        sign: f64,
    ) -> ShoulderTurns<L> {
        let common = pair.in_plane.plus(&pair.across.scaled(X::splat(sign)));
        ShoulderTurns {
            first: reach.target_across.turn(&reach.target, &common, true),
            second: pair.moved_across.turn(&pair.moved, &common, false),
        }
    }

    /// Every branch's value at the `L` search angles `t` at once ([`lane`]; only branch `b`'s
    /// for `only = Some(b)`): the error `v·L − h₄·h₅` of `v = R₀R₁R₂R₃h₄`, the last axis `L`
    /// as the target sets it, with the rotations the branches share applied once. The search
    /// joint's rotation is shared by all four branches and the third position joint's by each
    /// pair; the shoulder pair's two are per branch, and enter only through their cosines and
    /// sines, as dot products with parts computed once per pair. Searching joint 4, `u =
    /// R₂R₃h₄` per pair and the error `(R₀R₁u)·L`; searching joint 1, `u = R₃h₄` per pair and
    /// the error `(R₁R₂u)·(R₀ᵀL)`.
    pub(crate) fn values<const L: usize>(
        &self,
        goal: &Goal,
        t: &[f64; L],
        only: Option<usize>,
    ) -> [[Value; 4]; L] {
        let a = first_position_joint(self.search);
        let (h1, h2, h3) = (&self.h[a], &self.h[a + 1], &self.h[a + 2]);
        let reach = self.reach(goal, t);
        // R₁ᵀL = L∥ + c₁·L⊥ − s₁·(h1 × L).
        let last = &reach.last;
        let last_along = V::along(h1, last.dot_with(h1));
        let last_parts = [last_along, last.minus(&last_along), last.crossed_by(h1)];
        let mut out = [[Value {
            error: 0.0,
            margin: 0.0,
        }; 4]; L];
        for i in 0..2 {
            if only.is_some_and(|b| b / 2 != i) {
                continue;
            }
            let pair = self.shoulder_pair(&reach, i);
            // R₂u = u∥ + c₂·u⊥ + s₂·(h2 × u), dotted with the three parts of R₁ᵀL.
            let u = lane::rotate(h3, &reach.thirds[i], &reach.h4);
            let u_along = V::along(h2, u.dot_with(h2));
            let u_parts = [u_along, u.minus(&u_along), u.crossed_by(h2)];
            let dots: [[X<L>; 3]; 3] =
                core::array::from_fn(|k| core::array::from_fn(|l| u_parts[k].dot(&last_parts[l])));
            for (j, sign) in [1.0, -1.0].into_iter().enumerate() {
                if only.is_some_and(|b| b % 2 != j) {
                    continue;
                }
                let ShoulderTurns { first, second } = Self::shoulder_turns(&reach, &pair, sign);
                let with = |d: &[X<L>; 3]| d[0] + first.c * d[1] - first.s * d[2];
                let error = with(&dots[0]) + second.c * with(&dots[1]) + second.s * with(&dots[2])
                    - self.wrist_cosine;
                for (lane, values) in out.iter_mut().enumerate() {
                    values[2 * i + j] = Value {
                        error: error.0[lane],
                        margin: pair.margin.0[lane],
                    };
                }
            }
        }
        out
    }

    /// All six angles of `branch` at search angle `t` (the wrist pair from the remaining
    /// rotation).
    pub(crate) fn angles(&self, goal: &Goal, t: f64, branch: usize) -> [Turn; 6] {
        let reach = self.reach(goal, &[t]);
        let pair = self.shoulder_pair(&reach, branch / 2);
        let sign = if branch.is_multiple_of(2) { 1.0 } else { -1.0 };
        let ShoulderTurns { first, second } = Self::shoulder_turns(&reach, &pair, sign);
        // Unit pairs again (the shoulder turns are exact only inside the domain).
        let unit = |turn: lane::Turns<1>| Turn::from_cos_sin(turn.c.0[0], turn.s.0[0]);
        let a = first_position_joint(self.search);
        let mut turns = [Turn::ZERO; 4];
        turns[3 - 3 * a] = Turn::of(t); // the search joint: 3 when a = 0, 0 when a = 1
        turns[a] = unit(first);
        turns[a + 1] = unit(second);
        turns[a + 2] = unit(reach.thirds[branch / 2]);
        // M = (R₀R₁R₂R₃)ᵀ·rotation = R₄R₅.
        let mut m = goal.rotation;
        for (k, turn) in turns.iter().enumerate() {
            let back = turn.negated();
            for col in 0..3 {
                let column: Vector3<f64> = m.column(col).into();
                m.set_column(col, &rotate(&self.h[k], back, &column));
            }
        }
        let (h4, h5) = (&self.h[4], &self.h[5]);
        let t4 = turn_onto(h4, h5, &(m * h5));
        // R₅ = R₄ᵀ·M: turn a vector across h₅ onto its image.
        let across = {
            let u = h4 - h5 * h5.dot(h4);
            if u.norm_squared() > 1e-12 {
                u
            } else {
                h5.cross(&Vector3::x()) + h5.cross(&Vector3::y())
            }
        };
        let image = rotate(h4, t4.negated(), &(m * across));
        let t5 = turn_onto(h5, &across, &image);
        [turns[0], turns[1], turns[2], turns[3], t4, t5]
    }
}
