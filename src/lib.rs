//! aeropoly: exact polynomials and certified answers for static aeroelasticity.
pub mod algo;
pub mod analysis;
pub mod builtin;
pub mod domain;
pub mod matrix;
pub mod model;
pub mod numeric;
pub mod poly;
pub mod report;
#[cfg(feature = "proptest")]
pub mod testing;
