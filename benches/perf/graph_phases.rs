//! Print the wall time of each graph on `n` uniform points (default 10^6):
//! `cargo run --release -p lune-benches --example graph_phases -- 1000000`.
//! (A quick look; the criterion bench `benches/graphs.rs` is the measurement.)
//! `... -- N rng` (or `emst`, `crust`: the conservative crust, `prox`:
//! `proximity_graphs`) times one graph five times (`REPS=k`: k times);
//! `THREADS=k` gives the triangulation a budget of k threads for the graphs;
//! with `MORTON=1` the input is first sorted along a Morton curve (input
//! indices then follow space: what scattered indices cost).

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use std::time::Instant;

/// CPU seconds of this process (user + system), from /proc/self/stat (Linux;
/// 0 elsewhere). Less sensitive than wall time to other processes' load.
fn cpu() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    let after = &stat[stat.rfind(')').map_or(0, |i| i + 2)..];
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|s| s.parse::<f64>().ok()).unwrap_or(0.0);
    (ticks(11) + ticks(12)) / 100.0
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut pts: Vec<Point> = (0..n).map(|_| Point::new(next(), next())).collect();
    if std::env::var_os("MORTON").is_some() {
        let m = |p: &Point| {
            let (x, y) = ((p.x * 65536.0) as u64, (p.y * 65536.0) as u64);
            let mut k = 0u64;
            for i in 0..16 {
                k |= ((x >> i) & 1) << (2 * i) | ((y >> i) & 1) << (2 * i + 1);
            }
            k
        };
        pts.sort_by_key(m);
    }
    let (t0, c0) = (Instant::now(), cpu());
    let mut t = triangulate(&pts, Algorithm::DivideAndConquer).expect("triangulates");
    let env = |k: &str| std::env::var(k).ok().and_then(|s| s.parse::<usize>().ok());
    if let Some(k) = env("THREADS").and_then(lune_delaunay::Threads::new) {
        t.set_threads(k);
    }
    let (dt, dc) = (t0.elapsed().as_secs_f64(), cpu() - c0);
    println!(
        "triangulate          wall {dt:.3} s ({:.0} ns/pt), cpu {dc:.2} s",
        dt * 1e9 / n as f64
    );
    let time = |name: &str, f: &dyn Fn() -> usize| {
        let (t0, c0) = (Instant::now(), cpu());
        let e = f();
        let (s, c) = (t0.elapsed().as_secs_f64(), cpu() - c0);
        println!(
            "{name:<20} wall {s:.3} s ({:.0} ns/pt, {:.2}x DT), cpu {c:.2} s ({:.0} ns/pt, {:.2}x DT) edges {e}",
            s * 1e9 / n as f64,
            s / dt,
            c * 1e9 / n as f64,
            c / dc.max(0.01)
        );
        s
    };
    // One graph five times (for profiles and repeated timings).
    type Build = fn(&Triangulation) -> usize;
    let repeat: Option<(&str, Build)> = match std::env::args().nth(2).as_deref() {
        Some("rng") => Some(("rng", |t| lune_graphs::rng(t).len())),
        Some("emst") => Some(("emst", |t| lune_graphs::emst(t).len())),
        Some("crust") => Some(("conservative-crust", |t| {
            lune_graphs::conservative_crust(t).len()
        })),
        Some("prox") => Some(("proximity_graphs", |t| {
            lune_graphs::proximity_graphs(t).rng.len()
        })),
        _ => None,
    };
    if let Some((name, f)) = repeat {
        for _ in 0..env("REPS").unwrap_or(5) {
            time(name, &|| f(&t));
        }
        return;
    }
    let mut sum = 0.0;
    sum += time("gabriel", &|| lune_graphs::gabriel(&t).len());
    sum += time("rng", &|| lune_graphs::rng(&t).len());
    sum += time("emst", &|| lune_graphs::emst(&t).len());
    sum += time("nng", &|| lune_graphs::nng(&t).len());
    println!("gabriel+rng+emst+nng {sum:.3} s ({:.2}x DT)", sum / dt);
    time("proximity_graphs", &|| {
        lune_graphs::proximity_graphs(&t).rng.len()
    });
    time("delaunay", &|| lune_graphs::delaunay(&t).len());
    time("urquhart", &|| lune_graphs::urquhart(&t).len());
    time("nn-crust", &|| lune_graphs::nn_crust(&t).len());
    time("beta=1", &|| {
        lune_graphs::beta_skeleton(&t, 1.0).unwrap().len()
    });
    time("beta=1.5", &|| {
        lune_graphs::beta_skeleton(&t, 1.5).unwrap().len()
    });
    time("beta-circle=1.7", &|| {
        lune_graphs::beta_circle_skeleton(&t, 1.7).unwrap().len()
    });
    time("conservative-crust", &|| {
        lune_graphs::conservative_crust(&t).len()
    });
    if n <= 200_000 {
        time("crust", &|| lune_graphs::crust(&t).unwrap().len());
    }
}
