//! A scalar expression DAG with exact constant folding and common-subexpression sharing.
//!
//! Forward kinematics and Jacobians are built symbolically over this DAG, then emitted as
//! straight-line Rust by [`crate::back::rust`] or evaluated by [`Dag::evaluate`] (the
//! interpreter the emitted code is tested against). Folding is exact: multiplying by `0`, `1`
//! or `-1` and adding `0` vanish symbolically, so a DH `α = -π/2` costs nothing. Every node is
//! hash-consed, so equal subexpressions are built once.
//!
//! # Example
//!
//! ```
//! use kinc::expr::Dag;
//! let mut dag = Dag::new();
//! let angle = dag.angle(0, 1.0, 0.0);
//! let (s, c) = (dag.sin(angle), dag.cos(angle));
//! let zero = dag.constant(0.0);
//! let x = dag.mul(zero, s); // folds to 0
//! assert_eq!(x, zero);
//! let y = dag.add(c, x); // folds to c
//! assert_eq!(y, c);
//! assert_eq!(dag.evaluate(&[0.0], &[y]), vec![1.0]);
//! ```

use std::collections::HashMap;

/// A node handle.
pub type Id = u32;

/// The angle of a joint as a function of one variable: `scale · q[variable] + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Angle {
    /// Index of the variable.
    pub variable: usize,
    /// Gain.
    pub scale: f64,
    /// Offset.
    pub offset: f64,
}

/// One node of the DAG.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant (stored as its bits so nodes can be hashed).
    Const(u64),
    /// The variable `q[i]`.
    Var(u32),
    /// The sine of angle slot `a` (see [`Dag::angle`]).
    Sin(u32),
    /// The cosine of angle slot `a`.
    Cos(u32),
    /// Sum.
    Add(Id, Id),
    /// Difference.
    Sub(Id, Id),
    /// Product.
    Mul(Id, Id),
    /// Negation.
    Neg(Id),
}

/// One step of straight-line code over a [`Dag`] (see [`Dag::schedule`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// The bound values from here on belong to this joint block (a place for a comment).
    Block(u32),
    /// The sine and cosine of angle `slot`: the live `Sin` and `Cos` nodes (each `None`
    /// when the outputs do not read it).
    Trig {
        /// The angle slot ([`Dag::angle`]).
        slot: u32,
        /// Its live sine node.
        sin: Option<Id>,
        /// Its live cosine node.
        cos: Option<Id>,
    },
    /// A temporary for this node.
    Bind(Id),
}

/// An expression DAG.
#[derive(Debug, Clone, Default)]
pub struct Dag {
    nodes: Vec<Node>,
    blocks: Vec<u32>,
    index: HashMap<Node, Id>,
    angles: Vec<Angle>,
    block: u32,
}

impl Dag {
    /// An empty DAG.
    pub fn new() -> Self {
        Dag::default()
    }

    /// The node behind a handle.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id as usize]
    }

    /// Number of nodes (live or not).
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the DAG has no nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The angle slots, in creation order.
    pub fn angles(&self) -> &[Angle] {
        &self.angles
    }

    /// Starts a new block: nodes created from now on are attributed to `block` (the emitter
    /// prints a comment where a block begins).
    pub fn set_block(&mut self, block: u32) {
        self.block = block;
    }

    /// The block a node was created in.
    pub fn block_of(&self, id: Id) -> u32 {
        self.blocks[id as usize]
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = self.nodes.len() as Id;
        self.nodes.push(node);
        self.blocks.push(self.block);
        self.index.insert(node, id);
        id
    }

    /// The value of a constant node.
    pub fn constant_value(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn is_const(&self, id: Id, value: f64) -> bool {
        self.constant_value(id) == Some(value)
    }

    /// A constant (`-0.0` is stored as `0.0`).
    pub fn constant(&mut self, value: f64) -> Id {
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    /// The variable `q[i]`.
    pub fn var(&mut self, i: usize) -> Id {
        self.intern(Node::Var(i as u32))
    }

    /// The slot of angle `scale · q[variable] + offset`, shared by its sine and cosine.
    pub fn angle(&mut self, variable: usize, scale: f64, offset: f64) -> u32 {
        let angle = Angle {
            variable,
            scale,
            offset,
        };
        match self.angles.iter().position(|a| *a == angle) {
            Some(i) => i as u32,
            None => {
                self.angles.push(angle);
                (self.angles.len() - 1) as u32
            }
        }
    }

    /// The sine of an angle slot. A reversed joint (`scale = -1`, no offset) reuses the
    /// forward joint's sine, negated.
    pub fn sin(&mut self, slot: u32) -> Id {
        let a = self.angles[slot as usize];
        if a.scale == -1.0 && a.offset == 0.0 {
            let forward = self.angle(a.variable, 1.0, 0.0);
            let s = self.intern(Node::Sin(forward));
            return self.neg(s);
        }
        self.intern(Node::Sin(slot))
    }

    /// The cosine of an angle slot (a reversed joint reuses the forward cosine).
    pub fn cos(&mut self, slot: u32) -> Id {
        let a = self.angles[slot as usize];
        if a.scale == -1.0 && a.offset == 0.0 {
            let forward = self.angle(a.variable, 1.0, 0.0);
            return self.intern(Node::Cos(forward));
        }
        self.intern(Node::Cos(slot))
    }

    /// `a + b`, folded.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if self.is_const(a, 0.0) {
            return b;
        }
        if self.is_const(b, 0.0) {
            return a;
        }
        if let (Some(x), Some(y)) = (self.constant_value(a), self.constant_value(b)) {
            return self.constant(x + y);
        }
        match (self.node(a), self.node(b)) {
            (_, Node::Neg(y)) => self.sub(a, y),
            (Node::Neg(x), _) => self.sub(b, x),
            _ => self.intern(Node::Add(a.min(b), a.max(b))),
        }
    }

    /// `a - b`, folded.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        if self.is_const(b, 0.0) {
            return a;
        }
        if self.is_const(a, 0.0) {
            return self.neg(b);
        }
        if a == b {
            return self.constant(0.0);
        }
        if let (Some(x), Some(y)) = (self.constant_value(a), self.constant_value(b)) {
            return self.constant(x - y);
        }
        match (self.node(a), self.node(b)) {
            (_, Node::Neg(y)) => self.add(a, y),
            (Node::Neg(x), _) => {
                let sum = self.add(x, b);
                self.neg(sum)
            }
            // One orientation per pair, so `b - a` is found as `-(a - b)`.
            _ if a > b => {
                let difference = self.intern(Node::Sub(b, a));
                self.neg(difference)
            }
            _ => self.intern(Node::Sub(a, b)),
        }
    }

    /// `a · b`, folded; negations are pulled out so that `(-x)·y` and `x·(-y)` share `x·y`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        if self.is_const(a, 0.0) || self.is_const(b, 0.0) {
            return self.constant(0.0);
        }
        if self.is_const(a, 1.0) {
            return b;
        }
        if self.is_const(b, 1.0) {
            return a;
        }
        if self.is_const(a, -1.0) {
            return self.neg(b);
        }
        if self.is_const(b, -1.0) {
            return self.neg(a);
        }
        if let (Some(x), Some(y)) = (self.constant_value(a), self.constant_value(b)) {
            return self.constant(x * y);
        }
        if let Some(x) = self.constant_value(a).filter(|x| *x < 0.0) {
            let positive = self.constant(-x);
            let product = self.mul(positive, b);
            return self.neg(product);
        }
        if let Some(y) = self.constant_value(b).filter(|y| *y < 0.0) {
            let positive = self.constant(-y);
            let product = self.mul(a, positive);
            return self.neg(product);
        }
        match (self.node(a), self.node(b)) {
            (Node::Neg(x), Node::Neg(y)) => self.mul(x, y),
            (Node::Neg(x), _) => {
                let product = self.mul(x, b);
                self.neg(product)
            }
            (_, Node::Neg(y)) => {
                let product = self.mul(a, y);
                self.neg(product)
            }
            _ => self.intern(Node::Mul(a.min(b), a.max(b))),
        }
    }

    /// `-a`, folded.
    pub fn neg(&mut self, a: Id) -> Id {
        if let Some(x) = self.constant_value(a) {
            return self.constant(-x);
        }
        match self.node(a) {
            Node::Neg(x) => x,
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// The sum of the products `Σ a_i · b_i`, folded.
    pub fn dot(&mut self, pairs: &[(Id, Id)]) -> Id {
        let mut sum = self.constant(0.0);
        for &(a, b) in pairs {
            let p = self.mul(a, b);
            sum = self.add(sum, p);
        }
        sum
    }

    /// The nodes reachable from `outputs`, as a mask over all nodes.
    pub fn live(&self, outputs: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut live[id as usize], true) {
                continue;
            }
            match self.node(id) {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => stack.extend([a, b]),
                Node::Neg(a) => stack.push(a),
                Node::Const(_) | Node::Var(_) | Node::Sin(_) | Node::Cos(_) => {}
            }
        }
        live
    }

    /// How many live nodes use each node as an operand.
    pub fn use_counts(&self, live: &[bool]) -> Vec<u32> {
        let mut uses = vec![0; self.nodes.len()];
        for (id, node) in self.nodes.iter().enumerate() {
            if !live[id] {
                continue;
            }
            match *node {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
                    uses[a as usize] += 1;
                    uses[b as usize] += 1;
                }
                Node::Neg(a) => uses[a as usize] += 1,
                _ => {}
            }
        }
        uses
    }

    /// The order in which straight-line code computes `outputs`, the same for every back-end:
    /// each joint's sine and cosine once, a temporary for every value used more than once or
    /// nested deeper than `max_inline_depth` (so that a long chain's sums stay flat for the
    /// compiler), everything else inlined where it is used, and a [`Step::Block`] where the
    /// joint block of the bound values changes.
    ///
    /// ```
    /// use kinc::expr::{Dag, Step};
    /// let mut dag = Dag::new();
    /// let angle = dag.angle(0, 1.0, 0.0);
    /// let (s, c) = (dag.sin(angle), dag.cos(angle));
    /// let twice = dag.add(s, s);
    /// let product = dag.mul(twice, c);
    /// let steps = dag.schedule(&[product, twice], 16);
    /// let trig = Step::Trig { slot: 0, sin: Some(s), cos: Some(c) };
    /// assert_eq!(steps, [Step::Block(0), trig, Step::Bind(twice)]);
    /// ```
    pub fn schedule(&self, outputs: &[Id], max_inline_depth: usize) -> Vec<Step> {
        let live = self.live(outputs);
        let mut uses = self.use_counts(&live);
        for &o in outputs {
            uses[o as usize] += 1;
        }
        let mut depth = vec![1usize; self.nodes.len()];
        let mut block = None;
        let mut trig_done: Vec<u32> = Vec::new();
        let mut steps = Vec::new();
        for id in 0..self.nodes.len() as Id {
            if !live[id as usize] {
                continue;
            }
            let node = self.node(id);
            let nested = match node {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
                    1 + depth[a as usize].max(depth[b as usize])
                }
                Node::Neg(a) => 1 + depth[a as usize],
                Node::Const(_) | Node::Var(_) | Node::Sin(_) | Node::Cos(_) => 1,
            };
            let step = match node {
                Node::Sin(slot) | Node::Cos(slot) if !trig_done.contains(&slot) => {
                    trig_done.push(slot);
                    let live_node =
                        |node| self.index.get(&node).copied().filter(|&n| live[n as usize]);
                    Some(Step::Trig {
                        slot,
                        sin: live_node(Node::Sin(slot)),
                        cos: live_node(Node::Cos(slot)),
                    })
                }
                Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(..)
                    if uses[id as usize] > 1 || nested > max_inline_depth =>
                {
                    Some(Step::Bind(id))
                }
                _ => None,
            };
            depth[id as usize] = if step.is_some() { 1 } else { nested };
            let Some(step) = step else {
                continue;
            };
            let node_block = self.block_of(id);
            if block != Some(node_block) {
                block = Some(node_block);
                steps.push(Step::Block(node_block));
            }
            steps.push(step);
        }
        steps
    }

    /// Number of arithmetic operations (add, sub, mul, neg) among the live nodes.
    pub fn operation_count(&self, outputs: &[Id]) -> usize {
        let live = self.live(outputs);
        self.nodes
            .iter()
            .zip(&live)
            .filter(|(n, l)| {
                **l && matches!(
                    n,
                    Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(..)
                )
            })
            .count()
    }

    /// Evaluates `outputs` at `q` by interpreting the DAG.
    pub fn evaluate(&self, q: &[f64], outputs: &[Id]) -> Vec<f64> {
        let mut values = vec![0.0; self.nodes.len()];
        for (id, node) in self.nodes.iter().enumerate() {
            values[id] = match *node {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Var(i) => q[i as usize],
                Node::Sin(slot) => self.angle_value(slot, q).sin(),
                Node::Cos(slot) => self.angle_value(slot, q).cos(),
                Node::Add(a, b) => values[a as usize] + values[b as usize],
                Node::Sub(a, b) => values[a as usize] - values[b as usize],
                Node::Mul(a, b) => values[a as usize] * values[b as usize],
                Node::Neg(a) => -values[a as usize],
            };
        }
        outputs.iter().map(|&o| values[o as usize]).collect()
    }

    fn angle_value(&self, slot: u32, q: &[f64]) -> f64 {
        let a = self.angles[slot as usize];
        a.scale * q[a.variable] + a.offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folding_and_sharing() {
        let mut d = Dag::new();
        let q = d.var(0);
        let two = d.constant(2.0);
        let a = d.mul(q, two);
        let b = d.mul(two, q);
        assert_eq!(a, b, "commutative products are shared");
        let minus_two = d.constant(-2.0);
        let c = d.mul(q, minus_two);
        assert_eq!(d.node(c), Node::Neg(a), "negative constants are pulled out");
        let e = d.add(a, c);
        assert_eq!(d.constant_value(e), Some(0.0), "x + (-x) = 0");
        let zero = d.constant(-0.0);
        assert_eq!(zero, d.constant(0.0));
    }

    #[test]
    fn reversed_angles_reuse_forward_sin_cos() {
        let mut d = Dag::new();
        let fwd = d.angle(2, 1.0, 0.0);
        let rev = d.angle(2, -1.0, 0.0);
        let s = d.sin(fwd);
        let reversed = d.sin(rev);
        assert_eq!(d.node(reversed), Node::Neg(s));
        let (c_rev, c_fwd) = (d.cos(rev), d.cos(fwd));
        assert_eq!(c_rev, c_fwd);
        let values = d.evaluate(&[0.0, 0.0, 0.7], &[reversed]);
        assert!((values[0] + 0.7f64.sin()).abs() < 1e-16);
    }
}
