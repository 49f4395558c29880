//! `aeropoly matchpoint`: divergence and reversal roots in physical units, the
//! compressibility match point at the model's altitude and over altitude
//! (the report is `aeropoly::report::physics::matchpoint`).

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat};
use aeropoly::report::json::pretty;
use aeropoly::report::physics::ReportError;
use aeropoly::report::physics::matchpoint::MatchpointReport;

/// Arguments of `matchpoint`.
#[derive(clap::Args)]
pub struct MatchpointArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitudes for the table (ft for psf models, m for Pa); default 0 to 20 km.
    #[arg(long, value_delimiter = ',')]
    altitudes: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `matchpoint`.
pub fn run(args: MatchpointArgs) -> Result<String, InputError> {
    let limits = args.model.limits.clone();
    limits.run(move || {
        let model = args.model.load()?;
        // The table's altitudes come from `--altitudes`.
        let report = MatchpointReport::new(&model, &args.altitudes).map_err(|e| match e {
            ReportError::Altitude { given, source } => InputError(format!("--altitudes {given}: {source}")),
            ReportError::TooManyAltitudes { max } => InputError(format!("--altitudes: at most {max} values")),
            e => e.into(),
        })?;
        Ok(match (args.format, &model.reference) {
            (PhysFormat::Text, Some(r)) => report.text(&model.title, r),
            _ => pretty(&report),
        })
    })
}
