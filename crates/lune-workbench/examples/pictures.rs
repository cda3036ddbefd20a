//! Draws the pictures of `docs/reconstruction.md`: CR's failures on the
//! with-truth data and synthetic curves, CRWN on noise, CR on point sets
//! without truth, lune's `curve` and RNG on the shapes with corners, and
//! `curve-noisy` on thesis-style noise.
//!
//! ```text
//! cargo run --profile test -p lune-workbench --example pictures -- docs/reconstruction
//! ```
use std::fs;
use std::path::Path;

use lune_reconstruct::cr::{cr_points, HullPolicy};
use lune_reconstruct::crwn::{crwn, CrwnParams};
use lune_reconstruct::curve::{curve_noisy, curve_points};
use lune_workbench::experiment::{read_points_lenient, svg_reconstruction};
use lune_workbench::metrics::pairs;
use lune_workbench::sample::{Noise, NoiseKind, Shape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/reconstruction".into());
    let out = Path::new(&out);
    fs::create_dir_all(out)?;
    let data = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/curve-data"
    ));
    // With truth: CR (finite) — black kept true edges, red false, dashed missing.
    for name in [
        "clean/hnn_bunny_eps0.3",
        "clean/Fishi_eps0.3",
        "clean/simple_eps0.7",
        "noisy/simple_eps0.3_noise0.33",
    ] {
        let path = data.join(format!("with-truth/{name}.ply"));
        let Ok(text) = fs::read_to_string(&path) else {
            continue;
        };
        let c = lune_io::ply::read(&text)?;
        let o = cr_points(&c.points, HullPolicy::Finite)?;
        let stem = name.replace('/', "-");
        let title = format!(
            "CR (hull finite) on {name}: {} kept, {} deleted",
            o.graph.len(),
            o.deleted.len()
        );
        fs::write(
            out.join(format!("cr-{stem}.svg")),
            svg_reconstruction(&c.points, &pairs(&o.graph), Some(&c.edges), &title),
        )?;
    }
    // Synthetic: rungs across a narrow gap, an open spiral, a sharp star, the figure eight.
    let cases: [(&str, Option<f64>); 5] = [
        ("annulus", Some(0.3)),
        ("spiral", Some(0.3)),
        ("arc", Some(0.3)),
        ("star", None),
        ("figure-eight", None),
    ];
    for (name, eps) in cases {
        let p = Shape::named(name)?.prepare();
        let s = match eps {
            Some(e) => p.adaptive(e, 0.3, 1)?,
            None => p.uniform(60, 0.0, 1)?,
        };
        let o = cr_points(&s.points, HullPolicy::Finite)?;
        let title = match eps {
            Some(e) => format!("CR on {name}, eps {e}, {} points", s.points.len()),
            None => format!("CR on {name}, {} uniform points", s.points.len()),
        };
        fs::write(
            out.join(format!("cr-{name}.svg")),
            svg_reconstruction(&s.points, &pairs(&o.graph), Some(&s.edges), &title),
        )?;
    }
    // CRWN on a noisy blob: input with the truth, then the filtered reconstruction.
    let p = Shape::named("blob")?.prepare();
    let r = p.adaptive(0.1, 0.2, 3)?;
    let s = p.noisy(
        &r,
        &Noise {
            factor: 0.05,
            per_sample: 4,
            kind: NoiseKind::Disk,
            outliers: 0,
        },
        3,
    )?;
    let o = crwn(&s.points, &CrwnParams::default())?;
    let title = format!(
        "CRWN on a noisy blob: {} points -> {} filtered, {} circles, CR edges {}",
        s.points.len(),
        o.filtered.points.len(),
        o.filtered.circles.len(),
        o.cr.graph.len()
    );
    fs::write(
        out.join("crwn-blob.svg"),
        svg_reconstruction(&o.filtered.points, &pairs(&o.cr.graph), None, &title),
    )?;
    // Sharp corners (piecewise sample, spacing 0.3 x the shortest side): lune's curve and the RNG.
    for name in Shape::with_corners() {
        let p = Shape::named(name)?.prepare();
        let s = p.piecewise(0.3 * p.shortest_piece(), 0.3, 1)?;
        let e = pairs(&curve_points(&s.points)?);
        let title = format!("curve on {name}, piecewise 0.3, {} points", s.points.len());
        fs::write(
            out.join(format!("curve-{name}.svg")),
            svg_reconstruction(&s.points, &e, Some(&s.edges), &title),
        )?;
        let t = lune_delaunay::triangulate(&s.points, lune_delaunay::Algorithm::default())?;
        let rng = pairs(&lune_graphs::rng(&t));
        let title = format!("RNG on {name}, piecewise 0.3, {} points", s.points.len());
        fs::write(
            out.join(format!("rng-{name}.svg")),
            svg_reconstruction(&s.points, &rng, Some(&s.edges), &title),
        )?;
    }
    // curve-noisy on thesis-style noise (3 points per sample in the disk of radius 0.1 lfs).
    let p = Shape::named("blob")?.prepare();
    let r = p.adaptive(0.2, 0.3, 2)?;
    let noise = Noise {
        factor: 0.1,
        per_sample: 3,
        kind: NoiseKind::Disk,
        outliers: 0,
    };
    let s = p.noisy(&r, &noise, 2)?;
    let r = curve_noisy(&s.points)?;
    let (q, e) = (r.points, pairs(&r.graph));
    let kept = lune_reconstruct::curve::denoise(&lune_delaunay::triangulate(
        &s.points,
        lune_delaunay::Algorithm::DivideAndConquer,
    )?)
    .points
    .len();
    let title = format!(
        "curve-noisy on a blob, eps 0.2, 3 points per sample: {} -> {} kept points and {} midpoints, {} edges",
        s.points.len(),
        kept,
        q.len() - kept,
        e.len()
    );
    fs::write(
        out.join("curve-noisy-blob.svg"),
        svg_reconstruction(&q, &e, None, &title),
    )?;
    let e0 = pairs(&curve_points(&s.points)?);
    let title = format!("curve (no denoising) on the same {} points", s.points.len());
    fs::write(
        out.join("curve-blob-thesis-noise.svg"),
        svg_reconstruction(&s.points, &e0, None, &title),
    )?;
    // Without truth.
    for f in [
        "stefango74+fitconnect/data/fish.txt",
        "stefango74+fitconnect/data/bot.txt",
        "amaldevp+Crawl_through_Neighbors/Input_Files/Fig4a.txt",
        "amaldevp+Crawl_through_Neighbors/Input_Files/Fig6a.txt",
    ] {
        let Ok(text) = fs::read_to_string(data.join("points-only").join(f)) else {
            continue;
        };
        let pts = read_points_lenient(&text);
        let o = cr_points(&pts, HullPolicy::Finite)?;
        let stem = Path::new(f)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("x");
        let title = format!("CR on {f} ({} points, no truth)", pts.len());
        fs::write(
            out.join(format!("cr-nt-{stem}.svg")),
            svg_reconstruction(&pts, &pairs(&o.graph), None, &title),
        )?;
    }
    Ok(())
}
