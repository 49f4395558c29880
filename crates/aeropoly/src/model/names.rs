//! The names of a model: its title, variable, dofs and free symbols; one
//! table of every name, so that a clash is caught wherever it is; and the
//! scopes that expressions resolve names in.

use std::collections::HashMap;
use std::ops::Range;

use toml_edit::Table;

use super::error::{ModelError, ModelErrorKind};
use super::expr::{Binding, PI_SYMBOL, Scope};
use super::read::Reader;
use crate::poly::{MPoly, Symbols};

/// Where names resolve while reading one kind of expression.
pub(crate) struct ModelScope<'a> {
    /// Every name and what it stands for.
    pub names: &'a HashMap<String, Binding>,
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

/// The title, description and variable name.
pub(crate) struct Header {
    /// A one-line title.
    pub title: String,
    /// A longer description.
    pub description: Option<String>,
    /// The model variable (default `qbar`).
    pub variable: String,
}

/// Reads `title`, `description` and `variable`.
pub(crate) fn header(r: &Reader, top: &Table) -> Result<Header, ModelError> {
    let title = match top.get("title") {
        Some(t) => r.string(t, "title")?,
        None => "Untitled model".to_string(),
    };
    let description = top.get("description").map(|d| r.string(d, "description")).transpose()?;
    let variable = match top.get("variable") {
        Some(v) => {
            let s = r.string(v, "variable")?;
            r.name(&s, "variable", v.span())?;
            s
        }
        None => "qbar".to_string(),
    };
    Ok(Header {
        title,
        description,
        variable,
    })
}

/// Every name claimed so far and what it names.
pub(crate) struct NameTable<'r, 's> {
    reader: &'r Reader<'s>,
    used: HashMap<String, &'static str>,
}

impl<'r, 's> NameTable<'r, 's> {
    /// A table holding the variable's name.
    pub fn new(reader: &'r Reader<'s>, variable: &str) -> Self {
        let mut used = HashMap::new();
        used.insert(variable.to_string(), "the variable");
        NameTable { reader, used }
    }

    /// Whether `name` is claimed.
    pub fn has(&self, name: &str) -> bool {
        self.used.contains_key(name)
    }

    /// Claims `name` as `what`: it must be an identifier not used before.
    pub fn claim(
        &mut self,
        name: &str,
        what: &'static str,
        entry: &str,
        span: Option<Range<usize>>,
    ) -> Result<(), ModelError> {
        self.reader.name(name, entry, span.clone())?;
        if let Some(previous) = self.used.insert(name.to_string(), what) {
            return Err(self.reader.err(
                ModelErrorKind::DuplicateName {
                    name: name.to_string(),
                    previous,
                },
                entry,
                span,
            ));
        }
        Ok(())
    }
}

/// Reads `dofs` (at least one, at most `max_dofs`).
pub(crate) fn dofs(r: &Reader, top: &Table, max_dofs: usize, names: &mut NameTable) -> Result<Vec<String>, ModelError> {
    let dofs_item = top
        .get("dofs")
        .ok_or_else(|| r.err(ModelErrorKind::MissingKey("dofs"), "dofs", Some(0..0)))?;
    let dof_list = r.string_list(dofs_item, "dofs")?;
    if dof_list.is_empty() {
        return Err(r.err(ModelErrorKind::NoDofs, "dofs", dofs_item.span()));
    }
    if dof_list.len() > max_dofs {
        return Err(r.err(
            ModelErrorKind::TooManyDofs {
                found: dof_list.len(),
                limit: max_dofs,
            },
            "dofs",
            dofs_item.span(),
        ));
    }
    for (d, span) in &dof_list {
        names.claim(d, "a dof", "dofs", span.clone())?;
    }
    Ok(dof_list.into_iter().map(|(d, _)| d).collect())
}

/// Reads `free`, the symbols left symbolic.
pub(crate) fn free(r: &Reader, top: &Table, names: &mut NameTable) -> Result<Vec<String>, ModelError> {
    let mut free = Vec::new();
    if let Some(f) = top.get("free") {
        for (name, span) in r.string_list(f, "free")? {
            names.claim(&name, "a free symbol", "free", span)?;
            free.push(name);
        }
    }
    Ok(free)
}

/// The symbols of the polynomials and the two scopes of a model's expressions.
pub(crate) struct Scopes {
    /// `[variable, free symbols…]`.
    pub symbols: Symbols,
    /// The variable, free symbols and bound parameters (outputs add the dofs).
    pub names: HashMap<String, Binding>,
    /// `names` with the dofs forbidden: matrix entries and loads.
    pub entries: HashMap<String, Binding>,
}

/// The scopes once the parameters have their values. With `pi_var`, `pi`
/// and `π` name that variable (the next after the free symbols, interned as
/// `pi`) instead of π's rational; a parameter whose value holds it binds to
/// its polynomial.
pub(crate) fn scopes(
    variable: &str,
    free: &[String],
    parameters: &[(String, MPoly)],
    dofs: &[String],
    pi_var: Option<usize>,
) -> Scopes {
    let mut symbols = Symbols::new(vec![variable.to_string()]);
    let mut names: HashMap<String, Binding> = HashMap::new();
    names.insert(variable.to_string(), Binding::Var(0));
    for f in free {
        names.insert(f.clone(), Binding::Var(symbols.intern(f)));
    }
    if let Some(v) = pi_var {
        debug_assert_eq!(symbols.names().len(), v);
        let v = symbols.intern(PI_SYMBOL);
        for name in ["pi", "π"] {
            names.insert(name.to_string(), Binding::Var(v));
        }
    }
    for (k, v) in parameters {
        names.insert(k.clone(), Binding::of_value(v));
    }
    let mut entries = names.clone();
    for d in dofs {
        entries.insert(
            d.clone(),
            Binding::Forbidden("a dof name can appear only in an output".into()),
        );
    }
    Scopes {
        symbols,
        names,
        entries,
    }
}
