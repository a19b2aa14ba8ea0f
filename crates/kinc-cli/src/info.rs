//! `kinc info FILE`

use crate::Failure;
use crate::args::RobotArg;
use crate::output::{self, FormatArg, Name, joined, names, text, text_list};
use kinc::compile::CompiledChain;
use kinc::geom::{self, Frame};
use kinc::ik::plan::Step;
use kinc::model::Model;
use serde::Serialize;
use std::fmt::{self, Write};

/// Arguments of `kinc info`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    format: FormatArg,
}

/// Prints the robot's structure as text or JSON.
pub fn run(a: &Args) -> Result<(), Failure> {
    let model = a.robot.load()?;
    output::print(&InfoReport::of(&model), a.format.format)
}

/// A robot's structure, and how each of its principal chains is solved.
///
/// The joints and chains are described one at a time as they are printed: a robot of many
/// links need not hold a description of each beside the model.
#[derive(Serialize)]
struct InfoReport<'m> {
    cameras: Vec<CameraInfo>,
    chains: Chains<'m>,
    default_chain: Option<Ends>,
    dof: usize,
    frames: Vec<FrameInfo>,
    joints: Joints<'m>,
    leaves: Vec<Name>,
    links: Vec<Name>,
    /// The chain the chain commands use without `--chain`, and why.
    main_chain: Option<MainChain>,
    name: Name,
    root: Name,
}

/// A transform as URDF writes it.
#[derive(Debug, Serialize)]
struct Pose {
    rpy: [f64; 3],
    xyz: [f64; 3],
}

impl Pose {
    fn of(frame: &Frame) -> Pose {
        Pose {
            rpy: geom::to_rpy(&frame.rotation),
            xyz: frame.translation.into(),
        }
    }
}

#[derive(Serialize)]
struct JointInfo {
    axis: Option<[f64; 3]>,
    child: Name,
    limits: LimitsInfo,
    mimic: Option<MimicInfo>,
    name: Name,
    origin: Pose,
    parent: Name,
    #[serde(rename = "type")]
    kind: &'static str,
}

#[derive(Debug, Serialize)]
struct LimitsInfo {
    effort: Option<f64>,
    lower: Option<f64>,
    upper: Option<f64>,
    velocity: Option<f64>,
}

#[derive(Debug, Serialize)]
struct MimicInfo {
    joint: Name,
    multiplier: f64,
    offset: f64,
}

#[derive(Debug, Serialize)]
struct ChainInfo {
    base: Name,
    dof: usize,
    ik: IkInfo,
    joints: Vec<Name>,
    tip: Name,
    variables: Vec<Name>,
}

/// What the IK analysis decided for a chain.
#[derive(Debug, Serialize)]
struct IkInfo {
    class: String,
    deviation: f64,
    free_joint: Option<Name>,
    max_solutions: Option<usize>,
    method: &'static str,
    reason: Option<String>,
    relations: Vec<String>,
    steps: Option<Vec<&'static str>>,
    /// The pose components the task uses and ignores.
    task: crate::pose_task::Components,
}

#[derive(Debug, Serialize)]
struct Ends {
    base: Name,
    tip: Name,
}

#[derive(Debug, Serialize)]
struct MainChain {
    base: Name,
    tip: Name,
    why: &'static str,
}

#[derive(Debug, Serialize)]
struct FrameInfo {
    link: Name,
    name: Name,
    origin: Pose,
}

#[derive(Debug, Serialize)]
struct CameraInfo {
    focal_length: f64,
    height: f64,
    link: Name,
    name: Name,
    origin: Pose,
    width: f64,
}

/// The robot's joints, described as they are read.
struct Joints<'m>(&'m Model);

impl<'m> Joints<'m> {
    fn iter(&self) -> impl Iterator<Item = JointInfo> + 'm {
        self.0.robot().joints.iter().map(|j| JointInfo {
            axis: j.kind.is_moving().then(|| j.axis.into()),
            child: Name::from(&j.child),
            limits: LimitsInfo {
                effort: j.limits.effort,
                lower: j.limits.lower,
                upper: j.limits.upper,
                velocity: j.limits.velocity,
            },
            mimic: j.mimic.as_ref().map(|m| MimicInfo {
                joint: Name::from(&m.joint),
                multiplier: m.multiplier,
                offset: m.offset,
            }),
            name: Name::from(&j.name),
            origin: Pose::of(&j.origin),
            parent: Name::from(&j.parent),
            kind: j.kind.as_str(),
        })
    }
}

impl Serialize for Joints<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

/// The principal chains, each analysed as it is read.
struct Chains<'m>(&'m Model);

impl<'m> Chains<'m> {
    fn iter(&self) -> impl Iterator<Item = ChainInfo> + 'm {
        self.0
            .principal_chains()
            .map(|chain| ChainInfo::of(&CompiledChain::new(chain)))
    }
}

impl Serialize for Chains<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

impl<'m> InfoReport<'m> {
    fn of(model: &'m Model) -> InfoReport<'m> {
        let robot = model.robot();
        InfoReport {
            cameras: robot
                .cameras
                .iter()
                .map(|c| CameraInfo {
                    focal_length: c.focal_length,
                    height: c.height,
                    link: Name::from(&c.link),
                    name: Name::from(&c.name),
                    origin: Pose::of(&c.origin),
                    width: c.width,
                })
                .collect(),
            chains: Chains(model),
            default_chain: robot.default_chain.as_ref().map(|c| Ends {
                base: Name::from(&c.base),
                tip: Name::from(&c.tip),
            }),
            dof: model.dof(),
            frames: robot
                .frames
                .iter()
                .map(|f| FrameInfo {
                    link: Name::from(&f.link),
                    name: Name::from(&f.name),
                    origin: Pose::of(&f.origin),
                })
                .collect(),
            joints: Joints(model),
            leaves: model.leaves().iter().map(|l| Name::from(&l.name)).collect(),
            links: robot.links.iter().map(|l| Name::from(&l.name)).collect(),
            main_chain: model.main_chain_choice().ok().map(|(c, why)| MainChain {
                base: Name(c.base),
                tip: Name(c.tip),
                why: why.describe(),
            }),
            name: Name::from(model.name()),
            root: Name::from(&model.root().name),
        }
    }
}

impl ChainInfo {
    fn of(compiled: &CompiledChain) -> ChainInfo {
        let (c, ik) = (&compiled.chain, &compiled.analysis);
        ChainInfo {
            base: Name::from(&c.base),
            dof: c.dof(),
            ik: IkInfo {
                class: ik.class_id(),
                deviation: ik.deviation,
                free_joint: ik.free.map(|f| Name::from(&c.variables[f].name)),
                max_solutions: ik.plan.as_ref().map(|p| p.max_solutions()),
                method: ik.method(),
                reason: ik.reason.clone(),
                relations: ik.relations.clone(),
                steps: ik.plan.as_ref().map(|p| {
                    p.steps
                        .iter()
                        .filter(|s| !matches!(s, Step::Let { .. }))
                        .map(Step::name)
                        .collect()
                }),
                task: crate::pose_task::Components::of(&ik.task.rows[..ik.task.count]),
            },
            joints: names(c.motions().map(|m| &m.joint)),
            tip: Name::from(&c.tip),
            variables: output::variable_names(c),
        }
    }
}

/// A limit for text: `-` when there is none.
fn limit(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), text)
}

impl fmt::Display for InfoReport<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "robot  {}", self.name)?;
        writeln!(f, "root   {}", self.root)?;
        writeln!(f, "dof    {}", self.dof)?;
        writeln!(f, "leaves {}", joined(&self.leaves, ", "))?;
        match &self.main_chain {
            Some(m) => writeln!(f, "main   {}:{} ({})", m.base, m.tip, m.why)?,
            None => writeln!(f, "main   none: several chains tie, name one with --chain")?,
        }
        writeln!(f, "\njoints")?;
        for j in self.joints.iter() {
            let mut line = format!(
                "  {:<24} {:<10} {} -> {}",
                j.name, j.kind, j.parent, j.child
            );
            if let Some(axis) = j.axis {
                let _ = write!(line, "  axis {}", text_list(axis));
            }
            let l = &j.limits;
            if l.lower.is_some() || l.upper.is_some() {
                let _ = write!(line, "  [{}, {}]", limit(l.lower), limit(l.upper));
            }
            if let Some(m) = &j.mimic {
                let _ = write!(
                    line,
                    "  mimic {} x{} {:+}",
                    m.joint,
                    text(m.multiplier),
                    m.offset
                );
            }
            writeln!(f, "{line}")?;
        }
        writeln!(f, "\nchains")?;
        for c in self.chains.iter() {
            writeln!(
                f,
                "  {}:{}  {} DOF  ({})",
                c.base,
                c.tip,
                c.dof,
                joined(&c.variables, ", ")
            )?;
            let ik = &c.ik;
            let solutions = ik
                .max_solutions
                .map(|n| format!(", up to {n} solutions"))
                .unwrap_or_default();
            if ik.class == ik.method {
                writeln!(f, "    ik: {}{solutions}", ik.class)?;
            } else {
                writeln!(f, "    ik: {} ({}{solutions})", ik.class, ik.method)?;
            }
            writeln!(f, "      task: {}", ik.task.summary())?;
            if let Some(free) = &ik.free_joint {
                writeln!(f, "      free joint: {free} (given by the caller)")?;
            }
            // Messages that name joints: each on its line, escaped as the names are.
            for relation in &ik.relations {
                writeln!(f, "      {}", kinc::escape::line(relation))?;
            }
            if ik.method == "closed-form" {
                if ik.deviation == 0.0 {
                    writeln!(f, "      the geometry is exactly ideal")?;
                } else {
                    writeln!(
                        f,
                        "      largest deviation from the ideal geometry: {:.1e}",
                        ik.deviation
                    )?;
                }
                let steps = ik.steps.as_deref().unwrap_or_default();
                writeln!(f, "      steps: {}", steps.join(", "))?;
            }
            if let Some(reason) = &ik.reason {
                writeln!(f, "      why numeric: {}", kinc::escape::line(reason))?;
            }
        }
        if !self.frames.is_empty() {
            writeln!(f, "\nframes")?;
            for frame in &self.frames {
                writeln!(
                    f,
                    "  {:<24} on {}  xyz {}  rpy {}",
                    frame.name,
                    frame.link,
                    text_list(frame.origin.xyz),
                    text_list(frame.origin.rpy)
                )?;
            }
        }
        if !self.cameras.is_empty() {
            writeln!(f, "\ncameras")?;
            for c in &self.cameras {
                writeln!(
                    f,
                    "  {:<24} on {}  f = {} px  {} x {} px",
                    c.name,
                    c.link,
                    text(c.focal_length),
                    text(c.width),
                    text(c.height)
                )?;
            }
        }
        Ok(())
    }
}
