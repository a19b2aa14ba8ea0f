//! Writes `docs/BENCHMARKS.md` from the last benchmark run.
//!
//! Reads criterion's medians (`target/criterion/**/new/estimates.json`) and the run file of
//! `cargo bench -p kinc-bench`, counts the generated lines of every shipped robot, times the
//! generation of all of them, and times the build of the tests crate.
//!
//! ```text
//! cargo run -p kinc-bench --release --bin report [-- --skip-compile-time] [--out FILE]
//! ```
//!
//! `--skip-compile-time` reuses the last measured compile time (it rebuilds the tests crate
//! in its own target directory, which takes a while).

use kinc_bench::ik::IkAccuracy;
use kinc_bench::robots::{self, FK_ROBOTS, IK_ROBOTS, IkClass};
use kinc_bench::run::{
    self, EVAL, FLOOR, GENERATED, GROUP_BATCH, GROUP_FK, GROUP_IK, GROUP_JACOBIAN, IK_GEO,
    IK_SOLVERS, K, OPW,
};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The per-call medians criterion measured, by (group, function, robot), in nanoseconds.
#[derive(Debug, Default)]
struct Timings(BTreeMap<(String, String, String), f64>);

impl Timings {
    /// Every `new/benchmark.json` under criterion's directory with its `estimates.json`.
    fn read(dir: &Path) -> Timings {
        let mut timings = Timings::default();
        let mut stack = vec![dir.to_path_buf()];
        while let Some(dir) = stack.pop() {
            let Ok(entries) = std::fs::read_dir(&dir) else {
                continue;
            };
            for entry in entries.flatten() {
                let path = entry.path();
                if path.is_dir() {
                    stack.push(path);
                } else if path.file_name().is_some_and(|n| n == "benchmark.json")
                    && dir.file_name().is_some_and(|n| n == "new")
                    && let Some((key, median)) = read_benchmark(&dir)
                {
                    timings.0.insert(key, median);
                }
            }
        }
        timings
    }

    /// The median of one benchmark (ns).
    fn get(&self, group: &str, function: &str, robot: &str) -> Option<f64> {
        self.0
            .get(&(group.to_string(), function.to_string(), robot.to_string()))
            .copied()
    }
}

/// The id and median of the benchmark whose `new/` folder is `dir`.
fn read_benchmark(dir: &Path) -> Option<((String, String, String), f64)> {
    let id: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("benchmark.json")).ok()?).ok()?;
    let estimates: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("estimates.json")).ok()?).ok()?;
    let text = |key: &str| id.get(key)?.as_str().map(str::to_string);
    let median = estimates.get("median")?.get("point_estimate")?.as_f64()?;
    Some((
        (text("group_id")?, text("function_id")?, text("value_str")?),
        median,
    ))
}

/// A duration in nanoseconds, with a unit that keeps three significant digits.
fn time(ns: f64) -> String {
    if ns < 1e3 {
        format!("{ns:.1} ns")
    } else if ns < 1e6 {
        format!("{:.2} µs", ns / 1e3)
    } else if ns < 1e9 {
        format!("{:.2} ms", ns / 1e6)
    } else {
        format!("{:.2} s", ns / 1e9)
    }
}

/// A ratio, as `4.21×`.
fn ratio(x: f64) -> String {
    if x >= 100.0 {
        format!("{x:.0}×")
    } else if x >= 10.0 {
        format!("{x:.1}×")
    } else {
        format!("{x:.2}×")
    }
}

/// A time or a dash.
fn time_or_dash(ns: Option<f64>) -> String {
    ns.map_or_else(|| "—".to_string(), time)
}

/// A ratio of two optional times, or a dash.
fn ratio_or_dash(num: Option<f64>, den: Option<f64>) -> String {
    match (num, den) {
        (Some(a), Some(b)) if b > 0.0 => ratio(a / b),
        _ => "—".to_string(),
    }
}

/// An error in scientific notation.
fn error(x: f64) -> String {
    if x == 0.0 {
        "0".to_string()
    } else if x.is_finite() {
        format!("{x:.1e}")
    } else {
        "∞".to_string()
    }
}

/// "**met**" or "**not met**".
fn verdict(met: bool) -> &'static str {
    if met { "**met**" } else { "**not met**" }
}

/// Lines of generated code per shipped robot file, and the time to generate them all.
struct Generation {
    /// `(file, chains, lines)`, sorted by file.
    files: Vec<(String, usize, usize)>,
    /// Median time to load and generate every file once (s).
    seconds: f64,
    /// How many timed repetitions the median is of.
    repetitions: usize,
}

/// Loads and generates every file in `robots/`, as `kinc-build` does (without writing).
fn generation() -> Generation {
    let dir = robots::workspace_root().join("robots");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    paths.retain(|p| {
        matches!(
            p.extension().and_then(|e| e.to_str()),
            Some("yaml" | "urdf")
        )
    });
    paths.sort();
    let generate_all = || -> Vec<(String, usize, usize)> {
        paths
            .iter()
            .filter_map(|path| {
                let model = kinc::front::load(path).model?;
                let name = path.file_name()?.to_str()?.to_string();
                let selection = kinc::compile::Selection::Principal;
                let generated =
                    kinc::generate(&model, &format!("robots/{name}"), &selection).ok()?;
                Some((name, generated.chains.len(), generated.code.lines().count()))
            })
            .collect()
    };
    let files = generate_all();
    let repetitions = 5;
    let mut times: Vec<f64> = (0..repetitions)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(generate_all());
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    Generation {
        files,
        seconds: times[repetitions / 2],
        repetitions,
    }
}

/// The commands that measure the tests crate's compile time, in its own target directory so
/// that the shared one is left alone.
const COMPILE_TARGET: &str = "target/kinc-bench-compile";

/// The compile-time figure: seconds, when, and how.
fn compile_time(skip: bool) -> Option<Value> {
    let saved = run::criterion_dir().join("kinc-bench-compile.json");
    if skip {
        return serde_json::from_str(&std::fs::read_to_string(&saved).ok()?).ok();
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let root = robots::workspace_root();
    let cargo_run = |args: &[&str]| -> Result<f64, String> {
        let start = Instant::now();
        let status = std::process::Command::new(&cargo)
            .args(args)
            .current_dir(&root)
            .env_remove("CARGO_TARGET_DIR")
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        if status.success() {
            Ok(start.elapsed().as_secs_f64())
        } else {
            Err(format!("`cargo {}` failed: {status}", args.join(" ")))
        }
    };
    let build = [
        "build",
        "-p",
        "kinc-tests",
        "--tests",
        "--target-dir",
        COMPILE_TARGET,
    ];
    let clean = ["clean", "-p", "kinc-tests", "--target-dir", COMPILE_TARGET];
    eprintln!("report: building kinc-tests once to warm its dependencies");
    let measured = cargo_run(&build)
        .and_then(|_| cargo_run(&clean))
        .and_then(|_| {
            eprintln!("report: timing the build of kinc-tests");
            cargo_run(&build)
        });
    let value = match measured {
        Ok(seconds) => json!({
            "seconds": seconds,
            "date": run::command_output("date", &["-u", "+%Y-%m-%d %H:%M UTC"]),
            "load_end": run::load_average(),
        }),
        Err(e) => {
            eprintln!("report: compile time not measured: {e}");
            return None;
        }
    };
    let _ = std::fs::create_dir_all(run::criterion_dir())
        .and_then(|()| std::fs::write(&saved, format!("{value:#}\n")));
    Some(value)
}

/// IK accuracy from the run file: robot → solver → figures.
fn accuracy(run_info: &Value, robot: &str, solver: &str) -> Option<IkAccuracy> {
    IkAccuracy::from_json(run_info.get("ik_accuracy")?.get(robot)?.get(solver)?)
}

/// The markdown report.
fn report(
    timings: &Timings,
    run_info: &Value,
    generation: &Generation,
    compile: Option<&Value>,
) -> String {
    let mut md = String::new();
    let cpus = run_info
        .get("logical_cpus")
        .and_then(Value::as_u64)
        .unwrap_or(0);
    let cpu = run_info
        .get("cpu")
        .and_then(Value::as_str)
        .unwrap_or("unknown CPU");
    let date = run_info
        .get("date")
        .and_then(Value::as_str)
        .unwrap_or("unknown date");
    let rustc = run_info
        .get("rustc")
        .and_then(Value::as_str)
        .unwrap_or("unknown rustc");
    let load = |key: &str| -> String {
        run_info
            .get(key)
            .and_then(Value::as_array)
            .map(|a| {
                a.iter()
                    .filter_map(Value::as_f64)
                    .map(|x| format!("{x:.2}"))
                    .collect::<Vec<_>>()
                    .join(" / ")
            })
            .unwrap_or_else(|| "unknown".to_string())
    };
    let others = run_info.get("others_load").and_then(Value::as_f64);
    let features: Vec<&str> = run_info
        .get("features")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let ik_geo_on = features.contains(&"ik-geo");
    let feature_flag = if ik_geo_on { " --features ik-geo" } else { "" };
    let busy = others.is_none_or(|x| x > 0.25);

    let _ = writeln!(md, "# Benchmarks\n");
    let _ = writeln!(
        md,
        "<!-- Written by `cargo run -p kinc-bench --release --bin report` from the last \
         `cargo bench -p kinc-bench` run. Do not edit by hand: change benches/ and rerun. -->\n"
    );
    if busy {
        let _ = writeln!(
            md,
            "> **Preliminary run.** Other processes kept the machine busy while this ran \
             ({} CPUs' worth of other work on average, on {cpus} logical CPUs; load average \
             1/5/15 min {} at the start, {} at the end). The figures below are noisy: they show \
             orders of magnitude, not final numbers; ratios between libraries measured in the \
             same run are steadier than the absolute times. Rerun on an idle machine before \
             quoting them.\n",
            others.map_or_else(|| "an unknown amount".to_string(), |x| format!("{x:.2}")),
            load("load_start"),
            load("load_end"),
        );
    }
    let _ = writeln!(md, "## How this was measured\n");
    let _ = writeln!(md, "* Date: {date}");
    let _ = writeln!(
        md,
        "* CPU: {cpu} ({cpus} logical CPUs, from `/proc/cpuinfo`)"
    );
    let _ = writeln!(md, "* Compiler: {rustc}; `cargo bench` profile (release)");
    let _ = writeln!(
        md,
        "* Machine load: 1/5/15-min load average {} at the start and {} at the end; other \
         processes' CPU use during the run: {} CPUs (from `/proc/stat`, the benchmark's own \
         time subtracted)",
        load("load_start"),
        load("load_end"),
        others.map_or_else(|| "unknown".to_string(), |x| format!("{x:.2}"))
    );
    let _ = writeln!(md, "* Commands, from the workspace root:\n");
    let _ = writeln!(md, "  ```sh");
    let _ = writeln!(
        md,
        "  cargo test -p kinc-bench{feature_flag}      # every peer checked against kinc first"
    );
    let bench_args: Vec<&str> = run_info
        .get("args")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .filter_map(Value::as_str)
                .filter(|a| *a != "--bench")
                .collect()
        })
        .unwrap_or_default();
    let bench_args = if bench_args.is_empty() {
        String::new()
    } else {
        format!(" -- {}", bench_args.join(" "))
    };
    let _ = writeln!(md, "  cargo bench -p kinc-bench{feature_flag}{bench_args}");
    let _ = writeln!(
        md,
        "  cargo run -p kinc-bench --release{feature_flag} --bin report"
    );
    let _ = writeln!(md, "  ```\n");
    let _ = writeln!(
        md,
        "  The report also times the tests crate's build, in its own target directory \
         (`{COMPILE_TARGET}`, dependencies built first, untimed); `-- --skip-compile-time` reuses \
         the last measurement."
    );
    let _ = writeln!(
        md,
        "* Method: criterion 0.8, {} s warm-up and {} s of measurement per benchmark, 100 \
         samples (unless the arguments to `cargo bench` above say otherwise); every figure is \
         criterion's median time per call. Each robot has {} seeded \
         random configurations within its joint limits (SplitMix64, `benches/src/inputs.rs`); \
         every library gets the same ones, cycled one per call, through `black_box`, and each \
         result goes through `black_box`. Conversions between libraries' types are done before \
         timing. IK poses are the generated FK of those configurations, so every pose is \
         reachable.",
        run_info
            .get("warm_up_s")
            .and_then(Value::as_u64)
            .unwrap_or(1),
        run_info
            .get("measurement_s")
            .and_then(Value::as_u64)
            .unwrap_or(3),
        run_info
            .get("inputs")
            .and_then(Value::as_u64)
            .unwrap_or(1024),
    );
    let _ = writeln!(
        md,
        "* Peers: `k` 0.32, `rs-opw-kinematics` 3 (`default-features = false`){}.\n",
        if ik_geo_on {
            ", `ik-geo` 0.1 (feature `ik-geo`)"
        } else {
            "; `ik-geo` 0.1 was **not** built in this run (feature `ik-geo` off, see below)"
        }
    );

    // Targets.
    let fk = |f: &str, r: &str| timings.get(GROUP_FK, f, r);
    let jac = |f: &str, r: &str| timings.get(GROUP_JACOBIAN, f, r);
    let batch_per_config = |r: &str| {
        let n = run_info
            .get("inputs")
            .and_then(Value::as_u64)
            .unwrap_or(1024) as f64;
        timings.get(GROUP_BATCH, GENERATED, r).map(|t| t / n)
    };
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(md, "| target | measured | status |");
    let _ = writeln!(md, "|---|---|---|");
    let target_row = |md: &mut String, what: &str, figure: Option<(String, bool)>| {
        let (measured, status) = match figure {
            Some((m, met)) => (m, verdict(met).to_string()),
            None => (
                "not measured".to_string(),
                "**not met** (not measured)".to_string(),
            ),
        };
        let _ = writeln!(md, "| {what} | {measured} | {status} |");
    };
    target_row(
        &mut md,
        "6R tip FK ≥ 4× faster than `k` (UR5e)",
        fk(K, "ur5e").zip(fk(GENERATED, "ur5e")).map(|(k, g)| {
            (
                format!("{} vs {}: {}", time(g), time(k), ratio(k / g)),
                k / g >= 4.0,
            )
        }),
    );
    target_row(
        &mut md,
        "6R tip FK within 1.3× of its own `sin_cos` calls (UR5e)",
        fk(FLOOR, "ur5e").zip(fk(GENERATED, "ur5e")).map(|(f, g)| {
            (
                format!("{} vs {} floor: {}", time(g), time(f), ratio(g / f)),
                g / f <= 1.3,
            )
        }),
    );
    target_row(
        &mut md,
        "6×6 Jacobian ≥ 10× faster than `k` (UR5e)",
        jac(K, "ur5e").zip(jac(GENERATED, "ur5e")).map(|(k, g)| {
            (
                format!("{} vs {}: {}", time(g), time(k), ratio(k / g)),
                k / g >= 10.0,
            )
        }),
    );
    for (label, _) in FK_ROBOTS {
        target_row(
            &mut md,
            &format!("batch FK cheaper per configuration than single FK ({label})"),
            batch_per_config(label)
                .zip(fk(GENERATED, label))
                .map(|(b, s)| {
                    (
                        format!("{} per configuration vs {} single", time(b), time(s)),
                        b < s,
                    )
                }),
        );
    }
    for class in [
        IkClass::SphericalWrist,
        IkClass::UrClass,
        IkClass::OffsetWrist,
    ] {
        let (target, speedup_target) = (class.latency_target_ns(), class.speedup_target());
        let mut latency = Vec::new();
        let mut speedup = Vec::new();
        let mut all_latency = true;
        let mut all_speedup = true;
        for (label, _, _) in IK_ROBOTS.iter().filter(|r| r.2 == class) {
            let ours = timings.get(GROUP_IK, GENERATED, label);
            let peer = fastest_peer(timings, label);
            match ours {
                Some(t) => {
                    latency.push(format!("{label} {}", time(t)));
                    all_latency &= t <= target;
                }
                None => {
                    latency.push(format!("{label} —"));
                    all_latency = false;
                }
            }
            match (ours, peer) {
                (Some(t), Some((name, p))) => {
                    speedup.push(format!("{label}: {} vs `{name}` {}", ratio(p / t), time(p)));
                    all_speedup &= p / t >= speedup_target;
                }
                (None, Some((name, p))) => {
                    speedup.push(format!(
                        "{label}: fastest peer `{name}` {} (so kinc needs ≤ {})",
                        time(p),
                        time((p / speedup_target).min(target))
                    ));
                    all_speedup = false;
                }
                (_, None) => {
                    speedup.push(format!("{label}: no all-solution peer measured"));
                    all_speedup = false;
                }
            }
        }
        let pending = timings
            .0
            .keys()
            .all(|(g, f, _)| !(g == GROUP_IK && f == GENERATED));
        let suffix = if pending {
            " (kinc's IK was not measured)"
        } else {
            ""
        };
        let _ = writeln!(
            md,
            "| all-solution IK, {}: ≤ {} median | {} | {}{suffix} |",
            class.describe(),
            time(target),
            latency.join("; "),
            verdict(all_latency)
        );
        let _ = writeln!(
            md,
            "| all-solution IK, {}: ≥ {speedup_target}× as fast as the fastest all-solution peer | {} | {}{suffix} |",
            class.describe(),
            speedup.join("; "),
            verdict(all_speedup)
        );
    }
    let _ = writeln!(md);

    // FK.
    let _ = writeln!(md, "## Forward kinematics (tip pose)\n");
    let _ = writeln!(
        md,
        "`sin_cos floor`: exactly the `sin_cos` calls of the chain's generated FK (one per \
         joint, checked by a test), nothing else. `kinc generated`: the generated \
         `fk_matrix`. `kinc eval`: `kinc::eval::fk`, the numeric oracle. `k 0.32`: \
         `set_joint_positions_unchecked` + `update_transforms`, tip taken.\n"
    );
    let _ = writeln!(
        md,
        "| robot | DOF | {FLOOR} | {GENERATED} | {EVAL} | {K} | generated / floor | eval / generated | k / generated |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|");
    for (label, file) in FK_ROBOTS {
        let dof = robots::chain(file).dof();
        let g = fk(GENERATED, label);
        let _ = writeln!(
            md,
            "| {label} | {dof} | {} | {} | {} | {} | {} | {} | {} |",
            time_or_dash(fk(FLOOR, label)),
            time_or_dash(g),
            time_or_dash(fk(EVAL, label)),
            time_or_dash(fk(K, label)),
            ratio_or_dash(g, fk(FLOOR, label)),
            ratio_or_dash(fk(EVAL, label), g),
            ratio_or_dash(fk(K, label), g),
        );
    }
    let _ = writeln!(md);

    // Jacobian.
    let _ = writeln!(md, "## Jacobian (6×n geometric)\n");
    let _ = writeln!(
        md,
        "`kinc generated`: the generated `jacobian` (a stack-allocated `SMatrix`). `kinc eval`: \
         `kinc::eval::jacobian` (heap `DMatrix`). `k 0.32`: `set_joint_positions_unchecked` + \
         `k::jacobian` (heap `DMatrix`).\n"
    );
    let _ = writeln!(
        md,
        "| robot | {GENERATED} | {EVAL} | {K} | eval / generated | k / generated |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    for (label, _) in FK_ROBOTS {
        let g = jac(GENERATED, label);
        let _ = writeln!(
            md,
            "| {label} | {} | {} | {} | {} | {} |",
            time_or_dash(g),
            time_or_dash(jac(EVAL, label)),
            time_or_dash(jac(K, label)),
            ratio_or_dash(jac(EVAL, label), g),
            ratio_or_dash(jac(K, label), g),
        );
    }
    let _ = writeln!(md);

    // Batch FK.
    let n = run_info
        .get("inputs")
        .and_then(Value::as_u64)
        .unwrap_or(1024);
    let _ = writeln!(md, "## Batch FK\n");
    let _ = writeln!(
        md,
        "The generated `fk_batch` over all {n} configurations into a preallocated buffer, \
         against the single-call `fk_matrix` median above.\n"
    );
    let _ = writeln!(
        md,
        "| robot | batch of {n} | per configuration | single FK | single / per configuration |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|");
    for (label, _) in FK_ROBOTS {
        let per = batch_per_config(label);
        let _ = writeln!(
            md,
            "| {label} | {} | {} | {} | {} |",
            time_or_dash(timings.get(GROUP_BATCH, GENERATED, label)),
            time_or_dash(per),
            time_or_dash(fk(GENERATED, label)),
            ratio_or_dash(fk(GENERATED, label), per),
        );
    }
    let _ = writeln!(md);

    // IK.
    let _ = writeln!(md, "## Inverse kinematics\n");
    let _ = writeln!(
        md,
        "`kinc generated` is the generated `ik_matrix`: every distinct solution within the \
         joint limits, checked on the exact model (so it may return fewer solutions than a \
         solver that ignores the limits; its time includes that check). Every solution is put \
         through the generated FK and compared with the target pose: the error columns are the \
         worst over all {n} poses and all their solutions. \"source q recovered\" counts the \
         poses whose source configuration is among the solutions (up to 2π per joint, within \
         {} rad). `rs-opw-kinematics` and `ik-geo` return all solutions (without joint limits; `ik-geo`'s least-squares approximations are left out \
         of the counts and errors). `k`'s `JacobianIkSolver` is a local solver: it returns at \
         most one solution, from a seed {} rad per joint (uniform) away from the source \
         configuration, with tolerance 1e-6 m / 1e-6 rad, gain 0.5 and at most 100 \
         iterations; its \"mean solutions\" is its convergence rate.\n",
        kinc_bench::ik::RECOVERED_TOLERANCE,
        run::K_IK_SEED_RADIUS
    );
    let classes: Vec<String> = IK_ROBOTS
        .iter()
        .map(|(label, _, _)| format!("{label} `{}`", robots::kinc_ik_class(label)))
        .collect();
    let _ = writeln!(md, "kinc's IK classes: {}.\n", classes.join(", "));
    let _ = writeln!(
        md,
        "| robot | class | solver | median | vs fastest all-solution peer | mean solutions | poses with none | source q recovered | max position error (m) | max orientation error (rad) |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|");
    for (label, _, class) in IK_ROBOTS {
        let fastest = fastest_peer(timings, label);
        for (solver, _) in IK_SOLVERS {
            let median = timings.get(GROUP_IK, solver, label);
            let stats = accuracy(run_info, label, solver);
            let applies = match solver {
                OPW => kinc_bench::opw_peer::Opw::for_robot(label).is_some(),
                IK_GEO => matches!(label, "ur5" | "irb6640" | "xarm6"),
                _ => true,
            };
            if !applies {
                continue;
            }
            let (median_text, versus) = match (median, solver) {
                (None, GENERATED) => ("not measured".to_string(), "—".to_string()),
                (None, IK_GEO) if !ik_geo_on => (
                    "not built (feature `ik-geo` off)".to_string(),
                    "—".to_string(),
                ),
                (None, _) => ("not measured".to_string(), "—".to_string()),
                (Some(t), _) => (
                    time(t),
                    fastest.map_or_else(
                        || "—".to_string(),
                        |(_, p)| format!("{} as fast", ratio(p / t)),
                    ),
                ),
            };
            let (mean, none, recovered, pos, rot) = match stats {
                Some(s) => (
                    format!("{:.2}", s.mean_solutions()),
                    format!("{}", s.failures),
                    format!("{} / {}", s.recovered, s.poses),
                    error(s.max_position_error),
                    error(s.max_rotation_error),
                ),
                None => Default::default(),
            };
            let _ = writeln!(
                md,
                "| {label} | {} | {solver} | {median_text} | {versus} | {mean} | {none} | {recovered} | {pos} | {rot} |",
                class.describe()
            );
        }
    }
    let _ = writeln!(md);

    // Code generation.
    let _ = writeln!(md, "## Code generation\n");
    let total: usize = generation.files.iter().map(|f| f.2).sum();
    let _ = writeln!(
        md,
        "Generating every shipped robot (all {} files in `robots/`: load, validate, build the \
         principal chains, generate and format with prettyplease; nothing written) takes \
         **{:.1} ms** (median of {} runs, release build of the report). They generate {total} \
         lines in all.\n",
        generation.files.len(),
        generation.seconds * 1e3,
        generation.repetitions
    );
    match compile {
        Some(c) => {
            let _ = writeln!(
                md,
                "The tests crate (`kinc-tests`, which compiles every shipped robot through \
                 `kinc-build` and links the integration tests) builds in **{:.1} s** (debug \
                 profile, dependencies already built; measured {}{}):\n",
                c.get("seconds").and_then(Value::as_f64).unwrap_or(f64::NAN),
                c.get("date")
                    .and_then(Value::as_str)
                    .unwrap_or("at an unknown date"),
                if busy {
                    ", on the same busy machine"
                } else {
                    ""
                },
            );
        }
        None => {
            let _ = writeln!(
                md,
                "The tests crate's compile time was not measured in this run. It is measured \
                 with:\n"
            );
        }
    }
    let _ = writeln!(md, "```sh");
    let _ = writeln!(
        md,
        "cargo build -p kinc-tests --tests --target-dir {COMPILE_TARGET}   # dependencies, untimed"
    );
    let _ = writeln!(
        md,
        "cargo clean -p kinc-tests --target-dir {COMPILE_TARGET}"
    );
    let _ = writeln!(
        md,
        "time cargo build -p kinc-tests --tests --target-dir {COMPILE_TARGET}"
    );
    let _ = writeln!(md, "```\n");
    let _ = writeln!(md, "| robot file | chains | generated lines |");
    let _ = writeln!(md, "|---|---|---|");
    for (file, chains, lines) in &generation.files {
        let _ = writeln!(md, "| {file} | {chains} | {lines} |");
    }
    let _ = writeln!(md, "| **all** | | **{total}** |\n");

    md.push_str(PEERS);
    md.push_str(KINC_IK);
    md
}

/// The fastest all-solution peer (not kinc) measured on a robot: name and median.
fn fastest_peer(timings: &Timings, robot: &str) -> Option<(&'static str, f64)> {
    IK_SOLVERS
        .iter()
        .filter(|(name, all)| *all && *name != GENERATED)
        .filter_map(|(name, _)| timings.get(GROUP_IK, name, robot).map(|t| (*name, t)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// How the peers are set up, and how to enable `ik-geo`.
const PEERS: &str = r#"## The peers and how they are set up

Every peer is checked against kinc before it is timed (`cargo test -p kinc-bench`,
`benches/tests/peers.rs`): on 256 of the benchmark configurations per robot, its FK (and for
`k` its Jacobian) must equal the generated code's to 1e-12 (`k`) or 1e-9 (the IK peers), and
the IK peers' solutions must reach their poses (except IK-Geo's search on the xArm 6, below).

* **`k` 0.32** (`benches/src/k_peer.rs`). The `k::SerialChain` is built node by node from
  kinc's chain: each moving segment becomes a `k::NodeBuilder` node whose origin is the
  constant transform since the previous joint and whose axis is the joint's, and the tip is a
  fixed node. `k` pins nalgebra 0.30, so values cross between it and the workspace's nalgebra
  0.35 as plain arrays. FK is `set_joint_positions_unchecked` + `update_transforms`, Jacobian
  `k::jacobian`, IK `JacobianIkSolver::solve`. No joint limits are set on the `k` chain.
* **`rs-opw-kinematics` 3** (`default-features = false`; `benches/src/opw_peer.rs`). The
  IRB 2400 and KR 6 R900-2 parameter sets are typed in from the OPW table of
  `robot-parameters.md` (a1, a2, b, c1–c4, offsets, sign corrections), with no joint
  constraints, so `inverse` returns every solution. Its FK equals the generated FK of
  `robots/irb2400.yaml` and `robots/kr6r900_2.yaml` (the R900-2 row, whose OPW set
  kuka_experimental publishes), so its IK is timed on the same robots. Poses are converted to
  its `glam` types before timing.
* **`ik-geo` 0.1** (feature `ik-geo`; `benches/src/ikgeo_peer.rs`). The robot is given to
  IK-Geo as a product of exponentials read off kinc's chain at q = 0 (joint axes and the
  vectors between consecutive joint origins, in the base frame), not the crate's own
  hard-coded UR5 and IRB 6640, whose numbers differ from ours; the tool's rotation at q = 0 is
  taken off each target before timing. Solver families: `three_parallel_two_intersecting`
  (UR5), `spherical_two_parallel` (IRB 6640), and the 1-D search `two_intersecting` (xArm 6:
  its axes 1-2 and 4-5 meet, so IK-Geo gets the chain taken backwards, with the points of its
  axes 5 and 6 at their common point; targets are inverted and solutions reversed). That
  search does not refine its zeros: its solutions are about 1e-5 off and flagged least-squares,
  so it reaches almost no pose exactly (the table's "poses with none"); its time is still the
  time of one all-solution call. It depends on the `nlopt` crate, which builds its
  bundled NLopt 2.7.1 with cmake and a C compiler, so it is behind a feature. To enable it:

  ```sh
  apt-get install -y cmake     # done on this machine (Debian bookworm: cmake 3.25.1); cc/c++ were already there
  cargo test  -p kinc-bench --features ik-geo
  cargo bench -p kinc-bench --features ik-geo
  cargo run   -p kinc-bench --release --features ik-geo --bin report
  ```

  The `nlopt` crate links its own static build: the system `libnlopt-dev` is not needed (it
  was installed here at first, then removed, and the feature still builds and passes its
  tests).

"#;

/// How kinc's IK is plugged into the run.
const KINC_IK: &str = r#"## How kinc's IK is plugged in

kinc's IK is the generated `ik_matrix` (the inherent function behind `ik` and
`InverseKinematics::ik_with`, taking the row-major 4×4 tip pose the peers get, so no
conversion is timed). In `benches/benches/kinematics.rs`, `main` hands it to `ik_robot` per
robot (`ik_robot::<Irb2400, _>(&mut c, "irb2400", "irb2400.yaml", Irb2400::ik_matrix)`);
`ik_robot` records its accuracy and times it under `ik/kinc generated/<robot>` on the same
poses as the peers, and `benches/tests/peers.rs` (`kinc_ik_reaches_the_poses`) checks it first.
To add a robot: compile it in `benches/build.rs`, list it in `robots::IK_ROBOTS` with its
class, and add its `ik_robot` line; the report picks up the new rows and targets by itself.
"#;

/// Where the hand-written Python section of docs/BENCHMARKS.md starts.
const PYTHON_SECTION: &str = "\n## Python\n";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let skip_compile = args.iter().any(|a| a == "--skip-compile-time");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map_or_else(
            || robots::workspace_root().join("docs/BENCHMARKS.md"),
            PathBuf::from,
        );
    let Some(run_info) = run::read_run_file() else {
        eprintln!(
            "report: no run file at {}; run `cargo bench -p kinc-bench` first",
            run::run_file().display()
        );
        std::process::exit(1);
    };
    let timings = Timings::read(&run::criterion_dir());
    eprintln!("report: {} medians read", timings.0.len());
    let generation = generation();
    let compile = compile_time(skip_compile);
    let mut text = report(&timings, &run_info, &generation, compile.as_ref());
    // The Python section is written from `python/bench.py`, not from this run: carried over
    // from the file being replaced.
    let previous = std::fs::read_to_string(&out).unwrap_or_default();
    if let Some(at) = previous.find(PYTHON_SECTION) {
        text.push('\n');
        text.push_str(&previous[at + 1..]);
    }
    let written = out
        .parent()
        .map_or(Ok(()), std::fs::create_dir_all)
        .and_then(|()| std::fs::write(&out, text));
    match written {
        Ok(()) => eprintln!("report: wrote {}", out.display()),
        Err(e) => {
            eprintln!("report: cannot write {}: {e}", out.display());
            std::process::exit(1);
        }
    }
}
