//! The `assumed-modes` report: an `[assumed_modes]` (Rayleigh–Ritz) model's
//! estimates with 1, 2, …, n shapes, their boundary conditions, and the
//! exact continuous value they bound from above; with its text.

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::super::root::finite;
use super::shown;
use crate::domain::{Q, int};
use crate::model::{AssumedModes, TipCondition};
use crate::numeric::q_to_f64;
use crate::physics::rayleigh_ritz::{estimates, exact_qbar};

/// The JSON report of `aeropoly assumed-modes`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AssumedModesReport {
    /// The assumed shapes and which natural conditions they meet.
    pub shapes: Vec<ShapeReport>,
    /// The estimate with the first 1, 2, …, n shapes.
    pub estimates: Vec<EstimateReport>,
    /// The exact continuous q̄_D (uniform wings only).
    pub exact_qbar: Option<f64>,
    /// Its exact rational bracket.
    #[serde(with = "crate::report::exact::option_pair")]
    #[schemars(with = "Option<[String; 2]>")]
    pub exact_qbar_bracket: Option<[Q; 2]>,
}

/// One assumed shape.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShapeReport {
    /// The shape f(u) as written.
    pub shape: String,
    /// Meets the natural root condition (null: none applies).
    pub natural_root: Option<bool>,
    /// Meets the natural tip condition (null: none applies).
    pub natural_tip: Option<bool>,
}

/// The Rayleigh–Ritz estimate with the first `shapes` shapes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EstimateReport {
    /// Number of shapes.
    pub shapes: usize,
    /// Δ_k(q̄).
    pub characteristic: String,
    /// The lowest positive root of Δ_k.
    pub qbar: Option<f64>,
    /// Its exact bracket.
    #[serde(with = "crate::report::exact::option_pair")]
    #[schemars(with = "Option<[String; 2]>")]
    pub qbar_bracket: Option<[Q; 2]>,
    /// The bracket lies above the exact value's (a certified upper bound).
    pub above_exact: Option<bool>,
}

impl AssumedModesReport {
    /// The estimates of `spec` against the exact continuous wing.
    pub fn new(spec: &AssumedModes) -> Self {
        let exact = exact_qbar(spec, 64);
        // Upper bound, certified: the estimate's bracket lies above the exact one.
        let above = |lo: &Q| exact.as_ref().map(|(_, hi)| lo > hi);
        AssumedModesReport {
            shapes: spec
                .shapes
                .iter()
                .zip(&spec.natural_conditions())
                .map(|((t, _), nc)| ShapeReport {
                    shape: t.clone(),
                    natural_root: nc.root,
                    natural_tip: nc.tip,
                })
                .collect(),
            estimates: estimates(spec)
                .iter()
                .map(|r| EstimateReport {
                    shapes: r.shapes,
                    characteristic: r.characteristic.to_text("qbar"),
                    qbar: r.lowest.as_ref().and_then(|x| finite(q_to_f64(&x.midpoint()))),
                    qbar_bracket: r.lowest.as_ref().map(|x| [x.lo.clone(), x.hi.clone()]),
                    above_exact: r.lowest.as_ref().and_then(|x| above(&x.lo)),
                })
                .collect(),
            exact_qbar: exact
                .as_ref()
                .and_then(|(lo, hi)| finite(q_to_f64(&((lo + hi) / int(2))))),
            exact_qbar_bracket: exact.as_ref().map(|(lo, hi)| [lo.clone(), hi.clone()]),
        }
    }

    /// The text report, headed by the model's title; `tip` names the natural tip condition.
    pub fn text(&self, title: &str, tip: &TipCondition) -> String {
        let mut s = format!("{title}\n");
        let _ = writeln!(
            s,
            "Rayleigh–Ritz (assumed modes), u = x/L, q̄ = q c e c_lα L²/GJ; K_S = ∫ GJ fᵢ′fⱼ′ (+ springs), K_A = ∫ c e c_lα fᵢfⱼ, exact.\n"
        );
        let _ = writeln!(
            s,
            "Shapes and boundary conditions (essential ones are required and met):"
        );
        let mark = |b: Option<bool>| match b {
            Some(true) => "met",
            Some(false) => "not met",
            None => "-",
        };
        let tip = match tip {
            TipCondition::Free => "θ′(1) = 0",
            TipCondition::Clamped => "(clamped)",
            TipCondition::Spring { .. } => "θ′(1) = −θ(1)/β",
        };
        for sh in &self.shapes {
            let _ = writeln!(
                s,
                "  f = {:<24} natural root θ′(0) = θ(0)/β: {:<8} natural tip {tip}: {}",
                sh.shape,
                mark(sh.natural_root),
                mark(sh.natural_tip)
            );
        }
        let _ = writeln!(
            s,
            "\n{:>6}  {:>16}  {:>12}  {:>12}  upper bound (certified)",
            "shapes", "q̄₁ estimate", "λL", "error"
        );
        for r in &self.estimates {
            if r.qbar_bracket.is_none() {
                let _ = writeln!(s, "{:>6}  no positive root", r.shapes);
                continue;
            }
            let v = shown(r.qbar);
            let _ = writeln!(
                s,
                "{:>6}  {:>16.10}  {:>12.8}  {:>12}  {}",
                r.shapes,
                v,
                v.sqrt(),
                self.exact_qbar
                    .map(|e| format!("{:.3e}", v - e))
                    .unwrap_or_else(|| "-".into()),
                match r.above_exact {
                    Some(true) => "yes",
                    Some(false) => "no (check the shapes)",
                    None => "-",
                }
            );
        }
        let end = q_to_f64;
        match (&self.exact_qbar_bracket, self.exact_qbar) {
            (Some([lo, hi]), Some(m)) => {
                let _ = writeln!(
                    s,
                    "\nContinuous wing (exact): q̄_D = {m:.12}, λL = {:.12} (bracket [{:.15}, {:.15}], certified)",
                    m.sqrt(),
                    end(lo),
                    end(hi)
                );
            }
            _ => {
                let _ = writeln!(
                    s,
                    "\nNon-uniform stiffness or lift: no closed-form continuous value to compare with."
                );
            }
        }
        s
    }
}
