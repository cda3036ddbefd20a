//! NN-crust (Dey–Kumar 1999): nearest-neighbour edges plus half-neighbour edges.

use crate::engine::rings::Rings;
use crate::nng::nearest;
use crate::Graph;
use core::cmp::Ordering;
use lune_delaunay::Triangulation;
use lune_predicates::{angle_sign, compare_distance};

/// The NN-crust of the triangulation's points.
///
/// # Definition and ties
/// Every nearest-neighbour edge `pn` (all ties, as [`crate::nng`]), plus for
/// each `p` its half-neighbour edges: among the Delaunay edges `pq` with
/// `(q - p)·(n - p) < 0` (angle `qpn` strictly obtuse) for EVERY nearest
/// neighbour `n` of `p`, the shortest ones (all ties kept). A right angle
/// does not qualify. As in the paper, half-neighbours are sought among the
/// Delaunay edges (under cocircular ties, those of lune's triangulation).
///
/// # Complexity
/// O(n) after the triangulation.
///
/// # Exactness
/// Exact: [`compare_distance`], [`angle_sign`].
///
/// # References
/// T. K. Dey and P. Kumar, "A simple provable algorithm for curve
/// reconstruction", Proc. 10th ACM-SIAM SODA, 893–894, 1999.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(-2., 0.1), Point::new(5., 0.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// let g = lune_graphs::nn_crust(&t);
/// assert!(g.contains(0, 1) && g.contains(0, 2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn nn_crust(t: &Triangulation) -> Graph {
    let m = Rings::new(t);
    let mut edges = Vec::new();
    let mut nns = Vec::new();
    let mut half: Vec<u32> = Vec::new();
    for p in 0..m.n() as u32 {
        nearest(&m, p, &mut nns);
        edges.extend(nns.iter().map(|&q| (p.min(q), p.max(q))));
        let pp = m.pt(p);
        half.clear();
        for &q in m.neighbors(p) {
            let pq = m.pt(q);
            if !nns
                .iter()
                .all(|&n| angle_sign(pp, pq, m.pt(n)) == Ordering::Less)
            {
                continue;
            }
            match half.first() {
                None => half.push(q),
                Some(&c) => match compare_distance(pp, pq, m.pt(c)) {
                    Ordering::Less => {
                        half.clear();
                        half.push(q);
                    }
                    Ordering::Equal => half.push(q),
                    Ordering::Greater => {}
                },
            }
        }
        edges.extend(half.iter().map(|&q| (p.min(q), p.max(q))));
    }
    m.graph(edges)
}
