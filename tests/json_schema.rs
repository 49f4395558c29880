//! The JSON report of every built-in example (and a bound variant) matches
//! `docs/report.schema.json`. The validator below covers the subset of JSON
//! Schema 2020-12 the schema uses: `$ref` into `$defs`, `type` (one or a list),
//! `enum`, `properties`, `required`, `additionalProperties`, `items`,
//! `minItems`/`maxItems`.

use std::process::Command;

use serde_json::Value;

fn type_ok(v: &Value, t: &str) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_u64() || v.is_i64(),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        other => panic!("schema type {other} not supported by this validator"),
    }
}

fn validate(v: &Value, s: &Value, root: &Value, path: &str, errors: &mut Vec<String>) {
    if let Some(r) = s.get("$ref").and_then(Value::as_str) {
        let name = r.strip_prefix("#/$defs/").expect("local $defs ref");
        return validate(v, &root["$defs"][name], root, path, errors);
    }
    if let Some(t) = s.get("type") {
        let ok = match t {
            Value::String(t) => type_ok(v, t),
            Value::Array(ts) => ts.iter().any(|t| type_ok(v, t.as_str().expect("type name"))),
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
        errors.push(format!("{path}: {v} not in {e:?}"));
    }
    if let Some(obj) = v.as_object() {
        let props = s.get("properties").and_then(Value::as_object);
        for r in s.get("required").and_then(Value::as_array).into_iter().flatten() {
            let k = r.as_str().expect("key");
            if !obj.contains_key(k) {
                errors.push(format!("{path}: missing required `{k}`"));
            }
        }
        for (k, x) in obj {
            let p = format!("{path}.{k}");
            match props.and_then(|p| p.get(k)) {
                Some(ps) => validate(x, ps, root, &p, errors),
                None => match s.get("additionalProperties") {
                    Some(Value::Bool(false)) => errors.push(format!("{p}: not in the schema")),
                    Some(extra @ Value::Object(_)) => validate(x, extra, root, &p, errors),
                    _ => {}
                },
            }
        }
    }
    if let Some(arr) = v.as_array() {
        let n = arr.len() as u64;
        if s.get("minItems").and_then(Value::as_u64).is_some_and(|m| n < m)
            || s.get("maxItems").and_then(Value::as_u64).is_some_and(|m| n > m)
        {
            errors.push(format!("{path}: {n} items out of bounds"));
        }
        if let Some(items) = s.get("items") {
            for (i, x) in arr.iter().enumerate() {
                validate(x, items, root, &format!("{path}[{i}]"), errors);
            }
        }
    }
}

fn report(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_aeropoly"))
        .args(["analyze", "--format", "json"])
        .args(args)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

#[test]
fn every_report_matches_the_documented_schema() {
    let schema: Value = serde_json::from_str(include_str!("../docs/report.schema.json")).expect("the schema parses");
    let mut runs: Vec<Vec<&str>> = aeropoly::builtin::EXAMPLES
        .iter()
        .map(|e| vec!["--example", e.name])
        .collect();
    runs.push(vec!["--example", "twist_feedback", "--set", "k=-2"]);
    runs.push(vec!["--example", "staggered_equilibrium", "--set", "t=0.3"]);
    for args in runs {
        let mut errors = Vec::new();
        validate(&report(&args), &schema, &schema, "$", &mut errors);
        assert!(errors.is_empty(), "{args:?}:\n{}", errors.join("\n"));
    }
}

#[test]
fn the_validator_rejects_what_it_should() {
    let schema: Value = serde_json::from_str(include_str!("../docs/report.schema.json")).expect("the schema parses");
    let mut v = report(&["--example", "two_segment"]);
    v["real_roots"][0]["class"] = Value::String("sideways".into());
    v["surprise"] = Value::Bool(true);
    v.as_object_mut().expect("object").remove("title");
    let mut errors = Vec::new();
    validate(&v, &schema, &schema, "$", &mut errors);
    assert_eq!(errors.len(), 3, "{errors:?}");
}
