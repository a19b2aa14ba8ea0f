//! The validated kinematic tree and its queries.
//!
//! A [`Model`] is only made by [`crate::valid::validate`], so its invariants hold: names are
//! unique, every reference resolves, there is exactly one root, no cycles, unit axes, and mimic
//! joints resolve to independent leaders.
//!
//! # Example
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
//! let loaded = kinc::front::load_str("planar_2r.yaml", &text);
//! let model = loaded.model.expect("valid robot");
//! assert_eq!(model.dof(), 2);
//! let chain = model.chain("base", "tool").unwrap();
//! assert_eq!(chain.dof(), 2);
//! ```

use crate::chain::{Chain, ChainError, Motion, MotionKind, Variable};
use crate::geom::Frame;
use crate::ir::{Camera, Joint, JointId, JointKind, Link, LinkId, NamedFrame, Robot};
use std::collections::HashMap;

/// What a frame name refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameRef {
    /// A link.
    Link(LinkId),
    /// A named fixed frame (index into [`Robot::frames`]).
    Frame(usize),
    /// A camera frame (index into [`Robot::cameras`]).
    Camera(usize),
}

/// How a joint's position follows an independent joint: `q = multiplier · q_leader + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// The independent joint that drives this one (the joint itself when it is not a mimic).
    pub leader: JointId,
    /// Gain on the leader's position.
    pub multiplier: f64,
    /// Offset.
    pub offset: f64,
}

/// Why [`Model::main_chain`] chose its chain.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MainChainReason {
    /// The file declares it (`chain:` in YAML).
    Declared,
    /// The robot has one leaf: the chain runs from the root to it.
    OnlyLeaf,
    /// Of the root-to-leaf chains, it has the most joint variables.
    MostJoints,
}

impl MainChainReason {
    /// Why, in words: "declared in the file", "the root to the only leaf", …
    pub fn describe(self) -> &'static str {
        match self {
            MainChainReason::Declared => "declared in the file",
            MainChainReason::OnlyLeaf => "the root to the only leaf",
            MainChainReason::MostJoints => "the root-to-leaf chain with the most joints",
        }
    }
}

/// A validated robot: a tree of links and joints with named frames and cameras.
#[derive(Debug, Clone)]
pub struct Model {
    robot: Robot,
    root: LinkId,
    links_by_name: HashMap<String, LinkId>,
    joints_by_name: HashMap<String, JointId>,
    frames_by_name: HashMap<String, FrameRef>,
    parent_joint: Vec<Option<JointId>>,
    child_joints: Vec<Vec<JointId>>,
    couplings: Vec<Coupling>,
}

impl Model {
    /// Builds the indices of a robot that has passed validation. Returns `None` when the
    /// structural invariants do not hold (validation reports why).
    pub(crate) fn build(robot: Robot) -> Option<Model> {
        let links_by_name: HashMap<String, LinkId> = robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.clone(), i))
            .collect();
        let joints_by_name: HashMap<String, JointId> = robot
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| (j.name.clone(), i))
            .collect();
        let mut parent_joint = vec![None; robot.links.len()];
        let mut child_joints = vec![Vec::new(); robot.links.len()];
        for (i, j) in robot.joints.iter().enumerate() {
            let parent = *links_by_name.get(&j.parent)?;
            let child = *links_by_name.get(&j.child)?;
            if parent_joint[child].replace(i).is_some() {
                return None;
            }
            child_joints[parent].push(i);
        }
        let mut roots = (0..robot.links.len()).filter(|&l| parent_joint[l].is_none());
        let root = roots.next()?;
        if roots.next().is_some() {
            return None;
        }
        let mut frames_by_name: HashMap<String, FrameRef> = links_by_name
            .iter()
            .map(|(n, &i)| (n.clone(), FrameRef::Link(i)))
            .collect();
        for (i, f) in robot.frames.iter().enumerate() {
            frames_by_name.insert(f.name.clone(), FrameRef::Frame(i));
        }
        for (i, c) in robot.cameras.iter().enumerate() {
            frames_by_name.insert(c.name.clone(), FrameRef::Camera(i));
        }
        let couplings = resolve_couplings(&robot, &joints_by_name)?;
        let model = Model {
            robot,
            root,
            links_by_name,
            joints_by_name,
            frames_by_name,
            parent_joint,
            child_joints,
            couplings,
        };
        // Every link must be reached from the root (no cycles): one walk down the tree.
        let mut reached = 0;
        let mut pending = vec![model.root];
        while let Some(link) = pending.pop() {
            reached += 1;
            for &j in &model.child_joints[link] {
                pending.push(*model.links_by_name.get(&model.robot.joints[j].child)?);
            }
        }
        (reached == model.robot.links.len()).then_some(model)
    }

    /// The description this model was built from.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.robot.name
    }

    /// The root link (the one with no parent joint).
    pub fn root(&self) -> &Link {
        &self.robot.links[self.root]
    }

    /// The link with this name.
    pub fn link(&self, name: &str) -> Option<LinkId> {
        self.links_by_name.get(name).copied()
    }

    /// The joint with this name.
    pub fn joint(&self, name: &str) -> Option<JointId> {
        self.joints_by_name.get(name).copied()
    }

    /// What a link, frame or camera name refers to.
    pub fn frame(&self, name: &str) -> Option<FrameRef> {
        self.frames_by_name.get(name).copied()
    }

    /// All names that [`Model::frame`] resolves, sorted.
    pub fn frame_names(&self) -> Vec<&str> {
        let mut names: Vec<&str> = self.frames_by_name.keys().map(String::as_str).collect();
        names.sort_unstable();
        names
    }

    /// The joint whose child is `link` (`None` for the root).
    pub fn parent_joint(&self, link: LinkId) -> Option<JointId> {
        self.parent_joint[link]
    }

    /// The joints whose parent is `link`, in file order.
    pub fn child_joints(&self, link: LinkId) -> &[JointId] {
        &self.child_joints[link]
    }

    /// Links with no child joints, in file order.
    pub fn leaves(&self) -> Vec<&Link> {
        (0..self.robot.links.len())
            .filter(|&l| self.child_joints[l].is_empty())
            .map(|l| &self.robot.links[l])
            .collect()
    }

    /// Joints from `link` up to the root, nearest first.
    pub fn path_to_root(&self, link: LinkId) -> Vec<JointId> {
        self.joints_to_root(link).unwrap_or_default()
    }

    fn joints_to_root(&self, mut link: LinkId) -> Option<Vec<JointId>> {
        let mut path = Vec::new();
        while let Some(j) = self.parent_joint[link] {
            if path.len() > self.robot.joints.len() {
                return None;
            }
            path.push(j);
            link = self.link(&self.robot.joints[j].parent)?;
        }
        Some(path)
    }

    /// How joint `joint` is driven by an independent joint.
    pub fn coupling(&self, joint: JointId) -> Coupling {
        self.couplings[joint]
    }

    /// The independent joint variables of the whole robot, in file order: moving joints that
    /// are not mimics.
    pub fn independent_joints(&self) -> Vec<JointId> {
        (0..self.robot.joints.len())
            .filter(|&j| self.robot.joints[j].kind.is_moving() && self.couplings[j].leader == j)
            .collect()
    }

    /// Degrees of freedom of the whole robot: the number of independent joint variables.
    pub fn dof(&self) -> usize {
        self.independent_joints().len()
    }

    /// The chain the file declares as its default, if any.
    pub fn default_chain(&self) -> Option<Result<Chain, ChainError>> {
        let spec = self.robot.default_chain.as_ref()?;
        Some(self.chain(&spec.base, &spec.tip))
    }

    /// The chain commands use when not told one: the file's default chain, else the
    /// root-to-leaf chain with the most joint variables (a `base` or sensor leaf hanging off
    /// the root loses to the arm), including the leaf's frames when exactly one is attached.
    /// Fails when several leaves tie for the most.
    pub fn main_chain(&self) -> Result<Chain, ChainError> {
        self.main_chain_choice().map(|(chain, _)| chain)
    }

    /// [`Model::main_chain`] and why it was chosen.
    ///
    /// ```
    /// # let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml")).unwrap();
    /// # let model = kinc::front::load_str("planar_2r.yaml", &text).model.unwrap();
    /// let (chain, why) = model.main_chain_choice().unwrap();
    /// assert_eq!((chain.tip.as_str(), why), ("tool", kinc::model::MainChainReason::Declared));
    /// ```
    pub fn main_chain_choice(&self) -> Result<(Chain, MainChainReason), ChainError> {
        if let Some(chain) = self.default_chain() {
            return chain.map(|c| (c, MainChainReason::Declared));
        }
        let leaves = self.leaves();
        if let [leaf] = leaves.as_slice() {
            return self
                .chain(&self.root().name, &leaf.name)
                .map(|c| (c, MainChainReason::OnlyLeaf));
        }
        // One chain at a time: the longest so far, and the tips of those that tie with it.
        let mut longest: Option<Chain> = None;
        let mut tied: Vec<String> = Vec::new();
        for chain in leaves
            .iter()
            .filter_map(|leaf| self.chain(&self.root().name, &leaf.name).ok())
        {
            let most = longest.as_ref().map(Chain::dof);
            if most.is_none_or(|most| chain.dof() > most) {
                tied = vec![chain.tip.clone()];
                longest = Some(chain);
            } else if most == Some(chain.dof()) {
                tied.push(chain.tip.clone());
            }
        }
        match longest {
            Some(chain) if tied.len() == 1 => Ok((chain, MainChainReason::MostJoints)),
            _ => Err(ChainError::Ambiguous { leaves: tied }),
        }
    }

    /// The chains worth compiling and listing: the default chain (if declared), then the chain
    /// from the root to each leaf, without repeats. They are made one at a time, as the
    /// iterator is read: a robot of many leaves need not hold them all.
    ///
    /// ```
    /// let model = kinc::front::load_str("r.yaml", "name: r\nlinks: [a, b, c]\njoints:\n  - {name: j, type: fixed, parent: a, child: b}\n  - {name: k, type: fixed, parent: a, child: c}\n").model.expect("valid");
    /// let tips: Vec<String> = model.principal_chains().map(|c| c.tip).collect();
    /// assert_eq!(tips, ["b", "c"]);
    /// ```
    pub fn principal_chains(&self) -> impl Iterator<Item = Chain> + '_ {
        let default = match self.default_chain() {
            Some(Ok(chain)) => Some(chain),
            _ => None,
        };
        let default_ends = default.as_ref().map(|c| (c.base.clone(), c.tip.clone()));
        let root = &self.root().name;
        let from_root = self.leaves().into_iter().filter_map(move |leaf| {
            let repeat = default_ends
                .as_ref()
                .is_some_and(|(base, tip)| base == root && *tip == leaf.name);
            if repeat {
                return None;
            }
            self.chain(root, &leaf.name).ok()
        });
        default.into_iter().chain(from_root)
    }

    /// The chain between two links or frames, for any two in the tree: it climbs from `base`
    /// to the nearest common ancestor and descends to `tip`.
    pub fn chain(&self, base: &str, tip: &str) -> Result<Chain, ChainError> {
        let unknown = |name: &str| ChainError::UnknownFrame {
            name: name.to_string(),
            suggestion: crate::diag::did_you_mean(name, self.frame_names()).map(str::to_string),
        };
        let base_ref = self.frame(base).ok_or_else(|| unknown(base))?;
        let tip_ref = self.frame(tip).ok_or_else(|| unknown(tip))?;
        if base == tip {
            return Err(ChainError::SameEnds {
                name: base.to_string(),
            });
        }
        let (base_link, base_offset) = self.attachment(base_ref);
        let (tip_link, tip_offset) = self.attachment(tip_ref);

        let up = self.path_to_root(base_link);
        let down = self.path_to_root(tip_link);
        // Drop the common part of the two paths (nearest the root).
        let common = up
            .iter()
            .rev()
            .zip(down.iter().rev())
            .take_while(|(a, b)| a == b)
            .count();
        let up = &up[..up.len() - common];
        let down = &down[..down.len() - common];

        let mut chain = Chain::new(base, tip);
        let mut variables = HashMap::new();
        if base_ref != FrameRef::Link(base_link) {
            let link = &self.robot.links[base_link];
            chain.push(base_offset.inverse(), None, Frame::identity(), &link.name);
        }
        for &j in up {
            let joint = &self.robot.joints[j];
            let motion = self.motion(&mut chain.variables, &mut variables, j, -1.0);
            chain.push(
                Frame::identity(),
                motion,
                joint.origin.inverse(),
                &joint.parent,
            );
        }
        for &j in down.iter().rev() {
            let joint = &self.robot.joints[j];
            let motion = self.motion(&mut chain.variables, &mut variables, j, 1.0);
            chain.push(joint.origin, motion, Frame::identity(), &joint.child);
        }
        if tip_ref != FrameRef::Link(tip_link) {
            chain.push(tip_offset, None, Frame::identity(), tip);
        }
        Ok(chain)
    }

    /// The link a frame is fixed to, and the transform from that link to the frame.
    pub fn attachment(&self, frame: FrameRef) -> (LinkId, Frame) {
        match frame {
            FrameRef::Link(l) => (l, Frame::identity()),
            FrameRef::Frame(i) => {
                let f: &NamedFrame = &self.robot.frames[i];
                (self.links_by_name[&f.link], f.origin)
            }
            FrameRef::Camera(i) => {
                let c: &Camera = &self.robot.cameras[i];
                (self.links_by_name[&c.link], c.origin)
            }
        }
    }

    /// The chain variable of independent joint `joint`: its name, kind and limits (none for a
    /// continuous joint's position).
    fn variable(&self, joint: JointId) -> Variable {
        let j = &self.robot.joints[joint];
        let bounded = j.kind != JointKind::Continuous;
        Variable {
            joint,
            name: j.name.clone(),
            kind: j.kind,
            lower: j.limits.lower.filter(|_| bounded),
            upper: j.limits.upper.filter(|_| bounded),
            velocity: j.limits.velocity,
            effort: j.limits.effort,
        }
    }

    /// The motion of joint `j` in a chain; `index` says where each leader's variable is in
    /// `variables`, which gets the leader's variable when it is new.
    fn motion(
        &self,
        variables: &mut Vec<Variable>,
        index: &mut HashMap<JointId, usize>,
        j: JointId,
        sign: f64,
    ) -> Option<Motion> {
        let joint: &Joint = &self.robot.joints[j];
        let kind = match joint.kind {
            JointKind::Fixed => return None,
            JointKind::Prismatic => MotionKind::Translate,
            JointKind::Revolute | JointKind::Continuous => MotionKind::Rotate,
        };
        let coupling = self.couplings[j];
        let variable = *index.entry(coupling.leader).or_insert_with(|| {
            variables.push(self.variable(coupling.leader));
            variables.len() - 1
        });
        Some(Motion {
            joint: joint.name.clone(),
            kind,
            axis: joint.axis,
            variable,
            scale: sign * coupling.multiplier,
            offset: sign * coupling.offset,
        })
    }
}

/// Resolves every joint to its independent leader; `None` on a mimic cycle or dangling leader.
/// Each joint is resolved once: a walk stops at the first joint already resolved.
fn resolve_couplings(
    robot: &Robot,
    joints_by_name: &HashMap<String, JointId>,
) -> Option<Vec<Coupling>> {
    let count = robot.joints.len();
    let mut resolved: Vec<Option<Coupling>> = vec![None; count];
    let mut path = Vec::new();
    for start in 0..count {
        path.clear();
        let mut j = start;
        let mut coupling = loop {
            if let Some(c) = resolved[j] {
                break c;
            }
            let Some(mimic) = &robot.joints[j].mimic else {
                break Coupling {
                    leader: j,
                    multiplier: 1.0,
                    offset: 0.0,
                };
            };
            if path.len() > count {
                return None;
            }
            path.push(j);
            j = *joints_by_name.get(&mimic.joint)?;
        };
        resolved[j] = Some(coupling);
        // q = m·(m_l·q_ll + o_l) + o: compose outward-in.
        for &follower in path.iter().rev() {
            let mimic = robot.joints[follower].mimic.as_ref()?;
            coupling = Coupling {
                leader: coupling.leader,
                multiplier: mimic.multiplier * coupling.multiplier,
                offset: mimic.multiplier * coupling.offset + mimic.offset,
            };
            resolved[follower] = Some(coupling);
        }
    }
    resolved.into_iter().collect()
}
