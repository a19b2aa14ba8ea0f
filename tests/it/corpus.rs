//! The bad-input corpus: every file in `tests/corpus/` must give exactly the diagnostics that
//! `tests/corpus/expected.txt` lists for it, each located, with a hint, and rendered with its
//! `--> path:line:column`. Every problem is collected and reported at once.

use kinc::diag::{Code, Diagnostic, Severity};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// Files in the corpus folder that are not cases.
const NOT_CASES: [&str; 2] = ["expected.txt", "README.md"];

/// Codes no corpus file can produce: reading a file that cannot be read or is over the size
/// limit (tested in tests/budget.rs and the CLI tests), and a code that no front-end emits
/// (the format is sniffed when the extension is unknown).
const NOT_FROM_FILES: [Code; 3] = [Code::Io, Code::TooLarge, Code::UnknownFormat];

/// Fewer files than this means cases were lost.
const MIN_FILES: usize = 45;

/// One expected diagnostic, from one line of the manifest.
#[derive(Debug, Clone, PartialEq)]
struct Expected {
    severity: Severity,
    code: Code,
    line: u32,
    column: Option<u32>,
}

impl Expected {
    fn matches(&self, d: &Diagnostic) -> bool {
        self.severity == d.severity
            && self.code == d.code
            && self.line == d.span.line
            && self.column.is_none_or(|c| c == d.span.column)
    }
}

fn describe(d: &Diagnostic) -> String {
    format!(
        "{} {} {}:{} ({})",
        d.severity.as_str(),
        d.code,
        d.span.line,
        d.span.column,
        d.message
    )
}

/// The manifest: expected diagnostics by path (relative to the corpus folder), plus the
/// problems found in the manifest itself.
fn read_manifest(text: &str) -> (BTreeMap<String, Vec<Expected>>, Vec<String>) {
    let mut cases: BTreeMap<String, Vec<Expected>> = BTreeMap::new();
    let mut problems = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = format!("expected.txt:{}", i + 1);
        let fields: Vec<&str> = line.split_whitespace().collect();
        let [path, severity, code, location] = fields[..] else {
            problems.push(format!(
                "{at}: expected `path severity code line[:column]`, found `{line}`"
            ));
            continue;
        };
        let severity = match severity {
            "error" => Severity::Error,
            "warning" => Severity::Warning,
            other => {
                problems.push(format!("{at}: unknown severity `{other}`"));
                continue;
            }
        };
        let Some(code) = Code::ALL.iter().copied().find(|c| c.as_str() == code) else {
            problems.push(format!("{at}: unknown code `{code}`"));
            continue;
        };
        let (line_text, column_text) = match location.split_once(':') {
            Some((l, c)) => (l, Some(c)),
            None => (location, None),
        };
        let line_number = line_text.parse::<u32>().ok().filter(|&l| l > 0);
        let column = column_text.map(|c| c.parse::<u32>().ok().filter(|&c| c > 0));
        let (Some(line_number), None | Some(Some(_))) = (line_number, column) else {
            problems.push(format!("{at}: bad location `{location}`"));
            continue;
        };
        cases.entry(path.to_string()).or_default().push(Expected {
            severity,
            code,
            line: line_number,
            column: column.flatten(),
        });
    }
    (cases, problems)
}

/// Every file under `dir`, as paths relative to `root` with `/` separators.
fn files(root: &Path, dir: &Path, out: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files(root, &path, out);
        } else if let Ok(relative) = path.strip_prefix(root) {
            let parts: Vec<String> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            out.push(parts.join("/"));
        }
    }
}

/// The problems with one case: `shown` is the path it is loaded under.
fn check_case(shown: &str, bytes: &[u8], expected: &[Expected]) -> Vec<String> {
    let mut problems = Vec::new();
    let loaded = kinc::front::load_bytes(shown, bytes);
    let rendered = loaded.render(false);
    for d in &loaded.diagnostics {
        if !d.span.is_known() {
            problems.push(format!("no location: {}", describe(d)));
        } else {
            let arrow = format!("--> {shown}:{}:{}", d.span.line, d.span.column);
            if !rendered.contains(&arrow) {
                problems.push(format!("`{arrow}` not in the rendered text:\n{rendered}"));
            }
        }
        if d.message.trim().is_empty() {
            problems.push(format!("empty message: {}", describe(d)));
        }
        if d.hint.as_deref().is_none_or(|h| h.trim().is_empty()) {
            problems.push(format!("no hint: {}", describe(d)));
        }
    }
    // Exactly the expected diagnostics: pair each expectation with one diagnostic.
    let mut unmatched: Vec<&Diagnostic> = loaded.diagnostics.iter().collect();
    for want in expected {
        match unmatched.iter().position(|d| want.matches(d)) {
            Some(i) => {
                unmatched.remove(i);
            }
            None => problems.push(format!(
                "missing: {} {} {}{}",
                want.severity.as_str(),
                want.code,
                want.line,
                want.column.map_or(String::new(), |c| format!(":{c}"))
            )),
        }
    }
    for d in unmatched {
        problems.push(format!("unexpected: {}", describe(d)));
    }
    let wants_error = expected.iter().any(|e| e.severity == Severity::Error);
    match (wants_error, loaded.model.is_some()) {
        (true, true) => problems.push("accepted, but it has an error".into()),
        (false, false) => problems.push(format!("rejected, but it has only warnings:\n{rendered}")),
        _ => {}
    }
    problems
}

#[test]
fn every_corpus_file_gives_its_diagnostics() {
    let root = kinc_tests::workspace_root().join("tests/corpus");
    let manifest = std::fs::read_to_string(root.join("expected.txt")).expect("read expected.txt");
    let (cases, mut problems) = read_manifest(&manifest);

    let mut present = Vec::new();
    files(&root, &root, &mut present);
    present.retain(|p| !NOT_CASES.contains(&p.as_str()));
    present.sort();
    for path in &present {
        if !cases.contains_key(path) {
            problems.push(format!("{path}: in tests/corpus/ but not in expected.txt"));
        }
    }
    for (path, expected) in &cases {
        if !present.contains(path) {
            problems.push(format!("{path}: in expected.txt but not in tests/corpus/"));
            continue;
        }
        let bytes = std::fs::read(root.join(path)).expect("read a corpus file");
        let shown = format!("tests/corpus/{path}");
        for problem in check_case(&shown, &bytes, expected) {
            problems.push(format!("{path}: {problem}"));
        }
    }
    if present.len() < MIN_FILES {
        problems.push(format!(
            "only {} corpus files; there should be at least {MIN_FILES}",
            present.len()
        ));
    }
    // Every code a file can produce is exercised by some file.
    for code in Code::ALL {
        let covered = cases.values().flatten().any(|e| e.code == *code);
        if !covered && !NOT_FROM_FILES.contains(code) {
            problems.push(format!("no corpus file produces `{code}`"));
        }
    }
    let mut report = String::new();
    for p in &problems {
        let _ = writeln!(report, "- {p}");
    }
    assert!(
        problems.is_empty(),
        "{} corpus problem(s):\n{report}",
        problems.len()
    );
}

/// The corpus again with every `\n` written as a lone `\r` (classic Mac) and as `\r\n`
/// (Windows): each file gives the same diagnostics at the same lines and columns, so that no
/// front-end reads a file with other line endings as one long line (or one long comment).
#[test]
fn every_corpus_file_reads_the_same_with_cr_and_crlf_line_endings() {
    let root = kinc_tests::workspace_root().join("tests/corpus");
    let manifest = std::fs::read_to_string(root.join("expected.txt")).expect("read expected.txt");
    let (cases, manifest_problems) = read_manifest(&manifest);
    assert!(manifest_problems.is_empty(), "{manifest_problems:?}");
    let mut problems = Vec::new();
    for (path, expected) in &cases {
        let bytes = std::fs::read(root.join(path)).expect("read a corpus file");
        for (ending, spelled) in [("CR", &b"\r"[..]), ("CRLF", &b"\r\n"[..])] {
            let mut converted = Vec::with_capacity(bytes.len() * 2);
            for &b in &bytes {
                if b == b'\n' {
                    converted.extend_from_slice(spelled);
                } else {
                    converted.push(b);
                }
            }
            let shown = format!("tests/corpus/{path}");
            for problem in check_case(&shown, &converted, expected) {
                problems.push(format!("{path} ({ending}): {problem}"));
            }
        }
    }
    // And the shipped robots load to the same joints with either ending.
    for entry in std::fs::read_dir(kinc_tests::workspace_root().join("robots")).expect("robots/") {
        let path = entry.expect("a robot file").path();
        if path.extension().is_none_or(|e| e == "md") {
            continue;
        }
        let bytes = std::fs::read(&path).expect("read a robot file");
        let shown = path.to_string_lossy().into_owned();
        let joints = |bytes: &[u8]| {
            let loaded = kinc::front::load_bytes(&shown, bytes);
            loaded.model.map(|m| m.dof())
        };
        let lf = joints(&bytes);
        let cr: Vec<u8> = bytes
            .iter()
            .map(|&b| if b == b'\n' { b'\r' } else { b })
            .collect();
        if lf.is_none() || joints(&cr) != lf {
            problems.push(format!(
                "{shown}: {lf:?} joints with LF, {:?} with CR",
                joints(&cr)
            ));
        }
    }
    assert!(
        problems.is_empty(),
        "{} problem(s):\n- {}",
        problems.len(),
        problems.join("\n- ")
    );
}

#[test]
fn the_manifest_reader_rejects_malformed_lines() {
    let (cases, problems) = read_manifest(
        "# comment\n\na.urdf error syntax 3:4\na.urdf warning axis-not-unit 5\nb.yaml error no-such-code 1\nc.yaml fatal syntax 1\nd.yaml error syntax x:1\ne.yaml error syntax\n",
    );
    assert_eq!(cases.len(), 1);
    assert_eq!(
        cases["a.urdf"],
        [
            Expected {
                severity: Severity::Error,
                code: Code::Syntax,
                line: 3,
                column: Some(4)
            },
            Expected {
                severity: Severity::Warning,
                code: Code::AxisNotUnit,
                line: 5,
                column: None
            }
        ]
    );
    assert_eq!(problems.len(), 4, "{problems:#?}");
}

#[test]
fn reading_a_missing_file_is_an_io_error() {
    let loaded = kinc::front::load(kinc_tests::workspace_root().join("tests/corpus/no-such.urdf"));
    assert_eq!(loaded.diagnostics.len(), 1);
    assert_eq!(loaded.diagnostics[0].code, Code::Io);
    assert!(loaded.model.is_none());
}
