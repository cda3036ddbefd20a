//! The Euclidean minimum spanning tree: Kruskal on Delaunay edges with exact
//! length order.

use crate::engine::chunked::{self, RngTest, URQ};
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
/// candidates are ordered by a rounded squared length `k = fl(dx² + dy²)`
/// (error below `6u·k + 2^-1070`, u = 2^-53: four roundings, and subnormal
/// squares): a radix sort on the top 32 bits of the key's bit pattern, then
/// runs that are not certainly separated (the run's largest key is not
/// certified shorter than the next prefix) are sorted exactly, keys first
/// and [`compare_lengths`] where they cannot decide. The result is a
/// non-decreasing exact order (`docs/graphs.md`, "EMST", has the argument);
/// exactly equal lengths are taken in `(a, b)` order. Union–find with path
/// halving and union by rank; stop at `n - 1` tree edges.
///
/// # Complexity
/// O(n) after the triangulation for uniform points (a linear scan, a radix
/// sort with short exact runs, union–find nearly linear); the exact runs
/// cost O(m log m) for m near-tied candidates (grids).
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
    let sc = chunked::scan(t, RngTest::Urquhart);
    let (tree, _) = sc.kruskal(t.points(), URQ, t.num_vertices(), false);
    crate::engine::par::graph(t, vec![tree])
}
