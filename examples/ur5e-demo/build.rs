//! Compiles the UR5e robot file into `$OUT_DIR/ur5e.rs`.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    kinc_build::Config::new()
        .robot("../../robots/ur5e.yaml")
        .compile()?;
    Ok(())
}
