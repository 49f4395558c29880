//! The JSON Schema of the model file, for TOML editors (taplo / Even Better
//! TOML read `#:schema` at the top of a file) and other tools.
//!
//! The allowed keys of every section are the loader's own key tables (those
//! its unknown-key check uses), so the schema accepts exactly those keys.
//! This file adds what the schema needs beyond names: each key's type, whether
//! it is required and one line on its meaning. A test checks that every key of
//! every table is described here and nothing else is, so adding a key to the
//! loader without describing it fails the build's tests. The schema is a
//! structural check; the loader still has the last word (dimensions, names,
//! expressions).

use serde_json::{Map, Value, json};

use super::assemble::ELEMENT_KEYS;
use super::assumed_modes::ASSUMED_MODES_KEYS;
use super::continuous::CONTINUOUS_KEYS;
use super::expected::{EXPECTED_KEYS, EXPECTED_OUTPUT_KEYS};
use super::file::TOP_KEYS;
use super::flap::FLAP_KEYS;
use super::io::{CROSSOVER_KEYS, INPUT_KEYS, OUTPUT_KEYS};
use super::reference::REFERENCE_KEYS;

/// The `$id` of the schema: where the repository publishes it.
pub const SCHEMA_ID: &str = "https://github.com/aeropoly/aeropoly/raw/main/docs/model.schema.json";

/// A table of the model file and the loader's list of its keys.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// The definition's name in the schema (`top` is the file itself).
    pub name: &'static str,
    /// What it is, for the schema's description.
    pub doc: &'static str,
    /// The keys the loader accepts in it.
    pub keys: &'static [&'static str],
}

/// Every table with a fixed set of keys, with the loader's key list.
pub const SECTIONS: &[Section] = &[
    Section {
        name: "top",
        doc: "An aeropoly model file: K(q̄) = K_S − q̄·K_A as exact polynomials.",
        keys: TOP_KEYS,
    },
    Section {
        name: "element",
        doc: "A piece added into the global matrices at its dofs.",
        keys: ELEMENT_KEYS,
    },
    Section {
        name: "input",
        doc: "A load case: K(q̄) θ = rhs per unit input.",
        keys: INPUT_KEYS,
    },
    Section {
        name: "output",
        doc: "An output linear in the dofs; its dof-free part is the rigid value.",
        keys: OUTPUT_KEYS,
    },
    Section {
        name: "crossover",
        doc: "Two outputs to compare: the roots of N₁ − N₂.",
        keys: CROSSOVER_KEYS,
    },
    Section {
        name: "expected",
        doc: "Printed reference results to check against.",
        keys: EXPECTED_KEYS,
    },
    Section {
        name: "expected_output",
        doc: "Printed results for one output.",
        keys: EXPECTED_OUTPUT_KEYS,
    },
    Section {
        name: "continuous",
        doc: "A uniform wing in torsion, expanded into a chain model (replaces dofs and matrices).",
        keys: CONTINUOUS_KEYS,
    },
    Section {
        name: "assumed_modes",
        doc: "A Rayleigh–Ritz model of a wing in torsion from polynomial shapes in u = x/L (replaces dofs and matrices).",
        keys: ASSUMED_MODES_KEYS,
    },
    Section {
        name: "reference",
        doc: "What q̄ means physically and where the wing flies.",
        keys: REFERENCE_KEYS,
    },
    Section {
        name: "flap",
        doc: "Thin-aerofoil flap coefficients as the parameters cl_delta, cm_delta.",
        keys: FLAP_KEYS,
    },
];

/// The type of a key's value.
#[derive(Clone, Copy, Debug)]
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
    /// The section's name in [`SECTIONS`].
    pub section: &'static str,
    /// The key.
    pub key: &'static str,
    /// Its value's type.
    pub ty: Ty,
    /// Whether the section needs it.
    pub required: bool,
    /// One line on what it means.
    pub doc: &'static str,
}

const fn key(section: &'static str, key: &'static str, ty: Ty, doc: &'static str) -> Key {
    Key {
        section,
        key,
        ty,
        required: false,
        doc,
    }
}

const fn required(section: &'static str, key: &'static str, ty: Ty, doc: &'static str) -> Key {
    Key {
        section,
        key,
        ty,
        required: true,
        doc,
    }
}

/// The type and meaning of every key of every section.
pub const KEYS: &[Key] = &[
    key("top", "title", Ty::Text, "One-line title of the reports and plots."),
    key("top", "description", Ty::Text, "A paragraph shown under the title."),
    key("top", "variable", Ty::Name, "The model variable, default `qbar` (q̄)."),
    key(
        "top",
        "dofs",
        Ty::Names,
        "The deformation coordinates θ, in matrix order (required unless [continuous]).",
    ),
    key(
        "top",
        "stiffness",
        Ty::Matrix,
        "K(q̄) itself: polynomials in the variable and the symbols.",
    ),
    key("top", "structural", Ty::Matrix, "K_S, with K = K_S − q̄·K_A."),
    key("top", "aerodynamic", Ty::Matrix, "K_A, with K = K_S − q̄·K_A."),
    key(
        "top",
        "element",
        Ty::Array("element"),
        "Pieces assembled into K_S / K_A / K.",
    ),
    key(
        "top",
        "free",
        Ty::Names,
        "Symbols kept symbolic (e.g. t = tan Λ, a gain k).",
    ),
    key(
        "top",
        "parameters",
        Ty::Parameters,
        "Symbols with exact values, in order; a value may use the ones before it.",
    ),
    key("top", "inputs", Ty::Named("input"), "Load cases by name."),
    key(
        "top",
        "outputs",
        Ty::Named("output"),
        "Outputs (lift, rolling moment …) by name.",
    ),
    key(
        "top",
        "crossover",
        Ty::Array("crossover"),
        "Pairs of outputs to compare.",
    ),
    key(
        "top",
        "expected",
        Ty::Table("expected"),
        "Printed reference results to check against.",
    ),
    key(
        "top",
        "mass",
        Ty::Matrix,
        "Constant mass matrix M, for natural frequencies.",
    ),
    key(
        "top",
        "reference",
        Ty::Table("reference"),
        "What q̄ means physically; where the wing flies.",
    ),
    key(
        "top",
        "continuous",
        Ty::Table("continuous"),
        "A uniform continuous wing in torsion.",
    ),
    key(
        "top",
        "constraints",
        Ty::Names,
        "Dofs whose equation is a constraint (no structural stiffness), eliminated before stability is judged.",
    ),
    key(
        "top",
        "assumed_modes",
        Ty::Table("assumed_modes"),
        "A Rayleigh–Ritz wing from assumed polynomial shapes.",
    ),
    key(
        "top",
        "flap",
        Ty::Table("flap"),
        "Flap coefficients from thin-aerofoil theory.",
    ),
    key("element", "name", Ty::Text, "Used in error messages."),
    key("element", "description", Ty::Text, "What the element is."),
    required(
        "element",
        "dofs",
        Ty::Names,
        "The model dofs it acts on, in its matrices' order.",
    ),
    key("element", "stiffness", Ty::Matrix, "Its part of K(q̄)."),
    key("element", "structural", Ty::Matrix, "Its part of K_S."),
    key("element", "aerodynamic", Ty::Matrix, "Its part of K_A."),
    key("input", "description", Ty::Text, "What the load case is."),
    required("input", "rhs", Ty::Vector, "The right-hand side, one entry per dof."),
    key("output", "description", Ty::Text, "What the output is."),
    key(
        "output",
        "input",
        Ty::Name,
        "The load case (may be left out when there is one).",
    ),
    required(
        "output",
        "expr",
        Ty::Scalar,
        "Linear in the dofs; the dof-free part is the rigid value.",
    ),
    key("crossover", "name", Ty::Text, "A name for the pair."),
    key("crossover", "description", Ty::Text, "What is compared."),
    required("crossover", "outputs", Ty::Names, "Exactly two outputs."),
    key("expected", "characteristic", Ty::Text, "Δ as printed: an expression."),
    key(
        "expected",
        "real_roots",
        Ty::Constants,
        "The real roots as printed, ascending.",
    ),
    key(
        "expected",
        "divergence",
        Ty::Constant,
        "The divergence value as printed.",
    ),
    key(
        "expected",
        "outputs",
        Ty::Named("expected_output"),
        "Per output, printed results.",
    ),
    key(
        "expected_output",
        "numerator",
        Ty::Text,
        "The numerator as printed: an expression.",
    ),
    key(
        "expected_output",
        "reversal",
        Ty::Constant,
        "The reversal value as printed.",
    ),
    key("continuous", "description", Ty::Text, "What the wing is."),
    key(
        "continuous",
        "elements",
        Ty::Count,
        "Segments of the chain model (1 to 64).",
    ),
    key(
        "continuous",
        "root",
        Ty::OneOf(&["clamped", "spring"]),
        "How the root is held (default clamped).",
    ),
    key(
        "continuous",
        "beta",
        Ty::Constant,
        "β = GJ/(K_T L) > 0, for root = \"spring\".",
    ),
    key(
        "continuous",
        "stiffness_ratio",
        Ty::Constant,
        "K_T L/GJ > 0 (the inverse of beta), for root = \"spring\".",
    ),
    key(
        "continuous",
        "tip",
        Ty::OneOf(&["free", "clamped", "spring"]),
        "The tip condition (default free).",
    ),
    key(
        "continuous",
        "tip_beta",
        Ty::Constant,
        "β = GJ/(K_tip L) > 0, for tip = \"spring\".",
    ),
    key(
        "continuous",
        "tip_stiffness_ratio",
        Ty::Constant,
        "K_tip L/GJ > 0 (the inverse of tip_beta), for tip = \"spring\".",
    ),
    key(
        "continuous",
        "length",
        Ty::Constant,
        "Span L (give all five physical values or none).",
    ),
    key("continuous", "GJ", Ty::Constant, "Torsional stiffness GJ."),
    key("continuous", "chord", Ty::Constant, "Chord c."),
    key(
        "continuous",
        "e",
        Ty::Constant,
        "Distance from the aerodynamic centre to the elastic axis.",
    ),
    key("continuous", "lift_slope", Ty::Constant, "Lift-curve slope c_lα."),
    key("assumed_modes", "description", Ty::Text, "What the model is."),
    required(
        "assumed_modes",
        "shapes",
        Ty::Constants,
        "The assumed shapes fᵢ(u), polynomials in u on 0 ≤ u ≤ 1.",
    ),
    key(
        "assumed_modes",
        "stiffness",
        Ty::Scalar,
        "GJ(u)/GJ₀, a polynomial in u (default 1).",
    ),
    key(
        "assumed_modes",
        "lift",
        Ty::Scalar,
        "c e c_lα(u) relative to its reference, a polynomial in u (default 1).",
    ),
    key(
        "assumed_modes",
        "root",
        Ty::OneOf(&["clamped", "spring"]),
        "How the root is held (default clamped).",
    ),
    key(
        "assumed_modes",
        "beta",
        Ty::Constant,
        "β = GJ₀/(K_T L) > 0, for root = \"spring\".",
    ),
    key(
        "assumed_modes",
        "stiffness_ratio",
        Ty::Constant,
        "K_T L/GJ₀ > 0 (the inverse of beta), for root = \"spring\".",
    ),
    key(
        "assumed_modes",
        "tip",
        Ty::OneOf(&["free", "clamped", "spring"]),
        "The tip condition (default free).",
    ),
    key(
        "assumed_modes",
        "tip_beta",
        Ty::Constant,
        "β = GJ₀/(K_tip L) > 0, for tip = \"spring\".",
    ),
    key(
        "assumed_modes",
        "tip_stiffness_ratio",
        Ty::Constant,
        "K_tip L/GJ₀ > 0 (the inverse of tip_beta), for tip = \"spring\".",
    ),
    required("reference", "qbar_to_q", Ty::Constant, "Dynamic pressure q per unit q̄."),
    key(
        "reference",
        "units",
        Ty::OneOf(&["psf", "Pa"]),
        "Unit system (default Pa).",
    ),
    key(
        "reference",
        "altitude",
        Ty::Constant,
        "Altitude for the standard atmosphere (ft or m).",
    ),
    key(
        "reference",
        "density",
        Ty::Constant,
        "Air density, instead of the atmosphere's.",
    ),
    key(
        "reference",
        "speed_of_sound",
        Ty::Constant,
        "Speed of sound, instead of the atmosphere's.",
    ),
    required("flap", "E", Ty::Constant, "Flap-to-chord ratio, 0 < E ≤ 1."),
    key(
        "flap",
        "digits",
        Ty::Count,
        "Significant digits of the coefficients (1 to 15, default 6).",
    ),
];

/// Names: a letter or `_`, then letters, digits or `_`. The loader takes any
/// Unicode letter (`θ1`); a portable regex (ECMA 262 without the `u` flag,
/// Python's `re`) has no letter class, so everything from U+00C0 up passes
/// here and the loader has the last word.
const NAME_PATTERN: &str = "^[A-Za-z_\\u00C0-\\uFFFF][A-Za-z0-9_\\u00C0-\\uFFFF]*$";

fn scalar() -> Value {
    json!({"type": ["number", "string"], "description": "A number (read exactly) or an expression string."})
}

fn type_schema(ty: Ty) -> Value {
    match ty {
        Ty::Text => json!({"type": "string"}),
        Ty::Name => json!({"type": "string", "pattern": NAME_PATTERN}),
        Ty::Names => json!({"type": "array", "items": {"type": "string", "pattern": NAME_PATTERN}}),
        Ty::Scalar | Ty::Constant => scalar(),
        Ty::Count => json!({"type": "integer", "minimum": 1}),
        Ty::OneOf(values) => json!({"type": "string", "enum": values}),
        Ty::Vector | Ty::Constants => json!({"type": "array", "items": scalar()}),
        Ty::Matrix => json!({"type": "array", "minItems": 1, "items": {"type": "array", "items": scalar()}}),
        Ty::Parameters => json!({
            "type": "object",
            "propertyNames": {"pattern": NAME_PATTERN},
            "additionalProperties": scalar(),
        }),
        Ty::Table(s) => json!({"$ref": format!("#/definitions/{s}")}),
        Ty::Array(s) => json!({"type": "array", "items": {"$ref": format!("#/definitions/{s}")}}),
        Ty::Named(s) => json!({
            "type": "object",
            "propertyNames": {"pattern": NAME_PATTERN},
            "additionalProperties": {"$ref": format!("#/definitions/{s}")},
        }),
    }
}

fn describe(key: &str, section: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.section == section && k.key == key)
}

fn section_schema(s: &Section) -> Value {
    let mut properties = Map::new();
    let mut needed = Vec::new();
    for &k in s.keys {
        // A key without a description still gets through (the test below fails).
        let mut v = describe(k, s.name).map_or_else(|| json!({}), |d| type_schema(d.ty));
        if let (Some(d), Some(obj)) = (describe(k, s.name), v.as_object_mut()) {
            obj.insert("description".into(), json!(d.doc));
            if d.required {
                needed.push(k);
            }
        }
        properties.insert(k.to_string(), v);
    }
    let mut out = json!({
        "type": "object",
        "description": s.doc,
        "properties": properties,
        "additionalProperties": false,
    });
    if !needed.is_empty() {
        out["required"] = json!(needed);
    }
    out
}

/// The JSON Schema (draft-07) of the model file, as a JSON value.
///
/// ```
/// let s = aeropoly::model::schema::model_schema();
/// assert_eq!(s["properties"]["dofs"]["type"], "array");
/// assert_eq!(s["additionalProperties"], false);
/// ```
pub fn model_schema() -> Value {
    let top = SECTIONS
        .iter()
        .find(|s| s.name == "top")
        .expect("the top section is listed");
    let mut schema = section_schema(top);
    let definitions: Map<String, Value> = SECTIONS
        .iter()
        .filter(|s| s.name != "top")
        .map(|s| (s.name.to_string(), section_schema(s)))
        .collect();
    let obj = schema.as_object_mut().expect("an object");
    let mut head = Map::new();
    head.insert("$schema".into(), json!("http://json-schema.org/draft-07/schema#"));
    head.insert("$id".into(), json!(SCHEMA_ID));
    head.insert("title".into(), json!("aeropoly model file"));
    head.extend(std::mem::take(obj));
    // A model gives its dofs, or a [continuous] or [assumed_modes] wing that makes them.
    head.insert(
        "anyOf".into(),
        json!([{"required": ["dofs"]}, {"required": ["continuous"]}, {"required": ["assumed_modes"]}]),
    );
    head.insert("definitions".into(), Value::Object(definitions));
    Value::Object(head)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_loader_key_is_described_and_nothing_else() {
        for s in SECTIONS {
            for k in s.keys {
                assert!(
                    describe(k, s.name).is_some(),
                    "the loader accepts `{k}` in `{}` but model/schema.rs does not describe it",
                    s.name
                );
            }
        }
        for k in KEYS {
            let section = SECTIONS.iter().find(|s| s.name == k.section);
            assert!(
                section.is_some_and(|s| s.keys.contains(&k.key)),
                "model/schema.rs describes `{}` in `{}`, which the loader does not accept",
                k.key,
                k.section
            );
        }
    }

    #[test]
    fn every_reference_points_at_a_definition() {
        let schema = model_schema();
        let text = schema.to_string();
        for s in SECTIONS.iter().filter(|s| s.name != "top") {
            assert!(schema["definitions"][s.name].is_object(), "{}", s.name);
        }
        for part in text.split("#/definitions/").skip(1) {
            let name: String = part.chars().take_while(|c| *c != '"').collect();
            assert!(schema["definitions"][&name].is_object(), "dangling $ref {name}");
        }
    }
}
