//! The relative neighbourhood graph (open lune), from the Delaunay
//! triangulation, with a complete witness search.

use crate::engine::chunked::{self, RngTest, RNG};
use crate::Graph;
use lune_delaunay::Triangulation;
#[cfg(doc)]
use lune_predicates::{compare_distance, lune_side};

/// The relative neighbourhood graph: `pq` is an edge iff no other point `r`
/// has `max(|pr|, |qr|) < |pq|`.
///
/// # Definition and ties
/// Toussaint's open lune: a point ON the lune's boundary (at distance exactly
/// `|pq|` from `p` or `q`) is not a witness. So `(0,0), (2,0), (0,2)` keeps
/// `(0,0)–(2,0)` (the third point is at distance exactly 2 from `(0,0)`),
/// and a square keeps its four sides.
///
/// # Algorithm
/// 1. Candidates: the Gabriel edges (RNG ⊆ Gabriel: a point in the closed
///    diametral disk, other than `p`, `q`, is strictly closer than `|pq|` to
///    both). Each is a Delaunay edge.
/// 2. Cheap rejection: the apex of an incident triangle in the open lune
///    (the Urquhart test: `pq` strictly longest in that triangle).
/// 3. The 60° certificate: if the apex angle of each incident triangle is
///    at most 60°, each open half-lune lies inside that triangle's open
///    circumdisk (empty), so the lune is empty: accept without a search.
/// 4. Complete search of each uncertified half-lune: a graph search from
///    its apex over the sites inside the open disk through `p` and `q`
///    whose centre is `0.2887·|pq|` from the midpoint on that side, which
///    contains the apex and the half-lune; the sites of an open disk that
///    contains a site are connected in the triangulation (greedy-routing
///    lemma; see `docs/graphs.md`, "RNG"), so every site of that disk is
///    reached. Stop at the first witness.
///
/// The common shortcut that looks for witnesses only among the Delaunay
/// neighbours of `p` and `q` is wrong (it misses witnesses two steps away).
///
/// # Complexity
/// O(n) predicates after the triangulation for uniformly distributed points
/// (a constant expected number of sites in each disk); worst case
/// O(Σ over candidates of the sites in those disks), i.e. O(n²).
///
/// # Exactness
/// Exact: [`compare_distance`], [`lune_side`], the Gabriel test, and the
/// 60° certificate ([`lune_predicates::beta_circle_side`]). The `f64` disk
/// test of the search only bounds where the search goes (it admits a
/// superset of the disk's sites) and decides nothing.
///
/// # Degenerate input
/// Duplicates merged; collinear input: every path edge is an RNG edge.
///
/// # References
/// G. T. Toussaint, Pattern Recognition 12(4):261–268, 1980;
/// J. W. Jaromczyk and G. T. Toussaint, Proc. IEEE 80(9):1502–1517, 1992.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// // (1, 1) is inside the lune of (0,0)–(2,0): that edge is not in the RNG.
/// let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// assert_eq!(lune_graphs::rng(&t).edges(), &[(0, 2), (1, 2)]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn rng(t: &Triangulation) -> Graph {
    chunked::scan(t, RngTest::Complete).graph(t, Some(RNG))
}
