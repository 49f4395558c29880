//! Thin-aerofoil flap (aileron) theory for a flap-to-chord ratio E.
//!
//! For a plain flap hinged at (1 − E)c, thin-aerofoil theory gives per unit
//! lift slope (Glauert; the primer's §3):
//!
//! ```text
//! c_lδ/c_lα = (acos(1 − 2E) + 2√(E(1 − E)))/π,
//! c_mδ/c_lα = −(1 − E)√(E(1 − E))/π        (about the aerodynamic centre).
//! ```
//!
//! The flap load acts at d = −c_mδ c/c_lδ behind the aerodynamic centre, and
//! for the typical section (lift at e ahead of the shear centre) the ratio of
//! reversal to divergence pressure is q_R/q_D = e/d.
//!
//! These involve acos and square roots, which are not rational: they are
//! computed in `f64` and, to enter exact models, written as decimals rounded to
//! a stated number of significant digits ([`exact_decimal`]); the exact analysis
//! is then exact for those rounded coefficients.

use crate::domain::Q;
use crate::model::{flap_coefficients, rounded_decimal};

/// Flap coefficients for one E.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flap {
    /// E, the flap-to-chord ratio.
    pub e_ratio: f64,
    /// c_lδ/c_lα.
    pub cl_delta: f64,
    /// c_mδ/c_lα (negative).
    pub cm_delta: f64,
    /// d/c = −c_mδ/c_lδ: where the flap load acts, behind the aerodynamic centre.
    pub centre_of_pressure: f64,
}

/// The flap coefficients, or `None` unless 0 < E ≤ 1.
///
/// ```
/// let f = aeropoly::physics::flap::flap(0.2).unwrap();
/// assert!((f.cl_delta - 0.549_8).abs() < 1e-4 && (f.cm_delta + 0.101_9).abs() < 1e-4);
/// // A full-chord "flap" is the whole aerofoil: c_lδ = c_lα, no moment.
/// let full = aeropoly::physics::flap::flap(1.0).unwrap();
/// assert!((full.cl_delta - 1.0).abs() < 1e-15 && full.cm_delta.abs() < 1e-15);
/// ```
pub fn flap(e: f64) -> Option<Flap> {
    if !(e > 0.0 && e <= 1.0) {
        return None;
    }
    let (cl, cm) = flap_coefficients(e);
    Some(Flap {
        e_ratio: e,
        cl_delta: cl,
        cm_delta: cm,
        centre_of_pressure: -cm / cl,
    })
}

impl Flap {
    /// q_R/q_D = e/d for the typical section with `e_over_c` = e/c.
    pub fn reversal_ratio(&self, e_over_c: f64) -> f64 {
        e_over_c / self.centre_of_pressure
    }
}

/// `x` as an exact decimal with `digits` significant digits (for writing a
/// float-derived coefficient into an exact model), or `None` if not finite.
///
/// ```
/// use aeropoly::domain::rat;
/// assert_eq!(aeropoly::physics::flap::exact_decimal(0.549_797, 3), Some(rat(11, 20)));
/// ```
pub fn exact_decimal(x: f64, digits: usize) -> Option<Q> {
    rounded_decimal(x, digits)
}
