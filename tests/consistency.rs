//! Reports agree with themselves: one factorisation over ℚ behind the text,
//! JSON, Markdown and LaTeX; symbolic closed forms with their squares and
//! common factors factored; critical-value texts as a textbook writes them;
//! multiplicities wherever a root is listed.

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::{LoadOptions, parse_model};
use aeropoly::report;

fn reports(src: &str) -> (String, serde_json::Value, String) {
    let m = parse_model(src, &LoadOptions::default()).expect("loads");
    let a = analyze(&m, &AnalysisOptions::default());
    (
        report::text::report(&m, &a),
        report::json::report(&m, &a),
        report::markdown::report(&m, &a),
    )
}

#[test]
fn one_factorisation_in_every_format() {
    let (text, json, markdown) = reports("dofs = [\"a\"]\nstiffness = [[\"(qbar^2 - 2)^2*(qbar - 1)\"]]\n");
    assert!(text.contains("Δ = (qbar - 1)*(qbar^2 - 2)^2"), "{text}");
    let cf = &json["closed_form"]["characteristic"];
    assert_eq!(cf["factored"], "(qbar - 1)*(qbar^2 - 2)^2");
    assert_eq!(cf["complete"], true);
    assert!(
        markdown.contains(r"\left(\bar{q} - 1\right)\left(\bar{q}^{2} - 2\right)^{2}"),
        "{markdown}"
    );
    // The double roots ±√2 are listed with their multiplicity.
    assert!(text.contains("qbar = ± sqrt(2)  (multiplicity 2)"), "{text}");
    assert_eq!(json["real_roots"][0]["multiplicity"], 2);
}

#[test]
fn symbolic_squares_and_common_factors_are_factored() {
    let (text, json, _) =
        reports("dofs = [\"x\"]\nfree = [\"a\", \"b\"]\nstiffness = [[\"(a + b)^2*(qbar - a)^2*qbar\"]]\n");
    assert_eq!(
        json["closed_form"]["characteristic"]["factored"],
        "(a + b)^2*qbar*(qbar - a)^2"
    );
    assert!(text.contains("qbar = a  (multiplicity 2)"), "{text}");
}

#[test]
fn critical_value_texts_read_as_a_textbook() {
    let (text, _, _) = reports("dofs = [\"a\"]\nfree = [\"R\"]\nstiffness = [[\"R*qbar^2 - qbar\"]]\n");
    assert!(
        text.contains(
            "constant term: a root passes through the origin — identically zero: a root sits at the origin for every R"
        ),
        "{text}"
    );
    assert!(!text.contains("0 — no real R"), "{text}");
    let (text, _, _) = reports(aeropoly::builtin::example("twist_feedback").unwrap().source);
    assert!(
        text.contains("constant term: a root passes through the origin — 6\n    never zero"),
        "{text}"
    );
    assert!(!text.contains("6 = 6"), "{text}");
}

fn run_json(args: &[&str]) -> serde_json::Value {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(args)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

#[test]
fn a_double_frequency_counts_two_modes() {
    // At q̄ = 7/8 both squared frequencies of the section are 1/2.
    let v = run_json(&[
        "frequencies",
        "--example",
        "typical_section_dynamics",
        "--qbar-max",
        "7/4",
        "--steps",
        "2",
        "--format",
        "json",
    ]);
    let row = &v["sweep"][1];
    assert_eq!(row["qbar"], "7/8");
    assert_eq!(row["omega2"], serde_json::json!([0.5, 0.5]));
}

#[test]
fn one_name_for_one_quantity_across_subcommands() {
    let a = run_json(&["analyze", "--example", "three_segment_35000ft", "--format", "json"]);
    let m = run_json(&["matchpoint", "--example", "three_segment_35000ft", "--format", "json"]);
    let (ra, rm) = (&a["physics"]["roots"][0], &m["roots"][0]);
    let keys = |v: &serde_json::Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(ra), keys(rm));
    assert_eq!(ra, rm);
    assert!(ra["speed_incompressible"].is_number());
}

#[test]
fn a_constant_determinant_has_its_closed_form_heading() {
    let (text, _, _) = reports("variable = \"x\"\ndofs = [\"a\"]\nstiffness = [[6]]\n");
    assert!(
        text.contains("Closed form:\n  Δ = 6 does not depend on x: no root"),
        "{text}"
    );
    let (text, _, _) = reports("dofs = [\"a\"]\nfree = [\"K\"]\nstiffness = [[\"K^2 + 2*K + 1\"]]\n");
    assert!(
        text.contains("Closed form:\n  Δ = (K + 1)^2 does not depend on qbar: no root"),
        "{text}"
    );
}
