//! The plan interpreter: a [`Plan`] executed numerically, step by step, with the same
//! subproblem functions that generated code calls, so generated IK can be tested against it.

use super::plan::{Plan, ScalarExpr, Step, VecExpr};
use crate::geom::Frame;
use kinc_runtime::__private::subproblem::{self, Root, Roots};
use nalgebra::Vector3;

/// One candidate solution from [`Plan::run`].
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// The chain variables.
    pub q: Vec<f64>,
    /// Their sines (revolute joints).
    pub sin: Vec<f64>,
    /// Their cosines (revolute joints).
    pub cos: Vec<f64>,
    /// Whether a subproblem was degenerate, tangent or least-squares.
    pub singular: bool,
}

impl Plan {
    /// Executes the plan for a target pose of the chain's tip (and the free joint's value
    /// `free`, ignored when the plan has none), returning every candidate.
    pub fn run(&self, target: &Frame, free: f64) -> Vec<Candidate> {
        let target = if self.invert_target {
            target.inverse()
        } else {
            *target
        };
        let mut env = Env {
            target,
            thetas: vec![Root::ZERO; self.thetas],
            registers: vec![Vector3::zeros(); self.registers],
        };
        if let Some(f) = self.free {
            env.thetas[f.theta] = Root::angle(f.sign * free);
        }
        let mut out = Vec::new();
        self.execute(0, &mut env, false, &mut out);
        out
    }

    fn execute(&self, index: usize, env: &mut Env, singular: bool, out: &mut Vec<Candidate>) {
        let Some(step) = self.steps.get(index) else {
            let roots = || self.outputs.iter().map(|o| (o.sign, env.thetas[o.theta]));
            out.push(Candidate {
                q: roots().map(|(sign, r)| sign * r.value).collect(),
                sin: roots().map(|(sign, r)| sign * r.sin).collect(),
                cos: roots().map(|(_, r)| r.cos).collect(),
                singular,
            });
            return;
        };
        let mut branch = |env: &mut Env, roots: Roots, theta: usize| {
            let before = out.len();
            for root in roots.iter() {
                env.thetas[theta] = root;
                self.execute(index + 1, env, singular || roots.singular, out);
                // Every angle solves the step, or its angle is uncertain: one representative that
                // reaches the tip.
                if roots.first_reaching_only() && out.len() > before {
                    break;
                }
            }
        };
        match step {
            Step::Let { reg, value } => {
                env.registers[*reg] = env.vector(value);
                self.execute(index + 1, env, singular, out);
            }
            Step::Sp1 { theta, p1, p2, k } => {
                let roots = subproblem::sp1(&env.vector(p1), &env.vector(p2), &env.vector(k));
                branch(env, roots, *theta);
            }
            Step::Sp3 {
                theta,
                p1,
                p2,
                k,
                d,
            } => {
                let roots = subproblem::sp3(
                    &env.vector(p1),
                    &env.vector(p2),
                    &env.vector(k),
                    env.scalar(d),
                );
                branch(env, roots, *theta);
            }
            Step::Sp4 { theta, h, p, k, d } => {
                let roots = subproblem::sp4(
                    &env.vector(h),
                    &env.vector(p),
                    &env.vector(k),
                    env.scalar(d),
                );
                branch(env, roots, *theta);
            }
            Step::LineSphere { theta, a, h, d } => {
                let roots = subproblem::line_sphere(&env.vector(a), &env.vector(h), env.scalar(d));
                branch(env, roots, *theta);
            }
            Step::Sp2 {
                theta,
                p1,
                p2,
                k1,
                k2,
            } => {
                let pairs = subproblem::sp2(
                    &env.vector(p1),
                    &env.vector(p2),
                    &env.vector(k1),
                    &env.vector(k2),
                );
                for [a, b] in pairs.as_slice() {
                    env.thetas[theta[0]] = *a;
                    env.thetas[theta[1]] = *b;
                    self.execute(index + 1, env, singular || pairs.singular, out);
                }
            }
            Step::Assign {
                theta,
                value,
                angle,
            } => {
                let v = env.scalar(value);
                env.thetas[*theta] = if *angle {
                    Root::angle(subproblem::wrap(v))
                } else {
                    Root::length(v)
                };
                self.execute(index + 1, env, singular, out);
            }
        }
    }
}

struct Env {
    target: Frame,
    thetas: Vec<Root>,
    registers: Vec<Vector3<f64>>,
}

impl Env {
    fn vector(&self, v: &VecExpr) -> Vector3<f64> {
        match v {
            VecExpr::Const(x) => *x,
            VecExpr::TargetPosition => self.target.translation,
            VecExpr::TargetRotate(v) => self.target.rotation * self.vector(v),
            VecExpr::TargetUnrotate(v) => self.target.rotation.transpose() * self.vector(v),
            VecExpr::MatMul(m, v) => m * self.vector(v),
            VecExpr::Joint {
                axis,
                theta,
                inverse,
                v,
            } => {
                let t = self.thetas[*theta];
                let s = if *inverse { -t.sin } else { t.sin };
                subproblem::rotate_sc(&self.vector(axis), s, t.cos, &self.vector(v))
            }
            VecExpr::Add(a, b) => self.vector(a) + self.vector(b),
            VecExpr::Sub(a, b) => self.vector(a) - self.vector(b),
            VecExpr::Scaled(s, v) => self.vector(v) * self.scalar(s),
            VecExpr::Reg(r) => self.registers[*r],
        }
    }

    fn scalar(&self, s: &ScalarExpr) -> f64 {
        match s {
            ScalarExpr::Const(x) => *x,
            ScalarExpr::Dot(a, b) => self.vector(a).dot(&self.vector(b)),
            ScalarExpr::Norm(v) => self.vector(v).norm(),
            ScalarExpr::Theta(t) => self.thetas[*t].value,
            ScalarExpr::Add(a, b) => self.scalar(a) + self.scalar(b),
            ScalarExpr::Sub(a, b) => self.scalar(a) - self.scalar(b),
            ScalarExpr::Times(k, a) => k * self.scalar(a),
        }
    }
}
