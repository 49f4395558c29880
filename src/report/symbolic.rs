//! The closed-form and critical-value sections of the reports, from
//! [`SymbolicAnalysis`](crate::analysis::SymbolicAnalysis).

use std::fmt::Write;

use serde_json::{Map, Value, json};

use super::coefficient_strings;
use super::text::fmt_f;
use crate::analysis::{Analysis, ClosedForm, to_param};
use crate::domain::format_rational;
use crate::model::Model;
use crate::poly::Symbols;

fn float(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

fn closed_form_lines(o: &mut String, label: &str, cf: &ClosedForm, var: &str, syms: &Symbols) {
    if cf.factorization.is_informative() {
        let _ = writeln!(o, "  {label} = {}", cf.factorization.to_text(var, syms));
    }
    for r in cf.roots_text(var, syms) {
        let _ = writeln!(o, "    {r}");
    }
}

/// The text section (empty when there is nothing to add).
pub fn text(model: &Model, a: &Analysis) -> String {
    let syms = &model.symbols;
    let var = model.variable.as_str();
    let s = &a.symbolic;
    let mut o = String::new();
    if let Some(cf) = &s.characteristic
        && (cf.factorization.is_informative() || !cf.roots.is_empty())
    {
        let _ = writeln!(
            o,
            "Closed form{}:",
            if cf.complete { "" } else { " (factors of degree ≤ 2)" }
        );
        closed_form_lines(&mut o, "Δ", cf, var, syms);
    }
    for (name, cf) in &s.outputs {
        if cf.factorization.is_informative() || !cf.roots.is_empty() {
            let _ = writeln!(o, "  output `{name}`:");
            closed_form_lines(&mut o, "N", cf, var, syms);
        }
    }
    if !s.critical.is_empty() {
        let p = &s.critical[0].parameter;
        let _ = writeln!(o, "Critical values of {p}:");
        let psyms = Symbols::default();
        for c in &s.critical {
            let pp = to_param(&c.polynomial);
            let factored = c
                .closed_form
                .as_ref()
                .filter(|cf| {
                    let unit = cf.factorization.unit.clone();
                    cf.factorization.is_informative() || (unit.clone() * unit) != num_traits::One::one()
                })
                .map(|cf| format!(" = {}", cf.factorization.to_text(p, &psyms)))
                .unwrap_or_default();
            let _ = writeln!(o, "  {} — {}{factored}", c.kind.describe(), pp.to_text(p, &psyms));
            if c.values.is_empty() {
                let _ = writeln!(o, "    no real {p}");
            }
            for v in &c.values {
                let exact = v
                    .root
                    .exact
                    .as_ref()
                    .filter(|x| !x.is_integer())
                    .map(|x| format!(" (= {})", format_rational(x)))
                    .unwrap_or_default();
                let angle = v
                    .angle_deg
                    .map(|d| format!(", angle atan({p}) = {}°", fmt_f(d)))
                    .unwrap_or_default();
                let q = match (c.kind, v.qbar) {
                    (crate::analysis::CriticalKind::Merge, Some(q)) => format!(", merged root {var} = {}", fmt_f(q)),
                    (crate::analysis::CriticalKind::Merge, None) => ", merged root not real".to_string(),
                    _ => String::new(),
                };
                let _ = writeln!(o, "    {p} = {}{exact}{angle}{q}", fmt_f(v.root.value));
            }
            if let Some(cf) = &c.closed_form
                && c.polynomial.degree() == Some(2)
                && cf
                    .roots
                    .iter()
                    .any(|r| matches!(r.expr, crate::analysis::RootExpr::Quadratic { .. }))
            {
                for r in cf.roots_text(p, &psyms) {
                    let _ = writeln!(o, "    closed form: {r}");
                }
            }
        }
    }
    if !o.is_empty() {
        o.push('\n');
    }
    o
}

fn closed_form_json(cf: &ClosedForm, var: &str, syms: &Symbols) -> Value {
    json!({
        "factored": cf.factorization.to_text(var, syms),
        "factored_latex": cf.factorization.to_latex(var, syms),
        "roots": cf.roots_text(var, syms),
        "roots_latex": cf.roots_latex(var, syms),
        "complete": cf.complete,
    })
}

/// The JSON keys `closed_form` and `critical`.
pub fn json(model: &Model, a: &Analysis) -> (Value, Value) {
    let syms = &model.symbols;
    let var = model.variable.as_str();
    let s = &a.symbolic;
    let mut outputs = Map::new();
    for (name, cf) in &s.outputs {
        outputs.insert(name.clone(), closed_form_json(cf, var, syms));
    }
    let closed = json!({
        "characteristic": s.characteristic.as_ref().map(|cf| closed_form_json(cf, var, syms)),
        "outputs": outputs,
    });
    let psyms = Symbols::default();
    let critical = s
        .critical
        .iter()
        .map(|c| {
            let pp = to_param(&c.polynomial);
            let mut m = Map::new();
            m.insert("parameter".into(), json!(c.parameter));
            m.insert("kind".into(), json!(c.kind.name()));
            m.insert("polynomial".into(), json!(coefficient_strings(&pp, &psyms)));
            m.insert("text".into(), json!(pp.to_text(&c.parameter, &psyms)));
            m.insert(
                "factored".into(),
                c.closed_form
                    .as_ref()
                    .map_or(Value::Null, |cf| json!(cf.factorization.to_text(&c.parameter, &psyms))),
            );
            m.insert(
                "values".into(),
                Value::Array(c.values.iter().map(|v| float(v.root.value)).collect()),
            );
            m.insert(
                "brackets".into(),
                Value::Array(
                    c.values
                        .iter()
                        .map(|v| json!([format_rational(&v.root.lo), format_rational(&v.root.hi)]))
                        .collect(),
                ),
            );
            m.insert(
                "qbar".into(),
                Value::Array(c.values.iter().map(|v| v.qbar.map_or(Value::Null, float)).collect()),
            );
            if c.values.iter().any(|v| v.angle_deg.is_some()) {
                m.insert(
                    "angle_deg".into(),
                    Value::Array(
                        c.values
                            .iter()
                            .map(|v| v.angle_deg.map_or(Value::Null, float))
                            .collect(),
                    ),
                );
            }
            Value::Object(m)
        })
        .collect();
    (closed, Value::Array(critical))
}
