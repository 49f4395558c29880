//! The derivation's closing sections: the check against the printed
//! reference results and the analysis's warnings.

use super::blocks::{Block, Context, t};

/// The `[expected]` comparisons as a table (nothing when there are none).
pub(super) fn checks(cx: &Context) -> Vec<Block> {
    let checks = &cx.analysis.checks;
    if checks.is_empty() {
        return Vec::new();
    }
    let rows = checks
        .iter()
        .map(|c| {
            vec![
                vec![t(&c.what)],
                vec![t(&c.printed)],
                vec![t(&c.computed)],
                vec![t(c.status.describe())],
            ]
        })
        .collect();
    vec![
        Block::Heading(1, "Check against printed results".into()),
        Block::Table(
            vec![
                vec![t("quantity")],
                vec![t("printed")],
                vec![t("computed")],
                vec![t("verdict")],
            ],
            rows,
        ),
    ]
}

/// The warnings as a list (nothing when there are none).
pub(super) fn warnings(cx: &Context) -> Vec<Block> {
    let warnings = &cx.analysis.warnings;
    if warnings.is_empty() {
        return Vec::new();
    }
    vec![
        Block::Heading(1, "Warnings".into()),
        Block::List(warnings.iter().map(|w| vec![t(w.to_string())]).collect()),
    ]
}
