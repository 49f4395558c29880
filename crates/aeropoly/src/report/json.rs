//! The JSON report: a stable contract for programs, the serialisation of
//! the typed [`AnalysisReport`] (its schema is generated from the same
//! types: [`report_schema`](super::schema::report_schema)).

use serde_json::Value;

use super::types::AnalysisReport;
use crate::analysis::Analysis;
use crate::model::Model;

/// The JSON report of an analysis (with its `physics` section when the model has one).
pub fn report(model: &Model, a: &Analysis) -> Value {
    serde_json::to_value(AnalysisReport::new(model, a)).expect("a report always serialises")
}

/// The JSON report as pretty text with a final newline.
pub fn to_string(model: &Model, a: &Analysis) -> String {
    pretty(&AnalysisReport::new(model, a))
}

/// Any report as pretty JSON with a final newline.
pub fn pretty<T: serde::Serialize>(report: &T) -> String {
    let mut s = serde_json::to_string_pretty(report).expect("a report always serialises");
    s.push('\n');
    s
}
