//! `aeropoly completions SHELL`, `aeropoly man` and `aeropoly schema`: files
//! generated from the definitions themselves, so they cannot drift — the
//! shell completions and the man page from the clap command, the model-file
//! JSON Schema from the loader's key tables (`aeropoly::model::schema`), the
//! report schemas from the report types (`aeropoly::report::schema`).

use std::io::Write;

use clap::Command;
use clap_complete::Shell;

use super::InputError;

/// Arguments of `completions`.
#[derive(clap::Args)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell.
    #[arg(value_enum)]
    pub shell: Shell,
}

/// The completion script for `shell`.
pub fn completions(mut cmd: Command, args: CompletionsArgs) -> Result<String, InputError> {
    let mut out = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "aeropoly", &mut out);
    String::from_utf8(out).map_err(|e| InputError(format!("completion script is not UTF-8: {e}")))
}

/// The man page (roff) of `aeropoly`, with a section per subcommand giving its
/// synopsis and options.
pub fn man(mut cmd: Command) -> Result<String, InputError> {
    cmd.build();
    let mut out = Vec::new();
    let render = |out: &mut Vec<u8>| -> std::io::Result<()> {
        clap_mangen::Man::new(cmd.clone()).render(out)?;
        for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
            let page = clap_mangen::Man::new(sub.clone());
            let mut body = Vec::new();
            page.render_synopsis_section(&mut body)?;
            page.render_description_section(&mut body)?;
            page.render_options_section(&mut body)?;
            // Nest the sub-page's SYNOPSIS / OPTIONS under the subcommand's own heading.
            let body = String::from_utf8_lossy(&body).replace(".SH ", ".SS ");
            writeln!(out, ".SH \"AEROPOLY {}\"", sub.get_name().to_uppercase())?;
            out.extend_from_slice(body.as_bytes());
        }
        Ok(())
    };
    render(&mut out).map_err(|e| InputError(format!("cannot render the man page: {e}")))?;
    String::from_utf8(out).map_err(|e| InputError(format!("man page is not UTF-8: {e}")))
}

/// Arguments of `schema`.
#[derive(clap::Args)]
pub struct SchemaArgs {
    /// Print the JSON Schema of a subcommand's JSON report instead of the model
    /// file's: `analyze` (docs/report.schema.json), `matchpoint`, `continuous`,
    /// `frequencies`, `assumed-modes`, `equilibria`, `flap`, `flap-design`,
    /// `atmosphere` or `sweep`.
    #[arg(long, value_name = "SUBCOMMAND", num_args = 0..=1, default_missing_value = "analyze")]
    pub report: Option<String>,
}

/// The model-file JSON Schema, or with `--report` a report's, pretty-printed
/// with a final newline.
pub fn schema(args: SchemaArgs) -> Result<String, InputError> {
    let value = match &args.report {
        None => aeropoly::model::schema::model_schema(),
        Some(name) => aeropoly::report::schema::report_schema(name).ok_or_else(|| {
            InputError(format!(
                "--report {name}: no such report; the reports are {}",
                aeropoly::report::schema::REPORTS.join(", ")
            ))
        })?,
    };
    Ok(aeropoly::report::json::pretty(&value))
}
