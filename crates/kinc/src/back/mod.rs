//! Back-ends: compiled chains to source code.
//!
//! A back-end takes [`NamedChain`](crate::compile::NamedChain)s, chains already analysed with
//! the names of their types, and never analyses a chain itself. [`rust`] emits one named type
//! per chain.

pub mod c;
pub mod rust;

use crate::chain::{Chain, MotionKind};
use crate::expr::Node;

/// The deepest an inlined expression nests in generated straight-line code before it is bound
/// to a temporary (see [`crate::expr::Dag::schedule`]).
pub(crate) const MAX_INLINE_DEPTH: usize = 16;

/// One comment per chain segment (and one for the Jacobian block after them).
pub(crate) fn block_labels(chain: &Chain) -> Vec<String> {
    let mut labels: Vec<String> = chain
        .segments
        .iter()
        .map(|s| match &s.motion {
            Some(m) => {
                let kind = match m.kind {
                    MotionKind::Rotate => "revolute",
                    MotionKind::Translate => "prismatic",
                };
                let axis = axis_name(&m.axis);
                let variable = &chain.variables[m.variable];
                let coupling = if m.scale == 1.0 && m.offset == 0.0 {
                    String::new()
                } else {
                    format!(", {} x q[{}] {:+}", m.scale, m.variable, m.offset)
                };
                let mimic = if variable.name == m.joint {
                    String::new()
                } else {
                    format!(" following {}", variable.name)
                };
                format!(
                    "joint {}: {} ({kind} about {axis}{coupling}{mimic}) -> {}",
                    m.variable + 1,
                    m.joint,
                    s.link
                )
            }
            None => format!("fixed -> {}", s.link),
        })
        .collect();
    labels.push("Jacobian columns".to_string());
    labels
}

fn axis_name(axis: &nalgebra::Vector3<f64>) -> String {
    for (name, unit) in [
        ("x", nalgebra::Vector3::x()),
        ("y", nalgebra::Vector3::y()),
        ("z", nalgebra::Vector3::z()),
    ] {
        if *axis == unit {
            return name.to_string();
        }
        if *axis == -unit {
            return format!("-{name}");
        }
    }
    format!("[{}, {}, {}]", axis.x, axis.y, axis.z)
}

/// The operator precedence of a DAG node as both back-ends print it: sums 1, products 2,
/// negations (and negative constants) 3, atoms 4.
pub(crate) fn precedence(node: Node) -> u8 {
    match node {
        Node::Add(..) | Node::Sub(..) => 1,
        Node::Mul(..) => 2,
        Node::Neg(_) => 3,
        Node::Const(bits) if f64::from_bits(bits).is_sign_negative() => 3,
        _ => 4,
    }
}
