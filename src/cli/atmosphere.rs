//! `aeropoly atmosphere`: the ISA standard atmosphere table (the report is
//! `aeropoly::report::physics::atmosphere`).

use super::InputError;
use super::guard::Timeout;
use super::model_args::PhysFormat;
use aeropoly::model::Units;
use aeropoly::report::json::pretty;
use aeropoly::report::physics::atmosphere::AtmosphereReport;

/// Arguments of `atmosphere`.
#[derive(clap::Args)]
pub struct AtmosphereArgs {
    /// Altitudes (geopotential); default 0 to the ceiling in steps.
    pub altitudes: Vec<f64>,
    /// Units: `si` (m, K, Pa, kg/m³, m/s) or `us` (ft, °R, psf, slug/ft³, ft/s).
    #[arg(long, value_enum, default_value_t = UnitArg::Si)]
    pub units: UnitArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    pub format: PhysFormat,
    /// Time limit.
    #[command(flatten)]
    pub timeout: Timeout,
}

/// Unit systems.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum UnitArg {
    /// SI.
    Si,
    /// US customary.
    Us,
}

/// Runs `atmosphere`.
pub fn run(args: AtmosphereArgs) -> Result<String, InputError> {
    let timeout = args.timeout.clone();
    timeout.run(move || {
        let units = match args.units {
            UnitArg::Si => Units::Si,
            UnitArg::Us => Units::Us,
        };
        let report = AtmosphereReport::new(&args.altitudes, units)?;
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(),
        })
    })
}
