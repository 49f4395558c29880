//! The `atmosphere` report: the ISA standard atmosphere at a list of
//! altitudes, in SI or US units; and its text table.

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::super::root::finite;
use super::{ReportError, shown};
use crate::model::Units;
use crate::physics::atmosphere::{FT, isa};

/// The most altitudes of one table.
pub const MAX_ALTITUDES: usize = 10_000;

/// The JSON report of `aeropoly atmosphere`: one row per altitude.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(transparent)]
pub struct AtmosphereReport(pub Vec<AtmosphereRow>);

/// The atmosphere at one altitude.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum AtmosphereRow {
    /// SI: m, K, Pa, kg/m³, m/s.
    Si(SiRow),
    /// US customary: ft, °R, psf, slug/ft³, ft/s.
    Us(UsRow),
}

/// One row in SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct SiRow {
    /// Geopotential altitude, m.
    pub altitude_m: Option<f64>,
    /// Temperature, K.
    pub temperature_K: Option<f64>,
    /// Pressure, Pa.
    pub pressure_Pa: Option<f64>,
    /// Density, kg/m³.
    pub density_kg_m3: Option<f64>,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_s: Option<f64>,
}

/// One row in US customary units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct UsRow {
    /// Geopotential altitude, ft.
    pub altitude_ft: Option<f64>,
    /// Temperature, °R.
    pub temperature_R: Option<f64>,
    /// Pressure, psf.
    pub pressure_psf: Option<f64>,
    /// Density, slug/ft³.
    pub density_slug_ft3: Option<f64>,
    /// Speed of sound, ft/s.
    pub speed_of_sound_ft_s: Option<f64>,
}

impl AtmosphereRow {
    fn values(&self) -> [f64; 5] {
        match self {
            AtmosphereRow::Si(r) => [
                r.altitude_m,
                r.temperature_K,
                r.pressure_Pa,
                r.density_kg_m3,
                r.speed_of_sound_m_s,
            ],
            AtmosphereRow::Us(r) => [
                r.altitude_ft,
                r.temperature_R,
                r.pressure_psf,
                r.density_slug_ft3,
                r.speed_of_sound_ft_s,
            ],
        }
        .map(shown)
    }
}

impl AtmosphereReport {
    /// The atmosphere at `altitudes` (default 0 to 20 km, or 0 to 65 000 ft).
    pub fn new(altitudes: &[f64], units: Units) -> Result<Self, ReportError> {
        if altitudes.len() > MAX_ALTITUDES {
            return Err(ReportError::TooManyAltitudes { max: MAX_ALTITUDES });
        }
        let us = units == Units::Us;
        let alts: Vec<f64> = if altitudes.is_empty() {
            if us {
                (0..=13).map(|i| i as f64 * 5000.0).collect()
            } else {
                (0..=20).map(|i| i as f64 * 1000.0).collect()
            }
        } else {
            altitudes.to_vec()
        };
        let rows = alts
            .into_iter()
            .map(|h| {
                let a =
                    isa(if us { h * FT } else { h }).map_err(|source| ReportError::Altitude { given: h, source })?;
                Ok(if us {
                    AtmosphereRow::Us(UsRow {
                        altitude_ft: finite(h),
                        temperature_R: finite(a.temperature_rankine()),
                        pressure_psf: finite(a.pressure_psf()),
                        density_slug_ft3: finite(a.density_slug_ft3()),
                        speed_of_sound_ft_s: finite(a.speed_of_sound_ft_s()),
                    })
                } else {
                    AtmosphereRow::Si(SiRow {
                        altitude_m: finite(h),
                        temperature_K: finite(a.temperature),
                        pressure_Pa: finite(a.pressure),
                        density_kg_m3: finite(a.density),
                        speed_of_sound_m_s: finite(a.speed_of_sound),
                    })
                })
            })
            .collect::<Result<Vec<_>, ReportError>>()?;
        Ok(AtmosphereReport(rows))
    }

    /// The text table.
    pub fn text(&self) -> String {
        let us = matches!(self.0.first(), Some(AtmosphereRow::Us(_)));
        let mut s = String::from("International Standard Atmosphere (1976), geopotential altitude\n");
        let _ = writeln!(
            s,
            "{:>10}  {:>10}  {:>12}  {:>12}  {:>10}",
            if us { "h [ft]" } else { "h [m]" },
            if us { "T [°R]" } else { "T [K]" },
            if us { "p [psf]" } else { "p [Pa]" },
            if us { "ρ [slug/ft³]" } else { "ρ [kg/m³]" },
            if us { "a [ft/s]" } else { "a [m/s]" }
        );
        for row in &self.0 {
            let r = row.values();
            let _ = writeln!(
                s,
                "{:>10.0}  {:>10.2}  {:>12.5e}  {:>12.5e}  {:>10.2}",
                r[0], r[1], r[2], r[3], r[4]
            );
        }
        s
    }
}
