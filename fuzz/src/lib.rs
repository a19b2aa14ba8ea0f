//! What every fuzz target does with a loaded file: check that the diagnostics are located and
//! render, and, when a model results, run the later stages on it so that they are fuzzed too:
//! the generated code must parse with `syn` into one struct per chain, whatever the names.

use kinc::front::Loaded;

/// Chains with more joint variables than this skip code generation, which grows with the
/// chain and would make the fuzzer spend its time in the back-end.
pub const MAX_GENERATED_DOF: usize = 12;

/// Checks the diagnostics of `loaded` and exercises the later stages on its model.
pub fn exercise(loaded: &Loaded) {
    // Every diagnostic about a file points into it, and renders with its location.
    let rendered = loaded.render(false);
    for d in &loaded.diagnostics {
        assert!(!d.message.is_empty(), "empty message: {d:?}");
        assert!(d.span.is_known(), "no location: {d:?}");
        let arrow = format!(
            "--> {}:{}:{}",
            d.path(&loaded.source.path),
            d.span.line,
            d.span.column
        );
        assert!(rendered.contains(&arrow), "`{arrow}` not in:\n{rendered}");
        let _ = d.to_json("fuzz");
    }
    assert_eq!(loaded.model.is_some(), !loaded.has_errors());
    let Some(model) = &loaded.model else {
        return;
    };
    let _ = model.dof();
    let _ = model.main_chain();
    let chains: Vec<_> = model.principal_chains().collect();
    for chain in &chains {
        let q = vec![0.0; chain.dof()];
        let _ = (kinc::eval::fk(chain, &q), kinc::eval::jacobian(chain, &q));
    }
    let named: Vec<_> = kinc::compile::named_chains(model)
        .into_iter()
        .filter(|n| n.compiled.chain.dof() <= MAX_GENERATED_DOF)
        .collect();
    let code = kinc::back::rust::generate(model, "fuzz", &named);
    check_generated(&code, named.len());
}

/// Generated code for any names: no raw control or bidi character, and valid Rust (`syn`)
/// with one struct per chain, so that no name started an item of its own.
pub fn check_generated(code: &str, chains: usize) {
    let raw: Vec<char> = code
        .chars()
        .filter(|&c| kinc::escape::is_unsafe(c) && c != '\n')
        .collect();
    assert!(raw.is_empty(), "raw {raw:?} in generated code:\n{code}");
    assert!(!code.contains("compile_error!"), "{code}");
    let file = syn::parse_file(code).unwrap_or_else(|e| panic!("{e}:\n{code}"));
    let structs = file
        .items
        .iter()
        .filter(|item| matches!(item, syn::Item::Struct(_)))
        .count();
    let functions = file
        .items
        .iter()
        .filter(|item| matches!(item, syn::Item::Fn(_)))
        .count();
    assert_eq!((structs, functions), (chains, 0), "{code}");
}
