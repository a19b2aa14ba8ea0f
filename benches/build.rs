//! Compiles the benchmarked robots into `$OUT_DIR/<stem>.rs`, exactly as a downstream crate
//! would (see `examples/ur5e-demo`).

fn main() -> Result<(), Box<dyn std::error::Error>> {
    kinc_build::Config::new()
        .robot("../robots/ur5e.yaml")
        .robot("../robots/panda.yaml")
        .robot("../robots/planar_3r.yaml")
        .robot("../robots/irb2400.yaml")
        .robot("../robots/kr6r900_2.yaml")
        .robot("../robots/ur5.yaml")
        .robot("../robots/irb6640.yaml")
        .robot("../robots/xarm6.yaml")
        .compile()?;
    Ok(())
}
