//! The Delaunay graph: the edges of the triangulation.

use crate::Graph;
use lune_delaunay::Triangulation;

/// The edges of the Delaunay triangulation `t`.
///
/// # Definition and ties
/// Every edge of `t`. Under cocircular ties this is the triangulation that
/// `lune-delaunay`'s symbolic perturbation selects (unique for the point
/// set); any Delaunay triangulation satisfies the contract.
///
/// # Complexity
/// O(n) after the triangulation (a counting sort of the quad-edge's edges).
///
/// # Exactness
/// The triangulation's (exact `orient2d`, `in_circle_perturbed`).
///
/// # Degenerate input
/// Duplicates are in no edge; collinear points give the sorted path; one
/// point gives no edge.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// assert_eq!(lune_graphs::delaunay(&t).edges(), &[(0, 1), (0, 2), (1, 2)]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn delaunay(t: &Triangulation) -> Graph {
    // One pass over the quads, one counting sort by the smaller end (both
    // in parallel ranges on the triangulation's threads for large inputs).
    if crate::engine::par::parallel_sort(t, t.num_edges()) {
        let quads = crate::engine::par::over_quads(t, |r| {
            t.edge_refs_in(r)
                .map(|e| (t.org(e).index() as u32, t.dest(e).index() as u32))
                .collect::<Vec<_>>()
        });
        return crate::engine::par::graph(t, quads);
    }
    let quads: Vec<(u32, u32)> = t
        .edge_refs()
        .map(|e| (t.org(e).index() as u32, t.dest(e).index() as u32))
        .collect();
    let mut edges = Vec::with_capacity(quads.len());
    crate::engine::chunked::sort_by_smaller_end(
        t.points().len(),
        quads.iter().map(|&e| (e, 0)),
        |e, _| edges.push(e),
    );
    Graph::from_sorted(crate::engine::par::is_vertex(t), edges)
}
