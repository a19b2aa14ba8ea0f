//! Inverse kinematics: classify each chain, plan a closed form, or say why there is none; and
//! run the plans numerically.
//!
//! **Recognition** (this module, [`geometry`], [`classes`]). [`Analysis::of`] looks at a
//! chain's axes in its zero pose ([`geometry`]): which intersect, which are parallel, within a
//! tolerance ([`crate::tolerance`]). The class table (planar and SCARA chains, 3- to 6-DOF
//! arms, the 6-DOF patterns here) names the relations each [`Class`] needs; a recognised class
//! yields a [`Plan`] of subproblem steps ([`classes`]) over the *idealized* geometry (axes moved
//! onto the exact relations the class assumes); the largest move is reported as the deviation,
//! and every candidate is afterwards refined on the exact model, so a calibrated robot still
//! gets answers exact to 1e-12. Chains with seven joints are tried with each joint given by
//! the caller (a *free* joint, as IKFast does). Everything else is solved numerically, and the
//! analysis says why.
//!
//! **Interpretation** ([`run`], [`solver`]). [`Plan::run`] executes a plan with the same
//! subproblems generated code calls; [`Solver`] checks and refines its candidates and applies
//! the joint limits: it is the oracle that generated IK is tested against.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
//! let chain = model.main_chain().unwrap();
//! let analysis = kinc::ik::Analysis::of(&chain);
//! assert_eq!(analysis.class_id(), "planar-RR");
//! let target = kinc::eval::fk(&chain, &[0.3, 1.2]);
//! let solutions = kinc::ik::Solver::new(&chain, &analysis).solve(&target, None);
//! assert_eq!(solutions.len(), 2); // elbow up and elbow down
//! ```

pub mod classes;
pub mod exec;
pub mod geometry;
pub mod plan;
pub mod run;
mod search;
pub mod solver;

pub use classes::{Class, Placement};
pub use plan::Plan;
pub use solver::{Interpreted, NUMERIC_SEEDS, SEARCH_CANDIDATES, Solution, Solver};

use crate::chain::{Chain, MotionKind};
use crate::tolerance;
use classes::{Builder, Geometry};
use geometry::ZeroPose;
use kinc_runtime::__private::search::OffsetWrist;
use kinc_runtime::ik::Task;
use nalgebra::Vector3;
use search::offset_wrist;

/// The outcome of analysing a chain for inverse kinematics.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The closed-form class, or `None` when the chain is solved numerically.
    pub class: Option<Class>,
    /// The pose components the IK constrains.
    pub task: Task,
    /// The axis relations that decided the class, as sentences.
    pub relations: Vec<String>,
    /// The largest move of an axis from the robot's geometry to the ideal one the class
    /// assumes (m or rad).
    pub deviation: f64,
    /// The chain variable the caller gives (7-DOF arms), if any.
    pub free: Option<usize>,
    /// The closed-form plan.
    pub plan: Option<Plan>,
    /// The search solver's constant table (search classes).
    pub search: Option<OffsetWrist>,
    /// Why there is no closed form (numeric chains).
    pub reason: Option<String>,
}

/// Why a joint of a 7-DOF chain cannot be the one the caller gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeJointError {
    /// The chain does not have seven joint variables (or has none kinc can place).
    NotSevenJoints,
    /// The six joints left keep a self-motion and reach only part of the poses: giving this
    /// joint does not resolve the redundancy (the elbow of an arm whose shoulder and wrist
    /// are both spherical fixes the shoulder–wrist distance, and the arm still turns about
    /// that line).
    Redundant,
    /// The six joints left have no closed form or search class kinc knows.
    NoClass,
}

impl std::fmt::Display for FreeJointError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FreeJointError::NotSevenJoints => "only a 7-DOF chain has a free joint",
            FreeJointError::Redundant => {
                "the six joints left are still redundant (their Jacobian is singular at every configuration): give another joint"
            }
            FreeJointError::NoClass => {
                "the six joints left have no closed form and no search class"
            }
        })
    }
}

impl std::error::Error for FreeJointError {}

/// Configurations at which [`remainder_is_redundant`] looks for full rank.
const RANK_PROBES: u64 = 4;

/// Whether the six joints a 7-DOF `chain` keeps with joint variable `free` given are
/// redundant everywhere: their 6×6 Jacobian is singular (smallest over largest singular value
/// below 1e-9) at every one of a few seeded random configurations, which for a mechanism
/// means at all of them.
fn remainder_is_redundant(chain: &Chain, free: usize) -> bool {
    (0..RANK_PROBES).all(|seed| {
        let mut random = crate::sample::SplitMix64::new(0x5eed + seed);
        let q = crate::sample::random_configuration(chain, &mut random);
        let j = crate::eval::jacobian(chain, &q).remove_column(free);
        let sigma = j.singular_values();
        let (lo, hi) = (sigma.min(), sigma.max());
        lo.is_nan() || lo <= 1e-9 * hi
    })
}

impl Analysis {
    /// Analyses `chain`.
    pub fn of(chain: &Chain) -> Analysis {
        Analysis::classify(chain).measured(chain)
    }

    /// The analysis with its task's positions measured against `chain`'s size.
    fn measured(mut self, chain: &Chain) -> Analysis {
        self.task.length = length_scale(chain);
        self
    }

    /// The analysis with the task's length left at 1.
    fn classify(chain: &Chain) -> Analysis {
        let zero = match ZeroPose::of(chain) {
            Ok(zero) => zero,
            Err(reason) => return Analysis::numeric(chain, None, reason),
        };
        if zero.is_empty() {
            return Analysis::numeric(
                chain,
                None,
                "the chain has no joints: its tip has one pose, the only one solved (by the empty configuration)".into(),
            );
        }
        if let Some(analysis) = planar(chain, &zero) {
            return analysis;
        }
        match zero.len() {
            3 => three(chain, &zero).unwrap_or_else(|| {
                Analysis::unsolved(
                    chain,
                    &zero,
                    "no two consecutive axes of this 3-DOF spatial chain are parallel or intersect: kinc knows no closed form for its position".into(),
                )
            }),
            6 => six(chain, &zero, None).or_else(|| offset_wrist(chain, &zero, None)).unwrap_or_else(|| {
                Analysis::unsolved(
                    chain,
                    &zero,
                    "no three consecutive intersecting revolute axes at either end, and no three consecutive parallel axes next to two intersecting ones: kinc knows no closed form for this 6-DOF geometry".into(),
                )
            }),
            7 => {
                // A closed form with some joint given, else a search.
                let order = [2, 6, 0, 4, 1, 3, 5];
                let remainders = order.iter().filter(|&&free| !remainder_is_redundant(chain, free));
                let closed = remainders.clone().find_map(|&free| six(chain, &zero, Some(free)));
                closed
                    .or_else(|| remainders.clone().find_map(|&free| offset_wrist(chain, &zero, Some(free))))
                    .unwrap_or_else(|| {
                        Analysis::numeric(
                            chain,
                            None,
                            "no joint, when given by the caller, leaves a 6-DOF remainder with a closed form or a search class".into(),
                        )
                    })
            }
            n @ (4 | 5) => pan_pitch(chain, &zero).unwrap_or_else(|| {
                Analysis::unsolved(
                    chain,
                    &zero,
                    format!(
                        "joints 2, 3 and 4 of this {n}-DOF spatial chain are not parallel (or joint 1, or joint 5, is parallel to them): kinc knows closed forms for {n}-DOF arms with a base joint, three parallel pitch joints{}",
                        if n == 5 { " and a roll joint" } else { "" }
                    ),
                )
            }),
            n => Analysis::numeric(
                chain,
                None,
                format!(
                    "a {n}-DOF spatial chain: kinc has closed forms for 3- to 6-DOF arms, 7-DOF arms with one joint given, and planar and SCARA chains"
                ),
            ),
        }
    }

    /// The analysis of a 7-DOF chain with chain variable `free` given by the caller, when that
    /// leaves a closed form or a search class for a general pose.
    pub fn with_free(chain: &Chain, free: usize) -> Result<Analysis, FreeJointError> {
        let zero = ZeroPose::of(chain).map_err(|_| FreeJointError::NotSevenJoints)?;
        if zero.len() != 7 || free >= 7 {
            return Err(FreeJointError::NotSevenJoints);
        }
        if remainder_is_redundant(chain, free) {
            return Err(FreeJointError::Redundant);
        }
        six(chain, &zero, Some(free))
            .or_else(|| offset_wrist(chain, &zero, Some(free)))
            .map(|analysis| analysis.measured(chain))
            .ok_or(FreeJointError::NoClass)
    }

    /// A numeric analysis for a chain no class fits, with the relations between its
    /// consecutive axes to explain why.
    fn unsolved(chain: &Chain, zero: &ZeroPose, reason: String) -> Analysis {
        let mut analysis = Analysis::numeric(chain, None, reason);
        analysis.relations = pair_relations(chain, zero);
        analysis
    }

    fn numeric(chain: &Chain, free: Option<usize>, reason: String) -> Analysis {
        Analysis {
            class: None,
            task: numeric_task(chain),
            relations: Vec::new(),
            deviation: 0.0,
            free,
            plan: None,
            search: None,
            reason: Some(reason),
        }
    }

    /// Whether the class solves an idealized geometry that differs from the chain's by more
    /// than rounding ([`tolerance::IDEALIZED`]): a calibrated file, whose closed-form candidates
    /// refinement polishes on the exact model.
    ///
    /// ```
    /// let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5e.yaml")).unwrap();
    /// let model = kinc::front::load_str("ur5e.yaml", &text).model.unwrap();
    /// let analysis = kinc::ik::Analysis::of(&model.main_chain().unwrap());
    /// assert!(!analysis.idealized());
    /// ```
    pub fn idealized(&self) -> bool {
        self.deviation > tolerance::IDEALIZED
    }

    /// The class identifier, or `numeric`.
    pub fn class_id(&self) -> String {
        match (&self.class, self.free) {
            (Some(class), Some(_)) => format!("free-joint/{}", class.id()),
            (Some(class), None) => class.id(),
            (None, _) => "numeric".into(),
        }
    }

    /// `closed-form`, `search` or `numeric`.
    pub fn method(&self) -> &'static str {
        if self.plan.is_some() {
            "closed-form"
        } else if self.search.is_some() {
            "search"
        } else {
            "numeric"
        }
    }

    /// The largest number of solutions the closed form can return (before joint limits).
    pub fn max_solutions(&self) -> usize {
        self.plan.as_ref().map_or(0, Plan::max_solutions)
    }
}

/// The length that IK measures position errors against ([`Task::length`]): the chain's
/// size ([`ZeroPose::reach`]) up to 1 m, so that small arms are solved as exactly, relative
/// to their size, as large ones.
fn length_scale(chain: &Chain) -> f64 {
    ZeroPose::of(chain).map_or(1.0, |zero| zero.reach().min(1.0))
}

/// The task a numeric solver uses: the full pose from six joints up, planar components for
/// planar chains, the position otherwise.
fn numeric_task(chain: &Chain) -> Task {
    if let Ok(zero) = ZeroPose::of(chain)
        && let Some(normal) = planar_normal(&zero)
    {
        return classes::planar_task(&normal, chain.dof() >= 3);
    }
    // A chain without joints has one pose, orientation and all; from 6 joints the pose is
    // constrained whole.
    if chain.dof() == 0 || chain.dof() >= 6 {
        Task::POSE
    } else {
        Task::POSITION
    }
}

/// The common normal of a planar chain (revolute axes parallel, prismatic axes in the plane).
fn planar_normal(zero: &ZeroPose) -> Option<Vector3<f64>> {
    let revolute: Vec<_> = zero
        .lines
        .iter()
        .filter(|l| l.kind == MotionKind::Rotate)
        .collect();
    let normal = match (revolute.first(), zero.lines.as_slice()) {
        (Some(r), _) => r.direction,
        (None, [a, b, ..]) => {
            let n = a.direction.cross(&b.direction);
            if n.norm() < tolerance::PARALLEL {
                return None;
            }
            n.normalize()
        }
        (None, _) => return None,
    };
    let axes = zero.lines.iter().map(|l| (l.kind, l.direction));
    geometry::moves_in_plane(axes, &normal).then_some(normal)
}

fn joint_label(chain: &Chain, variable: usize) -> String {
    format!("{} ({})", variable + 1, chain.variables[variable].name)
}

/// How closely a relation holds, for its description: "exactly" or "within 1.2e-4 rad".
fn within(deviation: f64, unit: &str) -> String {
    if deviation == 0.0 {
        "exactly".to_string()
    } else {
        format!("within {deviation:.1e} {unit}")
    }
}

fn labels(chain: &Chain, variables: &[usize]) -> String {
    variables
        .iter()
        .map(|&v| joint_label(chain, v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The relations between consecutive axes, for explaining why a chain has no closed form.
fn pair_relations(chain: &Chain, zero: &ZeroPose) -> Vec<String> {
    let tolerance = tolerance::INTERSECTING * zero.reach();
    let mut out = Vec::new();
    for a in 0..zero.len() {
        for b in a + 1..zero.len().min(a + 3) {
            let pair = labels(chain, &[a, b]);
            if zero.parallel(a, b) <= tolerance::PARALLEL {
                out.push(format!("joints {pair} are parallel"));
            } else if zero.lines[a].kind == MotionKind::Rotate
                && zero.lines[b].kind == MotionKind::Rotate
                && zero.gap(a, b) <= tolerance
            {
                out.push(format!("joints {pair} intersect"));
            } else if b == a + 1 {
                out.push(format!("joints {pair} are {:.4} m apart", zero.gap(a, b)));
            }
        }
    }
    out
}

/// Planar chains (1–3 joints) and SCARA arms.
fn planar(chain: &Chain, zero: &ZeroPose) -> Option<Analysis> {
    let n = zero.len();
    let letters: String = zero
        .lines
        .iter()
        .map(|l| {
            if l.kind == MotionKind::Rotate {
                'R'
            } else {
                'P'
            }
        })
        .collect();
    if n == 4 && letters == "RRPR" {
        return scara(chain, zero);
    }
    let normal = planar_normal(zero)?;
    let mut ideal = zero.clone();
    let deviation = idealize_planar(&mut ideal, &normal, false);
    let all: Vec<usize> = (0..n).collect();
    let relations = vec![format!(
        "joints {} move in the plane normal to {:?} (revolute axes along it, prismatic axes across it), {}",
        labels(chain, &all),
        normal.as_slice(),
        within(deviation, "rad")
    )];
    if n > 3 || (n == 3 && ideal.lines[2].kind != MotionKind::Rotate) {
        let mut analysis = Analysis::numeric(
            chain,
            None,
            format!(
                "a planar chain with {n} joints ({letters}) is redundant for its planar task (or ends in a slide): numeric, with self-motion"
            ),
        );
        analysis.relations = relations;
        return Some(analysis);
    }
    let g = Geometry::new(&ideal, None);
    let mut b = Builder::new(g.free_register + 1);
    // With the tip on the last revolute axis (or three joints), the point on that axis is
    // placed by the joints before it and the last joint sets the orientation: a planar pose.
    let last = n - 1;
    let tip_on_last_axis = ideal.lines[last].kind == MotionKind::Rotate && {
        let l = &ideal.lines[last];
        let d = ideal.tip.translation - l.point;
        (d - l.direction * l.direction.dot(&d)).norm() <= tolerance::INTERSECTING * ideal.reach()
    };
    let task = if n == 3 || tip_on_last_axis {
        let x = g.o(last);
        if last > 0 {
            let w = b.keep(classes::project(g.apply_p(x.clone()), x.clone(), &normal));
            classes::planar_position(&g, &mut b, last, x, w, &normal);
        }
        let phi = classes::planar_angle(&g, &mut b, &normal);
        classes::angle_remainder(&g, &mut b, phi, last, &normal);
        if last == 0 {
            classes::rotation_task(&normal)
        } else {
            classes::planar_task(&normal, true)
        }
    } else {
        let x = g.tip_point();
        let target = b.keep(classes::project(
            plan::VecExpr::TargetPosition,
            x.clone(),
            &normal,
        ));
        classes::planar_position(&g, &mut b, n, x, target, &normal);
        classes::planar_task(&normal, false)
    };
    let plan = classes::plan(b, &g, &ideal, None, false);
    Some(Analysis {
        class: Some(Class::Planar(letters)),
        task,
        relations,
        deviation,
        free: None,
        plan: Some(plan),
        search: None,
        reason: None,
    })
}

/// Makes revolute axes exactly parallel to `normal` and prismatic axes exactly in the plane
/// (or, with `prismatic_along`, exactly along the normal); returns the largest angle moved.
fn idealize_planar(zero: &mut ZeroPose, normal: &Vector3<f64>, prismatic_along: bool) -> f64 {
    let mut deviation: f64 = 0.0;
    for line in &mut zero.lines {
        let old = line.direction;
        let new = match (line.kind, prismatic_along) {
            (MotionKind::Rotate, _) | (MotionKind::Translate, true) => {
                if old.dot(normal) < 0.0 {
                    -normal
                } else {
                    *normal
                }
            }
            (MotionKind::Translate, false) => (old - normal * normal.dot(&old)).normalize(),
        };
        deviation = deviation.max(old.cross(&new).norm().atan2(old.dot(&new)));
        line.direction = new;
    }
    deviation
}

fn scara(chain: &Chain, zero: &ZeroPose) -> Option<Analysis> {
    let normal = zero.lines[0].direction;
    let aligned = zero
        .lines
        .iter()
        .all(|l| l.direction.cross(&normal).norm() <= tolerance::PARALLEL);
    if !aligned {
        return None;
    }
    let mut ideal = zero.clone();
    let deviation = idealize_planar(&mut ideal, &normal, true);
    let g = Geometry::new(&ideal, None);
    let mut b = Builder::new(g.free_register + 1);
    // The point on the last axis: its height gives the slide, its plane position the arm.
    let x = g.o(3);
    let u = b.keep(g.apply_p(x.clone()));
    let along = ideal.lines[2].direction.dot(&normal);
    b.push(plan::Step::Assign {
        theta: 2,
        value: plan::ScalarExpr::times(
            1.0 / along,
            plan::ScalarExpr::dot(
                plan::VecExpr::c(normal),
                plan::VecExpr::minus(u.clone(), x.clone()),
            ),
        ),
        angle: false,
    });
    let lowered = b.keep(plan::VecExpr::minus(
        u,
        plan::VecExpr::Scaled(Box::new(plan::ScalarExpr::Theta(2)), Box::new(g.h(2))),
    ));
    let target = b.keep(classes::project(lowered, x.clone(), &normal));
    classes::planar_position(&g, &mut b, 2, x, target, &normal);
    let phi = classes::planar_angle(&g, &mut b, &normal);
    classes::angle_remainder(&g, &mut b, phi, 3, &normal);
    let plan = classes::plan(b, &g, &ideal, None, false);
    let all: Vec<usize> = (0..4).collect();
    Some(Analysis {
        class: Some(Class::Scara),
        task: classes::scara_task(&normal),
        relations: vec![format!(
            "joints {} move about or along parallel axes {:?}, {}",
            labels(chain, &all),
            normal.as_slice(),
            within(deviation, "rad")
        )],
        deviation,
        free: None,
        plan: Some(plan),
        search: None,
        reason: None,
    })
}

/// Three-joint spatial arms placing their tip: the position classes of the spherical-wrist
/// arms, with the tip point in place of the wrist centre.
fn three(chain: &Chain, zero: &ZeroPose) -> Option<Analysis> {
    let tolerance = tolerance::INTERSECTING * zero.reach();
    let revolute = |j: usize| zero.lines[j].kind == MotionKind::Rotate;
    let kinds_rrr = (0..3).all(revolute);
    let options: [(Placement, bool); 5] = [
        (
            Placement::ParallelElbow,
            kinds_rrr
                && zero.all_parallel(&[1, 2], tolerance::PARALLEL).is_some()
                && zero.parallel(0, 1) > tolerance::NOT_PARALLEL,
        ),
        (
            Placement::IntersectingShoulder,
            kinds_rrr && zero.intersect(&[0, 1], tolerance).is_some(),
        ),
        (
            Placement::ParallelShoulder,
            kinds_rrr
                && zero.all_parallel(&[0, 1], tolerance::PARALLEL).is_some()
                && zero.parallel(0, 2) > tolerance::NOT_PARALLEL,
        ),
        (
            Placement::IntersectingElbow,
            kinds_rrr && zero.intersect(&[1, 2], tolerance).is_some(),
        ),
        (
            Placement::PrismaticReach,
            revolute(0)
                && revolute(1)
                && !revolute(2)
                && zero.intersect(&[0, 1], tolerance).is_some(),
        ),
    ];
    let (placement, _) = options.into_iter().find(|(_, fits)| *fits)?;
    let mut ideal = zero.clone();
    let (set, parallel): (&[usize], bool) = match placement {
        Placement::ParallelElbow => (&[1, 2], true),
        Placement::ParallelShoulder => (&[0, 1], true),
        Placement::IntersectingElbow => (&[1, 2], false),
        Placement::IntersectingShoulder | Placement::PrismaticReach => (&[0, 1], false),
    };
    let (deviation, relation) = if parallel {
        let worst = ideal.all_parallel(set, f64::INFINITY).unwrap_or(0.0);
        ideal.make_parallel(set);
        (
            worst,
            format!(
                "joints {} are parallel, {}",
                labels(chain, set),
                within(worst, "rad")
            ),
        )
    } else {
        let (point, worst) = ideal.common_point(set);
        ideal.make_intersect(set, point);
        let at = format!("[{:.4}, {:.4}, {:.4}]", point.x, point.y, point.z);
        (
            worst,
            format!(
                "joints {} meet at {at}, {}",
                labels(chain, set),
                within(worst, "m")
            ),
        )
    };
    let g = Geometry::new(&ideal, None);
    let mut b = Builder::new(g.free_register + 1);
    classes::wrist_position(
        &g,
        &mut b,
        placement,
        g.tip_point(),
        plan::VecExpr::TargetPosition,
    );
    let plan = classes::plan(b, &g, &ideal, None, false);
    Some(Analysis {
        class: Some(Class::Position(placement)),
        task: Task::POSITION,
        relations: vec![relation],
        deviation,
        free: None,
        plan: Some(plan),
        search: None,
        reason: None,
    })
}

/// Four- and five-joint arms: a base joint, three parallel pitch joints and (five joints) a
/// roll joint, like the youBot and the OpenManipulator-X. They reach only a four- or
/// five-dimensional set of poses, so the task is the whole pose and a pose off that set has no
/// solution.
fn pan_pitch(chain: &Chain, zero: &ZeroPose) -> Option<Analysis> {
    let n = zero.len();
    let roll = n == 5;
    let fits = zero.lines.iter().all(|l| l.kind == MotionKind::Rotate)
        && zero.all_parallel(&[1, 2, 3], tolerance::PARALLEL).is_some()
        && zero.parallel(0, 1) > tolerance::NOT_PARALLEL
        && (!roll || zero.parallel(1, 4) > tolerance::NOT_PARALLEL);
    if !fits {
        return None;
    }
    let mut ideal = zero.clone();
    let deviation = ideal.all_parallel(&[1, 2, 3], f64::INFINITY).unwrap_or(0.0);
    ideal.make_parallel(&[1, 2, 3]);
    let g = Geometry::new(&ideal, None);
    let mut b = Builder::new(g.free_register + 1);
    // A point that the joints after the pitch joints do not move: on the roll axis, or the tip.
    let x = if roll { g.o(4) } else { g.tip_point() };
    classes::three_parallel(&g, &mut b, x, n - 4);
    let plan = classes::plan(b, &g, &ideal, None, false);
    let mut relations = vec![
        format!(
            "joints {} are parallel, {}",
            labels(chain, &[1, 2, 3]),
            within(deviation, "rad")
        ),
        format!(
            "joint {} is not parallel to them{}",
            joint_label(chain, 0),
            if roll {
                format!(", nor is joint {}", joint_label(chain, 4))
            } else {
                String::new()
            }
        ),
    ];
    relations.push(format!(
        "a {n}-DOF arm reaches only a {n}-dimensional set of poses: the task is the whole pose, and a pose off that set has no solution"
    ));
    Some(Analysis {
        class: Some(Class::PanPitch { roll }),
        task: Task::POSE,
        relations,
        deviation,
        free: None,
        plan: Some(plan),
        search: None,
        reason: None,
    })
}

/// A 6-DOF geometry of the class table: the relations it needs among the solved joints (0–5).
struct SixJointPattern {
    intersect: &'static [&'static [usize]],
    parallel: &'static [&'static [usize]],
    not_parallel: &'static [(usize, usize)],
    prismatic: &'static [usize],
    shape: Shape,
}

#[derive(Clone, Copy)]
enum Shape {
    Wrist(Placement),
    ThreeParallel,
}

const SIX_JOINT_PATTERNS: &[SixJointPattern] = &[
    SixJointPattern {
        intersect: &[&[3, 4, 5]],
        parallel: &[&[1, 2]],
        not_parallel: &[(0, 1)],
        prismatic: &[],
        shape: Shape::Wrist(Placement::ParallelElbow),
    },
    SixJointPattern {
        intersect: &[&[3, 4, 5], &[0, 1]],
        parallel: &[],
        not_parallel: &[],
        prismatic: &[],
        shape: Shape::Wrist(Placement::IntersectingShoulder),
    },
    SixJointPattern {
        intersect: &[&[3, 4, 5]],
        parallel: &[&[0, 1]],
        not_parallel: &[(0, 2)],
        prismatic: &[],
        shape: Shape::Wrist(Placement::ParallelShoulder),
    },
    SixJointPattern {
        intersect: &[&[3, 4, 5], &[1, 2]],
        parallel: &[],
        not_parallel: &[],
        prismatic: &[],
        shape: Shape::Wrist(Placement::IntersectingElbow),
    },
    SixJointPattern {
        intersect: &[&[3, 4, 5], &[0, 1]],
        parallel: &[],
        not_parallel: &[],
        prismatic: &[2],
        shape: Shape::Wrist(Placement::PrismaticReach),
    },
    SixJointPattern {
        intersect: &[&[4, 5]],
        parallel: &[&[1, 2, 3]],
        not_parallel: &[(0, 1), (1, 4)],
        prismatic: &[],
        shape: Shape::ThreeParallel,
    },
];

/// The six solved lines of `zero` with joint `free` at displacement `theta` (removed, and the
/// lines after it moved by it).
pub(super) fn solved_view(zero: &ZeroPose, free: Option<usize>, theta: f64) -> ZeroPose {
    let Some(f) = free else { return zero.clone() };
    let motion = geometry::line_motion(&zero.lines[f], theta);
    let lines = zero
        .lines
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != f)
        .map(|(i, l)| {
            let mut l = *l;
            if i > f {
                l.direction = motion.rotation * l.direction;
                l.point = motion.apply(&l.point);
            }
            l
        })
        .collect();
    ZeroPose {
        lines,
        tip: motion.then(&zero.tip),
    }
}

impl SixJointPattern {
    /// Whether `view` satisfies the pattern's relations.
    fn fits(&self, view: &ZeroPose, distance_tolerance: f64) -> bool {
        let kinds_ok = (0..6).all(|j| {
            let prismatic = self.prismatic.contains(&j);
            (view.lines[j].kind == MotionKind::Translate) == prismatic
        });
        kinds_ok
            && self
                .intersect
                .iter()
                .all(|set| view.intersect(set, distance_tolerance).is_some())
            && self
                .parallel
                .iter()
                .all(|set| view.all_parallel(set, tolerance::PARALLEL).is_some())
            && self
                .not_parallel
                .iter()
                .all(|&(a, b)| view.parallel(a, b) > tolerance::NOT_PARALLEL)
    }
}

/// Tries every 6-DOF pattern on `zero` (forward, then reversed) with joint `free` given.
fn six(chain: &Chain, zero: &ZeroPose, free: Option<usize>) -> Option<Analysis> {
    let n = zero.len();
    let tolerance = tolerance::INTERSECTING * zero.reach();
    for reversed in [false, true] {
        let oriented = if reversed {
            zero.reversed()
        } else {
            zero.clone()
        };
        let free_line = free.map(|f| if reversed { n - 1 - f } else { f });
        let views = [
            solved_view(&oriented, free_line, 0.0),
            solved_view(&oriented, free_line, 1.1),
        ];
        // Line index of solved joint j in `oriented`.
        let line_of = |j: usize| match free_line {
            Some(f) if j >= f => j + 1,
            _ => j,
        };
        let variable_of = |j: usize| {
            let line = line_of(j);
            if reversed { n - 1 - line } else { line }
        };
        for pattern in SIX_JOINT_PATTERNS {
            // With a free joint, every set must lie on one side of it.
            let one_side = |set: &[usize]| {
                free_line.is_none_or(|f| {
                    set.iter().all(|&j| line_of(j) < f) || set.iter().all(|&j| line_of(j) > f)
                })
            };
            if !pattern
                .intersect
                .iter()
                .chain(pattern.parallel)
                .all(|s| one_side(s))
            {
                continue;
            }
            if !views.iter().all(|v| pattern.fits(v, tolerance)) {
                continue;
            }
            // Idealize in the oriented zero pose (the free joint at 0).
            let mut ideal = oriented.clone();
            let mut deviation: f64 = 0.0;
            let mut relations = Vec::new();
            for set in pattern.parallel {
                let lines: Vec<usize> = set.iter().map(|&j| line_of(j)).collect();
                let worst = ideal.all_parallel(&lines, f64::INFINITY).unwrap_or(0.0);
                ideal.make_parallel(&lines);
                deviation = deviation.max(worst);
                let vars: Vec<usize> = set.iter().map(|&j| variable_of(j)).collect();
                relations.push(format!(
                    "joints {} are parallel, {}",
                    labels(chain, &vars),
                    within(worst, "rad")
                ));
            }
            for set in pattern.intersect {
                let lines: Vec<usize> = set.iter().map(|&j| line_of(j)).collect();
                let (point, worst) = ideal.common_point(&lines);
                ideal.make_intersect(&lines, point);
                deviation = deviation.max(worst);
                let vars: Vec<usize> = set.iter().map(|&j| variable_of(j)).collect();
                // Report the point in the chain's base frame (a reversed chain's is the tip).
                let point = if reversed {
                    zero.tip.apply(&point)
                } else {
                    point
                };
                relations.push(format!(
                    "joints {} meet at [{:.4}, {:.4}, {:.4}], {}",
                    labels(chain, &vars),
                    point.x,
                    point.y,
                    point.z,
                    within(worst, "m")
                ));
            }
            let g = Geometry::new(&ideal, free_line);
            let mut b = Builder::new(g.free_register + 1);
            let class = match pattern.shape {
                Shape::Wrist(placement) => {
                    let wrist_point = ideal.lines[line_of(3)].point;
                    let w_zero = g.point_on(3, wrist_point);
                    let w = b.keep(g.apply_p(w_zero.clone()));
                    classes::wrist_position(&g, &mut b, placement, w_zero, w);
                    classes::wrist_orientation(&g, &mut b);
                    if reversed {
                        Class::SphericalShoulder(placement)
                    } else {
                        Class::SphericalWrist(placement)
                    }
                }
                Shape::ThreeParallel => {
                    let x = g.point_on(4, ideal.lines[line_of(4)].point);
                    classes::three_parallel(&g, &mut b, x, 2);
                    if reversed {
                        Class::ThreeParallelReversed
                    } else {
                        Class::ThreeParallel
                    }
                }
            };
            if let Some(f) = free {
                relations.push(format!(
                    "joint {} is given by the caller",
                    joint_label(chain, f)
                ));
            }
            let plan = classes::plan(b, &g, &ideal, free_line, reversed);
            return Some(Analysis {
                class: Some(class),
                task: Task::POSE,
                relations,
                deviation,
                free,
                plan: Some(plan),
                search: None,
                reason: None,
            });
        }
    }
    None
}
