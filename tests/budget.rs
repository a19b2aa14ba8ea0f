//! Time and memory budgets for big robot files: validation and chain enumeration are linear,
//! and hostile files are rejected at once.
//!
//! The files are generated in memory. The bounds are generous (several times what a loaded
//! machine takes in the test profile) so that they catch a quadratic step, not noise. Memory is
//! the process's peak resident set (`VmHWM` in `/proc/self/status`, Linux only): everything
//! runs in this one test, in its own test binary, so nothing else adds to the peak.

use std::time::{Duration, Instant};

/// A serial chain of `n` revolute joints, as URDF.
fn chain_urdf(n: usize) -> String {
    let mut text = String::from("<robot name=\"big\">\n");
    for i in 0..=n {
        text.push_str(&format!("<link name=\"l{i}\"/>\n"));
    }
    for i in 0..n {
        text.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i + 1
        ));
    }
    text.push_str("</robot>\n");
    text
}

/// `n` links fixed to one base, as URDF.
fn siblings_urdf(n: usize) -> String {
    let mut text = String::from("<robot name=\"big\">\n<link name=\"base\"/>\n");
    for i in 0..n {
        text.push_str(&format!("<link name=\"l{i}\"/>\n"));
    }
    for i in 0..n {
        text.push_str(&format!(
            "<joint name=\"j{i}\" type=\"fixed\"><parent link=\"base\"/><child link=\"l{i}\"/></joint>\n"
        ));
    }
    text.push_str("</robot>\n");
    text
}

/// A serial chain of `n` revolute joints, as kinc YAML (about 40 YAML nodes a joint).
fn chain_yaml(n: usize) -> String {
    let mut text = String::from("name: big\nlinks:\n");
    for i in 0..=n {
        text.push_str(&format!("  - l{i}\n"));
    }
    text.push_str("joints:\n");
    for i in 0..n {
        text.push_str(&format!(
            "  - {{name: j{i}, type: revolute, parent: l{i}, child: l{}, origin: {{xyz: [0, 0, 0.1], rpy: [0, 0, 0]}}, axis: [0, 0, 1], limits: {{lower: -1, upper: 1, velocity: 1, effort: 1}}}}\n",
            i + 1
        ));
    }
    text
}

/// Runs `f`, failing when it takes longer than `limit`.
fn within<T>(what: &str, limit: Duration, f: impl FnOnce() -> T) -> T {
    let started = Instant::now();
    let value = f();
    let took = started.elapsed();
    eprintln!("{what}: {took:?}");
    assert!(took < limit, "{what} took {took:?}, more than {limit:?}");
    value
}

/// The peak resident set of this process, in bytes, where the system says.
fn peak_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

#[test]
fn big_and_hostile_files_stay_within_budget() {
    // A 20k-link chain validates in under a second on an idle machine (0.85 s with a load of
    // 15 on 2 cores; it took 36 s when validation walked from every link to the root).
    let text = chain_urdf(20_000);
    let loaded = within("20k-link URDF chain", Duration::from_secs(5), || {
        kinc::front::load_str("chain.urdf", &text)
    });
    let model = loaded.model.expect("the chain is valid");
    assert_eq!(model.dof(), 20_000);
    let chain = within("its 20k-DOF chain", Duration::from_secs(1), || {
        model.main_chain()
    });
    assert_eq!(chain.expect("one leaf").dof(), 20_000);
    drop(model);

    // The same chain in YAML: within the parser's node budget, which grows with the file
    // (the bound is looser: YAML parsing itself is slower, 4 s on a loaded machine).
    let text = chain_yaml(20_000);
    let loaded = within("20k-joint YAML chain", Duration::from_secs(20), || {
        kinc::front::load_str("chain.yaml", &text)
    });
    assert!(loaded.diagnostics.is_empty(), "{}", loaded.render(false));
    assert_eq!(loaded.model.expect("valid").dof(), 20_000);

    // 400k links on one base, read from a file as `kinc validate` reads it: 2.4 s and 425 MB
    // for the release CLI on an idle machine, 3.3 s here (the test profile); the streaming
    // XML reader holds one element at a time, where a whole-document tree took 320 MB more.
    let path = std::env::temp_dir().join(format!("kinc-budget-{}.urdf", std::process::id()));
    std::fs::write(&path, siblings_urdf(400_000)).expect("temporary file");
    let loaded = within("400k sibling links", Duration::from_secs(20), || {
        kinc::front::load(&path)
    });
    let _ = std::fs::remove_file(&path);
    let model = loaded.model.expect("valid");
    let chains = within("their 400k chains", Duration::from_secs(5), || {
        model.principal_chains().count()
    });
    assert_eq!(chains, 400_000);
    // Choosing the main chain looks at every leaf, one chain at a time (it held all 400k
    // chains, 540 MB, and `kinc info` of this file peaked at 1.5 GB).
    let main = within(
        "the main chain of 400k leaves",
        Duration::from_secs(5),
        || model.main_chain_choice(),
    );
    assert!(matches!(
        main,
        Err(kinc::chain::ChainError::Ambiguous { ref leaves }) if leaves.len() == 400_000
    ));
    drop(main);
    drop(model);

    // A 1 MB file whose 600 kB entity is referenced 1500 times is rejected before expansion.
    let mut text = format!(
        "<!DOCTYPE robot [<!ENTITY e \"{}\">]>\n<robot name=\"r\">\n",
        "x".repeat(600_000)
    );
    for i in 0..1500 {
        text.push_str(&format!("<link name=\"l{i}&e;\"/>\n"));
    }
    text.push_str("</robot>\n");
    let loaded = within("entity expansion bomb", Duration::from_secs(1), || {
        kinc::front::load_str("bomb.urdf", &text)
    });
    assert_eq!(
        loaded.diagnostics[0].code,
        kinc::diag::Code::ExpansionTooLarge
    );

    // A typo in a megabyte-long name gets no suggestion, at once (it took over a minute).
    let long = "a".repeat(1 << 20);
    let text = format!(
        "<robot name=\"r\"><link name=\"{long}\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\"><parent link=\"{long}x\"/><child link=\"b\"/></joint></robot>"
    );
    let loaded = within("a typo in a 1 MB name", Duration::from_secs(1), || {
        kinc::front::load_str("typo.urdf", &text)
    });
    assert_eq!(loaded.diagnostics[0].code, kinc::diag::Code::UnknownLink);

    if let Some(peak) = peak_memory() {
        eprintln!("peak memory: {} MB", peak >> 20);
        // Measured 456 MB, nearly all of it the 400k-sibling file (its 44 MB text, the robot
        // read from it and the validated model); 965 MB with a whole-document XML tree.
        assert!(peak < 500 << 20, "peak memory {} MB", peak >> 20);
    }
}
