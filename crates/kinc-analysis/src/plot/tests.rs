//! Tests of the figures: well-formed SVG with the layers and shapes each figure promises.

use super::*;
use crate::conditioning::{Conditioning, TaskSpace};
use crate::testing::chain;
use crate::workspace::Plane;
use crate::workspace::{self, Options};

fn count(doc: &roxmltree::Document<'_>, tag: &str) -> usize {
    doc.descendants().filter(|n| n.has_tag_name(tag)).count()
}

#[test]
fn workspace_figure_is_well_formed() {
    let chain = chain("planar_2r");
    let ws = workspace::dexterous_planar(
        &chain,
        &Options {
            samples: 5000,
            seed: 1,
        },
        40,
        8,
    )
    .expect("planar");
    let poses = workspace::spread_configurations(&chain, 3);
    let text = workspace_figure(&WorkspacePicture {
        title: "planar_2r <base:tool> & co".into(),
        chain: &chain,
        reachable: &ws.reachable,
        limited: None,
        dexterous: Some(&ws.dexterous),
        poses: &poses,
    });
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert_eq!(count(&doc, "polyline"), 3);
    assert!(count(&doc, "path") >= 1);
    assert!(text.contains("&lt;base:tool&gt; &amp; co"));
}

#[test]
fn ellipse_orientation_follows_the_eigenvectors() {
    let chain = chain("planar_2r");
    let q = vec![std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2];
    let c = Conditioning::at(&chain, &q, TaskSpace::Planar).expect("ok");
    let e = shadow(
        &c.velocity_ellipsoid(),
        TaskSpace::Planar,
        Plane::Xy,
        f64::INFINITY,
    );
    let v = c.eigenvectors.column(0);
    assert!((e.angle.cos() * v[1] - e.angle.sin() * v[0]).abs() < 1e-12);
    assert!((e.major - c.eigenvalues[0].sqrt()).abs() < 1e-12);
    let poses = [q, vec![0.3, 0.0]]; // the second is singular
    let text = ellipsoid_figure(&EllipsoidPicture {
        title: "2R".into(),
        chain: &chain,
        task: TaskSpace::Planar,
        plane: Plane::Xy,
        poses: &poses,
    })
    .expect("figure");
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    assert_eq!(count(&doc, "ellipse"), 4);
    assert!(!text.contains("NaN") && !text.contains("inf"));
}

#[test]
fn spatial_ellipsoids_are_projected() {
    let chain = chain("ur5e");
    let poses = workspace::spread_configurations(&chain, 2);
    let text = ellipsoid_figure(&EllipsoidPicture {
        title: "ur5e".into(),
        chain: &chain,
        task: TaskSpace::Position,
        plane: Plane::Xz,
        poses: &poses,
    })
    .expect("figure");
    roxmltree::Document::parse(&text).expect("well-formed XML");
    assert!(
        ellipsoid_figure(&EllipsoidPicture {
            title: "ur5e".into(),
            chain: &chain,
            task: TaskSpace::Pose,
            plane: Plane::Xz,
            poses: &poses,
        })
        .is_err()
    );
}

/// A number attribute of an SVG element.
fn number(node: &roxmltree::Node<'_, '_>, name: &str) -> f64 {
    node.attribute(name)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("<{}> has no number `{name}`", node.tag_name().name()))
}

/// The axis-aligned box `[x0, y0, x1, y1]` of an `<ellipse … transform="rotate(a cx cy)">`.
fn ellipse_box(node: &roxmltree::Node<'_, '_>) -> [f64; 4] {
    let (cx, cy, rx, ry) = (
        number(node, "cx"),
        number(node, "cy"),
        number(node, "rx"),
        number(node, "ry"),
    );
    let angle: f64 = node
        .attribute("transform")
        .and_then(|t| t.strip_prefix("rotate("))
        .and_then(|t| t.split_whitespace().next())
        .and_then(|a| a.parse().ok())
        .expect("a rotate transform");
    let [hx, hy] = PlaneEllipse {
        major: rx,
        minor: ry,
        angle: angle.to_radians(),
    }
    .half_extents();
    [cx - hx, cy - hy, cx + hx, cy + hy]
}

#[test]
fn every_shipped_robots_ellipse_figure_shows_all_it_draws() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots");
    let mut drawn = 0;
    for entry in std::fs::read_dir(dir).expect("robots/") {
        let path = entry.expect("a directory entry").path();
        let name = path.display().to_string();
        if !(name.ends_with(".yaml") || name.ends_with(".urdf")) {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("a robot file");
        let model = kinc::front::load_str(&name, &text)
            .model
            .unwrap_or_else(|| panic!("{name} loads"));
        let Ok(chain) = model.main_chain() else {
            continue;
        };
        if chain.dof() == 0 {
            continue;
        }
        let (task, plane) = if crate::conditioning::is_planar(&chain) {
            (TaskSpace::Planar, Plane::Xy)
        } else {
            (TaskSpace::Position, Plane::default_for(&chain))
        };
        let poses = workspace::spread_configurations(&chain, 3);
        let svg = ellipsoid_figure(&EllipsoidPicture {
            title: name.clone(),
            chain: &chain,
            task,
            plane,
            poses: &poses,
        })
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        let doc = roxmltree::Document::parse(&svg).expect("well-formed XML");
        let view: Vec<f64> = doc
            .root_element()
            .attribute("viewBox")
            .expect("a viewBox")
            .split_whitespace()
            .map(|v| v.parse().expect("a number"))
            .collect();
        let clip_rect = |id: &str| -> [f64; 4] {
            let rect = doc
                .descendants()
                .find(|n| n.has_tag_name("clipPath") && n.attribute("id") == Some(id))
                .and_then(|clip| clip.first_element_child())
                .unwrap_or_else(|| panic!("{name}: clip path {id}"));
            let (x, y) = (number(&rect, "x"), number(&rect, "y"));
            [
                x,
                y,
                x + number(&rect, "width"),
                y + number(&rect, "height"),
            ]
        };
        for ellipse in doc.descendants().filter(|n| n.has_tag_name("ellipse")) {
            let [x0, y0, x1, y1] = ellipse_box(&ellipse);
            let group = ellipse.parent_element().expect("a panel group");
            let id = group
                .attribute("clip-path")
                .and_then(|c| c.strip_prefix("url(#"))
                .and_then(|c| c.strip_suffix(')'))
                .expect("a clipped panel");
            let [px0, py0, px1, py1] = clip_rect(id);
            let inside = x0 >= px0 - 0.5 && y0 >= py0 - 0.5 && x1 <= px1 + 0.5 && y1 <= py1 + 0.5;
            assert!(
                inside,
                "{name}: ellipse [{x0:.1}, {y0:.1}, {x1:.1}, {y1:.1}] leaves panel {id} [{px0}, {py0}, {px1}, {py1}]"
            );
            assert!(
                px0 >= view[0] && py0 >= view[1] && px1 <= view[2] && py1 <= view[3],
                "{name}: panel {id} leaves the viewBox {view:?}"
            );
            drawn += 1;
        }
        for circle in doc.descendants().filter(|n| n.has_tag_name("circle")) {
            let (cx, cy) = (number(&circle, "cx"), number(&circle, "cy"));
            assert!(
                cx >= view[0] && cy >= view[1] && cx <= view[2] && cy <= view[3],
                "{name}: a joint at ({cx}, {cy}) outside the viewBox {view:?}"
            );
        }
    }
    assert!(drawn >= 2 * 3 * 20, "ellipses drawn: {drawn}");
}
