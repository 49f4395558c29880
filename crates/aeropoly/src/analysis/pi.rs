//! Δ with π kept as a symbol, for display: the determinant of the model's
//! [`PiForm`], checked to give exactly the analysed Δ once π's rational is
//! substituted, and the one place the reports ask which Δ to print.

use super::closed_form::ClosedForm;
use super::param_poly::{ParamPoly, output_numerator};
use super::symbolic::bounded_closed_form;

/// The kept Δ gets its closed form only up to this degree in the variable and
/// this many terms: factoring with π kept grows fast (a dense 5 × 5 K takes
/// minutes), and past it the rational Δ's closed form is shown instead.
const MAX_DEGREE: usize = 3;
/// See [`MAX_DEGREE`].
const MAX_TERMS: usize = 40;
use super::types::{Analysis, PiCharacteristic};
use crate::matrix::{determinant, solve};
use crate::model::Model;
use crate::model::PiForm;
use crate::model::expr::pi;
use crate::poly::{MPoly, Symbols};

/// Δ of `form` with π kept, its closed form, and the response and output
/// numerators with π kept, if substituting π's rational gives exactly what
/// `a` analysed (else `None`: the reports then print the rational ones).
pub(super) fn pi_characteristic(form: &PiForm, model: &Model, a: &Analysis) -> Option<PiCharacteristic> {
    let v = form.symbols.names().len() - 1;
    let rhs: Vec<Vec<MPoly>> = form.inputs.iter().map(|i| i.rhs.clone()).collect();
    let (kept, nums) = if rhs.is_empty() {
        (determinant(&form.stiffness), Vec::new())
    } else {
        solve(&form.stiffness, &rhs)?
    };
    let agrees = |kept: &ParamPoly, analysed: &ParamPoly| {
        MPoly::from_upoly_in(kept, 0).substitute(v, &pi()) == MPoly::from_upoly_in(analysed, 0)
    };
    let kept = kept.to_upoly_in(0);
    let responses: Vec<Vec<ParamPoly>> = nums
        .iter()
        .map(|v| v.iter().map(|p| p.to_upoly_in(0)).collect())
        .collect();
    let responses_agree = a.responses.len() == responses.len()
        && a.responses
            .iter()
            .zip(&responses)
            .all(|((_, an), kn)| an.len() == kn.len() && kn.iter().zip(an).all(|(k, x)| agrees(k, x)));
    if !agrees(&kept, &a.characteristic) || !responses_agree || form.outputs.len() != a.outputs.len() {
        return None;
    }
    let mut outputs = Vec::new();
    for (o, analysed) in form.outputs.iter().zip(&a.outputs) {
        let numerator = output_numerator(o, &kept, responses.get(o.input)?);
        if !agrees(&numerator, &analysed.numerator) {
            return None;
        }
        outputs.push((numerator, o.rigid.to_upoly_in(0)));
    }
    let crossovers = model
        .crossovers
        .iter()
        .filter(|_| !outputs.is_empty())
        .map(|c| outputs[c.outputs[0]].0.sub(&outputs[c.outputs[1]].0))
        .collect();
    let output_closed_forms = a
        .outputs
        .iter()
        .zip(&outputs)
        .filter(|(_, (n, _))| small(n))
        .filter_map(|(o, (n, _))| Some((o.name.clone(), bounded_closed_form(n)?)))
        .collect();
    Some(PiCharacteristic {
        symbols: form.symbols.clone(),
        closed_form: small(&kept).then(|| bounded_closed_form(&kept)).flatten(),
        characteristic: kept,
        responses,
        outputs,
        crossovers,
        output_closed_forms,
    })
}

fn small(p: &ParamPoly) -> bool {
    p.degree().is_none_or(|d| d <= MAX_DEGREE) && p.coeffs().iter().map(MPoly::len).sum::<usize>() <= MAX_TERMS
}

impl Analysis {
    /// Δ as the reports print it, with the symbols to print it by: with π
    /// kept when the model has it, else [`Analysis::characteristic`] over
    /// `symbols` (the model's).
    pub fn shown_characteristic<'a>(&'a self, symbols: &'a Symbols) -> (&'a ParamPoly, &'a Symbols) {
        match &self.pi {
            Some(p) => (&p.characteristic, &p.symbols),
            None => (&self.characteristic, symbols),
        }
    }

    /// Δ's closed form as the reports print it (π kept when the model has
    /// it and Δ is small enough to factor with π kept, else the rational Δ's),
    /// with the symbols to print it by.
    pub fn shown_closed_form<'a>(&'a self, symbols: &'a Symbols) -> (Option<&'a ClosedForm>, &'a Symbols) {
        match self
            .pi
            .as_ref()
            .and_then(|p| Some((p.closed_form.as_ref()?, &p.symbols)))
        {
            Some((cf, syms)) => (Some(cf), syms),
            None => (self.symbolic.characteristic.as_ref(), symbols),
        }
    }
}

impl Analysis {
    /// The symbols to print every shown polynomial by: the model's, with π
    /// after them when the analysis keeps π.
    pub fn shown_symbols<'a>(&'a self, symbols: &'a Symbols) -> &'a Symbols {
        self.pi.as_ref().map_or(symbols, |p| &p.symbols)
    }

    /// The response numerators of input `i` as the reports print them (π kept
    /// when the analysis keeps it).
    pub fn shown_response(&self, i: usize) -> &[ParamPoly] {
        match &self.pi {
            Some(p) => &p.responses[i],
            None => &self.responses[i].1,
        }
    }

    /// Output `i`'s numerator and rigid value as the reports print them.
    pub fn shown_output(&self, i: usize) -> (&ParamPoly, &ParamPoly) {
        match &self.pi {
            Some(p) => (&p.outputs[i].0, &p.outputs[i].1),
            None => (&self.outputs[i].numerator, &self.outputs[i].rigid),
        }
    }

    /// Crossover `i`'s polynomial as the reports print it.
    pub fn shown_crossover(&self, i: usize) -> &ParamPoly {
        match &self.pi {
            Some(p) => &p.crossovers[i],
            None => &self.crossovers[i].poly,
        }
    }

    /// Output `name`'s closed form as the reports print it: with π kept when
    /// the analysis has it, else `cf` (the rational one) over `symbols`.
    pub fn shown_output_closed_form<'a>(
        &'a self,
        name: &str,
        cf: &'a ClosedForm,
        symbols: &'a Symbols,
    ) -> (&'a ClosedForm, &'a Symbols) {
        self.pi
            .as_ref()
            .and_then(|p| Some((&p.output_closed_forms.iter().find(|(n, _)| n == name)?.1, &p.symbols)))
            .unwrap_or((cf, symbols))
    }
}
