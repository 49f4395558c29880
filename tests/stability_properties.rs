//! The stability index against independent checks on random models:
//! floating-point eigenvalues of K_S⁻¹K(s) at each sample point (skipped
//! where they are too close to call), and the root-counting shortcut against
//! the energy criterion (exact inertia of K(s)) where both apply.

use std::sync::atomic::{AtomicUsize, Ordering};

use aeropoly::analysis::{AnalysisOptions, IndexMethod, analyze, negative_eigenvalues, stability_indices};
use aeropoly::domain::{Q, int};
use aeropoly::matrix::Matrix;
use aeropoly::model::Model;
use aeropoly::numeric::q_to_f64;
use aeropoly::poly::UPoly;
use nalgebra::DMatrix;
use proptest::prelude::*;

fn matrix(n: usize, v: &[i64]) -> Matrix<Q> {
    Matrix::from_rows((0..n).map(|i| (0..n).map(|j| int(v[i * n + j])).collect()).collect()).unwrap()
}

/// K_S = BᵀB + nI (symmetric positive definite).
fn spd(n: usize, b: &[i64]) -> Matrix<Q> {
    let b = matrix(n, b);
    let mut ks = b.transpose().mul(&b);
    for i in 0..n {
        let v = ks.get(i, i) + int(n as i64);
        ks.set(i, i, v);
    }
    ks
}

fn k_of(ks: &Matrix<Q>, ka: &Matrix<Q>) -> Matrix<UPoly<Q>> {
    let n = ks.rows();
    let mut k = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            k.set(i, j, UPoly::new(vec![ks.get(i, j).clone(), -ka.get(i, j).clone()]));
        }
    }
    k
}

/// Negative real eigenvalues of K(0)⁻¹K(s) by floating point, or `None` if
/// any eigenvalue is too close to the real axis or to zero to decide.
fn float_index(k: &Matrix<UPoly<Q>>, s: &Q) -> Option<usize> {
    let n = k.rows();
    let k0 = DMatrix::from_fn(n, n, |i, j| q_to_f64(&k.get(i, j).eval(&Q::from_integer(0.into()))));
    let ks = DMatrix::from_fn(n, n, |i, j| q_to_f64(&k.get(i, j).eval(s)));
    let m = k0.try_inverse()? * ks;
    let scale = m.amax().max(1.0);
    let mut count = 0;
    // A bounded Schur iteration: nalgebra's unbounded one can cycle on a
    // non-normal matrix.
    let schur = m.try_schur(1e-14, 100_000)?;
    for z in schur.complex_eigenvalues().iter() {
        let tiny = 1e-7 * scale;
        if z.im.abs() < tiny && z.re.abs() < tiny {
            return None;
        }
        if z.im.abs() < tiny {
            if z.re < 0.0 {
                count += 1;
            }
        } else if z.im.abs() < 1e-4 * scale {
            return None;
        }
    }
    Some(count)
}

fn dims() -> impl Strategy<Value = (usize, Vec<i64>, Vec<i64>)> {
    (2usize..=6).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec(-4i64..=4, n * n),
            prop::collection::vec(-4i64..=4, n * n),
        )
    })
}

/// Cases of the float comparison, and its decided / skipped sample counts.
const CASES: usize = 48;
static CASES_RUN: AtomicUsize = AtomicUsize::new(0);
static DECIDED: AtomicUsize = AtomicUsize::new(0);
static SKIPPED: AtomicUsize = AtomicUsize::new(0);

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES as u32, ..ProptestConfig::default() })]

    #[test]
    fn index_matches_floating_eigenvalues((n, b, a) in dims()) {
        let ks = spd(n, &b);
        let ka = matrix(n, &a);
        let names: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
        let dofs: Vec<&str> = names.iter().map(String::as_str).collect();
        let model = Model::from_parts("random", &dofs, &ks, &ka).unwrap();
        let analysis = analyze(&model, &AnalysisOptions::default());
        let roots = analysis.roots.expect("numeric model");
        let k = k_of(&ks, &ka);
        // K_S is positive definite: stable at q̄ = 0.
        prop_assert_eq!(negative_eigenvalues(&ks), 0);
        prop_assert_eq!(roots.index_method, IndexMethod::RootCount);
        let floats: Vec<Option<usize>> = roots.intervals.iter().map(|iv| float_index(&k, &iv.sample)).collect();
        for (iv, f) in roots.intervals.iter().zip(&floats) {
            match f {
                Some(f) => {
                    DECIDED.fetch_add(1, Ordering::Relaxed);
                    prop_assert_eq!(iv.index, *f, "sample {}", iv.sample);
                }
                None => {
                    SKIPPED.fetch_add(1, Ordering::Relaxed);
                }
            }
        }
        // Undecided float samples are counted: most samples must be decided,
        // or the comparison above proves little.
        if CASES_RUN.fetch_add(1, Ordering::Relaxed) + 1 == CASES {
            let (d, s) = (DECIDED.load(Ordering::Relaxed), SKIPPED.load(Ordering::Relaxed));
            prop_assert!(d >= 3 * s && d >= 40, "{d} samples decided by floats, {s} skipped");
        }
        // Next to each simple root exactly one real eigenvalue crosses zero.
        for r in roots.real.iter().filter(|r| r.root.multiplicity == 1) {
            prop_assert_eq!(r.index_below.abs_diff(r.index_above), 1);
        }
        // Each class agrees with the floating-point indices on either side
        // (computed independently of the exact classification), where the
        // index is constant between the root and its neighbouring samples
        // (a complex pair may form inside an interval without Δ vanishing).
        for (i, r) in roots.real.iter().enumerate() {
            let steady = roots.intervals[i].index == r.index_below && roots.intervals[i + 1].index == r.index_above;
            if let (true, Some(below), Some(above)) = (steady, floats[i], floats[i + 1]) {
                let expect = if below == above {
                    "touch"
                } else if below == 0 {
                    "entry"
                } else if above == 0 {
                    "exit"
                } else {
                    "transition"
                };
                prop_assert_eq!(r.class.name(), expect, "root {}", r.root.value);
            }
        }
    }

    #[test]
    fn root_count_agrees_with_the_energy_criterion((n, b, a) in dims()) {
        // K_S ≻ 0 and K_A symmetric: K(q̄) is an energy gradient, and the
        // reference pencil's root count must equal the inertia of K(s).
        let ks = spd(n, &b);
        let am = matrix(n, &a);
        let ka = am.add(&am.transpose());
        let k = k_of(&ks, &ka);
        let delta = aeropoly::matrix::determinant(&k);
        prop_assume!(delta.degree().is_some_and(|d| d > 0));
        let roots = aeropoly::algo::real_roots(&delta);
        let ix = stability_indices(&k, &delta, &roots, &[]);
        prop_assert_eq!(ix.method, IndexMethod::RootCount);
        for (s, &i) in ix.samples.iter().zip(&ix.intervals) {
            let ksample = k.map(|p| p.eval(s));
            prop_assert_eq!(negative_eigenvalues(&ksample), i, "sample {}", s);
        }
        prop_assert!(ix.undecidable.iter().all(|&u| !u));
    }
}
