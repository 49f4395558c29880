//! `aeropoly flap-design`: the flap-to-chord ratio E that puts the flap load
//! at a chosen place, with a certified bracket (the report is
//! `aeropoly::report::physics::flap_design`).

use super::InputError;
use super::guard::Timeout;
use super::model_args::PhysFormat;
use aeropoly::domain::{Q, parse_rational};
use aeropoly::report::json::pretty;
use aeropoly::report::physics::flap_design::{FlapDesignReport, FlapTarget};

/// Arguments of `flap-design`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("target").required(true).args(["d_over_c", "centre_of_pressure", "reversal_ratio"])))]
pub struct FlapDesignArgs {
    /// Target d/c: the flap load's distance behind the aerodynamic centre, per chord.
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true)]
    d_over_c: Option<Q>,
    /// Target centre of pressure of the flap load, as a fraction of chord from the
    /// leading edge (d/c = x/c − 1/4); e.g. a shear centre at 0.35.
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true)]
    centre_of_pressure: Option<Q>,
    /// Target q_R/q_D = e/d of the typical section (needs --e-over-c).
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true, requires = "e_over_c")]
    reversal_ratio: Option<Q>,
    /// e/c, the aerodynamic centre's offset ahead of the shear centre.
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true)]
    e_over_c: Option<Q>,
    /// Width of the certified bracket on φ (E = sin²φ), in bits (8 to 200).
    #[arg(long, default_value_t = 50)]
    bits: u32,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
    /// Time limit.
    #[command(flatten)]
    timeout: Timeout,
}

/// Runs `flap-design`.
pub fn run(args: FlapDesignArgs) -> Result<String, InputError> {
    let target = match (&args.d_over_c, &args.centre_of_pressure, &args.reversal_ratio) {
        (Some(t), _, _) => FlapTarget::DOverC(t.clone()),
        (_, Some(x), _) => FlapTarget::CentreOfPressure(x.clone()),
        (_, _, Some(r)) => FlapTarget::ReversalRatio {
            ratio: r.clone(),
            e_over_c: args.e_over_c.clone().unwrap_or_default(),
        },
        _ => {
            return Err(InputError(
                "give --d-over-c, --centre-of-pressure or --reversal-ratio".into(),
            ));
        }
    };
    let timeout = args.timeout.clone();
    timeout.run(move || {
        let report = FlapDesignReport::new(&target, args.bits)?;
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(&target),
        })
    })
}
