//! `aeropoly assumed-modes`: an `[assumed_modes]` (Rayleigh–Ritz) model's
//! estimates with 1, 2, …, n shapes, their boundary conditions, and the exact
//! continuous value they bound from above.

use std::fmt::Write;

use serde_json::json;

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat, json_string, num};
use aeropoly::domain::{Q, format_rational};
use aeropoly::model::{TipCondition, read_assumed_modes};
use aeropoly::numeric::q_to_f64;
use aeropoly::physics::rayleigh_ritz::{estimates, exact_qbar};

/// Arguments of `assumed-modes`.
#[derive(clap::Args)]
pub struct AssumedModesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// Runs `assumed-modes`.
pub fn run(args: AssumedModesArgs) -> Result<String, InputError> {
    // Loading checks the whole file (and the shapes' boundary conditions).
    let model = args.model.load()?;
    let (origin, source) = super::read_source(args.model.file.as_deref(), args.model.example.as_deref())?;
    let spec = read_assumed_modes(&source)
        .map_err(|e| InputError(super::describe(&origin, &e)))?
        .ok_or_else(|| InputError("the model has no [assumed_modes] section".into()))?;
    let rows = estimates(&spec);
    let exact = exact_qbar(&spec, 64);
    let exact_mid = exact
        .as_ref()
        .map(|(lo, hi)| q_to_f64(&((lo + hi) / aeropoly::domain::int(2))));
    let natural = spec.natural_conditions();
    // Upper bound, certified: the estimate's bracket lies above the exact one.
    let above = |lo: &Q| exact.as_ref().map(|(_, hi)| lo > hi);
    let value = |r: &aeropoly::algo::RealRoot| q_to_f64(&r.midpoint());
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "shapes": spec.shapes.iter().zip(&natural).map(|((t, _), nc)| json!({
                "shape": t, "natural_root": nc.root, "natural_tip": nc.tip,
            })).collect::<Vec<_>>(),
            "estimates": rows.iter().map(|r| json!({
                "shapes": r.shapes,
                "characteristic": r.characteristic.to_text("qbar"),
                "qbar": r.lowest.as_ref().map(|x| num(value(x))),
                "qbar_bracket": r.lowest.as_ref().map(|x| [format_rational(&x.lo), format_rational(&x.hi)]),
                "above_exact": r.lowest.as_ref().and_then(|x| above(&x.lo)),
            })).collect::<Vec<_>>(),
            "exact_qbar": exact_mid.map(num),
            "exact_qbar_bracket": exact.as_ref().map(|(lo, hi)| [format_rational(lo), format_rational(hi)]),
        })),
        PhysFormat::Text => {
            let mut s = format!("{}\n", model.title);
            let _ = writeln!(
                s,
                "Rayleigh–Ritz (assumed modes), u = x/L, q̄ = q c e c_lα L²/GJ; K_S = ∫ GJ fᵢ′fⱼ′ (+ springs), K_A = ∫ c e c_lα fᵢfⱼ, exact.\n"
            );
            let _ = writeln!(
                s,
                "Shapes and boundary conditions (essential ones are required and met):"
            );
            for ((t, _), nc) in spec.shapes.iter().zip(&natural) {
                let mark = |b: Option<bool>| match b {
                    Some(true) => "met",
                    Some(false) => "not met",
                    None => "-",
                };
                let tip = match spec.tip {
                    TipCondition::Free => "θ′(1) = 0",
                    TipCondition::Clamped => "(clamped)",
                    TipCondition::Spring { .. } => "θ′(1) = −θ(1)/β",
                };
                let _ = writeln!(
                    s,
                    "  f = {t:<24} natural root θ′(0) = θ(0)/β: {:<8} natural tip {tip}: {}",
                    mark(nc.root),
                    mark(nc.tip)
                );
            }
            let _ = writeln!(
                s,
                "\n{:>6}  {:>16}  {:>12}  {:>12}  upper bound (certified)",
                "shapes", "q̄₁ estimate", "λL", "error"
            );
            for r in &rows {
                match &r.lowest {
                    Some(x) => {
                        let v = value(x);
                        let _ = writeln!(
                            s,
                            "{:>6}  {:>16.10}  {:>12.8}  {:>12}  {}",
                            r.shapes,
                            v,
                            v.sqrt(),
                            exact_mid
                                .map(|e| format!("{:.3e}", v - e))
                                .unwrap_or_else(|| "-".into()),
                            match above(&x.lo) {
                                Some(true) => "yes",
                                Some(false) => "no (check the shapes)",
                                None => "-",
                            }
                        );
                    }
                    None => {
                        let _ = writeln!(s, "{:>6}  no positive root", r.shapes);
                    }
                }
            }
            match (&exact, exact_mid) {
                (Some((lo, hi)), Some(m)) => {
                    let _ = writeln!(
                        s,
                        "\nContinuous wing (exact): q̄_D = {m:.12}, λL = {:.12} (bracket [{:.15}, {:.15}], certified)",
                        m.sqrt(),
                        q_to_f64(lo),
                        q_to_f64(hi)
                    );
                }
                _ => {
                    let _ = writeln!(
                        s,
                        "\nNon-uniform stiffness or lift: no closed-form continuous value to compare with."
                    );
                }
            }
            s
        }
    })
}
