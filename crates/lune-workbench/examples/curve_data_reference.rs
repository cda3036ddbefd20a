//! curve-data's noisy instances scored two ways: against their own truth
//! (the polygon through the NOISY samples, as the experiment runner scores
//! them) and against a reference for the curve itself, the polygon of the
//! shape's densest clean sample (an independent sample of the same curve,
//! `eps` 0.1 for Fishi, 0.2 for the others; it cuts the curve's arcs by its
//! own sagitta, so it is a reference to within that). A denoising method is
//! penalised by the first score for moving points off the noisy polygon;
//! the second says how close it comes to the curve. The "noisy polygon"
//! column is the first against the second: how far the truth of the first
//! score lies from the curve; the "clean eps 0.3" rows give the same for the
//! clean file at the noisy files' eps, another sampling of the same curve
//! (the reference's own resolution).
//!
//! ```text
//! cargo run --release -p lune-workbench --example curve_data_reference [-- DIR]
//! ```
//! `DIR` defaults to `../shared/curve-data/with-truth`.
use std::path::PathBuf;

use lune_delaunay::Point;
use lune_io::ply;
use lune_reconstruct::cr::HullPolicy;
use lune_reconstruct::crwn::{crwn, CrwnParams};
use lune_reconstruct::curve::curve_noisy;
use lune_workbench::metrics::{distances, pairs};
use lune_workbench::sample::Edge;

fn read(path: &PathBuf) -> Result<(Vec<Point>, Vec<Edge>), Box<dyn std::error::Error>> {
    let c = ply::read(&std::fs::read_to_string(path)?)?;
    let e = lune_workbench::metrics::normalize(&c.edges);
    Ok((c.points, e))
}

/// Hausdorff distance over the bounding-box diagonal of the second polyline (`rp`, `re`), in %.
fn h(pts: &[Point], edges: &[Edge], rp: &[Point], re: &[Edge]) -> String {
    distances(pts, edges, rp, re).map_or("-".into(), |d| format!("{:.2}", 100.0 * d.hausdorff))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "../shared/curve-data/with-truth".into()),
    );
    println!("Hausdorff / diagonal, %: against the noisy polygon | against the clean reference");
    println!(
        "| instance | noisy polygon vs reference | CRWN vs noisy polygon | curve-noisy vs noisy polygon | CRWN vs reference | curve-noisy vs reference |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, eps) in [("Fishi", "0.1"), ("hnn_bunny", "0.2"), ("simple", "0.2")] {
        let (rp, re) = read(&dir.join(format!("clean/{name}_eps{eps}.ply")))?;
        // How well two clean samplings agree: the reference's own resolution.
        let (sp, se) = read(&dir.join(format!("clean/{name}_eps0.3.ply")))?;
        println!(
            "| {name} clean eps 0.3 | {} | | | | |",
            h(&sp, &se, &rp, &re)
        );
        for d in ["0.05", "0.1", "0.2", "0.33"] {
            let (np, ne) = read(&dir.join(format!("noisy/{name}_eps0.3_noise{d}.ply")))?;
            // As the experiment runner's `crwn-finite` column.
            let params = CrwnParams {
                hull: HullPolicy::Finite,
                ..CrwnParams::default()
            };
            let (cp, ce) = match crwn(&np, &params) {
                Ok(o) => (o.filtered.points, pairs(&o.cr.graph)),
                Err(_) => (Vec::new(), Vec::new()),
            };
            // As the experiment runner: a failure scores as an empty output.
            let r = curve_noisy(&np).unwrap_or_default();
            let (lp, le) = (r.points, pairs(&r.graph));
            println!(
                "| {name} D {d} | {} | {} | {} | {} | {} |",
                h(&np, &ne, &rp, &re),
                h(&cp, &ce, &np, &ne),
                h(&lp, &le, &np, &ne),
                h(&cp, &ce, &rp, &re),
                h(&lp, &le, &rp, &re),
            );
        }
    }
    Ok(())
}
