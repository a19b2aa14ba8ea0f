//! Finding every zero of a few branch functions of one periodic variable. A coarse grid
//! (evaluated [`LANES`] angles at a time) sorts each step of each branch ([`classify`]):
//! steps too far from zero for the branch's bend to reach it hold no root and are skipped,
//! steps where a branch crosses zero too steeply to turn back hold one root and go straight
//! to refinement, and the rest are sampled again at a finer grid (finer still next to the end
//! of a branch's domain, where domains close and open again and roots pair up within a
//! step). There sign changes are bracketed (also against the boundary where a branch stops
//! existing), near-tangent minima probed (also between the last sample and a branch's end),
//! and each bracket refined by the Illinois method, following one branch at a time.

use super::branches::Value;
use super::lane::LANES;
use core::cell::Cell;
use core::f64::consts::{PI, TAU};

/// Coarse grid points over one turn of the search joint.
const SAMPLES: usize = 32;

/// Finer grid steps per coarse step, where a branch may have roots that [`classify`] cannot
/// rule out (the finer grid has 256 points per turn).
const SPLIT: usize = 8;

/// How many times more bent than its samples show it a branch is assumed to be between them,
/// when [`classify`] rules out roots in a coarse step.
const BEND: f64 = 4.0;

/// Coarse samples closer to the end of a branch's domain than this margin are not trusted to
/// show how the branch bends (it bends ever faster towards the end): [`classify`] leaves
/// their steps to the finer grid.
const SETTLED: f64 = 1e-2;

/// A finer grid step next to a sample where some branch's margin is within this of zero is
/// scanned again at [`REFINE`] times the resolution.
const NEAR_END: f64 = 3e-3;

/// Steps per finer grid step near a branch's end.
const REFINE: usize = 5;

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

/// A point inside a branch's domain with a margin this small is its boundary (the branch's
/// error there is within about the margin's square root of its value at the boundary).
const EDGE_MARGIN: f64 = 1e-18;

/// Bisection steps locating the boundary of a branch's domain.
const BOUNDARY_STEPS: usize = 40;

/// The Illinois method's iteration cap.
const REFINE_STEPS: usize = 80;

/// The branch functions of one search angle whose zeros the scan finds.
pub(crate) trait Branches {
    /// Every branch's value at [`LANES`] search angles `t` at once.
    fn all(&self, t: &[f64; LANES]) -> [[Value; BRANCHES]; LANES];
    /// Branch `b`'s value at `t` alone (refinement follows one branch, at a third of the cost).
    fn one(&self, t: f64, b: usize) -> Value;
    /// Branch `b`'s value at [`LANES`] search angles `t` at once.
    fn one_at(&self, t: &[f64; LANES], b: usize) -> [Value; LANES];
}

/// The branch functions being scanned, and the domain boundaries located so far.
struct Scan<'a, F> {
    branches: &'a F,
    /// Per pair of branches (the two signs of one subproblem 2, which share their domain):
    /// the last boundary located, as `(inside, outside, boundary)` angles, for the partner
    /// to reuse.
    edges: Cell<[Option<(f64, f64, f64)>; BRANCHES / 2]>,
}

/// A search angle with every branch's value there.
type Sample = (f64, [Value; BRANCHES]);

/// Calls `found(t, branch, singular)` for every zero `t` of every branch of `f`.
pub(crate) fn zeros<F>(branches: &F, found: &mut impl FnMut(f64, usize, bool))
where
    F: Branches,
{
    let f = &Scan {
        branches,
        edges: Cell::new([None; BRANCHES / 2]),
    };
    let step = TAU / SAMPLES as f64;
    let at = |k: usize| -PI + step * k as f64;
    let mut grid = [(0.0, [OUTSIDE; BRANCHES]); SAMPLES];
    for (k, g) in grid.iter_mut().enumerate() {
        g.0 = at(k);
    }
    evaluate(f, &mut grid);
    let grid: [[Value; BRANCHES]; SAMPLES] = core::array::from_fn(|k| grid[k].1);
    // Coarse samples `k - 1 ..= k + 2` around step `k`, with angles increasing through it.
    let around = |k: usize| -> [Sample; 4] {
        core::array::from_fn(|i| {
            let j = k + SAMPLES + i - 1;
            (at(k) + step * (i as f64 - 1.0), grid[j % SAMPLES])
        })
    };
    // The last finer point of the step before, where it was scanned finely.
    let mut last_fine: Option<Sample> = None;
    for k in 0..SAMPLES {
        let coarse = around(k);
        let steps: [Step; BRANCHES] = core::array::from_fn(|b| classify(&coarse.map(|c| c.1[b])));
        for (b, step) in steps.iter().enumerate() {
            if *step == Step::Crossing {
                let (u, v) = (coarse[1], coarse[2]);
                let (eu, ev) = (u.1[b].error, v.1[b].error);
                found(illinois(f, b, u.0, v.0, eu, ev), b, false);
            }
        }
        let scan = steps.map(|s| s == Step::Fine);
        if !scan.contains(&true) {
            last_fine = None;
            continue;
        }
        // `before`, the step's start, its finer points, its end.
        let mut points = [coarse[0]; SPLIT + 2];
        if let Some(before) = last_fine {
            points[0] = before;
        }
        points[1] = coarse[1];
        points[SPLIT + 1] = coarse[2];
        let fine = step / SPLIT as f64;
        for (i, point) in (1..).zip(&mut points[2..=SPLIT]) {
            point.0 = coarse[1].0 + fine * i as f64;
        }
        evaluate(f, &mut points[2..=SPLIT]);
        for window in points.windows(3) {
            fine_step(f, scan, [window[0], window[1], window[2]], found);
        }
        last_fine = Some(points[SPLIT]);
    }
}

/// A placeholder value (outside every branch's domain) before a sample is evaluated.
const OUTSIDE: Value = Value {
    error: 0.0,
    margin: -1.0,
};

/// Every branch's value at each sample's angle, [`LANES`] samples at a time.
fn evaluate<F>(f: &Scan<'_, F>, samples: &mut [Sample])
where
    F: Branches,
{
    for chunk in samples.chunks_mut(LANES) {
        let last = chunk[chunk.len() - 1].0;
        let angles = core::array::from_fn(|i| chunk.get(i).map_or(last, |s| s.0));
        for (sample, values) in chunk.iter_mut().zip(f.branches.all(&angles)) {
            sample.1 = values;
        }
    }
}

/// What a coarse step holds for one branch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    /// No root.
    Quiet,
    /// Exactly one root, where the branch crosses zero.
    Crossing,
    /// Maybe roots: scanned at the finer grid.
    Fine,
}

/// What the coarse step between the middle two of four consecutive coarse samples of a
/// branch holds. The branch is taken to bend at most [`BEND`] times as much as the samples
/// show (twice that towards a neighbour outside its domain, whose bend is unknown). Inside
/// its domain (by at least [`SETTLED`]) at both ends, the step is quiet if both ends are the
/// same sign and farther from zero than the bent branch could reach between them, and a
/// single crossing if the ends differ in sign and the branch is too steep for the bend to
/// turn it back. Outside its domain at both ends, it is quiet if the margin stays far enough
/// below zero (by the same bound on the margin) to hold no island of the domain.
fn classify(values: &[Value; 4]) -> Step {
    // The largest second difference over the samples that qualify, and how far that bend can
    // take the branch from the straight line between the step's ends (an eighth of it) or
    // turn its slope (a half); `None` when neither end's second difference qualifies.
    let bend = |x: [f64; 4], qualifies: [bool; 4]| {
        let before = (qualifies[0] && qualifies[1] && qualifies[2])
            .then(|| (x[0] - 2.0 * x[1] + x[2]).abs());
        let after = (qualifies[1] && qualifies[2] && qualifies[3])
            .then(|| (x[1] - 2.0 * x[2] + x[3]).abs());
        match (before, after) {
            (None, None) => None,
            (a, b) => Some(BEND * a.unwrap_or(0.0).max(b.unwrap_or(0.0))),
        }
    };
    let inside = values.map(|v| v.margin >= SETTLED);
    let margins = values.map(|v| v.margin);
    if inside[1] && inside[2] {
        let e = values.map(|v| v.error);
        let Some(bend) = bend(e, inside) else {
            return Step::Fine;
        };
        // With a neighbour outside the domain only one side's bend is known: the branch may
        // bend more towards the missing side, so the bound is doubled there.
        let bend = if inside[0] && inside[3] {
            bend
        } else {
            2.0 * bend
        };
        if !crosses(e[1], e[2]) {
            if e[1].abs().min(e[2].abs()) > bend / 8.0 {
                return Step::Quiet;
            }
        } else if (e[2] - e[1]).abs() > bend / 2.0 {
            return Step::Crossing;
        }
    } else if margins[1] < 0.0
        && margins[2] < 0.0
        && bend(margins, [true; 4]).is_some_and(|bend| -margins[1].max(margins[2]) > bend / 8.0)
    {
        return Step::Quiet;
    }
    Step::Fine
}

/// One finer step `[start, end]` of the branches `scan` says may have a root there (`before`
/// the point before it): near a branch's end its domain can close and open again, and its
/// roots pair up, within the step, so there the step is scanned at [`REFINE`] times the
/// resolution.
fn fine_step<F>(
    f: &Scan<'_, F>,
    scan: [bool; BRANCHES],
    [before, start, end]: [Sample; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Branches,
{
    let mut points = None;
    for b in (0..BRANCHES).filter(|&b| scan[b]) {
        let probe = |(t, values): Sample| Probe::at(t, values[b]);
        if !(near_end(&start.1[b]) || near_end(&end.1[b])) {
            interval(f, b, [before, start, end].map(probe), found);
            continue;
        }
        let points = points.get_or_insert_with(|| {
            let finer = (end.0 - start.0) / REFINE as f64;
            let mut points = [before; REFINE + 2];
            points[1] = start;
            points[REFINE + 1] = end;
            for (i, point) in (1..).zip(&mut points[2..=REFINE]) {
                point.0 = start.0 + finer * i as f64;
            }
            evaluate(f, &mut points[2..=REFINE]);
            points
        });
        for window in points.windows(3) {
            interval(f, b, [window[0], window[1], window[2]].map(probe), found);
        }
    }
}

/// Whether a branch is this close to the end of its domain (or just beyond it).
fn near_end(value: &Value) -> bool {
    value.margin.abs() < NEAR_END
}

/// Every root of branch `b` between `u` and `v` (neighbouring samples, `prev` the one before
/// `u`): a sign change, a dip that hides two, a domain boundary, or an island of the domain.
fn interval<F>(
    f: &Scan<'_, F>,
    b: usize,
    [prev, u, v]: [Probe; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Branches,
{
    match (u.inside(), v.inside()) {
        (true, true) => {
            if crosses(u.value.error, v.value.error) {
                let root = illinois(f, b, u.t, v.t, u.value.error, v.value.error);
                found(root, b, false);
            } else {
                dip(f, b, [prev, u, v], found);
            }
        }
        (true, false) => {
            let edge = boundary(f, b, u, v.t, found);
            dip(f, b, [prev, u, edge], found);
        }
        (false, true) => {
            boundary(f, b, v, u.t, found);
        }
        (false, false) => {
            let m = [prev.value.margin, u.value.margin, v.value.margin];
            if m[1] > -ISLAND && m[1] > m[0] && m[1] >= m[2] {
                island(f, b, [prev.t, u.t, v.t], m, found);
            }
        }
    }
}

/// Near grid point `u` (inside the branch's domain) with its neighbours `prev` and `next`: a
/// same-signed dip of `|error|` at `u` may hide two roots between the neighbours. A neighbour
/// outside the domain is replaced by the domain's boundary between it and `u` (where a
/// branch ends, it often turns back towards zero within one grid step).
fn dip<F>(
    f: &Scan<'_, F>,
    b: usize,
    [prev, u, next]: [Probe; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Branches,
{
    let prev = if prev.inside() {
        prev
    } else {
        edge(f, b, u, prev.t)
    };
    if dips(prev.value.error, u.value.error, next.value.error) {
        let e = [prev.value.error, u.value.error, next.value.error];
        tangent(f, b, [prev.t, u.t, next.t], e, found);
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
fn illinois<F>(
    f: &Scan<'_, F>,
    b: usize,
    mut lo: f64,
    mut hi: f64,
    mut flo: f64,
    mut fhi: f64,
) -> f64
where
    F: Branches,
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
        let ft = f.branches.one(t, b).error;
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

/// The boundary of a branch's domain between a sample `inside` it and the search angle
/// `outside` (outside it): the last point inside, to [`WIDTH`].
fn edge<F>(f: &Scan<'_, F>, b: usize, inside: Probe, outside: f64) -> Probe
where
    F: Branches,
{
    // The branch's partner shares its domain: a boundary it located is this branch's too.
    let pair = b / 2;
    if let Some((from, towards, at)) = f.edges.get()[pair]
        && from == inside.t
        && towards == outside
    {
        return Probe::at(at, f.branches.one(at, b));
    }
    // The margin crosses zero linearly at the boundary: regula falsi (Illinois) on it, with
    // the Illinois weights apart from the values (the inside value's margin stays true).
    let (mut a, mut z) = (inside.t, outside);
    let mut edge = inside.value;
    let (mut inner, mut outer) = (edge.margin, f.branches.one(z, b).margin);
    let mut side = 0i8;
    for _ in 0..BOUNDARY_STEPS {
        if (z - a).abs() <= WIDTH {
            break;
        }
        let mut m = (a * outer - z * inner) / (outer - inner);
        if !m.is_finite() || (m - a) * (m - z) >= 0.0 {
            m = 0.5 * (a + z);
        }
        let v = f.branches.one(m, b);
        if v.margin >= 0.0 {
            a = m;
            edge = v;
            inner = v.margin;
            if v.margin <= EDGE_MARGIN {
                break;
            }
            if side == 1 {
                outer *= 0.5;
            }
            side = 1;
        } else {
            z = m;
            outer = v.margin;
            if side == -1 {
                inner *= 0.5;
            }
            side = -1;
        }
    }
    let mut edges = f.edges.get();
    edges[pair] = Some((inside.t, outside, a));
    f.edges.set(edges);
    Probe::at(a, edge)
}

/// Between a sample `inside` a branch's domain and the search angle `outside` (outside it):
/// locate the boundary ([`edge`]), bracket every root between `inside` and it, and return the
/// boundary point.
fn boundary<F>(
    f: &Scan<'_, F>,
    b: usize,
    inside: Probe,
    outside: f64,
    found: &mut impl FnMut(f64, usize, bool),
) -> Probe
where
    F: Branches,
{
    let end = edge(f, b, inside, outside);
    // Near the boundary a branch varies like the square root of the distance to it, and can
    // cross zero twice between the boundary and the inside sample: sample evenly in that
    // root (densely near the boundary) and bracket every sign change.
    let mut samples = [(0.0, inside.value); BOUNDARY_SAMPLES];
    for (k, sample) in (1..).zip(&mut samples) {
        let s = k as f64 / BOUNDARY_SAMPLES as f64;
        sample.0 = end.t + (inside.t - end.t) * s * s;
    }
    // The last is the inside sample, already known.
    for chunk in samples[..BOUNDARY_SAMPLES - 1].chunks_mut(LANES) {
        let last = chunk[chunk.len() - 1].0;
        let angles = core::array::from_fn(|i| chunk.get(i).map_or(last, |s| s.0));
        for (sample, value) in chunk.iter_mut().zip(f.branches.one_at(&angles, b)) {
            sample.1 = value;
        }
    }
    let mut previous = (end.t, end.value.error);
    let mut crossed = false;
    for (t, value) in samples {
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
    // The located boundary is only within `WIDTH` of the true one, where the branch still
    // moves like the root of the distance: its value at the boundary itself, extrapolated
    // linearly in the root of the margin from the first sample inside, tells whether a root
    // lies between the two (the elbow at or within 1e-7 rad of full stretch puts one there).
    let at_boundary = samples
        .iter()
        .find(|(_, value)| value.margin > end.value.margin)
        .map_or(end.value.error, |(_, value)| {
            let (s0, s1) = (
                crate::math::sqrt(end.value.margin.max(0.0)),
                crate::math::sqrt(value.margin),
            );
            end.value.error - (value.error - end.value.error) * s0 / (s1 - s0)
        });
    if crosses(at_boundary, end.value.error)
        || (!crossed && end.value.error.abs().min(at_boundary.abs()) <= TANGENT)
    {
        found(end.t, b, true);
    }
    end
}

/// A branch's value at one search angle (a grid point, a boundary, or a point probed by
/// [`descend`], which orders probes by `key`).
#[derive(Clone, Copy)]
struct Probe {
    t: f64,
    value: Value,
    key: f64,
}

impl Probe {
    fn at(t: f64, value: Value) -> Probe {
        Probe { t, value, key: 0.0 }
    }

    fn inside(&self) -> bool {
        self.value.margin >= 0.0
    }
}

/// Looks for the lowest `key` over the bracket `points` (its middle point below both ends),
/// by the parabola's vertex first and then by golden-section steps on the side the lowest
/// point lies, until `stop` holds at a probe (returned with `true`) or the bracket is
/// narrower than [`DIP_WIDTH`] (the lowest point returned with `false`). A key of `None`
/// ends the search with nothing.
fn descend<F>(
    f: &Scan<'_, F>,
    b: usize,
    points: [Probe; 3],
    key: impl Fn(&Value) -> Option<f64>,
    stop: impl Fn(&Value) -> bool,
) -> Option<(Probe, bool)>
where
    F: Branches,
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
        let value = f.branches.one(probe, b);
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
fn tangent<F>(
    f: &Scan<'_, F>,
    b: usize,
    t: [f64; 3],
    e: [f64; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Branches,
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
    f: &Scan<'_, F>,
    b: usize,
    t: [f64; 3],
    margins: [f64; 3],
    found: &mut impl FnMut(f64, usize, bool),
) where
    F: Branches,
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
            boundary(f, b, inside, t[0], found);
            boundary(f, b, inside, t[2], found);
        }
        // An island that shrinks to a point (the elbow exactly at full stretch): a root there
        // is a double one, and refinement on the exact model decides.
        Some((peak, false)) if peak.value.margin > -TOUCH && peak.value.error.abs() <= TANGENT => {
            found(peak.t, b, true);
        }
        _ => {}
    }
}
