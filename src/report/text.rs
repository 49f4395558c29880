//! The plain-text report: what a careful engineer would write down, in the
//! order of the derivation.

use std::fmt::Write;

use super::format::{fmt_f, interval_text, root_text};
use super::primitive;
use crate::analysis::{Analysis, CertifiedRoot, ParamPoly};
use crate::domain::format_rational;
use crate::matrix::Matrix;
use crate::model::Model;
use crate::poly::{MPoly, Symbols};

/// Matrices larger than this are summarised, not printed.
const MAX_PRINTED_MATRIX: usize = 12;

fn matrix_lines(m: &Matrix<MPoly>, syms: &Symbols, indent: &str) -> String {
    if m.rows() > MAX_PRINTED_MATRIX {
        let nonzero = (0..m.rows())
            .flat_map(|i| (0..m.cols()).map(move |j| (i, j)))
            .filter(|&(i, j)| !m.get(i, j).is_zero())
            .count();
        return format!(
            "{indent}({} × {} matrix with {nonzero} non-zero entries; use --format json for the polynomials)\n",
            m.rows(),
            m.cols()
        );
    }
    let cells: Vec<Vec<String>> = (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).to_text(syms)).collect())
        .collect();
    let widths: Vec<usize> = (0..m.cols())
        .map(|j| cells.iter().map(|r| r[j].chars().count()).max().unwrap_or(1))
        .collect();
    let mut out = String::new();
    for row in &cells {
        let padded: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c}{}", " ".repeat(w - c.chars().count())))
            .collect();
        let _ = writeln!(out, "{indent}[ {} ]", padded.join("   "));
    }
    out
}

fn value(r: &CertifiedRoot) -> String {
    match &r.exact {
        Some(x) if !x.is_integer() => format!("{} (= {})", fmt_f(r.value), format_rational(x)),
        _ => fmt_f(r.value),
    }
}

fn roots_list(rs: &[CertifiedRoot]) -> String {
    if rs.is_empty() {
        "none".into()
    } else {
        rs.iter().map(root_text).collect::<Vec<_>>().join(", ")
    }
}

fn vector(v: &[f64]) -> String {
    format!("({})", v.iter().map(|x| fmt_f(*x)).collect::<Vec<_>>().join(", "))
}

/// The residual bound of a floating mode shape (nothing for an exact one).
fn residual_note(m: &crate::analysis::Mode) -> String {
    m.residual.map(|r| format!(" (residual ≤ {r:.1e})")).unwrap_or_default()
}

fn over_delta(p: &ParamPoly, var: &str, syms: &Symbols) -> String {
    format!("({}) / Δ", p.to_text(var, syms))
}

/// The text report of an analysis.
pub fn report(model: &Model, a: &Analysis) -> String {
    let syms = &model.symbols;
    let var = model.variable.as_str();
    let mut o = String::new();
    let _ = writeln!(o, "{}", model.title);
    let _ = writeln!(o, "{}", "=".repeat(model.title.chars().count().max(3)));
    if let Some(d) = &model.description {
        let _ = writeln!(o, "{}", d.trim());
    }
    let _ = writeln!(
        o,
        "variable: {var}    dofs: {} ({} × {})",
        model.dofs.join(", "),
        model.size(),
        model.size()
    );
    if !model.free_symbols().is_empty() {
        let _ = writeln!(o, "free symbols: {}", model.free_symbols().join(", "));
    }
    if !model.parameters.is_empty() {
        let ps: Vec<String> = model
            .parameters
            .iter()
            .map(|(k, v)| format!("{k} = {}", format_rational(v)))
            .collect();
        let _ = writeln!(o, "parameters: {}", ps.join(", "));
    }
    let _ = writeln!(o);
    if let Some((ks, ka)) = &model.parts {
        let _ = writeln!(o, "Structural stiffness K_S:");
        o.push_str(&matrix_lines(ks, syms, "  "));
        let _ = writeln!(o, "Aerodynamic stiffness K_A:");
        o.push_str(&matrix_lines(ka, syms, "  "));
    }
    let _ = writeln!(
        o,
        "Aeroelastic stiffness matrix K({var}){}:",
        if model.parts.is_some() {
            " = K_S - {var}·K_A"
        } else {
            ""
        }
        .replace("{var}", var)
    );
    o.push_str(&matrix_lines(&model.stiffness, syms, "  "));
    let _ = writeln!(o);

    let _ = writeln!(o, "Characteristic polynomial Δ({var}) = det K({var}):");
    let _ = writeln!(o, "  Δ = {}", a.characteristic.to_text(var, syms));
    let (content, prim) = primitive(&a.characteristic);
    if a.characteristic.degree().is_some_and(|d| d > 0) && num_traits::Signed::abs(&content) != num_traits::One::one() {
        let _ = writeln!(o, "    = {} · ({})", format_rational(&content), prim.to_text(var, syms));
    }
    let _ = writeln!(o);
    o.push_str(&super::symbolic::text(model, a));

    if let Some(r) = &a.roots {
        let _ = writeln!(o, "Real roots of Δ (certified by exact brackets):");
        if r.real.is_empty() {
            let _ = writeln!(o, "  none");
        } else {
            let _ = writeln!(
                o,
                "  {:<24} {:>4}  {:<10}  {:>5} → {:<5}  bracket",
                var, "mult", "class", "index", ""
            );
            for c in &r.real {
                let bracket = match &c.root.exact {
                    Some(x) => format!("exact {}", format_rational(x)),
                    None => format!("width {:.1e}", crate::numeric::q_to_f64(&(&c.root.hi - &c.root.lo))),
                };
                let _ = writeln!(
                    o,
                    "  {:<24} {:>4}  {:<10}  {:>5} → {:<5}  {}",
                    value(&c.root),
                    c.root.multiplicity,
                    c.class.name(),
                    c.index_below,
                    c.index_above,
                    bracket
                );
            }
        }
        if !r.complex.is_empty() {
            let _ = writeln!(o, "Complex roots (one per conjugate pair):");
            for z in &r.complex {
                let _ = writeln!(
                    o,
                    "  {} ± {}i{}",
                    fmt_f(z.re),
                    fmt_f(z.im),
                    if z.multiplicity > 1 {
                        format!("  (multiplicity {})", z.multiplicity)
                    } else {
                        String::new()
                    }
                );
            }
        }
        let _ = writeln!(o, "Stability index (0 = stable; criterion under `method`):");
        for iv in &r.intervals {
            let _ = writeln!(
                o,
                "  {}: index {}{}",
                interval_text(iv.from, iv.to, var),
                iv.index,
                match (iv.undecidable, iv.index) {
                    (true, _) => " (undecidable by statics: complex eigenvalues with negative real part)",
                    (false, 0) => " (stable)",
                    (false, _) => " (unstable)",
                }
            );
        }
        let _ = writeln!(o, "  method: {}", r.index_method.describe());
        let _ = writeln!(o);
        match r.divergence() {
            Ok(c) => {
                let _ = writeln!(o, "Divergence: {var}_D = {}", value(&c.root));
                if let Some(m) = &c.mode {
                    let _ = writeln!(
                        o,
                        "  mode ({}) = {}{}",
                        model.dofs.join(", "),
                        vector(&m.shape),
                        residual_note(m)
                    );
                }
                if let Some((e, exact)) = &c.strain_energy {
                    let _ = writeln!(
                        o,
                        "  modal strain energy ½vᵀK_S v = {}{}",
                        fmt_f(*e),
                        exact
                            .as_ref()
                            .filter(|x| !x.is_integer())
                            .map(|x| format!(" (= {})", format_rational(x)))
                            .unwrap_or_default()
                    );
                }
            }
            Err(why) => {
                let _ = writeln!(o, "Divergence: none — {}", why.describe());
            }
        }
        let other_modes: Vec<_> = r
            .real
            .iter()
            .filter(|c| !r.divergence().is_ok_and(|d| std::ptr::eq(d, *c)) && c.mode.is_some())
            .collect();
        if !other_modes.is_empty() {
            let _ = writeln!(o, "Other modes (null vectors of K at the roots):");
            for c in other_modes {
                let m = c.mode.as_ref().expect("filtered");
                let energy = c
                    .strain_energy
                    .as_ref()
                    .map(|(e, _)| format!(", strain energy {}", fmt_f(*e)))
                    .unwrap_or_default();
                let _ = writeln!(
                    o,
                    "  {var} = {}: {}{energy}{}",
                    value(&c.root),
                    vector(&m.shape),
                    residual_note(m)
                );
            }
        }
        let _ = writeln!(o);
    }

    for (input, nums) in &a.responses {
        let _ = writeln!(o, "Response per unit `{input}` (θ = adj K · rhs / Δ):");
        for (d, p) in model.dofs.iter().zip(nums) {
            let _ = writeln!(o, "  {d} = {}", over_delta(p, var, syms));
        }
        let _ = writeln!(o);
    }
    for out in &a.outputs {
        let _ = writeln!(o, "Output `{}` (input `{}`):", out.name, out.input);
        let _ = writeln!(o, "  numerator N = {}", out.numerator.to_text(var, syms));
        let _ = writeln!(o, "  rigid value = {}", out.rigid.to_text(var, syms));
        if !out.rigid.is_zero() {
            let _ = writeln!(o, "  effectiveness y/y_rigid = N / (rigid · Δ)");
            if let Some(c) = out
                .rigid
                .coeffs()
                .first()
                .and_then(MPoly::as_constant)
                .filter(|_| out.rigid.degree() == Some(0))
            {
                let inv = <crate::domain::Q as num_traits::One>::one() / &c;
                let ratio = out.numerator.map(|x| x.scale(&inv));
                let _ = writeln!(o, "    = {}", over_delta(&ratio, var, syms));
            }
        }
        if let Some(rs) = &out.real_roots {
            let _ = writeln!(o, "  real roots of N: {}", roots_list(rs));
            match &out.reversal {
                Some(r) => {
                    let _ = writeln!(o, "  reversal: {var}_R = {}", root_text(r));
                }
                None => {
                    let _ = writeln!(o, "  reversal: none (N has no positive root)");
                }
            }
        }
        let _ = writeln!(o);
    }
    for c in &a.crossovers {
        let _ = writeln!(
            o,
            "Crossover `{}` vs `{}`: N₁ − N₂ = {}",
            c.outputs[0],
            c.outputs[1],
            c.poly.to_text(var, syms)
        );
        if let Some(rs) = &c.real_roots {
            let _ = writeln!(o, "  real roots: {}", roots_list(rs));
        }
        let _ = writeln!(o);
    }
    if !a.checks.is_empty() {
        let _ = writeln!(o, "Check against the printed reference results:");
        for c in &a.checks {
            let _ = writeln!(
                o,
                "  {}: printed {} — computed {} — {}",
                c.what,
                c.printed,
                c.computed,
                c.status.describe()
            );
        }
        let _ = writeln!(o);
    }
    if !a.warnings.is_empty() {
        let _ = writeln!(o, "Warnings:");
        for w in &a.warnings {
            let _ = writeln!(o, "  warning: {w}");
        }
        let _ = writeln!(o);
    }
    let t = &a.timings;
    let _ = writeln!(
        o,
        "timings: parse {:.3} ms, determinant {:.3} ms, roots {:.3} ms, total {:.3} ms",
        t.parse, t.determinant, t.roots, t.total
    );
    o
}
