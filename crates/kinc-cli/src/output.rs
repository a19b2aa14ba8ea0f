//! What the commands print: `--format text|json`, typed reports printed in either form, and
//! numbers as each form shows them.
//!
//! Every report is a `#[derive(Serialize)]` struct whose `Display` is the text form. Their
//! fields are declared in alphabetical order, the order of the keys the JSON has always had.

use crate::Failure;
use serde::{Serialize, Serializer};
use std::fmt;

/// Output format of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OutputFormat {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
}

/// `--format`, shared by every command that reports.
#[derive(Debug, clap::Args)]
pub struct FormatArg {
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
}

/// Prints a report as text or as pretty-printed JSON.
pub fn print<R: Serialize + fmt::Display>(report: &R, format: OutputFormat) -> Result<(), Failure> {
    match format {
        OutputFormat::Json => crate::emit_json(report),
        OutputFormat::Text => crate::emit(format_args!("{report}"), false),
    }
}

/// A name from a robot file (a robot, link, joint, frame or camera, or a `base:tip` chain), as
/// reports hold it: in JSON exactly as written, in text on one line with every control and
/// bidi character escaped ([`kinc::escape::line`]), so that a name cannot start a line of its
/// own or restyle the terminal. Width and alignment (`{:<24}`) apply to the escaped text.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(transparent)]
pub struct Name(pub String);

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(&kinc::escape::line(&self.0))
    }
}

impl From<&str> for Name {
    fn from(name: &str) -> Name {
        Name(name.to_string())
    }
}

impl From<&String> for Name {
    fn from(name: &String) -> Name {
        Name(name.clone())
    }
}

impl From<String> for Name {
    fn from(name: String) -> Name {
        Name(name)
    }
}

/// Names for a report.
pub fn names<'a>(names: impl IntoIterator<Item = &'a String>) -> Vec<Name> {
    names.into_iter().map(Name::from).collect()
}

/// The names of a chain's joint variables, in the order of `q`.
pub fn variable_names(chain: &kinc::chain::Chain) -> Vec<Name> {
    names(chain.variables.iter().map(|v| &v.name))
}

/// Names as text, joined by `separator`.
pub fn joined(names: &[Name], separator: &str) -> String {
    let shown: Vec<String> = names.iter().map(Name::to_string).collect();
    shown.join(separator)
}

/// A number for JSON: `null` when it is not finite, `0` for `-0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if self.0.is_finite() {
            serializer.serialize_f64(self.0 + 0.0)
        } else {
            serializer.serialize_none()
        }
    }
}

/// Numbers for JSON.
pub fn nums(xs: impl IntoIterator<Item = f64>) -> Vec<Num> {
    xs.into_iter().map(Num).collect()
}

/// A number for text: six decimals at most, `∞` when infinite.
pub fn text(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "∞".into() } else { "-∞".into() };
    }
    if x.is_nan() {
        return "undefined".into();
    }
    let s = format!("{:.6}", x + 0.0);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// `[a, b, c]` for text.
pub fn text_list(xs: impl IntoIterator<Item = f64>) -> String {
    let parts: Vec<String> = xs.into_iter().map(text).collect();
    format!("[{}]", parts.join(", "))
}

/// Numbers for JSON as a text list.
pub fn text_nums(xs: &[Num]) -> String {
    text_list(xs.iter().map(|x| x.0))
}

/// A JSON number as text the way the analysis commands have always shown it: what is `null`
/// in the JSON (not finite) reads `∞`.
pub fn shown(x: Num) -> String {
    text(if x.0.is_finite() { x.0 } else { f64::INFINITY })
}

/// JSON numbers as a text list (see [`shown`]).
pub fn shown_list(xs: &[Num]) -> String {
    let parts: Vec<String> = xs.iter().copied().map(shown).collect();
    format!("[{}]", parts.join(", "))
}

/// One principal axis of an ellipsoid, as the reports show it.
#[derive(Debug, Clone, Serialize)]
pub struct AxisReport {
    /// Unit direction in task space.
    pub direction: Vec<Num>,
    /// Half-length.
    pub length: Num,
}

impl AxisReport {
    /// The report of each axis.
    pub fn all(axes: &[kinc_analysis::conditioning::Axis]) -> Vec<AxisReport> {
        axes.iter()
            .map(|a| AxisReport {
                direction: nums(a.direction.iter().copied()),
                length: Num(a.length),
            })
            .collect()
    }
}

/// `"s"` unless there is one.
pub fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}
