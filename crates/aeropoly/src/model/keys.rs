//! The one description of a model-file table's keys: name, type, whether
//! required, one line on its meaning.
//!
//! Each reader declares its section's [`Section`] beside the code that reads
//! it (`file.rs` the top level, `assemble.rs` `[[element]]`, `io.rs` inputs,
//! outputs and crossovers, `expected.rs`, `continuous.rs`, `assumed_modes.rs`,
//! `reference.rs`, `flap.rs`). Three things are generated from those tables and
//! from nothing else: the unknown-key check ([`Reader::check_keys`]), the JSON
//! Schema ([`super::schema::model_schema`], committed as
//! `docs/model.schema.json`) and the key tables of `docs/model-format.md`
//! ([`super::schema::keys_markdown`]). Tests fail when either committed file is
//! stale.
//!
//! [`Reader::check_keys`]: super::read::Reader::check_keys

/// The type of a key's value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    /// Any string.
    Text,
    /// A name: letters, digits, `_`, not starting with a digit.
    Name,
    /// A list of names.
    Names,
    /// A number or an expression string.
    Scalar,
    /// An exact constant: a number or a constant expression string.
    Constant,
    /// A positive integer.
    Count,
    /// One of these strings.
    OneOf(&'static [&'static str]),
    /// A list of scalars (one per dof).
    Vector,
    /// A square matrix of scalars, as a list of rows.
    Matrix,
    /// A list of printed numbers.
    Constants,
    /// A table name → scalar (`[parameters]`).
    Parameters,
    /// The section of that name.
    Table(&'static str),
    /// An array of tables of that section (`[[element]]`).
    Array(&'static str),
    /// A table name → section (`[inputs.NAME]`).
    Named(&'static str),
}

/// A key of a section: its type, whether required, and its meaning.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    /// The key.
    pub name: &'static str,
    /// Its value's type.
    pub ty: Ty,
    /// Whether the section needs it.
    pub required: bool,
    /// One line on what it means.
    pub doc: &'static str,
}

/// An optional key.
pub(crate) const fn key(name: &'static str, ty: Ty, doc: &'static str) -> Key {
    Key {
        name,
        ty,
        required: false,
        doc,
    }
}

/// A key the section needs.
pub(crate) const fn required(name: &'static str, ty: Ty, doc: &'static str) -> Key {
    Key {
        name,
        ty,
        required: true,
        doc,
    }
}

/// A table of the model file with a fixed set of keys.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// The definition's name in the schema (`top` is the file itself).
    pub name: &'static str,
    /// How the table is written in a file (`[[element]]`, `[inputs.NAME]`).
    pub written: &'static str,
    /// What it is, for the schema's description.
    pub doc: &'static str,
    /// The keys the loader accepts in it, in the order the loader lists them
    /// (the "did you mean" suggestion scans them in this order).
    pub keys: &'static [Key],
}

impl Section {
    /// The key of that name.
    pub fn get(&self, name: &str) -> Option<&'static Key> {
        self.keys.iter().find(|k| k.name == name)
    }

    /// The key names, in order.
    pub fn names(&self) -> Vec<String> {
        self.keys.iter().map(|k| k.name.to_string()).collect()
    }
}
