//! The nearest-neighbour graph, all ties kept.

use crate::fused::{self, RngTest, NNG};
use crate::mesh::Mesh;
use crate::Graph;
use core::cmp::Ordering;
use lune_delaunay::Triangulation;
use lune_predicates::compare_distance;

/// The nearest-neighbour graph: `pq` is an edge iff `q` is a nearest
/// neighbour of `p` or `p` is a nearest neighbour of `q`.
///
/// # Definition and ties
/// All ties are kept: a point with several nearest neighbours at exactly the
/// same distance is joined to each (a square gives its four sides).
///
/// # Algorithm
/// Every nearest neighbour `q` of `p` is a Delaunay neighbour of `p`: the
/// closed disk with diameter `pq` holds no other point (a point `r` in it,
/// `r ≠ p, q`, has `|pr|² ≤ |pq|² - |qr|² < |pq|²`), so `pq` is a Gabriel
/// edge, an edge of every Delaunay triangulation. So scan the Delaunay ring
/// of each vertex.
///
/// # Complexity
/// O(n) after the triangulation (one comparison per directed edge).
///
/// # Exactness
/// Exact: [`compare_distance`].
///
/// # Degenerate input
/// Duplicates merged; one distinct point: no edge.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(5., 0.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// assert_eq!(lune_graphs::nng(&t).edges(), &[(0, 1), (1, 2)]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn nng(t: &Triangulation) -> Graph {
    let mut sc = fused::scan(t, RngTest::Skip, true);
    sc.flag_nng(t.points());
    sc.graph(t, Some(NNG))
}

/// All nearest neighbours of `a` (its Delaunay neighbours at the least
/// distance), into `out`.
pub(crate) fn nearest(m: &Mesh, a: u32, out: &mut Vec<u32>) {
    out.clear();
    let pa = m.pt(a);
    for &b in m.neighbors(a) {
        match out.first() {
            None => out.push(b),
            Some(&c) => match compare_distance(pa, m.pt(b), m.pt(c)) {
                Ordering::Less => {
                    out.clear();
                    out.push(b);
                }
                Ordering::Equal => out.push(b),
                Ordering::Greater => {}
            },
        }
    }
}
