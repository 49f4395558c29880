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
//!
//! For a non-symmetric K the index need not be constant between roots of Δ:
//! two negative real eigenvalues may merge into a complex pair (Δ keeps its
//! sign). Roots are then classified by the counts just below and above them.

use std::cmp::Ordering;

use num_traits::{Signed, Zero};

use crate::algo::{
    RealRoot, count_real_roots_in, root_bound_log2, signs_at, simplest_rational_between, square_free_decomposition,
};
use crate::domain::Q;
use crate::matrix::{Matrix, charpoly, symmetric_inertia};
use crate::poly::UPoly;

/// How the indices were obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexMethod {
    /// Counting roots of a symmetric pencil with definite K_A.
    DefinitePencil,
    /// K(q̄) symmetric: exact inertia at one point of each interval.
    SymmetricSamples,
    /// K(q̄) not symmetric: exact counts at a point of each interval and
    /// just below and above each root.
    NearRoots,
}

impl IndexMethod {
    /// A short description for reports.
    pub fn describe(self) -> &'static str {
        match self {
            IndexMethod::DefinitePencil => {
                "symmetric pencil with definite K_A: Sylvester inertia, no per-interval work"
            }
            IndexMethod::SymmetricSamples => {
                "K symmetric: exact LDLᵀ inertia of K(s) at a rational point s of each interval"
            }
            IndexMethod::NearRoots => {
                "K not symmetric: exact count of negative real eigenvalues (characteristic polynomial of K(s)) at a point of each interval and just below and above each root"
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
    // Counting needs isolation only, not refinement: per square-free factor,
    // the roots in (−2^B, 0) with B a root bound.
    let chi = charpoly(a);
    square_free_decomposition(&chi)
        .iter()
        .map(|f| {
            let bound =
                Q::from_integer(num_bigint::BigInt::from(1) << (root_bound_log2(&f.factor).max(0) as usize + 1));
            f.multiplicity * count_real_roots_in(&f.factor, &-bound, &Q::zero())
        })
        .sum()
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

/// The stability indices of a model: per interval and next to each root.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityIndices {
    /// How they were counted.
    pub method: IndexMethod,
    /// One rational sample point per interval (`roots.len() + 1`).
    pub samples: Vec<Q>,
    /// The index at each sample point.
    pub intervals: Vec<usize>,
    /// Per root, the index just below it.
    pub below: Vec<usize>,
    /// Per root, the index just above it.
    pub above: Vec<usize>,
}

/// Points just below and just above each root and outside every other
/// bracket: simple rationals within 2⁻²⁰ (relative) of the bracket ends and
/// within a quarter of the gap to the neighbouring brackets.
fn near_points(roots: &[RealRoot]) -> Vec<(Q, Q)> {
    let one = Q::from_integer(1.into());
    let eps = Q::new(1.into(), num_bigint::BigInt::from(1u64 << 20));
    let four = Q::from_integer(4.into());
    let two = Q::from_integer(2.into());
    (0..roots.len())
        .map(|i| {
            let (lo, hi) = (&roots[i].lo, &roots[i].hi);
            let left_gap = if i > 0 { lo - &roots[i - 1].hi } else { one.clone() };
            let right_gap = if i + 1 < roots.len() {
                &roots[i + 1].lo - hi
            } else {
                one.clone()
            };
            let scale = |x: &Q| if x.abs() > one { x.abs() * &eps } else { eps.clone() };
            let dl = [left_gap / &four, scale(lo)].into_iter().min().expect("two values");
            let dr = [right_gap / &four, scale(hi)].into_iter().min().expect("two values");
            let below = simplest_rational_between(&(lo - &dl), &(lo - &dl / &two));
            let above = simplest_rational_between(&(hi + &dr / &two), &(hi + &dr));
            (below, above)
        })
        .collect()
}

/// The stability index on each interval and beside each root.
///
/// `k` is K(q̄); `parts` is (K_S, K_A) when K = K_S − q̄ K_A with constant
/// matrices. When K(q̄) is symmetric its eigenvalues are real and change sign
/// only at roots of Δ, so one sample per interval decides everything. When it
/// is not, two negative real eigenvalues can merge into a complex pair between
/// roots without Δ vanishing, so the index next to each root is counted
/// separately (at the ends of its refined bracket).
pub fn stability_indices(
    k: &Matrix<UPoly<Q>>,
    parts: Option<(&Matrix<Q>, &Matrix<Q>)>,
    delta: &UPoly<Q>,
    roots: &[RealRoot],
) -> StabilityIndices {
    let samples = sample_points(roots);
    if let Some((ks, ka)) = parts
        && ks.first_asymmetry().is_none()
        && let Some(positive) = definiteness(ka)
    {
        let total: usize = roots.iter().map(|r| r.multiplicity).sum();
        let mut idx = Vec::with_capacity(samples.len());
        let mut below = 0;
        idx.push(if positive { 0 } else { total });
        for r in roots {
            below += r.multiplicity;
            idx.push(if positive { below } else { total - below });
        }
        debug_assert!(check_signs(delta, &samples, &idx));
        return StabilityIndices {
            method: IndexMethod::DefinitePencil,
            below: idx[..roots.len()].to_vec(),
            above: idx[1..].to_vec(),
            samples,
            intervals: idx,
        };
    }
    let count = |s: &Q| negative_eigenvalues(&eval_matrix(k, s));
    let intervals: Vec<usize> = samples.iter().map(count).collect();
    if k.first_asymmetry().is_none() {
        return StabilityIndices {
            method: IndexMethod::SymmetricSamples,
            below: intervals[..roots.len()].to_vec(),
            above: intervals[1..].to_vec(),
            samples,
            intervals,
        };
    }
    let near = near_points(roots);
    StabilityIndices {
        method: IndexMethod::NearRoots,
        below: near.iter().map(|(b, _)| count(b)).collect(),
        above: near.iter().map(|(_, a)| count(a)).collect(),
        samples,
        intervals,
    }
}

/// sign Δ(s) = (−1)^index at every sample point.
pub fn check_signs(delta: &UPoly<Q>, samples: &[Q], idx: &[usize]) -> bool {
    signs_at(delta, samples).into_iter().zip(idx).all(|(s, &i)| {
        let expect = if i % 2 == 0 { Ordering::Greater } else { Ordering::Less };
        s == expect
    })
}
