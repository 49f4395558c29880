//! A matrix entry or load as read: a fraction N/D of polynomials whose
//! denominator is absent (1) unless the entry divides by free symbols or
//! parameters. Keeping the common D = 1 as `None` means the loader builds and
//! compares no polynomial 1 per entry.

use crate::poly::{MPoly, gcd, reduce_fraction};

/// N/D with `den == None` meaning D = 1; a present `den` is normalised
/// (coprime integer coefficients, positive leading term) and never 1.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Frac {
    /// The numerator N.
    pub num: MPoly,
    /// The denominator D, `None` for 1.
    pub den: Option<MPoly>,
}

impl Frac {
    /// The polynomial `p` as a fraction p/1.
    pub fn poly(num: MPoly) -> Frac {
        Frac { num, den: None }
    }

    /// 0/1.
    pub fn zero() -> Frac {
        Frac::poly(MPoly::zero())
    }

    /// N/D in lowest terms, D normalised (D must not be zero).
    pub fn reduced(num: &MPoly, den: &MPoly) -> Frac {
        let (num, den) = reduce_fraction(num, den).expect("a non-zero denominator");
        Frac::from_pair(num, den)
    }

    /// A normalised pair (N, D), D = 1 becoming `None`.
    pub fn from_pair(num: MPoly, den: MPoly) -> Frac {
        let den = (!is_one(&den)).then_some(den);
        Frac { num, den }
    }

    /// The pair (N, D) with D = 1 written out.
    pub fn into_pair(self) -> (MPoly, MPoly) {
        (self.num, self.den.unwrap_or_else(one))
    }

    /// D, building the polynomial 1 when it is absent.
    pub fn den_or_one(&self) -> MPoly {
        self.den.clone().unwrap_or_else(one)
    }

    /// −N/D.
    pub fn neg(self) -> Frac {
        Frac {
            num: self.num.neg(),
            den: self.den,
        }
    }

    /// The sum, in lowest terms when the denominators differ.
    pub fn add(&self, other: &Frac) -> Frac {
        if self.num.is_zero() {
            return other.clone();
        }
        if other.num.is_zero() {
            return self.clone();
        }
        if self.den == other.den {
            return Frac {
                num: self.num.add(&other.num),
                den: self.den.clone(),
            };
        }
        let (a, b) = (self.den_or_one(), other.den_or_one());
        let n = self.num.mul(&b).add(&other.num.mul(&a));
        Frac::reduced(&n, &a.mul(&b))
    }
}

/// The polynomial 1.
pub(crate) fn one() -> MPoly {
    MPoly::constant(crate::domain::int(1))
}

/// Whether `p` is the constant 1, without building the polynomial 1.
fn is_one(p: &MPoly) -> bool {
    p.len() == 1 && p.as_constant().is_some_and(|c| num_traits::One::is_one(&c))
}

/// The least common multiple of two denominators (`None` = 1).
pub(crate) fn lcm(a: Option<MPoly>, b: Option<&MPoly>) -> Option<MPoly> {
    match (a, b) {
        (a, None) => a,
        (None, Some(b)) => Some(b.clone()),
        (Some(a), Some(b)) if a == *b => Some(a),
        (Some(a), Some(b)) => Some(a.mul(&b.exact_div(&gcd(&a, b)).expect("the gcd divides"))),
    }
}
