//! Pictures of kinematic analyses as standalone SVG: workspaces (like the seed chapter's
//! Figure 4.8), velocity and force ellipsoids (like Figure 4.21) and self-motion (like
//! Figure 4.25).
//!
//! [`Document`] is a minimal SVG writer and [`View`] maps metres in a
//! [`Plane`](crate::workspace::Plane) of the chain's base frame to picture coordinates with
//! equal scale on both axes. [`workspace_figure`], [`ellipsoid_figure`] and
//! [`self_motion_figure`] compose complete figures: axes with metre ticks, the robot drawn as
//! link polylines, regions as filled cells, ellipses with their true orientation, joint
//! traces, and a legend.
//! Each has its own file: `svg`, `view`, `workspace`, `ellipsoids`, `selfmotion`.
//!
//! # Example
//!
//! ```
//! use kinc_analysis::{plot, workspace::{self, Options, Plane}};
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let ws = workspace::reachable(&chain, &Options { samples: 2000, ..Options::default() }).unwrap();
//! let picture = plot::workspace_figure(&plot::WorkspacePicture {
//!     title: "planar_2r".into(),
//!     chain: &chain,
//!     reachable: &ws.grid(Plane::Xy, 60),
//!     limited: None,
//!     dexterous: None,
//!     poses: &workspace::spread_configurations(&chain, 3),
//! });
//! assert!(picture.starts_with("<?xml") && picture.contains("<polyline"));
//! ```

mod ellipsoids;
mod selfmotion;
mod svg;
#[cfg(test)]
mod tests;
mod view;
mod workspace;

pub use ellipsoids::{EllipsoidPicture, FigureError, PlaneEllipse, ellipsoid_figure, shadow};
pub use selfmotion::{SelfMotionPicture, evenly_spaced, self_motion_figure};
pub use svg::{Document, PALETTE};
pub use view::{View, draw_robot, link_points, nice_step};
pub use workspace::{WorkspacePicture, workspace_figure};
