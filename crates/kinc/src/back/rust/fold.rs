//! Scalar arithmetic for generated IK code, with constants folded exactly.
//!
//! The compiler cannot fold `0.0 * x` (it is `-0.0` or NaN for some `x`) or `x + 0.0`, so
//! vector code over constant axes such as `(0, 0, 1)` pays for every zero. Generated IK is
//! therefore written component by component: a [`Sym`] is a constant or an emitted
//! expression, and products with 0 and ±1 vanish here, before any code exists. Expressions
//! keep the grouping of the computation they stand for (`a + (b + c)` is not `a + b + c` in
//! floating point), and negations are carried to where they become subtractions. Constant sums
//! that cancel to rounding noise are zero ([`literal::sum`]).

use super::literal::{self, float};
use proc_macro2::TokenStream;
use quote::quote;

/// Binding strength of an emitted expression, weakest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Precedence {
    /// `a + b`, `a - b`.
    Sum,
    /// `a * b`.
    Product,
    /// `-a`.
    Unary,
    /// A name, literal, index or call.
    Atom,
}

/// A scalar of generated code.
#[derive(Debug, Clone)]
pub(crate) enum Sym {
    /// A constant.
    Const(f64),
    /// A name, an index into one or a field of one (`t3`, `p[0]`, `j1.sin`): cheap to repeat.
    Name(TokenStream),
    /// An expression.
    Code(TokenStream, Precedence),
    /// The negation of an expression (never of a constant or of another negation).
    Neg(Box<Sym>),
}

impl Sym {
    /// A name, index or field (see [`Sym::Name`]).
    pub fn name(tokens: TokenStream) -> Sym {
        Sym::Name(tokens)
    }

    /// A call: binds as tightly as a name, but is not cheap to repeat.
    fn call(tokens: TokenStream) -> Sym {
        Sym::Code(tokens, Precedence::Atom)
    }

    pub(crate) fn constant(&self) -> Option<f64> {
        match self {
            Sym::Const(x) => Some(*x),
            _ => None,
        }
    }

    fn precedence(&self) -> Precedence {
        match self {
            Sym::Const(x) if *x < 0.0 || x.is_sign_negative() => Precedence::Unary,
            Sym::Const(_) | Sym::Name(_) => Precedence::Atom,
            Sym::Code(_, p) => *p,
            Sym::Neg(_) => Precedence::Unary,
        }
    }

    /// Whether the value is a constant or a name, cheap to repeat.
    pub fn is_simple(&self) -> bool {
        matches!(self, Sym::Const(_) | Sym::Name(_))
    }

    /// The expression on its own.
    pub fn tokens(&self) -> TokenStream {
        match self {
            Sym::Const(x) => float(*x),
            Sym::Name(t) | Sym::Code(t, _) => t.clone(),
            Sym::Neg(x) => {
                let inner = x.operand(Precedence::Unary);
                quote!(-#inner)
            }
        }
    }

    /// The expression as an operand that needs at least `level`, parenthesised if weaker.
    pub fn operand(&self, level: Precedence) -> TokenStream {
        let t = self.tokens();
        if self.precedence() < level {
            quote!((#t))
        } else {
            t
        }
    }

    /// The expression as the receiver of a method call.
    fn receiver(&self) -> TokenStream {
        self.operand(Precedence::Atom)
    }
}

/// `-a`.
pub(crate) fn neg(a: Sym) -> Sym {
    match a {
        Sym::Const(x) => Sym::Const(-x),
        Sym::Neg(x) => *x,
        code => Sym::Neg(Box::new(code)),
    }
}

fn binary(a: &Sym, op: TokenStream, b: &Sym, level: Precedence) -> Sym {
    // Left-associative: the left operand may be as weak as the operator, the right not.
    let left = a.operand(level);
    let right = match level {
        Precedence::Sum => b.operand(Precedence::Product),
        _ => b.operand(Precedence::Unary),
    };
    Sym::Code(quote!(#left #op #right), level)
}

/// `a + b`.
pub(crate) fn add(a: Sym, b: Sym) -> Sym {
    match (a.constant(), b.constant()) {
        (Some(x), Some(y)) => Sym::Const(literal::sum(x, y)),
        (Some(0.0), _) => b,
        (_, Some(0.0)) => a,
        (_, Some(y)) if y < 0.0 => sub(a, Sym::Const(-y)),
        _ => match (a, b) {
            // a + (−b) = a − b and (−a) + b = b − a, exactly.
            (a, Sym::Neg(b)) => sub(a, *b),
            (Sym::Neg(a), b) => sub(b, *a),
            (a, b) => binary(&a, quote!(+), &b, Precedence::Sum),
        },
    }
}

/// `a - b`.
pub(crate) fn sub(a: Sym, b: Sym) -> Sym {
    match (a.constant(), b.constant()) {
        (Some(x), Some(y)) => Sym::Const(literal::sum(x, -y)),
        (_, Some(0.0)) => a,
        (Some(0.0), _) => neg(b),
        (_, Some(y)) if y < 0.0 => add(a, Sym::Const(-y)),
        // x − x = 0 for finite x (a point moved by a given joint, minus itself).
        _ if a.tokens().to_string() == b.tokens().to_string() => Sym::Const(0.0),
        _ => match (a, b) {
            // a − (−b) = a + b and (−a) − b = −(a + b), exactly.
            (a, Sym::Neg(b)) => add(a, *b),
            (Sym::Neg(a), b) => neg(add(*a, b)),
            (a, b) => binary(&a, quote!(-), &b, Precedence::Sum),
        },
    }
}

/// `a * b`.
pub(crate) fn mul(a: Sym, b: Sym) -> Sym {
    match (a.constant(), b.constant()) {
        (Some(x), Some(y)) => Sym::Const(x * y),
        (Some(0.0), _) | (_, Some(0.0)) => Sym::Const(0.0),
        (Some(1.0), _) => b,
        (_, Some(1.0)) => a,
        (Some(x), _) if x < 0.0 => neg(mul(Sym::Const(-x), b)),
        (_, Some(y)) if y < 0.0 => neg(mul(Sym::Const(-y), a)),
        // Constants first: `0.425 * c3`.
        (None, Some(_)) => mul(b, a),
        _ => match (a, b) {
            (Sym::Neg(a), b) => neg(mul(*a, b)),
            (a, Sym::Neg(b)) => neg(mul(a, *b)),
            (a, b) => binary(&a, quote!(*), &b, Precedence::Product),
        },
    }
}

/// `√a`, through the runtime's `math` (`f64::sqrt` needs `std`).
pub(crate) fn sqrt(a: Sym) -> Sym {
    match a.constant() {
        Some(x) => Sym::Const(x.sqrt()),
        None => {
            let a = a.tokens();
            Sym::call(quote!(::kinc_runtime::math::sqrt(#a)))
        }
    }
}

/// `|a|` (`f64::abs` is in `core`).
pub(crate) fn abs(a: Sym) -> Sym {
    match a {
        Sym::Const(x) => Sym::Const(x.abs()),
        Sym::Neg(x) => abs(*x),
        a => {
            let r = a.receiver();
            Sym::call(quote!(#r.abs()))
        }
    }
}

/// `max(a, b)`.
pub(crate) fn max(a: Sym, b: Sym) -> Sym {
    match (a.constant(), b.constant()) {
        (Some(x), Some(y)) => Sym::Const(x.max(y)),
        _ => {
            // `f64::max(..)`: a literal receiver would have an ambiguous float type.
            let (a, b) = (a.tokens(), b.tokens());
            Sym::call(quote!(f64::max(#a, #b)))
        }
    }
}

/// A vector of generated code, by components.
pub(crate) type SymV = [Sym; 3];

/// A constant vector.
pub(crate) fn constant(v: [f64; 3]) -> SymV {
    v.map(Sym::Const)
}

/// The constant value of `v`, if every component is constant.
pub(crate) fn constant_value(v: &SymV) -> Option<[f64; 3]> {
    Some([v[0].constant()?, v[1].constant()?, v[2].constant()?])
}

/// `a + b`.
pub(crate) fn vadd(a: SymV, b: SymV) -> SymV {
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [add(a0, b0), add(a1, b1), add(a2, b2)]
}

/// `a - b`.
pub(crate) fn vsub(a: SymV, b: SymV) -> SymV {
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [sub(a0, b0), sub(a1, b1), sub(a2, b2)]
}

/// `s·v`.
pub(crate) fn scale(s: &Sym, v: SymV) -> SymV {
    v.map(|x| mul(s.clone(), x))
}

/// `a·b`.
pub(crate) fn dot(a: &SymV, b: &SymV) -> Sym {
    (0..3)
        .map(|i| mul(a[i].clone(), b[i].clone()))
        .fold(Sym::Const(0.0), add)
}

/// `‖a‖²`.
pub(crate) fn norm_squared(a: &SymV) -> Sym {
    dot(a, a)
}

/// `a × b`.
pub(crate) fn cross(a: &SymV, b: &SymV) -> SymV {
    let term = |i: usize, j: usize| mul(a[i].clone(), b[j].clone());
    [
        sub(term(1, 2), term(2, 1)),
        sub(term(2, 0), term(0, 2)),
        sub(term(0, 1), term(1, 0)),
    ]
}

/// `m·v` for a constant matrix (rows).
pub(crate) fn mat_mul(m: [[f64; 3]; 3], v: &SymV) -> SymV {
    m.map(|row| dot(&constant(row), v))
}

/// The coordinate axis `v` is, as `(index, sign)`, when it is exactly `±e_i`.
pub(crate) fn coordinate_axis(v: &SymV) -> Option<(usize, f64)> {
    let c = constant_value(v)?;
    let nonzero: Vec<usize> = (0..3).filter(|&i| c[i] != 0.0).collect();
    match nonzero.as_slice() {
        [i] if c[*i].abs() == 1.0 => Some((*i, c[*i])),
        _ => None,
    }
}

/// `p − k(k·p)`: the part of `p` perpendicular to the unit axis `k`. `bind` names a value
/// used more than once.
pub(crate) fn reject(k: &SymV, p: SymV, bind: &mut impl FnMut(Sym) -> Sym) -> SymV {
    match coordinate_axis(k) {
        Some((i, _)) => {
            let mut p = p;
            p[i] = Sym::Const(0.0);
            p
        }
        None => {
            let along = bind(dot(k, &p));
            vsub(p, scale(&along, k.clone()))
        }
    }
}

/// `R(k, θ)·p` from `sin θ` and `cos θ` (Rodrigues): about a coordinate axis, the plane
/// rotation of the other two components; otherwise `p c + (k×p) s + k (k·p)(1 − c)`. `bind`
/// names a value used more than once.
pub(crate) fn rotate(
    k: &SymV,
    sin: &Sym,
    cos: &Sym,
    p: &SymV,
    bind: &mut impl FnMut(Sym) -> Sym,
) -> SymV {
    match coordinate_axis(k) {
        Some((i, sign)) => {
            let (a, b) = ((i + 1) % 3, (i + 2) % 3);
            let s = if sign > 0.0 {
                sin.clone()
            } else {
                neg(sin.clone())
            };
            let mut out = p.clone();
            out[a] = sub(mul(cos.clone(), p[a].clone()), mul(s.clone(), p[b].clone()));
            out[b] = add(mul(s, p[a].clone()), mul(cos.clone(), p[b].clone()));
            out
        }
        None => {
            let along = dot(k, p);
            let one_minus_cos = sub(Sym::Const(1.0), cos.clone());
            let axial = bind(mul(along, one_minus_cos));
            vadd(
                vadd(scale(cos, p.clone()), scale(sin, cross(k, p))),
                scale(&axial, k.clone()),
            )
        }
    }
}

/// `na::Vector3::new(..)` of the components.
pub(crate) fn vector_tokens(v: &SymV) -> TokenStream {
    let [a, b, c] = [v[0].tokens(), v[1].tokens(), v[2].tokens()];
    quote!(na::Vector3::new(#a, #b, #c))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code(name: &str) -> Sym {
        let ident = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
        Sym::name(quote!(#ident))
    }

    fn text(s: &Sym) -> String {
        s.tokens().to_string()
    }

    #[test]
    fn zeros_and_ones_vanish() {
        let x = code("x");
        assert_eq!(text(&mul(Sym::Const(0.0), x.clone())), "0.0");
        assert_eq!(text(&mul(Sym::Const(1.0), x.clone())), "x");
        assert_eq!(text(&add(x.clone(), Sym::Const(0.0))), "x");
        assert_eq!(text(&mul(Sym::Const(-1.0), x.clone())), "- x");
        assert_eq!(
            text(&add(code("a"), mul(Sym::Const(-2.0), x.clone()))),
            "a - 2.0 * x"
        );
        assert_eq!(text(&sub(code("a"), neg(x.clone()))), "a + x");
        assert_eq!(
            text(&sub(mul(code("a"), x.clone()), mul(code("a"), x))),
            "0.0"
        );
    }

    #[test]
    fn grouping_is_kept() {
        let (a, b, c) = (code("a"), code("b"), code("c"));
        assert_eq!(
            text(&add(a.clone(), add(b.clone(), c.clone()))),
            "a + (b + c)"
        );
        assert_eq!(
            text(&add(add(a.clone(), b.clone()), c.clone())),
            "a + b + c"
        );
        assert_eq!(
            text(&mul(a.clone(), add(b.clone(), c.clone()))),
            "a * (b + c)"
        );
        assert_eq!(text(&neg(add(a, b))), "- (a + b)");
    }

    #[test]
    fn rotations_about_coordinate_axes_are_plane_rotations() {
        let p = [code("x"), code("y"), code("z")];
        let r = rotate(
            &constant([0.0, 0.0, 1.0]),
            &code("s"),
            &code("c"),
            &p,
            &mut |x| x,
        );
        let r: Vec<String> = r.iter().map(text).collect();
        assert_eq!(r, ["c * x - s * y", "s * x + c * y", "z"]);
        let r = rotate(
            &constant([0.0, -1.0, 0.0]),
            &code("s"),
            &code("c"),
            &p,
            &mut |x| x,
        );
        let r: Vec<String> = r.iter().map(text).collect();
        assert_eq!(r, ["c * x - s * z", "y", "c * z + s * x"]);
    }
}
