//! The constant π of the expression language: `pi` or `π`, an exact rational
//! unless a model name shadows it (or, where the loader keeps π for display,
//! the symbol [`PI_SYMBOL`]).

use super::lexer::{Tok, tokenize};
use super::scope::Scope;
use crate::domain::{Q, parse_rational};

/// The digits of π used for the constant `pi` (error below 10⁻²⁰).
pub const PI_DIGITS: &str = "3.14159265358979323846";

/// The name π prints as where polynomials keep it as a symbol (LaTeX `\\pi`).
pub const PI_SYMBOL: &str = "pi";

/// Whether `name` is the constant π (`pi` or `π`) when no model name shadows it.
pub fn is_pi(name: &str) -> bool {
    name == "pi" || name == "π"
}

/// π as the exact rational 314159265358979323846/10²⁰, within 10⁻²⁰ of π.
pub fn pi() -> Q {
    parse_rational(PI_DIGITS).expect("a decimal")
}

/// Whether the expression uses the constant π (an identifier `pi` or `π` that
/// `scope` does not bind), so that the report can state its rational value.
pub fn uses_pi(src: &str, scope: &dyn Scope) -> bool {
    tokenize(src).is_ok_and(|toks| {
        toks.iter()
            .any(|(t, _)| matches!(t, Tok::Ident(n) if is_pi(n) && scope.resolve(n).is_none()))
    })
}
