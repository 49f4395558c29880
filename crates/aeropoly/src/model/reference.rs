//! The `[reference]` section: what q̄ means in physical units, and where the
//! wing flies.
//!
//! ```toml
//! [reference]
//! qbar_to_q = "3000"     # q = q̄ · qbar_to_q (e.g. K_T/(S e C_Lα), times 2 if q̄ was defined with 2K_T)
//! units = "psf"          # "psf" (US: slug/ft³, ft/s) or "Pa" (SI: kg/m³, m/s)
//! altitude = 35000       # optional, in ft for psf and m for Pa
//! density = 7.365e-4     # optional overrides of the standard atmosphere
//! speed_of_sound = 973
//! ```

use toml_edit::{Item, Table};

use super::error::{ModelError, ModelErrorKind};
use super::keys::{Section, Ty, key, required};
use super::read::{err, invalid, number, section};
use crate::domain::{Q, int};

/// The `[reference]` table.
pub(crate) const REFERENCE: Section = Section {
    name: "reference",
    written: "[reference]",
    doc: "What q̄ means physically and where the wing flies.",
    keys: &[
        required("qbar_to_q", Ty::Constant, "Dynamic pressure q per unit q̄."),
        key("units", Ty::OneOf(&["psf", "Pa"]), "Unit system (default Pa)."),
        key(
            "altitude",
            Ty::Constant,
            "Altitude for the standard atmosphere (ft or m).",
        ),
        key("density", Ty::Constant, "Air density, instead of the atmosphere's."),
        key(
            "speed_of_sound",
            Ty::Constant,
            "Speed of sound, instead of the atmosphere's.",
        ),
    ],
};

/// Unit systems for dimensional results.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// psf, slug/ft³, ft/s, ft.
    Us,
    /// Pa, kg/m³, m/s, m.
    Si,
}

impl Units {
    /// The pressure unit's name.
    pub fn pressure(self) -> &'static str {
        match self {
            Units::Us => "psf",
            Units::Si => "Pa",
        }
    }
    /// The speed unit's name.
    pub fn speed(self) -> &'static str {
        match self {
            Units::Us => "ft/s",
            Units::Si => "m/s",
        }
    }
    /// The length unit's name.
    pub fn length(self) -> &'static str {
        match self {
            Units::Us => "ft",
            Units::Si => "m",
        }
    }
    /// The density unit's name.
    pub fn density(self) -> &'static str {
        match self {
            Units::Us => "slug/ft³",
            Units::Si => "kg/m³",
        }
    }
}

/// The reference data of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// q per unit q̄.
    pub qbar_to_q: Q,
    /// The unit system of every number here.
    pub units: Units,
    /// Flight altitude (ft or m).
    pub altitude: Option<Q>,
    /// Density at that altitude, overriding the standard atmosphere.
    pub density: Option<Q>,
    /// Speed of sound there, overriding the standard atmosphere.
    pub speed_of_sound: Option<Q>,
}

/// Reads `[reference]` from the top table, if present.
pub fn parse_reference(top: &Table, src: &str) -> Result<Option<Reference>, ModelError> {
    let Some((item, table)) = section(top, src, &REFERENCE)? else {
        return Ok(None);
    };
    let positive = |key: &str, i: &Item| -> Result<Q, ModelError> {
        let entry = format!("reference.{key}");
        let v = number(src, i, &entry)?;
        if v <= int(0) {
            return Err(invalid(src, format!("`{key}` must be positive"), &entry, i));
        }
        Ok(v)
    };
    let qbar_to_q = match table.get("qbar_to_q") {
        Some(i) => positive("qbar_to_q", i)?,
        None => {
            return Err(err(
                src,
                ModelErrorKind::MissingKey("qbar_to_q"),
                "reference",
                Some(item),
            ));
        }
    };
    let units = match table.get("units") {
        None => Units::Si,
        Some(i) => match i.as_str() {
            Some("psf") => Units::Us,
            Some("Pa") => Units::Si,
            _ => {
                return Err(invalid(
                    src,
                    "`units` must be \"psf\" or \"Pa\"".into(),
                    "reference.units",
                    i,
                ));
            }
        },
    };
    let altitude = match table.get("altitude") {
        None => None,
        Some(i) => {
            let v = number(src, i, "reference.altitude")?;
            if v < int(0) {
                return Err(invalid(
                    src,
                    "`altitude` must not be negative".into(),
                    "reference.altitude",
                    i,
                ));
            }
            Some(v)
        }
    };
    let density = table.get("density").map(|i| positive("density", i)).transpose()?;
    let speed_of_sound = table
        .get("speed_of_sound")
        .map(|i| positive("speed_of_sound", i))
        .transpose()?;
    // The overrides replace the standard atmosphere *at the altitude*: without
    // one there is no flight condition for them to describe.
    if altitude.is_none() {
        for key in ["density", "speed_of_sound"] {
            if let Some(i) = table.get(key) {
                return Err(invalid(
                    src,
                    format!("`{key}` overrides the standard atmosphere at `altitude`: give `altitude` too"),
                    &format!("reference.{key}"),
                    i,
                ));
            }
        }
    }
    Ok(Some(Reference {
        qbar_to_q,
        units,
        altitude,
        density,
        speed_of_sound,
    }))
}
