//! π kept as a symbol: K, Δ and Δ's closed form print `pi` (LaTeX `\pi`),
//! while every number (roots, divergence, checks) comes from π's stated
//! rational 314159265358979323846/10²⁰, exactly as before.

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::domain::{Q, parse_rational};
use aeropoly::model::expr::PI_DIGITS;
use aeropoly::model::{LoadOptions, Model, parse_model};
use aeropoly::report::{AnalysisReport, latex, text};

fn model(c_mdelta: &str, extra: &str) -> Model {
    let src = format!(
        r#"
dofs = ["theta1", "theta2"]
structural = [[2, -1], [-1, 1]]
aerodynamic = [[1, 0], [0, "1 + C_Mdelta"]]
[parameters]
C_Mdelta = "{c_mdelta}"
{extra}"#
    );
    parse_model(&src, &LoadOptions::default()).expect("loads")
}

#[test]
fn delta_and_its_closed_form_keep_pi() {
    let m = model("-0.18*pi", "");
    let a = analyze(&m, &AnalysisOptions::default());
    let r = AnalysisReport::new(&m, &a);
    assert_eq!(r.characteristic.text, "(-9/50*pi + 1)*qbar^2 + (9/25*pi - 3)*qbar + 1");
    assert_eq!(r.characteristic.coefficients, ["1", "9/25*pi - 3", "-9/50*pi + 1"]);
    assert!(r.characteristic.latex.contains("\\pi"), "{}", r.characteristic.latex);
    let cf = r.closed_form.characteristic.expect("a closed form");
    assert_eq!(
        cf.roots,
        ["qbar = (9*pi - 75 ± sqrt(81*pi^2 - 900*pi + 3125))/(9*pi - 50)"]
    );
    assert!(cf.roots_latex[0].contains("\\pi"), "{:?}", cf.roots_latex);
    let t = text::report(&m, &a);
    assert!(t.contains("Δ = (-9/50*pi + 1)*qbar^2"), "{t}");
    assert!(t.contains("[ 0   -9/50*pi + 1 ]"), "K_A keeps π: {t}");
    assert!(latex::report(&m, &a, true).contains("\\frac{9}{50} \\pi"));
    // π's rational in the kept Δ gives exactly the analysed Δ.
    let kept = a.pi.as_ref().expect("π kept");
    let v = kept.symbols.names().len() - 1;
    let pi = parse_rational(PI_DIGITS).unwrap();
    for (i, c) in kept.characteristic.coeffs().iter().enumerate() {
        assert_eq!(
            c.substitute(v, &pi).as_constant(),
            Some(a.numeric.as_ref().unwrap().coeff(i))
        );
    }
}

#[test]
fn the_numbers_are_those_of_pis_stated_rational() {
    let with_pi = model("-0.18*pi", "");
    let with_digits = model("-0.18*3.14159265358979323846", "");
    let (a, b) = (
        analyze(&with_pi, &AnalysisOptions::default()),
        analyze(&with_digits, &AnalysisOptions::default()),
    );
    assert_eq!(a.characteristic, b.characteristic);
    let (da, db) = (
        a.roots.as_ref().unwrap().divergence().unwrap(),
        b.roots.as_ref().unwrap().divergence().unwrap(),
    );
    assert_eq!((&da.root.lo, &da.root.hi), (&db.root.lo, &db.root.hi));
    assert!(da.root.lo < da.root.hi && (da.root.value - 0.6261997564).abs() < 1e-9);
    assert_eq!(a.roots, b.roots);
    // The report states the rational used for π.
    let pi = parse_rational(PI_DIGITS).unwrap();
    assert_eq!(
        pi,
        Q::new(314_159_265_358_979_323_846u128.into(), 10u128.pow(20).into())
    );
    let note = a
        .warnings
        .iter()
        .map(|w| w.to_string())
        .find(|w| w.contains('π'))
        .expect("a note on π");
    assert!(
        note.contains("π is the exact rational 3.14159265358979323846"),
        "{note}"
    );
    assert!(note.contains("keep it as the symbol pi"), "{note}");
    assert!(b.pi.is_none() && b.warnings.iter().all(|w| !w.to_string().contains('π')));
}

#[test]
fn printed_values_still_compare() {
    let m = model(
        "-0.18*pi",
        "[expected]\ndivergence = 0.6262\nreal_roots = [0.6262, 3.6752]\n",
    );
    let a = analyze(&m, &AnalysisOptions::default());
    assert_eq!(a.checks.len(), 2);
    assert!(a.checks.iter().all(|c| !c.status.is_disagreement()), "{:?}", a.checks);
    let m = model("-0.18*pi", "[expected]\ndivergence = 0.6252\n");
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(a.checks[0].status.is_disagreement());
}

#[test]
fn a_name_pi_still_means_that_name() {
    let src = "dofs = [\"a\"]\nparameters.pi = 3\nstiffness = [[\"pi - qbar\"]]\n";
    let m = parse_model(src, &LoadOptions::default()).unwrap();
    assert!(m.pi.is_none());
    let a = analyze(&m, &AnalysisOptions::default());
    assert_eq!(AnalysisReport::new(&m, &a).characteristic.text, "-qbar + 3");
    let src = "dofs = [\"a\"]\nfree = [\"pi\"]\nstiffness = [[\"pi - qbar\"]]\n";
    let m = parse_model(src, &LoadOptions::default()).unwrap();
    assert!(m.pi.is_none());
    assert_eq!(m.free_symbols(), ["pi"]);
}

#[test]
fn pi_beside_a_free_symbol_is_the_symbol_after_it() {
    let src = "dofs = [\"a\"]\nfree = [\"k\"]\nstiffness = [[\"k - pi*qbar\"]]\n";
    let m = parse_model(src, &LoadOptions::default()).unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert_eq!(m.free_symbols(), ["k"], "π is not a free symbol");
    let r = AnalysisReport::new(&m, &a);
    assert_eq!(r.characteristic.text, "-pi*qbar + k");
    assert_eq!(r.closed_form.characteristic.unwrap().roots, ["qbar = k/pi"]);
}

#[test]
fn dividing_by_pi_keeps_the_rational_delta() {
    // Division by π would scale the kept row by π: the display falls back to
    // the rational Δ, and the note says so.
    let src = "dofs = [\"a\"]\nstiffness = [[\"1 - qbar/pi\"]]\n";
    let m = parse_model(src, &LoadOptions::default()).unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    assert!(a.pi.is_none());
    let notes: Vec<String> = a.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        notes.iter().any(|w| w.contains("in every polynomial and root")),
        "{notes:?}"
    );
    assert!(!AnalysisReport::new(&m, &a).characteristic.text.contains("pi"));
}

#[test]
fn a_large_delta_keeps_pi_without_its_closed_form() {
    // Degree 4 in qbar: Δ keeps π, the closed form is the rational Δ's.
    let m = parse_model(
        "dofs = [\"a\", \"b\", \"c\", \"d\"]\nstiffness = [[\"1 - pi*qbar\", 0, 0, 0], [0, \"2 - qbar\", 0, 0], [0, 0, \"3 - qbar\", 0], [0, 0, 0, \"4 - qbar\"]]\n",
        &LoadOptions::default(),
    )
    .unwrap();
    let a = analyze(&m, &AnalysisOptions::default());
    let kept = a.pi.as_ref().expect("π kept in Δ");
    assert!(kept.closed_form.is_none());
    let r = AnalysisReport::new(&m, &a);
    assert!(r.characteristic.text.contains("pi"), "{}", r.characteristic.text);
    let cf = r.closed_form.characteristic.expect("the rational closed form");
    assert!(cf.roots.iter().any(|x| x == "qbar = 2"), "{:?}", cf.roots);
}

/// π in a control derivative (the book's C_Mδ = −0.18π): the response, the
/// lift numerator and its closed form keep π, the reversal is the one of π's
/// rational written out.
#[test]
fn output_numerators_and_their_closed_forms_keep_pi() {
    let src = |cm: &str| {
        format!(
            r#"
dofs = ["theta"]
structural = [[1]]
aerodynamic = [[1]]
[parameters]
e_c = 0.1
cl_delta = 0.8
cm_delta = "{cm}"
[inputs.delta]
rhs = ["qbar*(cl_delta + cm_delta/e_c)"]
[outputs.lift]
expr = "theta + cl_delta"
[outputs.twist]
expr = "theta"
[[crossover]]
outputs = ["lift", "twist"]
"#
        )
    };
    let m = parse_model(&src("-0.18*pi"), &LoadOptions::default()).expect("loads");
    let a = analyze(&m, &AnalysisOptions::default());
    let r = AnalysisReport::new(&m, &a);
    let lift = &r.outputs["lift"];
    assert_eq!(lift.text, "-9/5*pi*qbar + 4/5");
    assert_eq!(lift.numerator, ["4/5", "-9/5*pi"]);
    assert_eq!(r.responses["delta"]["theta"], ["0", "-9/5*pi + 4/5"]);
    assert_eq!(r.closed_form.outputs["lift"].roots, ["qbar = 4/9/pi"]);
    // lift − twist is the rigid lift times Δ: no π, but printed by the same symbols.
    assert_eq!(r.crossovers[0].text, "-4/5*qbar + 4/5");
    let t = text::report(&m, &a);
    assert!(t.contains("numerator N = -9/5*pi*qbar + 4/5"), "{t}");
    assert!(latex::report(&m, &a, false).contains("\\pi"));
    let digits = parse_model(&src("-0.18*3.14159265358979323846"), &LoadOptions::default()).expect("loads");
    let d = analyze(&digits, &AnalysisOptions::default());
    assert_eq!(
        a.outputs[0].numerator, d.outputs[0].numerator,
        "numbers come from π's rational"
    );
    assert_eq!(a.outputs[0].reversal, d.outputs[0].reversal);
    let reversal = a.outputs[0].reversal.as_ref().expect("a reversal");
    assert!((reversal.value - 4.0 / (9.0 * std::f64::consts::PI)).abs() < 1e-12);
}
