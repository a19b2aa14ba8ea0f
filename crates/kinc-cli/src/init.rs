//! `kinc schema [-o FILE]` and `kinc init NAME [--dir DIR]`: the JSON Schema of the YAML
//! format, and a starter robot file whose schema modeline works where it is written.

use crate::Failure;
use crate::args;
use std::path::{Path, PathBuf};

/// The schema's file name next to robot files.
const SCHEMA_FILE: &str = "kinc-robot.schema.json";

/// Arguments of `kinc schema`.
#[derive(Debug, clap::Args)]
pub struct SchemaArgs {
    /// Write the schema to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
}

/// Arguments of `kinc init`.
#[derive(Debug, clap::Args)]
pub struct InitArgs {
    /// The robot's name: the file is `NAME.yaml` and the generated type is named after it.
    name: String,
    /// The folder to write `NAME.yaml` and `kinc-robot.schema.json` into.
    #[arg(long, value_name = "DIR", default_value = ".")]
    dir: PathBuf,
}

/// Prints the schema, or writes it to `-o FILE`.
pub fn schema(a: &SchemaArgs) -> Result<(), Failure> {
    let schema = kinc::front::yaml::json_schema();
    match &a.output {
        Some(path) => {
            args::write(path, &schema)?;
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            eprintln!(
                "wrote {}; a robot file in the same folder starts with\n# yaml-language-server: $schema={name}",
                path.display()
            );
            Ok(())
        }
        None => {
            say_raw!("{schema}");
            Ok(())
        }
    }
}

/// Writes a starter robot file and the schema its modeline names; never overwrites a robot.
pub fn init(a: &InitArgs) -> Result<(), Failure> {
    let valid = !a.name.is_empty()
        && a.name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if !valid {
        return Err(Failure::Usage(format!(
            "`{}` is not a robot name: use letters, digits, `_` and `-`",
            a.name
        )));
    }
    let robot = a.dir.join(format!("{}.yaml", a.name));
    if robot.exists() {
        return Err(Failure::Usage(format!(
            "{} exists already; kinc init never overwrites a robot file",
            robot.display()
        )));
    }
    args::write(&a.dir.join(SCHEMA_FILE), &kinc::front::yaml::json_schema())?;
    args::write(&robot, &starter(&a.name))?;
    eprintln!(
        "wrote {} and {}; try `kinc info {}`",
        robot.display(),
        Path::new(&a.dir).join(SCHEMA_FILE).display(),
        robot.display()
    );
    Ok(())
}

/// A two-joint arm to edit, with its chain declared and the modeline naming the schema next
/// to it.
fn starter(name: &str) -> String {
    format!(
        "\
# yaml-language-server: $schema={SCHEMA_FILE}
#
# A starter robot: two revolute joints about parallel z axes, 0.5 m and 0.4 m links.
# Edit the links, joints and limits; `kinc validate {name}.yaml` checks the file and
# `kinc info {name}.yaml` shows how its chain is solved. Lengths are in metres and angles in
# radians unless `units` says otherwise (units: {{length: mm, angle: deg}}).
name: {name}
links: [base, upper_arm, forearm]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper_arm
    axis: [0, 0, 1]
    limits: {{lower: -pi, upper: pi, velocity: 2.0, effort: 50}}
  - name: elbow
    type: revolute
    parent: upper_arm
    child: forearm
    origin: {{xyz: [0.5, 0, 0]}}
    axis: [0, 0, 1]
    limits: {{lower: -2.5, upper: 2.5, velocity: 2.0, effort: 30}}
frames:
  - {{name: tool, link: forearm, origin: {{xyz: [0.4, 0, 0]}}}}
chain: {{base: base, tip: tool}}
"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_starter_robot_is_valid_and_solved_in_closed_form() {
        let text = starter("my_arm");
        let loaded = kinc::front::load_str("my_arm.yaml", &text);
        assert!(loaded.diagnostics.is_empty(), "{:?}", loaded.diagnostics);
        let model = loaded.model.expect("a model");
        let chain = model.main_chain().expect("the declared chain");
        assert_eq!((chain.dof(), chain.tip.as_str()), (2, "tool"));
    }
}
