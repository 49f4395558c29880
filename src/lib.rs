//! aeropoly: exact polynomials and certified answers for static aeroelasticity.
pub mod algo;
pub mod domain;
pub mod numeric;
pub mod poly;
