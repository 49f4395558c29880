//! aeropoly: exact polynomials and certified answers for static aeroelasticity.
//!
//! A model is the aeroelastic stiffness matrix K(q̄) = K_S − q̄·K_A, written as
//! TOML text or built in code; [`analysis::analyze`] expands Δ(q̄) = det K(q̄)
//! exactly, certifies its real roots, classifies them with the stability index
//! and finds the divergence pressure, responses, reversal and crossovers.
//!
//! ```
//! use aeropoly::analysis::{analyze, AnalysisOptions};
//! use aeropoly::model::parse_model;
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
//! assert_eq!(divergence.class.name(), "entry");
//! // Above q̄ = 6 the determinant is positive again, yet the index is 2: unstable.
//! assert_eq!(roots.intervals[2].index, 2);
//!
//! // The derivation for a report, and a plot.
//! let tex = aeropoly::report::latex::report(&model, &a, false);
//! assert!(tex.contains("\\documentclass"));
//! let svg = aeropoly::plot::determinant_chart(&model, &a, (0.0, 8.0)).unwrap().to_svg();
//! assert!(svg.starts_with("<svg"));
//! ```
//!
//! Guides: `docs/guide.md`, `docs/model-format.md`, `docs/theory.md`, `docs/json-schema.md`.
pub mod algo;
pub mod analysis;
pub mod builtin;
pub mod domain;
pub mod matrix;
pub mod model;
pub mod numeric;
pub mod physics;
pub mod plot;
pub mod poly;
pub mod report;
#[cfg(feature = "proptest")]
pub mod testing;
pub mod workloads;
