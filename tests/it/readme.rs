//! The README's code can be followed verbatim: its Rust blocks are the files of
//! `examples/ur5e-demo` (which CI builds, lints and runs), and its dependency blocks name this
//! repository and crates that exist.

use kinc_tests::workspace_root;

/// The README's fenced code blocks, as (info string, body).
fn readme_blocks() -> Vec<(String, String)> {
    let readme = std::fs::read_to_string(workspace_root().join("README.md")).expect("README.md");
    let mut blocks = Vec::new();
    let mut open: Option<(String, String)> = None;
    for line in readme.lines() {
        match (&mut open, line.strip_prefix("```")) {
            (None, Some(info)) => open = Some((info.trim().to_string(), String::new())),
            (Some(_), Some(_)) => blocks.extend(open.take()),
            (Some((_, body)), None) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, None) => {}
        }
    }
    assert!(open.is_none(), "README.md has an unclosed code block");
    blocks
}

#[test]
fn every_rust_block_is_a_file_of_the_demo_crate() {
    let rust: Vec<String> = readme_blocks()
        .into_iter()
        .filter(|(info, _)| info == "rust")
        .map(|(_, body)| body)
        .collect();
    assert!(rust.len() >= 2, "the README's build.rs and src/main.rs");
    for body in rust {
        let first = body.lines().next().unwrap_or("");
        let file = first.strip_prefix("// ").unwrap_or_else(|| {
            panic!("a README Rust block should start with `// FILE` (a file of examples/ur5e-demo):\n{body}")
        });
        let path = workspace_root().join("examples/ur5e-demo").join(file);
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("README block `{first}`: {}: {e}", path.display()));
        assert!(
            text.contains(&body),
            "the README's `{first}` block is not verbatim in {}: copy one into the other",
            path.display()
        );
    }
}

#[test]
fn dependency_blocks_name_this_repository_and_existing_crates() {
    let manifest =
        std::fs::read_to_string(workspace_root().join("Cargo.toml")).expect("Cargo.toml");
    let repository = manifest
        .lines()
        .find_map(|line| line.strip_prefix("repository = "))
        .expect("the workspace declares its repository")
        .trim_matches('"');
    let toml: Vec<String> = readme_blocks()
        .into_iter()
        .filter(|(info, _)| info == "toml")
        .map(|(_, body)| body)
        .collect();
    let text = toml.concat();
    assert!(text.contains("git = "), "a git dependency form");
    assert!(text.contains("path = "), "a path dependency form");
    for line in text.lines() {
        if let Some((_, rest)) = line.split_once("git = \"") {
            let url = rest.split('"').next().unwrap_or("");
            assert_eq!(url, repository, "README git dependency: {line}");
        }
        if let Some((_, rest)) = line.split_once("path = \"") {
            let path = rest.split('"').next().unwrap_or("");
            let inside = path
                .strip_prefix("../kinc/")
                .unwrap_or_else(|| panic!("a path into a clone at ../kinc: {line}"));
            assert!(
                workspace_root().join(inside).join("Cargo.toml").is_file(),
                "README path dependency names no crate: {line}"
            );
        }
    }
}
