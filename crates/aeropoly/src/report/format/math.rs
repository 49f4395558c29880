//! Maths in LaTeX for the derivation: parentheses around sums, matrices and
//! vectors, factor products over ℚ, numerators over Δ, and the breaking of
//! long displayed equations. Polynomials themselves print in
//! [`crate::poly`] (`to_latex`), which cannot depend on the reports.

use num_traits::{One, Zero};

use crate::algo::Factored;
use crate::analysis::ParamPoly;
use crate::matrix::Matrix;
use crate::poly::{MPoly, Symbols, latex_rational};

/// A factor in parentheses when it is a sum or starts with a sign
/// (`3 K` and `\\frac{1}{2} \\bar{q}` stay bare).
pub fn paren(s: &str) -> String {
    let mut depth = 0i32;
    let mut sum = s.starts_with('-');
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            '+' | '-' if depth == 0 && i > 0 => sum = true,
            _ => {}
        }
    }
    if sum {
        format!("\\left({s}\\right)")
    } else {
        s.to_string()
    }
}

/// A matrix of polynomials as a `bmatrix`.
pub fn matrix_latex(k: &Matrix<MPoly>, syms: &Symbols) -> String {
    let rows: Vec<String> = (0..k.rows())
        .map(|i| {
            (0..k.cols())
                .map(|j| k.get(i, j).to_latex(syms))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!("\\begin{{bmatrix}} {} \\end{{bmatrix}}", rows.join(" \\\\ "))
}

/// A column vector of LaTeX components as a `pmatrix`.
pub fn vector_latex(v: &[String]) -> String {
    format!("\\begin{{pmatrix}} {} \\end{{pmatrix}}", v.join(" \\\\ "))
}

/// A factorisation over ℚ as the product `c (b q̄ − a)^m …`: the content
/// first (bare `-` for −1, nothing for 1), the variable alone unbracketed.
pub fn factored_latex(f: &Factored, var: &str) -> String {
    let mut s = if f.content.is_one() {
        String::new()
    } else if (-f.content.clone()).is_one() {
        "-".into()
    } else {
        format!("{} ", latex_rational(&f.content))
    };
    for (g, mult) in &f.factors {
        let body = g.to_latex(var);
        let bare = g.degree() == Some(1) && g.coeffs()[0].is_zero() && g.coeffs()[1].is_one();
        let base = if bare { body } else { format!("\\left({body}\\right)") };
        if *mult > 1 {
            s.push_str(&format!("{base}^{{{mult}}}"));
        } else {
            s.push_str(&base);
        }
    }
    s
}

/// `p / Δ` with the content moved out of the numerator: `\\frac{9 q̄² − 27 q̄ + 4}{4\\,Δ}`.
pub fn over_delta(p: &ParamPoly, var: &str, syms: &Symbols) -> String {
    if p.is_zero() {
        return "0".into();
    }
    let (content, prim) = crate::report::primitive(p);
    let (num, den) = (content.numer().clone(), content.denom().clone());
    let body = prim.to_latex(var, syms);
    let top = if num == 1.into() {
        body
    } else if num == (-1).into() {
        format!("-{}", paren(&body))
    } else {
        format!("{num}\\,{}", paren(&body))
    };
    if den == 1.into() {
        format!("\\frac{{{top}}}{{\\Delta}}")
    } else {
        format!("\\frac{{{top}}}{{{den}\\,\\Delta}}")
    }
}

/// Displayed lines longer than this many source characters are broken.
pub const WRAP: usize = 110;

/// Breaks `lhs &= a + b - c …` at top-level `+`/`−` (outside braces and
/// `\\left( … \\right)`) into lines of about `max` characters, the later ones
/// `&\\quad + c …`, so that long polynomials stay on the page. Lines with
/// environments (matrices) are left whole.
pub fn wrap_line(line: &str, max: usize) -> Vec<String> {
    if line.len() <= max || line.contains("\\begin{") {
        return vec![line.to_string()];
    }
    let Some(amp) = line.find("&=") else {
        return vec![line.to_string()];
    };
    let (head, rest) = line.split_at(amp + 2);
    // Top-level split points: the byte offset of each " + " / " - ".
    let bytes = rest.as_bytes();
    let (mut depth, mut cuts) = (0i32, Vec::new());
    let mut i = 0;
    while i < bytes.len() {
        if rest[i..].starts_with("\\left(") {
            depth += 1;
            i += 6;
            continue;
        }
        if rest[i..].starts_with("\\right)") {
            depth -= 1;
            i += 7;
            continue;
        }
        match bytes[i] {
            b'{' => depth += 1,
            b'}' => depth -= 1,
            b' ' if depth == 0 && i > 1 && (rest[i..].starts_with(" + ") || rest[i..].starts_with(" - ")) => {
                cuts.push(i)
            }
            _ => {}
        }
        i += 1;
    }
    let mut out = Vec::new();
    let (mut start, mut current) = (0, head.to_string());
    for &c in &cuts {
        if current.len() + (c - start) > max && !current.ends_with("&=") && !current.ends_with("&\\quad") {
            out.push(std::mem::replace(&mut current, "&\\quad".to_string()));
        }
        current.push_str(&rest[start..c]);
        start = c;
    }
    current.push_str(&rest[start..]);
    out.push(current);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::factor_over_q;
    use crate::poly::UPoly;

    #[test]
    fn parentheses_only_around_sums() {
        assert_eq!(paren("3 K"), "3 K");
        assert_eq!(paren("\\frac{-1}{2} q"), "\\frac{-1}{2} q");
        assert_eq!(paren("q + 1"), "\\left(q + 1\\right)");
        assert_eq!(paren("-2"), "\\left(-2\\right)");
    }

    #[test]
    fn factor_products() {
        // 2q̄³ − 4q̄² + 2q̄ = 2 q̄ (q̄ − 1)²
        let f = factor_over_q(&UPoly::from_ints(&[0, 2, -4, 2])).unwrap();
        assert_eq!(factored_latex(&f, "qbar"), "2 \\bar{q}\\left(\\bar{q} - 1\\right)^{2}");
        let g = factor_over_q(&UPoly::from_ints(&[1, 0, -1])).unwrap();
        assert_eq!(factored_latex(&g, "x"), "-\\left(x + 1\\right)\\left(x - 1\\right)");
    }

    #[test]
    fn long_lines_break_at_top_level_signs() {
        let long = format!(
            "N &= {}",
            (0..30)
                .map(|i| format!("\\frac{{{i}}}{{7}} x^{{{i}}}"))
                .collect::<Vec<_>>()
                .join(" + ")
        );
        let lines = wrap_line(&long, 60);
        assert!(lines.len() > 3, "{lines:?}");
        assert!(
            lines[0].starts_with("N &= ") && lines[1].starts_with("&\\quad + "),
            "{lines:?}"
        );
        assert_eq!(lines.concat().replace("&\\quad", ""), long);
        assert_eq!(
            wrap_line("x &= \\left(a + b\\right)", 5),
            vec!["x &= \\left(a + b\\right)"]
        );
    }
}
