//! Analysis of a [`Model`]: the characteristic polynomial Δ(q̄) = det K(q̄),
//! responses, output numerators and crossovers, all exact; then, when no
//! symbol is left free, certified real roots with their stability class,
//! complex roots, divergence with its mode, and reversal and crossover
//! pressures.
//!
//! Floating point first appears here, and only for display: every root value
//! comes with the exact rational bracket that proves it.

mod check;
mod closed_form;
mod constraints;
pub mod diagnostics;
mod equivalence;
mod fast;
mod merged;
mod modes;
mod params;
mod stability;
pub mod sweep;

use std::time::Instant;

use num_traits::Signed;

pub use check::{Check, CheckStatus, check_expected};
pub use closed_form::{
    ClosedForm, ClosedRoot, Factor, Factorization, RootExpr, closed_form, factor, unit_and_primitive,
};
pub use constraints::{ConstraintError, Reduced, eliminate_constraints};
pub use equivalence::{Difference, equivalence};
pub use merged::{Merged, MergedRoot, merged_roots};
pub use modes::{Mode, Normalization, strain_energy};
pub use params::{Critical, CriticalKind, CriticalValue, SymbolicAnalysis, critical_values, symbolic_analysis};
pub use stability::{
    IndexMethod, StabilityIndices, complex_pair_threshold, index_method, negative_eigenvalues, sample_points,
    stability_indices,
};

use crate::algo::{RealRoot, real_roots};
use crate::domain::Q;
use crate::matrix::{Matrix, determinant, determinant_auto, solve};
use crate::model::Model;
use crate::numeric::{ComplexRoot, complex_roots_with_real, q_to_f64};
use crate::poly::{MPoly, UPoly};

/// A polynomial in the model variable whose coefficients may hold free symbols.
pub type ParamPoly = UPoly<MPoly>;

/// Converts a rational polynomial to a [`ParamPoly`] with constant coefficients.
pub fn to_param(p: &UPoly<Q>) -> ParamPoly {
    p.map(|c| MPoly::constant(c.clone()))
}

/// The rational polynomial, if every coefficient is a constant.
pub fn to_rational(p: &ParamPoly) -> Option<UPoly<Q>> {
    let coeffs: Option<Vec<Q>> = p.coeffs().iter().map(MPoly::as_constant).collect();
    Some(UPoly::new(coeffs?))
}

/// Options of an analysis.
#[derive(Clone, Debug)]
pub struct AnalysisOptions {
    /// How mode shapes are scaled.
    pub normalization: Normalization,
    /// Mode shapes are computed for every real root up to this many dofs
    /// (always for the divergence root).
    pub all_modes_up_to: usize,
    /// A free parameter that is the tangent of an angle (t = tan Λ): its
    /// critical values are also reported as angles.
    pub angle_of: Option<String>,
    /// Whether to compute closed forms and critical values (off in sweeps).
    pub symbolic: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            normalization: Normalization::Largest,
            all_modes_up_to: 12,
            angle_of: None,
            symbolic: true,
        }
    }
}

/// A real root with its proof: `lo < root < hi` (or `lo = hi = root` when exact).
#[derive(Clone, Debug, PartialEq)]
pub struct CertifiedRoot {
    /// The value, correctly rounded from the refined bracket.
    pub value: f64,
    /// Lower end of the bracket.
    pub lo: Q,
    /// Upper end of the bracket.
    pub hi: Q,
    /// The exact value when the root is rational.
    pub exact: Option<Q>,
    /// Multiplicity as a root of the polynomial.
    pub multiplicity: usize,
}

impl CertifiedRoot {
    /// The certified root of an isolated [`RealRoot`], its value rounded
    /// from the bracket's midpoint.
    pub fn from_real(r: &RealRoot) -> Self {
        let value = match &r.exact {
            Some(x) => q_to_f64(x),
            None => q_to_f64(&((&r.lo + &r.hi) / Q::from_integer(2.into()))),
        };
        CertifiedRoot {
            value,
            lo: r.lo.clone(),
            hi: r.hi.clone(),
            exact: r.exact.clone(),
            multiplicity: r.multiplicity,
        }
    }
}

/// What happens to stability at a root of Δ as q̄ increases through it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootClass {
    /// Stable below, unstable above.
    Entry,
    /// Unstable below, stable above.
    Exit,
    /// Unstable on both sides, with a different index.
    Transition,
    /// The same index on both sides.
    Touch,
}

impl RootClass {
    /// The lower-case name used in reports and JSON.
    pub fn name(self) -> &'static str {
        match self {
            RootClass::Entry => "entry",
            RootClass::Exit => "exit",
            RootClass::Transition => "transition",
            RootClass::Touch => "touch",
        }
    }

    fn of(below: usize, above: usize) -> RootClass {
        match (below, above) {
            (b, a) if b == a => RootClass::Touch,
            (0, _) => RootClass::Entry,
            (_, 0) => RootClass::Exit,
            _ => RootClass::Transition,
        }
    }
}

/// A real root of Δ with its stability class and mode.
#[derive(Clone, Debug, PartialEq)]
pub struct CharacteristicRoot {
    /// The certified root.
    pub root: CertifiedRoot,
    /// Its class.
    pub class: RootClass,
    /// Stability index just below.
    pub index_below: usize,
    /// Stability index just above.
    pub index_above: usize,
    /// The mode shape (null vector of K at the root), when computed.
    pub mode: Option<Mode>,
    /// ½ vᵀ K_S v for the mode, exact when the mode is, when K_S is known.
    pub strain_energy: Option<(f64, Option<Q>)>,
}

/// Why there is no divergence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoDivergence {
    /// Δ does not depend on q̄.
    ConstantDeterminant,
    /// Δ has no real root (all complex).
    AllComplex,
    /// Every real root is negative.
    AllNegative,
    /// Real roots q̄ ≥ 0 exist but none is a stability entry.
    NoEntry,
    /// K is singular at every q̄.
    Singular,
}

impl NoDivergence {
    /// A sentence for reports.
    pub fn describe(self) -> &'static str {
        match self {
            NoDivergence::ConstantDeterminant => {
                "the determinant does not depend on the variable: no divergence is possible"
            }
            NoDivergence::AllComplex => {
                "the characteristic polynomial has no real root (all roots are complex): no divergence at any speed"
            }
            NoDivergence::AllNegative => "every real root is negative: no divergence at positive dynamic pressure",
            NoDivergence::NoEntry => "no root at non-negative q̄ is a stability entry",
            NoDivergence::Singular => "K is singular at every q̄ (det K ≡ 0)",
        }
    }
}

/// The stability index on one interval between roots.
#[derive(Clone, Debug, PartialEq)]
pub struct Interval {
    /// Lower root value (`None`: −∞).
    pub from: Option<f64>,
    /// Upper root value (`None`: +∞).
    pub to: Option<f64>,
    /// The rational point where the index was counted.
    pub sample: Q,
    /// The stability index there (see [`IndexMethod`] for the criterion).
    pub index: usize,
    /// A complex pair of eigenvalues with negative real part lies in this
    /// interval: a static analysis cannot decide stability there (a dynamic
    /// one would), whatever the index says.
    pub undecidable: bool,
}

/// The certified roots of Δ and what they mean.
#[derive(Clone, Debug, PartialEq)]
pub struct RootAnalysis {
    /// Real roots, ascending.
    pub real: Vec<CharacteristicRoot>,
    /// Non-real roots, one per conjugate pair (im > 0).
    pub complex: Vec<ComplexRoot>,
    /// The index on each interval, `real.len() + 1` of them.
    pub intervals: Vec<Interval>,
    /// How the indices were counted.
    pub index_method: IndexMethod,
    /// Index into `real` of the divergence root, or why there is none.
    pub divergence: Result<usize, NoDivergence>,
}

impl RootAnalysis {
    /// The divergence root, or why there is none.
    pub fn divergence(&self) -> Result<&CharacteristicRoot, NoDivergence> {
        self.divergence.map(|i| &self.real[i])
    }
}

/// An output's exact numerator and its roots.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputAnalysis {
    /// The output's name.
    pub name: String,
    /// The input it responds to.
    pub input: String,
    /// N(q̄): the output is N/Δ.
    pub numerator: ParamPoly,
    /// The rigid value (output with every dof zero).
    pub rigid: ParamPoly,
    /// Real roots of N, when N is numeric.
    pub real_roots: Option<Vec<CertifiedRoot>>,
    /// The lowest positive root of N: the reversal pressure.
    pub reversal: Option<CertifiedRoot>,
}

/// A crossover polynomial N₁ − N₂ and its roots.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossoverAnalysis {
    /// The two outputs compared.
    pub outputs: [String; 2],
    /// N₁ − N₂.
    pub poly: ParamPoly,
    /// Its real roots, when numeric.
    pub real_roots: Option<Vec<CertifiedRoot>>,
}

/// Wall-clock time of each stage, in milliseconds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Timings {
    /// Reading the model (filled in by the caller that read it).
    pub parse: f64,
    /// Determinant and responses.
    pub determinant: f64,
    /// Root isolation, classification and modes (the three stages below, plus
    /// the outputs' and crossovers' roots).
    pub roots: f64,
    /// Certified isolation of the real roots of Δ (and its complex roots).
    pub isolation: f64,
    /// The stability index of every interval and the class of every root.
    pub classification: f64,
    /// Mode shapes.
    pub modes: f64,
    /// Everything.
    pub total: f64,
}

/// The full result of [`analyze`].
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Δ(q̄) = det K(q̄), exactly as given by the model (no rescaling).
    pub characteristic: ParamPoly,
    /// Δ with rational coefficients, when no symbol is free.
    pub numeric: Option<UPoly<Q>>,
    /// Per input, the response numerators adj(K)·rhs (θ = numerator/Δ).
    pub responses: Vec<(String, Vec<ParamPoly>)>,
    /// Outputs.
    pub outputs: Vec<OutputAnalysis>,
    /// Crossovers.
    pub crossovers: Vec<CrossoverAnalysis>,
    /// Roots and classification (numeric models only).
    pub roots: Option<RootAnalysis>,
    /// Comparisons with the model's printed reference results.
    pub checks: Vec<Check>,
    /// Things the user should know.
    pub warnings: Vec<String>,
    /// Stage timings.
    pub timings: Timings,
    /// Closed forms and critical parameter values.
    pub symbolic: SymbolicAnalysis,
}

impl Analysis {
    /// The pressures an engineer checks first: the divergence root (name
    /// `None`) and each output's reversal (`Some(output name)`), as q̄ values.
    pub fn critical_pressures(&self) -> Vec<(Option<&str>, f64)> {
        let divergence = self
            .roots
            .as_ref()
            .and_then(|r| r.divergence().ok().map(|c| (None, c.root.value)));
        let reversals = self
            .outputs
            .iter()
            .filter_map(|o| o.reversal.as_ref().map(|rev| (Some(o.name.as_str()), rev.value)));
        divergence.into_iter().chain(reversals).collect()
    }
}

fn certified(p: &UPoly<Q>) -> Vec<CertifiedRoot> {
    real_roots(p).iter().map(CertifiedRoot::from_real).collect()
}

fn lowest_positive(roots: &[CertifiedRoot]) -> Option<CertifiedRoot> {
    roots
        .iter()
        .find(|r| r.exact.as_ref().map_or(!r.lo.is_negative(), |x| x.is_positive()))
        .cloned()
}

fn constant_matrix(m: &Matrix<MPoly>) -> Option<Matrix<Q>> {
    let mut out = Matrix::zeros(m.rows(), m.cols());
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            out.set(i, j, m.get(i, j).as_constant()?);
        }
    }
    Some(out)
}

/// Analyses a model.
///
/// ```
/// use aeropoly::{analysis::{analyze, AnalysisOptions}, model::parse_model};
/// let m = parse_model(r#"
///     dofs = ["theta1", "theta2"]
///     structural = [[5, -2], [-2, 2]]
///     aerodynamic = [[1, 0], [0, 1]]
/// "#, &Default::default()).unwrap();
/// let a = analyze(&m, &AnalysisOptions::default());
/// assert_eq!(a.characteristic.to_text("qbar", &m.symbols), "qbar^2 - 7*qbar + 6");
/// let roots = a.roots.unwrap();
/// assert_eq!(roots.real[0].class.name(), "entry");
/// assert_eq!(roots.real[1].class.name(), "transition");
/// ```
pub fn analyze(model: &Model, options: &AnalysisOptions) -> Analysis {
    let start = Instant::now();
    let n = model.size();
    let mut warnings = Vec::new();
    warnings.extend(model.notes.iter().cloned());
    let free = !model.free_symbols().is_empty();
    let k_numeric: Option<Matrix<UPoly<Q>>> = if free {
        None
    } else {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                let p = model.stiffness.get(i, j).to_rational_upoly(0).expect("no free symbols");
                m.set(i, j, p);
            }
        }
        Some(m)
    };

    // Δ and the response numerators, in the cheapest exact ring available.
    let rhs_all: Vec<Vec<MPoly>> = model.inputs.iter().map(|i| i.rhs.clone()).collect();
    let (characteristic, numerators): (ParamPoly, Option<Vec<Vec<ParamPoly>>>) = match &k_numeric {
        Some(k) => {
            let rhs: Vec<Vec<UPoly<Q>>> = rhs_all
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|e| e.to_rational_upoly(0).expect("no free symbols"))
                        .collect()
                })
                .collect();
            if rhs.is_empty() {
                (to_param(&determinant_auto(k)), Some(Vec::new()))
            } else {
                match solve(k, &rhs) {
                    Some((d, nums)) => (
                        to_param(&d),
                        Some(nums.iter().map(|v| v.iter().map(to_param).collect()).collect()),
                    ),
                    None => (ParamPoly::zero(), None),
                }
            }
        }
        None => {
            if rhs_all.is_empty() {
                (determinant(&model.stiffness).to_upoly_in(0), Some(Vec::new()))
            } else {
                match solve(&model.stiffness, &rhs_all) {
                    Some((d, nums)) => (
                        d.to_upoly_in(0),
                        Some(
                            nums.iter()
                                .map(|v| v.iter().map(|p| p.to_upoly_in(0)).collect())
                                .collect(),
                        ),
                    ),
                    None => (ParamPoly::zero(), None),
                }
            }
        }
    };
    let singular = characteristic.is_zero();
    if singular {
        warnings.push(diagnostics::singular_everywhere(model));
    }
    let responses: Vec<(String, Vec<ParamPoly>)> = match &numerators {
        Some(nums) => model
            .inputs
            .iter()
            .zip(nums)
            .map(|(i, v)| (i.name.clone(), v.clone()))
            .collect(),
        None => Vec::new(),
    };

    // K_S singular: a rigid-body freedom.
    // With K = K_S − q̄ K_A, det K_S = Δ(0) unless Δ ≡ 0.
    // Declared constraints account for a singular K(0) themselves (see
    // `diagnostics::constraints_eliminated`).
    if !model.constraints.is_empty() {
    } else if let Some((ks, _)) = &model.parts
        && let Some(ksq) = constant_matrix(ks)
        && (if singular {
            determinant_auto(&ksq.map(|c| UPoly::constant(c.clone()))).is_zero()
        } else {
            characteristic.coeff(0).is_zero()
        })
    {
        warnings.push(
            "the structural matrix K_S is singular (a rigid-body freedom: the structure is not restrained)".to_string(),
        );
    } else if !singular && characteristic.coeff(0).is_zero() {
        warnings.push("K(0) is singular: Δ(0) = 0, the structure itself has a rigid-body freedom".to_string());
    }
    warnings.extend(diagnostics::degenerate(model, &characteristic));

    let mut outputs = Vec::new();
    if let Some(nums) = &numerators {
        for o in &model.outputs {
            let nums_i = &nums[o.input];
            let mut numer = o.rigid.to_upoly_in(0).mul(&characteristic);
            for (w, ni) in o.weights.iter().zip(nums_i) {
                numer = numer.add(&w.to_upoly_in(0).mul(ni));
            }
            outputs.push(OutputAnalysis {
                name: o.name.clone(),
                input: model.inputs[o.input].name.clone(),
                rigid: o.rigid.to_upoly_in(0),
                numerator: numer,
                real_roots: None,
                reversal: None,
            });
        }
    }
    let mut crossovers: Vec<CrossoverAnalysis> = model
        .crossovers
        .iter()
        .filter(|_| !outputs.is_empty())
        .map(|c| {
            let (a, b) = (&outputs[c.outputs[0]], &outputs[c.outputs[1]]);
            CrossoverAnalysis {
                outputs: [a.name.clone(), b.name.clone()],
                poly: a.numerator.sub(&b.numerator),
                real_roots: None,
            }
        })
        .collect();
    let determinant_ms = start.elapsed().as_secs_f64() * 1e3;

    // Certified roots: only when every coefficient is a number.
    let roots_start = Instant::now();
    let mut stages = Timings::default();
    let numeric = if free { None } else { to_rational(&characteristic) };
    let mut roots = None;
    if free {
        warnings.push(format!(
            "free symbols {} are left symbolic: bind them with --set NAME=VALUE for roots and stability",
            model.free_symbols().join(", ")
        ));
    }
    if let (Some(delta), Some(k)) = (&numeric, &k_numeric) {
        for o in outputs.iter_mut() {
            if let Some(nq) = to_rational(&o.numerator) {
                let rs = certified(&nq);
                o.reversal = lowest_positive(&rs);
                o.real_roots = Some(rs);
            }
        }
        for c in crossovers.iter_mut() {
            c.real_roots = to_rational(&c.poly).map(|p| certified(&p));
        }
        if !singular {
            roots = Some(characteristic_roots(
                model,
                k,
                delta,
                options,
                &mut warnings,
                &mut stages,
            ));
        }
    }
    let roots_ms = roots_start.elapsed().as_secs_f64() * 1e3;

    let mut analysis = Analysis {
        characteristic,
        numeric,
        responses,
        outputs,
        crossovers,
        roots,
        checks: Vec::new(),
        warnings,
        timings: Timings {
            parse: 0.0,
            determinant: determinant_ms,
            roots: roots_ms,
            total: start.elapsed().as_secs_f64() * 1e3,
            ..stages
        },
        symbolic: SymbolicAnalysis::default(),
    };
    if options.symbolic {
        analysis.symbolic = symbolic_analysis(model, &analysis, options);
    }
    analysis.checks = check_expected(model, &analysis);
    for c in analysis.checks.iter().filter(|c| c.status.is_disagreement()) {
        analysis.warnings.push(format!(
            "the printed {} ({}) disagrees with exact algebra ({}); the exact result is reported",
            c.what, c.printed, c.computed
        ));
    }
    analysis
}

fn names(model: &Model, idx: &[usize]) -> String {
    idx.iter()
        .map(|&i| model.dofs[i].as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The certified real roots of Δ as [`analyze`] finds them (pencil
/// eigenvalues certified by signs for large `(K_S, K_A)` models, else
/// Descartes), and the non-real roots when some are missing.
pub fn certified_roots(
    delta: &UPoly<Q>,
    parts: Option<&(Matrix<Q>, Matrix<Q>)>,
    n: usize,
) -> (Vec<RealRoot>, Vec<ComplexRoot>) {
    let raw = fast::pencil_roots(delta, parts, n).unwrap_or_else(|| real_roots(delta));
    let complex = if raw.iter().map(|r| r.multiplicity).sum::<usize>() == delta.degree().unwrap_or(0) {
        Vec::new()
    } else {
        complex_roots_with_real(delta, &raw.iter().map(|r| r.multiplicity).collect::<Vec<_>>())
    };
    (raw, complex)
}

fn characteristic_roots(
    model: &Model,
    k: &Matrix<UPoly<Q>>,
    delta: &UPoly<Q>,
    options: &AnalysisOptions,
    warnings: &mut Vec<String>,
    stages: &mut Timings,
) -> RootAnalysis {
    let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
    let clock = Instant::now();
    let parts: Option<(Matrix<Q>, Matrix<Q>)> = model
        .parts
        .as_ref()
        .and_then(|(ks, ka)| Some((constant_matrix(ks)?, constant_matrix(ka)?)));
    // Declared constraints are eliminated exactly: stability is judged on
    // the Schur complement K_r, with det K_r = Δ / det D.
    let reduced = if model.constraints.is_empty() {
        None
    } else {
        match eliminate_constraints(k, &model.constraints) {
            Ok(r) => Some(r),
            Err(e) => {
                warnings.push(format!(
                    "the declared constraints ({}) were not eliminated: {e}; stability is judged on the full K",
                    names(model, &model.constraints)
                ));
                None
            }
        }
    };
    let (k_stab, delta_stab) = match &reduced {
        Some(r) => {
            let d = determinant_auto(&r.stiffness);
            warnings.push(diagnostics::constraints_eliminated(model, r, &d));
            (r.stiffness.clone(), d)
        }
        None => (k.clone(), delta.clone()),
    };
    let delta = &delta_stab;
    let raw = if reduced.is_some() {
        real_roots(delta)
    } else {
        fast::pencil_roots(delta, parts.as_ref(), model.size()).unwrap_or_else(|| real_roots(delta))
    };
    // The exact count says when every root is real: no float search then.
    let complex = if raw.iter().map(|r| r.multiplicity).sum::<usize>() == delta.degree().unwrap_or(0) {
        Vec::new()
    } else {
        complex_roots_with_real(delta, &raw.iter().map(|r| r.multiplicity).collect::<Vec<_>>())
    };
    stages.isolation = ms(clock);
    let clock = Instant::now();
    let ix = stability_indices(&k_stab, delta, &raw, &complex);
    if !stability::check_signs(delta, &ix) {
        warnings.push("internal check failed: sign Δ ≠ ε·(−1)^index on some interval; please report this model".into());
    }
    warnings.extend(diagnostics::criterion(model, &k_stab, ix.method, reduced.is_some()));
    let value = |i: usize| CertifiedRoot::from_real(&raw[i]).value;
    let name_interval = |i: usize| {
        let from = i
            .checked_sub(1)
            .map_or("−∞".to_string(), |j| format!("q̄ = {}", value(j)));
        let to = if i < raw.len() {
            format!("q̄ = {}", value(i))
        } else {
            "+∞".to_string()
        };
        format!("between {from} and {to}")
    };
    for i in 0..ix.intervals.len() {
        let (start, end) = (i.checked_sub(1).map(|j| ix.above[j]), ix.below.get(i).copied());
        if start.is_some_and(|x| x != ix.intervals[i]) || end.is_some_and(|x| x != ix.intervals[i]) {
            warnings.push(format!(
                "the stability index varies inside the interval {} ({} next to its ends, {} inside): a pair of real eigenvalues turns complex there without Δ vanishing",
                name_interval(i),
                [start, end].iter().flatten().map(|x| x.to_string()).collect::<Vec<_>>().join(" and "),
                ix.intervals[i]
            ));
        }
    }
    if ix.method == IndexMethod::RootCount {
        for z in &complex {
            if let Some((side, t)) = complex_pair_threshold(z) {
                let range = if side == std::cmp::Ordering::Greater {
                    format!("q̄ > {t:.6}")
                } else {
                    format!("q̄ < {t:.6}")
                };
                warnings.push(format!(
                    "for {range} the complex roots {:.6} ± {:.6}i of Δ give K(0)⁻¹K(q̄) a complex pair of eigenvalues with negative real part: a static analysis cannot decide stability there (a dynamic analysis would); those intervals are marked undecidable",
                    z.re, z.im
                ));
            }
        }
    } else if ix.undecidable.iter().any(|&u| u) {
        let list: Vec<String> = (0..ix.undecidable.len())
            .filter(|&i| ix.undecidable[i])
            .map(name_interval)
            .collect();
        warnings.push(format!(
            "a complex pair of eigenvalues with negative real part appears {}: a static analysis cannot decide stability there (a dynamic analysis would)",
            list.join(", ")
        ));
    }
    let idx = &ix.intervals;
    let (samples, index_method) = (&ix.samples, ix.method);
    let mut real: Vec<CharacteristicRoot> = raw
        .iter()
        .enumerate()
        .map(|(i, r)| CharacteristicRoot {
            root: CertifiedRoot::from_real(r),
            class: RootClass::of(ix.below[i], ix.above[i]),
            index_below: ix.below[i],
            index_above: ix.above[i],
            mode: None,
            strain_energy: None,
        })
        .collect();
    let divergence = if delta.degree() == Some(0) {
        Err(NoDivergence::ConstantDeterminant)
    } else if real.is_empty() {
        Err(NoDivergence::AllComplex)
    } else if real.iter().all(|r| r.root.hi.is_negative()) {
        Err(NoDivergence::AllNegative)
    } else {
        real.iter()
            .position(|r| {
                r.class == RootClass::Entry
                    && !r.root.hi.is_negative()
                    && r.root.exact.as_ref().is_none_or(|x| !x.is_negative())
            })
            .ok_or(NoDivergence::NoEntry)
    };

    stages.classification = ms(clock);
    let clock = Instant::now();
    let n = model.size();
    let wanted: Vec<usize> = (0..real.len())
        .filter(|&i| n <= options.all_modes_up_to || divergence == Ok(i))
        .collect();
    {
        for i in wanted {
            let mode = match &raw[i].exact {
                Some(x) => modes::exact_mode(k, x, options.normalization),
                // The bracket (60 bits or more) is all the floating mode needs.
                None => modes::approximate_mode(k, &raw[i].lo, &raw[i].hi, options.normalization),
            };
            if let Some(m) = &mode {
                if m.nullity > 1 {
                    warnings.push(format!(
                        "K is rank-deficient by {} at q̄ = {}: the mode shown is one of several",
                        m.nullity, real[i].root.value
                    ));
                }
                if let Some((ks, _)) = &parts {
                    real[i].strain_energy = Some(match &m.exact {
                        Some(v) => {
                            let e = modes::strain_energy(ks, v);
                            (q_to_f64(&e), Some(e))
                        }
                        None => (modes::strain_energy_f64(ks, &m.shape), None),
                    });
                }
            }
            real[i].mode = mode;
        }
    }
    stages.modes = ms(clock);
    let clock = Instant::now();
    let intervals = (0..idx.len())
        .map(|i| Interval {
            from: i.checked_sub(1).map(|j| real[j].root.value),
            to: real.get(i).map(|r| r.root.value),
            sample: samples[i].clone(),
            index: idx[i],
            undecidable: ix.undecidable[i],
        })
        .collect();
    stages.isolation += ms(clock);
    RootAnalysis {
        real,
        complex,
        intervals,
        index_method,
        divergence,
    }
}
