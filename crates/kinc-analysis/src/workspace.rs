//! Workspaces by sampling (seed chapter, Section 4.4.1, Figure 4.8): the reachable workspace
//! (every tip position the chain reaches within its joint limits) and, for planar chains, the
//! dexterous workspace (the positions reached in every orientation).
//!
//! Configurations are drawn uniformly within the joint limits (`±π` for continuous joints) by a
//! small seeded generator, so a seed always gives the same workspace, on every platform and
//! with every version of kinc's dependencies. Regions are kept as occupancy [`Grid`]s in a
//! [`Plane`] of the chain's base frame: a spatial arm's workspace is drawn as its projection.
//!
//! # Example
//!
//! ```
//! use kinc_analysis::workspace::{self, Options, Plane};
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let ws = workspace::reachable(&chain, &Options { samples: 5000, ..Options::default() }).unwrap();
//! assert_eq!(ws.points.len(), 5000);
//! assert!(ws.points.iter().all(|p| p.xy().norm() <= 2.0 + 1e-12)); // the disk of radius l1 + l2
//! let grid = ws.grid(Plane::Xy, 40);
//! assert!(grid.contains(1.0, 1.0) && !grid.contains(1.9, 1.9));
//! ```

use crate::conditioning;
use kinc::chain::Chain;
use kinc::eval;
use kinc::sample::{SplitMix64, random_configuration};
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// `count` configurations spread over the joint ranges, deterministic, for drawing a chain in
/// a few typical postures: the first at the middle of every range, the others at varied
/// fractions of each range.
///
/// ```
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
/// let poses = kinc_analysis::workspace::spread_configurations(&model.main_chain().unwrap(), 3);
/// assert_eq!(poses[0], vec![0.0, 0.0]); // the middle of ±π
/// assert_eq!(poses.len(), 3);
/// ```
pub fn spread_configurations(chain: &Chain, count: usize) -> Vec<Vec<f64>> {
    const FRACTIONS: [[f64; 3]; 6] = [
        [0.5, 0.5, 0.5],
        [0.62, 0.72, 0.36],
        [0.32, 0.2, 0.7],
        [0.8, 0.6, 0.25],
        [0.15, 0.85, 0.6],
        [0.45, 0.35, 0.9],
    ];
    (0..count)
        .map(|k| {
            chain
                .variables
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let (lo, hi) = v.sample_range();
                    let f = FRACTIONS[k % FRACTIONS.len()][i % 3];
                    let q = lo + (hi - lo) * f;
                    if q.abs() < 1e-12 { 0.0 } else { q }
                })
                .collect()
        })
        .collect()
}

/// How to sample a workspace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Number of configurations sampled.
    pub samples: usize,
    /// Seed of the generator.
    pub seed: u64,
}

impl Default for Options {
    /// 20 000 samples, seed 1.
    fn default() -> Self {
        Options {
            samples: 20_000,
            seed: 1,
        }
    }
}

/// A plane of the chain's base frame onto which a workspace is projected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Plane {
    /// Top view: `x` to the right, `y` up.
    Xy,
    /// Side view: `x` to the right, `z` up.
    Xz,
    /// Front view: `y` to the right, `z` up.
    Yz,
}

impl Plane {
    /// All planes.
    pub const ALL: [Plane; 3] = [Plane::Xy, Plane::Xz, Plane::Yz];

    /// The base-frame axes (0 = x, 1 = y, 2 = z) drawn horizontally and vertically.
    ///
    /// ```
    /// assert_eq!(kinc_analysis::workspace::Plane::Xz.axes(), [0, 2]);
    /// ```
    pub fn axes(self) -> [usize; 2] {
        match self {
            Plane::Xy => [0, 1],
            Plane::Xz => [0, 2],
            Plane::Yz => [1, 2],
        }
    }

    /// `xy`, `xz` or `yz`.
    pub fn as_str(self) -> &'static str {
        match self {
            Plane::Xy => "xy",
            Plane::Xz => "xz",
            Plane::Yz => "yz",
        }
    }

    /// The plane a chain is drawn in when none is named: `xy` for planar chains (see
    /// [`conditioning::is_planar`]), the side view `xz` otherwise.
    pub fn default_for(chain: &Chain) -> Plane {
        if conditioning::is_planar(chain) {
            Plane::Xy
        } else {
            Plane::Xz
        }
    }

    /// The point's coordinates in the plane.
    ///
    /// ```
    /// let p = nalgebra::Vector3::new(1.0, 2.0, 3.0);
    /// assert_eq!(kinc_analysis::workspace::Plane::Yz.project(&p), [2.0, 3.0]);
    /// ```
    pub fn project(self, p: &Vector3<f64>) -> [f64; 2] {
        let [a, b] = self.axes();
        [p[a], p[b]]
    }
}

impl std::str::FromStr for Plane {
    type Err = WorkspaceError;
    /// Parses `xy`, `xz` or `yz`.
    fn from_str(s: &str) -> Result<Plane, WorkspaceError> {
        Plane::ALL
            .into_iter()
            .find(|p| p.as_str() == s)
            .ok_or_else(|| WorkspaceError::UnknownPlane {
                name: s.to_string(),
            })
    }
}

/// A sampled reachable workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    /// The chain, as `base:tip`.
    pub chain: String,
    /// Tip positions in the chain's base frame, one per sample.
    pub points: Vec<Vector3<f64>>,
    /// Smallest coordinates reached.
    pub min: Vector3<f64>,
    /// Largest coordinates reached.
    pub max: Vector3<f64>,
}

impl Workspace {
    /// The occupancy grid of the points projected onto `plane`, with `resolution` cells along
    /// the longer side of the bounding box.
    pub fn grid(&self, plane: Plane, resolution: usize) -> Grid {
        let [a, b] = plane.axes();
        Grid::covering(
            plane,
            [self.min[a], self.min[b]],
            [self.max[a], self.max[b]],
            resolution,
            self.points.iter().map(|p| plane.project(p)),
        )
    }

    /// The largest distance of a sampled tip position from the base origin (the reach).
    pub fn reach(&self) -> f64 {
        self.points.iter().map(|p| p.norm()).fold(0.0, f64::max)
    }
}

/// Samples the reachable workspace of a chain: the tip positions at `options.samples` random
/// configurations within the joint limits.
pub fn reachable(chain: &Chain, options: &Options) -> Result<Workspace, WorkspaceError> {
    reachable_with_progress(chain, options, &mut |_| {})
}

/// How often the sampling functions report progress, in samples.
const PROGRESS_EVERY: usize = 1024;

/// [`reachable`], calling `progress` with the number of samples taken so far every 1024
/// samples and once at the end (for a progress bar).
///
/// ```
/// use kinc_analysis::workspace::{Options, reachable_with_progress};
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// let chain = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap().main_chain().unwrap();
/// let mut reported = Vec::new();
/// let options = Options { samples: 3000, seed: 1 };
/// reachable_with_progress(&chain, &options, &mut |done| reported.push(done)).unwrap();
/// assert_eq!(reported, [1024, 2048, 3000]);
/// ```
pub fn reachable_with_progress(
    chain: &Chain,
    options: &Options,
    progress: &mut dyn FnMut(usize),
) -> Result<Workspace, WorkspaceError> {
    check(chain, options)?;
    let mut rng = SplitMix64::new(options.seed);
    let points: Vec<Vector3<f64>> = sample(options.samples, progress, || {
        eval::fk(chain, &random_configuration(chain, &mut rng)).translation
    });
    let (min, max) = bounds(&points);
    Ok(Workspace {
        chain: chain.label(),
        points,
        min,
        max,
    })
}

/// `chain` with the ranges of some joints replaced, to compare a robot's workspace under other
/// joint ranges: the seed's Figure 4.8 draws the planar 2R arm with free joints and, darker,
/// with the human shoulder and elbow ranges `−π/4 ≤ θ1 ≤ 5π/4`, `0 ≤ θ2 ≤ π`.
///
/// ```
/// use std::f64::consts::{FRAC_PI_4, PI};
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// let chain = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap().main_chain().unwrap();
/// let human = kinc_analysis::workspace::with_ranges(&chain, &[("shoulder", -FRAC_PI_4, 5.0 * FRAC_PI_4), ("elbow", 0.0, PI)]).unwrap();
/// assert_eq!(human.variables[1].lower, Some(0.0));
/// assert!(kinc_analysis::workspace::with_ranges(&chain, &[("knee", 0.0, 1.0)]).is_err());
/// ```
pub fn with_ranges(chain: &Chain, ranges: &[(&str, f64, f64)]) -> Result<Chain, WorkspaceError> {
    let mut limited = chain.clone();
    for &(joint, lower, upper) in ranges {
        let Some(variable) = limited.variables.iter_mut().find(|v| v.name == joint) else {
            let joints: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
            return Err(WorkspaceError::UnknownJoint {
                joint: joint.to_string(),
                chain: chain.label(),
                joints: joints.join(", "),
            });
        };
        if !(lower.is_finite() && upper.is_finite() && lower <= upper) {
            return Err(WorkspaceError::BadRange {
                joint: joint.to_string(),
                lower,
                upper,
            });
        }
        variable.lower = Some(lower);
        variable.upper = Some(upper);
    }
    Ok(limited)
}

/// `count` values of `draw`, reporting the number drawn to `progress` every
/// [`PROGRESS_EVERY`] and at the end.
fn sample<T>(count: usize, progress: &mut dyn FnMut(usize), mut draw: impl FnMut() -> T) -> Vec<T> {
    let mut values = Vec::with_capacity(count);
    for done in 1..=count {
        values.push(draw());
        if done % PROGRESS_EVERY == 0 || done == count {
            progress(done);
        }
    }
    values
}

fn check(chain: &Chain, options: &Options) -> Result<(), WorkspaceError> {
    if chain.dof() == 0 {
        return Err(WorkspaceError::NoVariables {
            chain: chain.label(),
        });
    }
    if options.samples == 0 {
        return Err(WorkspaceError::NoSamples);
    }
    Ok(())
}

fn bounds(points: &[Vector3<f64>]) -> (Vector3<f64>, Vector3<f64>) {
    let mut min = Vector3::repeat(f64::INFINITY);
    let mut max = Vector3::repeat(f64::NEG_INFINITY);
    for p in points {
        min = min.inf(p);
        max = max.sup(p);
    }
    if points.is_empty() {
        (Vector3::zeros(), Vector3::zeros())
    } else {
        (min, max)
    }
}

/// A square-cell occupancy grid over a rectangle of a plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The plane.
    pub plane: Plane,
    /// Lower-left corner of cell `(0, 0)`.
    pub origin: [f64; 2],
    /// Side of a cell (m).
    pub cell: f64,
    /// Cells along the horizontal axis.
    pub columns: usize,
    /// Cells along the vertical axis.
    pub rows: usize,
    /// Occupancy, row-major from the bottom row.
    pub occupied: Vec<bool>,
}

impl Grid {
    /// A grid covering the rectangle `[lo, hi]` with `resolution` cells along its longer side
    /// (one cell of margin on every side), marking the cells that hold a point. The cells are
    /// placed so that the plane's origin (the chain's base) is the centre of a cell.
    pub fn covering(
        plane: Plane,
        lo: [f64; 2],
        hi: [f64; 2],
        resolution: usize,
        points: impl Iterator<Item = [f64; 2]>,
    ) -> Grid {
        let resolution = resolution.clamp(1, 4000);
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
        let cell = span / resolution as f64;
        // Cells are centred on the base origin's lattice, with a cell of margin.
        let start = |v: f64| ((v / cell - 0.5).floor() - 1.0 + 0.5) * cell;
        let origin = [start(lo[0]), start(lo[1])];
        let count = |k: usize| ((hi[k] - origin[k]) / cell).floor() as usize + 2;
        let (columns, rows) = (count(0), count(1));
        let mut grid = Grid {
            plane,
            origin,
            cell,
            columns,
            rows,
            occupied: vec![false; columns * rows],
        };
        for p in points {
            if let Some(i) = grid.index(p[0], p[1]) {
                grid.occupied[i] = true;
            }
        }
        grid
    }

    /// A grid with the same cells, marking the cells that hold one of `points` (points off
    /// the grid are left out): for drawing a second workspace over the first.
    pub fn with_points(&self, points: impl Iterator<Item = [f64; 2]>) -> Grid {
        let mut grid = Grid {
            occupied: vec![false; self.occupied.len()],
            ..self.clone()
        };
        for p in points {
            if let Some(i) = grid.index(p[0], p[1]) {
                grid.occupied[i] = true;
            }
        }
        grid
    }

    /// The cell index of a point, if it is on the grid.
    pub fn index(&self, x: f64, y: f64) -> Option<usize> {
        let c = ((x - self.origin[0]) / self.cell).floor();
        let r = ((y - self.origin[1]) / self.cell).floor();
        (c >= 0.0 && r >= 0.0 && (c as usize) < self.columns && (r as usize) < self.rows)
            .then(|| r as usize * self.columns + c as usize)
    }

    /// Whether the cell holding `(x, y)` is occupied.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        self.index(x, y).is_some_and(|i| self.occupied[i])
    }

    /// Number of occupied cells.
    pub fn count(&self) -> usize {
        self.occupied.iter().filter(|&&o| o).count()
    }

    /// Area of the occupied cells (m²).
    pub fn area(&self) -> f64 {
        self.count() as f64 * self.cell * self.cell
    }

    /// The lower-left corner of cell `(column, row)`.
    pub fn corner(&self, column: usize, row: usize) -> [f64; 2] {
        [
            self.origin[0] + column as f64 * self.cell,
            self.origin[1] + row as f64 * self.cell,
        ]
    }

    /// Fills the empty cells whose four edge neighbours are all occupied: pinholes left by
    /// random sampling, smaller than the grid resolves. Returns how many were filled.
    ///
    /// ```
    /// use kinc_analysis::workspace::{Grid, Plane};
    /// let ring = [[-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]];
    /// let mut grid = Grid::covering(Plane::Xy, [-1.0, -1.0], [1.0, 1.0], 2, ring.into_iter());
    /// assert!(!grid.contains(0.0, 0.0));
    /// assert_eq!(grid.fill_pinholes(), 1);
    /// assert!(grid.contains(0.0, 0.0));
    /// ```
    pub fn fill_pinholes(&mut self) -> usize {
        let (w, h) = (self.columns, self.rows);
        let holes: Vec<usize> = (1..h.saturating_sub(1))
            .flat_map(|r| (1..w.saturating_sub(1)).map(move |c| r * w + c))
            .filter(|&i| {
                !self.occupied[i]
                    && self.occupied[i - 1]
                    && self.occupied[i + 1]
                    && self.occupied[i - w]
                    && self.occupied[i + w]
            })
            .collect();
        for &i in &holes {
            self.occupied[i] = true;
        }
        holes.len()
    }

    /// Occupied cells merged into horizontal runs `(row, first column, last column)`: the
    /// compact form a picture draws.
    pub fn runs(&self) -> Vec<(usize, usize, usize)> {
        let mut runs = Vec::new();
        for r in 0..self.rows {
            let mut c = 0;
            while c < self.columns {
                if self.occupied[r * self.columns + c] {
                    let start = c;
                    while c + 1 < self.columns && self.occupied[r * self.columns + c + 1] {
                        c += 1;
                    }
                    runs.push((r, start, c));
                }
                c += 1;
            }
        }
        runs
    }
}

/// The reachable and dexterous workspaces of a planar chain, on one grid in the base `x`-`y`
/// plane.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarWorkspaces {
    /// Cells the tip reaches.
    pub reachable: Grid,
    /// Cells where the tip reaches every orientation (every one of `orientation_bins` equal
    /// sectors of the circle, at most 64).
    pub dexterous: Grid,
    /// Number of orientation sectors a dexterous cell must fill.
    pub orientation_bins: usize,
}

/// The reachable and dexterous workspaces of a planar chain (Section 4.4.1): the tip positions
/// at random configurations binned into `resolution` cells across, and, per cell, the tip
/// orientations binned into `orientation_bins` sectors; a cell is dexterous when every sector
/// is hit. The result is exact up to the cell size: the planar 2R arm with `l1 = l2`, whose
/// dexterous workspace is the single point at the shoulder, shows the cell that holds it.
///
/// ```
/// use kinc_analysis::workspace::{dexterous_planar, Options};
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_3r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_3r.yaml", &text).model.unwrap();
/// let ws = dexterous_planar(&model.main_chain().unwrap(), &Options { samples: 60_000, seed: 1 }, 20, 8).unwrap();
/// // l1 = l2 = l3 = 1: every orientation within l1 + l2 − l3 = 1 of the shoulder.
/// assert!(ws.dexterous.contains(0.3, 0.4) && !ws.dexterous.contains(1.6, 0.0));
/// ```
pub fn dexterous_planar(
    chain: &Chain,
    options: &Options,
    resolution: usize,
    orientation_bins: usize,
) -> Result<PlanarWorkspaces, WorkspaceError> {
    dexterous_planar_with_progress(chain, options, resolution, orientation_bins, &mut |_| {})
}

/// [`dexterous_planar`], calling `progress` with the number of samples taken so far as
/// [`reachable_with_progress`] does.
pub fn dexterous_planar_with_progress(
    chain: &Chain,
    options: &Options,
    resolution: usize,
    orientation_bins: usize,
    progress: &mut dyn FnMut(usize),
) -> Result<PlanarWorkspaces, WorkspaceError> {
    check(chain, options)?;
    if !conditioning::is_planar(chain) {
        return Err(WorkspaceError::NotPlanar {
            chain: chain.label(),
        });
    }
    let bins = orientation_bins.clamp(1, 64);
    let mut rng = SplitMix64::new(options.seed);
    let samples: Vec<([f64; 2], f64)> = sample(options.samples, progress, || {
        let pose = eval::fk(chain, &random_configuration(chain, &mut rng));
        let r = pose.rotation;
        (
            [pose.translation.x, pose.translation.y],
            r[(1, 0)].atan2(r[(0, 0)]),
        )
    });
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for (p, _) in &samples {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let reachable = Grid::covering(Plane::Xy, lo, hi, resolution, samples.iter().map(|s| s.0));
    let mut sectors = vec![0u64; reachable.occupied.len()];
    for (p, angle) in &samples {
        if let Some(i) = reachable.index(p[0], p[1]) {
            let sector = ((angle.rem_euclid(TAU) / TAU * bins as f64) as usize).min(bins - 1);
            sectors[i] |= 1u64 << sector;
        }
    }
    let mut dexterous = reachable.clone();
    for (o, s) in dexterous.occupied.iter_mut().zip(&sectors) {
        *o = s.count_ones() as usize == bins;
    }
    Ok(PlanarWorkspaces {
        reachable,
        dexterous,
        orientation_bins: bins,
    })
}

/// Why a workspace could not be sampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WorkspaceError {
    /// The chain does not move.
    #[error("chain {chain} has no moving joints")]
    NoVariables {
        /// The chain, as `base:tip`.
        chain: String,
    },
    /// Zero samples were asked for.
    #[error("at least one sample is needed")]
    NoSamples,
    /// The dexterous workspace was asked of a chain that is not planar.
    #[error(
        "chain {chain} is not planar (its joint axes are not all parallel to the base z axis); the dexterous workspace is computed for planar chains"
    )]
    NotPlanar {
        /// The chain, as `base:tip`.
        chain: String,
    },
    /// A joint range was given for a joint the chain does not have.
    #[error("chain {chain} has no joint `{joint}` (its joints: {joints})")]
    UnknownJoint {
        /// The name given.
        joint: String,
        /// The chain, as `base:tip`.
        chain: String,
        /// The chain's joint names, comma-separated.
        joints: String,
    },
    /// A joint range that is empty or not finite.
    #[error(
        "the range {lower}:{upper} of joint `{joint}` is not a finite interval with lower ≤ upper"
    )]
    BadRange {
        /// The joint.
        joint: String,
        /// The lower end given.
        lower: f64,
        /// The upper end given.
        upper: f64,
    },
    /// An unknown plane name.
    #[error("unknown plane `{name}` (expected xy, xz or yz)")]
    UnknownPlane {
        /// The name given.
        name: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::chain;

    #[test]
    fn generator_is_uniform_enough() {
        let mut rng = SplitMix64::new(42);
        let n = 100_000;
        let mean: f64 = (0..n).map(|_| rng.uniform(0.0, 1.0)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.01);
    }

    #[test]
    fn planar_2r_reaches_the_disk_and_is_dexterous_at_the_shoulder_only() {
        let chain = chain("planar_2r");
        let ws = dexterous_planar(
            &chain,
            &Options {
                samples: 40_000,
                seed: 5,
            },
            30,
            8,
        )
        .expect("planar");
        // The disk of radius 2: area 4π, up to the cells on the rim (perimeter × cell).
        let area = ws.reachable.area();
        let rim = 4.0 * std::f64::consts::PI * ws.reachable.cell;
        assert!((area - 4.0 * std::f64::consts::PI).abs() < rim, "{area}");
        assert!(ws.dexterous.contains(0.0, 0.0));
        assert!(ws.dexterous.count() <= 4, "{}", ws.dexterous.count());
    }

    #[test]
    fn limits_shape_the_workspace() {
        // planar_2p: 0 ≤ q1, q2 ≤ 1, the unit square.
        let ws = reachable(&chain("planar_2p"), &Options::default()).expect("ok");
        assert!(ws.min.x >= 0.0 && ws.max.x <= 1.0 && ws.min.y >= 0.0 && ws.max.y <= 1.0);
        assert!(ws.max.x > 0.99 && ws.max.y > 0.99);
        let ur5e = chain("ur5e");
        assert_eq!(Plane::default_for(&ur5e), Plane::Xz);
        assert!(dexterous_planar(&ur5e, &Options::default(), 10, 8).is_err());
    }
}
