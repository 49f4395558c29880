//! Every shipped example validates against `docs/model.schema.json`, and the
//! schema rejects the structural mistakes the loader rejects. The validator
//! below covers the draft-07 keywords the schema uses (`$ref` into
//! `definitions`, `type`, `enum`, `pattern` — only the name pattern —,
//! `properties`, `additionalProperties`, `required`, `items`, `minItems`,
//! `minimum`, `propertyNames`, `anyOf`) and panics on any other, so it cannot
//! pass a schema it does not understand. `python/tests/test_schema.py` runs the
//! same check with the `jsonschema` package.

use serde_json::{Map, Value, json};
use toml_edit::{DocumentMut, Item};

const NAME_PATTERN: &str = "^[A-Za-z_][A-Za-z0-9_]*$";

fn is_name(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_alphabetic() || f == '_') && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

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

fn type_ok(v: &Value, t: &str) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_i64() || v.is_u64(),
        "boolean" => v.is_boolean(),
        other => panic!("type {other} is not supported by this validator"),
    }
}

fn validate(v: &Value, s: &Value, root: &Value, path: &str, errors: &mut Vec<String>) {
    let obj = s.as_object().expect("a schema is an object");
    for key in obj.keys() {
        let known = [
            "$schema",
            "$id",
            "$ref",
            "title",
            "description",
            "type",
            "enum",
            "pattern",
            "properties",
            "additionalProperties",
            "required",
            "items",
            "minItems",
            "minimum",
            "propertyNames",
            "anyOf",
            "definitions",
        ];
        assert!(
            known.contains(&key.as_str()),
            "keyword {key} is not supported by this validator"
        );
    }
    if let Some(r) = s.get("$ref").and_then(Value::as_str) {
        let name = r.strip_prefix("#/definitions/").expect("a local definition");
        return validate(v, &root["definitions"][name], root, path, errors);
    }
    if let Some(t) = s.get("type") {
        let ok = match t {
            Value::String(t) => type_ok(v, t),
            Value::Array(ts) => ts.iter().any(|t| type_ok(v, t.as_str().unwrap())),
            _ => panic!("bad type"),
        };
        if !ok {
            errors.push(format!("{path}: {v} is not of type {t}"));
            return;
        }
    }
    if let Some(e) = s.get("enum").and_then(Value::as_array)
        && !e.contains(v)
    {
        errors.push(format!("{path}: {v} is not one of {e:?}"));
    }
    if let Some(p) = s.get("pattern").and_then(Value::as_str) {
        assert_eq!(p, NAME_PATTERN, "only the name pattern is supported");
        if let Some(text) = v.as_str()
            && !is_name(text)
        {
            errors.push(format!("{path}: `{text}` is not a name"));
        }
    }
    if let (Some(m), Some(x)) = (s.get("minimum").and_then(Value::as_f64), v.as_f64())
        && x < m
    {
        errors.push(format!("{path}: {x} < {m}"));
    }
    if let Some(alts) = s.get("anyOf").and_then(Value::as_array) {
        let fits = alts.iter().any(|alt| {
            let mut e = Vec::new();
            validate(v, alt, root, path, &mut e);
            e.is_empty()
        });
        if !fits {
            errors.push(format!("{path}: matches none of anyOf"));
        }
    }
    if let Some(o) = v.as_object() {
        for r in s.get("required").and_then(Value::as_array).into_iter().flatten() {
            let r = r.as_str().unwrap();
            if !o.contains_key(r) {
                errors.push(format!("{path}: `{r}` is required"));
            }
        }
        let props = s.get("properties").and_then(Value::as_object);
        for (k, x) in o {
            let sub = format!("{path}.{k}");
            if let Some(names) = s.get("propertyNames") {
                validate(&json!(k), names, root, &sub, errors);
            }
            match (props.and_then(|p| p.get(k)), s.get("additionalProperties")) {
                (Some(ps), _) => validate(x, ps, root, &sub, errors),
                (None, Some(Value::Bool(false))) => errors.push(format!("{sub}: unknown key")),
                (None, Some(extra)) if extra.is_object() => validate(x, extra, root, &sub, errors),
                _ => {}
            }
        }
    }
    if let Some(a) = v.as_array() {
        if let Some(n) = s.get("minItems").and_then(Value::as_u64)
            && (a.len() as u64) < n
        {
            errors.push(format!("{path}: fewer than {n} items"));
        }
        if let Some(items) = s.get("items") {
            for (i, x) in a.iter().enumerate() {
                validate(x, items, root, &format!("{path}[{i}]"), errors);
            }
        }
    }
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
