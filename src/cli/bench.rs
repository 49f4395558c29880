//! `aeropoly bench`: the issue's workloads (chain, dense, textbook suite)
//! timed in one run next to the reference figures, and next to FLINT
//! (python-flint) and SymPy measured in the same run when they are installed.

use std::io::Write;
use std::process::{Command, Stdio};
use std::time::Instant;

use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::builtin::EXAMPLES;
use aeropoly::domain::{Q, int};
use aeropoly::matrix::{DetMethod, Matrix, determinant_auto};
use aeropoly::model::parse_model;
use aeropoly::report;
use aeropoly::workloads;

use super::InputError;

/// Arguments of `bench`.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// Chain sizes to run (of 50, 100, 200, 400, 1000).
    #[arg(long, value_delimiter = ',', default_values_t = vec![50, 100, 200, 400, 1000])]
    pub chain: Vec<usize>,
    /// Dense sizes to run (of 10, 20, 40, 80).
    #[arg(long, value_delimiter = ',', default_values_t = vec![10, 20, 40, 80])]
    pub dense: Vec<usize>,
    /// Do not run python-flint / SymPy even if installed.
    #[arg(long)]
    pub no_peers: bool,
}

/// The reference figures quoted in the issue (seconds, same 2-core machine class).
fn reference(workload: &str, stage: &str, n: usize) -> Option<f64> {
    match (workload, stage, n) {
        ("chain", "det", 100) => Some(0.0022),
        ("chain", "det", 200) => Some(0.021),
        ("chain", "det", 400) => Some(0.36),
        ("chain", "roots", 100) => Some(0.62),
        ("chain", "roots", 200) => Some(8.9),
        ("sympy", "roots", 50) => Some(0.21),
        ("dense", "det", 20) => Some(0.0033),
        ("dense", "det", 40) => Some(0.020),
        ("dense", "det", 80) => Some(0.445),
        _ => None,
    }
}

const PEER_SCRIPT: &str = r#"
import json, sys, time
job = json.load(sys.stdin)
try:
    import flint
except ImportError:
    flint = None
try:
    import sympy
except ImportError:
    sympy = None
def best(f, reps):
    t = float("inf")
    for _ in range(reps):
        s = time.perf_counter(); f(); t = min(t, time.perf_counter() - s)
    return t
out = {}
ks, ka, n = job["ks"], job["ka"], job["n"]
reps = 3 if n <= 200 else 1
if job["kind"] == "chain":
    if flint:
        m = flint.fmpz_mat(ks)
        out["flint charpoly"] = best(lambda: m.charpoly(), reps)
        if n <= 200:
            p = m.charpoly()
            out["flint complex_roots"] = best(lambda: p.complex_roots(), 1)
    if sympy and n <= 50:
        x = sympy.Symbol("x")
        p = sympy.Poly(sympy.Matrix(ks).charpoly(x).as_expr(), x)
        out["sympy real_roots"] = best(lambda: p.real_roots(), 1)
else:
    if flint:
        a, s = flint.fmpq_mat(ka), flint.fmpq_mat(ks)
        out["flint inv*charpoly"] = best(lambda: (a.inv() * s).charpoly(), reps)
out["missing"] = [name for name, mod in (("python-flint", flint), ("sympy", sympy)) if mod is None]
print(json.dumps(out))
"#;

/// Runs the peers on one workload; `Err` says why not.
fn peers(kind: &str, parts: &Parts) -> Result<serde_json::Value, String> {
    let ints = |m: &Matrix<Q>| -> Vec<Vec<String>> {
        (0..m.rows())
            .map(|i| m.row(i).iter().map(|q| q.to_string()).collect())
            .collect()
    };
    // Numbers as JSON integers (they are integers in both workloads).
    let job = format!(
        "{{\"kind\": \"{kind}\", \"n\": {}, \"ks\": {}, \"ka\": {}}}",
        parts.0.rows(),
        serde_json::to_string(&ints(&parts.0))
            .unwrap_or_default()
            .replace('"', ""),
        serde_json::to_string(&ints(&parts.1))
            .unwrap_or_default()
            .replace('"', "")
    );
    let mut child = Command::new("python3")
        .args(["-c", PEER_SCRIPT])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|_| "python3 not found".to_string())?;
    child
        .stdin
        .take()
        .ok_or("no stdin")?
        .write_all(job.as_bytes())
        .map_err(|e| e.to_string())?;
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    serde_json::from_slice(&out.stdout).map_err(|_| "the peer script failed".to_string())
}

struct Row {
    workload: String,
    stage: String,
    ours: f64,
    peer: Option<(String, f64)>,
    reference: Option<f64>,
    note: String,
}

fn best_of<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        let v = f();
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(v);
    }
    (best, last.expect("at least one repetition"))
}

type Parts = (Matrix<Q>, Matrix<Q>);

/// The peers' timings for one workload (`Null` when not run), noting what is missing.
fn peer_of(no_peers: bool, kind: &str, parts: &Parts, missing: &mut Vec<String>) -> serde_json::Value {
    if no_peers {
        return serde_json::Value::Null;
    }
    match peers(kind, parts) {
        Ok(v) => {
            for m in v["missing"].as_array().into_iter().flatten().filter_map(|m| m.as_str()) {
                if !missing.iter().any(|x| x == m) {
                    missing.push(m.to_string());
                }
            }
            v
        }
        Err(e) => {
            if !missing.contains(&e) {
                missing.push(e);
            }
            serde_json::Value::Null
        }
    }
}

/// Runs `bench`, returning the table.
pub fn run(args: BenchArgs) -> Result<String, InputError> {
    let mut rows = Vec::new();
    let mut missing: Vec<String> = Vec::new();
    let get = |v: &serde_json::Value, k: &str| v.get(k).and_then(|x| x.as_f64()).map(|t| (k.to_string(), t));
    for &n in &args.chain {
        let parts = workloads::chain(n);
        let k = workloads::pencil(&parts);
        let reps = if n <= 200 { 3 } else { 1 };
        let (det_s, _) = best_of(reps, || determinant_auto(&k));
        let model = workloads::model("chain", &parts);
        let (_, a) = best_of(1, || analyze(&model, &AnalysisOptions::default()));
        let roots = a.roots.as_ref();
        let count = roots.map_or(0, |r| r.real.len());
        let lowest = roots.and_then(|r| r.real.first()).map_or(f64::NAN, |r| r.root.value);
        let exact = workloads::chain_lowest_root(n);
        let peer = peer_of(args.no_peers, "chain", &parts, &mut missing);
        rows.push(Row {
            workload: format!("chain N={n}"),
            stage: "det".into(),
            ours: det_s,
            peer: get(&peer, "flint charpoly"),
            reference: reference("chain", "det", n),
            note: DetMethod::choose(&k).name().into(),
        });
        rows.push(Row {
            workload: format!("chain N={n}"),
            stage: "roots".into(),
            ours: a.timings.roots / 1e3,
            peer: get(&peer, "flint complex_roots"),
            reference: reference("chain", "roots", n),
            note: format!(
                "{count}/{n} real roots, lowest rel. err {:.1e}; analyze total {:.3} s",
                ((lowest - exact) / exact).abs(),
                a.timings.total / 1e3
            ),
        });
        if let Some(sp) = get(&peer, "sympy real_roots") {
            rows.push(Row {
                workload: format!("chain N={n}"),
                stage: "roots".into(),
                ours: a.timings.roots / 1e3,
                peer: Some(sp),
                reference: reference("sympy", "roots", n),
                note: "against SymPy Poly.real_roots".into(),
            });
        }
    }
    for &n in &args.dense {
        let parts = workloads::dense(n, 2024 + n as u64);
        let k = workloads::pencil(&parts);
        let (det_s, d) = best_of(3, || determinant_auto(&k));
        let peer = peer_of(args.no_peers, "dense", &parts, &mut missing);
        rows.push(Row {
            workload: format!("dense n={n}"),
            stage: "det".into(),
            ours: det_s,
            peer: get(&peer, "flint inv*charpoly"),
            reference: reference("dense", "det", n),
            note: format!("{}, degree {}", DetMethod::choose(&k).name(), d.degree().unwrap_or(0)),
        });
        // The same pencil with a zero column in K_A (FLINT's inverse route fails).
        let mut sing = parts.clone();
        for i in 0..n {
            sing.1.set(i, 0, int(0));
        }
        let ks = workloads::pencil(&sing);
        let (t, d) = best_of(3, || determinant_auto(&ks));
        rows.push(Row {
            workload: format!("dense n={n}, K_A singular"),
            stage: "det".into(),
            ours: t,
            peer: None,
            reference: None,
            note: format!(
                "degree {} (FLINT's inverse route does not apply)",
                d.degree().unwrap_or(0)
            ),
        });
    }
    let (t, _) = best_of(3, || {
        for e in EXAMPLES {
            if let Ok(m) = parse_model(e.source, &Default::default()) {
                let a = analyze(&m, &AnalysisOptions::default());
                let _ = report::text::report(&m, &a);
            }
        }
    });
    rows.push(Row {
        workload: format!("textbook suite ({} models)", EXAMPLES.len()),
        stage: "parse→report".into(),
        ours: t,
        peer: None,
        reference: Some(0.050),
        note: "target: under 50 ms in total".into(),
    });
    Ok(table(&rows, &missing, args.no_peers))
}

fn table(rows: &[Row], missing: &[String], no_peers: bool) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "{:<30} {:<13} {:>10} {:>22} {:>10} {:>10} {:>10}  {}\n",
        "workload", "stage", "ours (s)", "peer measured (s)", "ratio", "issue ref", "ratio", "note"
    ));
    for r in rows {
        let (peer, pratio) = match &r.peer {
            Some((name, t)) => (
                format!("{t:.4} {}", name.split(' ').next().unwrap_or("")),
                format!("{:.3}", r.ours / t),
            ),
            None => ("—".into(), "—".into()),
        };
        let (rf, rr) = match r.reference {
            Some(t) => (format!("{t:.4}"), format!("{:.3}", r.ours / t)),
            None => ("—".into(), "—".into()),
        };
        s.push_str(&format!(
            "{:<30} {:<13} {:>10.4} {:>22} {:>10} {:>10} {:>10}  {}\n",
            r.workload, r.stage, r.ours, peer, pratio, rf, rr, r.note
        ));
    }
    s.push_str("ratio = ours / peer (below 1: we are faster).\n");
    if no_peers {
        s.push_str("peers not run (--no-peers).\n");
    } else if !missing.is_empty() {
        s.push_str(&format!(
            "peers not installed: {} (pip install python-flint sympy); their columns show —.\n",
            missing.join(", ")
        ));
    }
    s
}
