//! Δ with π kept as a symbol, for display: the determinant of the model's
//! [`PiForm`], checked to give exactly the analysed Δ once π's rational is
//! substituted, and the one place the reports ask which Δ to print.

use super::closed_form::ClosedForm;
use super::param_poly::ParamPoly;
use super::params::bounded_closed_form;

/// The kept Δ gets its closed form only up to this degree in the variable and
/// this many terms: factoring with π kept grows fast (a dense 5 × 5 K takes
/// minutes), and past it the rational Δ's closed form is shown instead.
const MAX_DEGREE: usize = 3;
/// See [`MAX_DEGREE`].
const MAX_TERMS: usize = 40;
use super::types::{Analysis, PiCharacteristic};
use crate::matrix::determinant;
use crate::model::PiForm;
use crate::model::expr::pi;
use crate::poly::{MPoly, Symbols};

/// Δ of `form` with π kept, and its closed form, if substituting π's
/// rational gives exactly `characteristic` (else `None`: the reports then
/// print the rational Δ).
pub(super) fn pi_characteristic(form: &PiForm, characteristic: &ParamPoly) -> Option<PiCharacteristic> {
    let v = form.symbols.names().len() - 1;
    let kept = determinant(&form.stiffness);
    if kept.substitute(v, &pi()) != MPoly::from_upoly_in(characteristic, 0) {
        return None;
    }
    let kept = kept.to_upoly_in(0);
    Some(PiCharacteristic {
        symbols: form.symbols.clone(),
        closed_form: small(&kept).then(|| bounded_closed_form(&kept)).flatten(),
        characteristic: kept,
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
