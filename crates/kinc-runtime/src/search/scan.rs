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
                            tangent(
                                f,
                                b,
                                lo - step,
                                lo,
                                hi,
                                [prev.error, u.error, v.error],
                                found,
                            );
                        }
                    }
                }
                (true, false) => boundary(f, b, lo, hi, u.error, found),
                (false, true) => boundary(f, b, hi, lo, v.error, found),
                (false, false) => {}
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
/// bracket a root between `inside` and it.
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
    if crosses(e, edge.error) {
        found(illinois(f, b, inside, a, e, edge.error), b, false);
    } else if edge.error.abs() <= TANGENT {
        found(a, b, true);
    }
}

/// Near a same-signed dip of `|e|` at the middle of `t0 < t1 < t2`: probe the parabola's
/// vertex; a sign change there brackets two roots, a tiny value is a double root.
fn tangent<F>(
    f: &F,
    b: usize,
    t0: f64,
    t1: f64,
    t2: f64,
    e: [f64; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Fn(f64) -> [Value; BRANCHES],
{
    let h = t1 - t0;
    let curvature = e[0] - 2.0 * e[1] + e[2];
    if curvature == 0.0 || (curvature > 0.0) != (e[1] > 0.0) {
        return;
    }
    let vertex = (t1 + 0.5 * h * (e[0] - e[2]) / curvature).clamp(t0, t2);
    let v = f(vertex)[b];
    if v.margin < 0.0 {
        return;
    }
    if crosses(v.error, e[1]) {
        found(illinois(f, b, t0, vertex, e[0], v.error), b, false);
        found(illinois(f, b, vertex, t2, v.error, e[2]), b, false);
    } else if v.error.abs() <= TANGENT {
        found(vertex, b, true);
    }
}
