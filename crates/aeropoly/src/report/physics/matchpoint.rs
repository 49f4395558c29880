//! The `matchpoint` report: divergence and reversal roots in physical
//! units, the compressibility match point at the model's altitude and over
//! a table of altitudes, and its text.

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::super::root::finite;
use super::{DimensionalReport, ReportError, critical, shown};
use crate::analysis::{AnalysisOptions, analyze};
use crate::domain::format_rational;
use crate::model::{Model, Reference, Units};
use crate::numeric::q_to_f64;
use crate::physics::atmosphere::{CEILING, FT, isa};
use crate::physics::dimensional::{FlightCondition, dimensional, flight_condition};
use crate::physics::matchpoint::PG_LIMIT;

/// The most altitudes of one table.
pub const MAX_ALTITUDES: usize = 1000;

/// The JSON report of `aeropoly matchpoint`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MatchpointReport {
    /// The pressure unit, `psf` or `Pa`.
    pub units: String,
    /// q = q̄ · qbar_to_q.
    pub qbar_to_q: Option<f64>,
    /// The model's altitude, density and speed of sound (null without an altitude).
    pub flight_condition: Option<FlightConditionReport>,
    /// The roots at the model's flight condition.
    pub roots: Vec<DimensionalReport>,
    /// The roots per altitude of the standard atmosphere.
    pub altitude_table: Vec<AltitudeRowReport>,
}

/// A flight condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FlightConditionReport {
    /// Altitude (ft for psf models, m for Pa).
    pub altitude: Option<f64>,
    /// Air density.
    pub density: Option<f64>,
    /// Speed of sound.
    pub speed_of_sound: Option<f64>,
}

/// The roots at one altitude.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AltitudeRowReport {
    /// Altitude (ft for psf models, m for Pa).
    pub altitude: Option<f64>,
    /// The roots there.
    pub roots: Vec<DimensionalReport>,
}

fn condition_at(r: &Reference, h: f64) -> Result<FlightCondition, ReportError> {
    let a = isa(match r.units {
        Units::Us => h * FT,
        Units::Si => h,
    })
    .map_err(|source| ReportError::Altitude { given: h, source })?;
    Ok(match r.units {
        Units::Us => FlightCondition {
            altitude: h,
            density: a.density_slug_ft3(),
            speed_of_sound: a.speed_of_sound_ft_s(),
        },
        Units::Si => FlightCondition {
            altitude: h,
            density: a.density,
            speed_of_sound: a.speed_of_sound,
        },
    })
}

/// The default altitudes: every 5000 ft or 2 km up to the ceiling.
fn default_altitudes(units: Units) -> Vec<f64> {
    let (step, top) = match units {
        Units::Us => (5000.0, (CEILING / FT / 5000.0).floor() * 5000.0),
        Units::Si => (2000.0, CEILING),
    };
    (0..=((top / step) as usize)).map(|i| i as f64 * step).collect()
}

impl MatchpointReport {
    /// The report of `model` (which needs `[reference]`), with a table over
    /// `altitudes` (default 0 to the ceiling).
    pub fn new(model: &Model, altitudes: &[f64]) -> Result<Self, ReportError> {
        let Some(reference) = &model.reference else {
            return Err(ReportError::MissingSection(
                "[reference] section (qbar_to_q, units, altitude): nothing to convert",
            ));
        };
        if altitudes.len() > MAX_ALTITUDES {
            return Err(ReportError::TooManyAltitudes { max: MAX_ALTITUDES });
        }
        let fc = flight_condition(reference).map_err(ReportError::ReferenceAltitude)?;
        let roots = critical(&analyze(model, &AnalysisOptions::default()));
        if roots.is_empty() {
            return Err(ReportError::NoCriticalRoot);
        }
        let at = |c: Option<&FlightCondition>| -> Vec<DimensionalReport> {
            roots
                .iter()
                .map(|(w, q)| DimensionalReport::new(w, &dimensional(*q, reference, c)))
                .collect()
        };
        let alts = if altitudes.is_empty() {
            default_altitudes(reference.units)
        } else {
            altitudes.to_vec()
        };
        let altitude_table = alts
            .into_iter()
            .map(|h| {
                let c = condition_at(reference, h)?;
                Ok(AltitudeRowReport {
                    altitude: finite(h),
                    roots: at(Some(&c)),
                })
            })
            .collect::<Result<Vec<_>, ReportError>>()?;
        Ok(MatchpointReport {
            units: reference.units.pressure().to_string(),
            qbar_to_q: finite(q_to_f64(&reference.qbar_to_q)),
            flight_condition: fc.as_ref().map(|c| FlightConditionReport {
                altitude: finite(c.altitude),
                density: finite(c.density),
                speed_of_sound: finite(c.speed_of_sound),
            }),
            roots: at(fc.as_ref()),
            altitude_table,
        })
    }

    /// The text report, headed by the model's title, in the units of `r`.
    pub fn text(&self, title: &str, r: &Reference) -> String {
        let (pu, vu, lu, du) = (r.units.pressure(), r.units.speed(), r.units.length(), r.units.density());
        let mut s = format!("{title}\n");
        let _ = writeln!(s, "q = q̄ · {} {pu}", format_rational(&r.qbar_to_q));
        let _ = writeln!(
            s,
            "Compressibility: Prandtl–Glauert C_Lα = C_Lα0/√(1 − M²), so q_crit(M) = q_crit0 √(1 − M²);\n\
             match point where q_crit(M) = ½ρa²M² (reversal assumed ∝ 1/C_Lα like divergence)."
        );
        match &self.flight_condition {
            Some(c) => {
                let _ = writeln!(
                    s,
                    "Flight condition: altitude {} {lu}, ρ = {:.4e} {du}, a = {:.1} {vu}\n",
                    shown(c.altitude),
                    shown(c.density),
                    shown(c.speed_of_sound)
                );
            }
            None => s.push_str("No altitude: only dynamic pressures and equivalent airspeeds.\n\n"),
        }
        let mut warn = false;
        for d in &self.roots {
            let _ = writeln!(
                s,
                "{}: q̄ = {:.6}, q = {:.2} {pu}, EAS = {:.1} {vu}",
                d.what,
                shown(d.qbar),
                shown(d.q),
                shown(d.eas)
            );
            if self.flight_condition.is_some() {
                let _ = writeln!(
                    s,
                    "  incompressible: V = {:.1} {vu}, M = {:.4}",
                    shown(d.speed_incompressible),
                    shown(d.mach_incompressible)
                );
            }
            if let Some(m) = &d.match_point {
                let _ = writeln!(
                    s,
                    "  compressible match point: M = {:.4}, V = {:.1} {vu}, q = {:.2} {pu}{}",
                    shown(m.mach),
                    shown(m.speed),
                    shown(m.q),
                    if m.beyond_prandtl_glauert { "  (!)" } else { "" }
                );
                warn |= m.beyond_prandtl_glauert;
            }
        }
        let _ = writeln!(s, "\nMatch point over altitude (standard atmosphere):");
        let _ = write!(s, "{:>10}", format!("h [{lu}]"));
        for d in &self.roots {
            let _ = write!(s, "  {:>26}", format!("{}: M, V [{vu}]", d.what));
        }
        s.push('\n');
        for row in &self.altitude_table {
            let _ = write!(s, "{:>10.0}", shown(row.altitude));
            for d in &row.roots {
                match &d.match_point {
                    Some(m) => {
                        let cell = format!(
                            "{:.4}, {:.1}{}",
                            shown(m.mach),
                            shown(m.speed),
                            if m.beyond_prandtl_glauert { " (!)" } else { "" }
                        );
                        warn |= m.beyond_prandtl_glauert;
                        let _ = write!(s, "  {cell:>26}");
                    }
                    None => {
                        let _ = write!(s, "  {:>26}", "-");
                    }
                }
            }
            s.push('\n');
        }
        if warn {
            let _ = writeln!(
                s,
                "\n(!) warning: match point above M = {PG_LIMIT}: the Prandtl–Glauert correction is not trustworthy there (transonic flow)."
            );
        }
        s
    }
}
