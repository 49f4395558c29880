//! The conventions of a published tool: shell completions, the man page, the
//! model-file JSON Schema (committed copy up to date) and reading a model from
//! standard input. Every shipped example is validated against the schema in
//! `tests/model_schema.rs` (and with `jsonschema` in `python/tests/test_schema.py`).

mod common;

use std::io::Write;
use std::process::{Command, Stdio};

use common::{aeropoly, stderr, stdout};

#[test]
fn completions_cover_every_subcommand_in_each_shell() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let o = aeropoly(&["completions", shell]);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        let script = stdout(&o);
        for sub in [
            "analyze",
            "sweep",
            "plot",
            "check-equivalent",
            "completions",
            "man",
            "schema",
        ] {
            assert!(script.contains(sub), "{shell} completion lacks `{sub}`");
        }
    }
    let bad = aeropoly(&["completions", "tcsh"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn the_man_page_has_a_section_per_subcommand() {
    let o = aeropoly(&["man"]);
    assert!(o.status.success());
    let page = stdout(&o);
    assert!(page.contains(".TH aeropoly 1"));
    assert!(page.contains(".SH NAME"));
    for sub in ["ANALYZE", "SWEEP", "PLOT", "MATCHPOINT"] {
        assert!(
            page.contains(&format!(".SH \"AEROPOLY {sub}\"")),
            "no section for {sub}"
        );
    }
    assert!(page.contains("\\-\\-timeout"));
}

#[test]
fn the_committed_model_schema_is_the_generated_one() {
    let o = aeropoly(&["schema"]);
    assert!(o.status.success());
    let committed = include_str!("../docs/model.schema.json");
    assert_eq!(
        stdout(&o),
        committed,
        "docs/model.schema.json is stale: run `cargo run --release -- schema > docs/model.schema.json`"
    );
    let schema: serde_json::Value = serde_json::from_str(committed).unwrap();
    assert_eq!(schema["additionalProperties"], false);
    assert_eq!(schema["definitions"]["input"]["required"], serde_json::json!(["rhs"]));
}

fn analyze_stdin(input: &str, args: &[&str]) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

#[test]
fn analyze_dash_reads_the_model_from_standard_input() {
    let src = aeropoly::builtin::example("two_segment").unwrap().source;
    let o = analyze_stdin(src, &["analyze", "-", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["characteristic"]["text"], "qbar^2 - 7*qbar + 6");
    let bad = analyze_stdin("dofs = [\"a\"]\nstifness = [[1]]\n", &["analyze", "-"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        stderr(&bad).starts_with("error: <stdin>:2:1: stifness: unknown key"),
        "{}",
        stderr(&bad)
    );
}
