//! Parse a model from text with a free symbol, then sweep the symbol
//! exactly: the typical section with its torsion spring scaled by `s`.
//!
//! `cargo run --example api_typical_section` prints Δ(q̄) with the symbol
//! kept, then the divergence pressure for a few exact values of `s`.

use aeropoly::domain::{Q, parse_rational};
use aeropoly::{AnalysisOptions, LoadOptions, analyze, parse_model};

const MODEL: &str = r#"
title = "Typical section, torsion spring s·K"
dofs = ["alpha"]
free = ["s"]
stiffness = [["s - qbar"]]
"#;

fn main() {
    let symbolic = parse_model(MODEL, &LoadOptions::default()).expect("a valid model");
    let a = analyze(&symbolic, &AnalysisOptions::default());
    println!("Δ = {}", a.characteristic.to_text("qbar", &symbolic.symbols));
    assert!(a.roots.is_none(), "roots need numbers");

    for s in ["1/2", "1", "2.5"] {
        let value: Q = parse_rational(s).expect("an exact number");
        let options = LoadOptions {
            overrides: vec![("s".into(), value.clone())],
            ..Default::default()
        };
        let m = parse_model(MODEL, &options).expect("a valid model");
        let roots = analyze(&m, &AnalysisOptions::default()).roots.expect("numeric now");
        let d = roots.divergence().expect("one entry");
        // The root is rational, so it comes out exact: q̄_D = s.
        assert_eq!(d.root.exact.as_ref(), Some(&value));
        println!("s = {s}: q̄_D = {} (exact)", d.root.exact.as_ref().expect("rational"));
    }
}
