//! Emits a chain's forward kinematics: the tip pose (from angles, or from given sines and
//! cosines), every link frame, the Jacobian and the batch FK, as straight-line code over the
//! expression DAG of [`crate::symbolic`].

use super::literal::float;
use crate::chain::Chain;
use crate::expr::{Dag, Id, Node, Step};
use crate::symbolic::SymbolicKinematics;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

/// The FK functions of a chain's inherent `impl` block: `fk_matrix`, `fk_matrix_sc`, `fk`,
/// `link_frames`, `jacobian` and `fk_batch`.
pub(super) fn fk_functions(chain: &Chain) -> TokenStream {
    let n = Literal::usize_unsuffixed(chain.dof());
    let links = Literal::usize_unsuffixed(chain.segments.len());
    let kinematics = SymbolicKinematics::build(chain);
    let labels = crate::back::block_labels(chain);
    let tip_frame = kinematics.tip();
    let sc_body = function_body(&kinematics.dag, &tip_frame.entries(), &labels, Trig::Given);
    let (fk_trig, fk_sin, fk_cos) = trig_arguments(chain.dof(), &sc_body.given);
    let sc_result = matrix(&sc_body.results);
    let sc_q = sc_body.parameter();
    let (sc_s, sc_c) = sc_body.trig_parameters();
    let sc_stmts = &sc_body.statements;

    let frame_outputs: Vec<Id> = kinematics.frames.iter().flat_map(|f| f.entries()).collect();
    let frames_body = function_body(&kinematics.dag, &frame_outputs, &labels, Trig::FromAngles);
    let frame_results = frames_body.results.chunks(12).map(matrix);

    let jacobian_outputs: Vec<Id> = kinematics.jacobian.iter().flatten().copied().collect();
    let jacobian_body = function_body(
        &kinematics.dag,
        &jacobian_outputs,
        &labels,
        Trig::FromAngles,
    );
    let columns = jacobian_body.results.chunks(6).map(|c| quote!([#(#c),*]));

    let (frames_q, jacobian_q) = (frames_body.parameter(), jacobian_body.parameter());
    let (frames_stmts, jacobian_stmts) = (&frames_body.statements, &jacobian_body.statements);
    let rt = quote!(::kinc_runtime);
    quote! {
        /// The tip pose in the base frame, as a 4×4 row-major homogeneous matrix.
        #[inline]
        pub fn fk_matrix(q: &[f64; #n]) -> [[f64; 4]; 4] {
            #(#fk_trig)*
            Self::fk_matrix_sc(q, &[#(#fk_sin),*], &[#(#fk_cos),*])
        }

        /// `fk_matrix` from the joints' sines `s` and cosines `c` (read for revolute joints;
        /// prismatic joints read `q`): IK checks its candidates with it, without
        /// trigonometry.
        #[inline(always)]
        pub fn fk_matrix_sc(#sc_q: &[f64; #n], #sc_s: &[f64; #n], #sc_c: &[f64; #n]) -> [[f64; 4]; 4] {
            #(#sc_stmts)*
            #sc_result
        }

        /// The tip pose in the base frame.
        #[inline]
        pub fn fk(q: &[f64; #n]) -> #rt::nalgebra::Isometry3<f64> {
            #rt::isometry_from_matrix(&Self::fk_matrix(q))
        }

        /// The pose of every link and frame along the chain (see `LINK_NAMES`), tip last.
        pub fn link_frames(#frames_q: &[f64; #n]) -> [[[f64; 4]; 4]; #links] {
            #(#frames_stmts)*
            [#(#frame_results),*]
        }

        /// The 6×N geometric Jacobian: linear over angular velocity rows, base frame,
        /// reference point at the tip origin.
        #[inline]
        pub fn jacobian(#jacobian_q: &[f64; #n]) -> #rt::nalgebra::SMatrix<f64, 6, #n> {
            #(#jacobian_stmts)*
            #rt::nalgebra::SMatrix::from_array_storage(#rt::nalgebra::ArrayStorage([#(#columns),*]))
        }

        /// Tip poses of many configurations, four at a time with vectorised sines and
        /// cosines; writes `min(qs.len(), out.len())` results (equal to `fk_matrix` within a
        /// few ulp).
        pub fn fk_batch(qs: &[[f64; #n]], out: &mut [[[f64; 4]; 4]]) {
            #rt::__private::fk_batch(qs, out, Self::fk_matrix_sc);
        }
    }
}

/// A 4×4 matrix literal from 12 entries (the last row is constant).
fn matrix(entries: &[TokenStream]) -> TokenStream {
    let rows = entries.chunks(4).map(|r| quote!([#(#r),*]));
    quote!([#(#rows),*, [0.0, 0.0, 0.0, 1.0]])
}

/// Where a generated function takes its joints' sines and cosines from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Trig {
    /// Computed from `q` (`sin_cos` per joint).
    FromAngles,
    /// Read from the caller's arrays `s` and `c` (angles whose IK already knows them).
    Given,
}

/// The statements and result expressions of one generated function.
struct Body {
    statements: Vec<TokenStream>,
    results: Vec<TokenStream>,
    uses_q: bool,
    uses_trig: bool,
    /// With [`Trig::Given`], the variables whose sine and cosine the body reads.
    given: Vec<Given>,
}

/// A variable whose sine and (or) cosine a [`Trig::Given`] body reads from `s` and `c`.
#[derive(Clone, Copy, PartialEq, Eq)]
struct Given {
    variable: usize,
    sin: bool,
    cos: bool,
}

/// What `fk_matrix` computes and passes to `fk_matrix_sc`: a `sin_cos` (or `sin`, `cos`) per
/// variable the latter reads, and the arrays of sines and cosines (0 and 1 where unread).
fn trig_arguments(
    dof: usize,
    given: &[Given],
) -> (Vec<TokenStream>, Vec<TokenStream>, Vec<TokenStream>) {
    let mut statements = Vec::new();
    let mut sines = vec![quote!(0.0); dof];
    let mut cosines = vec![quote!(1.0); dof];
    for g in given {
        let i = Literal::usize_unsuffixed(g.variable);
        let (s, c) = (
            format_ident!("s{}", g.variable + 1),
            format_ident!("c{}", g.variable + 1),
        );
        statements.push(match (g.sin, g.cos) {
            (true, true) => quote!(let (#s, #c) = ::kinc_runtime::math::sin_cos(q[#i]);),
            (true, false) => quote!(let #s = ::kinc_runtime::math::sin(q[#i]);),
            _ => quote!(let #c = ::kinc_runtime::math::cos(q[#i]);),
        });
        if g.sin {
            sines[g.variable] = quote!(#s);
        }
        if g.cos {
            cosines[g.variable] = quote!(#c);
        }
    }
    (statements, sines, cosines)
}

impl Body {
    /// `q`, or `_q` when the body never reads it.
    fn parameter(&self) -> Ident {
        if self.uses_q {
            format_ident!("q")
        } else {
            format_ident!("_q")
        }
    }

    /// The names of the sine and cosine parameters (`_s`, `_c` when unused).
    fn trig_parameters(&self) -> (Ident, Ident) {
        if self.uses_trig {
            (format_ident!("s"), format_ident!("c"))
        } else {
            (format_ident!("_s"), format_ident!("_c"))
        }
    }
}

/// Emits the live part of `dag` needed for `outputs` in the order of [`Dag::schedule`]:
/// `let` bindings for shared values and `sin_cos` pairs, single-use values inlined, a comment
/// where each joint's block begins.
fn function_body(dag: &Dag, outputs: &[Id], labels: &[String], trig: Trig) -> Body {
    let mut emitter = Emitter {
        dag,
        names: HashMap::new(),
        statements: Vec::new(),
        uses_q: false,
        uses_trig: false,
        trig,
        given: Vec::new(),
    };
    let mut temporaries: u32 = 0;
    for step in dag.schedule(outputs, crate::back::MAX_INLINE_DEPTH) {
        match step {
            Step::Block(block) => {
                if let Some(label) = labels.get(block as usize) {
                    emitter.statements.push(super::comment(label));
                }
            }
            Step::Trig { slot, sin, cos } => emitter.sin_cos(slot, sin, cos),
            Step::Bind(id) => {
                temporaries += 1;
                let name = format_ident!("t{}", temporaries);
                let value = emitter.expression(id);
                emitter.statements.push(quote!(let #name = #value;));
                emitter.names.insert(id, name);
            }
        }
    }
    let results = outputs.iter().map(|&o| emitter.expression(o)).collect();
    Body {
        statements: emitter.statements,
        results,
        uses_q: emitter.uses_q,
        uses_trig: emitter.uses_trig,
        given: emitter.given,
    }
}

struct Emitter<'a> {
    dag: &'a Dag,
    names: HashMap<Id, Ident>,
    statements: Vec<TokenStream>,
    uses_q: bool,
    uses_trig: bool,
    trig: Trig,
    given: Vec<Given>,
}

impl Emitter<'_> {
    /// `let (sK, cK) = ::kinc_runtime::math::sin_cos(angle);` (or only the half that is used):
    /// math through the runtime, which takes it from `std` or `libm`.
    fn sin_cos(&mut self, slot: u32, sin: Option<Id>, cos: Option<Id>) {
        let angle = self.dag.angles()[slot as usize];
        let suffix = if angle.scale == 1.0 && angle.offset == 0.0 {
            format!("{}", angle.variable + 1)
        } else {
            format!("{}_{}", angle.variable + 1, slot)
        };
        let (s, c) = (format_ident!("s{}", suffix), format_ident!("c{}", suffix));
        let plain = angle.scale == 1.0 && angle.offset == 0.0;
        let statement = if self.trig == Trig::Given && plain {
            self.uses_trig = true;
            self.given.push(Given {
                variable: angle.variable,
                sin: sin.is_some(),
                cos: cos.is_some(),
            });
            let i = Literal::usize_unsuffixed(angle.variable);
            match (sin, cos) {
                (Some(_), Some(_)) => quote!(let (#s, #c) = (s[#i], c[#i]);),
                (Some(_), None) => quote!(let #s = s[#i];),
                (None, _) => quote!(let #c = c[#i];),
            }
        } else {
            let argument = self.angle(angle.variable, angle.scale, angle.offset);
            match (sin, cos) {
                (Some(_), Some(_)) => {
                    quote!(let (#s, #c) = ::kinc_runtime::math::sin_cos(#argument);)
                }
                (Some(_), None) => quote!(let #s = ::kinc_runtime::math::sin(#argument);),
                (None, _) => quote!(let #c = ::kinc_runtime::math::cos(#argument);),
            }
        };
        self.statements.push(statement);
        if let Some(id) = sin {
            self.names.insert(id, s);
        }
        if let Some(id) = cos {
            self.names.insert(id, c);
        }
    }

    /// The argument of a `sin_cos` call: `q[i]`, scaled and offset (mimic joints).
    fn angle(&mut self, variable: usize, scale: f64, offset: f64) -> TokenStream {
        self.uses_q = true;
        let variable = Literal::usize_unsuffixed(variable);
        let q = quote!(q[#variable]);
        match (scale == 1.0, offset == 0.0) {
            (true, true) => q,
            (true, false) => {
                let o = float(offset);
                quote!(#q + #o)
            }
            (false, true) => {
                let s = float(scale);
                quote!(#s * #q)
            }
            (false, false) => {
                let (s, o) = (float(scale), float(offset));
                quote!(#s * #q + #o)
            }
        }
    }

    /// Operator precedence ([`crate::back::precedence`]); a bound node is an atom.
    fn precedence(&self, id: Id) -> u8 {
        if self.names.contains_key(&id) {
            return 4;
        }
        crate::back::precedence(self.dag.node(id))
    }

    /// The expression of `id`, with operands parenthesised so that the evaluation order is the
    /// DAG's exactly.
    fn expression(&mut self, id: Id) -> TokenStream {
        if let Some(name) = self.names.get(&id) {
            return quote!(#name);
        }
        match self.dag.node(id) {
            Node::Const(bits) => float(f64::from_bits(bits)),
            Node::Var(i) => {
                self.uses_q = true;
                let i = Literal::usize_unsuffixed(i as usize);
                quote!(q[#i])
            }
            Node::Sin(_) | Node::Cos(_) => quote!(compile_error!("unbound trigonometric value")),
            Node::Add(a, b) => self.binary(1, a, quote!(+), b),
            Node::Sub(a, b) => self.binary(1, a, quote!(-), b),
            Node::Mul(a, b) => self.binary(2, a, quote!(*), b),
            Node::Neg(a) => {
                let inner = self.operand(a, 3);
                quote!(-#inner)
            }
        }
    }

    fn binary(&mut self, precedence: u8, a: Id, op: TokenStream, b: Id) -> TokenStream {
        let left = self.operand(a, precedence);
        let right = self.operand(b, precedence + 1);
        quote!(#left #op #right)
    }

    /// An operand, parenthesised when its precedence is below `minimum`.
    fn operand(&mut self, id: Id, minimum: u8) -> TokenStream {
        let inner = self.expression(id);
        if self.precedence(id) < minimum {
            quote!((#inner))
        } else {
            inner
        }
    }
}
