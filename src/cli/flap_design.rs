//! `aeropoly flap-design`: the flap-to-chord ratio E that puts the flap load
//! at a chosen place (d/c behind the aerodynamic centre, a chordwise centre of
//! pressure, or a reversal-to-divergence ratio of the typical section), with a
//! certified bracket.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{PhysFormat, json_string, num};
use aeropoly::domain::{Q, format_rational, parse_rational, rat};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::flap::{design_for_d_over_c, flap};

/// Arguments of `flap-design`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("target").required(true).args(["d_over_c", "centre_of_pressure", "reversal_ratio"])))]
pub struct FlapDesignArgs {
    /// Target d/c: the flap load's distance behind the aerodynamic centre, per chord.
    #[arg(long, value_parser = parse_rational)]
    d_over_c: Option<Q>,
    /// Target centre of pressure of the flap load, as a fraction of chord from the
    /// leading edge (d/c = x/c − 1/4); e.g. a shear centre at 0.35.
    #[arg(long, value_parser = parse_rational)]
    centre_of_pressure: Option<Q>,
    /// Target q_R/q_D = e/d of the typical section (needs --e-over-c).
    #[arg(long, value_parser = parse_rational, requires = "e_over_c")]
    reversal_ratio: Option<Q>,
    /// e/c, the aerodynamic centre's offset ahead of the shear centre.
    #[arg(long, value_parser = parse_rational)]
    e_over_c: Option<Q>,
    /// Width of the certified bracket on φ (E = sin²φ), in bits.
    #[arg(long, default_value_t = 50)]
    bits: u32,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `flap-design`.
pub fn run(args: FlapDesignArgs) -> Result<String, InputError> {
    if !(8..=200).contains(&args.bits) {
        return Err(InputError("--bits must be from 8 to 200".into()));
    }
    let (target, how) = match (&args.d_over_c, &args.centre_of_pressure, &args.reversal_ratio) {
        (Some(t), _, _) => (t.clone(), format!("d/c = {}", format_rational(t))),
        (_, Some(x), _) => (
            x - rat(1, 4),
            format!(
                "centre of pressure at {} of the chord (d/c = x/c − 1/4 = {})",
                format_rational(x),
                format_rational(&(x - rat(1, 4)))
            ),
        ),
        (_, _, Some(r)) => {
            let e = args.e_over_c.clone().unwrap_or_else(|| rat(0, 1));
            if *r <= rat(0, 1) || e <= rat(0, 1) {
                return Err(InputError("--reversal-ratio and --e-over-c must be positive".into()));
            }
            (
                &e / r,
                format!(
                    "q_R/q_D = e/d = {} with e/c = {} (d/c = {})",
                    format_rational(r),
                    format_rational(&e),
                    format_rational(&(&e / r))
                ),
            )
        }
        _ => {
            return Err(InputError(
                "give --d-over-c, --centre-of-pressure or --reversal-ratio".into(),
            ));
        }
    };
    let d = design_for_d_over_c(&target, args.bits).map_err(|e| InputError(e.to_string()))?;
    let check = flap(d.e).map(|f| f.centre_of_pressure);
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "d_over_c": format_rational(&d.d_over_c),
            "E": num(d.e),
            "E_bracket": [format_rational(&d.e_lo), format_rational(&d.e_hi)],
            "E_lo": num(q_to_f64(&d.e_lo)), "E_hi": num(q_to_f64(&d.e_hi)),
            "d_over_c_at_E": check.map(num),
        })),
        PhysFormat::Text => {
            let mut s = format!("Flap design for {how}\n");
            let _ = writeln!(
                s,
                "Solve d/c(E) = (1 − E)√(E(1 − E))/(acos(1 − 2E) + 2√(E(1 − E))) with E = sin²φ (certified bisection on φ)"
            );
            let _ = writeln!(
                s,
                "E = {:.12}  (certified in [{:.15}, {:.15}]; exact bracket in --format json)",
                d.e,
                q_to_f64(&d.e_lo).next_down(),
                q_to_f64(&d.e_hi).next_up()
            );
            if let Some(c) = check {
                let _ = writeln!(s, "check: d/c at this E = {c:.12}");
            }
            s
        }
    })
}
