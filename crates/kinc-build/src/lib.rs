//! # kinc-build
//!
//! Compiles robot files (URDF or kinc YAML) into specialised Rust kinematics from a build
//! script, in the style of `prost-build`. Each robot file becomes `$OUT_DIR/<file stem>.rs`,
//! holding one type per chain; include it with `kinc_runtime::include_kinematics!`.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     kinc_build::Config::new()
//!         .robot("robots/ur5e.yaml")
//!         .chain("robots/roger.yaml", "base", "left_endpoint", "RogerLeftArm")
//!         .compile()?;
//!     Ok(())
//! }
//! ```
//!
//! A robot file with an error fails the build with its located diagnostics, rendered
//! rustc-style. Every input gets a `cargo:rerun-if-changed` line.
//!
//! xacro files (`.xacro`, `.urdf.xacro`) are expanded without ROS: name the packages their
//! `$(find ...)` refers to with [`Config::package`] (or a directory to search with
//! [`Config::package_path`]) and set their args with [`Config::xacro_arg`]. Every file the
//! expansion reads (includes and `xacro.load_yaml` files) gets a `rerun-if-changed` line too.
//! The environment (`ROS_PACKAGE_PATH`, `$(env ...)`) is not read, so that a build does not
//! depend on the shell it runs in.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     kinc_build::Config::new()
//!         .package("ur_description", "vendor/ur_description")
//!         .xacro_arg("ur_type", "ur5e")
//!         .xacro_arg("name", "ur5e")
//!         .robot("vendor/ur_description/urdf/ur.urdf.xacro")
//!         .compile()?;
//!     Ok(())
//! }
//! ```
//!
//! # Example
//!
//! ```
//! let dir = std::env::temp_dir().join("kinc-build-doc");
//! std::fs::create_dir_all(&dir).unwrap();
//! let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml");
//! let written = kinc_build::Config::new().robot(robot).out_dir(&dir).quiet().compile().unwrap();
//! let code = std::fs::read_to_string(&written[0]).unwrap();
//! assert!(code.contains("pub struct Planar2r;"));
//! ```

use kinc::compile::{ChainRequest, Selection};
use kinc::escape;
use kinc::front::xacro;
use std::fmt;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
struct RobotEntry {
    path: PathBuf,
    chains: Selection,
}

/// A build configuration: which robot files and chains to compile, and where to.
#[derive(Debug, Clone, Default)]
pub struct Config {
    robots: Vec<RobotEntry>,
    out_dir: Option<PathBuf>,
    quiet: bool,
    xacro: xacro::Options,
    max_input_bytes: Option<u64>,
}

impl Config {
    /// An empty configuration writing to `$OUT_DIR`.
    pub fn new() -> Self {
        Config::default()
    }

    /// Compiles a robot file's default chain (type named after the robot, e.g. `Ur5e`) and the
    /// chains from its root to each leaf (e.g. `RogerLeftForearm`).
    pub fn robot(&mut self, path: impl AsRef<Path>) -> &mut Self {
        self.entry(path.as_ref()).chains = Selection::Principal;
        self
    }

    /// The largest robot file read, in bytes (default
    /// [`kinc::front::DEFAULT_MAX_INPUT_BYTES`], 64 MiB); a larger file fails the build.
    pub fn max_input_bytes(&mut self, bytes: u64) -> &mut Self {
        self.max_input_bytes = Some(bytes);
        self
    }

    /// Compiles one chain of a robot file, from `base` to `tip`, as type `type_name`. Several
    /// chains of one file end up in the same generated module.
    pub fn chain(
        &mut self,
        path: impl AsRef<Path>,
        base: &str,
        tip: &str,
        type_name: &str,
    ) -> &mut Self {
        let entry = self.entry(path.as_ref());
        let request = ChainRequest::new(base, tip).named(type_name);
        match &mut entry.chains {
            Selection::Chains(list) => list.push(request),
            Selection::Principal => entry.chains = Selection::Chains(vec![request]),
        }
        self
    }

    /// Writes the generated files to `dir` instead of `$OUT_DIR`.
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Makes `$(find name)` in xacro files resolve to `dir`.
    pub fn package(&mut self, name: &str, dir: impl AsRef<Path>) -> &mut Self {
        self.xacro.package(name, dir.as_ref());
        self
    }

    /// Searches `dir` for the packages of xacro files (directories holding a `package.xml`
    /// with the package's name).
    pub fn package_path(&mut self, dir: impl AsRef<Path>) -> &mut Self {
        self.xacro.package_path(dir.as_ref());
        self
    }

    /// Sets the xacro arg `name` (`$(arg name)`) to `value`.
    pub fn xacro_arg(&mut self, name: &str, value: &str) -> &mut Self {
        self.xacro.arg(name, value);
        self
    }

    /// Prints no `cargo:` lines (for use outside build scripts).
    pub fn quiet(&mut self) -> &mut Self {
        self.quiet = true;
        self
    }

    fn entry(&mut self, path: &Path) -> &mut RobotEntry {
        let index = match self.robots.iter().position(|r| r.path == path) {
            Some(i) => i,
            None => {
                self.robots.push(RobotEntry {
                    path: path.to_path_buf(),
                    chains: Selection::Principal,
                });
                self.robots.len() - 1
            }
        };
        &mut self.robots[index]
    }

    /// Generates every configured robot; returns the paths written.
    pub fn compile(&self) -> Result<Vec<PathBuf>, Error> {
        Ok(self
            .compile_files()?
            .into_iter()
            .map(|file| file.path)
            .collect())
    }

    /// Generates every configured robot; returns each file written with the types in it.
    pub fn compile_files(&self) -> Result<Vec<GeneratedFile>, Error> {
        let out_dir = match &self.out_dir {
            Some(dir) => dir.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(Error::NoOutDir)?,
        };
        let stems = self.output_stems()?;
        let mut written = Vec::new();
        for (entry, stem) in self.robots.iter().zip(stems) {
            if !self.quiet {
                println!("cargo:rerun-if-changed={}", directive_path(&entry.path)?);
            }
            let generated = self.generate(entry)?;
            let target = out_dir.join(format!("{stem}.rs"));
            // Leave an unchanged file alone so dependants are not rebuilt.
            if std::fs::read_to_string(&target).ok().as_deref() != Some(generated.code.as_str()) {
                std::fs::write(&target, &generated.code).map_err(|source| Error::Io {
                    path: target.clone(),
                    source,
                })?;
            }
            written.push(GeneratedFile {
                path: target,
                types: generated
                    .chains
                    .iter()
                    .map(|named| GeneratedType {
                        name: named.type_name.clone(),
                        dof: named.compiled.chain.dof(),
                    })
                    .collect(),
            });
        }
        Ok(written)
    }

    /// The output file stem of each robot entry (`ur5e` for `robots/ur5e.yaml`), checked to be
    /// text and distinct: two robot files with one stem would write one file.
    fn output_stems(&self) -> Result<Vec<&str>, Error> {
        let mut stems: Vec<&str> = Vec::new();
        for (i, entry) in self.robots.iter().enumerate() {
            let stem = entry
                .path
                .file_stem()
                .and_then(|s| s.to_str())
                .filter(|s| !s.is_empty())
                .ok_or_else(|| Error::Config {
                    message: format!(
                        "robot file `{}` has no file name in UTF-8 to name its output after",
                        shown(&entry.path)
                    ),
                })?;
            if let Some(first) = stems.iter().position(|s| *s == stem) {
                return Err(Error::Config {
                    message: format!(
                        "robot files `{}` and `{}` would both be generated into `{}.rs`: rename one",
                        shown(&self.robots[first].path),
                        shown(&self.robots[i].path),
                        escape::line(stem)
                    ),
                });
            }
            stems.push(stem);
        }
        Ok(stems)
    }

    /// Prints one `cargo:warning` line: escaped, so that a name with a newline cannot add a
    /// directive of its own.
    fn warn(&self, message: &str) {
        if !self.quiet {
            println!("{}", warning_directive(message));
        }
    }

    /// The generated module for one robot entry.
    fn generate(&self, entry: &RobotEntry) -> Result<kinc::Generated, Error> {
        let source = entry.path.display().to_string();
        let is_xacro = entry
            .path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xacro"));
        let loaded = if is_xacro {
            let expansion = xacro::expand(&entry.path, &self.xacro);
            if !self.quiet {
                // The top-level file has its line already.
                for file in expansion.files.iter().skip(1) {
                    println!("cargo:rerun-if-changed={}", directive_path(file)?);
                }
            }
            expansion.load()
        } else {
            let limit = self
                .max_input_bytes
                .unwrap_or(kinc::front::DEFAULT_MAX_INPUT_BYTES);
            kinc::front::load_limited(&entry.path, limit)
        };
        for d in loaded.diagnostics.iter().filter(|d| !d.is_error()) {
            self.warn(&format!("{source}: {d}"));
        }
        let model = match &loaded.model {
            Some(model) if !loaded.has_errors() => model,
            _ => {
                return Err(Error::Robot {
                    path: entry.path.clone(),
                    diagnostics: loaded.render(false),
                });
            }
        };
        let generated =
            kinc::generate(model, &source, &entry.chains).map_err(|e| Error::Chain {
                path: entry.path.clone(),
                message: e.to_string(),
            })?;
        for renamed in generated.chains.iter().filter_map(|c| c.renamed.as_ref()) {
            self.warn(&format!("{source}: {renamed}"));
        }
        Ok(generated)
    }
}

/// The `cargo:warning` line for `message`, on one line whatever the message holds.
fn warning_directive(message: &str) -> String {
    format!("cargo:warning={}", escape::line(message))
}

/// A path for a `cargo:rerun-if-changed` line: refused when it holds a line break or another
/// control character, which would end the directive and start another.
fn directive_path(path: &Path) -> Result<String, Error> {
    let text = path.display().to_string();
    if text.chars().any(char::is_control) {
        return Err(Error::Config {
            message: format!(
                "path `{}` holds a control character: cargo cannot watch it",
                escape::line(&text)
            ),
        });
    }
    Ok(text)
}

/// A path as an error message shows it (control and bidi characters escaped).
fn shown(path: &Path) -> String {
    escape::line(&path.display().to_string()).into_owned()
}

/// One generated file: where it was written and the chain types it holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeneratedFile {
    /// The file written.
    pub path: PathBuf,
    /// The types generated in it, one per chain.
    pub types: Vec<GeneratedType>,
}

/// One generated chain type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeneratedType {
    /// The type's name.
    pub name: String,
    /// Its number of joint variables (the `N` of `Kinematics<N>`).
    pub dof: usize,
}

/// Why a build failed. `Debug` prints the same text as `Display`, so a build script that
/// returns the error shows the located diagnostics.
#[non_exhaustive]
pub enum Error {
    /// A robot file has errors; `diagnostics` is their rendered text.
    Robot {
        /// The robot file.
        path: PathBuf,
        /// The diagnostics, rendered rustc-style with their locations.
        diagnostics: String,
    },
    /// A requested chain does not exist, or its type name is not one.
    Chain {
        /// The robot file.
        path: PathBuf,
        /// What is wrong with the chain.
        message: String,
    },
    /// The configuration cannot be built as given: two robot files with one output file
    /// name, a path cargo cannot watch.
    Config {
        /// What is wrong, and what to change.
        message: String,
    },
    /// Neither `out_dir` nor `$OUT_DIR` is set.
    NoOutDir,
    /// A generated file could not be written.
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Robot { path, diagnostics } => {
                write!(
                    f,
                    "robot file `{}` has errors:\n\n{diagnostics}",
                    shown(path)
                )
            }
            Error::Chain { path, message } => write!(f, "{}: {message}", shown(path)),
            Error::Config { message } => write!(f, "{message}"),
            Error::NoOutDir => write!(
                f,
                "OUT_DIR is not set; call Config::out_dir outside build scripts"
            ),
            Error::Io { path, source } => write!(f, "cannot write `{}`: {source}", shown(path)),
        }
    }
}

impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_robot_fails_with_located_diagnostics() {
        let dir = tempfile::tempdir().expect("temp dir");
        let robot = dir.path().join("bad.yaml");
        std::fs::write(
            &robot,
            "name: bad\nlinks: [a]\njoints:\n  - {name: j, type: fixed, parent: a, child: b}\n",
        )
        .expect("write");
        let err = Config::new()
            .robot(&robot)
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect_err("the build must fail");
        let text = format!("{err:?}");
        assert!(text.contains("error[unknown-link]"), "{text}");
        assert!(text.contains("bad.yaml:4:"), "{text}");
    }

    #[test]
    fn xacro_files_expand_with_packages_and_args() {
        let dir = tempfile::tempdir().expect("temp dir");
        let pkg = dir.path().join("arm_description");
        std::fs::create_dir_all(pkg.join("urdf")).expect("dirs");
        std::fs::write(
            pkg.join("urdf/arm_macro.xacro"),
            r#"<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="prefix">
    <link name="${prefix}base"/><link name="${prefix}tip"/>
    <joint name="${prefix}j" type="continuous">
      <parent link="${prefix}base"/><child link="${prefix}tip"/><origin xyz="1 0 0"/>
    </joint>
  </xacro:macro>
</robot>"#,
        )
        .expect("write");
        let robot = dir.path().join("arm.urdf.xacro");
        std::fs::write(
            &robot,
            r#"<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find arm_description)/urdf/arm_macro.xacro"/>
  <xacro:arm prefix="$(arg prefix)"/>
</robot>"#,
        )
        .expect("write");
        let written = Config::new()
            .package("arm_description", &pkg)
            .xacro_arg("prefix", "left_")
            .robot(&robot)
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect("compiles");
        let code = std::fs::read_to_string(&written[0]).expect("read");
        assert!(
            code.contains("pub struct Arm;") && code.contains("left_j"),
            "{code}"
        );
        // Without the package the build fails at the include, located.
        let err = Config::new()
            .xacro_arg("prefix", "left_")
            .robot(&robot)
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect_err("no package");
        let text = format!("{err:?}");
        assert!(
            text.contains("error[unknown-package]") && text.contains("arm.urdf.xacro:2:"),
            "{text}"
        );
    }

    #[test]
    fn named_chains_and_unknown_chain() {
        let dir = tempfile::tempdir().expect("temp dir");
        let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml");
        let written = Config::new()
            .chain(robot, "base", "link2", "Elbow")
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect("compiles");
        let code = std::fs::read_to_string(&written[0]).expect("read");
        assert!(code.contains("pub struct Elbow;") && !code.contains("pub struct Planar2r;"));
        let err = Config::new()
            .chain(robot, "base", "nowhere", "X")
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect_err("the build must fail");
        assert!(
            err.to_string().contains("no link or frame named `nowhere`"),
            "{err}"
        );
    }

    #[test]
    fn a_warning_is_one_directive() {
        let line = warning_directive("joint `j\ncargo:rustc-cfg=injected\r\u{1b}[2J`");
        assert_eq!(line.lines().count(), 1, "{line}");
        assert_eq!(
            line,
            "cargo:warning=joint `j\\ncargo:rustc-cfg=injected\\r\\u{1b}[2J`"
        );
        let path = Path::new("robots/arm\ncargo:rustc-cfg=injected.yaml");
        assert!(matches!(directive_path(path), Err(Error::Config { .. })));
    }

    #[test]
    fn bad_type_names_are_errors() {
        let dir = tempfile::tempdir().expect("temp dir");
        let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/planar_2r.yaml");
        for name in [
            "my arm", "", "Self", "self", "fn", "Option", "Some", "f64", "2Arms",
        ] {
            let err = Config::new()
                .chain(robot, "base", "link2", name)
                .out_dir(dir.path())
                .quiet()
                .compile()
                .expect_err(name);
            assert!(
                err.to_string().contains(&format!("type name `{name}`")),
                "{name}: {err}"
            );
        }
        let err = Config::new()
            .chain(robot, "base", "link2", "Arm")
            .chain(robot, "base", "link1", "Arm")
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect_err("one type name twice");
        assert!(
            err.to_string().contains("two chains are named `Arm`"),
            "{err}"
        );
    }

    #[test]
    fn two_robot_files_with_one_stem_are_an_error() {
        let dir = tempfile::tempdir().expect("temp dir");
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/planar_2r.yaml"
        ))
        .expect("read");
        for sub in ["a", "b"] {
            std::fs::create_dir_all(dir.path().join(sub)).expect("dir");
            std::fs::write(dir.path().join(sub).join("arm.yaml"), &text).expect("write");
        }
        let err = Config::new()
            .robot(dir.path().join("a/arm.yaml"))
            .robot(dir.path().join("b/arm.yaml"))
            .out_dir(dir.path())
            .quiet()
            .compile()
            .expect_err("one output file for two robots");
        assert!(
            err.to_string()
                .contains("would both be generated into `arm.rs`"),
            "{err}"
        );
        // Nothing was written.
        assert!(!dir.path().join("arm.rs").exists());
    }
}
