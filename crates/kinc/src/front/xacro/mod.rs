//! xacro front-end: robot descriptions as vendors ship them, expanded without ROS or Python.
//!
//! A xacro file is expanded into a URDF document ([`expand`], [`expand_str`]), which the URDF
//! front-end then reads into the same IR as a flat URDF ([`Expansion::load`]). Every output
//! element and attribute remembers the xacro source that produced it, so that every
//! diagnostic, of the expansion (an unknown macro, a missing parameter, an undefined
//! property, a bad expression, an include that is not found, recursion without end) or of
//! the URDF it produced (a joint whose child does not exist), points at the xacro file, line
//! and column, with notes for the macro calls and includes around it:
//!
//! ```text
//! error[unknown-link]: joint `joint_1`'s child refers to link `link_1x`, which does not exist
//!  --> urdf/arm_macro.xacro:12:16
//!    = note: in macro `arm` called at arm.urdf.xacro:4:3
//! ```
//!
//! # What is read
//!
//! * `xacro:property` (`value`, `default`, `remove`, `scope="parent|global"`, `lazy_eval`),
//!   block properties and `xacro:insert_block`;
//! * `${...}` expressions in the Python subset of [`expr`], and the substitutions
//!   `$(arg NAME)`, `$(find PKG)`, `$(eval EXPR)`, `$(dirname)`, and `$(env NAME)` /
//!   `$(optenv NAME DEFAULT)` only with [`Options::allow_env`]; `$${` is a literal `${`;
//! * `xacro:macro` with parameters, defaults (`:=`), forwarded parameters (`:=^`, `:=^|default`),
//!   block parameters (`*block`, `**content`), macros defined inside macros, recursion (up to
//!   [`Limits::macro_depth`]), `xacro:call macro="..."`, and namespaced macros (`xacro:ns.name`);
//! * `xacro:if` and `xacro:unless`, `xacro:include` (relative names, `$(find pkg)`, `ns`,
//!   `optional`), `xacro:arg` with defaults, `xacro:element` and `xacro:attribute`;
//! * `xacro.load_yaml(file)` (see [`yaml`]), with `!degrees` and `!radians`.
//!
//! # What is not
//!
//! Glob patterns in `xacro:include`, `$(anon)` and `$(cwd)`, evaluated comments
//! (`xacro:eval-comments`), `xacro:targetNamespace`, Python beyond [`expr`]'s subset
//! (comprehensions, lambdas, keyword arguments, bitwise operators, integers beyond 64 bits),
//! and the length tags of `load_yaml`. Each is reported where it is used, never skipped
//! silently.
//!
//! # Bounds
//!
//! A file is untrusted input: includes, macro recursion, nesting, the number of elements and
//! bytes produced, the files read and their size, and the substitutions evaluated are all
//! bounded ([`Limits`]); an expression's length, nesting and the values it builds are bounded
//! in [`expr`]. Exceeding a bound is a located error ([`Code::ExpansionTooLarge`],
//! [`Code::RecursionTooDeep`]). Files are read only inside the top-level file's directory,
//! the package holding it, and the packages `$(find)` resolved; anything else is
//! [`Code::FileNotAllowed`]. The environment is read only when allowed.
//!
//! # Example
//!
//! ```
//! use kinc::front::xacro::{Options, expand_str};
//! let text = r#"<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
//!   <xacro:property name="length" value="0.5"/>
//!   <xacro:macro name="segment" params="name parent *origin">
//!     <link name="${name}"/>
//!     <joint name="${name}_joint" type="revolute">
//!       <parent link="${parent}"/><child link="${name}"/>
//!       <xacro:insert_block name="origin"/>
//!       <limit lower="${-pi/2}" upper="${pi/2}" effort="1" velocity="1"/>
//!     </joint>
//!   </xacro:macro>
//!   <link name="base"/>
//!   <xacro:segment name="upper" parent="base"><origin xyz="0 0 ${length}"/></xacro:segment>
//! </robot>"#;
//! let expansion = expand_str("arm.urdf.xacro", text, &Options::new());
//! assert!(expansion.diagnostics.is_empty(), "{:?}", expansion.diagnostics);
//! assert!(expansion.urdf.as_deref().unwrap().contains(r#"<limit lower="-1.5707963267948966""#));
//! let loaded = expansion.load();
//! assert_eq!(loaded.model.unwrap().dof(), 1);
//!
//! // An error in a macro body is reported where it is written, with the call as a note.
//! let bad = text.replace("${parent}", "${parnet}");
//! let loaded = expand_str("arm.urdf.xacro", &bad, &Options::new()).load();
//! let d = &loaded.diagnostics[0];
//! assert_eq!(d.code, kinc::diag::Code::UndefinedProperty);
//! assert_eq!((d.span.line, d.span.column), (6, 23));
//! assert_eq!(d.notes, ["in macro `segment` called at arm.urdf.xacro:12:3"]);
//! ```

pub mod expr;
pub mod yaml;

mod expand;
mod output;
mod packages;
mod tree;

use crate::diag::{Code, Diagnostic, SourceFile, Span};
use crate::front::Loaded;
use crate::ir::Robot;
use output::SourceMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Bounds on an expansion.
///
/// ```
/// let limits = kinc::front::xacro::Limits::default();
/// assert!(limits.macro_depth >= 32 && limits.elements >= 100_000);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct Limits {
    /// How deeply includes may nest.
    pub include_depth: usize,
    /// How deeply macro calls may nest (recursion included).
    pub macro_depth: usize,
    /// How deeply elements, macro bodies, includes and property definitions may nest
    /// altogether.
    pub nesting: usize,
    /// How many elements the expansion may produce.
    pub elements: usize,
    /// How many bytes of element and attribute text the expansion may produce.
    pub output_bytes: usize,
    /// How many files (xacro and YAML) may be read.
    pub files: usize,
    /// The largest file read, in bytes.
    pub file_bytes: usize,
    /// How many texts with substitutions may be evaluated.
    pub evaluations: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            include_depth: 32,
            macro_depth: 64,
            nesting: 160,
            elements: 500_000,
            output_bytes: 64 << 20,
            files: 1_000,
            file_bytes: 16 << 20,
            evaluations: 2_000_000,
        }
    }
}

/// What an expansion may read: packages, xacro args, the environment.
///
/// ```
/// use kinc::front::xacro::Options;
/// let mut options = Options::new();
/// options.package("ur_description", "vendor/ur_description").arg("ur_type", "ur5e");
/// ```
#[derive(Debug, Clone, Default)]
pub struct Options {
    packages: Vec<(String, PathBuf)>,
    package_paths: Vec<PathBuf>,
    environment_paths: Vec<PathBuf>,
    args: Vec<(String, String)>,
    allow_env: bool,
    limits: Limits,
}

impl Options {
    /// No packages, no args, no environment.
    pub fn new() -> Self {
        Options::default()
    }

    /// The search directories of the environment: each directory of `ROS_PACKAGE_PATH`, and
    /// `share/` of each directory of `AMENT_PREFIX_PATH`. `$(env)` stays off.
    pub fn from_environment() -> Self {
        let mut options = Options::new();
        let split = |name: &str| -> Vec<PathBuf> {
            std::env::var_os(name)
                .map(|v| {
                    std::env::split_paths(&v)
                        .filter(|p| !p.as_os_str().is_empty())
                        .collect()
                })
                .unwrap_or_default()
        };
        options.environment_paths = split("ROS_PACKAGE_PATH");
        options.environment_paths.extend(
            split("AMENT_PREFIX_PATH")
                .into_iter()
                .map(|p| p.join("share")),
        );
        options
    }

    /// `$(find name)` is `dir`.
    pub fn package(&mut self, name: impl Into<String>, dir: impl Into<PathBuf>) -> &mut Self {
        self.packages.push((name.into(), dir.into()));
        self
    }

    /// Packages are also searched for under `dir` (by their `package.xml`).
    pub fn package_path(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.package_paths.push(dir.into());
        self
    }

    /// `$(arg name)` is `value` (over the file's `<xacro:arg>` default).
    pub fn arg(&mut self, name: impl Into<String>, value: impl Into<String>) -> &mut Self {
        let name = name.into();
        self.args.retain(|(n, _)| *n != name);
        self.args.push((name, value.into()));
        self
    }

    /// Whether `$(env)` and `$(optenv)` may read environment variables (off by default).
    pub fn allow_env(&mut self, allow: bool) -> &mut Self {
        self.allow_env = allow;
        self
    }

    /// Replaces the bounds.
    pub fn limits(&mut self, limits: Limits) -> &mut Self {
        self.limits = limits;
        self
    }
}

/// A xacro file expanded to URDF.
#[derive(Debug)]
pub struct Expansion {
    /// The top-level xacro file.
    pub source: SourceFile,
    /// The URDF text, when the expansion had no error.
    pub urdf: Option<String>,
    /// Every file read (xacro and YAML), the top-level file first: what a build must
    /// watch for changes.
    pub files: Vec<PathBuf>,
    /// The expansion's errors and warnings, located in the xacro files.
    pub diagnostics: Vec<Diagnostic>,
    sources: Vec<Arc<SourceFile>>,
    map: SourceMap,
}

impl Expansion {
    /// Whether the expansion had an error.
    pub fn has_errors(&self) -> bool {
        crate::diag::has_errors(&self.diagnostics)
    }

    /// Reads the expanded URDF into a validated model, with every diagnostic (of the
    /// expansion, the URDF front-end and validation) located in the xacro sources.
    pub fn load(self) -> Loaded {
        let Expansion {
            source,
            urdf,
            mut diagnostics,
            sources,
            map,
            ..
        } = self;
        let urdf = match urdf {
            Some(urdf) if !crate::diag::has_errors(&diagnostics) => urdf,
            _ => {
                return Loaded {
                    source,
                    model: None,
                    diagnostics,
                };
            }
        };
        let expanded = SourceFile::new(source.path.clone(), urdf);
        let remap = |d: Diagnostic| relocate(d, &sources, &map);
        let model = match crate::front::urdf::parse(&expanded) {
            Ok((robot, warnings)) => {
                diagnostics.extend(warnings.into_iter().map(remap));
                let validated = crate::valid::validate(robot);
                diagnostics.extend(validated.diagnostics.into_iter().map(remap));
                validated.model
            }
            Err(errors) => {
                diagnostics.extend(errors.into_iter().map(remap));
                None
            }
        };
        Loaded {
            source,
            model,
            diagnostics,
        }
    }
}

/// Moves a diagnostic on the expanded text to the xacro source that produced it.
fn relocate(mut d: Diagnostic, sources: &[Arc<SourceFile>], map: &SourceMap) -> Diagnostic {
    if !d.span.is_known() {
        return d;
    }
    let Some((origin, range)) = map.locate(d.span.range()) else {
        return d;
    };
    let file = &sources[origin.file];
    d.span = file.span(range.start, range.end);
    d.file = (origin.file != 0).then(|| file.clone());
    d.notes
        .extend(output::notes(&origin.stack, |f| &sources[f]));
    d
}

/// Reads and expands a xacro file.
pub fn expand(path: impl AsRef<Path>, options: &Options) -> Expansion {
    let path = path.as_ref();
    let shown = path.display().to_string();
    match crate::front::read_limited(path, options.limits.file_bytes as u64) {
        Ok(bytes) => match String::from_utf8(bytes) {
            Ok(text) => expand_str(&shown, &text, options),
            Err(_) => failed(
                &shown,
                "",
                Code::NotText,
                format!("`{shown}` is not UTF-8 text"),
            ),
        },
        Err(d) => failed(&shown, "", d.code, d.message),
    }
}

fn failed(path: &str, text: &str, code: Code, message: String) -> Expansion {
    let source = SourceFile::new(path, text);
    Expansion {
        diagnostics: vec![Diagnostic::error(code, message, Span::NONE)],
        sources: vec![Arc::new(source.clone())],
        source,
        urdf: None,
        files: vec![PathBuf::from(path)],
        map: SourceMap::default(),
    }
}

/// Expands xacro text; `path` names the file and is where relative includes start.
pub fn expand_str(path: &str, text: &str, options: &Options) -> Expansion {
    let mut expander = expand::Expander::new(path, text, options);
    let root = expander.run();
    let (urdf, map) = match root {
        Some(root) if !crate::diag::has_errors(&expander.diagnostics) => {
            let (text, map) = output::write(&root, &expander.namespaces);
            (Some(text), map)
        }
        _ => (None, SourceMap::default()),
    };
    let files = expander
        .files
        .iter()
        .filter_map(|f| f.path.clone())
        .collect();
    let sources: Vec<Arc<SourceFile>> = expander.files.iter().map(|f| f.source.clone()).collect();
    Expansion {
        source: (*sources[0]).clone(),
        urdf,
        files,
        diagnostics: expander.diagnostics,
        sources,
        map,
    }
}

/// Reads, expands and validates a xacro file.
pub fn load(path: impl AsRef<Path>, options: &Options) -> Loaded {
    expand(path, options).load()
}

/// Expands and validates xacro text; `path` names the file and is where relative includes
/// start. A file that holds nothing but white space is [`Code::EmptyFile`].
pub fn load_str(path: &str, text: &str, options: &Options) -> Loaded {
    let source = SourceFile::new(path, text);
    if text.trim_start_matches('\u{feff}').trim().is_empty() {
        return Loaded {
            diagnostics: vec![crate::front::empty::empty_file(&source, "is empty")],
            source,
            model: None,
        };
    }
    expand_str(path, text, options).load()
}

/// Expands xacro text and reads the URDF into IR without validating it (see
/// [`crate::front::parse`]). Diagnostics are located in the xacro sources; the IR's spans
/// point into the top-level file where the element was written there, and are unknown
/// where it came from an included file.
pub fn parse(
    source: &SourceFile,
    options: &Options,
) -> Result<(Robot, Vec<Diagnostic>), Vec<Diagnostic>> {
    let expansion = expand_str(&source.path, &source.text, options);
    if expansion.has_errors() {
        return Err(expansion.diagnostics);
    }
    let Some(urdf) = &expansion.urdf else {
        return Err(expansion.diagnostics);
    };
    let expanded = SourceFile::new(source.path.clone(), urdf.as_str());
    let remap = |d: Diagnostic| relocate(d, &expansion.sources, &expansion.map);
    let mut diagnostics = expansion.diagnostics.clone();
    match crate::front::urdf::parse(&expanded) {
        Ok((mut robot, warnings)) => {
            diagnostics.extend(warnings.into_iter().map(remap));
            let top = |span: &mut Span| {
                *span = match expansion.map.locate(span.range()) {
                    Some((origin, range)) if span.is_known() && origin.file == 0 => {
                        expansion.sources[0].span(range.start, range.end)
                    }
                    _ => Span::NONE,
                };
            };
            relocate_robot(&mut robot, top);
            Ok((robot, diagnostics))
        }
        Err(errors) => {
            diagnostics.extend(errors.into_iter().map(remap));
            Err(diagnostics)
        }
    }
}

/// Applies `f` to every span of a robot.
fn relocate_robot(robot: &mut Robot, mut f: impl FnMut(&mut Span)) {
    f(&mut robot.span);
    for link in &mut robot.links {
        f(&mut link.span);
    }
    for joint in &mut robot.joints {
        f(&mut joint.span);
        let s = &mut joint.spans;
        for span in [
            &mut s.parent,
            &mut s.child,
            &mut s.axis,
            &mut s.limits,
            &mut s.mimic,
        ] {
            f(span);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NS: &str = "xmlns:xacro=\"http://www.ros.org/wiki/xacro\"";

    /// The expansion of a robot body (wrapped in `<robot name="r">`).
    fn expand_body(body: &str, options: &Options) -> Expansion {
        expand_str(
            "r.urdf.xacro",
            &format!("<robot name=\"r\" {NS}>\n{body}\n</robot>\n"),
            options,
        )
    }

    /// The URDF of a body that must expand without diagnostics.
    fn urdf(body: &str) -> String {
        let e = expand_body(body, &Options::new());
        assert!(e.diagnostics.is_empty(), "{body}: {:#?}", e.diagnostics);
        e.urdf.expect("expanded")
    }

    /// The only diagnostic of a body: code, line, column and its notes.
    fn only_error(body: &str, options: &Options) -> Diagnostic {
        let e = expand_body(body, options);
        let errors: Vec<&Diagnostic> = e.diagnostics.iter().filter(|d| d.is_error()).collect();
        assert_eq!(errors.len(), 1, "{body}: {:#?}", e.diagnostics);
        assert!(e.urdf.is_none());
        errors[0].clone()
    }

    fn at(d: &Diagnostic) -> (Code, u32, u32) {
        (d.code, d.span.line, d.span.column)
    }

    /// A scratch directory, removed when dropped.
    struct Dir(PathBuf);

    impl Dir {
        fn new(name: &str) -> Dir {
            let dir =
                std::env::temp_dir().join(format!("kinc-xacro-{name}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).expect("temp dir");
            Dir(dir)
        }

        fn write(&self, name: &str, text: &str) -> PathBuf {
            let path = self.0.join(name);
            std::fs::create_dir_all(path.parent().expect("parent")).expect("dirs");
            std::fs::write(&path, text).expect("write");
            path
        }
    }

    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn properties_lazy_eager_blocks_and_scopes() {
        let out = urdf(
            r#"<xacro:property name="a" value="${b * 2}"/>
<xacro:property name="b" value="1.5"/>
<link name="l${a}"/>
<xacro:property name="c" value="${b}" lazy_eval="false"/>
<xacro:property name="b" value="7"/>
<link name="m${c}_${b}"/>
<xacro:property name="b" default="99"/>
<xacro:property name="d" default="4"/>
<link name="d${d}"/>
<xacro:property name="q" value="'1'"/>
<link name="x${q}"/>
<xacro:property name="blk"><link name="from_block"/></xacro:property>
<xacro:insert_block name="blk"/>
<xacro:macro name="set"><xacro:property name="up" value="set_in_macro" scope="parent"/><xacro:property name="g" value="global" scope="global"/></xacro:macro>
<xacro:set/>
<link name="${up}_${g}"/>
<xacro:property name="b" remove="true"/>
<link name="${'b' in python.dict(x=1) if False else 'removed'}"/>"#
                .replace("python.dict(x=1)", "[]")
                .as_str(),
        );
        for name in [
            "l3.0",
            "m1.5_7",
            "d4",
            "x1",
            "from_block",
            "set_in_macro_global",
            "removed",
        ] {
            assert!(
                out.contains(&format!("<link name=\"{name}\"/>")),
                "{name} in\n{out}"
            );
        }
    }

    #[test]
    fn circular_and_undefined_properties_are_located() {
        let d = only_error(
            "<xacro:property name=\"a\" value=\"${b}\"/>\n<xacro:property name=\"b\" value=\"${a}\"/>\n<link name=\"${a}\"/>",
            &Options::new(),
        );
        assert_eq!(d.code, Code::CircularProperty);
        let d = only_error(
            "<xacro:property name=\"length\" value=\"1\"/>\n<link name=\"${lenght + 1}\"/>",
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::UndefinedProperty, 3, 15));
        assert_eq!(d.hint.as_deref(), Some("did you mean `length`?"));
        let d = only_error("<link name=\"${1 +}\"/>", &Options::new());
        assert_eq!(at(&d), (Code::BadExpression, 2, 18));
        let d = only_error(
            "<xacro:if value=\"maybe\"><link name=\"x\"/></xacro:if>",
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::BadCondition, 2, 18));
    }

    #[test]
    fn macros_parameters_defaults_and_blocks() {
        let out = urdf(
            r#"<xacro:property name="c" value="red"/>
<xacro:macro name="m" params="name n:=2 c:=^ d:=^|blue *first **rest">
  <link name="${name}_${n}_${c}_${d}"><xacro:insert_block name="first"/><xacro:insert_block name="rest"/></link>
</xacro:macro>
<xacro:m name="a"><origin xyz="1 2 3"/><wrap><visual/><collision/></wrap></xacro:m>
<xacro:m name="b" n="${3 * 2}" d="green"><a/><b/></xacro:m>"#,
        );
        assert!(out.contains(r#"<link name="a_2_red_blue">"#), "{out}");
        assert!(
            out.contains(r#"<origin xyz="1 2 3"/>"#)
                && out.contains("<visual/>")
                && !out.contains("<wrap>"),
            "{out}"
        );
        assert!(out.contains(r#"<link name="b_6_red_green">"#), "{out}");
    }

    #[test]
    fn macro_call_errors_name_the_macro() {
        let m = "<xacro:macro name=\"arm\" params=\"prefix *origin\"><link name=\"${prefix}l\"/></xacro:macro>\n";
        let d = only_error(&format!("{m}<xacro:amr prefix=\"\"/>"), &Options::new());
        assert_eq!(at(&d), (Code::UnknownMacro, 3, 1));
        assert_eq!(d.hint.as_deref(), Some("the macros defined here: arm"));
        let d = only_error(
            "<xacro:macro name=\"arm_macro\"/>\n<xacro:arm_marco/>",
            &Options::new(),
        );
        assert_eq!(d.hint.as_deref(), Some("did you mean `xacro:arm_macro`?"));
        let d = only_error(
            &format!("{m}<xacro:arm><origin/></xacro:arm>"),
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::MissingParameter, 3, 1));
        assert!(d.message.contains("`prefix`"), "{d}");
        let d = only_error(
            &format!("{m}<xacro:arm prefix=\"\" prefx=\"\"><origin/></xacro:arm>"),
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::UnknownParameter, 3, 22));
        let d = only_error(&format!("{m}<xacro:arm prefix=\"\"/>"), &Options::new());
        assert_eq!(at(&d), (Code::MissingParameter, 3, 1));
        let d = only_error(
            &format!("{m}<xacro:arm prefix=\"\"><origin/><extra/></xacro:arm>"),
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::UnknownParameter, 3, 31));
        // An error inside a macro body points into the body, with the call as a note.
        let d = only_error(
            "<xacro:macro name=\"inner\" params=\"v\">\n  <link name=\"${v + 1}\"/>\n</xacro:macro>\n<xacro:macro name=\"outer\">\n  <xacro:inner v=\"'text'\"/>\n</xacro:macro>\n<xacro:outer/>",
            &Options::new(),
        );
        assert_eq!(at(&d), (Code::BadExpression, 3, 17));
        assert_eq!(
            d.notes,
            [
                "in macro `inner` called at r.urdf.xacro:6:3",
                "in macro `outer` called at r.urdf.xacro:8:1"
            ]
        );
    }

    #[test]
    fn recursion_is_bounded_and_conditional_recursion_works() {
        let out = urdf(
            r#"<xacro:macro name="chain" params="n">
  <link name="l${n}"/>
  <xacro:if value="${n > 0}"><xacro:chain n="${n - 1}"/></xacro:if>
</xacro:macro>
<xacro:chain n="5"/>"#,
        );
        assert_eq!(out.matches("<link name=\"l").count(), 6);
        let d = only_error(
            "<xacro:macro name=\"forever\"><xacro:forever/></xacro:macro>\n<xacro:forever/>",
            &Options::new(),
        );
        assert_eq!(d.code, Code::RecursionTooDeep);
        // Exponential expansion stops at the element bound.
        let mut body = String::from("<xacro:macro name=\"m0\"><link name=\"x\"/></xacro:macro>\n");
        for i in 1..40 {
            body.push_str(&format!(
                "<xacro:macro name=\"m{i}\"><xacro:m{}/><xacro:m{}/></xacro:macro>\n",
                i - 1,
                i - 1
            ));
        }
        body.push_str("<xacro:m39/>");
        let e = expand_body(&body, &Options::new());
        assert!(
            e.diagnostics
                .iter()
                .any(|d| d.code == Code::ExpansionTooLarge),
            "{:?}",
            e.diagnostics
        );
        // So does a string doubled in properties.
        let mut body = String::from("<xacro:property name=\"p0\" value=\"xxxxxxxxxxxxxxxx\"/>\n");
        for i in 1..64 {
            body.push_str(&format!(
                "<xacro:property name=\"p{i}\" value=\"${{p{0}}}${{p{0}}}\"/>\n",
                i - 1
            ));
        }
        body.push_str("<link name=\"${p63}\"/>");
        let e = expand_body(&body, &Options::new());
        assert!(
            e.diagnostics
                .iter()
                .any(|d| d.code == Code::ExpansionTooLarge),
            "{:?}",
            e.diagnostics
        );
    }

    #[test]
    fn conditionals_elements_attributes_and_calls() {
        let out = urdf(
            r#"<xacro:property name="kind" value="revolute"/>
<xacro:if value="${kind == 'revolute'}"><link name="yes"/></xacro:if>
<xacro:unless value="true"><link name="no"/></xacro:unless>
<xacro:if value="0"><link name="zero"/></xacro:if>
<xacro:element xacro:name="${'li' + 'nk'}" name="made"><xacro:attribute name="extra" value="${1+1}"/></xacro:element>
<xacro:macro name="named"><link name="called"/></xacro:macro>
<xacro:call macro="${'na' + 'med'}"/>
<link name="$${literal}"/>"#,
        );
        assert!(
            out.contains("\"yes\"") && !out.contains("\"no\"") && !out.contains("zero"),
            "{out}"
        );
        assert!(out.contains(r#"<link name="made" extra="2"/>"#), "{out}");
        assert!(out.contains(r#"<link name="called"/>"#), "{out}");
        assert!(out.contains(r#"<link name="${literal}"/>"#), "{out}");
        let d = only_error("<xacro:element xacro:name=\"bad name\"/>", &Options::new());
        assert_eq!(d.code, Code::BadValue);
    }

    #[test]
    fn args_eval_and_the_environment() {
        let mut options = Options::new();
        options.arg("given", "0.25");
        let e = expand_body(
            r#"<xacro:arg name="given" default="1"/>
<xacro:arg name="other" default="$(arg given)x"/>
<link name="$(arg given)_$(arg other)_$(eval given * 4)_${$(arg given) * 2}"/>"#,
            &options,
        );
        assert!(e.diagnostics.is_empty(), "{:?}", e.diagnostics);
        assert!(
            e.urdf
                .as_deref()
                .unwrap_or("")
                .contains(r#"<link name="0.25_0.25x_1.0_0.5"/>"#),
            "{:?}",
            e.urdf
        );
        let d = only_error("<link name=\"$(arg missing)\"/>", &Options::new());
        assert_eq!(at(&d), (Code::BadArg, 2, 13));
        let d = only_error("<link name=\"$(env HOME)\"/>", &Options::new());
        assert_eq!(at(&d), (Code::EnvNotAllowed, 2, 13));
        let mut allowed = Options::new();
        allowed.allow_env(true);
        let e = expand_body(
            "<link name=\"$(optenv KINC_SURELY_UNSET fallback value)\"/>",
            &allowed,
        );
        assert!(
            e.urdf.as_deref().unwrap_or("").contains("fallback value"),
            "{:?}",
            e.diagnostics
        );
        let d = only_error("<link name=\"$(anon x)\"/>", &Options::new());
        assert_eq!(d.code, Code::UnsupportedXacro);
    }

    #[test]
    fn includes_namespaces_packages_and_yaml() {
        let dir = Dir::new("includes");
        dir.write("pkg/package.xml", "<package><name>my_pkg</name></package>");
        dir.write(
            "pkg/urdf/parts.xacro",
            &format!("<robot {NS}><xacro:property name=\"size\" value=\"2\"/><xacro:macro name=\"part\" params=\"n\"><link name=\"${{n}}_${{size}}\"/></xacro:macro></robot>"),
        );
        dir.write(
            "pkg/config/k.yaml",
            "links:\n  - {name: y1, z: !degrees 90}\n",
        );
        let top = dir.write(
            "top/robot.urdf.xacro",
            &format!(
                "<robot name=\"r\" {NS}>\n<xacro:include filename=\"$(find my_pkg)/urdf/parts.xacro\" ns=\"p\"/>\n<xacro:include filename=\"local.xacro\"/>\n<xacro:include filename=\"missing.xacro\" optional=\"true\"/>\n<xacro:p.part n=\"a\"/>\n<link name=\"${{p.size * 3}}\"/>\n<xacro:local/>\n<xacro:property name=\"k\" value=\"${{xacro.load_yaml('$(find my_pkg)/config/k.yaml')}}\"/>\n<link name=\"${{k['links'][0].name}}_${{k.links[0]['z'] == pi / 2}}\"/>\n</robot>\n"
            ),
        );
        dir.write("top/local.xacro", &format!("<robot {NS}><xacro:macro name=\"local\"><link name=\"local\"/></xacro:macro></robot>"));
        let mut options = Options::new();
        options.package("my_pkg", dir.0.join("pkg"));
        let e = expand(&top, &options);
        assert!(e.diagnostics.is_empty(), "{:#?}", e.diagnostics);
        let out = e.urdf.clone().expect("expanded");
        for name in ["a_2", "6", "local", "y1_True"] {
            assert!(
                out.contains(&format!("<link name=\"{name}\"/>")),
                "{name} in\n{out}"
            );
        }
        assert_eq!(e.files.len(), 4, "{:?}", e.files);

        // The same package found through a search directory.
        let mut search = Options::new();
        search.package_path(&dir.0);
        assert!(expand(&top, &search).diagnostics.is_empty());

        // Errors in an included file point into it, with the include as a note.
        dir.write(
            "top/broken.xacro",
            &format!("<robot {NS}>\n  <link name=\"${{nope}}\"/>\n</robot>"),
        );
        let broken = dir.write(
            "top/b.urdf.xacro",
            &format!(
                "<robot name=\"r\" {NS}>\n  <xacro:include filename=\"broken.xacro\"/>\n</robot>"
            ),
        );
        let e = expand(&broken, &options);
        let d = &e.diagnostics[0];
        assert_eq!(at(d), (Code::UndefinedProperty, 2, 17));
        assert!(
            d.file
                .as_ref()
                .is_some_and(|f| f.path.ends_with("top/broken.xacro")),
            "{d:?}"
        );
        assert_eq!(d.notes.len(), 1);
        assert!(
            d.notes[0].starts_with("in the file included at ")
                && d.notes[0].ends_with("b.urdf.xacro:2:3"),
            "{:?}",
            d.notes
        );

        for (include, code) in [
            ("nothing_here.xacro", Code::IncludeNotFound),
            ("../../../../../../etc/passwd", Code::FileNotAllowed),
            ("$(find no_such_pkg)/x.xacro", Code::UnknownPackage),
            ("b.urdf.xacro", Code::RecursionTooDeep),
        ] {
            let path = dir.write(
                "top/inc.urdf.xacro",
                &format!(
                    "<robot name=\"r\" {NS}>\n  <xacro:include filename=\"{include}\"/>\n</robot>"
                ),
            );
            let text = std::fs::read_to_string(&path).expect("read");
            let text = text.replace("b.urdf.xacro", "inc.urdf.xacro");
            std::fs::write(&path, &text).expect("write");
            let e = expand(&path, &options);
            assert_eq!(
                e.diagnostics.first().map(|d| (d.code, d.span.line)),
                Some((code, 2)),
                "{include}: {:#?}",
                e.diagnostics
            );
        }
        let bad_yaml = dir.write("top/bad.yaml", "a: [1, 2\n");
        let path = dir.write("top/y.urdf.xacro", &format!("<robot name=\"r\" {NS}>\n  <link name=\"${{xacro.load_yaml('bad.yaml')}}\"/>\n</robot>"));
        let e = expand(&path, &options);
        let d = &e.diagnostics[0];
        assert_eq!(d.code, Code::Syntax);
        assert_eq!(
            d.file.as_ref().map(|f| PathBuf::from(&f.path)),
            Some(bad_yaml)
        );
        assert!(
            d.notes[0].starts_with("read by xacro.load_yaml at"),
            "{:?}",
            d.notes
        );
    }

    #[test]
    fn urdf_errors_point_at_the_xacro_source() {
        let text = format!(
            "<robot name=\"r\" {NS}>\n  <xacro:macro name=\"j\" params=\"child\">\n    <joint name=\"j\" type=\"fixed\">\n      <parent link=\"a\"/>\n      <child link=\"${{child}}\"/>\n      <axis xyz=\"0 0 1 x\"/>\n    </joint>\n  </xacro:macro>\n  <link name=\"a\"/>\n  <xacro:j child=\"b\"/>\n</robot>\n"
        );
        let loaded = expand_str("r.urdf.xacro", &text, &Options::new()).load();
        let d = &loaded.diagnostics[0];
        // The stray `x` of the axis, at its exact column in the macro body.
        assert_eq!(at(d), (Code::BadNumber, 6, 24));
        assert_eq!(d.notes, ["in macro `j` called at r.urdf.xacro:10:3"]);
        let fixed = text.replace(" x\"", "\"");
        let loaded = expand_str("r.urdf.xacro", &fixed, &Options::new()).load();
        let d = &loaded.diagnostics[0];
        // Validation: the child link does not exist, located at the substituted value.
        assert_eq!(at(d), (Code::UnknownLink, 5, 20));
        assert!(
            loaded
                .render(false)
                .contains("note: in macro `j` called at r.urdf.xacro:10:3")
        );
    }

    #[test]
    fn malformed_and_empty_files() {
        let e = expand_str("x.xacro", "<robot><xacro:if/></robot>", &Options::new());
        assert_eq!(e.diagnostics[0].code, Code::Syntax);
        assert!(
            e.diagnostics[0]
                .hint
                .as_deref()
                .unwrap_or("")
                .contains("xmlns:xacro")
        );
        assert_eq!(
            load_str("x.xacro", " \n", &Options::new()).diagnostics[0].code,
            Code::EmptyFile
        );
        assert_eq!(
            crate::front::load_str("x.urdf.xacro", "<!-- -->").diagnostics[0].code,
            Code::EmptyFile
        );
        let loaded = crate::front::load_str(
            "x.urdf.xacro",
            &format!("<robot name=\"r\" {NS}><link name=\"a\"/></robot>"),
        );
        assert!(
            loaded.diagnostics.is_empty() && loaded.model.is_some(),
            "{:?}",
            loaded.diagnostics
        );
    }
}
