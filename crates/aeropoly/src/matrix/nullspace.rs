//! Exact null space over ℚ by reduction to reduced row echelon form.

use num_traits::Zero;

use super::Matrix;
use crate::domain::Q;

/// A basis of `{x : A x = 0}`, one vector per free column of the reduced row
/// echelon form (with a 1 in that column).
///
/// ```
/// use aeropoly::{domain::{int, rat}, matrix::{Matrix, null_space}};
/// let k1 = Matrix::from_rows(vec![vec![int(4), int(-2)], vec![int(-2), int(1)]]).unwrap();
/// assert_eq!(null_space(&k1), vec![vec![rat(1, 2), int(1)]]);
/// ```
pub fn null_space(a: &Matrix<Q>) -> Vec<Vec<Q>> {
    let (rows, cols) = (a.rows(), a.cols());
    let mut m: Vec<Vec<Q>> = (0..rows).map(|i| a.row(i).to_vec()).collect();
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(p, r);
        let inv = Q::from_integer(1.into()) / &m[r][c];
        for x in m[r].iter_mut() {
            *x *= &inv;
        }
        for i in 0..rows {
            if i != r && !m[i][c].is_zero() {
                let f = m[i][c].clone();
                let row_r = m[r].clone();
                for (x, y) in m[i].iter_mut().zip(&row_r) {
                    *x -= &f * y;
                }
            }
        }
        pivots.push(c);
        r += 1;
    }
    (0..cols)
        .filter(|c| !pivots.contains(c))
        .map(|free| {
            let mut v = vec![Q::zero(); cols];
            v[free] = Q::from_integer(1.into());
            for (row, &pc) in pivots.iter().enumerate() {
                v[pc] = -m[row][free].clone();
            }
            v
        })
        .collect()
}
