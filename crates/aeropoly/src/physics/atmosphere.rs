//! The International Standard Atmosphere (ISA, identical to the US Standard
//! Atmosphere 1976 below 32 km) from 0 to 20 km geopotential altitude.
//!
//! Two layers, with the exact closed forms of the standard (hydrostatic
//! equation with the perfect-gas law, g₀ = 9.80665 m/s², R = 287.05287 J/(kg K)):
//!
//! * troposphere, 0 ≤ h < 11 km: T = T₀ − L h with T₀ = 288.15 K, L = 0.0065 K/m,
//!   p = p₀ (T/T₀)^(g₀/(R L)), p₀ = 101 325 Pa;
//! * lower stratosphere, 11 ≤ h ≤ 20 km: isothermal T = 216.65 K,
//!   p = p₁₁ exp(−g₀ (h − 11 km)/(R T)).
//!
//! Then ρ = p/(R T) and a = √(γ R T), γ = 1.4. Altitudes are geopotential
//! (what a pressure altimeter reads); at 20 km the geometric altitude is 63 m
//! higher. US units use the exact conversions 1 ft = 0.3048 m and
//! 1 lb = 0.45359237 kg with g₀, so 1 slug/ft³ = 515.3788 kg/m³ and
//! 1 psf = 47.88026 Pa.

use thiserror::Error;

/// Standard gravity, m/s².
pub const G0: f64 = 9.80665;
/// Specific gas constant of air, J/(kg K).
pub const R_AIR: f64 = 287.052_87;
/// Ratio of specific heats of air.
pub const GAMMA: f64 = 1.4;
/// Sea-level temperature, K.
pub const T0: f64 = 288.15;
/// Sea-level pressure, Pa.
pub const P0: f64 = 101_325.0;
/// Sea-level density, kg/m³ (p₀/(R T₀)).
pub const RHO0: f64 = P0 / (R_AIR * T0);
/// Tropospheric lapse rate, K/m.
pub const LAPSE: f64 = 0.0065;
/// Tropopause altitude, m.
pub const TROPOPAUSE: f64 = 11_000.0;
/// Upper limit of this model, m.
pub const CEILING: f64 = 20_000.0;
/// Metres per foot (exact).
pub const FT: f64 = 0.3048;
/// kg/m³ per slug/ft³.
pub const SLUG_PER_FT3: f64 = 0.453_592_37 * G0 / FT / (FT * FT * FT);
/// Pa per lbf/ft² (psf).
pub const PSF: f64 = 0.453_592_37 * G0 / (FT * FT);

/// An altitude outside the model.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("altitude {0} m is outside the standard atmosphere model (0 to 20 000 m geopotential)")]
pub struct AltitudeError(pub f64);

/// The state of the standard atmosphere at one altitude, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Atmosphere {
    /// Geopotential altitude, m.
    pub altitude: f64,
    /// Temperature, K.
    pub temperature: f64,
    /// Pressure, Pa.
    pub pressure: f64,
    /// Density, kg/m³.
    pub density: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound: f64,
}

impl Atmosphere {
    /// Density in slug/ft³.
    pub fn density_slug_ft3(&self) -> f64 {
        self.density / SLUG_PER_FT3
    }
    /// Pressure in lbf/ft².
    pub fn pressure_psf(&self) -> f64 {
        self.pressure / PSF
    }
    /// Speed of sound in ft/s.
    pub fn speed_of_sound_ft_s(&self) -> f64 {
        self.speed_of_sound / FT
    }
    /// Temperature in °R.
    pub fn temperature_rankine(&self) -> f64 {
        self.temperature * 1.8
    }
    /// Density ratio σ = ρ/ρ₀.
    pub fn sigma(&self) -> f64 {
        self.density / RHO0
    }
}

/// The ISA at geopotential altitude `h` metres.
///
/// ```
/// let a = aeropoly::physics::atmosphere::isa(11_000.0).unwrap();
/// assert!((a.pressure - 22_632.1).abs() < 0.1);
/// assert!((a.temperature - 216.65).abs() < 1e-9);
/// assert!(aeropoly::physics::atmosphere::isa(25_000.0).is_err());
/// ```
pub fn isa(h: f64) -> Result<Atmosphere, AltitudeError> {
    // A millimetre of slack so that 20 km computed from feet is accepted.
    if !h.is_finite() || !(-1e-3..=CEILING + 1e-3).contains(&h) {
        return Err(AltitudeError(h));
    }
    let exponent = G0 / (R_AIR * LAPSE);
    let (temperature, pressure) = if h < TROPOPAUSE {
        let t = T0 - LAPSE * h;
        (t, P0 * (t / T0).powf(exponent))
    } else {
        let t = T0 - LAPSE * TROPOPAUSE;
        let p11 = P0 * (t / T0).powf(exponent);
        (t, p11 * (-G0 * (h - TROPOPAUSE) / (R_AIR * t)).exp())
    };
    Ok(Atmosphere {
        altitude: h,
        temperature,
        pressure,
        density: pressure / (R_AIR * temperature),
        speed_of_sound: (GAMMA * R_AIR * temperature).sqrt(),
    })
}

/// The ISA at geopotential altitude `h_ft` feet.
pub fn isa_ft(h_ft: f64) -> Result<Atmosphere, AltitudeError> {
    isa(h_ft * FT)
}
