//! `aeropoly equilibria`: equilibria of the cubic one-dof law
//! P̄ = (1 − q̄)θ + (κ + σq̄)θ³ with their stability, the bifurcation, the
//! tangent-stiffness zeros and fold loads with the stability of each branch
//! (the report is `aeropoly::report::physics::equilibria`), and
//! (`--plot FILE`) the equilibrium curves P̄(θ) as SVG.

use std::fmt::Write;

use super::InputError;
use super::guard::Timeout;
use super::model_args::PhysFormat;
use aeropoly::domain::{Q, format_rational, int, parse_rational};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::nonlinear::{CubicLaw, Stability, folds, load_at};
use aeropoly::plot::svg::{Chart, Markers, Series, Shape, Stroke};
use aeropoly::report::json::pretty;
use aeropoly::report::physics::equilibria::EquilibriaReport;

/// Arguments of `equilibria`.
#[derive(clap::Args)]
pub struct EquilibriaArgs {
    /// q̄ (exact decimal or fraction).
    #[arg(long, value_parser = parse_rational, allow_hyphen_values = true)]
    qbar: Q,
    /// The load P̄ (exact decimal or fraction).
    #[arg(long, default_value = "0", value_parser = parse_rational, allow_hyphen_values = true)]
    load: Q,
    /// Aerodynamic cubic coefficient σ (16/3: lift C_Lα(θ − 16/3 θ³)).
    #[arg(long, default_value = "16/3", value_parser = parse_rational, allow_hyphen_values = true)]
    sigma: Q,
    /// Structural cubic coefficient κ = K_T1/K_T (> 0 hardening, < 0 softening).
    #[arg(long, default_value = "0", value_parser = parse_rational, allow_hyphen_values = true)]
    kappa: Q,
    /// Write the equilibrium curves P̄(θ) (stable solid, unstable dashed, folds marked) to this SVG file.
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
    /// The q̄ values of the plotted curves (default 0, 0.5, 1, 1.5 and --qbar).
    #[arg(long, value_delimiter = ',', value_parser = parse_rational, allow_hyphen_values = true)]
    plot_qbar: Vec<Q>,
    /// The plotted θ range is −X..X.
    #[arg(long, default_value_t = 0.3)]
    theta_max: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
    /// Time limit.
    #[command(flatten)]
    timeout: Timeout,
}

/// Runs `equilibria`.
pub fn run(args: EquilibriaArgs) -> Result<String, InputError> {
    let timeout = args.timeout.clone();
    timeout.run(move || equilibria_report(args))
}

fn equilibria_report(args: EquilibriaArgs) -> Result<String, InputError> {
    let law = CubicLaw {
        kappa: args.kappa.clone(),
        sigma: args.sigma.clone(),
    };
    let report = EquilibriaReport::new(&law, &args.qbar, &args.load)?;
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
        let drawn = chart(&law, &values, args.theta_max);
        if !drawn.all_finite() {
            return Err(InputError(format!(
                "--plot {}: the curves P̄(θ) have values beyond the f64 range (NaN or ∞ coordinates): choose smaller coefficients or --theta-max",
                path.display()
            )));
        }
        let svg = drawn.to_svg();
        std::fs::write(path, svg).map_err(|e| InputError(format!("{}: cannot write the plot: {e}", path.display())))?;
    }
    Ok(match args.format {
        PhysFormat::Json => pretty(&report),
        PhysFormat::Text => {
            let mut s = report.text(&law, &args.qbar, &args.load);
            if let Some(p) = &args.plot {
                let _ = writeln!(s, "\nEquilibrium curves P̄(θ) written to {}", p.display());
            }
            s
        }
    })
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
