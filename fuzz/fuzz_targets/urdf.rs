//! Any bytes, read as a URDF file.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let loaded = kinc::front::load_bytes("fuzz.urdf", data);
    kinc_fuzz::exercise(&loaded);
});
