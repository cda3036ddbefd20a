//! The crust (Amenta–Bern–Eppstein 1998).

use crate::{Graph, GraphError};
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};

/// The crust of the triangulation's points.
///
/// # Definition and choices
/// Let `V` be the Voronoi vertices of the points (the circumcentres of the
/// Delaunay triangles). The crust is the set of edges of the Delaunay
/// triangulation of `points ∪ V` whose two end points are both input
/// points. lune's choices: only the finite Voronoi vertices are added (a hull
/// site's cell has rays, whose points at infinity are not points; and a
/// circumcentre whose construction overflows `f64`, possible only for a sliver
/// on a set spanning some 2^1000, is left out with them); a Voronoi vertex
/// equal to an input point merges into it; the second triangulation uses
/// lune's tie-break like the first. It takes every finite point set (the
/// predicates are exact on all of `f64`), so a far circumcentre of a sliver —
/// Kettner's near-collinear sets, the straight legs of a zigzag — is a point
/// like any other.
///
/// # Exactness
/// The circumcentres are *inexact* constructions (a few ulps off for
/// well-shaped triangles, more for slivers); given them, every decision is
/// exact (the second triangulation). So the result is the exact crust of the
/// samples with the computed Voronoi vertices.
///
/// # Errors
/// [`GraphError::Triangulation`] only if the second triangulation refuses its
/// points: more than [`lune_delaunay::MAX_POINTS`] of them.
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
    all.extend(
        t.voronoi()
            .vertices()
            .iter()
            .copied()
            .filter(|v| v.is_finite()),
    );
    let big = triangulate(&all, Algorithm::DivideAndConquer)?;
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
