//! The `aeropoly` command line. Only this layer reads files, parses flags
//! and chooses output formats; it turns library errors into messages and
//! exit statuses (0 success, 2 bad input, 1 internal error).

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};

use aeropoly::analysis::{AnalysisOptions, Normalization, analyze};
use aeropoly::builtin::{DEFAULT_EXAMPLE, EXAMPLES, example};
use aeropoly::domain::{Q, parse_rational};
use aeropoly::model::{LoadOptions, ModelError, parse_model};
use aeropoly::report;

#[derive(Parser)]
#[command(name = "aeropoly", version, about = "Exact characteristic polynomials and certified divergence, reversal and stability results for static aeroelastic models.", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Analyse a model file (or a built-in example) and print a report.
    Analyze(AnalyzeArgs),
    /// List the built-in example models.
    Examples,
}

#[derive(clap::Args)]
struct AnalyzeArgs {
    /// The model file (TOML).
    #[arg(required_unless_present = "example", conflicts_with = "example")]
    file: Option<PathBuf>,
    /// Analyse a built-in example instead (see `aeropoly examples`).
    #[arg(long, value_name = "NAME")]
    example: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Bind a parameter or free symbol to an exact value (decimal or fraction).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_binding)]
    set: Vec<(String, Q)>,
    /// How mode shapes are scaled: largest component +1, or last component +1.
    #[arg(long, value_enum, default_value_t = Norm::Largest)]
    normalize: Norm,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum Norm {
    Largest,
    Last,
}

fn parse_binding(s: &str) -> Result<(String, Q), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}` is not NAME=VALUE"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("`{s}` has no name before `=`"));
    }
    let q = parse_rational(value).map_err(|e| e.to_string())?;
    Ok((name.to_string(), q))
}

/// A failure the user can act on (exit 2).
struct InputError(String);

fn describe(origin: &str, e: &ModelError) -> String {
    match e.location {
        Some(l) => format!("{origin}:{}:{}: {}: {}", l.line, l.column, e.entry, e.kind),
        None => format!("{origin}: {}: {}", e.entry, e.kind),
    }
}

fn run_analyze(args: AnalyzeArgs) -> Result<String, InputError> {
    let started = Instant::now();
    let (origin, source) = match (&args.file, &args.example) {
        (Some(path), _) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                InputError(format!(
                    "{}: cannot read the model file: {e}",
                    path.display()
                ))
            })?;
            (path.display().to_string(), text)
        }
        (None, Some(name)) => {
            let ex = example(name).ok_or_else(|| {
                let names: Vec<&str> = EXAMPLES.iter().map(|e| e.name).collect();
                InputError(format!(
                    "there is no built-in example `{name}`; the examples are: {}",
                    names.join(", ")
                ))
            })?;
            (format!("example `{}`", ex.name), ex.source.to_string())
        }
        (None, None) => unreachable!("clap requires a file or an example"),
    };
    let options = LoadOptions {
        overrides: args.set.clone(),
        ..Default::default()
    };
    let model = parse_model(&source, &options).map_err(|e| InputError(describe(&origin, &e)))?;
    let parse_ms = started.elapsed().as_secs_f64() * 1e3;
    let analysis_options = AnalysisOptions {
        normalization: match args.normalize {
            Norm::Largest => Normalization::Largest,
            Norm::Last => Normalization::Last,
        },
        ..Default::default()
    };
    let mut analysis = analyze(&model, &analysis_options);
    analysis.timings.parse = parse_ms;
    analysis.timings.total = started.elapsed().as_secs_f64() * 1e3;
    Ok(match args.format {
        Format::Text => report::text::report(&model, &analysis),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&report::json::report(&model, &analysis))
                .expect("a JSON value always serialises");
            s.push('\n');
            s
        }
    })
}

fn run(cli: Cli) -> Result<String, InputError> {
    match cli.command {
        None => run_analyze(AnalyzeArgs {
            file: None,
            example: Some(DEFAULT_EXAMPLE.to_string()),
            format: Format::Text,
            set: Vec::new(),
            normalize: Norm::Largest,
        }),
        Some(Command::Analyze(args)) => run_analyze(args),
        Some(Command::Examples) => {
            let width = EXAMPLES.iter().map(|e| e.name.len()).max().unwrap_or(0);
            Ok(EXAMPLES
                .iter()
                .map(|e| format!("{:<width$}  {}\n", e.name, e.summary))
                .collect())
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // A panic is a bug, never the user's fault: report it as an internal error.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("aeropoly: internal error (this is a bug, please report it): {info}");
    }));
    match std::panic::catch_unwind(|| run(cli)) {
        Ok(Ok(out)) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Ok(Err(InputError(msg))) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
        Err(_) => ExitCode::from(1),
    }
}
