//! The fast root path for large pencils: floating-point eigenvalues of
//! `K_S v = q̄ K_A v` as candidates, certified by exact signs of Δ
//! ([`real_roots_from_approximations`]); `None` sends the caller to Descartes.

use crate::algo::{DEFAULT_BITS, RealRoot, real_roots_from_approximations};
use crate::domain::Q;
use crate::matrix::Matrix;
use crate::numeric::{f64_to_q, pencil_real_eigenvalues};
use crate::poly::UPoly;

/// Below this many dofs Descartes is fast and finds rational roots the same way.
pub const FAST_ROOTS_MIN_DOFS: usize = 13;

/// The certified real roots of Δ from the pencil's eigenvalues, when they all
/// are real, simple and certify.
pub fn pencil_roots(delta: &UPoly<Q>, parts: Option<&(Matrix<Q>, Matrix<Q>)>, n: usize) -> Option<Vec<RealRoot>> {
    let (ks, ka) = parts?;
    let d = delta.degree()?;
    if n < FAST_ROOTS_MIN_DOFS || d == 0 {
        return None;
    }
    let approx: Vec<Q> = pencil_real_eigenvalues(ks, ka, d)?
        .into_iter()
        .map(f64_to_q)
        .collect::<Option<_>>()?;
    real_roots_from_approximations(delta, &approx, DEFAULT_BITS)
}
