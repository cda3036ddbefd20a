//! The fast path of RNG, EMST and [`crate::proximity_graphs`]: one
//! sequential pass over the quad-edge's undirected edges, per-edge flags,
//! Kruskal (with the NNG in the same loop), and ONE counting sort of the
//! Gabriel edges from which Gabriel and RNG are read off.
//!
//! ```text
//!   scan          per Delaunay edge ab (storage order, spatially coherent),
//!                 in chunks: gather the apexes c, d (onext), then the
//!                 points, then test: Gabriel on c, d; key = fl(|ab|²);
//!                 Urquhart apex test; 60° certificate; complete search
//!   kruskal       radix order of the candidates' keys (the edge rides
//!                 along), exact fix-up of near ties, union–find; with the
//!                 NNG: the first tree edge at each vertex is a nearest
//!                 neighbour, every later candidate there is compared with it
//!   emit          counting sort by the smaller input index, once; Gabriel
//!                 and RNG are filtered copies of that sorted list
//! ```
//!
//! The RNG lies in the Gabriel graph, so the Gabriel edges (with a flag
//! byte) carry both: one sort serves them.
//!
//!
//! The float keys and the exact length order are in [`super::length`].

use super::length::{certainly_shorter, key, length_order, record, unpack};
use super::local::gabriel_edge;
use super::search::DiskSearch;
use crate::unionfind::UnionFind;
use crate::Graph;
use core::cmp::Ordering;
use lune_delaunay::{EdgeRef, Point, Triangulation};
use lune_predicates::{beta_circle_side, compare_distance, lune_side, DiskSide};

/// The edge is an RNG edge.
pub(crate) const RNG: u8 = 1;
/// No apex is strictly inside the open lune: not strictly longest in an
/// incident triangle (Urquhart), an EMST candidate.
pub(crate) const URQ: u8 = 8;

/// How much of the RNG test the scan runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RngTest {
    /// The Urquhart apex test only: the [`URQ`] flag (EMST candidates).
    Urquhart,
    /// The complete RNG test: [`URQ`] and [`RNG`].
    Complete,
}

/// A list of `(a, b)` input-index pairs.
pub(crate) type Edges = Vec<(u32, u32)>;

/// The Gabriel edges of a triangulation with their keys and flags.
pub(crate) struct Scanned {
    /// `(a, b)` input indices, in scan order (not `a < b`).
    pub(crate) edges: Vec<(u32, u32)>,
    /// `fl(|ab|²)` of each edge.
    pub(crate) keys: Vec<f64>,
    /// [`RNG`] and [`URQ`] bits of each edge.
    pub(crate) flags: Vec<u8>,
}

/// Kruskal reads the union–find nodes of the next `AHEAD` edges in one
/// tight loop before uniting them: the loads are independent, so they are
/// in flight together instead of one scattered miss after another.
const AHEAD: usize = 32;

/// Kruskal's forest: union–find (path halving, union by rank) whose node
/// also holds the vertex's first tree edge, so that the NNG test reads the
/// cache line `find` has just read.
///
/// The same union–find as [`crate::unionfind::UnionFind`] (which Kruskal
/// without the NNG uses), with the node widened; a `UnionFind` beside a
/// separate first-edge array costs a second scattered load per end.
struct Forest {
    node: Vec<Node>,
}

#[derive(Clone, Copy)]
struct Node {
    /// The parent, or for a root `ROOT + rank`.
    parent: u32,
    /// The other end of the vertex's first tree edge ([`NONE`]: none yet).
    nbr: u32,
    /// The key of that edge.
    key: f64,
}

/// Parent entries at or above this mark a root (indices are below `2^28`).
const ROOT: u32 = 1 << 31;
const NONE: u32 = u32::MAX;

impl Forest {
    fn new(n: usize) -> Self {
        let fresh = Node {
            parent: ROOT,
            nbr: NONE,
            key: f64::INFINITY,
        };
        Forest {
            node: vec![fresh; n],
        }
    }

    #[inline]
    fn find(&mut self, mut x: u32) -> u32 {
        loop {
            let p = self.node[x as usize].parent;
            if p >= ROOT {
                return x;
            }
            let g = self.node[p as usize].parent;
            if g >= ROOT {
                return p;
            }
            self.node[x as usize].parent = g;
            x = g;
        }
    }

    /// Join the sets of `a` and `b`; `false` if they were already one set.
    #[inline]
    fn union(&mut self, a: u32, b: u32) -> bool {
        let (mut ra, mut rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        let (ka, kb) = (self.node[ra as usize].parent, self.node[rb as usize].parent);
        if ka < kb {
            core::mem::swap(&mut ra, &mut rb);
        }
        self.node[rb as usize].parent = ra;
        if ka == kb {
            self.node[ra as usize].parent += 1;
        }
        true
    }

    /// For the candidate `ab` (key `k`) in Kruskal's order, `joined` if it
    /// just became a tree edge: is `b` a nearest neighbour of `a`? Records
    /// `ab` as `a`'s first tree edge if `a` has none (see
    /// [`Scanned::kruskal`]).
    #[inline]
    fn nearest(&mut self, pts: &[Point], a: u32, b: u32, k: f64, joined: bool) -> bool {
        let node = &mut self.node[a as usize];
        if node.nbr == NONE {
            debug_assert!(joined, "Kruskal: a vertex's first candidate joins it");
            node.nbr = b;
            node.key = k;
            return true;
        }
        let (cur, kc) = (node.nbr, node.key);
        !certainly_shorter(kc, k)
            && compare_distance(pts[a as usize], pts[b as usize], pts[cur as usize])
                == Ordering::Equal
    }
}

/// The open 60° certificate's `β₀`, slightly above `2/√3`, so that
/// `arcsin(1/β₀) < 60°` (see `docs/graphs.md`, "RNG").
pub(crate) const SIXTY_DEGREES_BETA: f64 = 1.154_71;

/// `c` is strictly inside the open lune of `ab`.
#[inline]
fn in_lune(pa: Point, pb: Point, c: Option<Point>) -> bool {
    c.is_some_and(|c| lune_side(pa, pb, c) == DiskSide::Inside)
}

/// The 60° certificate on the side of apex `c`: the open half-lune on that
/// side lies in the (empty) open circumdisk of `abc` when the angle `acb` is
/// at most 60°; a side without a triangle is outside the hull.
#[inline]
fn half_lune_covered(pa: Point, pb: Point, c: Option<Point>) -> bool {
    c.is_none_or(|c| beta_circle_side(pa, pb, c, SIXTY_DEGREES_BETA) != DiskSide::Inside)
}

/// No apex on this side (the outer face).
const NO_APEX: u32 = u32::MAX;

/// The apex of the triangle left of `e` ([`NO_APEX`] for the outer face):
/// for `e = a → b` with left face `abc`, `onext(e) = a → c`.
#[inline]
fn left_apex(t: &Triangulation, e: EdgeRef) -> u32 {
    match t.left_face(e) {
        Some(_) => t.dest(t.onext(e)).index() as u32,
        None => NO_APEX,
    }
}

/// Edges per chunk of the scan. The scan gathers the indices, then the
/// points, of a chunk in two tight loops before testing them: the loads of
/// many edges are then in flight at once (the quad-edge and the points are
/// read at scattered addresses, and one dependent load after another would
/// leave the scan waiting on memory).
const CHUNK: usize = 256;

/// One pass over the Delaunay edges: the Gabriel edges, their keys, and the
/// [`URQ`] and (per `rng`) [`RNG`] flags.
///
/// On [`Triangulation::threads`] threads when there are at least
/// [`PARALLEL_QUADS`] quads: the quads cut into that many consecutive
/// ranges, each scanned on its own thread (with its own search state), the
/// results chained in range order. Every edge's tests read the
/// triangulation only, so the result is the one-thread scan's, in the same
/// order.
pub(crate) fn scan(t: &Triangulation, rng: RngTest) -> Scanned {
    let mut parts = super::par::over_quads(t, |r| scan_quads(t, rng, r)).into_iter();
    let mut all = parts.next().unwrap_or(Scanned {
        edges: Vec::new(),
        keys: Vec::new(),
        flags: Vec::new(),
    });
    for p in parts {
        all.edges.extend(p.edges);
        all.keys.extend(p.keys);
        all.flags.extend(p.flags);
    }
    all
}

/// [`scan`] of the edges among the quads `quads`, on this thread.
fn scan_quads(t: &Triangulation, rng: RngTest, quads: core::ops::Range<usize>) -> Scanned {
    let pts = t.points();
    // About 2/3 of the Delaunay edges are Gabriel for uniform points.
    let share = quads.len() as f64 / t.num_quads().max(1) as f64;
    let edges_here = (t.num_edges() as f64 * share) as usize;
    let cap = edges_here - edges_here / 3 + 8;
    let mut edges: Vec<(u32, u32)> = Vec::with_capacity(cap);
    let mut keys = Vec::with_capacity(cap);
    let mut flags = Vec::with_capacity(cap);
    let mut search = (rng == RngTest::Complete).then(|| DiskSearch::new(pts.len()));
    let mut quads = t.edge_refs_in(quads);
    let mut ids: Vec<(EdgeRef, [u32; 4])> = Vec::with_capacity(CHUNK);
    let mut geo: Vec<[Point; 4]> = Vec::with_capacity(CHUNK);
    let pt = |i: u32| pts.get(i as usize).copied().unwrap_or(Point::new(0.0, 0.0));
    loop {
        ids.clear();
        ids.extend(quads.by_ref().take(CHUNK).map(|e| {
            let (a, b) = (t.org(e).index() as u32, t.dest(e).index() as u32);
            (e, [a, b, left_apex(t, e), left_apex(t, e.sym())])
        }));
        if ids.is_empty() {
            break;
        }
        geo.clear();
        geo.extend(ids.iter().map(|(_, v)| v.map(pt)));
        for (&(e, v), &[pa, pb, pc, pd]) in ids.iter().zip(&geo) {
            let c = (v[2] != NO_APEX).then_some(pc);
            let d = (v[3] != NO_APEX).then_some(pd);
            if !gabriel_edge(pa, pb, [c, d].into_iter().flatten()) {
                continue;
            }
            let mut f = 0;
            if !in_lune(pa, pb, c) && !in_lune(pa, pb, d) {
                f |= URQ;
                if let Some(s) = search.as_mut() {
                    let left = !half_lune_covered(pa, pb, c);
                    let right = !half_lune_covered(pa, pb, d);
                    if !(left || right) || !s.lune_has_site(t, e, left, right) {
                        f |= RNG;
                    }
                }
            }
            edges.push((v[0], v[1]));
            keys.push(key(pa, pb));
            flags.push(f);
        }
    }
    Scanned { edges, keys, flags }
}

impl Scanned {
    /// Kruskal over the edges flagged `candidates` ([`RNG`] or [`URQ`]: both
    /// hold every MST) in exact length order: the tree edges and, with
    /// `nng`, the NNG edges (all ties), for a triangulation with
    /// `num_vertices` distinct points.
    ///
    /// The NNG comes from the same loop. Every MST has, at each vertex `p`,
    /// an edge as short as `p`'s nearest-neighbour distance (otherwise adding
    /// `pn` and removing the tree edge at `p` on the cycle would give a
    /// shorter tree), and Kruskal meets the edges in non-decreasing exact
    /// length, so the FIRST tree edge at `p` reaches a nearest neighbour of
    /// `p`; every other candidate at `p` comes after it (a non-tree edge at
    /// `p` finds `p` already joined). So each candidate is, at each end, the
    /// first tree edge there or compared with it, and the vertex's forest
    /// node, already read by `find`, holds what the comparison needs. Every
    /// NNG edge is an RNG edge, hence a candidate.
    pub(crate) fn kruskal(
        &self,
        pts: &[Point],
        candidates: u8,
        num_vertices: usize,
        nng: bool,
    ) -> (Edges, Edges) {
        let rec: Vec<u128> = self
            .edges
            .iter()
            .zip(&self.keys)
            .zip(&self.flags)
            .filter(|(_, &f)| f & candidates != 0)
            .map(|((&(a, b), &k), _)| record(k, a, b))
            .collect();
        let order = length_order(pts, rec);
        let mut left = num_vertices.saturating_sub(1);
        let mut tree = Vec::with_capacity(left);
        let mut near = Vec::new();
        if !nng {
            // The tree alone: the plain union–find (4 bytes per vertex).
            let mut uf = UnionFind::new(pts.len());
            for chunk in order.chunks(AHEAD) {
                if left == 0 {
                    break;
                }
                let touch = chunk.iter().fold(0, |t, &x| {
                    let (a, b, _) = unpack(x);
                    t ^ uf.peek(a) ^ uf.peek(b)
                });
                core::hint::black_box(touch);
                for (a, b, _) in chunk.iter().map(|&x| unpack(x)) {
                    if left > 0 && uf.union(a, b) {
                        tree.push((a, b));
                        left -= 1;
                    }
                }
            }
            return (tree, near);
        }
        let mut forest = Forest::new(pts.len());
        for chunk in order.chunks(AHEAD) {
            let touch = chunk.iter().fold(0, |t, &x| {
                let (a, b, _) = unpack(x);
                t ^ forest.node[a as usize].parent ^ forest.node[b as usize].parent
            });
            core::hint::black_box(touch);
            for (a, b, k) in chunk.iter().map(|&x| unpack(x)) {
                let joined = left > 0 && forest.union(a, b);
                if joined {
                    tree.push((a, b));
                    left -= 1;
                }
                let tied_a = forest.nearest(pts, a, b, k, joined);
                let tied_b = forest.nearest(pts, b, a, k, joined);
                if tied_a || tied_b {
                    near.push((a, b));
                }
            }
        }
        (tree, near)
    }

    /// The one graph `select` names (see [`Scanned::graphs`]).
    pub(crate) fn graph(&self, t: &Triangulation, select: Option<u8>) -> Graph {
        let mut g = self.graphs(t, &[select]);
        g.pop().expect("one graph asked, one built")
    }

    /// The graphs `select` names (`None`: every Gabriel edge; `Some(bit)`:
    /// the edges with that flag), in one counting sort.
    ///
    /// On [`Triangulation::threads`] threads for large outputs
    /// ([`super::par::sort_by_smaller_end`]), else in one counting sort here.
    pub(crate) fn graphs(&self, t: &Triangulation, select: &[Option<u8>]) -> Vec<Graph> {
        if super::par::parallel_sort(t, self.edges.len()) {
            let sorted = super::par::sort_by_smaller_end(
                t.points().len(),
                t.threads().get(),
                &[&self.edges],
                &[&self.flags],
                select,
            );
            let is_vertex = super::par::is_vertex(t);
            return sorted
                .into_iter()
                .map(|edges| Graph::from_sorted(is_vertex.clone(), edges))
                .collect();
        }
        let keep = |f: u8, s: Option<u8>| s.is_none_or(|bit| f & bit != 0);
        let any = |f: u8| select.iter().any(|&s| keep(f, s));
        let mut out: Vec<Vec<(u32, u32)>> = select.iter().map(|_| Vec::new()).collect();
        sort_by_smaller_end(
            t.points().len(),
            self.edges
                .iter()
                .zip(&self.flags)
                .filter(|(_, &f)| any(f))
                .map(|(&e, &f)| (e, f)),
            |e, f| {
                for (o, &s) in out.iter_mut().zip(select) {
                    if keep(f, s) {
                        o.push(e);
                    }
                }
            },
        );
        let is_vertex = super::par::is_vertex(t);
        out.into_iter()
            .map(|edges| Graph::from_sorted(is_vertex.clone(), edges))
            .collect()
    }
}

/// Input indices fit in 28 bits ([`lune_delaunay::MAX_POINTS`] `< 2²⁸`): the
/// top four bits of a packed entry carry the flags.
const INDEX_BITS: u32 = 28;
const INDEX_MASK: u32 = (1 << INDEX_BITS) - 1;

/// Edges (any orientation, no repeats) with 4-bit flags, handed to `emit`
/// as `(i < j)` pairs in increasing order: a counting sort on the smaller
/// end, then a sort of each bucket (a handful of entries) by the larger end.
/// O(n + E).
pub(crate) fn sort_by_smaller_end(
    n: usize,
    edges: impl Iterator<Item = ((u32, u32), u8)> + Clone,
    mut emit: impl FnMut((u32, u32), u8),
) {
    // end[i] = start of bucket i + 1 after the prefix sums; it becomes the
    // end of bucket i after the scatter.
    let mut end = vec![0u32; n];
    let mut total = 0usize;
    for ((a, b), _) in edges.clone() {
        end[a.min(b) as usize] += 1;
        total += 1;
    }
    let mut acc = 0u32;
    for c in end.iter_mut() {
        acc += *c;
        *c = acc - *c;
    }
    let mut packed = vec![0u32; total];
    for ((a, b), f) in edges {
        let lo = a.min(b) as usize;
        debug_assert!(
            a.max(b) <= INDEX_MASK && f < 16,
            "packing: index < 2^28, 4 flag bits"
        );
        packed[end[lo] as usize] = a.max(b) | (u32::from(f) << INDEX_BITS);
        end[lo] += 1;
    }
    let mut start = 0usize;
    for (lo, &stop) in end.iter().enumerate() {
        let bucket = &mut packed[start..stop as usize];
        start = stop as usize;
        if bucket.len() > 1 {
            bucket.sort_unstable_by_key(|&x| x & INDEX_MASK);
        }
        for &x in bucket.iter() {
            emit((lo as u32, x & INDEX_MASK), (x >> INDEX_BITS) as u8);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_by_smaller_end_orders_and_keeps_flags() {
        let mut got = Vec::new();
        sort_by_smaller_end(
            5,
            [
                ((4, 0), 1u8),
                ((1, 3), 2),
                ((0, 2), 3),
                ((3, 0), 0),
                ((2, 1), 9),
            ]
            .into_iter(),
            |e, f| got.push((e, f)),
        );
        assert_eq!(
            got,
            vec![
                ((0, 2), 3),
                ((0, 3), 0),
                ((0, 4), 1),
                ((1, 2), 9),
                ((1, 3), 2)
            ]
        );
    }
}
