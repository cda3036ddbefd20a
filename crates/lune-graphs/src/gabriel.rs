//! The Gabriel graph (closed diametral disk), from the Delaunay triangulation.

use crate::engine::local::gabriel_edge;
use crate::engine::scan::Scan;
use crate::Graph;
use lune_delaunay::Triangulation;

/// The Gabriel graph: `pq` is an edge iff no other point lies in the CLOSED
/// disk with diameter `pq`.
///
/// # Definition and ties
/// Matula–Sokal: `|pq|² < |pr|² + |qr|²` for every other point `r`, i.e. the
/// angle `prq` is acute. A point ON the circle kills the edge (closed disk:
/// a square has no Gabriel diagonal). The open-disk variant is the
/// beta = 1 skeleton ([`crate::beta_skeleton`]), which keeps both diagonals
/// of a square.
///
/// # Algorithm
/// Every Gabriel edge is an edge of EVERY Delaunay triangulation (its closed
/// diametral disk is an empty circle through `p`, `q` with no other point on
/// it). A Delaunay edge `pq` is Gabriel iff the apex of each of its (at most
/// two) triangles is strictly outside the closed diametral disk `D`.
/// *Proof.* Necessity is the definition. Sufficiency: let `pqr` be the
/// triangle left of `pq`, with `r` strictly outside `D`, and `C` its
/// circumcircle. `C` and `∂D` both pass through `p` and `q`; on the left of
/// the line `pq` their arcs are nested, and as `r ∈ C` lies outside `D`, the
/// part of `D` left of the line (minus `p`, `q`) is inside the open disk of
/// `C`, which holds no point (Delaunay). The same holds on the right; a side
/// without a triangle is outside the convex hull, so it holds no point; and
/// no point lies on the open segment `pq` (it would split the edge). ∎
///
/// # Complexity
/// O(n) after the triangulation: one predicate per (edge, triangle).
///
/// # Exactness
/// Exact: [`diametral_side`](lune_predicates::diametral_side) only.
///
/// # Degenerate input
/// Duplicates merged (the first occurrence); collinear input: every path edge
/// is Gabriel; cocircular points on the diametral circle kill the edge.
///
/// # References
/// K. R. Gabriel and R. R. Sokal, Systematic Zoology 18(3):259–278, 1969;
/// D. W. Matula and R. R. Sokal, Geographical Analysis 12(3):205–222, 1980.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let sq = [Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 1.), Point::new(0., 1.)];
/// let t = triangulate(&sq, Algorithm::default())?;
/// assert_eq!(lune_graphs::gabriel(&t).edges(), &[(0, 1), (0, 3), (1, 2), (2, 3)]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn gabriel(t: &Triangulation) -> Graph {
    let sc = Scan::new(t);
    let parts = sc.select(|a, b, apex| {
        gabriel_edge(
            sc.pt(a),
            sc.pt(b),
            apex.into_iter().flatten().map(|c| sc.pt(c)),
        )
    });
    sc.graph(parts)
}
