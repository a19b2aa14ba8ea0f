//! The README's `build.rs`, verbatim (tests/it/readme.rs checks): compiles the UR5e and Roger's
//! left arm into `$OUT_DIR/ur5e.rs` and `$OUT_DIR/roger.rs`. `robots/` holds links to the
//! workspace's robot files, as a downstream crate would hold copies.

// build.rs
fn main() -> Result<(), Box<dyn std::error::Error>> {
    kinc_build::Config::new()
        .robot("robots/ur5e.yaml") // default + root-to-leaf chains
        .chain("robots/roger.yaml", "base", "left_endpoint", "LeftArm") // or name the chains
        .compile()?;
    Ok(())
}
