//! Helpers shared by the integration tests: running the built binary and
//! loading built-in examples with `--set`-style bindings.
// Each test crate uses only some of these.
#![allow(dead_code)]

pub mod schema;

use std::process::{Command, Output};

use aeropoly::domain::parse_rational;
use aeropoly::model::{LoadOptions, Model, parse_model};

/// Runs the `aeropoly` binary with these arguments.
pub fn aeropoly(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A built-in example with `NAME=VALUE` bindings applied.
pub fn load_example(name: &str, set: &[(&str, &str)]) -> Model {
    let src = aeropoly::builtin::example(name).expect("example exists").source;
    let overrides = set
        .iter()
        .map(|(k, v)| (k.to_string(), parse_rational(v).unwrap()))
        .collect();
    parse_model(
        src,
        &LoadOptions {
            overrides,
            ..Default::default()
        },
    )
    .expect("example parses")
}

/// The `analyze` argument lists whose JSON reports the report tests walk:
/// every built-in example, plus free symbols bound to values.
pub fn report_runs() -> Vec<Vec<&'static str>> {
    let mut runs: Vec<Vec<&str>> = aeropoly::builtin::EXAMPLES
        .iter()
        .map(|e| vec!["--example", e.name])
        .collect();
    runs.push(vec!["--example", "twist_feedback", "--set", "k=-2"]);
    runs.push(vec!["--example", "staggered_equilibrium", "--set", "t=0.3"]);
    runs
}
