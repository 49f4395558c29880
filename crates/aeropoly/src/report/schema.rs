//! The JSON Schemas of the reports, generated from the report types
//! (`schemars`), so a schema cannot drift from what the reports print.
//! `docs/report.schema.json` is [`report_schema`]`("analyze")`; a test fails
//! when the committed file differs.

use schemars::{JsonSchema, SchemaGenerator};
use serde_json::Value;

use super::physics::{
    assumed_modes::AssumedModesReport, atmosphere::AtmosphereReport, continuous::ContinuousReport,
    equilibria::EquilibriaReport, flap::FlapReport, flap_design::FlapDesignReport, frequencies::FrequenciesReport,
    matchpoint::MatchpointReport,
};
use super::sweep::SweepReport;
use super::types::AnalysisReport;

/// The subcommands with a typed JSON report, in the order `aeropoly schema --report` lists them.
pub const REPORTS: [&str; 10] = [
    "analyze",
    "matchpoint",
    "continuous",
    "frequencies",
    "assumed-modes",
    "equilibria",
    "flap",
    "flap-design",
    "atmosphere",
    "sweep",
];

/// The schema of `T`, with `$schema`, `title` and `description` first for readers.
fn schema_of<T: JsonSchema>() -> Value {
    let mut value = SchemaGenerator::default().into_root_schema_for::<T>().to_value();
    if let Some(obj) = value.as_object_mut() {
        let mut ordered = serde_json::Map::new();
        for key in ["$schema", "title", "description"] {
            if let Some(v) = obj.shift_remove(key) {
                ordered.insert(key.into(), v);
            }
        }
        ordered.append(obj);
        *obj = ordered;
    }
    value
}

/// The JSON Schema (2020-12) of the JSON report of the subcommand `name`
/// (one of [`REPORTS`]), or `None` for a subcommand without one.
pub fn report_schema(name: &str) -> Option<Value> {
    Some(match name {
        "analyze" => schema_of::<AnalysisReport>(),
        "matchpoint" => schema_of::<MatchpointReport>(),
        "continuous" => schema_of::<ContinuousReport>(),
        "frequencies" => schema_of::<FrequenciesReport>(),
        "assumed-modes" => schema_of::<AssumedModesReport>(),
        "equilibria" => schema_of::<EquilibriaReport>(),
        "flap" => schema_of::<FlapReport>(),
        "flap-design" => schema_of::<FlapDesignReport>(),
        "atmosphere" => schema_of::<AtmosphereReport>(),
        "sweep" => schema_of::<SweepReport>(),
        _ => return None,
    })
}
