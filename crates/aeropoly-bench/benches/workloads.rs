//! Criterion benchmarks of the workloads: chain determinant and
//! roots, dense determinant (K_A regular and singular), general dense models
//! of three kinds and quadratic-in-q̄ models end to end (`analyze`), the
//! single-polynomial families and the close-cluster family, the textbook
//! suite, and the sweep (quadratic, cubic and quartic fast paths).
//! `cargo bench` only; `aeropoly bench` prints the same workloads next to the
//! reference figures and python-flint / SymPy.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};

use aeropoly::algo::real_roots;
use aeropoly::analysis::{AnalysisOptions, analyze};
use aeropoly::builtin::EXAMPLES;
use aeropoly::domain::int;
use aeropoly::matrix::determinant_auto;
use aeropoly::model::parse_model;
use aeropoly::report;
use aeropoly::workloads;

fn chain(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain");
    g.sample_size(10);
    for n in [50, 100, 200, 400, 1000] {
        let parts = workloads::chain(n);
        let k = workloads::pencil(&parts);
        g.bench_with_input(BenchmarkId::new("determinant", n), &k, |b, k| {
            b.iter(|| determinant_auto(k))
        });
        let model = workloads::model("chain", &parts);
        g.bench_with_input(BenchmarkId::new("analyze", n), &model, |b, m| {
            b.iter(|| analyze(m, &AnalysisOptions::default()))
        });
        if n <= 100 {
            let delta = determinant_auto(&k);
            g.bench_with_input(BenchmarkId::new("descartes_roots", n), &delta, |b, d| {
                b.iter(|| real_roots(d))
            });
        }
    }
    g.finish();
}

fn dense(c: &mut Criterion) {
    let mut g = c.benchmark_group("dense");
    g.sample_size(10);
    for n in [10, 20, 40, 80] {
        let parts = workloads::dense(n, 2024 + n as u64);
        let k = workloads::pencil(&parts);
        g.bench_with_input(BenchmarkId::new("determinant", n), &k, |b, k| {
            b.iter(|| determinant_auto(k))
        });
        let mut sing = parts.clone();
        for i in 0..n {
            sing.1.set(i, 0, int(0));
        }
        let ks = workloads::pencil(&sing);
        g.bench_with_input(BenchmarkId::new("determinant_singular_ka", n), &ks, |b, k| {
            b.iter(|| determinant_auto(k))
        });
    }
    g.finish();
}

/// `analyze` end to end on the general dense models (sizes where the whole
/// pipeline, classification included, runs in seconds) and the
/// determinant + certified roots at every size.
fn general(c: &mut Criterion) {
    use aeropoly::analysis::certified_roots;
    use aeropoly::workloads::DenseKind;
    let mut g = c.benchmark_group("general");
    g.sample_size(10);
    for n in [12, 40, 80] {
        for (i, kind) in DenseKind::ALL.into_iter().enumerate() {
            let parts = workloads::dense_kind(n, kind, 2024 + n as u64);
            let k = workloads::pencil(&parts);
            g.bench_with_input(BenchmarkId::new(format!("det_roots_kind{i}"), n), &k, |b, k| {
                b.iter(|| certified_roots(&determinant_auto(k), Some(&parts), n))
            });
            if n <= 12 {
                let model = workloads::model("dense", &parts);
                g.bench_with_input(BenchmarkId::new(format!("analyze_kind{i}"), n), &model, |b, m| {
                    b.iter(|| analyze(m, &AnalysisOptions::default()))
                });
            }
        }
    }
    let k = workloads::quadratic(40, 4088);
    g.bench_function("det_roots_quadratic_40", |b| {
        b.iter(|| certified_roots(&determinant_auto(&k), None, 40))
    });
    g.finish();
}

/// Certified real roots of the single-polynomial families and the clusters.
fn polynomials(c: &mut Criterion) {
    let mut g = c.benchmark_group("polynomials");
    g.sample_size(10);
    let polys = [
        ("chebyshev_t100", workloads::chebyshev_t(100)),
        ("legendre_p50", workloads::legendre_p(50)),
        ("laguerre_l50", workloads::laguerre_l(50)),
        ("wilkinson_w100", workloads::wilkinson(100)),
        ("wilkinson_w200", workloads::wilkinson(200)),
        ("random_300_30bit", workloads::random_polynomial(300, 30, 300)),
        ("cluster_64", workloads::cluster(64)),
        ("cluster_128", workloads::cluster(128)),
        ("cluster_256", workloads::cluster(256)),
    ];
    for (name, p) in &polys {
        g.bench_function(*name, |b| b.iter(|| aeropoly::analysis::certified_roots(p, None, 1)));
    }
    g.finish();
}

fn textbook(c: &mut Criterion) {
    c.bench_function("textbook_suite", |b| {
        b.iter(|| {
            for e in EXAMPLES {
                if let Ok(m) = parse_model(e.source, &Default::default()) {
                    let a = analyze(&m, &AnalysisOptions::default());
                    let _ = report::text::report(&m, &a);
                }
            }
        })
    });
}

/// The sweep: the feedback model over k ∈ [−2, 1], 100 001 values.
fn sweep(c: &mut Criterion) {
    use aeropoly::analysis::sweep::{Sweeper, linspace};
    let src = aeropoly::builtin::example("twist_feedback").expect("built in").source;
    let model = parse_model(src, &Default::default()).expect("parses");
    let values: Vec<Vec<_>> = linspace(&int(-2), &int(1), 100_001)
        .into_iter()
        .map(|k| vec![k])
        .collect();
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10);
    g.bench_function("twist_feedback_100001", |b| {
        b.iter(|| Sweeper::new(&model, &["k"], false).and_then(|s| s.run(&values)))
    });
    // Cubic and quartic Δ: the chain with a free tip spring, 10 001 values.
    let ks: Vec<Vec<_>> = linspace(&aeropoly::domain::rat(1, 2), &int(2), 10_001)
        .into_iter()
        .map(|k| vec![k])
        .collect();
    for n in [3, 4] {
        let m = parse_model(&workloads::chain_free_tip_source(n), &Default::default()).expect("parses");
        g.bench_function(format!("chain{n}_free_tip_10001"), |b| {
            b.iter(|| Sweeper::new(&m, &["k"], false).and_then(|s| s.run(&ks)))
        });
    }
    g.finish();
}

criterion_group!(benches, chain, dense, general, polynomials, textbook, sweep);
criterion_main!(benches);
