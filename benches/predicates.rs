//! The predicates: cost of the filter and of the exact stage, on random and
//! near-degenerate inputs, and the filter's failure rate.
//!
//! For each predicate, a batch of `BATCH` argument tuples is generated once
//! (outside the timed closures), in two families:
//! * `random`: points uniform in the unit square (`lune_benches::uniform`);
//! * `near`: near-ties built in floating point (the constructed point is a
//!   rounding away from the boundary, Kettner et al. 2008 style): `r` on the
//!   rotated copy of `q` about `p`, on the Thales circle of `pq`, on the
//!   beta-region boundary, triangles on a circle of radius `|pq|`, ...
//! * `grid`: exact ties on a 1024×1024 integer grid, the ties a grid
//!   triangulation and its graphs meet (collinear triples, the corners of
//!   rectangles, `r` the rotated copy of `q` about `p`, `r` a corner of the
//!   rectangle with diagonal `pq`).
//!
//! The `stages` group times the stages that may decline on each family: the
//! error-free stage (every predicate) and the integer stage (`in_circle`,
//! `compare_lengths`, the dot product).
//!
//! Timed per family: `full` (the predicate), and for the derived predicates
//! also `filter` (the filter stage alone) and `exact` (the exact stage
//! alone, what a filter failure costs). Criterion reports the time per
//! batch; divide by `BATCH` for ns/call (throughput is set to `BATCH`
//! elements, so the "thrpt" line is calls per second).
//!
//! The filter failure rate (the fraction of calls that reach the exact
//! stage) is counted outside the timing and printed to stderr first.
//!
//! ```text
//! cargo bench -p lune-benches --bench predicates
//! cargo bench -p lune-benches --bench predicates -- --warm-up-time 1 --measurement-time 3 compare_distance
//! ```

use core::cmp::Ordering;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use lune_benches::{rng, uniform, SEED};
use lune_predicates::{self as lp, stages, Point};
use rand::RngExt;
use std::hint::black_box;
use std::time::Duration;

const BATCH: usize = 1024;

fn near_ties_rotated(pts: &[Point]) -> Vec<[Point; 3]> {
    // r = p + perp(q - p): |p - r| equals |p - q| up to rounding.
    pts.chunks(2)
        .take(BATCH)
        .map(|c| {
            let (p, q) = (c[0], c[1]);
            [p, q, Point::new(p.x - (q.y - p.y), p.y + (q.x - p.x))]
        })
        .collect()
}

fn near_thales(pts: &[Point]) -> Vec<[Point; 3]> {
    // r on the circle with diameter pq: m + rot(θ)(q - m), rounded.
    let mut g = rng(SEED, 7);
    pts.chunks(2)
        .take(BATCH)
        .map(|c| {
            let (p, q) = (c[0], c[1]);
            let (mx, my) = (0.5 * (p.x + q.x), 0.5 * (p.y + q.y));
            let t = core::f64::consts::TAU * g.random::<f64>();
            let (dx, dy) = (q.x - mx, q.y - my);
            [
                p,
                q,
                Point::new(
                    mx + dx * t.cos() - dy * t.sin(),
                    my + dx * t.sin() + dy * t.cos(),
                ),
            ]
        })
        .collect()
}

fn near_beta_lune(pts: &[Point], beta: f64) -> Vec<[Point; 3]> {
    // r on the circle of the disk through p: centre p + (β/2)(q - p), radius β|pq|/2.
    let mut g = rng(SEED, 8);
    pts.chunks(2)
        .take(BATCH)
        .map(|c| {
            let (p, q) = (c[0], c[1]);
            let (cx, cy) = (
                p.x + 0.5 * beta * (q.x - p.x),
                p.y + 0.5 * beta * (q.y - p.y),
            );
            let rad = 0.5 * beta * (q.x - p.x).hypot(q.y - p.y);
            let t = core::f64::consts::TAU * g.random::<f64>();
            [p, q, Point::new(cx + rad * t.cos(), cy + rad * t.sin())]
        })
        .collect()
}

fn near_beta_circle(pts: &[Point], beta: f64) -> Vec<[Point; 3]> {
    // r on a circle of radius β|pq|/2 through p and q.
    let mut g = rng(SEED, 9);
    pts.chunks(2)
        .take(BATCH)
        .map(|c| {
            let (p, q) = (c[0], c[1]);
            let (mx, my) = (0.5 * (p.x + q.x), 0.5 * (p.y + q.y));
            let h = 0.5 * (beta * beta - 1.0).sqrt();
            let (cx, cy) = (mx - h * (q.y - p.y), my + h * (q.x - p.x));
            let rad = 0.5 * beta * (q.x - p.x).hypot(q.y - p.y);
            let t = core::f64::consts::TAU * g.random::<f64>();
            [p, q, Point::new(cx + rad * t.cos(), cy + rad * t.sin())]
        })
        .collect()
}

fn near_circumradius(n: usize) -> Vec<[Point; 5]> {
    // A triangle on a circle of radius R about c, and a segment of length R.
    let mut g = rng(SEED, 10);
    (0..n)
        .map(|_| {
            let (cx, cy, rad) = (
                g.random::<f64>(),
                g.random::<f64>(),
                0.1 + g.random::<f64>(),
            );
            let mut on = || {
                let t = core::f64::consts::TAU * g.random::<f64>();
                Point::new(cx + rad * t.cos(), cy + rad * t.sin())
            };
            let (a, b, c, q) = (on(), on(), on(), on());
            [a, b, c, Point::new(cx, cy), q]
        })
        .collect()
}

fn near_distance_to(pts: &[Point]) -> Vec<(Point, f64, Point)> {
    pts.chunks(2)
        .take(BATCH)
        .map(|c| {
            let (ctr, x) = (c[0], c[1]);
            (ctr, (x.x - ctr.x).hypot(x.y - ctr.y), x)
        })
        .collect()
}

fn kettner(n: usize) -> Vec<[Point; 3]> {
    // (0.5 + i u, 0.5 + j u) against the line through (12, 12), (24, 24).
    (0..n)
        .map(|k| {
            let (i, j) = ((k % 32) as u64, (k / 32) as u64);
            let p = Point::new(
                f64::from_bits(0.5f64.to_bits() + i),
                f64::from_bits(0.5f64.to_bits() + j),
            );
            [p, Point::new(12.0, 12.0), Point::new(24.0, 24.0)]
        })
        .collect()
}

fn near_cocircular(n: usize) -> Vec<[Point; 4]> {
    let pts = lune_benches::circle(4 * n, SEED);
    pts.chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect()
}

/// Exact grid ties, `BATCH` of them: random integer points of a 1024² grid.
fn grid_ties(seed: u64) -> GridTies {
    let mut g = rng(SEED, seed as usize);
    let mut int = || g.random_range(0..1024i32) as f64;
    let mut t = GridTies::default();
    for _ in 0..BATCH {
        let (px, py, dx, dy) = (int(), int(), int() - 512.0, int() - 512.0);
        let (p, q) = (Point::new(px, py), Point::new(px + dx, py + dy));
        // Collinear: p, q, p + 2(q - p).
        t.collinear
            .push([p, q, Point::new(px + 2.0 * dx, py + 2.0 * dy)]);
        // Rectangle corners p, (qx, py), q, (px, qy): cocircular.
        let (c1, c2) = (Point::new(q.x, p.y), Point::new(p.x, q.y));
        t.rectangle.push([p, c1, q, c2]);
        // |p - q| = |p - r| with r = p + rot90(q - p).
        t.rotated.push([p, q, Point::new(px - dy, py + dx)]);
        // r a corner of the rectangle with diagonal pq: on the Thales circle.
        t.thales.push([p, q, c1]);
    }
    t
}

#[derive(Default)]
struct GridTies {
    collinear: Vec<[Point; 3]>,
    rectangle: Vec<[Point; 4]>,
    rotated: Vec<[Point; 3]>,
    thales: Vec<[Point; 3]>,
}

fn random_tuples<const K: usize>(seed: u64) -> Vec<[Point; K]> {
    let pts = uniform(K * BATCH, seed);
    pts.chunks(K)
        .map(|c| core::array::from_fn(|i| c[i]))
        .collect()
}

/// Times the full predicate over a batch.
fn bench_full<T: Copy>(
    c: &mut Criterion,
    name: &str,
    family: &str,
    inputs: &[T],
    full: impl Fn(T) -> u8,
) {
    let mut group = c.benchmark_group(format!("{name}/{family}"));
    group.throughput(Throughput::Elements(inputs.len() as u64));
    group.bench_function("full", |b| {
        b.iter(|| {
            inputs
                .iter()
                .map(|&t| full(black_box(t)) as u32)
                .sum::<u32>()
        })
    });
    group.finish();
}

/// Times the full predicate and both stages over a batch; prints the exact-stage rate first.
fn bench_family<T: Copy>(
    c: &mut Criterion,
    name: &str,
    family: &str,
    inputs: &[T],
    full: impl Fn(T) -> u8,
    filter: impl Fn(T) -> Option<Ordering>,
    exact: impl Fn(T) -> Ordering,
) {
    let misses = inputs.iter().filter(|&&t| filter(t).is_none()).count();
    eprintln!(
        "filter-rate {name}/{family}: exact stage on {misses}/{} calls ({:.2}%)",
        inputs.len(),
        100.0 * misses as f64 / inputs.len() as f64
    );
    let mut group = c.benchmark_group(format!("{name}/{family}"));
    group.throughput(Throughput::Elements(inputs.len() as u64));
    group.bench_function("full", |b| {
        b.iter(|| {
            inputs
                .iter()
                .map(|&t| full(black_box(t)) as u32)
                .sum::<u32>()
        })
    });
    group.bench_function("filter", |b| {
        b.iter(|| {
            inputs
                .iter()
                .map(|&t| filter(black_box(t)).map_or(3, |o| o as i8 as u32))
                .sum::<u32>()
        })
    });
    group.bench_function("exact", |b| {
        b.iter(|| {
            inputs
                .iter()
                .map(|&t| exact(black_box(t)) as i8 as u32)
                .sum::<u32>()
        })
    });
    group.finish();
}

fn predicates(c: &mut Criterion) {
    let base = uniform(2 * BATCH, SEED);

    // orient2d and in_circle: filter, error-free (and integer) stages, then
    // robust's adaptive predicates; full calls here, stages in `stages`.
    let grid = grid_ties(11);
    let r3 = random_tuples::<3>(1);
    for (family, v) in [
        ("random", r3.clone()),
        ("near", kettner(BATCH)),
        ("grid", grid.collinear.clone()),
    ] {
        bench_full(c, "orient2d", family, &v, |[a, b, d]| {
            lp::orient2d(a, b, d) as u8
        });
    }
    let r4 = random_tuples::<4>(2);
    for (family, v) in [
        ("random", r4.clone()),
        ("near", near_cocircular(BATCH)),
        ("grid", grid.rectangle.clone()),
    ] {
        bench_full(c, "in_circle", family, &v, |[a, b, d, e]| {
            lp::in_circle(a, b, d, e) as u8
        });
        bench_full(c, "in_circle_perturbed", family, &v, |[a, b, d, e]| {
            lp::in_circle_perturbed(a, b, d, e) as u8
        });
    }

    type T3 = [Point; 3];
    for (family, v) in [
        ("random", r3.clone()),
        ("near", near_ties_rotated(&base)),
        ("grid", grid.rotated.clone()),
    ] {
        bench_family(
            c,
            "compare_distance",
            family,
            &v,
            |[p, q, r]: T3| lp::compare_distance(p, q, r) as i8 as u8,
            |[p, q, r]: T3| stages::lengths_filter(p, q, p, r),
            |[p, q, r]: T3| stages::lengths_exact(p, q, p, r),
        );
        bench_full(c, "lune_side", family, &v, |[p, q, r]| {
            lp::lune_side(p, q, r) as u8
        });
    }
    for (family, v) in [
        ("random", r3.clone()),
        ("near", near_thales(&base)),
        ("grid", grid.thales.clone()),
    ] {
        bench_family(
            c,
            "diametral_side",
            family,
            &v,
            |[p, q, r]: T3| lp::diametral_side(p, q, r) as u8,
            |[p, q, r]: T3| stages::dot_filter(r, p, q),
            |[p, q, r]: T3| stages::dot_exact(r, p, q),
        );
    }
    let beta = 1.5;
    for (family, v) in [
        ("random", r3.clone()),
        ("near", near_beta_lune(&base, beta)),
    ] {
        bench_family(
            c,
            "beta_lune_side",
            family,
            &v,
            |[p, q, r]: T3| lp::beta_lune_side(p, q, r, beta) as u8,
            |[p, q, r]: T3| stages::beta_lune_filter(p, q, r, beta),
            |[p, q, r]: T3| stages::beta_lune_exact(p, q, r, beta),
        );
    }
    let beta = 1.7;
    for (family, v) in [
        ("random", r3.clone()),
        ("near", near_beta_circle(&base, beta)),
    ] {
        bench_family(
            c,
            "beta_circle_side",
            family,
            &v,
            |[p, q, r]: T3| lp::beta_circle_side(p, q, r, beta) as u8,
            |[p, q, r]: T3| stages::beta_circle_filter(p, q, r, beta),
            |[p, q, r]: T3| stages::beta_circle_exact(p, q, r, beta),
        );
    }
    type T5 = [Point; 5];
    for (family, v) in [
        ("random", random_tuples::<5>(3)),
        ("near", near_circumradius(BATCH)),
    ] {
        bench_family(
            c,
            "compare_circumradius",
            family,
            &v,
            |[a, b, d, p, q]: T5| lp::compare_circumradius(a, b, d, p, q) as i8 as u8,
            |[a, b, d, p, q]: T5| stages::circumradius_filter(a, b, d, p, q),
            |[a, b, d, p, q]: T5| stages::circumradius_exact(a, b, d, p, q),
        );
    }
    type Tc = (Point, f64, Point);
    let random_dt: Vec<Tc> = r3.iter().map(|&[a, b, d]| (a, d.x, b)).collect();
    for (family, v) in [("random", random_dt), ("near", near_distance_to(&base))] {
        bench_family(
            c,
            "compare_distance_to",
            family,
            &v,
            |(ctr, r, x): Tc| lp::compare_distance_to(ctr, r, x) as i8 as u8,
            |(ctr, r, x): Tc| stages::distance_to_filter(ctr, r, x),
            |(ctr, r, x): Tc| stages::distance_to_exact(ctr, r, x),
        );
    }
}

/// Times a stage that may decline; prints how often it answers first.
fn bench_stage<T: Copy>(
    c: &mut Criterion,
    name: &str,
    family: &str,
    inputs: &[T],
    stage: impl Fn(T) -> Option<Ordering>,
) {
    let answered = inputs.iter().filter(|&&t| stage(t).is_some()).count();
    eprintln!(
        "stage-rate {name}/{family}: answers {answered}/{} calls",
        inputs.len()
    );
    let mut group = c.benchmark_group(format!("stages/{name}"));
    group.throughput(Throughput::Elements(inputs.len() as u64));
    group.bench_function(family, |b| {
        b.iter(|| {
            inputs
                .iter()
                .map(|&t| stage(black_box(t)).map_or(3, |o| o as i8 as u32))
                .sum::<u32>()
        })
    });
    group.finish();
}

/// The stages between the filter and the fallback, on the families they are for.
fn stage_benches(c: &mut Criterion) {
    let grid = grid_ties(11);
    let base = uniform(2 * BATCH, SEED);
    type T3 = [Point; 3];
    type T4 = [Point; 4];
    bench_stage(
        c,
        "orient2d_error_free",
        "grid",
        &grid.collinear,
        |[a, b, d]: T3| stages::orient2d_error_free(a, b, d),
    );
    for (family, v) in [
        ("grid", grid.rectangle.clone()),
        ("near", near_cocircular(BATCH)),
    ] {
        bench_stage(c, "in_circle_filter", family, &v, |[a, b, d, e]: T4| {
            stages::in_circle_filter(a, b, d, e)
        });
        bench_stage(c, "in_circle_error_free", family, &v, |[a, b, d, e]: T4| {
            stages::in_circle_error_free(a, b, d, e)
        });
        bench_stage(c, "in_circle_integer", family, &v, |[a, b, d, e]: T4| {
            stages::in_circle_integer(a, b, d, e)
        });
    }
    for (family, v) in [
        ("grid", grid.rotated.clone()),
        ("near", near_ties_rotated(&base)),
    ] {
        bench_stage(c, "lengths_error_free", family, &v, |[p, q, r]: T3| {
            stages::lengths_error_free(p, q, p, r)
        });
        bench_stage(c, "lengths_integer", family, &v, |[p, q, r]: T3| {
            stages::lengths_integer(p, q, p, r)
        });
    }
    bench_stage(
        c,
        "dot_error_free",
        "grid",
        &grid.thales,
        |[p, q, r]: T3| stages::dot_error_free(r, p, q),
    );
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_millis(1500))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = predicates, stage_benches }
criterion_main!(benches);
