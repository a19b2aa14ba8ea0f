//! The middle of the compiler, from a validated model to what a back-end takes: the chains to
//! compile ([`Selection`]), each analysed once for IK ([`CompiledChain`]) and named
//! ([`NamedChain`]). [`crate::generate`] runs it and the Rust back-end in one call.
//!
//! The analysis is computed here and only here, and passed along: the back-end, the plan
//! interpreter ([`CompiledChain::solver`]) and the drivers (`kinc-build`, the `kinc` command,
//! the tests) all read the same [`Analysis`], as naga's back-ends read the validator's module
//! info.
//!
//! # Example
//!
//! ```
//! use kinc::compile::{self, ChainRequest, Selection};
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chains = compile::select(&model, &Selection::Principal).unwrap();
//! assert_eq!(chains[0].type_name, "Planar2r");
//! assert_eq!(chains[0].compiled.analysis.class_id(), "planar-RR");
//!
//! let elbow = Selection::Chains(vec![ChainRequest::new("base", "link2").named("Elbow")]);
//! let chains = compile::select(&model, &elbow).unwrap();
//! assert_eq!(chains[0].compiled.chain.dof(), 2);
//! ```

use crate::chain::{Chain, ChainError};
use crate::ident::{self, TypeNameError, type_name};
use crate::ik::{Analysis, FreeJointError, Solver};
use crate::model::Model;

/// A chain and its IK analysis, computed once.
#[derive(Debug, Clone)]
pub struct CompiledChain {
    /// The chain.
    pub chain: Chain,
    /// How its IK is solved: class, task, plan, or why there is no closed form.
    pub analysis: Analysis,
}

impl CompiledChain {
    /// Analyses `chain`.
    pub fn new(chain: Chain) -> CompiledChain {
        let analysis = Analysis::of(&chain);
        CompiledChain { chain, analysis }
    }

    /// A 7-DOF chain analysed with chain variable `free` given by the caller, when that leaves
    /// a closed form ([`Analysis::with_free`]).
    pub fn with_free(chain: Chain, free: usize) -> Result<CompiledChain, FreeJointError> {
        let analysis = Analysis::with_free(&chain, free)?;
        Ok(CompiledChain { chain, analysis })
    }

    /// The plan interpreter (or numeric solver) for this chain: the oracle generated IK is
    /// tested against.
    pub fn solver(&self) -> Solver<'_> {
        Solver::new(&self.chain, &self.analysis)
    }
}

/// One chain to compile, named by its ends, with the generated type's name (derived from the
/// robot and the tip when not given).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChainRequest {
    /// The link or frame the chain is expressed in.
    pub base: String,
    /// The link or frame at its end.
    pub tip: String,
    /// The generated type's name; `None` for the robot's name followed by the tip's.
    pub type_name: Option<String>,
}

impl ChainRequest {
    /// The chain from `base` to `tip`, its type named after the robot and the tip.
    pub fn new(base: impl Into<String>, tip: impl Into<String>) -> ChainRequest {
        ChainRequest {
            base: base.into(),
            tip: tip.into(),
            type_name: None,
        }
    }

    /// The same chain with its generated type named `type_name`.
    pub fn named(self, type_name: impl Into<String>) -> ChainRequest {
        ChainRequest {
            type_name: Some(type_name.into()),
            ..self
        }
    }
}

/// Which chains of a robot to compile.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Selection {
    /// The default chain and the root-to-leaf chains, with derived type names
    /// ([`named_chains`]).
    Principal,
    /// The chains asked for, in order.
    Chains(Vec<ChainRequest>),
}

/// Why the chains asked for cannot be compiled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SelectionError {
    /// A chain does not exist.
    #[error("{error}")]
    Chain {
        /// What is wrong with it.
        error: ChainError,
    },
    /// A type name given is not one a generated type can take ([`ident::check_type_name`]).
    #[error("type name `{}` {error}", crate::escape::line(name))]
    TypeName {
        /// The name asked for.
        name: String,
        /// What is wrong with it.
        error: TypeNameError,
    },
    /// Two chains would get the same type name.
    #[error("two chains are named `{}`", crate::escape::line(name))]
    DuplicateName {
        /// The name given twice.
        name: String,
    },
}

/// The principal chains of a robot ([`Model::principal_chains`]), analysed, with type names:
/// the default chain is named after the robot (`Ur5e`), the others after the robot and their
/// tip (`RogerLeftForearm`).
pub fn named_chains(model: &Model) -> Vec<NamedChain> {
    let robot = type_name(model.name());
    let default = model.robot().default_chain.as_ref();
    let mut named: Vec<NamedChain> = Vec::new();
    for chain in model.principal_chains() {
        let is_default = default.is_some_and(|d| d.base == chain.base && d.tip == chain.tip);
        let derived =
            if is_default || (default.is_none() && named.is_empty() && model.leaves().len() == 1) {
                robot.clone()
            } else {
                type_name(&format!("{robot}{}", type_name(&chain.tip)))
            };
        let mut name = derived.clone();
        while named.iter().any(|n| n.type_name == name) {
            name.push('_');
        }
        let renamed = (name != derived).then(|| {
            format!(
                "chain `{}` -> `{}` is named `{name}`: `{derived}` is taken by another chain",
                crate::escape::line(&chain.base),
                crate::escape::line(&chain.tip)
            )
        });
        named.push(NamedChain {
            compiled: CompiledChain::new(chain),
            type_name: name,
            renamed,
        });
    }
    named
}

/// The chains `selection` asks for, analysed and named.
pub fn select(model: &Model, selection: &Selection) -> Result<Vec<NamedChain>, SelectionError> {
    let requests = match selection {
        Selection::Principal => return Ok(named_chains(model)),
        Selection::Chains(requests) => requests,
    };
    let mut named: Vec<NamedChain> = Vec::new();
    for request in requests {
        let chain = model
            .chain(&request.base, &request.tip)
            .map_err(|error| SelectionError::Chain { error })?;
        let type_name = match &request.type_name {
            Some(name) => {
                ident::check_type_name(name).map_err(|error| SelectionError::TypeName {
                    name: name.clone(),
                    error,
                })?;
                name.clone()
            }
            None => type_name(&format!(
                "{}{}",
                type_name(model.name()),
                type_name(&chain.tip)
            )),
        };
        if named.iter().any(|n| n.type_name == type_name) {
            return Err(SelectionError::DuplicateName { name: type_name });
        }
        named.push(NamedChain {
            compiled: CompiledChain::new(chain),
            type_name,
            renamed: None,
        });
    }
    Ok(named)
}

/// A compiled chain with the name of the type generated for it: what a back-end takes.
#[derive(Debug, Clone)]
pub struct NamedChain {
    /// The chain and its IK analysis.
    pub compiled: CompiledChain,
    /// The generated type's name (UpperCamelCase).
    pub type_name: String,
    /// Why the type name differs from the one derived from the robot and the tip, when it
    /// does (another chain has it): a warning for the drivers to show.
    pub renamed: Option<String>,
}
