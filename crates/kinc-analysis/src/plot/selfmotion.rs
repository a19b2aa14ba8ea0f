//! The self-motion figure (like the seed's Figure 4.25): the arm drawn at poses along a path
//! on its self-motion manifold, with the traces of its joints and the task point held still.

use super::svg::{Document, PALETTE, n};
use super::view::{View, draw_robot, legend, link_points};
use super::workspace::fit_box;
use crate::redundancy::SelfMotion;
use crate::workspace::Plane;
use kinc::chain::Chain;

/// What [`self_motion_figure`] draws.
#[derive(Debug, Clone)]
pub struct SelfMotionPicture<'a> {
    /// The figure's title.
    pub title: String,
    /// The chain.
    pub chain: &'a Chain,
    /// The path traced ([`crate::redundancy::self_motion`]).
    pub path: &'a SelfMotion,
    /// The plane drawn.
    pub plane: Plane,
    /// How many poses along the path to draw the arm at (at least 1).
    pub poses: usize,
}

/// The configurations of `path` at which the figure draws the arm: `count` of them, evenly
/// spaced along the path, the first and (for more than one) the last included.
///
/// ```
/// let path: Vec<Vec<f64>> = (0..10).map(|i| vec![i as f64]).collect();
/// let picked = kinc_analysis::plot::evenly_spaced(&path, 4);
/// assert_eq!(picked, vec![vec![0.0], vec![3.0], vec![6.0], vec![9.0]]);
/// ```
pub fn evenly_spaced(path: &[Vec<f64>], count: usize) -> Vec<Vec<f64>> {
    let count = count.clamp(1, path.len().max(1));
    if path.is_empty() {
        return Vec::new();
    }
    if count == 1 {
        return vec![path[0].clone()];
    }
    (0..count)
        .map(|i| path[(i * (path.len() - 1) + (count - 1) / 2) / (count - 1)].clone())
        .collect()
}

/// A self-motion figure (like the seed's Figure 4.25): thin traces of every joint and link
/// frame that moves along the path, the arm drawn at [`SelfMotionPicture::poses`] configurations
/// along it, the task point held still marked with a ring, metre axes and a legend.
///
/// ```
/// use kinc_analysis::{conditioning::TaskSpace, plot, redundancy, workspace::Plane};
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_3r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_3r.yaml", &text).model.unwrap();
/// let chain = model.main_chain().unwrap();
/// let path = redundancy::self_motion(&chain, &[0.5, 1.0, 1.0], TaskSpace::Planar, Default::default()).unwrap();
/// let svg = plot::self_motion_figure(&plot::SelfMotionPicture {
///     title: "planar_3r".into(), chain: &chain, path: &path, plane: Plane::Xy, poses: 8,
/// });
/// assert_eq!(svg.matches("class=\"robot\"").count(), 8);
/// ```
pub fn self_motion_figure(picture: &SelfMotionPicture<'_>) -> String {
    let chain = picture.chain;
    let plane = picture.plane;
    let path = &picture.path.configurations;
    let traces: Vec<Vec<[f64; 2]>> = path
        .iter()
        .map(|q| {
            link_points(chain, q)
                .iter()
                .map(|p| plane.project(p))
                .collect()
        })
        .collect();
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for [x, y] in traces.iter().flatten() {
        lo = [lo[0].min(*x), lo[1].min(*y)];
        hi = [hi[0].max(*x), hi[1].max(*y)];
    }
    if !lo[0].is_finite() {
        (lo, hi) = ([-1.0, -1.0], [1.0, 1.0]);
    }
    let pad = 0.06 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.2);
    let lo = [lo[0] - pad, lo[1] - pad];
    let hi = [hi[0] + pad, hi[1] + pad];
    let (plot_w, plot_h) = fit_box(hi[0] - lo[0], hi[1] - lo[1], 520.0, 520.0);
    let (left, top) = (70.0, 44.0);
    let view = View::fit(plane, lo, hi, left, top, plot_w, plot_h);
    let height = top + plot_h + 56.0 + 18.0 * 3.0 + 8.0;
    let mut doc = Document::new(left + plot_w + 30.0, height);
    doc.text(
        left,
        24.0,
        &picture.title,
        "font-size=\"15\" font-weight=\"bold\" fill=\"#111\"",
    );
    view.clip_path(&mut doc, "plot");
    view.axes(&mut doc);
    doc.raw("<g clip-path=\"url(#plot)\">");
    // The trace of each point the arm is drawn through that moves (the base and a task
    // point held still do not).
    let points = traces.first().map_or(0, Vec::len);
    for k in 0..points {
        let line: Vec<(f64, f64)> = traces
            .iter()
            .filter_map(|t| t.get(k).map(|&[x, y]| view.to_picture(x, y)))
            .collect();
        let (x0, y0) = line[0];
        if line
            .iter()
            .all(|(x, y)| (x - x0).abs() < 0.5 && (y - y0).abs() < 0.5)
        {
            continue;
        }
        doc.polyline(
            &line,
            "stroke=\"#9aa7b8\" stroke-width=\"1\" class=\"trace\"",
        );
    }
    let poses = evenly_spaced(path, picture.poses);
    for (i, q) in poses.iter().enumerate() {
        draw_robot(&mut doc, &view, chain, q, PALETTE[i % PALETTE.len()]);
    }
    let tip = picture.path.target.translation;
    let (tx, ty) = view.project(&tip);
    doc.circle(
        tx,
        ty,
        8.0,
        "fill=\"none\" stroke=\"#111\" stroke-width=\"1.5\" class=\"target\"",
    );
    doc.raw("</g>");
    let [a, b] = plane.axes();
    let names = ["x", "y", "z"];
    let entries = vec![
        (
            "fill=\"none\" stroke=\"#111\"".to_string(),
            format!(
                "task point held still at {} = {}, {} = {} m",
                names[a],
                n(tip[a]),
                names[b],
                n(tip[b])
            ),
        ),
        (
            format!("fill=\"{}\"", PALETTE[0]),
            format!(
                "the arm at {} of {} configurations along the self-motion",
                poses.len(),
                path.len()
            ),
        ),
        (
            "fill=\"#9aa7b8\"".to_string(),
            format!("traces of the joints ({} plane)", plane.as_str()),
        ),
    ];
    legend(&mut doc, left, top + plot_h + 58.0, &entries);
    doc.finish()
}
