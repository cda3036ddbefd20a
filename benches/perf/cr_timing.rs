//! One-shot wall times of Delaunay, CR and CRWN at one size (a quick check of
//! the issue's ratios; the criterion bench `benches/reconstruct.rs` is the
//! measurement).
//!
//! ```text
//! cargo run --release -p lune-benches --example cr_timing -- 1000000
//! ```
use std::time::Instant;

use lune_delaunay::{triangulate, Algorithm};
use lune_reconstruct::cr::{cr, HullPolicy};
use lune_reconstruct::crwn::{crwn, CrwnParams};
use lune_workbench::sample::{Noise, NoiseKind, Shape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    let prep = Shape::named("blob")?.prepare();
    let pts = prep.uniform(n, 0.3, 1)?.points;
    let t0 = Instant::now();
    let t = triangulate(&pts, Algorithm::DivideAndConquer)?;
    let dt = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let o = cr(&t, HullPolicy::Finite);
    let crt = t0.elapsed().as_secs_f64();
    println!(
        "clean n={n}: delaunay {dt:.3}s, cr {crt:.3}s (ratio {:.2}), {} edges kept",
        crt / dt,
        o.graph.len()
    );
    let r = prep.uniform(n / 3, 0.0, 1)?;
    let noisy = prep
        .noisy(
            &r,
            &Noise {
                factor: 0.02,
                per_sample: 3,
                kind: NoiseKind::Disk,
                outliers: 0,
            },
            1,
        )?
        .points;
    let t0 = Instant::now();
    let _ = triangulate(&noisy, Algorithm::DivideAndConquer)?;
    let dt = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let w = crwn(&noisy, &CrwnParams::default())?;
    let wt = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let tn = triangulate(&noisy, Algorithm::DivideAndConquer)?;
    let rho = lune_reconstruct::crwn::rho(&tn, HullPolicy::Finite);
    println!(
        "  rho {rho:?} in {:.3}s with its triangulation",
        t0.elapsed().as_secs_f64()
    );
    let t0 = Instant::now();
    let f = lune_reconstruct::crwn::crwn_filter(&noisy, &CrwnParams::default())?;
    let ft = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let _ = lune_reconstruct::cr::cr_points(&f.points, HullPolicy::Finite)?;
    let ct = t0.elapsed().as_secs_f64();
    println!("  of which: filter {ft:.3}s (includes its triangulation), CR on S' {ct:.3}s");
    println!(
        "noisy n={}: delaunay {dt:.3}s, crwn+cr {wt:.3}s (ratio {:.2}), {} filtered points, {} circles",
        noisy.len(),
        wt / dt,
        w.filtered.points.len(),
        w.filtered.circles.len()
    );
    Ok(())
}
