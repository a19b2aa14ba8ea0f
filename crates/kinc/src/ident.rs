//! Rust identifiers for generated types: derived from any robot, link or frame name
//! ([`type_name`]), or checked when a user gives one ([`check_type_name`]). A generated type
//! name is never a keyword (not even one a raw identifier can spell, `Self`) and never a name
//! the generated code uses unqualified (`Option`, `Some`, `f64`), which the type would
//! shadow.
//!
//! ```
//! use kinc::ident::{self, TypeNameError};
//! assert_eq!(ident::type_name("ur5e"), "Ur5e");
//! assert_eq!(ident::type_name("self"), "Self_");
//! assert_eq!(ident::type_name("some"), "Some_");
//! assert_eq!(ident::check_type_name("LeftArm"), Ok(()));
//! assert_eq!(ident::check_type_name("Option"), Err(TypeNameError::Reserved));
//! assert_eq!(ident::check_type_name("my arm"), Err(TypeNameError::NotIdentifier));
//! ```

/// Names a generated type must not take: Rust's keywords (strict, reserved and the weak
/// `union`), the primitive types, and the prelude's types, traits and variants, which generated
/// code and the code around an included module name unqualified.
pub const RESERVED: &[&str] = &[
    // Keywords (the ones a type name can spell: ASCII, capitalised or not).
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "Self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "gen",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "union",
    // Primitive types.
    "bool",
    "char",
    "str",
    "f16",
    "f32",
    "f64",
    "f128",
    "i8",
    "i16",
    "i32",
    "i64",
    "i128",
    "isize",
    "u8",
    "u16",
    "u32",
    "u64",
    "u128",
    "usize",
    // The prelude (types, traits, variants).
    "Option",
    "Some",
    "None",
    "Result",
    "Ok",
    "Err",
    "Vec",
    "String",
    "Box",
    "ToString",
    "ToOwned",
    "Copy",
    "Clone",
    "Debug",
    "Default",
    "Send",
    "Sync",
    "Sized",
    "Unpin",
    "Drop",
    "Fn",
    "FnMut",
    "FnOnce",
    "AsRef",
    "AsMut",
    "Into",
    "From",
    "TryFrom",
    "TryInto",
    "Iterator",
    "IntoIterator",
    "DoubleEndedIterator",
    "ExactSizeIterator",
    "Extend",
    "FromIterator",
    "Eq",
    "PartialEq",
    "Ord",
    "PartialOrd",
    "Hash",
];

/// Why a name cannot be a generated type's name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum TypeNameError {
    /// Not an ASCII letter followed by letters, digits and underscores.
    #[error("is not a Rust type name (an ASCII letter, then letters, digits and `_`)")]
    NotIdentifier,
    /// A Rust keyword, a primitive type, or a name the generated code uses ([`RESERVED`]).
    #[error("is a Rust keyword or a name generated code uses (such as `Option`, `Some`, `f64`)")]
    Reserved,
}

/// Checks a type name given by a user: it must be an identifier ([`TypeNameError::NotIdentifier`])
/// and not [`RESERVED`].
pub fn check_type_name(name: &str) -> Result<(), TypeNameError> {
    let mut chars = name.chars();
    let identifier = chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !identifier {
        Err(TypeNameError::NotIdentifier)
    } else if RESERVED.contains(&name) {
        Err(TypeNameError::Reserved)
    } else {
        Ok(())
    }
}

/// An UpperCamelCase type name for any text, always accepted by [`check_type_name`]: every
/// run of characters other than ASCII letters and digits separates words, each word
/// capitalised; `Robot` in front when nothing is left or the text starts with a digit; `_`
/// after a [`RESERVED`] name.
///
/// ```
/// assert_eq!(kinc::ident::type_name("kr6_r900"), "Kr6R900");
/// assert_eq!(kinc::ident::type_name("left-eye camera"), "LeftEyeCamera");
/// assert_eq!(kinc::ident::type_name("6dof\narm"), "Robot6dofArm");
/// assert_eq!(kinc::ident::type_name("ロボット"), "Robot");
/// ```
pub fn type_name(text: &str) -> String {
    let mut out = String::new();
    for word in text
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
    {
        let mut chars = word.chars();
        if let Some(first) = chars.next() {
            out.push(first.to_ascii_uppercase());
            out.extend(chars);
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "Robot");
    }
    if RESERVED.contains(&out.as_str()) {
        out.push('_');
    }
    out
}

/// A lowercase ASCII word for any text, for file stems, module names and C identifiers: ASCII
/// letters and digits kept (lowercased), anything else `_`, and `robot_` in front when the
/// result does not start with a letter.
///
/// ```
/// assert_eq!(kinc::ident::snake_word("planar_2r"), "planar_2r");
/// assert_eq!(kinc::ident::snake_word("UR5e arm"), "ur5e_arm");
/// assert_eq!(kinc::ident::snake_word("6dof\narm"), "robot_6dof_arm");
/// ```
pub fn snake_word(text: &str) -> String {
    let mut word: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if !word.starts_with(|c: char| c.is_ascii_lowercase()) {
        word.insert_str(0, "robot_");
    }
    word
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_names_always_check() {
        for text in [
            "",
            "self",
            "Self",
            "crate",
            "super",
            "fn",
            "option",
            "some",
            "none",
            "ok",
            "err",
            "result",
            "vec",
            "f64",
            "box",
            "9",
            "\n",
            "a\u{202e}b",
            "my arm",
            "_",
        ] {
            let name = type_name(text);
            assert_eq!(check_type_name(&name), Ok(()), "{text:?} -> {name}");
            assert!(syn::parse_str::<syn::Ident>(&name).is_ok(), "{name}");
        }
    }

    #[test]
    fn keywords_and_prelude_names_are_refused() {
        for name in [
            "self", "Self", "crate", "super", "fn", "Option", "Some", "None", "f64",
        ] {
            assert_eq!(
                check_type_name(name),
                Err(TypeNameError::Reserved),
                "{name}"
            );
        }
        for name in ["", "my arm", "2Arms", "arm\n", "_Arm", "Arm\u{202e}"] {
            assert_eq!(
                check_type_name(name),
                Err(TypeNameError::NotIdentifier),
                "{name:?}"
            );
        }
    }
}
