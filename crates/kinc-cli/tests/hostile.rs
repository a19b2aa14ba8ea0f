//! Names from a robot file never reach the terminal raw: control characters (ESC, BEL, C1),
//! carriage returns and bidi overrides in names are printed escaped by every command, in
//! diagnostics, reports and usage errors; type names that are keywords or prelude names are
//! usage errors.

use std::process::Command;

/// The workspace root: robot paths are relative to it.
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// A robot whose names hold newlines, CR, ESC, BEL and U+202E (see the file).
const HOSTILE: &str = "tests/robots/hostile_names.yaml";

/// Runs `kinc ARGS...` from the workspace root: exit status, stdout, stderr.
fn kinc(args: &[&str]) -> (Option<i32>, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_kinc"))
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap_or_else(|e| panic!("cannot run kinc {args:?}: {e}"));
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Fails unless `text` holds no control or bidi character but line breaks and tabs.
fn assert_terminal_safe(text: &str, what: &str) {
    let raw: Vec<char> = text
        .chars()
        .filter(|&c| kinc::escape::is_unsafe(c) && c != '\n' && c != '\t')
        .collect();
    assert!(raw.is_empty(), "{what}: raw {raw:?} in\n{text}");
}

#[test]
fn reports_and_diagnostics_escape_names() {
    for args in [
        &["info", HOSTILE][..],
        &["info", HOSTILE, "--format", "json"],
        &["validate", HOSTILE],
        &["fk", HOSTILE, "--q", "0.1,0.2"],
    ] {
        let (code, stdout, stderr) = kinc(args);
        assert_eq!(code, Some(0), "{args:?}: {stdout}{stderr}");
        assert_terminal_safe(&stdout, &format!("{args:?} stdout"));
        assert_terminal_safe(&stderr, &format!("{args:?} stderr"));
    }
    // The warning about `j1`'s axis names it escaped, on one line; `info` lists the links,
    // escaped.
    let (_, stdout, stderr) = kinc(&["validate", HOSTILE]);
    let all = format!("{stdout}{stderr}");
    assert!(
        all.contains("j1\\ncargo:rustc-env=KINC_INJECTED=1"),
        "{all}"
    );
    let (_, info, _) = kinc(&["info", HOSTILE]);
    assert!(info.contains("upper\\u{1b}[2J\\u{7}"), "{info}");
}

#[test]
fn names_with_line_breaks_stay_on_their_line() {
    // The robot's name, links and joints hold `\n` and `\r\n` followed by text that would
    // read as a line of its own (`pub fn injected`, `cargo:`, `#[cfg`).
    for args in [
        &["info", HOSTILE][..],
        &["fk", HOSTILE, "--q", "0.1,0.2"],
        &["ik", HOSTILE, "--pose", "0.9,0,0,0,0,0,1"],
        &["analyze", HOSTILE, "--q", "0.1,0.2"],
        &["check", HOSTILE, "--samples", "5"],
        &["workspace", HOSTILE, "--samples", "50"],
    ] {
        let (code, stdout, stderr) = kinc(args);
        assert_eq!(code, Some(0), "{args:?}: {stdout}{stderr}");
        for line in stdout.lines() {
            let start = line.trim_start();
            assert!(
                !(start.starts_with("pub fn")
                    || start.starts_with("cargo:")
                    || start.starts_with("#[cfg")),
                "{args:?}: a name broke its line:\n{stdout}"
            );
        }
        assert!(
            stdout.contains("\\n"),
            "{args:?}: no escaped line break in\n{stdout}"
        );
    }
}

#[test]
fn errors_about_hostile_names_are_escaped() {
    let dir = std::env::temp_dir().join(format!("kinc-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("bad.yaml");
    std::fs::write(
        &file,
        "name: bad\nlinks: [a]\njoints:\n  - {name: \"j\\e[2J\", type: fixed, parent: a, child: \"b\\u202E\\a\"}\n",
    )
    .expect("write");
    let (code, stdout, stderr) = kinc(&["validate", &file.display().to_string()]);
    assert_eq!(code, Some(1), "{stdout}{stderr}");
    assert_terminal_safe(&stdout, "validate stdout");
    assert_terminal_safe(&stderr, "validate stderr");
    assert!(
        format!("{stdout}{stderr}").contains("b\\u{202e}\\u{7}"),
        "{stdout}{stderr}"
    );
    // A usage error repeating a hostile argument.
    let (code, _, stderr) = kinc(&["fk", "robots/planar_2r.yaml", "--q", "1,\u{1b}[2J\u{202e}"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert_terminal_safe(&stderr, "usage error");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generate_refuses_keyword_and_prelude_type_names() {
    for name in ["fn", "Self", "self", "Some", "Option", "f64", "my arm", ""] {
        let (code, _, stderr) = kinc(&[
            "generate",
            "robots/planar_2r.yaml",
            "--chain",
            "base:tool",
            "--name",
            name,
        ]);
        assert_eq!(code, Some(2), "{name}: {stderr}");
        assert!(
            stderr.contains(&format!("--name: type name `{name}`")),
            "{name}: {stderr}"
        );
    }
    let (code, stdout, stderr) = kinc(&["generate", HOSTILE]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stdout.contains("pub struct HostilePubFnInjected;"),
        "{stdout}"
    );
    assert!(!stdout.contains("\npub fn injected"), "{stdout}");
}
