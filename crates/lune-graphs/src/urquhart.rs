//! The Urquhart graph: the Delaunay triangulation minus the longest edge of
//! each triangle.

use crate::engine::scan::Scan;
use crate::Graph;
use lune_delaunay::Triangulation;
use lune_predicates::{lune_side, DiskSide};

/// The Urquhart graph of the triangulation `t`.
///
/// # Definition and ties
/// The Delaunay edges minus every edge that is STRICTLY longer than the two
/// other edges of one of its triangles. Under a tie for the longest edge of a
/// triangle (an isosceles triangle with a short base... i.e. two equal longest
/// sides), neither tied edge is removed by that triangle. With this
/// convention RNG ⊆ Urquhart always: a triangle `pqr` in which `pq` is
/// strictly longest has `r` strictly inside the lune of `pq`. Under cocircular
/// ties the result depends on the triangulation chosen (lune's is unique).
///
/// # Complexity
/// O(n) after the triangulation.
///
/// # Exactness
/// Exact: "`pq` strictly longer than `pr` and `qr`" is [`lune_side`] `== Inside`.
///
/// # References
/// R. B. Urquhart, "Some properties of the planar Euclidean relative
/// neighbourhood graph", Pattern Recognition Letters 1(5–6):317–322, 1983.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// assert_eq!(lune_graphs::urquhart(&t).edges(), &[(0, 2), (1, 2)]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn urquhart(t: &Triangulation) -> Graph {
    let sc = Scan::new(t);
    let parts = sc.select(|a, b, apex| {
        let (pa, pb) = (sc.pt(a), sc.pt(b));
        apex.into_iter()
            .flatten()
            .all(|c| lune_side(pa, pb, sc.pt(c)) != DiskSide::Inside)
    });
    sc.graph(parts)
}
