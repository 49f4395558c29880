//! `aeropoly completions SHELL`, `aeropoly man` and `aeropoly schema`: files
//! generated from the definitions themselves, so they cannot drift — the
//! shell completions and the man page from the clap command, the model-file
//! JSON Schema from the loader's key tables (`aeropoly::model::schema`).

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

/// The model-file JSON Schema, pretty-printed with a final newline.
pub fn schema() -> Result<String, InputError> {
    let mut s =
        serde_json::to_string_pretty(&aeropoly::model::schema::model_schema()).expect("a JSON value always serialises");
    s.push('\n');
    Ok(s)
}
