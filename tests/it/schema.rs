//! The checked-in JSON Schema of the YAML format must be the one generated from the Rust types.

use kinc_tests::workspace_root;

#[test]
fn checked_in_schema_is_up_to_date() {
    let path = workspace_root().join("schemas/kinc-robot.schema.json");
    let checked_in = std::fs::read_to_string(&path).expect("schemas/kinc-robot.schema.json");
    let generated = kinc::front::yaml::json_schema();
    assert!(
        checked_in == generated,
        "schemas/kinc-robot.schema.json is stale: regenerate it with `cargo run -p kinc-cli -- schema > schemas/kinc-robot.schema.json`"
    );
    let schema: serde_json::Value = serde_json::from_str(&generated).expect("the schema is JSON");
    assert_eq!(schema["$schema"], "http://json-schema.org/draft-07/schema#");
    for key in [
        "name", "units", "links", "joints", "dh", "frames", "cameras", "chain",
    ] {
        assert!(
            schema["properties"][key].is_object(),
            "the schema lacks `{key}`"
        );
    }
}
