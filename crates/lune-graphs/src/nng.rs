//! The nearest-neighbour graph, all ties kept.

use crate::engine::par::over_quads;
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

const NONE: u32 = u32::MAX;

/// A list of `(a, b)` input-index pairs.
type Edges = Vec<(u32, u32)>;

/// `b` becomes `a`'s best if `a` has none or `b` is exactly closer.
#[inline]
fn offer(sc: &Scan<'_>, best: &mut [u32], a: u32, b: u32) {
    let cur = best[a as usize];
    if cur == NONE || compare_distance(sc.pt(a), sc.pt(b), sc.pt(cur)) == Ordering::Less {
        best[a as usize] = b;
    }
}

/// The NNG edges, per consecutive range of quads (in range order; on the
/// triangulation's threads). Two passes: each range's edges with the
/// nearest neighbour of each vertex among them (per range, then merged:
/// the exactly nearest of the ranges' bests), then every edge tied with the
/// best at one of its ends (in exact arithmetic). Which of several tied
/// nearest neighbours is the best does not change the result (every tie is
/// kept), so neither does the number of ranges.
pub(crate) fn nng_edges(sc: &Scan<'_>) -> Vec<Vec<(u32, u32)>> {
    let n = sc.n();
    let (parts, mut bests): (Vec<Edges>, Vec<Vec<u32>>) = over_quads(sc.t, |r| {
        let mut edges = Vec::new();
        let mut best = vec![NONE; n];
        // The edges first, then the offers (as the one-pass version did:
        // the quad walk's loads and the points' loads do not queue behind
        // each other).
        sc.for_each_edge_in(r, |a, b, _| edges.push((a, b)));
        for &(a, b) in &edges {
            offer(sc, &mut best, a, b);
            offer(sc, &mut best, b, a);
        }
        (edges, best)
    })
    .into_iter()
    .unzip();
    let mut best = bests.swap_remove(0);
    for other in &bests {
        for (v, &b) in other.iter().enumerate() {
            if b != NONE {
                offer(sc, &mut best, v as u32, b);
            }
        }
    }
    drop(bests);
    // `b` is tied with a's best if it is the best, or exactly as close
    // (comparing a point with itself would send the filter to the exact
    // path for nothing).
    let best = &best;
    let tied = |a: u32, b: u32| {
        let c = best[a as usize];
        c == b || compare_distance(sc.pt(a), sc.pt(b), sc.pt(c)) == Ordering::Equal
    };
    lune_delaunay::parallel_map(parts, |edges| {
        edges
            .into_iter()
            .filter(|&(a, b)| tied(a, b) || tied(b, a))
            .collect()
    })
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
