//! One-shot wall times of Delaunay and lune's `curve` after it (the issue's
//! "at most 2x Delaunay" check at 10^6 points), and of `curve_noisy` on the
//! same number of noisy points (its denoising step, and the second
//! triangulation and `curve` on the kept points). One shot, not a
//! benchmark.
//!
//! ```text
//! cargo run --profile test -p lune-reconstruct --example curve_timing -- 1000000
//! ```
use std::time::Instant;

use lune_delaunay::{triangulate, Algorithm};
use lune_reconstruct::curve::{curve, curve_points, denoise};
use lune_reconstruct::sample::{Noise, NoiseKind, Shape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    let prep = Shape::named("blob")?.prepare();
    let clean = prep.uniform(n, 0.3, 1)?;
    let t0 = Instant::now();
    let t = triangulate(&clean.points, Algorithm::DivideAndConquer)?;
    let dt = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let e = curve(&t);
    let ct = t0.elapsed().as_secs_f64();
    println!(
        "clean n={n}: delaunay {dt:.3}s, curve {ct:.3}s (ratio {:.2}), {} edges",
        ct / dt,
        e.len()
    );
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
    let t0 = Instant::now();
    let t = triangulate(&noisy.points, Algorithm::DivideAndConquer)?;
    let dt = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let m = lune_graphs::emst(&t);
    let et = t0.elapsed().as_secs_f64();
    drop(m);
    let t0 = Instant::now();
    let d = denoise(&t);
    let dn = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let e = curve_points(&d.points)?;
    let ct = t0.elapsed().as_secs_f64();
    println!(
        "noisy n={n}: delaunay {dt:.3}s, denoise {dn:.3}s (its EMST alone {et:.3}s), delaunay + curve on the {} kept points {ct:.3}s; \
         curve_noisy after the first triangulation {:.3}s (ratio {:.2}), {} edges",
        d.points.len(),
        dn + ct,
        (dn + ct) / dt,
        e.len()
    );
    Ok(())
}
