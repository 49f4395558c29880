//! `aeropoly continuous`: a `[continuous]` wing solved by its chain models
//! for increasing N and by its transcendental divergence condition directly,
//! or the equal-springs table (the reports are
//! `aeropoly::report::physics::continuous`).

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat};
use aeropoly::domain::{Q, parse_rational};
use aeropoly::report::json::pretty;
use aeropoly::report::physics::continuous::{EqualSpringsReport, WingReport};

/// Arguments of `continuous`.
#[derive(clap::Args)]
pub struct ContinuousArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Chain sizes N (each should double the one before); default 25, 50, 100, 200, 400.
    #[arg(long, value_delimiter = ',')]
    elements: Vec<usize>,
    /// Relative precision of each certified root, in bits (8 to 200).
    #[arg(long, default_value_t = 50)]
    bits: u32,
    /// Instead: a table of the divergence of a wing between two equal springs for these
    /// stiffness ratios kb/GJ (homework 2.9's β; aeropoly's β = GJ/(kb) is the inverse).
    #[arg(long, value_delimiter = ',', value_parser = parse_rational, allow_hyphen_values = true)]
    equal_springs: Vec<Q>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `continuous`.
pub fn run(args: ContinuousArgs) -> Result<String, InputError> {
    let limits = args.model.limits.clone();
    limits.run(move || {
        if !args.equal_springs.is_empty() {
            let report = EqualSpringsReport::new(&args.equal_springs)?;
            return Ok(match args.format {
                PhysFormat::Json => pretty(&report),
                PhysFormat::Text => report.text(),
            });
        }
        let model = args.model.load()?;
        let Some(spec) = &model.continuous else {
            return Err(InputError("the model has no [continuous] section".into()));
        };
        let report = WingReport::new(spec, &args.elements, args.bits)?;
        Ok(match args.format {
            PhysFormat::Json => pretty(&report),
            PhysFormat::Text => report.text(&model.title, spec),
        })
    })
}
