//! The [`Ring`] trait: the operations the generic algorithms (Bareiss
//! elimination, polynomial arithmetic) need from a coefficient domain.
//!
//! Every ring here is an integral domain with *exact division*: `a.exact_div(b)`
//! returns `Some(c)` with `c·b = a` when such a `c` exists in the ring, which is
//! what fraction-free elimination (Bareiss 1968) relies on.

use std::fmt::Debug;

use num_traits::{One, Zero};

use super::Q;

/// An integral domain with exact division, used as the coefficient domain of
/// polynomials and the entry domain of matrices.
///
/// ```
/// use aeropoly::domain::{Ring, rat};
/// let a = rat(3, 4);
/// assert_eq!(a.mul(&rat(4, 3)), rat(1, 1));
/// assert_eq!(rat(1, 2).exact_div(&rat(1, 4)), Some(rat(2, 1)));
/// ```
pub trait Ring: Clone + PartialEq + Debug {
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// Whether this is the additive identity.
    fn is_zero(&self) -> bool;
    /// `self + other`.
    fn add(&self, other: &Self) -> Self;
    /// `self - other`.
    fn sub(&self, other: &Self) -> Self;
    /// `self · other`.
    fn mul(&self, other: &Self) -> Self;
    /// `-self`.
    fn neg(&self) -> Self;
    /// The exact quotient `self / divisor`, or `None` when the divisor is zero
    /// or does not divide `self` in this ring.
    fn exact_div(&self, divisor: &Self) -> Option<Self>;
    /// The image of a rational constant (every ring here is a ℚ-algebra).
    fn from_rational(q: &Q) -> Self;
    /// Whether this is the multiplicative identity.
    fn is_one(&self) -> bool {
        *self == Self::one()
    }
}

impl Ring for Q {
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        One::one()
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn add(&self, other: &Self) -> Self {
        self + other
    }
    fn sub(&self, other: &Self) -> Self {
        self - other
    }
    fn mul(&self, other: &Self) -> Self {
        self * other
    }
    fn neg(&self) -> Self {
        -self
    }
    fn exact_div(&self, divisor: &Self) -> Option<Self> {
        if Zero::is_zero(divisor) {
            None
        } else {
            Some(self / divisor)
        }
    }
    fn from_rational(q: &Q) -> Self {
        q.clone()
    }
}
