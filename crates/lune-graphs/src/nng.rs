//! The nearest-neighbour graph, all ties kept.

use crate::engine::rings::Rings;
use crate::engine::scan::Scan;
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
    let sc = Scan::new(t);
    sc.graph(nng_edges(&sc))
}

/// Two passes over the edges: the nearest neighbour of each vertex, then
/// every edge tied with it (in exact arithmetic).
pub(crate) fn nng_edges(sc: &Scan<'_>) -> Vec<(u32, u32)> {
    let mut edges = Vec::new();
    sc.for_each_edge(|a, b, _| edges.push((a, b)));
    nng_among(sc, &edges)
}

/// The NNG edges among `edges`, which must contain every nearest-neighbour
/// pair (the Delaunay or the Gabriel edges do).
pub(crate) fn nng_among(sc: &Scan<'_>, edges: &[(u32, u32)]) -> Vec<(u32, u32)> {
    const NONE: u32 = u32::MAX;
    let mut best = vec![NONE; sc.n()];
    let offer = |best: &mut [u32], a: u32, b: u32| {
        let cur = best[a as usize];
        if cur == NONE || compare_distance(sc.pt(a), sc.pt(b), sc.pt(cur)) == Ordering::Less {
            best[a as usize] = b;
        }
    };
    for &(a, b) in edges {
        offer(&mut best, a, b);
        offer(&mut best, b, a);
    }
    // `b` is tied with a's best if it is the best, or exactly as close
    // (comparing a point with itself would send the filter to the exact
    // path for nothing).
    let tied = |a: u32, b: u32| {
        let c = best[a as usize];
        c == b || compare_distance(sc.pt(a), sc.pt(b), sc.pt(c)) == Ordering::Equal
    };
    edges
        .iter()
        .copied()
        .filter(|&(a, b)| tied(a, b) || tied(b, a))
        .collect()
}

/// All nearest neighbours of `a` (its Delaunay neighbours at the least
/// distance), into `out`.
pub(crate) fn nearest(m: &Rings, a: u32, out: &mut Vec<u32>) {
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
