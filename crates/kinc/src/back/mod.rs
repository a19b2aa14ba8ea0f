//! Back-ends: compiled chains to source code.
//!
//! A back-end takes [`NamedChain`](crate::compile::NamedChain)s, chains already analysed with
//! the names of their types, and never analyses a chain itself. [`rust`] emits one named type
//! per chain.

pub mod rust;

/// The deepest an inlined expression nests in generated straight-line code before it is bound
/// to a temporary (see [`crate::expr::Dag::schedule`]).
pub(crate) const MAX_INLINE_DEPTH: usize = 16;
