//! Coefficient domain: exact rationals ℚ and the ring abstraction every
//! polynomial and matrix algorithm is written against.
//!
//! **Invariant**: nothing in `domain`, `poly`, `algo` or `matrix` does I/O or
//! uses `f64`; floating point starts in `analysis`.

mod rational;
mod ring;

pub use rational::{Q, RationalError, format_rational, int, parse_rational, rat};
pub use ring::Ring;
