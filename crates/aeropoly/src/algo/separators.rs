//! Real-root isolation from approximate roots, certified by exact signs.
//!
//! Given a polynomial `p` of degree d and d ascending approximations
//! `r₁ < … < r_d` (from anywhere: floating-point eigenvalues, say), take the
//! separating points `s₀ < r₁ < s₁ < … < r_d < s_d` (midpoints, and points
//! beyond the ends). If the exact signs of `p` at the `sᵢ` are non-zero and
//! alternate, each `(s_{i−1}, sᵢ)` holds a root by the intermediate value
//! theorem; d intervals, d roots at most: each holds exactly one, all roots
//! are real and simple. This is the certificate; the approximations only
//! suggest where to look, so wrong ones make it fail (`None`), never lie.
//!
//! Each bracket is then shrunk around one Newton step from `r` (the
//! approximation has up to ~50 good bits, the step twice as many; exact signs
//! confirm or it is skipped, and then `r ± 2^{−k}|r|` is tried), tested for a rational root (the rational root theorem, as in
//! [`super::real_roots()`], unless a modular test rules rational roots out), and refined by quadratic interval refinement ([`super::refine`]).
//! O(d) exact evaluations instead of a Descartes bisection tree; the caller
//! falls back to Descartes when certification fails.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, Zero};

use super::isolated::Isolated;
use super::rational_roots::{exact_if_rational, may_have_rational_roots};
use super::real_roots::RealRoot;
use super::refine::{Stop, eval_dyadic, refine_ints, sign_at_ints};
use crate::domain::Q;
use crate::poly::UPoly;

/// All real roots of `p` from `approx` (ascending, as many as the degree),
/// certified and refined to `bits` relative; `None` when the signs do not
/// certify them (then use [`super::real_roots_with_precision`]).
///
/// ```
/// use aeropoly::algo::real_roots_from_approximations;
/// use aeropoly::domain::{int, rat};
/// use aeropoly::poly::UPoly;
/// let p = UPoly::from_ints(&[-3, 18, -18, 4]); // roots ≈ 0.2079, 1.1471, 3.1450
/// let r = real_roots_from_approximations(&p, &[rat(2, 10), rat(115, 100), rat(314, 100)], 60).unwrap();
/// assert_eq!(r.len(), 3);
/// assert!(r[0].lo < rat(2079, 10000) + rat(1, 10000) && r[0].hi > rat(2079, 10000) - rat(1, 10000));
/// // Approximations that do not separate the roots are refused.
/// assert!(real_roots_from_approximations(&p, &[int(0), int(1), int(2)], 60).is_none());
/// ```
pub fn real_roots_from_approximations(p: &UPoly<Q>, approx: &[Q], bits: u32) -> Option<Vec<RealRoot>> {
    let d = p.degree()?;
    if d == 0 || approx.len() != d || approx.windows(2).any(|w| w[0] >= w[1]) {
        return None;
    }
    let a = p.primitive_ints();
    let da: Vec<BigInt> = a.iter().enumerate().skip(1).map(|(i, c)| c * BigInt::from(i)).collect();
    let one = Q::from_integer(BigInt::from(1));
    let mut seps = Vec::with_capacity(d + 1);
    let first_gap = if d > 1 { &approx[1] - &approx[0] } else { one.clone() };
    let last_gap = if d > 1 { &approx[d - 1] - &approx[d - 2] } else { one };
    seps.push(&approx[0] - first_gap);
    for w in approx.windows(2) {
        seps.push(dyadic_between(&w[0], &w[1]));
    }
    seps.push(&approx[d - 1] + last_gap);
    let signs: Vec<Ordering> = seps.iter().map(|s| sign_at_ints(&a, s)).collect();
    if signs.iter().any(|s| s.is_eq()) || signs.windows(2).any(|w| w[0] == w[1]) {
        return None;
    }
    let rational_possible = may_have_rational_roots(&a);
    let mut out = Vec::with_capacity(d);
    for i in 0..d {
        let (mut lo, mut hi) = (seps[i].clone(), seps[i + 1].clone());
        let r = &approx[i];
        // One Newton step from the approximation usually lands within 2^{−bits}; if
        // signs refuse it, tighten around the approximation (relative widths
        // 2⁻⁴⁴, 2⁻³⁰, 2⁻¹⁶) and let QIR finish.
        if let Some((l, h)) = newton_bracket(&a, &da, r, bits, (&lo, &hi), (signs[i], signs[i + 1])) {
            (lo, hi) = (l, h);
        } else {
            for k in [44u32, 30, 16] {
                if r.is_zero() {
                    break;
                }
                let w = r.abs() / Q::from_integer(BigInt::from(1u64) << k);
                let (l, h) = (r - &w, r + &w);
                if l > lo && h < hi && sign_at_ints(&a, &l) == signs[i] && sign_at_ints(&a, &h) == signs[i + 1] {
                    (lo, hi) = (l, h);
                    break;
                }
            }
        }
        let iso = match if rational_possible {
            exact_if_rational(&a, &lo, &hi)
        } else {
            Isolated::Open(lo, hi)
        } {
            Isolated::Open(l, h) if meets(&l, &h, bits) => Some(Isolated::Open(l, h)),
            Isolated::Open(l, h) => refine_ints(&a, &l, &h, Stop::Relative(bits)),
            exact => Some(exact),
        };
        let root = match iso {
            Some(Isolated::Exact(x)) => RealRoot {
                lo: x.clone(),
                hi: x.clone(),
                exact: Some(x),
                multiplicity: 1,
            },
            Some(Isolated::Open(l, h)) => RealRoot {
                lo: l,
                hi: h,
                exact: None,
                multiplicity: 1,
            },
            None => return None,
        };
        out.push(root);
    }
    Some(out)
}

/// One Newton step `r − f(r)/f′(r)` from the approximation (values by
/// [`eval_dyadic`], exact in sign, a few bits short in magnitude — enough
/// for a guess), then the bracket `r′ ± 2^{−bits−3}|r′|` if exact signs at its
/// ends match the separators' and it lies inside `(lo, hi)`.
fn newton_bracket(
    a: &[BigInt],
    da: &[BigInt],
    r: &Q,
    bits: u32,
    (lo, hi): (&Q, &Q),
    (slo, shi): (Ordering, Ordering),
) -> Option<(Q, Q)> {
    let s = r.denom().bits().saturating_sub(1);
    if r.is_zero() || r.denom().trailing_zeros() != Some(s) {
        return None;
    }
    let m = r.numer();
    let v = eval_dyadic(a, m, s); // 2^{sn} f(r)
    let dv = eval_dyadic(da, m, s); // 2^{s(n−1)} f′(r)
    if dv.is_zero() {
        return None;
    }
    // r′ = (m·f′ − f) / (2^s·f′) in the scaled values, rounded to the
    // nearest multiple of 2^{−t}, t giving bits + 8 significant bits beyond
    // |r| (integer division: the exact quotient would need a huge gcd).
    let t = (s as i64 - m.bits() as i64 + bits as i64 + 8).max(0) as usize;
    let (mut num, mut den) = ((m * &dv - v) << t, dv << s as usize);
    if den.is_negative() {
        (num, den) = (-num, -den);
    }
    let r1 = ((num << 1u32) + &den).div_floor(&(den << 1u32));
    // r′ ± 2^{−bits−3}|r′|, over the common denominator 2^{t+bits+3}.
    let scale = BigInt::from(1) << (t + bits as usize + 3);
    let (w, centre) = (r1.abs(), r1 << (bits as usize + 3));
    let (l, h) = (Q::new(&centre - &w, scale.clone()), Q::new(centre + w, scale));
    (l.is_positive() == h.is_positive()
        && &l > lo
        && &h < hi
        && sign_at_ints(a, &l) == slo
        && sign_at_ints(a, &h) == shi)
        .then_some((l, h))
}

/// The stopping rule of [`Stop::Relative`]: one strict sign, `h − l ≤ 2^{−bits}·min(|l|, |h|)`.
fn meets(l: &Q, h: &Q, bits: u32) -> bool {
    !l.is_zero()
        && !h.is_zero()
        && l.is_positive() == h.is_positive()
        && (h - l) * Q::from_integer(BigInt::from(1) << bits as usize) <= l.abs().min(h.abs())
}

/// A short dyadic rational strictly between `a < b` (the midpoint if none shorter).
fn dyadic_between(a: &Q, b: &Q) -> Q {
    let w = b - a;
    // 2^{−s} ≤ w/4: round the midpoint to a multiple of 2^{−s}.
    let s = (w.denom().bits() as i64 - w.numer().bits() as i64 + 3).max(0) as usize;
    let scale = Q::from_integer(BigInt::from(1) << s);
    let mid = (a + b) / Q::from_integer(BigInt::from(2));
    let m = (&mid * &scale).round() / scale;
    if &m > a && &m < b { m } else { mid }
}
