//! Reading a model from TOML text.
//!
//! The document is walked with `toml_edit`, which keeps every value's byte
//! span and its text as written: numbers are read from that text, so `0.4`
//! is 2/5 exactly (a TOML float never passes through `f64`), and every error
//! names its line and column. Unknown keys are errors: a typo must not
//! silently drop a matrix.

use std::collections::HashMap;
use std::ops::Range;

use thiserror::Error;
use toml_edit::{Item, TableLike, Value};

use super::expr::{
    Binding, ExprError, ExprErrorKind, PI_DIGITS, Scope, closest, parse_expression, parse_fraction, uses_pi,
};
use super::model::{Crossover, Expected, ExpectedOutput, Input, Model, Output, PrintedNumber};
use crate::domain::{Q, RationalError, parse_rational};
use crate::matrix::Matrix;
use crate::poly::{MPoly, Symbols, gcd, reduce_fraction};

/// An entry as read: numerator and denominator (1 unless it divides by a symbol).
type Frac = (MPoly, MPoly);

fn one() -> MPoly {
    MPoly::constant(Q::from_integer(1.into()))
}

fn frac_add(a: &Frac, b: &Frac) -> Frac {
    if a.0.is_zero() {
        return b.clone();
    }
    if b.0.is_zero() {
        return a.clone();
    }
    if a.1 == b.1 {
        return (a.0.add(&b.0), a.1.clone());
    }
    let n = a.0.mul(&b.1).add(&b.0.mul(&a.1));
    reduce_fraction(&n, &a.1.mul(&b.1)).expect("non-zero denominators")
}

/// Whether a denominator is 1, without building the polynomial 1 (the
/// loader asks this once per matrix entry).
fn is_unit(p: &MPoly) -> bool {
    p.len() == 1 && p.as_constant().is_some_and(|c| num_traits::One::is_one(&c))
}

/// Least common multiple of two normalised denominators.
fn lcm(a: &MPoly, b: &MPoly) -> MPoly {
    if is_unit(b) || a == b {
        return a.clone();
    }
    if is_unit(a) {
        return b.clone();
    }
    a.mul(&b.exact_div(&gcd(a, b)).expect("the gcd divides"))
}

/// A 1-based line and column in the model file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Location {
    /// Line, from 1.
    pub line: usize,
    /// Column (in characters), from 1.
    pub column: usize,
}

impl Location {
    /// The location of byte `offset` in `src`.
    pub fn of_offset(src: &str, offset: usize) -> Location {
        let offset = offset.min(src.len());
        let before = &src[..src.floor_char_boundary(offset)];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Location {
            line,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

/// What is wrong with a model file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelErrorKind {
    /// The text is not valid TOML.
    #[error("invalid TOML: {0}")]
    Toml(String),
    /// A key the format does not have.
    #[error("unknown key `{key}`{}", .suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownKey {
        /// The key as written.
        key: String,
        /// The closest valid key.
        suggestion: Option<String>,
    },
    /// A required key is absent.
    #[error("missing key `{0}`")]
    MissingKey(&'static str),
    /// A value of the wrong TOML type.
    #[error("expected {expected}, found {found}")]
    WrongType {
        /// What was expected.
        expected: &'static str,
        /// The TOML type found.
        found: String,
    },
    /// A matrix with the wrong number of rows.
    #[error("expected {expected} rows (one per dof), found {found}")]
    WrongRows {
        /// Rows expected.
        expected: usize,
        /// Rows found.
        found: usize,
    },
    /// A matrix row with the wrong number of entries.
    #[error("row {row} has {found} entries, expected {expected}")]
    WrongColumns {
        /// 1-based row.
        row: usize,
        /// Entries expected.
        expected: usize,
        /// Entries found.
        found: usize,
    },
    /// A vector with the wrong number of entries.
    #[error("expected {expected} entries (one per dof), found {found}")]
    WrongLength {
        /// Entries expected.
        expected: usize,
        /// Entries found.
        found: usize,
    },
    /// A number that could not be read.
    #[error("{0}")]
    Number(RationalError),
    /// A TOML `inf` or `nan`.
    #[error("`{0}` is not a finite number")]
    NotFinite(String),
    /// A bad expression.
    #[error("{0}")]
    Expression(ExprError),
    /// `dofs = []`.
    #[error("a model needs at least one dof")]
    NoDofs,
    /// A name that is not an identifier.
    #[error("`{0}` is not a valid name (letters, digits and `_`, starting with a letter or `_`)")]
    InvalidName(String),
    /// `stiffness` and `structural`/`aerodynamic` in one table.
    #[error(
        "`stiffness` and `{0}` describe the same matrix: give K either as `stiffness` or as `structural`/`aerodynamic` (K = K_S − q̄·K_A), not both in one table"
    )]
    BothForms(&'static str),
    /// A name used twice.
    #[error("the name `{name}` is already used as {previous}")]
    DuplicateName {
        /// The name.
        name: String,
        /// What it already names.
        previous: &'static str,
    },
    /// No way of giving K was used.
    #[error("no stiffness matrix: give `stiffness`, `structural`/`aerodynamic`, or `[[element]]`s")]
    NoStiffness,
    /// An element dof that is not a model dof.
    #[error("`{name}` is not a dof of the model{}", .hint.as_deref().map(|h| format!(" ({h})")).unwrap_or_default())]
    UnknownDof {
        /// The name.
        name: String,
        /// A hint (a suggestion, or how to ground a spring).
        hint: Option<String>,
    },
    /// Every equation declared a constraint.
    #[error("every equation is declared a constraint: at least one dof must keep its own equation")]
    AllConstraints,
    /// An element with no matrix.
    #[error("an element needs `structural`, `aerodynamic` or `stiffness`")]
    EmptyElement,
    /// An output or crossover naming a missing input or output.
    #[error("there is no {what} named `{name}`{}", .suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownReference {
        /// `input` or `output`.
        what: &'static str,
        /// The name used.
        name: String,
        /// The closest existing one.
        suggestion: Option<String>,
    },
    /// An output whose input is ambiguous.
    #[error("the model has several inputs: say which one with `input = \"...\"`")]
    AmbiguousInput,
    /// An output that is not linear in the dofs.
    #[error("an output must be linear in the dofs: `{0}` is not")]
    NonlinearOutput(String),
    /// A crossover not naming exactly two outputs.
    #[error("a crossover compares exactly two outputs, found {0}")]
    CrossoverArity(usize),
    /// `--set` naming nothing in the model.
    #[error("`{name}` is neither a parameter nor a free symbol of the model{}", .suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownOverride {
        /// The name.
        name: String,
        /// The closest parameter or free symbol.
        suggestion: Option<String>,
    },
    /// A symbol declared free and also given a value.
    #[error("`{0}` is declared free and also given a value in [parameters]")]
    FreeAndBound(String),
    /// Parameters defined from each other in a cycle.
    #[error("`{0}` is defined in terms of itself (a cycle among the parameters)")]
    CyclicParameter(String),
    /// More dofs than the limit.
    #[error("the model has {found} dofs, more than the limit {limit} (raise it with --max-dofs)")]
    TooManyDofs {
        /// Dofs found.
        found: usize,
        /// The limit.
        limit: usize,
    },
    /// A value the format does not accept, with the reason.
    #[error("{0}")]
    InvalidValue(String),
}

/// A model-file error: what, where in the file, and which entry.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}{}: {kind}", .location.map(|l| format!("{}:{}: ", l.line, l.column)).unwrap_or_default(), .entry)]
pub struct ModelError {
    /// What is wrong.
    pub kind: ModelErrorKind,
    /// The entry, e.g. `stiffness, row 2, column 1` or `outputs.lift.expr`.
    pub entry: String,
    /// Where, if known.
    pub location: Option<Location>,
}

/// Options for reading a model.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// `--set NAME=VALUE` bindings, applied over `[parameters]` and `free`.
    pub overrides: Vec<(String, Q)>,
    /// Largest number of dofs accepted (0: the default [`MAX_DOFS`]).
    pub max_dofs: usize,
}

/// Default limit on the number of dofs.
pub const MAX_DOFS: usize = 2000;

// The key tables of the unknown-key check; `schema.rs` builds the JSON Schema from them.
pub(crate) const TOP_KEYS: &[&str] = &[
    "title",
    "description",
    "variable",
    "dofs",
    "stiffness",
    "structural",
    "aerodynamic",
    "element",
    "free",
    "parameters",
    "inputs",
    "outputs",
    "crossover",
    "expected",
    // Physics extensions (src/model/continuous.rs, reference.rs; mass below).
    "mass",
    "reference",
    "continuous",
    "flap",
    "assumed_modes",
    // Equations that are constraints (src/analysis/constraints.rs).
    "constraints",
];
pub(crate) const EXPECTED_KEYS: &[&str] = &["characteristic", "real_roots", "divergence", "outputs"];
pub(crate) const EXPECTED_OUTPUT_KEYS: &[&str] = &["numerator", "reversal"];
const MATRIX_KEYS: [&str; 3] = ["stiffness", "structural", "aerodynamic"];
pub(crate) const ELEMENT_KEYS: &[&str] = &["name", "description", "dofs", "stiffness", "structural", "aerodynamic"];
pub(crate) const INPUT_KEYS: &[&str] = &["description", "rhs"];
pub(crate) const OUTPUT_KEYS: &[&str] = &["description", "input", "expr"];
pub(crate) const CROSSOVER_KEYS: &[&str] = &["name", "description", "outputs"];

/// Reads a model from TOML text.
///
/// ```
/// let src = r#"
/// title = "Two segments"
/// dofs = ["theta1", "theta2"]
/// stiffness = [["5 - qbar", -2], [-2, "2 - qbar"]]
/// "#;
/// let m = aeropoly::model::parse_model(src, &Default::default()).unwrap();
/// assert_eq!(m.size(), 2);
/// let bad = aeropoly::model::parse_model("dofs = [\"a\"]\nstifness = [[1]]", &Default::default());
/// assert!(bad.unwrap_err().to_string().contains("did you mean `stiffness`"));
/// ```
pub fn parse_model(src: &str, options: &LoadOptions) -> Result<Model, ModelError> {
    let doc = toml_edit::Document::parse(src).map_err(|e| ModelError {
        kind: ModelErrorKind::Toml(toml_message(src, &e)),
        entry: "file".into(),
        location: e.span().map(|s| Location::of_offset(src, s.start)),
    })?;
    // A `[continuous]` wing becomes its chain model before the rest is read.
    let flapped = super::flap::expand_flap(doc.as_table(), src)?;
    let first = flapped.as_ref().unwrap_or(doc.as_table());
    let expanded = super::continuous::expand(first, src)?;
    let top = expanded.as_ref().map_or(first, |(t, _)| t);
    let assumed = super::assumed_modes::expand(top, src)?;
    let top = assumed.as_ref().map_or(top, |(t, _)| t);
    let mut model = Loader {
        src,
        max_dofs: if options.max_dofs == 0 {
            MAX_DOFS
        } else {
            options.max_dofs
        },
        uses_pi: std::cell::Cell::new(false),
    }
    .load(top, &options.overrides)?;
    model.reference = super::reference::parse_reference(top, src)?;
    model.continuous = expanded.map(|(_, spec)| spec);
    model.assumed_modes = assumed.map(|(_, spec)| spec);
    Ok(model)
}

/// The parser's message, naming the key when it is a duplicate (the parser
/// points at it but does not say which).
fn toml_message(src: &str, e: &toml_edit::TomlError) -> String {
    let msg = e.message().trim().to_string();
    let key = e.span().and_then(|s| src.get(s.start..)).and_then(|rest| {
        let line = rest.lines().next()?;
        let key = line.split('=').next()?.trim().trim_matches(['[', ']']).trim();
        (!key.is_empty()).then(|| key.to_string())
    });
    match key {
        Some(k) if msg == "duplicate key" => format!("duplicate key `{k}` (a key may be given only once per table)"),
        _ => msg,
    }
}

/// A name and where it was written.
type NamedSpan = (String, Option<Range<usize>>);

struct Loader<'s> {
    src: &'s str,
    max_dofs: usize,
    /// Set when an expression used the constant π.
    uses_pi: std::cell::Cell<bool>,
}

/// Where names resolve while reading one kind of expression.
struct ModelScope<'a> {
    names: &'a HashMap<String, Binding>,
}

impl Scope for ModelScope<'_> {
    fn resolve(&self, name: &str) -> Option<Binding> {
        self.names.get(name).cloned()
    }
    fn known_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self.names.keys().cloned().collect();
        v.sort();
        v
    }
}

fn type_name(item: &Item) -> String {
    match item {
        Item::Value(v) => v.type_name().to_string(),
        other => other.type_name().to_string(),
    }
}

/// Unicode letters, digits and `_`, starting with a letter or `_` (`θ1`).
fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_') && chars.all(|c| c.is_alphanumeric() || c == '_')
}

impl Loader<'_> {
    fn err(&self, kind: ModelErrorKind, entry: impl Into<String>, span: Option<Range<usize>>) -> ModelError {
        ModelError {
            kind,
            entry: entry.into(),
            location: span.map(|s| Location::of_offset(self.src, s.start)),
        }
    }

    /// One table gives K in one form: `stiffness` beside `structural` or
    /// `aerodynamic` is refused (a user who wrote both would get K added twice).
    fn one_form(&self, table: &dyn TableLike) -> Result<(), ModelError> {
        if table.get("stiffness").is_none() {
            return Ok(());
        }
        match ["structural", "aerodynamic"]
            .into_iter()
            .find(|k| table.get(k).is_some())
        {
            Some(part) => Err(self.err(
                ModelErrorKind::BothForms(part),
                part,
                table.key(part).and_then(|k| k.span()),
            )),
            None => Ok(()),
        }
    }

    /// The statements the report makes about how the model was read.
    fn notes(&self, given: &[bool; 3]) -> Vec<String> {
        let mut notes = Vec::new();
        if self.uses_pi.get() {
            notes.push(format!(
                "π is the exact rational {PI_DIGITS} (within 1e-20 of π) in every polynomial and root of this model"
            ));
        }
        if given[0] && (given[1] || given[2]) {
            notes.push(
                "K = stiffness + structural − q̄·aerodynamic: the elements give K in both forms and they are added"
                    .to_string(),
            );
        }
        notes
    }

    fn check_keys(&self, table: &dyn TableLike, allowed: &[&str], prefix: &str) -> Result<(), ModelError> {
        for (key, _) in table.iter() {
            if !allowed.contains(&key) {
                let span = table.key(key).and_then(|k| k.span());
                let known: Vec<String> = allowed.iter().map(|s| s.to_string()).collect();
                return Err(self.err(
                    ModelErrorKind::UnknownKey {
                        key: key.to_string(),
                        suggestion: closest(key, &known),
                    },
                    format!("{prefix}{key}"),
                    span,
                ));
            }
        }
        Ok(())
    }

    fn string(&self, item: &Item, entry: &str) -> Result<String, ModelError> {
        match item.as_str() {
            Some(s) => Ok(s.to_string()),
            None => Err(self.err(
                ModelErrorKind::WrongType {
                    expected: "a string",
                    found: type_name(item),
                },
                entry,
                item.span(),
            )),
        }
    }

    fn string_list(&self, item: &Item, entry: &str) -> Result<Vec<NamedSpan>, ModelError> {
        let arr = item.as_array().ok_or_else(|| {
            self.err(
                ModelErrorKind::WrongType {
                    expected: "an array of strings",
                    found: type_name(item),
                },
                entry,
                item.span(),
            )
        })?;
        arr.iter()
            .map(|v| match v.as_str() {
                Some(s) => Ok((s.to_string(), v.span())),
                None => Err(self.err(
                    ModelErrorKind::WrongType {
                        expected: "a string",
                        found: v.type_name().into(),
                    },
                    entry,
                    v.span(),
                )),
            })
            .collect()
    }

    /// Reads a number or an expression string.
    fn scalar(&self, v: &Value, entry: &str, scope: &ModelScope) -> Result<MPoly, ModelError> {
        self.fraction(v, entry, scope, false).map(|(n, _)| n)
    }

    /// Reads a number or an expression string as N/D; with `fractions`,
    /// division by expressions in the free symbols and parameters is allowed.
    fn fraction(&self, v: &Value, entry: &str, scope: &ModelScope, fractions: bool) -> Result<Frac, ModelError> {
        match v {
            Value::Integer(i) => Ok((MPoly::constant(Q::from_integer((*i.value()).into())), one())),
            Value::Float(f) => {
                let raw = f
                    .span()
                    .map(|s| self.src[s].to_string())
                    .unwrap_or_else(|| f.value().to_string());
                if !f.value().is_finite() {
                    return Err(self.err(ModelErrorKind::NotFinite(raw), entry, v.span()));
                }
                parse_rational(&raw)
                    .map(|q| (MPoly::constant(q), one()))
                    .map_err(|e| self.err(ModelErrorKind::Number(e), entry, v.span()))
            }
            Value::String(s) => {
                if uses_pi(s.value(), scope) {
                    self.uses_pi.set(true);
                }
                let parsed = if fractions {
                    parse_fraction(s.value(), scope)
                } else {
                    parse_expression(s.value(), scope).map(|p| (p, one()))
                };
                parsed.map_err(|e| {
                    // Point inside the string when its text is the expression verbatim.
                    let span = v.span().map(|sp| {
                        let raw = &self.src[sp.clone()];
                        let verbatim = !raw.contains('\\') && !raw.starts_with("\"\"\"") && !raw.starts_with("'''");
                        if verbatim {
                            sp.start + 1 + e.span.start..sp.end
                        } else {
                            sp
                        }
                    });
                    self.err(ModelErrorKind::Expression(e), entry, span)
                })
            }
            other => Err(self.err(
                ModelErrorKind::WrongType {
                    expected: "a number or an expression string",
                    found: other.type_name().into(),
                },
                entry,
                other.span(),
            )),
        }
    }

    fn matrix(&self, item: &Item, entry: &str, n: usize, scope: &ModelScope) -> Result<Matrix<MPoly>, ModelError> {
        let rows = self.fraction_matrix(item, entry, n, scope, false)?;
        Ok(Matrix::from_rows(
            rows.into_iter()
                .map(|r| r.into_iter().map(|(x, _)| x).collect())
                .collect(),
        )
        .expect("square"))
    }

    fn fraction_matrix(
        &self,
        item: &Item,
        entry: &str,
        n: usize,
        scope: &ModelScope,
        fractions: bool,
    ) -> Result<Vec<Vec<Frac>>, ModelError> {
        let wrong = |found: String, span| {
            self.err(
                ModelErrorKind::WrongType {
                    expected: "a matrix (an array of rows)",
                    found,
                },
                entry,
                span,
            )
        };
        let rows = item.as_array().ok_or_else(|| wrong(type_name(item), item.span()))?;
        if rows.len() != n {
            return Err(self.err(
                ModelErrorKind::WrongRows {
                    expected: n,
                    found: rows.len(),
                },
                entry,
                item.span(),
            ));
        }
        let mut m = vec![vec![(MPoly::zero(), one()); n]; n];
        for (i, row) in rows.iter().enumerate() {
            let cells = row
                .as_array()
                .ok_or_else(|| wrong(format!("{} as row {}", row.type_name(), i + 1), row.span()))?;
            if cells.len() != n {
                return Err(self.err(
                    ModelErrorKind::WrongColumns {
                        row: i + 1,
                        expected: n,
                        found: cells.len(),
                    },
                    entry,
                    row.span(),
                ));
            }
            for (j, cell) in cells.iter().enumerate() {
                let e = self.fraction(
                    cell,
                    &format!("{entry}, row {}, column {}", i + 1, j + 1),
                    scope,
                    fractions,
                )?;
                m[i][j] = e;
            }
        }
        Ok(m)
    }

    fn vector(&self, item: &Item, entry: &str, n: usize, scope: &ModelScope) -> Result<Vec<Frac>, ModelError> {
        let arr = item.as_array().ok_or_else(|| {
            self.err(
                ModelErrorKind::WrongType {
                    expected: "an array",
                    found: type_name(item),
                },
                entry,
                item.span(),
            )
        })?;
        if arr.len() != n {
            return Err(self.err(
                ModelErrorKind::WrongLength {
                    expected: n,
                    found: arr.len(),
                },
                entry,
                item.span(),
            ));
        }
        arr.iter()
            .enumerate()
            .map(|(i, v)| self.fraction(v, &format!("{entry}, entry {}", i + 1), scope, true))
            .collect()
    }

    fn table<'t>(&self, item: &'t Item, entry: &str) -> Result<&'t dyn TableLike, ModelError> {
        item.as_table_like().ok_or_else(|| {
            self.err(
                ModelErrorKind::WrongType {
                    expected: "a table",
                    found: type_name(item),
                },
                entry,
                item.span(),
            )
        })
    }

    /// `[[key]]` tables or an inline array of tables `key = [{...}, ...]`.
    fn tables<'t>(&self, item: &'t Item, key: &str) -> Result<Vec<&'t dyn TableLike>, ModelError> {
        let wrong = |found: String, span| {
            self.err(
                ModelErrorKind::WrongType {
                    expected: "an array of tables (`[[...]]`)",
                    found,
                },
                key,
                span,
            )
        };
        if let Some(aot) = item.as_array_of_tables() {
            return Ok(aot.iter().map(|t| t as &dyn TableLike).collect());
        }
        let arr = item.as_array().ok_or_else(|| wrong(type_name(item), item.span()))?;
        arr.iter()
            .map(|v| {
                v.as_inline_table()
                    .map(|t| t as &dyn TableLike)
                    .ok_or_else(|| wrong(v.type_name().to_string(), v.span()))
            })
            .collect()
    }

    fn name(&self, name: &str, entry: &str, span: Option<Range<usize>>) -> Result<(), ModelError> {
        if is_identifier(name) {
            Ok(())
        } else {
            Err(self.err(ModelErrorKind::InvalidName(name.to_string()), entry, span))
        }
    }

    fn load(&self, top: &toml_edit::Table, overrides: &[(String, Q)]) -> Result<Model, ModelError> {
        self.check_keys(top, TOP_KEYS, "")?;
        let title = match top.get("title") {
            Some(t) => self.string(t, "title")?,
            None => "Untitled model".to_string(),
        };
        let description = top
            .get("description")
            .map(|d| self.string(d, "description"))
            .transpose()?;
        let variable = match top.get("variable") {
            Some(v) => {
                let s = self.string(v, "variable")?;
                self.name(&s, "variable", v.span())?;
                s
            }
            None => "qbar".to_string(),
        };

        // Every name in one table, so a clash is caught wherever it is.
        let mut used: HashMap<String, &'static str> = HashMap::new();
        used.insert(variable.clone(), "the variable");
        let mut claim = |name: &str, what: &'static str, entry: &str, span: Option<Range<usize>>| {
            self.name(name, entry, span.clone())?;
            if let Some(prev) = used.insert(name.to_string(), what) {
                return Err(self.err(
                    ModelErrorKind::DuplicateName {
                        name: name.to_string(),
                        previous: prev,
                    },
                    entry,
                    span,
                ));
            }
            Ok(())
        };

        let dofs_item = top
            .get("dofs")
            .ok_or_else(|| self.err(ModelErrorKind::MissingKey("dofs"), "dofs", Some(0..0)))?;
        let dof_list = self.string_list(dofs_item, "dofs")?;
        if dof_list.is_empty() {
            return Err(self.err(ModelErrorKind::NoDofs, "dofs", dofs_item.span()));
        }
        if dof_list.len() > self.max_dofs {
            return Err(self.err(
                ModelErrorKind::TooManyDofs {
                    found: dof_list.len(),
                    limit: self.max_dofs,
                },
                "dofs",
                dofs_item.span(),
            ));
        }
        for (d, span) in &dof_list {
            claim(d, "a dof", "dofs", span.clone())?;
        }
        let dofs: Vec<String> = dof_list.into_iter().map(|(d, _)| d).collect();
        let n = dofs.len();

        let mut free: Vec<String> = Vec::new();
        if let Some(f) = top.get("free") {
            for (name, span) in self.string_list(f, "free")? {
                claim(&name, "a free symbol", "free", span)?;
                free.push(name);
            }
        }

        // Parameters: constants, possibly defined from each other in any order;
        // `--set` fixes one before the others that use it are evaluated.
        let mut pending: Vec<(String, &Item, Option<Range<usize>>)> = Vec::new();
        if let Some(p) = top.get("parameters") {
            let table = self.table(p, "parameters")?;
            for (name, item) in table.iter() {
                let entry = format!("parameters.{name}");
                let key_span = table.key(name).and_then(|k| k.span());
                if free.iter().any(|f| f == name) {
                    return Err(self.err(ModelErrorKind::FreeAndBound(name.to_string()), entry, key_span));
                }
                claim(name, "a parameter", &entry, key_span.clone())?;
                pending.push((name.to_string(), item, key_span));
            }
        }
        let mut parameters: Vec<(String, Q)> = Vec::new();
        for (name, value) in overrides {
            if let Some(i) = pending.iter().position(|(k, _, _)| k == name) {
                pending.remove(i);
                parameters.push((name.clone(), value.clone()));
            } else if let Some(i) = free.iter().position(|f| f == name) {
                free.remove(i);
                parameters.push((name.clone(), value.clone()));
            } else if !parameters.iter().any(|(k, _)| k == name) {
                let known: Vec<String> = pending
                    .iter()
                    .map(|(k, _, _)| k.clone())
                    .chain(free.iter().cloned())
                    .collect();
                return Err(ModelError {
                    kind: ModelErrorKind::UnknownOverride {
                        name: name.clone(),
                        suggestion: closest(name, &known),
                    },
                    entry: format!("--set {name}"),
                    location: None,
                });
            }
        }
        while !pending.is_empty() {
            let mut scope_names: HashMap<String, Binding> = parameters
                .iter()
                .map(|(k, v)| (k.clone(), Binding::Value(v.clone())))
                .collect();
            let constant_only = Binding::Forbidden("a parameter must be a constant".into());
            scope_names.insert(variable.clone(), constant_only.clone());
            for x in free.iter().chain(&dofs) {
                scope_names.insert(x.clone(), constant_only.clone());
            }
            let waiting = Binding::Forbidden(String::new());
            for (k, _, _) in &pending {
                scope_names.insert(k.clone(), waiting.clone());
            }
            let scope = ModelScope { names: &scope_names };
            let mut progressed = false;
            let mut first_error = None;
            let mut still = Vec::new();
            for (name, item, key_span) in std::mem::take(&mut pending) {
                let entry = format!("parameters.{name}");
                let result = match item {
                    Item::Value(v) => self.scalar(v, &entry, &scope),
                    other => Err(self.err(
                        ModelErrorKind::WrongType {
                            expected: "a number or a constant expression",
                            found: type_name(other),
                        },
                        &entry,
                        other.span(),
                    )),
                };
                match result {
                    Ok(value) => {
                        let value = value.as_constant().expect("parameters see only constants");
                        parameters.push((name, value));
                        progressed = true;
                    }
                    // Uses a parameter not evaluated yet: try again next round.
                    Err(ModelError {
                        kind: ModelErrorKind::Expression(ref e),
                        ..
                    }) if matches!(&e.kind, ExprErrorKind::Forbidden { reason, .. } if reason.is_empty()) => {
                        if first_error.is_none() {
                            first_error =
                                Some(self.err(ModelErrorKind::CyclicParameter(name.clone()), &entry, key_span.clone()));
                        }
                        still.push((name, item, key_span));
                    }
                    Err(e) => return Err(e),
                }
            }
            pending = still;
            if !progressed && let Some(e) = first_error {
                return Err(e);
            }
        }

        let mut symbols = Symbols::new(vec![variable.clone()]);
        let mut names: HashMap<String, Binding> = HashMap::new();
        names.insert(variable.clone(), Binding::Var(0));
        for f in &free {
            names.insert(f.clone(), Binding::Var(symbols.intern(f)));
        }
        for (k, v) in &parameters {
            names.insert(k.clone(), Binding::Value(v.clone()));
        }
        let mut entry_names = names.clone();
        for d in &dofs {
            entry_names.insert(
                d.clone(),
                Binding::Forbidden("a dof name can appear only in an output".into()),
            );
        }
        let entry_scope = ModelScope { names: &entry_names };

        // K = explicit + structural − variable·aerodynamic, from any mix of forms.
        let zero = vec![vec![(MPoly::zero(), one()); n]; n];
        // Indexed like MATRIX_KEYS: explicit K, K_S, K_A; entries N/D until
        // the rows are cleared of denominators below.
        let mut sums = [zero.clone(), zero.clone(), zero];
        let mut given = [false; 3];
        self.one_form(top)?;
        for (k, key) in MATRIX_KEYS.iter().enumerate() {
            if let Some(item) = top.get(key) {
                let m = self.fraction_matrix(item, key, n, &entry_scope, true)?;
                for (target, row) in sums[k].iter_mut().zip(m) {
                    for (t, x) in target.iter_mut().zip(row) {
                        *t = if t.0.is_zero() { x } else { frac_add(t, &x) };
                    }
                }
                given[k] = true;
            }
        }
        if let Some(elements) = top.get("element") {
            for (e, table) in self.tables(elements, "element")?.into_iter().enumerate() {
                let label = match table.get("name").and_then(Item::as_str) {
                    Some(name) => format!("element `{name}`"),
                    None => format!("element {}", e + 1),
                };
                self.check_keys(table, ELEMENT_KEYS, &format!("{label}: "))?;
                let dofs_item = table
                    .get("dofs")
                    .ok_or_else(|| self.err(ModelErrorKind::MissingKey("dofs"), &label, elements.span()))?;
                let mut map = Vec::new();
                for (d, span) in self.string_list(dofs_item, &format!("{label} dofs"))? {
                    match dofs.iter().position(|x| *x == d) {
                        Some(i) if !map.contains(&i) => map.push(i),
                        Some(_) => {
                            return Err(self.err(
                                ModelErrorKind::DuplicateName {
                                    name: d,
                                    previous: "a dof of this element",
                                },
                                format!("{label} dofs"),
                                span,
                            ));
                        }
                        None => {
                            let hint = if d == "ground" {
                                Some("a grounded spring is a 1×1 element on one dof".to_string())
                            } else {
                                closest(&d, &dofs).map(|s| format!("did you mean `{s}`?"))
                            };
                            return Err(self.err(
                                ModelErrorKind::UnknownDof { name: d, hint },
                                format!("{label} dofs"),
                                span,
                            ));
                        }
                    }
                }
                if map.is_empty() {
                    return Err(self.err(ModelErrorKind::NoDofs, format!("{label} dofs"), dofs_item.span()));
                }
                let mut any = false;
                self.one_form(table)?;
                for (k, key) in MATRIX_KEYS.iter().enumerate() {
                    if let Some(item) = table.get(key) {
                        let target = &mut sums[k];
                        let local =
                            self.fraction_matrix(item, &format!("{label} {key}"), map.len(), &entry_scope, true)?;
                        for (a, &ga) in map.iter().enumerate() {
                            for (b, &gb) in map.iter().enumerate() {
                                target[ga][gb] = frac_add(&target[ga][gb], &local[a][b]);
                            }
                        }
                        given[k] = true;
                        any = true;
                    }
                }
                if !any {
                    return Err(self.err(ModelErrorKind::EmptyElement, label, elements.span()));
                }
            }
        }
        if !given.iter().any(|&g| g) {
            return Err(self.err(ModelErrorKind::NoStiffness, "file", Some(0..0)));
        }
        // Load cases.
        let mut inputs = Vec::new();
        if let Some(item) = top.get("inputs") {
            let table = self.table(item, "inputs")?;
            for (name, case) in table.iter() {
                let entry = format!("inputs.{name}");
                self.name(name, &entry, table.key(name).and_then(|k| k.span()))?;
                let case_table = self.table(case, &entry)?;
                self.check_keys(case_table, INPUT_KEYS, &format!("{entry}."))?;
                let rhs_item = case_table
                    .get("rhs")
                    .ok_or_else(|| self.err(ModelErrorKind::MissingKey("rhs"), &entry, case.span()))?;
                let rhs = self.vector(rhs_item, &format!("{entry}.rhs"), n, &entry_scope)?;
                inputs.push((name.to_string(), rhs));
            }
        }

        // Clear denominators row by row: row i of K_S, K_A, K and of every
        // rhs is multiplied by the lcm D_i of that row's denominators.
        let mut division_notes = Vec::new();
        let mut row_factor = Vec::with_capacity(n);
        for i in 0..n {
            let dens = sums
                .iter()
                .flat_map(|m| m[i].iter())
                .chain(inputs.iter().map(|(_, rhs)| &rhs[i]));
            let d = dens.fold(one(), |acc, (_, den)| lcm(&acc, den));
            if d != one() {
                let text = d.to_text(&symbols);
                let text = if d.len() > 1 { format!("({text})") } else { text };
                division_notes.push(format!(
                    "row {} (equation of `{}`) multiplied by {text} to clear denominators: Δ here is {text} · det K; the roots in {variable} are unchanged where {text} ≠ 0",
                    i + 1,
                    dofs[i],
                ));
            }
            row_factor.push(d);
        }
        let clear = |i: usize, (num, den): &Frac| -> MPoly {
            if is_unit(&row_factor[i]) {
                return num.clone();
            }
            num.mul(&row_factor[i].exact_div(den).expect("the lcm is a multiple"))
        };
        let cleared = |m: &[Vec<Frac>]| -> Matrix<MPoly> {
            Matrix::from_rows(
                m.iter()
                    .enumerate()
                    .map(|(i, row)| row.iter().map(|x| clear(i, x)).collect())
                    .collect(),
            )
            .expect("square")
        };
        let [explicit, structural, aerodynamic] = [cleared(&sums[0]), cleared(&sums[1]), cleared(&sums[2])];
        let stiffness = explicit.add(&structural).add(&aerodynamic.scale(&MPoly::var(0).neg()));
        let parts = (!given[0]).then_some((structural, aerodynamic));
        let inputs: Vec<Input> = inputs
            .into_iter()
            .map(|(name, rhs)| Input {
                name,
                rhs: rhs.iter().enumerate().map(|(i, x)| clear(i, x)).collect(),
            })
            .collect();
        let input_names: Vec<String> = inputs.iter().map(|i| i.name.clone()).collect();

        // Outputs: linear in the dofs, with the dofs as extra variables.
        let mut outputs = Vec::new();
        if let Some(item) = top.get("outputs") {
            let table = self.table(item, "outputs")?;
            let first_dof_var = symbols.names().len();
            let mut out_names = names.clone();
            for (i, d) in dofs.iter().enumerate() {
                out_names.insert(d.clone(), Binding::Var(first_dof_var + i));
            }
            let out_scope = ModelScope { names: &out_names };
            for (name, spec) in table.iter() {
                let entry = format!("outputs.{name}");
                self.name(name, &entry, table.key(name).and_then(|k| k.span()))?;
                let spec_table = self.table(spec, &entry)?;
                self.check_keys(spec_table, OUTPUT_KEYS, &format!("{entry}."))?;
                let input = match spec_table.get("input") {
                    Some(it) => {
                        let iname = self.string(it, &format!("{entry}.input"))?;
                        input_names.iter().position(|x| *x == iname).ok_or_else(|| {
                            self.err(
                                ModelErrorKind::UnknownReference {
                                    what: "input",
                                    suggestion: closest(&iname, &input_names),
                                    name: iname,
                                },
                                format!("{entry}.input"),
                                it.span(),
                            )
                        })?
                    }
                    None if inputs.len() == 1 => 0,
                    None if inputs.is_empty() => {
                        return Err(self.err(
                            ModelErrorKind::UnknownReference {
                                what: "input",
                                name: "(none)".into(),
                                suggestion: None,
                            },
                            format!("{entry}.input"),
                            spec.span(),
                        ));
                    }
                    None => {
                        return Err(self.err(ModelErrorKind::AmbiguousInput, format!("{entry}.input"), spec.span()));
                    }
                };
                let expr_item = spec_table
                    .get("expr")
                    .ok_or_else(|| self.err(ModelErrorKind::MissingKey("expr"), &entry, spec.span()))?;
                let expr_entry = format!("{entry}.expr");
                let expr_text = self.string(expr_item, &expr_entry)?;
                let value = match expr_item {
                    Item::Value(v) => self.scalar(v, &expr_entry, &out_scope)?,
                    _ => unreachable!("checked to be a string"),
                };
                let mut weights = vec![MPoly::zero(); n];
                let mut rigid = MPoly::zero();
                for (m, c) in value.terms() {
                    let dof_exps: Vec<(usize, u32)> = (0..n)
                        .map(|i| (i, m.exp(first_dof_var + i)))
                        .filter(|(_, e)| *e > 0)
                        .collect();
                    let term = MPoly::term(c.clone(), m.clone());
                    match dof_exps.as_slice() {
                        [] => rigid = rigid.add(&term),
                        [(i, 1)] => {
                            let w = term
                                .exact_div(&MPoly::var(first_dof_var + i))
                                .expect("monomial divides");
                            weights[*i] = weights[*i].add(&w);
                        }
                        _ => {
                            let mut all = symbols.clone();
                            for d in &dofs {
                                all.intern(d);
                            }
                            return Err(self.err(
                                ModelErrorKind::NonlinearOutput(term.to_text(&all)),
                                expr_entry,
                                expr_item.span(),
                            ));
                        }
                    }
                }
                outputs.push(Output {
                    name: name.to_string(),
                    input,
                    weights,
                    rigid,
                    expr: expr_text,
                });
            }
        }
        let output_names: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();

        let mut crossovers = Vec::new();
        if let Some(item) = top.get("crossover") {
            for (c, table) in self.tables(item, "crossover")?.into_iter().enumerate() {
                let entry = format!("crossover {}", c + 1);
                self.check_keys(table, CROSSOVER_KEYS, &format!("{entry}: "))?;
                let outs_item = table
                    .get("outputs")
                    .ok_or_else(|| self.err(ModelErrorKind::MissingKey("outputs"), &entry, item.span()))?;
                let outs = self.string_list(outs_item, &format!("{entry} outputs"))?;
                if outs.len() != 2 {
                    return Err(self.err(ModelErrorKind::CrossoverArity(outs.len()), entry, outs_item.span()));
                }
                let mut idx = [0usize; 2];
                for (k, (name, span)) in outs.into_iter().enumerate() {
                    idx[k] = output_names.iter().position(|x| *x == name).ok_or_else(|| {
                        self.err(
                            ModelErrorKind::UnknownReference {
                                what: "output",
                                suggestion: closest(&name, &output_names),
                                name,
                            },
                            format!("{entry} outputs"),
                            span,
                        )
                    })?;
                }
                crossovers.push(Crossover { outputs: idx });
            }
        }

        let expected = match top.get("expected") {
            Some(item) => Some(self.expected(item, &ModelScope { names: &names }, &output_names)?),
            None => None,
        };

        let constraints = match top.get("constraints") {
            Some(item) => self.constraints(item, &dofs)?,
            None => Vec::new(),
        };

        let mass = match top.get("mass") {
            Some(item) => Some(self.matrix(item, "mass", n, &ModelScope { names: &names })?),
            None => None,
        };

        debug_assert!(stiffness.rows() == n && !dofs.is_empty());
        Ok(Model {
            title,
            description,
            variable,
            dofs,
            symbols,
            parameters,
            stiffness,
            parts,
            inputs,
            outputs,
            crossovers,
            expected,
            mass,
            reference: None,
            continuous: None,
            assumed_modes: None,
            constraints,
            notes: self.notes(&given).into_iter().chain(division_notes).collect(),
        })
    }

    /// `constraints = ["dof", …]`: dofs whose equation is a constraint.
    fn constraints(&self, item: &Item, dofs: &[String]) -> Result<Vec<usize>, ModelError> {
        let mut out = Vec::new();
        for (d, span) in self.string_list(item, "constraints")? {
            match dofs.iter().position(|x| *x == d) {
                Some(i) if !out.contains(&i) => out.push(i),
                Some(_) => {
                    return Err(self.err(
                        ModelErrorKind::DuplicateName {
                            name: d,
                            previous: "a constraint",
                        },
                        "constraints",
                        span,
                    ));
                }
                None => {
                    let hint = closest(&d, dofs).map(|s| format!("did you mean `{s}`?"));
                    return Err(self.err(ModelErrorKind::UnknownDof { name: d, hint }, "constraints", span));
                }
            }
        }
        if out.len() == dofs.len() {
            return Err(self.err(ModelErrorKind::AllConstraints, "constraints", item.span()));
        }
        out.sort_unstable();
        Ok(out)
    }

    /// A printed number given as any TOML item: a table or array is a located error.
    fn printed_item(&self, item: &Item, entry: &str) -> Result<PrintedNumber, ModelError> {
        match item {
            Item::Value(v) => self.printed(v, entry),
            other => Err(self.err(
                ModelErrorKind::WrongType {
                    expected: "a number",
                    found: type_name(other),
                },
                entry,
                other.span(),
            )),
        }
    }

    fn printed(&self, v: &Value, entry: &str) -> Result<PrintedNumber, ModelError> {
        let text = match v {
            Value::Integer(_) | Value::Float(_) => v.span().map(|s| self.src[s].trim().to_string()).unwrap_or_default(),
            Value::String(s) => s.value().trim().to_string(),
            other => {
                return Err(self.err(
                    ModelErrorKind::WrongType {
                        expected: "a number",
                        found: other.type_name().into(),
                    },
                    entry,
                    other.span(),
                ));
            }
        };
        let value = parse_rational(&text).map_err(|e| self.err(ModelErrorKind::Number(e), entry, v.span()))?;
        let (mantissa, exponent) = text.split_once(['e', 'E']).unwrap_or((&text, "0"));
        let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len() as i64);
        let exponent: i64 = exponent.trim_start_matches('+').parse().unwrap_or(0);
        let decimals = (fraction - exponent).clamp(-10_000, 10_000) as i32;
        Ok(PrintedNumber { text, value, decimals })
    }

    fn printed_poly(&self, item: &Item, entry: &str, scope: &ModelScope) -> Result<(String, MPoly), ModelError> {
        let text = self.string(item, entry)?;
        match item {
            Item::Value(v) => Ok((text, self.scalar(v, entry, scope)?)),
            _ => unreachable!("checked to be a string"),
        }
    }

    fn expected(&self, item: &Item, scope: &ModelScope, outputs: &[String]) -> Result<Expected, ModelError> {
        let table = self.table(item, "expected")?;
        self.check_keys(table, EXPECTED_KEYS, "expected.")?;
        let mut e = Expected::default();
        if let Some(c) = table.get("characteristic") {
            e.characteristic = Some(self.printed_poly(c, "expected.characteristic", scope)?);
        }
        if let Some(r) = table.get("real_roots") {
            let arr = r.as_array().ok_or_else(|| {
                self.err(
                    ModelErrorKind::WrongType {
                        expected: "an array of numbers",
                        found: type_name(r),
                    },
                    "expected.real_roots",
                    r.span(),
                )
            })?;
            e.real_roots = Some(
                arr.iter()
                    .map(|v| self.printed(v, "expected.real_roots"))
                    .collect::<Result<_, _>>()?,
            );
        }
        if let Some(v) = table.get("divergence") {
            e.divergence = Some(self.printed_item(v, "expected.divergence")?);
        }
        if let Some(o) = table.get("outputs") {
            let t = self.table(o, "expected.outputs")?;
            for (name, spec) in t.iter() {
                let entry = format!("expected.outputs.{name}");
                if !outputs.iter().any(|x| x == name) {
                    return Err(self.err(
                        ModelErrorKind::UnknownReference {
                            what: "output",
                            name: name.to_string(),
                            suggestion: closest(name, outputs),
                        },
                        entry,
                        t.key(name).and_then(|k| k.span()),
                    ));
                }
                let st = self.table(spec, &entry)?;
                self.check_keys(st, EXPECTED_OUTPUT_KEYS, &format!("{entry}."))?;
                let numerator = st
                    .get("numerator")
                    .map(|x| self.printed_poly(x, &format!("{entry}.numerator"), scope))
                    .transpose()?;
                let reversal = st
                    .get("reversal")
                    .map(|v| self.printed_item(v, &format!("{entry}.reversal")))
                    .transpose()?;
                e.outputs.push(ExpectedOutput {
                    name: name.to_string(),
                    numerator,
                    reversal,
                });
            }
        }
        Ok(e)
    }
}
