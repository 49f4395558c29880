//! Factoring over ℚ for the reports: the one factorisation lives in
//! [`crate::algo::factor`]; this module keeps its old path.

pub use crate::algo::factor::{Factored, factor_over_q};
