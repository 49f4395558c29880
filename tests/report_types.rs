//! The typed reports are the JSON: the report of every shipped example (and
//! of every physics subcommand run the tests know) deserialises into its
//! struct and serialises back to the identical text, key order included.

use aeropoly::report::AnalysisReport;
use aeropoly::report::physics::{
    assumed_modes::AssumedModesReport, atmosphere::AtmosphereReport, continuous::ContinuousReport,
    equilibria::EquilibriaReport, flap::FlapReport, flap_design::FlapDesignReport, frequencies::FrequenciesReport,
    matchpoint::MatchpointReport,
};
use aeropoly::report::sweep::SweepReport;
use serde::Serialize;
use serde::de::DeserializeOwned;

mod common;

/// Parses `text` as `T` and prints it again: the same text.
fn round_trip<T: Serialize + DeserializeOwned>(text: &str, what: &str) {
    let typed: T = serde_json::from_str(text).unwrap_or_else(|e| panic!("{what}: does not read back: {e}"));
    let again = aeropoly::report::json::pretty(&typed);
    assert_eq!(again, text, "{what}: differs after a round trip");
    let value: serde_json::Value = serde_json::from_str(text).expect("JSON");
    let from_value: T = serde_json::from_value(value.clone()).expect("reads from a value");
    assert_eq!(serde_json::to_value(&from_value).expect("serialises"), value, "{what}");
}

fn cli(args: &[&str]) -> String {
    let o = common::aeropoly(args);
    assert!(o.status.success(), "{args:?}: {}", common::stderr(&o));
    common::stdout(&o)
}

#[test]
fn every_analyze_report_round_trips() {
    let runs = common::report_runs();
    for args in &runs {
        let mut all = vec!["analyze", "--format", "json"];
        all.extend_from_slice(args);
        round_trip::<AnalysisReport>(&cli(&all), &format!("{args:?}"));
    }
    // Every example file, built in or not.
    let mut files: Vec<String> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/examples"))
        .expect("examples/")
        .filter_map(|e| e.ok()?.path().to_str().map(String::from))
        .filter(|n| n.ends_with(".toml"))
        .collect();
    files.sort();
    assert!(files.len() >= aeropoly::builtin::EXAMPLES.len(), "{files:?}");
    for path in &files {
        round_trip::<AnalysisReport>(&cli(&["analyze", path, "--format", "json"]), path);
    }
}

#[test]
fn the_library_report_is_the_cli_report() {
    let m = common::load_example("three_segment_35000ft", &[]);
    let a = aeropoly::analysis::analyze(&m, &Default::default());
    let typed = AnalysisReport::new(&m, &a);
    assert!(typed.physics.is_some(), "a [reference] model has a physics section");
    assert_eq!(
        serde_json::to_value(&typed).expect("serialises"),
        aeropoly::report::json::report(&m, &a)
    );
    let mut cli: serde_json::Value = serde_json::from_str(&cli(&[
        "analyze",
        "--example",
        "three_segment_35000ft",
        "--format",
        "json",
    ]))
    .expect("JSON");
    let mut lib = serde_json::to_value(&typed).expect("serialises");
    // Timings are wall-clock; everything else agrees.
    cli["timings_ms"] = serde_json::Value::Null;
    lib["timings_ms"] = serde_json::Value::Null;
    assert_eq!(cli, lib);
}

#[test]
fn every_physics_report_round_trips() {
    for (name, args) in common::physics_runs() {
        let text = cli(&args);
        let what = format!("{args:?}");
        match name {
            "matchpoint" => round_trip::<MatchpointReport>(&text, &what),
            "continuous" => round_trip::<ContinuousReport>(&text, &what),
            "frequencies" => round_trip::<FrequenciesReport>(&text, &what),
            "assumed-modes" => round_trip::<AssumedModesReport>(&text, &what),
            "equilibria" => round_trip::<EquilibriaReport>(&text, &what),
            "flap" => round_trip::<FlapReport>(&text, &what),
            "flap-design" => round_trip::<FlapDesignReport>(&text, &what),
            "atmosphere" => round_trip::<AtmosphereReport>(&text, &what),
            "sweep" => round_trip::<SweepReport>(&text, &what),
            other => panic!("no report type for {other}"),
        }
    }
}

#[test]
fn the_continuous_report_tells_the_wing_from_the_table() {
    let wing: ContinuousReport = serde_json::from_str(&cli(&[
        "continuous",
        "--example",
        "continuous_spring_root",
        "--format",
        "json",
    ]))
    .expect("reads");
    let ContinuousReport::Wing(w) = wing else {
        panic!("a wing report")
    };
    assert_eq!(w.root, "spring");
    assert_eq!(w.chain.len(), 5);
    let table: ContinuousReport = serde_json::from_str(&cli(&[
        "continuous",
        "--example",
        "continuous_two_springs",
        "--equal-springs",
        "1,2",
        "--format",
        "json",
    ]))
    .expect("reads");
    let ContinuousReport::EqualSprings(t) = table else {
        panic!("a table")
    };
    assert_eq!(t.equal_springs.len(), 2);
}
