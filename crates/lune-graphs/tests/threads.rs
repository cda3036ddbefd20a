//! The graphs of a triangulation are the same whatever its thread budget
//! (`Triangulation::threads`, which the CLI's `--threads` sets): the scans
//! of every graph here run in ranges of quads, and the output sorts in ranges
//! of input indices, on that many threads, the results chained in order.

use lune_delaunay::{triangulate_with_threads, Algorithm, Point, Threads, Triangulation};
use lune_graphs::{emst, gabriel, nng, proximity_graphs, rng, urquhart};

fn threads(n: usize) -> Threads {
    Threads::new(n).expect("at least one")
}

/// 120 000 points: a uniform cloud and a 120 × 120 grid (exact ties).
fn points() -> Vec<Point> {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut r = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut v: Vec<Point> = (0..105_600)
        .map(|_| Point::new(r() * 120.0, r() * 120.0))
        .collect();
    v.extend((0..14_400).map(|i| Point::new(f64::from(i % 120), f64::from(i / 120))));
    v
}

fn with_threads(t: &Triangulation, k: usize) -> Triangulation {
    let mut t = t.clone();
    t.set_threads(threads(k));
    t
}

#[test]
fn graphs_equal_on_1_2_8_threads() {
    let pts = points();
    let one =
        triangulate_with_threads(&pts, Algorithm::DivideAndConquer, threads(1)).expect("valid");
    assert_eq!(one.threads(), threads(1));
    let base = (rng(&one), emst(&one), proximity_graphs(&one));
    let cheap = (gabriel(&one), nng(&one), urquhart(&one));
    for k in [2, 8] {
        let t = with_threads(&one, k);
        assert_eq!(t.threads(), threads(k));
        assert!(t == one, "the budget is not part of equality");
        assert!(
            (rng(&t), emst(&t), proximity_graphs(&t)) == base,
            "{k} threads"
        );
        assert!((gabriel(&t), nng(&t), urquhart(&t)) == cheap, "{k} threads");
    }
    // Built on 2 threads: the budget travels with the triangulation.
    let two =
        triangulate_with_threads(&pts, Algorithm::DivideAndConquer, threads(2)).expect("valid");
    assert_eq!(two.threads(), threads(2));
    assert!(two == one);
    assert!(proximity_graphs(&two) == base.2);
}
