//! Parser and output-writer throughput, 10^3..10^6 points (seeded uniform input).
//!
//! `cargo bench -p lune-cli --bench io -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use lune_io::json::write_triangulation_json;
use lune_io::points::parse_points;
use lune_predicates::Point;

/// Seeded uniform points in the unit square (xorshift64*, fixed seed).
fn points(n: usize) -> Vec<Point> {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| Point::new(next(), next())).collect()
}

fn text(points: &[Point]) -> Vec<u8> {
    points
        .iter()
        .map(|p| format!("{:?} {:?}\n", p.x, p.y))
        .collect::<String>()
        .into_bytes()
}

fn parse(c: &mut Criterion) {
    let mut g = c.benchmark_group("parse_points");
    for n in [1_000usize, 10_000, 100_000, 1_000_000] {
        let bytes = text(&points(n));
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &bytes, |b, bytes| {
            b.iter(|| parse_points(black_box(bytes)).map(|v| v.len()))
        });
    }
    g.finish();
}

fn write_json(c: &mut Criterion) {
    let mut g = c.benchmark_group("write_triangulation_json");
    for n in [1_000usize, 10_000, 100_000, 1_000_000] {
        let pts = points(n);
        // Index tuples of a plausible size (2n triangles, 3n edges); their values do not matter.
        let tris: Vec<[u32; 3]> = (0..2 * n as u32)
            .map(|i| [i / 2, i / 2 + 1, i / 2 + 2])
            .collect();
        let edges: Vec<[u32; 2]> = (0..3 * n as u32).map(|i| [i / 3, i / 3 + 1]).collect();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(BenchmarkId::from_parameter(n), |b| {
            let mut buf = Vec::with_capacity(140 * n);
            b.iter(|| {
                buf.clear();
                write_triangulation_json(&mut buf, black_box(&pts), &tris, &edges)
                    .map(|_| buf.len())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, parse, write_json);
criterion_main!(benches);
