//! Floating-point approximations of the real eigenvalues of the pencil
//! `K_S v = q̄ K_A v`, i.e. the real roots of Δ(q̄) = det(K_S − q̄ K_A).
//!
//! They are only *candidates*: [`crate::algo::real_roots_from_approximations`]
//! certifies them by exact signs or refuses them. Method (Golub & Van Loan,
//! *Matrix Computations*, §8.7): with a symmetric positive definite factor
//! `K_A = LLᵀ` the pencil is congruent to the symmetric `L⁻¹K_S L⁻ᵀ − q̄I`;
//! with `K_S = LLᵀ` instead, `μ = 1/q̄` are the eigenvalues of
//! `L⁻¹K_A L⁻ᵀ` (symmetric when K_A is, else a real Schur form), which also
//! serves a singular K_A (μ = 0 are roots at infinity: Δ has lower degree).

use nalgebra::DMatrix;

use super::q_to_f64;
use crate::domain::Q;
use crate::matrix::Matrix;

fn to_f64(m: &Matrix<Q>) -> DMatrix<f64> {
    DMatrix::from_fn(m.rows(), m.cols(), |i, j| q_to_f64(m.get(i, j)))
}

/// `L⁻¹ B L⁻ᵀ` for the Cholesky factor `L` of `a`, or `None` if `a` is not
/// numerically positive definite.
fn congruence(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let l = a.clone().cholesky()?.l();
    let x = l.solve_lower_triangular(b)?; // L⁻¹B
    let y = l.solve_lower_triangular(&x.transpose())?; // L⁻¹(L⁻¹B)ᵀ = L⁻¹BᵀL⁻ᵀ
    Some(y.transpose())
}

/// `count` real eigenvalues of the pencil (ascending), when they can be found
/// in floating point; `None` otherwise (K_S and K_A both indefinite, or fewer
/// than `count` real finite eigenvalues).
///
/// ```
/// use aeropoly::{domain::int, matrix::Matrix, numeric::pencil_real_eigenvalues};
/// let ks = Matrix::from_rows(vec![vec![int(5), int(-2)], vec![int(-2), int(2)]]).unwrap();
/// let ka = Matrix::from_rows(vec![vec![int(1), int(0)], vec![int(0), int(1)]]).unwrap();
/// let q = pencil_real_eigenvalues(&ks, &ka, 2).unwrap();
/// assert!((q[0] - 1.0).abs() < 1e-12 && (q[1] - 6.0).abs() < 1e-12);
/// ```
pub fn pencil_real_eigenvalues(ks: &Matrix<Q>, ka: &Matrix<Q>, count: usize) -> Option<Vec<f64>> {
    let (s, a) = (to_f64(ks), to_f64(ka));
    let sym = |m: &DMatrix<f64>| m.relative_eq(&m.transpose(), 0.0, 0.0);
    let mut q: Vec<f64> = if sym(&s)
        && sym(&a)
        && let Some(c) = congruence(&a, &s)
    {
        let c = (&c + c.transpose()) * 0.5;
        c.symmetric_eigenvalues().iter().copied().collect()
    } else if sym(&s)
        && let Some(c) = congruence(&s, &a)
    {
        let mu: Vec<f64> = if sym(&a) {
            let c = (&c + c.transpose()) * 0.5;
            c.symmetric_eigenvalues().iter().copied().collect()
        } else {
            let ev = complex_eigenvalues_bounded(&c)?;
            let scale = ev.iter().map(|z| z.norm()).fold(0.0, f64::max);
            ev.iter().filter(|z| z.im.abs() <= 1e-9 * scale).map(|z| z.re).collect()
        };
        let mut mu = mu;
        mu.sort_by(|x, y| y.abs().total_cmp(&x.abs()));
        mu.truncate(count);
        mu.iter().map(|m| 1.0 / m).collect()
    } else {
        return None;
    };
    if q.len() != count || q.iter().any(|x| !x.is_finite()) {
        return None;
    }
    q.sort_by(f64::total_cmp);
    Some(q)
}

/// The eigenvalues of a real square matrix by the Schur decomposition with
/// a bounded number of QR iterations (`nalgebra`'s `complex_eigenvalues`
/// can loop forever on some exactly structured matrices); `None` when it
/// does not converge.
pub fn complex_eigenvalues_bounded(m: &nalgebra::DMatrix<f64>) -> Option<Vec<num_complex::Complex64>> {
    let schur = nalgebra::linalg::Schur::try_new(m.clone(), f64::EPSILON, 1000 * m.nrows().max(1))?;
    Some(schur.complex_eigenvalues().iter().copied().collect())
}
