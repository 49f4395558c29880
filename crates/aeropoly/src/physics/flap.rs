//! Thin-aerofoil flap (aileron) theory for a flap-to-chord ratio E.
//!
//! For a plain flap hinged at (1 − E)c, thin-aerofoil theory gives per unit
//! lift slope (Glauert's thin-aerofoil theory; docs/physics.md):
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

/// A flap-to-chord ratio E found for a target flap load position, with a
/// certified bracket.
#[derive(Clone, Debug, PartialEq)]
pub struct FlapDesign {
    /// The target d/c (flap load behind the aerodynamic centre).
    pub d_over_c: Q,
    /// E lies in [`e_lo`, `e_hi`] (rational, certified).
    pub e_lo: Q,
    /// Upper end of the bracket.
    pub e_hi: Q,
    /// The midpoint as a float.
    pub e: f64,
}

/// Why no flap meets a target.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FlapDesignError {
    /// d/c of a plain flap lies strictly between 0 (E → 1) and 1/4 (E → 0).
    #[error("no flap puts its load at d/c = {}: d/c of a plain flap is strictly between 0 (E → 1) and 1/4 (E → 0)", crate::domain::format_rational(.0))]
    OutOfRange(Q),
    /// d/c so small that E is within about 10⁻⁸ of 1: below the solver's floor.
    #[error(
        "d/c = {} is below 2^-40 ≈ 9.1e-13, where E is within about 1e-8 of 1 (a flap of almost the whole chord): the certified solver stops there", crate::domain::format_rational(.0)
    )]
    TooSmall(Q),
}

/// The flap-to-chord ratio E whose load acts at `d_over_c` behind the
/// aerodynamic centre (inverse of Eqn. d/c(E) = (1 − E)√(E(1 − E))/(acos(1 − 2E) + 2√(E(1 − E)))).
///
/// With E = sin²φ (0 < φ < π/2), acos(1 − 2E) = 2φ and √(E(1 − E)) = sin φ cos φ,
/// so d/c = t becomes h(φ) = sin φ cos³φ − 2t(φ + sin φ cos φ) = 0. h > 0 near 0
/// (h ≈ (1 − 4t)φ) and h(π/2) = −πt < 0, and d/c decreases with E, so the
/// root is unique. Bisection on dyadic φ with signs certified by
/// `physics::trig` (fixed-point Taylor series with rigorous bounds) brackets
/// φ to 2^−bits; E = sin²φ is increasing, so the bracket maps to rational
/// bounds on E through the certified sines at its ends.
///
/// ```
/// use aeropoly::domain::rat;
/// use aeropoly::numeric::q_to_f64;
/// use aeropoly::physics::flap::{design_for_d_over_c, flap};
/// // A shear centre at 35 % chord: the flap load there is d/c = 0.10.
/// let d = design_for_d_over_c(&rat(1, 10), 50).unwrap();
/// assert!((flap(d.e).unwrap().centre_of_pressure - 0.1).abs() < 1e-12);
/// assert!(q_to_f64(&d.e_lo) <= d.e && d.e <= q_to_f64(&d.e_hi));
/// assert!(design_for_d_over_c(&rat(1, 4), 50).is_err());
/// ```
pub fn design_for_d_over_c(d_over_c: &Q, bits: u32) -> Result<FlapDesign, FlapDesignError> {
    use crate::domain::{int, rat};
    let t = d_over_c.clone();
    // Below 2^−40 the root φ is too close to π/2 for the starting end below.
    if t <= int(0) || t >= rat(1, 4) {
        return Err(FlapDesignError::OutOfRange(t.clone()));
    }
    if t <= Q::new(1.into(), num_bigint::BigInt::from(1u64 << 40)) {
        return Err(FlapDesignError::TooSmall(t.clone()));
    }
    let p = bits as usize + 48;
    let two = int(2);
    // h(φ) and a rigorous bound on its error: products of values within e of
    // sin, cos (magnitudes ≤ 1 + e) err by at most (number of factors)·e·(1 + e)^(k−1).
    let h = |phi: &Q| -> (Q, Q, Q, Q) {
        let (s, c, e) = super::trig::sin_cos(phi, p);
        let value = &s * &c * &c * &c - &two * &t * (phi + &s * &c);
        let one_e = int(1) + &e;
        let err = int(4) * &e * &one_e * &one_e * &one_e + int(4) * &t * &e * &one_e;
        (value, err, s, e)
    };
    let mut lo = int(0);
    // A start below π/2 where h < 0: 201/128 (π/2 − 4.8·10⁻⁴) for t above
    // about 4·10⁻¹¹; nearer π/2 for smaller t. h(π/2 − δ) ≈ δ³ − πt, and
    // δ = 2^−14 + (π − π₂₀)/2 (π₂₀ the 20-digit rational below π) gives
    // δ³ < 2.3·10⁻¹³ < π·2^−40.
    let pi_below = Q::new(
        num_bigint::BigInt::from(314_159_265_358_979_323_846u128),
        num_bigint::BigInt::from(10u128.pow(20)),
    );
    let near = &pi_below / &two - Q::new(1.into(), num_bigint::BigInt::from(1u32 << 14));
    let mut hi = rat(201, 128);
    for start in [rat(201, 128), near] {
        hi = start;
        let (g, err, _, _) = h(&hi);
        if -g > err {
            break;
        }
    }
    let (g, err, _, _) = h(&hi);
    if -g <= err {
        return Err(FlapDesignError::TooSmall(t.clone()));
    }
    let width = Q::new(1.into(), num_bigint::BigInt::from(1u8) << bits as usize);
    while &hi - &lo > width {
        let mid = (&lo + &hi) / &two;
        let (g, err, _, _) = h(&mid);
        if g > err {
            lo = mid;
        } else if -&g > err {
            hi = mid;
        } else {
            break; // within the error bound of the root
        }
    }
    if lo == int(0) {
        return Err(FlapDesignError::OutOfRange(t.clone()));
    }
    // E = sin²φ is increasing on (0, π/2): bound sin at the ends outwards.
    let (_, _, s_lo, e_l) = h(&lo);
    let (_, _, s_hi, e_h) = h(&hi);
    let sl = (&s_lo - &e_l).max(int(0));
    let sh = (&s_hi + &e_h).min(int(1));
    let (e_lo, e_hi) = (&sl * &sl, &sh * &sh);
    let e = crate::numeric::q_to_f64(&((&e_lo + &e_hi) / &two));
    Ok(FlapDesign {
        d_over_c: t,
        e_lo,
        e_hi,
        e,
    })
}
