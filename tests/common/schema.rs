//! A JSON Schema validator for the keywords the project's two schemas use
//! (`docs/report.schema.json`, 2020-12 with `$defs`; `docs/model.schema.json`,
//! draft-07 with `definitions`): `$ref` to a local definition, `type` (one or
//! a list), `enum`, `pattern` (only the name pattern), `properties`,
//! `additionalProperties`, `required`, `items`, `minItems`, `maxItems`,
//! `minimum`, `propertyNames`, `anyOf`, `oneOf`, `const`, and `format` (an
//! annotation: the schemas use it for `double`, `uint` and the like, which
//! `type` already checks). It panics on any other keyword, so it
//! cannot pass a schema it does not understand. The Python suite runs the
//! same schemas through the `jsonschema` package.

use serde_json::{Value, json};

/// The name pattern of `docs/model.schema.json`.
pub const NAME_PATTERN: &str = "^[A-Za-z_\\u00C0-\\uFFFF][A-Za-z0-9_\\u00C0-\\uFFFF]*$";

/// What NAME_PATTERN matches: ASCII letters, digits and `_`, and any
/// character from U+00C0 up (the loader then takes only letters there).
pub fn is_name(s: &str) -> bool {
    let wide = |x: char| ('\u{C0}'..='\u{FFFF}').contains(&x);
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_alphabetic() || f == '_' || wide(f))
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_' || wide(x))
}

fn type_ok(v: &Value, t: &str) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_i64() || v.is_u64(),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        other => panic!("type {other} is not supported by this validator"),
    }
}

pub fn validate(v: &Value, s: &Value, root: &Value, path: &str, errors: &mut Vec<String>) {
    let obj = s.as_object().expect("a schema is an object");
    for key in obj.keys() {
        let known = [
            "$schema",
            "$id",
            "$ref",
            "$defs",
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
            "maxItems",
            "minimum",
            "propertyNames",
            "anyOf",
            "oneOf",
            "const",
            "format",
            "definitions",
        ];
        assert!(
            known.contains(&key.as_str()),
            "keyword {key} is not supported by this validator"
        );
    }
    if let Some(r) = s.get("$ref").and_then(Value::as_str) {
        let (defs, name) = r
            .strip_prefix("#/definitions/")
            .map(|n| ("definitions", n))
            .or_else(|| r.strip_prefix("#/$defs/").map(|n| ("$defs", n)))
            .expect("a local definition");
        return validate(v, &root[defs][name], root, path, errors);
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
    if let Some(c) = s.get("const")
        && c != v
    {
        errors.push(format!("{path}: {v} is not {c}"));
    }
    if let Some(alts) = s.get("oneOf").and_then(Value::as_array) {
        let fits = alts
            .iter()
            .filter(|alt| {
                let mut e = Vec::new();
                validate(v, alt, root, path, &mut e);
                e.is_empty()
            })
            .count();
        if fits != 1 {
            errors.push(format!("{path}: matches {fits} of oneOf, not exactly one"));
        }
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
        if let Some(n) = s.get("maxItems").and_then(Value::as_u64)
            && (a.len() as u64) > n
        {
            errors.push(format!("{path}: more than {n} items"));
        }
        if let Some(items) = s.get("items") {
            for (i, x) in a.iter().enumerate() {
                validate(x, items, root, &format!("{path}[{i}]"), errors);
            }
        }
    }
}
