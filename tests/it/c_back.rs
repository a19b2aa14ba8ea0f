//! The C back-end: for every shipped robot and every chain shape of `compiles.rs` (0 to 60
//! DOF, prismatic, continuous, mimic, cross-branch, hostile names), the generated header and
//! source compile with the system C compiler as strict C99 (`-pedantic -Wall -Wextra
//! -Werror`), and a driver linked against them gives the numeric evaluator's tip pose, link
//! frames and Jacobian to 1e-12 at random configurations, and the robot file's names and
//! limits byte for byte. The compiler is `$CC`, or `cc`; `.ci/run` installs one when missing.

use kinc::chain::Chain;
use kinc::compile::Selection;
use std::fmt::Write;
use std::path::Path;
use std::process::Command;

/// Random configurations per chain.
const SAMPLES: usize = 6;

/// The largest difference from the evaluator, relative to the size of the value (the
/// evaluator multiplies the transforms in another order).
const TOLERANCE: f64 = 1e-12;

/// The C compiler.
fn compiler() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// A C string literal of `bytes` (octal escapes throughout, so the driver does not depend on
/// the back-end's own escaping).
fn c_bytes(bytes: &[u8]) -> String {
    let mut out = String::from("\"");
    for b in bytes {
        let _ = write!(out, "\\{b:03o}");
    }
    out.push('"');
    out
}

/// A driver that prints, per chain and configuration, the pose, the link frames and the
/// Jacobian (`%.17g`, exact), and whether every name and limit is the expected one.
fn driver(stem: &str, prefixes: &[String], chains: &[Chain], samples: &[Vec<Vec<f64>>]) -> String {
    let mut c = format!(
        "#include <stdio.h>\n#include <string.h>\n#include \"{stem}.h\"\n\nstatic void row(const char *what, int chain, int k, const double *v, int n) {{\n    printf(\"%s %d %d\", what, chain, k);\n    for (int i = 0; i < n; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}}\n\nstatic void same(const char *what, const char *got, const char *want) {{\n    if (strcmp(got, want) != 0) printf(\"wrong %s\\n\", what);\n}}\n\nint main(void) {{\n"
    );
    for (index, ((prefix, chain), qs)) in prefixes.iter().zip(chains).zip(samples).enumerate() {
        let (n, links) = (chain.dof(), chain.segments.len());
        let upper = prefix.to_ascii_uppercase();
        let _ = writeln!(
            c,
            "    if ({upper}_DOF != {n} || {upper}_LINKS != {links}) printf(\"wrong sizes\\n\");"
        );
        let _ = writeln!(
            c,
            "    same(\"base\", {prefix}_base, {});",
            c_bytes(chain.base.as_bytes())
        );
        let _ = writeln!(
            c,
            "    same(\"tip\", {prefix}_tip, {});",
            c_bytes(chain.tip.as_bytes())
        );
        for (j, v) in chain.variables.iter().enumerate() {
            let _ = writeln!(
                c,
                "    same(\"joint name\", {prefix}_joint_names[{j}], {});",
                c_bytes(v.name.as_bytes())
            );
            let _ = writeln!(
                c,
                "    row(\"limits\", {index}, {j}, (double[]){{{prefix}_lower[{j}], {prefix}_upper[{j}]}}, 2);"
            );
        }
        for (j, s) in chain.segments.iter().enumerate() {
            let _ = writeln!(
                c,
                "    same(\"link name\", {prefix}_link_names[{j}], {});",
                c_bytes(s.link.as_bytes())
            );
        }
        let _ = writeln!(
            c,
            "    {{\n        double pose[16], frames[16 * {links} + 1], jacobian[6 * {n} + 1];"
        );
        for (k, q) in qs.iter().enumerate() {
            let values: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
            let q = if n == 0 {
                "NULL".to_string()
            } else {
                format!("(const double[]){{{}}}", values.join(", "))
            };
            let _ = writeln!(
                c,
                "        {prefix}_fk({q}, pose);\n        row(\"fk\", {index}, {k}, pose, 16);\n        {prefix}_link_frames({q}, frames);\n        row(\"frames\", {index}, {k}, frames, 16 * {links});\n        {prefix}_jacobian({q}, jacobian);\n        row(\"jacobian\", {index}, {k}, jacobian, 6 * {n});"
            );
        }
        c.push_str("    }\n");
    }
    c.push_str("    return 0;\n}\n");
    c
}

/// The values the driver should print for one row, from the evaluator.
fn expected(what: &str, chain: &Chain, q: &[f64]) -> Vec<f64> {
    let matrix = |f: &kinc::geom::Frame| f.to_matrix().into_iter().flatten().collect::<Vec<_>>();
    match what {
        "fk" => matrix(&kinc::eval::fk(chain, q)),
        "frames" => kinc::eval::link_frames(chain, q)
            .iter()
            .flat_map(matrix)
            .collect(),
        _ => {
            let j = kinc::eval::jacobian(chain, q);
            (0..6)
                .flat_map(|r| (0..chain.dof()).map(move |c| (r, c)))
                .map(|(r, c)| j[(r, c)])
                .collect()
        }
    }
}

/// The problems with one robot file's C output, built in `dir`.
fn check_robot(dir: &Path, file: &str, text: &str, seed: u64) -> Vec<String> {
    let loaded = kinc::front::load_str(file, text);
    let Some(model) = loaded.model else {
        return vec![format!("{file} does not load:\n{}", loaded.render(false))];
    };
    let generated = match kinc::generate_c(&model, file, &Selection::Principal) {
        Ok(g) => g,
        Err(e) => return vec![format!("{file}: {e}")],
    };
    let chains: Vec<Chain> = generated
        .chains
        .iter()
        .map(|c| c.compiled.chain.clone())
        .collect();
    let mut rng = kinc_tests::rng(seed);
    let samples: Vec<Vec<Vec<f64>>> = (chains.iter())
        .map(|chain| {
            (0..SAMPLES)
                .map(|_| kinc_tests::random_configuration(chain, &mut rng))
                .collect()
        })
        .collect();
    let files = &generated.files;
    std::fs::create_dir_all(dir).expect("create the build folder");
    for (name, contents) in [
        (format!("{}.h", files.stem), &files.header),
        (format!("{}.c", files.stem), &files.source),
        (
            "main.c".to_string(),
            &driver(&files.stem, &files.prefixes, &chains, &samples),
        ),
    ] {
        std::fs::write(dir.join(name), contents).expect("write a C file");
    }
    let program = dir.join("driver");
    let build = Command::new(compiler())
        .args([
            "-std=c99",
            "-pedantic",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-O1",
            "-o",
        ])
        .arg(&program)
        .arg(dir.join("main.c"))
        .arg(dir.join(format!("{}.c", files.stem)))
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run the C compiler `{}` (install one, or set CC): {e}",
                compiler()
            )
        });
    if !build.status.success() {
        return vec![format!(
            "{file}: the C files do not compile:\n{}",
            String::from_utf8_lossy(&build.stderr)
        )];
    }
    let run = Command::new(&program).output().expect("run the driver");
    let printed = String::from_utf8_lossy(&run.stdout);
    let mut problems = Vec::new();
    let mut rows = 0;
    for row in printed.lines() {
        let fields: Vec<&str> = row.split(' ').collect();
        if fields[0] == "wrong" {
            problems.push(format!("{file}: {row}"));
            continue;
        }
        let (Some(chain), Some(k)) = (
            fields.get(1).and_then(|c| c.parse::<usize>().ok()),
            fields.get(2).and_then(|k| k.parse::<usize>().ok()),
        ) else {
            problems.push(format!("{file}: unreadable row `{row}`"));
            continue;
        };
        let got: Vec<f64> = fields[3..].iter().filter_map(|v| v.parse().ok()).collect();
        let want = if fields[0] == "limits" {
            let v = &chains[chain].variables[k];
            vec![
                v.lower.unwrap_or(f64::NEG_INFINITY),
                v.upper.unwrap_or(f64::INFINITY),
            ]
        } else {
            rows += 1;
            expected(fields[0], &chains[chain], &samples[chain][k])
        };
        let worst = (got.iter().zip(&want))
            .map(|(g, w)| {
                if g == w {
                    0.0
                } else {
                    (g - w).abs() / w.abs().max(1.0)
                }
            })
            .fold(0.0, f64::max);
        if got.len() != want.len() || worst.is_nan() || worst > TOLERANCE {
            problems.push(format!(
                "{file}: {} of chain {chain} at sample {k}: {} values differ by {worst:e} (want {} values)",
                fields[0],
                got.len(),
                want.len()
            ));
        }
    }
    if rows != 3 * SAMPLES * chains.len() {
        problems.push(format!(
            "{file}: the driver printed {rows} rows:\n{printed}"
        ));
    }
    problems
}

#[test]
fn c_output_compiles_and_agrees_with_the_evaluator() {
    let scratch = env!("CARGO_TARGET_TMPDIR");
    let scratch = Path::new(scratch).join("c-back");
    let mut robots: Vec<(String, String)> = (kinc_tests::robot_files().iter())
        .map(|path| {
            let shown = path
                .strip_prefix(kinc_tests::workspace_root())
                .unwrap_or(path);
            (
                shown.to_string_lossy().into_owned(),
                std::fs::read_to_string(path).expect("read a robot"),
            )
        })
        .collect();
    assert!(robots.len() >= 39, "only {} shipped robots", robots.len());
    robots.extend(
        crate::compiles::robots()
            .into_iter()
            .map(|(_, file, text, _)| (file, text)),
    );
    // Two threads: the compiler runs are most of the time.
    let halves: Vec<Vec<String>> = std::thread::scope(|scope| {
        let robots = &robots;
        let scratch = &scratch;
        let workers: Vec<_> = (0..2)
            .map(|half| {
                scope.spawn(move || {
                    let mut problems = Vec::new();
                    for (i, (file, text)) in
                        robots.iter().enumerate().filter(|(i, _)| i % 2 == half)
                    {
                        problems.extend(check_robot(
                            &scratch.join(i.to_string()),
                            file,
                            text,
                            i as u64,
                        ));
                    }
                    problems
                })
            })
            .collect();
        workers
            .into_iter()
            .map(|w| w.join().expect("a worker"))
            .collect()
    });
    let problems: Vec<String> = halves.into_iter().flatten().collect();
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}
