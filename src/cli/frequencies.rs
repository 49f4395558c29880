//! `aeropoly frequencies`: natural frequencies ω(q̄) from det(K(q̄) − ω²M) = 0.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat, json_string, num};
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, format_rational, int, parse_rational};
use aeropoly::numeric::f64_to_q;
use aeropoly::physics::frequencies::{frequency_polynomial, sweep};
use aeropoly::poly::Symbols;

/// Arguments of `frequencies`.
#[derive(clap::Args)]
pub struct FrequenciesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Largest q̄ of the sweep (exact decimal or fraction); default 1.25 × divergence, or 1.
    #[arg(long, value_parser = parse_rational)]
    qbar_max: Option<Q>,
    /// Number of steps of the sweep.
    #[arg(long, default_value_t = 10)]
    steps: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
    /// Stop with an error (exit 2) if the work takes longer than this many seconds.
    #[arg(long, value_name = "SECONDS", value_parser = super::guard::parse_seconds)]
    timeout: Option<f64>,
}

/// Runs `frequencies`.
pub fn run(args: FrequenciesArgs) -> Result<String, InputError> {
    let limits = super::guard::Limits {
        timeout: args.timeout,
        max_dofs: None,
    };
    limits.run(move || frequencies(args))
}

fn frequencies(args: FrequenciesArgs) -> Result<String, InputError> {
    let model = args.model.load()?;
    let Some(mass) = model.mass.clone() else {
        return Err(InputError("the model has no mass matrix (`mass = [[...]]`)".into()));
    };
    if !model.free_symbols().is_empty() {
        return Err(InputError(format!(
            "bind the free symbols first (--set): {}",
            model.free_symbols().join(", ")
        )));
    }
    if (0..mass.rows()).any(|i| mass.row(i).iter().any(|e| e.as_constant().is_none())) {
        return Err(InputError("the mass matrix must be constant".into()));
    }
    if args.steps == 0 || args.steps > 1000 {
        return Err(InputError("--steps must be from 1 to 1000".into()));
    }
    let w = model.symbols.names().len();
    let mut names = model.symbols.names().to_vec();
    names.push("omega2".into());
    let syms = Symbols::new(names);
    let f = frequency_polynomial(&model.stiffness, &mass, w).ok_or_else(|| InputError("mass matrix size".into()))?;
    let max = match args.qbar_max {
        Some(m) if m > int(0) => m,
        Some(_) => return Err(InputError("--qbar-max must be positive".into())),
        None => {
            let a = analyze(&model, &AnalysisOptions::default());
            a.roots
                .as_ref()
                .and_then(|r| r.divergence().ok().map(|c| c.root.value * 1.25))
                .and_then(|v| {
                    f64_to_q(v)
                        .map(|q| aeropoly::algo::simplest_rational_between(&(&q * aeropoly::domain::rat(99, 100)), &q))
                })
                .unwrap_or_else(|| int(1))
        }
    };
    let grid: Vec<Q> = (0..=args.steps)
        .map(|i| &max * int(i as i64) / int(args.steps as i64))
        .collect();
    let (omega_ref, rows) = sweep(&f, w, &grid)
        .ok_or_else(|| InputError("no positive squared frequency at q̄ = 0: is M positive definite?".into()))?;
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "frequency_polynomial": f.to_text(&syms),
            "omega_ref": num(omega_ref),
            "sweep": rows.iter().map(|r| json!({
                "qbar": format_rational(&r.qbar),
                "omega2": r.omega2.iter().map(|&x| num(x)).collect::<Vec<_>>(),
                "ratio": r.ratio.iter().map(|&x| num(x)).collect::<Vec<_>>(),
                "complex_pairs": r.complex_pairs,
            })).collect::<Vec<_>>(),
        })),
        PhysFormat::Text => {
            let mut s = format!("{}\n", model.title);
            let _ = writeln!(s, "det(K(q̄) − ω²M) = {}   (omega2 = ω²)", f.to_text(&syms));
            let _ = writeln!(s, "ω_ref = {omega_ref:.6} (lowest frequency at q̄ = 0)\n");
            let _ = writeln!(
                s,
                "{:>10}  {:<40}  ω/ω_ref (1 = lowest, 2, …; * below 0: ω² < 0)",
                "q̄", "ω²"
            );
            let top = rows
                .iter()
                .flat_map(|r| r.ratio.iter().copied())
                .filter(|x| x.is_finite())
                .fold(1.0_f64, f64::max);
            for r in &rows {
                let mut w2: Vec<String> = r.omega2.iter().map(|x| format!("{x:.5}")).collect();
                if r.complex_pairs > 0 {
                    w2.push(format!("{} complex pair(s)", r.complex_pairs));
                }
                let mut bar = [' '; 41];
                for (i, &x) in r.ratio.iter().enumerate() {
                    let pos = if x.is_finite() {
                        (x / top * 40.0).round() as usize
                    } else {
                        0
                    };
                    let c = if x.is_finite() {
                        char::from_digit(((i + 1) % 10) as u32, 10).unwrap_or('#')
                    } else {
                        '*'
                    };
                    bar[pos.min(40)] = c;
                }
                let _ = writeln!(
                    s,
                    "{:>10.5}  {:<40}  |{}",
                    aeropoly::numeric::q_to_f64(&r.qbar),
                    w2.join(", "),
                    bar.iter().collect::<String>()
                );
            }
            s
        }
    })
}
