//! Plain-text and LaTeX printing of polynomials.
//!
//! Text output is valid input to the expression parser (`9/10*qbar^2 - 3`),
//! so printing then parsing gives the polynomial back. Terms go from the
//! highest power down; a multi-term coefficient of a univariate polynomial is
//! parenthesised: `qbar^2 + (10*t - 3)*qbar + 1`.

use num_traits::{One, Signed};

use super::{MPoly, UPoly};
use crate::domain::{Q, format_rational};

/// Names of the variables of [`MPoly`]s: variable `i` is `names[i]`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Symbols {
    names: Vec<String>,
}

impl Symbols {
    /// A table with these names, in variable order.
    pub fn new(names: Vec<String>) -> Self {
        Symbols { names }
    }

    /// The index of `name`, if present.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The index of `name`, adding it if absent.
    pub fn intern(&mut self, name: &str) -> usize {
        self.index(name).unwrap_or_else(|| {
            self.names.push(name.to_string());
            self.names.len() - 1
        })
    }

    /// The name of variable `i` (`x{i}` if the table has none).
    pub fn name(&self, i: usize) -> String {
        self.names.get(i).cloned().unwrap_or_else(|| format!("x{i}"))
    }

    /// All names in variable order.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    Text,
    Latex,
}

/// One printed term: sign, coefficient magnitude, and its product of powers.
struct Term {
    negative: bool,
    magnitude: Q,
    /// `None`: the coefficient is a bracketed polynomial given as `bracket`.
    bracket: Option<String>,
    powers: Vec<(String, u32)>,
}

fn power(name: &str, e: u32, style: Style) -> String {
    match (style, e) {
        (Style::Text, 1) => name.to_string(),
        (Style::Text, _) => format!("{name}^{e}"),
        (Style::Latex, 1) => latex_symbol(name),
        (Style::Latex, _) => format!("{}^{{{e}}}", latex_symbol(name)),
    }
}

/// A rational in LaTeX, the sign in front: `-\frac{1}{2}`, `6`.
///
/// ```
/// use aeropoly::{domain::rat, poly::latex_rational};
/// assert_eq!(latex_rational(&rat(-1, 2)), "-\\frac{1}{2}");
/// assert_eq!(latex_rational(&rat(6, 1)), "6");
/// ```
pub fn latex_rational(q: &Q) -> String {
    let sign = if q.is_negative() { "-" } else { "" };
    if q.denom().is_one() {
        q.numer().to_string()
    } else {
        format!("{sign}\\frac{{{}}}{{{}}}", q.numer().abs(), q.denom())
    }
}

fn join(terms: &[Term], style: Style) -> String {
    if terms.is_empty() {
        return "0".to_string();
    }
    let mut out = String::new();
    for (i, t) in terms.iter().enumerate() {
        let sep = if i == 0 {
            if t.negative { "-" } else { "" }
        } else if t.negative {
            " - "
        } else {
            " + "
        };
        out.push_str(sep);
        let mut factors: Vec<String> = Vec::new();
        if let Some(b) = &t.bracket {
            factors.push(format!("({b})"));
        } else if !t.magnitude.is_one() || t.powers.is_empty() {
            factors.push(match style {
                Style::Text => format_rational(&t.magnitude),
                Style::Latex => latex_rational(&t.magnitude),
            });
        }
        factors.extend(t.powers.iter().map(|(n, e)| power(n, *e, style)));
        out.push_str(&factors.join(if style == Style::Text { "*" } else { " " }));
    }
    out
}

fn mpoly_terms(p: &MPoly, syms: &Symbols) -> Vec<Term> {
    p.terms()
        .rev()
        .map(|(m, c)| Term {
            negative: c.is_negative(),
            magnitude: c.abs(),
            bracket: None,
            powers: m
                .exps()
                .iter()
                .enumerate()
                .filter(|(_, e)| **e > 0)
                .map(|(v, e)| (syms.name(v), *e))
                .collect(),
        })
        .collect()
}

fn upoly_terms<C>(
    p: &UPoly<C>,
    var: &str,
    mut coeff: impl FnMut(&C) -> Vec<Term>,
    style: Style,
    inner: impl Fn(&[Term], Style) -> String,
) -> Vec<Term>
where
    C: crate::domain::Ring,
{
    let mut out = Vec::new();
    for (i, c) in p.coeffs().iter().enumerate().rev() {
        if crate::domain::Ring::is_zero(c) {
            continue;
        }
        let mut ts = coeff(c);
        let powers = if i == 0 {
            vec![]
        } else {
            vec![(var.to_string(), i as u32)]
        };
        if ts.len() == 1 {
            let mut t = ts.pop().expect("one term");
            t.powers.extend(powers);
            out.push(t);
        } else if powers.is_empty() {
            // The constant term needs no brackets.
            out.extend(ts);
        } else {
            // A bracketed coefficient: pull a common sign out when every term is negative.
            let negative = ts.iter().all(|t| t.negative);
            if negative {
                ts.iter_mut().for_each(|t| t.negative = false);
            }
            out.push(Term {
                negative,
                magnitude: Q::one(),
                bracket: Some(inner(&ts, style)),
                powers,
            });
        }
    }
    out
}

fn rational_term(c: &Q) -> Vec<Term> {
    vec![Term {
        negative: c.is_negative(),
        magnitude: c.abs(),
        bracket: None,
        powers: vec![],
    }]
}

impl UPoly<Q> {
    /// Plain text in the variable `var`, e.g. `qbar^2 - 7*qbar + 6`.
    ///
    /// ```
    /// use aeropoly::poly::UPoly;
    /// assert_eq!(UPoly::from_ints(&[6, -7, 1]).to_text("qbar"), "qbar^2 - 7*qbar + 6");
    /// ```
    pub fn to_text(&self, var: &str) -> String {
        join(&upoly_terms(self, var, rational_term, Style::Text, join), Style::Text)
    }

    /// LaTeX in the variable `var`, e.g. `\bar{q}^{2} - 7 \bar{q} + 6`.
    pub fn to_latex(&self, var: &str) -> String {
        join(&upoly_terms(self, var, rational_term, Style::Latex, join), Style::Latex)
    }
}

impl UPoly<MPoly> {
    /// Plain text, e.g. `qbar^2 + (10*t - 3)*qbar + 1`.
    pub fn to_text(&self, var: &str, syms: &Symbols) -> String {
        join(
            &upoly_terms(self, var, |c| mpoly_terms(c, syms), Style::Text, join),
            Style::Text,
        )
    }

    /// LaTeX, e.g. `\bar{q}^{2} + (10 t - 3) \bar{q} + 1`.
    pub fn to_latex(&self, var: &str, syms: &Symbols) -> String {
        join(
            &upoly_terms(self, var, |c| mpoly_terms(c, syms), Style::Latex, join),
            Style::Latex,
        )
    }
}

impl MPoly {
    /// Plain text, e.g. `-2*k*qbar + 6`.
    ///
    /// ```
    /// use aeropoly::{domain::int, poly::{MPoly, Symbols}};
    /// let s = Symbols::new(vec!["t".into()]);
    /// let p = MPoly::var(0).scale(&int(10)).sub(&MPoly::constant(int(3)));
    /// assert_eq!(p.to_text(&s), "10*t - 3");
    /// ```
    pub fn to_text(&self, syms: &Symbols) -> String {
        join(&mpoly_terms(self, syms), Style::Text)
    }

    /// LaTeX, e.g. `10 t - 3`.
    pub fn to_latex(&self, syms: &Symbols) -> String {
        join(&mpoly_terms(self, syms), Style::Latex)
    }
}

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu", "nu", "xi",
    "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi",
    "Pi", "Sigma", "Phi", "Psi", "Omega",
];

/// The LaTeX spelling of a symbol name: `qbar` → `\bar{q}`, `theta1` →
/// `\theta_{1}`, `k` → `k`, `C_La` → `C_{La}`, longer words upright.
///
/// ```
/// assert_eq!(aeropoly::poly::latex_symbol("qbar"), "\\bar{q}");
/// assert_eq!(aeropoly::poly::latex_symbol("theta2"), "\\theta_{2}");
/// ```
pub fn latex_symbol(name: &str) -> String {
    if let Some(base) = name.strip_suffix("bar").filter(|b| !b.is_empty()) {
        return format!("\\bar{{{}}}", latex_symbol(base));
    }
    if let Some((base, sub)) = name.split_once('_') {
        return format!("{}_{{{}}}", latex_symbol(base), sub.replace('_', "\\_"));
    }
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (base, digits) = name.split_at(split);
    let base_tex = if GREEK.contains(&base) {
        format!("\\{base}")
    } else if base.chars().count() == 1 {
        base.to_string()
    } else {
        format!("\\mathrm{{{base}}}")
    };
    if digits.is_empty() {
        base_tex
    } else {
        format!("{base_tex}_{{{digits}}}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    #[test]
    fn text_of_rational_polynomials() {
        let p = UPoly::new(vec![rat(2, 5), rat(-27, 10), rat(9, 10)]);
        assert_eq!(p.to_text("qbar"), "9/10*qbar^2 - 27/10*qbar + 2/5");
        assert_eq!(UPoly::<Q>::zero().to_text("x"), "0");
        assert_eq!(UPoly::from_ints(&[0, -1]).to_text("x"), "-x");
        assert_eq!(
            p.to_latex("qbar"),
            "\\frac{9}{10} \\bar{q}^{2} - \\frac{27}{10} \\bar{q} + \\frac{2}{5}"
        );
    }

    #[test]
    fn text_with_symbolic_coefficients() {
        let s = Symbols::new(vec!["qbar".into(), "t".into()]);
        let t = MPoly::var(1);
        let p = UPoly::new(vec![
            MPoly::constant(int(1)),
            t.scale(&int(10)).sub(&MPoly::constant(int(3))),
            MPoly::constant(int(1)),
        ]);
        assert_eq!(p.to_text("qbar", &s), "qbar^2 + (10*t - 3)*qbar + 1");
        let k = UPoly::new(vec![MPoly::zero(), t.scale(&int(-2))]);
        assert_eq!(k.to_text("qbar", &s), "-2*t*qbar");
        let neg = UPoly::new(vec![MPoly::zero(), t.scale(&int(-2)).sub(&MPoly::constant(int(7)))]);
        assert_eq!(neg.to_text("qbar", &s), "-(2*t + 7)*qbar");
    }
}
