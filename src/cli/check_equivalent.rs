//! `aeropoly check-equivalent A.toml B.toml`: do two models (two derivations
//! of one structure, perhaps in different coordinates) have the same
//! characteristic polynomial up to a constant factor and the same stability
//! verdict (classes, indices, divergence)? Exit 0 if they do, 3 if they do
//! not (with the first difference), 2 for bad input.

use std::path::PathBuf;

use super::guard::Limits;
use super::{InputError, describe, parse_binding, read_source};
use aeropoly::analysis::{Analysis, AnalysisOptions, Difference, ParamPoly, RootAnalysis, analyze, equivalence};
use aeropoly::domain::{Q, format_rational};
use aeropoly::model::{Model, parse_model};
use aeropoly::poly::Symbols;

/// Arguments of `check-equivalent`.
#[derive(clap::Args)]
pub struct CheckEquivalentArgs {
    /// The first model file.
    pub a: PathBuf,
    /// The second model file.
    pub b: PathBuf,
    /// Bind a parameter or free symbol in both models (decimal or fraction).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_binding)]
    pub set: Vec<(String, Q)>,
    /// Time and size limits.
    #[command(flatten)]
    pub limits: Limits,
}

/// The verdict: the text to print and whether the models are equivalent.
pub struct Verdict {
    /// The report.
    pub text: String,
    /// Same characteristic polynomial up to a constant factor.
    pub equivalent: bool,
}

fn load(path: &std::path::Path, args: &CheckEquivalentArgs) -> Result<(String, Model), InputError> {
    let (origin, source) = read_source(Some(path), None)?;
    let model = parse_model(&source, &args.limits.load_options(args.set.clone()))
        .map_err(|e| InputError(describe(&origin, &e)))?;
    Ok((origin, model))
}

fn text(p: &ParamPoly, m: &Model) -> String {
    p.to_text(&m.variable, &m.symbols)
}

/// The first difference in the stability verdicts of two analyses with the
/// same Δ: classes, interval indices or divergence (`None` when they agree,
/// or when symbols are left free and there is no verdict).
fn verdict_difference(a: &Analysis, b: &Analysis, var: &str) -> Option<String> {
    let (ra, rb) = (a.roots.as_ref()?, b.roots.as_ref()?);
    let divergence = |r: &RootAnalysis| match r.divergence() {
        Ok(c) => format!("{var}_D = {}", c.root.value),
        Err(_) => "no divergence".to_string(),
    };
    let apart = |x: f64, y: f64| (x - y).abs() > 1e-12 * x.abs().max(1.0);
    let moved = ra
        .divergence()
        .ok()
        .zip(rb.divergence().ok())
        .is_some_and(|(c, d)| apart(c.root.value, d.root.value));
    if ra.divergence().is_ok() != rb.divergence().is_ok() || moved {
        return Some(format!("A: {}, B: {}", divergence(ra), divergence(rb)));
    }
    for (x, y) in ra.real.iter().zip(&rb.real) {
        if x.class != y.class {
            return Some(format!(
                "the root {var} = {} is {} for A but {} for B",
                x.root.value,
                x.class.name(),
                y.class.name()
            ));
        }
    }
    for (x, y) in ra.intervals.iter().zip(&rb.intervals) {
        if x.index != y.index {
            return Some(format!(
                "the stability index at {var} = {} is {} for A but {} for B",
                format_rational(&x.sample),
                x.index,
                y.index
            ));
        }
    }
    None
}

/// Runs `check-equivalent`.
pub fn run(args: CheckEquivalentArgs) -> Result<Verdict, InputError> {
    let limits = args.limits.clone();
    limits.run(move || verdict(&args))
}

fn verdict(args: &CheckEquivalentArgs) -> Result<Verdict, InputError> {
    let (name_a, a) = load(&args.a, args)?;
    let (name_b, b) = load(&args.b, args)?;
    if a.free_symbols() != b.free_symbols() {
        return Err(InputError(format!(
            "the models have different free symbols ({} has [{}], {} has [{}]): bind them with --set",
            name_a,
            a.free_symbols().join(", "),
            name_b,
            b.free_symbols().join(", ")
        )));
    }
    let options = AnalysisOptions {
        all_modes_up_to: 0,
        symbolic: false,
        ..Default::default()
    };
    let (aa, ab) = (analyze(&a, &options), analyze(&b, &options));
    let (da, db) = (aa.characteristic.clone(), ab.characteristic.clone());
    let mut out = format!(
        "A: {name_a}\n   Δ_A = {}\nB: {name_b}\n   Δ_B = {}\n",
        text(&da, &a),
        text(&db, &b)
    );
    let sy: &Symbols = &a.symbols;
    let equivalent = match equivalence(&da, &db) {
        Ok(c) => match verdict_difference(&aa, &ab, &a.variable) {
            None => {
                out.push_str(&format!(
                    "equivalent: Δ_B = c·Δ_A with c = {} (the same roots with the same multiplicities, the same stability verdict)\n",
                    format_rational(&c)
                ));
                true
            }
            Some(why) => {
                out.push_str(&format!(
                    "NOT equivalent: Δ_B = c·Δ_A with c = {}, but the stability verdicts differ: {why}\n",
                    format_rational(&c)
                ));
                false
            }
        },
        Err(d) => {
            let why = match d {
                Difference::OneIsZero { which } => {
                    format!("det K ≡ 0 for {} only", if which == 0 { "A" } else { "B" })
                }
                Difference::Degree { a, b } => format!("the degrees differ: {a} for A, {b} for B"),
                Difference::LeadingRatio { a, b } => format!(
                    "the leading coefficients {} (A) and {} (B) are not in a constant ratio",
                    a.to_text(sy),
                    b.to_text(sy)
                ),
                Difference::Coefficient { power, a, b, factor } => format!(
                    "with c = {} from the leading coefficients, the coefficient of {}^{power} differs: \
                     c·({}) = {} for A but {} for B",
                    format_rational(&factor),
                    sy.name(0),
                    a.to_text(sy),
                    a.scale(&factor).to_text(sy),
                    b.to_text(sy)
                ),
            };
            out.push_str(&format!("NOT equivalent: {why}\n"));
            false
        }
    };
    Ok(Verdict { text: out, equivalent })
}
