//! The JSON report: a stable contract for programs. Exact quantities are
//! strings (`"9/10"`, `"10*t - 3"`), coefficient lists ascend in powers of the
//! variable, floats are plain numbers and every root carries its exact
//! bracket.

use serde_json::{Map, Value, json};

use super::{coefficient_strings, json_float as float, primitive, root_json, roots_json};
use crate::analysis::{Analysis, NoDivergence};
use crate::domain::format_rational;
use crate::model::Model;

/// The JSON report of an analysis.
pub fn report(model: &Model, a: &Analysis) -> Value {
    let syms = &model.symbols;
    let var = &model.variable;
    let (content, prim) = primitive(&a.characteristic);
    let mut out = Map::new();
    out.insert("title".into(), json!(model.title));
    out.insert("variable".into(), json!(var));
    out.insert("dofs".into(), json!(model.dofs));
    out.insert("free".into(), json!(model.free_symbols()));
    out.insert(
        "parameters".into(),
        Value::Object(
            model
                .parameters
                .iter()
                .map(|(k, v)| (k.clone(), json!(format_rational(v))))
                .collect(),
        ),
    );
    out.insert(
        "characteristic".into(),
        json!({
            "coefficients": coefficient_strings(&a.characteristic, syms),
            "primitive": coefficient_strings(&prim, syms),
            "content": format_rational(&content),
            "degree": a.characteristic.degree(),
            "text": a.characteristic.to_text(var, syms),
            "latex": a.characteristic.to_latex(var, syms),
        }),
    );
    let mut responses = Map::new();
    for (input, nums) in &a.responses {
        let per_dof: Map<String, Value> = model
            .dofs
            .iter()
            .zip(nums)
            .map(|(d, p)| (d.clone(), json!(coefficient_strings(p, syms))))
            .collect();
        responses.insert(input.clone(), Value::Object(per_dof));
    }
    out.insert("responses".into(), Value::Object(responses));

    let mut outputs = Map::new();
    for o in &a.outputs {
        let mut m = Map::new();
        m.insert("input".into(), json!(o.input));
        m.insert("numerator".into(), json!(coefficient_strings(&o.numerator, syms)));
        m.insert("rigid".into(), json!(coefficient_strings(&o.rigid, syms)));
        m.insert("text".into(), json!(o.numerator.to_text(var, syms)));
        m.insert(
            "real_roots".into(),
            o.real_roots.as_ref().map_or(Value::Null, |rs| roots_json(rs)),
        );
        m.insert("reversal".into(), o.reversal.as_ref().map_or(Value::Null, root_json));
        outputs.insert(o.name.clone(), Value::Object(m));
    }
    out.insert("outputs".into(), Value::Object(outputs));
    out.insert(
        "crossovers".into(),
        Value::Array(
            a.crossovers
                .iter()
                .map(|c| {
                    json!({
                        "outputs": c.outputs,
                        "coefficients": coefficient_strings(&c.poly, syms),
                        "text": c.poly.to_text(var, syms),
                        "real_roots": c.real_roots.as_ref().map(|rs| roots_json(rs)),
                    })
                })
                .collect(),
        ),
    );

    match &a.roots {
        Some(r) => {
            let reals: Vec<Value> = r
                .real
                .iter()
                .map(|c| {
                    let mut m = Map::new();
                    m.insert("value".into(), float(c.root.value));
                    m.insert(
                        "bracket".into(),
                        json!([format_rational(&c.root.lo), format_rational(&c.root.hi)]),
                    );
                    m.insert(
                        "exact".into(),
                        c.root.exact.as_ref().map_or(Value::Null, |x| json!(format_rational(x))),
                    );
                    m.insert("multiplicity".into(), json!(c.root.multiplicity));
                    m.insert("class".into(), json!(c.class.name()));
                    m.insert("index_below".into(), json!(c.index_below));
                    m.insert("index_above".into(), json!(c.index_above));
                    if let Some(mode) = &c.mode {
                        m.insert(
                            "mode".into(),
                            Value::Array(mode.shape.iter().map(|&x| float(x)).collect()),
                        );
                        if let Some(r) = mode.residual {
                            m.insert("mode_residual".into(), float(r));
                        }
                        if let Some(ex) = &mode.exact {
                            m.insert(
                                "mode_exact".into(),
                                json!(ex.iter().map(format_rational).collect::<Vec<_>>()),
                            );
                        }
                    }
                    if let Some((e, exact)) = &c.strain_energy {
                        m.insert("strain_energy".into(), float(*e));
                        if let Some(x) = exact {
                            m.insert("strain_energy_exact".into(), json!(format_rational(x)));
                        }
                    }
                    Value::Object(m)
                })
                .collect();
            out.insert("real_roots".into(), Value::Array(reals));
            out.insert(
                "complex_roots".into(),
                Value::Array(
                    r.complex
                        .iter()
                        .map(|z| json!({"re": float(z.re), "im": float(z.im), "multiplicity": z.multiplicity, "residual": float(z.residual)}))
                        .collect(),
                ),
            );
            out.insert(
                "stability".into(),
                json!({
                    "method": r.index_method.describe(),
                    "intervals": r.intervals.iter().map(|iv| json!({
                        "from": iv.from.map(float),
                        "to": iv.to.map(float),
                        "sample": format_rational(&iv.sample),
                        "index": iv.index,
                        "undecidable": iv.undecidable,
                    })).collect::<Vec<_>>(),
                }),
            );
            let divergence = match r.divergence() {
                Ok(c) => {
                    let mut m = Map::new();
                    m.insert("value".into(), float(c.root.value));
                    m.insert("qbar".into(), float(c.root.value));
                    m.insert(
                        "bracket".into(),
                        json!([format_rational(&c.root.lo), format_rational(&c.root.hi)]),
                    );
                    m.insert("exact".into(), json!(c.root.exact.as_ref().map(format_rational)));
                    m.insert("multiplicity".into(), json!(c.root.multiplicity));
                    if let Some(mode) = &c.mode {
                        m.insert(
                            "mode".into(),
                            Value::Array(mode.shape.iter().map(|&x| float(x)).collect()),
                        );
                        if let Some(r) = mode.residual {
                            m.insert("mode_residual".into(), float(r));
                        }
                    }
                    if let Some((e, _)) = &c.strain_energy {
                        m.insert("strain_energy".into(), float(*e));
                    }
                    Value::Object(m)
                }
                Err(_) => Value::Null,
            };
            out.insert("divergence".into(), divergence);
            out.insert(
                "divergence_note".into(),
                match r.divergence() {
                    Ok(_) => Value::Null,
                    Err(why) => json!(why.describe()),
                },
            );
        }
        None => {
            out.insert("real_roots".into(), Value::Null);
            out.insert("complex_roots".into(), Value::Null);
            out.insert("stability".into(), Value::Null);
            out.insert("divergence".into(), Value::Null);
            let why = if a.characteristic.is_zero() {
                NoDivergence::Singular.describe()
            } else {
                "roots are not computed while symbols are free"
            };
            out.insert("divergence_note".into(), json!(why));
        }
    }
    out.insert(
        "checks".into(),
        Value::Array(
            a.checks
                .iter()
                .map(|c| json!({"what": c.what, "printed": c.printed, "computed": c.computed, "agrees": !c.status.is_disagreement(), "verdict": c.status.describe()}))
                .collect(),
        ),
    );
    let (closed_form, critical) = super::symbolic::json(model, a);
    out.insert("closed_form".into(), closed_form);
    out.insert("critical".into(), critical);
    out.insert("warnings".into(), json!(a.warnings));
    out.insert(
        "timings_ms".into(),
        json!({
            "parse": a.timings.parse,
            "determinant": a.timings.determinant,
            "roots": a.timings.roots,
            "isolation": a.timings.isolation,
            "classification": a.timings.classification,
            "modes": a.timings.modes,
            "total": a.timings.total,
        }),
    );
    Value::Object(out)
}
