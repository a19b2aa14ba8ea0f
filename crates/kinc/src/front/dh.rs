//! Denavit–Hartenberg tables, converted exactly to the link/joint tree.
//!
//! * **Standard (distal)**: `A_i = Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`.
//! * **Modified (proximal, Craig)**: `A_i = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)`; row
//!   `i` holds `a_{i-1}` and `α_{i-1}`.
//!
//! For a revolute row `θ_i = q_i + θ`; for a prismatic row `d_i = q_i + d`.
//!
//! In the tree, every row becomes a joint about (or along) its z axis. With the modified
//! convention, link `i` is DH frame `i`. With the standard convention the motion of row `i`
//! comes first (`A_i = Rz(q_i) · C_i`, where `C_i` is the row's constant part), so link `i` is
//! DH frame `i-1` turned by `q_i`, a frame on joint `i`'s axis as in a URDF; DH frame `n` is
//! the extra `flange` link. Both give the same tip pose, exactly.
//!
//! # Example
//!
//! ```
//! use kinc::front::dh::{Convention, DhRow, DhTable};
//! use kinc::ir::JointKind;
//! // The seed's planar 2R (Equation 4.4): two revolute rows with a = 1.
//! let mut table = DhTable::new(Convention::Standard);
//! for i in 1..=2 {
//!     table.rows.push(DhRow::new(format!("j{i}"), format!("l{i}"), JointKind::Continuous, 0.0, 0.0, 1.0, 0.0));
//! }
//! let robot = table.to_robot("planar_2r");
//! assert_eq!(robot.joints.len(), 3); // two joints and the fixed flange
//! ```

use crate::diag::Span;
use crate::geom::{self, Frame};
use crate::ir::{Joint, JointKind, Limits, Link, NamedFrame, Robot};
use nalgebra::Vector3;

/// The two DH conventions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// Standard (distal) DH.
    Standard,
    /// Modified (proximal, Craig) DH.
    Modified,
}

/// One row of a DH table, in metres and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct DhRow {
    /// Name of the row's joint.
    pub joint: String,
    /// Name of the link the joint moves.
    pub link: String,
    /// Revolute, continuous, prismatic or fixed.
    pub kind: JointKind,
    /// θ: the joint angle offset (revolute) or the constant angle (prismatic, fixed).
    pub theta: f64,
    /// d: the constant offset along z (revolute, fixed) or the offset added to q (prismatic).
    pub d: f64,
    /// a: `a_i` (standard) or `a_{i-1}` (modified).
    pub a: f64,
    /// α: `α_i` (standard) or `α_{i-1}` (modified).
    pub alpha: f64,
    /// Joint limits.
    pub limits: Limits,
    /// Where the row is written.
    pub span: Span,
}

impl DhRow {
    /// A row without limits or location.
    pub fn new(
        joint: impl Into<String>,
        link: impl Into<String>,
        kind: JointKind,
        theta: f64,
        d: f64,
        a: f64,
        alpha: f64,
    ) -> Self {
        DhRow {
            joint: joint.into(),
            link: link.into(),
            kind,
            theta,
            d,
            a,
            alpha,
            limits: Limits::default(),
            span: Span::NONE,
        }
    }

    /// The row's transform `A_i` at joint position `q` (ignored for fixed rows).
    pub fn transform(&self, convention: Convention, q: f64) -> Frame {
        let (theta, d) = match self.kind {
            JointKind::Revolute | JointKind::Continuous => (self.theta + q, self.d),
            JointKind::Prismatic => (self.theta, self.d + q),
            JointKind::Fixed => (self.theta, self.d),
        };
        let rz = Frame::rotation(geom::rot_z(theta));
        let tz = Frame::translation(Vector3::new(0.0, 0.0, d));
        let tx = Frame::translation(Vector3::new(self.a, 0.0, 0.0));
        let rx = Frame::rotation(geom::rot_x(self.alpha));
        match convention {
            Convention::Standard => rz.then(&tz).then(&tx).then(&rx),
            Convention::Modified => rx.then(&tx).then(&rz).then(&tz),
        }
    }
}

/// A DH table with its base and tool.
#[derive(Debug, Clone, PartialEq)]
pub struct DhTable {
    /// Standard or modified.
    pub convention: Convention,
    /// Name of the base link.
    pub base_link: String,
    /// Transform from the base link to DH frame 0.
    pub base: Frame,
    /// The rows, base first.
    pub rows: Vec<DhRow>,
    /// Name of the link at the last DH frame (standard convention only; with the modified
    /// convention the last row's link is that frame).
    pub flange: String,
    /// An optional tool frame: its name and transform from the last DH frame.
    pub tool: Option<(String, Frame)>,
    /// Where the table is written.
    pub span: Span,
    /// Where the base link is named (the table's span when it is not).
    pub base_span: Span,
    /// Where the flange is named (the table's span when it is not).
    pub flange_span: Span,
    /// Where the tool is written (the table's span when there is none).
    pub tool_span: Span,
}

impl DhTable {
    /// An empty table with base link `base_link`, flange `flange` and no tool.
    pub fn new(convention: Convention) -> Self {
        DhTable {
            convention,
            base_link: "base_link".into(),
            base: Frame::identity(),
            rows: Vec::new(),
            flange: "flange".into(),
            tool: None,
            span: Span::NONE,
            base_span: Span::NONE,
            flange_span: Span::NONE,
            tool_span: Span::NONE,
        }
    }

    /// The name of the link at the last DH frame.
    pub fn last_link(&self) -> &str {
        match (self.convention, self.rows.last()) {
            (Convention::Modified, Some(row)) => &row.link,
            _ => &self.flange,
        }
    }

    /// The pose of the last DH frame (times the tool, if any) in the base link at `q`
    /// (one value per row; fixed rows ignore theirs), by multiplying the row matrices.
    pub fn forward(&self, q: &[f64]) -> Frame {
        let mut pose = self.base;
        for (row, &qi) in self.rows.iter().zip(q) {
            pose = pose.then(&row.transform(self.convention, qi));
        }
        match &self.tool {
            Some((_, tool)) => pose.then(tool),
            None => pose,
        }
    }

    /// Appends the table's links, joints and tool frame to `robot`.
    pub fn append_to(&self, robot: &mut Robot) {
        robot.links.push(Link {
            name: self.base_link.clone(),
            span: self.base_span,
        });
        let mut parent = self.base_link.clone();
        // The constant transform carried from the previous row into the next joint's origin.
        let mut carried = self.base;
        for row in &self.rows {
            let constant = row.transform(self.convention, 0.0);
            let mut joint = Joint::new(
                row.joint.clone(),
                row.kind,
                parent.clone(),
                row.link.clone(),
            );
            joint.limits = row.limits;
            joint.span = row.span;
            joint.spans.parent = row.span;
            joint.spans.child = row.span;
            joint.spans.axis = row.span;
            joint.spans.limits = row.span;
            match self.convention {
                Convention::Standard => {
                    // A_i = motion(q_i) · C_i: the joint sits at the previous frame.
                    joint.origin = carried;
                    carried = constant;
                }
                Convention::Modified => {
                    // A_i = C_i · motion(q_i): the joint's origin is the whole constant part.
                    joint.origin = carried.then(&constant);
                    carried = Frame::identity();
                }
            }
            robot.links.push(Link {
                name: row.link.clone(),
                span: row.span,
            });
            robot.joints.push(joint);
            parent = row.link.clone();
        }
        if self.convention == Convention::Standard || self.rows.is_empty() {
            let mut flange = Joint::new(
                format!("{}_joint", self.flange),
                JointKind::Fixed,
                parent.clone(),
                self.flange.clone(),
            );
            flange.origin = carried;
            flange.span = self.flange_span;
            flange.spans.parent = self.flange_span;
            flange.spans.child = self.flange_span;
            robot.links.push(Link {
                name: self.flange.clone(),
                span: self.flange_span,
            });
            robot.joints.push(flange);
        }
        if let Some((name, origin)) = &self.tool {
            robot.frames.push(NamedFrame {
                name: name.clone(),
                link: self.last_link().to_string(),
                origin: *origin,
                span: self.tool_span,
            });
        }
    }

    /// A robot made of this table alone.
    pub fn to_robot(&self, name: &str) -> Robot {
        let mut robot = Robot::new(name);
        robot.span = self.span;
        self.append_to(&mut robot);
        robot
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::Chain;
    use crate::geom::Frame;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn chain_pose(chain: &Chain, q: &[f64]) -> Frame {
        crate::eval::fk(chain, q)
    }

    /// The seed's Equation 4.4, written out by hand.
    fn planar_2r_by_hand(l1: f64, l2: f64, t1: f64, t2: f64) -> [[f64; 4]; 4] {
        let (c1, s1) = (t1.cos(), t1.sin());
        let (c12, s12) = ((t1 + t2).cos(), (t1 + t2).sin());
        [
            [c12, -s12, 0.0, l1 * c1 + l2 * c12],
            [s12, c12, 0.0, l1 * s1 + l2 * s12],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    fn max_diff(a: [[f64; 4]; 4], b: [[f64; 4]; 4]) -> f64 {
        (0..4)
            .flat_map(|r| (0..4).map(move |c| (r, c)))
            .map(|(r, c)| (a[r][c] - b[r][c]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn planar_2r_matches_equation_4_4_in_both_conventions() {
        let (l1, l2) = (1.0, 0.7);
        let mut standard = DhTable::new(Convention::Standard);
        standard.rows.push(DhRow::new(
            "j1",
            "l1",
            JointKind::Continuous,
            0.0,
            0.0,
            l1,
            0.0,
        ));
        standard.rows.push(DhRow::new(
            "j2",
            "l2",
            JointKind::Continuous,
            0.0,
            0.0,
            l2,
            0.0,
        ));
        // Modified: a_{i-1} moves one row down, and the flange is a fixed row.
        let mut modified = DhTable::new(Convention::Modified);
        modified.rows.push(DhRow::new(
            "j1",
            "l1",
            JointKind::Continuous,
            0.0,
            0.0,
            0.0,
            0.0,
        ));
        modified.rows.push(DhRow::new(
            "j2",
            "l2",
            JointKind::Continuous,
            0.0,
            0.0,
            l1,
            0.0,
        ));
        modified.rows.push(DhRow::new(
            "f",
            "flange",
            JointKind::Fixed,
            0.0,
            0.0,
            l2,
            0.0,
        ));
        for (t1, t2) in [(0.0, 0.0), (0.3, -1.2), (PI / 4.0, PI / 2.0), (-2.0, 3.0)] {
            let expected = planar_2r_by_hand(l1, l2, t1, t2);
            assert!(max_diff(standard.forward(&[t1, t2]).to_matrix(), expected) < 1e-15);
            assert!(max_diff(modified.forward(&[t1, t2, 0.0]).to_matrix(), expected) < 1e-15);
            for table in [&standard, &modified] {
                let model = crate::valid::validate(table.to_robot("r"))
                    .model
                    .expect("valid");
                let chain = model.chain("base_link", "flange").expect("chain");
                let pose = chain_pose(&chain, &[t1, t2]).to_matrix();
                assert!(max_diff(pose, expected) < 1e-15, "{table:?}");
            }
        }
    }

    #[test]
    fn right_angle_rows_are_exact() {
        let row = DhRow::new("j", "l", JointKind::Revolute, 0.0, 0.1, 0.2, -FRAC_PI_2);
        let m = row.transform(Convention::Standard, 0.0).to_matrix();
        assert_eq!(m[1][1], 0.0);
        assert_eq!(m[1][2], 1.0);
        assert_eq!(m[2][1], -1.0);
    }
}
