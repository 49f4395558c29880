//! Are two characteristic polynomials the same up to a constant factor?
//!
//! Two derivations of one structure in different coordinates θ' = T θ have
//! K' = T⁻ᵀ K T⁻¹ (or K·T, or any invertible constant change of rows and
//! columns), so Δ' = c·Δ with c = det(T)⁻² ≠ 0: the same roots, the same
//! multiplicities. The factor is fixed by the leading coefficients, c =
//! lead(Δ_b)/lead(Δ_a), which must be a non-zero *constant* (free symbols may
//! appear in the coefficients but not in c); then every coefficient is
//! compared exactly.

use num_traits::Zero;

use super::param_poly::ParamPoly;
use crate::domain::Q;
use crate::poly::MPoly;

/// How two polynomials fail to be proportional.
#[derive(Clone, Debug, PartialEq)]
pub enum Difference {
    /// One is identically zero and the other is not.
    OneIsZero {
        /// Which one (0: the first, 1: the second).
        which: usize,
    },
    /// Their degrees differ.
    Degree {
        /// Degree of the first.
        a: usize,
        /// Degree of the second.
        b: usize,
    },
    /// The ratio of the leading coefficients is not a constant.
    LeadingRatio {
        /// The first's leading coefficient.
        a: MPoly,
        /// The second's.
        b: MPoly,
    },
    /// The first coefficient (from degree 0 up) where `b ≠ c·a`.
    Coefficient {
        /// The power of the variable.
        power: usize,
        /// The first's coefficient.
        a: MPoly,
        /// The second's coefficient.
        b: MPoly,
        /// The factor fixed by the leading coefficients.
        factor: Q,
    },
}

/// `Ok(c)` with `b = c·a` (`c ≠ 0`), or the first difference. Two zero
/// polynomials are equivalent with `c = 1`.
///
/// ```
/// use aeropoly::{analysis::{equivalence, to_param}, domain::int, poly::UPoly};
/// let a = to_param(&UPoly::from_ints(&[6, -7, 1]));
/// let b = to_param(&UPoly::from_ints(&[24, -28, 4]));
/// assert_eq!(equivalence(&a, &b), Ok(int(4)));
/// assert!(equivalence(&a, &to_param(&UPoly::from_ints(&[6, -6, 1]))).is_err());
/// ```
pub fn equivalence(a: &ParamPoly, b: &ParamPoly) -> Result<Q, Difference> {
    match (a.degree(), b.degree()) {
        (None, None) => return Ok(Q::from_integer(1.into())),
        (None, Some(_)) => return Err(Difference::OneIsZero { which: 0 }),
        (Some(_), None) => return Err(Difference::OneIsZero { which: 1 }),
        (Some(da), Some(db)) if da != db => return Err(Difference::Degree { a: da, b: db }),
        _ => {}
    }
    let (la, lb) = (a.lead(), b.lead());
    let factor = match lb.exact_div(&la).and_then(|r| r.as_constant()) {
        Some(c) if !c.is_zero() => c,
        _ => return Err(Difference::LeadingRatio { a: la, b: lb }),
    };
    for (power, (ca, cb)) in a.coeffs().iter().zip(b.coeffs()).enumerate() {
        if ca.scale(&factor) != *cb {
            return Err(Difference::Coefficient {
                power,
                a: ca.clone(),
                b: cb.clone(),
                factor,
            });
        }
    }
    Ok(factor)
}
