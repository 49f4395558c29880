//! The sweep's **fast path**: Δ and the output numerators, computed once
//! symbolically, have their coefficients evaluated in `f64` at each point;
//! when the degree in q̄ is at most 2 the roots come from the
//! cancellation-free quadratic formula (Press et al., *Numerical Recipes*,
//! §5.6), at degree 3 or 4 from the `roots` crate, polished by Newton steps
//! and confirmed by an independent count (sign changes of Δ across its
//! critical points) and a sign change beyond rounding on a small bracket
//! around each root. For a model linear in q̄ the stability index is, by its
//! definition (module `stability`), the number of roots of Δ between 0 and
//! q̄, so the classes follow from the roots alone; other models go to the
//! exact path. The f64 eigenvalue counts of K below only screen out points
//! that are not clear-cut: the index of K(s) just below and just above each
//! root is counted in `f64` twice: in the limit (K(r) has one zero
//! eigenvalue, of the sign of Δ(q̄)/Π(others) beside r) and at
//! r ∓ (0.4 and 1)·2⁻²⁰·max(1, |r|), around where the exact path counts it
//! (negative real eigenvalues of K(s): closed form for n ≤ 2, Schur via
//! `nalgebra` beyond); the two must agree. Whenever the answer is not
//! clear-cut — a leading coefficient or discriminant near zero (roots close
//! together or escaping), a root near q̄ = 0, an eigenvalue near zero or
//! near the real/complex boundary, a parity mismatch, degree > 4 — this
//! path answers `None` and the point goes to the exact path (module
//! `sweep`). Its roots are `f64` candidates without brackets, marked
//! `path = fast`.
//! A reversal candidate (a root of N) next to a root of Δ is not clear-cut
//! either: the exact path cancels gcd(N, Δ) before taking zeros of N/Δ.

use crate::analysis::{Analysis, RootClass};
use crate::model::Model;
use crate::numeric::q_to_f64;
use crate::poly::MPoly;

/// A polynomial compiled for fast `f64` evaluation.
#[derive(Clone, Debug)]
struct FPoly(Vec<(f64, Vec<(usize, i32)>)>);

impl FPoly {
    fn new(p: &MPoly) -> Self {
        FPoly(
            p.terms()
                .map(|(m, c)| {
                    let powers = m
                        .exps()
                        .iter()
                        .enumerate()
                        .filter(|(_, e)| **e > 0)
                        .map(|(v, e)| (v, *e as i32))
                        .collect();
                    (q_to_f64(c), powers)
                })
                .collect(),
        )
    }

    fn eval(&self, x: &[f64]) -> f64 {
        self.0
            .iter()
            .map(|(c, ps)| ps.iter().fold(*c, |acc, (v, e)| acc * x[*v].powi(*e)))
            .sum()
    }
}

/// Δ, the output numerators and K compiled for `f64` evaluation at values of
/// the free symbols.
pub(super) struct FastPath {
    delta: Vec<FPoly>,
    /// Δ(0) is identically zero: always take the exact path.
    delta_zero_root: bool,
    /// Every entry of K has degree ≤ 1 in q̄ and no constraint is declared:
    /// the index is a root count (see [`crate::analysis::IndexMethod::RootCount`]).
    linear: bool,
    /// Per output: the numerator's coefficients above its factor q̄^j.
    numerators: Vec<Vec<FPoly>>,
    /// K, row-major.
    k: Vec<FPoly>,
    n: usize,
}

/// What the fast path finds at one point (see [`super::SweepPoint`]).
pub(super) struct FastPoint {
    pub roots: Vec<(f64, RootClass)>,
    pub complex_pairs: usize,
    pub divergence: Option<f64>,
    pub reversals: Vec<Option<f64>>,
}

const TINY: f64 = 1e-9;

/// Real roots of `c₀ + c₁x + … + c₄x⁴` and the number of complex pairs,
/// `None` when not clear-cut (degree > 4, near-zero leading coefficient or
/// discriminant, a root near zero, a cubic or quartic whose count is not
/// confirmed: see the module doc).
fn low_degree_roots(c: &[f64]) -> Option<(Vec<f64>, usize)> {
    let scale = c.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return None;
    }
    let d = c.iter().rposition(|x| *x != 0.0)?;
    if d > 4 || (d > 0 && c[d].abs() < TINY * scale) || (d > 0 && c[0].abs() < TINY * scale) {
        return None;
    }
    if d >= 3 {
        return cubic_or_quartic_roots(&c[..=d]);
    }
    let roots = match d {
        0 => return Some((Vec::new(), 0)),
        1 => vec![-c[0] / c[1]],
        _ => {
            let (a, b, cc) = (c[2], c[1], c[0]);
            let disc = b * b - 4.0 * a * cc;
            if disc.abs() <= TINY * (b * b + (4.0 * a * cc).abs()) {
                return None;
            }
            if disc < 0.0 {
                return Some((Vec::new(), 1));
            }
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            let (r1, r2) = (q / a, cc / q);
            if r1 < r2 { vec![r1, r2] } else { vec![r2, r1] }
        }
    };
    roots.iter().all(|r| r.is_finite()).then_some((roots, 0))
}

/// `p(x)` and the bound `Σ |cᵢ| |x|ⁱ` on its rounding error scale.
fn eval_with_scale(c: &[f64], x: f64) -> (f64, f64) {
    c.iter()
        .rev()
        .fold((0.0, 0.0), |(v, s), ci| (v * x + ci, s * x.abs() + ci.abs()))
}

/// The real roots of the polynomial `c` of degree 3 or 4 from the `roots`
/// crate, polished and confirmed by the critical-point count (module doc).
fn cubic_or_quartic_roots(c: &[f64]) -> Option<(Vec<f64>, usize)> {
    let d = c.len() - 1;
    let solve = |c: &[f64]| -> Vec<f64> {
        match c.len() - 1 {
            4 => roots::find_roots_quartic(c[4], c[3], c[2], c[1], c[0])
                .as_ref()
                .to_vec(),
            3 => roots::find_roots_cubic(c[3], c[2], c[1], c[0]).as_ref().to_vec(),
            2 => roots::find_roots_quadratic(c[2], c[1], c[0]).as_ref().to_vec(),
            _ => roots::find_roots_linear(c[1], c[0]).as_ref().to_vec(),
        }
    };
    let dc: Vec<f64> = c.iter().enumerate().skip(1).map(|(i, x)| i as f64 * x).collect();
    let newton = |mut r: f64| {
        for _ in 0..3 {
            let (v, _) = eval_with_scale(c, r);
            let (dv, _) = eval_with_scale(&dc, r);
            if dv == 0.0 || !dv.is_finite() {
                break;
            }
            let next = r - v / dv;
            if !next.is_finite() {
                break;
            }
            r = next;
        }
        r
    };
    let mut roots: Vec<f64> = solve(c).into_iter().map(newton).collect();
    roots.sort_by(f64::total_cmp);
    // The sign of p at x when |p(x)| exceeds `margin` times its rounding-error scale.
    let sign_beyond = |x: f64, margin: f64| {
        let (v, s) = eval_with_scale(c, x);
        (v.abs() > margin * s && v.is_finite()).then_some(v > 0.0)
    };
    let clear = |x: f64| sign_beyond(x, TINY);
    // Each root: a sign change beyond rounding on a small bracket, brackets disjoint.
    let mut last_hi = f64::NEG_INFINITY;
    for &r in &roots {
        let h = 1e-7 * r.abs().max(1.0);
        let certain = |x: f64| sign_beyond(x, 1e3 * f64::EPSILON);
        if !r.is_finite() || r - h <= last_hi || certain(r - h)? == certain(r + h)? {
            return None;
        }
        last_hi = r + h;
    }
    // The independent count: sign changes of p across its critical points.
    let mut crit: Vec<f64> = solve(&dc);
    crit.sort_by(f64::total_cmp);
    let lead_positive = c[d] > 0.0;
    let minus_infinity = lead_positive == d.is_multiple_of(2);
    let mut signs = vec![minus_infinity];
    for &x in &crit {
        signs.push(clear(x)?);
    }
    signs.push(lead_positive);
    let count = signs.windows(2).filter(|w| w[0] != w[1]).count();
    (count == roots.len() && (d - count).is_multiple_of(2)).then_some((roots, (d - count) / 2))
}

/// The stability index just below and just above a simple root r of
/// Δ = det K, from K(r) (row-major, n×n) and Δ′(r): K(r) has one eigenvalue
/// at zero; as q̄ → r± it is ≈ sign(Δ(q̄))/Π(other eigenvalues), real, while
/// the others stay put. `None` when not clear-cut (another eigenvalue near
/// zero or near the real/complex boundary).
fn near_root_indices(n: usize, a: &[f64], dprime: f64) -> Option<(usize, usize)> {
    let norm = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !norm.is_finite() || dprime == 0.0 {
        return None;
    }
    let tol = TINY * norm.max(f64::MIN_POSITIVE);
    let negative_others = match n {
        1 => 0,
        2 => {
            let tr = a[0] + a[3];
            if tr.abs() <= tol {
                return None;
            }
            usize::from(tr < 0.0)
        }
        _ => {
            let m = nalgebra::DMatrix::from_row_slice(n, n, a);
            let mut z = crate::numeric::complex_eigenvalues_bounded(&m)?;
            z.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
            if z[0].norm() > 1e-6 * norm || z[1].norm() <= 1e-6 * norm {
                return None;
            }
            let mut count = 0;
            for w in &z[1..] {
                if w.im != 0.0 && w.im.abs() <= 1e-7 * norm {
                    return None;
                }
                if w.im == 0.0 && w.re < 0.0 {
                    count += 1;
                }
            }
            count
        }
    };
    // The small eigenvalue has the sign of Δ times that of Π(others).
    let others_negative_product = negative_others % 2 == 1;
    let small_negative = |delta_negative: bool| usize::from(delta_negative != others_negative_product);
    Some((
        negative_others + small_negative(dprime > 0.0),
        negative_others + small_negative(dprime < 0.0),
    ))
}

/// Negative real eigenvalues of a real n×n matrix (row-major), `None` when
/// an eigenvalue is near zero or near the real/complex boundary.
fn negative_real_eigenvalues(n: usize, a: &[f64]) -> Option<usize> {
    let norm = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return None;
    }
    let tol = TINY * norm;
    match n {
        1 => (a[0].abs() > tol).then_some(usize::from(a[0] < 0.0)),
        2 => {
            // det < 0: one negative eigenvalue; det > 0 and tr > 0: none;
            // det > 0, tr < 0: two unless they form a complex pair.
            let (tr, det) = (a[0] + a[3], a[0] * a[3] - a[1] * a[2]);
            let disc = (a[0] - a[3]).powi(2) + 4.0 * a[1] * a[2];
            if det.abs() <= 1e-12 * norm * norm {
                return None;
            }
            if det < 0.0 {
                return Some(1);
            }
            if tr > tol {
                return Some(0);
            }
            if tr.abs() <= tol || disc.abs() <= 1e-12 * norm * norm {
                return None;
            }
            Some(if disc < 0.0 { 0 } else { 2 })
        }
        _ => {
            let m = nalgebra::DMatrix::from_row_slice(n, n, a);
            let mut count = 0;
            for z in crate::numeric::complex_eigenvalues_bounded(&m)?.iter() {
                if z.norm() <= 1e-12 * norm || (z.im != 0.0 && z.im.abs() <= 1e-7 * norm) {
                    return None;
                }
                if z.im == 0.0 && z.re < 0.0 {
                    count += 1;
                }
            }
            Some(count)
        }
    }
}

impl FastPath {
    /// Compiles `model` with `a`, its symbolic analysis (free symbols left).
    pub(super) fn new(model: &Model, a: &Analysis) -> Self {
        let delta: Vec<FPoly> = a.characteristic.coeffs().iter().map(FPoly::new).collect();
        let numerators = a
            .outputs
            .iter()
            .map(|o| {
                // A factor q̄^j of N is exact and gives no positive root: drop it.
                let low = o.numerator.coeffs().iter().position(|c| !c.is_zero()).unwrap_or(0);
                o.numerator.coeffs()[low..].iter().map(FPoly::new).collect()
            })
            .collect();
        let n = model.size();
        let k = (0..n * n)
            .map(|i| FPoly::new(model.stiffness.get(i / n, i % n)))
            .collect();
        FastPath {
            delta_zero_root: a.characteristic.coeff(0).is_zero(),
            linear: model.constraints.is_empty()
                && (0..n).all(|i| (0..n).all(|j| model.stiffness.get(i, j).degree_in(0) <= 1)),
            delta,
            numerators,
            k,
            n,
        }
    }

    /// The point at `x` = (0, free symbols in model order), or `None` when
    /// it is not clear-cut.
    pub(super) fn point(&self, x: &[f64]) -> Option<FastPoint> {
        if self.delta_zero_root || !self.linear {
            return None;
        }
        let c: Vec<f64> = self.delta.iter().map(|p| p.eval(x)).collect();
        let (roots, complex_pairs) = low_degree_roots(&c)?;
        // The roots are simple and clear of 0 (`low_degree_roots`): the index
        // on interval i is the number of roots between 0 and that interval.
        let below_zero = roots.iter().filter(|r| **r < 0.0).count();
        let index = |i: usize| i.abs_diff(below_zero);
        let by_count: Vec<RootClass> = (0..roots.len())
            .map(|i| RootClass::of(index(i), index(i + 1)))
            .collect();
        // Indices just below and above each root, in the limit (as the exact
        // path counts them): for a non-symmetric K the index may change
        // inside an interval, so no interval sample point would do.
        let n = self.n;
        let mut xs = x.to_vec();
        let mut classified = Vec::with_capacity(roots.len());
        for (i, r) in roots.iter().enumerate() {
            xs[0] = *r;
            let kv: Vec<f64> = self.k.iter().map(|p| p.eval(&xs)).collect();
            let dprime = c
                .iter()
                .enumerate()
                .skip(1)
                .rev()
                .fold(0.0, |acc, (i, ci)| acc * r + i as f64 * ci);
            let limit = near_root_indices(n, &kv, dprime)?;
            // The exact path counts at ~2⁻²⁰ (relative) from the root: the
            // same counts there, or the point is not clear-cut.
            let mut delta = r.abs().max(1.0) / (1u64 << 20) as f64;
            if i > 0 {
                delta = delta.min(0.25 * (r - roots[i - 1]));
            }
            if i + 1 < roots.len() {
                delta = delta.min(0.25 * (roots[i + 1] - r));
            }
            let mut count = |s: f64| {
                xs[0] = s;
                let kv: Vec<f64> = self.k.iter().map(|p| p.eval(&xs)).collect();
                negative_real_eigenvalues(n, &kv)
            };
            // Both ends of the range the exact point may lie in.
            let near = (count(r - delta)?, count(r + delta)?);
            if near != limit || (count(r - 0.4 * delta)?, count(r + 0.4 * delta)?) != limit {
                return None;
            }
            classified.push((*r, by_count[i]));
        }
        let roots = classified;
        let divergence = roots
            .iter()
            .find(|(r, c)| *c == RootClass::Entry && *r >= 0.0)
            .map(|(r, _)| *r);
        let mut reversals = Vec::with_capacity(self.numerators.len());
        for num in &self.numerators {
            let cn: Vec<f64> = num.iter().map(|p| p.eval(x)).collect();
            let (rs, _) = low_degree_roots(&cn)?;
            let reversal = rs.into_iter().find(|r| *r > 0.0);
            // A zero of N at (or near) a root of Δ may cancel: the exact path
            // decides whether it is a zero of N/Δ (`cancel`).
            if let Some(v) = reversal
                && roots.iter().any(|(r, _)| (r - v).abs() <= 1e-6 * v.abs().max(1.0))
            {
                return None;
            }
            reversals.push(reversal);
        }
        Some(FastPoint {
            roots,
            complex_pairs,
            divergence,
            reversals,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots_are_clear_cut_or_refused() {
        assert_eq!(low_degree_roots(&[6.0, -7.0, 1.0]), Some((vec![1.0, 6.0], 0)));
        assert_eq!(low_degree_roots(&[1.0, 0.0, 1.0]), Some((vec![], 1)));
        assert_eq!(low_degree_roots(&[1.0, -2.0, 1.0]), None); // double root
        assert_eq!(low_degree_roots(&[0.0, -2.0, 1.0]), None); // root at 0
        assert_eq!(low_degree_roots(&[1.0, 1.0, 1.0, 1.0, 1.0, 1.0]), None); // quintic
    }

    #[test]
    fn cubic_and_quartic_roots_are_clear_cut_or_refused() {
        // (x − 1)(x − 2)(x − 3)
        let (r, pairs) = low_degree_roots(&[-6.0, 11.0, -6.0, 1.0]).unwrap();
        assert_eq!(pairs, 0);
        assert!(r.iter().zip([1.0, 2.0, 3.0]).all(|(a, b)| (a - b).abs() < 1e-14));
        // (x − 2)(x² + 1): one real root, one pair
        let (r, pairs) = low_degree_roots(&[-2.0, 1.0, -2.0, 1.0]).unwrap();
        assert_eq!((r.len(), pairs), (1, 1));
        assert!((r[0] - 2.0).abs() < 1e-14);
        // (x − 1)(x − 2)(x − 3)(x − 4) and (x² + 1)(x² + 4)
        let (r, pairs) = low_degree_roots(&[24.0, -50.0, 35.0, -10.0, 1.0]).unwrap();
        assert_eq!((r.len(), pairs), (4, 0));
        assert!((r[3] - 4.0).abs() < 1e-13);
        assert_eq!(low_degree_roots(&[4.0, 0.0, 5.0, 0.0, 1.0]), Some((vec![], 2)));
        // A double root (x − 1)²(x − 3) and a near-double pair: refused.
        assert_eq!(low_degree_roots(&[-3.0, 7.0, -5.0, 1.0]), None);
        // (x − 1)(x − 1 − 10⁻¹⁰)(x + 2): two roots closer than the guards allow.
        let mul = |p: &[f64], r: f64| {
            let mut out = vec![0.0; p.len() + 1];
            for (i, c) in p.iter().enumerate() {
                out[i + 1] += c;
                out[i] -= r * c;
            }
            out
        };
        let close = mul(&mul(&[-1.0, 1.0], 1.0 + 1e-10), -2.0);
        assert_eq!(low_degree_roots(&close), None);
    }

    #[test]
    fn near_root_counts() {
        // K = diag(1 − q̄, 2 − q̄) at q̄ = 1: Δ′ = −1; index 0 below, 1 above.
        assert_eq!(near_root_indices(2, &[0.0, 0.0, 0.0, 1.0], -1.0), Some((0, 1)));
        // diag(·, −3): the other eigenvalue is negative.
        assert_eq!(near_root_indices(2, &[0.0, 0.0, 0.0, -3.0], 3.0), Some((1, 2)));
        assert_eq!(near_root_indices(1, &[0.0], 2.0), Some((1, 0)));
        let k3 = [0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -3.0];
        assert_eq!(near_root_indices(3, &k3, 6.0), Some((1, 2)));
        assert_eq!(near_root_indices(2, &[0.0, 0.0, 0.0, 0.0], 1.0), None);
    }
}
