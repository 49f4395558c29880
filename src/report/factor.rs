//! Factoring a rational polynomial over ℚ as far as the report needs:
//! `p = c · ∏ (bᵢ x − aᵢ)^mᵢ · ∏ Rⱼ^kⱼ`.
//!
//! The method: the rational roots `aᵢ/bᵢ` are exactly the roots that
//! [`real_roots()`](crate::algo::real_roots()) returns exact (it applies the rational-root test to every
//! bracket); by Gauss's lemma the primitive linear factors `bᵢ x − aᵢ` divide
//! the primitive part over ℤ. What is left is split by Yun's square-free
//! decomposition. A leftover factor has no rational root, so it is irreducible
//! over ℚ when its degree is 2 or 3; of degree ≥ 4 it may still split into
//! factors without roots (finding those needs Zassenhaus' algorithm, which
//! the report does not attempt and does not claim).

use crate::algo::{real_roots, square_free_decomposition};
use crate::domain::Q;
use crate::poly::UPoly;

/// A factorisation `content · ∏ factor^multiplicity`.
#[derive(Clone, Debug, PartialEq)]
pub struct Factored {
    /// The rational content (sign included).
    pub content: Q,
    /// Primitive integer factors with positive leading coefficients, linear
    /// ones first (by root), then the rest by degree.
    pub factors: Vec<(UPoly<Q>, usize)>,
}

impl Factored {
    /// Whether the factorisation says more than the primitive form does.
    pub fn is_nontrivial(&self) -> bool {
        self.factors.len() > 1 || self.factors.iter().any(|(_, m)| *m > 1)
    }
}

/// Factors `p` (non-constant) over ℚ into rational linear factors and
/// square-free factors without rational roots; `None` for constants.
///
/// ```
/// use aeropoly::poly::UPoly;
/// use aeropoly::report::factor::factor_over_q;
/// // 2q̄² − 14q̄ + 12 = 2 (q̄ − 1)(q̄ − 6)
/// let f = factor_over_q(&UPoly::from_ints(&[12, -14, 2])).unwrap();
/// assert_eq!(f.content, aeropoly::domain::int(2));
/// assert_eq!(f.factors, vec![(UPoly::from_ints(&[-1, 1]), 1), (UPoly::from_ints(&[-6, 1]), 1)]);
/// ```
pub fn factor_over_q(p: &UPoly<Q>) -> Option<Factored> {
    if p.is_constant() {
        return None;
    }
    let content = p.content();
    let mut rest = p.primitive();
    let mut factors = Vec::new();
    for r in real_roots(p) {
        let Some(x) = r.exact else { continue };
        // b·x − a for x = a/b, primitive with b > 0.
        let linear = UPoly::new(vec![
            Q::from_integer(-x.numer().clone()),
            Q::from_integer(x.denom().clone()),
        ]);
        for _ in 0..r.multiplicity {
            rest = rest
                .exact_div(&linear)
                .expect("a rational root's primitive factor divides over ℤ");
        }
        factors.push((linear, r.multiplicity));
    }
    let mut others: Vec<(UPoly<Q>, usize)> = square_free_decomposition(&rest)
        .into_iter()
        .map(|f| (f.factor, f.multiplicity))
        .collect();
    others.sort_by_key(|(f, m)| (f.degree(), *m));
    factors.extend(others);
    // Every factor is primitive with a positive lead, like `p.primitive()`, so the content is unchanged.
    let product = factors
        .iter()
        .fold(UPoly::constant(Q::from_integer(1.into())), |acc, (f, m)| {
            acc.mul(&f.pow(*m as u32))
        });
    debug_assert!(product.scale(&content).sub(p).is_zero());
    Some(Factored { content, factors })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    fn product(f: &Factored) -> UPoly<Q> {
        f.factors
            .iter()
            .fold(UPoly::constant(f.content.clone()), |acc, (g, m)| {
                acc.mul(&g.pow(*m as u32))
            })
    }

    #[test]
    fn rational_and_irrational_parts() {
        // (2x − 1)² (x² − 2) · (−3/5)
        let p = UPoly::new(vec![rat(-1, 2), int(1)])
            .pow(2)
            .mul(&UPoly::from_ints(&[-2, 0, 1]))
            .scale(&rat(-12, 5));
        let f = factor_over_q(&p).unwrap();
        assert_eq!(product(&f), p);
        assert_eq!(f.factors[0], (UPoly::from_ints(&[-1, 2]), 2));
        assert_eq!(f.factors[1], (UPoly::from_ints(&[-2, 0, 1]), 1));
        assert!(f.is_nontrivial());
    }

    #[test]
    fn irreducible_quadratic_is_left_alone() {
        let p = UPoly::from_ints(&[1, -3, 1]);
        let f = factor_over_q(&p).unwrap();
        assert_eq!(f.factors, vec![(p.clone(), 1)]);
        assert!(!f.is_nontrivial());
        assert!(factor_over_q(&UPoly::from_ints(&[5])).is_none());
    }
}
