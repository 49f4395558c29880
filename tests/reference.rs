//! The reference results (docs/textbook.md), run through one checker: every built-in
//! example states its printed results in `[expected]`, and the analysis must
//! agree with each of them. Specific printed values are then checked
//! one by one.

mod common;
use common::load_example;

use aeropoly::analysis::{Analysis, AnalysisOptions, CheckStatus, Normalization, RootClass, analyze};
use aeropoly::builtin::EXAMPLES;
use aeropoly::domain::{Q, format_rational};
use aeropoly::model::{Model, parse_model};
use aeropoly::report::coefficient_strings;

fn run(name: &str, set: &[(&str, &str)]) -> (Model, Analysis) {
    let m = load_example(name, set);
    let a = analyze(&m, &AnalysisOptions::default());
    (m, a)
}

fn coeffs(m: &Model, p: &aeropoly::analysis::ParamPoly) -> Vec<String> {
    coefficient_strings(p, &m.symbols)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

fn real_values(a: &Analysis) -> Vec<f64> {
    a.roots.as_ref().unwrap().real.iter().map(|r| r.root.value).collect()
}

#[test]
fn every_example_agrees_with_its_printed_results() {
    for ex in EXAMPLES {
        let m = parse_model(ex.source, &Default::default()).unwrap_or_else(|e| panic!("{}: {e}", ex.name));
        let a = analyze(&m, &AnalysisOptions::default());
        assert!(!a.checks.is_empty(), "{} states no expected results", ex.name);
        for c in &a.checks {
            assert!(
                !c.status.is_disagreement(),
                "{}: {} printed {} computed {}",
                ex.name,
                c.what,
                c.printed,
                c.computed
            );
        }
    }
}

#[test]
fn two_segment_roots_classes_modes_and_energies() {
    let (m, a) = run("two_segment", &[]);
    assert_eq!(coeffs(&m, &a.characteristic), ["6", "-7", "1"]);
    let r = a.roots.as_ref().unwrap();
    assert_eq!(r.real.len(), 2);
    assert_eq!(r.real[0].root.exact, Some(Q::from_integer(1.into())));
    assert_eq!(r.real[1].root.exact, Some(Q::from_integer(6.into())));
    assert_eq!(r.real[0].class, RootClass::Entry);
    assert_eq!(r.real[1].class, RootClass::Transition);
    assert_eq!(r.intervals.iter().map(|i| i.index).collect::<Vec<_>>(), [0, 1, 2]);
    assert!(std::ptr::eq(r.divergence().unwrap(), &r.real[0]));
    // Default normalisation: largest component +1.
    assert_eq!(r.real[0].mode.as_ref().unwrap().shape, [0.5, 1.0]);
    assert_eq!(r.real[1].mode.as_ref().unwrap().shape, [1.0, -0.5]);
    // Textbook normalisation: last component 1 → (½, 1), (−2, 1), energies 5/8 and 15.
    let b = analyze(
        &m,
        &AnalysisOptions {
            normalization: Normalization::Last,
            ..Default::default()
        },
    );
    let rb = b.roots.unwrap();
    assert_eq!(rb.real[0].mode.as_ref().unwrap().shape, [0.5, 1.0]);
    assert_eq!(rb.real[1].mode.as_ref().unwrap().shape, [-2.0, 1.0]);
    let e: Vec<String> = rb
        .real
        .iter()
        .map(|c| format_rational(c.strain_energy.as_ref().unwrap().1.as_ref().unwrap()))
        .collect();
    assert_eq!(e, ["5/8", "15"]);
    // Responses θ/α₀ = q̄(4 − q̄, 7 − q̄)/Δ.
    let (input, nums) = &a.responses[0];
    assert_eq!(input, "alpha0");
    assert_eq!(coeffs(&m, &nums[0]), ["0", "4", "-1"]);
    assert_eq!(coeffs(&m, &nums[1]), ["0", "7", "-1"]);
}

#[test]
fn tandem_pair_roots() {
    let (m, a) = run("tandem_pair", &[]);
    assert_eq!(coeffs(&m, &a.characteristic), ["2", "-4", "1"]);
    let v = real_values(&a);
    assert!(
        close(v[0], 2.0 - 2f64.sqrt(), 1e-15) && close(v[1], 2.0 + 2f64.sqrt(), 1e-15),
        "{v:?}"
    );
    assert_eq!(a.roots.unwrap().real[0].class, RootClass::Entry);
}

#[test]
fn three_segment_polynomial_roots_and_mode() {
    let (m, a) = run("three_segment", &[]);
    assert_eq!(coeffs(&m, &a.characteristic), ["6", "-36", "36", "-8"]);
    let v = real_values(&a);
    for (got, want) in v.iter().zip([0.2079, 1.1471, 3.1450]) {
        assert!((got - want).abs() < 1e-4, "{v:?}");
    }
    let r = a.roots.unwrap();
    let mode = &r.divergence().unwrap().mode.as_ref().unwrap().shape;
    for (got, want) in mode.iter().zip([0.2549, 0.5842, 1.0]) {
        assert!((got - want).abs() < 1e-4, "{mode:?}");
    }
    // The mode really is a null vector of K(q̄_D).
    let q = v[0];
    let res = [
        (5.0 - 2.0 * q) * mode[0] - 2.0 * mode[1],
        -2.0 * mode[0] + (3.0 - 2.0 * q) * mode[1] - mode[2],
        -mode[1] + (1.0 - 2.0 * q) * mode[2],
    ];
    assert!(res.iter().all(|x| x.abs() < 1e-12), "{res:?}");
}

#[test]
fn staggered_pair_derivations_agree() {
    for name in [
        "staggered_equilibrium",
        "staggered_coordinates",
        "staggered_virtual_work",
    ] {
        let (m, a) = run(name, &[]);
        assert_eq!(coeffs(&m, &a.characteristic), ["1", "10*t - 3", "1"], "{name}");
        assert!(a.roots.is_none());
    }
}

#[test]
fn aileron_reversal_and_numerators() {
    let (m, a) = run("two_segment_aileron", &[]);
    assert_eq!(coeffs(&m, &a.characteristic), ["1", "-3", "1"]);
    let v = real_values(&a);
    assert!(close(v[0], 0.381966011250105, 1e-15) && close(v[1], 2.618033988749895, 1e-15));
    let out = |n: &str| a.outputs.iter().find(|o| o.name == n).unwrap();
    assert_eq!(coeffs(&m, &out("lift").numerator), ["2/5", "-27/10", "9/10"]);
    assert_eq!(coeffs(&m, &out("roll_outboard").numerator), ["6/5", "-71/10", "27/10"]);
    assert_eq!(coeffs(&m, &out("lift_inboard").numerator), ["2/5", "-11/5", "9/10"]);
    let rev = |n: &str| out(n).reversal.as_ref().unwrap().value;
    assert!((rev("lift") - 0.1563).abs() < 1e-4);
    assert!((rev("roll_outboard") - 0.1815).abs() < 1e-4);
    assert!((rev("lift_inboard") - 0.1978).abs() < 1e-4);
    let roots_of = |n: &str| -> Vec<f64> { out(n).real_roots.as_ref().unwrap().iter().map(|r| r.value).collect() };
    assert!((roots_of("lift")[1] - 2.8437).abs() < 1e-4);
    assert!((roots_of("roll_outboard")[1] - 2.4481).abs() < 1e-4);
    // Crossover of the two rolling moments: N₁ − N₂.
    let c = &a.crossovers[0];
    assert_eq!(c.outputs, ["roll_outboard".to_string(), "roll_inboard".to_string()]);
    let n1 = &out("roll_outboard").numerator;
    let n2 = &out("roll_inboard").numerator;
    assert_eq!(c.poly, n1.sub(n2));
}

#[test]
fn feedback_model_symbolic_and_bound() {
    let (m, a) = run("twist_feedback", &[]);
    assert_eq!(coeffs(&m, &a.characteristic), ["6", "-2*k - 7", "1"]);
    let (_, b) = run("twist_feedback", &[("k", "-2")]);
    let r = b.roots.unwrap();
    assert!(r.real.is_empty());
    assert_eq!(r.complex.len(), 1);
    assert!(close(r.complex[0].re, 1.5, 1e-12) && close(r.complex[0].im, 15f64.sqrt() / 2.0, 1e-12));
    assert!(r.divergence().is_err());
}

#[test]
fn quartic_loses_no_root() {
    let m = parse_model(
        "variable = \"x\"\ndofs = [\"u\"]\nstiffness = [[\"x^4 - 7*x^3 + 7*x - 1\"]]",
        &Default::default(),
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    let v = real_values(&a);
    assert_eq!(v.len(), 4, "{v:?}");
    assert!(v.iter().any(|x| (x - 6.854).abs() < 1e-3));
    // x⁴ − 7x³ + 7x − 1 = (x − 1)(x + 1)(x² − 7x + 1)
    let r = a.roots.as_ref().unwrap();
    assert_eq!(r.real[0].root.exact, Some(Q::from_integer((-1).into())));
    assert_eq!(r.real[2].root.exact, Some(Q::from_integer(1.into())));
    let expect = [-1.0, (7.0 - 45f64.sqrt()) / 2.0, 1.0, (7.0 + 45f64.sqrt()) / 2.0];
    for e in expect {
        assert!(v.iter().any(|x| close(*x, e, 1e-15)), "{e} not in {v:?}");
    }
}

#[test]
fn plunge_pitch_section_has_singular_aerodynamics_and_kh_free_divergence() {
    for kh in ["10", "1/7", "1000"] {
        let (_, a) = run("typical_section_plunge", &[("Kh", kh)]);
        let r = a.roots.unwrap();
        let qd = r.divergence().unwrap().root.value;
        assert!(close(qd, 4.0 / (2.0 * 0.25 * 5.7), 1e-15), "{qd}");
    }
}

#[test]
fn bar_on_three_springs_determinant() {
    let (m, a) = run("bar_three_springs", &[]);
    assert_eq!(a.checks.len(), 1);
    assert_eq!(a.checks[0].status, CheckStatus::Agrees);
    assert_eq!(m.free_symbols(), ["K", "a", "b", "d", "S", "C"]);
}
