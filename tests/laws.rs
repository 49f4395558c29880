//! The laws the engine rests on, on random models and random invertible
//! integer transformations (proptest):
//! det(K·T) = det K·det T; det(TᵀKT) = det(T)²·det K with identical roots
//! (and classes for symmetric K, or under a similarity for any K);
//! det(AB) = det A·det B; the three input forms agree; roots are roots;
//! responses satisfy K·θ = rhs exactly; printing then re-parsing a
//! polynomial gives it back.
//!
//! The strategies are those of `aeropoly::testing` (feature `proptest`),
//! compiled in here from the source so that a plain `cargo test` runs them.
//! Cases per property: 32 by default (CI); for a long local run set
//! `PROPTEST_CASES=2000 cargo test --release --test laws`.

// `aeropoly::testing` names the library as `crate::…`: give it those paths.
use aeropoly::{analysis, domain, matrix, model, poly};

#[allow(dead_code)]
#[path = "../crates/aeropoly/src/testing.rs"]
mod testing;

use std::cmp::Ordering;

use aeropoly::algo::{sign_at, square_free_part};
use aeropoly::analysis::{AnalysisOptions, analyze, to_rational};
use aeropoly::domain::{Q, format_rational, int};
use aeropoly::matrix::{Matrix, determinant, solve};
use aeropoly::model::expr::{Binding, Scope, parse_expression};
use aeropoly::model::{Model, parse_model};
use aeropoly::poly::{MPoly, Symbols, UPoly};
use proptest::prelude::*;

fn config() -> ProptestConfig {
    // PROPTEST_CASES overrides this (the proptest default reads it).
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(32);
    ProptestConfig::with_cases(cases)
}

/// K(q̄) as a matrix over ℚ[q̄].
fn k_of(m: &Model) -> Matrix<UPoly<Q>> {
    m.stiffness.map(|p| p.to_rational_upoly(0).expect("numeric model"))
}

fn upoly(t: &Matrix<Q>) -> Matrix<UPoly<Q>> {
    t.map(|x| UPoly::constant(x.clone()))
}

/// A model and an invertible T of the same size.
fn model_and_t(sym: bool) -> impl Strategy<Value = (Model, Matrix<Q>)> {
    (1usize..=4).prop_flat_map(move |n| {
        let m = if sym {
            testing::symmetric_model(n..=n).boxed()
        } else {
            testing::model(n..=n).boxed()
        };
        (m, testing::invertible(n))
    })
}

/// T⁻¹ by solving T·X = I exactly.
fn inverse(t: &Matrix<Q>) -> Matrix<Q> {
    let n = t.rows();
    let cols: Vec<Vec<Q>> = (0..n)
        .map(|j| (0..n).map(|i| int(i64::from(i == j))).collect())
        .collect();
    let (d, adj) = solve(t, &cols).expect("invertible");
    let mut out = Matrix::zeros(n, n);
    for (j, col) in adj.iter().enumerate() {
        for (i, x) in col.iter().enumerate() {
            out.set(i, j, x / &d);
        }
    }
    out
}

/// The model with K replaced by T⁻¹ K T (a similarity).
fn similar(m: &Model, t: &Matrix<Q>) -> Model {
    let ti = inverse(t).map(|x| MPoly::constant(x.clone()));
    let tp = t.map(|x| MPoly::constant(x.clone()));
    let mut out = m.clone();
    out.stiffness = ti.mul(&m.stiffness).mul(&tp);
    out.parts = m
        .parts
        .as_ref()
        .map(|(ks, ka)| (ti.mul(ks).mul(&tp), ti.mul(ka).mul(&tp)));
    out.inputs.clear();
    out
}

struct Names;
impl Scope for Names {
    fn resolve(&self, name: &str) -> Option<Binding> {
        ["qbar", "k", "t"].iter().position(|n| *n == name).map(Binding::Var)
    }
    fn known_names(&self) -> Vec<String> {
        vec!["qbar".into(), "k".into(), "t".into()]
    }
}

fn rational() -> impl Strategy<Value = Q> {
    (-50i64..=50, 1i64..=12).prop_map(|(n, d)| Q::new(n.into(), d.into()))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn det_of_k_times_t((m, t) in model_and_t(false)) {
        let k = k_of(&m);
        let lhs = determinant(&k.mul(&upoly(&t)));
        prop_assert_eq!(lhs, determinant(&k).scale(&determinant(&t)));
    }

    #[test]
    fn congruence_keeps_roots_and_symmetric_classes((m, t) in model_and_t(true)) {
        let m2 = testing::transform(&m, &t);
        let dt = determinant(&t);
        prop_assert_eq!(determinant(&k_of(&m2)), determinant(&k_of(&m)).scale(&(&dt * &dt)));
        testing::same_roots(&m, &m2).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn congruence_keeps_roots_of_any_model((m, t) in model_and_t(false)) {
        testing::same_roots(&m, &testing::transform(&m, &t)).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn similarity_keeps_roots_and_classes((m, t) in model_and_t(false)) {
        let m2 = similar(&m, &t);
        let (a, b) = (analyze(&m, &AnalysisOptions::default()), analyze(&m2, &AnalysisOptions::default()));
        prop_assert_eq!(&a.characteristic, &b.characteristic);
        let (ra, rb) = (a.roots.unwrap(), b.roots.unwrap());
        let classes = |r: &analysis::RootAnalysis| -> Vec<(usize, usize)> {
            r.real.iter().map(|x| (x.index_below, x.index_above)).collect()
        };
        prop_assert_eq!(classes(&ra), classes(&rb));
        let at = |r: &aeropoly::RootAnalysis| r.divergence().map(|d| r.real.iter().position(|x| std::ptr::eq(x, d)));
        prop_assert_eq!(at(&ra), at(&rb));
    }

    #[test]
    fn det_of_a_product(
        (a, b) in (1usize..=5).prop_flat_map(|n| (testing::aero_matrix(n), testing::aero_matrix(n)))
    ) {
        prop_assert_eq!(determinant(&a.mul(&b)), determinant(&a) * determinant(&b));
    }

    #[test]
    fn unimodular_has_det_plus_or_minus_one(u in (1usize..=5).prop_flat_map(testing::unimodular)) {
        let d = determinant(&u);
        prop_assert!(d == int(1) || d == int(-1), "det = {}", d);
    }

    #[test]
    fn three_input_forms_agree(m in testing::model(1..=4)) {
        let (ks, ka) = m.parts.clone().unwrap();
        let n = m.size();
        let c = |x: &MPoly| format_rational(&x.as_constant().unwrap());
        let dofs = format!("dofs = [{}]\n", m.dofs.iter().map(|d| format!("\"{d}\"")).collect::<Vec<_>>().join(", "));
        let rows = |f: &dyn Fn(usize, usize) -> String| -> String {
            let r: Vec<String> = (0..n).map(|i| format!("[{}]", (0..n).map(|j| f(i, j)).collect::<Vec<_>>().join(", "))).collect();
            format!("[{}]", r.join(", "))
        };
        let explicit = format!("{dofs}stiffness = {}\n", rows(&|i, j| format!("\"{} - ({})*qbar\"", c(ks.get(i, j)), c(ka.get(i, j)))));
        let parts = format!("{dofs}structural = {}\naerodynamic = {}\n",
            rows(&|i, j| format!("\"{}\"", c(ks.get(i, j)))), rows(&|i, j| format!("\"{}\"", c(ka.get(i, j)))));
        // One element per entry: a 1×1 on the diagonal, a 2×2 with zero diagonal off it.
        let mut elements = dofs.clone();
        for i in 0..n {
            for j in i..n {
                let (di, dj) = (&m.dofs[i], &m.dofs[j]);
                if i == j {
                    elements.push_str(&format!("[[element]]\ndofs = [\"{di}\"]\nstructural = [[\"{}\"]]\naerodynamic = [[\"{}\"]]\n",
                        c(ks.get(i, i)), c(ka.get(i, i))));
                } else {
                    elements.push_str(&format!(
                        "[[element]]\ndofs = [\"{di}\", \"{dj}\"]\nstructural = [[0, \"{}\"], [\"{}\", 0]]\naerodynamic = [[0, \"{}\"], [\"{}\", 0]]\n",
                        c(ks.get(i, j)), c(ks.get(j, i)), c(ka.get(i, j)), c(ka.get(j, i))));
                }
            }
        }
        for src in [&explicit, &parts, &elements] {
            let parsed = parse_model(src, &Default::default()).map_err(|e| TestCaseError::fail(format!("{e}\n{src}")))?;
            prop_assert_eq!(&parsed.stiffness, &m.stiffness, "{}", src);
        }
    }

    #[test]
    fn roots_are_roots(m in testing::model(1..=4)) {
        let a = analyze(&m, &AnalysisOptions::default());
        let delta = a.numeric.clone().unwrap();
        let sqf = square_free_part(&delta);
        for r in &a.roots.unwrap().real {
            match &r.root.exact {
                Some(x) => prop_assert_eq!(sign_at(&delta, x), Ordering::Equal),
                None => {
                    let (lo, hi) = (sign_at(&sqf, &r.root.lo), sign_at(&sqf, &r.root.hi));
                    prop_assert!(lo != Ordering::Equal && hi != Ordering::Equal && lo != hi);
                    prop_assert!(r.root.lo < r.root.hi);
                }
            }
        }
    }

    #[test]
    fn responses_satisfy_k_theta_equals_rhs(m in testing::model(1..=4)) {
        let a = analyze(&m, &AnalysisOptions::default());
        let k = k_of(&m);
        let delta = to_rational(&a.characteristic).unwrap();
        let (_, nums) = &a.responses[0];
        let theta: Vec<UPoly<Q>> = nums.iter().map(|p| to_rational(p).unwrap()).collect();
        let rhs: Vec<UPoly<Q>> = m.inputs[0].rhs.iter().map(|p| p.to_rational_upoly(0).unwrap()).collect();
        // K·(N/Δ) = rhs  ⇔  K·N = Δ·rhs, exactly, when Δ ≠ 0.
        prop_assume!(!delta.is_zero());
        prop_assert_eq!(k.mul_vec(&theta), rhs.iter().map(|r| r.mul(&delta)).collect::<Vec<_>>());
    }

    #[test]
    fn printing_then_parsing_gives_the_polynomial_back(
        terms in proptest::collection::vec((rational(), 0u32..=4, 0u32..=3, 0u32..=2), 0..8)
    ) {
        let mut p = MPoly::zero();
        for (c, a, b, e) in terms {
            let m = MPoly::var(0).pow(a).mul(&MPoly::var(1).pow(b)).mul(&MPoly::var(2).pow(e));
            p = p.add(&m.scale(&c));
        }
        let syms = Symbols::new(vec!["qbar".into(), "k".into(), "t".into()]);
        let text = p.to_text(&syms);
        let back = parse_expression(&text, &Names).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(back, p, "{}", text);
    }

    #[test]
    fn univariate_printing_round_trips(c in proptest::collection::vec(rational(), 0..10)) {
        let p = UPoly::new(c);
        let text = p.to_text("qbar");
        let back = parse_expression(&text, &Names).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
        prop_assert_eq!(back.to_rational_upoly(0).unwrap(), p, "{}", text);
    }

    /// Hostile text never panics the loader: random printable mixes of TOML
    /// punctuation, names and numbers give a model or a located error.
    #[test]
    fn random_text_never_panics_the_loader(s in "[a-z0-9\\[\\]\"=,. ^*/()+\\-\n#]{0,200}") {
        if let Err(e) = parse_model(&s, &Default::default()) {
            // The location points into the text: an existing line, at most one
            // column past its end, and the message says something.
            if let Some(l) = e.location {
                let lines: Vec<&str> = s.split('\n').collect();
                prop_assert!(l.line >= 1 && l.line <= lines.len(), "line {} of {}", l.line, lines.len());
                let width = lines[l.line - 1].chars().count();
                prop_assert!(l.column >= 1 && l.column <= width + 1, "column {} of {}", l.column, width);
            }
            prop_assert!(!e.to_string().trim().is_empty());
        }
    }
}

#[test]
fn a_singular_model_names_its_dependent_dofs() {
    let m = parse_model(
        "dofs = [\"a\", \"b\", \"c\"]\nstiffness = [[\"1 - qbar\", \"2 - 2*qbar\", 0], [\"3\", \"6\", 0], [0, 0, \"1 - qbar\"]]",
        &Default::default(),
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(a.characteristic.is_zero());
    let w = a.warnings[0].to_string();
    assert!(w.contains("the columns of a, b are linearly dependent"), "{w}");
    assert!(w.contains("v = -2*a + b"), "{w}");
    assert!(w.ends_with("and so are their rows"), "{w}");
}

#[test]
fn a_zero_k_s_minor_is_not_called_indefinite_but_a_negative_one_is() {
    let warn = |src: &str| {
        analyze(
            &parse_model(src, &Default::default()).unwrap(),
            &AnalysisOptions::default(),
        )
        .warnings
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
    };
    let w = warn("dofs = [\"a\", \"b\"]\nstructural = [[1, 2], [2, 1]]\naerodynamic = [[1, 0], [0, 1]]");
    assert!(
        w.iter().any(|w| w.starts_with(
            "K_S is not positive definite: its leading minor of order 2 (a, b) is -3 ≤ 0; the structure is unstable at rest"
        )),
        "{w:?}"
    );
    let w = warn("dofs = [\"a\", \"b\"]\nstructural = [[1, 2], [3, 1]]\naerodynamic = [[1, 0], [0, 1]]");
    assert!(
        w.iter().any(|w| w == "K_S is not symmetric: K_S[1,2] = 2 but K_S[2,1] = 3 (a / b); a structural stiffness matrix must be symmetric"),
        "{w:?}"
    );
    let w = warn("dofs = [\"a\"]\nstructural = [[2]]\naerodynamic = [[0]]");
    assert!(w.iter().any(|w| w.starts_with("K_A = 0")), "{w:?}");
    assert!(
        w.iter()
            .any(|w| w.starts_with("the characteristic polynomial has degree 0")),
        "{w:?}"
    );
    let w = warn("dofs = [\"a\", \"b\"]\nstructural = [[1, 0], [0, 0]]\naerodynamic = [[1, 0], [0, 1]]");
    assert!(!w.iter().any(|w| w.contains("positive definite")), "{w:?}");
    assert!(w.iter().any(|w| w.contains("K_S is singular")), "{w:?}");
    let ok = warn("dofs = [\"a\", \"b\"]\nstructural = [[5, -2], [-2, 2]]\naerodynamic = [[1, 0], [0, 1]]");
    assert!(ok.is_empty(), "{ok:?}");
}

#[test]
fn warnings_name_the_model_variable() {
    let warn = |src: &str| -> Vec<String> {
        let m = parse_model(src, &Default::default()).unwrap();
        analyze(&m, &AnalysisOptions::default())
            .warnings
            .iter()
            .map(ToString::to_string)
            .collect()
    };
    let w = warn("variable = \"x\"\ndofs = [\"a\"]\nstructural = [[2]]\naerodynamic = [[0]]");
    assert!(
        w.contains(&"K_A = 0: the model has no aerodynamic stiffness, so nothing depends on x".to_string()),
        "{w:?}"
    );
    assert!(
        w.contains(
            &"the characteristic polynomial has degree 0 (Δ does not depend on x): no divergence is possible"
                .to_string()
        ),
        "{w:?}"
    );
    let w =
        warn("variable = \"x\"\ndofs = [\"a\", \"b\"]\nstructural = [[1, 2], [2, 1]]\naerodynamic = [[1, 0], [0, 1]]");
    assert!(
        w.iter()
            .any(|w| w.ends_with("the structure is unstable at rest (x = 0)")),
        "{w:?}"
    );
    let w = warn(
        "variable = \"x\"\ndofs = [\"a\", \"b\"]\nstiffness = [[\"1 - x\", \"1 - x\"], [\"2 - 2*x\", \"2 - 2*x\"]]",
    );
    assert!(
        w[0].starts_with("det K(x) ≡ 0: the model is singular at every x, so it has no characteristic polynomial"),
        "{w:?}"
    );
    assert!(w[0].contains("(K·v = 0 at x = 1009/997 for v = -a + b)"), "{w:?}");
    assert!(w.iter().all(|w| !w.contains('q')), "{w:?}");
    // The default variable keeps its symbol.
    let w = warn("dofs = [\"a\"]\nstructural = [[2]]\naerodynamic = [[0]]");
    assert!(w[0].ends_with("so nothing depends on q̄"), "{w:?}");
}

#[test]
fn analyses_compare_equal_whatever_their_timings() {
    let m = parse_model(
        "dofs = [\"a\", \"b\"]\nstructural = [[5, -2], [-2, 2]]\naerodynamic = [[1, 0], [0, 1]]",
        &Default::default(),
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    let mut b = analyze(&m, &AnalysisOptions::default());
    b.timings.total = a.timings.total + 1000.0;
    b.timings.parse = 42.0;
    assert_eq!(a, b);
    b.warnings.push(aeropoly::Warning::InternalCheckFailed);
    assert_ne!(a, b);
}

/// The stability method and the no-divergence sentence of every report name
/// the model's variable, as the warnings do.
#[test]
fn report_sentences_name_the_model_variable() {
    let text = |src: &str| {
        let m = parse_model(src, &Default::default()).unwrap();
        let a = analyze(&m, &AnalysisOptions::default());
        let md = aeropoly::report::markdown::report(&m, &a);
        (aeropoly::report::text::report(&m, &a), md)
    };
    // K(0) = diag(1, -1) is indefinite: the unloaded structure is the reference.
    let (t, md) = text("variable = \"x\"\ndofs = [\"a\", \"b\"]\nstiffness = [[\"1 - x\", \"0\"], [\"0\", \"-1\"]]");
    assert!(t.contains("method: negative real eigenvalues of K(0)⁻¹K(x)"), "{t}");
    assert!(!t.contains('q'), "{t}");
    assert!(md.contains("K(0)⁻¹K(x)"), "{md}");
    let (t, md) = text("variable = \"x\"\ndofs = [\"a\"]\nstiffness = [[\"1 + x\"]]");
    assert!(t.contains("every real root is negative"), "{t}");
    assert!(!t.contains("q̄") && !md.contains("q̄"), "{t}\n{md}");
}
