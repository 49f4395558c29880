//! aeropoly: exact polynomials and certified answers for static aeroelasticity.
//!
//! A model is the aeroelastic stiffness matrix K(q̄) = K_S − q̄·K_A, written as
//! TOML text ([`parse_model`]) or built in code ([`Model::from_parts`]).
//! [`analyze`] expands the characteristic polynomial Δ(q̄) = det K(q̄)
//! exactly, certifies its real roots (each with a rational bracket that
//! proves it), classifies them with the stability index and finds the
//! divergence pressure, responses, reversal and crossovers. The result is an
//! [`Analysis`]; the reports in [`report`] and the charts in [`plot`] render it.
//!
//! # The front door
//!
//! The items at the crate root are all a typical program needs:
//!
//! | item | what |
//! |---|---|
//! | [`parse_model`], [`LoadOptions`], [`ModelError`] | TOML text → [`Model`] (errors carry line and column) |
//! | [`Model`] | K(q̄) = K_S − q̄·K_A, dofs, inputs, outputs, crossovers, printed results |
//! | [`analyze`], [`AnalysisOptions`] | the exact analysis |
//! | [`Analysis`], [`RootAnalysis`], [`CharacteristicRoot`], [`CertifiedRoot`], [`RootClass`], [`NoDivergence`] | what it found |
//! | [`Warning`] | what the reader should know (its `Display` is the sentence reports print) |
//!
//! ```
//! use aeropoly::{AnalysisOptions, RootClass, analyze, parse_model};
//!
//! let model = parse_model(r#"
//!     title = "Two segments"
//!     dofs = ["theta1", "theta2"]
//!     structural  = [[5, -2], [-2, 2]]
//!     aerodynamic = [[1, 0], [0, 1]]
//! "#, &Default::default()).unwrap();
//! let a = analyze(&model, &AnalysisOptions::default());
//! assert_eq!(a.characteristic.to_text("qbar", &model.symbols), "qbar^2 - 7*qbar + 6");
//!
//! let roots = a.roots.as_ref().unwrap();
//! let divergence = roots.divergence().unwrap();
//! assert_eq!(divergence.root.exact, Some(aeropoly::domain::int(1)));
//! assert_eq!(divergence.class, RootClass::Entry);
//! // Above q̄ = 6 the determinant is positive again, yet the index is 2: unstable.
//! assert_eq!(roots.intervals[2].index, 2);
//! assert!(a.warnings.is_empty());
//!
//! // The derivation for a report, and a plot.
//! let tex = aeropoly::report::latex::report(&model, &a, false);
//! assert!(tex.contains("\\documentclass"));
//! let svg = aeropoly::plot::determinant_chart(&model, &a, (0.0, 8.0)).unwrap().to_svg();
//! assert!(svg.starts_with("<svg"));
//! ```
//!
//! # Beyond the front door
//!
//! The layers, lowest first (each imports only those below it):
//! [`domain`] (exact rationals ℚ), [`poly`] (dense and sparse polynomials),
//! [`algo`] (square-free decomposition, factoring over ℚ, certified real-root
//! isolation: useful on their own), [`matrix`] (exact determinants and
//! solves), [`numeric`] (floating candidates), [`model`], [`analysis`],
//! [`physics`] (dimensional results beside the analysis), [`report`],
//! [`plot`].
//!
//! ```
//! use aeropoly::{algo::real_roots, poly::UPoly};
//! // x² − 2: two irrational roots, each with a certified bracket.
//! let roots = real_roots(&UPoly::from_ints(&[-2, 0, 1]));
//! assert_eq!(roots.len(), 2);
//! assert!(roots[1].lo.clone() * &roots[1].lo < aeropoly::domain::int(2));
//! ```
//!
//! Guides: `docs/guide.md`, `docs/model-format.md`, `docs/theory.md`, `docs/json-schema.md`.
pub mod algo;
pub mod analysis;
// The example models compiled into the command line: not an API.
#[doc(hidden)]
pub mod builtin;
pub mod domain;
pub mod matrix;
pub mod model;
// Floating candidates and the physics behind the CLI's physics subcommands: their
// results reach users as the typed reports of `report::physics`; not an API.
#[doc(hidden)]
pub mod numeric;
#[doc(hidden)]
pub mod physics;
pub mod plot;
pub mod poly;
pub mod report;
#[cfg(feature = "proptest")]
pub mod testing;
// The benchmark models of `aeropoly bench`, `benches/` and the tests: not an API.
#[doc(hidden)]
pub mod workloads;

pub use analysis::{
    Analysis, AnalysisOptions, CertifiedRoot, CharacteristicRoot, NoDivergence, RootAnalysis, RootClass, Warning,
    analyze,
};
pub use model::{LoadOptions, Model, ModelError, parse_model};
