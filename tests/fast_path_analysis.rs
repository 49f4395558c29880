//! Analysis-layer fast paths against plain exact paths kept here: the
//! linear-pencil root count and the one-equation sign rule (stability.rs),
//! the energy criterion, and the determinant dispatch (matrix/dispatch.rs).
//! The plain index at a point s is the number of negative real eigenvalues,
//! with multiplicity, of K(0)⁻¹K(s) (of K(s) for the energy criterion, where
//! K(0) ⪰ 0), from the exact characteristic polynomial by Sturm counts of
//! the iterated gcds p, gcd(p, p′), … (no square-free shortcut). Generators
//! reach singular K(0), singular K_A, K ≡ singular, non-symmetric and
//! indefinite matrices and repeated roots; any "internal check failed"
//! warning fails the test.

use aeropoly::algo::sturm_count;
use aeropoly::analysis::{Analysis, AnalysisOptions, IndexMethod, analyze};
use aeropoly::domain::{Q, int, rat};
use aeropoly::matrix::{Matrix, charpoly, determinant, determinant_auto};
use aeropoly::model::{LoadOptions, parse_model};
use aeropoly::poly::UPoly;
use num_traits::{Signed, Zero};
use proptest::prelude::*;

// ---- the plain path -------------------------------------------------------

fn gcd(a: &UPoly<Q>, b: &UPoly<Q>) -> UPoly<Q> {
    let (mut a, mut b) = (a.clone(), b.clone());
    while !b.is_zero() {
        let (_, r) = a.div_rem(&b).unwrap();
        a = b;
        b = r;
    }
    a
}

/// Negative real roots of p (p(0) ≠ 0), with multiplicity: Σₖ distinct
/// negative roots of gₖ, g₀ = p, gₖ₊₁ = gcd(gₖ, gₖ′).
fn negative_roots(p: &UPoly<Q>) -> usize {
    let mut g = p.clone();
    let mut total = 0;
    while g.degree().is_some_and(|d| d > 0) {
        let lead = g.coeffs().last().unwrap().abs();
        let bound = g.coeffs().iter().map(|c| c.abs() / &lead).sum::<Q>() + int(1);
        total += sturm_count(&g, &-bound, &rat(-1, 1 << 40).min(Q::zero()));
        // Roots in (−2⁻⁴⁰, 0]: none here, p(0) ≠ 0 and roots are not that small
        // for these generators; count them anyway by the full interval.
        total += sturm_count(&g, &rat(-1, 1 << 40), &Q::zero());
        g = gcd(&g, &g.derivative());
    }
    total
}

fn inverse(a: &Matrix<Q>) -> Option<Matrix<Q>> {
    let n = a.rows();
    let mut m: Vec<Vec<Q>> = (0..n)
        .map(|i| {
            let mut r: Vec<Q> = (0..n).map(|j| a.get(i, j).clone()).collect();
            r.extend((0..n).map(|j| if i == j { int(1) } else { int(0) }));
            r
        })
        .collect();
    for c in 0..n {
        let p = (c..n).find(|&r| !m[r][c].is_zero())?;
        m.swap(c, p);
        let piv = m[c][c].clone();
        for x in m[c].iter_mut() {
            *x = &*x / &piv;
        }
        for r in 0..n {
            if r != c && !m[r][c].is_zero() {
                let f = m[r][c].clone();
                let row = m[c].clone();
                for (x, y) in m[r].iter_mut().zip(&row) {
                    *x = &*x - &f * y;
                }
            }
        }
    }
    Matrix::from_rows(m.into_iter().map(|r| r[n..].to_vec()).collect())
}

fn mul(a: &Matrix<Q>, b: &Matrix<Q>) -> Matrix<Q> {
    let n = a.rows();
    let mut out = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            out.set(i, j, (0..n).map(|k| a.get(i, k) * b.get(k, j)).sum());
        }
    }
    out
}

fn at(k: &[Vec<Vec<i64>>], s: &Q) -> Matrix<Q> {
    Matrix::from_rows(
        k.iter()
            .map(|row| {
                row.iter()
                    .map(|c| c.iter().rev().fold(Q::zero(), |acc, x| acc * s + int(*x)))
                    .collect()
            })
            .collect(),
    )
    .unwrap()
}

/// The plain index at s: by the reference pencil, or the energy criterion.
fn plain_index(k: &[Vec<Vec<i64>>], s: &Q, energy: bool) -> usize {
    let ks = at(k, s);
    if energy {
        return negative_roots(&charpoly(&ks));
    }
    let k0inv = inverse(&at(k, &Q::zero())).expect("K(0) non-singular");
    negative_roots(&charpoly(&mul(&k0inv, &ks)))
}

// ---- models ---------------------------------------------------------------

fn entry(c: &[i64]) -> String {
    let terms: Vec<String> = c
        .iter()
        .enumerate()
        .filter(|(_, x)| **x != 0)
        .map(|(i, x)| match i {
            0 => format!("({x})"),
            1 => format!("({x})*qbar"),
            _ => format!("({x})*qbar^{i}"),
        })
        .collect();
    if terms.is_empty() {
        "0".into()
    } else {
        terms.join(" + ")
    }
}

fn model_text(k: &[Vec<Vec<i64>>]) -> String {
    let dofs: Vec<String> = (0..k.len()).map(|i| format!("\"x{i}\"")).collect();
    let rows: Vec<String> = k
        .iter()
        .map(|r| {
            format!(
                "[{}]",
                r.iter()
                    .map(|c| format!("\"{}\"", entry(c)))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect();
    format!("dofs = [{}]\nstiffness = [{}]\n", dofs.join(", "), rows.join(", "))
}

fn run(k: &[Vec<Vec<i64>>]) -> Analysis {
    let m = parse_model(&model_text(k), &LoadOptions::default()).unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    for w in &a.warnings {
        assert!(
            !w.to_string().contains("internal check failed"),
            "{w}\n{}",
            model_text(k)
        );
    }
    a
}

fn check_indices(k: &[Vec<Vec<i64>>], energy: bool) -> Option<IndexMethod> {
    let a = run(k);
    let r = a.roots.as_ref()?;
    for iv in &r.intervals {
        assert_eq!(
            iv.index,
            plain_index(k, &iv.sample, energy),
            "index at {} of\n{}",
            iv.sample,
            model_text(k)
        );
    }
    Some(r.index_method)
}

// ---- generators -----------------------------------------------------------

/// K = K0 + q̄K1: K0 non-singular (filtered), K1 anything (singular, zero,
/// diagonal with repeated values).
fn linear_pencil() -> impl Strategy<Value = Vec<Vec<Vec<i64>>>> {
    (1usize..=4).prop_flat_map(|n| {
        (
            proptest::collection::vec(-3i64..=3, n * n),
            proptest::collection::vec(-2i64..=2, n * n),
            any::<bool>(),
        )
            .prop_map(move |(a, b, diag)| {
                (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| {
                                let k1 = if diag {
                                    if i == j { b[i].clamp(-1, 1) } else { 0 }
                                } else {
                                    b[i * n + j]
                                };
                                let k0 = if diag {
                                    i64::from(i == j) + a[i * n + j] * i64::from(i < j)
                                } else {
                                    a[i * n + j]
                                };
                                vec![k0, k1]
                            })
                            .collect()
                    })
                    .collect()
            })
    })
}

/// One equation: ±Π (q̄ − rᵢ)^mᵢ with roots among ±1, ±2, 0, 1/2 (denominator
/// cleared), multiplicities 1–4, ± pairs of unequal multiplicity included.
fn one_equation() -> impl Strategy<Value = Vec<Vec<Vec<i64>>>> {
    (proptest::collection::vec((0usize..6, 1u32..=4), 1..=3), any::<bool>()).prop_map(|(fs, neg)| {
        // (a q̄ − b) factors: roots 1, −1, 2, −2, 0, 1/2.
        const F: [(i64, i64); 6] = [(1, 1), (1, -1), (1, 2), (1, -2), (1, 0), (2, 1)];
        let mut p = UPoly::constant(int(if neg { -1 } else { 1 }));
        for (i, m) in fs {
            let (a, b) = F[i];
            for _ in 0..m {
                p = p.mul(&UPoly::from_ints(&[-b, a]));
            }
        }
        let c: Vec<i64> = p.coeffs().iter().map(|x| x.to_integer().try_into().unwrap()).collect();
        vec![vec![c]]
    })
}

/// Symmetric K = BᵀB + q̄S₁ + q̄²S₂ with B of rank ≤ r < n sometimes, so
/// K(0) ⪰ 0 is singular; S₁, S₂ indefinite.
fn energy_model() -> impl Strategy<Value = Vec<Vec<Vec<i64>>>> {
    (1usize..=3, 0usize..=3).prop_flat_map(|(n, r)| {
        (
            proptest::collection::vec(-2i64..=2, r.min(n) * n),
            proptest::collection::vec(-2i64..=2, n * n),
            proptest::collection::vec(-1i64..=1, n * n),
        )
            .prop_map(move |(b, s1, s2)| {
                let r = r.min(n);
                let sym = |v: &[i64], i: usize, j: usize| v[i.min(j) * n + i.max(j)];
                (0..n)
                    .map(|i| {
                        (0..n)
                            .map(|j| {
                                let k0: i64 = (0..r).map(|l| b[l * n + i] * b[l * n + j]).sum();
                                vec![k0, sym(&s1, i, j), sym(&s2, i, j)]
                            })
                            .collect()
                    })
                    .collect()
            })
    })
}

fn nonsingular_at_zero(k: &[Vec<Vec<i64>>]) -> bool {
    inverse(&at(k, &Q::zero())).is_some()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    /// (a) The linear-pencil root count against the plain pencil count.
    #[test]
    fn linear_pencil_root_count_matches_the_plain_count(k in linear_pencil()) {
        prop_assume!(nonsingular_at_zero(&k));
        if let Some(method) = check_indices(&k, false) {
            prop_assert_eq!(method, IndexMethod::RootCount);
        }
    }

    /// (a) The one-equation sign rule against the plain count (K(0) ≠ 0: of
    /// K(0)⁻¹K(s); K(0) = 0: of K(s), the energy criterion as written).
    #[test]
    fn one_equation_sign_rule_matches_the_plain_count(k in one_equation()) {
        let regular = k[0][0][0] != 0;
        check_indices(&k, !regular);
    }

    /// (b) The energy criterion (K symmetric, K(0) ⪰ 0, singular or not)
    /// against the plain inertia count of K(s).
    #[test]
    fn energy_criterion_matches_the_plain_inertia(k in energy_model()) {
        let a = run(&k);
        if let Some(r) = a.roots.as_ref() {
            if matches!(r.index_method, IndexMethod::Energy) {
                for iv in &r.intervals {
                    prop_assert_eq!(iv.index, plain_index(&k, &iv.sample, true), "{}", model_text(&k));
                }
            } else if r.index_method == IndexMethod::RootCount {
                check_indices(&k, false);
            }
        }
    }

    /// (b′) Negating a decoupled block that K(0) does not orient changes the
    /// verdict only with the warning that says so (defect 4).
    #[test]
    fn an_unoriented_block_is_always_named(k in energy_model(), c in -2i64..=2) {
        prop_assume!(c != 0);
        let n = k.len();
        let mut k2: Vec<Vec<Vec<i64>>> = k.clone();
        for row in k2.iter_mut() {
            row.push(vec![0]);
        }
        let mut last = vec![vec![0]; n];
        last.push(vec![0, c]);
        k2.push(last);
        let a = run(&k2);
        if a.roots.is_some() && a.roots.as_ref().unwrap().index_method == IndexMethod::Energy {
            prop_assert!(
                a.warnings.iter().any(|w| match w {
                    // The block may hold other unoriented dofs of `k` too.
                    aeropoly::analysis::Warning::IndexUnorientedBlock { dofs, .. } => dofs.contains(&format!("x{n}")),
                    w => w.to_string().starts_with("K(0) = 0: there is no structural stiffness"),
                }),
                "{:?}", a.warnings
            );
        }
    }
}

/// K(q̄) = K_S − q̄K_A with edges: tridiagonal (banded), K_A of rank ≤ 1,
/// K ≡ singular (a repeated row), n from 1 to 9 across the dispatch thresholds.
fn det_case() -> impl Strategy<Value = (usize, u8, Vec<i64>, Vec<i64>)> {
    (1usize..=9, 0u8..4).prop_flat_map(|(n, kind)| {
        (
            Just(n),
            Just(kind),
            proptest::collection::vec(-4i64..=4, n * n),
            proptest::collection::vec(-3i64..=3, n * n),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// (d) The determinant dispatch against plain Bareiss over ℚ[q̄].
    #[test]
    fn determinant_dispatch_matches_bareiss((n, kind, s, a) in det_case()) {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                let (mut ks, mut ka) = (s[i * n + j], a[i * n + j]);
                match kind {
                    0 if i.abs_diff(j) > 1 => (ks, ka) = (0, 0),
                    1 => ka = a[i] * a[j].signum(),
                    _ => {}
                }
                if kind == 2 && i == n - 1 && n > 1 {
                    (ks, ka) = (s[j], a[j]);
                }
                m.set(i, j, UPoly::from_ints(&[ks, -ka]));
            }
        }
        let plain = determinant(&m);
        prop_assert_eq!(determinant_auto(&m), plain.clone());
        if kind == 2 && n > 1 {
            prop_assert!(plain.is_zero());
        }
    }
}
