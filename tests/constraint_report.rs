//! A model with declared constraints names what each root list is of: Δ's
//! roots, the constraint singularities (roots of det D) and the roots of
//! det K_r on which stability is judged, so no two lines disagree (issue 19,
//! defect 3).

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::int;
use aeropoly::model::{LoadOptions, parse_model};
use aeropoly::report;

const STEADY_ROLL: &str = r#"
    title = "steady roll"
    constraints = ["w"]
    dofs = ["theta", "w"]
    stiffness = [["1 - qbar", "qbar"], ["qbar", "-qbar"]]
    [parameters]
    a = 0.5
    b = -0.2
    [inputs.delta]
    rhs = ["qbar*(a + b)", "-qbar*a"]
    [outputs.roll]
    input = "delta"
    expr = "w"
"#;

#[test]
fn steady_roll_lists_the_roots_of_delta_and_of_the_reduced_determinant_apart() {
    let m = parse_model(STEADY_ROLL, &LoadOptions::default()).unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    let r = a.roots.as_ref().unwrap();
    let c = r.reduced.as_ref().unwrap();
    assert_eq!(c.constrained, ["w"]);
    assert_eq!(c.determinant.degree(), Some(0));
    assert_eq!(c.delta_roots.len(), 1);
    assert_eq!(c.delta_roots[0].exact, Some(int(0)));
    assert_eq!(c.singularities[0].exact, Some(int(0)));

    let text = report::text::report(&m, &a);
    assert!(text.contains("  Δ = -qbar\n"), "{text}");
    assert!(text.contains("Real roots of Δ = det D · det K_r: 0\n"), "{text}");
    assert!(text.contains("of det D = -qbar (constraint singularities: w"), "{text}");
    assert!(
        text.contains("Real roots of det K_r = 1 (the stiffness once the constraints on w hold"),
        "{text}"
    );
    // The old contradictions: Δ = −q̄ next to "Real roots of Δ: none" and
    // "the determinant does not depend on the variable".
    assert!(!text.contains("Real roots of Δ (certified"), "{text}");
    assert!(!text.contains("the determinant does not depend"), "{text}");
    assert!(
        text.contains("det K_r (the stiffness once the constraints hold) does not depend"),
        "{text}"
    );

    let json = report::json::report(&m, &a);
    assert_eq!(json["real_roots"].as_array().unwrap().len(), 0);
    let cj = &json["constraints"];
    assert_eq!(cj["reduced_determinant"], "1");
    assert_eq!(cj["block_determinant"], "-qbar");
    assert_eq!(cj["delta_roots"][0]["exact"], "0");
    assert_eq!(cj["singularities"][0]["exact"], "0");
    assert!(json["divergence_note"].as_str().unwrap().contains("det K_r"));

    let md = report::markdown::report(&m, &a);
    assert!(md.contains("$\\det K_r$ has no real root."), "{md}");
    assert!(!md.contains("$\\Delta$ has no real root."), "{md}");
}

#[test]
fn models_without_constraints_have_no_constraints_section() {
    let m = parse_model(
        &STEADY_ROLL.replace("constraints = [\"w\"]", ""),
        &LoadOptions::default(),
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(a.roots.as_ref().unwrap().reduced.is_none());
    let json = report::json::report(&m, &a);
    assert!(json.get("constraints").is_none());
    assert!(report::text::report(&m, &a).contains("Real roots of Δ (certified by exact brackets):"));
}
