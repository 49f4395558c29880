//! The derivation's first sections: the model (dofs, parameters, free
//! symbols, K_S and K_A) and the aeroelastic stiffness matrix K(q̄).

use super::blocks::{Block, Context, MAX_PRINTED, m, t};
use crate::poly::{latex_rational, latex_symbol};
use crate::report::format::matrix_latex;

/// "The model": description, dofs and variable, bound parameters, free
/// symbols, and K_S, K_A when the model gives them.
pub(super) fn model(cx: &Context) -> Vec<Block> {
    let (model, n) = (cx.model, cx.n);
    let mut b = vec![Block::Heading(1, "The model".into())];
    if let Some(d) = &model.description {
        b.push(Block::Para(vec![t(d.trim())]));
    }
    b.push(Block::Para(vec![
        t(format!("{n} degree{} of freedom, ", if n == 1 { "" } else { "s" })),
        m(if n <= 8 {
            format!("x = ({})^{{T}}", cx.dofs_tex.join(", "))
        } else {
            format!("x = ({}, \\dots, {})^{{T}}", cx.dofs_tex[0], cx.dofs_tex[n - 1])
        }),
        t(", dynamic-pressure parameter "),
        m(cx.v.clone()),
        t("."),
    ]));
    if !model.parameters.is_empty() {
        let ps: Vec<String> = model
            .parameters
            .iter()
            .map(|(k, q)| format!("{} = {}", latex_symbol(k), latex_rational(q)))
            .collect();
        b.push(Block::Para(vec![
            t("Parameters (bound exactly): "),
            m(ps.join(",\\; ")),
            t("."),
        ]));
    }
    if !model.free_symbols().is_empty() {
        let fs: Vec<String> = model.free_symbols().iter().map(|s| latex_symbol(s)).collect();
        b.push(Block::Para(vec![
            t("Free symbols, kept symbolic: "),
            m(fs.join(", ")),
            t("."),
        ]));
    }
    if let Some((ks, ka, part_syms)) = model.shown_parts()
        && cx.small
    {
        b.push(Block::Para(vec![t("Structural and aerodynamic stiffness:")]));
        b.push(Block::Display(vec![
            format!("K_S &= {}", matrix_latex(ks, part_syms)),
            format!("K_A &= {}", matrix_latex(ka, part_syms)),
        ]));
    }
    b
}

/// "Aeroelastic stiffness matrix": K(q̄) (or its size when too large) and
/// the definition of Δ.
pub(super) fn stiffness(cx: &Context) -> Vec<Block> {
    let (v, n) = (&cx.v, cx.n);
    let mut b = vec![Block::Heading(1, "Aeroelastic stiffness matrix".into())];
    if cx.small {
        let lhs = if cx.model.parts.is_some() {
            format!("K({v}) = K_S - {v}\\,K_A &= ")
        } else {
            format!("K({v}) &= ")
        };
        b.push(Block::Display(vec![format!("{lhs}{}", {
            let (k, k_syms) = cx.model.shown_stiffness();
            matrix_latex(k, k_syms)
        })]));
    } else {
        b.push(Block::Para(vec![t(format!(
            "K is {n} × {n}; it is not printed (more than {MAX_PRINTED} dofs)."
        ))]));
    }
    b.push(Block::Para(vec![
        t("Equilibrium under a load case: "),
        m(format!("K({v})\\,x = F")),
        t("; the characteristic polynomial is "),
        m(format!("\\Delta({v}) = \\det K({v})")),
        t("."),
    ]));
    b
}
