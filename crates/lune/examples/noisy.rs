//! The thesis's noise model (several noisy points per sample), filtered by CRWN with the
//! thesis's radius and with lune's default, and by `curve-noisy`; each scored by its
//! distance to the true curve and its shape.
//!
//! ```text
//! cargo run -p lune --example noisy
//! ```
use lune::methods::RadiusRule;
use lune::workbench::metrics::{curve_polyline, distances, pairs};
use lune::workbench::{Noise, NoiseKind, Shape};
use lune::{triangulate, Algorithm, Spec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let prepared = Shape::named("blob")?.prepare();
    let reference = prepared.uniform(120, 0.0, 1)?;
    let noise = Noise {
        factor: 0.1,
        per_sample: 3,
        kind: NoiseKind::Disk,
        outliers: 0,
    };
    let noisy = prepared.noisy(&reference, &noise, 1)?;
    let (curve_pts, curve_edges) = curve_polyline(&noisy.curve);
    let t = triangulate(&noisy.points, Algorithm::DivideAndConquer)?;
    println!("{} noisy points (3 per sample of 120)", noisy.points.len());
    let crwn: Spec = "crwn".parse()?;
    let runs = [
        (
            "crwn, thesis radius rho/2",
            crwn.with_radius_rule(RadiusRule::Thesis)?,
        ),
        ("crwn, default radius", crwn),
        ("curve-noisy", "curve-noisy".parse()?),
    ];
    for (name, spec) in runs {
        let out = spec.run(&t)?;
        let pts = out.points.as_deref().unwrap_or(&noisy.points);
        let stats = out.graph.stats();
        let h = distances(pts, &pairs(&out.graph), &curve_pts, &curve_edges)
            .map_or(f64::NAN, |d| d.hausdorff);
        println!(
            "{name:<26} {:>4} points {:>4} edges, {} component(s), max degree {}, Hausdorff/diagonal {h:.4}",
            pts.len(),
            stats.edges,
            stats.components,
            stats.max_degree
        );
    }
    Ok(())
}
