//! Every shipped example validates against `docs/model.schema.json`, and the
//! schema rejects the structural mistakes the loader rejects. The validator
//! (`tests/common/schema.rs`) panics on any keyword it does not know, so it
//! cannot pass a schema it does not understand. `python/tests/test_schema.py` runs the
//! same check with the `jsonschema` package.

mod common;

use common::schema::validate;
use serde_json::{Map, Value, json};
use toml_edit::{DocumentMut, Item};

/// TOML as the JSON a schema validator sees (what taplo does).
fn value_json(v: &toml_edit::Value) -> Value {
    match v {
        toml_edit::Value::String(s) => json!(s.value()),
        toml_edit::Value::Integer(i) => json!(i.value()),
        toml_edit::Value::Float(f) => json!(f.value()),
        toml_edit::Value::Boolean(b) => json!(b.value()),
        toml_edit::Value::Datetime(d) => json!(d.value().to_string()),
        toml_edit::Value::Array(a) => Value::Array(a.iter().map(value_json).collect()),
        toml_edit::Value::InlineTable(t) => {
            Value::Object(t.iter().map(|(k, v)| (k.to_string(), value_json(v))).collect())
        }
    }
}

fn item_json(item: &Item) -> Value {
    match item {
        Item::None => Value::Null,
        Item::Value(v) => value_json(v),
        Item::Table(t) => Value::Object(t.iter().map(|(k, v)| (k.to_string(), item_json(v))).collect()),
        Item::ArrayOfTables(a) => Value::Array(
            a.iter()
                .map(|t| {
                    Value::Object(
                        t.iter()
                            .map(|(k, v)| (k.to_string(), item_json(v)))
                            .collect::<Map<_, _>>(),
                    )
                })
                .collect(),
        ),
    }
}

fn toml_json(text: &str) -> Value {
    item_json(text.parse::<DocumentMut>().expect("valid TOML").as_item())
}

fn schema() -> Value {
    serde_json::from_str(include_str!("../docs/model.schema.json")).expect("the schema is JSON")
}

fn errors_of(text: &str) -> Vec<String> {
    let s = schema();
    let mut errors = Vec::new();
    validate(&toml_json(text), &s, &s, "model", &mut errors);
    errors
}

#[test]
fn every_example_validates_against_the_model_schema() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let errors = errors_of(&std::fs::read_to_string(&path).unwrap());
            assert!(errors.is_empty(), "{}: {errors:#?}", path.display());
            count += 1;
        }
    }
    assert!(count >= aeropoly::builtin::EXAMPLES.len());
}

#[test]
fn the_schema_rejects_structural_mistakes() {
    for (text, why) in [
        ("dofs = [\"a\"]\nstifness = [[1]]\n", "unknown key"),
        ("title = \"no dofs\"\n", "anyOf"),
        (
            "dofs = [\"a\"]\nstiffness = [[1]]\n[inputs.x]\ndescription = \"d\"\n",
            "`rhs` is required",
        ),
        (
            "dofs = [\"a\"]\nstiffness = [[1]]\n[[element]]\ndofs = [\"a\"]\nstructual = [[1]]\n",
            "unknown key",
        ),
        ("dofs = [\"a\"]\n[continuous]\nroot = \"hinged\"\n", "not one of"),
        ("dofs = [\"1a\"]\nstiffness = [[1]]\n", "not a name"),
        ("dofs = [\"a\"]\nstiffness = [[true]]\n", "not of type"),
    ] {
        let errors = errors_of(text);
        assert!(
            errors.iter().any(|e| e.contains(why)),
            "{text:?}: expected `{why}`, got {errors:?}"
        );
    }
}

/// The loader takes Unicode letters in names (`θ1`): so does the schema.
#[test]
fn unicode_names_validate() {
    let text = "dofs = [\"θ1\", \"θ2\"]\nstructural = [[2, -1], [-1, 1]]\naerodynamic = [[1, 0], [0, 1]]\n";
    aeropoly::model::parse_model(text, &Default::default()).expect("the loader takes θ1");
    assert_eq!(errors_of(text), Vec::<String>::new());
}

/// The key tables of docs/model-format.md are the ones generated from the
/// loader's sections. `AEROPOLY_BLESS=1 cargo test --test model_schema`
/// rewrites them.
#[test]
fn the_key_tables_of_the_model_format_doc_are_generated() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model-format.md");
    let text = std::fs::read_to_string(&path).unwrap();
    const BEGIN: &str = "<!-- generated: keys ";
    const END: &str = "<!-- end generated -->";
    let mut out = String::new();
    let mut rest = text.as_str();
    let mut blocks = 0;
    while let Some(at) = rest.find(BEGIN) {
        let line_end = at + rest[at..].find('\n').expect("a marker line");
        let names: Vec<&str> = rest[at + BEGIN.len()..line_end]
            .split_whitespace()
            .next()
            .expect("section names")
            .split(',')
            .collect();
        for n in &names {
            assert!(aeropoly::model::schema::section(n).is_some(), "no section `{n}`");
        }
        let end = line_end + rest[line_end..].find(END).expect("an end marker");
        out.push_str(&rest[..=line_end]);
        out.push_str(&aeropoly::model::schema::keys_markdown(&names));
        rest = &rest[end..];
        blocks += 1;
    }
    out.push_str(rest);
    assert_eq!(blocks, 2, "docs/model-format.md has its two generated key blocks");
    // Every section is in one of the blocks.
    for s in aeropoly::model::schema::SECTIONS {
        assert!(
            out.contains(&aeropoly::model::schema::keys_table(s)),
            "{} not listed",
            s.name
        );
    }
    if std::env::var_os("AEROPOLY_BLESS").is_some() {
        std::fs::write(&path, &out).unwrap();
    } else {
        assert!(
            text == out,
            "docs/model-format.md's key tables are stale: run `AEROPOLY_BLESS=1 cargo test --release --test model_schema`"
        );
    }
}
