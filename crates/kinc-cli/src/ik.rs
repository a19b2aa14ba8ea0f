//! `kinc ik FILE [--chain BASE:TIP] (--pose x,y,z,qx,qy,qz,qw | --poses FILE.csv) [--tool POSE]
//! [--base POSE] [--limit JOINT=LO:HI]... [--seed q...] [--free [JOINT=]VALUE|nearest|sweep:STEP]
//! [--format json]`

use crate::Failure;
use crate::args::{self, ChainArgs};
use crate::output::{self, FormatArg, Name, Num, nums, text, text_nums};
use crate::pose_task::{self, Components};
use crate::poses;
use kinc::chain::Chain;
use kinc::compile::CompiledChain;
use kinc::geom::Frame;
use kinc::ik::Analysis;
use kinc_runtime::ik::{FreeJoint, IkRequest, Reach, Solutions};
use serde::Serialize;
use std::fmt;
use std::path::PathBuf;

/// `receiver.method::<N>(args)` for a chain of `dof` joints (0 to 12), as `Ok`; a usage error
/// naming `what` for other chains. Requests are solved on fixed-size arrays.
macro_rules! with_dof {
    ($dof:expr, $what:expr, $receiver:ident . $method:ident ( $($arg:expr),* )) => {
        with_dof!(@ $dof, $what, $receiver, $method, ($($arg),*), 0 1 2 3 4 5 6 7 8 9 10 11 12)
    };
    (@ $dof:expr, $what:expr, $receiver:ident, $method:ident, $args:tt, $($n:literal)*) => {
        match $dof {
            $($n => Ok(with_dof!(@call $receiver, $method, $n, $args)),)*
            dof => Err(Failure::Usage(format!(
                "{} take chains of 0 to 12 joints; this one has {dof}",
                $what
            ))),
        }
    };
    (@call $receiver:ident, $method:ident, $n:literal, ($($arg:expr),*)) => {
        $receiver.$method::<$n>($($arg),*)
    };
}
pub(crate) use with_dof;

/// Arguments of `kinc ik`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    chain: ChainArgs,
    /// The tip pose: position (m) and unit quaternion `x,y,z,qx,qy,qz,qw` in the base frame.
    /// A chain's task may use only some of it (`kinc info` and the output say which): a planar
    /// chain uses the position in its plane (x, y for a chain in the base x-y plane) and, from
    /// 3 joints, the rotation about the plane's normal; a warning says when the pose has
    /// components outside the task (z off the plane, a rotation that tilts the normal).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "poses")]
    pose: Option<String>,
    /// A file of poses, one `x,y,z,qx,qy,qz,qw` per line (blank lines, `#` comments and a
    /// header line `x,y,z,qx,qy,qz,qw` are skipped): every solution of each, written as JSON
    /// lines (one object per pose: its line, the solutions and their errors), with progress on
    /// stderr for long files.
    #[arg(long, conflicts_with = "pose")]
    poses: Option<PathBuf>,
    #[command(flatten)]
    request: RequestArgs,
    /// For a chain with a free joint (7-DOF arms): the intervals of its values at which the
    /// pose has solutions under the limits (`free_intervals` in JSON), sampled at 721 values
    /// across its range and refined to 1e-9.
    #[arg(long, conflicts_with = "poses")]
    free_intervals: bool,
    /// For a pose out of reach (a 5-DOF arm given a full pose rounded to 0.1 mm, a point just
    /// beyond the workspace): every solution of the nearest pose the chain reaches instead
    /// (least squares over the task's components, in metres and radians), each with its error
    /// against the pose asked for, flagged `nearest` in JSON.
    #[arg(long)]
    closest: bool,
    #[command(flatten)]
    format: FormatArg,
}

/// What an IK call may ask beyond the pose (`kinc ik`, `kinc path`).
#[derive(Debug, clap::Args)]
pub struct RequestArgs {
    /// The tool (TCP) frame in the tip frame, `x,y,z,qx,qy,qz,qw`: the poses are then the tool's.
    #[arg(long, allow_hyphen_values = true)]
    tool: Option<String>,
    /// The chain's base frame in the world, `x,y,z,qx,qy,qz,qw`: the poses are then in the world.
    #[arg(long, allow_hyphen_values = true)]
    base: Option<String>,
    /// Limits tighter than the robot's, as `JOINT=LO:HI` (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    limit: Vec<String>,
    /// A configuration the solutions should be near: nearest first, and at a singularity the
    /// representative nearest it.
    #[arg(long, allow_hyphen_values = true)]
    seed: Option<String>,
    /// The joint the caller gives (7-DOF arms): `JOINT=VALUE`, `JOINT=nearest` (the value whose
    /// solutions come nearest `--seed`) or `JOINT=sweep:STEP` (every value across its limits);
    /// `JOINT=` may be left out for the chain's own free joint.
    #[arg(long, allow_hyphen_values = true)]
    free: Option<String>,
}

/// Every IK solution of a pose.
#[derive(Debug, Serialize)]
struct IkReport {
    chain: Name,
    class: String,
    #[serde(skip)]
    dof: usize,
    free: Option<Free>,
    /// The free joint's values (7-DOF arms) at which the pose has solutions under the limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    free_intervals: Option<Vec<[Num; 2]>>,
    joints: Vec<Name>,
    method: &'static str,
    solutions: Vec<SolutionReport>,
    /// Whether more solutions than could be reported were found.
    truncated: bool,
    /// Whether the pose is out of reach and the solutions are those of the nearest pose the
    /// chain reaches (`--closest`).
    nearest: bool,
    /// The pose components the chain's task uses and ignores.
    task: Components,
    /// What the pose asks for outside the task.
    warnings: Vec<String>,
}

/// The joint the caller gave (7-DOF arms).
#[derive(Debug, Serialize)]
struct Free {
    joint: Name,
    value: Option<f64>,
}

#[derive(Debug, Serialize)]
struct SolutionReport {
    /// The largest position error in the task (m); `None` when the task has no position rows.
    position_error: Option<f64>,
    q: Vec<Num>,
    /// The largest rotation error in the task (rad); `None` when the task leaves the
    /// orientation free.
    rotation_error: Option<f64>,
    singular: bool,
}

/// The solutions of one pose of `kinc ik --poses`, as one JSON line.
#[derive(Debug, Serialize)]
struct PoseLine {
    /// The pose's line in the file.
    line: usize,
    solutions: Vec<SolutionReport>,
    truncated: bool,
    nearest: bool,
}

/// Prints every IK solution of the pose, or of each pose of the file.
pub fn run(a: &Args) -> Result<(), Failure> {
    let (_, chain) = a.chain.load()?;
    let (compiled, mut request) = Request::load(chain, &a.request)?;
    if a.closest {
        request = Request::Full(FullRequest {
            closest: true,
            ..request.to_full()
        });
    }
    let (chain, analysis) = (&compiled.chain, &compiled.analysis);
    if a.free_intervals && analysis.free.is_none() {
        return Err(Failure::Usage(format!(
            "--free-intervals: chain {} has no free joint",
            chain.label()
        )));
    }
    let solver = compiled.solver();
    if let Some(path) = &a.poses {
        let poses = poses::read(path)?;
        let mut progress = crate::progress::Progress::new(poses.len(), "poses");
        for (done, (line, target)) in poses.iter().enumerate() {
            let found = request.solve(&solver, chain.dof(), target)?;
            let tip_target = Frame::from_isometry(&request.tip_target(&target.to_isometry()));
            let report = PoseLine {
                line: *line,
                solutions: reports(chain, analysis, &tip_target, &found.solutions),
                truncated: found.truncated,
                nearest: found.nearest,
            };
            say!("{}", serde_json::to_string(&report).unwrap_or_default());
            progress.update(done + 1);
        }
        progress.finish();
        return Ok(());
    }
    let target = poses::parse("--pose", a.pose.as_deref().unwrap_or_default())?;
    let tip_target = Frame::from_isometry(&request.tip_target(&target.to_isometry()));
    let found = request.solve(&solver, chain.dof(), &target)?;
    let names: Vec<String> = chain.variables.iter().map(|v| v.name.clone()).collect();
    let task_rows = &analysis.task.rows[..analysis.task.count];
    let full = request.to_full();
    let report = IkReport {
        chain: Name(chain.label()),
        class: analysis.class_id(),
        dof: chain.dof(),
        free: analysis.free.map(|f| Free {
            joint: Name(names[f].clone()),
            value: match &request {
                Request::Plain { free } => *free,
                Request::Full(full) => match full.free {
                    FreeJoint::Value(v) => Some(v),
                    _ => None,
                },
            },
        }),
        free_intervals: match analysis.free {
            Some(_) if a.free_intervals => Some(
                with_dof!(
                    chain.dof(),
                    "free-joint intervals",
                    full.free_intervals(&solver, &target)
                )?
                .into_iter()
                .map(|(lo, hi)| [Num(lo), Num(hi)])
                .collect(),
            ),
            _ => None,
        },
        joints: output::names(&names),
        method: analysis.method(),
        truncated: found.truncated,
        nearest: found.nearest,
        solutions: reports(chain, analysis, &tip_target, &found.solutions),
        task: Components::of(task_rows),
        warnings: pose_task::outside(task_rows, chain, &tip_target),
    };
    output::print(&report, a.format.format)
}

/// Each solution with its errors against the tip target.
fn reports(
    chain: &Chain,
    analysis: &Analysis,
    tip_target: &Frame,
    solutions: &[(Vec<f64>, bool)],
) -> Vec<SolutionReport> {
    let matrix = tip_target.to_matrix();
    solutions
        .iter()
        .map(|(q, singular)| {
            let fk = kinc::eval::fk(chain, q).to_matrix();
            let (position_error, rotation_error) = analysis.task.residual(&matrix, &fk);
            SolutionReport {
                position_error: analysis
                    .task
                    .constrains_position()
                    .then_some(position_error),
                q: nums(q.iter().copied()),
                rotation_error: analysis
                    .task
                    .constrains_rotation()
                    .then_some(rotation_error),
                singular: *singular,
            }
        })
        .collect()
}

/// What `kinc ik` or `kinc path` was asked beyond the poses.
pub enum Request {
    /// Nothing: the solver as generated code runs it, with the free joint at this value.
    Plain { free: Option<f64> },
    /// Tool, base, limits, seed or a free-joint policy.
    Full(FullRequest),
}

/// A request of any number of joints, turned into a [`IkRequest`] once the number is known.
#[derive(Clone)]
pub struct FullRequest {
    tool: Option<nalgebra::Isometry3<f64>>,
    base: Option<nalgebra::Isometry3<f64>>,
    limits: Vec<(usize, f64, f64)>,
    seed: Option<Vec<f64>>,
    free: FreeJoint,
    closest: bool,
}

/// What one request found.
struct Found {
    /// The solutions with their singular flags.
    solutions: Vec<(Vec<f64>, bool)>,
    /// Whether more were found than kept.
    truncated: bool,
    /// Whether they solve the nearest reachable pose instead of an unreachable one.
    nearest: bool,
}

/// The most solutions one request reports (a sweep of a 7-DOF arm's free joint at 0.01 rad
/// gives about 5000).
const MAX_SOLUTIONS: usize = 8192;

impl Request {
    /// The chain compiled (with the `--free` joint given when asked) and the request.
    pub fn load(chain: Chain, a: &RequestArgs) -> Result<(CompiledChain, Request), Failure> {
        let (compiled, free) = compiled(chain, a.free.as_deref())?;
        let request = Request::parse(a, &compiled.chain, free)?;
        Ok((compiled, request))
    }

    /// The request as a full one (a plain request holds the free joint at its value).
    pub fn to_full(&self) -> FullRequest {
        match self {
            Request::Plain { free } => FullRequest {
                tool: None,
                base: None,
                limits: Vec::new(),
                seed: None,
                free: FreeJoint::Value(free.unwrap_or(0.0)),
                closest: false,
            },
            Request::Full(full) => full.clone(),
        }
    }

    fn parse(a: &RequestArgs, chain: &Chain, free: FreeSpec) -> Result<Request, Failure> {
        let plain = a.tool.is_none() && a.base.is_none() && a.limit.is_empty() && a.seed.is_none();
        let free = match free {
            FreeSpec::Value(v) if plain => return Ok(Request::Plain { free: v }),
            FreeSpec::Value(v) => FreeJoint::Value(v.unwrap_or(0.0)),
            FreeSpec::Policy(p) => p,
        };
        let frame = |flag: &str, text: &Option<String>| -> Result<_, Failure> {
            text.as_deref()
                .map(|t| poses::parse(flag, t).map(|f| f.to_isometry()))
                .transpose()
        };
        let limits = a
            .limit
            .iter()
            .map(|spec| limit(chain, spec))
            .collect::<Result<Vec<_>, _>>()?;
        let seed = a
            .seed
            .as_deref()
            .map(|text| {
                args::configuration(chain, text)
                    .map_err(|_| Failure::Usage(format!("--seed needs {} values", chain.dof())))
            })
            .transpose()?;
        Ok(Request::Full(FullRequest {
            tool: frame("--tool", &a.tool)?,
            base: frame("--base", &a.base)?,
            limits,
            seed,
            free,
            closest: false,
        }))
    }

    /// The solutions for `target` (and whether more were found than kept).
    fn solve(
        &self,
        solver: &kinc::ik::Solver<'_>,
        dof: usize,
        target: &Frame,
    ) -> Result<Found, Failure> {
        match self {
            Request::Plain { free } => Ok(Found {
                solutions: solver
                    .solve(target, *free)
                    .into_iter()
                    .map(|s| (s.q, s.singular))
                    .collect(),
                truncated: false,
                nearest: false,
            }),
            Request::Full(full) => full.solve(solver, dof, target),
        }
    }

    /// The tip pose that puts the tool at `pose`.
    fn tip_target(&self, pose: &nalgebra::Isometry3<f64>) -> nalgebra::Isometry3<f64> {
        match self {
            Request::Plain { .. } => *pose,
            // The frames do not depend on the number of joints.
            Request::Full(full) => full.request::<0>().tip_target(pose),
        }
    }
}

impl FullRequest {
    /// The request for a chain of `N` joints.
    pub fn request<const N: usize>(&self) -> IkRequest<N> {
        let mut request = IkRequest::new().free(self.free);
        request.tool = self.tool;
        request.base = self.base;
        for &(joint, lo, hi) in &self.limits {
            request = request.limit(joint, lo, hi);
        }
        if let Some(seed) = &self.seed {
            request = request.seed(std::array::from_fn(|i| seed[i]));
        }
        if self.closest {
            request = request.closest();
        }
        request
    }

    /// The solutions (and whether they were cut at [`MAX_SOLUTIONS`]).
    fn solve(
        &self,
        solver: &kinc::ik::Solver<'_>,
        dof: usize,
        target: &Frame,
    ) -> Result<Found, Failure> {
        with_dof!(
            dof,
            "--tool, --base, --limit, --seed, --closest and free-joint policies",
            self.solve_n(solver, target)
        )
    }

    fn solve_n<const N: usize>(&self, solver: &kinc::ik::Solver<'_>, target: &Frame) -> Found {
        let Some(chain) = kinc::ik::Interpreted::<N>::new(solver) else {
            return Found {
                solutions: Vec::new(),
                truncated: false,
                nearest: false,
            };
        };
        // Only a sweep gives more solutions than one free-joint value can.
        if matches!(self.free, FreeJoint::Sweep(_)) {
            self.solve_into(
                &chain,
                target,
                &mut Box::new(Solutions::<N, MAX_SOLUTIONS>::new()),
            )
        } else {
            self.solve_into(&chain, target, &mut Solutions::<N, 64>::new())
        }
    }

    /// The free joint's intervals of solvable values (see [`IkRequest::free_intervals_on`]).
    fn free_intervals<const N: usize>(
        &self,
        solver: &kinc::ik::Solver<'_>,
        target: &Frame,
    ) -> Vec<(f64, f64)> {
        let Some(chain) = kinc::ik::Interpreted::<N>::new(solver) else {
            return Vec::new();
        };
        let mut intervals = [(0.0, 0.0); 64];
        let count =
            self.request::<N>()
                .free_intervals_on(&chain, &target.to_isometry(), &mut intervals);
        intervals[..count].to_vec()
    }

    fn solve_into<const N: usize, const CAP: usize>(
        &self,
        chain: &kinc::ik::Interpreted<'_, '_, N>,
        target: &Frame,
        out: &mut Solutions<N, CAP>,
    ) -> Found {
        let reach = self
            .request::<N>()
            .solve_on(chain, &target.to_isometry(), out);
        Found {
            solutions: out.iter().map(|(q, s)| (q.to_vec(), s)).collect(),
            truncated: out.truncated(),
            nearest: reach == Reach::Nearest,
        }
    }
}

/// `JOINT=LO:HI` as (joint index, lower, upper).
fn limit(chain: &Chain, spec: &str) -> Result<(usize, f64, f64), Failure> {
    let usage = || Failure::Usage(format!("--limit expects JOINT=LO:HI, got `{spec}`"));
    let (name, range) = spec.split_once('=').ok_or_else(usage)?;
    let (lo, hi) = range.split_once(':').ok_or_else(usage)?;
    let value = |t: &str| {
        args::expression(t.trim()).map_err(|e| Failure::Usage(format!("--limit {spec}: {e}")))
    };
    let (lo, hi) = (value(lo)?, value(hi)?);
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return Err(Failure::Usage(format!(
            "--limit {spec}: the lower limit is above the upper"
        )));
    }
    Ok((joint_index(chain, "--limit", name)?, lo, hi))
}

/// The index of the chain variable `name`.
fn joint_index(chain: &Chain, flag: &str, name: &str) -> Result<usize, Failure> {
    chain
        .variables
        .iter()
        .position(|v| v.name == name.trim())
        .ok_or_else(|| {
            let names: Vec<&str> = chain.variables.iter().map(|v| v.name.as_str()).collect();
            Failure::Usage(format!(
                "{flag}: chain {} has no joint `{}` (joints: {})",
                chain.label(),
                name.trim(),
                names.join(", ")
            ))
        })
}

impl fmt::Display for IkReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "chain   {} ({} DOF): {}",
            self.chain,
            self.dof,
            output::joined(&self.joints, ", ")
        )?;
        writeln!(f, "ik      {} ({})", self.class, self.method)?;
        writeln!(f, "task    {}", self.task.summary())?;
        for warning in &self.warnings {
            writeln!(f, "warning: {}", kinc::escape::line(warning))?;
        }
        if let Some(Free {
            joint,
            value: Some(value),
        }) = &self.free
        {
            writeln!(f, "free    {joint} = {}", text(*value))?;
        }
        if let (Some(Free { joint, .. }), Some(intervals)) = (&self.free, &self.free_intervals) {
            let shown: Vec<String> = intervals
                .iter()
                .map(|[lo, hi]| format!("[{}, {}]", text(lo.0), text(hi.0)))
                .collect();
            match shown.is_empty() {
                true => writeln!(f, "        {joint}: no value reaches the pose")?,
                false => writeln!(
                    f,
                    "        {joint} reaches the pose in {}",
                    shown.join(", ")
                )?,
            }
        }
        if self.truncated {
            writeln!(
                f,
                "(more solutions than the {MAX_SOLUTIONS} shown: use a larger sweep step)"
            )?;
        }
        if self.solutions.is_empty() {
            writeln!(
                f,
                "no solution: the pose is out of reach (or outside the joint limits)"
            )?;
        }
        if self.nearest {
            writeln!(
                f,
                "the pose is out of reach: these solve the nearest pose the chain reaches (their errors say how far it is)"
            )?;
        }
        for (i, s) in self.solutions.iter().enumerate() {
            let flag = if s.singular { "  singular" } else { "" };
            let error = match (s.position_error, s.rotation_error) {
                (Some(p), Some(r)) => format!("{p:.1e} m {r:.1e} rad"),
                (Some(p), None) => format!("{p:.1e} m (orientation free)"),
                (None, Some(r)) => format!("{r:.1e} rad (position free)"),
                (None, None) => "none (nothing constrained)".to_string(),
            };
            writeln!(f, "{:>3}  {}  error {error}{flag}", i + 1, text_nums(&s.q))?;
        }
        Ok(())
    }
}

/// What `--free` asked: a value (or none: the free joint at its zero configuration value), or
/// a policy.
enum FreeSpec {
    Value(Option<f64>),
    Policy(FreeJoint),
}

/// `VALUE`, `nearest` or `sweep:STEP`.
fn free_policy(text: &str) -> Result<FreeSpec, Failure> {
    let text = text.trim();
    if text == "nearest" {
        return Ok(FreeSpec::Policy(FreeJoint::Nearest));
    }
    if let Some(step) = text.strip_prefix("sweep:") {
        let step =
            args::expression(step.trim()).map_err(|e| Failure::Usage(format!("--free: {e}")))?;
        if !(step > 0.0 && step.is_finite()) {
            return Err(Failure::Usage(format!(
                "--free sweep:STEP needs a positive step, got {step}"
            )));
        }
        return Ok(FreeSpec::Policy(FreeJoint::Sweep(step)));
    }
    let value = args::expression(text).map_err(|e| Failure::Usage(format!("--free: {e}")))?;
    Ok(FreeSpec::Value(Some(value)))
}

/// The chain with its analysis, with the `--free` joint given when asked.
fn compiled(chain: Chain, free: Option<&str>) -> Result<(CompiledChain, FreeSpec), Failure> {
    let Some(spec) = free else {
        let compiled = CompiledChain::new(chain);
        // Without --free, a free joint sits at 0 (or its nearest limit).
        let value = (compiled.analysis.free).map(|f| args::zero_configuration(&compiled.chain)[f]);
        return Ok((compiled, FreeSpec::Value(value)));
    };
    let Some((name, policy)) = spec.split_once('=') else {
        // No joint named: the chain's own free joint.
        let compiled = CompiledChain::new(chain);
        if compiled.analysis.free.is_none() {
            return Err(Failure::Usage(format!(
                "--free: chain {} has no free joint; name one as JOINT=VALUE",
                compiled.chain.label()
            )));
        }
        return Ok((compiled, free_policy(spec)?));
    };
    let policy = free_policy(policy)?;
    let index = joint_index(&chain, "--free", name)?;
    let label = chain.label();
    let compiled = CompiledChain::with_free(chain, index).map_err(|e| {
        Failure::Usage(format!(
            "--free: `{}` cannot be given for chain {label}: {e}",
            name.trim()
        ))
    })?;
    Ok((compiled, policy))
}
