//! Sample a curve with its ground truth, run every reconstruction of the method table and
//! score each exactly against the truth.
//!
//! ```text
//! cargo run -p lune --example reconstruct [SHAPE] [EPS]     # default: limacon 0.3
//! ```
use lune::methods::Family;
use lune::workbench::metrics::{evaluate, pairs};
use lune::workbench::Shape;
use lune::{methods, triangulate, Algorithm, Spec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let shape = args.next().unwrap_or_else(|| "limacon".into());
    let eps: f64 = args.next().map_or(Ok(0.3), |s| s.parse())?;
    let prepared = Shape::named(&shape)?.prepare();
    let sample = prepared.adaptive(eps, 0.3, 7)?;
    let t = triangulate(&sample.points, Algorithm::DivideAndConquer)?;
    println!(
        "{shape}, an {eps}-sample: {} points, {} true edges",
        sample.points.len(),
        sample.edges.len()
    );
    println!("{:<20} {:>6} {:>6} {:>8}", "method", "edges", "exact", "F1");
    for m in methods()
        .iter()
        .filter(|m| m.family == Family::Reconstruction)
    {
        let spec: Spec = m.name.parse()?;
        let out = spec.run(&t)?;
        let points = out.points.as_deref().unwrap_or(&sample.points);
        let ev = evaluate(points, &pairs(&out.graph), &sample.points, &sample.edges);
        match ev.edges {
            // Same points: the exact edge-set comparison.
            Some(s) => println!(
                "{:<20} {:>6} {:>6} {:>8.3}",
                spec.label(),
                out.graph.len(),
                s.exact,
                s.f1
            ),
            // New points (crwn, curve-noisy): distances to the truth instead.
            None => println!(
                "{:<20} {:>6} {:>6} {:>8} (Hausdorff/diagonal {:.4})",
                spec.label(),
                out.graph.len(),
                "-",
                "-",
                ev.distances.map_or(f64::NAN, |d| d.hausdorff)
            ),
        }
    }
    Ok(())
}
