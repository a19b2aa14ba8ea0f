//! Any bytes, read as a kinc YAML file (tree or DH form).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let loaded = kinc::front::load_bytes("fuzz.yaml", data);
    kinc_fuzz::exercise(&loaded);
});
