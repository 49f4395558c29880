//! `aeropoly equilibria`: equilibria of the cubic one-dof law
//! P̄ = (1 − q̄)θ + (κ + σq̄)θ³ with their stability, and the bifurcation.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{PhysFormat, json_string, num};
use aeropoly::domain::{Q, format_rational, int, parse_rational};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::nonlinear::{CubicLaw, Stability, equilibria, post_buckled_branch};

/// Arguments of `equilibria`.
#[derive(clap::Args)]
pub struct EquilibriaArgs {
    /// q̄ (exact decimal or fraction).
    #[arg(long, value_parser = parse_rational)]
    qbar: Q,
    /// The load P̄ (exact decimal or fraction).
    #[arg(long, default_value = "0", value_parser = parse_rational)]
    load: Q,
    /// Aerodynamic cubic coefficient σ (16/3: lift C_Lα(θ − 16/3 θ³)).
    #[arg(long, default_value = "16/3", value_parser = parse_rational)]
    sigma: Q,
    /// Structural cubic coefficient κ = K_T1/K_T (> 0 hardening, < 0 softening).
    #[arg(long, default_value = "0", value_parser = parse_rational)]
    kappa: Q,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

fn name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Unstable => "unstable",
        Stability::Neutral => "neutral",
    }
}

/// Runs `equilibria`.
pub fn run(args: EquilibriaArgs) -> Result<String, InputError> {
    let law = CubicLaw {
        kappa: args.kappa.clone(),
        sigma: args.sigma.clone(),
    };
    let poly = law.polynomial(&args.qbar, &args.load);
    if poly.degree().is_none_or(|d| d == 0) {
        return Err(InputError(
            "the law degenerates to a constant at this q̄: no isolated equilibria".into(),
        ));
    }
    let eq = equilibria(&law, &args.qbar, &args.load);
    let qf = q_to_f64(&args.qbar);
    let branch = post_buckled_branch(&law, qf);
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "law": format!("({})*theta + ({})*theta^3 = P", format_rational(&(int(1) - &args.qbar)), format_rational(&(&args.kappa + &args.sigma * &args.qbar))),
            "equilibria": eq.iter().map(|e| json!({
                "theta": num(e.value),
                "lo": format_rational(&e.theta.lo), "hi": format_rational(&e.theta.hi),
                "dP_dtheta": num(e.tangent_stiffness),
                "stability": name(e.stability),
            })).collect::<Vec<_>>(),
            "bifurcation_qbar": 1,
            "unloaded_branch": branch.map(num),
        })),
        PhysFormat::Text => {
            let mut s = format!(
                "P̄ = (1 − q̄)θ + (κ + σq̄)θ³ with κ = {}, σ = {}; q̄ = {}, P̄ = {}\n",
                format_rational(&args.kappa),
                format_rational(&args.sigma),
                format_rational(&args.qbar),
                format_rational(&args.load)
            );
            let _ = writeln!(s, "f(θ) = {} = 0\n", poly.to_text("theta"));
            let _ = writeln!(s, "{:>14}  {:>14}  stability (sign of dP̄/dθ, certified)", "θ", "dP̄/dθ");
            for e in &eq {
                let _ = writeln!(
                    s,
                    "{:>14.8}  {:>14.6}  {}",
                    e.value,
                    e.tangent_stiffness,
                    name(e.stability)
                );
            }
            let _ = writeln!(
                s,
                "\nBifurcation at q̄ = 1 (pitchfork of the unloaded law): θ = 0 is stable below, unstable above{}.",
                match branch {
                    Some(t) => format!("; here the unloaded branches are θ = ±{t:.6}"),
                    None => String::new(),
                }
            );
            s
        }
    })
}
