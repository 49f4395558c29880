//! Polynomials in the model variable whose coefficients may hold free
//! symbols, and their conversions from and to rational polynomials (and of
//! matrices of them).

use crate::domain::Q;
use crate::matrix::Matrix;
use crate::model::Output;
use crate::poly::{MPoly, UPoly};

/// A polynomial in the model variable whose coefficients may hold free symbols.
pub type ParamPoly = UPoly<MPoly>;

/// Converts a rational polynomial to a [`ParamPoly`] with constant coefficients.
pub fn to_param(p: &UPoly<Q>) -> ParamPoly {
    p.map(|c| MPoly::constant(c.clone()))
}

/// The rational polynomial, if every coefficient is a constant.
pub fn to_rational(p: &ParamPoly) -> Option<UPoly<Q>> {
    let coeffs: Option<Vec<Q>> = p.coeffs().iter().map(MPoly::as_constant).collect();
    Some(UPoly::new(coeffs?))
}

/// The rational matrix, if every entry is a constant.
pub(super) fn constant_matrix(m: &Matrix<MPoly>) -> Option<Matrix<Q>> {
    let mut out = Matrix::zeros(m.rows(), m.cols());
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            out.set(i, j, m.get(i, j).as_constant()?);
        }
    }
    Some(out)
}

/// The numerator N = rigid·Δ + Σ wᵢ·Nᵢ of output `o` (y = N/Δ), from Δ and the
/// response numerators `nums` of its input.
pub(crate) fn output_numerator(o: &Output, delta: &ParamPoly, nums: &[ParamPoly]) -> ParamPoly {
    let mut numerator = o.rigid.to_upoly_in(0).mul(delta);
    for (w, n) in o.weights.iter().zip(nums) {
        numerator = numerator.add(&w.to_upoly_in(0).mul(n));
    }
    numerator
}
