//! The committed JSON Schema must be what the code generates, and must accept the example.

use crate::support::root;

const SCHEMA: &str = "schema/toonbend-1.schema.json";

#[test]
fn committed_schema_matches_the_code() {
    let path = root().join(SCHEMA);
    let generated = toonbend::format::json_schema();
    if std::env::var_os("TOONBEND_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
        panic!("{SCHEMA} regenerated because TOONBEND_BLESS is set; run again without it");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{SCHEMA} differs from the file form in src/format.rs; regenerate it with \
         TOONBEND_BLESS=1 cargo test --test integration schema (then run again without it)"
    );
}

#[test]
fn schema_names_every_top_level_field() {
    let schema: serde_json::Value = serde_json::from_str(&toonbend::format::json_schema()).unwrap();
    let props = schema["properties"].as_object().expect("an object schema");
    for field in ["format", "fps", "y", "bend", "bones", "strokes", "clips"] {
        assert!(props.contains_key(field), "schema lacks {field}");
    }
    assert_eq!(
        schema["additionalProperties"],
        serde_json::Value::Bool(false),
        "unknown fields are refused"
    );
}
