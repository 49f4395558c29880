//! Greatest common divisors in ℚ[x₀, x₁, …] by the recursive primitive
//! polynomial remainder sequence.
//!
//! A polynomial is viewed as univariate in its highest variable `v` with
//! coefficients in ℚ[x₀, …, x_{v−1}]. By Gauss's lemma
//! gcd(a, b) = gcd(cont a, cont b) · pp(gcd(pp a, pp b)), where the content
//! (gcd of the coefficients) is computed recursively, and the gcd of the
//! primitive parts is the last non-zero member of the primitive PRS:
//! r₀ = a, r₁ = b, r_{i+1} = pp(prem(r_{i−1}, r_i)) (Knuth, TAOCP vol. 2,
//! §4.6.1, Algorithm C; Geddes, Czapor & Labahn, *Algorithms for Computer
//! Algebra*, §7.2–7.4). Coefficient growth is kept in check by taking
//! primitive parts at every step, which is ample for the few-term
//! polynomials met in model entries.
//!
//! A gcd over ℚ is defined up to a non-zero rational; [`gcd`] returns the
//! normalised one (see [`normalize`]): integer coprime coefficients and a
//! positive lexicographically leading term.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::{MPoly, UPoly};
use crate::domain::Q;

/// Splits `p = c · P` with `P` having coprime integer coefficients and a
/// positive leading (lex-greatest) term; `(0, 0)` for zero.
///
/// ```
/// use aeropoly::{domain::rat, poly::{MPoly, normalize}};
/// let p = MPoly::var(1).scale(&rat(-3, 2)); // −3/2·x₁
/// assert_eq!(normalize(&p), (rat(-3, 2), MPoly::var(1)));
/// ```
pub fn normalize(p: &MPoly) -> (Q, MPoly) {
    let mut num = BigInt::zero();
    let mut den = BigInt::one();
    for (_, q) in p.terms() {
        num = num.gcd(q.numer());
        den = den.lcm(q.denom());
    }
    if num.is_zero() {
        return (Q::zero(), MPoly::zero());
    }
    let mut c = Q::new(num, den);
    if p.terms().next_back().is_some_and(|(_, q)| q.is_negative()) {
        c = -c;
    }
    let inv = Q::one() / &c;
    (c, p.scale(&inv))
}

fn highest_var(a: &MPoly, b: &MPoly) -> Option<usize> {
    a.vars().into_iter().chain(b.vars()).max()
}

/// The content (normalised gcd of the coefficients) and primitive part of a
/// polynomial with multivariate coefficients; `(0, 0)` for zero.
pub fn content_and_primitive(u: &UPoly<MPoly>) -> (MPoly, UPoly<MPoly>) {
    let c = u.coeffs().iter().fold(MPoly::zero(), |g, x| gcd(&g, x));
    if c.is_zero() {
        return (c, UPoly::zero());
    }
    let p = u.map(|x| x.exact_div(&c).expect("the content divides every coefficient"));
    (c, p)
}

/// The pseudo-remainder prem(a, b) = lc(b)^k·a mod b (any k ≥ 0 that makes
/// the division exact; only its primitive part is used).
fn pseudo_remainder(a: &UPoly<MPoly>, b: &UPoly<MPoly>) -> UPoly<MPoly> {
    let db = b.degree().expect("non-zero divisor");
    let lb = b.lead();
    let mut r = a.clone();
    while let Some(dr) = r.degree() {
        if dr < db {
            break;
        }
        let t = UPoly::monomial(r.lead(), dr - db);
        r = r.scale(&lb).sub(&t.mul(b));
    }
    r
}

/// The greatest common divisor, normalised (coprime integer coefficients,
/// positive leading term); gcd(0, 0) = 0 and the gcd with a non-zero
/// constant is 1.
///
/// ```
/// use aeropoly::{domain::int, poly::{MPoly, gcd}};
/// let (k, a, b) = (MPoly::var(1), MPoly::var(2), MPoly::var(3));
/// let f = k.mul(&k).mul(&a.add(&b)).scale(&int(2)); // 2K²(a + b)
/// let g = k.mul(&a.mul(&a).sub(&b.mul(&b))).scale(&int(-3)); // −3K(a² − b²)
/// assert_eq!(gcd(&f, &g), k.mul(&a.add(&b)));
/// ```
pub fn gcd(a: &MPoly, b: &MPoly) -> MPoly {
    if a.is_zero() {
        return normalize(b).1;
    }
    if b.is_zero() {
        return normalize(a).1;
    }
    let Some(v) = highest_var(a, b) else {
        return MPoly::constant(Q::one());
    };
    let (ca, pa) = content_and_primitive(&a.to_upoly_in(v));
    let (cb, pb) = content_and_primitive(&b.to_upoly_in(v));
    let c = gcd(&ca, &cb);
    let (mut r0, mut r1) = if pa.degree() >= pb.degree() { (pa, pb) } else { (pb, pa) };
    let g = loop {
        if r1.degree() == Some(0) {
            break UPoly::constant(MPoly::constant(Q::one()));
        }
        let r = pseudo_remainder(&r0, &r1);
        if r.is_zero() {
            break r1;
        }
        r0 = r1;
        r1 = content_and_primitive(&r).1;
    };
    normalize(&c.mul(&MPoly::from_upoly_in(&g, v))).1
}

/// `num/den` in lowest terms: the gcd cancelled and the denominator
/// normalised (coprime integer coefficients, positive leading term), its
/// rational factor moved to the numerator. `None` if `den` is zero.
///
/// ```
/// use aeropoly::{domain::int, poly::{MPoly, reduce_fraction}};
/// let (k, s) = (MPoly::var(1), MPoly::var(2));
/// let (n, d) = reduce_fraction(&k.mul(&k).scale(&int(2)), &k.mul(&s).scale(&int(-4))).unwrap();
/// assert_eq!((n, d), (k.scale(&aeropoly::domain::rat(-1, 2)), s));
/// ```
pub fn reduce_fraction(num: &MPoly, den: &MPoly) -> Option<(MPoly, MPoly)> {
    if den.is_zero() {
        return None;
    }
    let g = gcd(num, den);
    let n = num.exact_div(&g).expect("the gcd divides");
    let d = den.exact_div(&g).expect("the gcd divides");
    let (c, d) = normalize(&d);
    Some((n.scale(&(Q::one() / c)), d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;

    #[test]
    fn gcd_of_the_bar_model_coefficients_is_k() {
        // 2K²(a² + ab + b²) and −SCK(a − b + 3d): gcd K.
        let v = |i| MPoly::var(i);
        let (k, a, b, d, s, c) = (v(1), v(2), v(3), v(4), v(5), v(6));
        let quad = a.mul(&a).add(&a.mul(&b)).add(&b.mul(&b));
        let c0 = k.mul(&k).mul(&quad).scale(&int(2));
        let lin = a.sub(&b).add(&d.scale(&int(3)));
        let c1 = s.mul(&c).mul(&k).mul(&lin).neg();
        assert_eq!(gcd(&c0, &c1), k);
        assert_eq!(gcd(&c0, &MPoly::zero()), k.mul(&k).mul(&quad));
        assert_eq!(gcd(&c0, &MPoly::constant(int(5))), MPoly::constant(int(1)));
    }

    #[test]
    fn gcd_finds_a_common_polynomial_factor() {
        let (x, y) = (MPoly::var(0), MPoly::var(1));
        let common = x.mul(&y).add(&MPoly::constant(int(1))); // xy + 1
        let f = common.mul(&x.sub(&y)).mul(&x);
        let g = common.mul(&x.add(&y.mul(&y))).scale(&int(6));
        assert_eq!(gcd(&f, &g), common);
        assert_eq!(gcd(&f, &f.scale(&int(-7))), normalize(&f).1);
    }
}
