//! How a user property-tests their own derivations with `aeropoly::testing`
//! (cargo feature `proptest`): `cargo test --features proptest --test user_equivalence`.
//!
//! The two-segment wing derived twice — in absolute twists θ₁, θ₂ and in the
//! root twist and the relative twist φ = θ₂ − θ₁ — must have the same
//! divergence pressure; and any change of coordinates of any model must keep
//! its roots.
#![cfg(feature = "proptest")]

use aeropoly::model::parse_model;
use aeropoly::testing::{assert_same_roots, invertible, resize, same_roots, symmetric_model, transform};
use proptest::prelude::*;

const ABSOLUTE: &str = r#"
title = "two segments, absolute twists"
dofs = ["theta1", "theta2"]
structural = [[5, -2], [-2, 2]]
aerodynamic = [[1, 0], [0, 1]]
"#;

// θ₂ = θ₁ + φ: K' = Tᵀ K T with T = [[1, 0], [1, 1]].
const RELATIVE: &str = r#"
title = "two segments, relative twist"
dofs = ["theta1", "phi"]
stiffness = [["3 - 2*qbar", "-qbar"], ["-qbar", "2 - qbar"]]
"#;

#[test]
fn my_two_derivations_have_the_same_divergence() {
    let a = parse_model(ABSOLUTE, &Default::default()).unwrap();
    let b = parse_model(RELATIVE, &Default::default()).unwrap();
    assert_same_roots(&a, &b);
}

#[test]
fn a_wrong_derivation_is_caught() {
    let a = parse_model(ABSOLUTE, &Default::default()).unwrap();
    let wrong = parse_model(&RELATIVE.replace("3 - 2*qbar", "3 - qbar"), &Default::default()).unwrap();
    let why = same_roots(&a, &wrong).unwrap_err();
    assert!(why.contains("not proportional"), "{why}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn any_change_of_coordinates_keeps_the_roots(m in symmetric_model(1..=3), t in invertible(3)) {
        let t = resize(&t, m.size());
        prop_assert!(same_roots(&m, &transform(&m, &t)).is_ok());
    }
}
