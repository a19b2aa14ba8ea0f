//! The constants kinc generates for every chain (`LOWER`, `UPPER`, `VELOCITY`, `EFFORT`, the IK
//! relations, reason, free joint and task), checked against what they describe: the limits
//! against the robot file, read here with a plain YAML or XML reader and the file's units (not
//! through kinc's front-ends), and every stated relation between joint axes against the axes of
//! the generated Jacobian at random configurations.

use kinc_tests::GeneratedConstants;
use kinc_tests::robots::CONSTANTS;
use rand::RngExt;
use serde_json::Value;
use std::collections::HashMap;
use std::f64::consts::PI;

type Vector = nalgebra::Vector3<f64>;

/// A joint as its robot file states it, in metres and radians.
#[derive(Debug)]
struct FileJoint {
    kind: String,
    lower: Option<f64>,
    upper: Option<f64>,
    velocity: Option<f64>,
    effort: Option<f64>,
}

#[test]
fn generated_limits_equal_the_robot_files() {
    let mut files: HashMap<&str, HashMap<String, FileJoint>> = HashMap::new();
    let mut failures = Vec::new();
    for chain in CONSTANTS {
        let joints = files
            .entry(chain.robot_file)
            .or_insert_with(|| file_joints(chain.robot_file));
        for (i, name) in chain.joint_names.iter().enumerate() {
            let Some(joint) = joints.get(*name) else {
                failures.push(format!(
                    "{}: joint {name} is not in the file",
                    chain.robot_file
                ));
                continue;
            };
            let bounded = joint.kind != "continuous";
            let lower = joint.lower.filter(|_| bounded).unwrap_or(f64::NEG_INFINITY);
            let upper = joint.upper.filter(|_| bounded).unwrap_or(f64::INFINITY);
            let stated = [
                ("LOWER", Some(chain.lower[i]), Some(lower)),
                ("UPPER", Some(chain.upper[i]), Some(upper)),
                ("VELOCITY", chain.velocity[i], joint.velocity),
                ("EFFORT", chain.effort[i], joint.effort),
            ];
            for (constant, generated, file) in stated {
                if !same(generated, file) {
                    failures.push(format!(
                        "{} {} {name}: {constant} is {generated:?}, the file says {file:?}",
                        chain.robot_file, chain.type_name
                    ));
                }
            }
            if chain.revolute[i] != (joint.kind != "prismatic") {
                failures.push(format!("{}: {name} is {}", chain.robot_file, joint.kind));
            }
        }
    }
    assert!(CONSTANTS.len() >= 50, "{} chains", CONSTANTS.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn stated_axis_relations_hold_in_the_generated_jacobian() {
    let mut rng = kinc_tests::rng(31);
    let mut failures = Vec::new();
    let mut clauses = 0;
    for chain in CONSTANTS {
        let n = chain.joint_names.len();
        let configurations: Vec<Vec<f64>> = std::iter::once(vec![0.0; n])
            .chain((0..4).map(|_| {
                (0..n)
                    .map(|i| {
                        let (lo, hi) = (chain.lower[i].max(-PI), chain.upper[i].min(PI));
                        rng.random_range(lo..=hi)
                    })
                    .collect()
            }))
            .collect();
        let axes: Vec<Vec<Axis>> = configurations.iter().map(|q| axes(chain, q)).collect();
        for text in [chain.ik_relations, chain.ik_reason] {
            for clause in text.split("; ").filter(|c| !c.is_empty()) {
                clauses += 1;
                if let Err(why) = check_clause(chain, clause, &axes) {
                    failures.push(format!(
                        "{} {}: \"{clause}\": {why}",
                        chain.robot_file, chain.type_name
                    ));
                }
            }
        }
        let class = chain.ik_class.trim_start_matches("free-joint/");
        let family = class.split('/').next().unwrap_or_default();
        let method_of_class = match family {
            "numeric" | "search" => family,
            _ => "closed-form",
        };
        if chain.ik_method != method_of_class {
            failures.push(format!(
                "{}: class {} solved {}",
                chain.robot_file, chain.ik_class, chain.ik_method
            ));
        }
        if chain.ik_method == "numeric" && chain.ik_reason.is_empty() {
            failures.push(format!("{}: numeric without a reason", chain.robot_file));
        }
        if chain.ik_method != "numeric" && !chain.ik_reason.is_empty() {
            failures.push(format!(
                "{}: a reason but solved {}",
                chain.robot_file, chain.ik_method
            ));
        }
        if let Err(why) = check_task(chain, &configurations[1..]) {
            failures.push(format!(
                "{} {}: task: {why}",
                chain.robot_file, chain.type_name
            ));
        }
    }
    assert!(clauses >= 110, "{clauses} clauses checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A joint axis in the chain's base frame: its unit direction and a point on it (for a slide,
/// no point).
#[derive(Clone, Copy, Debug)]
struct Axis {
    direction: Vector,
    point: Option<Vector>,
}

/// The joint axes at `q`, from the generated Jacobian's columns `[v; ω]` and the tip position
/// `p`: a revolute column has `v = ω × (p − o)`, so `o = p + ω × v` is on the axis.
fn axes(chain: &GeneratedConstants, q: &[f64]) -> Vec<Axis> {
    let tip = (chain.fk)(q);
    let p = Vector::new(tip[0][3], tip[1][3], tip[2][3]);
    (chain.jacobian)(q)
        .iter()
        .zip(chain.revolute)
        .map(|(column, &revolute)| {
            let v = Vector::new(column[0], column[1], column[2]);
            let w = Vector::new(column[3], column[4], column[5]);
            if revolute {
                Axis {
                    direction: w.normalize(),
                    point: Some(p + w.cross(&v)),
                }
            } else {
                Axis {
                    direction: v.normalize(),
                    point: None,
                }
            }
        })
        .collect()
}

/// Checks one clause of `IK_RELATIONS` or `IK_REASON` at every configuration of `axes` (the
/// first is the zero configuration, where stated points are).
fn check_clause(
    chain: &GeneratedConstants,
    clause: &str,
    axes: &[Vec<Axis>],
) -> Result<(), String> {
    let joints = named_joints(chain, clause)?;
    // "exactly", or "within 2.2e-16 m": the deviation at zero, printed to two digits (up to 5%
    // below the value), plus rounding.
    let slack = clause
        .split("within ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse::<f64>().ok())
        .unwrap_or(0.0)
        * 1.05
        + 1e-9;
    if clause.contains("is given by the caller") {
        let [joint] = joints[..] else {
            return Err("one joint expected".into());
        };
        return match chain.free_joint == Some(joint) {
            true => Ok(()),
            false => Err(format!("FREE_JOINT is {:?}", chain.free_joint)),
        };
    }
    if clause.contains("are parallel") {
        for at in axes {
            for pair in joints.windows(2) {
                let angle = at[pair[0]].direction.cross(&at[pair[1]].direction).norm();
                if angle > slack {
                    return Err(format!("axes {pair:?} are {angle:e} rad apart"));
                }
            }
        }
        return Ok(());
    }
    if clause.contains("is not parallel to them") {
        // "joint 1 (x) is not parallel to them[, nor is joint 5 (y)]", after a parallel group.
        let group = parallel_group(chain)?;
        for &joint in &joints {
            let angle = axes[0][joint]
                .direction
                .cross(&axes[0][group].direction)
                .norm();
            if angle < 1e-6 {
                return Err(format!(
                    "joint {} is parallel to joint {}",
                    joint + 1,
                    group + 1
                ));
            }
        }
        return Ok(());
    }
    if let Some(point) = clause.split(" meet at ").nth(1) {
        let point = bracketed(point)?;
        let lines: Vec<Axis> = joints.iter().map(|&j| axes[0][j]).collect();
        let (_, gap) = common_point(&lines)?;
        if gap > slack {
            return Err(format!("the axes are {gap:e} m apart at zero"));
        }
        // The stated point (at zero, printed to 0.1 mm) is on every axis.
        for line in &lines {
            let distance = distance_to_line(point, *line)?;
            if distance > 1e-4 + slack {
                return Err(format!("an axis passes {distance:e} m from the point"));
            }
        }
        // Elsewhere too the axes meet: exactly, or, where the geometry only nearly has them
        // meet (a calibrated arm), as nearly as at zero (the gaps between non-neighbouring
        // axes change with the joints between them, up to their sum: twice the bound).
        for at in &axes[1..] {
            let lines: Vec<Axis> = joints.iter().map(|&j| at[j]).collect();
            let (_, moved) = common_point(&lines)?;
            if moved > 2.0 * slack {
                return Err(format!("the axes are {moved:e} m apart (at zero {gap:e})"));
            }
        }
        return Ok(());
    }
    if let Some(normal) = clause.split(" move in the plane normal to ").nth(1) {
        let normal = bracketed(normal)?;
        for at in axes {
            for &joint in &joints {
                let d = at[joint].direction;
                let off = match chain.revolute[joint] {
                    true => d.cross(&normal).norm(),
                    false => d.dot(&normal).abs(),
                };
                if off > slack {
                    return Err(format!("joint {} leaves the plane by {off:e}", joint + 1));
                }
            }
        }
        return Ok(());
    }
    if let Some(direction) = clause.split(" move about or along parallel axes ").nth(1) {
        let direction = bracketed(direction)?;
        for at in axes {
            for &joint in &joints {
                let off = at[joint].direction.cross(&direction).norm();
                if off > slack {
                    return Err(format!("joint {} is {off:e} rad off", joint + 1));
                }
            }
        }
        return Ok(());
    }
    if let Some(rest) = clause.strip_prefix("no closed form: ") {
        return match rest.contains("one-dimensional search") && chain.ik_method == "search" {
            true => Ok(()),
            false => Err(format!("IK_METHOD is {}", chain.ik_method)),
        };
    }
    if let Some(rest) = clause.strip_prefix("a planar chain with ") {
        let kinds: String = chain
            .revolute
            .iter()
            .map(|&r| if r { 'R' } else { 'P' })
            .collect();
        let stated = format!("{} joints ({kinds})", chain.revolute.len());
        return match rest.starts_with(&stated) && chain.ik_method == "numeric" {
            true => Ok(()),
            false => Err(format!("the chain is {stated}, solved {}", chain.ik_method)),
        };
    }
    if let Some(rest) = clause.strip_prefix("a ") {
        // "a 4-DOF arm reaches only a 4-dimensional set of poses: the task is the whole pose…"
        let dof = chain.revolute.len();
        let stated = format!("{dof}-DOF arm reaches only a {dof}-dimensional set of poses");
        return match rest.starts_with(&stated) && chain.task.count == 6 {
            true => Ok(()),
            false => Err(format!("{dof} joints, a task of {}", chain.task.count)),
        };
    }
    Err("a clause this test does not know: teach it".into())
}

/// The zero-based joints a clause names as `k (name)`, each checked against `JOINT_NAMES`.
fn named_joints(chain: &GeneratedConstants, clause: &str) -> Result<Vec<usize>, String> {
    let mut joints = Vec::new();
    let mut rest = clause;
    while let Some(at) = rest.find(" (") {
        let number = rest[..at]
            .rsplit(' ')
            .next()
            .and_then(|t| t.parse::<usize>().ok());
        let after = &rest[at + 2..];
        rest = after;
        let Some(number) = number else {
            continue;
        };
        let Some(name) = chain.joint_names.get(number.wrapping_sub(1)) else {
            return Err(format!("no joint {number}"));
        };
        match after.strip_prefix(name).and_then(|t| t.strip_prefix(')')) {
            Some(tail) => rest = tail,
            None => return Err(format!("joint {number} is not named {name}")),
        }
        joints.push(number - 1);
    }
    Ok(joints)
}

/// The first joint of the clause "joints … are parallel" of the chain's relations.
fn parallel_group(chain: &GeneratedConstants) -> Result<usize, String> {
    let clause = chain
        .ik_relations
        .split("; ")
        .find(|c| c.contains("are parallel"))
        .ok_or("no parallel group")?;
    named_joints(chain, clause)?
        .first()
        .copied()
        .ok_or_else(|| "an empty group".into())
}

/// The task rows must be rows the chain moves in (the task Jacobian has full rank at random
/// configurations), and a planar chain's task the plane's: slides across the normal, turns about
/// it.
fn check_task(chain: &GeneratedConstants, configurations: &[Vec<f64>]) -> Result<(), String> {
    let task = &chain.task;
    let n = chain.revolute.len();
    for q in configurations {
        let columns = (chain.jacobian)(q);
        let rows = nalgebra::DMatrix::from_fn(task.count, n, |r, c| {
            (0..6).map(|k| task.rows[r][k] * columns[c][k]).sum::<f64>()
        });
        let rank = rows.rank(1e-9);
        if rank != task.count.min(n) {
            return Err(format!(
                "rank {rank} of {} task rows, {n} joints",
                task.count
            ));
        }
    }
    if let Some(normal) = chain
        .ik_relations
        .split(" move in the plane normal to ")
        .nth(1)
    {
        let normal = bracketed(normal)?;
        for row in &task.rows[..task.count] {
            let linear = Vector::new(row[0], row[1], row[2]);
            let angular = Vector::new(row[3], row[4], row[5]);
            if linear.dot(&normal).abs() > 1e-12 || angular.cross(&normal).norm() > 1e-12 {
                return Err(format!(
                    "row {row:?} is not in the plane normal to {normal:?}"
                ));
            }
        }
    }
    Ok(())
}

/// The point nearest to every line in the least-squares sense, and its largest distance to one.
fn common_point(lines: &[Axis]) -> Result<(Vector, f64), String> {
    let mut a = nalgebra::Matrix3::zeros();
    let mut b = Vector::zeros();
    for line in lines {
        let origin = line.point.ok_or("a slide has no point")?;
        let d = line.direction;
        let projector = nalgebra::Matrix3::identity() - d * d.transpose();
        a += projector;
        b += projector * origin;
    }
    let point = a.try_inverse().ok_or("parallel axes do not meet")? * b;
    let mut worst = 0.0_f64;
    for line in lines {
        worst = worst.max(distance_to_line(point, *line)?);
    }
    Ok((point, worst))
}

fn distance_to_line(point: Vector, axis: Axis) -> Result<f64, String> {
    let origin = axis.point.ok_or("a slide has no point")?;
    Ok((point - origin).cross(&axis.direction).norm())
}

/// The three numbers after the first `[`.
fn bracketed(text: &str) -> Result<Vector, String> {
    let inside = text
        .split('[')
        .nth(1)
        .and_then(|t| t.split(']').next())
        .ok_or("no [x, y, z]")?;
    let numbers: Vec<f64> = inside
        .split(',')
        .map(|t| t.trim().parse::<f64>().map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    match numbers[..] {
        [x, y, z] => Ok(Vector::new(x, y, z)),
        _ => Err("not three numbers".into()),
    }
}

/// The joints of a robot file by name, in metres and radians.
fn file_joints(robot_file: &str) -> HashMap<String, FileJoint> {
    let path = kinc_tests::workspace_root().join(robot_file);
    let text = std::fs::read_to_string(&path).expect("the robot file");
    if robot_file.ends_with(".urdf") {
        return urdf_joints(&text);
    }
    let file: Value = serde_saphyr::from_str(&text).expect("YAML");
    let angle = match file["units"]["angle"].as_str() {
        Some("deg") => PI / 180.0,
        Some("rad") | None => 1.0,
        Some(other) => panic!("{robot_file}: angle unit {other}"),
    };
    let length = match file["units"]["length"].as_str() {
        Some("mm") => 1e-3,
        Some("m") | None => 1.0,
        Some(other) => panic!("{robot_file}: length unit {other}"),
    };
    let (list, name_key) = match file["joints"].as_array() {
        Some(joints) => (joints.clone(), "name"),
        None => (
            file["dh"]["rows"].as_array().cloned().unwrap_or_default(),
            "joint",
        ),
    };
    let mut joints = HashMap::new();
    for joint in &list {
        let Some(name) = joint[name_key].as_str() else {
            continue;
        };
        let kind = joint["type"].as_str().unwrap_or("revolute");
        if kind == "planar" {
            // A planar base: slides along x and y and a turn about z, with no limits.
            for (axis, kind) in [
                ("x", "prismatic"),
                ("y", "prismatic"),
                ("theta", "continuous"),
            ] {
                let unbounded = FileJoint {
                    kind: kind.to_string(),
                    lower: None,
                    upper: None,
                    velocity: None,
                    effort: None,
                };
                joints.insert(format!("{name}_{axis}"), unbounded);
            }
            continue;
        }
        let unit = if kind == "prismatic" { length } else { angle };
        let limits = &joint["limits"];
        let scaled = |key: &str, scale: f64| number(&limits[key]).map(|x| x * scale);
        let stated = FileJoint {
            lower: scaled("lower", unit),
            upper: scaled("upper", unit),
            velocity: scaled("velocity", unit),
            effort: scaled("effort", 1.0),
            kind: kind.to_string(),
        };
        joints.insert(name.to_string(), stated);
    }
    joints
}

fn urdf_joints(text: &str) -> HashMap<String, FileJoint> {
    let document = roxmltree::Document::parse(text).expect("XML");
    document
        .root_element()
        .children()
        .filter(|node| node.has_tag_name("joint"))
        .filter_map(|joint| {
            let limit = joint.children().find(|node| node.has_tag_name("limit"));
            let attribute = |key: &str| {
                limit
                    .and_then(|l| l.attribute(key))
                    .and_then(|v| v.parse::<f64>().ok())
            };
            Some((
                joint.attribute("name")?.to_string(),
                FileJoint {
                    kind: joint.attribute("type")?.to_string(),
                    lower: attribute("lower"),
                    upper: attribute("upper"),
                    velocity: attribute("velocity"),
                    effort: attribute("effort"),
                },
            ))
        })
        .collect()
}

/// A YAML number, or one of the file format's expressions (`-pi*0.9`, `pi/2`, `2*pi`): signed
/// factors joined by `*` and `/`.
fn number(value: &Value) -> Option<f64> {
    if let Some(x) = value.as_f64() {
        return Some(x);
    }
    let text = value.as_str()?.replace(' ', "");
    let (sign, text) = match text.strip_prefix('-') {
        Some(rest) => (-1.0, rest.to_string()),
        None => (1.0, text),
    };
    let mut result = sign;
    let mut divide = false;
    for token in text.split_inclusive(['*', '/']) {
        let (factor, next) = match token.strip_suffix(['*', '/']) {
            Some(factor) => (factor, token.ends_with('/')),
            None => (token, false),
        };
        let x = match factor {
            "pi" => PI,
            _ => factor
                .parse::<f64>()
                .unwrap_or_else(|_| panic!("expression {text}")),
        };
        result = if divide { result / x } else { result * x };
        divide = next;
    }
    Some(result)
}

fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => a == b || (a - b).abs() <= 1e-12 * a.abs().max(1.0),
        _ => false,
    }
}
