//! Reports people read: the Markdown and LaTeX derivations and the SVG plots
//! for every built-in example, the CLI flags that produce them, a pdflatex
//! compile where pdflatex is installed, and the library-API examples.

mod common;
use common::{aeropoly, stdout};

use std::path::{Path, PathBuf};
use std::process::Command;

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::builtin::EXAMPLES;
use aeropoly::model::parse_model;
use aeropoly::plot::{determinant_chart, effectiveness_chart, locus_chart};
use aeropoly::report::{latex, markdown};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("aeropoly-presentation-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// Every example renders in both formats with the derivation in order, and
/// every plot that applies to it builds.
#[test]
fn every_example_renders_and_plots() {
    for ex in EXAMPLES {
        let m = parse_model(ex.source, &Default::default()).expect(ex.name);
        let a = analyze(&m, &AnalysisOptions::default());
        let md = markdown::report(&m, &a);
        let order = [
            "## The model",
            "## Aeroelastic stiffness matrix",
            "## Characteristic polynomial",
        ];
        let pos: Vec<usize> = order
            .iter()
            .map(|h| md.find(h).unwrap_or_else(|| panic!("{}: {h}", ex.name)))
            .collect();
        assert!(pos.windows(2).all(|w| w[0] < w[1]), "{}", ex.name);
        // Display maths opens and closes on lines of its own; inline `$` pairs up on every other line.
        assert_eq!(md.lines().filter(|l| *l == "$$").count() % 2, 0, "{}", ex.name);
        for line in md.lines().filter(|l| *l != "$$") {
            assert_eq!(
                line.replace("\\$", "").matches('$').count() % 2,
                0,
                "{}: {line}",
                ex.name
            );
        }
        let tex = latex::report(&m, &a, false);
        assert!(
            tex.starts_with("\\documentclass") && tex.ends_with("\\end{document}\n"),
            "{}",
            ex.name
        );
        // Balanced math delimiters in every paragraph line of the LaTeX.
        for line in tex.lines() {
            assert_eq!(line.matches('$').count() % 2, 0, "{}: {line}", ex.name);
        }
        if m.free_symbols().is_empty() {
            assert!(md.contains("## Roots and stability"), "{}", ex.name);
            let svg = determinant_chart(&m, &a, (0.0, 8.0)).expect(ex.name).to_svg();
            assert!(svg.contains("</svg>"));
            if a.outputs.iter().any(|o| !o.rigid.is_zero()) {
                effectiveness_chart(&m, &a, (0.0, 3.0)).expect(ex.name);
            }
        } else if m.free_symbols().len() == 1 {
            let c = locus_chart(&m, None, (-3.0, 3.0), (0.0, 8.0), 12, &|_, _| {}).expect(ex.name);
            assert!(c.to_svg().contains("Root locus"));
        }
    }
}

#[test]
fn markdown_of_the_default_model() {
    let o = aeropoly(&["analyze", "--example", "two_segment_aileron", "--format", "markdown"]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.starts_with("# Two-segment wing, outboard aileron\n"), "{s}");
    assert!(s.contains("\\Delta &= \\left(-\\bar{q} + 2\\right)\\,\\left(-\\bar{q} + 1\\right) - \\left(-1\\right)\\,\\left(-1\\right)"), "{s}");
    assert!(
        s.contains("| $-\\infty < \\bar{q} < 0.3819660113$ | $-1$ | 0 | stable |"),
        "{s}"
    );
    // Each root with the bracket that proves it: (3 − √5)/2 = 0.38196601125…
    assert!(
        s.contains("$\\bar{q}_R \\approx 0.1562903753 \\in \\left[0.1562903752, 0.1562903753\\right]$"),
        "{s}"
    );
    assert!(
        s.contains("$\\bar{q}_D \\approx 0.3819660113 \\in \\left[0.3819660112, 0.3819660113\\right]$"),
        "{s}"
    );
}

#[test]
fn quiet_analyze_is_silent_on_stderr() {
    for args in [
        vec!["analyze", "--example", "three_segment", "-q"],
        vec!["analyze", "--example", "three_segment"],
    ] {
        let o = aeropoly(&args);
        assert!(o.status.success());
        assert!(o.stderr.is_empty(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
}

#[test]
fn latex_factors_and_fragment() {
    let o = aeropoly(&["analyze", "--example", "two_segment", "--format", "latex"]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.contains("\\usepackage{amsmath}"));
    assert!(
        s.contains("&= \\left(\\bar{q} - 1\\right)\\left(\\bar{q} - 6\\right)"),
        "{s}"
    );
    let o = aeropoly(&["analyze", "--example", "two_segment", "--format", "latex", "--fragment"]);
    let f = stdout(&o);
    assert!(!f.contains("\\documentclass") && !f.contains("\\begin{document}"));
    assert!(f.contains("\\section*{Characteristic polynomial}"));
}

fn pdflatex_available() -> bool {
    Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

fn compile(dir: &Path, name: &str, tex: &str) {
    let file = dir.join(format!("{name}.tex"));
    std::fs::write(&file, tex).expect("write the document");
    let o = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", &format!("{name}.tex")])
        .current_dir(dir)
        .output()
        .expect("pdflatex runs");
    assert!(
        o.status.success(),
        "pdflatex failed on {name}:\n{}",
        String::from_utf8_lossy(&o.stdout)
    );
    assert!(dir.join(format!("{name}.pdf")).exists());
}

/// The generated documents compile with a stock pdflatex (skipped, with a
/// message, where pdflatex is not installed; CI installs texlive-latex-base).
#[test]
fn latex_compiles_with_pdflatex() {
    if !pdflatex_available() {
        eprintln!(
            "SKIPPED latex_compiles_with_pdflatex: pdflatex is not installed (apt-get install texlive-latex-base)"
        );
        return;
    }
    let dir = scratch("tex");
    for ex in EXAMPLES {
        let m = parse_model(ex.source, &Default::default()).expect(ex.name);
        let a = analyze(&m, &AnalysisOptions::default());
        compile(&dir, ex.name, &latex::report(&m, &a, false));
    }
    let m = parse_model(EXAMPLES[0].source, &Default::default()).expect("parses");
    let a = analyze(&m, &AnalysisOptions::default());
    let body = latex::report(&m, &a, true);
    compile(
        &dir,
        "fragment",
        &format!("\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{body}\\end{{document}}\n"),
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_command_writes_svg() {
    let dir = scratch("svg");
    for (what, example, extra) in [
        ("det", "three_segment", vec![]),
        ("effectiveness", "two_segment_aileron", vec!["--range", "0..3"]),
        (
            "locus",
            "twist_feedback",
            vec!["--param-range", "-8..2", "--steps", "20"],
        ),
    ] {
        let out = dir.join(format!("{what}-{example}.svg"));
        let mut args = vec![
            "plot",
            "--example",
            example,
            "--what",
            what,
            "-o",
            out.to_str().expect("utf-8"),
        ];
        args.extend(extra);
        let o = aeropoly(&args);
        assert!(o.status.success(), "{what}: {}", String::from_utf8_lossy(&o.stderr));
        assert!(o.stderr.is_empty(), "no progress bar when stderr is not a terminal");
        let svg = std::fs::read_to_string(&out).expect("written");
        assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{what}");
    }
    // To stdout without -o.
    let o = aeropoly(&["plot", "--example", "two_segment"]);
    assert!(stdout(&o).contains("entry (stable → unstable)"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_errors_are_input_errors() {
    let o = aeropoly(&["plot", "--example", "twist_feedback"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("free symbols k are left symbolic"));
    let o = aeropoly(&["plot", "--example", "two_segment", "--what", "effectiveness"]);
    assert_eq!(o.status.code(), Some(2));
    let o = aeropoly(&["plot", "--example", "two_segment", "--what", "locus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no free symbol"));
    let o = aeropoly(&["plot", "--example", "two_segment", "--range", "3..1"]);
    assert_eq!(o.status.code(), Some(2));
}

/// The library-API examples (`cargo run --example NAME`) run and pass their
/// own assertions; cargo builds them before the tests.
#[test]
fn api_examples_run() {
    let exe = std::env::current_exe().expect("the test binary");
    let examples = exe.parent().and_then(Path::parent).map(|p| p.join("examples"));
    for name in ["api_two_segment", "api_typical_section"] {
        let Some(bin) = examples.as_ref().map(|d| d.join(name)).filter(|b| b.exists()) else {
            eprintln!("SKIPPED {name}: the example binary was not built next to the tests");
            continue;
        };
        let o = Command::new(bin).output().expect("runs");
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
    }
}
