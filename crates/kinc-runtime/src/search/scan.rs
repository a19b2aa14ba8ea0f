//! Finding every zero of a few branch functions of one periodic variable: sample a grid,
//! bracket sign changes (also against the boundary where a branch stops existing), probe
//! near-tangent minima, and refine each bracket by the Illinois method.

use super::branches::Value;
use core::f64::consts::{PI, TAU};

/// Grid points over one turn of the search joint.
pub(crate) const SAMPLES: usize = 256;

/// Branches evaluated together at each search angle.
pub(crate) const BRANCHES: usize = 4;

/// Bracket width at which refinement stops (rad).
const WIDTH: f64 = 1e-12;

/// A minimum of `|error|` this small without a sign change is reported as a (double) root;
/// refinement on the exact model decides.
const TANGENT: f64 = 1e-7;

/// A margin peak outside a branch's domain higher than minus this is searched for an island
/// of the domain between grid points.
const ISLAND: f64 = 1e-2;

/// A margin peak this close to zero is an island shrunk to a point.
const TOUCH: f64 = 1e-9;

/// Samples between a located domain boundary and the inside grid point next to it.
const BOUNDARY_SAMPLES: usize = 8;

/// Steps looking for the bottom of a dip of `|error|` between grid points.
const DIP_STEPS: usize = 40;

/// Bracket width at which the search for a dip's bottom stops (rad).
const DIP_WIDTH: f64 = 1e-10;

/// The golden section's smaller part, `(3 − √5) / 2`.
const GOLDEN: f64 = 0.381_966_011_250_105_1;

/// Bisection steps locating the boundary of a branch's domain.
const BOUNDARY_STEPS: usize = 40;

/// The Illinois method's iteration cap.
const REFINE_STEPS: usize = 80;

/// Calls `found(t, branch, singular)` for every zero `t` of every branch of `f`.
pub(crate) fn zeros<F>(f: &F, found: &mut impl FnMut(f64, usize, bool))
where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let step = TAU / SAMPLES as f64;
    let at = |k: usize| -PI + step * k as f64;
    let mut grid = [[Value {
        error: 0.0,
        margin: -1.0,
    }; BRANCHES]; SAMPLES];
    for (k, g) in grid.iter_mut().enumerate() {
        *g = f(at(k));
    }
    #[expect(
        clippy::needless_range_loop,
        reason = "each branch reads several neighbouring grid rows"
    )]
    for b in 0..BRANCHES {
        for k in 0..SAMPLES {
            let next = (k + 1) % SAMPLES;
            let (lo, hi) = (at(k), at(k) + step);
            let (u, v) = (grid[k][b], grid[next][b]);
            match (u.margin >= 0.0, v.margin >= 0.0) {
                (true, true) => {
                    if crosses(u.error, v.error) {
                        found(illinois(f, b, lo, hi, u.error, v.error), b, false);
                    } else {
                        let prev = grid[(k + SAMPLES - 1) % SAMPLES][b];
                        if prev.margin >= 0.0 && dips(prev.error, u.error, v.error) {
                            let e = [prev.error, u.error, v.error];
                            tangent(f, b, [lo - step, lo, hi], e, found);
                        }
                    }
                }
                (true, false) => boundary(f, b, lo, hi, u.error, found),
                (false, true) => boundary(f, b, hi, lo, v.error, found),
                (false, false) => {
                    let prev = grid[(k + SAMPLES - 1) % SAMPLES][b];
                    let m = [prev.margin, u.margin, v.margin];
                    if m[1] > -ISLAND && m[1] > m[0] && m[1] >= m[2] {
                        island(f, b, [lo - step, lo, hi], m, found);
                    }
                }
            }
        }
    }
}

fn crosses(a: f64, b: f64) -> bool {
    (a <= 0.0) != (b <= 0.0)
}

/// Whether `|e|` has a local minimum at the middle of three same-signed samples.
fn dips(a: f64, b: f64, c: f64) -> bool {
    !crosses(a, b) && !crosses(b, c) && b.abs() <= a.abs() && b.abs() < c.abs()
}

/// A root of branch `b` in `[lo, hi]`, whose ends have opposite signs (regula falsi with the
/// Illinois modification: superlinear, and never leaves the bracket).
fn illinois<F>(f: &F, b: usize, mut lo: f64, mut hi: f64, mut flo: f64, mut fhi: f64) -> f64
where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let mut side = 0i8;
    for _ in 0..REFINE_STEPS {
        if (hi - lo).abs() <= WIDTH {
            break;
        }
        let mut t = (lo * fhi - hi * flo) / (fhi - flo);
        if !t.is_finite() || (t - lo) * (t - hi) > 0.0 {
            t = 0.5 * (lo + hi);
        }
        let ft = f(t)[b].error;
        if ft.abs() <= 1e-16 {
            return t;
        }
        if crosses(ft, flo) {
            hi = t;
            fhi = ft;
            if side == -1 {
                flo *= 0.5;
            }
            side = -1;
        } else {
            lo = t;
            flo = ft;
            if side == 1 {
                fhi *= 0.5;
            }
            side = 1;
        }
    }
    if flo.abs() < fhi.abs() { lo } else { hi }
}

/// Between a sample `inside` a branch's domain and one outside: locate the boundary, and
/// bracket every root between `inside` and it.
fn boundary<F>(
    f: &F,
    b: usize,
    inside: f64,
    outside: f64,
    e: f64,
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Fn(f64) -> [Value; BRANCHES],
{
    // The margin crosses zero linearly at the boundary: regula falsi (Illinois) on it.
    let (mut a, mut z) = (inside, outside);
    let mut edge = Value {
        error: e,
        margin: f(a)[b].margin,
    };
    let mut outer = f(z)[b].margin;
    let mut side = 0i8;
    for _ in 0..BOUNDARY_STEPS {
        if (z - a).abs() <= WIDTH {
            break;
        }
        let mut m = (a * outer - z * edge.margin) / (outer - edge.margin);
        if !m.is_finite() || (m - a) * (m - z) >= 0.0 {
            m = 0.5 * (a + z);
        }
        let v = f(m)[b];
        if v.margin >= 0.0 {
            a = m;
            edge = v;
            if side == 1 {
                outer *= 0.5;
            }
            side = 1;
        } else {
            z = m;
            outer = v.margin;
            if side == -1 {
                edge.margin *= 0.5;
            }
            side = -1;
        }
    }
    // Near the boundary a branch varies like the square root of the distance to it, and can
    // cross zero twice between the boundary and the inside sample: sample evenly in that
    // root (densely near the boundary) and bracket every sign change.
    let mut previous = (a, edge.error);
    let mut crossed = false;
    for k in 1..=BOUNDARY_SAMPLES {
        let s = k as f64 / BOUNDARY_SAMPLES as f64;
        let t = a + (inside - a) * s * s;
        let value = if k == BOUNDARY_SAMPLES {
            Value {
                error: e,
                margin: 0.0,
            }
        } else {
            f(t)[b]
        };
        if value.margin < 0.0 {
            continue;
        }
        if crosses(previous.1, value.error) {
            found(
                illinois(f, b, previous.0, t, previous.1, value.error),
                b,
                false,
            );
            crossed = true;
        }
        previous = (t, value.error);
    }
    if !crossed && edge.error.abs() <= TANGENT {
        found(a, b, true);
    }
}

/// A point probed by [`descend`]: its search angle, value and key.
#[derive(Clone, Copy)]
struct Probe {
    t: f64,
    value: Value,
    key: f64,
}

/// Looks for the lowest `key` over the bracket `points` (its middle point below both ends),
/// by the parabola's vertex first and then by golden-section steps on the side the lowest
/// point lies, until `stop` holds at a probe (returned with `true`) or the bracket is
/// narrower than [`DIP_WIDTH`] (the lowest point returned with `false`). A key of `None`
/// ends the search with nothing.
fn descend<F>(
    f: &F,
    b: usize,
    points: [Probe; 3],
    key: impl Fn(&Value) -> Option<f64>,
    stop: impl Fn(&Value) -> bool,
) -> Option<(Probe, bool)>
where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let [mut a, mut m, mut z] = points;
    let curvature = a.key - 2.0 * m.key + z.key;
    let mut probe = if curvature > 0.0 {
        m.t + 0.5 * (m.t - a.t) * (a.key - z.key) / curvature
    } else {
        f64::NAN
    };
    for _ in 0..DIP_STEPS {
        if !(probe > a.t && probe < z.t && probe != m.t) {
            // Golden section of the larger part.
            probe = if m.t - a.t > z.t - m.t {
                m.t - GOLDEN * (m.t - a.t)
            } else {
                m.t + GOLDEN * (z.t - m.t)
            };
        }
        let value = f(probe)[b];
        let point = Probe {
            t: probe,
            value,
            key: key(&value)?,
        };
        if stop(&value) {
            return Some((point, true));
        }
        if point.key < m.key {
            // A new lowest point: the bracket closes on it.
            if probe < m.t {
                z = m;
            } else {
                a = m;
            }
            m = point;
        } else if probe < m.t {
            a = point;
        } else {
            z = point;
        }
        if z.t - a.t <= DIP_WIDTH {
            break;
        }
        probe = f64::NAN;
    }
    Some((m, false))
}

/// Near a same-signed dip of `|e|` at the middle of `t0 < t1 < t2`: look for the dip's
/// bottom ([`descend`]). A sign change there brackets two roots; a bottom this close to zero
/// is a double root.
fn tangent<F>(f: &F, b: usize, t: [f64; 3], e: [f64; 3], found: &mut impl FnMut(f64, usize, bool))
where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let side = if e[1] < 0.0 { -1.0 } else { 1.0 };
    let points = core::array::from_fn(|i| Probe {
        t: t[i],
        value: Value {
            error: e[i],
            margin: 0.0,
        },
        key: side * e[i],
    });
    let inside = |v: &Value| (v.margin >= 0.0).then_some(side * v.error);
    let Some((bottom, crossed)) = descend(f, b, points, inside, |v| crosses(v.error, e[1])) else {
        return;
    };
    if crossed {
        found(
            illinois(f, b, t[0], bottom.t, e[0], bottom.value.error),
            b,
            false,
        );
        found(
            illinois(f, b, bottom.t, t[2], bottom.value.error, e[2]),
            b,
            false,
        );
    } else if bottom.value.error.abs() <= TANGENT {
        found(bottom.t, b, true);
    }
}

/// Outside a branch's domain at three grid points `t0 < t1 < t2`, its margin highest (and
/// close to zero) in the middle: the domain may be an island narrower than a grid step. Look
/// for a point inside it ([`descend`] on the negated margin), and bracket the roots between
/// it and the island's two boundaries.
fn island<F>(
    f: &F,
    b: usize,
    t: [f64; 3],
    margins: [f64; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let points = core::array::from_fn(|i| Probe {
        t: t[i],
        value: Value {
            error: 0.0,
            margin: margins[i],
        },
        key: -margins[i],
    });
    match descend(f, b, points, |v| Some(-v.margin), |v| v.margin >= 0.0) {
        Some((inside, true)) => {
            boundary(f, b, inside.t, t[0], inside.value.error, found);
            boundary(f, b, inside.t, t[2], inside.value.error, found);
        }
        // An island that shrinks to a point (the elbow exactly at full stretch): a root there
        // is a double one, and refinement on the exact model decides.
        Some((peak, false)) if peak.value.margin > -TOUCH && peak.value.error.abs() <= TANGENT => {
            found(peak.t, b, true);
        }
        _ => {}
    }
}
