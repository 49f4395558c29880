//! `[expected]`: printed results are compared in exact arithmetic under the
//! documented rule (the whole certified bracket within 10^(−d) of the
//! printed value), and every printed value that is not understood is a
//! located error, never ignored.

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::{LoadOptions, parse_model};

const MODEL: &str = r#"
dofs = ["theta1", "theta2"]
structural = [[2, -1], [-1, 1]]
aerodynamic = [[1, 0], [0, 1]]
inputs.alpha.rhs = [1, 1]
outputs.lift = { input = "alpha", expr = "1 + theta1 + theta2" }
"#;

fn verdicts(expected: &str) -> Vec<(String, bool, String)> {
    let m = parse_model(&format!("{MODEL}{expected}"), &LoadOptions::default()).expect("loads");
    analyze(&m, &AnalysisOptions::default())
        .checks
        .into_iter()
        .map(|c| (c.what, !c.status.is_disagreement(), c.computed))
        .collect()
}

fn error(expected: &str) -> String {
    parse_model(&format!("{MODEL}{expected}"), &LoadOptions::default())
        .expect_err("refused")
        .to_string()
}

#[test]
fn the_seventeenth_digit_disagrees() {
    // Δ = q̄² − 3q̄ + 1: divergence (3 − √5)/2 = 0.38196601125010515179541316…
    let v = verdicts("[expected]\ndivergence = \"0.3819660112501051600000\"\n");
    assert_eq!(v[0].0, "divergence");
    assert!(!v[0].1, "{v:?}");
    // The computed value is shown to the printed precision, from the bracket.
    assert_eq!(v[0].2, "0.381966011250105151795413");
    let v = verdicts("[expected]\ndivergence = \"0.38196601125010515179541\"\n");
    assert!(v[0].1, "{v:?}");
    let v = verdicts("[expected]\ndivergence = 0.3820\nreal_roots = [0.3820, 2.6180]\n");
    assert!(v.iter().all(|c| c.1), "{v:?}");
    let v = verdicts("[expected]\ndivergence = 0.3819\n");
    assert!(v[0].1, "6.6e-5 off, within 1e-4: {v:?}");
    let v = verdicts("[expected]\ndivergence = 0.3818\n");
    assert!(!v[0].1, "1.7e-4 off: {v:?}");
    // Exponent notation: 3.82e-1 has 3 decimals.
    let v = verdicts("[expected]\ndivergence = 3.820e-1\n");
    assert!(v[0].1, "{v:?}");
}

#[test]
fn a_reversal_is_checked_exactly_too() {
    // N = Δ + (2 − q̄) + (3 − q̄) = (q̄ − 2)(q̄ − 3): reversal exactly 2.
    let v = verdicts("[expected.outputs.lift]\nreversal = 2\n");
    assert_eq!(v[0].0, "reversal of `lift`");
    assert!(v[0].1, "{v:?}");
    assert_eq!(v[0].2, "2.000000");
    let v = verdicts("[expected.outputs.lift]\nreversal = 1.8\n");
    assert!(!v[0].1, "{v:?}");
}

#[test]
fn printed_values_of_the_wrong_shape_are_located_errors() {
    let e = error("[expected.divergence]\nvalue = 0.38\n");
    assert!(e.contains("expected.divergence") && e.contains("a number"), "{e}");
    let e = error("[expected.outputs.lift.reversal]\nvalue = 0.1\n");
    assert!(e.contains("expected.outputs.lift.reversal"), "{e}");
    let e = error("[expected]\ndivergense = 0.38\n");
    assert!(e.contains("divergense") && e.contains("divergence"), "{e}");
    let e = error("[expected]\nreal_roots = 0.38\n");
    assert!(e.contains("expected.real_roots"), "{e}");
    let e = error("[expected]\nreal_roots = [[0.38]]\n");
    assert!(e.contains("expected.real_roots"), "{e}");
    let e = error("[expected.outputs.lift]\nreversl = 0.1\n");
    assert!(e.contains("reversl"), "{e}");
}
