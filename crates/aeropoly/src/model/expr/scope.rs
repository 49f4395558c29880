//! How names resolve while an expression is read ([`Binding`], [`Scope`]) and
//! the "did you mean" suggestion for a name that does not.

use crate::domain::Q;
use crate::poly::MPoly;

/// What a name stands for while parsing.
#[derive(Clone, Debug, PartialEq)]
pub enum Binding {
    /// A polynomial variable with this index.
    Var(usize),
    /// A fixed exact value (a bound parameter).
    Value(Q),
    /// A bound parameter whose value keeps π as a symbol (a polynomial in
    /// π's variable only).
    Poly(MPoly),
    /// A known name that may not appear here (with the reason shown to the user).
    Forbidden(String),
}

impl Binding {
    /// A bound parameter's binding: [`Binding::Value`] for a constant, else
    /// [`Binding::Poly`].
    pub fn of_value(v: &MPoly) -> Binding {
        match v.as_constant() {
            Some(c) => Binding::Value(c),
            None => Binding::Poly(v.clone()),
        }
    }
}

/// Resolves symbol names; the model builds one per context (matrix entry,
/// load vector, output).
pub trait Scope {
    /// What `name` means here, or `None` if it is unknown.
    fn resolve(&self, name: &str) -> Option<Binding>;
    /// All names that would resolve, for "did you mean" hints.
    fn known_names(&self) -> Vec<String>;
}

/// The known name closest to `name` by edit distance, if it is close enough
/// to be a likely typo.
pub fn closest(name: &str, known: &[String]) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    known
        .iter()
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k.clone())
}

/// Optimal string alignment distance: insertions, deletions, substitutions
/// and transpositions of neighbours (`rsh` → `rhs`) each cost 1.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, x) in d[0].iter_mut().enumerate() {
        *x = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}
