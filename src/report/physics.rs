//! The "physical results" section of the report, for models with
//! `[reference]`, `[continuous]` or a mass matrix: roots as dynamic pressures,
//! speeds and match points, the continuous wing's exact value next to its
//! chain's, and the natural frequencies at q̄ = 0.

use std::fmt::Write;

use serde_json::{Value, json};

use crate::analysis::{Analysis, CertifiedRoot};
use crate::domain::{Q, int};
use crate::model::Model;
use crate::numeric::q_to_f64;
use crate::physics::continuous::analytic_qbar;
use crate::physics::dimensional::{DimensionalRoot, dimensional, flight_condition};
use crate::physics::frequencies::{frequency_polynomial, squared_frequencies};
use crate::physics::rayleigh_ritz::exact_qbar;
use crate::poly::UPoly;

/// The divergence and reversal roots: (what, q̄), named as every
/// subcommand names them (`divergence`, ``reversal of `lift` ``).
pub fn critical(a: &Analysis) -> Vec<(String, f64)> {
    a.critical_pressures()
        .into_iter()
        .map(|(name, q)| {
            (
                name.map_or("divergence".to_string(), |n| format!("reversal of `{n}`")),
                q,
            )
        })
        .collect()
}

/// One root in physical units, in the JSON shape shared by `analyze` and
/// `matchpoint`: `what`, `qbar`, `q`, `eas`, `speed_incompressible`,
/// `mach_incompressible` (null without an altitude) and `match_point`
/// (`mach`, `speed`, `q`, `beyond_prandtl_glauert`).
pub fn dimensional_json(what: &str, d: &DimensionalRoot) -> Value {
    let f = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    json!({
        "what": what,
        "qbar": f(d.qbar),
        "q": f(d.q),
        "eas": f(d.eas),
        "speed_incompressible": d.at_altitude.map(|(v, _)| f(v)),
        "mach_incompressible": d.at_altitude.map(|(_, m)| f(m)),
        "match_point": d.match_point.map(|m| json!({
            "mach": f(m.mach), "speed": f(m.speed), "q": f(m.pressure),
            "beyond_prandtl_glauert": m.beyond_prandtl_glauert,
        })),
    })
}

struct Physical {
    dimensional: Vec<(String, DimensionalRoot)>,
    condition_error: Option<String>,
    continuous: Option<(usize, f64, f64, Option<f64>)>,
    /// det(K(0) − ω²M) in ω² and its certified roots.
    omega2_at_zero: Option<(UPoly<Q>, Vec<CertifiedRoot>)>,
    /// (shapes, Rayleigh–Ritz q̄_D, exact continuous q̄_D if uniform).
    assumed_modes: Option<(usize, f64, Option<f64>)>,
}

fn compute(model: &Model, a: &Analysis) -> Option<Physical> {
    if model.reference.is_none() && model.continuous.is_none() && model.mass.is_none() && model.assumed_modes.is_none()
    {
        return None;
    }
    let mut p = Physical {
        dimensional: Vec::new(),
        condition_error: None,
        continuous: None,
        omega2_at_zero: None,
        assumed_modes: None,
    };
    if let Some(r) = &model.reference {
        let fc = flight_condition(r).unwrap_or_else(|e| {
            p.condition_error = Some(e);
            None
        });
        p.dimensional = critical(a)
            .into_iter()
            .map(|(w, q)| (w, dimensional(q, r, fc.as_ref())))
            .collect();
    }
    if let Some(c) = &model.continuous
        && let Some(r) = &a.roots
        && let Ok(d) = r.divergence()
    {
        p.continuous = Some((
            c.elements,
            d.root.value,
            analytic_qbar(&c.root, &c.tip),
            c.qbar_to_q().map(|k| q_to_f64(&k)),
        ));
    }
    if let Some(am) = &model.assumed_modes
        && let Some(r) = &a.roots
        && let Ok(d) = r.divergence()
    {
        let exact = exact_qbar(am, 53).map(|(lo, hi)| q_to_f64(&((lo + hi) / int(2))));
        p.assumed_modes = Some((am.shapes.len(), d.root.value, exact));
    }
    if let Some(m) = &model.mass
        && model.free_symbols().is_empty()
    {
        let w = model.symbols.names().len();
        p.omega2_at_zero = frequency_polynomial(&model.stiffness, m, w).and_then(|f| {
            let at_zero = f.substitute(0, &int(0)).to_rational_upoly(w)?;
            let roots = squared_frequencies(&f, w, &int(0))?;
            Some((at_zero, roots.iter().map(CertifiedRoot::from_real).collect()))
        });
    }
    Some(p)
}

/// The text section, empty for a model without physical data.
pub fn text(model: &Model, a: &Analysis) -> String {
    let Some(p) = compute(model, a) else {
        return String::new();
    };
    let mut s = String::from("\nPhysical results:\n");
    if let Some(r) = &model.reference {
        let (pu, vu) = (r.units.pressure(), r.units.speed());
        if let Some(e) = &p.condition_error {
            let _ = writeln!(s, "  warning: {e}");
        }
        for (w, d) in &p.dimensional {
            let _ = write!(s, "  {w}: q = {:.2} {pu}, EAS = {:.1} {vu}", d.q, d.eas);
            if let Some((v, m)) = d.at_altitude {
                let _ = write!(s, "; incompressible V = {v:.1} {vu}, M = {m:.3}");
            }
            s.push('\n');
            if let Some(mp) = d.match_point {
                let _ = writeln!(
                    s,
                    "    Prandtl–Glauert match point: M = {:.4}, V = {:.1} {vu}{}",
                    mp.mach,
                    mp.speed,
                    if mp.beyond_prandtl_glauert {
                        " (warning: above M 0.8, the correction is not trustworthy)"
                    } else {
                        ""
                    }
                );
            }
        }
        s.push_str("  (table over altitude: `aeropoly matchpoint`)\n");
    }
    if let Some((n, chain, exact, to_q)) = p.continuous {
        let _ = writeln!(
            s,
            "  continuous wing: this is its {n}-segment chain, q̄_D = {chain:.6} (λL = {:.6}); the continuous wing has q̄_D = {exact:.6} (λL = {:.6}), chain error {:.2} % (convergence: `aeropoly continuous`)",
            chain.sqrt(),
            exact.sqrt(),
            100.0 * (chain - exact) / exact
        );
        if let Some(k) = to_q {
            let _ = writeln!(
                s,
                "  divergence dynamic pressure q_D = q̄_D·GJ/(c e c_lα L²) = {:.6} (continuous wing; chain {:.6})",
                k * exact,
                k * chain
            );
        }
    }
    if let Some((n, estimate, exact)) = p.assumed_modes {
        let _ = match exact {
            Some(e) => writeln!(
                s,
                "  assumed modes: with {n} shape(s) q̄_D = {estimate:.6} (λL = {:.6}); the continuous wing has q̄_D = {e:.6} (λL = {:.6}), estimate {:+.3} % (an upper bound; per number of shapes: `aeropoly assumed-modes`)",
                estimate.sqrt(),
                e.sqrt(),
                100.0 * (estimate - e) / e
            ),
            None => writeln!(
                s,
                "  assumed modes: with {n} shape(s) q̄_D = {estimate:.6}, an upper bound on the wing's (non-uniform: no closed form to compare with)"
            ),
        };
    }
    if let Some((_, w2)) = &p.omega2_at_zero {
        let list: Vec<String> = w2.iter().map(super::format::root_text).collect();
        let _ = writeln!(
            s,
            "  squared natural frequencies at q̄ = 0: {} (ω(q̄): `aeropoly frequencies`)",
            list.join(", ")
        );
    }
    s
}

/// The JSON section, `None` for a model without physical data.
pub fn json(model: &Model, a: &Analysis) -> Option<Value> {
    let p = compute(model, a)?;
    let f = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    Some(json!({
        "roots": p.dimensional.iter().map(|(w, d)| dimensional_json(w, d)).collect::<Vec<_>>(),
        "units": model.reference.as_ref().map(|r| r.units.pressure()),
        "continuous": p.continuous.map(|(n, chain, exact, to_q)| json!({
            "elements": n, "chain_qbar": f(chain), "continuous_qbar": f(exact),
            "q_divergence": to_q.map(|k| f(k * exact)), "chain_q_divergence": to_q.map(|k| f(k * chain)),
        })),
        "assumed_modes": p.assumed_modes.map(|(n, estimate, exact)| json!({
            "shapes": n, "estimate_qbar": f(estimate), "continuous_qbar": exact.map(f),
        })),
        "omega2_at_zero": p.omega2_at_zero.as_ref().map(|(_, rs)| super::roots_json(rs)),
        "omega2_polynomial": p.omega2_at_zero.as_ref().map(|(f, _)| super::coefficient_strings(&super::param(f), &Default::default())),
    }))
}
