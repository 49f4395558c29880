//! `aeropoly flap`: thin-aerofoil flap coefficients for a flap-to-chord ratio.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{PhysFormat, json_string, num};
use aeropoly::domain::format_rational;
use aeropoly::physics::flap::{exact_decimal, flap};

/// Arguments of `flap`.
#[derive(clap::Args)]
pub struct FlapArgs {
    /// E, the flap-to-chord ratio (0 < E ≤ 1).
    ratio: f64,
    /// e/c, the aerodynamic centre's offset ahead of the shear centre, for q_R/q_D = e/d.
    #[arg(long)]
    e_over_c: Option<f64>,
    /// Significant digits of the exact decimals printed for use in models.
    #[arg(long, default_value_t = 6)]
    digits: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `flap`.
pub fn run(args: FlapArgs) -> Result<String, InputError> {
    let f = flap(args.ratio).ok_or_else(|| InputError(format!("E = {} is not in (0, 1]", args.ratio)))?;
    if !(1..=15).contains(&args.digits) {
        return Err(InputError("--digits must be from 1 to 15".into()));
    }
    let exact = |x: f64| {
        exact_decimal(x, args.digits)
            .map(|q| format_rational(&q))
            .unwrap_or_default()
    };
    let ratio = args.e_over_c.map(|e| f.reversal_ratio(e));
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "E": num(f.e_ratio),
            "cl_delta_over_cl_alpha": num(f.cl_delta),
            "cm_delta_over_cl_alpha": num(f.cm_delta),
            "centre_of_pressure_d_over_c": num(f.centre_of_pressure),
            "cl_delta_exact": exact(f.cl_delta),
            "cm_delta_exact": exact(f.cm_delta),
            "reversal_over_divergence": ratio.map(num),
        })),
        PhysFormat::Text => {
            let mut s = format!("Flap-to-chord ratio E = {}\n", f.e_ratio);
            let _ = writeln!(s, "c_lδ/c_lα = (acos(1 − 2E) + 2√(E(1 − E)))/π = {:.8}", f.cl_delta);
            let _ = writeln!(s, "c_mδ/c_lα = −(1 − E)√(E(1 − E))/π = {:.8}", f.cm_delta);
            let _ = writeln!(
                s,
                "flap load centre d/c = −c_mδ/c_lδ = {:.8} (behind the aerodynamic centre)",
                f.centre_of_pressure
            );
            if let (Some(r), Some(e)) = (ratio, args.e_over_c) {
                let _ = writeln!(s, "typical section, e/c = {e}: q_R/q_D = e/d = {r:.6}");
            }
            let _ = writeln!(
                s,
                "\nFor exact models (rounded to {} significant digits; acos and √ are irrational):\n  cl_delta = \"{}\"\n  cm_delta = \"{}\"",
                args.digits,
                exact(f.cl_delta),
                exact(f.cm_delta)
            );
            s
        }
    })
}
