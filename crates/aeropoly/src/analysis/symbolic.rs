//! Free parameters: closed forms of the characteristic and output
//! polynomials, and the critical values of a single free parameter p.
//!
//! For Δ(q̄; p) = Σ cᵢ(p) q̄ⁱ of degree n ≥ 1 in q̄, the real roots can change
//! in number or sign only where
//!
//! * **merge**: disc_q̄ Δ(p) = 0 — two roots coincide (a real pair is born or
//!   turns complex; divergence may appear or disappear). The discriminant is
//!   (−1)^{n(n−1)/2} Res(Δ, ∂Δ/∂q̄)/cₙ, a polynomial in p
//!   ([`crate::matrix::discriminant`]); the merged root is the common root of
//!   Δ and ∂Δ/∂q̄ at that p, certified exactly by [`super::merged`] (or
//!   reported as not certified);
//! * **leading**: cₙ(p) = 0 — a root escapes to infinity;
//! * **constant**: c₀(p) = 0 — a root passes through q̄ = 0.
//!
//! Each polynomial's real roots are certified by [`real_roots_with_precision`].

use super::closed_form::{ClosedForm, closed_form};
use super::merged::merged_roots;
use super::param_poly::{ParamPoly, to_param};
use super::types::{
    AnalysisOptions, CertifiedRoot, Critical, CriticalKind, CriticalValue, OutputAnalysis, SymbolicAnalysis,
};
use crate::algo::real_roots_with_precision;
use crate::domain::Q;
use crate::matrix::discriminant;
use crate::model::Model;
use crate::poly::{MPoly, UPoly};

fn in_parameter(c: &MPoly) -> Option<UPoly<Q>> {
    c.to_rational_upoly(1)
}

/// The critical polynomials of Δ in its single free parameter (variable 1).
pub fn critical_values(delta: &ParamPoly, parameter: &str, angle: bool) -> Vec<Critical> {
    let Some(n) = delta.degree().filter(|&n| n >= 1) else {
        return Vec::new();
    };
    let mut polys = Vec::new();
    if n >= 2
        && let Some(d) = discriminant(delta)
    {
        polys.push((CriticalKind::Merge, d));
    }
    polys.push((CriticalKind::Leading, delta.lead()));
    polys.push((CriticalKind::Constant, delta.coeff(0)));
    let mut out = Vec::new();
    for (kind, c) in polys {
        let Some(poly) = in_parameter(&c) else { continue };
        let values = if poly.is_zero() {
            Vec::new()
        } else {
            real_roots_with_precision(&poly, 120)
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let root = CertifiedRoot::from_real(r);
                    let merged = (kind == CriticalKind::Merge).then(|| merged_roots(delta, &poly, i, r));
                    let angle_deg = angle.then(|| root.value.atan().to_degrees());
                    CriticalValue {
                        root,
                        merged,
                        angle_deg,
                    }
                })
                .collect()
        };
        out.push(Critical {
            parameter: parameter.to_string(),
            kind,
            closed_form: closed_form(&to_param(&poly)),
            polynomial: poly,
            values,
        });
    }
    out
}

/// Polynomials with more terms than this (over all coefficients) get no
/// closed form: the multivariate gcd's cost grows quickly and the result
/// would not be readable anyway.
const MAX_CLOSED_FORM_TERMS: usize = 300;

/// Above this degree in the variable no closed form is attempted: it would
/// repeat the certified root isolation (the costliest stage of a large model)
/// only to print factors nobody reads.
const MAX_CLOSED_FORM_DEGREE: usize = 40;

pub(super) fn bounded_closed_form(p: &ParamPoly) -> Option<ClosedForm> {
    let terms: usize = p.coeffs().iter().map(MPoly::len).sum();
    if terms > MAX_CLOSED_FORM_TERMS || p.degree().is_some_and(|d| d > MAX_CLOSED_FORM_DEGREE) {
        return None;
    }
    closed_form(p)
}

/// Closed forms of Δ and the output numerators, and critical values when
/// exactly one symbol is free.
pub fn symbolic_analysis(
    model: &Model,
    characteristic: &ParamPoly,
    outputs: &[OutputAnalysis],
    options: &AnalysisOptions,
) -> SymbolicAnalysis {
    let free = model.free_symbols();
    let critical = if free.len() == 1 {
        critical_values(
            characteristic,
            &free[0],
            options.angle_of.as_deref() == Some(free[0].as_str()),
        )
    } else {
        Vec::new()
    };
    SymbolicAnalysis {
        characteristic: bounded_closed_form(characteristic),
        outputs: outputs
            .iter()
            .filter_map(|o| Some((o.name.clone(), bounded_closed_form(&o.numerator)?)))
            .collect(),
        critical,
    }
}
