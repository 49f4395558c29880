//! Checking the analysis against printed reference results (`[expected]` in
//! a model file). Exact algebra wins: a disagreement is reported, never
//! adjusted away. A printed number with d decimals agrees when the computed
//! root's whole certified bracket lies within 10^(−d) of it, decided in exact
//! rational arithmetic (the bracket is refined until it is narrower than the
//! tolerance, so 20 printed digits are checked to 20 digits); printed
//! polynomials agree exactly or up to a constant factor (which is reported,
//! since it changes no root).

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use super::param_poly::{ParamPoly, to_rational};
use super::types::{Analysis, CertifiedRoot, Check, CheckStatus};
use crate::algo::{Isolated, refine_root, square_free_part};
use crate::domain::Q;
use crate::model::{Model, PrintedNumber};
use crate::poly::{MPoly, UPoly};

/// 10^(−decimals), exactly.
fn tolerance(decimals: i32) -> Q {
    let ten = BigInt::from(10u32).pow(decimals.unsigned_abs());
    if decimals >= 0 {
        Q::new(BigInt::one(), ten)
    } else {
        Q::from_integer(ten)
    }
}

/// The root's bracket refined (as a root of `p`) until narrower than `width`.
fn refined(p: Option<&UPoly<Q>>, root: &CertifiedRoot, width: &Q) -> CertifiedRoot {
    let (Some(p), None) = (p, &root.exact) else {
        return root.clone();
    };
    let sqf = square_free_part(p);
    let mut r = root.clone();
    for bits in [64u32, 128, 256, 512, 1024, 4096] {
        if &(&r.hi - &r.lo) < width {
            break;
        }
        match refine_root(&sqf, &root.lo, &root.hi, bits) {
            Some(Isolated::Open(lo, hi)) => (r.lo, r.hi) = (lo, hi),
            Some(Isolated::Exact(x)) => {
                (r.lo, r.hi, r.exact) = (x.clone(), x.clone(), Some(x));
                break;
            }
            None => break,
        }
    }
    r
}

/// The rule: the whole certified bracket of the root of `p` within
/// 10^(−d) of the printed value, exactly.
fn number_agrees(printed: &PrintedNumber, computed: &CertifiedRoot, p: Option<&UPoly<Q>>) -> bool {
    let tol = tolerance(printed.decimals);
    let r = refined(p, computed, &tol);
    (&r.lo - &printed.value).abs() <= tol && (&r.hi - &printed.value).abs() <= tol
}

/// The computed root written with two more decimals than printed (at least
/// 6), from its exact bracket.
fn show_to(computed: &CertifiedRoot, p: Option<&UPoly<Q>>, decimals: i32) -> String {
    let places = (decimals + 2).clamp(6, 60);
    let r = refined(p, computed, &tolerance(places + 1));
    decimal(
        &r.exact
            .clone()
            .unwrap_or_else(|| (&r.lo + &r.hi) / Q::from_integer(2.into())),
        places as u32,
    )
}

/// `x` rounded to `places` decimals, as text.
fn decimal(x: &Q, places: u32) -> String {
    let scale = BigInt::from(10u32).pow(places);
    let scaled = (x * Q::from_integer(scale.clone())).round().to_integer();
    let (sign, digits) = (if scaled.is_negative() { "-" } else { "" }, scaled.abs().to_string());
    let digits = format!("{digits:0>width$}", width = places as usize + 1);
    let (int, frac) = digits.split_at(digits.len() - places as usize);
    if places == 0 {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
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

/// Compares the analysis with the model's printed reference results.
pub fn check_expected(model: &Model, a: &Analysis) -> Vec<Check> {
    let Some(e) = &model.expected else {
        return Vec::new();
    };
    let (var, syms) = (&model.variable, &model.symbols);
    let delta = a.numeric.as_ref();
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
        let agrees =
            printed.len() == computed.len() && printed.iter().zip(&computed).all(|(p, c)| number_agrees(p, c, delta));
        let places = printed.iter().map(|p| p.decimals).max().unwrap_or(0);
        out.push(Check {
            what: "real roots".into(),
            printed: printed.iter().map(|p| p.text.clone()).collect::<Vec<_>>().join(", "),
            computed: computed
                .iter()
                .map(|c| show_to(c, delta, places))
                .collect::<Vec<_>>()
                .join(", "),
            status: if agrees {
                CheckStatus::Agrees
            } else {
                CheckStatus::Disagrees
            },
        });
    }
    if let (Some(printed), Some(r)) = (&e.divergence, &a.roots) {
        let computed = r.divergence().ok().map(|c| &c.root);
        out.push(Check {
            what: "divergence".into(),
            printed: printed.text.clone(),
            computed: computed.map_or("none".into(), |c| show_to(c, delta, printed.decimals)),
            status: match computed {
                Some(c) if number_agrees(printed, c, delta) => CheckStatus::Agrees,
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
            let numerator = to_rational(&o.numerator);
            let n = numerator.as_ref();
            out.push(Check {
                what: format!("reversal of `{name}`"),
                printed: printed.text.clone(),
                computed: o
                    .reversal
                    .as_ref()
                    .map_or("none".into(), |c| show_to(c, n, printed.decimals)),
                status: match &o.reversal {
                    Some(c) if number_agrees(printed, c, n) => CheckStatus::Agrees,
                    _ => CheckStatus::Disagrees,
                },
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;
    use crate::poly::UPoly;

    #[test]
    fn proportional_polynomials_agree_up_to_a_factor() {
        let p = |c: &[i64]| crate::analysis::to_param(&UPoly::from_ints(c));
        assert_eq!(poly_status(&p(&[6, -7, 1]), &p(&[6, -7, 1])), CheckStatus::Agrees);
        assert_eq!(
            poly_status(&p(&[-3, 18, -18, 4]), &p(&[6, -36, 36, -8])),
            CheckStatus::AgreesUpToFactor(int(-2))
        );
        assert_eq!(poly_status(&p(&[6, -7, 1]), &p(&[6, -6, 1])), CheckStatus::Disagrees);
    }

    #[test]
    fn decimals_and_tolerances_are_exact() {
        assert_eq!(decimal(&crate::domain::rat(2, 3), 4), "0.6667");
        assert_eq!(decimal(&crate::domain::rat(-1, 8), 2), "-0.13");
        assert_eq!(decimal(&int(7), 0), "7");
        assert_eq!(tolerance(-2), int(100));
        assert_eq!(tolerance(3), crate::domain::rat(1, 1000));
    }
}
