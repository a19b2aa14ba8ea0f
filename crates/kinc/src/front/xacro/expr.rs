//! The expression language of `${...}`: the small subset of Python that xacro files use.
//!
//! An expression is parsed into a tree ([`parse`]) and evaluated against an [`Env`] that
//! supplies properties ([`Env::name`]) and `xacro.load_yaml` ([`Env::load_yaml`]). What is
//! read: numbers (`1`, `0.5`, `1e-3`, `0x1f`), strings (`'a'`, `"b"`, adjacent ones joined),
//! `True`, `False`, `None`, lists `[..]` and tuples `(..)` (both lists here), dicts `{..}`,
//! the arithmetic operators `+ - * / // % **` with Python's meaning (true division, floor
//! division and a modulo with the divisor's sign, `int ** negative` is a float), comparisons
//! (chained like Python's: `0 < x < 1`), `in` and `not in`, `is` and `is not` (against
//! `None`), `and`, `or`, `not` (returning an operand, like Python), `a if c else b`,
//! indexing and slicing (`l[-1]`, `s[1:3]`), attribute access on dicts (`d.key`, as xacro's
//! YAML dicts allow) and on the modules `math`, `python` and `xacro`, and calls of the
//! functions xacro exposes (`sin`, `cos`, `tan`, `asin`, `acos`, `atan`, `atan2`, `sqrt`,
//! `radians`, `degrees`, `abs`, `min`, `max`, `float`, `int`, `str`, `len`, `round`, ... see
//! [`BUILTINS`]).
//!
//! Everything is bounded: the text length and nesting depth of an expression, the length of
//! strings and lists it builds, and the integers (64-bit; an overflow is an error where
//! Python would grow the integer). There are no loops, comprehensions or lambdas, so an
//! evaluation takes time linear in the expression and the data it builds.
//!
//! # Example
//!
//! ```
//! use kinc::front::xacro::expr::{evaluate_str, Value};
//! assert_eq!(evaluate_str("2 ** 10 // 3 % 7").unwrap(), Value::Int(5));
//! assert_eq!(evaluate_str("'%.2f' if 1 < 2 < 3 else 'no'").unwrap().to_string(), "%.2f");
//! assert_eq!(evaluate_str("radians(180) == pi").unwrap(), Value::Bool(true));
//! assert_eq!(evaluate_str("str(0.1 + 0.2)").unwrap().to_string(), "0.30000000000000004");
//! ```

use std::fmt;
use std::ops::Range;
use std::rc::Rc;

/// The longest expression text read, in bytes.
pub const MAX_EXPRESSION_LEN: usize = 64 * 1024;
/// The deepest nesting of brackets, operators and calls in one expression.
pub const MAX_NESTING: usize = 64;
/// The longest string or list an expression may build.
pub const MAX_VALUE_LEN: usize = 1 << 20;

/// A value of the expression language.
#[derive(Debug, Clone)]
pub enum Value {
    /// `None`.
    None,
    /// `True` or `False`.
    Bool(bool),
    /// An integer (64-bit).
    Int(i64),
    /// A float.
    Float(f64),
    /// A string.
    Str(Rc<str>),
    /// A list (or a tuple).
    List(Rc<Vec<Value>>),
    /// A dict, in insertion order.
    Dict(Rc<Vec<(Value, Value)>>),
    /// A built-in function or module member.
    Builtin(Builtin),
    /// A method bound to its receiver (`'a,b'.split`).
    Method(Rc<Value>, Method),
    /// One of the modules `math`, `python` and `xacro`.
    Module(Module),
    /// The properties of a `<xacro:include ns="...">`, read as `ns.name`.
    Namespace(usize),
}

impl PartialEq for Value {
    /// Python's `==`: numbers compare by value across `bool`, `int` and `float`.
    fn eq(&self, other: &Value) -> bool {
        equal(self, other)
    }
}

/// The modules an expression can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Module {
    /// `math.*`.
    Math,
    /// `python.*` (the builtins).
    Python,
    /// `xacro.*` (`load_yaml`, `arg`, ...).
    Xacro,
}

/// Methods of strings and dicts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `s.lower()`.
    Lower,
    /// `s.upper()`.
    Upper,
    /// `s.strip()`.
    Strip,
    /// `s.replace(a, b)`.
    Replace,
    /// `s.startswith(p)`.
    StartsWith,
    /// `s.endswith(p)`.
    EndsWith,
    /// `s.split()` and `s.split(sep)`.
    Split,
    /// `sep.join(list)`.
    Join,
    /// `s.format(...)` with `{}` and `{0}` fields.
    Format,
    /// `d.get(key)` and `d.get(key, default)`.
    Get,
    /// `d.keys()`.
    Keys,
    /// `d.values()`.
    Values,
    /// `d.items()`.
    Items,
}

macro_rules! builtins {
    ($($variant:ident => $name:literal,)*) => {
        /// A built-in function.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Builtin {
            $(#[doc = concat!("`", $name, "`")] $variant,)*
        }

        /// Every built-in function, with its name.
        pub const BUILTINS: &[(&str, Builtin)] = &[$(($name, Builtin::$variant),)*];
    };
}

builtins! {
    Abs => "abs", Min => "min", Max => "max", Float => "float", Int => "int", Str => "str",
    Len => "len", Round => "round", List => "list", Sorted => "sorted", Sum => "sum",
    Bool => "bool", Sin => "sin", Cos => "cos", Tan => "tan", Asin => "asin", Acos => "acos",
    Atan => "atan", Atan2 => "atan2", Sinh => "sinh", Cosh => "cosh", Tanh => "tanh",
    Sqrt => "sqrt", Exp => "exp", Log => "log", Log10 => "log10", Log2 => "log2", Pow => "pow",
    Fabs => "fabs", Floor => "floor", Ceil => "ceil", Trunc => "trunc", Hypot => "hypot",
    Copysign => "copysign", Fmod => "fmod", Radians => "radians", Degrees => "degrees",
    IsNan => "isnan", IsInf => "isinf", IsFinite => "isfinite", LoadYaml => "load_yaml",
}

/// Builtins that are members of `math` (and, as in xacro, also global names).
const MATH_FUNCTIONS: &[Builtin] = &[
    Builtin::Sin,
    Builtin::Cos,
    Builtin::Tan,
    Builtin::Asin,
    Builtin::Acos,
    Builtin::Atan,
    Builtin::Atan2,
    Builtin::Sinh,
    Builtin::Cosh,
    Builtin::Tanh,
    Builtin::Sqrt,
    Builtin::Exp,
    Builtin::Log,
    Builtin::Log10,
    Builtin::Log2,
    Builtin::Pow,
    Builtin::Fabs,
    Builtin::Floor,
    Builtin::Ceil,
    Builtin::Trunc,
    Builtin::Hypot,
    Builtin::Copysign,
    Builtin::Fmod,
    Builtin::Radians,
    Builtin::Degrees,
    Builtin::IsNan,
    Builtin::IsInf,
    Builtin::IsFinite,
];

impl Builtin {
    fn name(self) -> &'static str {
        BUILTINS
            .iter()
            .find(|(_, b)| *b == self)
            .map_or("?", |(n, _)| n)
    }
}

/// The constants of `math`.
fn math_constant(name: &str) -> Option<f64> {
    use std::f64::consts;
    Some(match name {
        "pi" => consts::PI,
        "e" => consts::E,
        "tau" => consts::TAU,
        "inf" => f64::INFINITY,
        "nan" => f64::NAN,
        _ => return None,
    })
}

/// A global name that is not a property: a `math` constant or function, a builtin or a module.
pub fn global(name: &str) -> Option<Value> {
    if let Some(c) = math_constant(name) {
        return Some(Value::Float(c));
    }
    match name {
        "math" => return Some(Value::Module(Module::Math)),
        "python" => return Some(Value::Module(Module::Python)),
        "xacro" => return Some(Value::Module(Module::Xacro)),
        _ => {}
    }
    BUILTINS
        .iter()
        .find(|(n, b)| *n == name && *b != Builtin::LoadYaml)
        .map(|(_, b)| Value::Builtin(*b))
}

fn module_member(module: Module, name: &str) -> Option<Value> {
    match module {
        Module::Math => math_constant(name).map(Value::Float).or_else(|| {
            MATH_FUNCTIONS
                .iter()
                .find(|b| b.name() == name)
                .map(|b| Value::Builtin(*b))
        }),
        Module::Python => BUILTINS
            .iter()
            .find(|(n, b)| *n == name && !MATH_FUNCTIONS.contains(b) && *b != Builtin::LoadYaml)
            .map(|(_, b)| Value::Builtin(*b)),
        Module::Xacro => (name == "load_yaml").then_some(Value::Builtin(Builtin::LoadYaml)),
    }
}

// ---------------------------------------------------------------------------------------------
// Errors.

/// What went wrong in an expression.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The text is not an expression.
    Syntax,
    /// A name that is neither a property nor a builtin.
    UndefinedName,
    /// An operation on values of the wrong type, a division by zero, a math domain error.
    Value,
    /// Python that xacro accepts but this evaluator does not (a comprehension, a lambda).
    Unsupported,
    /// A value or the expression itself exceeds a bound.
    TooLarge,
}

/// An error in an expression, located by byte offsets in the expression text.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// What kind of problem.
    pub kind: ErrorKind,
    /// What is wrong.
    pub message: String,
    /// The offending part of the expression text.
    pub range: Range<usize>,
}

/// Why an evaluation stopped: an error of its own, or one its environment reported already
/// (in a property it evaluated, or a YAML file it read).
#[derive(Debug)]
pub enum Failure<E> {
    /// An error in this expression.
    Error(Error),
    /// An error from the environment, passed through untouched.
    Env(E),
}

impl<E> From<Error> for Failure<E> {
    fn from(e: Error) -> Self {
        Failure::Error(e)
    }
}

fn error(kind: ErrorKind, message: impl Into<String>, range: Range<usize>) -> Error {
    Error {
        kind,
        message: message.into(),
        range,
    }
}

// ---------------------------------------------------------------------------------------------
// The environment.

/// Where names and files come from.
pub trait Env {
    /// The environment's own errors (already located), passed through [`Failure::Env`].
    type Error;

    /// The property `name`, or `None` when there is none (the name may then be a builtin).
    fn name(&mut self, name: &str) -> Result<Option<Value>, Self::Error>;

    /// The property `name` of an include namespace.
    fn member(&mut self, namespace: usize, name: &str) -> Result<Option<Value>, Self::Error>;

    /// `xacro.load_yaml(path)`: the file's contents as a value, or why it cannot be read
    /// (`Ok(Err(message))` for a problem located at the call).
    fn load_yaml(&mut self, path: &str) -> Result<Result<Value, String>, Self::Error>;
}

/// An environment with no properties and no files.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoEnv;

impl Env for NoEnv {
    type Error = std::convert::Infallible;

    fn name(&mut self, _: &str) -> Result<Option<Value>, Self::Error> {
        Ok(None)
    }

    fn member(&mut self, _: usize, _: &str) -> Result<Option<Value>, Self::Error> {
        Ok(None)
    }

    fn load_yaml(&mut self, _: &str) -> Result<Result<Value, String>, Self::Error> {
        Ok(Err("no files can be read here".into()))
    }
}

/// Parses and evaluates `text` with no properties.
pub fn evaluate_str(text: &str) -> Result<Value, Error> {
    let expr = parse(text)?;
    match evaluate(&expr, &mut NoEnv) {
        Ok(v) => Ok(v),
        Err(Failure::Error(e)) => Err(e),
        Err(Failure::Env(never)) => match never {},
    }
}

// ---------------------------------------------------------------------------------------------
// Lexer.

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Int(i64),
    Float(f64),
    Str(String),
    Name(String),
    Op(&'static str),
    End,
}

const OPERATORS: [&str; 33] = [
    "**", "//", "==", "!=", "<=", ">=", "<<", ">>", "+", "-", "*", "/", "%", "<", ">", "(", ")",
    "[", "]", "{", "}", ",", ":", ".", "~", "&", "|", "^", "=", "@", ";", "!", "`",
];

fn lex(text: &str) -> Result<Vec<(Token, Range<usize>)>, Error> {
    let bytes = text.as_bytes();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        if c.is_ascii_digit() || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            let (token, end) = number(text, i)?;
            tokens.push((token, start..end));
            i = end;
        } else if c == b'_' || c.is_ascii_alphabetic() || c >= 0x80 {
            let mut end = i;
            for (offset, ch) in text[i..].char_indices() {
                if ch == '_' || ch.is_alphanumeric() {
                    end = i + offset + ch.len_utf8();
                } else {
                    break;
                }
            }
            if end == i {
                let ch = text[i..].chars().next().unwrap_or('?');
                return Err(error(
                    ErrorKind::Syntax,
                    format!("unexpected character `{ch}`"),
                    i..i + ch.len_utf8(),
                ));
            }
            let word = &text[i..end];
            // String prefixes: r'..', u'..'; f-strings and bytes are not read.
            if matches!(bytes.get(end), Some(b'\'' | b'"')) {
                match word {
                    "r" | "R" | "u" | "U" => {
                        let (s, after) = string(text, end, word.eq_ignore_ascii_case("r"))?;
                        tokens.push((Token::Str(s), start..after));
                        i = after;
                        continue;
                    }
                    _ => {
                        return Err(error(
                            ErrorKind::Unsupported,
                            format!("`{word}'...'` strings are not supported"),
                            start..end + 1,
                        ));
                    }
                }
            }
            tokens.push((Token::Name(word.to_string()), start..end));
            i = end;
        } else if c == b'\'' || c == b'"' {
            let (s, end) = string(text, i, false)?;
            tokens.push((Token::Str(s), start..end));
            i = end;
        } else {
            let Some(op) = OPERATORS.iter().find(|op| text[i..].starts_with(**op)) else {
                let ch = text[i..].chars().next().unwrap_or('?');
                return Err(error(
                    ErrorKind::Syntax,
                    format!("unexpected character `{}`", ch.escape_default()),
                    i..i + ch.len_utf8(),
                ));
            };
            tokens.push((Token::Op(op), start..start + op.len()));
            i += op.len();
        }
    }
    tokens.push((Token::End, text.len()..text.len()));
    Ok(tokens)
}

/// A number literal starting at `start`: its token and where it ends.
fn number(text: &str, start: usize) -> Result<(Token, usize), Error> {
    let bytes = text.as_bytes();
    let mut end = start;
    let radix = match (
        bytes.get(start),
        bytes.get(start + 1).map(u8::to_ascii_lowercase),
    ) {
        (Some(b'0'), Some(b'x')) => 16,
        (Some(b'0'), Some(b'o')) => 8,
        (Some(b'0'), Some(b'b')) => 2,
        _ => 10,
    };
    if radix != 10 {
        end = start + 2;
        while end < bytes.len() && (bytes[end].is_ascii_alphanumeric() || bytes[end] == b'_') {
            end += 1;
        }
        let digits: String = text[start + 2..end].chars().filter(|c| *c != '_').collect();
        return i64::from_str_radix(&digits, radix)
            .map(|v| (Token::Int(v), end))
            .map_err(|_| {
                error(
                    ErrorKind::Syntax,
                    format!("`{}` is not a number", &text[start..end]),
                    start..end,
                )
            });
    }
    let mut is_float = false;
    while end < bytes.len() && (bytes[end].is_ascii_digit() || bytes[end] == b'_') {
        end += 1;
    }
    if bytes.get(end) == Some(&b'.') {
        is_float = true;
        end += 1;
        while end < bytes.len() && (bytes[end].is_ascii_digit() || bytes[end] == b'_') {
            end += 1;
        }
    }
    if matches!(bytes.get(end), Some(b'e' | b'E')) {
        let mut e = end + 1;
        if matches!(bytes.get(e), Some(b'+' | b'-')) {
            e += 1;
        }
        if bytes.get(e).is_some_and(u8::is_ascii_digit) {
            while e < bytes.len() && bytes[e].is_ascii_digit() {
                e += 1;
            }
            is_float = true;
            end = e;
        }
    }
    let literal = &text[start..end];
    let bad = || {
        error(
            ErrorKind::Syntax,
            format!("`{literal}` is not a number"),
            start..end,
        )
    };
    if bytes
        .get(end)
        .is_some_and(|b| b.is_ascii_alphabetic() || *b == b'_')
        || literal.ends_with('_')
        || literal.contains("__")
    {
        let mut stop = end;
        while stop < bytes.len() && (bytes[stop].is_ascii_alphanumeric() || bytes[stop] == b'_') {
            stop += 1;
        }
        return Err(error(
            ErrorKind::Syntax,
            format!("`{}` is not a number", &text[start..stop]),
            start..stop,
        ));
    }
    let digits: String = literal.chars().filter(|c| *c != '_').collect();
    if is_float {
        let value: f64 = digits.parse().map_err(|_| bad())?;
        Ok((Token::Float(value), end))
    } else {
        if digits.len() > 1 && digits.starts_with('0') && digits.bytes().any(|b| b != b'0') {
            return Err(error(
                ErrorKind::Syntax,
                format!("`{literal}`: leading zeros are not allowed in Python integers"),
                start..end,
            ));
        }
        let value: i64 = digits.parse().map_err(|_| {
            error(
                ErrorKind::TooLarge,
                format!("the integer `{literal}` does not fit in 64 bits"),
                start..end,
            )
        })?;
        Ok((Token::Int(value), end))
    }
}

/// A string literal whose quote is at `start`: its value and where it ends.
fn string(text: &str, start: usize, raw: bool) -> Result<(String, usize), Error> {
    let quote = text.as_bytes()[start] as char;
    let mut out = String::new();
    let mut chars = text[start + 1..].char_indices();
    while let Some((offset, c)) = chars.next() {
        let at = start + 1 + offset;
        match c {
            c if c == quote => return Ok((out, at + 1)),
            '\\' if !raw => match chars.next() {
                Some((_, 'n')) => out.push('\n'),
                Some((_, 't')) => out.push('\t'),
                Some((_, 'r')) => out.push('\r'),
                Some((_, '0')) => out.push('\0'),
                Some((_, e @ ('\\' | '\'' | '"'))) => out.push(e),
                Some((_, other)) => {
                    out.push('\\');
                    out.push(other);
                }
                None => break,
            },
            '\\' => {
                out.push('\\');
                if let Some((_, next)) = chars.next() {
                    out.push(next);
                }
            }
            c => out.push(c),
        }
    }
    Err(error(
        ErrorKind::Syntax,
        "the string is not closed",
        start..text.len(),
    ))
}

// ---------------------------------------------------------------------------------------------
// Parser.

/// A parsed expression.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    kind: ExprKind,
    range: Range<usize>,
}

#[derive(Debug, Clone, PartialEq)]
enum ExprKind {
    Literal(Literal),
    Name(String),
    List(Vec<Expr>),
    Dict(Vec<(Expr, Expr)>),
    Unary(&'static str, Box<Expr>),
    Binary(&'static str, Box<Expr>, Box<Expr>),
    /// `a < b <= c`: the first operand, then each operator and operand.
    Compare(Box<Expr>, Vec<(&'static str, Expr)>),
    And(Box<Expr>, Box<Expr>),
    Or(Box<Expr>, Box<Expr>),
    Not(Box<Expr>),
    Conditional {
        then: Box<Expr>,
        condition: Box<Expr>,
        otherwise: Box<Expr>,
    },
    Call(Box<Expr>, Vec<Expr>),
    Index(Box<Expr>, Box<Expr>),
    Slice(Box<Expr>, Option<Box<Expr>>, Option<Box<Expr>>),
    Attribute(Box<Expr>, String),
}

#[derive(Debug, Clone, PartialEq)]
enum Literal {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
}

/// Parses an expression.
pub fn parse(text: &str) -> Result<Expr, Error> {
    if text.len() > MAX_EXPRESSION_LEN {
        return Err(error(
            ErrorKind::TooLarge,
            format!(
                "the expression is {} bytes long; at most {MAX_EXPRESSION_LEN} are read",
                text.len()
            ),
            0..text.len(),
        ));
    }
    if text.trim().is_empty() {
        return Err(error(
            ErrorKind::Syntax,
            "the expression is empty",
            0..text.len(),
        ));
    }
    let tokens = lex(text)?;
    let mut parser = Parser {
        tokens,
        at: 0,
        depth: 0,
    };
    let expr = parser.expression()?;
    match parser.peek() {
        Token::End => Ok(expr),
        _ => {
            let range = parser.range();
            Err(error(
                ErrorKind::Syntax,
                format!(
                    "unexpected `{}` after the expression",
                    describe(parser.peek())
                ),
                range,
            ))
        }
    }
}

fn describe(token: &Token) -> String {
    match token {
        Token::Int(v) => v.to_string(),
        Token::Float(v) => float_repr(*v),
        Token::Str(s) => repr_str(s),
        Token::Name(n) => n.clone(),
        Token::Op(op) => (*op).to_string(),
        Token::End => "end".to_string(),
    }
}

struct Parser {
    tokens: Vec<(Token, Range<usize>)>,
    at: usize,
    depth: usize,
}

impl Parser {
    fn peek(&self) -> &Token {
        &self.tokens[self.at.min(self.tokens.len() - 1)].0
    }

    fn range(&self) -> Range<usize> {
        self.tokens[self.at.min(self.tokens.len() - 1)].1.clone()
    }

    fn advance(&mut self) -> (Token, Range<usize>) {
        let t = self.tokens[self.at.min(self.tokens.len() - 1)].clone();
        if self.at < self.tokens.len() - 1 {
            self.at += 1;
        }
        t
    }

    fn is_op(&self, op: &str) -> bool {
        matches!(self.peek(), Token::Op(o) if *o == op)
    }

    fn is_word(&self, word: &str) -> bool {
        matches!(self.peek(), Token::Name(n) if n == word)
    }

    fn expect_op(&mut self, op: &str) -> Result<Range<usize>, Error> {
        if self.is_op(op) {
            Ok(self.advance().1)
        } else {
            let range = self.range();
            Err(error(
                ErrorKind::Syntax,
                format!("expected `{op}`, found `{}`", describe(self.peek())),
                range,
            ))
        }
    }

    fn enter(&mut self) -> Result<(), Error> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(error(
                ErrorKind::TooLarge,
                format!("the expression nests deeper than {MAX_NESTING} levels"),
                self.range(),
            ));
        }
        Ok(())
    }

    fn node(kind: ExprKind, start: usize, end: usize) -> Expr {
        Expr {
            kind,
            range: start..end,
        }
    }

    fn expression(&mut self) -> Result<Expr, Error> {
        self.enter()?;
        if self.is_word("lambda") {
            return Err(error(
                ErrorKind::Unsupported,
                "lambdas are not supported in xacro expressions here",
                self.range(),
            ));
        }
        let then = self.or_test()?;
        let result = if self.is_word("if") {
            self.advance();
            let condition = self.or_test()?;
            if !self.is_word("else") {
                let range = self.range();
                return Err(error(
                    ErrorKind::Syntax,
                    format!(
                        "expected `else` in a conditional expression, found `{}`",
                        describe(self.peek())
                    ),
                    range,
                ));
            }
            self.advance();
            let otherwise = self.expression()?;
            let (start, end) = (then.range.start, otherwise.range.end);
            Self::node(
                ExprKind::Conditional {
                    then: Box::new(then),
                    condition: Box::new(condition),
                    otherwise: Box::new(otherwise),
                },
                start,
                end,
            )
        } else {
            then
        };
        if self.is_word("for") {
            return Err(error(
                ErrorKind::Unsupported,
                "comprehensions are not supported in xacro expressions here",
                self.range(),
            ));
        }
        self.depth -= 1;
        Ok(result)
    }

    fn or_test(&mut self) -> Result<Expr, Error> {
        let mut left = self.and_test()?;
        while self.is_word("or") {
            self.advance();
            let right = self.and_test()?;
            let (start, end) = (left.range.start, right.range.end);
            left = Self::node(ExprKind::Or(Box::new(left), Box::new(right)), start, end);
        }
        Ok(left)
    }

    fn and_test(&mut self) -> Result<Expr, Error> {
        let mut left = self.not_test()?;
        while self.is_word("and") {
            self.advance();
            let right = self.not_test()?;
            let (start, end) = (left.range.start, right.range.end);
            left = Self::node(ExprKind::And(Box::new(left), Box::new(right)), start, end);
        }
        Ok(left)
    }

    fn not_test(&mut self) -> Result<Expr, Error> {
        if self.is_word("not") {
            self.enter()?;
            let start = self.advance().1.start;
            let operand = self.not_test()?;
            self.depth -= 1;
            let end = operand.range.end;
            return Ok(Self::node(ExprKind::Not(Box::new(operand)), start, end));
        }
        self.comparison()
    }

    fn comparison_operator(&mut self) -> Option<&'static str> {
        let op = match self.peek() {
            Token::Op(op @ ("<" | ">" | "==" | "!=" | "<=" | ">=")) => *op,
            Token::Name(n) if n == "in" => "in",
            Token::Name(n) if n == "is" => {
                self.advance();
                if self.is_word("not") {
                    self.advance();
                    return Some("is not");
                }
                return Some("is");
            }
            Token::Name(n) if n == "not" => {
                let next = self.tokens.get(self.at + 1).map(|t| &t.0);
                if matches!(next, Some(Token::Name(n)) if n == "in") {
                    self.advance();
                    self.advance();
                    return Some("not in");
                }
                return None;
            }
            _ => return None,
        };
        self.advance();
        Some(op)
    }

    fn comparison(&mut self) -> Result<Expr, Error> {
        let first = self.bitwise()?;
        let mut rest = Vec::new();
        while let Some(op) = self.comparison_operator() {
            rest.push((op, self.bitwise()?));
        }
        if rest.is_empty() {
            return Ok(first);
        }
        let start = first.range.start;
        let end = rest.last().map_or(first.range.end, |(_, e)| e.range.end);
        Ok(Self::node(
            ExprKind::Compare(Box::new(first), rest),
            start,
            end,
        ))
    }

    fn bitwise(&mut self) -> Result<Expr, Error> {
        let left = self.arithmetic()?;
        if let Token::Op(op @ ("|" | "&" | "^" | "<<" | ">>")) = self.peek() {
            let op = *op;
            return Err(error(
                ErrorKind::Unsupported,
                format!("the bitwise operator `{op}` is not supported in xacro expressions here"),
                self.range(),
            ));
        }
        Ok(left)
    }

    fn arithmetic(&mut self) -> Result<Expr, Error> {
        let mut left = self.term()?;
        while let Token::Op(op @ ("+" | "-")) = self.peek() {
            let op = *op;
            self.advance();
            let right = self.term()?;
            let (start, end) = (left.range.start, right.range.end);
            left = Self::node(
                ExprKind::Binary(op, Box::new(left), Box::new(right)),
                start,
                end,
            );
        }
        Ok(left)
    }

    fn term(&mut self) -> Result<Expr, Error> {
        let mut left = self.factor()?;
        while let Token::Op(op @ ("*" | "/" | "//" | "%" | "@")) = self.peek() {
            let op = *op;
            if op == "@" {
                return Err(error(
                    ErrorKind::Unsupported,
                    "the matrix operator `@` is not supported",
                    self.range(),
                ));
            }
            self.advance();
            let right = self.factor()?;
            let (start, end) = (left.range.start, right.range.end);
            left = Self::node(
                ExprKind::Binary(op, Box::new(left), Box::new(right)),
                start,
                end,
            );
        }
        Ok(left)
    }

    fn factor(&mut self) -> Result<Expr, Error> {
        if let Token::Op(op @ ("+" | "-" | "~")) = self.peek() {
            let op = *op;
            if op == "~" {
                return Err(error(
                    ErrorKind::Unsupported,
                    "the bitwise operator `~` is not supported in xacro expressions here",
                    self.range(),
                ));
            }
            self.enter()?;
            let start = self.advance().1.start;
            let operand = self.factor()?;
            self.depth -= 1;
            let end = operand.range.end;
            return Ok(Self::node(
                ExprKind::Unary(op, Box::new(operand)),
                start,
                end,
            ));
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr, Error> {
        let base = self.primary()?;
        if self.is_op("**") {
            self.enter()?;
            self.advance();
            let exponent = self.factor()?;
            self.depth -= 1;
            let (start, end) = (base.range.start, exponent.range.end);
            return Ok(Self::node(
                ExprKind::Binary("**", Box::new(base), Box::new(exponent)),
                start,
                end,
            ));
        }
        Ok(base)
    }

    fn primary(&mut self) -> Result<Expr, Error> {
        let mut expr = self.atom()?;
        let mut trailers = 0;
        loop {
            if self.is_op("(") {
                self.advance();
                let args = self.sequence(")")?;
                let end = self.expect_op(")")?.end;
                let start = expr.range.start;
                expr = Self::node(ExprKind::Call(Box::new(expr), args), start, end);
            } else if self.is_op("[") {
                self.advance();
                expr = self.subscript(expr)?;
            } else if self.is_op(".") {
                self.advance();
                let (token, range) = self.advance();
                let Token::Name(name) = token else {
                    return Err(error(
                        ErrorKind::Syntax,
                        format!("expected a name after `.`, found `{}`", describe(&token)),
                        range,
                    ));
                };
                let start = expr.range.start;
                expr = Self::node(ExprKind::Attribute(Box::new(expr), name), start, range.end);
            } else {
                break;
            }
            trailers += 1;
            if trailers > MAX_NESTING {
                return Err(error(
                    ErrorKind::TooLarge,
                    format!("more than {MAX_NESTING} calls, indices or attributes in a row"),
                    self.range(),
                ));
            }
        }
        Ok(expr)
    }

    fn subscript(&mut self, target: Expr) -> Result<Expr, Error> {
        self.enter()?;
        let start = target.range.start;
        let lower = if self.is_op(":") {
            None
        } else {
            Some(Box::new(self.expression()?))
        };
        let expr = if self.is_op(":") {
            self.advance();
            let upper = if self.is_op("]") {
                None
            } else {
                Some(Box::new(self.expression()?))
            };
            if self.is_op(":") {
                return Err(error(
                    ErrorKind::Unsupported,
                    "slices with a step are not supported",
                    self.range(),
                ));
            }
            let end = self.expect_op("]")?.end;
            Self::node(ExprKind::Slice(Box::new(target), lower, upper), start, end)
        } else {
            let end = self.expect_op("]")?.end;
            let index =
                lower.ok_or_else(|| error(ErrorKind::Syntax, "an index is missing", start..end))?;
            Self::node(ExprKind::Index(Box::new(target), index), start, end)
        };
        self.depth -= 1;
        Ok(expr)
    }

    /// Comma-separated expressions up to (not including) `close`; a trailing comma is fine.
    fn sequence(&mut self, close: &str) -> Result<Vec<Expr>, Error> {
        self.enter()?;
        let mut items = Vec::new();
        while !self.is_op(close) {
            if matches!(self.peek(), Token::Op("*" | "**")) || self.is_keyword_argument() {
                return Err(error(
                    ErrorKind::Unsupported,
                    "keyword and unpacked arguments are not supported",
                    self.range(),
                ));
            }
            items.push(self.expression()?);
            if self.is_op(",") {
                self.advance();
            } else {
                break;
            }
        }
        self.depth -= 1;
        Ok(items)
    }

    fn is_keyword_argument(&self) -> bool {
        matches!(self.peek(), Token::Name(_))
            && matches!(self.tokens.get(self.at + 1), Some((Token::Op("="), _)))
    }

    fn atom(&mut self) -> Result<Expr, Error> {
        let (token, range) = self.advance();
        let literal = |l| Ok(Self::node(ExprKind::Literal(l), range.start, range.end));
        match token {
            Token::Int(v) => literal(Literal::Int(v)),
            Token::Float(v) => literal(Literal::Float(v)),
            Token::Str(mut s) => {
                let mut end = range.end;
                while let Token::Str(next) = self.peek() {
                    s.push_str(next);
                    end = self.advance().1.end;
                }
                Ok(Self::node(
                    ExprKind::Literal(Literal::Str(s)),
                    range.start,
                    end,
                ))
            }
            Token::Name(name) => match name.as_str() {
                "True" => literal(Literal::Bool(true)),
                "False" => literal(Literal::Bool(false)),
                "None" => literal(Literal::None),
                "and" | "or" | "not" | "if" | "else" | "in" | "is" | "for" | "lambda"
                | "import" | "def" | "class" | "return" | "yield" | "await" | "while" => Err(
                    error(ErrorKind::Syntax, format!("unexpected `{name}`"), range),
                ),
                _ => Ok(Self::node(ExprKind::Name(name), range.start, range.end)),
            },
            Token::Op("(") => {
                let items = self.sequence(")")?;
                let trailing_comma = self.tokens[self.at.saturating_sub(1)].0 == Token::Op(",");
                let end = self.expect_op(")")?.end;
                if items.len() == 1 && !trailing_comma {
                    let mut inner = items.into_iter().next().expect("one item");
                    inner.range = range.start..end;
                    return Ok(inner);
                }
                Ok(Self::node(ExprKind::List(items), range.start, end))
            }
            Token::Op("[") => {
                let items = self.sequence("]")?;
                let end = self.expect_op("]")?.end;
                Ok(Self::node(ExprKind::List(items), range.start, end))
            }
            Token::Op("{") => {
                self.enter()?;
                let mut entries = Vec::new();
                while !self.is_op("}") {
                    let key = self.expression()?;
                    self.expect_op(":")?;
                    let value = self.expression()?;
                    entries.push((key, value));
                    if self.is_op(",") {
                        self.advance();
                    } else {
                        break;
                    }
                }
                let end = self.expect_op("}")?.end;
                self.depth -= 1;
                Ok(Self::node(ExprKind::Dict(entries), range.start, end))
            }
            Token::End => Err(error(ErrorKind::Syntax, "the expression ends early", range)),
            other => Err(error(
                ErrorKind::Syntax,
                format!("unexpected `{}`", describe(&other)),
                range,
            )),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Evaluation.

type Eval<E> = Result<Value, Failure<E>>;

/// Evaluates a parsed expression.
pub fn evaluate<E: Env>(expr: &Expr, env: &mut E) -> Eval<E::Error> {
    let range = expr.range.clone();
    let value_error = |m: String| Failure::Error(error(ErrorKind::Value, m, range.clone()));
    match &expr.kind {
        ExprKind::Literal(l) => Ok(match l {
            Literal::None => Value::None,
            Literal::Bool(b) => Value::Bool(*b),
            Literal::Int(i) => Value::Int(*i),
            Literal::Float(f) => Value::Float(*f),
            Literal::Str(s) => Value::Str(s.as_str().into()),
        }),
        ExprKind::Name(name) => {
            if let Some(v) = env.name(name).map_err(Failure::Env)? {
                return Ok(v);
            }
            global(name).ok_or_else(|| {
                Failure::Error(error(
                    ErrorKind::UndefinedName,
                    format!("name `{name}` is not defined"),
                    range.clone(),
                ))
            })
        }
        ExprKind::List(items) => {
            let values = items
                .iter()
                .map(|e| evaluate(e, env))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(Value::List(Rc::new(values)))
        }
        ExprKind::Dict(entries) => {
            let mut out: Vec<(Value, Value)> = Vec::new();
            for (k, v) in entries {
                let key = evaluate(k, env)?;
                let value = evaluate(v, env)?;
                match out.iter_mut().find(|(existing, _)| *existing == key) {
                    Some(slot) => slot.1 = value,
                    None => out.push((key, value)),
                }
            }
            Ok(Value::Dict(Rc::new(out)))
        }
        ExprKind::Unary(op, operand) => {
            let v = evaluate(operand, env)?;
            let number = v.as_number().ok_or_else(|| {
                value_error(format!(
                    "bad operand type for unary {op}: {}",
                    v.type_name()
                ))
            })?;
            Ok(match (*op, number) {
                ("-", Number::Int(i)) => {
                    Value::Int(i.checked_neg().ok_or_else(|| overflow(&range))?)
                }
                ("-", Number::Float(f)) => Value::Float(-f),
                (_, Number::Int(i)) => Value::Int(i),
                (_, Number::Float(f)) => Value::Float(f),
            })
        }
        ExprKind::Binary(op, left, right) => {
            let a = evaluate(left, env)?;
            let b = evaluate(right, env)?;
            binary(op, &a, &b, &range).map_err(Failure::Error)
        }
        ExprKind::Compare(first, rest) => {
            let mut left = evaluate(first, env)?;
            for (op, operand) in rest {
                let right = evaluate(operand, env)?;
                if !compare(op, &left, &right, &range)? {
                    return Ok(Value::Bool(false));
                }
                left = right;
            }
            Ok(Value::Bool(true))
        }
        ExprKind::And(a, b) => {
            let left = evaluate(a, env)?;
            if left.truthy() {
                evaluate(b, env)
            } else {
                Ok(left)
            }
        }
        ExprKind::Or(a, b) => {
            let left = evaluate(a, env)?;
            if left.truthy() {
                Ok(left)
            } else {
                evaluate(b, env)
            }
        }
        ExprKind::Not(a) => Ok(Value::Bool(!evaluate(a, env)?.truthy())),
        ExprKind::Conditional {
            then,
            condition,
            otherwise,
        } => {
            if evaluate(condition, env)?.truthy() {
                evaluate(then, env)
            } else {
                evaluate(otherwise, env)
            }
        }
        ExprKind::Call(function, args) => {
            let f = evaluate(function, env)?;
            let args = args
                .iter()
                .map(|e| evaluate(e, env))
                .collect::<Result<Vec<_>, _>>()?;
            call(&f, &args, &range, env)
        }
        ExprKind::Index(target, index) => {
            let t = evaluate(target, env)?;
            let i = evaluate(index, env)?;
            self::index(&t, &i, &range).map_err(Failure::Error)
        }
        ExprKind::Slice(target, lower, upper) => {
            let t = evaluate(target, env)?;
            let bound = |e: &Option<Box<Expr>>,
                         env: &mut E|
             -> Result<Option<i64>, Failure<E::Error>> {
                match e {
                    None => Ok(None),
                    Some(e) => match evaluate(e, env)? {
                        Value::None => Ok(None),
                        v => v.as_index().map(Some).ok_or_else(|| {
                            Failure::Error(error(
                                ErrorKind::Value,
                                format!("slice indices must be integers, not {}", v.type_name()),
                                e.range.clone(),
                            ))
                        }),
                    },
                }
            };
            let lo = bound(lower, env)?;
            let hi = bound(upper, env)?;
            slice(&t, lo, hi, &range).map_err(Failure::Error)
        }
        ExprKind::Attribute(target, name) => {
            let t = evaluate(target, env)?;
            attribute(&t, name, &range, env)
        }
    }
}

fn overflow<E>(range: &Range<usize>) -> Failure<E> {
    Failure::Error(error(
        ErrorKind::TooLarge,
        "integer overflow: the result does not fit in 64 bits",
        range.clone(),
    ))
}

fn attribute<E: Env>(
    target: &Value,
    name: &str,
    range: &Range<usize>,
    env: &mut E,
) -> Eval<E::Error> {
    let missing = || {
        Failure::Error(error(
            ErrorKind::UndefinedName,
            format!("{} has no attribute `{name}`", target.describe()),
            range.clone(),
        ))
    };
    match target {
        Value::Module(m) => module_member(*m, name).ok_or_else(missing),
        Value::Namespace(id) => env
            .member(*id, name)
            .map_err(Failure::Env)?
            .ok_or_else(missing),
        Value::Dict(entries) => {
            if let Some(method) = match name {
                "get" => Some(Method::Get),
                "keys" => Some(Method::Keys),
                "values" => Some(Method::Values),
                "items" => Some(Method::Items),
                _ => None,
            } {
                return Ok(Value::Method(Rc::new(target.clone()), method));
            }
            entries
                .iter()
                .find(|(k, _)| matches!(k, Value::Str(s) if &**s == name))
                .map(|(_, v)| v.clone())
                .ok_or_else(missing)
        }
        Value::Str(_) => {
            let method = match name {
                "lower" => Method::Lower,
                "upper" => Method::Upper,
                "strip" => Method::Strip,
                "replace" => Method::Replace,
                "startswith" => Method::StartsWith,
                "endswith" => Method::EndsWith,
                "split" => Method::Split,
                "join" => Method::Join,
                "format" => Method::Format,
                _ => return Err(missing()),
            };
            Ok(Value::Method(Rc::new(target.clone()), method))
        }
        _ => Err(missing()),
    }
}

/// A number operand: `bool` and `int` are integers, as in Python.
#[derive(Debug, Clone, Copy)]
enum Number {
    Int(i64),
    Float(f64),
}

impl Number {
    fn float(self) -> f64 {
        match self {
            Number::Int(i) => i as f64,
            Number::Float(f) => f,
        }
    }
}

fn check_len(len: usize, range: &Range<usize>) -> Result<(), Error> {
    if len > MAX_VALUE_LEN {
        return Err(error(
            ErrorKind::TooLarge,
            format!(
                "the result would hold {len} items or bytes; at most {MAX_VALUE_LEN} are allowed"
            ),
            range.clone(),
        ));
    }
    Ok(())
}

fn binary(op: &str, a: &Value, b: &Value, range: &Range<usize>) -> Result<Value, Error> {
    let type_error = || {
        error(
            ErrorKind::Value,
            format!(
                "unsupported operand types for {op}: {} and {}",
                a.type_name(),
                b.type_name()
            ),
            range.clone(),
        )
    };
    match (op, a, b) {
        ("+", Value::Str(x), Value::Str(y)) => {
            check_len(x.len() + y.len(), range)?;
            return Ok(Value::Str(format!("{x}{y}").into()));
        }
        ("+", Value::List(x), Value::List(y)) => {
            check_len(x.len() + y.len(), range)?;
            let mut out = (**x).clone();
            out.extend(y.iter().cloned());
            return Ok(Value::List(Rc::new(out)));
        }
        ("*", Value::Str(_) | Value::List(_), _) | ("*", _, Value::Str(_) | Value::List(_)) => {
            let (sequence, count) = if matches!(a, Value::Str(_) | Value::List(_)) {
                (a, b)
            } else {
                (b, a)
            };
            let Some(n) = count.as_index() else {
                return Err(type_error());
            };
            let n = usize::try_from(n).unwrap_or(0);
            return match sequence {
                Value::Str(s) => {
                    check_len(s.len().saturating_mul(n), range)?;
                    Ok(Value::Str(s.repeat(n).into()))
                }
                Value::List(l) => {
                    check_len(l.len().saturating_mul(n), range)?;
                    let mut out = Vec::with_capacity(l.len() * n);
                    for _ in 0..n {
                        out.extend(l.iter().cloned());
                    }
                    Ok(Value::List(Rc::new(out)))
                }
                _ => Err(type_error()),
            };
        }
        ("%", Value::Str(format), _) => return percent_format(format, b, range),
        _ => {}
    }
    let (Some(x), Some(y)) = (a.as_number(), b.as_number()) else {
        return Err(type_error());
    };
    let zero = || {
        error(
            ErrorKind::Value,
            match op {
                "/" => "division by zero",
                "//" => "integer division or modulo by zero",
                _ => "modulo by zero",
            },
            range.clone(),
        )
    };
    let over = || {
        error(
            ErrorKind::TooLarge,
            "integer overflow: the result does not fit in 64 bits",
            range.clone(),
        )
    };
    let value = match (op, x, y) {
        ("+", Number::Int(i), Number::Int(j)) => Value::Int(i.checked_add(j).ok_or_else(over)?),
        ("-", Number::Int(i), Number::Int(j)) => Value::Int(i.checked_sub(j).ok_or_else(over)?),
        ("*", Number::Int(i), Number::Int(j)) => Value::Int(i.checked_mul(j).ok_or_else(over)?),
        ("+", _, _) => Value::Float(x.float() + y.float()),
        ("-", _, _) => Value::Float(x.float() - y.float()),
        ("*", _, _) => Value::Float(x.float() * y.float()),
        ("/", _, _) => {
            if y.float() == 0.0 {
                return Err(zero());
            }
            Value::Float(x.float() / y.float())
        }
        ("//", Number::Int(i), Number::Int(j)) => {
            if j == 0 {
                return Err(zero());
            }
            Value::Int(
                i.checked_div_euclid(j)
                    .ok_or_else(over)
                    .map(|_| floor_div(i, j))?,
            )
        }
        ("%", Number::Int(i), Number::Int(j)) => {
            if j == 0 {
                return Err(zero());
            }
            Value::Int(
                i.checked_rem(j)
                    .ok_or_else(over)
                    .map(|_| i - j * floor_div(i, j))?,
            )
        }
        ("//", _, _) => {
            if y.float() == 0.0 {
                return Err(zero());
            }
            Value::Float((x.float() / y.float()).floor())
        }
        ("%", _, _) => {
            let (p, q) = (x.float(), y.float());
            if q == 0.0 {
                return Err(zero());
            }
            let r = p % q;
            Value::Float(if r != 0.0 && (r < 0.0) != (q < 0.0) {
                r + q
            } else {
                r
            })
        }
        ("**", Number::Int(i), Number::Int(j)) if j >= 0 => {
            let exponent = u32::try_from(j).map_err(|_| over())?;
            Value::Int(i.checked_pow(exponent).ok_or_else(over)?)
        }
        ("**", _, _) => {
            let (p, q) = (x.float(), y.float());
            if p == 0.0 && q < 0.0 {
                return Err(error(
                    ErrorKind::Value,
                    "0.0 cannot be raised to a negative power",
                    range.clone(),
                ));
            }
            if p < 0.0 && q.fract() != 0.0 {
                return Err(error(
                    ErrorKind::Value,
                    "a negative number raised to a fractional power is complex",
                    range.clone(),
                ));
            }
            Value::Float(p.powf(q))
        }
        _ => return Err(type_error()),
    };
    if let Value::Float(f) = value
        && f.is_infinite()
        && x.float().is_finite()
        && y.float().is_finite()
    {
        return Err(error(
            ErrorKind::Value,
            format!("the result of {op} is too large for a float"),
            range.clone(),
        ));
    }
    Ok(value)
}

/// Python's floor division of integers (`j != 0`, no overflow).
fn floor_div(i: i64, j: i64) -> i64 {
    let q = i / j;
    if (i % j != 0) && ((i < 0) != (j < 0)) {
        q - 1
    } else {
        q
    }
}

/// `'%s_%d' % (a, b)`: the `%s`, `%d`, `%i`, `%f`, `%g`, `%e` and `%%` conversions, with an
/// optional precision.
fn percent_format(format: &str, args: &Value, range: &Range<usize>) -> Result<Value, Error> {
    let items: Vec<Value> = match args {
        Value::List(l) => (**l).clone(),
        other => vec![other.clone()],
    };
    let bad = |m: &str| error(ErrorKind::Value, m.to_string(), range.clone());
    let mut out = String::new();
    let mut next = items.iter();
    let mut chars = format.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let mut precision = None;
        if chars.peek() == Some(&'.') {
            chars.next();
            let mut digits = String::new();
            while let Some(d) = chars.peek().filter(|d| d.is_ascii_digit()) {
                digits.push(*d);
                chars.next();
            }
            precision = Some(
                digits
                    .parse::<usize>()
                    .map_err(|_| bad("bad precision in a % format"))?
                    .min(64),
            );
        }
        let conversion = chars.next().ok_or_else(|| bad("incomplete % format"))?;
        if conversion == '%' {
            out.push('%');
            continue;
        }
        let arg = next
            .next()
            .ok_or_else(|| bad("not enough arguments for the % format"))?;
        let number = || {
            arg.as_number()
                .ok_or_else(|| bad("a number is required for %d, %f, %g, %e"))
        };
        match conversion {
            's' => out.push_str(&arg.to_string()),
            'r' => out.push_str(&arg.repr()),
            'd' | 'i' => out.push_str(&match number()? {
                Number::Int(i) => i.to_string(),
                Number::Float(f) => format!("{}", f.trunc()),
            }),
            'f' => out.push_str(&format!("{:.*}", precision.unwrap_or(6), number()?.float())),
            'e' => out.push_str(&exponent_format(number()?.float(), precision.unwrap_or(6))),
            'g' => out.push_str(&general_format(number()?.float(), precision.unwrap_or(6))),
            other => {
                return Err(bad(&format!(
                    "the % conversion `%{other}` is not supported"
                )));
            }
        }
        check_len(out.len(), range)?;
    }
    if next.next().is_some() {
        return Err(bad("not all arguments converted during string formatting"));
    }
    Ok(Value::Str(out.into()))
}

/// `%e` with `precision` digits: `1.500000e+00`.
fn exponent_format(x: f64, precision: usize) -> String {
    let s = format!("{x:.precision$e}");
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let (sign, digits) = match exp.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', exp),
            };
            format!("{mantissa}e{sign}{digits:0>2}")
        }
        None => s,
    }
}

/// `%g` with `precision` significant digits.
fn general_format(x: f64, precision: usize) -> String {
    if !x.is_finite() {
        return float_repr(x);
    }
    let p = precision.max(1);
    if x == 0.0 {
        return "0".into();
    }
    let exp = x.abs().log10().floor() as i32;
    let s = if exp < -4 || exp >= p as i32 {
        exponent_format(x, p - 1)
    } else {
        format!("{:.*}", (p as i32 - 1 - exp).max(0) as usize, x)
    };
    // Trailing zeros go, as in Python's %g.
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        None if s.contains('.') => s.trim_end_matches('0').trim_end_matches('.').to_string(),
        _ => s,
    }
}

fn compare<E>(op: &str, a: &Value, b: &Value, range: &Range<usize>) -> Result<bool, Failure<E>> {
    let order = || {
        ordering(a, b).ok_or_else(|| {
            Failure::Error(error(
                ErrorKind::Value,
                format!(
                    "`{op}` is not supported between {} and {}",
                    a.type_name(),
                    b.type_name()
                ),
                range.clone(),
            ))
        })
    };
    use std::cmp::Ordering::*;
    Ok(match op {
        "==" => equal(a, b),
        "!=" => !equal(a, b),
        "<" => order()? == Less,
        ">" => order()? == Greater,
        "<=" => matches!(order()?, Less | Equal),
        ">=" => matches!(order()?, Greater | Equal),
        "is" => identical(a, b),
        "is not" => !identical(a, b),
        "in" | "not in" => {
            let found = match b {
                Value::Str(s) => match a {
                    Value::Str(needle) => s.contains(&**needle),
                    _ => {
                        return Err(Failure::Error(error(
                            ErrorKind::Value,
                            format!("'in <string>' requires a string, not {}", a.type_name()),
                            range.clone(),
                        )));
                    }
                },
                Value::List(items) => items.iter().any(|v| equal(a, v)),
                Value::Dict(entries) => entries.iter().any(|(k, _)| equal(a, k)),
                _ => {
                    return Err(Failure::Error(error(
                        ErrorKind::Value,
                        format!("{} is not a container", b.type_name()),
                        range.clone(),
                    )));
                }
            };
            found == (op == "in")
        }
        _ => unreachable!("the parser makes only these comparison operators"),
    })
}

/// `is`: the same singleton (`None`, `True`, `False`), or equal numbers and strings (which
/// Python may or may not intern; equality is the useful reading).
fn identical(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::None, Value::None) => true,
        (Value::Bool(x), Value::Bool(y)) => x == y,
        (Value::Bool(_), _) | (_, Value::Bool(_)) | (Value::None, _) | (_, Value::None) => false,
        _ => equal(a, b),
    }
}

fn equal(a: &Value, b: &Value) -> bool {
    if let (Some(x), Some(y)) = (a.as_number(), b.as_number()) {
        return match (x, y) {
            (Number::Int(i), Number::Int(j)) => i == j,
            _ => x.float() == y.float(),
        };
    }
    match (a, b) {
        (Value::None, Value::None) => true,
        (Value::Str(x), Value::Str(y)) => x == y,
        (Value::List(x), Value::List(y)) => {
            x.len() == y.len() && x.iter().zip(y.iter()).all(|(p, q)| equal(p, q))
        }
        (Value::Dict(x), Value::Dict(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.iter().any(|(k2, v2)| equal(k, k2) && equal(v, v2)))
        }
        (Value::Builtin(x), Value::Builtin(y)) => x == y,
        (Value::Module(x), Value::Module(y)) => x == y,
        (Value::Namespace(x), Value::Namespace(y)) => x == y,
        _ => false,
    }
}

fn ordering(a: &Value, b: &Value) -> Option<std::cmp::Ordering> {
    if let (Some(x), Some(y)) = (a.as_number(), b.as_number()) {
        return match (x, y) {
            (Number::Int(i), Number::Int(j)) => Some(i.cmp(&j)),
            _ => x
                .float()
                .partial_cmp(&y.float())
                .or(Some(std::cmp::Ordering::Greater)),
        };
    }
    match (a, b) {
        (Value::Str(x), Value::Str(y)) => Some(x.cmp(y)),
        (Value::List(x), Value::List(y)) => {
            for (p, q) in x.iter().zip(y.iter()) {
                if !equal(p, q) {
                    return ordering(p, q);
                }
            }
            Some(x.len().cmp(&y.len()))
        }
        _ => None,
    }
}

fn index(target: &Value, key: &Value, range: &Range<usize>) -> Result<Value, Error> {
    let out_of_range = |what: &str| {
        error(
            ErrorKind::Value,
            format!("{what} index {} is out of range", key.repr()),
            range.clone(),
        )
    };
    let position = |len: usize| -> Result<usize, Error> {
        let i = key.as_index().ok_or_else(|| {
            error(
                ErrorKind::Value,
                format!("indices must be integers, not {}", key.type_name()),
                range.clone(),
            )
        })?;
        let len = len as i64;
        let i = if i < 0 { i + len } else { i };
        if (0..len).contains(&i) {
            Ok(i as usize)
        } else {
            Err(out_of_range(if len >= 0 { "the" } else { "" }))
        }
    };
    match target {
        Value::List(items) => Ok(items[position(items.len())?].clone()),
        Value::Str(s) => {
            let chars: Vec<char> = s.chars().collect();
            Ok(Value::Str(chars[position(chars.len())?].to_string().into()))
        }
        Value::Dict(entries) => entries
            .iter()
            .find(|(k, _)| equal(k, key))
            .map(|(_, v)| v.clone())
            .ok_or_else(|| {
                let keys: Vec<String> = entries.iter().take(12).map(|(k, _)| k.repr()).collect();
                error(
                    ErrorKind::Value,
                    format!(
                        "key {} is not in the dict (its keys: {})",
                        key.repr(),
                        keys.join(", ")
                    ),
                    range.clone(),
                )
            }),
        other => Err(error(
            ErrorKind::Value,
            format!("{} cannot be indexed", other.type_name()),
            range.clone(),
        )),
    }
}

fn slice(
    target: &Value,
    lo: Option<i64>,
    hi: Option<i64>,
    range: &Range<usize>,
) -> Result<Value, Error> {
    let bounds = |len: usize| {
        let len = len as i64;
        let clamp = |i: i64| (if i < 0 { i + len } else { i }).clamp(0, len) as usize;
        let start = lo.map_or(0, clamp);
        let end = hi.map_or(len as usize, clamp);
        (start, end.max(start))
    };
    match target {
        Value::List(items) => {
            let (a, b) = bounds(items.len());
            Ok(Value::List(Rc::new(items[a..b].to_vec())))
        }
        Value::Str(s) => {
            let chars: Vec<char> = s.chars().collect();
            let (a, b) = bounds(chars.len());
            Ok(Value::Str(chars[a..b].iter().collect::<String>().into()))
        }
        other => Err(error(
            ErrorKind::Value,
            format!("{} cannot be sliced", other.type_name()),
            range.clone(),
        )),
    }
}

fn call<E: Env>(f: &Value, args: &[Value], range: &Range<usize>, env: &mut E) -> Eval<E::Error> {
    let fail = |m: String| Failure::Error(error(ErrorKind::Value, m, range.clone()));
    match f {
        Value::Builtin(Builtin::LoadYaml) => {
            let [Value::Str(path)] = args else {
                return Err(fail("xacro.load_yaml() takes one file name".into()));
            };
            match env.load_yaml(path).map_err(Failure::Env)? {
                Ok(v) => Ok(v),
                Err(message) => Err(fail(message)),
            }
        }
        Value::Builtin(b) => builtin(*b, args, range).map_err(Failure::Error),
        Value::Method(receiver, m) => method(receiver, *m, args, range).map_err(Failure::Error),
        other => Err(fail(format!("{} is not callable", other.describe()))),
    }
}

fn arity(name: &str, args: &[Value], counts: &[usize], range: &Range<usize>) -> Result<(), Error> {
    if counts.contains(&args.len()) {
        return Ok(());
    }
    let want: Vec<String> = counts.iter().map(usize::to_string).collect();
    Err(error(
        ErrorKind::Value,
        format!(
            "{name}() takes {} argument{} ({} given)",
            want.join(" or "),
            if counts == [1] { "" } else { "s" },
            args.len()
        ),
        range.clone(),
    ))
}

fn builtin(b: Builtin, args: &[Value], range: &Range<usize>) -> Result<Value, Error> {
    let name = b.name();
    let fail = |m: String| error(ErrorKind::Value, m, range.clone());
    let number = |v: &Value| {
        v.as_number()
            .map(Number::float)
            .ok_or_else(|| fail(format!("{name}() needs a number, not {}", v.type_name())))
    };
    // A math function: NaN out of finite arguments is a domain error, as in Python.
    let math = |x: f64, inputs: &[f64]| -> Result<Value, Error> {
        if x.is_nan() && inputs.iter().all(|v| !v.is_nan()) {
            return Err(fail(format!("math domain error in {name}()")));
        }
        if x.is_infinite() && inputs.iter().all(|v| v.is_finite()) {
            return Err(fail(format!(
                "math range error in {name}(): the result overflows"
            )));
        }
        Ok(Value::Float(x))
    };
    let one = |args: &[Value]| -> Result<f64, Error> {
        arity(name, args, &[1], range)?;
        number(&args[0])
    };
    let two = |args: &[Value]| -> Result<(f64, f64), Error> {
        arity(name, args, &[2], range)?;
        Ok((number(&args[0])?, number(&args[1])?))
    };
    match b {
        Builtin::Sin => {
            let x = one(args)?;
            math(x.sin(), &[x])
        }
        Builtin::Cos => {
            let x = one(args)?;
            math(x.cos(), &[x])
        }
        Builtin::Tan => {
            let x = one(args)?;
            math(x.tan(), &[x])
        }
        Builtin::Asin => {
            let x = one(args)?;
            math(x.asin(), &[x])
        }
        Builtin::Acos => {
            let x = one(args)?;
            math(x.acos(), &[x])
        }
        Builtin::Atan => {
            let x = one(args)?;
            math(x.atan(), &[x])
        }
        Builtin::Sinh => {
            let x = one(args)?;
            math(x.sinh(), &[x])
        }
        Builtin::Cosh => {
            let x = one(args)?;
            math(x.cosh(), &[x])
        }
        Builtin::Tanh => {
            let x = one(args)?;
            math(x.tanh(), &[x])
        }
        Builtin::Sqrt => {
            let x = one(args)?;
            math(x.sqrt(), &[x])
        }
        Builtin::Exp => {
            let x = one(args)?;
            math(x.exp(), &[x])
        }
        Builtin::Log10 => {
            let x = one(args)?;
            positive(x, name, range)?;
            math(x.log10(), &[x])
        }
        Builtin::Log2 => {
            let x = one(args)?;
            positive(x, name, range)?;
            math(x.log2(), &[x])
        }
        Builtin::Fabs => {
            let x = one(args)?;
            math(x.abs(), &[x])
        }
        Builtin::Radians => {
            let x = one(args)?;
            math(x.to_radians(), &[x])
        }
        Builtin::Degrees => {
            let x = one(args)?;
            math(x.to_degrees(), &[x])
        }
        Builtin::Atan2 => {
            let (y, x) = two(args)?;
            math(y.atan2(x), &[y, x])
        }
        Builtin::Hypot => {
            let (x, y) = two(args)?;
            math(x.hypot(y), &[x, y])
        }
        Builtin::Copysign => {
            let (x, y) = two(args)?;
            math(x.copysign(y), &[x, y])
        }
        Builtin::Pow => {
            let (x, y) = two(args)?;
            if x < 0.0 && y.fract() != 0.0 || x == 0.0 && y < 0.0 {
                return Err(fail("math domain error in pow()".into()));
            }
            math(x.powf(y), &[x, y])
        }
        Builtin::Fmod => {
            let (x, y) = two(args)?;
            if y == 0.0 {
                return Err(fail("math domain error in fmod()".into()));
            }
            math(x % y, &[x, y])
        }
        Builtin::Log => {
            arity(name, args, &[1, 2], range)?;
            let x = number(&args[0])?;
            positive(x, name, range)?;
            match args.get(1) {
                None => math(x.ln(), &[x]),
                Some(base) => {
                    let base = number(base)?;
                    positive(base, name, range)?;
                    if base == 1.0 {
                        return Err(fail("division by zero in log() with base 1".into()));
                    }
                    math(x.ln() / base.ln(), &[x, base])
                }
            }
        }
        Builtin::Floor | Builtin::Ceil | Builtin::Trunc => {
            arity(name, args, &[1], range)?;
            if let Some(Number::Int(i)) = args[0].as_number() {
                return Ok(Value::Int(i));
            }
            let x = number(&args[0])?;
            let r = match b {
                Builtin::Floor => x.floor(),
                Builtin::Ceil => x.ceil(),
                _ => x.trunc(),
            };
            float_to_int(r, range)
        }
        Builtin::IsNan => Ok(Value::Bool(one(args)?.is_nan())),
        Builtin::IsInf => Ok(Value::Bool(one(args)?.is_infinite())),
        Builtin::IsFinite => Ok(Value::Bool(one(args)?.is_finite())),
        Builtin::Abs => {
            arity(name, args, &[1], range)?;
            match args[0].as_number() {
                Some(Number::Int(i)) => i
                    .checked_abs()
                    .map(Value::Int)
                    .ok_or_else(|| fail("integer overflow in abs()".into())),
                Some(Number::Float(f)) => Ok(Value::Float(f.abs())),
                None => Err(fail(format!(
                    "bad operand type for abs(): {}",
                    args[0].type_name()
                ))),
            }
        }
        Builtin::Min | Builtin::Max => {
            let items: Vec<Value> = match args {
                [Value::List(l)] => (**l).clone(),
                [single] => return Err(fail(format!("{} is not iterable", single.type_name()))),
                _ => args.to_vec(),
            };
            let mut best: Option<Value> = None;
            for v in items {
                best = Some(match best {
                    None => v,
                    Some(current) => {
                        let o = ordering(&v, &current).ok_or_else(|| {
                            fail(format!(
                                "{name}() cannot compare {} and {}",
                                v.type_name(),
                                current.type_name()
                            ))
                        })?;
                        let better = if b == Builtin::Min {
                            o == std::cmp::Ordering::Less
                        } else {
                            o == std::cmp::Ordering::Greater
                        };
                        if better { v } else { current }
                    }
                });
            }
            best.ok_or_else(|| fail(format!("{name}() of an empty sequence")))
        }
        Builtin::Float => {
            arity(name, args, &[0, 1], range)?;
            match args.first() {
                None => Ok(Value::Float(0.0)),
                Some(Value::Str(s)) => parse_python_float(s).map(Value::Float).ok_or_else(|| {
                    fail(format!(
                        "could not convert string to float: {}",
                        repr_str(s)
                    ))
                }),
                Some(v) => Ok(Value::Float(number(v)?)),
            }
        }
        Builtin::Int => {
            arity(name, args, &[0, 1], range)?;
            match args.first() {
                None => Ok(Value::Int(0)),
                Some(Value::Str(s)) => parse_python_int(s).map(Value::Int).ok_or_else(|| {
                    fail(format!(
                        "invalid literal for int() with base 10: {}",
                        repr_str(s)
                    ))
                }),
                Some(v) => match v.as_number() {
                    Some(Number::Int(i)) => Ok(Value::Int(i)),
                    Some(Number::Float(f)) => float_to_int(f.trunc(), range),
                    None => Err(fail(format!("int() cannot convert {}", v.type_name()))),
                },
            }
        }
        Builtin::Bool => {
            arity(name, args, &[0, 1], range)?;
            Ok(Value::Bool(args.first().is_some_and(Value::truthy)))
        }
        Builtin::Str => {
            arity(name, args, &[0, 1], range)?;
            Ok(Value::Str(
                args.first().map_or(String::new(), Value::to_string).into(),
            ))
        }
        Builtin::Len => {
            arity(name, args, &[1], range)?;
            let n = match &args[0] {
                Value::Str(s) => s.chars().count(),
                Value::List(l) => l.len(),
                Value::Dict(d) => d.len(),
                other => return Err(fail(format!("{} has no len()", other.type_name()))),
            };
            Ok(Value::Int(n as i64))
        }
        Builtin::Round => {
            arity(name, args, &[1, 2], range)?;
            let x = args[0].as_number().ok_or_else(|| {
                fail(format!(
                    "round() needs a number, not {}",
                    args[0].type_name()
                ))
            })?;
            match args.get(1) {
                None | Some(Value::None) => match x {
                    Number::Int(i) => Ok(Value::Int(i)),
                    Number::Float(f) => float_to_int(f.round_ties_even(), range),
                },
                Some(digits) => {
                    let n = digits
                        .as_index()
                        .ok_or_else(|| fail("round() needs integer digits".into()))?;
                    match x {
                        Number::Int(i) => Ok(Value::Int(i)),
                        Number::Float(f) if !f.is_finite() || !(0..=300).contains(&n) => {
                            Ok(Value::Float(f))
                        }
                        Number::Float(f) => Ok(Value::Float(
                            format!("{f:.*}", n as usize).parse().unwrap_or(f),
                        )),
                    }
                }
            }
        }
        Builtin::List | Builtin::Sorted => {
            arity(name, args, &[0, 1], range)?;
            let mut items: Vec<Value> = match args.first() {
                None => Vec::new(),
                Some(Value::List(l)) => (**l).clone(),
                Some(Value::Str(s)) => s
                    .chars()
                    .map(|c| Value::Str(c.to_string().into()))
                    .collect(),
                Some(Value::Dict(d)) => d.iter().map(|(k, _)| k.clone()).collect(),
                Some(other) => return Err(fail(format!("{} is not iterable", other.type_name()))),
            };
            if b == Builtin::Sorted {
                let mut failed = false;
                items.sort_by(|p, q| {
                    ordering(p, q).unwrap_or_else(|| {
                        failed = true;
                        std::cmp::Ordering::Equal
                    })
                });
                if failed {
                    return Err(fail("sorted() cannot compare the items".into()));
                }
            }
            Ok(Value::List(Rc::new(items)))
        }
        Builtin::Sum => {
            arity(name, args, &[1], range)?;
            let Value::List(items) = &args[0] else {
                return Err(fail(format!("{} is not iterable", args[0].type_name())));
            };
            let mut total = Value::Int(0);
            for item in items.iter() {
                total = binary("+", &total, item, range)?;
            }
            Ok(total)
        }
        Builtin::LoadYaml => unreachable!("load_yaml is called through the environment"),
    }
}

fn positive(x: f64, name: &str, range: &Range<usize>) -> Result<(), Error> {
    if x <= 0.0 {
        return Err(error(
            ErrorKind::Value,
            format!("math domain error in {name}(): the argument must be positive"),
            range.clone(),
        ));
    }
    Ok(())
}

fn float_to_int(x: f64, range: &Range<usize>) -> Result<Value, Error> {
    if !x.is_finite() || x.abs() >= 9.2e18 {
        return Err(error(
            ErrorKind::Value,
            format!("cannot convert {} to an integer", float_repr(x)),
            range.clone(),
        ));
    }
    Ok(Value::Int(x as i64))
}

fn method(
    receiver: &Value,
    m: Method,
    args: &[Value],
    range: &Range<usize>,
) -> Result<Value, Error> {
    let fail = |msg: String| error(ErrorKind::Value, msg, range.clone());
    let text = |v: &Value| match v {
        Value::Str(s) => Ok(s.clone()),
        other => Err(fail(format!(
            "a string is needed, not {}",
            other.type_name()
        ))),
    };
    let string = |s: String| -> Result<Value, Error> {
        check_len(s.len(), range)?;
        Ok(Value::Str(s.into()))
    };
    match (receiver, m) {
        (Value::Str(s), Method::Lower) => string(s.to_lowercase()),
        (Value::Str(s), Method::Upper) => string(s.to_uppercase()),
        (Value::Str(s), Method::Strip) => string(s.trim().to_string()),
        (Value::Str(s), Method::Replace) => {
            arity("replace", args, &[2], range)?;
            let (from, to) = (text(&args[0])?, text(&args[1])?);
            if from.is_empty() {
                return Err(fail(
                    "replace() with an empty pattern is not supported".into(),
                ));
            }
            let count = s.matches(&*from).count();
            check_len(s.len() + count.saturating_mul(to.len()), range)?;
            string(s.replace(&*from, &to))
        }
        (Value::Str(s), Method::StartsWith) => {
            arity("startswith", args, &[1], range)?;
            Ok(Value::Bool(s.starts_with(&*text(&args[0])?)))
        }
        (Value::Str(s), Method::EndsWith) => {
            arity("endswith", args, &[1], range)?;
            Ok(Value::Bool(s.ends_with(&*text(&args[0])?)))
        }
        (Value::Str(s), Method::Split) => {
            arity("split", args, &[0, 1], range)?;
            let parts: Vec<Value> = match args.first() {
                None | Some(Value::None) => {
                    s.split_whitespace().map(|p| Value::Str(p.into())).collect()
                }
                Some(sep) => {
                    let sep = text(sep)?;
                    if sep.is_empty() {
                        return Err(fail("empty separator".into()));
                    }
                    s.split(&*sep).map(|p| Value::Str(p.into())).collect()
                }
            };
            Ok(Value::List(Rc::new(parts)))
        }
        (Value::Str(s), Method::Join) => {
            arity("join", args, &[1], range)?;
            let Value::List(items) = &args[0] else {
                return Err(fail(format!(
                    "join() needs a list, not {}",
                    args[0].type_name()
                )));
            };
            let parts = items.iter().map(text).collect::<Result<Vec<_>, _>>()?;
            let total: usize = parts.iter().map(|p| p.len() + s.len()).sum();
            check_len(total, range)?;
            string(parts.iter().map(|p| &**p).collect::<Vec<_>>().join(s))
        }
        (Value::Str(s), Method::Format) => {
            let mut out = String::new();
            let mut auto = 0;
            let mut rest = &**s;
            while let Some(open) = rest.find(['{', '}']) {
                out.push_str(&rest[..open]);
                let tail = &rest[open..];
                if tail.starts_with("{{") || tail.starts_with("}}") {
                    out.push_str(&tail[..1]);
                    rest = &tail[2..];
                    continue;
                }
                let close = tail
                    .find('}')
                    .filter(|_| tail.starts_with('{'))
                    .ok_or_else(|| fail("a single `}` in a format string".into()))?;
                let field = &tail[1..close];
                let position = if field.is_empty() {
                    auto += 1;
                    auto - 1
                } else {
                    field.parse::<usize>().map_err(|_| {
                        fail(format!(
                            "the format field `{{{field}}}` is not supported (only {{}} and {{0}})"
                        ))
                    })?
                };
                let arg = args
                    .get(position)
                    .ok_or_else(|| fail(format!("format() has no argument {position}")))?;
                out.push_str(&arg.to_string());
                check_len(out.len(), range)?;
                rest = &tail[close + 1..];
            }
            out.push_str(rest);
            string(out)
        }
        (Value::Dict(entries), Method::Get) => {
            arity("get", args, &[1, 2], range)?;
            Ok(entries
                .iter()
                .find(|(k, _)| equal(k, &args[0]))
                .map(|(_, v)| v.clone())
                .unwrap_or_else(|| args.get(1).cloned().unwrap_or(Value::None)))
        }
        (Value::Dict(entries), Method::Keys | Method::Values | Method::Items) => {
            arity("keys", args, &[0], range)?;
            let items = entries
                .iter()
                .map(|(k, v)| match m {
                    Method::Keys => k.clone(),
                    Method::Values => v.clone(),
                    _ => Value::List(Rc::new(vec![k.clone(), v.clone()])),
                })
                .collect();
            Ok(Value::List(Rc::new(items)))
        }
        _ => Err(fail(format!("{} has no such method", receiver.type_name()))),
    }
}

// ---------------------------------------------------------------------------------------------
// Values: conversions and Python's text forms.

impl Value {
    /// Python's truth value.
    pub fn truthy(&self) -> bool {
        match self {
            Value::None => false,
            Value::Bool(b) => *b,
            Value::Int(i) => *i != 0,
            Value::Float(f) => *f != 0.0,
            Value::Str(s) => !s.is_empty(),
            Value::List(l) => !l.is_empty(),
            Value::Dict(d) => !d.is_empty(),
            _ => true,
        }
    }

    fn as_number(&self) -> Option<Number> {
        match self {
            Value::Bool(b) => Some(Number::Int(i64::from(*b))),
            Value::Int(i) => Some(Number::Int(*i)),
            Value::Float(f) => Some(Number::Float(*f)),
            _ => None,
        }
    }

    fn as_index(&self) -> Option<i64> {
        match self {
            Value::Bool(b) => Some(i64::from(*b)),
            Value::Int(i) => Some(*i),
            _ => None,
        }
    }

    /// The value as a float, when it is a number.
    pub fn as_f64(&self) -> Option<f64> {
        self.as_number().map(Number::float)
    }

    /// Python's type name (`int`, `str`, ...).
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::None => "NoneType",
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Str(_) => "str",
            Value::List(_) => "list",
            Value::Dict(_) => "dict",
            Value::Builtin(_) | Value::Method(..) => "builtin_function_or_method",
            Value::Module(_) | Value::Namespace(_) => "module",
        }
    }

    fn describe(&self) -> String {
        match self {
            Value::Module(Module::Math) => "module `math`".into(),
            Value::Module(Module::Python) => "module `python`".into(),
            Value::Module(Module::Xacro) => "module `xacro`".into(),
            Value::Namespace(_) => "the namespace".into(),
            Value::Builtin(b) => format!("function `{}`", b.name()),
            Value::Dict(_) => "the dict".into(),
            other => format!("a value of type {}", other.type_name()),
        }
    }

    /// Python's `repr`: strings quoted, as in a list's text.
    pub fn repr(&self) -> String {
        match self {
            Value::Str(s) => repr_str(s),
            other => other.to_string(),
        }
    }
}

impl fmt::Display for Value {
    /// Python's `str`: `0.5`, `1.0`, `1e-05`, `True`, `[1, 'a']`, `{'k': 2}`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::None => f.write_str("None"),
            Value::Bool(true) => f.write_str("True"),
            Value::Bool(false) => f.write_str("False"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Float(x) => f.write_str(&float_repr(*x)),
            Value::Str(s) => f.write_str(s),
            Value::List(items) => {
                f.write_str("[")?;
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    f.write_str(&v.repr())?;
                }
                f.write_str("]")
            }
            Value::Dict(entries) => {
                f.write_str("{")?;
                for (i, (k, v)) in entries.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{}: {}", k.repr(), v.repr())?;
                }
                f.write_str("}")
            }
            Value::Builtin(b) => write!(f, "<built-in function {}>", b.name()),
            Value::Method(..) => f.write_str("<built-in method>"),
            Value::Module(_) | Value::Namespace(_) => f.write_str("<module>"),
        }
    }
}

/// Python's `repr` of a string: single quotes unless the text holds one and no double quote.
fn repr_str(s: &str) -> String {
    let quote = if s.contains('\'') && !s.contains('"') {
        '"'
    } else {
        '\''
    };
    let mut out = String::with_capacity(s.len() + 2);
    out.push(quote);
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if c == quote => {
                out.push('\\');
                out.push(c);
            }
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                out.push_str(&format!("\\x{:02x}", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push(quote);
    out
}

/// Python's `repr` of a float: the shortest text that reads back to it, in positional form
/// for exponents from -4 to 15 (`0.0001`, `100.0`) and scientific otherwise (`1e-05`,
/// `1e+16`).
///
/// ```
/// use kinc::front::xacro::expr::float_repr;
/// assert_eq!(float_repr(100.0), "100.0");
/// assert_eq!(float_repr(1e-5), "1e-05");
/// assert_eq!(float_repr(1.5707963267948966), "1.5707963267948966");
/// assert_eq!(float_repr(1e16), "1e+16");
/// assert_eq!(float_repr(-0.0), "-0.0");
/// ```
pub fn float_repr(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    // Rust's `{:e}` gives the shortest round-trip digits: `1.2345e-7`, `1e0`.
    let sci = format!("{:e}", x.abs());
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let sign = if x.is_sign_negative() { "-" } else { "" };
    if (-4..16).contains(&exponent) {
        let point = exponent + 1;
        let body = if point <= 0 {
            format!("0.{}{digits}", "0".repeat((-point) as usize))
        } else if point as usize >= digits.len() {
            format!("{digits}{}.0", "0".repeat(point as usize - digits.len()))
        } else {
            format!(
                "{}.{}",
                &digits[..point as usize],
                &digits[point as usize..]
            )
        };
        format!("{sign}{body}")
    } else {
        let mantissa = if digits.len() > 1 {
            format!("{}.{}", &digits[..1], &digits[1..])
        } else {
            digits
        };
        let exp_sign = if exponent < 0 { '-' } else { '+' };
        format!("{sign}{mantissa}e{exp_sign}{:02}", exponent.abs())
    }
}

/// Python's `int(text)` for base 10: optional sign, digits, underscores between digits,
/// surrounding whitespace.
pub fn parse_python_int(text: &str) -> Option<i64> {
    let t = text.trim();
    let unsigned = t.strip_prefix(['+', '-']).unwrap_or(t);
    if unsigned.is_empty()
        || unsigned.starts_with('_')
        || unsigned.ends_with('_')
        || unsigned.contains("__")
        || !unsigned.bytes().all(|b| b.is_ascii_digit() || b == b'_')
    {
        return None;
    }
    t.replace('_', "").parse().ok()
}

/// Python's `float(text)`: decimal and scientific forms, `inf`, `infinity` and `nan` in any
/// case, surrounding whitespace.
pub fn parse_python_float(text: &str) -> Option<f64> {
    let t = text.trim();
    let unsigned = t.strip_prefix(['+', '-']).unwrap_or(t);
    let negative = t.starts_with('-');
    let lower = unsigned.to_ascii_lowercase();
    if lower == "inf" || lower == "infinity" {
        return Some(if negative {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        });
    }
    if lower == "nan" {
        return Some(f64::NAN);
    }
    let valid = !unsigned.is_empty()
        && unsigned
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-' | b'_'))
        && unsigned.bytes().any(|b| b.is_ascii_digit());
    if !valid || unsigned.contains("__") || unsigned.starts_with('_') || unsigned.ends_with('_') {
        return None;
    }
    t.replace('_', "").parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str) -> Value {
        evaluate_str(text).unwrap_or_else(|e| panic!("{text}: {e:?}"))
    }

    fn fails(text: &str) -> Error {
        match evaluate_str(text) {
            Ok(v) => panic!("{text} gave {v}"),
            Err(e) => e,
        }
    }

    #[test]
    fn arithmetic_follows_python() {
        assert_eq!(eval("1 + 2 * 3"), Value::Int(7));
        assert_eq!(eval("7 / 2"), Value::Float(3.5));
        assert_eq!(eval("-7 // 2"), Value::Int(-4));
        assert_eq!(eval("-7 % 3"), Value::Int(2));
        assert_eq!(eval("7 % -3"), Value::Int(-2));
        assert_eq!(eval("-7.5 % 2"), Value::Float(0.5));
        assert_eq!(eval("2 ** 10"), Value::Int(1024));
        assert_eq!(eval("2 ** -1"), Value::Float(0.5));
        assert_eq!(eval("-2 ** 2"), Value::Int(-4));
        assert_eq!(eval("2 ** 3 ** 2"), Value::Int(512));
        assert_eq!(eval("True + 1"), Value::Int(2));
        assert_eq!(eval("1_000 + 0x10 + 0b11"), Value::Int(1019));
        assert_eq!(eval(".5 + 5. + 1e-1").to_string(), "5.6");
        assert_eq!(fails("1 / 0").kind, ErrorKind::Value);
        assert_eq!(fails("1 // 0").kind, ErrorKind::Value);
        assert_eq!(fails("2 ** 64").kind, ErrorKind::TooLarge);
        assert_eq!(fails("9223372036854775807 + 1").kind, ErrorKind::TooLarge);
        assert_eq!(fails("(-8) ** 0.5").kind, ErrorKind::Value);
        assert_eq!(fails("'a' + 1").kind, ErrorKind::Value);
    }

    #[test]
    fn strings_lists_and_dicts() {
        assert_eq!(eval("'ab' + \"cd\"").to_string(), "abcd");
        assert_eq!(eval("'a' 'b'").to_string(), "ab");
        assert_eq!(eval("'ab' * 3").to_string(), "ababab");
        assert_eq!(eval("[1, 2.0, 'x']").to_string(), "[1, 2.0, 'x']");
        assert_eq!(eval("[1, 2, 3][-1]"), Value::Int(3));
        assert_eq!(eval("(1, 2)[0]"), Value::Int(1));
        assert_eq!(eval("'hello'[1:3]").to_string(), "el");
        assert_eq!(eval("[1, 2, 3][1:]").to_string(), "[2, 3]");
        assert_eq!(eval("{'a': 1, 'b': [2]}['b'][0]"), Value::Int(2));
        assert_eq!(eval("{'a': 1}.a"), Value::Int(1));
        assert_eq!(eval("{'a': 1}.get('z', 5)"), Value::Int(5));
        assert_eq!(eval("'a' in {'a': 1} and 2 not in [1]"), Value::Bool(true));
        assert_eq!(eval("len('héllo') + len([1]) + len({})"), Value::Int(6));
        assert_eq!(
            eval("'x_%s_%d_%.2f' % ('a', 3, 0.5)").to_string(),
            "x_a_3_0.50"
        );
        assert_eq!(eval("'{}-{}'.format(1, 'b')").to_string(), "1-b");
        assert_eq!(eval("'A,B'.lower().split(',')").to_string(), "['a', 'b']");
        assert_eq!(eval("'-'.join(['a', 'b'])").to_string(), "a-b");
        assert_eq!(eval("str(\"it's\")").repr(), "\"it's\"");
        assert_eq!(fails("[1][1]").kind, ErrorKind::Value);
        assert_eq!(fails("{'a': 1}['b']").kind, ErrorKind::Value);
        assert_eq!(fails("'x' * 2000000").kind, ErrorKind::TooLarge);
    }

    #[test]
    fn logic_and_comparisons() {
        assert_eq!(eval("1 < 2 < 3"), Value::Bool(true));
        assert_eq!(eval("1 < 3 < 2"), Value::Bool(false));
        assert_eq!(eval("1 == 1.0 and 'a' != 'b'"), Value::Bool(true));
        assert_eq!(eval("0 or 'x'").to_string(), "x");
        assert_eq!(eval("0 and undefined_name"), Value::Int(0));
        assert_eq!(eval("1 if True else undefined_name"), Value::Int(1));
        assert_eq!(eval("not []"), Value::Bool(true));
        assert_eq!(eval("None is None and 1 is not None"), Value::Bool(true));
        assert_eq!(eval("[1, 2] < [1, 3]"), Value::Bool(true));
        assert_eq!(fails("1 < 'a'").kind, ErrorKind::Value);
    }

    #[test]
    fn functions_and_constants() {
        assert_eq!(eval("pi"), Value::Float(std::f64::consts::PI));
        assert_eq!(
            eval("math.pi / 2"),
            Value::Float(std::f64::consts::FRAC_PI_2)
        );
        assert_eq!(
            eval("radians(90)"),
            Value::Float(std::f64::consts::FRAC_PI_2)
        );
        assert_eq!(eval("degrees(pi)"), Value::Float(180.0));
        assert_eq!(
            eval("atan2(1, 1)"),
            Value::Float(std::f64::consts::FRAC_PI_4)
        );
        assert_eq!(
            eval("sqrt(16) + abs(-2) + min(3, 1, 2) + max([4, 5])"),
            Value::Float(12.0)
        );
        assert_eq!(eval("int('12') + int(2.9) + int(-2.9)"), Value::Int(12));
        assert_eq!(eval("float('1e-3')"), Value::Float(1e-3));
        assert_eq!(eval("round(2.5) + round(3.5)"), Value::Int(6));
        assert_eq!(eval("round(2.675, 2)"), Value::Float(2.67));
        assert_eq!(eval("floor(-0.5)"), Value::Int(-1));
        assert_eq!(eval("python.len([1])"), Value::Int(1));
        assert_eq!(eval("sorted([3, 1, 2])").to_string(), "[1, 2, 3]");
        assert_eq!(fails("sqrt(-1)").kind, ErrorKind::Value);
        assert_eq!(fails("acos(2)").kind, ErrorKind::Value);
        assert_eq!(fails("exp(1000)").kind, ErrorKind::Value);
        assert_eq!(fails("nosuch(1)").kind, ErrorKind::UndefinedName);
        assert_eq!(fails("math.nosuch").kind, ErrorKind::UndefinedName);
        assert_eq!(fails("sin(1, 2)").kind, ErrorKind::Value);
    }

    #[test]
    fn python_text_of_values() {
        for (x, text) in [
            (0.5, "0.5"),
            (1.0, "1.0"),
            (100.0, "100.0"),
            (1e-4, "0.0001"),
            (1e-5, "1e-05"),
            (1.5e-7, "1.5e-07"),
            (123456789012345.6, "123456789012345.6"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e+16"),
            (1.2345e100, "1.2345e+100"),
            (0.1 + 0.2, "0.30000000000000004"),
            (-2.5, "-2.5"),
            (0.0, "0.0"),
        ] {
            assert_eq!(float_repr(x), text);
            assert_eq!(float_repr(x).parse::<f64>().ok(), Some(x));
        }
        assert_eq!(eval("True").to_string(), "True");
        assert_eq!(eval("{'a': None}").to_string(), "{'a': None}");
    }

    #[test]
    fn syntax_errors_are_located() {
        let e = fails("1 + * 2");
        assert_eq!((e.kind, e.range.clone()), (ErrorKind::Syntax, 4..5));
        let e = fails("foo + 1");
        assert_eq!((e.kind, e.range.clone()), (ErrorKind::UndefinedName, 0..3));
        assert_eq!(fails("(1").kind, ErrorKind::Syntax);
        assert_eq!(fails("'abc").kind, ErrorKind::Syntax);
        assert_eq!(fails("").kind, ErrorKind::Syntax);
        assert_eq!(fails("1 2").kind, ErrorKind::Syntax);
        assert_eq!(fails("012").kind, ErrorKind::Syntax);
        assert_eq!(fails("[x for x in y]").kind, ErrorKind::Unsupported);
        assert_eq!(fails("lambda: 1").kind, ErrorKind::Unsupported);
        assert_eq!(fails("1 | 2").kind, ErrorKind::Unsupported);
        assert_eq!(fails("f(x=1)").kind, ErrorKind::Unsupported);
        assert_eq!(fails("99999999999999999999").kind, ErrorKind::TooLarge);
    }

    #[test]
    fn nesting_and_length_are_bounded() {
        let deep = format!("{}1{}", "(".repeat(200), ")".repeat(200));
        assert_eq!(fails(&deep).kind, ErrorKind::TooLarge);
        let negations = format!("{}1", "-".repeat(200));
        assert_eq!(fails(&negations).kind, ErrorKind::TooLarge);
        let nots = format!("{}1", "not ".repeat(200));
        assert_eq!(fails(&nots).kind, ErrorKind::TooLarge);
        let long = "1+".repeat(40_000) + "1";
        assert_eq!(fails(&long).kind, ErrorKind::TooLarge);
        // A long flat sum is fine below the length bound (no recursion per operand).
        assert_eq!(eval(&("1+".repeat(1000) + "1")), Value::Int(1001));
    }

    #[test]
    fn python_literals_for_property_values() {
        assert_eq!(parse_python_int(" 12 "), Some(12));
        assert_eq!(parse_python_int("-0012"), Some(-12));
        assert_eq!(parse_python_int("1.0"), None);
        assert_eq!(parse_python_float("1e-3"), Some(1e-3));
        assert_eq!(parse_python_float("-.5"), Some(-0.5));
        assert_eq!(parse_python_float("inf"), Some(f64::INFINITY));
        assert_eq!(parse_python_float("1 2"), None);
        assert_eq!(parse_python_float("e"), None);
    }
}
