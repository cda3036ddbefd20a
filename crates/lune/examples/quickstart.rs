//! Triangulate, read the Voronoi dual, build proximity graphs, and ask an exact predicate.
//!
//! ```text
//! cargo run -p lune --example quickstart
//! ```
use lune::predicates::{orient2d, Orientation};
use lune::{triangulate, Algorithm, Point};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A 4 x 4 grid: every cell is cocircular, the classic degenerate input. The
    // triangulation is still unique (an exact symbolic tie-break), whichever algorithm.
    let pts: Vec<Point> = (0..16)
        .map(|i| Point::new(f64::from(i % 4), f64::from(i / 4)))
        .collect();
    let dc = triangulate(&pts, Algorithm::DivideAndConquer)?;
    let bw = triangulate(&pts, Algorithm::BowyerWatson)?;
    let sorted = |mut e: Vec<_>| {
        e.sort();
        e
    };
    assert_eq!(sorted(dc.edges()), sorted(bw.edges()));
    println!(
        "Delaunay: {} vertices, {} edges, {} triangles, hull of {}",
        dc.num_vertices(),
        dc.num_edges(),
        dc.num_triangles(),
        dc.hull().len()
    );

    // The Voronoi dual: one vertex per triangle (an f64 construction), cells per site.
    let vor = dc.voronoi();
    let centre = dc.representative(5); // the site (1, 1), inside the grid
    let cell = vor.cell(centre);
    println!(
        "Voronoi: {} vertices; the cell of site 5 is bounded: {}",
        vor.num_vertices(),
        cell.is_bounded()
    );

    // Derived graphs share the triangulation.
    for (name, g) in [
        ("Gabriel", lune::graphs::gabriel(&dc)),
        ("RNG", lune::graphs::rng(&dc)),
        ("EMST", lune::graphs::emst(&dc)),
    ] {
        println!("{name:<8} {} edges", g.len());
    }

    // Exact predicates: y = 3x holds in the reals for these three points, not for the
    // doubles nearest to them. The exact sign is the doubles' own; the naive determinant
    // rounds to an answer that can be wrong.
    let (a, b, c) = (
        Point::new(0.1, 0.3),
        Point::new(0.2, 0.6),
        Point::new(0.3, 0.9),
    );
    let naive = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
    println!(
        "orient2d of the doubles nearest (0.1, 0.3), (0.2, 0.6), (0.3, 0.9): {:?} (naive determinant {naive:e})",
        orient2d(a, b, c)
    );
    let collinear = [
        Point::new(0.5, 0.5),
        Point::new(12.0, 12.0),
        Point::new(24.0, 24.0),
    ];
    assert_eq!(
        orient2d(collinear[0], collinear[1], collinear[2]),
        Orientation::Collinear
    );
    Ok(())
}
