//! Differential tests of the algo layer's fast paths. Each shortcut is compared
//! with a plain, obviously-correct path written here: Euclid's gcd over ℚ,
//! textbook Yun without the modular test, Sturm-sequence bisection, the
//! exhaustive rational-root test, exact evaluation over ℚ, and, for whole
//! 1-dof models, the sign of K = p(q̄) itself. The generators aim at the
//! shortcuts and their edges: products of factors with multiplicities 1–6
//! (± pairs (q̄ − r)^a (q̄ + r)^b, repeated irreducible quadratics, roots at 0,
//! rational roots with large denominators), even, odd and near-even
//! polynomials, close pairs, and constant factors 10^±400.
//!
//! `ARCHITECTURE.md` (`## Fast paths`) lists which test covers which path.

use std::cmp::Ordering;
use std::fmt::Write as _;

use aeropoly::algo::{
    Isolated, RealRoot, factor_over_q, isolate_real_roots, may_have_rational_roots, real_roots,
    real_roots_from_approximations, sign_at, signs_at, square_free_decomposition, square_free_part,
};
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, int, rat};
use aeropoly::model::{LoadOptions, parse_model};
use aeropoly::poly::UPoly;
use aeropoly::{RootClass, Warning};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use proptest::prelude::*;

// ───────────────────────────── plain paths ─────────────────────────────

/// An integer polynomial, ascending coefficients, no trailing zeros.
type IPoly = Vec<BigInt>;

fn trim(mut a: IPoly) -> IPoly {
    while a.last().is_some_and(Zero::is_zero) {
        a.pop();
    }
    a
}

/// Divided by the gcd of its coefficients, leading coefficient positive.
fn primitive(a: IPoly) -> IPoly {
    let a = trim(a);
    let Some(lead) = a.last() else { return a };
    let g = a.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
    let g = if lead.is_negative() { -g } else { g };
    a.into_iter().map(|c| c / &g).collect()
}

fn derivative(a: &IPoly) -> IPoly {
    a.iter().enumerate().skip(1).map(|(i, c)| c * BigInt::from(i)).collect()
}

/// A positive multiple of the remainder of `a` by `b` (b non-zero).
fn positive_prem(a: &IPoly, b: &IPoly) -> IPoly {
    let mut r = a.clone();
    let lb = b.last().unwrap();
    let (lb_abs, neg) = (lb.abs(), lb.is_negative());
    while r.len() >= b.len() && !r.is_empty() {
        let k = r.len() - b.len();
        let lr = r.pop().unwrap();
        for c in r.iter_mut() {
            *c *= &lb_abs;
        }
        let m = if neg { -lr } else { lr };
        for (i, bc) in b[..b.len() - 1].iter().enumerate() {
            r[k + i] -= &m * bc;
        }
        r = trim(r);
    }
    r
}

/// gcd by the primitive polynomial remainder sequence over ℤ (primitive, lead > 0).
fn plain_gcd(a: &IPoly, b: &IPoly) -> IPoly {
    let (mut a, mut b) = (primitive(a.clone()), primitive(b.clone()));
    while !b.is_empty() {
        let r = primitive(positive_prem(&a, &b));
        a = b;
        b = r;
    }
    a
}

/// a / b for primitive b dividing a (over ℚ), made primitive.
fn plain_quo(a: &IPoly, b: &IPoly) -> IPoly {
    let qa = UPoly::from_bigints(a);
    let q = qa.exact_div(&UPoly::from_bigints(b)).expect("plain quotient not exact");
    q.primitive_ints()
}

/// The square-free decomposition by Musser's algorithm, every gcd by the
/// primitive PRS, no modular shortcut: with g = gcd(f, f′), c₁ = f/g and
/// d₁ = g, each cᵢ = ∏_{j ≥ i} f_j, and fᵢ = cᵢ / gcd(cᵢ, dᵢ). Primitive factors.
fn plain_yun(p: &UPoly<Q>) -> Vec<(IPoly, usize)> {
    let mut out = Vec::new();
    if p.is_constant() {
        return out;
    }
    let f = p.primitive_ints();
    let g = plain_gcd(&f, &derivative(&f));
    let mut c = plain_quo(&f, &g);
    let mut d = g;
    let mut i = 1;
    while c.len() > 1 {
        let y = plain_gcd(&c, &d);
        let fi = plain_quo(&c, &y);
        if fi.len() > 1 {
            out.push((fi, i));
        }
        d = plain_quo(&d, &y);
        c = y;
        i += 1;
    }
    out
}

/// f / gcd(f, f′), primitive.
fn plain_sqf(p: &UPoly<Q>) -> IPoly {
    let f = p.primitive_ints();
    plain_quo(&f, &plain_gcd(&f, &derivative(&f)))
}

fn sign(x: &Q) -> Ordering {
    x.cmp(&Q::zero())
}

/// The sign of p(x) by exact evaluation over ℚ.
fn sign_exact(p: &UPoly<Q>, x: &Q) -> Ordering {
    sign(&p.eval(x))
}

/// The sign of a(u/v), v > 0: of vⁿ a(u/v) = Σ aᵢ uⁱ vⁿ⁻ⁱ, exactly.
fn isign(a: &IPoly, x: &Q) -> Ordering {
    let (u, v) = (x.numer(), x.denom());
    let mut acc = BigInt::zero();
    let mut vp = BigInt::one();
    for c in a.iter().rev() {
        acc = acc * u + c * &vp;
        vp *= v;
    }
    // acc = Σ aᵢ uⁱ v^{n−i} (Horner in u with v-powers accumulated per step).
    acc.sign().cmp(&num_bigint::Sign::NoSign)
}

/// The Sturm sequence of a square-free polynomial, each remainder scaled by
/// a positive number.
fn sturm(p: &IPoly) -> Vec<IPoly> {
    let mut seq = vec![p.clone(), derivative(p)];
    loop {
        let n = seq.len();
        let r = positive_prem(&seq[n - 2], &seq[n - 1]);
        if r.is_empty() {
            return seq;
        }
        let g = r.iter().fold(BigInt::zero(), |g, c| g.gcd(c));
        seq.push(r.into_iter().map(|c| -(c / &g)).collect());
    }
}

fn variations(seq: &[IPoly], x: &Q) -> usize {
    let signs: Vec<Ordering> = seq.iter().map(|p| isign(p, x)).filter(|s| s.is_ne()).collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// Distinct roots in (lo, hi], by Sturm's theorem (zeros in the sequence
/// dropped, so V(x) = V(x + ε) at every x).
fn sturm_count(seq: &[IPoly], lo: &Q, hi: &Q) -> usize {
    variations(seq, lo) - variations(seq, hi)
}

/// Distinct roots in the open (lo, hi).
fn sturm_count_open(seq: &[IPoly], lo: &Q, hi: &Q) -> usize {
    sturm_count(seq, lo, hi) - usize::from(isign(&seq[0], hi).is_eq())
}

/// Bisects the plain bracket of a simple root down to width 2^−bits.
fn tighten(s: &IPoly, r: &PlainRoot, bits: u32) -> Q {
    if let Some(x) = &r.exact {
        return x.clone();
    }
    let (mut lo, mut hi) = (r.lo.clone(), r.hi.clone());
    let sl = isign(s, &lo);
    let w = Q::new(BigInt::one(), BigInt::one() << bits);
    while &hi - &lo > w {
        let m = (&lo + &hi) / two();
        match isign(s, &m) {
            Ordering::Equal => return m,
            x if x == sl => lo = m,
            _ => hi = m,
        }
    }
    (lo + hi) / two()
}

/// A root found by the plain path: `exact`, or alone in the open `(lo, hi)`
/// whose ends are no roots.
#[derive(Clone, Debug)]
struct PlainRoot {
    lo: Q,
    hi: Q,
    exact: Option<Q>,
    multiplicity: usize,
}

fn two() -> Q {
    int(2)
}

/// Every real root of `p` by Sturm counts and bisection of (−B, B), B the
/// Cauchy bound; multiplicities from which plain-Yun factor holds the root.
fn plain_roots(p: &UPoly<Q>) -> Vec<PlainRoot> {
    if p.is_constant() {
        return Vec::new();
    }
    let s = plain_sqf(p);
    let seq = sturm(&s);
    let lead = Q::from_integer(s.last().unwrap().abs());
    let bound = s
        .iter()
        .map(|c| Q::from_integer(c.abs()) / &lead)
        .max()
        .unwrap_or_else(Q::zero)
        + Q::one();
    let mut out: Vec<PlainRoot> = Vec::new();
    let mut stack = vec![(-bound.clone(), bound)];
    while let Some((lo, hi)) = stack.pop() {
        match sturm_count(&seq, &lo, &hi) {
            0 => {}
            1 => out.push(PlainRoot {
                lo,
                hi,
                exact: None,
                multiplicity: 0,
            }),
            _ => {
                let m = (&lo + &hi) / two();
                if isign(&s, &m).is_ne() {
                    stack.push((lo, m.clone()));
                    stack.push((m, hi));
                    continue;
                }
                let mut d = (&hi - &lo) / int(4);
                while isign(&s, &(&m - &d)).is_eq()
                    || isign(&s, &(&m + &d)).is_eq()
                    || sturm_count(&seq, &(&m - &d), &(&m + &d)) != 1
                {
                    d /= two();
                }
                stack.push((lo, &m - &d));
                stack.push((&m + &d, hi));
                out.push(PlainRoot {
                    lo: m.clone(),
                    hi: m.clone(),
                    exact: Some(m),
                    multiplicity: 0,
                });
            }
        }
    }
    out.sort_by(|a, b| a.lo.cmp(&b.lo));
    let yun: Vec<(Vec<IPoly>, IPoly, usize)> = plain_yun(p).into_iter().map(|(f, m)| (sturm(&f), f, m)).collect();
    for r in &mut out {
        r.multiplicity = yun
            .iter()
            .find(|(seq, f, _)| match &r.exact {
                Some(x) => isign(f, x).is_eq(),
                None => sturm_count(seq, &r.lo, &r.hi) == 1,
            })
            .map(|(_, _, m)| *m)
            .expect("some plain-Yun factor holds the root");
    }
    out
}

/// The rational roots of `p` by the rational root theorem, every candidate
/// ±u/v (u | a₀, v | aₙ after dividing out x^k) tested exactly; their
/// multiplicities by repeated division. Only for |a₀|, |aₙ| ≤ 10¹² (of the square-free part).
fn exhaustive_rational_roots(p: &UPoly<Q>) -> Option<Vec<(Q, usize)>> {
    // Candidates from the square-free part (same rational roots, smaller a₀, aₙ).
    let mut a = plain_sqf(p);
    let full = p.primitive_ints();
    let mut out = Vec::new();
    let zeros = full.iter().take_while(|c| c.is_zero()).count();
    if zeros > 0 {
        out.push((Q::zero(), zeros));
        a.drain(..1);
    }
    let limit = BigInt::from(10u64).pow(12);
    let (a0, an) = (a[0].abs(), a[a.len() - 1].abs());
    if a0 > limit || an > limit {
        return None;
    }
    let divisors = |n: &BigInt| -> Vec<BigInt> {
        let n = n.to_u64().unwrap();
        let mut d = Vec::new();
        let mut i = 1u64;
        while i * i <= n {
            if n.is_multiple_of(i) {
                d.push(BigInt::from(i));
                d.push(BigInt::from(n / i));
            }
            i += 1;
        }
        d
    };
    let q = UPoly::from_bigints(&a);
    let whole = UPoly::from_bigints(&full);
    let mut seen = Vec::new();
    for u in divisors(&a0) {
        for v in divisors(&an) {
            for x in [Q::new(u.clone(), v.clone()), Q::new(-u.clone(), v.clone())] {
                if seen.contains(&x) || q.eval(&x) != Q::zero() {
                    continue;
                }
                seen.push(x.clone());
                let lin = UPoly::new(vec![-x.clone(), Q::one()]);
                let (mut rest, mut m) = (whole.clone(), 0);
                while let Some(r) = rest.exact_div(&lin) {
                    rest = r;
                    m += 1;
                }
                out.push((x, m));
            }
        }
    }
    out.sort();
    Some(out)
}

// ───────────────────────────── comparisons ─────────────────────────────

/// The library's roots are the plain path's: same count, same
/// multiplicities, every bracket certified (exact roots are roots; open
/// brackets hold exactly one root of the square-free part, by Sturm, with
/// opposite non-zero signs at the ends) and overlapping the plain bracket.
fn assert_same_roots(p: &UPoly<Q>, lib: &[RealRoot], what: &str) -> Vec<PlainRoot> {
    let plain = plain_roots(p);
    let s = plain_sqf(p);
    let seq = sturm(&s);
    assert_eq!(
        lib.len(),
        plain.len(),
        "{what}: root count of {p:?}: {lib:?} vs {plain:?}"
    );
    // Open brackets may share an end (where the square-free part is non-zero,
    // checked below): adjacent refined brackets of two close roots do.
    for w in lib.windows(2) {
        assert!(w[0].hi <= w[1].lo, "{what}: brackets not disjoint ascending: {lib:?}");
    }
    for (r, q) in lib.iter().zip(&plain) {
        assert_eq!(
            r.multiplicity, q.multiplicity,
            "{what}: multiplicity of the root in {r:?} (plain {q:?}) of {p:?}"
        );
        match &r.exact {
            Some(x) => {
                assert!(r.lo == *x && r.hi == *x, "{what}: {r:?}");
                assert!(isign(&s, x).is_eq(), "{what}: {x} is no root of {p:?}");
                match &q.exact {
                    Some(y) => assert_eq!(x, y, "{what}"),
                    None => assert!(&q.lo < x && x < &q.hi, "{what}: {r:?} vs {q:?}"),
                }
            }
            None => {
                assert!(r.lo < r.hi, "{what}: {r:?}");
                let (sl, sh) = (isign(&s, &r.lo), isign(&s, &r.hi));
                assert!(sl.is_ne() && sh.is_ne() && sl != sh, "{what}: signs at {r:?}");
                assert_eq!(sturm_count(&seq, &r.lo, &r.hi), 1, "{what}: {r:?} of {p:?}");
                match &q.exact {
                    Some(y) => assert!(&r.lo < y && y < &r.hi, "{what}: {r:?} vs {q:?}"),
                    None => assert!(r.lo < q.hi && q.lo < r.hi, "{what}: {r:?} vs {q:?}"),
                }
            }
        }
    }
    plain
}

/// Every rational root of a product (known from its factors) comes out exact.
fn assert_rational_roots_exact(lib: &[RealRoot], planted: &[(Q, usize)], what: &str) {
    for (x, m) in planted {
        assert!(
            lib.iter().any(|r| r.exact.as_ref() == Some(x) && r.multiplicity == *m),
            "{what}: rational root {x} (multiplicity {m}) not exact in {lib:?}"
        );
    }
}

// ───────────────────────────── generators ─────────────────────────────

/// One factor of a generated product.
#[derive(Clone, Debug)]
enum Factor {
    /// v·x − u (v > 0, gcd(u, v) = 1): the rational root u/v.
    Linear(BigInt, BigInt),
    /// x² + b x + c with b² − 4c not a square: irreducible over ℚ.
    Quadratic(i64, i64),
}

impl Factor {
    fn poly(&self) -> UPoly<Q> {
        match self {
            Factor::Linear(u, v) => UPoly::from_bigints(&[-u.clone(), v.clone()]),
            Factor::Quadratic(b, c) => UPoly::from_ints(&[*c, *b, 1]),
        }
    }

    fn expr(&self) -> String {
        match self {
            Factor::Linear(u, v) => format!("({v}*qbar - ({u}))"),
            Factor::Quadratic(b, c) => format!("(qbar^2 + ({b})*qbar + ({c}))"),
        }
    }
}

/// `scale · ∏ factorᵢ^mᵢ`.
#[derive(Clone, Debug)]
struct Product {
    scale: (i64, i32),
    factors: Vec<(Factor, u32)>,
}

impl Product {
    fn scale_q(&self) -> Q {
        let (m, e) = self.scale;
        let ten = Q::from_integer(BigInt::from(10).pow(e.unsigned_abs()));
        if e >= 0 { int(m) * ten } else { int(m) / ten }
    }

    fn poly(&self) -> UPoly<Q> {
        self.factors
            .iter()
            .fold(UPoly::constant(self.scale_q()), |acc, (f, m)| {
                acc.mul(&f.poly().pow(*m))
            })
    }

    /// The model-language expression of the product.
    fn expr(&self) -> String {
        let mut s = format!("{}e{}", self.scale.0, self.scale.1);
        for (f, m) in &self.factors {
            write!(s, "*{}^{m}", f.expr()).unwrap();
        }
        s
    }

    /// The rational roots with multiplicities, from the linear factors.
    fn rational_roots(&self) -> Vec<(Q, usize)> {
        let mut out: Vec<(Q, usize)> = Vec::new();
        for (f, m) in &self.factors {
            if let Factor::Linear(u, v) = f {
                let x = Q::new(u.clone(), v.clone());
                match out.iter_mut().find(|(y, _)| *y == x) {
                    Some((_, k)) => *k += *m as usize,
                    None => out.push((x, *m as usize)),
                }
            }
        }
        out.sort();
        out
    }
}

/// Denominators: small, and large (2⁴⁰ + k, 10¹⁵ + k, and big primes of the
/// modular tests' kind).
fn denominator() -> impl Strategy<Value = BigInt> {
    prop_oneof![
        4 => (1i64..=12).prop_map(BigInt::from),
        1 => (0i64..8).prop_map(|k| (BigInt::one() << 40u32) + k),
        1 => (0i64..8).prop_map(|k| BigInt::from(10).pow(15) + k),
        1 => Just(BigInt::from(2147483647u64)),
    ]
}

fn linear(u: BigInt, v: BigInt) -> Factor {
    let g = u.gcd(&v);
    let g = if g.is_zero() { BigInt::one() } else { g };
    Factor::Linear(&u / &g, &v / &g)
}

fn quadratic() -> impl Strategy<Value = Factor> {
    prop_oneof![
        // x² − d, d not a square (even, real roots ±√d), and x² + d (even, no real roots).
        (2i64..30)
            .prop_filter("not a square", |d| !is_square(*d))
            .prop_map(|d| Factor::Quadratic(0, -d)),
        (1i64..30).prop_map(|d| Factor::Quadratic(0, d)),
        (-9i64..=9, -20i64..=20)
            .prop_filter("irreducible", |(b, c)| !is_square(b * b - 4 * c))
            .prop_map(|(b, c)| Factor::Quadratic(b, c)),
    ]
}

fn is_square(n: i64) -> bool {
    n >= 0 && {
        let r = (n as f64).sqrt().round() as i64;
        (r - 1..=r + 1).any(|k| k >= 0 && k * k == n)
    }
}

/// A group of factors with multiplicities 1–6: a rational root, a ± pair
/// (x − r)^a (x + r)^b, a root at 0, or an irreducible quadratic.
fn group() -> impl Strategy<Value = Vec<(Factor, u32)>> {
    prop_oneof![
        3 => ((-40i64..=40), denominator(), 1u32..=6)
            .prop_map(|(u, v, m)| vec![(linear(BigInt::from(u), v), m)]),
        3 => ((1i64..=40), denominator(), 1u32..=6, 1u32..=6).prop_map(|(u, v, a, b)| vec![
            (linear(BigInt::from(u), v.clone()), a),
            (linear(BigInt::from(-u), v), b),
        ]),
        1 => (1u32..=6).prop_map(|m| vec![(Factor::Linear(BigInt::zero(), BigInt::one()), m)]),
        2 => (quadratic(), 1u32..=6).prop_map(|(q, m)| vec![(q, m)]),
    ]
}

/// Constant factors: 1, small, and 10^±400.
fn scale() -> impl Strategy<Value = (i64, i32)> {
    prop_oneof![
        3 => Just((1, 0)),
        2 => ((-9i64..=9).prop_filter("non-zero", |m| *m != 0), -3i32..=3),
        1 => (prop_oneof![Just(1i64), Just(-3)], prop_oneof![Just(400i32), Just(-400)]),
    ]
}

fn product_with(groups: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Product> {
    (scale(), prop::collection::vec(group(), groups)).prop_map(|(scale, gs)| Product {
        scale,
        factors: gs.into_iter().flatten().collect(),
    })
}

fn product() -> impl Strategy<Value = Product> {
    product_with(1..=3)
}

/// (x − r)^a (x + r)^b (x² + c x + d)^k…: the ± pair is always there.
fn pm_product() -> impl Strategy<Value = Product> {
    ((1i64..=40), denominator(), 1u32..=6, 1u32..=6, product_with(0..=2)).prop_map(|(u, v, a, b, mut p)| {
        p.factors.push((linear(BigInt::from(u), v.clone()), a));
        p.factors.push((linear(BigInt::from(-u), v), b));
        p
    })
}

/// Even and odd polynomials (symmetric factors with symmetric multiplicities,
/// times x^k), and near-even ones (an even polynomial plus ε·x^j, j odd).
fn symmetric_poly() -> impl Strategy<Value = UPoly<Q>> {
    let even_block = prop_oneof![
        ((1i64..=20), denominator(), 1u32..=4).prop_map(|(u, v, m)| {
            let r = Q::new(BigInt::from(u), v);
            UPoly::new(vec![-(&r * &r), Q::zero(), Q::one()]).pow(m)
        }),
        (quadratic(), 1u32..=4).prop_map(|(q, m)| match q {
            Factor::Quadratic(_, c) => UPoly::from_ints(&[c, 0, 1]).pow(m),
            other => other.poly().pow(m),
        }),
    ];
    let even = (prop::collection::vec(even_block, 1..=3), 0usize..=3, scale())
        .prop_map(|(bs, k, s)| {
            let p = bs.iter().fold(
                UPoly::constant(
                    Product {
                        scale: s,
                        factors: vec![],
                    }
                    .scale_q(),
                ),
                |a, b| a.mul(b),
            );
            p.mul(&UPoly::monomial(Q::one(), k))
        })
        .boxed();
    prop_oneof![
        2 => even.clone(),
        1 => (even, 0u32..6, 1u32..80, -2i64..=2).prop_map(|(p, j, e, c)| {
            // + c·2^−e·x^(2j+1) (or a constant for c = 0): near-even.
            let eps = Q::new(BigInt::from(if c == 0 { 1 } else { c }), BigInt::one() << e);
            let k = if c == 0 { 0 } else { 2 * j as usize + 1 };
            p.add(&UPoly::monomial(eps * p.lead(), k))
        }),
    ]
}

/// A close pair (x − a)(x − a − 2^−k) or a near-real complex pair
/// (x − a)² + 4^−k, times a product.
fn close_pair_poly() -> impl Strategy<Value = UPoly<Q>> {
    (
        -20i64..=20,
        1i64..=8,
        6u32..=48,
        any::<bool>(),
        1u32..=3,
        product_with(0..=2),
    )
        .prop_map(|(a, d, k, complex, m, p)| {
            let a = rat(a, d);
            let e = Q::new(BigInt::one(), BigInt::one() << k);
            let pair = if complex {
                let lin = UPoly::new(vec![-a.clone(), Q::one()]);
                lin.mul(&lin).add(&UPoly::constant(&e * &e))
            } else {
                UPoly::new(vec![-a.clone(), Q::one()]).mul(&UPoly::new(vec![-(a + e), Q::one()]))
            };
            pair.pow(m).mul(&p.poly())
        })
}

// ───────────────────────────── (a) modular square-free test ─────────────────────────────

/// The square-free factors, normalised monic, by multiplicity.
fn lib_yun(p: &UPoly<Q>) -> Vec<(IPoly, usize)> {
    square_free_decomposition(p)
        .into_iter()
        .map(|f| (f.factor.primitive_ints(), f.multiplicity))
        .collect()
}

fn check_square_free(p: &UPoly<Q>) {
    assert_eq!(lib_yun(p), plain_yun(p), "Yun of {p:?}");
    assert_eq!(
        square_free_part(p).primitive_ints(),
        plain_sqf(p),
        "square-free part of {p:?}"
    );
    // The decomposition multiplies back to p.
    let back = square_free_decomposition(p)
        .iter()
        .fold(UPoly::constant(p.content()), |acc, f| {
            acc.mul(&f.factor.pow(f.multiplicity as u32))
        });
    assert_eq!(back, *p);
}

// ───────────────────────────── (f) certified signs ─────────────────────────────

/// Dyadic points m/2^s near each root (and at dyadic roots), s up to 400 bits:
/// where fixed-point Horner evaluation decides the sign, and where it must not.
fn dyadic_points_near_roots(p: &UPoly<Q>, s: u32) -> Vec<Q> {
    let den = BigInt::one() << s;
    let mut out = Vec::new();
    for r in plain_roots(p) {
        let mid = r.exact.clone().unwrap_or_else(|| (&r.lo + &r.hi) / two());
        let m = (mid * Q::from_integer(den.clone())).round().to_integer();
        for k in -2i64..=2 {
            out.push(Q::new(&m + k, den.clone()));
        }
    }
    out
}

// ───────────────────────────── (g) factor_over_q ─────────────────────────────

fn check_factor(prod: &Product) {
    let p = prod.poly();
    let Some(f) = factor_over_q(&p) else {
        assert!(p.is_constant());
        return;
    };
    let back = f
        .factors
        .iter()
        .fold(UPoly::constant(f.content.clone()), |acc, (g, m)| {
            acc.mul(&g.pow(*m as u32))
        });
    assert_eq!(back, p, "factor_over_q does not multiply back: {f:?}");
    let linear: Vec<(Q, usize)> = f
        .factors
        .iter()
        .filter(|(g, _)| g.degree() == Some(1))
        .map(|(g, m)| (-g.coeff(0) / g.coeff(1), *m))
        .collect();
    let mut sorted = linear.clone();
    sorted.sort();
    assert_eq!(sorted, prod.rational_roots(), "rational linear factors of {p:?}");
    // Each factor of multiplicity m divides the plain-Yun factor of that multiplicity.
    let yun = plain_yun(&p);
    for (g, m) in &f.factors {
        let (y, _) = yun
            .iter()
            .find(|(_, k)| k == m)
            .expect("plain Yun has that multiplicity");
        assert!(
            UPoly::from_bigints(y).exact_div(g).is_some(),
            "{g:?}^{m} is no part of plain Yun's {y:?}"
        );
        if g.degree() != Some(1) {
            assert!(sign_exact(g, &Q::zero()).is_ne(), "{g:?} vanishes at 0");
            if let Some(rr) = exhaustive_rational_roots(g) {
                assert!(rr.is_empty(), "non-linear factor {g:?} has rational roots {rr:?}");
            }
        }
    }
}

// ───────────────────────────── 1-dof models through `analyze` ─────────────────────────────

/// The index of the 1-dof model K = p(q̄) at s, by the definition in
/// `analysis::stability` worked out for one equation: the reference sign is
/// that of K(0) = p(0) (energy criterion for p(0) ≥ 0, negated for p(0) < 0;
/// for a linear p with p(0) ≠ 0 the pencil count says the same), and the
/// index is 1 where p has the other sign.
fn plain_index(p: &UPoly<Q>, s: &Q) -> usize {
    let reference = match sign_exact(p, &Q::zero()) {
        Ordering::Less => Ordering::Less,
        _ => Ordering::Greater,
    };
    let v = sign_exact(p, s);
    assert!(v.is_ne(), "sample point {s} is a root");
    usize::from(v != reference)
}

fn plain_class(below: usize, above: usize) -> RootClass {
    match (below, above) {
        (b, a) if b == a => RootClass::Touch,
        (0, _) => RootClass::Entry,
        (_, 0) => RootClass::Exit,
        _ => RootClass::Transition,
    }
}

/// One point in each gap of the plain roots (and beyond the ends).
fn plain_samples(plain: &[PlainRoot]) -> Vec<Q> {
    if plain.is_empty() {
        return vec![Q::zero()];
    }
    let upper = |r: &PlainRoot| r.exact.clone().unwrap_or_else(|| r.hi.clone());
    let lower = |r: &PlainRoot| r.exact.clone().unwrap_or_else(|| r.lo.clone());
    let mut out = vec![lower(&plain[0]) - Q::one()];
    for w in plain.windows(2) {
        out.push((upper(&w[0]) + lower(&w[1])) / two());
    }
    out.push(upper(&plain[plain.len() - 1]) + Q::one());
    out
}

fn model_text(expr: &str) -> String {
    format!("dofs = [\"x\"]\nstiffness = [[\"{expr}\"]]\n")
}

/// `analyze` of stiffness = [[expr]] (= p) against the plain path: roots,
/// multiplicities, indices per interval, classes; no "internal check failed".
/// Returns the warnings.
fn check_one_dof(expr: &str, p: &UPoly<Q>) -> Vec<Warning> {
    let model = parse_model(&model_text(expr), &LoadOptions::default()).expect("the model loads");
    let a = analyze(&model, &AnalysisOptions::default());
    for w in &a.warnings {
        assert!(!w.to_string().contains("internal check failed"), "{expr}: {w}");
    }
    assert_eq!(a.numeric.as_ref(), Some(p), "{expr}: Δ");
    let ra = a.roots.as_ref().expect("roots of a numeric model");
    let lib: Vec<RealRoot> = ra
        .real
        .iter()
        .map(|c| RealRoot {
            lo: c.root.lo.clone(),
            hi: c.root.hi.clone(),
            exact: c.root.exact.clone(),
            multiplicity: c.root.multiplicity,
        })
        .collect();
    let plain = assert_same_roots(p, &lib, expr);
    let idx: Vec<usize> = plain_samples(&plain).iter().map(|s| plain_index(p, s)).collect();
    let got: Vec<usize> = ra.intervals.iter().map(|i| i.index).collect();
    assert_eq!(got, idx, "{expr}: index per interval");
    for (i, c) in ra.real.iter().enumerate() {
        assert_eq!((c.index_below, c.index_above), (idx[i], idx[i + 1]), "{expr}: root {i}");
        assert_eq!(c.class, plain_class(idx[i], idx[i + 1]), "{expr}: class of root {i}");
    }
    a.warnings
}

// ───────────────────────────── the properties ─────────────────────────────

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    /// (a) the modular square-free test and Yun with the PRS gcd vs textbook
    /// Yun over ℚ, on products (square-free ones take the modular exit).
    #[test]
    fn square_free_decomposition_matches_plain_yun(p in product()) {
        check_square_free(&p.poly());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// (a) edges of the modular test: a leading coefficient divisible by the
    /// test primes, and roots congruent modulo them (square-free over ℚ, not
    /// modulo P).
    #[test]
    fn modular_square_free_edges(u in -20i64..20, k in 1i64..4, m in 1u32..=3, p in product_with(0..=1)) {
        let big_p = BigInt::from(2147483647u64) * BigInt::from(2147483629u64);
        let lc_divisible = UPoly::from_bigints(&[BigInt::from(u), big_p.clone()]).pow(m);
        let congruent = UPoly::from_ints(&[-u, 1]).mul(&UPoly::from_bigints(&[-(BigInt::from(u) + &big_p * k), BigInt::one()]));
        for q in [lc_divisible, congruent] {
            check_square_free(&q.mul(&p.poly()));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    /// (b) even/odd mirroring, with the Yun factors' multiplicities, vs plain
    /// Sturm isolation: ± pairs of unequal multiplicities.
    #[test]
    fn pm_pairs_match_plain_roots(prod in pm_product()) {
        let p = prod.poly();
        let lib = real_roots(&p);
        assert_same_roots(&p, &lib, "real_roots");
        assert_rational_roots_exact(&lib, &prod.rational_roots(), "real_roots");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// (b) even, odd and near-even polynomials.
    #[test]
    fn symmetric_polynomials_match_plain_roots(p in symmetric_poly()) {
        assert_same_roots(&p, &real_roots(&p), "real_roots");
        let iso = isolate_real_roots(&p.primitive_ints());
        let plain = plain_roots(&p);
        prop_assert_eq!(iso.len(), plain.len());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    /// (b)–(c) every product: roots, multiplicities, rational roots exact.
    #[test]
    fn products_match_plain_roots(prod in product()) {
        let p = prod.poly();
        let lib = real_roots(&p);
        assert_same_roots(&p, &lib, "real_roots");
        assert_rational_roots_exact(&lib, &prod.rational_roots(), "real_roots");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    /// (c) the mod-p rational-root filter never rules out a rational root,
    /// and real_roots' exact roots are the exhaustive test's.
    #[test]
    fn rational_root_skip_matches_exhaustive(
        groups in prop::collection::vec(prop_oneof![
            ((-12i64..=12), (1i64..=6), 1u32..=3).prop_map(|(u, v, m)| (linear(BigInt::from(u), BigInt::from(v)), m)),
            (quadratic(), 1u32..=3),
        ], 1..=4),
    ) {
        let p = groups.iter().fold(UPoly::constant(Q::one()), |acc, (f, m)| acc.mul(&f.poly().pow(*m)));
        let exhaustive = exhaustive_rational_roots(&p).expect("small coefficients");
        let sqf = square_free_part(&p).primitive_ints();
        if !may_have_rational_roots(&sqf) {
            prop_assert!(exhaustive.is_empty(), "filter ruled out {:?}", exhaustive);
        }
        let lib = real_roots(&p);
        let mut exact: Vec<(Q, usize)> = lib.iter().filter_map(|r| r.exact.clone().map(|x| (x, r.multiplicity))).collect();
        exact.sort();
        prop_assert_eq!(exact, exhaustive);
        assert_same_roots(&p, &lib, "real_roots");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// (d) the delayed close-pair split and Rolle splitting vs plain bisection.
    #[test]
    fn close_pairs_isolate_as_plain_bisection(p in close_pair_poly()) {
        let a = p.primitive_ints();
        let iso = isolate_real_roots(&a);
        let plain = plain_roots(&p);
        let s = plain_sqf(&p);
        let seq = sturm(&s);
        prop_assert_eq!(iso.len(), plain.len(), "{:?}", p);
        for (r, q) in iso.iter().zip(&plain) {
            match r {
                Isolated::Exact(x) => prop_assert!(isign(&s, x).is_eq() && (q.exact.as_ref() == Some(x) || (&q.lo < x && x < &q.hi))),
                Isolated::Open(l, h) => {
                    // The ends may be exact roots (bisection midpoints), reported apart.
                    prop_assert!(l < h);
                    prop_assert_eq!(sturm_count_open(&seq, l, h), 1, "{:?} of {:?}", r, p);
                    prop_assert!(q.exact.as_ref().map_or(l < &q.hi && &q.lo < h, |x| l < x && x < h));
                }
            }
        }
        assert_same_roots(&p, &real_roots(&p), "real_roots");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    /// (e) certification from approximations vs real_roots and the plain path:
    /// good approximations are certified, perturbed ones certified or refused,
    /// never wrong; multiple or complex roots are refused.
    #[test]
    fn separators_match_real_roots(
        roots in prop::collection::btree_set((-60i64..=60, 1i64..=7).prop_map(|(u, v)| rat(u, v)), 1..=6),
        square in any::<bool>(),
        wobble in prop::collection::vec(-1000i64..=1000, 8),
        s in scale(),
    ) {
        let mut p = UPoly::constant(Product { scale: s, factors: vec![] }.scale_q());
        for r in &roots {
            p = p.mul(&UPoly::new(vec![-r.clone(), Q::one()]));
        }
        p = p.mul(&UPoly::from_ints(&[-3, 0, 1])); // ±√3
        if square {
            p = p.mul(&UPoly::from_ints(&[-5, 1]).pow(2));
        }
        let plain = plain_roots(&p);
        let sqf = plain_sqf(&p);
        let d = p.degree().unwrap();
        let approx: Vec<Q> = {
            let mut a: Vec<Q> = plain.iter().flat_map(|r| {
                vec![tighten(&sqf, r, 50); r.multiplicity]
            }).collect();
            for (i, x) in a.iter_mut().enumerate() {
                *x = &*x + Q::new(BigInt::from(wobble[i % 8]), BigInt::from(1_000_000) * (i + 1));
            }
            a.sort();
            a
        };
        let exact_approx: Vec<Q> = plain.iter().map(|r| tighten(&sqf, r, 50)).collect();
        if square {
            prop_assert!(real_roots_from_approximations(&p, &approx, 60).is_none());
        } else {
            prop_assert_eq!(exact_approx.len(), d);
            let r = real_roots_from_approximations(&p, &exact_approx, 60).expect("exact approximations certify");
            assert_same_roots(&p, &r, "separators (exact approximations)");
        }
        if let Some(r) = real_roots_from_approximations(&p, &approx, 60) {
            assert_same_roots(&p, &r, "separators (perturbed approximations)");
        }
        assert_same_roots(&p, &real_roots(&p), "real_roots");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// (f) fixed-point signs at dyadic points near roots (and at dyadic
    /// roots) vs exact evaluation over ℚ.
    #[test]
    fn certified_signs_match_exact_evaluation(
        prod in product_with(2..=3),
        dyadic_root in (-50i64..50, 30u32..120),
        bits in prop_oneof![Just(40u32), Just(120), Just(400)],
    ) {
        let root = Q::new(BigInt::from(dyadic_root.0), BigInt::one() << dyadic_root.1);
        let p = prod.poly().mul(&UPoly::new(vec![-root.clone(), Q::one()]).pow(2));
        let mut xs = dyadic_points_near_roots(&p, bits);
        xs.push(root);
        let fast = signs_at(&p, &xs);
        // Exact: the sign of the content (of the lead) times the primitive part's exact sign.
        let (prim, flip) = (p.primitive_ints(), p.lead().is_negative());
        for (x, s) in xs.iter().zip(&fast) {
            let e = if flip { isign(&prim, x).reverse() } else { isign(&prim, x) };
            prop_assert_eq!(*s, e, "at {}", x);
            prop_assert_eq!(sign_at(&p, x), e, "at {}", x);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    /// (g) factor_over_q: multiplies back, its rational linear factors are the
    /// planted roots with their multiplicities, the rest refines plain Yun.
    #[test]
    fn factor_over_q_matches_plain_yun(prod in product()) {
        check_factor(&prod);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    /// The whole `analyze` of 1-dof models stiffness = [[p(q̄)]] vs the plain path.
    #[test]
    fn one_dof_models_match_the_plain_path(prod in prop_oneof![product(), pm_product()]) {
        check_one_dof(&prod.expr(), &prod.poly());
    }
}

// ───────────────────────────── the issue's models ─────────────────────────────

/// Warnings that state the criterion (K(0) negative or zero), not a problem.
fn is_criterion_note(w: &Warning) -> bool {
    matches!(
        w,
        Warning::IndexEnergyNegated | Warning::IndexUnoriented | Warning::RigidAtZero
    )
}

#[test]
fn issue_models_have_the_right_multiplicities_and_indices() {
    type Expected<'a> = &'a [(Q, usize, RootClass)];
    let cases: [(&str, Expected); 6] = [
        (
            "(qbar+1)^2*(qbar-1)",
            &[(int(-1), 2, RootClass::Touch), (int(1), 1, RootClass::Entry)],
        ),
        (
            "(qbar+1)^3*(qbar-1)",
            &[(int(-1), 3, RootClass::Exit), (int(1), 1, RootClass::Entry)],
        ),
        (
            "(qbar+1)*(qbar-1)^2",
            &[(int(-1), 1, RootClass::Exit), (int(1), 2, RootClass::Touch)],
        ),
        (
            "qbar^3*(qbar-1)^2*(qbar+1)",
            &[
                (int(-1), 1, RootClass::Entry),
                (int(0), 3, RootClass::Exit),
                (int(1), 2, RootClass::Touch),
            ],
        ),
        (
            "(5*qbar-3)^4*(5*qbar+3)^5",
            &[(rat(-3, 5), 5, RootClass::Exit), (rat(3, 5), 4, RootClass::Touch)],
        ),
        (
            "(qbar-1)*(qbar+1)^4*(qbar^2-3)^2",
            &[(int(-1), 4, RootClass::Touch), (int(1), 1, RootClass::Entry)],
        ),
    ];
    for (expr, want) in cases {
        let model = parse_model(&model_text(expr), &LoadOptions::default()).unwrap();
        let a = analyze(&model, &AnalysisOptions::default());
        let p = a.numeric.clone().unwrap();
        check_one_dof(expr, &p);
        let real = &a.roots.as_ref().unwrap().real;
        for (x, m, class) in want {
            let r = real
                .iter()
                .find(|r| r.root.exact.as_ref() == Some(x))
                .unwrap_or_else(|| panic!("{expr}: {x}"));
            assert_eq!((r.root.multiplicity, r.class), (*m, *class), "{expr} at {x}");
        }
        assert!(a.warnings.iter().all(is_criterion_note), "{expr}: {:?}", a.warnings);
    }
    // The index below −1 for (q̄ + 1)²(q̄ − 1) is 0.
    let model = parse_model(&model_text("(qbar+1)^2*(qbar-1)"), &LoadOptions::default()).unwrap();
    let a = analyze(&model, &AnalysisOptions::default());
    assert_eq!(a.roots.unwrap().intervals[0].index, 0);
    // ±√3 in the last model: multiplicity 2, touch.
    let model = parse_model(&model_text("(qbar-1)*(qbar+1)^4*(qbar^2-3)^2"), &LoadOptions::default()).unwrap();
    let a = analyze(&model, &AnalysisOptions::default());
    let real = a.roots.unwrap().real;
    assert_eq!(real.len(), 4);
    for i in [0, 3] {
        assert_eq!((real[i].root.multiplicity, real[i].class), (2, RootClass::Touch));
    }
}

/// (q̄ − r)^a (q̄ + r)^b for 1 ≤ a, b ≤ 6, r ∈ {1, 3/5, 2}: the issue's
/// done-when, through the library.
#[test]
fn every_pm_pair_up_to_six_through_analyze() {
    for (u, v) in [(1i64, 1i64), (3, 5), (2, 1)] {
        for a in 1..=6u32 {
            for b in 1..=6u32 {
                let prod = Product {
                    scale: (1, 0),
                    factors: vec![
                        (linear(BigInt::from(u), BigInt::from(v)), a),
                        (linear(BigInt::from(-u), BigInt::from(v)), b),
                    ],
                };
                let expr = format!("({v}*qbar - {u})^{a}*({v}*qbar + {u})^{b}");
                let warnings = check_one_dof(&expr, &prod.poly());
                assert!(warnings.iter().all(is_criterion_note), "{expr}: {warnings:?}");
                let model = parse_model(&model_text(&expr), &LoadOptions::default()).unwrap();
                let real = analyze(&model, &AnalysisOptions::default()).roots.unwrap().real;
                let got: Vec<(Q, usize)> = real
                    .iter()
                    .map(|r| (r.root.exact.clone().unwrap(), r.root.multiplicity))
                    .collect();
                assert_eq!(got, vec![(rat(-u, v), b as usize), (rat(u, v), a as usize)], "{expr}");
            }
        }
    }
}

/// A handful of the same through the CLI binary (JSON report).
#[test]
fn pm_pairs_through_the_cli() {
    let dir = std::env::temp_dir().join(format!("aeropoly-fast-path-roots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        ("(qbar+1)^2*(qbar-1)", [(2, "touch", 0, 0), (1, "entry", 0, 1)]),
        ("(qbar-1)^3*(qbar+1)^6", [(6, "touch", 0, 0), (3, "entry", 0, 1)]),
        ("(5*qbar-3)^4*(5*qbar+3)^5", [(5, "exit", 1, 0), (4, "touch", 0, 0)]),
        ("(qbar-2)^5*(qbar+2)^2", [(2, "touch", 0, 0), (5, "entry", 0, 1)]),
    ];
    for (i, (expr, want)) in cases.iter().enumerate() {
        let file = dir.join(format!("m{i}.toml"));
        std::fs::write(&file, model_text(expr)).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_aeropoly"))
            .args(["analyze", file.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{expr}: {}", String::from_utf8_lossy(&out.stderr));
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let roots = json["real_roots"].as_array().unwrap();
        assert_eq!(roots.len(), 2, "{expr}");
        for (r, (m, class, below, above)) in roots.iter().zip(want) {
            assert_eq!(r["multiplicity"], *m, "{expr}: {r}");
            assert_eq!(r["class"], *class, "{expr}: {r}");
            assert_eq!(
                (r["index_below"].as_u64(), r["index_above"].as_u64()),
                (Some(*below), Some(*above)),
                "{expr}"
            );
        }
        for w in json["warnings"].as_array().unwrap() {
            assert!(!w.as_str().unwrap().contains("internal check failed"), "{expr}: {w}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
