//! The closed-form and critical-value sections of the text report, from
//! [`SymbolicAnalysis`](crate::analysis::SymbolicAnalysis).

use std::fmt::Write;

use super::format::{fmt_f, root_text};
use crate::analysis::{Analysis, CertifiedRoot, ClosedForm, Merged, to_param};
use crate::model::Model;
use crate::poly::Symbols;

/// The merged roots at a critical value as a phrase: ", merged root q̄ = …".
fn merged_text(merged: &Merged, var: &str) -> String {
    match merged {
        Merged::Roots(rs) if rs.is_empty() => ", the merged roots are not real".to_string(),
        Merged::Roots(rs) => {
            let list: Vec<String> = rs
                .iter()
                .map(|m| {
                    let mut c = CertifiedRoot::from_real(&m.root);
                    c.multiplicity = m.multiplicity;
                    root_text(&c)
                })
                .collect();
            format!(
                ", merged root{} {var} = {}",
                if rs.len() > 1 { "s" } else { "" },
                list.join(", ")
            )
        }
        Merged::Uncertified(why) => format!(", merged root not certified ({why})"),
    }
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
    // π stays a symbol in Δ and its closed form when the model has it.
    let (delta, delta_syms) = a.shown_characteristic(syms);
    let (delta_closed, closed_syms) = a.shown_closed_form(syms);
    let mut o = String::new();
    if delta.degree() == Some(0) && !delta.is_zero() {
        let _ = writeln!(
            o,
            "Closed form:\n  Δ = {} does not depend on {var}: no root",
            delta_closed.filter(|cf| cf.factorization.is_informative()).map_or_else(
                || delta.to_text(var, delta_syms),
                |cf| cf.factorization.to_text(var, closed_syms)
            )
        );
    } else if let Some(cf) = delta_closed
        && (cf.factorization.is_informative() || !cf.roots.is_empty())
    {
        let _ = writeln!(
            o,
            "Closed form{}:",
            if cf.complete { "" } else { " (factors of degree ≤ 2)" }
        );
        closed_form_lines(&mut o, "Δ", cf, var, closed_syms);
    }
    for (name, cf) in &s.outputs {
        let (cf, cf_syms) = a.shown_output_closed_form(name, cf, syms);
        if cf.factorization.is_informative() || !cf.roots.is_empty() {
            let _ = writeln!(o, "  output `{name}`:");
            closed_form_lines(&mut o, "N", cf, var, cf_syms);
        }
    }
    if !s.critical.is_empty() {
        let p = &s.critical[0].parameter;
        let _ = writeln!(o, "Critical values of {p}:");
        let psyms = Symbols::default();
        for c in &s.critical {
            let pp = to_param(&c.polynomial);
            let plain = pp.to_text(p, &psyms);
            let factored = c
                .closed_form
                .as_ref()
                .filter(|_| c.polynomial.degree() >= Some(1))
                .map(|cf| cf.factorization.to_text(p, &psyms))
                .filter(|f| *f != plain && *f != format!("({plain})"))
                .map(|f| format!(" = {f}"))
                .unwrap_or_default();
            if c.polynomial.is_zero() {
                let always = match c.kind {
                    crate::analysis::CriticalKind::Merge => "Δ has a multiple root for every",
                    crate::analysis::CriticalKind::Leading => "the degree drops for every",
                    crate::analysis::CriticalKind::Constant => "a root sits at the origin for every",
                };
                let _ = writeln!(o, "  {} — identically zero: {always} {p}", c.kind.describe());
                continue;
            }
            let _ = writeln!(o, "  {} — {plain}{factored}", c.kind.describe());
            if c.polynomial.degree() == Some(0) {
                let _ = writeln!(o, "    never zero");
            } else if c.values.is_empty() {
                let _ = writeln!(o, "    no real {p}");
            }
            for v in &c.values {
                let angle = v
                    .angle_deg
                    .map(|d| format!(", angle atan({p}) = {}°", fmt_f(d)))
                    .unwrap_or_default();
                let q = v.merged.as_ref().map(|m| merged_text(m, var)).unwrap_or_default();
                let _ = writeln!(o, "    {p} = {}{angle}{q}", root_text(&v.root));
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
