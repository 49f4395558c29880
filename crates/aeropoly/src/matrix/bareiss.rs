//! Fraction-free Gaussian elimination (Bareiss 1968, "Sylvester's identity
//! and multistep integer-preserving Gaussian elimination").
//!
//! Step k replaces `a_ij` by `(a_kk a_ij − a_ik a_kj) / a_(k−1)(k−1)`, a
//! division that is exact in any integral domain, so entries stay in the ring
//! (ℚ[q̄], or ℚ[q̄, k, …]) and are minors of the original matrix: the last
//! pivot is the determinant. Appending right-hand sides and back-substituting
//! fraction-free gives `det(K)·K⁻¹b = adj(K)·b` exactly.

use super::Matrix;
use crate::domain::Ring;

/// Forward elimination in place on an `n × (n + m)` augmented matrix;
/// returns the sign of the row permutation, or `None` if singular.
fn eliminate<R: Ring>(a: &mut Matrix<R>, n: usize) -> Option<bool> {
    let mut negate = false;
    let mut prev = R::one();
    for k in 0..n {
        let p = (k..n).find(|&i| !a.get(i, k).is_zero())?;
        if p != k {
            for j in 0..a.cols() {
                let t = a.get(p, j).clone();
                a.set(p, j, a.get(k, j).clone());
                a.set(k, j, t);
            }
            negate = !negate;
        }
        let pivot = a.get(k, k).clone();
        for i in (k + 1)..n {
            let aik = a.get(i, k).clone();
            for j in (k + 1)..a.cols() {
                let num = pivot.mul(a.get(i, j)).sub(&aik.mul(a.get(k, j)));
                let v = num
                    .exact_div(&prev)
                    .expect("Bareiss division is exact in an integral domain");
                a.set(i, j, v);
            }
            a.set(i, k, R::zero());
        }
        prev = pivot;
    }
    Some(negate)
}

/// The determinant of a square matrix (1 for the empty matrix).
///
/// ```
/// use aeropoly::{domain::{int, Q}, matrix::{Matrix, determinant}, poly::UPoly};
/// // K(q̄) = [[5 − q̄, −2], [−2, 2 − q̄]]  →  q̄² − 7q̄ + 6
/// let e = |c: &[i64]| UPoly::from_ints(c);
/// let k = Matrix::from_rows(vec![vec![e(&[5, -1]), e(&[-2])], vec![e(&[-2]), e(&[2, -1])]]).unwrap();
/// assert_eq!(determinant(&k), UPoly::from_ints(&[6, -7, 1]));
/// ```
pub fn determinant<R: Ring>(m: &Matrix<R>) -> R {
    assert!(m.is_square(), "determinant of a non-square matrix");
    let n = m.rows();
    if n == 0 {
        return R::one();
    }
    let mut a = m.clone();
    match eliminate(&mut a, n) {
        None => R::zero(),
        Some(negate) => {
            let d = a.get(n - 1, n - 1).clone();
            if negate { d.neg() } else { d }
        }
    }
}

/// Solves `K x = b` for each right-hand side fraction-free: returns `det K`
/// and, per right-hand side, the numerators `adj(K)·b` (so `x = numerator /
/// det`). `None` if `K` is singular.
///
/// ```
/// use aeropoly::{domain::int, matrix::{Matrix, solve}};
/// let k = Matrix::from_rows(vec![vec![int(2), int(1)], vec![int(1), int(3)]]).unwrap();
/// let (det, nums) = solve(&k, &[vec![int(1), int(2)]]).unwrap();
/// assert_eq!(det, int(5));
/// assert_eq!(nums[0], vec![int(1), int(3)]); // x = (1/5, 3/5)
/// ```
pub fn solve<R: Ring>(k: &Matrix<R>, rhs: &[Vec<R>]) -> Option<(R, Vec<Vec<R>>)> {
    assert!(k.is_square(), "solve with a non-square matrix");
    let n = k.rows();
    let m = rhs.len();
    let mut a = Matrix::zeros(n, n + m);
    for i in 0..n {
        for j in 0..n {
            a.set(i, j, k.get(i, j).clone());
        }
        for (r, b) in rhs.iter().enumerate() {
            assert_eq!(b.len(), n, "right-hand side of the wrong length");
            a.set(i, n + r, b[i].clone());
        }
    }
    if n == 0 {
        return Some((R::one(), vec![Vec::new(); m]));
    }
    let negate = eliminate(&mut a, n)?;
    // After elimination the last pivot D is ±det K; back-substitute D·x.
    let d = a.get(n - 1, n - 1).clone();
    let mut out = Vec::with_capacity(m);
    for r in 0..m {
        let mut x: Vec<R> = vec![R::zero(); n];
        for i in (0..n).rev() {
            let mut acc = d.mul(a.get(i, n + r));
            for (j, xj) in x.iter().enumerate().skip(i + 1) {
                acc = acc.sub(&a.get(i, j).mul(xj));
            }
            x[i] = acc
                .exact_div(a.get(i, i))
                .expect("fraction-free back substitution is exact");
        }
        if negate {
            // D = −det: numerators over det are −(D·x).
            x = x.iter().map(Ring::neg).collect();
        }
        out.push(x);
    }
    let det = if negate { d.neg() } else { d };
    Some((det, out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{Q, int};
    use crate::poly::{MPoly, UPoly};

    fn qm(rows: &[&[i64]]) -> Matrix<Q> {
        Matrix::from_rows(rows.iter().map(|r| r.iter().map(|&x| int(x)).collect()).collect()).unwrap()
    }

    #[test]
    fn determinants_with_pivoting() {
        assert_eq!(determinant(&qm(&[&[0, 1], &[1, 0]])), int(-1));
        assert_eq!(determinant(&qm(&[&[1, 2], &[2, 4]])), int(0));
        assert_eq!(determinant(&qm(&[&[0, 0, 1], &[0, 1, 0], &[1, 0, 0]])), int(-1));
        assert_eq!(determinant(&qm(&[&[2, 0, 1], &[1, 3, 2], &[1, 1, 2]])), int(6));
        assert_eq!(determinant(&Matrix::<Q>::zeros(0, 0)), int(1));
    }

    #[test]
    fn solve_with_a_zero_leading_pivot() {
        let k = qm(&[&[0, 1], &[1, 1]]);
        let (det, x) = solve(&k, &[vec![int(2), int(3)]]).unwrap();
        assert_eq!(det, int(-1));
        // x = (1, 2): numerators = det·x = (−1, −2)
        assert_eq!(x[0], vec![int(-1), int(-2)]);
        assert!(solve(&qm(&[&[1, 1], &[1, 1]]), &[vec![int(1), int(1)]]).is_none());
    }

    #[test]
    fn multivariate_determinant() {
        // [[5 − q, −2], [−2 − k q, 2 − q]] → q² − 7q + 6 − 2kq
        let q = MPoly::var(0);
        let k = MPoly::var(1);
        let c = |x: i64| MPoly::constant(int(x));
        let m = Matrix::from_rows(vec![
            vec![c(5).sub(&q), c(-2)],
            vec![c(-2).sub(&k.mul(&q)), c(2).sub(&q)],
        ])
        .unwrap();
        let det = determinant(&m);
        let expected = q
            .mul(&q)
            .sub(&q.scale(&int(7)))
            .add(&c(6))
            .sub(&k.mul(&q).scale(&int(2)));
        assert_eq!(det, expected);
        let up = det.to_upoly_in(0);
        assert_eq!(up.degree(), Some(2));
        let _ = UPoly::<Q>::zero();
    }
}
