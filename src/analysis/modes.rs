//! Mode shapes: the null vector of K(q̄) at a real root of Δ.
//!
//! At a rational root the null space of the rational matrix K(r) is computed
//! exactly. At an irrational root the bracket is refined to high precision
//! and the adjugate of K(r̃) is formed exactly (fraction-free solve with the
//! identity as right-hand side): at a simple root adj K(r) = c·v·wᵀ has rank
//! one, so its largest column is the mode to the precision of r̃. Large
//! models use one step of floating-point inverse iteration instead.

use nalgebra::{DMatrix, DVector};
use num_traits::{Signed, Zero};

use super::stability::eval_matrix;
use crate::domain::Q;
use crate::matrix::{Matrix, null_space, solve};
use crate::numeric::q_to_f64;
use crate::poly::UPoly;

/// How a mode shape is scaled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Normalization {
    /// The component of largest magnitude is +1 (the default).
    #[default]
    Largest,
    /// The last non-zero component is +1 (the textbook convention for tip twist).
    Last,
}

/// A mode shape, exact when the root is rational.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// The normalised shape.
    pub shape: Vec<f64>,
    /// The exact shape, when the root is rational.
    pub exact: Option<Vec<Q>>,
    /// Dimension of the null space (1 for a simple root; more is reported).
    pub nullity: usize,
}

/// Above this size the adjugate is too costly (a 30 × 30 fraction-free solve with
/// 200-bit entries takes seconds) and f64 inverse iteration is used.
const EXACT_MODE_LIMIT: usize = 12;

fn normalise_exact(v: &[Q], how: Normalization) -> Option<Vec<Q>> {
    let pivot = match how {
        Normalization::Last => v.iter().rev().find(|x| !x.is_zero())?.clone(),
        Normalization::Largest => {
            let mut best = v.iter().find(|x| !x.is_zero())?.clone();
            for x in v {
                if x.abs() > best.abs() {
                    best = x.clone();
                }
            }
            best
        }
    };
    Some(v.iter().map(|x| x / &pivot).collect())
}

fn normalise_f64(v: &[f64], how: Normalization) -> Vec<f64> {
    let pivot = match how {
        Normalization::Last => v.iter().rev().copied().find(|x| *x != 0.0),
        Normalization::Largest => v.iter().copied().fold(None, |b: Option<f64>, x| match b {
            Some(b) if b.abs() >= x.abs() => Some(b),
            _ if x != 0.0 => Some(x),
            b => b,
        }),
    }
    .unwrap_or(1.0);
    v.iter().map(|x| x / pivot).collect()
}

/// The mode at an exactly rational root.
pub fn exact_mode(k: &Matrix<UPoly<Q>>, r: &Q, how: Normalization) -> Option<Mode> {
    let basis = null_space(&eval_matrix(k, r));
    let v = normalise_exact(basis.first()?, how)?;
    Some(Mode {
        shape: v.iter().map(q_to_f64).collect(),
        exact: Some(v),
        nullity: basis.len(),
    })
}

/// The mode at an irrational root approximated by `r` (a point of a tight bracket).
pub fn approximate_mode(k: &Matrix<UPoly<Q>>, r: &Q, how: Normalization) -> Option<Mode> {
    let n = k.rows();
    let a = eval_matrix(k, r);
    let raw: Vec<f64> = if n <= EXACT_MODE_LIMIT {
        let identity: Vec<Vec<Q>> = (0..n)
            .map(|j| {
                (0..n)
                    .map(|i| if i == j { Q::from_integer(1.into()) } else { Q::zero() })
                    .collect()
            })
            .collect();
        let (_, cols) = solve(&a, &identity)?;
        let norm = |c: &Vec<Q>| c.iter().map(|x| x.abs()).max().unwrap_or_else(Q::zero);
        let best = cols.iter().max_by(|x, y| norm(x).cmp(&norm(y)))?;
        if norm(best).is_zero() {
            return None;
        }
        let scale = norm(best);
        best.iter().map(|x| q_to_f64(&(x / &scale))).collect()
    } else {
        let m = DMatrix::from_fn(n, n, |i, j| q_to_f64(a.get(i, j)));
        let lu = m.lu();
        let mut x = DVector::from_fn(n, |i, _| 1.0 + (i as f64) / (n as f64));
        for _ in 0..3 {
            x = lu.solve(&x)?;
            let s = x.amax();
            if !s.is_finite() || s == 0.0 {
                return None;
            }
            x /= s;
        }
        x.iter().copied().collect()
    };
    Some(Mode {
        shape: normalise_f64(&raw, how),
        exact: None,
        nullity: 1,
    })
}

/// ½ vᵀ K_S v, exactly.
pub fn strain_energy(ks: &Matrix<Q>, v: &[Q]) -> Q {
    let kv = ks.mul_vec(v);
    v.iter().zip(&kv).map(|(a, b)| a * b).fold(Q::zero(), |acc, t| acc + t) / Q::from_integer(2.into())
}

/// ½ vᵀ K_S v in floating point.
pub fn strain_energy_f64(ks: &Matrix<Q>, v: &[f64]) -> f64 {
    let n = v.len();
    let mut e = 0.0;
    for i in 0..n {
        for j in 0..n {
            e += v[i] * q_to_f64(ks.get(i, j)) * v[j];
        }
    }
    e / 2.0
}
