//! Scalars and vectors of [`LANES`] search angles at once, for evaluating the branch functions
//! over the grid: every operation is a short loop over the lanes, which the compiler turns
//! into SIMD instructions, and the lanes' independent chains of square roots and divisions
//! overlap instead of waiting on each other.

pub(crate) use crate::lanes::LANES;
use core::ops::{Add, Div, Mul, Neg, Sub};
use nalgebra::Vector3;

/// One quantity at every lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct X<const L: usize>(pub [f64; L]);

impl<const L: usize> X<L> {
    pub(crate) fn splat(x: f64) -> X<L> {
        X([x; L])
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> X<L> {
        X(core::array::from_fn(|i| f(self.0[i])))
    }

    #[inline(always)]
    fn zip(self, other: X<L>, f: impl Fn(f64, f64) -> f64) -> X<L> {
        X(core::array::from_fn(|i| f(self.0[i], other.0[i])))
    }

    #[inline(always)]
    pub(crate) fn sqrt(self) -> X<L> {
        self.map(crate::math::sqrt)
    }

    #[inline(always)]
    pub(crate) fn max(self, floor: f64) -> X<L> {
        self.map(|x| x.max(floor))
    }

    #[inline(always)]
    pub(crate) fn min(self, other: X<L>) -> X<L> {
        self.zip(other, f64::min)
    }

    #[inline(always)]
    pub(crate) fn clamp(self, lo: f64, hi: f64) -> X<L> {
        self.map(|x| x.clamp(lo, hi))
    }

    /// `then` where `self > floor`, else `otherwise`, lane by lane.
    #[inline(always)]
    pub(crate) fn above(self, floor: f64, then: X<L>, otherwise: X<L>) -> X<L> {
        X(core::array::from_fn(|i| {
            if self.0[i] > floor {
                then.0[i]
            } else {
                otherwise.0[i]
            }
        }))
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for X<L> {
            type Output = X<L>;
            #[inline(always)]
            fn $method(self, other: X<L>) -> X<L> {
                self.zip(other, |a, b| a $op b)
            }
        }
        impl<const L: usize> $trait<f64> for X<L> {
            type Output = X<L>;
            #[inline(always)]
            fn $method(self, other: f64) -> X<L> {
                self.map(|a| a $op other)
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<const L: usize> Neg for X<L> {
    type Output = X<L>;
    #[inline(always)]
    fn neg(self) -> X<L> {
        self.map(|a| -a)
    }
}

/// A vector at every lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct V<const L: usize> {
    pub x: X<L>,
    pub y: X<L>,
    pub z: X<L>,
}

impl<const L: usize> V<L> {
    pub(crate) fn splat(v: &Vector3<f64>) -> V<L> {
        V {
            x: X::splat(v.x),
            y: X::splat(v.y),
            z: X::splat(v.z),
        }
    }

    #[inline(always)]
    pub(crate) fn dot(&self, other: &V<L>) -> X<L> {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// `k · self` for a vector `k` shared by the lanes.
    #[inline(always)]
    pub(crate) fn dot_with(&self, k: &Vector3<f64>) -> X<L> {
        self.x * k.x + self.y * k.y + self.z * k.z
    }

    #[inline(always)]
    pub(crate) fn norm_squared(&self) -> X<L> {
        self.dot(self)
    }

    /// `k × self` for a vector `k` shared by the lanes.
    #[inline(always)]
    pub(crate) fn crossed_by(&self, k: &Vector3<f64>) -> V<L> {
        V {
            x: self.z * k.y - self.y * k.z,
            y: self.x * k.z - self.z * k.x,
            z: self.y * k.x - self.x * k.y,
        }
    }

    /// `k · s` for a vector `k` shared by the lanes.
    #[inline(always)]
    pub(crate) fn along(k: &Vector3<f64>, s: X<L>) -> V<L> {
        V {
            x: s * k.x,
            y: s * k.y,
            z: s * k.z,
        }
    }

    #[inline(always)]
    pub(crate) fn scaled(&self, s: X<L>) -> V<L> {
        V {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    #[inline(always)]
    pub(crate) fn plus(&self, other: &V<L>) -> V<L> {
        V {
            x: self.x + other.x,
            y: self.y + other.y,
            z: self.z + other.z,
        }
    }

    #[inline(always)]
    pub(crate) fn minus(&self, other: &V<L>) -> V<L> {
        V {
            x: self.x - other.x,
            y: self.y - other.y,
            z: self.z - other.z,
        }
    }

    /// `self + k` for a vector `k` shared by the lanes.
    #[inline(always)]
    pub(crate) fn offset(&self, k: &Vector3<f64>) -> V<L> {
        V {
            x: self.x + k.x,
            y: self.y + k.y,
            z: self.z + k.z,
        }
    }
}

/// An angle at every lane, as unit `(cos, sin)` pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Turns<const L: usize> {
    pub c: X<L>,
    pub s: X<L>,
}

impl<const L: usize> Turns<L> {
    pub(crate) fn of(angles: &[f64; L]) -> Turns<L> {
        if L == 1 {
            // One angle: the library's, faster than the vectorisable form at one lane.
            let (s, c) = crate::math::sin_cos(angles[0]);
            return Turns {
                c: X::splat(c),
                s: X::splat(s),
            };
        }
        let (s, c) = crate::lanes::sin_cos(angles);
        Turns { c: X(c), s: X(s) }
    }

    pub(crate) fn negated(self) -> Turns<L> {
        Turns {
            c: self.c,
            s: -self.s,
        }
    }
}

/// `R(k, turn)·p` for an axis `k` shared by the lanes.
#[inline(always)]
pub(crate) fn rotate<const L: usize>(k: &Vector3<f64>, turn: &Turns<L>, p: &V<L>) -> V<L> {
    let along = p.dot_with(k) * (X::splat(1.0) - turn.c);
    p.scaled(turn.c)
        .plus(&p.crossed_by(k).scaled(turn.s))
        .plus(&V::along(k, along))
}
