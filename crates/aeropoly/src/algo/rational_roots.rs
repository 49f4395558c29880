//! Exact rational roots from isolating intervals.
//!
//! If `u/v` (lowest terms) is a root of the primitive integer polynomial
//! `aₙxⁿ + … + a₀`, then `v | aₙ` (and `u | a₀`) — the rational root theorem.
//! Two distinct rationals with denominators at most `|aₙ|` differ by at least
//! `1/aₙ²`; better, every candidate is `k/|aₙ|` for an integer `k`, so once an
//! isolating interval is narrower than `1/|aₙ|` it contains at most one
//! candidate, `⌈lo·|aₙ|⌉/|aₙ|`, tested exactly. [`simplest_rational_between`]
//! (the simplest rational of an interval, from the continued fraction
//! expansions of the ends, i.e. the Stern–Brocot tree: Graham, Knuth &
//! Patashnik, *Concrete Mathematics*, §4.5) serves sample points.
//!
//! **Modular filter** ([`may_have_rational_roots`]): a rational root `u/v`
//! reduces to the root `u·v⁻¹` of `a mod p` for every prime `p ∤ aₙ` (then
//! `p ∤ v`). So if `a mod p` has no root in 𝔽_p for one such prime, `a` has no
//! rational root and the narrowing above, which costs more than refining to
//! 60 bits when `aₙ` is large, is skipped for every bracket. A polynomial
//! without linear factors has no root modulo about a third of the primes.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::isolated::Isolated;
use super::refine::{Stop, refine_ints, sign_at_ints};
use crate::domain::{Q, cmp_q};

/// The simplest rational in the closed interval between `lo` and `hi` (in
/// either order): least denominator, and among those least absolute value.
///
/// ```
/// use aeropoly::algo::simplest_rational_between;
/// use aeropoly::domain::{int, rat};
/// assert_eq!(simplest_rational_between(&rat(3, 10), &rat(7, 20)), rat(1, 3));
/// assert_eq!(simplest_rational_between(&rat(-7, 2), &rat(-13, 4)), rat(-7, 2));
/// assert_eq!(simplest_rational_between(&rat(-1, 2), &rat(5, 3)), int(0));
/// assert_eq!(simplest_rational_between(&rat(11, 2), &rat(61, 10)), int(6));
/// ```
pub fn simplest_rational_between(lo: &Q, hi: &Q) -> Q {
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    if !lo.is_positive() && !hi.is_negative() {
        return Q::zero();
    }
    if hi.is_negative() {
        return -simplest_positive(&-hi, &-lo);
    }
    simplest_positive(lo, hi)
}

/// The simplest rational in `[lo, hi]`, `0 < lo ≤ hi`, by continued fractions.
///
/// On numerators and denominators directly: each step maps `a/b ≤ c/d` to the
/// reciprocals of their fractional parts, which stay in lowest terms, so no
/// gcd is needed until the end.
fn simplest_positive(lo: &Q, hi: &Q) -> Q {
    // Partial quotients shared by the two ends, then the last one chosen.
    let mut terms: Vec<BigInt> = Vec::new();
    let (mut a, mut b) = (lo.numer().clone(), lo.denom().clone());
    let (mut c, mut d) = (hi.numer().clone(), hi.denom().clone());
    let last = loop {
        let (fl, rem) = a.div_mod_floor(&b);
        if rem.is_zero() {
            break fl;
        }
        let next: BigInt = &fl + 1u32;
        if &next * &d <= c {
            break next;
        }
        // fl < lo ≤ hi < fl + 1: recurse on 1/(hi − fl) ≤ 1/(lo − fl).
        let c_rem = &c - &fl * &d;
        (a, b, c, d) = (d, c_rem, b, rem);
        terms.push(fl);
    };
    let (p, q) = terms
        .into_iter()
        .rev()
        .fold((last, BigInt::one()), |(p, q), t| (&t * &p + q, p));
    Q::new(p, q)
}

/// Whether `x` is a root of the integer polynomial `a`, with the cheap
/// divisibility filters of the rational root theorem first.
pub(crate) fn is_rational_root(a: &[BigInt], x: &Q) -> bool {
    let (Some(lead), Some(c0)) = (a.last(), a.first()) else {
        return false;
    };
    if x.is_zero() {
        return c0.is_zero();
    }
    if !lead.is_multiple_of(x.denom()) || (!c0.is_zero() && !c0.is_multiple_of(x.numer())) {
        return false;
    }
    sign_at_ints(a, x).is_eq()
}

/// Small primes for [`may_have_rational_roots`]: above most degrees met, so
/// that `a mod p` behaves like a random polynomial, and small enough that
/// evaluating at every point of 𝔽_p is cheap.
const FILTER_PRIMES: [u64; 10] = [131, 137, 139, 149, 151, 157, 163, 167, 173, 179];

/// `false` when the integer polynomial `a` (degree ≥ 1) provably has no
/// rational root: `a mod p` has no root in 𝔽_p for some prime `p ∤ aₙ`.
/// `true` means only that the test could not rule them out.
///
/// ```
/// use aeropoly::algo::may_have_rational_roots;
/// let ints = |c: &[i64]| c.iter().map(|&x| x.into()).collect::<Vec<num_bigint::BigInt>>();
/// assert!(!may_have_rational_roots(&ints(&[-2, 0, 1]))); // x² − 2
/// assert!(may_have_rational_roots(&ints(&[-1, 3]))); // 3x − 1
/// ```
pub fn may_have_rational_roots(a: &[BigInt]) -> bool {
    let Some(lead) = a.last().filter(|_| a.len() >= 2) else {
        return false;
    };
    if a[0].is_zero() {
        return true;
    }
    !FILTER_PRIMES.iter().any(|&p| {
        let big_p = BigInt::from(p);
        let residue = |c: &BigInt| c.mod_floor(&big_p).iter_u64_digits().next().unwrap_or(0);
        if residue(lead) == 0 {
            return false;
        }
        let r: Vec<u64> = a.iter().map(residue).collect();
        (0..p).all(|x| r.iter().rev().fold(0u64, |acc, &c| (acc * x + c) % p) != 0)
    })
}

/// Decides whether the one root of the square-free primitive integer
/// polynomial `a` in the bracket `(lo, hi)` is rational: narrows the bracket
/// below `1/aₙ²` and tests the simplest rational in it. Returns the exact root
/// or the narrowed bracket.
pub(crate) fn exact_if_rational(a: &[BigInt], lo: &Q, hi: &Q) -> Isolated {
    let Some(lead) = a.last() else {
        return Isolated::Open(lo.clone(), hi.clone());
    };
    // A rational root u/v has v | aₙ, so it is k/|aₙ| for an integer k; once the
    // width is below 1/|aₙ| (|aₙ| < 2^ℓ: width ≤ 2^{−ℓ−1}) only k = ⌈lo·|aₙ|⌉ can be.
    let t = lead.bits() as i64 + 1;
    let narrow = cmp_q(&((hi - lo) * Q::from_integer(BigInt::one() << t as usize)), &Q::one()).is_le();
    let narrowed = if narrow {
        Isolated::Open(lo.clone(), hi.clone())
    } else {
        refine_ints(a, lo, hi, Stop::Absolute(t)).unwrap_or_else(|| Isolated::Open(lo.clone(), hi.clone()))
    };
    match narrowed {
        Isolated::Open(l, h) => {
            let an = Q::from_integer(lead.abs());
            let r = (&l * &an).ceil() / &an;
            if cmp_q(&r, &l).is_gt() && cmp_q(&r, &h).is_lt() && is_rational_root(a, &r) {
                Isolated::Exact(r)
            } else {
                Isolated::Open(l, h)
            }
        }
        exact => exact,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};
    use crate::poly::UPoly;

    #[test]
    fn simplest_rationals() {
        assert_eq!(simplest_rational_between(&rat(1, 3), &rat(1, 3)), rat(1, 3));
        assert_eq!(simplest_rational_between(&rat(2, 5), &rat(3, 5)), rat(1, 2));
        assert_eq!(simplest_rational_between(&int(3), &int(5)), int(3));
        assert_eq!(simplest_rational_between(&rat(5, 2), &rat(7, 3)), rat(5, 2));
        assert_eq!(simplest_rational_between(&rat(0, 1), &rat(1, 1000)), int(0));
        assert_eq!(simplest_rational_between(&rat(1, 1000), &rat(1, 999)), rat(1, 999));
        // 355/113 is the simplest rational within 3e-7 of π.
        let (lo, hi) = (rat(3_141_592, 1_000_000), rat(3_141_593, 1_000_000));
        assert_eq!(simplest_rational_between(&lo, &hi), rat(355, 113));
    }

    #[test]
    fn detects_rational_roots() {
        // (3x − 1)(x − 6)(x² − 2)
        let p = UPoly::from_ints(&[-1, 3])
            .mul(&UPoly::from_ints(&[-6, 1]))
            .mul(&UPoly::from_ints(&[-2, 0, 1]));
        let a = p.primitive_ints();
        assert_eq!(
            exact_if_rational(&a, &rat(1, 4), &rat(1, 2)),
            Isolated::Exact(rat(1, 3))
        );
        assert_eq!(exact_if_rational(&a, &int(5), &int(7)), Isolated::Exact(int(6)));
        assert!(matches!(exact_if_rational(&a, &int(1), &int(2)), Isolated::Open(..)));
        assert!(!is_rational_root(&a, &rat(1, 2)));
        assert!(is_rational_root(&a, &int(6)));
    }
}
