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
