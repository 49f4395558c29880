//! Closed forms of polynomials in the model variable whose coefficients may
//! hold free symbols: a factorisation over ℚ[symbols] and the roots of every
//! factor of degree ≤ 2 as exact expressions.
//!
//! The factorisation pulls out, in order: the content (multivariate gcd of
//! the coefficients, [`crate::poly::gcd`]) with a rational unit chosen so the
//! rest has coprime integer coefficients and a positive leading term; the
//! power of the variable; and linear factors over ℚ(symbols) — the rational
//! roots (exact roots of [`real_roots`]) when no symbol is free, or for a
//! quadratic a·x² + b·x + c whose discriminant b² − 4ac is a perfect square in
//! ℚ[symbols] ([`crate::poly::sqrt`]) the roots (−b ± √(b² − 4ac))/(2a). By
//! Gauss's lemma each linear factor d·x − n (n/d in lowest terms, d
//! normalised) divides the primitive part exactly. Roots of linear factors
//! are printed in lowest terms, of irreducible quadratics by the quadratic
//! formula with the square part of the discriminant's integer content taken
//! out of the radical and common integer factors cancelled.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use super::param_poly::{ParamPoly, to_param, to_rational};
use crate::algo::{factor_over_q, real_roots, square_free_mpoly};
use crate::domain::Q;
use crate::poly::{MPoly, UPoly, content_and_primitive, normalize, reduce_fraction, sqrt};

/// One factor `poly^multiplicity` of a [`Factorization`].
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    /// The factor: primitive, positive leading term, degree ≥ 1 in the variable.
    pub poly: ParamPoly,
    /// How many times it divides.
    pub multiplicity: usize,
}

/// `p = unit · content · Π factorᵢ^mᵢ`.
#[derive(Clone, Debug, PartialEq)]
pub struct Factorization {
    /// A rational constant.
    pub unit: Q,
    /// The gcd of the coefficients in the free symbols (normalised; 1 when none).
    pub content: MPoly,
    /// Factors of degree ≥ 1 in the variable: the variable's power first,
    /// then linear factors, then what is left.
    pub factors: Vec<Factor>,
}

/// A root as an exact expression in the free symbols.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum RootExpr {
    /// `num / den` in lowest terms (`den` normalised, 1 for a polynomial).
    Rational {
        /// Numerator.
        num: MPoly,
        /// Denominator.
        den: MPoly,
    },
    /// `(base ± coef·√radicand) / den`; with `imaginary` the radical is
    /// `i·√radicand` (a negative constant discriminant).
    Quadratic {
        /// The part outside the radical.
        base: MPoly,
        /// The integer in front of the radical.
        coef: Q,
        /// Under the radical.
        radicand: MPoly,
        /// The denominator (normalised).
        den: MPoly,
        /// Whether the roots are a complex pair.
        imaginary: bool,
    },
}

/// A closed-form root with its multiplicity.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedRoot {
    /// The expression (a `Quadratic` stands for both roots of its factor).
    pub expr: RootExpr,
    /// Multiplicity of its factor.
    pub multiplicity: usize,
}

/// The factorisation of a polynomial and its roots in closed form.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedForm {
    /// `p` factored.
    pub factorization: Factorization,
    /// Roots of every factor of degree ≤ 2.
    pub roots: Vec<ClosedRoot>,
    /// Whether every root is given (no factor of degree > 2 is left).
    pub complete: bool,
}

pub(super) fn one() -> MPoly {
    MPoly::constant(Q::one())
}

/// The rational unit `u` and `P = p/u` with coprime integer coefficients and
/// a positive leading term of the leading coefficient.
pub fn unit_and_primitive(p: &ParamPoly) -> (Q, ParamPoly) {
    let mut num = BigInt::zero();
    let mut den = BigInt::one();
    for c in p.coeffs() {
        for (_, q) in c.terms() {
            num = num.gcd(q.numer());
            den = den.lcm(q.denom());
        }
    }
    if num.is_zero() {
        return (Q::one(), p.clone());
    }
    let mut u = Q::new(num, den);
    if p.lead().terms().next_back().is_some_and(|(_, q)| q.is_negative()) {
        u = -u;
    }
    let inv = Q::one() / &u;
    (u, p.map(|c| c.scale(&inv)))
}

/// The linear factor `d·x − n` for the root `n/d` (reduced, `d` normalised).
fn linear_factor(num: &MPoly, den: &MPoly) -> Option<ParamPoly> {
    let (n, d) = reduce_fraction(num, den)?;
    Some(unit_and_primitive(&UPoly::new(vec![n.neg(), d])).1)
}

/// Linear factors of a primitive polynomial found from exact roots.
fn linear_factors(p: &ParamPoly) -> Vec<(ParamPoly, usize)> {
    if let Some(rq) = to_rational(p) {
        return real_roots(&rq)
            .iter()
            .filter_map(|r| {
                let x = r.exact.as_ref()?;
                let f = UPoly::new(vec![
                    MPoly::constant(-Q::from(x.numer().clone())),
                    MPoly::constant(Q::from(x.denom().clone())),
                ]);
                Some((f, r.multiplicity))
            })
            .collect();
    }
    if p.degree() != Some(2) {
        return Vec::new();
    }
    let (c, b, a) = (p.coeff(0), p.coeff(1), p.coeff(2));
    let disc = b.mul(&b).sub(&a.mul(&c).scale(&Q::from_integer(4.into())));
    let Some(s) = sqrt(&disc) else {
        return Vec::new();
    };
    let two_a = a.scale(&Q::from_integer(2.into()));
    let f1 = linear_factor(&b.neg().add(&s), &two_a);
    if s.is_zero() {
        return f1.map(|f| vec![(f, 2)]).unwrap_or_default();
    }
    let f2 = linear_factor(&b.neg().sub(&s), &two_a);
    [f1, f2].into_iter().flatten().map(|f| (f, 1)).collect()
}

/// Factors `p` (see the module doc); `None` for the zero polynomial.
///
/// ```
/// use aeropoly::{analysis::factor, domain::int, poly::{MPoly, Symbols, UPoly}};
/// let r = MPoly::var(1);
/// // −R q̄² + (R − 1) q̄ = −q̄(R q̄ − R + 1)
/// let p = UPoly::new(vec![MPoly::zero(), r.sub(&MPoly::constant(int(1))), r.neg()]);
/// let s = Symbols::new(vec!["qbar".into(), "R".into()]);
/// assert_eq!(factor(&p).unwrap().to_text("qbar", &s), "-qbar*(R*qbar - R + 1)");
/// ```
pub fn factor(p: &ParamPoly) -> Option<Factorization> {
    if p.is_zero() {
        return None;
    }
    if let Some(rq) = to_rational(p) {
        // One factorisation over ℚ for every report: linear factors and Yun.
        return Some(match factor_over_q(&rq) {
            Some(f) => Factorization {
                unit: f.content,
                content: one(),
                factors: f
                    .factors
                    .iter()
                    .map(|(g, m)| Factor {
                        poly: to_param(g),
                        multiplicity: *m,
                    })
                    .collect(),
            },
            None => Factorization {
                unit: rq.coeff(0),
                content: one(),
                factors: Vec::new(),
            },
        });
    }
    let (content, prim) = content_and_primitive(p);
    let (mut unit, prim) = unit_and_primitive(&prim);
    let low = prim.coeffs().iter().position(|c| !c.is_zero()).unwrap_or(0);
    let rest = UPoly::new(prim.coeffs()[low..].to_vec());
    let mut factors = Vec::new();
    if low > 0 {
        factors.push(Factor {
            poly: UPoly::x(),
            multiplicity: low,
        });
    }
    let mut content = content;
    // Square-free parts of the rest over ℚ[symbols], then linear factors of each.
    let (c, parts) = if rest.degree() >= Some(1) {
        square_free_mpoly(&MPoly::from_upoly_in(&rest, 0))
    } else {
        (Q::one(), vec![(MPoly::from_upoly_in(&rest, 0), 1)])
    };
    unit *= c;
    for (part, m) in parts {
        let mut rest = part.to_upoly_in(0);
        if rest.degree() == Some(0) {
            let c = rest.coeff(0);
            match c.as_constant() {
                Some(q) => unit *= q,
                None => content = content.mul(&c.pow(m as u32)),
            }
            continue;
        }
        for (f, k) in linear_factors(&rest) {
            let mut divided = 0;
            while divided < k
                && let Some(q) = rest.exact_div(&f)
            {
                rest = q;
                divided += 1;
            }
            if divided > 0 {
                factors.push(Factor {
                    poly: f,
                    multiplicity: divided * m,
                });
            }
        }
        if rest.degree() == Some(0) {
            let c = rest.coeff(0);
            match c.as_constant() {
                Some(q) => unit *= q.pow(m as i32),
                None => content = content.mul(&c.pow(m as u32)),
            }
        } else {
            let (u, r) = unit_and_primitive(&rest);
            unit *= u.pow(m as i32);
            factors.push(Factor {
                poly: r,
                multiplicity: m,
            });
        }
    }
    Some(Factorization { unit, content, factors })
}

/// The largest `s` with `s² | n` (trial division by primes up to 10⁴, enough
/// for the integers met here; a larger square factor is left under the root).
fn square_part(n: &BigInt) -> BigInt {
    let mut n = n.abs();
    let mut s = BigInt::one();
    let mut p = BigInt::from(2);
    let limit = BigInt::from(10_000);
    while &p * &p <= n && p <= limit {
        let pp = &p * &p;
        while (&n % &pp).is_zero() {
            n /= &pp;
            s *= &p;
        }
        while (&n % &p).is_zero() {
            n /= &p;
        }
        p += 1;
    }
    s
}

/// gcd of the integer numerators of every coefficient (0 for zero).
fn integer_content(p: &MPoly) -> BigInt {
    p.terms().fold(BigInt::zero(), |g, (_, q)| g.gcd(q.numer()))
}

fn quadratic_root(f: &ParamPoly) -> RootExpr {
    let (c, b, a) = (f.coeff(0), f.coeff(1), f.coeff(2));
    let disc = b.mul(&b).sub(&a.mul(&c).scale(&Q::from_integer(4.into())));
    let (dc, dp) = normalize(&disc);
    // dc is an integer: f has integer coefficients.
    let s = square_part(dc.numer());
    let s2 = Q::from(&s * &s);
    let mut radicand = dp.scale(&(dc / s2));
    let imaginary = radicand.as_constant().is_some_and(|q| q.is_negative());
    if imaginary {
        radicand = radicand.neg();
    }
    let mut base = b.neg();
    let mut den = a.scale(&Q::from_integer(2.into()));
    let g = integer_content(&base).gcd(&s).gcd(&integer_content(&den));
    let g = Q::from(if g.is_zero() { BigInt::one() } else { g });
    let inv = Q::one() / &g;
    base = base.scale(&inv);
    den = den.scale(&inv);
    let mut coef = Q::from(s) * &inv;
    if den.terms().next_back().is_some_and(|(_, q)| q.is_negative()) {
        base = base.neg();
        den = den.neg();
        coef = coef.abs();
    }
    RootExpr::Quadratic {
        base,
        coef,
        radicand,
        den,
        imaginary,
    }
}

/// The factorisation and closed-form roots of `p`; `None` for zero.
///
/// ```
/// use aeropoly::{analysis::closed_form, poly::{Symbols, UPoly}};
/// use aeropoly::analysis::to_param;
/// let cf = closed_form(&to_param(&UPoly::from_ints(&[2, -4, 1]))).unwrap();
/// let s = Symbols::new(vec!["qbar".into()]);
/// assert_eq!(cf.roots_text("qbar", &s), vec!["qbar = 2 ± sqrt(2)"]);
/// ```
pub fn closed_form(p: &ParamPoly) -> Option<ClosedForm> {
    let factorization = factor(p)?;
    let mut roots = Vec::new();
    let mut complete = true;
    for f in &factorization.factors {
        let expr = match f.poly.degree() {
            Some(1) => {
                let (num, den) =
                    reduce_fraction(&f.poly.coeff(0).neg(), &f.poly.coeff(1)).expect("degree 1: non-zero lead");
                RootExpr::Rational { num, den }
            }
            Some(2) => quadratic_root(&f.poly),
            _ => {
                complete = false;
                continue;
            }
        };
        roots.push(ClosedRoot {
            expr,
            multiplicity: f.multiplicity,
        });
    }
    Some(ClosedForm {
        factorization,
        roots,
        complete,
    })
}

impl RootExpr {
    /// The numeric value(s) when no symbol occurs (real roots only).
    pub fn values(&self) -> Option<Vec<f64>> {
        let f = |p: &MPoly| p.as_constant().map(|q| crate::numeric::q_to_f64(&q));
        match self {
            RootExpr::Rational { num, den } => Some(vec![f(num)? / f(den)?]),
            RootExpr::Quadratic { imaginary: true, .. } => Some(Vec::new()),
            RootExpr::Quadratic {
                base,
                coef,
                radicand,
                den,
                ..
            } => {
                let (b, r, d) = (f(base)?, f(radicand)?, f(den)?);
                let c = crate::numeric::q_to_f64(coef);
                Some(vec![(b - c * r.sqrt()) / d, (b + c * r.sqrt()) / d])
            }
        }
    }
}

impl Factorization {
    /// Whether this says more than the expanded polynomial (a content, a
    /// unit or more than one factor).
    pub fn is_informative(&self) -> bool {
        self.content != one() || self.factors.len() > 1 || self.factors.first().is_some_and(|f| f.multiplicity > 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::int;
    use crate::poly::Symbols;

    fn syms(names: &[&str]) -> Symbols {
        Symbols::new(names.iter().map(|s| s.to_string()).collect())
    }

    #[test]
    fn feedback_roots_by_the_quadratic_formula() {
        // q̄² − (7 + 2k) q̄ + 6
        let k = MPoly::var(1);
        let p = UPoly::new(vec![
            MPoly::constant(int(6)),
            k.scale(&int(-2)).sub(&MPoly::constant(int(7))),
            MPoly::constant(int(1)),
        ]);
        let cf = closed_form(&p).unwrap();
        let s = syms(&["qbar", "k"]);
        assert!(cf.complete);
        assert_eq!(
            cf.roots_text("qbar", &s),
            vec!["qbar = (2*k + 7 ± sqrt(4*k^2 + 28*k + 25))/2"]
        );
        assert_eq!(
            cf.roots_latex("qbar", &s),
            vec!["\\bar{q} = \\frac{2 k + 7 \\pm \\sqrt{4 k^{2} + 28 k + 25}}{2}"]
        );
    }

    #[test]
    fn rational_roots_become_linear_factors() {
        let p = crate::analysis::to_param(&UPoly::from_ints(&[12, -14, 2]));
        let cf = closed_form(&p).unwrap();
        let s = syms(&["qbar"]);
        assert_eq!(cf.factorization.to_text("qbar", &s), "2*(qbar - 1)*(qbar - 6)");
        assert_eq!(cf.roots_text("qbar", &s), vec!["qbar = 1", "qbar = 6"]);
        let complex = closed_form(&crate::analysis::to_param(&UPoly::from_ints(&[5, -2, 1]))).unwrap();
        assert_eq!(complex.roots_text("qbar", &s), vec!["qbar = 1 ± 2*i"]);
    }

    #[test]
    fn perfect_square_discriminant_splits_a_parametric_quadratic() {
        // (q̄ − k)(2q̄ − 1) = 2q̄² − (2k + 1) q̄ + k
        let k = MPoly::var(1);
        let p = UPoly::new(vec![
            k.clone(),
            k.scale(&int(-2)).sub(&MPoly::constant(int(1))),
            MPoly::constant(int(2)),
        ]);
        let f = factor(&p).unwrap();
        let s = syms(&["qbar", "k"]);
        let text = f.to_text("qbar", &s);
        assert!(
            text == "(qbar - k)*(2*qbar - 1)" || text == "(2*qbar - 1)*(qbar - k)",
            "{text}"
        );
    }
}
