//! The model-selecting arguments shared by the physics subcommands.

use std::path::PathBuf;

use super::{InputError, load_source, parse_binding};
use aeropoly::domain::Q;
use aeropoly::model::{LoadOptions, Model};

/// A model file or built-in example, with `--set` bindings.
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
}

impl ModelArgs {
    /// Reads and parses the model.
    pub fn load(&self) -> Result<Model, InputError> {
        let options = LoadOptions {
            overrides: self.set.clone(),
            ..Default::default()
        };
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

/// Pretty JSON with a final newline.
pub fn json_string(v: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(v).expect("a JSON value always serialises");
    s.push('\n');
    s
}

/// Finite floats as JSON numbers, others as null.
pub fn num(x: f64) -> serde_json::Value {
    if x.is_finite() {
        serde_json::json!(x)
    } else {
        serde_json::Value::Null
    }
}
