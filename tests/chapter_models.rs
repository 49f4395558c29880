//! The chapter's model sections and solvers beyond the matrix: assumed-mode
//! models (boundary conditions, exact integration, the upper-bound property),
//! springs at both ends of a continuous wing, fold loads, inverse flap design.

mod common;
use common::{aeropoly, stderr, stdout};

use aeropoly::algo::real_roots;
use aeropoly::domain::{Q, int, rat};
use aeropoly::model::{RootCondition, TipCondition, parse_model, read_assumed_modes};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::continuous::{certified_root, chain_polynomial, convergence, lowest_chain_root};
use aeropoly::physics::flap::{design_for_d_over_c, flap};
use aeropoly::physics::nonlinear::{CubicLaw, equilibria, folds};
use aeropoly::physics::rayleigh_ritz::{estimates, exact_qbar};
use proptest::prelude::*;

fn assumed(body: &str) -> Result<aeropoly::model::Model, String> {
    parse_model(&format!("title = \"t\"\n[assumed_modes]\n{body}"), &Default::default()).map_err(|e| e.to_string())
}

#[test]
fn assumed_modes_matrices_are_exact_integrals() {
    let m = assumed("shapes = [\"u\", \"u^2\"]\n").unwrap();
    let (ks, ka) = m.parts.clone().unwrap();
    let c = |x: &aeropoly::poly::MPoly| x.as_constant().unwrap();
    // ∫ fᵢ′fⱼ′: [[1, 1], [1, 4/3]]; ∫ fᵢfⱼ: [[1/3, 1/4], [1/4, 1/5]].
    assert_eq!(c(ks.get(0, 1)), int(1));
    assert_eq!(c(ks.get(1, 1)), rat(4, 3));
    assert_eq!(c(ka.get(0, 1)), rat(1, 4));
    assert_eq!(c(ka.get(1, 1)), rat(1, 5));
    // Weights and springs enter the integrals: GJ = 1 + u doubles ∫ at the tip.
    let m = assumed("shapes = [\"u\"]\nstiffness = \"1 + u\"\nlift = 2\n").unwrap();
    let (ks, ka) = m.parts.unwrap();
    assert_eq!((c(ks.get(0, 0)), c(ka.get(0, 0))), (rat(3, 2), rat(2, 3)));
    let m = assumed("shapes = [\"1\"]\nroot = \"spring\"\nstiffness_ratio = 4\n").unwrap();
    assert_eq!(c(m.parts.unwrap().0.get(0, 0)), int(4)); // f(0)²/β = K_T L/GJ
}

#[test]
fn assumed_modes_errors_are_located() {
    let e = assumed("shapes = [\"u\", \"1 + u\"]\n").unwrap_err();
    assert!(
        e.contains("shapes[2]") && e.contains("clamped root") && e.starts_with("3:"),
        "{e}"
    );
    let e = assumed("shapes = [\"u\", \"2*u\"]\n").unwrap_err();
    assert!(e.contains("linearly dependent"), "{e}");
    let e = assumed("shapes = [\"u*(1 - u)\", \"u\"]\ntip = \"clamped\"\n").unwrap_err();
    assert!(e.contains("shapes[2]") && e.contains("clamped tip"), "{e}");
    let e = assumed("shapes = [\"u + x\"]\n").unwrap_err();
    assert!(e.contains("assumed_modes.shapes[1]"), "{e}");
    let e = assumed("shapes = [\"u\"]\nbeta = 1\n").unwrap_err();
    assert!(e.contains("is for root = \"spring\""), "{e}");
    let e = assumed("shapes = []\n").unwrap_err();
    assert!(e.contains("from 1 to"), "{e}");
    let e = assumed("shapes = [\"u\"]\nstiffness = \"-1\"\n").unwrap_err();
    assert!(e.contains("positive"), "{e}");
    let e = parse_model(
        "dofs = [\"a\"]\nstiffness = [[1]]\n[assumed_modes]\nshapes = [\"u\"]\n",
        &Default::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("remove `dofs`"), "{e}");
    let o = aeropoly(&["assumed-modes", "--example", "two_segment"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no [assumed_modes]"));
}

#[test]
fn assumed_modes_command_reports_bounds_and_conditions() {
    let o = aeropoly(&["assumed-modes", "--example", "assumed_modes_one_shape"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(
        s.contains("2.5000000000") && s.contains("yes") && s.contains("2.467401100272"),
        "{s}"
    );
    assert!(s.contains("natural tip θ′(1) = 0: met"), "{s}");
    let o = aeropoly(&["analyze", "--example", "assumed_modes_polynomial"]);
    assert!(stdout(&o).contains("does not meet the natural tip condition"));
    // The analyze report compares the estimate with the continuous wing.
    let o = aeropoly(&["analyze", "--example", "assumed_modes_one_shape"]);
    assert!(
        stdout(&o).contains("q̄_D = 2.500000 (λL = 1.581139); the continuous wing has q̄_D = 2.467401"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn two_springs_reduce_to_the_one_spring_cases() {
    // A very stiff tip spring approaches the supported tip, a very soft one the free tip.
    let beta = rat(1, 4);
    let supported = certified_root(&beta, &TipCondition::Clamped, 40);
    let stiff = certified_root(
        &beta,
        &TipCondition::Spring {
            beta: rat(1, 1_000_000),
        },
        40,
    );
    assert!((q_to_f64(&stiff.0) - q_to_f64(&supported.0)).abs() < 1e-5);
    let free = certified_root(&beta, &TipCondition::Free, 40);
    let soft = certified_root(&beta, &TipCondition::Spring { beta: int(1_000_000) }, 40);
    assert!((q_to_f64(&soft.0) - q_to_f64(&free.0)).abs() < 1e-5);
    // Clamped root, tip spring = spring root, supported tip (symmetry).
    let a = certified_root(&int(0), &TipCondition::Spring { beta: beta.clone() }, 50);
    assert!((q_to_f64(&a.0) - q_to_f64(&supported.0)).abs() < 1e-11);
    // A very stiff pair: x₁ just below π (the second starting bracket).
    let near_pi = certified_root(&rat(1, 100_000), &TipCondition::Spring { beta: rat(1, 100_000) }, 50);
    let x = q_to_f64(&near_pi.0);
    assert!(x < std::f64::consts::PI && x > std::f64::consts::PI - 1e-4, "{x}");
}

#[test]
fn two_spring_chain_converges_and_matches_its_polynomial() {
    let root = RootCondition::Spring { beta: int(1) };
    let tip = TipCondition::Spring { beta: int(1) };
    let x = q_to_f64(&certified_root(&int(1), &tip, 60).0);
    let rows = convergence(&[50, 100, 200, 400], &root, &tip, 50);
    let last = rows.last().unwrap();
    assert!((last.lambda_l - x).abs() < 1e-5 && (last.richardson.unwrap().sqrt() - x).abs() < 1e-9);
    for n in [1, 2, 5, 9] {
        let p = chain_polynomial(n, &root, &tip);
        let r = real_roots(&p);
        assert_eq!(r.len(), n);
        let low = lowest_chain_root(n, &root, &tip, 50);
        assert!(low.lo < r[0].hi && r[0].lo <= low.hi);
    }
    let o = aeropoly(&["continuous", "--example", "continuous_two_springs"]);
    assert!(stdout(&o).contains("Direct: λL ∈ [1.3065423741"), "{}", stdout(&o));
    let bad = parse_model(
        "[continuous]\ntip = \"spring\"\ntip_beta = 1\ntip_stiffness_ratio = 1\n",
        &Default::default(),
    )
    .unwrap_err();
    assert!(bad.to_string().contains("not both"), "{bad}");
    let bad = parse_model("[continuous]\ntip = \"spring\"\n", &Default::default()).unwrap_err();
    assert!(bad.to_string().contains("tip_beta"), "{bad}");
}

#[test]
fn continuous_q_divergence_in_analyze() {
    let src = "[continuous]\nelements = 4\nlength = 10\nGJ = 1000\nchord = 2\ne = \"1/2\"\nlift_slope = 5\n";
    let dir = std::env::temp_dir().join(format!("aeropoly-chapter-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("wing.toml");
    std::fs::write(&path, src).unwrap();
    let o = aeropoly(&["analyze", path.to_str().unwrap()]);
    let s = stdout(&o);
    // q = 2 q̄: q_D = 2·π²/4 = 4.934802.
    assert!(s.contains("q_D = q̄_D·GJ/(c e c_lα L²) = 4.934802"), "{s}");
    let o = aeropoly(&["continuous", path.to_str().unwrap()]);
    assert!(stdout(&o).contains("= 4.934802"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn flap_design_inverts_flap_theory() {
    for k in 1..25 {
        let t = rat(k, 100);
        let d = design_for_d_over_c(&t, 40).unwrap();
        let back = flap(d.e).unwrap().centre_of_pressure;
        assert!((back - q_to_f64(&t)).abs() < 1e-9, "{k}: {back}");
        assert!(d.e_lo < d.e_hi && d.e_lo > int(0) && d.e_hi < int(1));
    }
    assert!(design_for_d_over_c(&int(0), 40).is_err() && design_for_d_over_c(&rat(3, 10), 40).is_err());
    let o = aeropoly(&["flap-design", "--d-over-c", "0.3"]);
    assert_eq!(o.status.code(), Some(2));
    let o = aeropoly(&["flap-design", "--reversal-ratio", "1", "--e-over-c", "0.1"]);
    assert!(stdout(&o).contains("E = 0.4898"), "{}", stdout(&o));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Rayleigh–Ritz with admissible polynomial shapes (any subset of uᵏ,
    /// optionally a root spring) never falls below the exact value, and adding
    /// shapes never raises the estimate (certified by the brackets).
    #[test]
    fn rayleigh_ritz_bounds_from_above(mask in 1u32..64, spring in any::<bool>(), beta in 1i64..16) {
        let start = if spring { 0 } else { 1 };
        let shapes: Vec<String> = (0..6).filter(|k| mask & (1 << k) != 0).map(|k| format!("\"u^{}\"", k + start)).collect();
        let root = if spring { format!("root = \"spring\"\nbeta = \"{beta}/8\"\n") } else { String::new() };
        let src = format!("[assumed_modes]\nshapes = [{}]\n{root}", shapes.join(", "));
        let m = read_assumed_modes(&src).unwrap().unwrap();
        let (_, hi) = exact_qbar(&m, 50).unwrap();
        let e = estimates(&m);
        let mut previous: Option<Q> = None;
        for r in &e {
            let low = r.lowest.as_ref().unwrap();
            prop_assert!(low.lo > hi || low.exact.as_ref().is_some_and(|x| *x > hi));
            if let Some(p) = &previous {
                prop_assert!(low.lo <= *p);
            }
            previous = Some(low.hi.clone());
        }
    }

    /// Just inside a fold load there are three equilibria, just outside one.
    #[test]
    fn fold_loads_separate_one_from_three_equilibria(q in 101i64..400) {
        let law = CubicLaw::aerodynamic_softening();
        let qbar = rat(q, 100);
        let f = folds(&law, &qbar);
        prop_assert_eq!(f.fold_loads.len(), 2);
        let p = &f.fold_loads[1];
        let eps = rat(1, 1_000_000);
        prop_assert_eq!(equilibria(&law, &qbar, &(&p.lo - &eps)).len(), 3);
        prop_assert_eq!(equilibria(&law, &qbar, &(&p.hi + &eps)).len(), 1);
    }
}

#[test]
fn equal_springs_table_spans_free_to_built_in() {
    let o = aeropoly(&[
        "continuous",
        "--example",
        "continuous_two_springs",
        "--equal-springs",
        "0.01,1,1e4",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let q: Vec<f64> = v["equal_springs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["qbar"].as_f64().unwrap())
        .collect();
    // Soft springs: a rigid wing on 2k, q̄_D ≈ 2kb/GJ; stiff: built in, π².
    assert!((q[0] - 0.02).abs() < 2e-4 && (q[1] - 1.707053).abs() < 1e-6);
    assert!((q[2] - std::f64::consts::PI.powi(2)).abs() < 2e-2 && q[2] < std::f64::consts::PI.powi(2));
    let bad = aeropoly(&[
        "continuous",
        "--example",
        "continuous_two_springs",
        "--equal-springs",
        "0",
    ]);
    assert_eq!(bad.status.code(), Some(2));
}
