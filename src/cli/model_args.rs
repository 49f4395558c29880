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

impl From<ReportError> for InputError {
    fn from(e: ReportError) -> Self {
        InputError(e.to_string())
    }
}
