//! The derivation's document model (format-neutral blocks with LaTeX maths)
//! and what every section builder reads: the model, its analysis and the
//! names in LaTeX.

use crate::analysis::Analysis;
use crate::model::Model;
use crate::poly::{Symbols, latex_symbol};

/// A piece of running text.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Plain words (the renderer escapes them).
    Text(String),
    /// Inline maths, LaTeX.
    Math(String),
}

/// A block of the document.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A section heading (level 1 = section, 2 = subsection).
    Heading(u8, String),
    /// A paragraph.
    Para(Vec<Inline>),
    /// Displayed equations, one per line, aligned at `&`.
    Display(Vec<String>),
    /// A table: header cells, then rows of cells.
    Table(Vec<Vec<Inline>>, Vec<Vec<Vec<Inline>>>),
    /// A bulleted list.
    List(Vec<Vec<Inline>>),
}

/// A whole derivation: its title and blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation {
    /// The model's title.
    pub title: String,
    /// The body.
    pub blocks: Vec<Block>,
}

/// Matrices larger than this are described, not printed.
pub(super) const MAX_PRINTED: usize = 12;

/// Plain words.
pub(super) fn t(s: impl Into<String>) -> Inline {
    Inline::Text(s.into())
}

/// Inline maths.
pub(super) fn m(s: impl Into<String>) -> Inline {
    Inline::Math(s.into())
}

/// What every section reads: the model, its analysis, and the names the
/// maths uses.
pub(super) struct Context<'a> {
    pub model: &'a Model,
    pub analysis: &'a Analysis,
    pub syms: &'a Symbols,
    /// The variable's name in the model (`qbar`).
    pub var: &'a str,
    /// The variable in LaTeX (`\bar{q}`).
    pub v: String,
    /// The number of dofs.
    pub n: usize,
    /// Whether matrices and responses are printed (at most [`MAX_PRINTED`] dofs).
    pub small: bool,
    /// The dofs in LaTeX.
    pub dofs_tex: Vec<String>,
}

impl<'a> Context<'a> {
    pub fn new(model: &'a Model, analysis: &'a Analysis) -> Self {
        let n = model.size();
        Context {
            model,
            analysis,
            syms: analysis.shown_symbols(&model.symbols),
            var: model.variable.as_str(),
            v: latex_symbol(&model.variable),
            n,
            small: n <= MAX_PRINTED,
            dofs_tex: model.dofs.iter().map(|d| latex_symbol(d)).collect(),
        }
    }
}
