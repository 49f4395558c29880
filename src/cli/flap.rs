//! `aeropoly flap`: thin-aerofoil flap coefficients for a flap-to-chord ratio
//! (the report is `aeropoly::report::physics::flap`).

use super::InputError;
use super::guard::Timeout;
use super::model_args::PhysFormat;
use aeropoly::report::json::pretty;
use aeropoly::report::physics::flap::FlapReport;

/// Arguments of `flap`.
#[derive(clap::Args)]
pub struct FlapArgs {
    /// E, the flap-to-chord ratio (0 < E ≤ 1).
    ratio: f64,
    /// e/c, the aerodynamic centre's offset ahead of the shear centre, for q_R/q_D = e/d.
    #[arg(long)]
    e_over_c: Option<f64>,
    /// Significant digits of the exact decimals printed for use in models (1 to 15).
    #[arg(long, default_value_t = 6)]
    digits: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
    /// Time limit.
    #[command(flatten)]
    timeout: Timeout,
}

/// Runs `flap`.
pub fn run(args: FlapArgs) -> Result<String, InputError> {
    let timeout = args.timeout.clone();
    timeout.run(move || {
        let report = FlapReport::new(args.ratio, args.e_over_c, args.digits)?;
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(args.digits, args.e_over_c),
        })
    })
}
