//! CPU time per point of the triangulation and of the proximity graphs, from
//! 10^3 to 4·10^6 uniform points (each size repeated until about 3·10^6
//! points were processed; the mean is printed):
//! `cargo run --release -p lune-benches --example graph_scaling -- [MAX_N]`
//! (default 4000000). CPU time is this thread's run time from
//! `/proc/thread-self/schedstat` (nanoseconds, Linux; 0 elsewhere), which a
//! shared machine inflates less than wall time. Compare the ratios to the
//! triangulation measured in the same run.

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};

fn cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .unwrap_or(0.0)
        * 1e-9
}

fn uniform(n: usize) -> Vec<Point> {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| Point::new(next(), next())).collect()
}

/// Mean CPU seconds of `f` over `reps` runs.
fn mean(reps: usize, f: &dyn Fn() -> usize) -> f64 {
    let c = cpu();
    for _ in 0..reps {
        std::hint::black_box(f());
    }
    (cpu() - c) / reps as f64
}

fn main() {
    let max: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(4_000_000);
    println!("ns per point (CPU), ratio to the triangulation in brackets");
    println!(
        "{:>8} {:>6} {:>14} {:>14} {:>14} {:>14} {:>14} {:>14}",
        "n", "DT", "gabriel", "rng", "nng", "emst", "4 separate", "proximity"
    );
    for n in [1_000, 10_000, 100_000, 1_000_000, 4_000_000] {
        if n > max {
            break;
        }
        let pts = uniform(n);
        let reps = (3_000_000 / n).max(1);
        let dt = mean(reps, &|| {
            triangulate(&pts, Algorithm::DivideAndConquer)
                .expect("uniform points triangulate")
                .num_edges()
        });
        let t: Triangulation =
            triangulate(&pts, Algorithm::DivideAndConquer).expect("triangulates");
        let g = mean(reps, &|| lune_graphs::gabriel(&t).len());
        let r = mean(reps, &|| lune_graphs::rng(&t).len());
        let nn = mean(reps, &|| lune_graphs::nng(&t).len());
        let e = mean(reps, &|| lune_graphs::emst(&t).len());
        let p = mean(reps, &|| lune_graphs::proximity_graphs(&t).rng.len());
        let ns = |s: f64| s * 1e9 / n as f64;
        let cell = |s: f64| format!("{:.0} ({:.2}x)", ns(s), s / dt);
        println!(
            "{n:>8} {:>6.0} {:>14} {:>14} {:>14} {:>14} {:>14} {:>14}",
            ns(dt),
            cell(g),
            cell(r),
            cell(nn),
            cell(e),
            cell(g + r + nn + e),
            cell(p)
        );
    }
}
