//! Build the two-segment wing in code, get Δ(q̄) and its certified roots.
//!
//! `cargo run --example api_two_segment` prints
//! Δ = qbar^2 - 7*qbar + 6, the roots 1 (entry, the divergence) and 6
//! (transition), and the divergence mode.

use aeropoly::domain::int;
use aeropoly::matrix::Matrix;
use aeropoly::{AnalysisOptions, Model, analyze};

fn main() {
    // K_S: root spring 3K plus 2K between the segments; K_A = I (each
    // segment's lift feeds its own twist). K(q̄) = K_S − q̄ K_A.
    let ks = Matrix::from_rows(vec![vec![int(5), int(-2)], vec![int(-2), int(2)]]).expect("rows of equal length");
    let ka = Matrix::identity(2);
    let model = Model::from_parts("two segments", &["theta1", "theta2"], &ks, &ka).expect("2×2 parts for two dofs");

    let a = analyze(&model, &AnalysisOptions::default());
    let delta = a.characteristic.to_text("qbar", &model.symbols);
    println!("Δ = {delta}");
    assert_eq!(delta, "qbar^2 - 7*qbar + 6");

    let roots = a.roots.expect("no free symbols, so roots are computed");
    for r in &roots.real {
        println!(
            "root {} in [{}, {}]: {} (index {} → {})",
            r.root.value,
            r.root.lo,
            r.root.hi,
            r.class.name(),
            r.index_below,
            r.index_above
        );
    }
    let d = roots.divergence().expect("the model diverges");
    assert_eq!(d.root.value, 1.0);
    println!(
        "divergence q̄_D = {}, mode {:?}",
        d.root.value,
        d.mode.as_ref().map(|m| &m.shape)
    );
}
