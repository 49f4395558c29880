//! Criterion benchmarks of the workloads: chain determinant and
//! roots, dense determinant (K_A regular and singular), the textbook suite.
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
        b.iter(|| Sweeper::new(&model, false).run(&values))
    });
    g.finish();
}

criterion_group!(benches, chain, dense, textbook, sweep);
criterion_main!(benches);
