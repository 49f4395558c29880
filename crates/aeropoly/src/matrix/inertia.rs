//! Inertia (numbers of negative, zero and positive eigenvalues) of a
//! symmetric rational matrix by exact LDLᵀ with symmetric (diagonal)
//! pivoting. By Sylvester's law of inertia, congruence `PᵀAP` preserves it,
//! so the signs of the pivots give it exactly.

use num_traits::{Signed, Zero};

use super::Matrix;
use crate::domain::Q;

/// Counts of negative, zero and positive eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Inertia {
    /// Negative eigenvalues.
    pub negative: usize,
    /// Zero eigenvalues.
    pub zero: usize,
    /// Positive eigenvalues.
    pub positive: usize,
}

/// The inertia of a symmetric matrix, or `None` when diagonal pivoting
/// breaks down (every remaining diagonal entry zero but an off-diagonal one
/// is not) — callers then count eigenvalue signs another way.
///
/// ```
/// use aeropoly::{domain::int, matrix::{Matrix, symmetric_inertia}};
/// let a = Matrix::from_rows(vec![vec![int(1), int(2)], vec![int(2), int(1)]]).unwrap();
/// let i = symmetric_inertia(&a).unwrap();
/// assert_eq!((i.negative, i.zero, i.positive), (1, 0, 1));
/// ```
pub fn symmetric_inertia(a: &Matrix<Q>) -> Option<Inertia> {
    debug_assert!(a.first_asymmetry().is_none());
    let n = a.rows();
    let mut m: Vec<Vec<Q>> = (0..n).map(|i| a.row(i).to_vec()).collect();
    let mut out = Inertia {
        negative: 0,
        zero: 0,
        positive: 0,
    };
    for k in 0..n {
        let Some(p) = (k..n).find(|&i| !m[i][i].is_zero()) else {
            let rest_zero = (k..n).all(|i| (k..n).all(|j| m[i][j].is_zero()));
            if !rest_zero {
                return None;
            }
            out.zero += n - k;
            return Some(out);
        };
        if p != k {
            m.swap(p, k);
            for row in m.iter_mut() {
                row.swap(p, k);
            }
        }
        let d = m[k][k].clone();
        if d.is_negative() {
            out.negative += 1;
        } else {
            out.positive += 1;
        }
        for i in (k + 1)..n {
            if m[i][k].is_zero() {
                continue;
            }
            let l = &m[i][k] / &d;
            let row_k = m[k].clone();
            for (x, y) in m[i].iter_mut().zip(&row_k).skip(k + 1) {
                *x -= &l * y;
            }
        }
    }
    Some(out)
}
