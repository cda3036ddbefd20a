//! CR, CRWN and lune's own `curve` / `curve_noisy` against the Delaunay time
//! of the same input.
//!
//! ```text
//! cargo bench -p lune-benches --bench reconstruct -- --warm-up-time 1 --measurement-time 3
//! LUNE_BENCH_MAX=100000 cargo bench -p lune-benches --bench reconstruct
//! ```
//! Groups (sizes from `lune_benches::sizes`, log axis):
//! - `reconstruct/clean`: `delaunay` (triangulate), `cr` (CR after the
//!   triangulation: RNG + the exact d_i tests, hull `finite`) and `curve`
//!   (lune's method after the triangulation), on a uniform arc-length sample
//!   of the `blob` curve (seed-phased);
//! - `reconstruct/noisy`: `delaunay`, and `crwn` (everything: the
//!   triangulation for rho, the walk, the second triangulation and CR) on
//!   the same curve with 3 noise points per sample in a disk of radius
//!   0.02 * lfs;
//! - `reconstruct/curve-noisy`: `delaunay`, and `curve_noisy` (everything,
//!   its own triangulation included: subtract `delaunay` for the issue's
//!   "after the triangulation") on the regime of the noisy sweep: one point
//!   per sample moved along the normal by `U(-1, 1) * D * lfs`, with
//!   `D * min lfs` half the mean spacing (as `perf/curve_timing.rs`).
//!
//! The issues' targets: CR <= 2x and CRWN <= 5x the Delaunay time; `curve`
//! and `curve_noisy` (less its triangulation) <= 2x at 10^6 points.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use lune_delaunay::{triangulate, Algorithm, Point};
use lune_reconstruct::cr::{cr, HullPolicy};
use lune_reconstruct::crwn::{crwn, CrwnParams};
use lune_reconstruct::curve::{curve, curve_noisy};
use lune_workbench::sample::{Noise, NoiseKind, Prepared, Shape};

fn clean(c: &mut Criterion) {
    let prep = Shape::named("blob").expect("catalog shape").prepare();
    let mut g = c.benchmark_group("reconstruct/clean");
    g.sample_size(10);
    for n in lune_benches::sizes() {
        let pts = prep
            .uniform(n, 0.3, lune_benches::SEED)
            .expect("sample")
            .points;
        g.bench_with_input(BenchmarkId::new("delaunay", n), &pts, |b, p| {
            b.iter(|| triangulate(p, Algorithm::DivideAndConquer).expect("valid"))
        });
        let t = triangulate(&pts, Algorithm::DivideAndConquer).expect("valid");
        g.bench_with_input(BenchmarkId::new("cr", n), &t, |b, t| {
            b.iter(|| cr(t, HullPolicy::Finite))
        });
        g.bench_with_input(BenchmarkId::new("curve", n), &t, |b, t| b.iter(|| curve(t)));
    }
    g.finish();
}

/// `n` samples of the prepared shape (spacing jitter `jitter`), moved by `noise`.
fn noisy_sample(prep: &Prepared, n: usize, jitter: f64, noise: &Noise) -> Vec<Point> {
    let r = prep.uniform(n, jitter, lune_benches::SEED).expect("sample");
    prep.noisy(&r, noise, lune_benches::SEED)
        .expect("noise")
        .points
}

fn curve_noisy_sweep_regime(c: &mut Criterion) {
    let prep = Shape::named("blob").expect("catalog shape").prepare();
    let mut g = c.benchmark_group("reconstruct/curve-noisy");
    g.sample_size(10);
    for n in lune_benches::sizes() {
        let noise = Noise {
            factor: 0.5 * prep.length() / n as f64 / prep.min_lfs(),
            per_sample: 1,
            kind: NoiseKind::Normal,
            outliers: 0,
        };
        let pts = noisy_sample(&prep, n, 0.3, &noise);
        g.bench_with_input(BenchmarkId::new("delaunay", n), &pts, |b, p| {
            b.iter(|| triangulate(p, Algorithm::DivideAndConquer).expect("valid"))
        });
        g.bench_with_input(BenchmarkId::new("curve_noisy", n), &pts, |b, p| {
            b.iter(|| curve_noisy(p).expect("valid"))
        });
    }
    g.finish();
}

fn noisy(c: &mut Criterion) {
    let prep = Shape::named("blob").expect("catalog shape").prepare();
    let mut g = c.benchmark_group("reconstruct/noisy");
    g.sample_size(10);
    for n in lune_benches::sizes() {
        let noise = Noise {
            factor: 0.02,
            per_sample: 3,
            kind: NoiseKind::Disk,
            outliers: 0,
        };
        let pts = noisy_sample(&prep, n / 3, 0.0, &noise);
        g.bench_with_input(BenchmarkId::new("delaunay", n), &pts, |b, p| {
            b.iter(|| triangulate(p, Algorithm::DivideAndConquer).expect("valid"))
        });
        g.bench_with_input(BenchmarkId::new("crwn", n), &pts, |b, p| {
            b.iter(|| crwn(p, &CrwnParams::default()).expect("valid"))
        });
    }
    g.finish();
}

criterion_group!(benches, clean, noisy, curve_noisy_sweep_regime);
criterion_main!(benches);
