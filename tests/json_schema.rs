//! The JSON report of every built-in example (and a bound variant) matches
//! `docs/report.schema.json`, checked by the tests' one schema validator
//! (`tests/common/schema.rs`).

use std::process::Command;

use serde_json::Value;

mod common;

use common::schema::validate;

fn report(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(["analyze", "--format", "json"])
        .args(args)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

#[test]
fn every_report_matches_the_documented_schema() {
    let schema: Value = serde_json::from_str(include_str!("../docs/report.schema.json")).expect("the schema parses");
    let runs = common::report_runs();
    for args in runs {
        let mut errors = Vec::new();
        validate(&report(&args), &schema, &schema, "$", &mut errors);
        assert!(errors.is_empty(), "{args:?}:\n{}", errors.join("\n"));
    }
}

#[test]
fn the_validator_rejects_what_it_should() {
    let schema: Value = serde_json::from_str(include_str!("../docs/report.schema.json")).expect("the schema parses");
    let mut v = report(&["--example", "two_segment"]);
    v["real_roots"][0]["class"] = Value::String("sideways".into());
    v["surprise"] = Value::Bool(true);
    v.as_object_mut().expect("object").remove("title");
    let mut errors = Vec::new();
    validate(&v, &schema, &schema, "$", &mut errors);
    assert_eq!(errors.len(), 3, "{errors:?}");
}
