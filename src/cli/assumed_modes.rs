//! `aeropoly assumed-modes`: an `[assumed_modes]` (Rayleigh–Ritz) model's
//! estimates with 1, 2, …, n shapes against the exact continuous value (the
//! report is `aeropoly::report::physics::assumed_modes`).

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat};
use aeropoly::model::read_assumed_modes;
use aeropoly::report::json::pretty;
use aeropoly::report::physics::assumed_modes::AssumedModesReport;

/// Arguments of `assumed-modes`.
#[derive(clap::Args)]
pub struct AssumedModesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `assumed-modes`.
pub fn run(args: AssumedModesArgs) -> Result<String, InputError> {
    let limits = args.model.limits.clone();
    limits.run(move || {
        // Loading checks the whole file (and the shapes' boundary conditions).
        let model = args.model.load()?;
        let (origin, source) = super::read_source(args.model.file.as_deref(), args.model.example.as_deref())?;
        let spec = read_assumed_modes(&source)
            .map_err(|e| InputError(super::describe(&origin, &e)))?
            .ok_or_else(|| InputError("the model has no [assumed_modes] section".into()))?;
        let report = AssumedModesReport::new(&spec);
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(&model.title, &spec.tip),
        })
    })
}
