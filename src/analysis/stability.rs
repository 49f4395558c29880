//! The stability index: the number of negative real eigenvalues of K(q̄) on
//! each interval between consecutive real roots of Δ(q̄) = det K(q̄).
//!
//! The sign of Δ alone cannot give it (two negative eigenvalues also make
//! Δ > 0), so it is counted exactly at one rational sample point per
//! interval, by the cheapest certified method that applies:
//!
//! 1. **Definite pencil**: K = K_S − q̄ K_A with K_S, K_A symmetric and K_A
//!    definite. Then K(s) is congruent to C − sI (C = L⁻¹K_S L⁻ᵀ, K_A = LLᵀ),
//!    so by Sylvester's law of inertia the index at s is the number of roots
//!    of Δ below s (K_A ≻ 0) or above s (K_A ≺ 0), with multiplicity: no
//!    matrix work per interval at all.
//! 2. **Symmetric K(s)**: exact LDLᵀ inertia of the rational matrix K(s).
//! 3. **General**: the negative real roots, with multiplicity, of the
//!    characteristic polynomial det(λI − K(s)), isolated exactly.
//!
//! Each result is checked against sign Δ(s) = (−1)^index.

use std::cmp::Ordering;

use num_traits::{Signed, Zero};

use crate::algo::{RealRoot, real_roots, sign_at, simplest_rational_between};
use crate::domain::Q;
use crate::matrix::{Matrix, charpoly, symmetric_inertia};
use crate::poly::UPoly;

/// How the indices were obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexMethod {
    /// Counting roots of a symmetric pencil with definite K_A.
    DefinitePencil,
    /// Exact inertia / characteristic polynomial at each sample point.
    SamplePoints,
}

impl IndexMethod {
    /// A short description for reports.
    pub fn describe(self) -> &'static str {
        match self {
            IndexMethod::DefinitePencil => {
                "symmetric pencil with definite K_A: Sylvester inertia, no per-interval work"
            }
            IndexMethod::SamplePoints => {
                "exact inertia of K(s) at a rational point s of each interval"
            }
        }
    }
}

/// The simplest rational strictly between `a < b` (from the middle half, so
/// it is never an end).
fn simple_point_between(a: &Q, b: &Q) -> Q {
    let quarter = (b - a) / Q::from_integer(4.into());
    simplest_rational_between(&(a + &quarter), &(b - &quarter))
}

/// The rational sample points: one below the first root, one between each
/// consecutive pair, one above the last (just `0` when there is no root).
/// Each is the simplest rational of its gap, so reports show `2`, not `2.35…`.
pub fn sample_points(roots: &[RealRoot]) -> Vec<Q> {
    if roots.is_empty() {
        return vec![Q::zero()];
    }
    let two = Q::from_integer(2.into());
    let mut out = Vec::with_capacity(roots.len() + 1);
    let first = &roots[0].lo;
    out.push(simple_point_between(&(first - &two - &two), first));
    for w in roots.windows(2) {
        out.push(simple_point_between(&w[0].hi, &w[1].lo));
    }
    let last = &roots[roots.len() - 1].hi;
    out.push(simple_point_between(last, &(last + &two + &two)));
    out
}

/// Evaluates a polynomial matrix at a rational point.
pub fn eval_matrix(k: &Matrix<UPoly<Q>>, s: &Q) -> Matrix<Q> {
    k.map(|p| p.eval(s))
}

/// The number of negative real eigenvalues (with algebraic multiplicity) of
/// a rational matrix, exactly.
///
/// ```
/// use aeropoly::{domain::int, matrix::Matrix, analysis::negative_eigenvalues};
/// let a = Matrix::from_rows(vec![vec![int(-1), int(-2)], vec![int(-2), int(-4)]]).unwrap();
/// assert_eq!(negative_eigenvalues(&a), 1); // eigenvalues 0 and −5
/// ```
pub fn negative_eigenvalues(a: &Matrix<Q>) -> usize {
    if a.first_asymmetry().is_none()
        && let Some(inertia) = symmetric_inertia(a)
    {
        return inertia.negative;
    }
    let chi = charpoly(a);
    real_roots(&chi)
        .iter()
        .filter(|r| is_negative_root(&chi, r))
        .map(|r| r.multiplicity)
        .sum()
}

fn is_negative_root(p: &UPoly<Q>, r: &RealRoot) -> bool {
    if let Some(x) = &r.exact {
        return x.is_negative();
    }
    if !r.hi.is_positive() {
        return true;
    }
    if !r.lo.is_negative() {
        return false;
    }
    // The bracket straddles 0, which is not a root: the root is left of 0 iff
    // the sign changes between lo and 0.
    let s0 = sign_at(p, &Q::zero());
    s0 != Ordering::Equal && sign_at(p, &r.lo) != s0
}

/// Whether `m` is a definite constant matrix: `Some(true)` for positive,
/// `Some(false)` for negative definite.
fn definiteness(m: &Matrix<Q>) -> Option<bool> {
    if m.first_asymmetry().is_some() {
        return None;
    }
    let inertia = symmetric_inertia(m)?;
    let n = m.rows();
    if inertia.positive == n {
        Some(true)
    } else if inertia.negative == n {
        Some(false)
    } else {
        None
    }
}

/// The stability index on each interval (`roots.len() + 1` of them, from
/// below the first root up), and the method used.
///
/// `k` is K(q̄); `parts` is (K_S, K_A) when K = K_S − q̄ K_A with constant
/// matrices. Also returns the sample points.
pub fn stability_indices(
    k: &Matrix<UPoly<Q>>,
    parts: Option<(&Matrix<Q>, &Matrix<Q>)>,
    delta: &UPoly<Q>,
    roots: &[RealRoot],
) -> (Vec<usize>, Vec<Q>, IndexMethod) {
    let samples = sample_points(roots);
    if let Some((ks, ka)) = parts
        && ks.first_asymmetry().is_none()
        && let Some(positive) = definiteness(ka)
    {
        let mut idx = Vec::with_capacity(samples.len());
        let total: usize = roots.iter().map(|r| r.multiplicity).sum();
        let mut below = 0;
        idx.push(if positive { 0 } else { total });
        for r in roots {
            below += r.multiplicity;
            idx.push(if positive { below } else { total - below });
        }
        debug_assert!(check_signs(delta, &samples, &idx));
        return (idx, samples, IndexMethod::DefinitePencil);
    }
    let idx: Vec<usize> = samples
        .iter()
        .map(|s| negative_eigenvalues(&eval_matrix(k, s)))
        .collect();
    debug_assert!(check_signs(delta, &samples, &idx));
    (idx, samples, IndexMethod::SamplePoints)
}

/// sign Δ(s) = (−1)^index at every sample point.
pub fn check_signs(delta: &UPoly<Q>, samples: &[Q], idx: &[usize]) -> bool {
    samples.iter().zip(idx).all(|(s, &i)| {
        let expect = if i % 2 == 0 {
            Ordering::Greater
        } else {
            Ordering::Less
        };
        sign_at(delta, s) == expect
    })
}
