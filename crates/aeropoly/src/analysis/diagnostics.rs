//! Degenerate models get a clear word instead of a meaningless answer.
//!
//! * det K ≡ 0: K(q̄) is singular for every q̄. Which dofs are involved is read
//!   from an exact null space of K at a rational sample point s (and of Kᵀ for
//!   the rows): if K(q̄)·v(q̄) = 0 identically then K(s)·v(s) = 0, so the dofs
//!   with a non-zero component of a null vector at s are the dependent ones
//!   (a sample point can only show *more* dependence than the generic one, and
//!   s is chosen away from small integers where coincidences live).
//! * Δ of degree 0, K_A = 0: nothing depends on q̄, no divergence is possible.
//! * K_S not symmetric: a structural stiffness matrix is a Hessian of the
//!   strain energy, so it must be; the first asymmetric pair is named.
//! * K_S not positive definite, by Sylvester's criterion: K_S ≻ 0 iff every
//!   leading principal minor is positive. Gaussian elimination without
//!   pivoting gives them as running products of the pivots, so the first
//!   non-positive pivot names the first failing minor.

use num_traits::{One, Signed, Zero};

use super::constraints::Reduced;
use super::param_poly::{ParamPoly, constant_matrix};
use super::stability::IndexMethod;
use super::warning::{Dependence, Warning};
use crate::domain::{Q, format_rational};
use crate::matrix::{Matrix, null_space};
use crate::model::Model;
use crate::poly::UPoly;

/// The rational point where K is sampled to find a dependence.
fn sample_point(k: usize) -> Q {
    // Distinct, non-small rationals: 1009/997, 1013/991, …
    const NUM: [i64; 4] = [1009, 1013, 1019, 1021];
    const DEN: [i64; 4] = [997, 991, 983, 977];
    Q::new(NUM[k % 4].into(), DEN[k % 4].into())
}

/// K with the variable and every free symbol replaced by sample rationals.
fn sampled(model: &Model) -> Option<(Q, Matrix<Q>)> {
    let s = sample_point(0);
    let nvars = model.symbols.names().len();
    let values: Vec<Option<Q>> = (0..nvars).map(|v| Some(sample_point(v))).collect();
    let n = model.size();
    let mut out = Matrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            out.set(i, j, model.stiffness.get(i, j).eval(&values)?);
        }
    }
    Some((s, out))
}

/// The names of the dofs `idx`.
pub(super) fn named(model: &Model, idx: &[usize]) -> Vec<String> {
    idx.iter().map(|&i| model.dofs[i].clone()).collect()
}

/// The dofs with a non-zero component in some vector of `basis`.
fn support(basis: &[Vec<Q>]) -> Vec<usize> {
    let n = basis.first().map_or(0, Vec::len);
    (0..n).filter(|&i| basis.iter().any(|v| !v[i].is_zero())).collect()
}

/// A combination such as `theta1 - 2*theta2`, for a null vector.
fn combination(model: &Model, v: &[Q]) -> String {
    let mut out = String::new();
    for (i, c) in v.iter().enumerate().filter(|(_, c)| !c.is_zero()) {
        let (sign, mag) = if c.is_negative() {
            ("-", -c.clone())
        } else {
            ("+", c.clone())
        };
        if out.is_empty() {
            if sign == "-" {
                out.push('-');
            }
        } else {
            out.push_str(&format!(" {sign} "));
        }
        if !mag.is_one() {
            out.push_str(&format_rational(&mag));
            out.push('*');
        }
        out.push_str(&model.dofs[i]);
    }
    out
}

/// The warning for det K ≡ 0, naming the dependent rows and columns.
pub fn singular_everywhere(model: &Model) -> Warning {
    let dependence = sampled(model).and_then(|(s, k)| {
        let cols = null_space(&k);
        let first = cols.first()?;
        let rows = support(&null_space(&k.transpose()));
        let columns = support(&cols);
        Some(Dependence {
            columns: named(model, &columns),
            sample: s,
            combination: combination(model, first),
            rows: (rows != columns).then(|| named(model, &rows)),
        })
    });
    Warning::SingularEverywhere {
        variable: model.variable.clone(),
        dependence,
    }
}

/// Leading principal minors by elimination without pivoting: the order and
/// value of the first that is not positive, if any.
pub fn first_nonpositive_leading_minor(a: &Matrix<Q>) -> Option<(usize, Q)> {
    // Integer fraction-free minors: rational elimination is gcd-bound (0.7 s at n = 40).
    crate::matrix::leading_minors(a)
        .into_iter()
        .enumerate()
        .find(|(_, d)| !d.is_positive())
        .map(|(k, d)| (k + 1, d))
}

/// Warnings about degenerate models beyond det K ≡ 0 and a singular K_S
/// (which [`super::analyze`] reports itself).
pub fn degenerate(model: &Model, characteristic: &ParamPoly) -> Vec<Warning> {
    let mut out = Vec::new();
    let variable = || model.variable.clone();
    let ka_zero = model.parts.as_ref().is_some_and(|(_, ka)| ka.is_zero());
    if ka_zero {
        out.push(Warning::NoAerodynamicStiffness { variable: variable() });
    }
    if !characteristic.is_zero() && characteristic.degree() == Some(0) {
        out.push(Warning::ConstantDeterminant { variable: variable() });
    }
    if let Some((ks, _)) = &model.parts {
        if let Some((i, j)) = ks.first_asymmetry() {
            let sy = &model.symbols;
            out.push(Warning::StructureAsymmetric {
                row: i,
                col: j,
                upper: ks.get(i, j).to_text(sy),
                lower: ks.get(j, i).to_text(sy),
                dofs: [model.dofs[i].clone(), model.dofs[j].clone()],
            });
        } else if let Some(ksq) = constant_matrix(ks)
            && let Some((order, minor)) = first_nonpositive_leading_minor(&ksq)
            && !minor.is_zero()
        {
            // A zero minor with the rest fine is a rigid-body freedom, reported elsewhere.
            out.push(Warning::StructureIndefinite {
                order,
                dofs: named(model, &(0..order).collect::<Vec<_>>()),
                minor,
                variable: variable(),
            });
        }
    }
    out
}

/// The warning that says which constraints were eliminated and what is left.
pub fn constraints_eliminated(model: &Model, reduced: &Reduced, reduced_det: &UPoly<Q>) -> Warning {
    Warning::ConstraintsEliminated {
        constrained: named(model, &model.constraints),
        kept: named(model, &reduced.kept),
        reduced_det: reduced_det.clone(),
        block_det: reduced.block_det.clone(),
        variable: model.variable.clone(),
    }
}

/// What the reader must know about the stability criterion the analysis
/// used (module doc of `stability`): nothing when the index is fixed by the
/// physics alone.
pub fn criterion(model: &Model, k: &Matrix<UPoly<Q>>, method: IndexMethod, reduced: bool) -> Option<Warning> {
    match method {
        IndexMethod::AsWritten => Some(Warning::IndexAsWritten {
            reduced,
            variable: model.variable.clone(),
        }),
        IndexMethod::EnergyNegated => Some(Warning::IndexEnergyNegated),
        IndexMethod::Energy if k.map(|p| p.coeff(0)).is_zero() && !k.is_zero() => Some(Warning::IndexUnoriented),
        IndexMethod::Energy => {
            let dofs: Vec<usize> = unoriented_blocks(k).into_iter().flatten().collect();
            (!dofs.is_empty() && !reduced).then(|| Warning::IndexUnorientedBlock {
                dofs: named(model, &dofs),
            })
        }
        _ => None,
    }
}

/// The blocks of K (connected components of its coupling graph: i ~ j when
/// K_ij or K_ji is not identically zero) on which K(0) vanishes. Negating
/// the equations of such a block keeps K symmetric and K(0) semi-definite,
/// so the energy criterion cannot orient them (docs/theory.md).
pub fn unoriented_blocks(k: &Matrix<UPoly<Q>>) -> Vec<Vec<usize>> {
    let n = k.rows();
    let mut component = vec![usize::MAX; n];
    let mut blocks = Vec::new();
    for start in 0..n {
        if component[start] != usize::MAX {
            continue;
        }
        let id = blocks.len();
        let mut block = vec![start];
        component[start] = id;
        let mut i = 0;
        while i < block.len() {
            let a = block[i];
            for (b, c) in component.iter_mut().enumerate() {
                if *c == usize::MAX && (!k.get(a, b).is_zero() || !k.get(b, a).is_zero()) {
                    *c = id;
                    block.push(b);
                }
            }
            i += 1;
        }
        block.sort_unstable();
        blocks.push(block);
    }
    blocks
        .into_iter()
        .filter(|b| b.len() < n && b.iter().all(|&i| b.iter().all(|&j| k.get(i, j).coeff(0).is_zero())))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;

    fn m(rows: &[&[i64]]) -> Matrix<Q> {
        Matrix::from_rows(rows.iter().map(|r| r.iter().map(|&x| int(x)).collect()).collect()).unwrap()
    }

    #[test]
    fn leading_minors() {
        assert_eq!(first_nonpositive_leading_minor(&m(&[&[2, 1], &[1, 2]])), None);
        assert_eq!(
            first_nonpositive_leading_minor(&m(&[&[1, 2], &[2, 1]])),
            Some((2, int(-3)))
        );
        assert_eq!(
            first_nonpositive_leading_minor(&m(&[&[-1, 0], &[0, 1]])),
            Some((1, int(-1)))
        );
        assert_eq!(
            first_nonpositive_leading_minor(&m(&[&[0, 1], &[1, 0]])),
            Some((1, int(0)))
        );
    }

    #[test]
    fn singular_model_names_its_dependent_dofs() {
        // Columns 1 and 2 equal: theta1 − theta2 is a null vector for every q̄.
        let ks = m(&[&[1, 1, 0], &[1, 1, 0], &[0, 0, 3]]);
        let ka = m(&[&[1, 1, 0], &[1, 1, 0], &[0, 0, 1]]);
        let model = Model::from_parts("s", &["theta1", "theta2", "theta3"], &ks, &ka).unwrap();
        let w = singular_everywhere(&model).to_string();
        assert!(
            w.contains("the columns of theta1, theta2 are linearly dependent"),
            "{w}"
        );
        assert!(w.contains("v = -theta1 + theta2"), "{w}");
        assert!(w.ends_with("and so are their rows"), "{w}");
    }
}
