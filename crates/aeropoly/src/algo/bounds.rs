//! Exact root bounds as powers of two.
//!
//! Fujiwara's bound (M. Fujiwara, *Über die obere Schranke des absoluten
//! Betrages der Wurzeln einer algebraischen Gleichung*, Tôhoku Math. J. 10,
//! 1916): every complex root of `a_n xⁿ + … + a₀` satisfies
//!
//! ```text
//! |x| ≤ 2 · max_{1≤i≤n} |a_{n−i} / a_n|^{1/i}.
//! ```
//!
//! With bit lengths `ℓ(a) = ⌊log₂|a|⌋ + 1` of the integer coefficients,
//! `|a_{n−i}/a_n| < 2^{ℓ(a_{n−i}) − ℓ(a_n) + 1}`, so every root satisfies
//! `|x| < 2^{1 + max_i ⌈(ℓ(a_{n−i}) − ℓ(a_n) + 1)/i⌉}`: a strict bound found
//! with integer arithmetic only. Applied to the reversed polynomial it gives a
//! lower bound on the non-zero roots.

use num_bigint::BigInt;
use num_traits::Zero;

use crate::domain::Q;
use crate::poly::UPoly;

/// The smallest `k` found by Fujiwara's bound such that every complex root of
/// `p` satisfies `|x| < 2^k`. Zero polynomials and constants (no roots) give 0.
///
/// ```
/// use aeropoly::algo::root_bound_log2;
/// use aeropoly::poly::UPoly;
/// let p = UPoly::from_ints(&[6, -7, 1]); // roots 1 and 6
/// let k = root_bound_log2(&p);
/// assert!(6 < 1i64 << k && k <= 5);
/// ```
pub fn root_bound_log2(p: &UPoly<Q>) -> i64 {
    if p.is_constant() {
        return 0;
    }
    root_bound_log2_ints(&p.primitive_ints())
}

/// A `k` such that every non-zero complex root of `p` satisfies
/// `|x| > 2^{−k}` (Fujiwara's bound on the reversed polynomial). 0 when `p`
/// has no non-zero root.
///
/// ```
/// use aeropoly::algo::nonzero_root_lower_bound_log2;
/// use aeropoly::poly::UPoly;
/// let p = UPoly::from_ints(&[-1, 1000]); // root 1/1000
/// let k = nonzero_root_lower_bound_log2(&p);
/// assert!(1.0 / 1000.0 > 2f64.powi(-k as i32));
/// ```
pub fn nonzero_root_lower_bound_log2(p: &UPoly<Q>) -> i64 {
    if p.is_constant() {
        return 0;
    }
    let mut a = p.primitive_ints();
    let z = a.iter().take_while(|c| c.is_zero()).count();
    a.drain(..z);
    a.reverse();
    root_bound_log2_ints(&a)
}

/// [`root_bound_log2`] for integer coefficients (ascending, no trailing zero).
pub(crate) fn root_bound_log2_ints(a: &[BigInt]) -> i64 {
    let Some(n) = a.len().checked_sub(1) else {
        return 0;
    };
    let ln = a[n].bits() as i64;
    let mut best: Option<i64> = None;
    for i in 1..=n {
        let c = &a[n - i];
        if c.is_zero() {
            continue;
        }
        let e = div_ceil(c.bits() as i64 - ln + 1, i as i64);
        best = Some(best.map_or(e, |b| b.max(e)));
    }
    // Only `a_n xⁿ`: every root is 0 and |0| < 2⁰.
    best.map_or(0, |b| b + 1)
}

/// ⌈a / b⌉ for b > 0.
fn div_ceil(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;

    #[test]
    fn bounds_hold() {
        // (x − 1000)(x + 1/1000)
        let p = UPoly::from_ints(&[-1000, 1]).mul(&UPoly::from_ints(&[1, 1000]));
        let k = root_bound_log2(&p);
        assert!(int(1000) < Q::from_integer(BigInt::from(1) << k as usize));
        assert!(k <= 12);
        let m = nonzero_root_lower_bound_log2(&p);
        assert!((10..=14).contains(&m));
        assert_eq!(root_bound_log2(&UPoly::zero()), 0);
        assert_eq!(root_bound_log2(&UPoly::from_ints(&[3])), 0);
        assert_eq!(root_bound_log2(&UPoly::from_ints(&[0, 0, 7])), 0);
    }

    #[test]
    fn tiny_roots_give_negative_exponents() {
        let two100 = BigInt::from(1) << 100;
        let p = UPoly::from_bigints(&[BigInt::from(-1), two100]); // root 2⁻¹⁰⁰
        let k = root_bound_log2(&p);
        assert!(k > -100 && k < -90);
    }

    #[test]
    fn ceil_division() {
        assert_eq!(div_ceil(7, 2), 4);
        assert_eq!(div_ceil(-7, 2), -3);
        assert_eq!(div_ceil(-8, 2), -4);
    }
}
