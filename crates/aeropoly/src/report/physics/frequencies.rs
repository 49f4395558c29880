//! The `frequencies` report: natural frequencies ω(q̄) from
//! det(K(q̄) − ω²M) = 0 over a grid of q̄, and its text table.

use std::fmt::Write;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::super::root::finite;
use super::{ReportError, shown};
use crate::analysis::{AnalysisOptions, analyze};
use crate::domain::{Q, int, rat};
use crate::model::Model;
use crate::numeric::{f64_to_q, q_to_f64};
use crate::physics::frequencies::{frequency_polynomial, sweep};
use crate::poly::Symbols;

/// The most steps of a frequency sweep.
pub const MAX_STEPS: usize = 1000;

/// The JSON report of `aeropoly frequencies`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequenciesReport {
    /// det(K(q̄) − ω²M) with `omega2` = ω².
    pub frequency_polynomial: String,
    /// The lowest frequency at q̄ = 0.
    pub omega_ref: Option<f64>,
    /// One row per q̄ of the grid.
    pub sweep: Vec<FrequencyRowReport>,
}

/// The squared frequencies at one q̄.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequencyRowReport {
    /// q̄, exact.
    #[serde(with = "crate::report::exact::rational")]
    #[schemars(with = "String")]
    pub qbar: Q,
    /// The real squared frequencies ω², ascending.
    pub omega2: Vec<Option<f64>>,
    /// ω/ω_ref for each (null where ω² < 0).
    pub ratio: Vec<Option<f64>>,
    /// Pairs of complex ω².
    pub complex_pairs: usize,
}

impl FrequenciesReport {
    /// The sweep of `model` from q̄ = 0 to `qbar_max` (default 1.25 × the
    /// divergence, or 1) in `steps` steps.
    pub fn new(model: &Model, qbar_max: Option<Q>, steps: usize) -> Result<Self, ReportError> {
        let Some(mass) = model.mass.clone() else {
            return Err(ReportError::MissingSection("mass matrix (`mass = [[...]]`)"));
        };
        if !model.free_symbols().is_empty() {
            return Err(ReportError::FreeSymbols(model.free_symbols().to_vec()));
        }
        if (0..mass.rows()).any(|i| mass.row(i).iter().any(|e| e.as_constant().is_none())) {
            return Err(ReportError::MassNotConstant);
        }
        if steps == 0 || steps > MAX_STEPS {
            return Err(ReportError::StepsOutOfRange { steps, max: MAX_STEPS });
        }
        let w = model.symbols.names().len();
        let mut names = model.symbols.names().to_vec();
        names.push("omega2".into());
        let syms = Symbols::new(names);
        let f = frequency_polynomial(&model.stiffness, &mass, w).ok_or(ReportError::MassSize)?;
        let max = match qbar_max {
            Some(m) if m > int(0) => m,
            Some(m) => return Err(ReportError::QbarMaxNotPositive(m)),
            None => {
                let a = analyze(model, &AnalysisOptions::default());
                a.roots
                    .as_ref()
                    .and_then(|r| r.divergence().ok().map(|c| c.root.value * 1.25))
                    .and_then(|v| f64_to_q(v).map(|q| crate::algo::simplest_rational_between(&(&q * rat(99, 100)), &q)))
                    .unwrap_or_else(|| int(1))
            }
        };
        let grid: Vec<Q> = (0..=steps).map(|i| &max * int(i as i64) / int(steps as i64)).collect();
        let (omega_ref, rows) = sweep(&f, w, &grid).ok_or(ReportError::NoPositiveFrequency)?;
        Ok(FrequenciesReport {
            frequency_polynomial: f.to_text(&syms),
            omega_ref: finite(omega_ref),
            sweep: rows
                .iter()
                .map(|r| FrequencyRowReport {
                    qbar: r.qbar.clone(),
                    omega2: r.omega2.iter().map(|&x| finite(x)).collect(),
                    ratio: r.ratio.iter().map(|&x| finite(x)).collect(),
                    complex_pairs: r.complex_pairs,
                })
                .collect(),
        })
    }

    /// The text table, headed by the model's title.
    pub fn text(&self, title: &str) -> String {
        let mut s = format!("{title}\n");
        let _ = writeln!(s, "det(K(q̄) − ω²M) = {}   (omega2 = ω²)", self.frequency_polynomial);
        let _ = writeln!(s, "ω_ref = {:.6} (lowest frequency at q̄ = 0)\n", shown(self.omega_ref));
        let _ = writeln!(
            s,
            "{:>10}  {:<40}  ω/ω_ref (1 = lowest, 2, …; * below 0: ω² < 0)",
            "q̄", "ω²"
        );
        let top = self
            .sweep
            .iter()
            .flat_map(|r| r.ratio.iter().flatten().copied())
            .fold(1.0_f64, f64::max);
        for r in &self.sweep {
            let mut w2: Vec<String> = r.omega2.iter().map(|x| format!("{:.5}", shown(*x))).collect();
            if r.complex_pairs > 0 {
                w2.push(format!("{} complex pair(s)", r.complex_pairs));
            }
            let mut bar = [' '; 41];
            for (i, x) in r.ratio.iter().enumerate() {
                let (pos, c) = match x {
                    Some(x) => (
                        (x / top * 40.0).round() as usize,
                        char::from_digit(((i + 1) % 10) as u32, 10).unwrap_or('#'),
                    ),
                    None => (0, '*'),
                };
                bar[pos.min(40)] = c;
            }
            let qbar = q_to_f64(&r.qbar);
            let _ = writeln!(
                s,
                "{qbar:>10.5}  {:<40}  |{}",
                w2.join(", "),
                bar.iter().collect::<String>()
            );
        }
        s
    }
}
