//! `aeropoly sweep` and `aeropoly map`: the roots, divergence and reversal
//! of a model over a range of one free parameter, or the divergence over a
//! grid of two, computed in parallel (the sweep's report is
//! `aeropoly::report::physics::sweep`).

use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

use clap::ValueEnum;

use super::{InputError, load_source, parse_binding};
use aeropoly::analysis::sweep::{Sweeper, linspace};
use aeropoly::domain::{Q, parse_rational};
use aeropoly::model::Model;
use aeropoly::report::physics::sweep::SweepReport;

/// Parses `NAME=FROM..TO` with exact decimal or fraction ends.
pub fn parse_range(s: &str) -> Result<(String, Q, Q), String> {
    let (name, range) = s.split_once('=').ok_or_else(|| format!("`{s}` is not NAME=FROM..TO"))?;
    let (from, to) = range
        .split_once("..")
        .ok_or_else(|| format!("`{range}` is not a range FROM..TO"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("`{s}` has no name before `=`"));
    }
    let from = parse_rational(from).map_err(|e| e.to_string())?;
    let to = parse_rational(to).map_err(|e| e.to_string())?;
    Ok((name.to_string(), from, to))
}

/// The most points one run may ask for.
const MAX_POINTS: usize = 2_000_000;

/// Sweep output formats.
#[derive(Clone, Copy, ValueEnum)]
pub enum SweepFormat {
    /// One row per value, comma separated.
    Csv,
    /// JSON for programs.
    Json,
    /// An aligned table.
    Text,
}

/// Arguments of `sweep`.
#[derive(clap::Args)]
pub struct SweepArgs {
    /// The model file (TOML).
    #[arg(required_unless_present = "example", conflicts_with = "example")]
    pub file: Option<PathBuf>,
    /// Sweep a built-in example instead.
    #[arg(long, value_name = "NAME")]
    pub example: Option<String>,
    /// The free parameter and its range, e.g. `k=-2..1`.
    #[arg(long, value_name = "NAME=FROM..TO", value_parser = parse_range)]
    pub param: (String, Q, Q),
    /// Number of values, ends included.
    #[arg(long, default_value_t = 101)]
    pub steps: usize,
    /// Bind another free symbol to an exact value.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_binding)]
    pub set: Vec<(String, Q)>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    pub format: SweepFormat,
    /// Use the exact (certified) path at every point.
    #[arg(long)]
    pub exact: bool,
    /// The parameter is the tangent of an angle: also print atan in degrees.
    #[arg(long, value_name = "NAME")]
    pub angle_of: Option<String>,
    /// Time and size limits.
    #[command(flatten)]
    pub limits: super::guard::Limits,
}

/// Arguments of `map`.
#[derive(clap::Args)]
pub struct MapArgs {
    /// The model file (TOML).
    #[arg(required_unless_present = "example", conflicts_with = "example")]
    pub file: Option<PathBuf>,
    /// Map a built-in example instead.
    #[arg(long, value_name = "NAME")]
    pub example: Option<String>,
    /// The first free parameter and its range (columns).
    #[arg(long, value_name = "NAME=FROM..TO", value_parser = parse_range)]
    pub x: (String, Q, Q),
    /// The second free parameter and its range (rows).
    #[arg(long, value_name = "NAME=FROM..TO", value_parser = parse_range)]
    pub y: (String, Q, Q),
    /// Values of x, ends included.
    #[arg(long, default_value_t = 51)]
    pub steps: usize,
    /// Values of y (default: as many as x).
    #[arg(long, value_name = "N")]
    pub steps_y: Option<usize>,
    /// Bind another free symbol to an exact value.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_binding)]
    pub set: Vec<(String, Q)>,
    /// Use the exact (certified) path at every point.
    #[arg(long)]
    pub exact: bool,
    /// Time and size limits.
    #[command(flatten)]
    pub limits: super::guard::Limits,
}

/// Loads the model and checks that exactly `names` are left free; returns
/// the position of each name among the model's free symbols.
fn load(
    file: Option<&std::path::Path>,
    example: Option<&str>,
    set: &[(String, Q)],
    names: &[&str],
    limits: &super::guard::Limits,
) -> Result<(Model, Vec<usize>), InputError> {
    let options = limits.load_options(set.to_vec());
    let model = load_source(file, example, &options)?;
    let free = model.free_symbols();
    let mut pos = Vec::new();
    for n in names {
        match free.iter().position(|f| f == n) {
            Some(i) => pos.push(i),
            None => {
                return Err(InputError(format!(
                    "`{n}` is not a free symbol of the model (free: {}); declare it in `free = [...]`",
                    if free.is_empty() {
                        "none".to_string()
                    } else {
                        free.join(", ")
                    }
                )));
            }
        }
    }
    let others: Vec<&String> = free.iter().filter(|f| !names.contains(&f.as_str())).collect();
    if !others.is_empty() {
        let list: Vec<&str> = others.iter().map(|s| s.as_str()).collect();
        return Err(InputError(format!(
            "free symbols {} are not swept: bind them with --set NAME=VALUE",
            list.join(", ")
        )));
    }
    Ok((model, pos))
}

fn check_count(n: usize) -> Result<(), InputError> {
    if n == 0 || n > MAX_POINTS {
        return Err(InputError(format!(
            "the number of points must be between 1 and {MAX_POINTS} (got {n})"
        )));
    }
    Ok(())
}

fn opt(x: Option<f64>) -> String {
    x.map(|v| v.to_string()).unwrap_or_default()
}

/// Runs `sweep`, returning the table.
pub fn run(args: SweepArgs) -> Result<String, InputError> {
    let limits = args.limits.clone();
    limits.run(move || sweep(args))
}

fn sweep(args: SweepArgs) -> Result<String, InputError> {
    let started = Instant::now();
    let (name, from, to) = &args.param;
    check_count(args.steps)?;
    if let Some(a) = args.angle_of.as_deref().filter(|a| a != name) {
        return Err(InputError(format!(
            "--angle-of {}: the swept parameter is `{name}`; --angle-of names it or is left out",
            super::escape(a)
        )));
    }
    let (model, _) = load(
        args.file.as_deref(),
        args.example.as_deref(),
        &args.set,
        &[name],
        &args.limits,
    )?;
    let sweeper = Sweeper::new(&model, args.exact);
    let points: Vec<Vec<Q>> = linspace(from, to, args.steps).into_iter().map(|v| vec![v]).collect();
    let results = sweeper.run(&points);
    let elapsed_ms = started.elapsed().as_secs_f64() * 1e3;
    let angle = args.angle_of.as_deref() == Some(name.as_str());
    let report = SweepReport::new(name, (from, to), &results, sweeper.output_names(), angle, elapsed_ms);
    Ok(match args.format {
        SweepFormat::Csv => report.csv(),
        SweepFormat::Json => aeropoly::report::json::pretty(&report),
        SweepFormat::Text => report.text(&model.title, &model.variable),
    })
}

/// Runs `map`, returning CSV `x,y,divergence,path`.
pub fn run_map(args: MapArgs) -> Result<String, InputError> {
    let limits = args.limits.clone();
    limits.run(move || map(args))
}

fn map(args: MapArgs) -> Result<String, InputError> {
    let (xn, x0, x1) = &args.x;
    let (yn, y0, y1) = &args.y;
    if xn == yn {
        return Err(InputError(format!("--x and --y name the same parameter `{xn}`")));
    }
    let ny = args.steps_y.unwrap_or(args.steps);
    check_count(args.steps.saturating_mul(ny))?;
    let (model, pos) = load(
        args.file.as_deref(),
        args.example.as_deref(),
        &args.set,
        &[xn, yn],
        &args.limits,
    )?;
    let sweeper = Sweeper::new(&model, args.exact);
    let (xs, ys) = (linspace(x0, x1, args.steps), linspace(y0, y1, ny));
    let mut points = Vec::with_capacity(xs.len() * ys.len());
    for y in &ys {
        for x in &xs {
            let mut v = vec![Q::default(); 2];
            v[pos[0]] = x.clone();
            v[pos[1]] = y.clone();
            points.push(v);
        }
    }
    let results = sweeper.run(&points);
    let mut o = format!("{xn},{yn},divergence,path\n");
    for p in &results {
        let _ = writeln!(
            o,
            "{},{},{},{}",
            p.values[pos[0]],
            p.values[pos[1]],
            opt(p.divergence),
            if p.exact { "exact" } else { "fast" }
        );
    }
    Ok(o)
}
