//! Emits a chain's inverse kinematics: its IK plan as nested subproblem calls, or the numeric
//! fallback, plus the checking, refinement and limit handling shared with the interpreter.
//!
//! The emitted candidate function mirrors [`Plan::run`](crate::ik::Plan::run) step for step:
//! a branching step becomes a `for` loop over its roots, a `let` step a binding, and the
//! innermost block pushes one candidate. Each solved angle is a `Root` carrying its sine and
//! cosine, so rotations by solved joints cost no further trigonometry.

use super::rust::float;
use crate::chain::Chain;
use crate::ik::Analysis;
use crate::ik::plan::{Plan, S, Step, V};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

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
    let free_doc = match analysis.free {
        Some(f) => format!(
            " The caller gives joint {} (`{}`) as `free`; it is returned unchanged.",
            f + 1,
            chain.variables[f].name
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
            let body = candidate_body(plan, chain);
            let free_param = if plan.free.is_some() {
                quote!(free)
            } else {
                quote!(_free)
            };
            let candidates = quote! {
                /// The closed form's candidates for `target`, from the ideal geometry, before the
                /// checks, refinement and limits that `ik` applies.
                pub fn ik_candidates(target: &[[f64; 4]; 4], #free_param: f64, out: &mut #rt::ik::Candidates<#n, #raw>) {
                    #body
                }
            };
            let solve = quote! {
                let mut raw = #rt::ik::Candidates::<#n, #raw>::new();
                Self::ik_candidates(target, free, &mut raw);
                let mut out = #rt::ik::Solutions::new();
                #rt::ik::finish(&raw, target, &model, &mut out);
                out
            };
            (raw, solve, candidates)
        }
        None => {
            let seeds = crate::ik::NUMERIC_SEEDS;
            let seed_values = numeric_seeds(chain);
            let count = Literal::usize_unsuffixed(seeds);
            let solve = quote! {
                const SEEDS: [[f64; #n]; #count] = [#(#seed_values),*];
                let _ = free;
                let mut out = #rt::ik::Solutions::new();
                #rt::ik::numeric::<#n, #count, _, _>(target, &model, &SEEDS, &mut out);
                out
            };
            (Literal::usize_unsuffixed(seeds), solve, TokenStream::new())
        }
    };
    let reason = analysis.reason.clone().unwrap_or_default();
    let relations = analysis.relations.join("; ");
    let class_doc = format!(" IK class of this chain: `{class}` ({method}).");
    let with_free = analysis.free.is_some();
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
        /// `closed-form` or `numeric`.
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
        /// The pose components IK constrains, as rows over `[Δp; Δω]` in the base frame.
        pub const TASK: #rt::ik::Task = #rt::ik::Task { rows: [#(#task_rows),*], count: #task_count };

        #[doc = #ik_doc]
        pub fn ik(#ik_signature) -> #rt::ik::Solutions<#n, #capacity> {
            #ik_call
        }

        /// `ik` for a target given as a 4×4 row-major homogeneous matrix.
        pub fn ik_matrix(#matrix_signature) -> #rt::ik::Solutions<#n, #capacity> {
            #free_binding
            let model = #rt::ik::Model {
                fk: Self::fk_matrix,
                jacobian: Self::jacobian,
                task: &Self::TASK,
                lower: &Self::LOWER,
                upper: &Self::UPPER,
                revolute: &Self::REVOLUTE,
                hold: Self::FREE_JOINT,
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
    let candidates_impl = if analysis.plan.is_some() {
        quote! {
            fn candidates(target: &[[f64; 4]; 4], free: f64, out: &mut dyn #rt::ik::Sink<#n>) {
                let mut raw = #rt::ik::Candidates::<#n, #capacity>::new();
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

/// The numeric restart seeds as array literals.
fn numeric_seeds(chain: &Chain) -> Vec<TokenStream> {
    let lower: Vec<f64> = chain
        .variables
        .iter()
        .map(|v| v.lower.unwrap_or(f64::NEG_INFINITY))
        .collect();
    let upper: Vec<f64> = chain
        .variables
        .iter()
        .map(|v| v.upper.unwrap_or(f64::INFINITY))
        .collect();
    let revolute: Vec<bool> = chain.variables.iter().map(|v| v.is_rotational()).collect();
    crate::ik::numeric_seeds(&lower, &upper, &revolute)
        .iter()
        .map(|seed| {
            let values = seed.iter().map(|x| float(*x));
            quote!([#(#values),*])
        })
        .collect()
}

/// The body of `ik_candidates`: the target, the free joint, then the steps.
fn candidate_body(plan: &Plan, chain: &Chain) -> TokenStream {
    let emitter = Emitter {
        plan,
        names: Names::of(plan, chain),
    };
    let target = if plan.invert_target {
        quote! {
            // The plan solves the reversed chain, whose target is the inverse pose.
            let r = na::Matrix3::new(
                target[0][0], target[1][0], target[2][0],
                target[0][1], target[1][1], target[2][1],
                target[0][2], target[1][2], target[2][2],
            );
            let p = -(r * na::Vector3::new(target[0][3], target[1][3], target[2][3]));
        }
    } else {
        quote! {
            let r = na::Matrix3::new(
                target[0][0], target[0][1], target[0][2],
                target[1][0], target[1][1], target[1][2],
                target[2][0], target[2][1], target[2][2],
            );
            let p = na::Vector3::new(target[0][3], target[1][3], target[2][3]);
        }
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
    let uses = Uses::of(plan);
    let target = match (uses.rotation, uses.position) {
        (true, true) => target,
        (false, false) => TokenStream::new(),
        (true, false) => quote! { #target let _ = p; },
        (false, true) => quote! { #target let _ = r; },
    };
    let steps = emitter.steps(0);
    quote! {
        use ::kinc_runtime::nalgebra as na;
        use ::kinc_runtime::subproblem as sp;
        #target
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
                V::TargetRotate(_) | V::TargetUnrotate(_) => uses.rotation = true,
                V::TargetPosition => uses.position = true,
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

/// An emitted expression and whether it can be used as an operand without parentheses.
struct Expr {
    tokens: TokenStream,
    atomic: bool,
}

impl Expr {
    fn atom(tokens: TokenStream) -> Expr {
        Expr {
            tokens,
            atomic: true,
        }
    }

    fn compound(tokens: TokenStream) -> Expr {
        Expr {
            tokens,
            atomic: false,
        }
    }

    /// The tokens, parenthesised unless atomic (for operands, receivers and `&`).
    fn operand(&self) -> TokenStream {
        let t = &self.tokens;
        if self.atomic { t.clone() } else { quote!((#t)) }
    }
}

fn register(i: usize) -> Ident {
    format_ident!("v{}", i)
}

/// Emits a plan's steps and expressions.
struct Emitter<'a> {
    plan: &'a Plan,
    names: Names,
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
        let rest = self.steps(index + 1);
        let label = self.describe(step);
        let comment = quote!(kinc_comment!(#label););
        match step {
            Step::Let { reg, value } => {
                let name = register(*reg);
                let value = self.vector(value);
                quote! { let #name = #value; #rest }
            }
            Step::Sp1 {
                theta: t,
                p1,
                p2,
                k,
            } => {
                let th = self.theta(*t);
                let (p1, p2, k) = (self.vector_ref(p1), self.vector_ref(p2), self.vector_ref(k));
                quote! {
                    #comment
                    let roots = sp::sp1(#p1, #p2, #k);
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
                let (p1, p2) = (self.vector_ref(p1), self.vector_ref(p2));
                let (k1, k2) = (self.vector_ref(k1), self.vector_ref(k2));
                quote! {
                    #comment
                    let pairs = sp::sp2(#p1, #p2, #k1, #k2);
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
                let (p1, p2, k, d) = (
                    self.vector_ref(p1),
                    self.vector_ref(p2),
                    self.vector_ref(k),
                    self.scalar(d),
                );
                branch(
                    &comment,
                    quote!(sp::sp3(#p1, #p2, #k, #d)),
                    &self.theta(*t),
                    &rest,
                )
            }
            Step::Sp4 {
                theta: t,
                h,
                p,
                k,
                d,
            } => {
                let (h, p, k, d) = (
                    self.vector_ref(h),
                    self.vector_ref(p),
                    self.vector_ref(k),
                    self.scalar(d),
                );
                branch(
                    &comment,
                    quote!(sp::sp4(#h, #p, #k, #d)),
                    &self.theta(*t),
                    &rest,
                )
            }
            Step::LineSphere { theta: t, a, h, d } => {
                let (a, h, d) = (self.vector_ref(a), self.vector_ref(h), self.scalar(d));
                branch(
                    &comment,
                    quote!(sp::line_sphere(#a, #h, #d)),
                    &self.theta(*t),
                    &rest,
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
                        let value = self.scalar(value);
                        quote!(sp::Root::angle(sp::wrap(#value)))
                    }
                    (false, _) => {
                        let value = self.scalar(value);
                        quote!(sp::Root::length(#value))
                    }
                };
                quote! {
                    #comment
                    let #th = #root;
                    #rest
                }
            }
        }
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
                "{}: subproblem 3 (a rotation to a given distance)",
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

    /// A vector expression as it stands alone (a `let` value or a function argument).
    fn vector(&self, v: &V) -> TokenStream {
        self.vector_expr(v).tokens
    }

    /// `&v`, parenthesised as needed.
    fn vector_ref(&self, v: &V) -> TokenStream {
        let e = self.vector_expr(v).operand();
        quote!(&#e)
    }

    fn vector_expr(&self, v: &V) -> Expr {
        match v {
            V::Const(x) => {
                let (a, b, c) = (float(x.x), float(x.y), float(x.z));
                Expr::atom(quote!(na::Vector3::new(#a, #b, #c)))
            }
            V::TargetPosition => Expr::atom(quote!(p)),
            V::TargetRotate(v) => {
                let v = self.vector_expr(v).operand();
                Expr::compound(quote!(r * #v))
            }
            V::TargetUnrotate(v) => {
                let v = self.vector_ref(v);
                Expr::atom(quote!(r.tr_mul(#v)))
            }
            V::MatMul(m, v) => {
                let entries = (0..3)
                    .flat_map(|i| (0..3).map(move |j| (i, j)))
                    .map(|(i, j)| float(m[(i, j)]));
                let v = self.vector_expr(v).operand();
                Expr::compound(quote!(na::Matrix3::new(#(#entries),*) * #v))
            }
            V::Joint {
                axis,
                theta: t,
                inverse,
                v,
            } => {
                let th = self.theta(*t);
                let (axis, v) = (self.vector_ref(axis), self.vector_ref(v));
                let sin = if *inverse {
                    quote!(-#th.sin)
                } else {
                    quote!(#th.sin)
                };
                Expr::atom(quote!(sp::rotate_sc(#axis, #sin, #th.cos, #v)))
            }
            V::Add(a, b) => {
                let (a, b) = (self.vector_expr(a).operand(), self.vector_expr(b).operand());
                Expr::compound(quote!(#a + #b))
            }
            V::Sub(a, b) => {
                let (a, b) = (self.vector_expr(a).operand(), self.vector_expr(b).operand());
                Expr::compound(quote!(#a - #b))
            }
            V::Scaled(s, v) => {
                let (s, v) = (self.scalar_expr(s).operand(), self.vector_expr(v).operand());
                Expr::compound(quote!(#v * #s))
            }
            V::Reg(i) => {
                let name = register(*i);
                Expr::atom(quote!(#name))
            }
        }
    }

    /// A scalar expression as it stands alone.
    fn scalar(&self, s: &S) -> TokenStream {
        self.scalar_expr(s).tokens
    }

    fn scalar_expr(&self, s: &S) -> Expr {
        match s {
            S::Const(x) => Expr::atom(float(*x)),
            S::Dot(a, b) => {
                let (a, b) = (self.vector_expr(a).operand(), self.vector_ref(b));
                Expr::atom(quote!(#a.dot(#b)))
            }
            S::Norm(v) => {
                let v = self.vector_expr(v).operand();
                Expr::atom(quote!(#v.norm()))
            }
            S::Theta(t) => {
                let th = self.theta(*t);
                Expr::atom(quote!(#th.value))
            }
            S::Add(a, b) => {
                let (a, b) = (self.scalar_expr(a).operand(), self.scalar_expr(b).operand());
                Expr::compound(quote!(#a + #b))
            }
            S::Sub(a, b) => {
                let (a, b) = (self.scalar_expr(a).operand(), self.scalar_expr(b).operand());
                Expr::compound(quote!(#a - #b))
            }
            S::Times(k, a) if *k == -1.0 => {
                let a = self.scalar_expr(a).operand();
                Expr::compound(quote!(-#a))
            }
            S::Times(k, a) => {
                let (k, a) = (
                    Expr::atom(float(*k)).operand(),
                    self.scalar_expr(a).operand(),
                );
                Expr::compound(quote!(#k * #a))
            }
        }
    }
}

fn branch(comment: &TokenStream, call: TokenStream, th: &Ident, rest: &TokenStream) -> TokenStream {
    quote! {
        #comment
        let roots = #call;
        for &#th in roots.as_slice() {
            let singular = singular || roots.singular;
            #rest
        }
    }
}
