//! The `[flap]` section: thin-aerofoil flap coefficients as model parameters.
//!
//! ```toml
//! [flap]
//! E = 0.2        # flap-to-chord ratio, 0 < E ≤ 1
//! digits = 6     # significant digits kept (default 6)
//! ```
//!
//! defines the parameters `cl_delta` = c_lδ/c_lα and `cm_delta` = c_mδ/c_lα
//! (see [`flap_coefficients`]) ahead of `[parameters]`, so expressions can use
//! them. They involve acos and √, which are irrational: they are computed in
//! `f64` and rounded to `digits` significant digits as exact decimals, and the
//! analysis is exact *for those rounded values* (the report's numbers carry
//! that rounding, about 10^−digits relative).

use toml_edit::{Item, Table, Value};

use super::error::{ModelError, ModelErrorKind};
use super::keys::{Section, Ty, key, required};
use super::read::{err, invalid, number, section};
use crate::domain::{Q, format_rational, int, parse_rational};
use crate::numeric::q_to_f64;

/// The `[flap]` table.
pub(crate) const FLAP: Section = Section {
    name: "flap",
    written: "[flap]",
    doc: "Thin-aerofoil flap coefficients as the parameters cl_delta, cm_delta.",
    keys: &[
        required("E", Ty::Constant, "Flap-to-chord ratio, 0 < E ≤ 1."),
        key(
            "digits",
            Ty::Count,
            "Significant digits of the coefficients (1 to 15, default 6).",
        ),
    ],
};

/// The parameter names `[flap]` defines.
pub const FLAP_PARAMETERS: [&str; 2] = ["cl_delta", "cm_delta"];

/// (c_lδ/c_lα, c_mδ/c_lα) = ((acos(1 − 2E) + 2√(E(1 − E)))/π, −(1 − E)√(E(1 − E))/π),
/// thin-aerofoil theory for a plain flap of chord ratio E (docs/physics.md).
///
/// ```
/// let (cl, cm) = aeropoly::model::flap_coefficients(0.2);
/// assert!((cl - 0.549_815).abs() < 1e-6 && (cm + 0.101_859).abs() < 1e-6);
/// ```
pub fn flap_coefficients(e: f64) -> (f64, f64) {
    let s = (e * (1.0 - e)).sqrt();
    let pi = std::f64::consts::PI;
    // acos(1 − 2E) = 2·asin(√E): the left side cancels for small E (1 − 2E
    // rounds to 1 and E's digits are lost), the right side does not.
    ((2.0 * e.sqrt().asin() + 2.0 * s) / pi, -(1.0 - e) * s / pi)
}

/// `x` rounded to `digits` significant digits, as an exact decimal.
pub fn rounded_decimal(x: f64, digits: usize) -> Option<Q> {
    if !x.is_finite() {
        return None;
    }
    parse_rational(&format!("{:.*e}", digits.max(1) - 1, x)).ok()
}

/// Reads `[flap]` if present and, if so, returns a copy of `top` with the
/// flap parameters put first in `[parameters]`.
pub fn expand_flap(top: &Table, src: &str) -> Result<Option<Table>, ModelError> {
    let Some((item, table)) = section(top, src, &FLAP)? else {
        return Ok(None);
    };
    let e_item = table
        .get("E")
        .ok_or_else(|| err(src, ModelErrorKind::MissingKey("E"), "flap", Some(item)))?;
    let e = number(src, e_item, "flap.E")?;
    if e <= int(0) || e > int(1) {
        return Err(invalid(src, "`E` must be in (0, 1]".into(), "flap.E", e_item));
    }
    let digits = match table.get("digits") {
        None => 6,
        Some(i) => match i.as_integer() {
            Some(d) if (1..=15).contains(&d) => d as usize,
            _ => {
                return Err(invalid(
                    src,
                    "`digits` must be an integer from 1 to 15".into(),
                    "flap.digits",
                    i,
                ));
            }
        },
    };
    let (cl, cm) = flap_coefficients(q_to_f64(&e));
    let values = [cl, cm].map(|x| rounded_decimal(x, digits).unwrap_or_else(|| int(0)));

    let mut params = Table::new();
    for (name, v) in FLAP_PARAMETERS.iter().zip(&values) {
        params.insert(name, Item::Value(Value::from(format_rational(v))));
    }
    if let Some(p) = top.get("parameters") {
        let Some(existing) = p.as_table() else {
            return Err(invalid(
                src,
                "with [flap], write the parameters as a [parameters] table".into(),
                "parameters",
                p,
            ));
        };
        for (key, value) in existing.iter() {
            if FLAP_PARAMETERS.contains(&key) {
                return Err(ModelError::at(
                    src,
                    ModelErrorKind::DuplicateName {
                        name: key.to_string(),
                        previous: "a flap parameter (from [flap])",
                    },
                    format!("parameters.{key}"),
                    existing.key(key).and_then(|k| k.span()),
                ));
            }
            let k = existing.key(key).cloned().unwrap_or_else(|| toml_edit::Key::new(key));
            params.insert_formatted(&k, value.clone());
        }
    }
    let mut out = top.clone();
    out.insert("parameters", Item::Table(params));
    Ok(Some(out))
}
