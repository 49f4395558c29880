//! Exact elimination of declared constraint equations before stability is
//! judged.
//!
//! Some equations of a model carry no structural stiffness: they are trim or
//! equilibrium conditions (steady roll's zero rolling moment, which fixes the
//! roll rate). Each declared constraint is the equation in the row of a dof
//! and is solved for that dof. With the rows and columns split into kept (R)
//! and constrained (C) dofs,
//!
//! ```text
//! K = [A B]   (A = K[R,R], B = K[R,C])      K_r = A − B D⁻¹ E,
//!     [E D]   (E = K[C,R], D = K[C,C])      det K = det D · det K_r,
//! ```
//!
//! the Schur complement K_r is the stiffness of the kept dofs once the
//! constraints hold. It is formed exactly, fraction-free: adj(D)·E by Bareiss
//! ([`crate::matrix::solve`]), then K_r = (det D·A − B·adj(D)·E) / det D
//! entry by entry. Stability is judged on K_r; the responses, outputs and
//! modes still come from the full K (at a root of det K_r with det D ≠ 0, K
//! is singular too).

use thiserror::Error;

use crate::domain::Q;
use crate::matrix::{Matrix, solve};
use crate::poly::UPoly;

/// Why the constraints could not be eliminated.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ConstraintError {
    /// det D ≡ 0: the constraint equations do not determine their dofs.
    #[error("the constraint equations do not determine their dofs (their block D of K is singular for every value)")]
    Singular,
    /// The Schur complement has the variable in a denominator.
    #[error(
        "eliminating the constraints leaves the variable in a denominator (det D = {0} does not divide every entry)"
    )]
    NotPolynomial(String),
}

/// The stiffness of the kept dofs once the constraints are eliminated.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduced {
    /// Indices of the kept dofs, ascending.
    pub kept: Vec<usize>,
    /// K_r = A − B D⁻¹ E, over the kept dofs.
    pub stiffness: Matrix<UPoly<Q>>,
    /// det D, the determinant of the constraint block.
    pub block_det: UPoly<Q>,
}

/// Eliminates the equations (and dofs) `constrained` from `k` exactly.
///
/// ```
/// use aeropoly::{analysis::eliminate_constraints, matrix::Matrix, poly::UPoly};
/// // Steady roll: moment (1 − q̄)θ + q̄w, zero lift q̄θ − q̄w; w is fixed by the lift.
/// let e = |c: &[i64]| UPoly::from_ints(c);
/// let k = Matrix::from_rows(vec![vec![e(&[1, -1]), e(&[0, 1])], vec![e(&[0, 1]), e(&[0, -1])]]).unwrap();
/// let r = eliminate_constraints(&k, &[1]).unwrap();
/// assert_eq!(r.stiffness.get(0, 0), &e(&[1]));
/// assert_eq!(r.block_det, e(&[0, -1]));
/// ```
pub fn eliminate_constraints(k: &Matrix<UPoly<Q>>, constrained: &[usize]) -> Result<Reduced, ConstraintError> {
    let n = k.rows();
    let kept: Vec<usize> = (0..n).filter(|i| !constrained.contains(i)).collect();
    let cs: Vec<usize> = (0..n).filter(|i| constrained.contains(i)).collect();
    let pick = |rows: &[usize], cols: &[usize]| {
        let mut m = Matrix::zeros(rows.len(), cols.len());
        for (a, &i) in rows.iter().enumerate() {
            for (b, &j) in cols.iter().enumerate() {
                m.set(a, b, k.get(i, j).clone());
            }
        }
        m
    };
    let d = pick(&cs, &cs);
    // One right-hand side per kept column: the columns of E.
    let rhs: Vec<Vec<UPoly<Q>>> = kept
        .iter()
        .map(|&j| cs.iter().map(|&i| k.get(i, j).clone()).collect())
        .collect();
    let (det_d, adj_e) = solve(&d, &rhs).ok_or(ConstraintError::Singular)?;
    if det_d.is_zero() {
        return Err(ConstraintError::Singular);
    }
    let mut out = Matrix::zeros(kept.len(), kept.len());
    for (a, &i) in kept.iter().enumerate() {
        for (b, &j) in kept.iter().enumerate() {
            let mut num = k.get(i, j).mul(&det_d);
            for (c, &ci) in cs.iter().enumerate() {
                num = num.sub(&k.get(i, ci).mul(&adj_e[b][c]));
            }
            let entry = num
                .exact_div(&det_d)
                .ok_or_else(|| ConstraintError::NotPolynomial(det_d.to_text("x")))?;
            out.set(a, b, entry);
        }
    }
    Ok(Reduced {
        kept,
        stiffness: out,
        block_det: det_d,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(c: &[i64]) -> UPoly<Q> {
        UPoly::from_ints(c)
    }

    #[test]
    fn schur_complement_keeps_the_determinant() {
        // det K = det D · det K_r for a 3×3 with one constraint.
        let k = Matrix::from_rows(vec![
            vec![e(&[5, -1]), e(&[-2]), e(&[1])],
            vec![e(&[-2]), e(&[2, -1]), e(&[0, 1])],
            vec![e(&[1]), e(&[0, 1]), e(&[3])],
        ])
        .unwrap();
        let r = eliminate_constraints(&k, &[2]).unwrap();
        assert_eq!(r.kept, vec![0, 1]);
        let det_k = crate::matrix::determinant(&k);
        let det_r = crate::matrix::determinant(&r.stiffness);
        assert_eq!(det_k, det_r.mul(&r.block_det));
    }

    #[test]
    fn a_singular_block_is_an_error() {
        let k = Matrix::from_rows(vec![vec![e(&[1]), e(&[1])], vec![e(&[1]), e(&[])]]).unwrap();
        assert_eq!(eliminate_constraints(&k, &[1]), Err(ConstraintError::Singular));
    }
}
