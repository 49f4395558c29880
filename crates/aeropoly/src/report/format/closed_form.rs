//! Closed forms written out: [`Factorization`], [`RootExpr`] and
//! [`ClosedForm`] as plain text and as LaTeX, from one renderer per item
//! with the two styles side by side. Contents are shown as products of
//! their square-free factors, coefficients with their rational and monomial
//! content pulled out, quadratic roots with the radical simplified by
//! the analysis's closed-form algebra.

use num_traits::{One, Signed};

use crate::algo::square_free_mpoly;
use crate::analysis::{ClosedForm, Factorization, ParamPoly, RootExpr};
use crate::domain::{Q, format_rational};
use crate::poly::{MPoly, Monomial, Symbols, UPoly, latex_symbol, normalize};

/// The content as a product of its square-free factors, `K*(a + b)^2`.
fn content_text(content: &MPoly, syms: &Symbols, style: Style) -> String {
    let (c, parts) = square_free_mpoly(content);
    let mut pieces = Vec::new();
    if !c.abs().is_one() {
        pieces.push(rational(&c.abs(), style));
    }
    let single = parts.len() == 1 && parts[0].1 == 1 && c.abs().is_one();
    for (f, m) in &parts {
        let s = mpoly(f, syms, style);
        let base = if f.len() > 1 && (!single || *m > 1) {
            paren(&s, style)
        } else {
            s
        };
        pieces.push(match (m, style) {
            (1, _) => base,
            (m, Style::Text) => format!("{base}^{m}"),
            (m, Style::Latex) => format!("{base}^{{{m}}}"),
        });
    }
    let body = pieces.join(times(style));
    let body = if single && content.len() > 1 {
        paren(&body, style)
    } else {
        body
    };
    if c.is_negative() { format!("-{body}") } else { body }
}

#[derive(Clone, Copy, PartialEq)]
enum Style {
    Text,
    Latex,
}

fn mpoly(p: &MPoly, syms: &Symbols, style: Style) -> String {
    match style {
        Style::Text => p.to_text(syms),
        Style::Latex => p.to_latex(syms),
    }
}

fn rational(q: &Q, style: Style) -> String {
    if style == Style::Latex && !q.is_integer() {
        format!("\\frac{{{}}}{{{}}}", q.numer(), q.denom())
    } else {
        format_rational(q)
    }
}

fn paren(s: &str, style: Style) -> String {
    match style {
        Style::Text => format!("({s})"),
        Style::Latex => format!("\\left({s}\\right)"),
    }
}

fn times(style: Style) -> &'static str {
    match style {
        Style::Text => "*",
        Style::Latex => " ",
    }
}

/// `p` as a product `c·m·(rest)` (rational content, monomial content, rest);
/// the flag says whether the result is a product (needs no parentheses as
/// a factor).
fn factored_mpoly(p: &MPoly, syms: &Symbols, style: Style) -> (String, bool) {
    if p.len() <= 1 {
        let s = mpoly(p, syms, style);
        let atomic = p.len() == 1 && p.terms().next().is_some_and(|(m, _)| m.total_degree() <= 1);
        return (s, atomic || p.as_constant().is_some());
    }
    let (c, prim) = normalize(p);
    let n = prim.terms().map(|(m, _)| m.exps().len()).max().unwrap_or(0);
    let mins: Vec<u32> = (0..n)
        .map(|v| prim.terms().map(|(m, _)| m.exp(v)).min().unwrap_or(0))
        .collect();
    let mono = MPoly::term(Q::one(), Monomial::new(mins));
    let rest = prim.exact_div(&mono).expect("the monomial content divides");
    let mut parts = Vec::new();
    if !c.abs().is_one() {
        parts.push(rational(&c.abs(), style));
    }
    if mono != MPoly::constant(Q::one()) {
        parts.push(mpoly(&mono, syms, style));
    }
    if parts.is_empty() && c.is_positive() {
        return (mpoly(&rest, syms, style), false);
    }
    parts.push(paren(&mpoly(&rest, syms, style), style));
    let s = parts.join(times(style));
    (if c.is_negative() { format!("-{s}") } else { s }, true)
}

fn fraction(num: &str, num_product: bool, den: &MPoly, syms: &Symbols, style: Style) -> String {
    if *den == MPoly::constant(Q::one()) {
        return num.to_string();
    }
    let (d, _) = factored_mpoly(den, syms, style);
    match style {
        Style::Latex => format!("\\frac{{{num}}}{{{d}}}"),
        Style::Text => {
            let n = if num_product {
                num.to_string()
            } else {
                format!("({num})")
            };
            let single = den.len() == 1
                && den
                    .terms()
                    .next()
                    .is_some_and(|(m, q)| m.total_degree() == 0 || (q.is_one() && m.total_degree() == 1));
            if single {
                format!("{n}/{d}")
            } else {
                format!("{n}/({d})")
            }
        }
    }
}

impl RootExpr {
    fn render(&self, syms: &Symbols, style: Style) -> String {
        match self {
            RootExpr::Rational { num, den } => {
                let (n, product) = factored_mpoly(num, syms, style);
                fraction(&n, product, den, syms, style)
            }
            RootExpr::Quadratic {
                base,
                coef,
                radicand,
                den,
                imaginary,
            } => {
                let rad = match style {
                    Style::Text => format!("sqrt({})", mpoly(radicand, syms, style)),
                    Style::Latex => format!("\\sqrt{{{}}}", mpoly(radicand, syms, style)),
                };
                let mut parts = Vec::new();
                if !coef.is_one() {
                    parts.push(rational(coef, style));
                }
                if *imaginary {
                    parts.push("i".to_string());
                }
                if *radicand != MPoly::constant(Q::one()) || parts.is_empty() {
                    parts.push(rad);
                }
                let radical = parts.join(times(style));
                let pm = if style == Style::Text { "±" } else { "\\pm" };
                let num = if base.is_zero() {
                    format!("{pm} {radical}")
                } else {
                    format!("{} {pm} {radical}", mpoly(base, syms, style))
                };
                fraction(&num, false, den, syms, style)
            }
        }
    }

    /// Plain text, e.g. `(2*k + 7 ± sqrt(4*k^2 + 28*k + 25))/2`.
    pub fn to_text(&self, syms: &Symbols) -> String {
        self.render(syms, Style::Text)
    }

    /// LaTeX, e.g. `\frac{2 k + 7 \pm \sqrt{4 k^{2} + 28 k + 25}}{2}`.
    pub fn to_latex(&self, syms: &Symbols) -> String {
        self.render(syms, Style::Latex)
    }
}

/// A factor's text with each coefficient shown factored (rational and
/// monomial content pulled out) and the constant term unbracketed:
/// `S*C*(a - b + 3*d)*q - 2*K*(a^2 + a*b + b^2)`, `R*qbar - R + 1`.
fn factor_body(p: &ParamPoly, var: &str, syms: &Symbols, style: Style) -> String {
    let v = match style {
        Style::Text => var.to_string(),
        Style::Latex => latex_symbol(var),
    };
    let mut pieces: Vec<String> = Vec::new();
    for (i, c) in p.coeffs().iter().enumerate().rev() {
        if c.is_zero() {
            continue;
        }
        let power = match (i, style) {
            (0, _) => String::new(),
            (1, _) => v.clone(),
            (_, Style::Text) => format!("{v}^{i}"),
            (_, Style::Latex) => format!("{v}^{{{i}}}"),
        };
        let (text, product) = factored_mpoly(c, syms, style);
        // A constant term that only factors as −(sum) reads better expanded.
        let (text, product) = if i == 0 && (!product || text.starts_with("-(") || text.starts_with("-\\left(")) {
            (mpoly(c, syms, style), true)
        } else {
            (text, product)
        };
        pieces.push(if i == 0 {
            text
        } else if c.len() == 1 && (text == "1" || text == "-1") {
            format!("{}{power}", if text == "-1" { "-" } else { "" })
        } else if product {
            format!("{text}{}{power}", times(style))
        } else {
            format!("{}{}{power}", paren(&text, style), times(style))
        });
    }
    let mut out = String::new();
    for (k, piece) in pieces.iter().enumerate() {
        match (k, piece.strip_prefix('-')) {
            (0, _) => out.push_str(piece),
            (_, Some(rest)) => {
                out.push_str(" - ");
                out.push_str(rest);
            }
            (_, None) => {
                out.push_str(" + ");
                out.push_str(piece);
            }
        }
    }
    out
}

impl Factorization {
    fn render(&self, var: &str, syms: &Symbols, style: Style) -> String {
        let mut parts = Vec::new();
        if self.content != MPoly::constant(Q::one()) {
            parts.push(content_text(&self.content, syms, style));
        }
        let v = match style {
            Style::Text => var.to_string(),
            Style::Latex => latex_symbol(var),
        };
        for f in &self.factors {
            let base = if f.poly == UPoly::x() {
                v.clone()
            } else {
                paren(&factor_body(&f.poly, var, syms, style), style)
            };
            parts.push(match (f.multiplicity, style) {
                (1, _) => base,
                (m, Style::Text) => format!("{base}^{m}"),
                (m, Style::Latex) => format!("{base}^{{{m}}}"),
            });
        }
        if parts.is_empty() {
            return rational(&self.unit, style);
        }
        let body = parts.join(times(style));
        if self.unit.is_one() {
            body
        } else if (-self.unit.clone()).is_one() {
            format!("-{body}")
        } else {
            format!("{}{}{body}", rational(&self.unit, style), times(style))
        }
    }

    /// Plain text, e.g. `-qbar*(R*qbar - R + 1)`.
    pub fn to_text(&self, var: &str, syms: &Symbols) -> String {
        self.render(var, syms, Style::Text)
    }

    /// LaTeX, e.g. `-\bar{q} \left(R \bar{q} - R + 1\right)`.
    pub fn to_latex(&self, var: &str, syms: &Symbols) -> String {
        self.render(var, syms, Style::Latex)
    }
}

impl ClosedForm {
    /// One line per root, e.g. `qbar = (2*k + 7 ± sqrt(4*k^2 + 28*k + 25))/2`.
    pub fn roots_text(&self, var: &str, syms: &Symbols) -> Vec<String> {
        self.roots
            .iter()
            .map(|r| {
                let m = if r.multiplicity > 1 {
                    format!("  (multiplicity {})", r.multiplicity)
                } else {
                    String::new()
                };
                format!("{var} = {}{m}", r.expr.to_text(syms))
            })
            .collect()
    }

    /// One LaTeX equation per root.
    pub fn roots_latex(&self, var: &str, syms: &Symbols) -> Vec<String> {
        self.roots
            .iter()
            .map(|r| format!("{} = {}", latex_symbol(var), r.expr.to_latex(syms)))
            .collect()
    }
}
