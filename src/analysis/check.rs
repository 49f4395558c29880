//! Checking the analysis against printed reference results (`[expected]` in
//! a model file). Exact algebra wins: a disagreement is reported, never
//! adjusted away. Printed numbers agree when within one unit of their last
//! printed decimal; printed polynomials agree exactly or up to a constant
//! factor (which is reported, since it changes no root).

use num_traits::Zero;

use super::{Analysis, CertifiedRoot, ParamPoly};
use crate::domain::{Q, format_rational};
use crate::model::{Model, PrintedNumber};
use crate::numeric::q_to_f64;
use crate::poly::MPoly;

/// The outcome of one check.
#[derive(Clone, Debug, PartialEq)]
pub enum CheckStatus {
    /// Printed and computed agree.
    Agrees,
    /// The polynomials agree up to this constant factor (computed = factor · printed).
    AgreesUpToFactor(Q),
    /// They disagree: the computed value is the exact one.
    Disagrees,
}

/// One printed-versus-computed comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// What was compared, e.g. `characteristic polynomial`.
    pub what: String,
    /// The printed value.
    pub printed: String,
    /// The computed value.
    pub computed: String,
    /// The verdict.
    pub status: CheckStatus,
}

fn number_agrees(printed: &PrintedNumber, computed: &CertifiedRoot) -> bool {
    let tol = 10f64.powi(-(printed.decimals as i32));
    let p = q_to_f64(&printed.value);
    if let Some(x) = &computed.exact {
        return (q_to_f64(x) - p).abs() <= tol;
    }
    // The whole bracket must lie within the tolerance of the printed value.
    (q_to_f64(&computed.lo) - p).abs() <= tol && (q_to_f64(&computed.hi) - p).abs() <= tol
}

fn poly_status(printed: &ParamPoly, computed: &ParamPoly) -> CheckStatus {
    if printed == computed {
        return CheckStatus::Agrees;
    }
    if printed.is_zero() || computed.is_zero() || printed.degree() != computed.degree() {
        return CheckStatus::Disagrees;
    }
    let factor = match (computed.lead().exact_div(&printed.lead())).and_then(|f| f.as_constant()) {
        Some(f) if !f.is_zero() => f,
        _ => return CheckStatus::Disagrees,
    };
    if printed.scale(&MPoly::constant(factor.clone())) == *computed {
        CheckStatus::AgreesUpToFactor(factor)
    } else {
        CheckStatus::Disagrees
    }
}

fn show(roots: &[CertifiedRoot]) -> String {
    roots
        .iter()
        .map(|r| format!("{:.6}", r.value))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Compares the analysis with the model's printed reference results.
pub fn check_expected(model: &Model, a: &Analysis) -> Vec<Check> {
    let Some(e) = &model.expected else {
        return Vec::new();
    };
    let (var, syms) = (&model.variable, &model.symbols);
    let mut out = Vec::new();
    if let Some((text, p)) = &e.characteristic {
        let printed = p.to_upoly_in(0);
        out.push(Check {
            what: "characteristic polynomial".into(),
            printed: text.clone(),
            computed: a.characteristic.to_text(var, syms),
            status: poly_status(&printed, &a.characteristic),
        });
    }
    if let (Some(printed), Some(r)) = (&e.real_roots, &a.roots) {
        let computed: Vec<CertifiedRoot> = r.real.iter().map(|c| c.root.clone()).collect();
        let agrees = printed.len() == computed.len() && printed.iter().zip(&computed).all(|(p, c)| number_agrees(p, c));
        out.push(Check {
            what: "real roots".into(),
            printed: printed.iter().map(|p| p.text.clone()).collect::<Vec<_>>().join(", "),
            computed: show(&computed),
            status: if agrees {
                CheckStatus::Agrees
            } else {
                CheckStatus::Disagrees
            },
        });
    }
    if let (Some(printed), Some(r)) = (&e.divergence, &a.roots) {
        let computed = r.divergence.ok().map(|i| &r.real[i].root);
        out.push(Check {
            what: "divergence".into(),
            printed: printed.text.clone(),
            computed: computed.map_or("none".into(), |c| format!("{:.6}", c.value)),
            status: match computed {
                Some(c) if number_agrees(printed, c) => CheckStatus::Agrees,
                _ => CheckStatus::Disagrees,
            },
        });
    }
    for crate::model::ExpectedOutput {
        name,
        numerator,
        reversal,
    } in &e.outputs
    {
        let Some(o) = a.outputs.iter().find(|o| &o.name == name) else {
            continue;
        };
        if let Some((text, p)) = numerator {
            out.push(Check {
                what: format!("numerator of `{name}`"),
                printed: text.clone(),
                computed: o.numerator.to_text(var, syms),
                status: poly_status(&p.to_upoly_in(0), &o.numerator),
            });
        }
        if let Some(printed) = reversal {
            out.push(Check {
                what: format!("reversal of `{name}`"),
                printed: printed.text.clone(),
                computed: o.reversal.as_ref().map_or("none".into(), |c| format!("{:.6}", c.value)),
                status: match &o.reversal {
                    Some(c) if number_agrees(printed, c) => CheckStatus::Agrees,
                    _ => CheckStatus::Disagrees,
                },
            });
        }
    }
    out
}

impl CheckStatus {
    /// A short verdict for reports.
    pub fn describe(&self) -> String {
        match self {
            CheckStatus::Agrees => "agrees".into(),
            CheckStatus::AgreesUpToFactor(f) => {
                format!("agrees up to the constant factor {}", format_rational(f))
            }
            CheckStatus::Disagrees => "DISAGREES — exact algebra gives the computed value".into(),
        }
    }

    /// Whether this is a disagreement.
    pub fn is_disagreement(&self) -> bool {
        matches!(self, CheckStatus::Disagrees)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;
    use crate::poly::UPoly;

    #[test]
    fn proportional_polynomials_agree_up_to_a_factor() {
        let p = |c: &[i64]| super::super::to_param(&UPoly::from_ints(c));
        assert_eq!(poly_status(&p(&[6, -7, 1]), &p(&[6, -7, 1])), CheckStatus::Agrees);
        assert_eq!(
            poly_status(&p(&[-3, 18, -18, 4]), &p(&[6, -36, 36, -8])),
            CheckStatus::AgreesUpToFactor(int(-2))
        );
        assert_eq!(poly_status(&p(&[6, -7, 1]), &p(&[6, -6, 1])), CheckStatus::Disagrees);
    }
}
