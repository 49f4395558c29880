//! Operations special to ℚ[x]: content and primitive part, monic form, the
//! integer form used by root isolation, and the Euclidean gcd.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::UPoly;
use crate::domain::Q;

impl UPoly<Q> {
    /// The polynomial with these integer coefficients (ascending).
    pub fn from_ints(coeffs: &[i64]) -> Self {
        Self::new(coeffs.iter().map(|&c| Q::from_integer(c.into())).collect())
    }

    /// The polynomial with these big-integer coefficients (ascending).
    pub fn from_bigints(coeffs: &[BigInt]) -> Self {
        Self::new(coeffs.iter().map(|c| Q::from_integer(c.clone())).collect())
    }

    /// The content: the positive rational `c` with `self = c · primitive`, where
    /// the primitive part has coprime integer coefficients and a positive
    /// leading coefficient, up to the sign carried by `c` (so `c` has the sign
    /// of the leading coefficient). Zero for the zero polynomial.
    ///
    /// ```
    /// use aeropoly::{domain::int, poly::UPoly};
    /// let f = UPoly::from_ints(&[6, -36, 36, -8]);
    /// assert_eq!(f.content(), int(-2));
    /// assert_eq!(f.primitive_ints(), vec![(-3).into(), 18.into(), (-18).into(), 4.into()]);
    /// ```
    pub fn content(&self) -> Q {
        if self.is_zero() {
            return Q::zero();
        }
        let mut num = BigInt::zero();
        let mut den = BigInt::one();
        for c in self.coeffs() {
            num = num.gcd(c.numer());
            den = den.lcm(c.denom());
        }
        let c = Q::new(num, den);
        if self.lead().is_negative() { -c } else { c }
    }

    /// The primitive part `self / content`: coprime integer coefficients,
    /// positive leading coefficient.
    pub fn primitive(&self) -> Self {
        if self.is_zero() {
            return Self::zero();
        }
        let c = self.content();
        self.map(|a| a / &c)
    }

    /// The primitive part's coefficients as integers (ascending).
    pub fn primitive_ints(&self) -> Vec<BigInt> {
        self.primitive().coeffs().iter().map(|c| c.numer().clone()).collect()
    }

    /// The monic associate (leading coefficient 1); zero stays zero.
    pub fn monic(&self) -> Self {
        if self.is_zero() {
            return Self::zero();
        }
        let l = self.lead();
        self.map(|a| a / &l)
    }

    /// The monic greatest common divisor (zero only if both are zero), by
    /// Euclid's algorithm on primitive parts to keep coefficients small.
    ///
    /// ```
    /// use aeropoly::poly::UPoly;
    /// let a = UPoly::from_ints(&[-1, 0, 1]); // x² − 1
    /// let b = UPoly::from_ints(&[1, 2, 1]); // (x + 1)²
    /// assert_eq!(a.gcd(&b), UPoly::from_ints(&[1, 1]));
    /// ```
    pub fn gcd(&self, other: &Self) -> Self {
        let mut a = self.primitive();
        let mut b = other.primitive();
        while !b.is_zero() {
            let (_, r) = a.div_rem(&b).expect("divisor is non-zero over a field");
            a = b;
            b = r.primitive();
        }
        a.monic()
    }

    /// Whether every coefficient is an integer.
    pub fn is_integral(&self) -> bool {
        self.coeffs().iter().all(|c| c.is_integer())
    }

    /// `self(-x)`.
    pub fn reflect(&self) -> Self {
        Self::new(
            self.coeffs()
                .iter()
                .enumerate()
                .map(|(i, c)| if i % 2 == 1 { -c } else { c.clone() })
                .collect(),
        )
    }

    /// The number of leading zero coefficients, i.e. the multiplicity of the
    /// root x = 0 (`None` for the zero polynomial).
    pub fn zero_root_multiplicity(&self) -> Option<usize> {
        self.coeffs().iter().position(|c| !c.is_zero())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::rat;

    #[test]
    fn content_and_primitive_multiply_back() {
        let f = UPoly::new(vec![rat(9, 10), rat(-27, 10), rat(4, 10)]);
        let c = f.content();
        assert_eq!(c, rat(1, 10));
        assert_eq!(f.primitive().scale(&c), f);
        assert_eq!(f.primitive_ints(), vec![9.into(), (-27).into(), 4.into()]);
    }

    #[test]
    fn gcd_of_coprime_is_one() {
        let a = UPoly::from_ints(&[6, -7, 1]);
        let b = UPoly::from_ints(&[1, -3, 1]);
        assert_eq!(a.gcd(&b), UPoly::from_ints(&[1]));
        assert_eq!(a.gcd(&UPoly::zero()), a.monic());
    }
}
