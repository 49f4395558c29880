//! The compressibility match point of a divergence (or reversal) pressure.
//!
//! With the Prandtl–Glauert law C_Lα = C_Lα0/√(1 − M²), a critical dynamic
//! pressure proportional to 1/C_Lα becomes q_D(M) = q_D0 √(1 − M²). In flight
//! at an altitude with density ρ and speed of sound a, q = ½ρa²M². Equating
//! the two with r = q_D0/(½ρa²) gives r²(1 − M²) = M⁴, whose positive root is
//! the closed form (docs/physics.md):
//!
//! ```text
//! M_D² = (−r² + √(r⁴ + 4r²)) / 2.
//! ```
//!
//! It is always below 1, so a compressible match point always exists; the
//! Prandtl–Glauert law is not trustworthy above M ≈ 0.8 (transonic flow), which
//! is flagged. The incompressible values are M₀ = √r and V₀ = a√r. Any
//! consistent unit system works (SI: Pa, kg/m³, m/s; US: psf, slug/ft³, ft/s).
//! Reversal pressures scale the same way only when the reversal condition is
//! itself proportional to 1/C_Lα (as in the typical section, q_R ∝ 1/C_Lα);
//! the report says so.

/// Above this Mach number the Prandtl–Glauert correction is not trusted.
pub const PG_LIMIT: f64 = 0.8;

/// A match point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatchPoint {
    /// r = q_D0 / (½ρa²).
    pub r: f64,
    /// Incompressible critical Mach number √r.
    pub mach_incompressible: f64,
    /// Incompressible critical speed a√r.
    pub speed_incompressible: f64,
    /// Compressible critical Mach number M_D.
    pub mach: f64,
    /// Compressible critical speed a M_D.
    pub speed: f64,
    /// The dynamic pressure there, q_D0 √(1 − M_D²) = ½ρa²M_D².
    pub pressure: f64,
    /// Whether M_D is above [`PG_LIMIT`].
    pub beyond_prandtl_glauert: bool,
}

/// The match point of an incompressible critical pressure `q0` at density
/// `rho` and speed of sound `a` (consistent units). `None` unless all three
/// are positive and finite.
///
/// ```
/// use aeropoly::physics::matchpoint::match_point;
/// // Three-segment wing at 35 000 ft: q_D0 = 0.20790·3000 psf.
/// let m = match_point(0.207_903 * 3000.0, 7.365e-4, 973.0).unwrap();
/// assert!((m.mach - 0.894).abs() < 5e-4 && (m.speed - 870.0).abs() < 0.5);
/// ```
pub fn match_point(q0: f64, rho: f64, a: f64) -> Option<MatchPoint> {
    if !(q0.is_finite() && rho.is_finite() && a.is_finite() && q0 > 0.0 && rho > 0.0 && a > 0.0) {
        return None;
    }
    let half_rho_a2 = 0.5 * rho * a * a;
    let r = q0 / half_rho_a2;
    // M² = (−r² + √(r⁴ + 4r²))/2 = 2/(1 + √(1 + 4/r²)), the second form avoids
    // cancellation when r is large.
    let m2 = 2.0 / (1.0 + (1.0 + 4.0 / (r * r)).sqrt());
    let mach = m2.sqrt();
    Some(MatchPoint {
        r,
        mach_incompressible: r.sqrt(),
        speed_incompressible: a * r.sqrt(),
        mach,
        speed: a * mach,
        pressure: half_rho_a2 * m2,
        beyond_prandtl_glauert: mach > PG_LIMIT,
    })
}
