//! The fast determinant and root paths cross-checked against the simple exact
//! ones on random matrices, and against the chain's closed form.

use aeropoly::algo::{real_roots, real_roots_from_approximations};
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, int, rat};
use aeropoly::matrix::{DetMethod, Matrix, PerPrime, determinant, determinant_modular, determinant_with};
use aeropoly::poly::UPoly;
use aeropoly::workloads::{self, SplitMix64};

fn random_poly_matrix(n: usize, deg: usize, rng: &mut SplitMix64, den: i64) -> Matrix<UPoly<Q>> {
    let mut m = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let c: Vec<Q> = (0..=deg).map(|_| rat(rng.small(9), 1 + rng.small(den).abs())).collect();
            m.set(i, j, UPoly::new(c));
        }
    }
    m
}

/// det K(t) over ℚ at d + 1 points determines Δ: the simple exact path for large n.
fn check_by_evaluation(k: &Matrix<UPoly<Q>>, delta: &UPoly<Q>) {
    let d = k.rows()
        * (0..k.rows())
            .flat_map(|i| (0..k.rows()).map(move |j| (i, j)))
            .map(|(i, j)| k.get(i, j).degree().unwrap_or(0))
            .max()
            .unwrap_or(0);
    for t in 0..=d as i64 {
        let x = rat(2 * t - d as i64, 3);
        let kt = k.map(|p| p.eval(&x));
        assert_eq!(determinant(&kt), delta.eval(&x), "at t = {x}");
    }
}

#[test]
fn all_methods_agree_on_small_random_matrices() {
    let mut rng = SplitMix64(7);
    for n in 1..=7 {
        for deg in 0..=2 {
            let k = random_poly_matrix(n, deg, &mut rng, 3);
            let b = determinant(&k);
            for m in DetMethod::ALL {
                assert_eq!(determinant_with(&k, m), b, "n = {n}, deg = {deg}, {m:?}");
            }
        }
    }
}

#[test]
fn modular_pencils_up_to_30_match_exact_evaluation() {
    let mut rng = SplitMix64(11);
    for (n, den) in [(9, 5), (16, 3), (30, 0)] {
        let k = random_poly_matrix(n, 1, &mut rng, den);
        let d = determinant_with(&k, DetMethod::Modular);
        check_by_evaluation(&k, &d);
        assert_eq!(determinant_modular(&k, PerPrime::Evaluation), d);
    }
    // Quadratic entries: the evaluation path per prime.
    let k = random_poly_matrix(10, 2, &mut rng, 2);
    check_by_evaluation(&k, &determinant_with(&k, DetMethod::Auto));
}

#[test]
fn singular_aerodynamic_and_structural_matrices() {
    let (ks, mut ka) = workloads::dense(20, 99);
    for i in 0..20 {
        ka.set(i, 0, int(0));
        ka.set(i, 3, int(0));
    }
    let k = workloads::pencil(&(ks.clone(), ka.clone()));
    let d = determinant_with(&k, DetMethod::Modular);
    assert_eq!(d.degree(), Some(18));
    check_by_evaluation(&k, &d);
    // K_S singular too (a zero row at q̄ = 0): the per-prime shift is needed.
    let mut ks0 = ks;
    for j in 0..20 {
        ks0.set(5, j, int(0));
    }
    let k0 = workloads::pencil(&(ks0, ka));
    let d0 = determinant_with(&k0, DetMethod::Modular);
    assert!(d0.coeff(0) == int(0));
    check_by_evaluation(&k0, &d0);
    // Identically singular.
    let mut z = k0.clone();
    for j in 0..20 {
        z.set(7, j, z.get(6, j).clone());
    }
    assert!(determinant_with(&z, DetMethod::Modular).is_zero());
}

#[test]
fn tridiagonal_random_matrices() {
    let mut rng = SplitMix64(5);
    for n in [3, 8, 25] {
        let mut k = random_poly_matrix(n, 1, &mut rng, 4);
        for i in 0..n {
            for j in 0..n {
                if i.abs_diff(j) > 1 {
                    k.set(i, j, UPoly::zero());
                }
            }
        }
        let t = determinant_with(&k, DetMethod::Tridiagonal);
        assert_eq!(t, determinant_with(&k, DetMethod::Modular));
        if n <= 8 {
            assert_eq!(t, determinant(&k));
        }
    }
}

#[test]
fn chain_roots_match_the_closed_form() {
    let n = 30;
    let parts = workloads::chain(n);
    let a = analyze(&workloads::model("chain", &parts), &AnalysisOptions::default());
    let roots = a.roots.expect("numeric model");
    assert_eq!(roots.real.len(), n);
    assert!(roots.complex.is_empty());
    for (k, r) in roots.real.iter().enumerate() {
        let s = ((2 * k + 1) as f64 * std::f64::consts::PI / (4 * n + 2) as f64).sin();
        let exact = 4.0 * s * s;
        assert!(
            ((r.root.value - exact) / exact).abs() < 1e-14,
            "root {k}: {} vs {exact}",
            r.root.value
        );
    }
    let low = roots.real[0].root.value;
    assert!(((low - workloads::chain_lowest_root(n)) / low).abs() < 1e-14);
    assert!(std::ptr::eq(roots.divergence().unwrap(), &roots.real[0]));
    // The certified fast path and Descartes give overlapping brackets.
    let delta = a.numeric.expect("numeric Δ");
    let slow = real_roots(&delta);
    for (f, s) in roots.real.iter().zip(&slow) {
        assert!(f.root.lo <= s.hi && s.lo <= f.root.hi);
    }
}

#[test]
fn approximations_are_certified_or_refused() {
    // (x − 1)(x − 1/3)(x + 5/2)(x² − 2): all real, two rational roots.
    let p = UPoly::from_ints(&[-1, 1])
        .mul(&UPoly::from_ints(&[-1, 3]))
        .mul(&UPoly::from_ints(&[5, 2]))
        .mul(&UPoly::from_ints(&[-2, 0, 1]));
    let approx = [
        rat(-5, 2),
        rat(-1414, 1000),
        rat(333, 1000),
        rat(1001, 1000),
        rat(1414, 1000),
    ];
    let r = real_roots_from_approximations(&p, &approx, 60).expect("certified");
    let slow = real_roots(&p);
    assert_eq!(r.len(), 5);
    for (f, s) in r.iter().zip(&slow) {
        assert_eq!(f.exact, s.exact);
        assert!(f.lo <= s.hi && s.lo <= f.hi);
    }
    assert_eq!(r[2].exact, Some(rat(1, 3)));
    // Wrong count, a merged pair, and a polynomial with complex roots.
    assert!(real_roots_from_approximations(&p, &approx[..4], 60).is_none());
    let merged = [rat(-5, 2), rat(-1414, 1000), rat(5, 10), rat(6, 10), rat(1414, 1000)];
    assert!(real_roots_from_approximations(&p, &merged, 60).is_none());
    let c = UPoly::from_ints(&[1, 0, 1]);
    assert!(real_roots_from_approximations(&c, &[int(-1), int(1)], 60).is_none());
}
