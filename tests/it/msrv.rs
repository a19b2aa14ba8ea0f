//! The workspace's `rust-version` is the truth: no locked dependency declares a newer one, and
//! the README states the same minimum.

use serde_json::Value;

/// A `rust-version` such as `1.89` or `1.89.0` as comparable numbers.
fn parse_version(text: &str) -> Vec<u64> {
    let mut parts: Vec<u64> = text
        .split('.')
        .map(|part| {
            part.parse()
                .unwrap_or_else(|_| panic!("rust-version `{text}`"))
        })
        .collect();
    parts.resize(3, 0);
    parts
}

fn locked_metadata() -> Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let output = std::process::Command::new(cargo)
        .args(["metadata", "--locked", "--format-version", "1"])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .output()
        .expect("cargo metadata runs");
    assert!(
        output.status.success(),
        "cargo metadata --locked failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("cargo metadata prints JSON")
}

/// The `rust-version` the workspace declares (`kinc`'s, inherited from `[workspace.package]`).
fn workspace_rust_version(metadata: &Value) -> String {
    metadata["packages"]
        .as_array()
        .expect("a package list")
        .iter()
        .find(|package| package["name"] == "kinc" && package["source"].is_null())
        .and_then(|package| package["rust_version"].as_str())
        .expect("the kinc package declares a rust-version")
        .to_string()
}

#[test]
fn no_locked_dependency_needs_a_newer_rust_than_the_workspace_declares() {
    let metadata = locked_metadata();
    let declared = workspace_rust_version(&metadata);
    let newer: Vec<String> = metadata["packages"]
        .as_array()
        .expect("a package list")
        .iter()
        .filter(|package| !package["source"].is_null())
        .filter_map(|package| {
            let needs = package["rust_version"].as_str()?;
            (parse_version(needs) > parse_version(&declared)).then(|| {
                format!(
                    "{} {} needs Rust {needs}",
                    package["name"], package["version"]
                )
            })
        })
        .collect();
    assert!(
        newer.is_empty(),
        "the workspace declares rust-version {declared}, but locked dependencies need more \
         (raise `rust-version` in Cargo.toml and the README):\n{}",
        newer.join("\n")
    );
}

#[test]
fn every_workspace_crate_declares_the_workspace_rust_version() {
    let metadata = locked_metadata();
    let declared = workspace_rust_version(&metadata);
    let members: Vec<&Value> = metadata["workspace_members"]
        .as_array()
        .expect("a member list")
        .iter()
        .collect();
    let different: Vec<String> = metadata["packages"]
        .as_array()
        .expect("a package list")
        .iter()
        .filter(|package| members.contains(&&package["id"]))
        .filter(|package| package["rust_version"].as_str() != Some(declared.as_str()))
        .map(|package| format!("{}: {}", package["name"], package["rust_version"]))
        .collect();
    assert!(
        different.is_empty(),
        "not rust-version {declared}: {different:#?}"
    );
}

#[test]
fn the_readme_states_the_declared_minimum_rust() {
    let declared = workspace_rust_version(&locked_metadata());
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md");
    let stated = format!("Rust toolchain ({declared} or later)");
    assert!(readme.contains(&stated), "README.md should say `{stated}`");
}
