//! `aeropoly continuous`: a `[continuous]` wing solved by its chain models
//! for increasing N (certified lowest roots, Richardson extrapolation) and by
//! its transcendental divergence condition directly.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat, json_string, num};
use aeropoly::domain::format_rational;
use aeropoly::model::{MAX_CHAIN, RootCondition, TipCondition};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::continuous::{analytic_mode, beta_of, certified_root, chain_mode, convergence};

/// Arguments of `continuous`.
#[derive(clap::Args)]
pub struct ContinuousArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Chain sizes N (each should double the one before); default 25, 50, 100, 200, 400.
    #[arg(long, value_delimiter = ',')]
    elements: Vec<usize>,
    /// Relative precision of each certified root, in bits.
    #[arg(long, default_value_t = 50)]
    bits: u32,
    /// Instead: a table of the divergence of a wing between two equal springs for these
    /// stiffness ratios kb/GJ (homework 2.9's β; aeropoly's β = GJ/(kb) is the inverse).
    #[arg(long, value_delimiter = ',', value_parser = aeropoly::domain::parse_rational)]
    equal_springs: Vec<aeropoly::domain::Q>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// λb and q̄_D = (λb)² of a uniform wing between equal springs, per stiffness ratio kb/GJ.
fn equal_springs_table(ratios: &[aeropoly::domain::Q], format: PhysFormat) -> Result<String, InputError> {
    use aeropoly::domain::{int, rat};
    if ratios.len() > 200 {
        return Err(InputError("--equal-springs: at most 200 values".into()));
    }
    let mut rows = Vec::new();
    for s in ratios {
        if *s <= int(0) || *s > int(1_000_000) || *s < rat(1, 1_000_000) {
            return Err(InputError(format!(
                "--equal-springs {}: kb/GJ must be in [1e-6, 1e6]",
                format_rational(s)
            )));
        }
        let beta = int(1) / s;
        let (lo, hi) = certified_root(&beta, &TipCondition::Spring { beta: beta.clone() }, 56);
        let (lo, hi) = (q_to_f64(&lo).next_down(), q_to_f64(&hi).next_up());
        let x = 0.5 * (lo + hi);
        rows.push((q_to_f64(s), lo, hi, x * x));
    }
    Ok(match format {
        PhysFormat::Json => json_string(&json!({
            "equal_springs": rows.iter().map(|(s, lo, hi, q)| json!({
                "stiffness_ratio": num(*s), "beta": num(1.0 / s),
                "lambda_l_lo": num(*lo), "lambda_l_hi": num(*hi), "qbar": num(*q),
            })).collect::<Vec<_>>(),
        })),
        PhysFormat::Text => {
            let mut out = String::from(
                "Uniform wing between equal torsion springs k: 2βx cos x + (β² − x²) sin x = 0, x = λb, β = kb/GJ\n",
            );
            let _ = writeln!(
                out,
                "{:>12}  {:>12}  {:>34}  {:>14}",
                "kb/GJ", "GJ/(kb)", "λb (certified)", "q̄_D = (λb)²"
            );
            for (s, lo, hi, q) in &rows {
                let _ = writeln!(out, "{s:>12.6}  {:>12.6}  [{lo:.14}, {hi:.14}]  {q:>14.10}", 1.0 / s);
            }
            out
        }
    })
}

/// Runs `continuous`.
pub fn run(args: ContinuousArgs) -> Result<String, InputError> {
    if !args.equal_springs.is_empty() {
        return equal_springs_table(&args.equal_springs, args.format);
    }
    let model = args.model.load()?;
    let Some(spec) = model.continuous.clone() else {
        return Err(InputError("the model has no [continuous] section".into()));
    };
    let sizes = if args.elements.is_empty() {
        vec![25, 50, 100, 200, 400]
    } else {
        args.elements.clone()
    };
    if let Some(&bad) = sizes.iter().find(|&&n| n == 0 || n > MAX_CHAIN) {
        return Err(InputError(format!("--elements {bad}: N must be from 1 to {MAX_CHAIN}")));
    }
    if !(8..=200).contains(&args.bits) {
        return Err(InputError("--bits must be from 8 to 200".into()));
    }
    let rows = convergence(&sizes, &spec.root, &spec.tip, args.bits);
    let beta = beta_of(&spec.root);
    let beta_q = match &spec.root {
        RootCondition::Clamped => aeropoly::domain::int(0),
        RootCondition::Spring { beta } => beta.clone(),
    };
    let (lo_q, hi_q) = certified_root(&beta_q, &spec.tip, 64);
    let (lo, hi) = (q_to_f64(&lo_q).next_down(), q_to_f64(&hi_q).next_up());
    let lambda = 0.5 * (lo + hi);
    let exact_qbar = lambda * lambda;
    let best = rows.last().map(|r| r.richardson.unwrap_or(r.root.value()));
    let to_q = spec.qbar_to_q().map(|k| q_to_f64(&k));
    let condition = match (&spec.root, &spec.tip) {
        (RootCondition::Clamped, TipCondition::Free) => "clamped root, free tip: cos λL = 0".to_string(),
        (RootCondition::Spring { beta }, TipCondition::Free) => {
            format!("root spring, β = {}, free tip: β λL tan λL = 1", format_rational(beta))
        }
        (RootCondition::Clamped, TipCondition::Clamped) => "clamped root, supported tip: sin λL = 0".to_string(),
        (RootCondition::Spring { beta }, TipCondition::Clamped) => format!(
            "root spring, β = {}, supported tip: sin λL + β λL cos λL = 0",
            format_rational(beta)
        ),
        (root, TipCondition::Spring { beta: t }) => {
            let r = match root {
                RootCondition::Clamped => aeropoly::domain::int(0),
                RootCondition::Spring { beta } => beta.clone(),
            };
            format!(
                "root β = {}, tip spring β = {} (β = GJ/(K L); the homework's kL/GJ = 1/β): (β_r β_t (λL)² − 1) sin λL − (β_r + β_t) λL cos λL = 0",
                format_rational(&r),
                format_rational(t)
            )
        }
    };
    let mode_formula = match spec.tip {
        TipCondition::Free => "θ(x)/θ(tip) = cos(λL(1 − x/L))",
        TipCondition::Clamped => "θ(x)/θ_max = sin(λL(1 − x/L))",
        TipCondition::Spring { .. } => "θ(x)/θ_max ∝ β_r cos(λx) + sin(λx)/(λL)",
    };
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "root": match &spec.root { RootCondition::Clamped => "clamped", RootCondition::Spring { .. } => "spring" },
            "tip": match spec.tip { TipCondition::Free => "free", TipCondition::Clamped => "clamped", TipCondition::Spring { .. } => "spring" },
            "tip_beta": match &spec.tip { TipCondition::Spring { beta } => Some(num(q_to_f64(beta))), _ => None },
            "beta": num(beta),
            "transcendental": {
                "lambda_l_lo": num(lo), "lambda_l_hi": num(hi), "qbar": num(exact_qbar),
                "lambda_l_bracket": [format_rational(&lo_q), format_rational(&hi_q)],
            },
            "chain": rows.iter().map(|r| json!({
                "elements": r.elements,
                "qbar_lo": format_rational(&r.root.lo), "qbar_hi": format_rational(&r.root.hi),
                "qbar": num(r.root.value()), "lambda_l": num(r.lambda_l),
                "richardson_qbar": r.richardson.map(num),
            })).collect::<Vec<_>>(),
            "extrapolated_qbar": best.map(num),
            "extrapolated_lambda_l": best.map(|b| num(b.sqrt())),
            "q_divergence": to_q.map(|k| num(k * exact_qbar)),
            "chain_mode": chain_mode(spec.elements, &spec.root, &spec.tip).iter().map(|(x, t)| json!([num(*x), num(*t)])).collect::<Vec<_>>(),
            "continuous_mode": analytic_mode(&spec.root, &spec.tip, 11).iter().map(|(x, t)| json!([num(*x), num(*t)])).collect::<Vec<_>>(),
        })),
        PhysFormat::Text => {
            let mut s = format!("{}\n", model.title);
            let _ = writeln!(s, "Uniform wing in torsion, q̄ = q c e c_lα L²/GJ = (λL)²; {condition}");
            let _ = writeln!(
                s,
                "\nDirect: λL ∈ [{lo:.15}, {hi:.15}] (certified: bisection, Taylor series with rigorous error bounds), q̄_D = {exact_qbar:.10}"
            );
            let _ = writeln!(
                s,
                "\nChain of N segments (exact lowest root of Δ_N by Sturm-type counts of leading minors):"
            );
            let _ = writeln!(
                s,
                "{:>6}  {:>16}  {:>14}  {:>16}  {:>10}",
                "N", "q̄₁(N)", "λL", "Richardson q̄", "error"
            );
            for r in &rows {
                let v = r.root.value();
                let _ = writeln!(
                    s,
                    "{:>6}  {:>16.12}  {:>14.10}  {:>16}  {:>10.2e}",
                    r.elements,
                    v,
                    r.lambda_l,
                    r.richardson.map(|x| format!("{x:.12}")).unwrap_or_else(|| "-".into()),
                    r.richardson.unwrap_or(v) - exact_qbar
                );
            }
            if let Some(b) = best {
                let _ = writeln!(
                    s,
                    "Extrapolated: q̄_D = {b:.12}, λL = {:.10} (direct {lambda:.10}, difference {:.1e})",
                    b.sqrt(),
                    b.sqrt() - lambda
                );
            }
            if let Some(k) = to_q {
                let _ = writeln!(
                    s,
                    "Divergence dynamic pressure q_D = q̄_D·GJ/(c e c_lα L²) = {:.6}",
                    k * exact_qbar
                );
            }
            let _ = writeln!(
                s,
                "\nDivergence mode: the {}-segment chain of the model file vs the continuous {mode_formula}:",
                spec.elements
            );
            let _ = writeln!(s, "{:>8}  {:>10}  {:>10}", "x/L", "chain", "continuous");
            let lam = 0.5 * (lo + hi);
            let chain = chain_mode(spec.elements, &spec.root, &spec.tip);
            let exact: Vec<f64> = chain
                .iter()
                .map(|(x, _)| {
                    let arg = lam * (1.0 - x);
                    match spec.tip {
                        TipCondition::Free => arg.cos(),
                        TipCondition::Clamped => arg.sin(),
                        TipCondition::Spring { .. } => beta * (lam * x).cos() + (lam * x).sin() / lam,
                    }
                })
                .collect();
            // Scaled like the chain's: at the last centre, or the largest sample.
            let scale = match spec.tip {
                TipCondition::Free => exact[exact.len() - 1],
                _ => exact
                    .iter()
                    .copied()
                    .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m }),
            };
            for ((x, t), e) in chain.iter().zip(&exact) {
                let _ = writeln!(s, "{x:>8.4}  {t:>10.5}  {:>10.5}", e / scale);
            }
            s
        }
    })
}
