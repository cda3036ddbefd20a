//! One-shot times of Delaunay and lune's `curve` after it (the issue's
//! "at most 2x Delaunay" check at 10^6 points), and of `curve_noisy` on the
//! same number of noisy points, phase by phase (its EMST, the denoising, the
//! second triangulation and `curve` on the kept points), with a checksum of
//! `curve_noisy`'s output (points bit for bit and edges) so that a speed
//! change can be checked not to change the result. One shot, not a
//! benchmark. Each figure is wall time and, in brackets, the process CPU
//! time (from `/proc/self/stat`, 10 ms resolution; absent elsewhere), which
//! is the fairer figure on a loaded machine.
//!
//! ```text
//! cargo run --release -p lune-benches --example curve_timing -- 1000000
//! cargo run --profile test -p lune-benches --example curve_timing -- 1000000
//! cargo run --release -p lune-benches --example curve_timing -- 1000000 noisy  # curve_noisy x3
//! ```
use std::time::Instant;

use lune_delaunay::{triangulate, Algorithm, Point};
use lune_reconstruct::curve::{curve, curve_noisy, curve_points, denoise};
use lune_workbench::sample::{Noise, NoiseKind, Shape};

/// Process CPU time (user + system) in seconds, when `/proc` has it.
fn cpu() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are the
    // 14th and 15th fields of the line (clock ticks, 100 per second on Linux).
    let rest = s.get(s.rfind(')')? + 2..)?;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Wall and CPU seconds of `f`.
fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, f64) {
    let (c0, t0) = (cpu(), Instant::now());
    let r = f();
    let wall = t0.elapsed().as_secs_f64();
    let c = match (c0, cpu()) {
        (Some(a), Some(b)) => b - a,
        _ => f64::NAN,
    };
    (r, wall, c)
}

/// FNV-1a over the bits of the points and the edges.
fn checksum(pts: &[Point], edges: &[(u32, u32)]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    for p in pts {
        eat(p.x.to_bits());
        eat(p.y.to_bits());
    }
    for &(a, b) in edges {
        eat(a as u64);
        eat(b as u64);
    }
    h
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    let prep = Shape::named("blob")?.prepare();
    let clean = prep.uniform(n, 0.3, 1)?;
    let noisy_only = std::env::args().nth(2).as_deref() == Some("noisy");
    if !noisy_only {
        let (t, dt, dc) = timed(|| triangulate(&clean.points, Algorithm::DivideAndConquer));
        let t = t?;
        let (e, ct, cc) = timed(|| curve(&t));
        println!(
            "clean n={n}: delaunay {dt:.3}s [{dc:.2}], curve {ct:.3}s [{cc:.2}] (ratio {:.2} [{:.2}]), {} edges",
            ct / dt,
            cc / dc,
            e.len()
        );
        drop(t);
    }
    // Noisy, in the regime of the noisy sweep (noise comparable to the
    // spacing, not hundreds of spacings): each sample moved along the normal
    // by U(-1, 1) * D * lfs with D * min lfs = half the mean spacing.
    let noise = Noise {
        factor: 0.5 * prep.length() / n as f64 / prep.min_lfs(),
        per_sample: 1,
        kind: NoiseKind::Normal,
        outliers: 0,
    };
    let noisy = prep.noisy(&clean, &noise, 1)?;
    if noisy_only {
        // `curve_noisy` alone, three times (for profiles).
        for _ in 0..3 {
            let (r, wt, wc) = timed(|| curve_noisy(&noisy.points));
            let r = r?;
            println!(
                "curve_noisy {wt:.3}s [{wc:.2}] checksum {:016x}",
                checksum(&r.points, r.graph.edges())
            );
        }
        return Ok(());
    }
    let (t, dt, dc) = timed(|| triangulate(&noisy.points, Algorithm::DivideAndConquer));
    let t = t?;
    let (m, et, ec) = timed(|| lune_graphs::emst(&t));
    drop(m);
    let (d, dn, dnc) = timed(|| denoise(&t));
    drop(t);
    let (t2, t2t, t2c) = timed(|| triangulate(&d.points, Algorithm::DivideAndConquer));
    let t2 = t2?;
    let (e, ct, cc) = timed(|| curve(&t2));
    drop(t2);
    let (check, ckt, ckc) = timed(|| curve_points(&d.points));
    assert_eq!(check?, e);
    println!(
        "noisy n={n}: delaunay {dt:.3}s [{dc:.2}]; denoise {dn:.3}s [{dnc:.2}] (its EMST alone {et:.3}s [{ec:.2}]); \
         on the {} kept points: delaunay {t2t:.3}s [{t2c:.2}], curve {ct:.3}s [{cc:.2}] (curve_points {ckt:.3}s [{ckc:.2}]); \
         after the first triangulation {:.3}s [{:.2}] (ratio {:.2} [{:.2}]), {} edges",
        d.points.len(),
        dn + ckt,
        dnc + ckc,
        (dn + ckt) / dt,
        (dnc + ckc) / dc,
        e.len()
    );
    let (r, wt, wc) = timed(|| curve_noisy(&noisy.points));
    let r = r?;
    let (q, e) = (&r.points, r.graph.edges());
    // The whole call less the triangulation timed above (same points): the
    // issue's "after the triangulation" figure, its smoothing included.
    println!(
        "curve_noisy whole (with its triangulation) {wt:.3}s [{wc:.2}], less the delaunay {:.3}s [{:.2}] (ratio {:.2} [{:.2}]): \
         {} points, {} edges, checksum {:016x}",
        wt - dt,
        wc - dc,
        (wt - dt) / dt,
        (wc - dc) / dc,
        q.len(),
        e.len(),
        checksum(q, e)
    );
    Ok(())
}
