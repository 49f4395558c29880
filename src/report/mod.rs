//! Reports: the analysis written for people (text) and for programs (JSON).
//! Reports build strings; only the CLI writes them anywhere.

pub mod derivation;
pub mod format;
pub mod json;
pub mod latex;
pub mod markdown;
pub mod physics;
pub mod symbolic;
pub mod text;

use num_traits::Zero;
use serde_json::{Value, json};

use crate::analysis::{CertifiedRoot, ParamPoly};
use crate::domain::{Q, format_rational};
use crate::poly::{MPoly, Symbols, UPoly};

/// Each coefficient of a polynomial in q̄ as an exact string, ascending:
/// `"-7"`, `"9/10"`, or with free symbols `"10*t - 3"`.
pub fn coefficient_strings(p: &ParamPoly, symbols: &Symbols) -> Vec<String> {
    p.coeffs()
        .iter()
        .map(|c| match c.as_constant() {
            Some(q) => format_rational(&q),
            None => c.to_text(symbols),
        })
        .collect()
}

/// The rational content `c` and primitive part `P` with `p = c·P`: `P` has
/// coprime integer coefficients (over every term of every coefficient) and a
/// positive leading numeric coefficient.
pub fn primitive(p: &ParamPoly) -> (Q, ParamPoly) {
    if p.is_zero() {
        return (Q::zero(), ParamPoly::zero());
    }
    crate::analysis::unit_and_primitive(p)
}

/// Plain text of a polynomial in the variable.
pub fn poly_text(p: &ParamPoly, var: &str, symbols: &Symbols) -> String {
    p.to_text(var, symbols)
}

/// A polynomial with rational coefficients as a [`ParamPoly`].
pub fn param(p: &UPoly<Q>) -> ParamPoly {
    p.map(|c| MPoly::constant(c.clone()))
}

/// A float as a JSON number (`null` when not finite).
pub fn json_float(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

/// Every real root in the JSON report has this shape: `value` (rounded from
/// the bracket), `bracket` `[lo, hi]` (exact rationals, lo = hi when exact),
/// `exact` (the rational root or null) and `multiplicity`.
pub fn root_json(r: &CertifiedRoot) -> Value {
    json!({
        "value": json_float(r.value),
        "bracket": [format_rational(&r.lo), format_rational(&r.hi)],
        "exact": r.exact.as_ref().map(format_rational),
        "multiplicity": r.multiplicity,
    })
}

/// A list of roots in the JSON shape of [`root_json`].
pub fn roots_json(rs: &[CertifiedRoot]) -> Value {
    Value::Array(rs.iter().map(root_json).collect())
}
