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
//! # The float key and what it may decide
//! `key = fl(fl(dx²) + fl(dy²))` with `dx = fl(b.x - a.x)`, `dy = fl(b.y - a.y)`.
//! Every term is non-negative and passes through at most four roundings, so
//! `|key - |ab|²| ≤ γ₄ |ab|²` (`γ₄ = 4u/(1-4u)`, `u = 2⁻⁵³`) plus, near
//! the bottom of the range, the absolute error of subnormal results (at most
//! `2⁻¹⁰⁷⁴` per rounding). [`certainly_shorter`] compares two keys with the
//! wider margin `6u` per key plus `2⁻¹⁰⁷⁰`, which also absorbs the roundings
//! of the comparison itself: when it says `true`, the first segment is
//! EXACTLY shorter. When it cannot say, the caller asks the exact predicate
//! ([`compare_distance`] or [`compare_lengths`], filter + expansion
//! fallback). No decision rests on a float comparison that is not certified.

use crate::search::DiskSearch;
use crate::unionfind::UnionFind;
use crate::Graph;
use core::cmp::Ordering;
use lune_delaunay::{EdgeRef, Point, Triangulation};
use lune_predicates::{
    beta_circle_side, compare_distance, compare_lengths, diametral_side, lune_side, DiskSide,
};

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

/// Relative error margin of one key, `6u = 3·2⁻⁵²` (the bound is `γ₄ ≈ 4u`).
const KEY_REL_ERR: f64 = 3.0 * f64::EPSILON;
/// Absolute error margin of one key (subnormal roundings), `2⁻¹⁰⁷⁰`.
const KEY_ABS_ERR: f64 = f64::from_bits(16);

/// The squared length key `fl(fl(dx²) + fl(dy²))` of the segment `ab`.
#[inline]
pub(crate) fn key(a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    dx * dx + dy * dy
}

#[inline]
fn key_err(k: f64) -> f64 {
    KEY_REL_ERR * k + KEY_ABS_ERR
}

/// `true` only if the segment with key `k0` is EXACTLY shorter than the one
/// with key `k1` (see the module docs); `false` means "not certain".
#[inline]
pub(crate) fn certainly_shorter(k0: f64, k1: f64) -> bool {
    k1 - k0 > key_err(k0) + key_err(k1)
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

/// `c` is strictly outside the closed diametral disk of `ab` (or absent).
#[inline]
fn gabriel_side(pa: Point, pb: Point, c: Option<Point>) -> bool {
    c.is_none_or(|c| diametral_side(pa, pb, c) == DiskSide::Outside)
}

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
pub(crate) fn scan(t: &Triangulation, rng: RngTest) -> Scanned {
    let pts = t.points();
    // About 2/3 of the Delaunay edges are Gabriel for uniform points.
    let cap = t.num_edges() - t.num_edges() / 3 + 8;
    let mut edges: Vec<(u32, u32)> = Vec::with_capacity(cap);
    let mut keys = Vec::with_capacity(cap);
    let mut flags = Vec::with_capacity(cap);
    let mut search = (rng == RngTest::Complete).then(|| DiskSearch::new(pts.len()));
    let mut quads = t.edge_refs();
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
            if !(gabriel_side(pa, pb, c) && gabriel_side(pa, pb, d)) {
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
    pub(crate) fn graphs(&self, t: &Triangulation, select: &[Option<u8>]) -> Vec<Graph> {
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
        let is_vertex = is_vertex(t);
        out.into_iter()
            .map(|edges| Graph::from_sorted(is_vertex.clone(), edges))
            .collect()
    }
}

/// Per input index: `true` if it is a vertex (the first occurrence of its point).
pub(crate) fn is_vertex(t: &Triangulation) -> Vec<bool> {
    let mut is_vertex = vec![false; t.points().len()];
    for v in t.vertices() {
        is_vertex[v.index()] = true;
    }
    is_vertex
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

/// A sort record: the key's bits in the high 64 bits, the edge `(a, b)` in
/// the low 64 (the edge rides through the sort: no scattered look-up after).
#[inline]
pub(crate) fn record(k: f64, a: u32, b: u32) -> u128 {
    u128::from(k.to_bits()) << 64 | u128::from(a) << 32 | u128::from(b)
}

/// The records `rec` (see [`record`]) sorted by the EXACT length of their
/// edges, ties by `(a, b)`.
///
/// 1. LSD radix sort (11-bit digits, constant digits skipped) by the top 32
///    bits of the key's bit pattern (its `prefix`): keys are `≥ +0.0` (sums
///    of squares, never NaN in the domain), so their bit patterns order like
///    the values, and the prefix orders them up to equal prefixes.
/// 2. Cut the sequence into runs: a cut before position `i` when its prefix
///    differs from the previous one AND the largest key of the current run is
///    [`certainly_shorter`] than the smallest key with `i`'s prefix
///    (`prefix << 32`), which every later key reaches. So every edge of a run
///    is exactly shorter than every edge after it.
/// 3. Sort each run of two or more by (exact length, edge): the keys decide
///    when certain, [`compare_lengths`] otherwise.
pub(crate) fn length_order(pts: &[Point], mut rec: Vec<u128>) -> Vec<u128> {
    radix_sort_high(&mut rec);
    let prefix = |x: u128| (x >> 96) as u32;
    let edge = |x: u128| ((x >> 32) as u32, x as u32);
    let k = |x: u128| f64::from_bits((x >> 64) as u64);
    let exact = |x: &u128, y: &u128| {
        let (ki, kj) = (k(*x), k(*y));
        let by_length = if certainly_shorter(ki, kj) {
            Ordering::Less
        } else if certainly_shorter(kj, ki) {
            Ordering::Greater
        } else {
            let ((a, b), (c, d)) = (edge(*x), edge(*y));
            let p = |v: u32| pts[v as usize];
            compare_lengths(p(a), p(b), p(c), p(d))
        };
        by_length.then(edge(*x).cmp(&edge(*y)))
    };
    let mut start = 0;
    let mut run_max = f64::NEG_INFINITY;
    for i in 0..=rec.len() {
        let cut = i == rec.len()
            || (i > 0 && prefix(rec[i]) != prefix(rec[i - 1]) && {
                let floor = f64::from_bits(u64::from(prefix(rec[i])) << 32);
                certainly_shorter(run_max, floor)
            });
        if cut {
            if i - start > 1 {
                rec[start..i].sort_unstable_by(exact);
            }
            start = i;
            run_max = f64::NEG_INFINITY;
        }
        if i < rec.len() {
            run_max = run_max.max(k(rec[i]));
        }
    }
    rec
}

/// The edge `(a, b)` and key of a [`record`].
#[inline]
pub(crate) fn unpack(x: u128) -> (u32, u32, f64) {
    ((x >> 32) as u32, x as u32, f64::from_bits((x >> 64) as u64))
}

/// Stable LSD radix sort of `v` by its top 32 bits (three digits of 11, 11
/// and 10 bits; a digit shared by every entry costs only its histogram).
fn radix_sort_high(v: &mut Vec<u128>) {
    if v.len() < 64 {
        v.sort_by_key(|&x| x >> 96);
        return;
    }
    let mut tmp = vec![0u128; v.len()];
    for (shift, bits) in [(96u32, 11u32), (107, 11), (118, 10)] {
        let mask = (1u128 << bits) - 1;
        let digit = |x: u128| ((x >> shift) & mask) as usize;
        let mut count = vec![0usize; 1 << bits];
        for &x in v.iter() {
            count[digit(x)] += 1;
        }
        if count.contains(&v.len()) {
            continue;
        }
        let mut acc = 0;
        for c in count.iter_mut() {
            acc += *c;
            *c = acc - *c;
        }
        for &x in v.iter() {
            let d = digit(x);
            tmp[count[d]] = x;
            count[d] += 1;
        }
        core::mem::swap(v, &mut tmp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// The plain exact order: (compare_lengths, edge).
    fn plain(pts: &[Point], edges: &[(u32, u32)]) -> Vec<(u32, u32)> {
        let mut e = edges.to_vec();
        let q = |v: u32| pts[v as usize];
        e.sort_by(|&(a, b), &(c, d)| {
            compare_lengths(q(a), q(b), q(c), q(d)).then((a, b).cmp(&(c, d)))
        });
        e
    }

    fn order(pts: &[Point], edges: &[(u32, u32)]) -> Vec<(u32, u32)> {
        let rec = edges
            .iter()
            .map(|&(a, b)| record(key(pts[a as usize], pts[b as usize]), a, b))
            .collect();
        length_order(pts, rec)
            .into_iter()
            .map(|x| {
                let (a, b, _) = unpack(x);
                (a, b)
            })
            .collect()
    }

    /// Segments from point 0 to each other point.
    fn star(pts: &[Point]) -> Vec<(u32, u32)> {
        (1..pts.len() as u32).map(|j| (0, j)).collect()
    }

    #[test]
    fn length_order_with_exact_ties_and_one_ulp_near_ties() {
        // |o q| = 5 for (3,4), (5,0), (4,3), (0,5); one ulp above and below 5
        // along an axis; and far apart lengths. Many runs of 64+ entries
        // exercise the radix path.
        let o = p(0.0, 0.0);
        let up = f64::from_bits(5f64.to_bits() + 1);
        let down = f64::from_bits(5f64.to_bits() - 1);
        let mut pts = vec![o];
        for r in 0..40 {
            pts.extend([
                p(3.0, 4.0),
                p(5.0, 0.0),
                p(up, 0.0),
                p(0.0, down),
                p(4.0, 3.0),
                p(0.5 * r as f64, 1.0),
                p(1e-3 * r as f64, 2e-3),
            ]);
        }
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    #[test]
    fn length_order_near_a_big_offset() {
        // Lengths that differ only in the last bits of the key, at 2^30.
        let t = 2f64.powi(30);
        let mut pts = vec![p(t, t)];
        for i in 0..200u64 {
            let x = f64::from_bits((t + 5.0).to_bits() + (i % 7));
            pts.push(p(x, t));
            pts.push(p(t + 3.0, t + 4.0));
            pts.push(p(t, t + (i as f64) * 0.25));
        }
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    #[test]
    fn length_order_tiny_and_subnormal_lengths() {
        // Inside the degree-2 domain (coordinates multiples of 2^-537), so
        // the squares are exact even where they are subnormal (k² · 2^-1074).
        let g = 2f64.powi(-537);
        let mut pts = vec![p(0.0, 0.0)];
        for i in 0..100 {
            pts.push(p(g * (1 + i % 5) as f64, 0.0));
            pts.push(p(g * (i % 7) as f64, g * 3.0));
            pts.push(p(0.0, 2f64.powi(-430 - i)));
        }
        assert!(lune_predicates::domain::in_domain(&pts, 2));
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    proptest::proptest! {
        /// Grid points (exact ties), some moved by one ulp or by 2^-40 (near
        /// ties); every pair is an edge. Case count: `PROPTEST_CASES`.
        #[test]
        fn length_order_matches_the_plain_exact_sort(
            raw in proptest::collection::vec((0u8..8, 0u8..8, 0u8..3, 0u8..3), 2..40)
        ) {
            let nudge = |v: u8, how: u8| {
                let x = f64::from(v);
                match how {
                    1 if x != 0.0 => f64::from_bits(x.to_bits() + 1),
                    2 => x + 2f64.powi(-40),
                    _ => x,
                }
            };
            let pts: Vec<Point> = raw
                .iter()
                .map(|&(x, y, hx, hy)| p(nudge(x, hx), nudge(y, hy)))
                .collect();
            let mut edges = Vec::new();
            for i in 0..pts.len() as u32 {
                for j in i + 1..pts.len() as u32 {
                    edges.push((i, j));
                }
            }
            proptest::prop_assert_eq!(order(&pts, &edges), plain(&pts, &edges));
        }
    }

    #[test]
    fn certainly_shorter_is_never_wrong_on_exact_ties() {
        let o = p(0.0, 0.0);
        let (a, b) = (p(3.0, 4.0), p(5.0, 0.0));
        assert!(!certainly_shorter(key(o, a), key(o, b)));
        assert!(!certainly_shorter(key(o, b), key(o, a)));
        assert!(certainly_shorter(key(o, p(1.0, 0.0)), key(o, p(1.0, 1e-7))));
    }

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
