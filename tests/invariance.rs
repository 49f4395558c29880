//! Coordinate invariance (docs/theory.md): with θ = Tφ for an invertible
//! constant T, the congruent model TᵀK(q̄)T has Δ' = (det T)²·Δ exactly, the
//! same primitive polynomial, the same certified roots, and — for symmetric
//! K — the same stability index and root classes (Sylvester's law of
//! inertia); a one-sided change K·T scales Δ by det T and keeps the roots.

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, int};
use aeropoly::matrix::{Matrix, determinant};
use aeropoly::model::Model;
use aeropoly::poly::{MPoly, Symbols};
use num_traits::Zero;
use proptest::prelude::*;

fn matrix(n: usize, v: &[i64]) -> Matrix<Q> {
    Matrix::from_rows((0..n).map(|i| (0..n).map(|j| int(v[i * n + j])).collect()).collect()).unwrap()
}

/// A model with K given whole (`stiffness`), as a file with `stiffness = …` would be.
fn whole(k: &Matrix<MPoly>, n: usize) -> Model {
    let dofs: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let refs: Vec<&str> = dofs.iter().map(String::as_str).collect();
    Model::builder(&refs, k.clone())
        .title("t")
        .symbols(Symbols::new(vec!["qbar".into()]))
        .build()
        .unwrap()
}

fn models() -> impl Strategy<Value = (usize, Vec<i64>, Vec<i64>, Vec<i64>)> {
    (2usize..=3).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec(-3i64..=3, n * n),
            prop::collection::vec(-3i64..=3, n * n),
            prop::collection::vec(-2i64..=2, n * n),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn congruence_keeps_roots_and_classes((n, b, a, t) in models()) {
        // K_S = BᵀB + nI (SPD), K_A symmetric: K(q̄) symmetric.
        let bm = matrix(n, &b);
        let mut ks = bm.transpose().mul(&bm);
        for i in 0..n {
            let v = ks.get(i, i) + int(n as i64);
            ks.set(i, i, v);
        }
        let am = matrix(n, &a);
        let ka = am.add(&am.transpose());
        let tm = matrix(n, &t);
        let det_t = determinant(&tm);
        prop_assume!(!det_t.is_zero());

        let m = Model::from_parts("k", &["a", "b", "c"][..n], &ks, &ka).unwrap();
        let tp = tm.map(|q| MPoly::constant(q.clone()));
        let k2 = tp.transpose().mul(&m.stiffness).mul(&tp);
        let m2 = whole(&k2, n);
        let opts = AnalysisOptions { all_modes_up_to: 0, ..Default::default() };
        let (x, y) = (analyze(&m, &opts), analyze(&m2, &opts));

        let scale = MPoly::constant(&det_t * &det_t);
        prop_assert_eq!(y.characteristic.clone(), x.characteristic.map(|c| c.mul(&scale)));
        let (rx, ry) = (x.roots.unwrap(), y.roots.unwrap());
        prop_assert_eq!(rx.real.len(), ry.real.len());
        for (p, q) in rx.real.iter().zip(&ry.real) {
            prop_assert_eq!(&p.root.lo, &q.root.lo);
            prop_assert_eq!(&p.root.hi, &q.root.hi);
            prop_assert_eq!(p.class, q.class);
            prop_assert_eq!((p.index_below, p.index_above), (q.index_below, q.index_above));
        }
        let ix: Vec<usize> = rx.intervals.iter().map(|i| i.index).collect();
        let iy: Vec<usize> = ry.intervals.iter().map(|i| i.index).collect();
        prop_assert_eq!(ix, iy);
        prop_assert_eq!(rx.divergence().is_ok(), ry.divergence().is_ok());

        // A one-sided change K·T (other generalised coordinates, same equations).
        let m3 = whole(&m.stiffness.mul(&tp), n);
        let z = analyze(&m3, &opts);
        prop_assert_eq!(z.characteristic, x.characteristic.map(|c| c.mul(&MPoly::constant(det_t.clone()))));
    }
}
