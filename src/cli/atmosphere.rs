//! `aeropoly atmosphere`: the ISA standard atmosphere table.

use std::fmt::Write;

use super::InputError;
use super::model_args::{PhysFormat, json_string, num};
use aeropoly::physics::atmosphere::{FT, isa};

/// Arguments of `atmosphere`.
#[derive(clap::Args)]
pub struct AtmosphereArgs {
    /// Altitudes (geopotential); default 0 to the ceiling in steps.
    pub altitudes: Vec<f64>,
    /// Units: `si` (m, K, Pa, kg/m³, m/s) or `us` (ft, °R, psf, slug/ft³, ft/s).
    #[arg(long, value_enum, default_value_t = UnitArg::Si)]
    pub units: UnitArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    pub format: PhysFormat,
}

/// Unit systems.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum UnitArg {
    /// SI.
    Si,
    /// US customary.
    Us,
}

/// Runs `atmosphere`.
pub fn run(args: AtmosphereArgs) -> Result<String, InputError> {
    let us = args.units == UnitArg::Us;
    let alts = if args.altitudes.is_empty() {
        if us {
            (0..=13).map(|i| i as f64 * 5000.0).collect()
        } else {
            (0..=20).map(|i| i as f64 * 1000.0).collect()
        }
    } else {
        args.altitudes.clone()
    };
    let mut rows = Vec::new();
    for h in alts {
        let a = isa(if us { h * FT } else { h }).map_err(|e| InputError(e.to_string()))?;
        rows.push(if us {
            [
                h,
                a.temperature_rankine(),
                a.pressure_psf(),
                a.density_slug_ft3(),
                a.speed_of_sound_ft_s(),
            ]
        } else {
            [h, a.temperature, a.pressure, a.density, a.speed_of_sound]
        });
    }
    let names = if us {
        [
            "altitude_ft",
            "temperature_R",
            "pressure_psf",
            "density_slug_ft3",
            "speed_of_sound_ft_s",
        ]
    } else {
        [
            "altitude_m",
            "temperature_K",
            "pressure_Pa",
            "density_kg_m3",
            "speed_of_sound_m_s",
        ]
    };
    Ok(match args.format {
        PhysFormat::Json => json_string(&serde_json::Value::Array(
            rows.iter()
                .map(|r| names.iter().zip(r).map(|(k, v)| (k.to_string(), num(*v))).collect())
                .collect(),
        )),
        PhysFormat::Text => {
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
            for r in rows {
                let _ = writeln!(
                    s,
                    "{:>10.0}  {:>10.2}  {:>12.5e}  {:>12.5e}  {:>10.2}",
                    r[0], r[1], r[2], r[3], r[4]
                );
            }
            s
        }
    })
}
