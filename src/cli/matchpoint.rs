//! `aeropoly matchpoint`: divergence and reversal roots in physical units, the
//! compressibility match point at the model's altitude and over altitude.

use std::fmt::Write;

use serde_json::{Value, json};

use super::InputError;
use super::model_args::{ModelArgs, PhysFormat, json_string, num};
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::{Reference, Units};
use aeropoly::physics::atmosphere::{CEILING, FT, isa};
use aeropoly::physics::dimensional::{DimensionalRoot, FlightCondition, dimensional, flight_condition};
use aeropoly::physics::matchpoint::PG_LIMIT;

/// Arguments of `matchpoint`.
#[derive(clap::Args)]
pub struct MatchpointArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitudes for the table (ft for psf models, m for Pa); default 0 to 20 km.
    #[arg(long, value_delimiter = ',')]
    altitudes: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = PhysFormat::Text)]
    format: PhysFormat,
}

/// The critical roots of a model: (what, q̄), named as in `analyze`.
fn critical_roots(model: &aeropoly::model::Model) -> Vec<(String, f64)> {
    aeropoly::report::physics::critical(&analyze(model, &AnalysisOptions::default()))
}

fn root_json(what: &str, d: &DimensionalRoot) -> Value {
    aeropoly::report::physics::dimensional_json(what, d)
}

/// Runs `matchpoint`.
pub fn run(args: MatchpointArgs) -> Result<String, InputError> {
    let model = args.model.load()?;
    let Some(reference) = model.reference.clone() else {
        return Err(InputError(
            "the model has no [reference] section (qbar_to_q, units, altitude): nothing to convert".into(),
        ));
    };
    let fc = flight_condition(&reference).map_err(InputError)?;
    let roots = critical_roots(&model);
    if roots.is_empty() {
        return Err(InputError("the model has no divergence or reversal root".into()));
    }
    let dims: Vec<(String, DimensionalRoot)> = roots
        .iter()
        .map(|(w, q)| (w.clone(), dimensional(*q, &reference, fc.as_ref())))
        .collect();
    let table = altitude_table(&reference, &roots, &args.altitudes)?;
    Ok(match args.format {
        PhysFormat::Json => json_string(&json!({
            "units": reference.units.pressure(),
            "qbar_to_q": num(aeropoly::numeric::q_to_f64(&reference.qbar_to_q)),
            "flight_condition": fc.map(|c| json!({
                "altitude": num(c.altitude), "density": num(c.density), "speed_of_sound": num(c.speed_of_sound)
            })),
            "roots": dims.iter().map(|(w, d)| root_json(w, d)).collect::<Vec<_>>(),
            "altitude_table": table.iter().map(|(h, rows)| json!({
                "altitude": num(*h),
                "roots": rows.iter().map(|(w, d)| root_json(w, d)).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })),
        PhysFormat::Text => text(&model.title, &reference, fc.as_ref(), &dims, &table),
    })
}

type AltitudeRows = Vec<(f64, Vec<(String, DimensionalRoot)>)>;

fn altitude_table(r: &Reference, roots: &[(String, f64)], given: &[f64]) -> Result<AltitudeRows, InputError> {
    let alts: Vec<f64> = if given.is_empty() {
        let (step, top) = match r.units {
            Units::Us => (5000.0, (CEILING / FT / 5000.0).floor() * 5000.0),
            Units::Si => (2000.0, CEILING),
        };
        (0..=((top / step) as usize)).map(|i| i as f64 * step).collect()
    } else {
        given.to_vec()
    };
    alts.into_iter()
        .map(|h| {
            let a = isa(match r.units {
                Units::Us => h * FT,
                Units::Si => h,
            })
            .map_err(|e| InputError(e.to_string()))?;
            let fc = match r.units {
                Units::Us => FlightCondition {
                    altitude: h,
                    density: a.density_slug_ft3(),
                    speed_of_sound: a.speed_of_sound_ft_s(),
                },
                Units::Si => FlightCondition {
                    altitude: h,
                    density: a.density,
                    speed_of_sound: a.speed_of_sound,
                },
            };
            Ok((
                h,
                roots
                    .iter()
                    .map(|(w, q)| (w.clone(), dimensional(*q, r, Some(&fc))))
                    .collect(),
            ))
        })
        .collect()
}

fn text(
    title: &str,
    r: &Reference,
    fc: Option<&FlightCondition>,
    dims: &[(String, DimensionalRoot)],
    table: &AltitudeRows,
) -> String {
    let (pu, vu, lu, du) = (r.units.pressure(), r.units.speed(), r.units.length(), r.units.density());
    let mut s = format!("{title}\n");
    let _ = writeln!(s, "q = q̄ · {} {pu}", aeropoly::domain::format_rational(&r.qbar_to_q));
    let _ = writeln!(
        s,
        "Compressibility: Prandtl–Glauert C_Lα = C_Lα0/√(1 − M²), so q_crit(M) = q_crit0 √(1 − M²);\n\
         match point where q_crit(M) = ½ρa²M² (reversal assumed ∝ 1/C_Lα like divergence)."
    );
    match fc {
        Some(c) => {
            let _ = writeln!(
                s,
                "Flight condition: altitude {} {lu}, ρ = {:.4e} {du}, a = {:.1} {vu}\n",
                c.altitude, c.density, c.speed_of_sound
            );
        }
        None => s.push_str("No altitude: only dynamic pressures and equivalent airspeeds.\n\n"),
    }
    let mut warn = false;
    for (w, d) in dims {
        let _ = writeln!(
            s,
            "{w}: q̄ = {:.6}, q = {:.2} {pu}, EAS = {:.1} {vu}",
            d.qbar, d.q, d.eas
        );
        if let Some((v, m)) = d.at_altitude {
            let _ = writeln!(s, "  incompressible: V = {v:.1} {vu}, M = {m:.4}");
        }
        if let Some(m) = d.match_point {
            let _ = writeln!(
                s,
                "  compressible match point: M = {:.4}, V = {:.1} {vu}, q = {:.2} {pu}{}",
                m.mach,
                m.speed,
                m.pressure,
                if m.beyond_prandtl_glauert { "  (!)" } else { "" }
            );
            warn |= m.beyond_prandtl_glauert;
        }
    }
    let _ = writeln!(s, "\nMatch point over altitude (standard atmosphere):");
    let _ = write!(s, "{:>10}", format!("h [{lu}]"));
    for (w, _) in dims {
        let _ = write!(s, "  {:>26}", format!("{w}: M, V [{vu}]"));
    }
    s.push('\n');
    for (h, rows) in table {
        let _ = write!(s, "{h:>10.0}");
        for (_, d) in rows {
            match d.match_point {
                Some(m) => {
                    let cell = format!(
                        "{:.4}, {:.1}{}",
                        m.mach,
                        m.speed,
                        if m.beyond_prandtl_glauert { " (!)" } else { "" }
                    );
                    warn |= m.beyond_prandtl_glauert;
                    let _ = write!(s, "  {cell:>26}");
                }
                None => {
                    let _ = write!(s, "  {:>26}", "-");
                }
            }
        }
        s.push('\n');
    }
    if warn {
        let _ = writeln!(
            s,
            "\n(!) warning: match point above M = {PG_LIMIT}: the Prandtl–Glauert correction is not trustworthy there (transonic flow)."
        );
    }
    s
}
