//! The derivation as Markdown with LaTeX maths (`$…$` inline, `$$…$$`
//! displayed, `aligned` for multi-line equations), the dialect GitHub,
//! GitLab, VS Code and pandoc render.

use super::derivation::{Block, Derivation, Inline, build};
use crate::analysis::Analysis;
use crate::model::Model;

/// Escapes Markdown's inline markup in plain text.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if matches!(c, '\\' | '*' | '_' | '`' | '|' | '<' | '>' | '[' | ']' | '$' | '#') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

fn inline(parts: &[Inline]) -> String {
    parts
        .iter()
        .map(|p| match p {
            Inline::Text(s) => escape(s),
            // `$` must hug the maths on both sides for GitHub to see it.
            Inline::Math(s) => format!("${}$", s.trim()),
        })
        .collect()
}

/// Renders a derivation as Markdown.
pub fn render(d: &Derivation) -> String {
    let mut o = format!("# {}\n\n", escape(&d.title));
    for b in &d.blocks {
        match b {
            Block::Heading(level, s) => o.push_str(&format!("{} {}\n\n", "#".repeat(*level as usize + 1), escape(s))),
            Block::Para(p) => o.push_str(&format!("{}\n\n", inline(p))),
            Block::Display(lines) => {
                if lines.len() == 1 && !lines[0].contains('&') {
                    o.push_str(&format!("$$\n{}\n$$\n\n", lines[0]));
                } else {
                    o.push_str(&format!(
                        "$$\n\\begin{{aligned}}\n{}\n\\end{{aligned}}\n$$\n\n",
                        lines.join(" \\\\\n")
                    ));
                }
            }
            Block::Table(header, rows) => {
                let head: Vec<String> = header.iter().map(|c| inline(c)).collect();
                o.push_str(&format!("| {} |\n", head.join(" | ")));
                o.push_str(&format!("|{}\n", "---|".repeat(head.len())));
                for r in rows {
                    let cells: Vec<String> = r.iter().map(|c| inline(c).replace('|', "\\|")).collect();
                    o.push_str(&format!("| {} |\n", cells.join(" | ")));
                }
                o.push('\n');
            }
            Block::List(items) => {
                for i in items {
                    o.push_str(&format!("- {}\n", inline(i)));
                }
                o.push('\n');
            }
        }
    }
    o
}

/// The Markdown report of an analysis.
pub fn report(model: &Model, a: &Analysis) -> String {
    render(&build(model, a))
}
