//! Exact square roots of multivariate polynomials over ℚ.
//!
//! If p = s², the lex-leading term of s is the square root of p's leading
//! term, and each further term of s is LT(p − s_partial²) / (2·LT(s)) —
//! the polynomial analogue of the schoolbook digit-by-digit square root.
//! Each new term is lex-smaller than the last and of total degree at most
//! deg(p)/2, so the loop ends; the answer is checked by squaring.

use num_bigint::BigInt;
use num_traits::Signed;

use super::{MPoly, Monomial};
use crate::domain::Q;

/// The exact square root of a non-negative rational, if it is a square.
pub fn rational_sqrt(q: &Q) -> Option<Q> {
    if q.is_negative() {
        return None;
    }
    let root = |n: &BigInt| {
        let r = n.sqrt();
        (&r * &r == *n).then_some(r)
    };
    Some(Q::new(root(q.numer())?, root(q.denom())?))
}

/// The square root `s` with positive leading term and `s² = p`, if `p` is
/// a perfect square in ℚ[x₀, x₁, …].
///
/// ```
/// use aeropoly::{domain::int, poly::{MPoly, sqrt}};
/// let k = MPoly::var(1);
/// let s = k.scale(&int(2)).add(&MPoly::constant(int(5))); // 2k + 5
/// assert_eq!(sqrt(&s.mul(&s)), Some(s));
/// assert_eq!(sqrt(&k), None);
/// ```
pub fn sqrt(p: &MPoly) -> Option<MPoly> {
    if p.is_zero() {
        return Some(MPoly::zero());
    }
    let (lm, lc) = p.terms().next_back()?;
    let half: Vec<u32> = lm.exps().iter().map(|e| e / 2).collect();
    if lm.exps().iter().any(|e| e % 2 == 1) {
        return None;
    }
    let lead = MPoly::term(rational_sqrt(lc)?, Monomial::new(half));
    let two_lead = lead.scale(&Q::from_integer(2.into()));
    let max_degree = p.total_degree() / 2;
    let mut s = lead.clone();
    let mut last = lead.terms().next_back()?.0.clone();
    for _ in 0..=p.len() * p.len() + 1 {
        let r = p.sub(&s.mul(&s));
        if r.is_zero() {
            return Some(s);
        }
        let (rm, rc) = r.terms().next_back()?;
        let t = MPoly::term(rc.clone(), rm.clone()).exact_div(&two_lead)?;
        let (tm, _) = t.terms().next_back()?;
        if t.len() != 1 || *tm >= last || tm.total_degree() > max_degree {
            return None;
        }
        last = tm.clone();
        s = s.add(&t);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    #[test]
    fn squares_and_non_squares() {
        let (a, b) = (MPoly::var(1), MPoly::var(2));
        let s = a.sub(&b.scale(&rat(3, 2))).add(&MPoly::constant(int(-1)));
        assert_eq!(sqrt(&s.mul(&s)), Some(s.clone()));
        assert_eq!(sqrt(&s.mul(&s).add(&MPoly::constant(int(1)))), None);
        assert_eq!(sqrt(&MPoly::constant(rat(9, 4))), Some(MPoly::constant(rat(3, 2))));
        assert_eq!(sqrt(&MPoly::constant(int(-4))), None);
        assert_eq!(sqrt(&MPoly::constant(int(2))), None);
        assert!(rational_sqrt(&int(0)).is_some());
    }
}
