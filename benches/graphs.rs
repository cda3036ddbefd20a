//! Neighbourhood graphs after the triangulation, 10^3 .. 10^6 uniform points.
//!
//! Input generation and the triangulation happen outside the timed closures;
//! `triangulate` is timed in the same run for the ratio the issue asks for
//! (Gabriel + RNG + EMST + NNG together vs lune's Delaunay time).
//!
//! ```text
//! cargo bench -p lune-benches --bench graphs -- --warm-up-time 1 --measurement-time 3
//! LUNE_BENCH_MAX=100000 cargo bench -p lune-benches --bench graphs -- --sample-size 10
//! ```

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use std::hint::black_box;

const SEED: u64 = 0x6c75_6e65_6772_6170; // "lunegrap"

fn uniform(n: usize) -> Vec<Point> {
    let mut rng = Pcg64::seed_from_u64(SEED ^ n as u64);
    (0..n)
        .map(|_| Point::new(rng.random::<f64>(), rng.random::<f64>()))
        .collect()
}

fn sizes() -> Vec<usize> {
    let max: usize = std::env::var("LUNE_BENCH_MAX")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    [1_000, 10_000, 100_000, 1_000_000, 4_000_000]
        .into_iter()
        .filter(|&n| n <= max)
        .collect()
}

type Build = fn(&Triangulation) -> lune_graphs::Graph;

fn graphs(c: &mut Criterion) {
    let kinds: [(&str, Build); 11] = [
        ("delaunay", lune_graphs::delaunay),
        ("gabriel", lune_graphs::gabriel),
        ("rng", lune_graphs::rng),
        ("nng", lune_graphs::nng),
        ("emst", lune_graphs::emst),
        ("urquhart", lune_graphs::urquhart),
        ("nn_crust", lune_graphs::nn_crust),
        ("conservative_crust", lune_graphs::conservative_crust),
        ("sig", lune_graphs::sig),
        ("proximity_graphs", |t| lune_graphs::proximity_graphs(t).rng),
        ("gabriel+rng+emst+nng", |t| {
            let _ = black_box(lune_graphs::gabriel(t));
            let _ = black_box(lune_graphs::rng(t));
            let _ = black_box(lune_graphs::emst(t));
            lune_graphs::nng(t)
        }),
    ];
    for n in sizes() {
        let pts = uniform(n);
        let t = triangulate(&pts, Algorithm::DivideAndConquer).expect("uniform points triangulate");
        let mut g = c.benchmark_group("triangulate");
        g.bench_with_input(BenchmarkId::from_parameter(n), &pts, |b, p| {
            b.iter(|| triangulate(black_box(p), Algorithm::DivideAndConquer).unwrap())
        });
        g.finish();
        for (name, f) in kinds {
            let mut g = c.benchmark_group(name);
            g.bench_with_input(BenchmarkId::from_parameter(n), &t, |b, t| {
                b.iter(|| f(black_box(t)))
            });
            g.finish();
        }
        {
            let beta = 1.7;
            let mut g = c.benchmark_group(format!("beta_circle_{beta}"));
            g.bench_with_input(BenchmarkId::from_parameter(n), &t, |b, t| {
                b.iter(|| lune_graphs::beta_circle_skeleton(black_box(t), beta).unwrap())
            });
            g.finish();
        }
        if n <= 100_000 {
            let mut g = c.benchmark_group("crust");
            g.bench_with_input(BenchmarkId::from_parameter(n), &t, |b, t| {
                b.iter(|| lune_graphs::crust(black_box(t)).unwrap())
            });
            g.finish();
        }
    }
}

criterion_group!(benches, graphs);
criterion_main!(benches);
