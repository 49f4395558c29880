//! The model-selecting arguments shared by the physics subcommands, with
//! their time and size limits.

use std::path::PathBuf;

use super::guard::Limits;
use super::{InputError, load_source, parse_binding};
use aeropoly::domain::Q;
use aeropoly::model::Model;
use aeropoly::report::physics::ReportError;

/// A model file or built-in example, with `--set` bindings and limits.
#[derive(clap::Args)]
pub struct ModelArgs {
    /// The model file (TOML).
    #[arg(required_unless_present = "example", conflicts_with = "example")]
    pub file: Option<PathBuf>,
    /// Use a built-in example instead (see `aeropoly examples`).
    #[arg(long, value_name = "NAME")]
    pub example: Option<String>,
    /// Bind a parameter or free symbol to an exact value (decimal or fraction).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_binding)]
    pub set: Vec<(String, Q)>,
    /// Time and size limits.
    #[command(flatten)]
    pub limits: Limits,
}

impl ModelArgs {
    /// Reads and parses the model.
    pub fn load(&self) -> Result<Model, InputError> {
        let options = self.limits.load_options(self.set.clone());
        load_source(self.file.as_deref(), self.example.as_deref(), &options)
    }
}

/// Output formats of the physics subcommands.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum PhysFormat {
    /// Plain text for people.
    Text,
    /// JSON for programs.
    Json,
}

/// The CLI's message for a report error: the argument errors name the flag
/// that gave the value; the others are the library's message.
pub fn report_message(e: &ReportError) -> String {
    use aeropoly::domain::format_rational;
    use aeropoly::report::physics::{MAX_BITS, MIN_BITS};
    match e {
        ReportError::FreeSymbols(names) => format!("bind the free symbols first (--set): {}", names.join(", ")),
        ReportError::TooManyRatios { max } => format!("--equal-springs: at most {max} values"),
        ReportError::RatioOutOfRange { ratio } => {
            format!(
                "--equal-springs {}: kb/GJ must be in [1e-6, 1e6]",
                format_rational(ratio)
            )
        }
        ReportError::ChainSizeOutOfRange { n, max } => format!("--elements {n}: N must be from 1 to {max}"),
        ReportError::TooManyChainSizes { max } => format!("--elements: at most {max} sizes"),
        ReportError::BitsOutOfRange { .. } => format!("--bits must be from {MIN_BITS} to {MAX_BITS}"),
        ReportError::StepsOutOfRange { max, .. } => format!("--steps must be from 1 to {max}"),
        ReportError::QbarMaxNotPositive(_) => "--qbar-max must be positive".into(),
        ReportError::DigitsOutOfRange { .. } => "--digits must be from 1 to 15".into(),
        ReportError::EOverCNotFinite => "--e-over-c must be a finite number".into(),
        ReportError::ReversalRatioNotPositive => "--reversal-ratio and --e-over-c must be positive".into(),
        e => e.to_string(),
    }
}

impl From<ReportError> for InputError {
    fn from(e: ReportError) -> Self {
        InputError(report_message(&e))
    }
}
