//! `aeropoly frequencies`: natural frequencies ω(q̄) from det(K(q̄) − ω²M) = 0
//! (the report is `aeropoly::report::physics::frequencies`).

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat};
use aeropoly::domain::{Q, parse_rational};
use aeropoly::report::json::pretty;
use aeropoly::report::physics::frequencies::FrequenciesReport;

/// Arguments of `frequencies`.
#[derive(clap::Args)]
pub struct FrequenciesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Largest q̄ of the sweep (exact decimal or fraction); default 1.25 × divergence, or 1.
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true)]
    qbar_max: Option<Q>,
    /// Number of steps of the sweep (1 to 1000).
    #[arg(long, default_value_t = 10)]
    steps: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `frequencies`.
pub fn run(args: FrequenciesArgs) -> Result<String, InputError> {
    let limits = args.model.limits.clone();
    limits.run(move || {
        let model = args.model.load()?;
        let report = FrequenciesReport::new(&model, args.qbar_max.clone(), args.steps)?;
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(&model.title),
        })
    })
}
