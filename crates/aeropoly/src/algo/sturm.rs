//! Sturm sequences: exact counting of distinct real roots.
//!
//! For square-free `f`, the sequence `f₀ = f`, `f₁ = f′`,
//! `fᵢ₊₁ = −rem(fᵢ₋₁, fᵢ)` has the property (Sturm 1829; Basu, Pollack & Roy,
//! *Algorithms in Real Algebraic Geometry*, Thm. 2.50) that the number of
//! roots of `f` in `(a, b]` is `V(a) − V(b)`, where `V(x)` counts the sign
//! changes of `f₀(x), f₁(x), …` with zeros dropped. The remainders are taken
//! as pseudo-remainders with *positive* multipliers and divided by positive
//! contents, which keeps coefficients integral without changing any sign.
//!
//! This is a **cross-check** used by the tests: the main engine is
//! Descartes' rule ([`isolate_real_roots`](super::isolate_real_roots)), whose
//! coefficients stay far smaller than those of a Sturm sequence.

use std::cmp::Ordering;

use num_bigint::{BigInt, Sign};
use num_traits::{One, Zero};

use super::refine::sign_at_ints;
use super::squarefree::{content_ints, pseudo_remainder, square_free_part};
use crate::domain::Q;
use crate::poly::UPoly;

/// The number of distinct real roots of `p` in the half-open interval
/// `(lo, hi]` (0 if `lo ≥ hi`, for constants and for the zero polynomial).
///
/// ```
/// use aeropoly::algo::sturm_count;
/// use aeropoly::domain::int;
/// use aeropoly::poly::UPoly;
/// let p = UPoly::from_ints(&[6, -7, 1]); // roots 1, 6
/// assert_eq!(sturm_count(&p, &int(1), &int(6)), 1);
/// assert_eq!(sturm_count(&p, &int(0), &int(6)), 2);
/// ```
pub fn sturm_count(p: &UPoly<Q>, lo: &Q, hi: &Q) -> usize {
    if lo >= hi {
        return 0;
    }
    let seq = sturm_sequence(p);
    if seq.is_empty() {
        return 0;
    }
    let v = |x: &Q| variations(seq.iter().map(|f| sign_at_ints(f, x)));
    v(lo).saturating_sub(v(hi))
}

/// The number of distinct real roots of `p`.
///
/// ```
/// use aeropoly::algo::sturm_count_all;
/// use aeropoly::poly::UPoly;
/// assert_eq!(sturm_count_all(&UPoly::from_ints(&[1, 0, 1])), 0);
/// assert_eq!(sturm_count_all(&UPoly::from_ints(&[1, -2, 1])), 1);
/// ```
pub fn sturm_count_all(p: &UPoly<Q>) -> usize {
    let seq = sturm_sequence(p);
    let at = |neg: bool| {
        variations(seq.iter().map(|f| {
            let lead = f.last().map_or(Sign::NoSign, BigInt::sign);
            let flip = neg && f.len() % 2 == 0; // odd degree
            sign_ord(if flip { -lead } else { lead })
        }))
    };
    at(true).saturating_sub(at(false))
}

/// The Sturm sequence of the square-free part of `p`, as integer polynomials
/// (each a positive multiple of the classical one). Empty for constants.
fn sturm_sequence(p: &UPoly<Q>) -> Vec<Vec<BigInt>> {
    let f = square_free_part(p);
    if f.is_constant() {
        return Vec::new();
    }
    let f0 = f.primitive_ints();
    let f1 = positive_primitive(f.derivative().primitive_ints());
    let mut seq = vec![f0, f1];
    loop {
        let n = seq.len();
        let r = pseudo_remainder(seq[n - 2].clone(), &seq[n - 1]);
        if r.is_empty() {
            break;
        }
        seq.push(positive_primitive(r.into_iter().map(|c| -c).collect()));
    }
    seq
}

/// Divides by the (positive) content, keeping every sign.
fn positive_primitive(mut a: Vec<BigInt>) -> Vec<BigInt> {
    let g = content_ints(&a);
    if !g.is_zero() && !g.is_one() {
        for c in a.iter_mut() {
            *c = &*c / &g;
        }
    }
    a
}

fn sign_ord(s: Sign) -> Ordering {
    s.cmp(&Sign::NoSign)
}

/// Sign changes in a sequence of signs, zeros dropped.
fn variations(signs: impl Iterator<Item = Ordering>) -> usize {
    let mut last = Ordering::Equal;
    let mut count = 0;
    for s in signs.filter(|s| s.is_ne()) {
        if last.is_ne() && s != last {
            count += 1;
        }
        last = s;
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    #[test]
    fn counts_distinct_roots() {
        // (x − 1)²(x + 2)(x² + 1)(3x − 1)
        let p = UPoly::from_ints(&[1, -2, 1])
            .mul(&UPoly::from_ints(&[2, 1]))
            .mul(&UPoly::from_ints(&[1, 0, 1]))
            .mul(&UPoly::from_ints(&[-1, 3]));
        assert_eq!(sturm_count_all(&p), 3);
        assert_eq!(sturm_count(&p, &int(-2), &int(1)), 2); // 1/3 and 1
        assert_eq!(sturm_count(&p, &rat(-5, 2), &int(0)), 1);
        assert_eq!(sturm_count(&p, &int(1), &int(-2)), 0);
        assert_eq!(sturm_count_all(&UPoly::zero()), 0);
        assert_eq!(sturm_count_all(&UPoly::from_ints(&[4])), 0);
    }

    #[test]
    fn x4_7x3_7x_1_has_four_real_roots() {
        assert_eq!(sturm_count_all(&UPoly::from_ints(&[-1, 7, 0, -7, 1])), 4);
    }
}
