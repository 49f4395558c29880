//! The three ways of writing K (stiffness / structural + aerodynamic /
//! elements) give the identical characteristic polynomial.

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::parse_model;

const EXPLICIT: &str = r#"
dofs = ["theta1", "theta2"]
stiffness = [["5 - qbar", "-2"], ["-2", "2 - qbar"]]
"#;
const PARTS: &str = r#"
dofs = ["theta1", "theta2"]
structural = [[5, -2], [-2, 2]]
aerodynamic = [[1, 0], [0, 1]]
"#;
const ELEMENTS: &str = r#"
dofs = ["theta1", "theta2"]
[[element]]
dofs = ["theta1"]
structural = [[3]]
[[element]]
dofs = ["theta2", "theta1"]
structural = [[2, -2], [-2, 2]]
[[element]]
dofs = ["theta1"]
aerodynamic = [[1]]
[[element]]
dofs = ["theta2"]
aerodynamic = [[1]]
"#;
// Forms mix across tables (the report states the sum); one table gives one form.
const MIXED: &str = r#"
dofs = ["theta1", "theta2"]
stiffness = [["-qbar", 0], [0, 0]]
[[element]]
dofs = ["theta1"]
structural = [[3]]
[[element]]
dofs = ["theta1", "theta2"]
structural = [[2, -2], [-2, 2]]
aerodynamic = [[0, 0], [0, 1]]
"#;

#[test]
fn three_forms_give_the_same_polynomial() {
    let polys: Vec<_> = [EXPLICIT, PARTS, ELEMENTS, MIXED]
        .iter()
        .map(|src| {
            let m = parse_model(src, &Default::default()).unwrap();
            assert_eq!(
                m.stiffness,
                parse_model(EXPLICIT, &Default::default()).unwrap().stiffness
            );
            analyze(&m, &AnalysisOptions::default()).characteristic
        })
        .collect();
    assert!(polys.windows(2).all(|w| w[0] == w[1]));
    assert_eq!(
        polys[0].to_text("qbar", &aeropoly::poly::Symbols::new(vec!["qbar".into()])),
        "qbar^2 - 7*qbar + 6"
    );
}

#[test]
fn parts_are_known_only_without_an_explicit_matrix() {
    assert!(parse_model(PARTS, &Default::default()).unwrap().parts.is_some());
    assert!(parse_model(ELEMENTS, &Default::default()).unwrap().parts.is_some());
    assert!(parse_model(EXPLICIT, &Default::default()).unwrap().parts.is_none());
    let mixed = parse_model(MIXED, &Default::default()).unwrap();
    assert!(mixed.parts.is_none());
    assert!(
        mixed.notes.iter().any(|n| n.starts_with("K = stiffness + structural")),
        "{:?}",
        mixed.notes
    );
    assert!(parse_model(PARTS, &Default::default()).unwrap().notes.is_empty());
}

#[test]
fn parameters_may_use_each_other_in_any_order_and_set_propagates() {
    let src = r#"
dofs = ["a"]
structural = [["KT"]]
aerodynamic = [["ratio"]]
[parameters]
ratio = "KT/2"
KT = 4
"#;
    let syms = aeropoly::poly::Symbols::new(vec!["qbar".into()]);
    let m = parse_model(src, &Default::default()).unwrap();
    assert_eq!(
        analyze(&m, &AnalysisOptions::default())
            .characteristic
            .to_text("qbar", &syms),
        "-2*qbar + 4"
    );
    let set = aeropoly::model::LoadOptions {
        overrides: vec![("KT".into(), aeropoly::domain::int(6))],
        ..Default::default()
    };
    let m = parse_model(src, &set).unwrap();
    assert_eq!(
        analyze(&m, &AnalysisOptions::default())
            .characteristic
            .to_text("qbar", &syms),
        "-3*qbar + 6"
    );
}
