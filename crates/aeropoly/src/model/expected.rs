//! Printed reference results (`[expected]`): the characteristic polynomial,
//! real roots, divergence and per-output numerators and reversals as a
//! textbook printed them, each number with the decimals it was printed with.

use toml_edit::{Item, Value};

use super::error::{ModelError, ModelErrorKind};
use super::expr::{Scope, closest};
use super::keys::{Section, Ty, key};
use super::model::{Expected, ExpectedOutput, PrintedNumber};
use super::read::{Reader, type_name};
use crate::domain::parse_rational;
use crate::poly::MPoly;

/// The `[expected]` table.
pub(crate) const EXPECTED: Section = Section {
    name: "expected",
    written: "[expected]",
    doc: "Printed reference results to check against.",
    keys: &[
        key("characteristic", Ty::Text, "Δ as printed: an expression."),
        key("real_roots", Ty::Constants, "The real roots as printed, ascending."),
        key("divergence", Ty::Constant, "The divergence value as printed."),
        key("outputs", Ty::Named("expected_output"), "Per output, printed results."),
    ],
};
/// An `[expected.outputs.NAME]` table.
pub(crate) const EXPECTED_OUTPUT: Section = Section {
    name: "expected_output",
    written: "[expected.outputs.NAME]",
    doc: "Printed results for one output.",
    keys: &[
        key("numerator", Ty::Text, "The numerator as printed: an expression."),
        key("reversal", Ty::Constant, "The reversal value as printed."),
    ],
};

/// A printed number given as any TOML item: a table or array is a located error.
fn printed_item(r: &Reader, item: &Item, entry: &str) -> Result<PrintedNumber, ModelError> {
    match item {
        Item::Value(v) => printed(r, v, entry),
        other => Err(r.err(
            ModelErrorKind::WrongType {
                expected: "a number",
                found: type_name(other),
            },
            entry,
            other.span(),
        )),
    }
}

fn printed(r: &Reader, v: &Value, entry: &str) -> Result<PrintedNumber, ModelError> {
    let text = match v {
        Value::Integer(_) | Value::Float(_) => v.span().map(|s| r.src[s].trim().to_string()).unwrap_or_default(),
        Value::String(s) => s.value().trim().to_string(),
        other => {
            return Err(r.err(
                ModelErrorKind::WrongType {
                    expected: "a number",
                    found: other.type_name().into(),
                },
                entry,
                other.span(),
            ));
        }
    };
    let value = parse_rational(&text).map_err(|e| r.err(ModelErrorKind::Number(e), entry, v.span()))?;
    let (mantissa, exponent) = text.split_once(['e', 'E']).unwrap_or((&text, "0"));
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len() as i64);
    let exponent: i64 = exponent.trim_start_matches('+').parse().unwrap_or(0);
    let decimals = (fraction - exponent).clamp(-10_000, 10_000) as i32;
    Ok(PrintedNumber { text, value, decimals })
}

fn printed_poly(r: &Reader, item: &Item, entry: &str, scope: &dyn Scope) -> Result<(String, MPoly), ModelError> {
    let text = r.string(item, entry)?;
    match item {
        Item::Value(v) => Ok((text, r.scalar(v, entry, scope)?)),
        _ => unreachable!("checked to be a string"),
    }
}

pub(crate) fn read_expected(
    r: &Reader,
    item: &Item,
    scope: &dyn Scope,
    outputs: &[String],
) -> Result<Expected, ModelError> {
    let table = r.table(item, "expected")?;
    r.check_keys(table, &EXPECTED, "expected.")?;
    let mut e = Expected::default();
    if let Some(c) = table.get("characteristic") {
        e.characteristic = Some(printed_poly(r, c, "expected.characteristic", scope)?);
    }
    if let Some(roots) = table.get("real_roots") {
        let arr = roots.as_array().ok_or_else(|| {
            r.err(
                ModelErrorKind::WrongType {
                    expected: "an array of numbers",
                    found: type_name(roots),
                },
                "expected.real_roots",
                roots.span(),
            )
        })?;
        e.real_roots = Some(
            arr.iter()
                .map(|v| printed(r, v, "expected.real_roots"))
                .collect::<Result<_, _>>()?,
        );
    }
    if let Some(v) = table.get("divergence") {
        e.divergence = Some(printed_item(r, v, "expected.divergence")?);
    }
    if let Some(o) = table.get("outputs") {
        let t = r.table(o, "expected.outputs")?;
        for (name, spec) in t.iter() {
            let entry = format!("expected.outputs.{name}");
            if !outputs.iter().any(|x| x == name) {
                return Err(r.err(
                    ModelErrorKind::UnknownReference {
                        what: "output",
                        name: name.to_string(),
                        suggestion: closest(name, outputs),
                    },
                    entry,
                    t.key(name).and_then(|k| k.span()),
                ));
            }
            let st = r.table(spec, &entry)?;
            r.check_keys(st, &EXPECTED_OUTPUT, &format!("{entry}."))?;
            let numerator = st
                .get("numerator")
                .map(|x| printed_poly(r, x, &format!("{entry}.numerator"), scope))
                .transpose()?;
            let reversal = st
                .get("reversal")
                .map(|v| printed_item(r, v, &format!("{entry}.reversal")))
                .transpose()?;
            e.outputs.push(ExpectedOutput {
                name: name.to_string(),
                numerator,
                reversal,
            });
        }
    }
    Ok(e)
}
