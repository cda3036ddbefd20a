//! The four proximity graphs of the hierarchy, in one chunked scan of the triangulation.

use crate::engine::chunked::{self, RngTest, RNG};
use crate::Graph;
use lune_delaunay::Triangulation;

/// NNG, EMST, RNG and Gabriel graphs of one triangulation.
///
/// The Delaunay graph, the top of the chain, is not built here (it is
/// [`crate::delaunay`], a copy of the triangulation's edges).
#[derive(Clone, Debug, PartialEq)]
pub struct ProximityGraphs {
    /// [`crate::nng`].
    pub nng: Graph,
    /// [`crate::emst`].
    pub emst: Graph,
    /// [`crate::rng`].
    pub rng: Graph,
    /// [`crate::gabriel`].
    pub gabriel: Graph,
}

/// The chain NNG ⊆ EMST ⊆ RNG ⊆ Gabriel, computed together.
///
/// Identical results to the four separate functions (the EMST too: both
/// run Kruskal in the same total order, exact length then the edge, which
/// has one minimum spanning tree, inside the RNG), less work:
/// 1. one sequential pass over the quad-edge's edges: the Gabriel test on
///    the two apexes; for each Gabriel edge its rounded squared length
///    (the key), the Urquhart apex test, the 60° certificate, and the
///    complete lune search only where neither decides;
/// 2. Kruskal on the RNG edges (every MST lies in the RNG), in exact length
///    order from a radix sort of the keys with an exact fix-up of near ties;
///    in the same loop the NNG: the first tree edge at a vertex reaches a
///    nearest neighbour, every later candidate there is compared with it
///    (all ties kept; `docs/graphs.md`, "NNG");
/// 3. one counting sort of the Gabriel edges by their smaller end: Gabriel
///    and RNG are filtered copies of that one sorted list; the EMST and the
///    NNG get their own counting sorts.
///
/// # Complexity
/// O(n) after the triangulation for uniform points (a constant expected
/// number of sites in each lune search; radix and counting sorts); worst
/// case O(n²) searches, as [`crate::rng`].
///
/// # Exactness
/// Every decision is an exact predicate, or a float comparison of keys
/// certified by its error bound (`docs/graphs.md`, "The float key").
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.), Point::new(1., -3.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// let g = lune_graphs::proximity_graphs(&t);
/// assert_eq!(g.rng, lune_graphs::rng(&t));
/// assert!(g.emst.is_subgraph_of(&g.rng) && g.rng.is_subgraph_of(&g.gabriel));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn proximity_graphs(t: &Triangulation) -> ProximityGraphs {
    let pts = t.points();
    let sc = chunked::scan(t, RngTest::Complete);
    let (tree, near) = sc.kruskal(pts, RNG, t.num_vertices(), true);
    let mut g = sc.graphs(t, &[None, Some(RNG)]).into_iter();
    let mut next = || g.next().expect("two graphs asked, two built");
    let (gabriel, rng) = (next(), next());
    let emst = crate::engine::par::graph(t, vec![tree]);
    let nng = crate::engine::par::graph(t, vec![near]);
    ProximityGraphs {
        nng,
        emst,
        rng,
        gabriel,
    }
}
