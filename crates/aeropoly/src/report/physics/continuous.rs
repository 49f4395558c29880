//! The `continuous` report: a `[continuous]` wing solved by its chain models
//! for increasing N (certified lowest roots, Richardson extrapolation) and
//! by its transcendental divergence condition directly; or the table of a
//! wing between two equal springs. With their text.

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::super::root::finite;
use super::{MAX_BITS, MIN_BITS, ReportError, shown};
use crate::domain::{Q, format_rational, int, rat};
use crate::model::{ContinuousSpec, MAX_CHAIN, RootCondition, TipCondition};
use crate::numeric::q_to_f64;
use crate::physics::continuous::{analytic_mode, beta_of, certified_root, chain_mode, convergence};

/// The most stiffness ratios of one equal-springs table.
pub const MAX_RATIOS: usize = 200;

/// The chain sizes when none are given.
pub const DEFAULT_ELEMENTS: [usize; 5] = [25, 50, 100, 200, 400];

/// The JSON report of `aeropoly continuous`: the wing, or the equal-springs table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ContinuousReport {
    /// A `[continuous]` model's wing.
    Wing(Box<WingReport>),
    /// `--equal-springs`: a wing between two equal torsion springs.
    EqualSprings(EqualSpringsReport),
}

/// A `[continuous]` wing: transcendental solution, chain convergence, modes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WingReport {
    /// `clamped` or `spring`.
    pub root: String,
    /// `free`, `clamped` or `spring`.
    pub tip: String,
    /// β of a tip spring.
    pub tip_beta: Option<f64>,
    /// β of the root spring (0 when clamped).
    pub beta: Option<f64>,
    /// The certified solution of the transcendental condition.
    pub transcendental: TranscendentalReport,
    /// The chain's lowest root per N.
    pub chain: Vec<ChainRowReport>,
    /// The best estimate from the chains (Richardson on the largest N).
    pub extrapolated_qbar: Option<f64>,
    /// Its λL.
    pub extrapolated_lambda_l: Option<f64>,
    /// The divergence dynamic pressure, with the wing's physical data.
    pub q_divergence: Option<f64>,
    /// The model's chain mode, (x/L, θ) at the segment centres.
    pub chain_mode: Vec<[Option<f64>; 2]>,
    /// The continuous mode, (x/L, θ) at 11 points.
    pub continuous_mode: Vec<[Option<f64>; 2]>,
}

/// λL certified from the transcendental condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TranscendentalReport {
    /// λL ≥ this.
    pub lambda_l_lo: Option<f64>,
    /// λL ≤ this.
    pub lambda_l_hi: Option<f64>,
    /// q̄_D = (λL)².
    pub qbar: Option<f64>,
    /// The exact rational bracket on λL.
    #[serde(with = "crate::report::exact::pair")]
    #[schemars(with = "[String; 2]")]
    pub lambda_l_bracket: [Q; 2],
}

/// The lowest root of one chain model Δ_N.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ChainRowReport {
    /// N.
    pub elements: usize,
    /// Exact lower end of the root's bracket.
    #[serde(with = "crate::report::exact::rational")]
    #[schemars(with = "String")]
    pub qbar_lo: Q,
    /// Exact upper end.
    #[serde(with = "crate::report::exact::rational")]
    #[schemars(with = "String")]
    pub qbar_hi: Q,
    /// The root.
    pub qbar: Option<f64>,
    /// √q̄.
    pub lambda_l: Option<f64>,
    /// Richardson extrapolation with the previous N.
    pub richardson_qbar: Option<f64>,
}

/// The equal-springs table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EqualSpringsReport {
    /// One row per stiffness ratio.
    pub equal_springs: Vec<EqualSpringsRow>,
}

/// A wing between two equal springs of stiffness ratio kb/GJ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EqualSpringsRow {
    /// kb/GJ.
    pub stiffness_ratio: Option<f64>,
    /// GJ/(kb).
    pub beta: Option<f64>,
    /// λb ≥ this (certified).
    pub lambda_l_lo: Option<f64>,
    /// λb ≤ this (certified).
    pub lambda_l_hi: Option<f64>,
    /// q̄_D = (λb)².
    pub qbar: Option<f64>,
}

fn point(&(x, t): &(f64, f64)) -> [Option<f64>; 2] {
    [finite(x), finite(t)]
}

fn root_beta(root: &RootCondition) -> Q {
    match root {
        RootCondition::Clamped => int(0),
        RootCondition::Spring { beta } => beta.clone(),
    }
}

impl EqualSpringsReport {
    /// λb and q̄_D = (λb)² per stiffness ratio kb/GJ (each in [1e-6, 1e6]).
    pub fn new(ratios: &[Q]) -> Result<Self, ReportError> {
        if ratios.len() > MAX_RATIOS {
            return Err(ReportError::TooManyRatios { max: MAX_RATIOS });
        }
        let mut rows = Vec::new();
        for s in ratios {
            if *s <= int(0) || *s > int(1_000_000) || *s < rat(1, 1_000_000) {
                return Err(ReportError::RatioOutOfRange { ratio: s.clone() });
            }
            let beta = int(1) / s;
            let (lo, hi) = certified_root(&beta, &TipCondition::Spring { beta: beta.clone() }, 56);
            let (lo, hi) = (q_to_f64(&lo).next_down(), q_to_f64(&hi).next_up());
            let x = 0.5 * (lo + hi);
            let s = q_to_f64(s);
            rows.push(EqualSpringsRow {
                stiffness_ratio: finite(s),
                beta: finite(1.0 / s),
                lambda_l_lo: finite(lo),
                lambda_l_hi: finite(hi),
                qbar: finite(x * x),
            });
        }
        Ok(EqualSpringsReport { equal_springs: rows })
    }

    /// The text table.
    pub fn text(&self) -> String {
        let mut out = String::from(
            "Uniform wing between equal torsion springs k: 2βx cos x + (β² − x²) sin x = 0, x = λb, β = kb/GJ\n",
        );
        let _ = writeln!(
            out,
            "{:>12}  {:>12}  {:>34}  {:>14}",
            "kb/GJ", "GJ/(kb)", "λb (certified)", "q̄_D = (λb)²"
        );
        for r in &self.equal_springs {
            let s = shown(r.stiffness_ratio);
            let _ = writeln!(
                out,
                "{s:>12.6}  {:>12.6}  [{:.14}, {:.14}]  {:>14.10}",
                1.0 / s,
                shown(r.lambda_l_lo),
                shown(r.lambda_l_hi),
                shown(r.qbar)
            );
        }
        out
    }
}

impl WingReport {
    /// The wing `spec` by its chains of `elements` segments (default
    /// [`DEFAULT_ELEMENTS`]), each root to `bits` bits, and directly.
    pub fn new(spec: &ContinuousSpec, elements: &[usize], bits: u32) -> Result<Self, ReportError> {
        let sizes = if elements.is_empty() {
            DEFAULT_ELEMENTS.to_vec()
        } else {
            elements.to_vec()
        };
        if let Some(&bad) = sizes.iter().find(|&&n| n == 0 || n > MAX_CHAIN) {
            return Err(ReportError::ChainSizeOutOfRange { n: bad, max: MAX_CHAIN });
        }
        if sizes.len() > 64 {
            return Err(ReportError::TooManyChainSizes { max: 64 });
        }
        if !(MIN_BITS..=MAX_BITS).contains(&bits) {
            return Err(ReportError::BitsOutOfRange { bits });
        }
        let rows = convergence(&sizes, &spec.root, &spec.tip, bits);
        let (lo_q, hi_q) = certified_root(&root_beta(&spec.root), &spec.tip, 64);
        let (lo, hi) = (q_to_f64(&lo_q).next_down(), q_to_f64(&hi_q).next_up());
        let lambda = 0.5 * (lo + hi);
        let exact_qbar = lambda * lambda;
        let best = rows.last().map(|r| r.richardson.unwrap_or(r.root.value()));
        let to_q = spec.qbar_to_q().map(|k| q_to_f64(&k));
        Ok(WingReport {
            root: match &spec.root {
                RootCondition::Clamped => "clamped",
                RootCondition::Spring { .. } => "spring",
            }
            .into(),
            tip: match spec.tip {
                TipCondition::Free => "free",
                TipCondition::Clamped => "clamped",
                TipCondition::Spring { .. } => "spring",
            }
            .into(),
            tip_beta: match &spec.tip {
                TipCondition::Spring { beta } => finite(q_to_f64(beta)),
                _ => None,
            },
            beta: finite(beta_of(&spec.root)),
            transcendental: TranscendentalReport {
                lambda_l_lo: finite(lo),
                lambda_l_hi: finite(hi),
                qbar: finite(exact_qbar),
                lambda_l_bracket: [lo_q.clone(), hi_q.clone()],
            },
            chain: rows
                .iter()
                .map(|r| ChainRowReport {
                    elements: r.elements,
                    qbar_lo: r.root.lo.clone(),
                    qbar_hi: r.root.hi.clone(),
                    qbar: finite(r.root.value()),
                    lambda_l: finite(r.lambda_l),
                    richardson_qbar: r.richardson.and_then(finite),
                })
                .collect(),
            extrapolated_qbar: best.and_then(finite),
            extrapolated_lambda_l: best.and_then(|b| finite(b.sqrt())),
            q_divergence: to_q.and_then(|k| finite(k * exact_qbar)),
            chain_mode: chain_mode(spec.elements, &spec.root, &spec.tip)
                .iter()
                .map(point)
                .collect(),
            continuous_mode: analytic_mode(&spec.root, &spec.tip, 11).iter().map(point).collect(),
        })
    }

    /// The text report, headed by the model's title.
    pub fn text(&self, title: &str, spec: &ContinuousSpec) -> String {
        let t = &self.transcendental;
        let (lo, hi) = (shown(t.lambda_l_lo), shown(t.lambda_l_hi));
        let exact_qbar = shown(t.qbar);
        let lambda = 0.5 * (lo + hi);
        let beta = shown(self.beta);
        let mut s = format!("{title}\n");
        let _ = writeln!(
            s,
            "Uniform wing in torsion, q̄ = q c e c_lα L²/GJ = (λL)²; {}",
            condition(spec)
        );
        let _ = writeln!(
            s,
            "\nDirect: λL ∈ [{lo:.15}, {hi:.15}] (certified: bisection, Taylor series with rigorous error bounds), q̄_D = {exact_qbar:.10}"
        );
        let _ = writeln!(
            s,
            "\nChain of N segments (exact lowest root of Δ_N by Sturm-type counts of leading minors):"
        );
        let _ = writeln!(
            s,
            "{:>6}  {:>16}  {:>14}  {:>16}  {:>10}",
            "N", "q̄₁(N)", "λL", "Richardson q̄", "error"
        );
        for r in &self.chain {
            let v = shown(r.qbar);
            let _ = writeln!(
                s,
                "{:>6}  {:>16.12}  {:>14.10}  {:>16}  {:>10.2e}",
                r.elements,
                v,
                shown(r.lambda_l),
                r.richardson_qbar
                    .map(|x| format!("{x:.12}"))
                    .unwrap_or_else(|| "-".into()),
                r.richardson_qbar.unwrap_or(v) - exact_qbar
            );
        }
        if let Some(b) = self.extrapolated_qbar {
            let _ = writeln!(
                s,
                "Extrapolated: q̄_D = {b:.12}, λL = {:.10} (direct {lambda:.10}, difference {:.1e})",
                b.sqrt(),
                b.sqrt() - lambda
            );
        }
        if let Some(q) = self.q_divergence {
            let _ = writeln!(s, "Divergence dynamic pressure q_D = q̄_D·GJ/(c e c_lα L²) = {q:.6}");
        }
        let mode_formula = match spec.tip {
            TipCondition::Free => "θ(x)/θ(tip) = cos(λL(1 − x/L))",
            TipCondition::Clamped => "θ(x)/θ_max = sin(λL(1 − x/L))",
            TipCondition::Spring { .. } => "θ(x)/θ_max ∝ β_r cos(λx) + sin(λx)/(λL)",
        };
        let _ = writeln!(
            s,
            "\nDivergence mode: the {}-segment chain of the model file vs the continuous {mode_formula}:",
            spec.elements
        );
        let _ = writeln!(s, "{:>8}  {:>10}  {:>10}", "x/L", "chain", "continuous");
        let exact: Vec<f64> = self
            .chain_mode
            .iter()
            .map(|[x, _]| {
                let x = shown(*x);
                let arg = lambda * (1.0 - x);
                match spec.tip {
                    TipCondition::Free => arg.cos(),
                    TipCondition::Clamped => arg.sin(),
                    TipCondition::Spring { .. } => beta * (lambda * x).cos() + (lambda * x).sin() / lambda,
                }
            })
            .collect();
        // Scaled like the chain's: at the last centre, or the largest sample.
        let scale = match spec.tip {
            TipCondition::Free => exact.last().copied().unwrap_or(1.0),
            _ => exact
                .iter()
                .copied()
                .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m }),
        };
        for ([x, t], e) in self.chain_mode.iter().zip(&exact) {
            let _ = writeln!(s, "{:>8.4}  {:>10.5}  {:>10.5}", shown(*x), shown(*t), e / scale);
        }
        s
    }
}

/// The boundary conditions and the transcendental condition, in words.
fn condition(spec: &ContinuousSpec) -> String {
    match (&spec.root, &spec.tip) {
        (RootCondition::Clamped, TipCondition::Free) => "clamped root, free tip: cos λL = 0".to_string(),
        (RootCondition::Spring { beta }, TipCondition::Free) => {
            format!("root spring, β = {}, free tip: β λL tan λL = 1", format_rational(beta))
        }
        (RootCondition::Clamped, TipCondition::Clamped) => "clamped root, supported tip: sin λL = 0".to_string(),
        (RootCondition::Spring { beta }, TipCondition::Clamped) => format!(
            "root spring, β = {}, supported tip: sin λL + β λL cos λL = 0",
            format_rational(beta)
        ),
        (root, TipCondition::Spring { beta: t }) => format!(
            "root β = {}, tip spring β = {} (β = GJ/(K L); the homework's kL/GJ = 1/β): (β_r β_t (λL)² − 1) sin λL − (β_r + β_t) λL cos λL = 0",
            format_rational(&root_beta(root)),
            format_rational(t)
        ),
    }
}
