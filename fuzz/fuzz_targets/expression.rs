//! Any text through the expression parser: an `Ok` polynomial or a located
//! error, never a panic, a hang or a runaway allocation.
#![no_main]

use aeropoly::model::expr::{Binding, Scope, parse_expression};
use libfuzzer_sys::fuzz_target;

struct Names;

impl Scope for Names {
    fn resolve(&self, name: &str) -> Option<Binding> {
        match name {
            "qbar" => Some(Binding::Var(0)),
            "k" => Some(Binding::Var(1)),
            "t" => Some(Binding::Var(2)),
            "c" => Some(Binding::Value(aeropoly::domain::rat(2, 5))),
            "theta1" => Some(Binding::Forbidden("a dof".into())),
            _ => None,
        }
    }
    fn known_names(&self) -> Vec<String> {
        ["qbar", "k", "t", "c", "theta1"].map(String::from).to_vec()
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(e) = parse_expression(text, &Names) {
            // The span must lie inside the text.
            assert!(e.span.start <= text.len() && e.span.end <= text.len(), "{e:?}");
            let _ = e.to_string();
        }
    }
});
