//! The crust (Amenta–Bern–Eppstein 1998).

use crate::{Graph, GraphError};
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, TriangulationError};
use lune_predicates::domain::{in_domain, MAX_DEGREE};

/// The crust of the triangulation's points.
///
/// # Definition and choices
/// Let `V` be the Voronoi vertices of the points (the circumcentres of the
/// Delaunay triangles). The crust is the set of edges of the Delaunay
/// triangulation of `points ∪ V` whose two end points are both input
/// points. lune's choices: only the finite Voronoi vertices are added (a hull
/// site's cell has rays, whose points at infinity are not points); a Voronoi
/// vertex equal to an input point merges into it; a Voronoi vertex coordinate
/// below `2^-150` in magnitude is flushed to 0 (it is rounding residue of
/// an inexact construction, and outside the triangulation's domain); the
/// second triangulation uses lune's tie-break like the first.
///
/// # Exactness
/// The circumcentres are *inexact* constructions (a few ulps off for
/// well-shaped triangles, more for slivers); given them, every decision is
/// exact (the second triangulation). So the result is the exact crust of the
/// samples with the computed Voronoi vertices.
///
/// # Errors
/// [`GraphError::Triangulation`] if a Voronoi vertex leaves the
/// triangulation's domain (|coordinate| > 2^150: a near-degenerate sliver
/// on the hull).
///
/// # Complexity
/// O(n log n): a second triangulation of about 3n points.
///
/// # References
/// N. Amenta, M. Bern and D. Eppstein, "The crust and the β-skeleton:
/// combinatorial curve reconstruction", Graphical Models and Image
/// Processing 60(2):125–135, 1998.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts: Vec<Point> = (0..12)
///     .map(|i| { let a = i as f64 * std::f64::consts::TAU / 12.0; Point::new(a.cos(), a.sin()) })
///     .collect();
/// let t = triangulate(&pts, Algorithm::default())?;
/// assert_eq!(lune_graphs::crust(&t)?.len(), 12); // the polygon
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn crust(t: &Triangulation) -> Result<Graph, GraphError> {
    let n = t.points().len();
    let mut all: Vec<Point> = t.points().to_vec();
    let tiny = 7.006_492_321_624_085e-46; // 2^-150
    let flush = |c: f64| if c.abs() < tiny { 0.0 } else { c };
    all.extend(
        t.voronoi()
            .vertices()
            .iter()
            .map(|v| Point::new(flush(v.x), flush(v.y))),
    );
    // The second triangulation must not be rescaled: its points would then
    // not all lie in the domain at the first one's scale (a Voronoi vertex
    // far out on a sliver), and the crust reports that vertex instead.
    let big = match triangulate(&all, Algorithm::DivideAndConquer) {
        Ok(big) if big.scale().is_identity() => big,
        Ok(_)
        | Err(TriangulationError::DynamicRange { .. } | TriangulationError::NonFinite { .. }) => {
            return Err(first_out_of_domain(&all, n))
        }
        Err(e) => return Err(GraphError::Triangulation(e)),
    };
    let mut is_vertex = vec![false; n];
    for v in t.vertices() {
        is_vertex[v.index()] = true;
    }
    let edges = big
        .edges()
        .into_iter()
        .map(|(a, b)| (a.index() as u32, b.index() as u32))
        .filter(|&(a, b)| (a as usize) < n && (b as usize) < n)
        .collect();
    Ok(Graph::from_edges(is_vertex, edges))
}

/// The error for the first point of `all` (the `n` triangulated points, then
/// the Voronoi vertices) that is not finite or lies outside the exact domain.
fn first_out_of_domain(all: &[Point], n: usize) -> GraphError {
    let bad = all
        .iter()
        .position(|&p| !p.is_finite() || !in_domain(&[p], MAX_DEGREE))
        .expect("a point set that needs rescaling has a point outside the domain");
    if bad >= n {
        GraphError::VoronoiVertexOutOfDomain { triangle: bad - n }
    } else {
        GraphError::Triangulation(TriangulationError::OutOfDomain { index: bad })
    }
}
