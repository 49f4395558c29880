//! The "physical results" section of the `analyze` report, for models with
//! `[reference]`, `[continuous]` or a mass matrix: roots as dynamic pressures,
//! speeds and match points, the continuous wing's exact value next to its
//! chain's, and the natural frequencies at q̄ = 0. The submodules hold the
//! typed reports of the physics subcommands, one each, with their text.

pub mod assumed_modes;
pub mod atmosphere;
pub mod continuous;
pub mod equilibria;
pub mod flap;
pub mod flap_design;
pub mod frequencies;
pub mod matchpoint;
pub mod sweep;

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::root::{RootReport, finite};
use crate::analysis::{Analysis, CertifiedRoot, to_param};
use crate::domain::{Q, int};
use crate::model::Model;
use crate::numeric::q_to_f64;
use crate::physics::continuous::analytic_qbar;
use crate::physics::dimensional::{DimensionalRoot, dimensional, flight_condition};
use crate::physics::frequencies::{frequency_polynomial, squared_frequencies};
use crate::physics::rayleigh_ritz::exact_qbar;
use crate::poly::UPoly;

/// Why a physics report cannot be built from these inputs (the CLI exits 2
/// with this message).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ReportError {
    /// The model lacks the section or matrix the report needs.
    #[error("the model has no {0}")]
    MissingSection(&'static str),
    /// Free symbols must be bound first.
    #[error("bind the free symbols first (--set): {}", .0.join(", "))]
    FreeSymbols(Vec<String>),
    /// An argument is out of its range or inconsistent.
    #[error("{0}")]
    Argument(String),
    /// The model or the inputs do not give what the report needs.
    #[error("{0}")]
    Unsupported(String),
}

/// A float that a text table prints (NaN for a missing value, as before).
pub(crate) fn shown(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::NAN)
}

/// The divergence and reversal roots: (what, q̄), named as every
/// subcommand names them (`divergence`, ``reversal of `lift` ``).
pub fn critical(a: &Analysis) -> Vec<(String, f64)> {
    a.critical_pressures()
        .into_iter()
        .map(|(name, q)| {
            (
                name.map_or("divergence".to_string(), |n| format!("reversal of `{n}`")),
                q,
            )
        })
        .collect()
}

/// One root in physical units, the shape shared by `analyze` (`physics.roots`)
/// and `matchpoint`: the speed and Mach number at the model's altitude
/// without compressibility, and the Prandtl–Glauert match point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DimensionalReport {
    /// `divergence` or ``reversal of `NAME` ``.
    pub what: String,
    /// The root q̄.
    pub qbar: Option<f64>,
    /// The dynamic pressure q = q̄ · qbar_to_q.
    pub q: Option<f64>,
    /// The equivalent airspeed.
    pub eas: Option<f64>,
    /// The true airspeed at the altitude, incompressible (null without an altitude).
    pub speed_incompressible: Option<f64>,
    /// The Mach number at that speed (null without an altitude).
    pub mach_incompressible: Option<f64>,
    /// Where q_crit(M) = ½ρa²M² with the Prandtl–Glauert correction.
    pub match_point: Option<MatchPointReport>,
}

/// The compressible match point of one root.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MatchPointReport {
    /// The Mach number.
    pub mach: Option<f64>,
    /// The true airspeed.
    pub speed: Option<f64>,
    /// The dynamic pressure.
    pub q: Option<f64>,
    /// Above M 0.8, where the correction is not trustworthy.
    pub beyond_prandtl_glauert: bool,
}

impl DimensionalReport {
    /// The report of one root in physical units.
    pub fn new(what: &str, d: &DimensionalRoot) -> Self {
        DimensionalReport {
            what: what.to_string(),
            qbar: finite(d.qbar),
            q: finite(d.q),
            eas: finite(d.eas),
            speed_incompressible: d.at_altitude.and_then(|(v, _)| finite(v)),
            mach_incompressible: d.at_altitude.and_then(|(_, m)| finite(m)),
            match_point: d.match_point.map(|m| MatchPointReport {
                mach: finite(m.mach),
                speed: finite(m.speed),
                q: finite(m.pressure),
                beyond_prandtl_glauert: m.beyond_prandtl_glauert,
            }),
        }
    }
}

/// The physical results of `analyze` (its `physics` key).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PhysicsReport {
    /// Divergence and reversal in physical units (with `[reference]`).
    pub roots: Vec<DimensionalReport>,
    /// The pressure unit, `psf` or `Pa` (with `[reference]`).
    pub units: Option<String>,
    /// A `[continuous]` wing: this chain against the continuous wing.
    pub continuous: Option<ContinuousSection>,
    /// An `[assumed_modes]` model: the estimate against the continuous wing.
    pub assumed_modes: Option<AssumedModesSection>,
    /// The roots of `omega2_polynomial`, each counted by its multiplicity.
    pub omega2_at_zero: Option<Vec<RootReport>>,
    /// det(K(0) − ω²M) in ω², ascending.
    pub omega2_polynomial: Option<Vec<String>>,
}

/// A `[continuous]` wing's chain divergence against the continuous wing's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContinuousSection {
    /// Segments of the chain.
    pub elements: usize,
    /// The chain's q̄_D.
    pub chain_qbar: Option<f64>,
    /// The continuous wing's q̄_D.
    pub continuous_qbar: Option<f64>,
    /// The continuous wing's divergence dynamic pressure, with `qbar_to_q`.
    pub q_divergence: Option<f64>,
    /// The chain's divergence dynamic pressure, with `qbar_to_q`.
    pub chain_q_divergence: Option<f64>,
}

/// An `[assumed_modes]` estimate against the continuous wing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AssumedModesSection {
    /// Number of assumed shapes.
    pub shapes: usize,
    /// The Rayleigh–Ritz q̄_D (an upper bound).
    pub estimate_qbar: Option<f64>,
    /// The exact continuous q̄_D, for a uniform wing.
    pub continuous_qbar: Option<f64>,
}

struct Physical {
    dimensional: Vec<(String, DimensionalRoot)>,
    condition_error: Option<String>,
    continuous: Option<(usize, f64, f64, Option<f64>)>,
    /// det(K(0) − ω²M) in ω² and its certified roots.
    omega2_at_zero: Option<(UPoly<Q>, Vec<CertifiedRoot>)>,
    /// (shapes, Rayleigh–Ritz q̄_D, exact continuous q̄_D if uniform).
    assumed_modes: Option<(usize, f64, Option<f64>)>,
}

fn compute(model: &Model, a: &Analysis) -> Option<Physical> {
    if model.reference.is_none() && model.continuous.is_none() && model.mass.is_none() && model.assumed_modes.is_none()
    {
        return None;
    }
    let mut p = Physical {
        dimensional: Vec::new(),
        condition_error: None,
        continuous: None,
        omega2_at_zero: None,
        assumed_modes: None,
    };
    if let Some(r) = &model.reference {
        let fc = flight_condition(r).unwrap_or_else(|e| {
            p.condition_error = Some(e);
            None
        });
        p.dimensional = critical(a)
            .into_iter()
            .map(|(w, q)| (w, dimensional(q, r, fc.as_ref())))
            .collect();
    }
    if let Some(c) = &model.continuous
        && let Some(r) = &a.roots
        && let Ok(d) = r.divergence()
    {
        p.continuous = Some((
            c.elements,
            d.root.value,
            analytic_qbar(&c.root, &c.tip),
            c.qbar_to_q().map(|k| q_to_f64(&k)),
        ));
    }
    if let Some(am) = &model.assumed_modes
        && let Some(r) = &a.roots
        && let Ok(d) = r.divergence()
    {
        let exact = exact_qbar(am, 53).map(|(lo, hi)| q_to_f64(&((lo + hi) / int(2))));
        p.assumed_modes = Some((am.shapes.len(), d.root.value, exact));
    }
    if let Some(m) = &model.mass
        && model.free_symbols().is_empty()
    {
        let w = model.symbols.names().len();
        p.omega2_at_zero = frequency_polynomial(&model.stiffness, m, w).and_then(|f| {
            let at_zero = f.substitute(0, &int(0)).to_rational_upoly(w)?;
            let roots = squared_frequencies(&f, w, &int(0))?;
            Some((at_zero, roots.iter().map(CertifiedRoot::from_real).collect()))
        });
    }
    Some(p)
}

/// The text section, empty for a model without physical data.
pub fn text(model: &Model, a: &Analysis) -> String {
    let Some(p) = compute(model, a) else {
        return String::new();
    };
    let mut s = String::from("\nPhysical results:\n");
    if let Some(r) = &model.reference {
        let (pu, vu) = (r.units.pressure(), r.units.speed());
        if let Some(e) = &p.condition_error {
            let _ = writeln!(s, "  warning: {e}");
        }
        for (w, d) in &p.dimensional {
            let _ = write!(s, "  {w}: q = {:.2} {pu}, EAS = {:.1} {vu}", d.q, d.eas);
            if let Some((v, m)) = d.at_altitude {
                let _ = write!(s, "; incompressible V = {v:.1} {vu}, M = {m:.3}");
            }
            s.push('\n');
            if let Some(mp) = d.match_point {
                let _ = writeln!(
                    s,
                    "    Prandtl–Glauert match point: M = {:.4}, V = {:.1} {vu}{}",
                    mp.mach,
                    mp.speed,
                    if mp.beyond_prandtl_glauert {
                        " (warning: above M 0.8, the correction is not trustworthy)"
                    } else {
                        ""
                    }
                );
            }
        }
        s.push_str("  (table over altitude: `aeropoly matchpoint`)\n");
    }
    if let Some((n, chain, exact, to_q)) = p.continuous {
        let _ = writeln!(
            s,
            "  continuous wing: this is its {n}-segment chain, q̄_D = {chain:.6} (λL = {:.6}); the continuous wing has q̄_D = {exact:.6} (λL = {:.6}), chain error {:.2} % (convergence: `aeropoly continuous`)",
            chain.sqrt(),
            exact.sqrt(),
            100.0 * (chain - exact) / exact
        );
        if let Some(k) = to_q {
            let _ = writeln!(
                s,
                "  divergence dynamic pressure q_D = q̄_D·GJ/(c e c_lα L²) = {:.6} (continuous wing; chain {:.6})",
                k * exact,
                k * chain
            );
        }
    }
    if let Some((n, estimate, exact)) = p.assumed_modes {
        let _ = match exact {
            Some(e) => writeln!(
                s,
                "  assumed modes: with {n} shape(s) q̄_D = {estimate:.6} (λL = {:.6}); the continuous wing has q̄_D = {e:.6} (λL = {:.6}), estimate {:+.3} % (an upper bound; per number of shapes: `aeropoly assumed-modes`)",
                estimate.sqrt(),
                e.sqrt(),
                100.0 * (estimate - e) / e
            ),
            None => writeln!(
                s,
                "  assumed modes: with {n} shape(s) q̄_D = {estimate:.6}, an upper bound on the wing's (non-uniform: no closed form to compare with)"
            ),
        };
    }
    if let Some((_, w2)) = &p.omega2_at_zero {
        let list: Vec<String> = w2.iter().map(super::text::root_text).collect();
        let _ = writeln!(
            s,
            "  squared natural frequencies at q̄ = 0: {} (ω(q̄): `aeropoly frequencies`)",
            list.join(", ")
        );
    }
    s
}

impl PhysicsReport {
    /// The section of `model`'s report, `None` for a model without physical data.
    pub fn new(model: &Model, a: &Analysis) -> Option<Self> {
        let p = compute(model, a)?;
        Some(PhysicsReport {
            roots: p.dimensional.iter().map(|(w, d)| DimensionalReport::new(w, d)).collect(),
            units: model.reference.as_ref().map(|r| r.units.pressure().to_string()),
            continuous: p.continuous.map(|(n, chain, exact, to_q)| ContinuousSection {
                elements: n,
                chain_qbar: finite(chain),
                continuous_qbar: finite(exact),
                q_divergence: to_q.and_then(|k| finite(k * exact)),
                chain_q_divergence: to_q.and_then(|k| finite(k * chain)),
            }),
            assumed_modes: p.assumed_modes.map(|(n, estimate, exact)| AssumedModesSection {
                shapes: n,
                estimate_qbar: finite(estimate),
                continuous_qbar: exact.and_then(finite),
            }),
            omega2_at_zero: p.omega2_at_zero.as_ref().map(|(_, rs)| RootReport::list(rs)),
            omega2_polynomial: p
                .omega2_at_zero
                .as_ref()
                .map(|(f, _)| super::coefficient_strings(&to_param(f), &Default::default())),
        })
    }
}

/// The JSON section, `None` for a model without physical data.
pub fn json(model: &Model, a: &Analysis) -> Option<Value> {
    PhysicsReport::new(model, a).map(|p| serde_json::to_value(p).expect("a report always serialises"))
}
