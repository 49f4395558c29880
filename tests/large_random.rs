//! Random models at 7–20 dofs (the sizes where the multimodular, tridiagonal
//! and pencil-eigenvalue paths take over): every determinant method agrees
//! with every other, and `analyze` accounts for the whole degree with
//! certified real roots.

use aeropoly::algo::sign_at;
use aeropoly::algo::square_free_part;
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, int};
use aeropoly::matrix::{DetMethod, Matrix, determinant_with};
use aeropoly::poly::UPoly;
use aeropoly::workloads::{self, SplitMix64};
use proptest::prelude::*;

/// A symmetric tridiagonal pencil with random small entries.
fn tridiagonal(n: usize, seed: u64) -> (Matrix<Q>, Matrix<Q>) {
    let mut rng = SplitMix64(seed);
    let (mut ks, mut ka) = (Matrix::zeros(n, n), Matrix::zeros(n, n));
    for i in 0..n {
        ks.set(i, i, int(4 + rng.small(3)));
        ka.set(i, i, int(rng.small(2)));
        if i + 1 < n {
            let (s, a) = (int(rng.small(2)), int(rng.small(1)));
            ks.set(i, i + 1, s.clone());
            ks.set(i + 1, i, s);
            ka.set(i, i + 1, a.clone());
            ka.set(i + 1, i, a);
        }
    }
    (ks, ka)
}

fn check_all_methods(parts: &(Matrix<Q>, Matrix<Q>)) -> Result<UPoly<Q>, TestCaseError> {
    let k = workloads::pencil(parts);
    let reference = determinant_with(&k, DetMethod::Bareiss);
    for m in DetMethod::ALL {
        prop_assert_eq!(&determinant_with(&k, m), &reference, "{:?} at n = {}", m, k.rows());
    }
    Ok(reference)
}

fn check_analysis(parts: &(Matrix<Q>, Matrix<Q>), delta: &UPoly<Q>) -> Result<(), TestCaseError> {
    let a = analyze(&workloads::model("random", parts), &AnalysisOptions::default());
    prop_assert_eq!(a.numeric.as_ref(), Some(delta));
    if delta.degree().unwrap_or(0) == 0 {
        return Ok(());
    }
    let r = a.roots.as_ref().expect("numeric, non-singular");
    let sqf = square_free_part(delta);
    let mut count = 0;
    for c in &r.real {
        count += c.root.multiplicity;
        match &c.root.exact {
            Some(x) => prop_assert!(delta.eval(x) == Q::from_integer(0.into())),
            None => {
                let (lo, hi) = (sign_at(&sqf, &c.root.lo), sign_at(&sqf, &c.root.hi));
                prop_assert!(lo.is_ne() && hi.is_ne() && lo != hi, "bracket not certified");
            }
        }
    }
    count += 2 * r.complex.iter().map(|z| z.multiplicity).sum::<usize>();
    prop_assert_eq!(count, delta.degree().unwrap());
    Ok(())
}

proptest! {
    // Few cases: each is a full exact analysis of a dense model.
    #![proptest_config(ProptestConfig { cases: 3, ..ProptestConfig::default() })]

    #[test]
    fn dense_models_of_7_to_10_dofs(n in 7usize..=10, seed in any::<u64>()) {
        let parts = workloads::dense(n, seed);
        let delta = check_all_methods(&parts)?;
        check_analysis(&parts, &delta)?;
    }

    #[test]
    #[cfg_attr(debug_assertions, ignore = "an exact analysis at 20 dofs: run with --release")]
    fn dense_models_of_15_to_20_dofs_by_the_multimodular_paths(n in 15usize..=20, seed in any::<u64>()) {
        let parts = workloads::dense(n, seed);
        let k = workloads::pencil(&parts);
        let modular = determinant_with(&k, DetMethod::Modular);
        prop_assert_eq!(&determinant_with(&k, DetMethod::ModularEvaluation), &modular);
        prop_assert_eq!(&determinant_with(&k, DetMethod::Auto), &modular);
        check_analysis(&parts, &modular)?;
    }

    #[test]
    fn tridiagonal_models_of_7_to_20_dofs(n in 7usize..=20, seed in any::<u64>()) {
        let parts = tridiagonal(n, seed);
        let delta = check_all_methods(&parts)?;
        check_analysis(&parts, &delta)?;
    }
}
