//! Certified signs of an integer polynomial at a dyadic point by fixed-point
//! Horner evaluation with a rigorous error bound.
//!
//! Exact evaluation of `2^{sn} f(m/2^s)` carries `n·s` bits at the end; with
//! `n` = 1000 and `s` ≈ 100 that is 10⁵ bits per step. Instead keep `W`
//! fractional bits: `V_n = a_n·2^W`, `V_k = ⌊V_{k+1}·m / 2^s⌋ + a_k·2^W`. Each
//! floor errs by less than one unit, so with `x = m/2^s`
//! `|V_0 − 2^W f(x)| < Σ_{j<n} |x|^j ≤ n·max(1, |x|)^{n−1} =: E`.
//! If `|V_0| > E` the sign of `V_0` is the sign of `f(x)` — a proof in
//! integer arithmetic, no floating point; otherwise the caller evaluates
//! exactly. This is the adaptive-precision evaluation of Kerber & Sagraloff
//! (ISSAC 2011) in its simplest, fixed-point form.

use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// `V₀ ≈ 2^w f(m/2^s)` with the error bound certified to be below `|V₀|`,
/// or `None` when `w` bits do not decide the sign.
pub(crate) fn fixed_point_value(a: &[BigInt], m: &BigInt, s: u64, w: u64) -> Option<BigInt> {
    let n = a.len().checked_sub(1)?;
    let mut v: BigInt = &a[n] << w as usize;
    for c in a[..n].iter().rev() {
        v *= m;
        v >>= s as usize;
        if !c.is_zero() {
            v += c << w as usize;
        }
    }
    // log₂|x| < L := max(0, bits(m) − s), so E < n·2^{(n−1)L}.
    let l = (m.bits() as i64 - s as i64).max(0) as usize;
    let e = BigInt::from(n.max(1)) << (n.saturating_sub(1) * l);
    (v.abs() > e).then_some(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::refine::eval_dyadic_exact;

    #[test]
    fn agrees_with_exact_signs() {
        // (3x − 1)(x − 3)(x + 2) at many dyadic points, including near roots.
        let a: Vec<BigInt> = [6, -17, -4, 3].iter().map(|&x| BigInt::from(x)).collect();
        for k in -300i64..300 {
            let m = BigInt::from(k * 7 + 1);
            let s = 6;
            if let Some(v) = fixed_point_value(&a, &m, s, 40) {
                assert_eq!(v.sign(), eval_dyadic_exact(&a, &m, s).sign(), "{k}");
            }
        }
        // Undecided next to the root 1/3 with too few bits.
        assert!(fixed_point_value(&a, &BigInt::from(21845), 16, 4).is_none());
    }
}
