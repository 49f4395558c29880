//! Any text through the model loader, and every model it accepts through the
//! analysis when it is small: a model or a located error, never a panic.
#![no_main]

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::model::{LoadOptions, parse_model};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let options = LoadOptions { max_dofs: 6, ..Default::default() };
    match parse_model(text, &options) {
        Ok(model) => {
            // Keep each run short: analyse only models of modest degree.
            let small = (0..model.size())
                .all(|i| (0..model.size()).all(|j| model.stiffness.get(i, j).total_degree() <= 6));
            if small {
                let _ = analyze(&model, &AnalysisOptions::default());
            }
        }
        Err(e) => {
            if let Some(l) = e.location {
                assert!(l.line >= 1 && l.column >= 1);
                assert!(l.line <= text.lines().count().max(1) + 1, "{e:?}");
            }
            let _ = e.to_string();
        }
    }
});
