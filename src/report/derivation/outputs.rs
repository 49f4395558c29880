//! The derivation's sections after the roots: the responses x = adj K·F/Δ
//! per input, each output's numerator, effectiveness, real roots and
//! reversal, and the crossovers between outputs.

use num_traits::One;

use super::blocks::{Block, Context, Inline, MAX_PRINTED, m, t};
use crate::analysis::{CertifiedRoot, ParamPoly};
use crate::domain::Q;
use crate::report::format::{WRAP, latex_certified, over_delta, paren};

/// One section per input: each dof's response over Δ (for large models a
/// note that the JSON report has them, since they would fill pages).
pub(super) fn responses(cx: &Context) -> Vec<Block> {
    let a = cx.analysis;
    let mut b = Vec::new();
    if !cx.small && !a.responses.is_empty() {
        b.push(Block::Heading(1, "Responses".into()));
        b.push(Block::Para(vec![t(format!(
            "The {} response numerators are not printed for more than {MAX_PRINTED} dofs; --format json has them.",
            a.responses.len() * cx.n
        ))]));
    }
    for (i, (input, _)) in a.responses.iter().enumerate().filter(|_| cx.small) {
        b.push(Block::Heading(1, format!("Response to input {input}")));
        b.push(Block::Para(vec![
            t("Per unit input, "),
            m(format!(
                "x = \\operatorname{{adj}} K({v})\\, F / \\Delta({v})",
                v = cx.v
            )),
            t(":"),
        ]));
        let lines = cx
            .dofs_tex
            .iter()
            .zip(a.shown_response(i))
            .map(|(d, p)| format!("{d} &= {}", over_delta(p, cx.var, cx.syms)))
            .collect();
        b.push(Block::Display(lines));
    }
    b
}

/// One section per output: N, y = N/Δ, the effectiveness y/y_rigid, the
/// real roots of N and the reversal pressure.
pub(super) fn outputs(cx: &Context) -> Vec<Block> {
    let (syms, var, v) = (cx.syms, cx.var, &cx.v);
    let mut b = Vec::new();
    for (i, o) in cx.analysis.outputs.iter().enumerate() {
        let (numerator, rigid) = cx.analysis.shown_output(i);
        b.push(Block::Heading(1, format!("Output {} (input {})", o.name, o.input)));
        let mut lines = vec![format!("N({v}) &= {}", numerator.to_latex(var, syms))];
        let y = format!("\\mathrm{{{}}}", o.name.replace('_', "\\_"));
        lines.push(format!(
            "{y} &= \\frac{{N}}{{\\Delta}},\\qquad {y}_{{\\text{{rigid}}}} = {}",
            rigid.to_latex(var, syms)
        ));
        if !rigid.is_zero() {
            let ratio = constant_of(rigid).map(|c| numerator.map(|x| x.scale(&(Q::one() / &c))));
            let eff = match ratio {
                Some(rn) => over_delta(&rn, var, syms),
                None => format!("\\frac{{N}}{{{}\\,\\Delta}}", paren(&rigid.to_latex(var, syms))),
            };
            // A fraction cannot be broken across lines: past the wrap width, N above must do.
            let eff = if eff.len() <= WRAP {
                format!(" = {eff}")
            } else {
                String::new()
            };
            lines.push(format!(
                "\\frac{{{y}}}{{{y}_{{\\text{{rigid}}}}}} &= \\frac{{N}}{{{y}_{{\\text{{rigid}}}}\\,\\Delta}}{eff}"
            ));
        }
        b.push(Block::Display(lines));
        if let Some(rs) = &o.real_roots {
            let mut p = vec![t("Real roots of N: ")];
            p.extend(roots_inline(rs));
            b.push(Block::Para(p));
            b.push(Block::Para(match &o.reversal {
                Some(r) => vec![
                    t("Reversal (lowest positive root of N): "),
                    m(latex_certified(Some(&format!("{v}_R")), r, rs)),
                    t("."),
                ],
                None => vec![t("No reversal: N has no positive root.")],
            }));
        }
    }
    b
}

/// One section per crossover: N₁ − N₂ and its real roots.
pub(super) fn crossovers(cx: &Context) -> Vec<Block> {
    let mut b = Vec::new();
    for (i, c) in cx.analysis.crossovers.iter().enumerate() {
        b.push(Block::Heading(
            1,
            format!("Crossover {} vs {}", c.outputs[0], c.outputs[1]),
        ));
        b.push(Block::Display(vec![format!(
            "N_1 - N_2 &= {}",
            cx.analysis.shown_crossover(i).to_latex(cx.var, cx.syms)
        )]));
        if let Some(rs) = &c.real_roots {
            let mut p = vec![t("Crossover pressures (real roots): ")];
            p.extend(roots_inline(rs));
            b.push(Block::Para(p));
        }
    }
    b
}

/// All the real roots of a polynomial as separate inline maths (each with
/// its bracket and multiplicity) joined by text commas, so a long list can
/// break between roots; ends with a full stop.
fn roots_inline(rs: &[CertifiedRoot]) -> Vec<Inline> {
    if rs.is_empty() {
        return vec![t("none.")];
    }
    let mut out = Vec::new();
    for (i, r) in rs.iter().enumerate() {
        if i > 0 {
            out.push(t(", "));
        }
        out.push(m(latex_certified(None, r, rs)));
    }
    out.push(t("."));
    out
}

/// The value of a polynomial of degree 0 with a rational coefficient.
fn constant_of(p: &ParamPoly) -> Option<Q> {
    if p.degree() == Some(0) {
        p.coeffs()[0].as_constant()
    } else {
        None
    }
}
