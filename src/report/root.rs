//! The one JSON shape of a real root, wherever a report lists one: the value
//! rounded from the bracket, the exact rational bracket that proves it, the
//! exact value when rational, and the multiplicity.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::algo::RealRoot;
use crate::analysis::CertifiedRoot;
use crate::domain::{Q, format_rational};

/// A float as the reports hold it: `None` (JSON `null`) when not finite.
pub fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// An exact bracket `[lo, hi]` as strings (`lo = hi` when the root is exact).
pub fn bracket(lo: &Q, hi: &Q) -> [String; 2] {
    [format_rational(lo), format_rational(hi)]
}

/// A certified real root: `value` (rounded from the bracket), `bracket`
/// `[lo, hi]` (exact rationals, lo ≤ root ≤ hi), `exact` (the rational root
/// or null) and `multiplicity`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RootReport {
    /// The root, correctly rounded from its bracket.
    pub value: Option<f64>,
    /// Exact rationals lo ≤ root ≤ hi; lo = hi when the root is rational.
    pub bracket: [String; 2],
    /// The root when it is rational.
    pub exact: Option<String>,
    /// Multiplicity as a root of its polynomial.
    pub multiplicity: usize,
}

impl RootReport {
    /// The report of a certified root.
    pub fn new(r: &CertifiedRoot) -> Self {
        // Null beyond the f64 range, and for a non-zero root that would
        // round to 0 or a subnormal: the bracket is the number then.
        let zero = r.exact.as_ref().is_some_and(num_traits::Zero::is_zero);
        let representable = r.value.is_finite() && (r.value.abs() >= f64::MIN_POSITIVE || zero);
        RootReport {
            value: representable.then_some(r.value),
            bracket: bracket(&r.lo, &r.hi),
            exact: r.exact.as_ref().map(format_rational),
            multiplicity: r.multiplicity,
        }
    }

    /// The report of an isolated root with this multiplicity.
    pub fn of_real(r: &RealRoot, multiplicity: usize) -> Self {
        let mut c = CertifiedRoot::from_real(r);
        c.multiplicity = multiplicity;
        Self::new(&c)
    }

    /// The reports of a list of roots.
    pub fn list(rs: &[CertifiedRoot]) -> Vec<Self> {
        rs.iter().map(Self::new).collect()
    }
}

/// The certified root that a report's fields describe, read back from their
/// exact strings (`None` if one does not parse): renderers that take a
/// [`CertifiedRoot`] can then read the typed report.
pub fn certified_from(
    value: Option<f64>,
    bracket: &[String; 2],
    exact: Option<&str>,
    multiplicity: usize,
) -> Option<CertifiedRoot> {
    let q = |s: &str| crate::domain::parse_rational(s).ok();
    Some(CertifiedRoot {
        value: value.unwrap_or(f64::NAN),
        lo: q(&bracket[0])?,
        hi: q(&bracket[1])?,
        exact: match exact {
            Some(x) => Some(q(x)?),
            None => None,
        },
        multiplicity,
    })
}

impl RootReport {
    /// This root as a [`CertifiedRoot`] again.
    pub fn certified(&self) -> Option<CertifiedRoot> {
        certified_from(self.value, &self.bracket, self.exact.as_deref(), self.multiplicity)
    }
}
