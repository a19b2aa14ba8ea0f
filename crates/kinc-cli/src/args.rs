//! Command-line values shared by the analysis commands: `--chain BASE:TIP`, `--q v1,v2,...`
//! (numbers or expressions such as `pi/4`), and number formatting.

use crate::Failure;
use kinc::chain::Chain;
use kinc::model::Model;
use serde_json::Value;

/// The chain named by `--chain BASE:TIP`, or the robot's main chain.
pub fn chain(model: &Model, spec: Option<&str>) -> Result<Chain, Failure> {
    let result = match spec {
        Some(spec) => {
            let Some((base, tip)) = spec.split_once(':') else {
                return Err(Failure::Usage(format!(
                    "--chain expects BASE:TIP, got `{spec}`"
                )));
            };
            model.chain(base.trim(), tip.trim())
        }
        None => model.main_chain(),
    };
    result.map_err(|e| Failure::Usage(e.to_string()))
}

/// The values of `--q`, checked against the chain's variables.
pub fn configuration(chain: &Chain, text: &str) -> Result<Vec<f64>, Failure> {
    let values = values(text).map_err(|e| Failure::Usage(format!("--q {text}: {e}")))?;
    if values.len() != chain.dof() {
        let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
        return Err(Failure::Usage(format!(
            "--q has {} value{} but chain {} has {} variable{} ({})",
            values.len(),
            if values.len() == 1 { "" } else { "s" },
            chain.label(),
            chain.dof(),
            if chain.dof() == 1 { "" } else { "s" },
            names.join(", ")
        )));
    }
    Ok(values)
}

/// The configuration used when none is given: every variable at 0, or at the nearest limit
/// when 0 is outside its range.
pub fn zero_configuration(chain: &Chain) -> Vec<f64> {
    chain
        .variables
        .iter()
        .map(|v| {
            let lo = v.lower.unwrap_or(f64::NEG_INFINITY);
            let hi = v.upper.unwrap_or(f64::INFINITY).max(lo);
            0f64.clamp(lo, hi)
        })
        .collect()
}

/// Comma-separated numbers or expressions.
pub fn values(text: &str) -> Result<Vec<f64>, String> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    text.split(',')
        .map(|part| expression(part.trim()))
        .collect()
}

/// Evaluates `+ - * /`, parentheses, numbers, `pi` and `deg` (π/180): `pi/4`, `-0.5*pi`,
/// `30*deg`.
pub fn expression(text: &str) -> Result<f64, String> {
    let tokens = tokenize(text)?;
    let mut parser = Parser { tokens, at: 0 };
    let value = parser.sum()?;
    if parser.at != parser.tokens.len() {
        return Err(format!(
            "unexpected `{}` in `{text}`",
            parser.tokens[parser.at]
        ));
    }
    if !value.is_finite() {
        return Err(format!("`{text}` is not a finite number"));
    }
    Ok(value)
}

fn tokenize(text: &str) -> Result<Vec<String>, String> {
    let mut tokens = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if "+-*/()".contains(c) {
            tokens.push(c.to_string());
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < chars.len()
                && (chars[i].is_ascii_digit()
                    || chars[i] == '.'
                    || chars[i] == 'e'
                    || chars[i] == 'E'
                    || ((chars[i] == '-' || chars[i] == '+') && matches!(chars[i - 1], 'e' | 'E')))
            {
                i += 1;
            }
            tokens.push(chars[start..i].iter().collect());
        } else if c.is_ascii_alphabetic() {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_alphanumeric() {
                i += 1;
            }
            tokens.push(chars[start..i].iter().collect());
        } else {
            return Err(format!("unexpected `{c}`"));
        }
    }
    if tokens.is_empty() {
        return Err("empty value".into());
    }
    Ok(tokens)
}

struct Parser {
    tokens: Vec<String>,
    at: usize,
}

impl Parser {
    fn peek(&self) -> Option<&str> {
        self.tokens.get(self.at).map(String::as_str)
    }

    fn sum(&mut self) -> Result<f64, String> {
        let mut value = self.product()?;
        while let Some(op @ ("+" | "-")) = self.peek() {
            let plus = op == "+";
            self.at += 1;
            let rhs = self.product()?;
            value = if plus { value + rhs } else { value - rhs };
        }
        Ok(value)
    }

    fn product(&mut self) -> Result<f64, String> {
        let mut value = self.unary()?;
        loop {
            match self.peek() {
                Some("*") => {
                    self.at += 1;
                    value *= self.unary()?;
                }
                Some("/") => {
                    self.at += 1;
                    value /= self.unary()?;
                }
                // Juxtaposition: `3pi/4`.
                Some(t) if t.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) => {
                    value *= self.unary()?;
                }
                _ => return Ok(value),
            }
        }
    }

    fn unary(&mut self) -> Result<f64, String> {
        match self.peek() {
            Some("-") => {
                self.at += 1;
                Ok(-self.unary()?)
            }
            Some("+") => {
                self.at += 1;
                self.unary()
            }
            _ => self.atom(),
        }
    }

    fn atom(&mut self) -> Result<f64, String> {
        let Some(token) = self.tokens.get(self.at).cloned() else {
            return Err("the value ends too early".into());
        };
        self.at += 1;
        match token.as_str() {
            "(" => {
                let value = self.sum()?;
                if self.peek() != Some(")") {
                    return Err("missing `)`".into());
                }
                self.at += 1;
                Ok(value)
            }
            "pi" | "PI" => Ok(std::f64::consts::PI),
            "deg" => Ok(std::f64::consts::PI / 180.0),
            t => t
                .parse::<f64>()
                .map_err(|_| format!("`{t}` is not a number (write e.g. 0.5, pi/4 or 30*deg)")),
        }
    }
}

/// A number for JSON: `null` when it is not finite.
pub fn json(x: f64) -> Value {
    if x.is_finite() {
        Value::from(x + 0.0)
    } else {
        Value::Null
    }
}

/// Numbers for JSON.
pub fn json_list(xs: impl IntoIterator<Item = f64>) -> Value {
    Value::Array(xs.into_iter().map(json).collect())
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

/// Writes a file, or fails with a usage error naming it.
pub fn write(path: &std::path::Path, contents: &str) -> Result<(), Failure> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| Failure::Usage(format!("cannot create {}: {e}", dir.display())))?;
    }
    std::fs::write(path, contents)
        .map_err(|e| Failure::Usage(format!("cannot write {}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn expressions() {
        assert_eq!(expression("pi/4"), Ok(PI / 4.0));
        assert_eq!(expression("-0.5*pi"), Ok(-0.5 * PI));
        assert_eq!(expression("3pi/4"), Ok(3.0 * PI / 4.0));
        assert_eq!(expression("1e-3"), Ok(1e-3));
        assert_eq!(expression("(1+2)*3"), Ok(9.0));
        assert_eq!(expression("90deg"), Ok(PI / 2.0));
        assert!(expression("pi/0").is_err());
        assert!(expression("x").is_err());
        assert!(expression("1 2").is_err());
        assert_eq!(values("0, pi/2").map(|v| v.len()), Ok(2));
        assert!(values("0,,1").is_err());
    }
}
