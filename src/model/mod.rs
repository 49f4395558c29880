//! Aeroelastic models: the expression language, the TOML model file and the
//! assembled [`Model`] with K(q̄) as a matrix of exact polynomials.

mod assumed_modes;
mod continuous;
pub mod expr;
mod file;
mod flap;
#[allow(clippy::module_inception)]
mod model;
mod reference;
pub mod schema;

pub use assumed_modes::{
    ASSUMED_MODES_KEYS, AssumedModes, MAX_SHAPES, NaturalConditions, integrate, read_assumed_modes,
};
pub use continuous::{
    CONTINUOUS_KEYS, ContinuousSpec, MAX_CHAIN, MAX_ELEMENTS, RootCondition, TipCondition, chain_entries,
};
pub use file::{LoadOptions, Location, MAX_DOFS, ModelError, ModelErrorKind, parse_model};
pub use flap::{FLAP_KEYS, FLAP_PARAMETERS, expand_flap, flap_coefficients, rounded_decimal};
pub use model::{Crossover, Expected, ExpectedOutput, Input, Model, Output, PrintedNumber};
pub use reference::{REFERENCE_KEYS, Reference, Units};
