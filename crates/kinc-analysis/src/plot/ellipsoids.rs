//! The ellipsoid figure (like the seed's Figure 4.21): velocity and force ellipsoids, drawn
//! as their shadows on a plane.

use super::svg::{Document, PALETTE};
use super::view::{View, draw_robot, format_q, legend, link_points};
use super::workspace::fit_box;
use crate::conditioning::{Conditioning, ConditioningError, TaskSpace};
use crate::workspace::Plane;
use kinc::chain::Chain;
use nalgebra::{Matrix2, Vector3};

/// An ellipse in a plane: semi-axes and the angle of the first from the plane's horizontal
/// axis (radians, counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneEllipse {
    /// Larger semi-axis.
    pub major: f64,
    /// Smaller semi-axis.
    pub minor: f64,
    /// Direction of the major axis.
    pub angle: f64,
}

impl PlaneEllipse {
    /// Half the width and height of the ellipse's axis-aligned bounding box.
    ///
    /// ```
    /// let e = kinc_analysis::plot::PlaneEllipse { major: 2.0, minor: 1.0, angle: std::f64::consts::FRAC_PI_2 };
    /// let [hx, hy] = e.half_extents();
    /// assert!((hx - 1.0).abs() < 1e-12 && (hy - 2.0).abs() < 1e-12);
    /// ```
    pub fn half_extents(&self) -> [f64; 2] {
        let (sin, cos) = self.angle.sin_cos();
        let (a, b) = (self.major, self.minor);
        [
            (a * a * cos * cos + b * b * sin * sin).sqrt(),
            (a * a * sin * sin + b * b * cos * cos).sqrt(),
        ]
    }
}

/// The shadow of an ellipsoid on a plane: for the ellipsoid `{x : xᵀA⁻¹x ≤ 1}` with
/// `A = Σ lᵢ² eᵢeᵢᵀ` (axes `eᵢ` in the task's rows, half-lengths `lᵢ`, each capped at `cap`),
/// the ellipse `PAPᵀ` for the plane's rows `P`. TaskSpace rows that are not in the plane are
/// dropped.
///
/// ```
/// use kinc_analysis::{conditioning::{Conditioning, TaskSpace}, plot, workspace::Plane};
/// let j = nalgebra::DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 3.0, 0.0]);
/// let c = Conditioning::new(&j).unwrap();
/// let e = plot::shadow(&c.velocity_ellipsoid(), TaskSpace::Planar, Plane::Xy, f64::INFINITY);
/// assert!((e.major - 3.0).abs() < 1e-12 && (e.minor - 2.0).abs() < 1e-12);
/// assert!((e.angle.sin().abs() - 1.0).abs() < 1e-12); // along y
/// ```
pub fn shadow(
    axes: &[crate::conditioning::Axis],
    task: TaskSpace,
    plane: Plane,
    cap: f64,
) -> PlaneEllipse {
    let rows = task.rows();
    let [a, b] = plane.axes();
    let pick = |axis: usize| rows.iter().position(|&r| r == axis);
    let (ia, ib) = (pick(a), pick(b));
    let mut shape: Matrix2<f64> = Matrix2::zeros();
    for axis in axes {
        // Unbounded axes are kept large but finite, so the shape has no `∞ · 0`.
        let l = axis.length.min(cap).min(1e100);
        let e = [
            ia.map_or(0.0, |i| axis.direction[i]),
            ib.map_or(0.0, |i| axis.direction[i]),
        ];
        for r in 0..2 {
            for c in 0..2 {
                shape[(r, c)] += l * l * e[r] * e[c];
            }
        }
    }
    let eigen = nalgebra::linalg::SymmetricEigen::new(shape);
    let (i, j) = if eigen.eigenvalues[0] >= eigen.eigenvalues[1] {
        (0, 1)
    } else {
        (1, 0)
    };
    let v = eigen.eigenvectors.column(i);
    PlaneEllipse {
        major: eigen.eigenvalues[i].max(0.0).sqrt(),
        minor: eigen.eigenvalues[j].max(0.0).sqrt(),
        angle: v[1].atan2(v[0]),
    }
}

/// What [`ellipsoid_figure`] draws.
#[derive(Debug, Clone)]
pub struct EllipsoidPicture<'a> {
    /// The figure's title.
    pub title: String,
    /// The chain.
    pub chain: &'a Chain,
    /// The task (`planar` or `position`; the endpoint's linear velocity and force).
    pub task: TaskSpace,
    /// The plane drawn.
    pub plane: Plane,
    /// The configurations, one ellipse pair each.
    pub poses: &'a [Vec<f64>],
}

/// A figure of velocity (left panel, `JJᵀ`) and force (right panel, `(JJᵀ)⁻¹`) ellipsoids
/// at the chain's tip for each configuration, like the seed's Figure 4.21. Spatial ellipsoids
/// are drawn as their shadows on the plane ([`shadow`]). Each panel has its own scale, given
/// in the legend; each panel's view fits its robots and ellipses, force axes that are
/// unbounded at a singularity drawn at 1.5 times the robot's size.
///
/// Fails for the `pose` task (the pictures show endpoint velocity and force) and for bad
/// configurations.
pub fn ellipsoid_figure(picture: &EllipsoidPicture<'_>) -> Result<String, FigureError> {
    if picture.task == TaskSpace::Pose {
        return Err(FigureError::PoseTask);
    }
    let chain = picture.chain;
    let plane = picture.plane;
    let mut robots = Vec::new();
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for q in picture.poses {
        let c = Conditioning::at(chain, q, picture.task)?;
        let points = link_points(chain, q);
        for p in &points {
            let [x, y] = plane.project(p);
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
        let tip = points.last().copied().unwrap_or_else(Vector3::zeros);
        robots.push((c, tip));
    }
    if robots.is_empty() {
        lo = [-1.0, -1.0];
        hi = [1.0, 1.0];
    }
    let size = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.2);
    // Each panel is scaled so that its roundest-on-average ellipse (largest geometric mean
    // of the semi-axes) is drawn about a fifth of the robot's size; near-singular ellipses
    // then run long, as they are.
    let mean_radius = |force: bool| {
        robots
            .iter()
            .map(|(c, _)| {
                let axes = if force {
                    c.force_ellipsoid()
                } else {
                    c.velocity_ellipsoid()
                };
                let e = shadow(&axes, picture.task, plane, f64::INFINITY);
                (e.major * e.minor).sqrt()
            })
            .filter(|l| *l < 1e40)
            .fold(0.0, f64::max)
    };
    let scale_for = |force: bool| {
        let l = mean_radius(force);
        if l > 0.0 {
            round_scale(0.22 * size / l)
        } else {
            1.0
        }
    };
    let scales = [scale_for(false), scale_for(true)];
    // The ellipses as drawn (semi-axes in plot metres, unbounded force axes at a singularity
    // capped at 1.5 times the robot's size), and each panel's bounds around them and the
    // robots, so that the panel shows all of both.
    let shadows: [Vec<PlaneEllipse>; 2] = [0, 1].map(|panel| {
        robots
            .iter()
            .map(|(c, _)| {
                let axes = if panel == 0 {
                    c.velocity_ellipsoid()
                } else {
                    c.force_ellipsoid()
                };
                let e = shadow(&axes, picture.task, plane, 1.5 * size / scales[panel]);
                PlaneEllipse {
                    major: e.major * scales[panel],
                    minor: e.minor * scales[panel],
                    angle: e.angle,
                }
            })
            .collect()
    });
    let pad = 0.06 * size;
    let bounds = shadows.each_ref().map(|ellipses| {
        let (mut lo, mut hi) = (lo, hi);
        for (e, (_, tip)) in ellipses.iter().zip(&robots) {
            let [x, y] = plane.project(tip);
            let [hx, hy] = e.half_extents();
            lo = [lo[0].min(x - hx), lo[1].min(y - hy)];
            hi = [hi[0].max(x + hx), hi[1].max(y + hy)];
        }
        ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad])
    });
    let span = |i: usize| {
        bounds
            .iter()
            .map(|(lo, hi)| hi[i] - lo[i])
            .fold(0.0, f64::max)
    };
    let (plot_w, plot_h) = fit_box(span(0), span(1), 400.0, 400.0);
    let (left, top, gap) = (70.0, 50.0, 80.0);
    let legend_rows = picture.poses.len() + 2;
    let height = top + plot_h + 56.0 + 18.0 * legend_rows as f64 + 8.0;
    // Legend lines run up to about 84 characters of 12 px text.
    let width = (left + 2.0 * plot_w + gap + 24.0).max(left + 20.0 + 84.0 * 7.0);
    let mut doc = Document::new(width, height);
    doc.text(
        left,
        24.0,
        &picture.title,
        "font-size=\"15\" font-weight=\"bold\" fill=\"#111\"",
    );
    let kinds = [
        ("velocity", "velocity ellipsoids (JJᵀ)"),
        ("force", "force ellipsoids ((JJᵀ)⁻¹)"),
    ];
    for (panel, (kind, heading)) in kinds.iter().enumerate() {
        let x0 = left + panel as f64 * (plot_w + gap);
        let (lo, hi) = bounds[panel];
        let view = View::fit(plane, lo, hi, x0, top, plot_w, plot_h);
        let clip = format!("panel-{kind}");
        doc.text(x0, top - 8.0, heading, "font-size=\"13\" fill=\"#111\"");
        view.clip_path(&mut doc, &clip);
        view.axes(&mut doc);
        doc.raw(&format!("<g clip-path=\"url(#{clip})\">"));
        for (i, (e, (_, tip))) in shadows[panel].iter().zip(&robots).enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            draw_robot(&mut doc, &view, chain, &picture.poses[i], colour);
            let (cx, cy) = view.project(tip);
            doc.ellipse(
                cx,
                cy,
                (e.major * view.scale).max(0.8),
                (e.minor * view.scale).max(0.8),
                -e.angle.to_degrees(),
                &format!(
                    "fill=\"{colour}\" fill-opacity=\"0.18\" stroke=\"{colour}\" stroke-width=\"1.8\" class=\"{kind}\""
                ),
            );
        }
        doc.raw("</g>");
    }
    let mut entries: Vec<(String, String)> = picture
        .poses
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let c = &robots[i].0;
            (
                format!("fill=\"{}\"", PALETTE[i % PALETTE.len()]),
                format!(
                    "{}   λ(JJᵀ) = {}{}",
                    format_q(q),
                    c.eigenvalues
                        .iter()
                        .map(|l| format!("{l:.3}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    if c.is_singular() { "   (singular)" } else { "" }
                ),
            )
        })
        .collect();
    entries.push((
        "fill=\"none\"".into(),
        format!(
            "velocity ellipses: 1 m on the plot = {} m/s for unit joint speed (semi-axes √λ)",
            short(1.0 / scales[0])
        ),
    ));
    entries.push((
        "fill=\"none\"".into(),
        format!(
            "force ellipses: 1 m on the plot = {} N for unit joint torque (semi-axes 1/√λ)",
            short(1.0 / scales[1])
        ),
    ));
    legend(&mut doc, left, top + plot_h + 58.0, &entries);
    Ok(doc.finish())
}

/// Why a figure could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FigureError {
    /// Ellipse pictures were asked for the 6-D pose task.
    #[error(
        "ellipse pictures show the endpoint's velocity and force: use the position or planar task space, not pose"
    )]
    PoseTask,
    /// A configuration could not be analysed.
    #[error(transparent)]
    Conditioning(#[from] ConditioningError),
}

/// A drawing scale rounded down to 1, 2 or 5 times a power of ten.
fn round_scale(s: f64) -> f64 {
    if !(s.is_finite() && s > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(s.log10().floor());
    let m = s / power;
    let nice = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    nice * power
}

fn short(x: f64) -> String {
    let s = format!("{x:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}
