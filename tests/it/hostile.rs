//! Hostile names cannot hijack what kinc writes: a robot, link, joint or frame name with a
//! newline, a carriage return, ESC or a bidi override (from YAML, or from URDF as `&#10;`)
//! ends up escaped in the generated code, which parses into the same items as for plain
//! names; and generated code has no raw control or bidi character anywhere.

use kinc::compile::Selection;
use proptest::prelude::*;
use std::fmt::Write;

/// Names that try to break out of a `//` comment, a doc comment or a terminal line.
pub const HOSTILE: &[&str] = &[
    "arm\n pub fn injected() {}",
    "arm\r\n#[cfg(any())] pub fn injected() {}",
    "evil\u{202e}}{ lanif",
    "bell\u{7}esc\u{1b}[2Jclear\u{9b}c1",
    "*/ pub fn injected() {} /*",
    "\"); pub fn injected() {} (\"",
];

/// `text` as a YAML double-quoted scalar, every character outside printable ASCII escaped.
fn yaml_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            ' '..='~' => out.push(c),
            c if u32::from(c) <= 0xffff => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => {
                let _ = write!(out, "\\U{:08x}", u32::from(c));
            }
        }
    }
    out.push('"');
    out
}

/// A two-joint robot whose robot, link, joint and frame names all carry `name`.
pub fn yaml_robot(name: &str) -> String {
    let n = |suffix: &str| yaml_string(&format!("{name}{suffix}"));
    format!(
        "name: {}\nlinks: [{}, {}, {}]\njoints:\n  - {{name: {}, type: revolute, parent: {}, child: {}, axis: [0, 0, 1], limits: {{lower: -1, upper: 1}}}}\n  - {{name: {}, type: prismatic, parent: {}, child: {}, axis: [1, 0, 0], origin: {{xyz: [1, 0, 0]}}, limits: {{lower: 0, upper: 1}}}}\nframes:\n  - {{name: {}, link: {}, origin: {{xyz: [0, 0, 1]}}}}\n",
        n(""),
        n(" base"),
        n(" l1"),
        n(" l2"),
        n(" j1"),
        n(" base"),
        n(" l1"),
        n(" j2"),
        n(" l1"),
        n(" l2"),
        n(" tip"),
        n(" l2"),
    )
}

/// `text` as an XML attribute value, every character outside printable ASCII a reference.
fn xml_attribute(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        match c {
            '"' => out.push_str("&quot;"),
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            ' '..='~' => out.push(c),
            c => {
                let _ = write!(out, "&#{};", u32::from(c));
            }
        }
    }
    out
}

/// The URDF of [`yaml_robot`] (XML cannot hold C0 controls other than tab and line breaks).
pub fn urdf_robot(name: &str) -> String {
    let n = |suffix: &str| xml_attribute(&format!("{name}{suffix}"));
    format!(
        r#"<robot name="{}">
  <link name="{}"/><link name="{}"/><link name="{}"/>
  <joint name="{}" type="revolute"><parent link="{}"/><child link="{}"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="{}" type="prismatic"><parent link="{}"/><child link="{}"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
</robot>
"#,
        n(""),
        n(" base"),
        n(" l1"),
        n(" l2"),
        n(" j1"),
        n(" base"),
        n(" l1"),
        n(" j2"),
        n(" l1"),
        n(" l2"),
    )
}

/// The generated code for a robot file's text, or `None` when it does not validate.
pub fn generate(file: &str, text: &str) -> Option<String> {
    let loaded = kinc::front::load_str(file, text);
    let model = loaded
        .model
        .filter(|_| !loaded.diagnostics.iter().any(|d| d.is_error()))?;
    let generated = kinc::generate(&model, file, &Selection::Principal).ok()?;
    Some(generated.code)
}

/// The items of a generated file, recursively into impls, with the chain type names replaced
/// by `T0`, `T1`, ...: the shape that names must not change.
fn items(code: &str) -> Vec<String> {
    let file = syn::parse_file(code).unwrap_or_else(|e| panic!("{e}:\n{code}"));
    let mut types: Vec<String> = Vec::new();
    for item in &file.items {
        if let syn::Item::Struct(s) = item {
            types.push(s.ident.to_string());
        }
    }
    // A type name becomes `T{i}` only where it is the whole name: a type `S` must not turn
    // `Some` into `T0ome`.
    let shown = |name: String| match types.iter().position(|t| *t == name) {
        Some(i) => format!("T{i}"),
        None => name,
    };
    let mut out = Vec::new();
    for item in &file.items {
        match item {
            syn::Item::Impl(block) => {
                let of = block.trait_.as_ref().map(|(path, _)| last(path));
                let ty = match &*block.self_ty {
                    syn::Type::Path(p) => last(&p.path),
                    _ => "a type".to_string(),
                };
                out.push(format!("impl {of:?} for {}", shown(ty)));
                for inner in &block.items {
                    let name = match inner {
                        syn::ImplItem::Const(c) => format!("const {}", c.ident),
                        syn::ImplItem::Fn(f) => format!("fn {}", f.sig.ident),
                        syn::ImplItem::Type(t) => format!("type {}", t.ident),
                        _ => "another impl item".to_string(),
                    };
                    out.push(format!("  {name}"));
                }
            }
            syn::Item::Struct(s) => out.push(format!("struct {}", shown(s.ident.to_string()))),
            syn::Item::Const(c) => out.push(format!("const {}", c.ident)),
            syn::Item::Fn(f) => out.push(format!("fn {}", f.sig.ident)),
            _ => out.push("another item".to_string()),
        }
    }
    out
}

/// The last segment of a path.
fn last(path: &syn::Path) -> String {
    path.segments
        .last()
        .map(|s| s.ident.to_string())
        .unwrap_or_default()
}

/// No control or bidi character in generated code but its line breaks.
fn assert_clean(code: &str) {
    let bad: Vec<char> = code
        .chars()
        .filter(|&c| kinc::escape::is_unsafe(c) && c != '\n')
        .collect();
    assert!(bad.is_empty(), "raw {bad:?} in:\n{code}");
}

#[test]
fn hostile_names_stay_in_literals_and_escaped_comments() {
    let plain_yaml = items(&generate("plain.yaml", &yaml_robot("arm")).expect("plain yaml"));
    let plain_urdf = items(&generate("plain.urdf", &urdf_robot("arm")).expect("plain urdf"));
    for name in HOSTILE {
        let code = generate("hostile.yaml", &yaml_robot(name)).expect("hostile yaml validates");
        assert_clean(&code);
        assert_eq!(items(&code), plain_yaml, "{name:?}:\n{code}");
        assert!(!code.contains("\npub fn injected"), "{code}");
        if !name.contains(|c: char| c.is_control() && !matches!(c, '\n' | '\r' | '\t')) {
            let code = generate("hostile.urdf", &urdf_robot(name)).expect("hostile urdf validates");
            assert_clean(&code);
            assert_eq!(items(&code), plain_urdf, "{name:?}:\n{code}");
        }
    }
}

#[test]
fn a_newline_in_the_source_path_stays_in_the_header() {
    let code = generate(
        "robots/arm\npub fn injected() {}\n.yaml",
        &yaml_robot("arm"),
    )
    .expect("generates");
    assert_clean(&code);
    assert_eq!(
        items(&code),
        items(&generate("arm.yaml", &yaml_robot("arm")).expect("plain"))
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_names_give_the_items_of_a_plain_name(name in "\\PC{0,12}|[\\x00-\\x1f\\u{7f}-\\u{9f}\\u{202a}-\\u{202e}\\u{2066}-\\u{2069} a-z*/\"\\\\]{1,16}") {
        let plain = items(&generate("plain.yaml", &yaml_robot("arm")).expect("plain"));
        if let Some(code) = generate("any.yaml", &yaml_robot(&name)) {
            assert_clean(&code);
            prop_assert_eq!(items(&code), plain);
        }
    }
}

#[test]
fn build_script_directives_cannot_be_injected() {
    // tests/build.rs ran tests/robots/hostile_names.yaml through kinc-build, which warns about
    // joint `j1`, whose name holds `\ncargo:rustc-env=KINC_INJECTED=1`: escaped, it stays in
    // the warning.
    assert_eq!(option_env!("KINC_INJECTED"), None);
}
