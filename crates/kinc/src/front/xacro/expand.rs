//! The element walker: properties, macros, conditionals, includes and substitutions, in
//! document order, as xacro's "in-order" processing does.
//!
//! Scopes follow xacro's: a macro body sees a new scope whose parent is the caller's (so a
//! macro reads its caller's properties), property values are kept as text and evaluated on
//! first use in the scope that defined them (unless `lazy_eval="false"`), `scope="parent"`
//! and `scope="global"` write outward, and an include with `ns` puts the included file's
//! properties and macros under that name.

use super::expr::{self, Env, ErrorKind, Failure, Value};
use super::output::{Frame, Origin, OutAttribute, OutElement, OutNode, Stack};
use super::packages::{Packages, normalize, shown};
use super::tree::{self, Attribute, Element, FileId, Node};
use super::{Limits, Options};
use crate::diag::{Code, Diagnostic, SourceFile, did_you_mean};
use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

/// Errors after which the expansion stops.
const MAX_ERRORS: usize = 50;

/// A source file of the expansion.
#[derive(Debug)]
pub struct File {
    /// The text, for diagnostics.
    pub source: Arc<SourceFile>,
    /// The path it was read from, as shown (relative paths are relative to the current
    /// directory); `None` for the YAML and xacro files that were not read from disk.
    pub path: Option<PathBuf>,
}

/// Why a step of the expansion did not produce its output. The diagnostic is already in
/// [`Expander::diagnostics`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reported;

type Step<T = ()> = Result<T, Reported>;

/// A place in a source file, with the calls around it.
#[derive(Debug, Clone)]
struct At {
    file: FileId,
    range: Range<usize>,
    /// Whether `range` holds the text being evaluated byte for byte.
    exact: bool,
    stack: Stack,
}

impl At {
    fn origin(&self) -> Origin {
        Origin {
            file: self.file,
            range: self.range.clone(),
            exact: self.exact,
            stack: self.stack.clone(),
        }
    }

    /// The part of this place at `offsets` within its text (all of it unless exact).
    fn part(&self, offsets: Range<usize>) -> At {
        if !self.exact {
            return self.clone();
        }
        let start = (self.range.start + offsets.start).min(self.range.end);
        let end = (self.range.start + offsets.end).clamp(start, self.range.end);
        At {
            range: start..end.max(start),
            ..self.clone()
        }
    }
}

type TableId = usize;
type MacroScopeId = usize;

/// A property table: a macro call's scope, an include namespace, or the document's.
#[derive(Debug)]
struct Table {
    parent: Option<TableId>,
    entries: HashMap<String, Entry>,
    /// An include namespace (`scope="parent"` from a macro skips these).
    namespace: bool,
}

#[derive(Debug, Clone)]
enum Entry {
    /// Text evaluated on first use, in the table that holds it.
    Lazy { text: String, at: At },
    /// Being evaluated (a second use is a circular definition).
    Resolving,
    /// Evaluated.
    Value(Value),
    /// Its evaluation failed (and was reported).
    Failed,
    /// A block: a block property (`Raw`, evaluated where it is inserted) or a macro's block
    /// parameter (evaluated by the caller).
    Block(Block),
}

#[derive(Debug, Clone)]
enum Block {
    Raw(Rc<Element>),
    Evaluated(Rc<OutElement>),
}

#[derive(Debug)]
struct MacroScope {
    parent: Option<MacroScopeId>,
    macros: HashMap<String, Rc<Macro>>,
    namespaces: HashMap<String, MacroScopeId>,
}

#[derive(Debug)]
struct Macro {
    name: String,
    params: Vec<Param>,
    body: Rc<Element>,
}

#[derive(Debug, Clone, PartialEq)]
struct Param {
    /// The name, with `*` or `**` for a block parameter.
    name: String,
    /// `:=default`, `:=^` (`forward` with no default) or `:=^|default`.
    default: Option<Default>,
}

#[derive(Debug, Clone, PartialEq)]
struct Default {
    forward: bool,
    text: Option<String>,
}

/// The expansion of one top-level file.
pub struct Expander<'o> {
    limits: &'o Limits,
    allow_env: bool,
    /// Every file read, the top-level file first.
    pub files: Vec<File>,
    /// Errors and warnings, located.
    pub diagnostics: Vec<Diagnostic>,
    /// Every prefix used by an output name, with its URI.
    pub namespaces: Vec<(String, String)>,
    args: HashMap<String, String>,
    packages: Packages,
    tables: Vec<Table>,
    macro_scopes: Vec<MacroScope>,
    /// The files being processed, innermost last (relative paths are relative to the last).
    file_stack: Vec<FileId>,
    stack: Stack,
    depth: usize,
    macro_depth: usize,
    elements: usize,
    bytes: usize,
    evaluations: usize,
    errors: usize,
    /// Set when a bound was exceeded: nothing more is expanded.
    stopped: bool,
    /// Set when an include failed: unknown macros are then not reported (they are most
    /// likely defined in the file that was not read).
    include_failed: bool,
}

impl<'o> Expander<'o> {
    /// An expander for a top-level file shown as `path`, with `text`.
    pub fn new(path: &str, text: &str, options: &'o Options) -> Self {
        let top_dir = Path::new(path)
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let mut search = options.package_paths.clone();
        search.extend(options.environment_paths.iter().cloned());
        Expander {
            limits: &options.limits,
            allow_env: options.allow_env,
            files: vec![File {
                source: Arc::new(SourceFile::new(path, text)),
                path: Some(PathBuf::from(path)),
            }],
            diagnostics: Vec::new(),
            namespaces: Vec::new(),
            args: options.args.iter().cloned().collect(),
            packages: Packages::new(options.packages.clone(), search, top_dir),
            tables: vec![Table {
                parent: None,
                entries: HashMap::new(),
                namespace: false,
            }],
            macro_scopes: vec![MacroScope {
                parent: None,
                macros: HashMap::new(),
                namespaces: HashMap::new(),
            }],
            file_stack: vec![0],
            stack: None,
            depth: 0,
            macro_depth: 0,
            elements: 0,
            bytes: 0,
            evaluations: 0,
            errors: 0,
            stopped: false,
            include_failed: false,
        }
    }

    /// Expands the top-level file; `None` when it is not XML or its root cannot be expanded.
    pub fn run(&mut self) -> Option<OutElement> {
        let source = self.files[0].source.clone();
        let root = self.parse_xml(0, &source.text)?;
        if root.xacro.is_some() {
            self.error(
                Code::Syntax,
                format!("the root element <{}> is a xacro instruction", root.name),
                &self.at_tag(&root),
                "a xacro file's root element is the document's, usually <robot name=\"...\">",
            );
            return None;
        }
        let mut out = self.new_element(&root, root.name.clone())?;
        for a in root.attributes.iter().filter(|a| !a.xacro) {
            if let Ok(v) = self.attribute_value(a, &root, 0) {
                out.set_attribute(v);
            }
        }
        let _ = self.children(&root, 0, 0, &mut out);
        Some(out)
    }

    // -----------------------------------------------------------------------------------------
    // Diagnostics.

    /// A diagnostic at `at`, in its file, with the call stack as notes.
    pub fn located(&self, mut d: Diagnostic, origin: &Origin, range: Range<usize>) -> Diagnostic {
        let file = &self.files[origin.file];
        d.span = file.source.span(range.start, range.end);
        if origin.file != 0 {
            d.file = Some(file.source.clone());
        }
        d.notes.extend(super::output::notes(&origin.stack, |f| {
            &self.files[f].source
        }));
        d
    }

    fn error(&mut self, code: Code, message: String, at: &At, hint: impl Into<String>) {
        let d = Diagnostic::error(code, message, crate::diag::Span::NONE).with_hint(hint);
        let d = self.located(d, &at.origin(), at.range.clone());
        self.diagnostics.push(d);
        self.errors += 1;
        if self.errors >= MAX_ERRORS {
            self.stopped = true;
        }
    }

    fn warning(&mut self, code: Code, message: String, at: &At, hint: impl Into<String>) {
        let d = Diagnostic::warning(code, message, crate::diag::Span::NONE).with_hint(hint);
        let d = self.located(d, &at.origin(), at.range.clone());
        self.diagnostics.push(d);
    }

    /// Reports that a bound was exceeded and stops the expansion.
    fn too_large(&mut self, what: String, at: &At, hint: &str) -> Reported {
        self.error(Code::ExpansionTooLarge, what, at, hint);
        self.stopped = true;
        Reported
    }

    fn at_tag(&self, e: &Element) -> At {
        At {
            file: e.file,
            range: e.tag.clone(),
            exact: false,
            stack: self.stack.clone(),
        }
    }

    fn at_attribute(&self, a: &Attribute, e: &Element) -> At {
        At {
            file: e.file,
            range: a.range.clone(),
            exact: a.exact,
            stack: self.stack.clone(),
        }
    }

    // -----------------------------------------------------------------------------------------
    // Reading files.

    fn parse_xml(&mut self, file: FileId, text: &str) -> Option<Rc<Element>> {
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            nodes_limit: u32::try_from(self.limits.elements.saturating_mul(4)).unwrap_or(u32::MAX),
            ..roxmltree::ParsingOptions::default()
        };
        let at = |range: Range<usize>| At {
            file,
            range,
            exact: false,
            stack: self.stack.clone(),
        };
        match roxmltree::Document::parse_with_options(text, options) {
            Ok(document) => {
                match tree::build(
                    &document,
                    text,
                    file,
                    self.limits.nesting,
                    &mut self.namespaces,
                ) {
                    Ok(root) => Some(root),
                    Err(tag) => {
                        let at = at(tag);
                        self.too_large(
                            format!("elements nest deeper than {} levels", self.limits.nesting),
                            &at,
                            "robot descriptions nest a few levels deep; is this file generated in a loop?",
                        );
                        None
                    }
                }
            }
            Err(e) => {
                let source = self.files[file].source.clone();
                let pos = e.pos();
                let span = source.span_at(pos.row as usize, pos.col as usize, 1);
                let (message, hint) = match &e {
                    roxmltree::Error::UnknownNamespace(prefix, _) if prefix == "xacro" => (
                        "the `xacro:` prefix is not declared".to_string(),
                        "declare it on the root element: xmlns:xacro=\"http://www.ros.org/wiki/xacro\"".to_string(),
                    ),
                    roxmltree::Error::NoRootNode => (
                        "the file holds no XML element".to_string(),
                        "a xacro file needs a root element, usually <robot>".to_string(),
                    ),
                    _ => (
                        format!("malformed XML: {}", e.to_string().replace(&format!(" at {pos}"), "")),
                        "check the XML here: every element closed, every attribute value quoted".to_string(),
                    ),
                };
                let code = if matches!(e, roxmltree::Error::NoRootNode) && file == 0 {
                    Code::EmptyFile
                } else {
                    Code::Syntax
                };
                let at = at(span.start..span.end);
                self.error(code, message, &at, hint);
                None
            }
        }
    }

    /// Resolves a file name written in the current file (absolute, or relative to the
    /// current file's directory) to the path shown and read.
    fn resolve_path(&self, name: &str) -> PathBuf {
        let path = Path::new(name);
        if path.is_absolute() {
            return normalize(path);
        }
        let current = self.file_stack.last().copied().unwrap_or(0);
        let dir = self.files[current]
            .path
            .as_deref()
            .and_then(Path::parent)
            .unwrap_or(Path::new(""));
        normalize(&dir.join(path))
    }

    /// Reads a file the policy allows, registering it. `what` names it in messages.
    fn read(&mut self, path: &Path, at: &At, what: &str) -> Step<FileId> {
        let path = &shown(path);
        let shown = path.display().to_string();
        match self.packages.check(path) {
            Err(()) => {
                self.error(
                    Code::FileNotAllowed,
                    format!("{what} `{shown}` is outside the directories kinc may read"),
                    at,
                    "files are read from the top-level file's directory and package, and from packages named with --package or found with --package-path",
                );
                return Err(Reported);
            }
            Ok(false) => {
                self.error(
                    Code::IncludeNotFound,
                    format!("{what} `{shown}` does not exist"),
                    at,
                    "check the file name; relative names are relative to the including file",
                );
                return Err(Reported);
            }
            Ok(true) => {}
        }
        if self.files.len() >= self.limits.files {
            return Err(self.too_large(
                format!("more than {} files are read", self.limits.files),
                at,
                "is an include repeated in a loop?",
            ));
        }
        let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
        if size > self.limits.file_bytes as u64 {
            return Err(self.too_large(
                format!(
                    "{what} `{shown}` is {size} bytes; at most {} are read",
                    self.limits.file_bytes
                ),
                at,
                "robot description files are far smaller; is this the right file?",
            ));
        }
        let read = crate::front::read_limited(path, self.limits.file_bytes as u64);
        if read.as_ref().is_err_and(|d| d.code == Code::TooLarge) {
            return Err(self.too_large(
                format!(
                    "{what} `{shown}` is larger than {} bytes, the most that is read",
                    self.limits.file_bytes
                ),
                at,
                "robot description files are far smaller; is this the right file?",
            ));
        }
        let text = match read {
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) if !text.contains('\0') => text,
                _ => {
                    self.error(
                        Code::NotText,
                        format!("{what} `{shown}` is not UTF-8 text"),
                        at,
                        "xacro and YAML files are UTF-8 text",
                    );
                    return Err(Reported);
                }
            },
            Err(e) => {
                self.error(
                    Code::Io,
                    format!("{what}: {}", e.message),
                    at,
                    "check the file's permissions",
                );
                return Err(Reported);
            }
        };
        self.files.push(File {
            source: Arc::new(SourceFile::new(shown, text)),
            path: Some(path.to_path_buf()),
        });
        Ok(self.files.len() - 1)
    }

    // -----------------------------------------------------------------------------------------
    // The walk.

    fn new_element(&mut self, source: &Element, name: String) -> Option<OutElement> {
        self.elements += 1;
        self.bytes += name.len() + 3;
        let at = self.at_tag(source);
        if self.elements > self.limits.elements {
            self.too_large(
                format!(
                    "the expansion has more than {} elements",
                    self.limits.elements
                ),
                &at,
                "is a macro called in a loop?",
            );
            return None;
        }
        Some(OutElement {
            name,
            attributes: Vec::new(),
            children: Vec::new(),
            origin: at.origin(),
        })
    }

    fn count_bytes(&mut self, n: usize, at: &At) -> Step {
        self.bytes += n;
        if self.bytes > self.limits.output_bytes {
            return Err(self.too_large(
                format!(
                    "the expansion is longer than {} bytes",
                    self.limits.output_bytes
                ),
                at,
                "is a macro called in a loop, or a string doubled many times?",
            ));
        }
        Ok(())
    }

    /// Expands the children of `parent` into `out`.
    fn children(
        &mut self,
        parent: &Element,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        self.depth += 1;
        if self.depth > self.limits.nesting {
            self.depth -= 1;
            let at = self.at_tag(parent);
            return Err(self.too_large(
                format!(
                    "elements, macro calls and includes nest deeper than {} levels",
                    self.limits.nesting
                ),
                &at,
                "is a macro calling itself without end?",
            ));
        }
        let result = self.children_inner(parent, table, macros, out);
        self.depth -= 1;
        result
    }

    fn children_inner(
        &mut self,
        parent: &Element,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        for child in &parent.children {
            if self.stopped {
                return Err(Reported);
            }
            match child {
                Node::Text { text, range, exact } => {
                    if text.trim().is_empty() {
                        continue;
                    }
                    let at = At {
                        file: parent.file,
                        range: range.clone(),
                        exact: *exact,
                        stack: self.stack.clone(),
                    };
                    if let Ok(v) = self.eval_text(text, &at, table) {
                        let s = v.to_string();
                        self.count_bytes(s.len(), &at)?;
                        out.children.push(OutNode::Text(s));
                    }
                }
                Node::Comment(c) => {
                    if !c.contains("--") && !c.ends_with('-') {
                        out.children.push(OutNode::Comment(c.clone()));
                    }
                }
                Node::Element(e) => {
                    // One failed instruction is reported and skipped; the rest goes on.
                    let _ = self.element(e, table, macros, out);
                }
            }
        }
        Ok(())
    }

    fn element(
        &mut self,
        e: &Rc<Element>,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        let Some(instruction) = e.xacro.as_deref() else {
            return self.literal(e, e.name.clone(), table, macros, out);
        };
        match instruction {
            "include" => {
                let included = self.include(e, table, macros, out);
                self.include_failed |= included.is_err();
                included
            }
            "property" => self.property(e, table),
            "macro" => self.define_macro(e, macros),
            "arg" => self.arg(e, table),
            "if" | "unless" => {
                let value = self.required(e, "value")?;
                let at = self.at_attribute(value, e);
                let v = self.eval_text(&value.value, &at, table)?;
                let keep = self.condition(&v, &value.value, &at)?;
                if keep == (instruction == "if") {
                    self.children(e, table, macros, out)?;
                }
                Ok(())
            }
            "insert_block" => self.insert_block(e, table, macros, out),
            "element" => {
                let name = e
                    .attributes
                    .iter()
                    .find(|a| a.xacro && a.name.ends_with(":name"))
                    .ok_or_else(|| {
                        self.error(
                            Code::MissingAttribute,
                            "<xacro:element> has no `xacro:name` attribute".into(),
                            &self.at_tag(e),
                            "name the element: <xacro:element xacro:name=\"link\">",
                        );
                        Reported
                    })?;
                let at = self.at_attribute(name, e);
                let name = self.eval_text(&name.value, &at, table)?.to_string();
                self.check_name(&name, "element", &at)?;
                self.literal(e, name, table, macros, out)
            }
            "attribute" => {
                let name = self.required(e, "name")?;
                let value = self.required(e, "value")?;
                let name_at = self.at_attribute(name, e);
                let value_at = self.at_attribute(value, e);
                let name = self.eval_text(&name.value, &name_at, table)?.to_string();
                self.check_name(&name, "attribute", &name_at)?;
                let v = self.eval_text(&value.value, &value_at, table)?.to_string();
                self.count_bytes(name.len() + v.len() + 4, &value_at)?;
                out.set_attribute(OutAttribute {
                    name,
                    value: v,
                    origin: value_at.origin(),
                });
                Ok(())
            }
            "call" => {
                let m = self.required(e, "macro")?;
                let at = self.at_attribute(m, e);
                let name = self.eval_text(&m.value, &at, table)?.to_string();
                self.call(e, &name, Some("macro"), table, macros, out)
            }
            name => {
                let name = name.to_string();
                self.call(e, &name, None, table, macros, out)
            }
        }
    }

    /// An element that is not a xacro instruction, under `name`.
    fn literal(
        &mut self,
        e: &Rc<Element>,
        name: String,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        let mut element = self.new_element(e, name).ok_or(Reported)?;
        for a in e.attributes.iter().filter(|a| !a.xacro) {
            let v = self.attribute_value(a, e, table)?;
            element.set_attribute(v);
        }
        self.children(e, table, macros, &mut element)?;
        out.children.push(OutNode::Element(element));
        Ok(())
    }

    fn attribute_value(
        &mut self,
        a: &Attribute,
        e: &Element,
        table: TableId,
    ) -> Step<OutAttribute> {
        let at = self.at_attribute(a, e);
        let value = self.eval_text(&a.value, &at, table)?.to_string();
        self.count_bytes(a.name.len() + value.len() + 4, &at)?;
        let mut origin = at.origin();
        origin.exact &= value == a.value;
        Ok(OutAttribute {
            name: a.name.clone(),
            value,
            origin,
        })
    }

    fn check_name(&mut self, name: &str, what: &str, at: &At) -> Step {
        let valid = !name.is_empty()
            && name
                .chars()
                .next()
                .is_some_and(|c| c.is_alphabetic() || c == '_')
            && name
                .chars()
                .all(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ':'))
            && name.matches(':').count() <= 1;
        if !valid {
            self.error(
                Code::BadValue,
                format!("`{name}` is not a valid XML {what} name"),
                at,
                "XML names start with a letter or `_` and hold letters, digits, `_`, `-` and `.`",
            );
            return Err(Reported);
        }
        let prefix = tree::prefix(name);
        if !prefix.is_empty() && !self.namespaces.iter().any(|(p, _)| p == prefix) {
            self.error(
                Code::BadValue,
                format!("the prefix `{prefix}` of `{name}` is not declared"),
                at,
                format!("declare it on the root element: xmlns:{prefix}=\"...\""),
            );
            return Err(Reported);
        }
        Ok(())
    }

    fn required<'e>(&mut self, e: &'e Element, name: &str) -> Step<&'e Attribute> {
        match e.attribute(name) {
            Some(a) => Ok(a),
            None => {
                self.error(
                    Code::MissingAttribute,
                    format!("<{}> has no `{name}` attribute", e.name),
                    &self.at_tag(e),
                    format!("add {name}=\"...\""),
                );
                Err(Reported)
            }
        }
    }

    /// xacro's reading of a condition: `true`/`True`/`1` and `false`/`False`/`0` as text, or a
    /// value's truth.
    fn condition(&mut self, v: &Value, text: &str, at: &At) -> Step<bool> {
        let Value::Str(s) = v else {
            return Ok(v.truthy());
        };
        match &**s {
            "true" | "True" => Ok(true),
            "false" | "False" => Ok(false),
            other => match expr::parse_python_int(other) {
                Some(i) => Ok(i != 0),
                None => {
                    self.error(
                        Code::BadCondition,
                        if text == other {
                            format!("the condition `{text}` is not a boolean")
                        } else {
                            format!("the condition `{text}` is `{other}`, which is not a boolean")
                        },
                        at,
                        "a condition is true, false, 1, 0, or an expression such as ${x > 0}",
                    );
                    Err(Reported)
                }
            },
        }
    }

    // -----------------------------------------------------------------------------------------
    // Instructions.

    fn include(
        &mut self,
        e: &Rc<Element>,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        let filename = self.required(e, "filename")?;
        let at = self.at_attribute(filename, e);
        let name = self.eval_text(&filename.value, &at, table)?.to_string();
        let optional = match e.attribute("optional") {
            Some(a) => {
                let oat = self.at_attribute(a, e);
                let v = self.eval_text(&a.value, &oat, table)?;
                self.condition(&v, &a.value, &oat)?
            }
            None => false,
        };
        if name.contains(['*', '?', '[']) {
            self.error(
                Code::UnsupportedXacro,
                format!("the include `{name}` is a glob pattern, which kinc does not expand"),
                &at,
                "include each file by name",
            );
            return Err(Reported);
        }
        let path = self.resolve_path(&name);
        if optional && self.packages.check(&path) == Ok(false) {
            return Ok(());
        }
        if self.file_stack.len() > self.limits.include_depth {
            return Err(self.too_large(
                format!(
                    "includes nest deeper than {} files",
                    self.limits.include_depth
                ),
                &at,
                "does a file include itself?",
            ));
        }
        let canonical = std::fs::canonicalize(&path).ok();
        if let Some(c) = &canonical {
            let cycle = self.file_stack.iter().any(|f| {
                self.files[*f]
                    .path
                    .as_ref()
                    .and_then(|p| std::fs::canonicalize(p).ok())
                    .as_ref()
                    == Some(c)
            });
            if cycle {
                self.error(
                    Code::RecursionTooDeep,
                    format!("`{}` includes itself", path.display()),
                    &at,
                    "remove the include that closes the cycle",
                );
                return Err(Reported);
            }
        }
        let file = self.read(&path, &at, "the included file")?;
        let text = self.files[file].source.text.clone();
        let saved = self.stack.clone();
        self.stack = Some(Rc::new(Frame {
            macro_name: None,
            file: e.file,
            range: e.tag.clone(),
            parent: saved.clone(),
        }));
        let root = self.parse_xml(file, &text);
        let (table, macros) = match e.attribute("ns") {
            Some(ns) => {
                let nat = self.at_attribute(ns, e);
                let ns = match self.eval_text(&ns.value, &nat, table) {
                    Ok(v) => v.to_string(),
                    Err(r) => {
                        self.stack = saved;
                        return Err(r);
                    }
                };
                let t = self.new_table(Some(table), true);
                self.tables[table]
                    .entries
                    .insert(ns.clone(), Entry::Value(Value::Namespace(t)));
                let m = self.new_macro_scope(None);
                self.macro_scopes[macros].namespaces.insert(ns, m);
                (t, m)
            }
            None => (table, macros),
        };
        self.file_stack.push(file);
        let result = match root {
            Some(root) => self.children(&root, table, macros, out),
            None => Err(Reported),
        };
        self.file_stack.pop();
        self.stack = saved;
        result
    }

    fn new_table(&mut self, parent: Option<TableId>, namespace: bool) -> TableId {
        self.tables.push(Table {
            parent,
            entries: HashMap::new(),
            namespace,
        });
        self.tables.len() - 1
    }

    fn new_macro_scope(&mut self, parent: Option<MacroScopeId>) -> MacroScopeId {
        self.macro_scopes.push(MacroScope {
            parent,
            macros: HashMap::new(),
            namespaces: HashMap::new(),
        });
        self.macro_scopes.len() - 1
    }

    fn property(&mut self, e: &Rc<Element>, table: TableId) -> Step {
        let name_attribute = self.required(e, "name")?;
        let at = self.at_attribute(name_attribute, e);
        let name = self
            .eval_text(&name_attribute.value, &at, table)?
            .to_string();
        if !is_identifier(&name) || name.starts_with("__") {
            self.error(
                Code::BadValue,
                format!("the property name `{name}` is not a Python identifier"),
                &at,
                "property names are made of letters, digits and `_`, do not start with a digit or `__`, and are not Python keywords",
            );
            return Err(Reported);
        }
        let flag = |this: &mut Self, attribute: &str, default: bool| -> Step<bool> {
            match e.attribute(attribute) {
                None => Ok(default),
                Some(a) => {
                    let fat = this.at_attribute(a, e);
                    let v = this.eval_text(&a.value, &fat, table)?;
                    this.condition(&v, &a.value, &fat)
                }
            }
        };
        let remove = flag(self, "remove", false)?;
        let value = e.attribute("value");
        let default = e.attribute("default");
        if [value.is_some(), default.is_some(), remove]
            .iter()
            .filter(|b| **b)
            .count()
            > 1
        {
            self.error(
                Code::BadValue,
                format!("property `{name}` has more than one of `value`, `default` and `remove`"),
                &self.at_tag(e),
                "keep one of them",
            );
            return Err(Reported);
        }
        if remove {
            let mut t = Some(table);
            while let Some(id) = t {
                self.tables[id].entries.remove(&name);
                t = self.tables[id].parent;
            }
            return Ok(());
        }
        let value = match (value, default) {
            (_, Some(d)) if self.lookup(table, &name).is_some() => {
                let _ = d;
                return Ok(());
            }
            (_, Some(d)) => Some(d),
            (v, None) => v,
        };
        let mut lazy = flag(self, "lazy_eval", true)?;
        let target = match e.attribute("scope").map(|s| s.value.as_str()) {
            Some("global") => {
                lazy = false;
                0
            }
            Some("parent") => match self.tables[table].parent {
                Some(mut parent) => {
                    lazy = false;
                    if !self.tables[table].namespace {
                        while self.tables[parent].namespace {
                            match self.tables[parent].parent {
                                Some(p) => parent = p,
                                None => break,
                            }
                        }
                    }
                    parent
                }
                None => {
                    self.warning(
                        Code::BadValue,
                        format!("property `{name}` asks for the parent scope, but it is at the top level"),
                        &self.at_tag(e),
                        "remove scope=\"parent\"",
                    );
                    return Ok(());
                }
            },
            _ => table,
        };
        let Some(value) = value else {
            self.tables[target]
                .entries
                .insert(format!("**{name}"), Entry::Block(Block::Raw(e.clone())));
            return Ok(());
        };
        let vat = self.at_attribute(value, e);
        let entry = if lazy {
            match literal(Value::Str(value.value.as_str().into())) {
                Value::Str(text) => Entry::Lazy {
                    text: text.to_string(),
                    at: vat,
                },
                typed => Entry::Value(typed),
            }
        } else {
            match self.eval_text(&value.value, &vat, table) {
                Ok(v) => Entry::Value(literal(v)),
                Err(r) => {
                    // Its uses are not reported again.
                    self.tables[target].entries.insert(name, Entry::Failed);
                    return Err(r);
                }
            }
        };
        self.tables[target].entries.insert(name, entry);
        Ok(())
    }

    fn define_macro(&mut self, e: &Rc<Element>, macros: MacroScopeId) -> Step {
        let name_attribute = self.required(e, "name")?;
        let at = self.at_attribute(name_attribute, e);
        let mut name = name_attribute.value.trim().to_string();
        if let Some(stripped) = name.strip_prefix("xacro:") {
            name = stripped.to_string();
        }
        if name.is_empty() || name == "call" || name.contains('.') {
            self.error(
                Code::BadValue,
                format!("`{name}` cannot name a macro"),
                &at,
                "macro names are not empty, not `call`, and hold no `.` (it separates namespaces)",
            );
            return Err(Reported);
        }
        let params = match e.attribute("params") {
            Some(p) => match parse_params(&p.value) {
                Ok(params) => params,
                Err(message) => {
                    let pat = self.at_attribute(p, e);
                    self.error(
                        Code::BadValue,
                        message,
                        &pat,
                        "write params=\"a b:=1 *block\"",
                    );
                    return Err(Reported);
                }
            },
            None => Vec::new(),
        };
        let defined = Rc::new(Macro {
            name: name.clone(),
            params,
            body: e.clone(),
        });
        self.macro_scopes[macros].macros.insert(name, defined);
        Ok(())
    }

    fn arg(&mut self, e: &Rc<Element>, table: TableId) -> Step {
        let name = self.required(e, "name")?.value.clone();
        if self.args.contains_key(&name) {
            return Ok(());
        }
        let default = match e.attribute("default") {
            Some(d) => d,
            None => {
                // An arg without a default must come from the command line; its use reports it.
                return Ok(());
            }
        };
        let at = self.at_attribute(default, e);
        let v = self.eval_text(&default.value, &at, table)?.to_string();
        self.args.insert(name, v);
        Ok(())
    }

    fn insert_block(
        &mut self,
        e: &Rc<Element>,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        let name = self.required(e, "name")?;
        let at = self.at_attribute(name, e);
        let name = name.value.trim().to_string();
        let many = self.lookup(table, &format!("**{name}"));
        let block = match many {
            Some(b) => Some((b, true)),
            None => self.lookup(table, &format!("*{name}")).map(|b| (b, false)),
        };
        let Some((owner, content_only)) = block else {
            let blocks: Vec<String> = self
                .visible_names(table)
                .into_iter()
                .filter_map(|n| {
                    n.strip_prefix('*')
                        .map(|n| n.trim_start_matches('*').to_string())
                })
                .collect();
            let hint = match did_you_mean(&name, blocks.iter().map(String::as_str)) {
                Some(s) => format!("did you mean `{s}`?"),
                None => "declare it as a block parameter (params=\"*name\") or a block property"
                    .to_string(),
            };
            self.error(
                Code::UndefinedProperty,
                format!("no block named `{name}`"),
                &at,
                hint,
            );
            return Err(Reported);
        };
        let key = if content_only {
            format!("**{name}")
        } else {
            format!("*{name}")
        };
        match self.tables[owner].entries.get(&key).cloned() {
            Some(Entry::Block(Block::Evaluated(element))) => {
                if content_only {
                    out.children.extend(element.children.iter().cloned());
                } else {
                    out.children.push(OutNode::Element((*element).clone()));
                }
                self.elements += count_elements(&element);
                if self.elements > self.limits.elements {
                    return Err(self.too_large(
                        format!(
                            "the expansion has more than {} elements",
                            self.limits.elements
                        ),
                        &at,
                        "is a block inserted in a loop?",
                    ));
                }
                Ok(())
            }
            Some(Entry::Block(Block::Raw(element))) => self.children(&element, table, macros, out),
            _ => {
                self.error(
                    Code::UndefinedProperty,
                    format!("`{name}` is not a block"),
                    &at,
                    "insert a block parameter or a block property",
                );
                Err(Reported)
            }
        }
    }

    /// Every property name visible from `table`.
    fn visible_names(&self, table: TableId) -> Vec<String> {
        let mut names = Vec::new();
        let mut t = Some(table);
        while let Some(id) = t {
            names.extend(self.tables[id].entries.keys().cloned());
            t = self.tables[id].parent;
        }
        names
    }

    fn visible_macros(&self, scope: MacroScopeId) -> Vec<String> {
        let mut names = Vec::new();
        let mut s = Some(scope);
        while let Some(id) = s {
            names.extend(self.macro_scopes[id].macros.keys().cloned());
            for (ns, inner) in &self.macro_scopes[id].namespaces {
                names.extend(
                    self.macro_scopes[*inner]
                        .macros
                        .keys()
                        .map(|m| format!("{ns}.{m}")),
                );
            }
            s = self.macro_scopes[id].parent;
        }
        names.sort();
        names
    }

    fn find_macro(&self, scope: MacroScopeId, name: &str) -> Option<Rc<Macro>> {
        let mut s = Some(scope);
        while let Some(id) = s {
            if let Some(m) = self.macro_scopes[id].macros.get(name) {
                return Some(m.clone());
            }
            s = self.macro_scopes[id].parent;
        }
        None
    }

    fn find_macro_namespace(&self, scope: MacroScopeId, name: &str) -> Option<MacroScopeId> {
        let mut s = Some(scope);
        while let Some(id) = s {
            if let Some(m) = self.macro_scopes[id].namespaces.get(name) {
                return Some(*m);
            }
            s = self.macro_scopes[id].parent;
        }
        None
    }

    /// The macro `name` (possibly `ns.inner.name`) with the scopes it is called in.
    fn resolve_macro(
        &mut self,
        name: &str,
        table: TableId,
        macros: MacroScopeId,
    ) -> Option<(Rc<Macro>, TableId, MacroScopeId)> {
        if let Some(m) = self.find_macro(macros, name) {
            return Some((m, table, macros));
        }
        let mut parts: Vec<&str> = name.split('.').collect();
        let last = parts.pop()?;
        if parts.is_empty() {
            return None;
        }
        let (mut t, mut s) = (table, macros);
        for ns in parts {
            s = self.find_macro_namespace(s, ns)?;
            t = match self
                .lookup(t, ns)
                .and_then(|owner| self.tables[owner].entries.get(ns).cloned())
            {
                Some(Entry::Value(Value::Namespace(inner))) => inner,
                _ => return None,
            };
        }
        self.find_macro(s, last).map(|m| (m, t, s))
    }

    /// Calls macro `name` from element `e` (whose attribute `skip`, if any, is not a parameter).
    fn call(
        &mut self,
        e: &Rc<Element>,
        name: &str,
        skip: Option<&str>,
        table: TableId,
        macros: MacroScopeId,
        out: &mut OutElement,
    ) -> Step {
        let at = self.at_tag(e);
        let Some((m, table, macros)) = self.resolve_macro(name, table, macros) else {
            if self.include_failed {
                return Err(Reported);
            }
            let known = self.visible_macros(macros);
            let hint = match did_you_mean(name, known.iter().map(String::as_str)) {
                Some(s) => format!("did you mean `xacro:{s}`?"),
                None if known.is_empty() => {
                    "no macro is defined here; is an <xacro:include> missing?".to_string()
                }
                None => format!(
                    "the macros defined here: {}",
                    known
                        .iter()
                        .take(12)
                        .cloned()
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            };
            self.error(
                Code::UnknownMacro,
                format!("unknown macro `xacro:{name}`"),
                &at,
                hint,
            );
            return Err(Reported);
        };
        if self.macro_depth >= self.limits.macro_depth {
            self.error(
                Code::RecursionTooDeep,
                format!(
                    "macro calls nest deeper than {} levels (calling `{name}`)",
                    self.limits.macro_depth
                ),
                &at,
                "does the macro call itself without a condition that ends it?",
            );
            self.stopped = true;
            return Err(Reported);
        }
        let scoped = self.new_table(Some(table), false);
        let scoped_macros = self.new_macro_scope(Some(macros));
        let mut remaining: Vec<Param> = m.params.clone();
        let mut failed = false;
        for a in &e.attributes {
            if a.xacro || Some(a.name.as_str()) == skip {
                continue;
            }
            let aat = self.at_attribute(a, e);
            let Some(i) = remaining.iter().position(|p| p.name == a.name) else {
                let params: Vec<&str> = m
                    .params
                    .iter()
                    .map(|p| p.name.as_str())
                    .filter(|p| !p.starts_with('*'))
                    .collect();
                let hint = match did_you_mean(&a.name, params.iter().copied()) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None if params.is_empty() => format!("macro `{}` takes no parameters", m.name),
                    None => format!("macro `{}` takes: {}", m.name, params.join(", ")),
                };
                let pat = At {
                    range: attribute_range(a, &self.files[e.file].source.text),
                    exact: false,
                    ..aat
                };
                self.error(
                    Code::UnknownParameter,
                    format!("macro `{}` has no parameter `{}`", m.name, a.name),
                    &pat,
                    hint,
                );
                failed = true;
                continue;
            };
            remaining.remove(i);
            let entry = match self.eval_text(&a.value, &aat, table) {
                Ok(v) => Entry::Value(literal(v)),
                Err(_) => {
                    failed = true;
                    Entry::Failed
                }
            };
            self.tables[scoped].entries.insert(a.name.clone(), entry);
        }
        // Block arguments, evaluated in the caller's scope, taken in order.
        let mut holder = OutElement {
            name: String::new(),
            attributes: Vec::new(),
            children: Vec::new(),
            origin: at.origin(),
        };
        self.children(e, table, macros, &mut holder)?;
        let mut blocks = holder.children.into_iter().filter_map(|n| match n {
            OutNode::Element(b) => Some(b),
            _ => None,
        });
        let mut missing_blocks = Vec::new();
        remaining.retain(|p| {
            if !p.name.starts_with('*') {
                return true;
            }
            match blocks.next() {
                Some(block) => {
                    self.tables[scoped].entries.insert(
                        p.name.clone(),
                        Entry::Block(Block::Evaluated(Rc::new(block))),
                    );
                }
                None => missing_blocks.push(p.name.clone()),
            }
            false
        });
        if !missing_blocks.is_empty() {
            self.error(
                Code::MissingParameter,
                format!(
                    "macro `{}` needs the block{} {}, but the call has too few child elements",
                    m.name,
                    if missing_blocks.len() == 1 { "" } else { "s" },
                    missing_blocks
                        .iter()
                        .map(|b| format!("`{b}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                &at,
                "give each block parameter a child element of the call, in order",
            );
            failed = true;
        }
        if let Some(extra) = blocks.next() {
            let eat = At {
                range: extra.origin.range.clone(),
                file: extra.origin.file,
                exact: false,
                stack: extra.origin.stack.clone(),
            };
            self.error(
                Code::UnknownParameter,
                format!(
                    "macro `{}` takes no more blocks, but the call has <{}>",
                    m.name, extra.name
                ),
                &eat,
                "remove the element, or add a block parameter (*name) to the macro",
            );
            failed = true;
        }
        let mut unset = Vec::new();
        for p in remaining {
            let Some(default) = &p.default else {
                unset.push(p.name);
                continue;
            };
            let forwarded = if default.forward {
                self.lookup(table, &p.name)
                    .and_then(|owner| self.tables[owner].entries.get(&p.name).cloned())
            } else {
                None
            };
            let value = match (forwarded, &default.text) {
                (Some(_), _) => {
                    let dat = self.at_tag(&m.body);
                    let mut scope = Scope {
                        expander: self,
                        table,
                        at: &dat,
                    };
                    match scope.name(&p.name) {
                        Ok(Some(v)) => Ok(v),
                        _ => Err(Reported),
                    }
                }
                (None, Some(text)) => {
                    let dat = self.params_at(&m.body);
                    self.eval_text(text, &dat, table)
                }
                (None, None) => {
                    self.error(
                        Code::MissingParameter,
                        format!("macro `{}` forwards `{}` from the caller (`^`), but the caller has no such property", m.name, p.name),
                        &at,
                        format!("define `{}` before the call, pass {}=\"...\", or give a default with `^|value`", p.name, p.name),
                    );
                    Err(Reported)
                }
            };
            match value {
                Ok(v) => {
                    self.tables[scoped]
                        .entries
                        .insert(p.name.clone(), Entry::Value(literal(v)));
                }
                Err(_) => failed = true,
            }
        }
        if !unset.is_empty() {
            self.error(
                Code::MissingParameter,
                format!(
                    "macro `{}` is called without its parameter{} {}",
                    m.name,
                    if unset.len() == 1 { "" } else { "s" },
                    unset
                        .iter()
                        .map(|p| format!("`{p}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                &at,
                format!(
                    "add {} to the call, or give defaults in params (name:=value)",
                    unset
                        .iter()
                        .map(|p| format!("{p}=\"...\""))
                        .collect::<Vec<_>>()
                        .join(" ")
                ),
            );
            failed = true;
        }
        if failed {
            return Err(Reported);
        }
        let saved = self.stack.clone();
        self.stack = Some(Rc::new(Frame {
            macro_name: Some(m.name.clone()),
            file: e.file,
            range: e.tag.clone(),
            parent: saved.clone(),
        }));
        self.macro_depth += 1;
        let result = self.children(&m.body, scoped, scoped_macros, out);
        self.macro_depth -= 1;
        self.stack = saved;
        result
    }

    fn params_at(&self, body: &Element) -> At {
        match body.attribute("params") {
            Some(p) => At {
                exact: false,
                ..self.at_attribute(p, body)
            },
            None => self.at_tag(body),
        }
    }

    // -----------------------------------------------------------------------------------------
    // Properties and text.

    /// The table holding `name`, searching outward from `table`.
    fn lookup(&self, table: TableId, name: &str) -> Option<TableId> {
        let mut t = Some(table);
        while let Some(id) = t {
            if self.tables[id].entries.contains_key(name) {
                return Some(id);
            }
            t = self.tables[id].parent;
        }
        None
    }

    /// Evaluates text with `${...}` and `$(...)` in it: the value of a lone substitution, or
    /// the text of all the parts joined.
    fn eval_text(&mut self, text: &str, at: &At, table: TableId) -> Step<Value> {
        self.evaluations += 1;
        if self.evaluations > self.limits.evaluations {
            return Err(self.too_large(
                format!(
                    "more than {} substitutions are evaluated",
                    self.limits.evaluations
                ),
                at,
                "is a macro called in a loop?",
            ));
        }
        if !text.contains('$') {
            return Ok(Value::Str(text.into()));
        }
        let parts = match split(text) {
            Ok(parts) => parts,
            Err((message, range)) => {
                self.error(
                    Code::BadExpression,
                    message,
                    &at.part(range),
                    "close each ${ with } and each $( with ); write a literal ${ as $${",
                );
                return Err(Reported);
            }
        };
        let mut values = Vec::with_capacity(parts.len());
        for part in parts {
            values.push(match part {
                Part::Text(t) => Value::Str(t.into()),
                Part::Expression(inner) => {
                    let expression = &text[inner.clone()];
                    let (code, code_at) = if expression.contains('$') {
                        (
                            self.eval_text(expression, &at.part(inner.clone()), table)?
                                .to_string(),
                            At {
                                exact: false,
                                ..at.part(inner.start - 2..inner.end + 1)
                            },
                        )
                    } else {
                        (expression.to_string(), at.part(inner.clone()))
                    };
                    self.expression(&code, &code_at, table)?
                }
                Part::Extension(inner) => {
                    let body = &text[inner.clone()];
                    let resolved = self
                        .eval_text(body, &at.part(inner.clone()), table)?
                        .to_string();
                    let eat = At {
                        exact: at.exact && resolved == body,
                        ..at.part(inner.start - 2..inner.end + 1)
                    };
                    Value::Str(self.extension(&resolved, &eat)?.into())
                }
            });
        }
        if values.len() == 1 {
            return Ok(values.pop().unwrap_or(Value::None));
        }
        let mut joined = String::new();
        for v in values {
            joined.push_str(&v.to_string());
            if joined.len() > expr::MAX_VALUE_LEN {
                return Err(self.too_large(
                    format!(
                        "a substituted value is longer than {} bytes",
                        expr::MAX_VALUE_LEN
                    ),
                    at,
                    "is a string doubled many times?",
                ));
            }
        }
        Ok(Value::Str(joined.into()))
    }

    fn expression(&mut self, code: &str, at: &At, table: TableId) -> Step<Value> {
        let parsed = match expr::parse(code) {
            Ok(p) => p,
            Err(e) => {
                self.expression_error(&e, at);
                return Err(Reported);
            }
        };
        let mut scope = Scope {
            expander: self,
            table,
            at,
        };
        match expr::evaluate(&parsed, &mut scope) {
            Ok(v) => Ok(v),
            Err(Failure::Error(e)) => {
                self.expression_error(&e, at);
                Err(Reported)
            }
            Err(Failure::Env(r)) => Err(r),
        }
    }

    fn expression_error(&mut self, e: &expr::Error, at: &At) {
        // An error at the end of the text points at the character after it (the `}`).
        let range = if e.range.is_empty() {
            e.range.start..e.range.start + 1
        } else {
            e.range.clone()
        };
        let place = at.part(range);
        match e.kind {
            ErrorKind::UndefinedName => {
                let name = e.message.split('`').nth(1).unwrap_or("").to_string();
                let known = self.visible_names(0);
                let hint = match did_you_mean(&name, known.iter().map(String::as_str).filter(|n| !n.starts_with('*'))) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "define it with <xacro:property name=\"...\" value=\"...\"/> before it is used, or pass it as a macro parameter".to_string(),
                };
                self.error(Code::UndefinedProperty, e.message.clone(), &place, hint);
            }
            ErrorKind::TooLarge => {
                self.error(
                    Code::ExpansionTooLarge,
                    e.message.clone(),
                    &place,
                    "robot descriptions need small values; is this expression generated?",
                );
            }
            ErrorKind::Unsupported => {
                self.error(Code::UnsupportedXacro, e.message.clone(), &place, "kinc evaluates the Python subset that robot descriptions use; rewrite the expression without it");
            }
            ErrorKind::Syntax | ErrorKind::Value => {
                self.error(Code::BadExpression, format!("bad expression: {}", e.message), &place, "xacro expressions are Python: numbers, strings, properties, + - * / // % **, comparisons, and, or, not, x if c else y, math functions");
            }
        }
    }

    /// Resolves `$(command args)` (already substituted) to its text.
    fn extension(&mut self, body: &str, at: &At) -> Step<String> {
        let mut words = body.split_whitespace();
        let command = words.next().unwrap_or("");
        let args: Vec<&str> = words.collect();
        let usage = |this: &mut Self, usage: &str| {
            this.error(Code::BadExpression, format!("`$({body})`: write {usage}"), at, "see the xacro substitution arguments: $(arg NAME), $(find PKG), $(eval EXPR), $(dirname)");
            Reported
        };
        match command {
            "arg" => {
                let [name] = args[..] else {
                    return Err(usage(self, "$(arg NAME)"));
                };
                match self.args.get(name) {
                    Some(v) => Ok(v.clone()),
                    None => {
                        let known: Vec<&str> = self.args.keys().map(String::as_str).collect();
                        let hint = match did_you_mean(name, known.iter().copied()) {
                            Some(s) => {
                                format!("did you mean `{s}`? Otherwise pass --arg {name}=VALUE")
                            }
                            None => format!(
                                "pass --arg {name}=VALUE, or declare <xacro:arg name=\"{name}\" default=\"...\"/> before its use"
                            ),
                        };
                        self.error(
                            Code::BadArg,
                            format!("the arg `{name}` is not set"),
                            at,
                            hint,
                        );
                        Err(Reported)
                    }
                }
            }
            "find" => {
                let [name] = args[..] else {
                    return Err(usage(self, "$(find PACKAGE)"));
                };
                match self.packages.find(name) {
                    Ok(dir) => Ok(dir.display().to_string()),
                    Err(hint) => {
                        self.error(
                            Code::UnknownPackage,
                            format!("package `{name}` is not found"),
                            at,
                            hint,
                        );
                        Err(Reported)
                    }
                }
            }
            "env" | "optenv" => {
                let Some(name) = args.first() else {
                    return Err(usage(self, "$(env NAME) or $(optenv NAME DEFAULT)"));
                };
                if !self.allow_env {
                    self.error(
                        Code::EnvNotAllowed,
                        format!("`$({command} {name})` reads the environment, which is off"),
                        at,
                        "pass --allow-env to let the file read environment variables, or use $(arg ...) with --arg",
                    );
                    return Err(Reported);
                }
                match (std::env::var(name), command) {
                    (Ok(v), _) => Ok(v),
                    (Err(_), "optenv") => Ok(args[1..].join(" ")),
                    (Err(_), _) => {
                        self.error(
                            Code::BadArg,
                            format!("the environment variable `{name}` is not set"),
                            at,
                            format!("set {name}, or use $(optenv {name} DEFAULT)"),
                        );
                        Err(Reported)
                    }
                }
            }
            "dirname" => {
                let current = self.file_stack.last().copied().unwrap_or(0);
                let dir = self.files[current]
                    .path
                    .as_deref()
                    .and_then(Path::parent)
                    .unwrap_or(Path::new(""));
                let dir = if dir.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    dir
                };
                let absolute = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
                Ok(absolute.display().to_string())
            }
            "eval" => {
                let code = body[4..].trim();
                let parsed = match expr::parse(code) {
                    Ok(p) => p,
                    Err(e) => {
                        self.expression_error(
                            &e,
                            &At {
                                exact: false,
                                ..at.clone()
                            },
                        );
                        return Err(Reported);
                    }
                };
                let mut env = ArgEnv { args: &self.args };
                match expr::evaluate(&parsed, &mut env) {
                    Ok(v) => Ok(v.to_string()),
                    Err(Failure::Error(e)) => {
                        self.expression_error(
                            &e,
                            &At {
                                exact: false,
                                ..at.clone()
                            },
                        );
                        Err(Reported)
                    }
                    Err(Failure::Env(never)) => match never {},
                }
            }
            other => {
                self.error(
                    Code::UnsupportedXacro,
                    format!("the substitution `$({other} ...)` is not supported"),
                    at,
                    "kinc reads $(arg), $(find), $(eval), $(dirname), and $(env)/$(optenv) with --allow-env",
                );
                Err(Reported)
            }
        }
    }

    /// The value of property `name` seen from `table`, evaluating it on first use.
    fn property_value(&mut self, table: TableId, name: &str, used_at: &At) -> Step<Option<Value>> {
        let Some(owner) = self.lookup(table, name) else {
            return Ok(None);
        };
        let entry = self.tables[owner].entries.get(name).cloned();
        match entry {
            Some(Entry::Value(v)) => Ok(Some(v)),
            Some(Entry::Failed) => Err(Reported),
            Some(Entry::Block(_)) => {
                self.error(
                    Code::BadExpression,
                    format!("`{name}` is a block, not a value"),
                    used_at,
                    "insert it with <xacro:insert_block name=\"...\"/>",
                );
                Err(Reported)
            }
            Some(Entry::Resolving) => {
                self.error(
                    Code::CircularProperty,
                    format!("property `{name}` is defined in terms of itself"),
                    used_at,
                    "break the cycle, or evaluate the property where it is defined with lazy_eval=\"false\"",
                );
                Err(Reported)
            }
            Some(Entry::Lazy { text, at }) => {
                self.tables[owner]
                    .entries
                    .insert(name.to_string(), Entry::Resolving);
                self.depth += 1;
                let result = if self.depth > self.limits.nesting {
                    Err(self.too_large(
                        format!(
                            "properties are defined through more than {} others",
                            self.limits.nesting
                        ),
                        &at,
                        "is the chain of properties generated?",
                    ))
                } else {
                    self.eval_text(&text, &at, owner)
                };
                self.depth -= 1;
                match result {
                    Ok(v) => {
                        let v = literal(v);
                        self.tables[owner]
                            .entries
                            .insert(name.to_string(), Entry::Value(v.clone()));
                        Ok(Some(v))
                    }
                    Err(r) => {
                        self.tables[owner]
                            .entries
                            .insert(name.to_string(), Entry::Failed);
                        Err(r)
                    }
                }
            }
            None => Ok(None),
        }
    }

    fn load_yaml(&mut self, name: &str, at: &At) -> Step<Value> {
        let path = self.resolve_path(name);
        let file = self.read(&path, at, "the YAML file")?;
        let source = self.files[file].source.clone();
        match super::yaml::parse(&source.text) {
            Ok(v) => Ok(v),
            Err(e) => {
                let origin = Origin {
                    file,
                    range: e.range.clone(),
                    exact: true,
                    stack: at.stack.clone(),
                };
                let d = Diagnostic::error(
                    Code::Syntax,
                    format!("malformed YAML: {}", e.message),
                    crate::diag::Span::NONE,
                )
                .with_hint("check the YAML here");
                let mut d = self.located(d, &origin, e.range);
                let place = self.files[at.file]
                    .source
                    .span(at.range.start, at.range.end);
                d.notes.insert(
                    0,
                    format!(
                        "read by xacro.load_yaml at {}:{}:{}",
                        self.files[at.file].source.path, place.line, place.column
                    ),
                );
                self.diagnostics.push(d);
                self.errors += 1;
                Err(Reported)
            }
        }
    }
}

/// Expression names seen from one table.
struct Scope<'e, 'o> {
    expander: &'e mut Expander<'o>,
    table: TableId,
    at: &'e At,
}

impl Env for Scope<'_, '_> {
    type Error = Reported;

    fn name(&mut self, name: &str) -> Result<Option<Value>, Reported> {
        self.expander.property_value(self.table, name, self.at)
    }

    fn member(&mut self, namespace: usize, name: &str) -> Result<Option<Value>, Reported> {
        self.expander.property_value(namespace, name, self.at)
    }

    fn load_yaml(&mut self, path: &str) -> Result<Result<Value, String>, Reported> {
        self.expander.load_yaml(path, self.at).map(Ok)
    }
}

/// The names of `$(eval ...)`: args, read as numbers or booleans where they look like them.
struct ArgEnv<'a> {
    args: &'a HashMap<String, String>,
}

impl Env for ArgEnv<'_> {
    type Error = std::convert::Infallible;

    fn name(&mut self, name: &str) -> Result<Option<Value>, Self::Error> {
        Ok(match name {
            "true" => Some(Value::Bool(true)),
            "false" => Some(Value::Bool(false)),
            _ => self.args.get(name).map(|v| {
                let auto = if v.contains('.') {
                    expr::parse_python_float(v).map(Value::Float)
                } else {
                    expr::parse_python_int(v).map(Value::Int)
                };
                auto.unwrap_or_else(|| match v.to_ascii_lowercase().as_str() {
                    "true" => Value::Bool(true),
                    "false" => Value::Bool(false),
                    _ => Value::Str(v.as_str().into()),
                })
            }),
        })
    }

    fn member(&mut self, _: usize, _: &str) -> Result<Option<Value>, Self::Error> {
        Ok(None)
    }

    fn load_yaml(&mut self, _: &str) -> Result<Result<Value, String>, Self::Error> {
        Ok(Err("xacro.load_yaml is not available in $(eval)".into()))
    }
}

/// A piece of text with substitutions.
#[derive(Debug, PartialEq)]
enum Part {
    Text(String),
    /// The byte range of the inside of `${...}`.
    Expression(Range<usize>),
    /// The byte range of the inside of `$(...)`.
    Extension(Range<usize>),
}

/// Splits text as xacro's lexer does: `$${` and `$$(` are a literal `${` and `$(`, `${` runs
/// to the first `}` and `$(` to the first `)`.
fn split(text: &str) -> Result<Vec<Part>, (String, Range<usize>)> {
    let bytes = text.as_bytes();
    let mut parts = Vec::new();
    let mut literal = String::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] != b'$' {
            let next = text[i..].find('$').map_or(text.len(), |n| i + n);
            literal.push_str(&text[i..next]);
            i = next;
            continue;
        }
        let run = bytes[i..].iter().take_while(|b| **b == b'$').count();
        let after = bytes.get(i + run).copied();
        if run > 1 {
            if matches!(after, Some(b'{' | b'(')) {
                literal.push_str(&text[i + 1..i + run + 1]);
                i += run + 1;
                continue;
            }
            return Err(("`$$` must be followed by `{` or `(`".into(), i..i + run));
        }
        let close = match after {
            Some(b'{') => '}',
            Some(b'(') => ')',
            _ => {
                literal.push('$');
                i += 1;
                continue;
            }
        };
        let Some(end) = text[i + 2..].find(close).map(|n| i + 2 + n) else {
            let open = if close == '}' { "${" } else { "$(" };
            return Err((
                format!("`{open}` is not closed by `{close}`"),
                i..text.len(),
            ));
        };
        if !literal.is_empty() {
            parts.push(Part::Text(std::mem::take(&mut literal)));
        }
        parts.push(if close == '}' {
            Part::Expression(i + 2..end)
        } else {
            Part::Extension(i + 2..end)
        });
        i = end + 1;
    }
    if !literal.is_empty() || parts.is_empty() {
        parts.push(Part::Text(literal));
    }
    Ok(parts)
}

/// xacro's reading of a property or parameter value: `'quoted'` text loses its quotes,
/// numbers and `true`/`false` become numbers and booleans (text with `_` stays text).
fn literal(v: Value) -> Value {
    let Value::Str(s) = &v else {
        return v;
    };
    if s.len() >= 2 && s.starts_with('\'') && s.ends_with('\'') {
        return Value::Str(s[1..s.len() - 1].into());
    }
    if s.contains('_') {
        return v;
    }
    if let Some(i) = expr::parse_python_int(s) {
        return Value::Int(i);
    }
    if let Some(f) = expr::parse_python_float(s) {
        return Value::Float(f);
    }
    match &**s {
        "true" | "True" => Value::Bool(true),
        "false" | "False" => Value::Bool(false),
        _ => v,
    }
}

fn is_identifier(name: &str) -> bool {
    const KEYWORDS: [&str; 35] = [
        "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class",
        "continue", "def", "del", "elif", "else", "except", "finally", "for", "from", "global",
        "if", "import", "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return",
        "try", "while", "with", "yield",
    ];
    name.chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_alphanumeric() || c == '_')
        && !KEYWORDS.contains(&name)
}

/// Parses `params="a b:=1 c:=^ d:=^|2 *block **content"` as xacro does.
fn parse_params(text: &str) -> Result<Vec<Param>, String> {
    let mut params: Vec<Param> = Vec::new();
    let mut rest = text.trim_start();
    while !rest.is_empty() {
        let name_len = rest
            .find(|c: char| c.is_whitespace() || c == ':' || c == '=')
            .unwrap_or(rest.len());
        let name = &rest[..name_len];
        let after = rest[name_len..].trim_start();
        let assignment = after.strip_prefix(":=").or_else(|| after.strip_prefix('='));
        let (param, next) = match (name.is_empty(), assignment) {
            (false, Some(value)) => {
                let value = value.trim_start();
                let (forward, value) =
                    match value.strip_prefix("^|").or_else(|| value.strip_prefix('^')) {
                        Some(v) => (true, v),
                        None => (false, value),
                    };
                let len = default_length(value);
                let text = (len > 0).then(|| value[..len].to_string());
                // An empty default is no default, as in xacro.
                let default = (forward || text.is_some()).then_some(Default { forward, text });
                (
                    Param {
                        name: name.to_string(),
                        default,
                    },
                    &value[len..],
                )
            }
            _ => {
                let token_len = rest.find(char::is_whitespace).unwrap_or(rest.len());
                let token = &rest[..token_len];
                if token.contains(":=") || token.starts_with('=') {
                    return Err(format!("the parameter `{token}` has no name"));
                }
                (
                    Param {
                        name: token.to_string(),
                        default: None,
                    },
                    &rest[token_len..],
                )
            }
        };
        if params.iter().any(|p| p.name == param.name) {
            return Err(format!("the parameter `{}` is declared twice", param.name));
        }
        params.push(param);
        rest = next.trim_start();
    }
    Ok(params)
}

/// The length of a default value: `${...}`, `$(...)`, or runs of quoted and unquoted text up
/// to white space.
fn default_length(v: &str) -> usize {
    let bytes = v.as_bytes();
    let mut i = 0;
    while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
        let close = match (bytes[i], bytes.get(i + 1)) {
            (b'$', Some(b'{')) => Some(b'}'),
            (b'$', Some(b'(')) => Some(b')'),
            (b'\'', _) => Some(b'\''),
            (b'"', _) => Some(b'"'),
            _ => None,
        };
        match close {
            Some(c) => {
                let from = if matches!(bytes[i], b'$') {
                    i + 2
                } else {
                    i + 1
                };
                i = bytes[from..]
                    .iter()
                    .position(|b| *b == c)
                    .map_or(bytes.len(), |n| from + n + 1);
            }
            None => i += 1,
        }
    }
    i
}

fn count_elements(e: &OutElement) -> usize {
    1 + e
        .children
        .iter()
        .map(|c| match c {
            OutNode::Element(c) => count_elements(c),
            _ => 0,
        })
        .sum::<usize>()
}

/// The whole `name="value"` of an attribute, from its value's range.
fn attribute_range(a: &Attribute, text: &str) -> Range<usize> {
    let value_start = a.range.start;
    let start = text[..value_start]
        .rfind(a.name.as_str())
        .filter(|s| value_start - s < a.name.len() + 8)
        .unwrap_or(value_start);
    start..a.range.end + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_splits_like_xacros_lexer() {
        assert_eq!(
            split("a${b}c"),
            Ok(vec![
                Part::Text("a".into()),
                Part::Expression(3..4),
                Part::Text("c".into())
            ])
        );
        assert_eq!(split("$(arg x)"), Ok(vec![Part::Extension(2..7)]));
        assert_eq!(
            split("$${x} $$(y)"),
            Ok(vec![Part::Text("${x} $(y)".into())])
        );
        assert_eq!(split("cost $5"), Ok(vec![Part::Text("cost $5".into())]));
        assert_eq!(split(""), Ok(vec![Part::Text(String::new())]));
        assert!(split("${a").is_err());
        assert!(split("$$x").is_err());
    }

    #[test]
    fn params_parse_like_xacros() {
        let p = parse_params(" prefix  *origin x:=1 y:=^ z:=^|'a b' w:=${1+2} **content v=")
            .expect("params");
        let names: Vec<&str> = p.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            ["prefix", "*origin", "x", "y", "z", "w", "**content", "v"]
        );
        assert_eq!(
            p[2].default,
            Some(Default {
                forward: false,
                text: Some("1".into())
            })
        );
        assert_eq!(
            p[3].default,
            Some(Default {
                forward: true,
                text: None
            })
        );
        assert_eq!(
            p[4].default,
            Some(Default {
                forward: true,
                text: Some("'a b'".into())
            })
        );
        assert_eq!(
            p[5].default,
            Some(Default {
                forward: false,
                text: Some("${1+2}".into())
            })
        );
        assert_eq!(p[7].default, None);
        assert!(parse_params("a a").is_err());
    }

    #[test]
    fn literals_read_like_xacros() {
        assert_eq!(literal(Value::Str("1".into())), Value::Int(1));
        assert_eq!(literal(Value::Str("0.5".into())), Value::Float(0.5));
        assert_eq!(literal(Value::Str("true".into())), Value::Bool(true));
        assert_eq!(literal(Value::Str("'1'".into())), Value::Str("1".into()));
        assert_eq!(literal(Value::Str("1_0".into())), Value::Str("1_0".into()));
        assert_eq!(literal(Value::Str("abc".into())), Value::Str("abc".into()));
        assert!(is_identifier("a_1") && !is_identifier("1a") && !is_identifier("if"));
    }
}
