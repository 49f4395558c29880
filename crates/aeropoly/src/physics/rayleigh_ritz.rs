//! Rayleigh–Ritz estimates of a wing's divergence pressure from an
//! `[assumed_modes]` model, and the exact continuous value to compare with.
//!
//! For the first k shapes, Δ_k(q̄) = det(K_S,k − q̄ K_A,k) is expanded exactly
//! (Bareiss over ℚ[q̄]) and its lowest positive root isolated with a rational
//! bracket (`algo::real_roots`). K_S and K_A are symmetric and K_A is
//! positive definite (independent shapes), so by the Courant–Fischer min–max
//! principle the lowest root q̄₁(k) decreases with k and, for admissible
//! shapes, never falls below the exact lowest eigenvalue of the continuous
//! problem: the estimates converge from above.
//!
//! **Exact value.** With uniform stiffness s = GJ/GJ₀ and lift weight a,
//! λ² = q c e c_lα a/(s GJ₀), so q̄_D = (s/a)·x² where x = λL is the lowest
//! root of the continuous divergence condition with the springs' β scaled to
//! the actual GJ (β s). `physics::continuous::certified_root` brackets x.

use crate::algo::{RealRoot, real_roots};
use crate::domain::{Q, int};
use crate::matrix::{Matrix, determinant};
use crate::model::{AssumedModes, RootCondition, TipCondition};
use crate::physics::continuous::certified_root;
use crate::poly::UPoly;

/// One estimate: the first `shapes` shapes.
#[derive(Clone, Debug, PartialEq)]
pub struct RitzEstimate {
    /// Number of shapes used.
    pub shapes: usize,
    /// Δ_k(q̄), exact.
    pub characteristic: UPoly<Q>,
    /// The lowest positive root of Δ_k, certified (none if Δ_k has none).
    pub lowest: Option<RealRoot>,
}

/// Estimates with the first 1, 2, …, n shapes.
///
/// ```
/// use aeropoly::model::read_assumed_modes;
/// use aeropoly::physics::rayleigh_ritz::estimates;
/// let m = read_assumed_modes("[assumed_modes]\nshapes = [\"2*u - u^2\"]\n").unwrap().unwrap();
/// let e = estimates(&m);
/// assert_eq!(e[0].lowest.as_ref().unwrap().exact, Some(aeropoly::domain::rat(5, 2)));
/// ```
pub fn estimates(model: &AssumedModes) -> Vec<RitzEstimate> {
    (1..=model.shapes.len())
        .map(|k| {
            let (ks, ka) = model.first(k).matrices();
            let rows = (0..k)
                .map(|i| {
                    (0..k)
                        .map(|j| UPoly::new(vec![ks[i][j].clone(), -ka[i][j].clone()]))
                        .collect()
                })
                .collect();
            let m = Matrix::from_rows(rows).expect("a square matrix");
            let characteristic = determinant(&m);
            let lowest = real_roots(&characteristic)
                .into_iter()
                .find(|r| r.lo >= int(0) && r.hi > int(0));
            RitzEstimate {
                shapes: k,
                characteristic,
                lowest,
            }
        })
        .collect()
}

/// A certified bracket (lo, hi) of the continuous wing's exact q̄_D when
/// stiffness and lift are uniform, else `None`.
///
/// ```
/// use aeropoly::model::read_assumed_modes;
/// use aeropoly::numeric::q_to_f64;
/// use aeropoly::physics::rayleigh_ritz::exact_qbar;
/// let m = read_assumed_modes("[assumed_modes]\nshapes = [\"u\"]\n").unwrap().unwrap();
/// let (lo, hi) = exact_qbar(&m, 40).unwrap();
/// let quarter_pi2 = std::f64::consts::PI.powi(2) / 4.0;
/// assert!(q_to_f64(&lo) <= quarter_pi2 && quarter_pi2 <= q_to_f64(&hi));
/// ```
pub fn exact_qbar(model: &AssumedModes, bits: u32) -> Option<(Q, Q)> {
    if !model.is_uniform() {
        return None;
    }
    let s = model.stiffness.coeff(0);
    let a = model.lift.coeff(0);
    let beta_root = match &model.root {
        RootCondition::Clamped => int(0),
        RootCondition::Spring { beta } => beta * &s,
    };
    let tip = match &model.tip {
        TipCondition::Spring { beta } => TipCondition::Spring { beta: beta * &s },
        other => other.clone(),
    };
    let (lo, hi) = certified_root(&beta_root, &tip, bits);
    let scale = &s / &a;
    Some((&lo * &lo * &scale, &hi * &hi * &scale))
}
