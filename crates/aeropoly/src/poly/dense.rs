//! Dense univariate polynomials `c₀ + c₁x + … + c_d x^d` over a [`Ring`].
//!
//! Schoolbook arithmetic (the degrees met in aeroelastic models are modest and
//! the fast paths live in the algorithms that need them); long division needs
//! only exact division by the leading coefficient, so the same code serves
//! ℚ[x] (division with remainder) and R[x] for a domain R (exact division).

use crate::domain::{Q, Ring};

/// A dense univariate polynomial, coefficients in ascending powers.
///
/// Canonical form: no trailing zero coefficient; the zero polynomial has no
/// coefficients.
///
/// ```
/// use aeropoly::domain::int;
/// use aeropoly::poly::UPoly;
/// // Δ(q̄) = q̄² − 7q̄ + 6 = (q̄ − 1)(q̄ − 6)
/// let delta = UPoly::new(vec![int(6), int(-7), int(1)]);
/// let f = UPoly::new(vec![int(-1), int(1)]).mul(&UPoly::new(vec![int(-6), int(1)]));
/// assert_eq!(delta, f);
/// assert_eq!(delta.eval(&int(1)), int(0));
/// assert_eq!(delta.degree(), Some(2));
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct UPoly<R: Ring> {
    coeffs: Vec<R>,
}

impl<R: Ring> UPoly<R> {
    /// The polynomial with these coefficients (ascending powers), normalised.
    pub fn new(mut coeffs: Vec<R>) -> Self {
        while coeffs.last().is_some_and(Ring::is_zero) {
            coeffs.pop();
        }
        UPoly { coeffs }
    }

    /// The zero polynomial.
    pub fn zero() -> Self {
        UPoly { coeffs: Vec::new() }
    }

    /// The constant polynomial `c`.
    pub fn constant(c: R) -> Self {
        Self::new(vec![c])
    }

    /// The polynomial `x`.
    pub fn x() -> Self {
        Self::monomial(R::one(), 1)
    }

    /// `c·x^k`.
    pub fn monomial(c: R, k: usize) -> Self {
        let mut v = vec![R::zero(); k + 1];
        v[k] = c;
        Self::new(v)
    }

    /// Coefficients in ascending powers (empty for zero).
    pub fn coeffs(&self) -> &[R] {
        &self.coeffs
    }

    /// Takes the coefficient vector.
    pub fn into_coeffs(self) -> Vec<R> {
        self.coeffs
    }

    /// The coefficient of `x^k` (zero beyond the degree).
    pub fn coeff(&self, k: usize) -> R {
        self.coeffs.get(k).cloned().unwrap_or_else(R::zero)
    }

    /// The degree, `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// Whether this is a constant (including zero).
    pub fn is_constant(&self) -> bool {
        self.coeffs.len() <= 1
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn lead(&self) -> R {
        self.coeffs.last().cloned().unwrap_or_else(R::zero)
    }

    fn checked(self) -> Self {
        debug_assert!(!self.coeffs.last().is_some_and(Ring::is_zero), "UPoly not canonical");
        self
    }

    /// `self + other`.
    pub fn add(&self, other: &Self) -> Self {
        let n = self.coeffs.len().max(other.coeffs.len());
        let v = (0..n)
            .map(|i| match (self.coeffs.get(i), other.coeffs.get(i)) {
                (Some(a), Some(b)) => a.add(b),
                (Some(a), None) => a.clone(),
                (None, Some(b)) => b.clone(),
                (None, None) => R::zero(),
            })
            .collect();
        Self::new(v).checked()
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        UPoly {
            coeffs: self.coeffs.iter().map(Ring::neg).collect(),
        }
    }

    /// `self - other`.
    pub fn sub(&self, other: &Self) -> Self {
        self.add(&other.neg())
    }

    /// `self · other`.
    pub fn mul(&self, other: &Self) -> Self {
        if self.is_zero() || other.is_zero() {
            return Self::zero();
        }
        let mut v = vec![R::zero(); self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in other.coeffs.iter().enumerate() {
                if !b.is_zero() {
                    v[i + j] = v[i + j].add(&a.mul(b));
                }
            }
        }
        Self::new(v).checked()
    }

    /// `c · self`.
    pub fn scale(&self, c: &R) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Self::new(self.coeffs.iter().map(|a| a.mul(c)).collect()).checked()
    }

    /// `self · x^k`.
    pub fn shift_up(&self, k: usize) -> Self {
        if self.is_zero() {
            return Self::zero();
        }
        let mut v = vec![R::zero(); k];
        v.extend(self.coeffs.iter().cloned());
        UPoly { coeffs: v }
    }

    /// `self^k`.
    pub fn pow(&self, mut k: u32) -> Self {
        let mut base = self.clone();
        let mut acc = Self::constant(R::one());
        while k > 0 {
            if k & 1 == 1 {
                acc = acc.mul(&base);
            }
            k >>= 1;
            if k > 0 {
                base = base.mul(&base);
            }
        }
        acc
    }

    /// Evaluates at `x` by Horner's rule.
    pub fn eval(&self, x: &R) -> R {
        self.coeffs.iter().rev().fold(R::zero(), |acc, c| acc.mul(x).add(c))
    }

    /// The composition `self(other(x))`, by Horner's rule.
    pub fn compose(&self, other: &Self) -> Self {
        self.coeffs
            .iter()
            .rev()
            .fold(Self::zero(), |acc, c| acc.mul(other).add(&Self::constant(c.clone())))
    }

    /// The formal derivative.
    pub fn derivative(&self) -> Self {
        let v = self
            .coeffs
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, c)| c.mul(&R::from_rational(&Q::from_integer((i as i64).into()))))
            .collect();
        Self::new(v).checked()
    }

    /// Maps every coefficient through `f` (renormalising).
    pub fn map<S: Ring>(&self, f: impl FnMut(&R) -> S) -> UPoly<S> {
        UPoly::new(self.coeffs.iter().map(f).collect())
    }

    /// Division with remainder `self = q·divisor + r`, `deg r < deg divisor`,
    /// provided every step's division by the leading coefficient is exact
    /// (always true over a field). `None` if the divisor is zero or a step is
    /// not exact.
    pub fn div_rem(&self, divisor: &Self) -> Option<(Self, Self)> {
        let dd = divisor.degree()?;
        let lead = divisor.lead();
        let mut rem = self.coeffs.clone();
        if rem.len() <= dd {
            return Some((Self::zero(), self.clone()));
        }
        let mut quot = vec![R::zero(); rem.len() - dd];
        for k in (0..quot.len()).rev() {
            let c = rem[k + dd].clone();
            if c.is_zero() {
                continue;
            }
            let qk = c.exact_div(&lead)?;
            for (i, d) in divisor.coeffs.iter().enumerate() {
                if !d.is_zero() {
                    rem[k + i] = rem[k + i].sub(&qk.mul(d));
                }
            }
            quot[k] = qk;
        }
        rem.truncate(dd);
        Some((Self::new(quot).checked(), Self::new(rem).checked()))
    }

    /// The exact quotient `self / divisor`, `None` unless the division leaves
    /// no remainder.
    pub fn exact_div(&self, divisor: &Self) -> Option<Self> {
        let (q, r) = self.div_rem(divisor)?;
        r.is_zero().then_some(q)
    }
}

impl<R: Ring> Ring for UPoly<R> {
    fn zero() -> Self {
        UPoly::zero()
    }
    fn one() -> Self {
        UPoly::constant(R::one())
    }
    fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }
    fn add(&self, other: &Self) -> Self {
        UPoly::add(self, other)
    }
    fn sub(&self, other: &Self) -> Self {
        UPoly::sub(self, other)
    }
    fn mul(&self, other: &Self) -> Self {
        UPoly::mul(self, other)
    }
    fn neg(&self) -> Self {
        UPoly::neg(self)
    }
    fn exact_div(&self, divisor: &Self) -> Option<Self> {
        UPoly::exact_div(self, divisor)
    }
    fn from_rational(q: &Q) -> Self {
        UPoly::constant(R::from_rational(q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    fn p(c: &[i64]) -> UPoly<Q> {
        UPoly::new(c.iter().map(|&x| int(x)).collect())
    }

    #[test]
    fn canonical_zero_is_empty() {
        assert!(p(&[0, 0, 0]).coeffs().is_empty());
        assert_eq!(p(&[1, 2]).sub(&p(&[1, 2])), UPoly::zero());
        assert_eq!(UPoly::<Q>::zero().degree(), None);
    }

    #[test]
    fn division_with_remainder() {
        // x^3 - 1 = (x - 1)(x^2 + x + 1)
        let (q, r) = p(&[-1, 0, 0, 1]).div_rem(&p(&[-1, 1])).unwrap();
        assert_eq!(q, p(&[1, 1, 1]));
        assert!(r.is_zero());
        let (q, r) = p(&[1, 0, 1]).div_rem(&p(&[0, 2])).unwrap();
        assert_eq!(q, UPoly::new(vec![int(0), rat(1, 2)]));
        assert_eq!(r, p(&[1]));
        assert!(p(&[1, 0, 1]).exact_div(&p(&[0, 1])).is_none());
    }

    #[test]
    fn compose_and_derivative() {
        let f = p(&[6, -7, 1]);
        assert_eq!(f.compose(&p(&[1, 1])), p(&[0, -5, 1]));
        assert_eq!(f.derivative(), p(&[-7, 2]));
        assert_eq!(p(&[1, 1]).pow(3), p(&[1, 3, 3, 1]));
    }

    #[test]
    fn polynomials_over_polynomials_divide_exactly() {
        let a = UPoly::new(vec![p(&[0, 1]), p(&[1])]); // t + y
        let b = a.mul(&a);
        assert_eq!(b.exact_div(&a), Some(a));
    }
}
