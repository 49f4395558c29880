//! The `sweep` report: the roots, divergence and reversal of a model at each
//! value of one free parameter; as JSON, CSV or an aligned text table.

use std::fmt::Write;

use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::root::finite;
use super::types::RootClassName;
use crate::analysis::sweep::SweepPoint;
use crate::domain::{Q, format_rational};

/// A float that the text table prints (NaN for a missing value).
fn shown(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::NAN)
}

/// The JSON report of `aeropoly sweep`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepReport {
    /// The swept parameter.
    pub parameter: String,
    /// The first value, exact.
    pub from: String,
    /// The last value, exact.
    pub to: String,
    /// Number of values.
    pub steps: usize,
    /// Points computed on the exact path.
    pub exact_points: usize,
    /// Wall-clock time of the sweep.
    pub elapsed_ms: f64,
    /// One per value.
    pub points: Vec<SweepPointReport>,
}

/// How a sweep point was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum SweepPath {
    /// Certified exact analysis.
    Exact,
    /// f64 fast path (no brackets).
    Fast,
}

/// The results at one value of the parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepPointReport {
    /// The parameter's value.
    pub value: Option<f64>,
    /// atan(value) in degrees, with `--angle-of`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle_deg: Option<f64>,
    /// The real roots of Δ with their classes.
    pub roots: Vec<SweepRootReport>,
    /// Pairs of complex roots.
    pub complex_pairs: usize,
    /// The divergence q̄_D.
    pub divergence: Option<f64>,
    /// Per output: its reversal.
    pub reversal: IndexMap<String, Option<f64>>,
    /// `exact` or `fast`.
    pub path: SweepPath,
}

/// A root of Δ at a sweep point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepRootReport {
    /// The root.
    pub value: Option<f64>,
    /// Its class.
    pub class: RootClassName,
}

impl SweepReport {
    /// The report of a sweep of `parameter` from `from` to `to`: `points`
    /// from the sweeper, `outputs` its output names, `angle` with
    /// `--angle-of` the parameter.
    pub fn new(
        parameter: &str,
        (from, to): (&Q, &Q),
        points: &[SweepPoint],
        outputs: &[String],
        angle: bool,
        elapsed_ms: f64,
    ) -> Self {
        SweepReport {
            parameter: parameter.to_string(),
            from: format_rational(from),
            to: format_rational(to),
            steps: points.len(),
            exact_points: points.iter().filter(|p| p.exact).count(),
            elapsed_ms,
            points: points
                .iter()
                .map(|p| SweepPointReport {
                    value: finite(p.values[0]),
                    angle_deg: if angle {
                        finite(p.values[0].atan().to_degrees())
                    } else {
                        None
                    },
                    roots: p
                        .roots
                        .iter()
                        .map(|&(r, c)| SweepRootReport {
                            value: finite(r),
                            class: c.into(),
                        })
                        .collect(),
                    complex_pairs: p.complex_pairs,
                    divergence: p.divergence.and_then(finite),
                    reversal: outputs
                        .iter()
                        .zip(&p.reversals)
                        .map(|(n, r)| (n.clone(), r.and_then(finite)))
                        .collect(),
                    path: if p.exact { SweepPath::Exact } else { SweepPath::Fast },
                })
                .collect(),
        }
    }

    fn outputs(&self) -> Vec<&String> {
        self.points
            .first()
            .map(|p| p.reversal.keys().collect())
            .unwrap_or_default()
    }

    fn angle(&self) -> bool {
        self.points.iter().any(|p| p.angle_deg.is_some())
    }

    /// CSV, one row per value.
    pub fn csv(&self) -> String {
        let opt = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_default();
        let angle = self.angle();
        let mut o = String::new();
        let mut header = vec![self.parameter.clone()];
        if angle {
            header.push("angle_deg".into());
        }
        header.extend(["divergence", "real_roots", "classes", "complex_pairs"].map(String::from));
        header.extend(self.outputs().iter().map(|n| format!("reversal_{n}")));
        header.push("path".into());
        let _ = writeln!(o, "{}", header.join(","));
        for p in &self.points {
            let roots: Vec<String> = p.roots.iter().map(|r| shown(r.value).to_string()).collect();
            let classes: Vec<&str> = p.roots.iter().map(|r| r.class.name()).collect();
            let mut row = vec![shown(p.value).to_string()];
            if angle {
                row.push(opt(p.angle_deg));
            }
            row.extend([
                opt(p.divergence),
                roots.join(" "),
                classes.join(" "),
                p.complex_pairs.to_string(),
            ]);
            row.extend(p.reversal.values().map(|r| opt(*r)));
            row.push(p.path.name().into());
            let _ = writeln!(o, "{}", row.join(","));
        }
        o
    }

    /// An aligned table headed by the model's title and variable name.
    pub fn text(&self, title: &str, variable: &str) -> String {
        let name = &self.parameter;
        let angle = self.angle();
        let mut o = String::new();
        let _ = writeln!(o, "{title} — sweep of {name} over {} values", self.steps);
        let _ = write!(o, "{:>14} ", name);
        if angle {
            let _ = write!(o, "{:>12} ", "angle°");
        }
        let _ = write!(o, "{:>14}  ", format!("{variable}_D"));
        for n in self.outputs() {
            let _ = write!(o, "{:>14}  ", format!("rev {n}"));
        }
        let _ = writeln!(o, "roots (class)");
        for p in &self.points {
            let _ = write!(o, "{:>14.8} ", shown(p.value));
            if angle {
                let _ = write!(o, "{:>12.6} ", shown(p.angle_deg));
            }
            let d = p.divergence.map_or("none".to_string(), |v| format!("{v:.10}"));
            let _ = write!(o, "{d:>14}  ");
            for r in p.reversal.values() {
                let _ = write!(o, "{:>14}  ", r.map_or("none".to_string(), |v| format!("{v:.10}")));
            }
            let roots: Vec<String> = p
                .roots
                .iter()
                .map(|r| format!("{:.8} ({})", shown(r.value), r.class.name()))
                .collect();
            let complex = if p.complex_pairs > 0 {
                format!(" + {} complex pair(s)", p.complex_pairs)
            } else {
                String::new()
            };
            let _ = writeln!(
                o,
                "{}{complex}{}",
                if roots.is_empty() {
                    "none".to_string()
                } else {
                    roots.join(", ")
                },
                if p.path == SweepPath::Exact { "  [exact]" } else { "" }
            );
        }
        let _ = writeln!(
            o,
            "{} points ({} on the exact path) in {:.1} ms",
            self.points.len(),
            self.exact_points,
            self.elapsed_ms
        );
        o
    }
}

impl SweepPath {
    /// `exact` or `fast`.
    pub fn name(self) -> &'static str {
        match self {
            SweepPath::Exact => "exact",
            SweepPath::Fast => "fast",
        }
    }
}
