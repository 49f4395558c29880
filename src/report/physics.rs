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

use std::fmt::Write;

use serde_json::Value;

use super::root::{RootReport, finite};
pub use super::types::{AssumedModesSection, ContinuousSection, DimensionalReport, MatchPointReport, PhysicsReport};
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
        let list: Vec<String> = w2.iter().map(super::format::root_text).collect();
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
            roots: p
                .dimensional
                .iter()
                .map(|(w, d)| DimensionalReport::new(w, d))
                .collect(),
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
