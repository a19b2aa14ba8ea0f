//! # kinc — a robot kinematics compiler
//!
//! kinc reads a robot description (URDF, kinc YAML, or a Denavit–Hartenberg table), checks it
//! with located diagnostics, and analyses its kinematic chains. It is structured as a compiler:
//!
//! ```text
//! robot file ──front::{urdf, yaml, dh}──▶ ir::Robot ──valid──▶ model::Model ──▶ chain::Chain
//!                                                                          └──▶ eval (oracle)
//! chain::Chain ──ik (analysis)──▶ compile::CompiledChain ──back::rust──▶ Rust source
//! ```
//!
//! [`generate`] runs everything after validation in one call. See `ARCHITECTURE.md` at the
//! repository root for the map of modules and the rules between them.
//!
//! # Example
//!
//! ```
//! let text = r#"
//! name: one_r
//! links: [base, arm]
//! joints:
//!   - {name: shoulder, type: revolute, parent: base, child: arm, limits: {lower: -1, upper: 1}}
//! frames:
//!   - {name: tip, link: arm, origin: {xyz: [1, 0, 0]}}
//! "#;
//! let loaded = kinc::front::load_str("one_r.yaml", text);
//! assert!(!loaded.has_errors(), "{}", loaded.render(false));
//! let model = loaded.model.unwrap();
//! let chain = model.chain("base", "tip").unwrap();
//! let pose = kinc::eval::fk(&chain, &[std::f64::consts::FRAC_PI_2]);
//! assert!((pose.translation.y - 1.0).abs() < 1e-15);
//! ```

pub mod back;
pub mod chain;
pub mod compile;
pub mod diag;
pub mod escape;
pub mod eval;
pub mod expr;
pub mod front;
pub mod geom;
pub mod ident;
pub mod ik;
pub mod ir;
pub mod model;
pub mod sample;
pub mod symbolic;
pub mod tolerance;
pub mod valid;

use compile::{NamedChain, Selection, SelectionError};
use model::Model;

/// What one robot file compiles to.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The chains compiled, with their analyses and type names.
    pub chains: Vec<NamedChain>,
    /// The generated Rust module.
    pub code: String,
}

/// What one robot file compiles to with the C back-end.
#[derive(Debug, Clone)]
pub struct GeneratedC {
    /// The chains compiled, with their analyses and type names (the C prefixes derive from
    /// them).
    pub chains: Vec<NamedChain>,
    /// The header and source files.
    pub files: back::c::CFiles,
}

/// [`generate`] with the C back-end ([`back::c`]): a header and a source file for the chains
/// of `model` that `selection` asks for.
///
/// ```
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5e.yaml")).unwrap();
/// let model = kinc::front::load_str("ur5e.yaml", &text).model.unwrap();
/// let generated = kinc::generate_c(&model, "robots/ur5e.yaml", &kinc::compile::Selection::Principal).unwrap();
/// assert!(generated.files.header.contains("#define UR5E_DOF 6"));
/// ```
pub fn generate_c(
    model: &Model,
    source: &str,
    selection: &Selection,
) -> Result<GeneratedC, SelectionError> {
    let chains = compile::select(model, selection)?;
    let files = back::c::generate(model, &source.replace('\\', "/"), &chains);
    Ok(GeneratedC { chains, files })
}

/// The compiler after validation, in one call: the chains of `model` that `selection` asks
/// for, analysed ([`compile::select`]) and emitted as one Rust module ([`back::rust`]);
/// `source` is the robot file's path as the header shows it (written with `/` on every
/// system). `kinc-build`, the `kinc` command and the tests all generate through here.
///
/// ```
/// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
/// let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
/// let generated = kinc::generate(&model, "robots/planar_2r.yaml", &kinc::compile::Selection::Principal).unwrap();
/// assert!(generated.code.contains("pub struct Planar2r;"));
/// assert_eq!(generated.chains[0].compiled.analysis.class_id(), "planar-RR");
/// ```
pub fn generate(
    model: &Model,
    source: &str,
    selection: &Selection,
) -> Result<Generated, SelectionError> {
    let chains = compile::select(model, selection)?;
    let code = back::rust::generate(model, &source.replace('\\', "/"), &chains);
    Ok(Generated { chains, code })
}
