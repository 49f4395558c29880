//! The derivation's "Characteristic polynomial" section: the cofactor
//! expansion of det K for n ≤ 3, the collected polynomial, its primitive
//! integer form and its factorisation over ℚ.

use num_traits::One;

use super::blocks::{Block, Context, m, t};
use crate::algo::factor_over_q;
use crate::matrix::{Matrix, determinant};
use crate::poly::{MPoly, Symbols, latex_rational};
use crate::report::format::{WRAP, factored_latex, paren};
use crate::report::primitive;

/// Δ expanded (by cofactors when small), collected, primitive and factored,
/// then its degree and what the primitive form says.
pub(super) fn characteristic(cx: &Context) -> Vec<Block> {
    let (a, var) = (cx.analysis, cx.var);
    // π stays a symbol in K and Δ when the model has it.
    let (k, k_syms) = cx.model.shown_stiffness();
    let (delta, syms) = a.shown_characteristic(cx.syms);
    let v = &cx.v;
    let mut b = vec![Block::Heading(1, "Characteristic polynomial".into())];
    let mut lines = if cx.small {
        cofactor_lines(k, k_syms, var).unwrap_or_default()
    } else {
        Vec::new()
    };
    let collected = delta.to_latex(var, syms);
    if lines.is_empty() {
        lines.push(format!("\\Delta({v}) &= {collected}"));
    } else {
        lines.push(format!("&= {collected}"));
    }
    let (content, prim) = primitive(delta);
    let prim_tex = prim.to_latex(var, syms);
    if !delta.is_zero() && !content.is_one() {
        let c = if (-content.clone()).is_one() {
            "-".to_string()
        } else {
            format!("{}\\,", latex_rational(&content))
        };
        lines.push(format!("&= {c}{}", paren(&prim_tex)));
    }
    // With π kept, the rational Δ's factors would print π's digits.
    if let Some(f) = a
        .numeric
        .as_ref()
        .filter(|_| a.pi.is_none())
        .and_then(factor_over_q)
        .filter(|f| f.is_nontrivial())
    {
        lines.push(format!("&= {}", factored_latex(&f, var)));
    }
    b.push(Block::Display(lines));
    if let Some(p) = &a.numeric
        && p.degree().is_some_and(|d| d >= 1)
    {
        let mut para = vec![t("Degree "), m(p.degree().unwrap_or(0).to_string())];
        if content.is_one() {
            para.push(t("; the coefficients are already coprime integers."));
        } else if prim_tex.len() <= WRAP / 2 {
            para.extend([
                t("; the primitive integer form "),
                m(prim_tex),
                t(" has the same roots."),
            ]);
        } else {
            para.push(t(
                "; the primitive integer form (the bracket above) has the same roots.",
            ));
        }
        b.push(Block::Para(para));
    }
    b
}

/// The cofactor expansion of det K along the first row, for n ≤ 3.
fn cofactor_lines(k: &Matrix<MPoly>, syms: &Symbols, var: &str) -> Option<Vec<String>> {
    let e = |i: usize, j: usize| paren(&k.get(i, j).to_latex(syms));
    match k.rows() {
        2 => Some(vec![format!(
            "\\Delta &= {}\\,{} - {}\\,{}",
            e(0, 0),
            e(1, 1),
            e(0, 1),
            e(1, 0)
        )]),
        3 => {
            let mut terms = Vec::new();
            let mut collected = Vec::new();
            for j in 0..3 {
                if k.get(0, j).is_zero() {
                    continue;
                }
                let minor = determinant(&k.minor(0, j)).to_upoly_in(0);
                let sign = if j % 2 == 0 { "+" } else { "-" };
                terms.push(format!(
                    "{sign} {} \\begin{{vmatrix}} {} \\end{{vmatrix}}",
                    e(0, j),
                    minor_rows(k, j, syms)
                ));
                collected.push(format!("{sign} {}\\,{}", e(0, j), paren(&minor.to_latex(var, syms))));
            }
            let strip = |v: Vec<String>| {
                let s = v.join(" ");
                s.strip_prefix("+ ").map(str::to_string).unwrap_or(s)
            };
            Some(vec![
                format!("\\Delta &= {}", strip(terms)),
                format!("&= {}", strip(collected)),
            ])
        }
        _ => None,
    }
}

/// The rows of the 2 × 2 minor of a 3 × 3 matrix without row 0 and column `col`.
fn minor_rows(k: &Matrix<MPoly>, col: usize, syms: &Symbols) -> String {
    (1..3)
        .map(|i| {
            (0..3)
                .filter(|&j| j != col)
                .map(|j| k.get(i, j).to_latex(syms))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect::<Vec<_>>()
        .join(" \\\\ ")
}
