//! Inputs found by fuzzing (`fuzz/`, see docs/testing.md), kept as
//! regression tests: each must give a value or a located error, without a
//! panic. `expression-*` files go through the expression parser, `model-*`
//! files through the loader and, when they load, the analysis.

use std::path::Path;

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::expr::{Binding, Scope, parse_expression};
use aeropoly::model::{LoadOptions, parse_model};

struct Names;
impl Scope for Names {
    fn resolve(&self, name: &str) -> Option<Binding> {
        ["qbar", "k", "t"].iter().position(|n| *n == name).map(Binding::Var)
    }
    fn known_names(&self) -> Vec<String> {
        vec!["qbar".into(), "k".into(), "t".into()]
    }
}

#[test]
fn fuzz_findings_stay_fixed() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(!files.is_empty());
    let (mut expressions, mut models) = (0, 0);
    for f in files {
        let bytes = std::fs::read(&f).unwrap();
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("expression-") {
            expressions += 1;
            if let Err(e) = parse_expression(text, &Names) {
                assert!(e.span.end <= text.len(), "{name}: {e:?}");
            }
        } else if name.starts_with("model-") {
            models += 1;
            let options = LoadOptions {
                max_dofs: 6,
                ..Default::default()
            };
            match parse_model(text, &options) {
                Ok(m) => {
                    analyze(&m, &AnalysisOptions::default());
                }
                Err(e) => {
                    let l = e
                        .location
                        .unwrap_or_else(|| panic!("{name}: an error without a location: {e}"));
                    assert!(l.line <= text.lines().count() + 1, "{name}: {e}");
                }
            }
        }
    }
    // Both branches run on at least one file.
    assert!(
        expressions >= 1 && models >= 2,
        "{expressions} expression and {models} model files"
    );
}

#[test]
fn the_slow_power_found_by_fuzzing_is_a_located_error() {
    // `(qbar+1.)^423/…++` took over 10 s (rational gcd per term product) before
    // products were done over a common integer denominator.
    let e = parse_expression("(qbar+1.)^423/9799991+1+9+9++", &Names).unwrap_err();
    assert_eq!(e.span.start, 29);
    assert!(e.to_string().starts_with("unexpected end of expression"), "{e}");
}
