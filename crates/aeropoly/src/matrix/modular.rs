//! Multimodular determinant of a polynomial matrix K(x) over ℚ[x].
//!
//! Denominators are cleared row by row ([`IntPolyMatrix`]), the integer
//! matrix is reduced modulo word-size primes p < 2⁶², `det K′ mod p` is
//! computed per prime, and the coefficients are recovered by the Chinese
//! remainder theorem in the symmetric range once the product of the primes
//! exceeds twice the Hadamard-type bound of
//! [`IntPolyMatrix::coefficient_bound_bits`] (as FLINT's `fmpz_mat_charpoly`
//! and `fmpz_mat_det_modular` do). No prime is "unlucky": each per-prime
//! result is exactly `det K′ mod p`.
//!
//! Per prime, two methods:
//! * **Pencil** (every entry of degree ≤ 1, K = A + xC): pick a shift s with
//!   `A_s = A + sC` invertible mod p (s = 0 first), then
//!   `det(A_s + yC) = det(A_s)·det(I + yM)` with `M = A_s⁻¹C`, and
//!   `det(I + yM) = Σ c_{n−j}(−1)^j y^j` from the characteristic polynomial
//!   `χ_M = Σ cₖλᵏ`, computed by Hessenberg reduction (Cohen, *A Course in
//!   Computational Algebraic Number Theory*, Alg. 2.2.9); finally x = y + s
//!   by a Taylor shift. O(n³) per prime, and K_A may be singular.
//! * **Evaluation**: `det K′(t) mod p` by Gaussian elimination at t = 0..D
//!   (D the degree bound), then Newton interpolation. O(n³·D) per prime; any
//!   degree, and the fallback when every tried shift is singular mod p.

use num_bigint::BigInt;
use num_traits::{One, Zero};

use super::Matrix;
use super::intpoly::IntPolyMatrix;
use crate::domain::{Q, Zp, primes};
use crate::poly::UPoly;

/// Which per-prime method [`determinant_modular`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PerPrime {
    /// Hessenberg charpoly of `A⁻¹C` for linear pencils, else evaluation.
    Auto,
    /// Evaluation at D + 1 points and interpolation, always.
    Evaluation,
}

/// `det K` by the multimodular method (see the module doc).
///
/// ```
/// use aeropoly::matrix::{Matrix, PerPrime, determinant, determinant_modular};
/// use aeropoly::poly::UPoly;
/// let e = |c: &[i64]| UPoly::from_ints(c);
/// let k = Matrix::from_rows(vec![vec![e(&[5, -1]), e(&[-2])], vec![e(&[-2]), e(&[2, -1])]]).unwrap();
/// assert_eq!(determinant_modular(&k, PerPrime::Auto), UPoly::from_ints(&[6, -7, 1]));
/// assert_eq!(determinant_modular(&k, PerPrime::Evaluation), determinant(&k));
/// ```
pub fn determinant_modular(m: &Matrix<UPoly<Q>>, method: PerPrime) -> UPoly<Q> {
    assert!(m.is_square(), "determinant of a non-square matrix");
    let k = IntPolyMatrix::from_matrix(m);
    if k.n == 0 {
        return UPoly::constant(Q::one());
    }
    let d = k.degree_bound();
    let need = k.coefficient_bound_bits() + 2;
    let linear = k.max_degree() <= 1 && method == PerPrime::Auto;
    let mut acc: Vec<BigInt> = vec![BigInt::zero(); d + 1];
    let mut modulus = BigInt::one();
    for p in primes() {
        if modulus.bits() > need {
            break;
        }
        let f = Zp::new(p);
        let r = if linear {
            pencil_det(&k, &f, d).unwrap_or_else(|| eval_det(&k, &f, d))
        } else {
            eval_det(&k, &f, d)
        };
        crt_step(&mut acc, &modulus, &r, &f);
        modulus *= p;
    }
    let half = &modulus >> 1u32;
    let coeffs = acc
        .into_iter()
        .map(|c| if c > half { c - &modulus } else { c })
        .collect();
    k.unscale(coeffs)
}

/// `x ← x + M·((r − x)·M⁻¹ mod p)` for each coefficient: then `x ≡ r (mod p)`
/// and `x` is unchanged modulo `M`, with `0 ≤ x < M·p`.
fn crt_step(acc: &mut [BigInt], modulus: &BigInt, r: &[u64], f: &Zp) {
    let m_mod = f.reduce(modulus);
    let m_inv = f.inv(m_mod);
    for (x, &ri) in acc.iter_mut().zip(r) {
        let xm = f.reduce(x);
        let t = f.leave(f.mul(f.sub(f.enter(ri), xm), m_inv));
        if t != 0 {
            *x += modulus * t;
        }
    }
}

/// Residues of the entries' coefficient `k` (0 beyond the degree), row-major.
fn coefficient_matrix(k: &IntPolyMatrix, f: &Zp, deg: usize) -> Vec<u64> {
    k.entries
        .iter()
        .map(|e| e.get(deg).map_or(0, |c| f.reduce(c)))
        .collect()
}

/// In-place LU with row pivoting of the `n × n` row-major `a`; returns the
/// determinant (0 when singular, the factorisation then being unusable) and the
/// pivot rows.
fn lu(a: &mut [u64], n: usize, f: &Zp) -> (u64, Vec<usize>) {
    let mut det = f.one();
    let mut perm = Vec::with_capacity(n);
    for c in 0..n {
        let Some(piv) = (c..n).find(|&r| a[r * n + c] != 0) else {
            return (0, perm);
        };
        perm.push(piv);
        if piv != c {
            for j in 0..n {
                a.swap(piv * n + j, c * n + j);
            }
            det = f.neg(det);
        }
        let pv = a[c * n + c];
        det = f.mul(det, pv);
        let inv = f.inv(pv);
        for r in (c + 1)..n {
            let l = f.mul(a[r * n + c], inv);
            a[r * n + c] = l;
            if l == 0 {
                continue;
            }
            let (top, bottom) = a.split_at_mut(r * n);
            let prow = &top[c * n..c * n + n];
            let rrow = &mut bottom[..n];
            for j in (c + 1)..n {
                rrow[j] = f.sub(rrow[j], f.mul(l, prow[j]));
            }
        }
    }
    (det, perm)
}

/// Solves `LU x = P b` in place for each column of the row-major `b` (n × n).
fn lu_solve(lu: &[u64], perm: &[usize], b: &mut [u64], n: usize, f: &Zp) {
    for (c, &p) in perm.iter().enumerate() {
        if p != c {
            for j in 0..n {
                b.swap(p * n + j, c * n + j);
            }
        }
    }
    // Forward: unit lower triangle.
    for i in 0..n {
        for k in 0..i {
            let l = lu[i * n + k];
            if l == 0 {
                continue;
            }
            let (top, bottom) = b.split_at_mut(i * n);
            let src = &top[k * n..k * n + n];
            for (x, &y) in bottom[..n].iter_mut().zip(src) {
                *x = f.sub(*x, f.mul(l, y));
            }
        }
    }
    // Backward: upper triangle.
    for i in (0..n).rev() {
        for k in (i + 1)..n {
            let u = lu[i * n + k];
            if u == 0 {
                continue;
            }
            let (top, bottom) = b.split_at_mut(k * n);
            let dst = &mut top[i * n..i * n + n];
            for (x, &y) in dst.iter_mut().zip(&bottom[..n]) {
                *x = f.sub(*x, f.mul(u, y));
            }
        }
        let inv = f.inv(lu[i * n + i]);
        for x in &mut b[i * n..i * n + n] {
            *x = f.mul(*x, inv);
        }
    }
}

/// The characteristic polynomial `det(λI − M)` mod p (ascending, monic, n + 1
/// coefficients) by Hessenberg reduction; `h` is consumed.
pub(crate) fn charpoly_mod(mut h: Vec<u64>, n: usize, f: &Zp) -> Vec<u64> {
    for m in 1..n.saturating_sub(1) {
        let Some(i) = (m..n).find(|&i| h[i * n + m - 1] != 0) else {
            continue;
        };
        if i != m {
            for j in 0..n {
                h.swap(i * n + j, m * n + j);
            }
            for r in 0..n {
                h.swap(r * n + i, r * n + m);
            }
        }
        let inv = f.inv(h[m * n + m - 1]);
        for i in (m + 1)..n {
            let u = f.mul(h[i * n + m - 1], inv);
            if u == 0 {
                continue;
            }
            // row_i −= u·row_m ; col_m += u·col_i
            let (top, bottom) = h.split_at_mut(i * n);
            let rm = &top[m * n..m * n + n];
            for (x, &y) in bottom[..n].iter_mut().zip(rm) {
                *x = f.sub(*x, f.mul(u, y));
            }
            for r in 0..n {
                h[r * n + m] = f.add(h[r * n + m], f.mul(u, h[r * n + i]));
            }
        }
    }
    // p_m(λ) = (λ − h_mm) p_{m−1} − Σ_{i<m} (∏ subdiagonal) h_{i−1,m−1} p_{i−1}
    let mut p: Vec<Vec<u64>> = vec![vec![f.one()]];
    for m in 1..=n {
        let prev = &p[m - 1];
        let mut pm = vec![0u64; m + 1];
        let hmm = h[(m - 1) * n + m - 1];
        for (k, &c) in prev.iter().enumerate() {
            pm[k + 1] = f.add(pm[k + 1], c);
            pm[k] = f.sub(pm[k], f.mul(hmm, c));
        }
        let mut t = f.one();
        for i in (1..m).rev() {
            t = f.mul(t, h[i * n + i - 1]);
            if t == 0 {
                break;
            }
            let c = f.mul(t, h[(i - 1) * n + m - 1]);
            for (k, &v) in p[i - 1].iter().enumerate() {
                pm[k] = f.sub(pm[k], f.mul(c, v));
            }
        }
        p.push(pm);
    }
    p.pop().expect("n + 1 polynomials")
}

/// `q(y) ← q(y + s)` mod p, in place (Horner-style synthetic division passes).
fn taylor_shift_mod(q: &mut [u64], s: u64, f: &Zp) {
    let n = q.len();
    for i in 0..n {
        for j in (i..n.saturating_sub(1)).rev() {
            q[j] = f.add(q[j], f.mul(s, q[j + 1]));
        }
    }
}

/// The pencil method (module doc); `None` if no tried shift makes `A_s` invertible mod p.
fn pencil_det(k: &IntPolyMatrix, f: &Zp, d: usize) -> Option<Vec<u64>> {
    let n = k.n;
    let a = coefficient_matrix(k, f, 0);
    let c = coefficient_matrix(k, f, 1);
    for s in 0..4u64 {
        let sm = f.small(s as i64);
        let mut as_ = a.clone();
        if s > 0 {
            for (x, &y) in as_.iter_mut().zip(&c) {
                *x = f.add(*x, f.mul(sm, y));
            }
        }
        let (det, perm) = lu(&mut as_, n, f);
        if det == 0 {
            continue;
        }
        let mut mm = c.clone();
        lu_solve(&as_, &perm, &mut mm, n, f);
        let chi = charpoly_mod(mm, n, f);
        // det(I + yM) = Σ_j c_{n−j} (−1)^j y^j, times det(A_s).
        let mut q: Vec<u64> = (0..=n)
            .map(|j| {
                let v = f.mul(det, chi[n - j]);
                if j % 2 == 1 { f.neg(v) } else { v }
            })
            .collect();
        taylor_shift_mod(&mut q, f.neg(sm), f);
        q.resize(d + 1, 0);
        return Some(q.into_iter().map(|v| f.leave(v)).collect());
    }
    None
}

/// The evaluation method (module doc); ordinary residues, `d + 1` coefficients.
fn eval_det(k: &IntPolyMatrix, f: &Zp, d: usize) -> Vec<u64> {
    let n = k.n;
    let coeffs: Vec<Vec<u64>> = k
        .entries
        .iter()
        .map(|e| e.iter().map(|c| f.reduce(c)).collect())
        .collect();
    let xs: Vec<u64> = (0..=d).map(|t| f.small(t as i64)).collect();
    let ys: Vec<u64> = xs
        .iter()
        .map(|&t| {
            let mut a: Vec<u64> = coeffs
                .iter()
                .map(|e| e.iter().rev().fold(0, |acc, &c| f.add(f.mul(acc, t), c)))
                .collect();
            lu(&mut a, n, f).0
        })
        .collect();
    // Newton divided differences, then expansion to monomial coefficients.
    let mut dd = ys;
    for j in 1..=d {
        for i in (j..=d).rev() {
            let den = f.inv(f.sub(xs[i], xs[i - j]));
            dd[i] = f.mul(f.sub(dd[i], dd[i - 1]), den);
        }
    }
    let mut poly = vec![0u64; d + 1];
    for i in (0..=d).rev() {
        // poly ← poly·(x − xs[i]) + dd[i]
        for j in (1..=d).rev() {
            poly[j] = f.sub(poly[j - 1], f.mul(xs[i], poly[j]));
        }
        poly[0] = f.add(f.neg(f.mul(xs[i], poly[0])), dd[i]);
    }
    poly.into_iter().map(|v| f.leave(v)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};
    use crate::matrix::determinant;

    fn lin(rows: &[&[(i64, i64)]]) -> Matrix<UPoly<Q>> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|&(a, b)| UPoly::from_ints(&[a, b])).collect())
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn singular_aerodynamic_matrix_and_shifts() {
        // K_A with a zero column, K_S singular at 0 too (forces a shift).
        let k = lin(&[
            &[(0, -1), (2, 0), (1, -3)],
            &[(2, 0), (0, 0), (1, -1)],
            &[(1, 0), (1, 0), (0, 0)],
        ]);
        let b = determinant(&k);
        assert_eq!(determinant_modular(&k, PerPrime::Auto), b);
        assert_eq!(determinant_modular(&k, PerPrime::Evaluation), b);
    }

    #[test]
    fn rational_and_quadratic_entries() {
        let e = |c: Vec<Q>| UPoly::new(c);
        let k = Matrix::from_rows(vec![
            vec![e(vec![rat(1, 3), int(0), rat(-5, 7)]), e(vec![int(2), rat(1, 2)])],
            vec![e(vec![rat(-9, 4)]), e(vec![int(1), int(1), int(1), rat(1, 11)])],
        ])
        .unwrap();
        assert_eq!(determinant_modular(&k, PerPrime::Auto), determinant(&k));
        let zero = lin(&[&[(1, 1), (2, 2)], &[(1, 1), (2, 2)]]);
        assert!(determinant_modular(&zero, PerPrime::Auto).is_zero());
    }

    #[test]
    fn taylor_shift_mod_p() {
        let f = Zp::new(primes().next().unwrap());
        let mut q: Vec<u64> = [1, 2, 1].iter().map(|&x| f.small(x)).collect();
        taylor_shift_mod(&mut q, f.small(1), &f);
        let back: Vec<u64> = q.iter().map(|&x| f.leave(x)).collect();
        assert_eq!(back, vec![4, 4, 1]);
    }
}
