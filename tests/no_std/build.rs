//! Compiles three shipped robots into `$OUT_DIR/<robot>.rs`, as a downstream crate would.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    kinc_build::Config::new()
        .robot("../../robots/ur5e.yaml")
        .robot("../../robots/irb2400.yaml")
        .robot("../../robots/panda.yaml")
        .compile()?;
    Ok(())
}
