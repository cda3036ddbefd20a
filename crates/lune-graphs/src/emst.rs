//! The Euclidean minimum spanning tree: Kruskal on Delaunay edges with exact
//! length order.

use crate::fused::{self, RngTest, URQ};
use crate::Graph;
use lune_delaunay::Triangulation;
#[cfg(doc)]
use lune_predicates::compare_lengths;

/// A Euclidean minimum spanning tree of the distinct points.
///
/// # Definition and ties
/// A spanning tree of minimum total length. Under equal lengths any one is
/// returned (deterministic for a given triangulation). Every MST has the same
/// multiset of edge lengths, which is what the tests certify.
///
/// # Algorithm
/// Kruskal (1956) on the candidate edges: the Delaunay edges that are Gabriel
/// and not strictly longest in an incident triangle. Every MST lies in the
/// RNG (an MST edge `pq` with a point `r` in its open lune could be swapped
/// for `pr` or `qr`, strictly shorter), and the RNG lies in that candidate
/// set, so an MST of the candidates is an MST of the complete graph. The
/// candidates are sorted by a rounded squared length `k = fl(dx² + dy²)`,
/// whose error is below `6ε·k + 2^-1070` (ε = 2^-53: 4 roundings, and
/// underflow of subnormal squares); every run of consecutive keys closer
/// than the sum of their error bounds is re-sorted with the exact
/// [`compare_lengths`]. Two edges whose true order differs from their key
/// order have overlapping error intervals, and every key between them is
/// within the same chain of overlaps, so they land in one run: the final
/// order is the exact order (ties in any order).
///
/// # Complexity
/// O(n log n) after the triangulation (the sort), union–find nearly linear.
///
/// # Exactness
/// Exact order ([`compare_lengths`] wherever the rounded keys cannot decide).
///
/// # Degenerate input
/// Duplicates merged; `n` distinct points give `n - 1` edges.
///
/// # References
/// J. B. Kruskal, Proc. AMS 7(1):48–50, 1956; M. I. Shamos and D. Hoey,
/// "Closest-point problems", FOCS 1975 (EMST ⊆ Delaunay).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let sq = [Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 1.), Point::new(0., 1.)];
/// let t = triangulate(&sq, Algorithm::default())?;
/// assert_eq!(lune_graphs::emst(&t).len(), 3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn emst(t: &Triangulation) -> Graph {
    let mut sc = fused::scan(t, RngTest::Urquhart);
    let tree = sc.emst_edges(t.points(), URQ, t.num_vertices(), false);
    Graph::from_edges(fused::is_vertex(t), tree)
}
