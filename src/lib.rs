//! aeropoly: exact polynomials and certified answers for static aeroelasticity.
//!
//! A model is the aeroelastic stiffness matrix K(q̄) = K_S − q̄·K_A, a matrix
//! of polynomials in the dynamic-pressure parameter q̄. aeropoly expands
//! Δ(q̄) = det K(q̄) exactly, isolates every real root with a rational
//! bracket that proves it, and classifies each root by the stability index
//! (the number of negative real eigenvalues of K on each side).
//!
//! ```
//! use aeropoly::analysis::{AnalysisOptions, analyze};
//! use aeropoly::model::parse_model;
//!
//! // Two wing segments: root spring 3K, middle spring 2K, K_A = I.
//! let model = parse_model(r#"
//!     dofs = ["theta1", "theta2"]
//!     structural = [[5, -2], [-2, 2]]
//!     aerodynamic = [[1, 0], [0, 1]]
//! "#, &Default::default())?;
//! let result = analyze(&model, &AnalysisOptions::default());
//! assert_eq!(result.characteristic.to_text("qbar", &model.symbols), "qbar^2 - 7*qbar + 6");
//!
//! let roots = result.roots.expect("no free symbols, so the roots are certified");
//! let divergence = &roots.real[roots.divergence.expect("a stability entry exists")];
//! assert_eq!(divergence.root.value, 1.0);          // q̄_D = 1, exactly rational
//! assert_eq!(divergence.class.name(), "entry");
//! assert_eq!(roots.real[1].class.name(), "transition"); // index 1 → 2 at q̄ = 6
//! # Ok::<(), aeropoly::model::ModelError>(())
//! ```
//!
//! Layers, lowest first: [`domain`] (exact rationals) → [`poly`] → [`algo`]
//! → [`matrix`] → [`model`] → [`analysis`] → [`report`]; see
//! `ARCHITECTURE.md`.
pub mod algo;
pub mod analysis;
pub mod builtin;
pub mod domain;
pub mod matrix;
pub mod model;
pub mod numeric;
pub mod physics;
pub mod poly;
pub mod report;
pub mod workloads;
