//! How every report writes numbers and maths, in one place: floats,
//! rationals and certified roots ([`fmt_f`],
//! [`root_text`], [`latex_q`], [`latex_root`]) and LaTeX maths (matrices,
//! factor products, fractions over Δ, line breaking). The text, JSON,
//! Markdown and LaTeX renderers call these instead of formatting their own.
//!
//! Polynomials print in [`crate::poly`] (`to_text` re-parses, `to_latex`);
//! this module builds on them.

mod math;
mod number;

pub use math::{WRAP, factored_latex, matrix_latex, over_delta, paren, vector_latex, wrap_line};
pub use number::{eq_root, fmt_f, latex_q, latex_root, multiplicity_word, root_text, sci_latex};
