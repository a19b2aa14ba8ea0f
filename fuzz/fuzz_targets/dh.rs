//! DH tables built from the fuzzer's input, written out as kinc YAML and loaded.
//!
//! Beyond "no panic", this target checks the DH front-end against the table's own matrix
//! product: when the file is valid and its numbers are moderate, the chain from the base link
//! to the last DH frame (or the tool) must give the pose [`DhTable::forward`] gives.
#![no_main]

use arbitrary::Arbitrary;
use kinc::front::dh::{Convention, DhRow, DhTable};
use kinc::ir::JointKind;
use std::f64::consts::PI;
use std::fmt::Write;

#[derive(Debug, Arbitrary)]
enum Value {
    /// A small integer, the common case.
    Small(i8),
    /// Sixteenths, for fractions.
    Fraction(i16),
    /// Any float, NaN and infinities included.
    Any(f64),
    /// An expression kinc's YAML accepts.
    Expr(u8),
}

/// The expressions [`Value::Expr`] picks from, with their values.
const EXPRESSIONS: [(&str, f64); 6] = [
    ("pi", PI),
    ("pi/2", PI / 2.0),
    ("-pi/4", -PI / 4.0),
    ("2*pi", 2.0 * PI),
    ("1/3", 1.0 / 3.0),
    ("-(0.5 + 0.25)", -0.75),
];

impl Value {
    /// The YAML text and the value it stands for.
    fn text(&self) -> (String, f64) {
        match *self {
            Value::Small(v) => (v.to_string(), f64::from(v)),
            Value::Fraction(v) => {
                let x = f64::from(v) / 16.0;
                (format!("{x:?}"), x)
            }
            Value::Any(x) if x.is_nan() => (".nan".into(), x),
            Value::Any(x) if x.is_infinite() => (if x > 0.0 { ".inf" } else { "-.inf" }.into(), x),
            Value::Any(x) => (format!("{x:e}"), x),
            Value::Expr(i) => {
                let (text, value) = EXPRESSIONS[usize::from(i) % EXPRESSIONS.len()];
                (text.into(), value)
            }
        }
    }
}

#[derive(Debug, Arbitrary)]
struct Row {
    kind: u8,
    name: Option<u8>,
    theta: Value,
    d: Value,
    a: Value,
    alpha: Value,
    limits: Option<(Value, Value)>,
}

#[derive(Debug, Arbitrary)]
struct Input {
    modified: bool,
    millimetres: bool,
    degrees: bool,
    base: Option<[Value; 6]>,
    rows: Vec<Row>,
    tool: Option<[Value; 6]>,
    q: Vec<i8>,
}

const KINDS: [(&str, JointKind); 4] = [
    ("revolute", JointKind::Revolute),
    ("continuous", JointKind::Continuous),
    ("prismatic", JointKind::Prismatic),
    ("fixed", JointKind::Fixed),
];

/// Writes `input` as a YAML file, and the table it should give (in metres and radians), with
/// whether all its numbers are moderate enough to compare poses.
fn write(input: &Input) -> (String, DhTable, bool) {
    let length = if input.millimetres { 1e-3 } else { 1.0 };
    let angle = if input.degrees { PI / 180.0 } else { 1.0 };
    let mut moderate = true;
    let mut value = |v: &Value, scale: f64| {
        let (text, x) = v.text();
        moderate &= x.is_finite() && x.abs() <= 1e3;
        (text, x * scale)
    };
    let mut yaml = String::from("name: fuzz\n");
    let _ = writeln!(
        yaml,
        "units: {{length: {}, angle: {}}}",
        if input.millimetres { "mm" } else { "m" },
        if input.degrees { "deg" } else { "rad" }
    );
    let convention = if input.modified {
        Convention::Modified
    } else {
        Convention::Standard
    };
    let mut table = DhTable::new(convention);
    let _ = writeln!(
        yaml,
        "dh:\n  convention: {}",
        if input.modified {
            "modified"
        } else {
            "standard"
        }
    );
    let mut origin = |values: &[Value; 6]| {
        let parts: Vec<(String, f64)> = values
            .iter()
            .enumerate()
            .map(|(i, v)| value(v, if i < 3 { length } else { angle }))
            .collect();
        let text = format!(
            "{{xyz: [{}, {}, {}], rpy: [{}, {}, {}]}}",
            parts[0].0, parts[1].0, parts[2].0, parts[3].0, parts[4].0, parts[5].0
        );
        let frame = kinc::geom::Frame::xyz_rpy(
            [parts[0].1, parts[1].1, parts[2].1],
            [parts[3].1, parts[4].1, parts[5].1],
        );
        (text, frame)
    };
    if let Some(base) = &input.base {
        let (text, frame) = origin(base);
        let _ = writeln!(yaml, "  base: {text}");
        table.base = frame;
    }
    let tool = input.tool.as_ref().map(&mut origin);
    let _ = writeln!(yaml, "  rows:");
    for (i, row) in input.rows.iter().take(16).enumerate() {
        let (kind_name, kind) = KINDS[usize::from(row.kind) % KINDS.len()];
        let joint = row
            .name
            .map_or_else(|| format!("joint{}", i + 1), |n| format!("j{}", n % 8));
        let position = if kind == JointKind::Prismatic {
            length
        } else {
            angle
        };
        let theta = value(&row.theta, angle);
        let d = value(&row.d, length);
        let a = value(&row.a, length);
        let alpha = value(&row.alpha, angle);
        let _ = write!(
            yaml,
            "    - {{joint: {joint}, type: {kind_name}, theta: {}, d: {}, a: {}, alpha: {}",
            theta.0, d.0, a.0, alpha.0
        );
        let mut dh_row = DhRow::new(
            joint,
            format!("link{}", i + 1),
            kind,
            theta.1,
            d.1,
            a.1,
            alpha.1,
        );
        if let Some((lower, upper)) = &row.limits {
            let (lower, upper) = (value(lower, position), value(upper, position));
            let _ = write!(yaml, ", limits: {{lower: {}, upper: {}}}", lower.0, upper.0);
            dh_row.limits.lower = Some(lower.1);
            dh_row.limits.upper = Some(upper.1);
        }
        yaml.push_str("}\n");
        table.rows.push(dh_row);
    }
    if let Some((text, frame)) = tool {
        let _ = writeln!(yaml, "  tool: {{name: tool, origin: {text}}}");
        table.tool = Some(("tool".into(), frame));
    }
    (yaml, table, moderate)
}

libfuzzer_sys::fuzz_target!(|input: Input| {
    let (yaml, table, moderate) = write(&input);
    let loaded = kinc::front::load_str("fuzz.yaml", &yaml);
    kinc_fuzz::exercise(&loaded);
    let (Some(model), true) = (&loaded.model, moderate) else {
        return;
    };
    let tip = match &table.tool {
        Some((name, _)) => name.as_str(),
        None => table.last_link(),
    };
    let chain = model
        .chain(&table.base_link, tip)
        .unwrap_or_else(|e| panic!("a valid DH file has no chain to `{tip}`: {e}\n{yaml}"));
    // One value per row for the table; the chain takes the moving rows' values only.
    let q_rows: Vec<f64> = (0..table.rows.len())
        .map(|i| f64::from(input.q.get(i).copied().unwrap_or(0)) / 16.0)
        .collect();
    let q_chain: Vec<f64> = table
        .rows
        .iter()
        .zip(&q_rows)
        .filter(|(row, _)| row.kind.is_moving())
        .map(|(_, &q)| q)
        .collect();
    assert_eq!(chain.dof(), q_chain.len(), "{yaml}");
    let expected = table.forward(&q_rows).to_matrix();
    let actual = kinc::eval::fk(&chain, &q_chain).to_matrix();
    let scale: f64 = 1.0
        + table
            .rows
            .iter()
            .map(|r| r.d.abs() + r.a.abs())
            .sum::<f64>()
        + q_rows.iter().map(|q| q.abs()).sum::<f64>()
        + 1e3;
    for r in 0..4 {
        for c in 0..4 {
            let diff = (expected[r][c] - actual[r][c]).abs();
            assert!(
                diff <= 1e-9 * scale,
                "pose differs at ({r}, {c}) by {diff}: {expected:?} vs {actual:?}\n{yaml}"
            );
        }
    }
});
