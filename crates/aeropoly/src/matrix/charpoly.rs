//! Characteristic polynomial over ℚ by reduction to upper Hessenberg form by
//! similarity transforms, then the Hessenberg recurrence (Cohen, *A Course in
//! Computational Algebraic Number Theory*, Algorithm 2.2.9). O(n³) field
//! operations.

use num_traits::Zero;

use super::Matrix;
use crate::domain::Q;
use crate::poly::UPoly;

/// The monic characteristic polynomial `det(λI − A)` of a square matrix.
///
/// ```
/// use aeropoly::{domain::int, matrix::{Matrix, charpoly}, poly::UPoly};
/// let a = Matrix::from_rows(vec![vec![int(2), int(1)], vec![int(1), int(2)]]).unwrap();
/// assert_eq!(charpoly(&a), UPoly::from_ints(&[3, -4, 1])); // eigenvalues 1, 3
/// ```
pub fn charpoly(a: &Matrix<Q>) -> UPoly<Q> {
    assert!(a.is_square(), "charpoly of a non-square matrix");
    let n = a.rows();
    let mut h: Vec<Vec<Q>> = (0..n).map(|i| a.row(i).to_vec()).collect();
    for m in 1..n.saturating_sub(1) {
        let Some(i) = (m..n).find(|&i| !h[i][m - 1].is_zero()) else {
            continue;
        };
        if i != m {
            h.swap(i, m);
            for row in h.iter_mut() {
                row.swap(i, m);
            }
        }
        let pivot = h[m][m - 1].clone();
        for i in (m + 1)..n {
            if h[i][m - 1].is_zero() {
                continue;
            }
            let u = &h[i][m - 1] / &pivot;
            let row_m = h[m].clone();
            for (x, y) in h[i].iter_mut().zip(&row_m) {
                *x -= &u * y;
            }
            for row in h.iter_mut() {
                let t = &u * &row[i];
                row[m] += t;
            }
        }
    }
    let x = UPoly::<Q>::x();
    let mut p: Vec<UPoly<Q>> = vec![UPoly::constant(Q::from_integer(1.into()))];
    for m in 1..=n {
        let lin = x.sub(&UPoly::constant(h[m - 1][m - 1].clone()));
        let mut pm = lin.mul(&p[m - 1]);
        let mut t = Q::from_integer(1.into());
        for i in (1..m).rev() {
            t *= &h[i][i - 1];
            if t.is_zero() {
                break;
            }
            let c = &t * &h[i - 1][m - 1];
            pm = pm.sub(&p[i - 1].scale(&c));
        }
        p.push(pm);
    }
    p.pop().expect("p has n + 1 entries")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;
    use crate::matrix::determinant;

    #[test]
    fn matches_determinant_of_lambda_minus_a() {
        let rows: &[&[i64]] = &[&[1, 2, 0, 3], &[0, 0, 1, 1], &[4, 1, 2, 0], &[1, 1, 1, 5]];
        let a = Matrix::from_rows(rows.iter().map(|r| r.iter().map(|&x| int(x)).collect()).collect()).unwrap();
        let lam = a.map(|x| UPoly::constant(-x.clone()));
        let mut m = lam;
        for i in 0..4 {
            let v = m.get(i, i).add(&UPoly::x());
            m.set(i, i, v);
        }
        assert_eq!(charpoly(&a), determinant(&m));
    }
}
