//! The JSON reports match their schemas, checked by the tests' one schema
//! validator (`tests/common/schema.rs`): the committed
//! `docs/report.schema.json` is the schema generated from the report types,
//! every built-in example's `analyze` report (and bound variants) matches it,
//! and each physics subcommand's report matches its generated schema.

use std::process::Command;

use serde_json::Value;

mod common;

use common::schema::validate;

fn run_json(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(args)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

fn report(args: &[&str]) -> Value {
    let mut all = vec!["analyze", "--format", "json"];
    all.extend_from_slice(args);
    run_json(&all)
}

fn committed() -> Value {
    serde_json::from_str(include_str!("../docs/report.schema.json")).expect("the schema parses")
}

#[test]
fn the_committed_schema_is_the_generated_one() {
    let generated = aeropoly::report::schema::report_schema("analyze").expect("analyze has a schema");
    assert!(
        committed() == generated,
        "docs/report.schema.json is stale: the report types changed. Regenerate it with\n  \
         cargo run --release -- schema --report > docs/report.schema.json"
    );
    // Key order too (the file is read by people).
    let text = aeropoly::report::json::pretty(&generated);
    assert_eq!(
        text,
        include_str!("../docs/report.schema.json"),
        "docs/report.schema.json is not in generated form; regenerate it with\n  \
         cargo run --release -- schema --report > docs/report.schema.json"
    );
}

#[test]
fn the_schema_verb_prints_the_generated_schema() {
    let o = common::aeropoly(&["schema", "--report"]);
    assert!(o.status.success());
    assert_eq!(common::stdout(&o), include_str!("../docs/report.schema.json"));
    let bad = common::aeropoly(&["schema", "--report", "nonsense"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        common::stderr(&bad).contains("the reports are analyze, matchpoint"),
        "{}",
        common::stderr(&bad)
    );
}

#[test]
fn every_report_matches_the_documented_schema() {
    let schema = committed();
    for args in common::report_runs() {
        let mut errors = Vec::new();
        validate(&report(&args), &schema, &schema, "$", &mut errors);
        assert!(errors.is_empty(), "{args:?}:\n{}", errors.join("\n"));
    }
}

#[test]
fn every_physics_report_matches_its_generated_schema() {
    let runs = common::physics_runs();
    assert!(runs.len() >= 15, "{}", runs.len());
    for (name, args) in runs {
        let schema = aeropoly::report::schema::report_schema(name).expect("a schema");
        let mut errors = Vec::new();
        validate(&run_json(&args), &schema, &schema, "$", &mut errors);
        assert!(errors.is_empty(), "{args:?}:\n{}", errors.join("\n"));
    }
}

#[test]
fn the_validator_rejects_what_it_should() {
    let schema = committed();
    let mut v = report(&["--example", "two_segment"]);
    v["real_roots"][0]["class"] = Value::String("sideways".into());
    v["surprise"] = Value::Bool(true);
    v.as_object_mut().expect("object").remove("title");
    let mut errors = Vec::new();
    validate(&v, &schema, &schema, "$", &mut errors);
    assert_eq!(errors.len(), 3, "{errors:?}");
    // A root without its bracket, and a bracket of three ends.
    let mut v = report(&["--example", "typical_section_aileron"]);
    let reversal = v["outputs"]
        .as_object_mut()
        .and_then(|o| o.values_mut().next())
        .map(|o| &mut o["reversal"])
        .expect("an output");
    reversal.as_object_mut().expect("a root").remove("bracket");
    v["real_roots"][0]["bracket"] = serde_json::json!(["0", "1", "2"]);
    let mut errors = Vec::new();
    validate(&v, &schema, &schema, "$", &mut errors);
    assert_eq!(errors.len(), 2, "{errors:?}");
}
