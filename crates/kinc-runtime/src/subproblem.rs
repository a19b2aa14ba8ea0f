//! The geometric subproblems that closed-form IK is assembled from (Paden–Kahan 1–4, plus the
//! prismatic line–sphere case), written for unit axes through the origin.
//!
//! Each solver returns [`Roots`]: at most two angles (or lengths), plus a `singular` flag when
//! the answer is a representative of infinitely many (a degenerate configuration) or a double
//! root (a workspace boundary), or when no exact solution exists and the least-squares one is
//! returned within tolerance. None of them allocate, panic or return NaN for finite input.
//!
//! # Example
//!
//! ```
//! use kinc_runtime::nalgebra::Vector3;
//! use kinc_runtime::__private::subproblem::{rotate, sp1};
//! let k = Vector3::z();
//! let p = Vector3::new(1.0, 0.0, 0.3);
//! let q = rotate(&k, 0.7, &p);
//! let root = sp1(&p, &q, &k);
//! assert!((root.first() - 0.7).abs() < 1e-15);
//! ```

use crate::__private::tolerance::{
    DEGENERATE, DOUBLE_ROOT, NEAR_SINGULAR, SUBPROBLEM_SLACK, UNCERTAIN,
};
use nalgebra::Vector3;

/// One solution of a subproblem: an angle with its sine and cosine (so callers need no more
/// trigonometry), or a length (with `sin = 0`, `cos = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The angle (rad, in `(-π, π]`) or length (m).
    pub value: f64,
    /// `sin(value)` for an angle.
    pub sin: f64,
    /// `cos(value)` for an angle.
    pub cos: f64,
}

impl Root {
    /// An angle from its cosine and sine (not necessarily normalised).
    #[inline(always)]
    pub fn from_cos_sin(c: f64, s: f64) -> Root {
        let r = crate::math::sqrt(c * c + s * s);
        if r > 0.0 {
            let inverse = 1.0 / r;
            Root::from_unit(c * inverse, s * inverse)
        } else {
            Root::ZERO
        }
    }

    /// An angle from a cosine and sine that are already a unit pair.
    #[inline(always)]
    pub fn from_unit(c: f64, s: f64) -> Root {
        Root {
            value: atan2(s, c),
            sin: s,
            cos: c,
        }
    }

    /// The angle `value`.
    #[inline]
    pub fn angle(value: f64) -> Root {
        let (sin, cos) = crate::math::sin_cos(value);
        Root { value, sin, cos }
    }

    /// A length.
    #[inline]
    pub fn length(value: f64) -> Root {
        Root {
            value,
            sin: 0.0,
            cos: 1.0,
        }
    }

    /// `self + other` (wrapped), its sine and cosine by the angle-addition formulas.
    #[inline]
    pub fn plus(self, other: Root) -> Root {
        Root {
            value: wrap(self.value + other.value),
            sin: self.sin * other.cos + self.cos * other.sin,
            cos: self.cos * other.cos - self.sin * other.sin,
        }
    }

    /// `self − other` (wrapped), its sine and cosine by the angle-addition formulas.
    #[inline]
    pub fn minus(self, other: Root) -> Root {
        self.plus(-other)
    }

    /// The zero angle.
    pub const ZERO: Root = Root {
        value: 0.0,
        sin: 0.0,
        cos: 1.0,
    };
}

impl core::ops::Neg for Root {
    type Output = Root;

    /// The negated angle.
    #[inline]
    fn neg(self) -> Root {
        Root {
            value: -self.value,
            sin: -self.sin,
            cos: self.cos,
        }
    }
}

/// Up to two solutions of a subproblem, or every angle (a degenerate subproblem 3 or 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roots {
    values: [Root; 2],
    len: u8,
    /// The solution is degenerate, a double root, or least-squares within tolerance.
    pub singular: bool,
    /// Which angles a caller tries.
    tries: Tries,
}

/// The angles [`Roots::iter`] gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Tries {
    /// The roots.
    Roots,
    /// Every angle solves the subproblem: the [`REPRESENTATIVES`].
    EveryAngle,
    /// The one root is poorly determined for a nearly ideal geometry (see [`UNCERTAIN`]): the
    /// root, then the [`REPRESENTATIVES`].
    RootThenRepresentatives,
}

/// The angles tried, in this order, for a subproblem that every angle solves: 0 first, then
/// spread ever finer around the circle. The rest of the chain may be reachable for only some
/// of them (a UR wrist at q5 = 0 leaves q2 + q3 + q4 free, and the elbow's reach depends on
/// it), so a caller tries them until one reaches the end of the chain and keeps that one
/// representative of the continuum of solutions.
pub const REPRESENTATIVES: [f64; 16] = {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_8, PI};
    [
        0.0,
        PI,
        FRAC_PI_2,
        -FRAC_PI_2,
        FRAC_PI_4,
        -3.0 * FRAC_PI_4,
        3.0 * FRAC_PI_4,
        -FRAC_PI_4,
        FRAC_PI_8,
        -7.0 * FRAC_PI_8,
        5.0 * FRAC_PI_8,
        -3.0 * FRAC_PI_8,
        3.0 * FRAC_PI_8,
        -5.0 * FRAC_PI_8,
        7.0 * FRAC_PI_8,
        -FRAC_PI_8,
    ]
};

impl Roots {
    /// No solution.
    pub const NONE: Roots = Roots {
        values: [Root::ZERO; 2],
        len: 0,
        singular: false,
        tries: Tries::Roots,
    };

    /// Every angle (flagged singular); [`Roots::as_slice`] holds its first representative, 0.
    pub const EVERY_ANGLE: Roots = Roots {
        values: [Root::ZERO; 2],
        len: 1,
        singular: true,
        tries: Tries::EveryAngle,
    };

    /// One solution.
    #[inline]
    pub fn one(value: Root, singular: bool) -> Roots {
        Roots {
            values: [value, Root::ZERO],
            len: 1,
            singular,
            tries: Tries::Roots,
        }
    }

    /// Two solutions.
    #[inline]
    pub fn two(a: Root, b: Root) -> Roots {
        Roots {
            values: [a, b],
            len: 2,
            singular: false,
            tries: Tries::Roots,
        }
    }

    /// The solutions.
    pub fn as_slice(&self) -> &[Root] {
        &self.values[..self.len as usize]
    }

    /// The solutions to try: those of [`Roots::as_slice`]; for every angle the
    /// [`REPRESENTATIVES`]; for a poorly determined root ([`UNCERTAIN`]) the root and then the
    /// representatives. In the last two cases the caller keeps the first that reaches the end of
    /// the chain ([`Roots::first_reaching_only`]).
    ///
    /// ```
    /// use kinc_runtime::__private::subproblem::{Roots, Sp4Terms, sp4_terms};
    /// // 0·cos θ + 0·sin θ = 0: every angle.
    /// let roots = sp4_terms(Sp4Terms { a: 0.0, b: 0.0, rhs: 0.0, scale: 1.0 });
    /// assert!(roots.every_angle() && roots.singular);
    /// assert_eq!(roots.iter().count(), 16);
    /// assert_eq!(Roots::NONE.iter().count(), 0);
    /// ```
    #[inline]
    pub fn iter(&self) -> impl Iterator<Item = Root> + '_ {
        let (roots, representatives) = match self.tries {
            Tries::Roots => (self.len as usize, 0),
            Tries::EveryAngle => (0, REPRESENTATIVES.len()),
            Tries::RootThenRepresentatives => (1, REPRESENTATIVES.len()),
        };
        (0..roots + representatives).map(move |i| {
            if i < roots {
                self.values[i]
            } else {
                let value = REPRESENTATIVES[i - roots];
                let (sin, cos) = crate::math::sin_cos(value);
                Root { value, sin, cos }
            }
        })
    }

    /// Whether every angle solves the subproblem (see [`Roots::iter`]).
    #[inline]
    pub fn every_angle(&self) -> bool {
        self.tries == Tries::EveryAngle
    }

    /// Whether the caller keeps only the first of [`Roots::iter`] that reaches the end of the
    /// chain: every angle solves the subproblem, or its one root is poorly determined.
    ///
    /// ```
    /// use kinc_runtime::__private::subproblem::{Sp1Terms, sp1_terms};
    /// // The vectors' parts across the axis are 1e-4 of their size: the angle is uncertain.
    /// let roots = sp1_terms(Sp1Terms { aa: 1e-8, bb: 1e-8, size: 1.0, ab: 1e-8, kab: 0.0 });
    /// assert!(roots.first_reaching_only() && !roots.every_angle());
    /// assert_eq!(roots.iter().count(), 17);
    /// ```
    #[inline]
    pub fn first_reaching_only(&self) -> bool {
        self.tries != Tries::Roots
    }

    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// Whether there is no solution.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The first solution's value (0 when there is none).
    pub fn first(&self) -> f64 {
        self.values[0].value
    }

    /// The first solution ([`Root::ZERO`] when there is none): the answer of subproblem 1,
    /// which always has exactly one.
    pub fn single(&self) -> Root {
        self.values[0]
    }
}

/// `atan(k/8)` for `k = 0..=8`.
const ATAN_EIGHTHS: [f64; 9] = [
    0.0,
    0.12435499454676144,
    0.24497866312686414,
    0.35877067027057225,
    0.4636476090008061,
    0.5585993153435624,
    0.6435011087932844,
    0.7188299996216245,
    core::f64::consts::FRAC_PI_4,
];

/// `atan2(y, x)` to within about 2 ulp, several times cheaper than the C library's: the ratio
/// of the smaller to the larger magnitude `t ∈ [0, 1]` is moved to the nearest eighth `c`,
/// `atan t = atan c + atan((t − c)/(1 + t c))`, and the remainder (below 1/16) takes a
/// seven-term series (truncation below 1e-19). Non-finite input falls back to `f64::atan2`.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    use core::f64::consts::{FRAC_PI_2, PI};
    let (ax, ay) = (x.abs(), y.abs());
    if !(ax.is_finite() && ay.is_finite()) || (ax == 0.0 && ay == 0.0) {
        return crate::math::atan2(y, x);
    }
    // Branch-free: with random signs the branches would be mispredicted half the time.
    let swap = ay > ax;
    let (small, large) = (select(swap, ax, ay), select(swap, ay, ax));
    let t = small / large;
    // t ∈ [0, 1], so truncating t·8 + ½ rounds to the nearest eighth (a cast, not `round`,
    // which is a library call without SSE4.1).
    let k = ((t * 8.0 + 0.5) as usize).min(8);
    let c = k as f64 * 0.125;
    let u = (t - c) / (1.0 + t * c);
    let u2 = u * u;
    // u − u³/3 + u⁵/5 − u⁷/7 + u⁹/9 − u¹¹/11 + u¹³/13
    let series = u
        * (1.0
            + u2 * (-1.0 / 3.0
                + u2 * (1.0 / 5.0
                    + u2 * (-1.0 / 7.0
                        + u2 * (1.0 / 9.0 + u2 * (-1.0 / 11.0 + u2 * (1.0 / 13.0)))))));
    let angle = ATAN_EIGHTHS[k] + series;
    let angle = select(swap, FRAC_PI_2 - angle, angle);
    let angle = select(x < 0.0, PI - angle, angle);
    angle.copysign(y)
}

/// `if condition { a } else { b }` without a branch.
#[inline(always)]
pub(crate) fn select(condition: bool, a: f64, b: f64) -> f64 {
    let mask = (condition as u64).wrapping_neg();
    f64::from_bits((a.to_bits() & mask) | (b.to_bits() & !mask))
}

/// `R(k, θ)·p` by Rodrigues' formula (`k` unit).
#[inline(always)]
pub fn rotate(k: &Vector3<f64>, theta: f64, p: &Vector3<f64>) -> Vector3<f64> {
    let (s, c) = crate::math::sin_cos(theta);
    rotate_sc(k, s, c, p)
}

/// `R(k, θ)·p` given `sin θ` and `cos θ`.
#[inline(always)]
pub fn rotate_sc(k: &Vector3<f64>, s: f64, c: f64, p: &Vector3<f64>) -> Vector3<f64> {
    let kp = k.dot(p);
    p * c + k.cross(p) * s + k * (kp * (1.0 - c))
}

/// Wraps an angle into `(-π, π]` (cheaply: no `fmod` for angles already in range).
#[inline]
pub fn wrap(theta: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    if theta > -PI && theta <= PI {
        return theta;
    }
    let turns = theta / TAU;
    // Nearest integer without `round` (a library call without SSE4.1); |turns| is small here.
    let turns = if turns >= 0.0 {
        (turns + 0.5) as i64
    } else {
        (turns - 0.5) as i64
    } as f64;
    let mut t = theta - TAU * turns;
    if t > PI {
        t -= TAU;
    } else if t <= -PI {
        t += TAU;
    }
    t
}

/// Subproblem 1: `θ` with `R(k, θ)·p1 = p2`. When `p1` lies on the axis every angle works;
/// `0` is returned, flagged singular. When no exact solution exists, the least-squares angle
/// is returned.
#[inline(always)]
pub fn sp1(p1: &Vector3<f64>, p2: &Vector3<f64>, k: &Vector3<f64>) -> Roots {
    let a = p1 - k * k.dot(p1);
    let b = p2 - k * k.dot(p2);
    let size = p1.norm_squared().max(p2.norm_squared());
    sp1_terms(Sp1Terms {
        aa: a.norm_squared(),
        bb: b.norm_squared(),
        size,
        ab: a.dot(&b),
        kab: k.dot(&a.cross(&b)),
    })
}

/// [`sp1`] from its terms, for generated code that folds them for its constant axes. With `a`,
/// `b` the parts of `p1`, `p2` perpendicular to `k`:
///
/// ```
/// use kinc_runtime::__private::subproblem::{Sp1Terms, sp1_terms};
/// // Rotating (1, 0, 0) onto (0, 1, 0) about z: a·b = 0, k·(a×b) = 1.
/// let root = sp1_terms(Sp1Terms { aa: 1.0, bb: 1.0, size: 1.0, ab: 0.0, kab: 1.0 }).single();
/// assert!((root.value - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sp1Terms {
    /// `‖a‖²`.
    pub aa: f64,
    /// `‖b‖²`.
    pub bb: f64,
    /// `max(‖p1‖², ‖p2‖²)`: the scale of the degeneracy test.
    pub size: f64,
    /// `a·b`.
    pub ab: f64,
    /// `k·(a×b)`.
    pub kab: f64,
}

/// Subproblem 1 from its terms (see [`Sp1Terms`] and [`sp1`]).
#[inline(always)]
pub fn sp1_terms(terms: Sp1Terms) -> Roots {
    let Sp1Terms {
        aa,
        bb,
        size,
        ab,
        kab,
    } = terms;
    // Squared magnitudes: no square roots on the common path. The projections `a`, `b` are
    // accurate to rounding in absolute terms, so their angle is well defined down to
    // `DEGENERATE`; below it every angle works and 0 is the representative.
    let size = size.max(f64::MIN_POSITIVE);
    let smaller = aa.min(bb);
    if smaller <= DEGENERATE * DEGENERATE * size {
        return Roots::one(Root::ZERO, true);
    }
    // (a·b, k·(a×b)) = ‖a‖‖b‖ (cos θ, sin θ).
    let inverse = 1.0 / crate::math::sqrt(aa * bb);
    let root = Root::from_unit(ab * inverse, kab * inverse);
    if smaller <= UNCERTAIN * UNCERTAIN * size {
        return Roots {
            values: [root, Root::ZERO],
            len: 1,
            singular: true,
            tries: Tries::RootThenRepresentatives,
        };
    }
    Roots::one(root, smaller <= NEAR_SINGULAR * NEAR_SINGULAR * size)
}

/// Subproblem 4: `θ` with `hᵀ·R(k, θ)·p = d`: two solutions, one (tangent, or the
/// least-squares angle when `d` is just out of range: flagged singular) or none. A constant
/// left side that equals `d` (every angle works) gives `0`, flagged.
#[inline(always)]
pub fn sp4(h: &Vector3<f64>, p: &Vector3<f64>, k: &Vector3<f64>, d: f64) -> Roots {
    // hᵀR(k,θ)p = A cos θ + B sin θ + C
    let kp = k.dot(p);
    let c_term = h.dot(k) * kp;
    let a = h.dot(&(p - k * kp));
    let b = h.dot(&k.cross(p));
    let scale = crate::math::sqrt(h.norm_squared() * p.norm_squared()) + d.abs();
    sp4_terms(Sp4Terms {
        a,
        b,
        rhs: d - c_term,
        scale,
    })
}

/// [`sp4`] from its terms, for generated code that folds them for its constant vectors: the
/// equation `a cos θ + b sin θ = rhs`.
///
/// ```
/// use kinc_runtime::__private::subproblem::{Sp4Terms, sp4_terms};
/// // cos θ = 0.5: θ = ±π/3.
/// let roots = sp4_terms(Sp4Terms { a: 1.0, b: 0.0, rhs: 0.5, scale: 1.5 });
/// assert_eq!(roots.len(), 2);
/// assert!((roots.first().abs() - std::f64::consts::FRAC_PI_3).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sp4Terms {
    /// The coefficient of `cos θ`: `h·(p − k(k·p))`.
    pub a: f64,
    /// The coefficient of `sin θ`: `h·(k×p)`.
    pub b: f64,
    /// The right side: `d − (h·k)(k·p)`.
    pub rhs: f64,
    /// `‖h‖‖p‖ + |d|`: the scale of the tolerances.
    pub scale: f64,
}

/// Subproblem 4 from its terms (see [`Sp4Terms`] and [`sp4`]).
#[inline(always)]
pub fn sp4_terms(terms: Sp4Terms) -> Roots {
    let Sp4Terms { a, b, rhs, scale } = terms;
    let r = crate::math::sqrt(a * a + b * b);
    let scale = scale.max(f64::MIN_POSITIVE);
    if r <= DEGENERATE * scale {
        return if rhs.abs() <= DEGENERATE * scale {
            Roots::EVERY_ANGLE
        } else {
            Roots::NONE
        };
    }
    // A cos θ + B sin θ = r cos(θ − φ) with cos φ = A/r, sin φ = B/r.
    let inverse = 1.0 / r;
    let (cos_phi, sin_phi) = (a * inverse, b * inverse);
    let cosine = rhs * inverse;
    if cosine.abs() > 1.0 + SUBPROBLEM_SLACK {
        return Roots::NONE;
    }
    if cosine.abs() >= 1.0 {
        let sign = cosine.signum();
        let excess = cosine.abs() - 1.0;
        if excess <= DOUBLE_ROOT {
            return Roots::one(Root::from_cos_sin(sign * cos_phi, sign * sin_phi), true);
        }
        // Just out of the ideal model's range: the two mirror images of the missing roots
        // (cos δ = 1 − excess) bracket the real robot's, for refinement to find.
        let (cos_delta, sin_delta) = (1.0 - excess, crate::math::sqrt(excess * (2.0 - excess)));
        let (c0, s0) = (sign * cos_phi, sign * sin_phi);
        let plus = Root::from_cos_sin(
            c0 * cos_delta - s0 * sin_delta,
            s0 * cos_delta + c0 * sin_delta,
        );
        let minus = Root::from_cos_sin(
            c0 * cos_delta + s0 * sin_delta,
            s0 * cos_delta - c0 * sin_delta,
        );
        return Roots {
            values: [plus, minus],
            len: 2,
            singular: true,
            tries: Tries::Roots,
        };
    }
    // 1 − cos² as (1 − |cos|)(1 + |cos|): no cancellation near a double root.
    let sine = crate::math::sqrt((1.0 - cosine.abs()) * (1.0 + cosine.abs()));
    // θ = φ ± δ with cos δ = cosine, sin δ = sine.
    // Products of unit pairs are unit pairs: no normalisation needed.
    let plus = Root::from_unit(
        cos_phi * cosine - sin_phi * sine,
        sin_phi * cosine + cos_phi * sine,
    );
    let minus = Root::from_unit(
        cos_phi * cosine + sin_phi * sine,
        sin_phi * cosine - cos_phi * sine,
    );
    Roots {
        values: [plus, minus],
        len: 2,
        // Near a double root or a degenerate (constant) equation.
        singular: sine <= NEAR_SINGULAR || r <= NEAR_SINGULAR * scale,
        tries: Tries::Roots,
    }
}

/// Subproblem 3: `θ` with `‖R(k, θ)·p1 − p2‖ = d`.
#[inline(always)]
pub fn sp3(p1: &Vector3<f64>, p2: &Vector3<f64>, k: &Vector3<f64>, d: f64) -> Roots {
    // ‖Rp1‖² + ‖p2‖² − 2 p2ᵀRp1 = d²
    let rhs = 0.5 * (p1.norm_squared() + p2.norm_squared() - d * d);
    sp4(p2, p1, k, rhs)
}

/// The solutions of subproblem 2: up to two `[θ1, θ2]` pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pairs {
    values: [[Root; 2]; 2],
    len: u8,
    /// The solution is degenerate, a double root, or least-squares within tolerance.
    pub singular: bool,
}

impl Pairs {
    /// No solution.
    pub const NONE: Pairs = Pairs {
        values: [[Root::ZERO; 2]; 2],
        len: 0,
        singular: false,
    };

    /// The solutions.
    pub fn as_slice(&self) -> &[[Root; 2]] {
        &self.values[..self.len as usize]
    }

    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// Whether there is no solution.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// Subproblem 2: `(θ1, θ2)` with `R(k1, θ1)·p1 = R(k2, θ2)·p2` (see [`Pairs`]). The axes must not be parallel; when they are, or when `p1` or
/// `p2` lies on its axis, a representative is returned flagged singular.
#[inline(always)]
pub fn sp2(p1: &Vector3<f64>, p2: &Vector3<f64>, k1: &Vector3<f64>, k2: &Vector3<f64>) -> Pairs {
    // The common image x satisfies k1·x = k1·p1, k2·x = k2·p2, ‖x‖ = ‖p1‖ (= ‖p2‖).
    let c12 = k1.dot(k2);
    let cross = k1.cross(k2);
    let sin2 = cross.norm_squared();
    let scale = p1.norm().max(p2.norm());
    if sin2 <= DOUBLE_ROOT || scale <= f64::MIN_POSITIVE {
        return Pairs::NONE;
    }
    let (a1, a2) = (k1.dot(p1), k2.dot(p2));
    let alpha = (a1 - c12 * a2) / sin2;
    let beta = (a2 - c12 * a1) / sin2;
    let in_plane = k1 * alpha + k2 * beta;
    let radius_sq = 0.5 * (p1.norm_squared() + p2.norm_squared());
    let gamma_sq = (radius_sq - in_plane.norm_squared()) / sin2;
    let tolerance = DOUBLE_ROOT * scale * scale / sin2;
    if gamma_sq < -SUBPROBLEM_SLACK * scale * scale / sin2 {
        return Pairs::NONE;
    }
    // The rotations taking p1 and p2 to the common image x.
    let pair = |x: &Vector3<f64>| -> ([Root; 2], bool) {
        let t1 = sp1(p1, x, k1);
        let t2 = sp1(p2, x, k2);
        ([t1.values[0], t2.values[0]], t1.singular || t2.singular)
    };
    if gamma_sq.abs() <= tolerance {
        let (angles, _) = pair(&in_plane);
        return Pairs {
            values: [angles, [Root::ZERO; 2]],
            len: 1,
            singular: true,
        };
    }
    if gamma_sq < 0.0 {
        // Just out of the ideal model's range: mirror the missing pair (see `sp4`).
        let gamma = crate::math::sqrt(-gamma_sq);
        let (first, _) = pair(&(in_plane + cross * gamma));
        let (second, _) = pair(&(in_plane - cross * gamma));
        return Pairs {
            values: [first, second],
            len: 2,
            singular: true,
        };
    }
    let gamma = crate::math::sqrt(gamma_sq);
    let (first, s1) = pair(&(in_plane + cross * gamma));
    let (second, s2) = pair(&(in_plane - cross * gamma));
    Pairs {
        values: [first, second],
        len: 2,
        singular: s1 || s2 || gamma_sq * sin2 <= NEAR_SINGULAR * NEAR_SINGULAR * scale * scale,
    }
}

/// The prismatic case: `t` with `‖a + t·h‖ = d` for a unit `h` (a line meeting a sphere).
#[inline(always)]
pub fn line_sphere(a: &Vector3<f64>, h: &Vector3<f64>, d: f64) -> Roots {
    let b = a.dot(h);
    let disc = b * b - a.norm_squared() + d * d;
    let scale = a.norm_squared() + d * d;
    if disc < -SUBPROBLEM_SLACK * scale {
        return Roots::NONE;
    }
    if disc.abs() <= DOUBLE_ROOT * scale {
        return Roots::one(Root::length(-b), true);
    }
    if disc < 0.0 {
        // Just out of the ideal model's range: mirror the missing roots (see `sp4`).
        let root = crate::math::sqrt(-disc);
        return Roots {
            values: [Root::length(-b + root), Root::length(-b - root)],
            len: 2,
            singular: true,
            tries: Tries::Roots,
        };
    }
    let root = crate::math::sqrt(disc);
    Roots {
        values: [Root::length(-b + root), Root::length(-b - root)],
        len: 2,
        singular: disc <= NEAR_SINGULAR * NEAR_SINGULAR * scale,
        tries: Tries::Roots,
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;

    fn vectors(seed: u64, n: usize) -> std::vec::Vec<Vector3<f64>> {
        // A small deterministic generator (no dependencies in this crate).
        let mut state = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        (0..n)
            .map(|_| Vector3::new(next(), next(), next()))
            .collect()
    }

    #[test]
    fn atan2_agrees_with_the_c_library() {
        let mut worst: f64 = 0.0;
        for (i, v) in vectors(9, 20_000).iter().enumerate() {
            let scale = [1e-300, 1e-8, 1.0, 1e8, 1e300][i % 5];
            let (y, x) = (v.x * scale, v.y * scale);
            worst = worst.max((atan2(y, x) - y.atan2(x)).abs());
        }
        assert!(worst < 5e-16, "{worst:e}");
        for (y, x) in [
            (0.0, 1.0),
            (1.0, 0.0),
            (0.0, -1.0),
            (-1.0, 0.0),
            (1.0, 1.0),
            (-1.0, -1.0),
        ] {
            assert!((atan2(y, x) - f64::atan2(y, x)).abs() < 5e-16, "{y} {x}");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert_eq!(atan2(0.0, 0.0), 0.0);
    }

    #[test]
    fn sp1_recovers_the_angle() {
        for (i, v) in vectors(1, 200).chunks(2).enumerate() {
            let k = v[0].normalize();
            let theta = wrap(i as f64 * 0.37 - 3.0);
            let p2 = rotate(&k, theta, &v[1]);
            let r = sp1(&v[1], &p2, &k);
            assert!((wrap(r.first() - theta)).abs() < 1e-9, "{i}");
        }
    }

    #[test]
    fn sp4_and_sp3_solutions_satisfy_their_equations() {
        for v in vectors(2, 600).chunks(3) {
            let (h, p, k) = (v[0], v[1], v[2].normalize());
            let theta = v[0].x * 3.0;
            let d = h.dot(&rotate(&k, theta, &p));
            let roots = sp4(&h, &p, &k, d);
            assert!(!roots.is_empty());
            assert!(
                roots
                    .as_slice()
                    .iter()
                    .any(|t| wrap(t.value - theta).abs() < 1e-7)
            );
            for t in roots.as_slice() {
                assert!((h.dot(&rotate(&k, t.value, &p)) - d).abs() < 1e-9);
                assert!((t.sin - t.value.sin()).abs() < 1e-12);
                assert!((t.cos - t.value.cos()).abs() < 1e-12);
            }
            let dist = (rotate(&k, theta, &p) - h).norm();
            for t in sp3(&p, &h, &k, dist).as_slice() {
                assert!(((rotate(&k, t.value, &p) - h).norm() - dist).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn sp2_solutions_satisfy_the_equation() {
        for v in vectors(3, 800).chunks(4) {
            let (k1, k2, p1) = (v[0].normalize(), v[1].normalize(), v[2]);
            let (t1, t2) = (v[3].x * 3.0, v[3].y * 3.0);
            let target = rotate(&k1, t1, &p1);
            let p2 = rotate(&k2, -t2, &target);
            let pairs = sp2(&p1, &p2, &k1, &k2);
            assert!(!pairs.is_empty());
            let mut found = false;
            for [a, b] in pairs.as_slice() {
                let lhs = rotate(&k1, a.value, &p1);
                let rhs = rotate(&k2, b.value, &p2);
                assert!((lhs - rhs).norm() < 1e-8, "{lhs} {rhs}");
                found |= wrap(a.value - t1).abs() < 1e-6 && wrap(b.value - t2).abs() < 1e-6;
            }
            assert!(found);
        }
    }

    #[test]
    fn unreachable_and_degenerate_cases_do_not_produce_nan() {
        let k = Vector3::z();
        assert!(sp4(&Vector3::x(), &Vector3::x(), &k, 2.0).is_empty());
        assert!(sp3(&Vector3::x(), &Vector3::new(5.0, 0.0, 0.0), &k, 1.0).is_empty());
        let on_axis = sp1(&k, &k, &k);
        assert!(on_axis.singular && on_axis.first() == 0.0);
        let tangent = sp4(&Vector3::x(), &Vector3::x(), &k, 1.0);
        assert!(tangent.singular && tangent.len() == 1);
        assert!(line_sphere(&Vector3::new(2.0, 0.0, 0.0), &Vector3::y(), 1.0).is_empty());
        assert!(sp2(&Vector3::x(), &Vector3::x(), &k, &k).is_empty());
        for r in [
            sp4(&Vector3::zeros(), &Vector3::zeros(), &k, 0.0),
            sp1(&Vector3::zeros(), &Vector3::x(), &k),
        ] {
            assert!(
                r.as_slice()
                    .iter()
                    .all(|x| x.value.is_finite() && x.sin.is_finite())
            );
        }
    }
}
