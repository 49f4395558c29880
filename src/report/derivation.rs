//! The derivation a careful engineer would write down, as format-neutral
//! blocks (headings, paragraphs with inline maths, displayed equations,
//! tables) that [`super::markdown`] and [`super::latex`] render. All maths
//! is LaTeX (amsmath), which both Markdown viewers (`$…$`, `$$…$$`) and
//! pdflatex read; only the surrounding structure differs between formats.
//!
//! The order follows the derivation: the model (K_S, K_A or K(q̄)), the
//! aeroelastic stiffness matrix, the determinant (cofactor expansion for
//! n ≤ 3, collected, primitive, factored over ℚ), the certified roots with
//! class and the stability index per interval, divergence and its mode, the
//! responses over Δ, each output's effectiveness and reversal, crossovers,
//! and the check against printed results.

use num_traits::{One, Zero};

use super::primitive;
use super::text::fmt_f;
use crate::algo::factor_over_q;
use crate::analysis::{Analysis, CertifiedRoot, ParamPoly};
use crate::domain::Q;
use crate::matrix::{Matrix, determinant};
use crate::model::Model;
use crate::numeric::q_to_f64;
use crate::poly::{MPoly, Symbols, UPoly, latex_symbol};

/// A piece of running text.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Plain words (the renderer escapes them).
    Text(String),
    /// Inline maths, LaTeX.
    Math(String),
}

/// A block of the document.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A section heading (level 1 = section, 2 = subsection).
    Heading(u8, String),
    /// A paragraph.
    Para(Vec<Inline>),
    /// Displayed equations, one per line, aligned at `&`.
    Display(Vec<String>),
    /// A table: header cells, then rows of cells.
    Table(Vec<Vec<Inline>>, Vec<Vec<Vec<Inline>>>),
    /// A bulleted list.
    List(Vec<Vec<Inline>>),
}

/// A whole derivation: its title and blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation {
    /// The model's title.
    pub title: String,
    /// The body.
    pub blocks: Vec<Block>,
}

/// Matrices larger than this are described, not printed.
const MAX_PRINTED: usize = 12;

fn t(s: impl Into<String>) -> Inline {
    Inline::Text(s.into())
}

fn m(s: impl Into<String>) -> Inline {
    Inline::Math(s.into())
}

/// An exact rational in LaTeX: `-\frac{1}{2}`, `6`.
pub fn latex_q(q: &Q) -> String {
    UPoly::constant(q.clone()).to_latex("x")
}

/// A certified root in LaTeX: the exact value when rational, else ten digits.
pub fn latex_root(r: &CertifiedRoot) -> String {
    match &r.exact {
        Some(x) if x.is_integer() => latex_q(x),
        Some(x) => format!("{} \\approx {}", latex_q(x), fmt_f(r.value)),
        None => format!("\\approx {}", fmt_f(r.value)),
    }
}

/// `lhs = root`, or `lhs ≈ root` when the root is irrational.
fn eq_root(lhs: &str, r: &CertifiedRoot) -> String {
    match &r.exact {
        Some(_) => format!("{lhs} = {}", latex_root(r)),
        None => format!("{lhs} {}", latex_root(r)),
    }
}

fn matrix_latex(k: &Matrix<MPoly>, syms: &Symbols) -> String {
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

fn poly(p: &ParamPoly, var: &str, syms: &Symbols) -> String {
    p.to_latex(var, syms)
}

/// A factor in parentheses when it is a sum or starts with a sign
/// (`3 K` and `\\frac{1}{2} \\bar{q}` stay bare).
fn paren(s: &str) -> String {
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

fn vector_latex(v: &[String]) -> String {
    format!("\\begin{{pmatrix}} {} \\end{{pmatrix}}", v.join(" \\\\ "))
}

/// The cofactor expansion of det K along the first row, for n ≤ 3.
fn cofactor_lines(k: &Matrix<MPoly>, syms: &Symbols, var: &str) -> Option<Vec<String>> {
    let n = k.rows();
    let e = |i: usize, j: usize| paren(&k.get(i, j).to_latex(syms));
    match n {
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
                let a = k.get(0, j);
                if a.is_zero() {
                    continue;
                }
                let minor = determinant(&k.minor(0, j)).to_upoly_in(0);
                let sign = if j % 2 == 0 { "+" } else { "-" };
                terms.push(format!(
                    "{sign} {} \\begin{{vmatrix}} {} \\end{{vmatrix}}",
                    e(0, j),
                    minor_rows(k, j, syms)
                ));
                collected.push(format!("{sign} {}\\,{}", e(0, j), paren(&poly(&minor, var, syms))));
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

/// The factored form `c (b q̄ − a)^m …` in LaTeX, when it says more than the primitive form.
fn factored_latex(p: &UPoly<Q>, var: &str) -> Option<String> {
    let f = factor_over_q(p)?;
    if !f.is_nontrivial() {
        return None;
    }
    let mut s = if f.content.is_one() {
        String::new()
    } else if (-f.content.clone()).is_one() {
        "-".into()
    } else {
        format!("{} ", latex_q(&f.content))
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
    Some(s)
}

/// Builds the derivation of an analysis.
pub fn build(model: &Model, a: &Analysis) -> Derivation {
    let syms = &model.symbols;
    let var = model.variable.as_str();
    let v = latex_symbol(var);
    let n = model.size();
    let dofs_tex: Vec<String> = model.dofs.iter().map(|d| latex_symbol(d)).collect();
    let mut b = Vec::new();

    // The model.
    b.push(Block::Heading(1, "The model".into()));
    if let Some(d) = &model.description {
        b.push(Block::Para(vec![t(d.trim())]));
    }
    b.push(Block::Para(vec![
        t(format!("{n} degree{} of freedom, ", if n == 1 { "" } else { "s" })),
        m(if n <= 8 {
            format!("x = ({})^{{T}}", dofs_tex.join(", "))
        } else {
            format!("x = ({}, \\dots, {})^{{T}}", dofs_tex[0], dofs_tex[n - 1])
        }),
        t(", dynamic-pressure parameter "),
        m(v.clone()),
        t("."),
    ]));
    if !model.parameters.is_empty() {
        let ps: Vec<String> = model
            .parameters
            .iter()
            .map(|(k, q)| format!("{} = {}", latex_symbol(k), latex_q(q)))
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
    let small = n <= MAX_PRINTED;
    if let Some((ks, ka)) = &model.parts
        && small
    {
        b.push(Block::Para(vec![t("Structural and aerodynamic stiffness:")]));
        b.push(Block::Display(vec![
            format!("K_S &= {}", matrix_latex(ks, syms)),
            format!("K_A &= {}", matrix_latex(ka, syms)),
        ]));
    }

    // K(q̄).
    b.push(Block::Heading(1, "Aeroelastic stiffness matrix".into()));
    if small {
        let lhs = if model.parts.is_some() {
            format!("K({v}) = K_S - {v}\\,K_A &= ")
        } else {
            format!("K({v}) &= ")
        };
        b.push(Block::Display(vec![format!(
            "{lhs}{}",
            matrix_latex(&model.stiffness, syms)
        )]));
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

    // Δ.
    b.push(Block::Heading(1, "Characteristic polynomial".into()));
    let mut lines = if small {
        cofactor_lines(&model.stiffness, syms, var).unwrap_or_default()
    } else {
        Vec::new()
    };
    if lines.is_empty() {
        lines.push(format!("\\Delta({v}) &= {}", poly(&a.characteristic, var, syms)));
    } else {
        lines.push(format!("&= {}", poly(&a.characteristic, var, syms)));
    }
    let (content, prim) = primitive(&a.characteristic);
    if !a.characteristic.is_zero() && !content.is_one() {
        let c = if (-content.clone()).is_one() {
            "-".to_string()
        } else {
            format!("{}\\,", latex_q(&content))
        };
        lines.push(format!("&= {c}{}", paren(&poly(&prim, var, syms))));
    }
    if let Some(f) = a.numeric.as_ref().and_then(|p| factored_latex(p, var)) {
        lines.push(format!("&= {f}"));
    }
    b.push(Block::Display(lines));
    if let Some(p) = &a.numeric
        && p.degree().is_some_and(|d| d >= 1)
    {
        let mut para = vec![t("Degree "), m(p.degree().unwrap_or(0).to_string())];
        if content.is_one() {
            para.push(t("; the coefficients are already coprime integers."));
        } else if poly(&prim, var, syms).len() <= WRAP / 2 {
            para.extend([
                t("; the primitive integer form "),
                m(poly(&prim, var, syms)),
                t(" has the same roots."),
            ]);
        } else {
            para.push(t(
                "; the primitive integer form (the bracket above) has the same roots.",
            ));
        }
        b.push(Block::Para(para));
    }

    // Roots and the stability index.
    if let Some(r) = &a.roots {
        b.push(Block::Heading(1, "Roots and stability".into()));
        if r.real.is_empty() {
            b.push(Block::Para(vec![m("\\Delta"), t(" has no real root.")]));
        } else {
            b.push(Block::Para(vec![
                t("Real roots of "),
                m("\\Delta"),
                t(", each certified by an exact rational bracket; the class says what happens to stability as "),
                m(v.clone()),
                t(" increases through the root:"),
            ]));
            let rows = r
                .real
                .iter()
                .map(|c| {
                    let width = q_to_f64(&(&c.root.hi - &c.root.lo));
                    vec![
                        vec![m(eq_root(&v, &c.root))],
                        vec![t(c.root.multiplicity.to_string())],
                        vec![t(c.class.name())],
                        vec![m(format!("{} \\to {}", c.index_below, c.index_above))],
                        vec![if c.root.exact.is_some() {
                            t("exact")
                        } else {
                            m(format!("\\text{{width }} {}", sci_latex(width)))
                        }],
                    ]
                })
                .collect();
            b.push(Block::Table(
                vec![
                    vec![t("root")],
                    vec![t("multiplicity")],
                    vec![t("class")],
                    vec![t("index below → above")],
                    vec![t("bracket")],
                ],
                rows,
            ));
        }
        if !r.complex.is_empty() {
            let zs: Vec<String> = r
                .complex
                .iter()
                .map(|z| format!("{} \\pm {}\\,i", fmt_f(z.re), fmt_f(z.im)))
                .collect();
            b.push(Block::Para(vec![
                t("Complex roots (one per conjugate pair): "),
                m(zs.join(",\\quad ")),
                t("."),
            ]));
        }
        b.push(Block::Para(vec![
            t("The stability index is the number of negative real eigenvalues of "),
            m(format!("K(0)^{{-1}}K({v})")),
            t(" (the inertia of "),
            m(format!("K({v})")),
            t(" where K is an energy gradient; 0 = stable). It is counted exactly, not read from the sign of "),
            m("\\Delta"),
            t(format!(" ({}).", r.index_method.describe())),
        ]));
        let rows = r
            .intervals
            .iter()
            .map(|iv| {
                let from = iv.from.map_or("-\\infty".to_string(), fmt_f);
                let to = iv.to.map_or("+\\infty".to_string(), fmt_f);
                vec![
                    vec![m(format!("{from} < {v} < {to}"))],
                    vec![m(latex_q(&iv.sample))],
                    vec![t(iv.index.to_string())],
                    vec![t(match (iv.undecidable, iv.index) {
                        (true, _) => "undecidable by statics",
                        (false, 0) => "stable",
                        (false, _) => "unstable",
                    })],
                ]
            })
            .collect();
        b.push(Block::Table(
            vec![vec![t("interval")], vec![t("sample")], vec![t("index")], vec![t("")]],
            rows,
        ));

        b.push(Block::Heading(1, "Divergence".into()));
        match r.divergence() {
            Ok(c) => {
                b.push(Block::Para(vec![
                    t("The lowest stability entry at non-negative pressure is the divergence pressure "),
                    m(eq_root(&format!("{v}_D"), &c.root)),
                    t("."),
                ]));
                if let Some(mode) = &c.mode {
                    let comps: Vec<String> = match &mode.exact {
                        Some(e) => e.iter().map(latex_q).collect(),
                        None => mode.shape.iter().map(|x| fmt_f(*x)).collect(),
                    };
                    let mut line = format!(
                        "x_D &{} {}",
                        if mode.exact.is_some() { "=" } else { "\\approx" },
                        vector_latex(&comps)
                    );
                    if let Some((e, exact)) = &c.strain_energy {
                        line.push_str(&format!(
                            ",\\qquad \\tfrac12\\,x_D^{{T}} K_S\\,x_D = {}",
                            exact.as_ref().map_or(fmt_f(*e), latex_q)
                        ));
                    }
                    b.push(Block::Para(vec![
                        t("Mode shape (null vector of "),
                        m(format!("K({v}_D)")),
                        t(format!("; components {}):", model.dofs.join(", "))),
                    ]));
                    b.push(Block::Display(vec![line]));
                }
            }
            Err(why) => b.push(Block::Para(vec![t(format!("No divergence: {}.", why.describe()))])),
        }
    }

    // Responses (for large models the JSON report has them; the derivation would be pages of numerators).
    if !small && !a.responses.is_empty() {
        b.push(Block::Heading(1, "Responses".into()));
        b.push(Block::Para(vec![t(format!(
            "The {} response numerators are not printed for more than {MAX_PRINTED} dofs; --format json has them.",
            a.responses.len() * n
        ))]));
    }
    for (input, nums) in a.responses.iter().filter(|_| small) {
        b.push(Block::Heading(1, format!("Response to input {input}")));
        b.push(Block::Para(vec![
            t("Per unit input, "),
            m(format!("x = \\operatorname{{adj}} K({v})\\, F / \\Delta({v})")),
            t(":"),
        ]));
        let lines = dofs_tex
            .iter()
            .zip(nums)
            .map(|(d, p)| format!("{d} &= {}", over_delta(p, var, syms)))
            .collect();
        b.push(Block::Display(lines));
    }

    // Outputs.
    for o in &a.outputs {
        b.push(Block::Heading(1, format!("Output {} (input {})", o.name, o.input)));
        let mut lines = vec![format!("N({v}) &= {}", poly(&o.numerator, var, syms))];
        let y = format!("\\mathrm{{{}}}", o.name.replace('_', "\\_"));
        lines.push(format!(
            "{y} &= \\frac{{N}}{{\\Delta}},\\qquad {y}_{{\\text{{rigid}}}} = {}",
            poly(&o.rigid, var, syms)
        ));
        if !o.rigid.is_zero() {
            let ratio = constant_of(&o.rigid).map(|c| o.numerator.map(|x| x.scale(&(Q::one() / &c))));
            let eff = match ratio {
                Some(rn) => over_delta(&rn, var, syms),
                None => format!("\\frac{{N}}{{{}\\,\\Delta}}", paren(&poly(&o.rigid, var, syms))),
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
                    m(eq_root(&format!("{v}_R"), r)),
                    t("."),
                ],
                None => vec![t("No reversal: N has no positive root.")],
            }));
        }
    }

    for c in &a.crossovers {
        b.push(Block::Heading(
            1,
            format!("Crossover {} vs {}", c.outputs[0], c.outputs[1]),
        ));
        b.push(Block::Display(vec![format!(
            "N_1 - N_2 &= {}",
            poly(&c.poly, var, syms)
        )]));
        if let Some(rs) = &c.real_roots {
            let mut p = vec![t("Crossover pressures (real roots): ")];
            p.extend(roots_inline(rs));
            b.push(Block::Para(p));
        }
    }

    if !a.checks.is_empty() {
        b.push(Block::Heading(1, "Check against printed results".into()));
        let rows = a
            .checks
            .iter()
            .map(|c| {
                vec![
                    vec![t(&c.what)],
                    vec![t(&c.printed)],
                    vec![t(&c.computed)],
                    vec![t(c.status.describe())],
                ]
            })
            .collect();
        b.push(Block::Table(
            vec![
                vec![t("quantity")],
                vec![t("printed")],
                vec![t("computed")],
                vec![t("verdict")],
            ],
            rows,
        ));
    }
    if !a.warnings.is_empty() {
        b.push(Block::Heading(1, "Warnings".into()));
        b.push(Block::List(a.warnings.iter().map(|w| vec![t(w.to_string())]).collect()));
    }
    for block in &mut b {
        if let Block::Display(lines) = block {
            *lines = lines.iter().flat_map(|l| wrap_line(l, WRAP)).collect();
        }
    }
    Derivation {
        title: model.title.clone(),
        blocks: b,
    }
}

/// Displayed lines longer than this many source characters are broken.
const WRAP: usize = 110;

/// Breaks `lhs &= a + b - c …` at top-level `+`/`−` (outside braces and
/// `\\left( … \\right)`) into lines of about `max` characters, the later ones
/// `&\\quad + c …`, so that long polynomials stay on the page. Lines with
/// environments (matrices) are left whole.
fn wrap_line(line: &str, max: usize) -> Vec<String> {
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

/// `p / Δ` with the content moved out of the numerator: `\\frac{9 q̄² − 27 q̄ + 4}{4\\,Δ}`.
fn over_delta(p: &ParamPoly, var: &str, syms: &Symbols) -> String {
    let (content, prim) = primitive(p);
    if p.is_zero() {
        return "0".into();
    }
    let (num, den) = (content.numer().clone(), content.denom().clone());
    let body = poly(&prim, var, syms);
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

/// A list of roots as separate inline maths joined by text commas, so a
/// long list can break between roots; ends with a full stop.
fn roots_inline(rs: &[CertifiedRoot]) -> Vec<Inline> {
    if rs.is_empty() {
        return vec![t("none.")];
    }
    let mut out = Vec::new();
    for (i, r) in rs.iter().enumerate() {
        if i > 0 {
            out.push(t(", "));
        }
        out.push(m(latex_root(r)));
    }
    out.push(t("."));
    out
}

fn constant_of(p: &ParamPoly) -> Option<Q> {
    if p.degree() == Some(0) {
        p.coeffs()[0].as_constant()
    } else {
        None
    }
}

fn sci_latex(x: f64) -> String {
    if x <= 0.0 || !x.is_finite() {
        return "0".into();
    }
    let e = x.log10().floor() as i32;
    let mant = x / 10f64.powi(e);
    if mant.abs() < 1.05 && mant.abs() > 0.95 {
        format!("10^{{{e}}}")
    } else {
        format!("{mant:.1}\\times 10^{{{e}}}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{AnalysisOptions, analyze};
    use crate::builtin::example;
    use crate::model::parse_model;

    fn derivation(name: &str) -> Derivation {
        let model = parse_model(example(name).unwrap().source, &Default::default()).unwrap();
        build(&model, &analyze(&model, &AnalysisOptions::default()))
    }

    fn displays(d: &Derivation) -> Vec<String> {
        d.blocks
            .iter()
            .filter_map(|b| match b {
                Block::Display(l) => Some(l.join("\n")),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn two_segment_expansion_and_factors() {
        let d = derivation("two_segment");
        let all = displays(&d).join("\n");
        assert!(
            all.contains("\\Delta &= \\left(-\\bar{q} + 5\\right)\\,\\left(-\\bar{q} + 2\\right) - \\left(-2\\right)\\,\\left(-2\\right)"),
            "{all}"
        );
        assert!(all.contains("&= \\bar{q}^{2} - 7 \\bar{q} + 6"), "{all}");
        assert!(
            all.contains("&= \\left(\\bar{q} - 1\\right)\\left(\\bar{q} - 6\\right)"),
            "{all}"
        );
        // Divergence mode, exact, with its strain energy 5/8 (largest component +1).
        assert!(
            all.contains("x_D &= \\begin{pmatrix} \\frac{1}{2} \\\\ 1 \\end{pmatrix}"),
            "{all}"
        );
    }

    #[test]
    fn parentheses_only_around_sums() {
        assert_eq!(paren("3 K"), "3 K");
        assert_eq!(paren("\\frac{-1}{2} q"), "\\frac{-1}{2} q");
        assert_eq!(paren("q + 1"), "\\left(q + 1\\right)");
        assert_eq!(paren("-2"), "\\left(-2\\right)");
    }

    #[test]
    fn effectiveness_as_printed_in_the_book() {
        // L_flex/L_rigid = (9q̄² − 27q̄ + 4)/(4Δ).
        let d = derivation("two_segment_aileron");
        let all = displays(&d).join("\n");
        assert!(
            all.contains("\\frac{9 \\bar{q}^{2} - 27 \\bar{q} + 4}{4\\,\\Delta}"),
            "{all}"
        );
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

    #[test]
    fn three_by_three_shows_cofactors() {
        let d = derivation("three_segment");
        let all = displays(&d).join("\n");
        assert!(all.contains("\\begin{vmatrix}"), "{all}");
    }
}
