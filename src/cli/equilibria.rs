//! `aeropoly equilibria`: equilibria of the cubic one-dof law
//! P̄ = (1 − q̄)θ + (κ + σq̄)θ³ with their stability, the bifurcation, the
//! tangent-stiffness zeros and fold loads with the stability of each branch,
//! and (`--plot FILE`) the equilibrium curves P̄(θ) as SVG.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{PhysFormat, json_string, num};
use aeropoly::domain::{Q, format_rational, int, parse_rational};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::nonlinear::{CubicLaw, Folds, Stability, equilibria, folds, load_at, post_buckled_branch};
use aeropoly::plot::svg::{Chart, Markers, Series, Shape, Stroke};

/// Arguments of `equilibria`.
#[derive(clap::Args)]
pub struct EquilibriaArgs {
    /// q̄ (exact decimal or fraction).
    #[arg(long, value_parser = parse_rational)]
    qbar: Q,
    /// The load P̄ (exact decimal or fraction).
    #[arg(long, default_value = "0", value_parser = parse_rational)]
    load: Q,
    /// Aerodynamic cubic coefficient σ (16/3: lift C_Lα(θ − 16/3 θ³)).
    #[arg(long, default_value = "16/3", value_parser = parse_rational)]
    sigma: Q,
    /// Structural cubic coefficient κ = K_T1/K_T (> 0 hardening, < 0 softening).
    #[arg(long, default_value = "0", value_parser = parse_rational)]
    kappa: Q,
    /// Write the equilibrium curves P̄(θ) (stable solid, unstable dashed, folds marked) to this SVG file.
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
    /// The q̄ values of the plotted curves (default 0, 0.5, 1, 1.5 and --qbar).
    #[arg(long, value_delimiter = ',', value_parser = parse_rational)]
    plot_qbar: Vec<Q>,
    /// The plotted θ range is −X..X.
    #[arg(long, default_value_t = 0.3)]
    theta_max: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

fn name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Unstable => "unstable",
        Stability::Neutral => "neutral",
    }
}

/// Runs `equilibria`.
pub fn run(args: EquilibriaArgs) -> Result<String, InputError> {
    let law = CubicLaw {
        kappa: args.kappa.clone(),
        sigma: args.sigma.clone(),
    };
    let poly = law.polynomial(&args.qbar, &args.load);
    if poly.degree().is_none_or(|d| d == 0) {
        return Err(InputError(
            "the law degenerates to a constant at this q̄: no isolated equilibria".into(),
        ));
    }
    let eq = equilibria(&law, &args.qbar, &args.load);
    let qf = q_to_f64(&args.qbar);
    let branch = post_buckled_branch(&law, qf);
    let fold = folds(&law, &args.qbar);
    if let Some(path) = &args.plot {
        if !(args.theta_max.is_finite() && args.theta_max > 0.0 && args.theta_max <= 100.0) {
            return Err(InputError("--theta-max must be in (0, 100]".into()));
        }
        if args.plot_qbar.len() > 12 {
            return Err(InputError("--plot-qbar: at most 12 curves".into()));
        }
        let mut values = if args.plot_qbar.is_empty() {
            vec![int(0), aeropoly::domain::rat(1, 2), int(1), aeropoly::domain::rat(3, 2)]
        } else {
            args.plot_qbar.clone()
        };
        if !values.contains(&args.qbar) {
            values.push(args.qbar.clone());
        }
        let svg = chart(&law, &values, args.theta_max).to_svg();
        std::fs::write(path, svg).map_err(|e| InputError(format!("{}: cannot write the plot: {e}", path.display())))?;
    }
    let bracket = |r: &aeropoly::algo::RealRoot| [format_rational(&r.lo), format_rational(&r.hi)];
    let mid = |r: &aeropoly::algo::RealRoot| q_to_f64(&r.midpoint());
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "law": format!("({})*theta + ({})*theta^3 = P", format_rational(&(int(1) - &args.qbar)), format_rational(&(&args.kappa + &args.sigma * &args.qbar))),
            "equilibria": eq.iter().map(|e| json!({
                "theta": num(e.value),
                "lo": format_rational(&e.theta.lo), "hi": format_rational(&e.theta.hi),
                "dP_dtheta": num(e.tangent_stiffness),
                "stability": name(e.stability),
            })).collect::<Vec<_>>(),
            "bifurcation_qbar": 1,
            "unloaded_branch": branch.map(num),
            "tangent_stiffness": fold.tangent.to_text("theta"),
            "tangent_zeros": fold.tangent_zeros.iter().map(|r| json!({"theta": num(mid(r)), "bracket": bracket(r)})).collect::<Vec<_>>(),
            "fold_polynomial": fold.fold_polynomial.to_text("P"),
            "fold_loads": fold.fold_loads.iter().map(|r| json!({"load": num(mid(r)), "bracket": bracket(r)})).collect::<Vec<_>>(),
            "branches": fold.branches.iter().map(|b| json!({
                "theta_from": b.from.as_ref().map(|r| num(mid(r))),
                "theta_to": b.to.as_ref().map(|r| num(mid(r))),
                "stability": name(b.stability),
            })).collect::<Vec<_>>(),
        })),
        PhysFormat::Text => {
            let mut s = format!(
                "P̄ = (1 − q̄)θ + (κ + σq̄)θ³ with κ = {}, σ = {}; q̄ = {}, P̄ = {}\n",
                format_rational(&args.kappa),
                format_rational(&args.sigma),
                format_rational(&args.qbar),
                format_rational(&args.load)
            );
            let _ = writeln!(s, "f(θ) = {} = 0\n", poly.to_text("theta"));
            let _ = writeln!(s, "{:>14}  {:>14}  stability (sign of dP̄/dθ, certified)", "θ", "dP̄/dθ");
            for e in &eq {
                let _ = writeln!(
                    s,
                    "{:>14.8}  {:>14.6}  {}",
                    e.value,
                    e.tangent_stiffness,
                    name(e.stability)
                );
            }
            let _ = writeln!(
                s,
                "\nBifurcation at q̄ = 1 (pitchfork of the unloaded law): θ = 0 is stable below, unstable above{}.",
                match branch {
                    Some(t) => format!("; here the unloaded branches are θ = ±{t:.6}"),
                    None => String::new(),
                }
            );
            fold_text(&mut s, &fold);
            if let Some(p) = &args.plot {
                let _ = writeln!(s, "\nEquilibrium curves P̄(θ) written to {}", p.display());
            }
            s
        }
    })
}

fn fold_text(s: &mut String, fold: &Folds) {
    let mid = |r: &aeropoly::algo::RealRoot| q_to_f64(&r.midpoint());
    let _ = writeln!(s, "\nTangent stiffness dP̄/dθ = {}", fold.tangent.to_text("theta"));
    if fold.tangent_zeros.is_empty() {
        let _ = writeln!(s, "  never zero: one equilibrium for every load, no folds");
    }
    for r in &fold.tangent_zeros {
        let _ = writeln!(
            s,
            "  zero at θ = {:.10}  (certified in [{}, {}])",
            mid(r),
            format_rational(&r.lo),
            format_rational(&r.hi)
        );
    }
    if !fold.fold_loads.is_empty() {
        let _ = writeln!(
            s,
            "Fold loads (two equilibria merge and vanish): roots of {} = 0",
            fold.fold_polynomial.to_text("P")
        );
        for r in &fold.fold_loads {
            let _ = writeln!(
                s,
                "  P̄ = {:.10}  (certified in [{}, {}])",
                mid(r),
                format_rational(&r.lo),
                format_rational(&r.hi)
            );
        }
    }
    let _ = writeln!(s, "Branches of P̄(θ):");
    for b in &fold.branches {
        let end = |r: &Option<aeropoly::algo::RealRoot>, inf: &str| {
            r.as_ref()
                .map(|r| format!("{:.6}", mid(r)))
                .unwrap_or_else(|| inf.to_string())
        };
        let _ = writeln!(
            s,
            "  θ in ({}, {}): {}",
            end(&b.from, "−∞"),
            end(&b.to, "+∞"),
            name(b.stability)
        );
    }
}

/// The equilibrium curves P̄(θ) for each q̄: stable pieces solid, unstable
/// dashed (split at the certified tangent zeros), fold points marked.
fn chart(law: &CubicLaw, qbars: &[Q], theta_max: f64) -> Chart {
    const COLORS: [&str; 6] = ["#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e", "#8c564b"];
    let steps = 400;
    let mut series = Vec::new();
    let mut fold_points = Vec::new();
    let mut y_abs: f64 = 0.0;
    for (k, q) in qbars.iter().enumerate() {
        let qf = q_to_f64(q);
        let f = folds(law, q);
        let color = COLORS[k % COLORS.len()];
        let cuts: Vec<f64> = f.tangent_zeros.iter().map(|r| q_to_f64(&r.midpoint())).collect();
        // One legend entry per q̄ and stability; the pieces are the branches.
        let mut stable_pieces = Vec::new();
        let mut unstable_pieces = Vec::new();
        for b in &f.branches {
            let lo = b
                .from
                .as_ref()
                .map_or(-theta_max, |r| q_to_f64(&r.midpoint()).max(-theta_max));
            let hi =
                b.to.as_ref()
                    .map_or(theta_max, |r| q_to_f64(&r.midpoint()).min(theta_max));
            if lo >= hi {
                continue;
            }
            let n = ((hi - lo) / (2.0 * theta_max) * steps as f64).ceil().max(2.0) as usize;
            let pts: Vec<(f64, f64)> = (0..=n)
                .map(|i| {
                    let t = lo + (hi - lo) * i as f64 / n as f64;
                    (t, load_at(law, qf, t))
                })
                .collect();
            y_abs = pts.iter().fold(y_abs, |m, p| m.max(p.1.abs()));
            if b.stability == Stability::Stable {
                stable_pieces.push(pts);
            } else {
                unstable_pieces.push(pts);
            }
        }
        let label = format!("q̄ = {}", format_rational(q));
        if !stable_pieces.is_empty() {
            series.push(Series {
                label: format!("{label}, stable"),
                stroke: Stroke::solid(color, 2.0),
                pieces: stable_pieces,
            });
        }
        if !unstable_pieces.is_empty() {
            series.push(Series {
                label: format!("{label}, unstable"),
                stroke: Stroke::dashed(color, 2.0),
                pieces: unstable_pieces,
            });
        }
        for t in cuts.iter().filter(|t| t.abs() <= theta_max) {
            fold_points.push((*t, load_at(law, qf, *t)));
        }
    }
    let y = if y_abs > 0.0 { 1.05 * y_abs } else { 1.0 };
    Chart {
        title: "Equilibrium curves P̄(θ) = (1 − q̄)θ + (κ + σq̄)θ³".into(),
        subtitle: format!(
            "κ = {}, σ = {}; solid stable (dP̄/dθ > 0), dashed unstable; folds where dP̄/dθ = 0",
            format_rational(&law.kappa),
            format_rational(&law.sigma)
        ),
        x_label: "θ (rad)".into(),
        y_label: "P̄ = Pd/K_T".into(),
        x_range: (-theta_max, theta_max),
        y_range: (-y, y),
        hlines: vec![(0.0, Stroke::solid("#999999", 1.0))],
        series,
        markers: vec![Markers {
            label: "folds (dP̄/dθ = 0)".into(),
            shape: Shape::Diamond,
            color: "#000000".into(),
            size: 5.0,
            points: fold_points,
        }],
        ..Default::default()
    }
}
