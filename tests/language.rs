//! The expression language as a user writes it: Unicode names, the constant
//! π (stated in the report), hints naming the model's variable, and K given
//! in one form per table (forms added across elements, and said so).

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::{LoadOptions, parse_model};

fn load(src: &str) -> Result<aeropoly::model::Model, String> {
    parse_model(src, &LoadOptions::default()).map_err(|e| e.to_string())
}

#[test]
fn greek_dof_names_and_pi_load_and_are_reported() {
    let m = load(
        r#"
dofs = ["θ1", "θ2"]
structural = [[5, -2], [-2, 2]]
aerodynamic = [["0.18*pi", 0], [0, 1]]
outputs.twist = { input = "alpha", expr = "θ1 + θ2" }
inputs.alpha.rhs = [1, 0]
"#,
    )
    .expect("Unicode names load");
    assert_eq!(m.dofs, ["θ1", "θ2"]);
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(
        a.warnings
            .iter()
            .any(|w| w.to_string().contains("π is the exact rational 3.14159265358979323846")),
        "{:?}",
        a.warnings
    );
    // Δ(0) = det K_S = 6 whatever π is; Δ has two real roots.
    assert_eq!(a.numeric.as_ref().unwrap().coeff(0), aeropoly::domain::int(6));
    assert_eq!(a.roots.unwrap().real.len(), 2);
}

#[test]
fn a_parameter_named_pi_shadows_the_constant() {
    let m = load("dofs = [\"a\"]\nparameters.pi = 3\nstiffness = [[\"pi - qbar\"]]\n").unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(
        a.warnings.iter().all(|w| !w.to_string().contains('π')),
        "{:?}",
        a.warnings
    );
    assert_eq!(a.roots.unwrap().real[0].root.exact, Some(aeropoly::domain::int(3)));
}

#[test]
fn the_variable_hint_names_the_model_variable() {
    let e = load("variable = \"x\"\ndofs = [\"a\"]\nstiffness = [[\"1 - qbar\"]]\n").unwrap_err();
    assert!(e.contains("this model's variable is named `x`"), "{e}");
}

#[test]
fn stiffness_beside_parts_is_refused_in_one_table_and_stated_across_elements() {
    let e = load("dofs = [\"a\"]\nstiffness = [[\"1 - qbar\"]]\naerodynamic = [[1]]\n").unwrap_err();
    assert!(
        e.contains("`stiffness` and `aerodynamic` describe the same matrix"),
        "{e}"
    );
    let e = load("dofs = [\"a\"]\n[[element]]\ndofs = [\"a\"]\nstiffness = [[1]]\nstructural = [[1]]\n").unwrap_err();
    assert!(e.contains("element 1") || e.contains("structural"), "{e}");
    let m = load(
        "dofs = [\"a\"]\n[[element]]\ndofs = [\"a\"]\nstiffness = [[\"1 - qbar\"]]\n[[element]]\ndofs = [\"a\"]\nstructural = [[2]]\n",
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(
        a.warnings
            .iter()
            .any(|w| w.to_string().contains("K = stiffness + structural")),
        "{:?}",
        a.warnings
    );
    assert_eq!(a.roots.unwrap().real[0].root.exact, Some(aeropoly::domain::int(3)));
}
