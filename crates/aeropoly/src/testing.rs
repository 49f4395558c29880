//! Property testing for users (cargo feature `proptest`): strategies for
//! random structural and aerodynamic matrices, random invertible and
//! unimodular coordinate changes and random models, and helpers to compare
//! two derivations of one structure.
//!
//! A change of coordinates θ = T·u (T constant and invertible) turns
//! K θ = f into (Tᵀ K T) u = Tᵀ f, so Δ' = det(T)²·Δ: the same roots, the
//! same multiplicities and, for a symmetric K, the same stability indices
//! (Sylvester's law of inertia). [`transform`] builds that model and
//! [`assert_same_roots`] checks the consequence, so "my two derivations of
//! this wing have the same divergence pressure" is a few lines:
//!
//! ```
//! use aeropoly::testing::{assert_same_roots, invertible, model, transform};
//! use proptest::prelude::*;
//!
//! proptest!(ProptestConfig::with_cases(8), |(m in model(1..=3), t in invertible(3))| {
//!     let t = aeropoly::testing::resize(&t, m.size());
//!     assert_same_roots(&m, &transform(&m, &t));
//! });
//! ```
//!
//! The module only uses the public API, so it reads as an example too.

use proptest::prelude::*;

use crate::analysis::{AnalysisOptions, RootAnalysis, analyze, equivalence};
use crate::domain::{Q, int};
use crate::matrix::{Matrix, determinant};
use crate::model::{Input, Model};
use crate::poly::MPoly;

/// Small integers for matrix entries.
fn small(range: std::ops::RangeInclusive<i64>, len: usize) -> impl Strategy<Value = Vec<i64>> {
    proptest::collection::vec(range, len)
}

fn square(n: usize, v: &[i64]) -> Matrix<Q> {
    Matrix::from_rows((0..n).map(|i| (0..n).map(|j| int(v[i * n + j])).collect()).collect())
        .expect("n rows of n entries")
}

/// Random symmetric positive definite n×n integer matrices K_S = BᵀB + I,
/// with B's entries in −3..=3.
pub fn spd_matrix(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    small(-3..=3, n * n).prop_map(move |b| {
        let b = square(n, &b);
        b.transpose().mul(&b).add(&Matrix::identity(n))
    })
}

/// Random n×n aerodynamic matrices with entries in −3..=3 (not symmetric in
/// general: aerodynamic stiffness need not be).
pub fn aero_matrix(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    small(-3..=3, n * n).prop_map(move |v| square(n, &v))
}

/// Random symmetric n×n aerodynamic matrices, entries in −3..=3.
pub fn symmetric_aero_matrix(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    aero_matrix(n).prop_map(|a| {
        let n = a.rows();
        let mut s = a.clone();
        for i in 0..n {
            for j in 0..i {
                s.set(i, j, a.get(j, i).clone());
            }
        }
        s
    })
}

/// Random n×n unimodular integer matrices (det ±1): a product of row
/// additions `row_i += c·row_j` and row swaps applied to the identity.
pub fn unimodular(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    proptest::collection::vec((0..n.max(1), 0..n.max(1), -2i64..=2, any::<bool>()), 0..=3 * n).prop_map(move |ops| {
        let mut rows: Vec<Vec<Q>> = (0..n).map(|i| Matrix::<Q>::identity(n).row(i).to_vec()).collect();
        for (i, j, c, swap) in ops {
            if i == j {
                continue;
            }
            if swap {
                rows.swap(i, j);
            } else {
                let rj = rows[j].clone();
                for (x, y) in rows[i].iter_mut().zip(&rj) {
                    *x += int(c) * y;
                }
            }
        }
        Matrix::from_rows(rows).expect("square")
    })
}

/// Random n×n invertible integer matrices: unimodular × diagonal with
/// entries in {±1, ±2, ±3}, so det T = ±Π dᵢ ≠ 0.
pub fn invertible(n: usize) -> impl Strategy<Value = Matrix<Q>> {
    (
        unimodular(n),
        proptest::collection::vec(prop_oneof![-3i64..=-1, 1i64..=3], n),
    )
        .prop_map(move |(u, d)| {
            let mut diag = Matrix::zeros(n, n);
            for (i, x) in d.iter().enumerate() {
                diag.set(i, i, int(*x));
            }
            u.mul(&diag)
        })
}

/// The leading `n`×`n` block of `t` when it is invertible, else the identity:
/// fits a transformation drawn for the largest size to a smaller model.
pub fn resize(t: &Matrix<Q>, n: usize) -> Matrix<Q> {
    if n > t.rows() || n > t.cols() {
        return Matrix::identity(n);
    }
    let block = Matrix::from_rows((0..n).map(|i| t.row(i)[..n].to_vec()).collect()).expect("square");
    if num_traits::Zero::is_zero(&determinant(&block)) {
        Matrix::identity(n)
    } else {
        block
    }
}

/// Random models K = K_S − q̄·K_A with `dofs` degrees of freedom (a range),
/// K_S from [`spd_matrix`], K_A from [`aero_matrix`], and one load case
/// `alpha` with a random integer right-hand side.
pub fn model(dofs: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Model> {
    dofs.prop_flat_map(|n| (spd_matrix(n), aero_matrix(n), small(-3..=3, n)))
        .prop_map(|(ks, ka, rhs)| with_load(from_parts(&ks, &ka), &rhs))
}

/// As [`model`] with a symmetric K_A: K is symmetric at every q̄, so the
/// stability index is invariant under [`transform`].
pub fn symmetric_model(dofs: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Model> {
    dofs.prop_flat_map(|n| (spd_matrix(n), symmetric_aero_matrix(n), small(-3..=3, n)))
        .prop_map(|(ks, ka, rhs)| with_load(from_parts(&ks, &ka), &rhs))
}

fn from_parts(ks: &Matrix<Q>, ka: &Matrix<Q>) -> Model {
    let names: Vec<String> = (1..=ks.rows()).map(|i| format!("theta{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    Model::from_parts("random model", &refs, ks, ka).expect("the strategies give square parts of one size")
}

fn with_load(mut m: Model, rhs: &[i64]) -> Model {
    m.inputs.push(Input {
        name: "alpha".into(),
        rhs: rhs.iter().map(|&x| MPoly::constant(int(x))).collect(),
    });
    m
}

fn poly_matrix(t: &Matrix<Q>) -> Matrix<MPoly> {
    t.map(|x| MPoly::constant(x.clone()))
}

/// The model in coordinates u with θ = T·u: K' = Tᵀ K T (and K_S', K_A'
/// likewise), loads Tᵀ f, output weights Tᵀ w. Printed reference results are
/// dropped (Δ changes by the factor det(T)²). Dof names are kept.
///
/// # Panics
/// If `t` is not `n`×`n` for the model's `n` dofs.
pub fn transform(model: &Model, t: &Matrix<Q>) -> Model {
    assert!(
        t.is_square() && t.rows() == model.size(),
        "T must be {0}×{0}",
        model.size()
    );
    let tp = poly_matrix(t);
    let tt = tp.transpose();
    let congruent = |k: &Matrix<MPoly>| tt.mul(k).mul(&tp);
    let mut out = model.clone();
    out.stiffness = congruent(&model.stiffness);
    out.parts = model.parts.as_ref().map(|(ks, ka)| (congruent(ks), congruent(ka)));
    for input in &mut out.inputs {
        input.rhs = tt.mul_vec(&input.rhs);
    }
    for output in &mut out.outputs {
        output.weights = tt.mul_vec(&output.weights);
    }
    out.expected = None;
    out.title = format!("{} (transformed)", model.title);
    out
}

/// `Ok` when the two models have proportional characteristic polynomials
/// (hence the same roots and multiplicities) and, when both are numeric,
/// the same certified real roots; when both K(q̄) are moreover symmetric,
/// also the same stability classes, indices and divergence. Otherwise what
/// differs.
///
/// Why only symmetric K for the classes: the stability index counts negative
/// real eigenvalues of K, which a congruence TᵀKT preserves for symmetric K
/// (Sylvester) but not in general (a similarity T⁻¹KT preserves it always).
pub fn same_roots(a: &Model, b: &Model) -> Result<(), String> {
    let options = AnalysisOptions::default();
    let (ra, rb) = (analyze(a, &options), analyze(b, &options));
    let sy = &a.symbols;
    equivalence(&ra.characteristic, &rb.characteristic).map_err(|d| {
        format!(
            "characteristic polynomials are not proportional: Δ_a = {}, Δ_b = {} ({d:?})",
            ra.characteristic.to_text(&a.variable, sy),
            rb.characteristic.to_text(&b.variable, &b.symbols)
        )
    })?;
    let (Some(xa), Some(xb)) = (&ra.roots, &rb.roots) else {
        return Ok(());
    };
    let symmetric = a.stiffness.first_asymmetry().is_none() && b.stiffness.first_asymmetry().is_none();
    if xa.real.len() != xb.real.len() {
        return Err(format!("{} real roots against {}", xa.real.len(), xb.real.len()));
    }
    for (i, (p, q)) in xa.real.iter().zip(&xb.real).enumerate() {
        let overlap = p.root.lo <= q.root.hi && q.root.lo <= p.root.hi;
        if !overlap || p.root.multiplicity != q.root.multiplicity || p.root.exact != q.root.exact {
            return Err(format!("root {} differs: {:?} against {:?}", i + 1, p.root, q.root));
        }
        if symmetric && (p.class, p.index_below, p.index_above) != (q.class, q.index_below, q.index_above) {
            return Err(format!(
                "root {} ({}) is {} ({}→{}) in one model and {} ({}→{}) in the other",
                i + 1,
                p.root.value,
                p.class.name(),
                p.index_below,
                p.index_above,
                q.class.name(),
                q.index_below,
                q.index_above
            ));
        }
    }
    // Which root (by position) is the divergence.
    let at = |r: &RootAnalysis| r.divergence().map(|d| r.real.iter().position(|x| std::ptr::eq(x, d)));
    if symmetric && at(xa) != at(xb) {
        return Err(format!("divergence {:?} against {:?}", at(xa), at(xb)));
    }
    Ok(())
}

/// Panics with what differs unless [`same_roots`] holds.
pub fn assert_same_roots(a: &Model, b: &Model) {
    if let Err(why) = same_roots(a, b) {
        panic!("the models `{}` and `{}` differ: {why}", a.title, b.title);
    }
}
