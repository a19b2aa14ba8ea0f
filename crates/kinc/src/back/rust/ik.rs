//! Emits a chain's inverse kinematics: its IK plan as nested subproblem calls, or the numeric
//! fallback, plus the checking, refinement and limit handling shared with the interpreter.
//!
//! The emitted candidate function mirrors [`Plan::run`](crate::ik::Plan::run) step for step:
//! a branching step becomes a `for` loop over its roots, a `let` step a binding, and the
//! innermost block pushes one candidate. Each solved angle is a `Root` carrying its sine and
//! cosine, so rotations by solved joints cost no further trigonometry. Vector expressions are
//! written out component by component with constants folded exactly ([`fold`]), and the
//! subproblems are called with their folded terms (`Sp1Terms`, `Sp4Terms`): a rotation about
//! a coordinate axis is a plane rotation, and the zero entries of constant axes cost nothing.
//!
//! The terms go in as one struct literal rather than as positional arguments, for clippy:
//! its type-certainty analysis (`clippy_utils::ty::type_certainty`) walks the argument
//! expressions of a call, and over the positional calls of a calibrated robot's IK (few
//! constants fold away) it took more than a minute, six for the calibrated UR5e, where the
//! same code with a struct literal, whose type is certain from its path, takes one second.

use super::fold::{self, Sym, SymV};
use super::literal::{denoise, float};
use crate::chain::Chain;
use crate::ik::Analysis;
use crate::ik::geometry::ZeroPose;
use crate::ik::plan::{Plan, ScalarExpr, Step, VecExpr};
use kinc_runtime::__private::search::{OffsetWrist, Search};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use std::cell::{Cell, RefCell};
use std::collections::HashMap;

/// The IK items of a chain's inherent `impl` and its `InverseKinematics` impl.
pub(crate) struct IkItems {
    /// Constants and functions for the inherent `impl` block.
    pub inherent: TokenStream,
    /// The `impl InverseKinematics<N> for ...` block.
    pub trait_impl: TokenStream,
}

/// Emits the IK of `chain` (analysed as `analysis`) for the type `name`.
pub(crate) fn ik_items(chain: &Chain, analysis: &Analysis, name: &Ident) -> IkItems {
    let n = Literal::usize_unsuffixed(chain.dof());
    let rt = quote!(::kinc_runtime);
    let class = analysis.class_id();
    let method = analysis.method();
    let revolute = chain.variables.iter().map(|v| v.is_rotational());
    let task_rows = analysis.task.rows[..].iter().map(|row| {
        let entries = row.iter().map(|x| float(*x));
        quote!([#(#entries),*])
    });
    let task_count = Literal::usize_unsuffixed(analysis.task.count);
    let task_length = float(analysis.task.length);
    let free_doc = match analysis.free {
        Some(f) => format!(
            " The caller gives joint {} (`{}`) as `free`; it is returned unchanged.",
            f + 1,
            crate::escape::line(&chain.variables[f].name)
        ),
        None => String::new(),
    };
    let free_joint = match analysis.free {
        Some(f) => {
            let f = Literal::usize_unsuffixed(f);
            quote!(Some(#f))
        }
        None => quote!(None),
    };
    let (capacity, solve, candidates) = match &analysis.plan {
        Some(plan) => {
            let raw = Literal::usize_unsuffixed(plan.max_solutions().max(1));
            let body = candidate_body(plan, chain, analysis.idealized());
            let free_param = if plan.free.is_some() {
                quote!(free)
            } else {
                quote!(_free)
            };
            let candidates = quote! {
                /// The closed form's candidates for `target`, from the ideal geometry, before the
                /// checks, refinement and limits that `ik` applies (runtime plumbing: private).
                fn ik_candidates(target: &[[f64; 4]; 4], #free_param: f64, out: &mut #rt::__private::Candidates<#n, #raw>) {
                    #body
                }
            };
            (raw.clone(), finish_candidates(&n, &raw), candidates)
        }
        None if analysis.search.is_some() => {
            let table = analysis.search.as_ref().map(search_table);
            let (free_param, free_value) = if analysis.free.is_some() {
                (quote!(free), quote!(free))
            } else {
                (quote!(_free), quote!(0.0))
            };
            let raw = Literal::usize_unsuffixed(crate::ik::SEARCH_CANDIDATES);
            let candidates = quote! {
                /// The search solver's constant table: the idealized geometry it solves.
                const SEARCH: #rt::__private::search::OffsetWrist = #table;

                /// The search's candidates for `target`, from the ideal geometry, before the
                /// checks, refinement and limits that `ik` applies (runtime plumbing: private).
                fn ik_candidates(target: &[[f64; 4]; 4], #free_param: f64, out: &mut #rt::__private::Candidates<#n, #raw>) {
                    #rt::__private::search::offset_wrist(&Self::SEARCH, target, #free_value, out);
                }
            };
            (raw.clone(), finish_candidates(&n, &raw), candidates)
        }
        None => {
            let seeds = crate::ik::NUMERIC_SEEDS;
            let count = Literal::usize_unsuffixed(seeds);
            // Computed at compile time from the limits (a nested constant cannot name `Self`).
            let solve = quote! {
                const SEEDS: [[f64; #n]; #count] = #rt::__private::seeds(&#name::LOWER, &#name::UPPER, &#name::REVOLUTE);
                let _ = free;
                let mut out = #rt::ik::Solutions::new();
                #rt::__private::numeric::<#n, #count, _, _>(target, &exact, &SEEDS, &mut out);
                out
            };
            (Literal::usize_unsuffixed(seeds), solve, TokenStream::new())
        }
    };
    let reason = analysis.reason.clone().unwrap_or_default();
    let relations = analysis.relations.join("; ");
    let class_doc = format!(" IK class of this chain: `{class}` ({method}).");
    let with_free = analysis.free.is_some();
    let idealized = analysis.idealized();
    let (ik_signature, ik_call, nearest_signature, nearest_call) = if with_free {
        (
            quote!(pose: &#rt::nalgebra::Isometry3<f64>, free: f64),
            quote!(Self::ik_matrix(&#rt::matrix_from_isometry(pose), free)),
            quote!(pose: &#rt::nalgebra::Isometry3<f64>, free: f64, seed: &[f64; #n]),
            quote!(Self::ik(pose, free)),
        )
    } else {
        (
            quote!(pose: &#rt::nalgebra::Isometry3<f64>),
            quote!(Self::ik_matrix(&#rt::matrix_from_isometry(pose))),
            quote!(pose: &#rt::nalgebra::Isometry3<f64>, seed: &[f64; #n]),
            quote!(Self::ik(pose)),
        )
    };
    let (matrix_signature, free_binding, trait_call) = if with_free {
        (
            quote!(target: &[[f64; 4]; 4], free: f64),
            quote!(),
            quote!(Self::ik(pose, free)),
        )
    } else {
        (
            quote!(target: &[[f64; 4]; 4]),
            quote!(let free = 0.0;),
            quote!({
                let _ = free;
                Self::ik(pose)
            }),
        )
    };
    let ik_doc = format!(
        " Every distinct solution for the tip pose, each joint within its limits (revolute joints at the `θ + 2πk` nearest `(-π, π]` that fits; see `variants` for the others), checked on the exact model.{free_doc}"
    );
    let inherent = quote! {
        #[doc = #class_doc]
        pub const IK_CLASS: &'static str = #class;
        /// `closed-form`, `search` or `numeric`.
        pub const IK_METHOD: &'static str = #method;
        /// The axis relations that decided the IK class (empty for numeric chains).
        pub const IK_RELATIONS: &'static str = #relations;
        /// Why the chain has no closed form (empty when it has one).
        pub const IK_REASON: &'static str = #reason;
        /// The most solutions `ik` can return.
        pub const IK_CAPACITY: usize = #capacity;
        /// The joint given by the caller (7-DOF arms), if any.
        pub const FREE_JOINT: Option<usize> = #free_joint;
        /// Which joints are angles.
        pub const REVOLUTE: [bool; #n] = [#(#revolute),*];
        /// The pose components IK constrains, as rows over `[Δp; Δω]` in the base frame, and
        /// the chain's size that position errors are measured against.
        pub const TASK: #rt::ik::Task = #rt::ik::Task { rows: [#(#task_rows),*], count: #task_count, length: #task_length };

        #[doc = #ik_doc]
        pub fn ik(#ik_signature) -> #rt::ik::Solutions<#n, #capacity> {
            #ik_call
        }

        /// `ik` for a target given as a 4×4 row-major homogeneous matrix.
        pub fn ik_matrix(#matrix_signature) -> #rt::ik::Solutions<#n, #capacity> {
            #free_binding
            let exact = #rt::__private::ExactChain {
                fk: Self::fk_matrix,
                jacobian: Self::jacobian,
                task: &Self::TASK,
                lower: &Self::LOWER,
                upper: &Self::UPPER,
                revolute: &Self::REVOLUTE,
                hold: Self::FREE_JOINT,
                idealized: #idealized,
                fk_sincos: Some(Self::fk_matrix_sc),
            };
            #solve
        }

        /// The solutions ordered by distance to `seed`, each revolute joint moved to the
        /// `θ + 2πk` nearest the seed within its limits.
        pub fn ik_nearest(#nearest_signature) -> #rt::ik::Solutions<#n, #capacity> {
            let mut solutions = #nearest_call;
            for q in solutions.as_mut_slice() {
                *q = #rt::ik::nearest_variant(q, seed, &Self::LOWER, &Self::UPPER, &Self::REVOLUTE);
            }
            solutions.sort_by_distance(seed);
            solutions
        }

        /// Every `θ + 2πk` variant of a solution that lies within the joint limits.
        pub fn variants(q: &[f64; #n]) -> #rt::ik::Variants<#n> {
            #rt::ik::Variants::new(q, &Self::LOWER, &Self::UPPER, &Self::REVOLUTE)
        }

        #candidates
    };
    let candidates_impl = if analysis.plan.is_some() || analysis.search.is_some() {
        quote! {
            fn candidates(target: &[[f64; 4]; 4], free: f64, out: &mut dyn #rt::ik::Sink<#n>) {
                let mut raw = #rt::__private::Candidates::<#n, #capacity>::new();
                Self::ik_candidates(target, free, &mut raw);
                for (q, _, _, singular) in raw.iter() {
                    out.push(*q, singular);
                }
            }
        }
    } else {
        TokenStream::new()
    };
    let trait_impl = quote! {
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        impl #rt::InverseKinematics<#n> for #name {
            const IK_CLASS: &'static str = Self::IK_CLASS;
            const FREE_JOINT: Option<usize> = Self::FREE_JOINT;
            const REVOLUTE: [bool; #n] = Self::REVOLUTE;
            const TASK: #rt::ik::Task = Self::TASK;
            type Solutions = #rt::ik::Solutions<#n, #capacity>;

            fn ik_with(pose: &#rt::nalgebra::Isometry3<f64>, free: f64) -> Self::Solutions {
                #trait_call
            }

            #candidates_impl
        }
    };
    IkItems {
        inherent,
        trait_impl,
    }
}

/// The search solver's constant table as a Rust expression.
fn search_table(table: &OffsetWrist) -> TokenStream {
    let v = |a: &[f64; 3]| {
        let [x, y, z] = a.map(float);
        quote!([#x, #y, #z])
    };
    let h = table.poe.h.iter().map(v);
    let p = table.poe.p.iter().map(v);
    let r = table.poe.tip_rotation.iter().map(v);
    let (wrist, shoulder) = (v(&table.wrist), v(&table.shoulder));
    let search = match table.search {
        Search::First => quote!(First),
        Search::Fourth => quote!(Fourth),
    };
    let invert = table.invert_target;
    let given = match &table.given {
        Some(joint) => {
            let (axis, point) = (v(&joint.axis), v(&joint.point));
            let before = Literal::usize_unsuffixed(joint.before);
            let (variable, sign) = (
                Literal::usize_unsuffixed(joint.output.0),
                float(joint.output.1),
            );
            quote! {
                Some(::kinc_runtime::__private::search::GivenJoint {
                    axis: #axis,
                    point: #point,
                    before: #before,
                    output: (#variable, #sign),
                })
            }
        }
        None => quote!(None),
    };
    let outputs = table.outputs.iter().map(|(variable, sign)| {
        let (variable, sign) = (Literal::usize_unsuffixed(*variable), float(*sign));
        quote!((#variable, #sign))
    });
    quote! {
        ::kinc_runtime::__private::search::OffsetWrist {
            poe: ::kinc_runtime::poe::Poe6 {
                h: [#(#h),*],
                p: [#(#p),*],
                tip_rotation: [#(#r),*],
            },
            wrist: #wrist,
            shoulder: #shoulder,
            search: ::kinc_runtime::__private::search::Search::#search,
            invert_target: #invert,
            outputs: [#(#outputs),*],
            given: #given,
        }
    }
}

/// The body of `ik_matrix` for chains with candidates (closed form or search): the
/// candidates into a container of capacity `raw`, then the shared checks and limits.
fn finish_candidates(n: &Literal, raw: &Literal) -> TokenStream {
    let rt = quote!(::kinc_runtime);
    quote! {
        let mut raw = #rt::__private::Candidates::<#n, #raw>::new();
        Self::ik_candidates(target, free, &mut raw);
        let mut out = #rt::ik::Solutions::new();
        #rt::__private::finish(&raw, target, &exact, &mut out);
        out
    }
}

/// The body of `ik_candidates`: the target, the free joint, then the steps. For a plan over
/// an `idealized` geometry, a subproblem 1 whose angle is uncertain tries representatives too.
fn candidate_body(plan: &Plan, chain: &Chain, idealized: bool) -> TokenStream {
    let emitter = Emitter {
        plan,
        idealized,
        names: Names::of(plan, chain),
        temporaries: Cell::new(0),
        bound: RefCell::new(HashMap::new()),
        registers: RefCell::new(vec![None; plan.registers]),
        uses_vectors: Cell::new(false),
        // Lengths in the plan are at most the chain's reach; directions at most 1.
        scale: ZeroPose::of(chain).map_or(1.0, |zero| zero.reach().max(1.0)),
    };
    let uses = Uses::of(plan);
    let rotation = match (uses.rotation, plan.invert_target) {
        (false, _) => TokenStream::new(),
        (true, false) => quote! {
            let r = [
                [target[0][0], target[0][1], target[0][2]],
                [target[1][0], target[1][1], target[1][2]],
                [target[2][0], target[2][1], target[2][2]],
            ];
        },
        (true, true) => quote! {
            // The plan solves the reversed chain, whose target is the inverse pose.
            let r = [
                [target[0][0], target[1][0], target[2][0]],
                [target[0][1], target[1][1], target[2][1]],
                [target[0][2], target[1][2], target[2][2]],
            ];
        },
    };
    let position = match (uses.position, plan.invert_target) {
        (false, _) => TokenStream::new(),
        (true, false) => quote!(let p = [target[0][3], target[1][3], target[2][3]];),
        (true, true) => quote! {
            let p = [
                -(target[0][0] * target[0][3] + target[1][0] * target[1][3] + target[2][0] * target[2][3]),
                -(target[0][1] * target[0][3] + target[1][1] * target[1][3] + target[2][1] * target[2][3]),
                -(target[0][2] * target[0][3] + target[1][2] * target[1][3] + target[2][2] * target[2][3]),
            ];
        },
    };
    let free = match plan.free {
        Some(f) => {
            let th = emitter.theta(f.theta);
            let value = if f.sign < 0.0 {
                quote!(-free)
            } else {
                quote!(free)
            };
            quote!(let #th = sp::Root::angle(#value);)
        }
        None => TokenStream::new(),
    };
    let steps = emitter.steps(0);
    let nalgebra = if emitter.uses_vectors.get() {
        quote!(
            use ::kinc_runtime::nalgebra as na;
        )
    } else {
        TokenStream::new()
    };
    quote! {
        #nalgebra
        use ::kinc_runtime::__private::subproblem as sp;
        #rotation
        #position
        #free
        let singular = false;
        #steps
    }
}

/// Which parts of the target a plan reads.
struct Uses {
    rotation: bool,
    position: bool,
}

impl Uses {
    fn of(plan: &Plan) -> Uses {
        let mut uses = Uses {
            rotation: false,
            position: false,
        };
        for step in &plan.steps {
            step.visit(&mut |v| match v {
                VecExpr::TargetRotate(_) | VecExpr::TargetUnrotate(_) => uses.rotation = true,
                VecExpr::TargetPosition => uses.position = true,
                _ => {}
            });
        }
        uses
    }
}

/// How each θ register is named in generated code: `j3` for the displacement of joint 3
/// (a `Root`), `aux7` for an auxiliary angle.
struct Names {
    idents: Vec<Ident>,
    labels: Vec<String>,
}

impl Names {
    fn of(plan: &Plan, chain: &Chain) -> Names {
        let mut idents: Vec<Ident> = (0..plan.thetas)
            .map(|i| format_ident!("aux{}", i))
            .collect();
        let mut labels: Vec<String> = vec!["an auxiliary angle".to_string(); plan.thetas];
        for (variable, output) in plan.outputs.iter().enumerate() {
            if let (Some(ident), Some(label)) =
                (idents.get_mut(output.theta), labels.get_mut(output.theta))
            {
                *ident = format_ident!("j{}", variable + 1);
                *label = format!(
                    "joint {} ({})",
                    variable + 1,
                    chain.variables[variable].name
                );
            }
        }
        Names { idents, labels }
    }
}

fn register(i: usize) -> Ident {
    format_ident!("v{}", i)
}

/// Emits a plan's steps and expressions, component by component with constants folded
/// ([`fold`]): intermediate values are bound to `let` temporaries (`t1`, `t2`, …) where they
/// are used more than once, vector registers to arrays (`v0`, …).
struct Emitter<'a> {
    plan: &'a Plan,
    /// Whether the plan solves an idealized geometry ([`Analysis::idealized`]).
    idealized: bool,
    names: Names,
    /// Temporaries named so far.
    temporaries: Cell<usize>,
    /// The temporary bound to each expression (by its text).
    bound: RefCell<HashMap<String, Ident>>,
    /// The components of each vector register, once bound.
    registers: RefCell<Vec<Option<SymV>>>,
    /// Whether some call takes `na::Vector3` arguments.
    uses_vectors: Cell<bool>,
    /// The scale of the plan's constants, for [`denoise`]: the larger of 1 and the reach.
    scale: f64,
}

impl Emitter<'_> {
    fn theta(&self, i: usize) -> Ident {
        self.names
            .idents
            .get(i)
            .cloned()
            .unwrap_or_else(|| format_ident!("aux{}", i))
    }

    fn label(&self, i: usize) -> &str {
        self.names.labels.get(i).map_or("an angle", String::as_str)
    }

    /// Steps `index..` as nested code.
    fn steps(&self, index: usize) -> TokenStream {
        let Some(step) = self.plan.steps.get(index) else {
            // q = ±θ, so sin q = ±sin θ and cos q = cos θ.
            let signed = |field: TokenStream, negate: bool| -> Vec<TokenStream> {
                self.plan
                    .outputs
                    .iter()
                    .map(|o| {
                        let th = self.theta(o.theta);
                        if o.sign == 1.0 || !negate {
                            quote!(#th.#field)
                        } else {
                            quote!(-#th.#field)
                        }
                    })
                    .collect()
            };
            let (q, sin, cos) = (
                signed(quote!(value), true),
                signed(quote!(sin), true),
                signed(quote!(cos), false),
            );
            return quote! {
                out.push([#(#q),*], [#(#sin),*], [#(#cos),*], singular);
            };
        };
        // The rest is emitted after this step's own code, so that temporaries are numbered in
        // order and registers are known to the steps that read them.
        let rest = || self.steps(index + 1);
        let label = self.describe(step);
        let comment = super::comment(&label);
        let mut pre = Vec::new();
        match step {
            Step::Let { reg, value } => {
                let value = self.vector(value, &mut pre);
                let bound = if value.iter().all(Sym::is_simple) {
                    value
                } else {
                    let name = register(*reg);
                    let entries = value.iter().map(Sym::tokens);
                    pre.push(quote!(let #name = [#(#entries),*];));
                    std::array::from_fn(|i| match &value[i] {
                        Sym::Const(x) => Sym::Const(*x),
                        _ => {
                            let i = Literal::usize_unsuffixed(i);
                            Sym::name(quote!(#name[#i]))
                        }
                    })
                };
                if let Some(slot) = self.registers.borrow_mut().get_mut(*reg) {
                    *slot = Some(bound);
                }
                let rest = rest();
                quote! { #(#pre)* #rest }
            }
            Step::Sp1 {
                theta: t,
                p1,
                p2,
                k,
            } => {
                let th = self.theta(*t);
                let call = self.sp1(p1, p2, k, &mut pre);
                if self.idealized {
                    // The ideal model's angle may be the calibration's noise near a
                    // singularity: the root, then representatives, until one reaches the tip.
                    return branch(&comment, &pre, call, &th, &rest());
                }
                // On the exact geometry the one root is accurate, however near a singularity.
                let rest = rest();
                quote! {
                    #comment
                    #(#pre)*
                    let roots = #call;
                    let #th = roots.single();
                    let singular = singular || roots.singular;
                    #rest
                }
            }
            Step::Sp2 {
                theta: [a, b],
                p1,
                p2,
                k1,
                k2,
            } => {
                let (ta, tb) = (self.theta(*a), self.theta(*b));
                let [p1, p2, k1, k2] = [p1, p2, k1, k2].map(|v| self.vector_argument(v, &mut pre));
                let rest = rest();
                quote! {
                    #comment
                    #(#pre)*
                    let pairs = sp::sp2(&#p1, &#p2, &#k1, &#k2);
                    for &[#ta, #tb] in pairs.as_slice() {
                        let singular = singular || pairs.singular;
                        #rest
                    }
                }
            }
            Step::Sp3 {
                theta: t,
                p1,
                p2,
                k,
                d,
            } => {
                // ‖R p1 − p2‖ = d  ⇔  p2ᵀ R p1 = ½(‖p1‖² + ‖p2‖² − d²): subproblem 4.
                let p1 = self.bound_vector(p1, &mut pre);
                let p2 = self.bound_vector(p2, &mut pre);
                // d² straight from the vector when d is a distance: no square root.
                let d_squared = match d {
                    ScalarExpr::Norm(v) => fold::norm_squared(&self.bound_vector(v, &mut pre)),
                    d => {
                        let d = self.bound_scalar(d, &mut pre);
                        fold::mul(d.clone(), d)
                    }
                };
                let sizes = fold::add(fold::norm_squared(&p1), fold::norm_squared(&p2));
                let rhs = fold::mul(Sym::Const(0.5), fold::sub(sizes, d_squared));
                let rhs = self.bind(rhs, &mut pre);
                let k = self.bound_vector(k, &mut pre);
                let call = self.sp4_call(&p2, &p1, &k, rhs, &mut pre);
                branch(&comment, &pre, call, &self.theta(*t), &rest())
            }
            Step::Sp4 {
                theta: t,
                h,
                p,
                k,
                d,
            } => {
                let h = self.bound_vector(h, &mut pre);
                let p = self.bound_vector(p, &mut pre);
                let k = self.bound_vector(k, &mut pre);
                let d = self.bound_scalar(d, &mut pre);
                let call = self.sp4_call(&h, &p, &k, d, &mut pre);
                branch(&comment, &pre, call, &self.theta(*t), &rest())
            }
            Step::LineSphere { theta: t, a, h, d } => {
                let (a, h) = (
                    self.vector_argument(a, &mut pre),
                    self.vector_argument(h, &mut pre),
                );
                let d = self.scalar(d, &mut pre).tokens();
                branch(
                    &comment,
                    &pre,
                    quote!(sp::line_sphere(&#a, &#h, #d)),
                    &self.theta(*t),
                    &rest(),
                )
            }
            Step::Assign {
                theta: t,
                value,
                angle,
            } => {
                let th = self.theta(*t);
                let root = match (angle, value.angle_sum()) {
                    (true, Some(terms)) => {
                        // Σ ±θ by the angle-addition formulas: no trigonometry.
                        let mut sum: Option<TokenStream> = None;
                        for (positive, term) in terms {
                            let r = self.theta(term);
                            sum = Some(match (sum, positive) {
                                (None, true) => quote!(#r),
                                (None, false) => quote!((-#r)),
                                (Some(s), true) => quote!(#s.plus(#r)),
                                (Some(s), false) => quote!(#s.minus(#r)),
                            });
                        }
                        sum.unwrap_or_else(|| quote!(sp::Root::ZERO))
                    }
                    (true, None) => {
                        let value = self.scalar(value, &mut pre).tokens();
                        quote!(sp::Root::angle(sp::wrap(#value)))
                    }
                    (false, _) => {
                        let value = self.scalar(value, &mut pre).tokens();
                        quote!(sp::Root::length(#value))
                    }
                };
                let rest = rest();
                quote! {
                    #comment
                    #(#pre)*
                    let #th = #root;
                    #rest
                }
            }
        }
    }

    /// Subproblem 1 from its folded terms (see `Sp1Terms`).
    fn sp1(
        &self,
        p1: &VecExpr,
        p2: &VecExpr,
        k: &VecExpr,
        pre: &mut Vec<TokenStream>,
    ) -> TokenStream {
        let k = self.bound_vector(k, pre);
        let p1 = self.bound_vector(p1, pre);
        let p2 = self.bound_vector(p2, pre);
        let a = fold::reject(&k, p1.clone(), &mut |x| self.bind(x, pre));
        let a = self.bind_vector(a, pre);
        let b = fold::reject(&k, p2.clone(), &mut |x| self.bind(x, pre));
        let b = self.bind_vector(b, pre);
        let [aa, bb, size, ab, kab] = [
            fold::norm_squared(&a),
            fold::norm_squared(&b),
            fold::max(fold::norm_squared(&p1), fold::norm_squared(&p2)),
            fold::dot(&a, &b),
            fold::dot(&k, &fold::cross(&a, &b)),
        ]
        .map(|t| t.tokens());
        quote!(sp::sp1_terms(sp::Sp1Terms { aa: #aa, bb: #bb, size: #size, ab: #ab, kab: #kab }))
    }

    /// Subproblem 4, `hᵀ R(k, θ) p = d`, from its folded terms (see `Sp4Terms`).
    fn sp4_call(
        &self,
        h: &SymV,
        p: &SymV,
        k: &SymV,
        d: Sym,
        pre: &mut Vec<TokenStream>,
    ) -> TokenStream {
        let hk = fold::dot(h, k);
        // With h ⟂ k (often exactly, in the folded constants) k·p drops out: not bound.
        let (a, c_term) = if hk.constant() == Some(0.0) {
            (fold::dot(h, p), Sym::Const(0.0))
        } else {
            let kp = self.bind(fold::dot(k, p), pre);
            let a = fold::dot(h, &fold::reject(k, p.clone(), &mut |x| self.bind(x, pre)));
            (a, fold::mul(hk, kp))
        };
        let b = fold::dot(h, &fold::cross(k, p));
        let scale = fold::add(
            fold::sqrt(fold::mul(fold::norm_squared(h), fold::norm_squared(p))),
            fold::abs(d.clone()),
        );
        let rhs = fold::sub(d, c_term);
        let [a, b, rhs, scale] = [a, b, rhs, scale].map(|t| t.tokens());
        quote!(sp::sp4_terms(sp::Sp4Terms { a: #a, b: #b, rhs: #rhs, scale: #scale }))
    }

    /// A one-line description of a step for the generated comment.
    fn describe(&self, step: &Step) -> String {
        match step {
            Step::Sp1 { theta, .. } => format!(
                "{}: subproblem 1 (rotate one known vector onto another)",
                self.label(*theta)
            ),
            Step::Sp2 { theta: [a, b], .. } => {
                format!(
                    "{} and {}: subproblem 2 (two rotations onto a common vector)",
                    self.label(*a),
                    self.label(*b)
                )
            }
            Step::Sp3 { theta, .. } => format!(
                "{}: subproblem 3 (a rotation to a given distance), as subproblem 4",
                self.label(*theta)
            ),
            Step::Sp4 { theta, .. } => format!(
                "{}: subproblem 4 (a rotation to a given projection)",
                self.label(*theta)
            ),
            Step::LineSphere { theta, .. } => format!(
                "{}: a slide to a given distance (line meets sphere)",
                self.label(*theta)
            ),
            Step::Assign { theta, .. } => {
                format!("{}: from the angles solved so far", self.label(*theta))
            }
            Step::Let { .. } => String::new(),
        }
    }

    /// Binds `value` to a fresh temporary unless it is a constant or a name.
    fn bind(&self, value: Sym, pre: &mut Vec<TokenStream>) -> Sym {
        match value {
            simple if simple.is_simple() => simple,
            // Keep the sign outside, where it can become a subtraction.
            Sym::Neg(inner) => fold::neg(self.bind(*inner, pre)),
            value => {
                let tokens = value.tokens();
                let key = tokens.to_string();
                // Every temporary is in scope for all later code (each step nests the rest).
                if let Some(name) = self.bound.borrow().get(&key) {
                    return Sym::name(quote!(#name));
                }
                let n = self.temporaries.get() + 1;
                self.temporaries.set(n);
                let name = format_ident!("t{}", n);
                pre.push(quote!(let #name = #tokens;));
                self.bound.borrow_mut().insert(key, name.clone());
                Sym::name(quote!(#name))
            }
        }
    }

    fn bind_vector(&self, v: SymV, pre: &mut Vec<TokenStream>) -> SymV {
        v.map(|x| self.bind(x, pre))
    }

    fn bound_vector(&self, v: &VecExpr, pre: &mut Vec<TokenStream>) -> SymV {
        let v = self.vector(v, pre);
        self.bind_vector(v, pre)
    }

    fn bound_scalar(&self, s: &ScalarExpr, pre: &mut Vec<TokenStream>) -> Sym {
        let s = self.scalar(s, pre);
        self.bind(s, pre)
    }

    /// A vector as a `na::Vector3` argument.
    fn vector_argument(&self, v: &VecExpr, pre: &mut Vec<TokenStream>) -> TokenStream {
        self.uses_vectors.set(true);
        fold::vector_tokens(&self.bound_vector(v, pre))
    }

    /// The components of a vector expression; operands used more than once are bound first.
    fn vector(&self, v: &VecExpr, pre: &mut Vec<TokenStream>) -> SymV {
        let index = |i: usize| Literal::usize_unsuffixed(i);
        match v {
            VecExpr::Const(x) => fold::constant([x.x, x.y, x.z].map(|c| denoise(c, self.scale))),
            VecExpr::TargetPosition => std::array::from_fn(|i| {
                let i = index(i);
                Sym::name(quote!(p[#i]))
            }),
            VecExpr::TargetRotate(v) => {
                let v = self.bound_vector(v, pre);
                std::array::from_fn(|i| {
                    let row: SymV = std::array::from_fn(|j| {
                        let (i, j) = (index(i), index(j));
                        Sym::name(quote!(r[#i][#j]))
                    });
                    fold::dot(&row, &v)
                })
            }
            VecExpr::TargetUnrotate(v) => {
                let v = self.bound_vector(v, pre);
                std::array::from_fn(|i| {
                    let column: SymV = std::array::from_fn(|j| {
                        let (i, j) = (index(i), index(j));
                        Sym::name(quote!(r[#j][#i]))
                    });
                    fold::dot(&column, &v)
                })
            }
            VecExpr::MatMul(m, v) => {
                let v = self.bound_vector(v, pre);
                let rows = std::array::from_fn(|i| {
                    [m[(i, 0)], m[(i, 1)], m[(i, 2)]].map(|c| denoise(c, 1.0))
                });
                fold::mat_mul(rows, &v)
            }
            VecExpr::Joint {
                axis,
                theta: t,
                inverse,
                v,
            } => {
                let th = self.theta(*t);
                let axis = self.bound_vector(axis, pre);
                let v = self.bound_vector(v, pre);
                let sin = Sym::name(quote!(#th.sin));
                let sin = if *inverse { fold::neg(sin) } else { sin };
                let cos = Sym::name(quote!(#th.cos));
                fold::rotate(&axis, &sin, &cos, &v, &mut |x| self.bind(x, pre))
            }
            VecExpr::Add(a, b) => fold::vadd(self.vector(a, pre), self.vector(b, pre)),
            VecExpr::Sub(a, b) => fold::vsub(self.vector(a, pre), self.vector(b, pre)),
            VecExpr::Scaled(s, v) => {
                let s = self.bound_scalar(s, pre);
                fold::scale(&s, self.vector(v, pre))
            }
            VecExpr::Reg(i) => self
                .registers
                .borrow()
                .get(*i)
                .cloned()
                .flatten()
                .unwrap_or_else(|| {
                    let name = register(*i);
                    std::array::from_fn(|c| {
                        let c = index(c);
                        Sym::name(quote!(#name[#c]))
                    })
                }),
        }
    }

    /// A scalar expression, folded.
    fn scalar(&self, s: &ScalarExpr, pre: &mut Vec<TokenStream>) -> Sym {
        match s {
            ScalarExpr::Const(x) => Sym::Const(denoise(*x, self.scale)),
            ScalarExpr::Dot(a, b) => {
                let (a, b) = (self.vector(a, pre), self.vector(b, pre));
                fold::dot(&a, &b)
            }
            ScalarExpr::Norm(v) => {
                let v = self.bound_vector(v, pre);
                let nonzero: Vec<&Sym> = v
                    .iter()
                    .filter(|x| !matches!(x, Sym::Const(c) if *c == 0.0))
                    .collect();
                match nonzero.as_slice() {
                    [only] => fold::abs((*only).clone()),
                    _ => fold::sqrt(fold::norm_squared(&v)),
                }
            }
            ScalarExpr::Theta(t) => {
                let th = self.theta(*t);
                Sym::name(quote!(#th.value))
            }
            ScalarExpr::Add(a, b) => fold::add(self.scalar(a, pre), self.scalar(b, pre)),
            ScalarExpr::Sub(a, b) => fold::sub(self.scalar(a, pre), self.scalar(b, pre)),
            ScalarExpr::Times(k, a) => fold::mul(Sym::Const(*k), self.scalar(a, pre)),
        }
    }
}

fn branch(
    comment: &TokenStream,
    pre: &[TokenStream],
    call: TokenStream,
    th: &Ident,
    rest: &TokenStream,
) -> TokenStream {
    // Named after the angle: the loops nest, and each compares with its own count.
    let before = format_ident!("{th}_before");
    quote! {
        #comment
        #(#pre)*
        let roots = #call;
        let #before = out.len();
        for #th in roots.iter() {
            // Every angle solves this step, or its one angle is uncertain: one representative
            // that reaches the tip. (Checked first, before `rest` shadows `roots` with the next
            // step's.)
            if roots.first_reaching_only() && out.len() > #before {
                break;
            }
            let singular = singular || roots.singular;
            #rest
        }
    }
}
