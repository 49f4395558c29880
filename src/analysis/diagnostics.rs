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

use super::{IndexMethod, ParamPoly, Reduced};
use crate::domain::{Q, format_rational};
use crate::matrix::{Matrix, null_space};
use crate::model::Model;
use crate::poly::{MPoly, UPoly};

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

fn named(model: &Model, idx: &[usize]) -> String {
    idx.iter()
        .map(|&i| model.dofs[i].as_str())
        .collect::<Vec<_>>()
        .join(", ")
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
pub fn singular_everywhere(model: &Model) -> String {
    let base = "det K(q̄) ≡ 0: the model is singular at every q̄, so it has no characteristic polynomial";
    let Some((s, k)) = sampled(model) else {
        return format!("{base} (its rows are linearly dependent)");
    };
    let cols = null_space(&k);
    let rows = null_space(&k.transpose());
    if cols.is_empty() {
        return format!("{base} (its rows are linearly dependent)");
    }
    let (c, r) = (support(&cols), support(&rows));
    let mut msg = format!(
        "{base}: the columns of {} are linearly dependent (K·v = 0 at q̄ = {} for v = {})",
        named(model, &c),
        format_rational(&s),
        combination(model, &cols[0])
    );
    if r == c {
        msg.push_str(", and so are their rows");
    } else {
        msg.push_str(&format!("; the dependent rows are those of {}", named(model, &r)));
    }
    msg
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

fn constant(m: &Matrix<MPoly>) -> Option<Matrix<Q>> {
    let mut out = Matrix::zeros(m.rows(), m.cols());
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            out.set(i, j, m.get(i, j).as_constant()?);
        }
    }
    Some(out)
}

/// Warnings about degenerate models beyond det K ≡ 0 and a singular K_S
/// (which [`super::analyze`] reports itself).
pub fn degenerate(model: &Model, characteristic: &ParamPoly) -> Vec<String> {
    let mut out = Vec::new();
    let ka_zero = model.parts.as_ref().is_some_and(|(_, ka)| ka.is_zero());
    if ka_zero {
        out.push("K_A = 0: the model has no aerodynamic stiffness, so nothing depends on q̄".to_string());
    }
    if !characteristic.is_zero() && characteristic.degree() == Some(0) {
        out.push(
            "the characteristic polynomial has degree 0 (Δ does not depend on q̄): no divergence is possible"
                .to_string(),
        );
    }
    if let Some((ks, _)) = &model.parts {
        if let Some((i, j)) = ks.first_asymmetry() {
            let sy = &model.symbols;
            out.push(format!(
                "K_S is not symmetric: K_S[{},{}] = {} but K_S[{},{}] = {} ({} / {}); a structural stiffness matrix must be symmetric",
                i + 1,
                j + 1,
                ks.get(i, j).to_text(sy),
                j + 1,
                i + 1,
                ks.get(j, i).to_text(sy),
                model.dofs[i],
                model.dofs[j]
            ));
        } else if let Some(ksq) = constant(ks)
            && let Some((order, minor)) = first_nonpositive_leading_minor(&ksq)
            && !minor.is_zero()
        {
            // A zero minor with the rest fine is a rigid-body freedom, reported elsewhere.
            out.push(format!(
                "K_S is not positive definite: its leading minor of order {order} ({}) is {} ≤ 0; the structure is unstable at rest (q̄ = 0)",
                named(model, &(0..order).collect::<Vec<_>>()),
                format_rational(&minor)
            ));
        }
    }
    out
}

/// The warning that says which constraints were eliminated and what is left.
pub fn constraints_eliminated(model: &Model, reduced: &Reduced, reduced_det: &UPoly<Q>) -> String {
    let var = &model.variable;
    let mut msg = format!(
        "constraint equations of {} eliminated exactly: stability is judged on the stiffness of {} once the constraints hold, det K_r = Δ / det D = {} (det D = {})",
        named(model, &model.constraints),
        named(model, &reduced.kept),
        reduced_det.to_text(var),
        reduced.block_det.to_text(var)
    );
    if reduced.block_det.degree().is_some_and(|d| d > 0) {
        msg.push_str("; the roots of det D are where the constraints cannot be solved, not stability roots");
    }
    if reduced_det.coeff(0).is_zero() && !reduced_det.is_zero() {
        msg.push_str("; K_r(0) is singular: a rigid-body freedom remains that no constraint fixes");
    }
    msg
}

/// What the reader must know about the stability criterion the analysis
/// used (module doc of `stability`): nothing when the index is fixed by the
/// physics alone.
pub fn criterion(model: &Model, k: &Matrix<UPoly<Q>>, method: IndexMethod, reduced: bool) -> Vec<String> {
    let k0 = k.map(|p| p.coeff(0));
    let mut out = Vec::new();
    match method {
        IndexMethod::AsWritten => out.push(format!(
            "K(0) is singular and K is not symmetric{}: the unloaded structure is no reference for its rigid freedoms, so the stability index counts the negative real eigenvalues of K({}) as the equations are written — it changes if an equation is multiplied by −1. Declare trim or equilibrium equations as `constraints`, or write the equations as the gradient of an energy (K symmetric, K(0) positive semi-definite)",
            if reduced { " (after eliminating the constraints)" } else { "" },
            model.variable
        )),
        IndexMethod::EnergyNegated => out.push(
            "K is symmetric and K(0) is negative semi-definite: the equations are read as an energy gradient with every sign reversed, and the index is the inertia of −K"
                .to_string(),
        ),
        IndexMethod::Energy if k0.is_zero() && !k.is_zero() => out.push(
            "K(0) = 0: there is no structural stiffness to orient the equations, so the energy criterion takes K as written (symmetric); multiplying every equation by −1 would reverse the verdict"
                .to_string(),
        ),
        _ => {}
    }
    out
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
        let w = singular_everywhere(&model);
        assert!(
            w.contains("the columns of theta1, theta2 are linearly dependent"),
            "{w}"
        );
        assert!(w.contains("v = -theta1 + theta2"), "{w}");
        assert!(w.ends_with("and so are their rows"), "{w}");
    }
}
