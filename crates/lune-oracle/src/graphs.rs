//! Oracles: the neighbourhood graphs by their brute-force definitions.
//!
//! Every function here answers by the definition (every pair, every third
//! point), in exact integer arithmetic: the finite `f64` coordinates are
//! scaled by one common power of two into [`BigInt`]s (exact, since every
//! finite `f64` is an integer times a power of two), and every test is the
//! sign of a polynomial in those integers. No floating point decides anything.
//!
//! Conventions shared with `lune-graphs` (and `docs/cli-contract.md`):
//! - duplicates (IEEE-equal points, so `-0 == 0`) are merged first; the first
//!   occurrence stands for all and later copies appear in no edge;
//! - edges are `(i, j)` with `i < j` over *input* indices, sorted, no repeats.
//!
//! Costs: O(n³) for the skeletons, O(n²) for the NNG and the MST; meant for
//! n up to a few hundred.

use crate::predicates::{compare_sqrt_sum, decode, scale_all};
use core::cmp::Ordering;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// An edge over input indices, `i < j`.
pub type Edge = (u32, u32);

/// Exact integer images of a point set: the distinct points (first
/// occurrence), scaled by a common power of two.
#[derive(Clone, Debug)]
pub struct ExactPoints {
    /// Input index of each distinct point (increasing).
    pub index: Vec<usize>,
    /// Scaled integer coordinates of each distinct point.
    pub xy: Vec<(BigInt, BigInt)>,
}

impl ExactPoints {
    /// Merge duplicates (first occurrence stands) and scale exactly.
    pub fn new(points: &[[f64; 2]]) -> Self {
        let mut index = Vec::new();
        for (i, p) in points.iter().enumerate() {
            let dup = index
                .iter()
                .any(|&j: &usize| points[j][0] == p[0] && points[j][1] == p[1]);
            if !dup {
                index.push(i);
            }
        }
        let flat: Vec<f64> = index
            .iter()
            .flat_map(|&i| [points[i][0], points[i][1]])
            .collect();
        let scaled = scale_all(&flat);
        let xy = scaled
            .chunks(2)
            .map(|c| (c[0].clone(), c[1].clone()))
            .collect();
        ExactPoints { index, xy }
    }

    /// Number of distinct points.
    pub fn len(&self) -> usize {
        self.xy.len()
    }

    /// No points at all.
    pub fn is_empty(&self) -> bool {
        self.xy.is_empty()
    }

    /// `|a - b|²` (scaled).
    pub fn dist2(&self, a: usize, b: usize) -> BigInt {
        let dx = &self.xy[a].0 - &self.xy[b].0;
        let dy = &self.xy[a].1 - &self.xy[b].1;
        &dx * &dx + &dy * &dy
    }

    /// `(a - r) · (b - r)` (scaled).
    pub fn dot_at(&self, r: usize, a: usize, b: usize) -> BigInt {
        let ax = &self.xy[a].0 - &self.xy[r].0;
        let ay = &self.xy[a].1 - &self.xy[r].1;
        let bx = &self.xy[b].0 - &self.xy[r].0;
        let by = &self.xy[b].1 - &self.xy[r].1;
        ax * bx + ay * by
    }

    /// The input-index edge of distinct points `a`, `b`.
    pub fn edge(&self, a: usize, b: usize) -> Edge {
        let (i, j) = (self.index[a] as u32, self.index[b] as u32);
        (i.min(j), i.max(j))
    }
}

fn finish(mut edges: Vec<Edge>) -> Vec<Edge> {
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// Every pair `p, q` of distinct points such that no third point `r` passes
/// `witness(p, q, r)`.
fn by_witness(
    pts: &ExactPoints,
    mut witness: impl FnMut(&ExactPoints, usize, usize, usize) -> bool,
) -> Vec<Edge> {
    let n = pts.len();
    let mut out = Vec::new();
    for p in 0..n {
        for q in p + 1..n {
            if !(0..n).any(|r| r != p && r != q && witness(pts, p, q, r)) {
                out.push(pts.edge(p, q));
            }
        }
    }
    finish(out)
}

/// Gabriel graph: `pq` iff no other point lies in the CLOSED disk with
/// diameter `pq`, i.e. `(p - r)·(q - r) > 0` for every other `r`.
pub fn gabriel(points: &[[f64; 2]]) -> Vec<Edge> {
    let pts = ExactPoints::new(points);
    by_witness(&pts, |s, p, q, r| !s.dot_at(r, p, q).is_positive())
}

/// Relative neighbourhood graph: `pq` iff no other `r` has
/// `max(|pr|, |qr|) < |pq|` (open lune).
pub fn rng(points: &[[f64; 2]]) -> Vec<Edge> {
    let pts = ExactPoints::new(points);
    by_witness(&pts, |s, p, q, r| {
        let d = s.dist2(p, q);
        s.dist2(p, r) < d && s.dist2(q, r) < d
    })
}

/// `beta = num / 2^shift` exactly.
fn beta_fraction(beta: f64) -> (BigInt, usize) {
    assert!(
        beta.is_finite() && beta >= 1.0,
        "beta must be finite and >= 1"
    );
    let (m, e) = decode(beta);
    if e >= 0 {
        (m << (e as usize), 0)
    } else {
        (m, (-e) as usize)
    }
}

/// Lune-based beta-skeleton, `beta >= 1`, OPEN region (Kirkpatrick–Radke):
/// `r` is a witness iff `|r-p|² < beta (r-p)·(q-p)` and
/// `|r-q|² < beta (r-q)·(p-q)`.
pub fn beta_lune(points: &[[f64; 2]], beta: f64) -> Vec<Edge> {
    let (b, t) = beta_fraction(beta);
    let pts = ExactPoints::new(points);
    by_witness(&pts, |s, p, q, r| {
        // (r-p)·(q-p) = dot_at(p, r, q).
        let lhs1: BigInt = s.dist2(r, p) << t;
        let lhs2: BigInt = s.dist2(r, q) << t;
        lhs1 < &b * s.dot_at(p, r, q) && lhs2 < &b * s.dot_at(q, r, p)
    })
}

/// Circle-based beta-skeleton, `beta >= 1`, OPEN region: `r` is a witness
/// iff the angle `prq` exceeds `arcsin(1/beta)`, i.e. with
/// `D = (p-r)·(q-r)`: `D < 0`, or `beta² D² < (beta² - 1) |pr|² |qr|²`.
pub fn beta_circle(points: &[[f64; 2]], beta: f64) -> Vec<Edge> {
    let (b, t) = beta_fraction(beta);
    let b2 = &b * &b;
    let four_t = BigInt::from(1) << (2 * t);
    let pts = ExactPoints::new(points);
    by_witness(&pts, |s, p, q, r| {
        let d = s.dot_at(r, p, q);
        if d.is_negative() {
            return true;
        }
        &b2 * &d * &d < (&b2 - &four_t) * s.dist2(p, r) * s.dist2(q, r)
    })
}

/// Nearest-neighbour graph: `pq` iff `q` is a nearest neighbour of `p` or
/// `p` of `q`, all ties kept.
pub fn nng(points: &[[f64; 2]]) -> Vec<Edge> {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    let mut out = Vec::new();
    for p in 0..n {
        let d: Vec<Option<BigInt>> = (0..n).map(|q| (q != p).then(|| pts.dist2(p, q))).collect();
        if let Some(min) = d.iter().flatten().min() {
            for (q, dq) in d.iter().enumerate() {
                if dq.as_ref() == Some(min) {
                    out.push(pts.edge(p, q));
                }
            }
        }
    }
    finish(out)
}

/// Sphere-of-influence graph (Toussaint): with `r_p` the distance from `p`
/// to its nearest other distinct point, `pq` iff `|pq| ≤ r_p + r_q` (closed:
/// ties kept). Nearest-neighbour distances and every pair by brute force,
/// the comparison by [`compare_sqrt_sum`] on exact squared lengths. O(n²).
pub fn sig(points: &[[f64; 2]]) -> Vec<Edge> {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    let r2: Vec<Option<BigInt>> = (0..n)
        .map(|p| (0..n).filter(|&q| q != p).map(|q| pts.dist2(p, q)).min())
        .collect();
    let mut out = Vec::new();
    for p in 0..n {
        for q in p + 1..n {
            let (Some(rp), Some(rq)) = (&r2[p], &r2[q]) else {
                continue;
            };
            if compare_sqrt_sum(&pts.dist2(p, q), rp, rq) != Ordering::Greater {
                out.push(pts.edge(p, q));
            }
        }
    }
    finish(out)
}

/// The sorted multiset of squared edge lengths of a Euclidean minimum
/// spanning tree (Prim over all pairs, exact). Every MST of the distinct
/// points has this multiset, so it certifies any claimed EMST. The lengths
/// are in the oracle's common scale; compare with [`squared_lengths`].
pub fn mst_squared_lengths(points: &[[f64; 2]]) -> Vec<BigInt> {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    if n == 0 {
        return Vec::new();
    }
    let mut in_tree = vec![false; n];
    let mut best: Vec<Option<BigInt>> = vec![None; n];
    in_tree[0] = true;
    for (q, b) in best.iter_mut().enumerate().skip(1) {
        *b = Some(pts.dist2(0, q));
    }
    let mut out = Vec::with_capacity(n - 1);
    for _ in 1..n {
        let (v, _) = (0..n)
            .filter(|&v| !in_tree[v])
            .map(|v| (v, best[v].clone().expect("finite")))
            .min_by(|a, b| a.1.cmp(&b.1))
            .expect("a vertex left");
        out.push(best[v].take().expect("finite"));
        in_tree[v] = true;
        for w in 0..n {
            if !in_tree[w] {
                let d = pts.dist2(v, w);
                if best[w].as_ref().is_none_or(|b| d < *b) {
                    best[w] = Some(d);
                }
            }
        }
    }
    out.sort();
    out
}

/// The sorted squared lengths of `edges` (input indices) in the same exact
/// scale as [`mst_squared_lengths`] of the same `points`.
pub fn squared_lengths(points: &[[f64; 2]], edges: &[Edge]) -> Vec<BigInt> {
    let pts = ExactPoints::new(points);
    let pos = |i: u32| {
        pts.index
            .binary_search(&(i as usize))
            .expect("edge endpoint is not a distinct point")
    };
    let mut out: Vec<BigInt> = edges
        .iter()
        .map(|&(i, j)| pts.dist2(pos(i), pos(j)))
        .collect();
    out.sort();
    out
}

/// Is `edges` a spanning tree of the distinct points (n-1 edges, acyclic,
/// over distinct points only)?
pub fn is_spanning_tree(points: &[[f64; 2]], edges: &[Edge]) -> bool {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    if edges.len() + 1 != n.max(1) {
        return false;
    }
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for &(i, j) in edges {
        let (Ok(a), Ok(b)) = (
            pts.index.binary_search(&(i as usize)),
            pts.index.binary_search(&(j as usize)),
        ) else {
            return false;
        };
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        if ra == rb {
            return false;
        }
        parent[ra] = rb;
    }
    true
}

/// A fraction `num / den` with `den > 0`.
#[derive(Clone, Debug)]
struct Frac {
    num: BigInt,
    den: BigInt,
}

impl Frac {
    fn new(num: BigInt, den: BigInt) -> Self {
        if den.is_negative() {
            Frac {
                num: -num,
                den: -den,
            }
        } else {
            Frac { num, den }
        }
    }
    fn cmp(&self, o: &Frac) -> Ordering {
        (&self.num * &o.den).cmp(&(&o.num * &self.den))
    }
}

/// Is there a circle through `p` and `q` with no point strictly inside
/// (`strict = false`), or with no other point inside or on it
/// (`strict = true`)?
///
/// Centres are `c(t) = m + t n`, `m` the midpoint, `n ⟂ q - p`. For each
/// other point `r`, "`r` not strictly inside" is the linear condition
/// `A_r - t B_r >= 0` with `A_r = |2r-p-q|² - |p-q|²` and
/// `B_r = 8 n·(r-p)` (both scaled by 4); the pair is an edge iff the
/// intersection of these half-lines is non-empty.
fn empty_circle_exists(pts: &ExactPoints, p: usize, q: usize, strict: bool) -> bool {
    let (px, py) = &pts.xy[p];
    let (qx, qy) = &pts.xy[q];
    let nx = -(qy - py);
    let ny = qx - px;
    let mut lo: Option<Frac> = None;
    let mut hi: Option<Frac> = None;
    let pq2 = pts.dist2(p, q);
    for r in 0..pts.len() {
        if r == p || r == q {
            continue;
        }
        let (rx, ry) = &pts.xy[r];
        let ux = BigInt::from(2) * rx - px - qx;
        let uy = BigInt::from(2) * ry - py - qy;
        let a = &ux * &ux + &uy * &uy - &pq2;
        let b = BigInt::from(8) * (&nx * (rx - px) + &ny * (ry - py));
        if b.is_zero() {
            // r on the line pq: every centre sees the same side.
            let ok = if strict {
                a.is_positive()
            } else {
                !a.is_negative()
            };
            if !ok {
                return false;
            }
            continue;
        }
        let f = Frac::new(a, b.clone());
        if b.is_positive() {
            // t <= A/B
            if hi.as_ref().is_none_or(|h| f.cmp(h) == Ordering::Less) {
                hi = Some(f);
            }
        } else if lo.as_ref().is_none_or(|l| f.cmp(l) == Ordering::Greater) {
            // t >= A/B
            lo = Some(f);
        }
    }
    match (lo, hi) {
        (Some(l), Some(h)) => {
            let c = l.cmp(&h);
            if strict {
                c == Ordering::Less
            } else {
                c != Ordering::Greater
            }
        }
        _ => true,
    }
}

/// Bounds on the edge set of every Delaunay triangulation of `points`:
/// `(strong, weak)`. `strong`: pairs with a circle through them that has no
/// other point inside or on it (in every Delaunay triangulation). `weak`:
/// pairs with a circle through them that has no point strictly inside (the
/// Delaunay graph with all chords of cocircular cells). Any Delaunay
/// triangulation's edge set `E` satisfies `strong ⊆ E ⊆ weak`; for points
/// with no four cocircular and no three collinear on a circle-free line,
/// `strong == weak`. O(n³).
pub fn delaunay_edge_bounds(points: &[[f64; 2]]) -> (Vec<Edge>, Vec<Edge>) {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    let (mut strong, mut weak) = (Vec::new(), Vec::new());
    for p in 0..n {
        for q in p + 1..n {
            if empty_circle_exists(&pts, p, q, false) {
                weak.push(pts.edge(p, q));
                if empty_circle_exists(&pts, p, q, true) {
                    strong.push(pts.edge(p, q));
                }
            }
        }
    }
    (finish(strong), finish(weak))
}

/// Bounds `(strong, weak)` on the crust (Amenta–Bern–Eppstein 1998) of
/// `samples` with the given Voronoi vertices: the Delaunay edge bounds of
/// `samples ∪ voronoi` restricted to sample–sample pairs. Indices are
/// sample input indices. A Voronoi vertex equal to a sample is merged into
/// the sample (samples come first).
pub fn crust_bounds(samples: &[[f64; 2]], voronoi: &[[f64; 2]]) -> (Vec<Edge>, Vec<Edge>) {
    let mut all = samples.to_vec();
    all.extend_from_slice(voronoi);
    let n = samples.len() as u32;
    let (s, w) = delaunay_edge_bounds(&all);
    let keep = |e: &Vec<Edge>| e.iter().copied().filter(|&(_, j)| j < n).collect();
    (keep(&s), keep(&w))
}

/// Urquhart graph of a given triangulation: its edges minus every edge that
/// is STRICTLY longer than the two other edges of one of its triangles.
/// `triangles` and `edges` over input indices (as a triangulation gives
/// them).
pub fn urquhart(points: &[[f64; 2]], edges: &[Edge], triangles: &[[u32; 3]]) -> Vec<Edge> {
    let all: Vec<usize> = (0..points.len()).collect();
    let flat: Vec<f64> = all.iter().flat_map(|&i| points[i]).collect();
    let s = scale_all(&flat);
    let d2 = |a: u32, b: u32| {
        let (a, b) = (a as usize, b as usize);
        let dx = &s[2 * a] - &s[2 * b];
        let dy = &s[2 * a + 1] - &s[2 * b + 1];
        &dx * &dx + &dy * &dy
    };
    let mut removed = Vec::new();
    for t in triangles {
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let l = d2(a, b);
            if l > d2(b, c) && l > d2(c, a) {
                removed.push((a.min(b), a.max(b)));
            }
        }
    }
    removed.sort_unstable();
    finish(
        edges
            .iter()
            .copied()
            .filter(|e| removed.binary_search(e).is_err())
            .collect(),
    )
}

/// NN-crust (Dey–Kumar 1999) over a given Delaunay edge set: every
/// nearest-neighbour edge (all ties, over all points), plus for each `p` the
/// half-neighbour edges: among the Delaunay edges `pq` with
/// `(q - p)·(n - p) < 0` for EVERY nearest neighbour `n` of `p`, the
/// shortest ones (all ties).
pub fn nn_crust(points: &[[f64; 2]], delaunay_edges: &[Edge]) -> Vec<Edge> {
    let pts = ExactPoints::new(points);
    let n = pts.len();
    let pos = |i: u32| pts.index.binary_search(&(i as usize)).expect("distinct");
    let mut adj = vec![Vec::new(); n];
    for &(i, j) in delaunay_edges {
        let (a, b) = (pos(i), pos(j));
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut out = nng(points);
    for (p, adj_p) in adj.iter().enumerate() {
        let d: Vec<Option<BigInt>> = (0..n).map(|q| (q != p).then(|| pts.dist2(p, q))).collect();
        let Some(min) = d.iter().flatten().min().cloned() else {
            continue;
        };
        let nns: Vec<usize> = (0..n).filter(|&q| d[q].as_ref() == Some(&min)).collect();
        let cands: Vec<usize> = adj_p
            .iter()
            .copied()
            .filter(|&q| nns.iter().all(|&m| pts.dot_at(p, q, m).is_negative()))
            .collect();
        if let Some(best) = cands.iter().map(|&q| pts.dist2(p, q)).min() {
            for &q in &cands {
                if pts.dist2(p, q) == best {
                    out.push(pts.edge(p, q));
                }
            }
        }
    }
    finish(out)
}

/// Conservative crust (Dey–Mehlhorn–Ramos 1999), lune's reading: the
/// Gabriel edges `pq` whose closed diametral disk contains no Voronoi
/// vertex, i.e. `(p - v)·(q - v) > 0` for every given Voronoi vertex `v`.
/// The Voronoi vertices are given (they are inexact constructions in
/// `lune-delaunay`); the test on them is exact.
pub fn conservative_crust(points: &[[f64; 2]], voronoi: &[[f64; 2]]) -> Vec<Edge> {
    let ns = points.len();
    let mut all = points.to_vec();
    all.extend_from_slice(voronoi);
    // Scale samples and Voronoi vertices together, without merging them.
    let flat: Vec<f64> = all.iter().flat_map(|p| *p).collect();
    let s = scale_all(&flat);
    let at = |i: usize| (&s[2 * i], &s[2 * i + 1]);
    let outside = |p: usize, q: usize, v: usize| {
        let ((px, py), (qx, qy), (vx, vy)) = (at(p), at(q), at(v));
        ((px - vx) * (qx - vx) + (py - vy) * (qy - vy)).is_positive()
    };
    gabriel(points)
        .into_iter()
        .filter(|&(i, j)| (ns..all.len()).all(|v| outside(i as usize, j as usize, v)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_gabriel_and_open_disk_gabriel() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(gabriel(&sq), vec![(0, 1), (0, 3), (1, 2), (2, 3)]);
        // Open disk: the diagonals' disks have the other two points on the circle.
        assert_eq!(
            beta_lune(&sq, 1.0),
            vec![(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
        );
        assert_eq!(beta_circle(&sq, 1.0), beta_lune(&sq, 1.0));
        assert_eq!(rng(&sq), gabriel(&sq));
        assert_eq!(beta_lune(&sq, 2.0), rng(&sq));
        assert_eq!(nng(&sq), gabriel(&sq));
        let (s, w) = delaunay_edge_bounds(&sq);
        assert_eq!(s, gabriel(&sq));
        assert_eq!(w.len(), 6);
    }

    #[test]
    fn lune_boundary_point_is_no_witness() {
        // (1, y) with |pr| = |pq| = 2 would need y = sqrt(3); use a point
        // exactly at distance |pq| from p instead: r = (0, 2) is on the
        // boundary circle of p; and r = (1, 1) is inside.
        let pts = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]];
        // |p r| = 2 = |pq|, |q r| = sqrt 8 > 2: r is not in the lune, pq stays.
        assert!(rng(&pts).contains(&(0, 1)));
        let pts = [[0.0, 0.0], [2.0, 0.0], [1.0, 1.0]];
        assert!(!rng(&pts).contains(&(0, 1)));
        // (1,1) is on the diametral circle of (0,0),(2,0): not Gabriel (closed).
        assert!(!gabriel(&pts).contains(&(0, 1)));
        assert!(beta_lune(&pts, 1.0).contains(&(0, 1)));
    }

    #[test]
    fn duplicates_are_merged_first_occurrence() {
        let pts = [[0.0, 0.0], [1.0, 0.0], [-0.0, 0.0], [1.0, 0.0]];
        assert_eq!(gabriel(&pts), vec![(0, 1)]);
        assert_eq!(nng(&pts), vec![(0, 1)]);
        assert_eq!(mst_squared_lengths(&pts).len(), 1);
        assert!(is_spanning_tree(&pts, &[(0, 1)]));
        assert!(!is_spanning_tree(&pts, &[(0, 3)]));
    }

    #[test]
    fn sig_of_a_rhombus_has_both_diagonals() {
        // r = √5 at (0,0), (4,0); r = 2 at (2,±1): 4 ≤ 2√5 and 2 ≤ 4, no side
        // (√5 ≤ √5 + 2 holds: every side too).
        let pts = [[0.0, 0.0], [4.0, 0.0], [2.0, 1.0], [2.0, -1.0]];
        assert_eq!(
            sig(&pts),
            vec![(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
        );
        // Collinear 0, 1, 3: |03| = 3 = r_0 + r_3 = 1 + 2, a tie, kept.
        assert_eq!(
            sig(&[[0.0, 0.0], [3.0, 0.0], [1.0, 0.0]]),
            vec![(0, 1), (0, 2), (1, 2)]
        );
        // (Collinear, the middle point is the nearest neighbour of both
        // ends, so |03| = r_0 + r_3 always.) Off the line: two separate pairs.
        assert_eq!(
            sig(&[[0.0, 0.0], [3.0, 0.0], [1.0, 0.0], [3.0, 0.5]]),
            vec![(0, 2), (1, 3)]
        );
        assert!(sig(&[[1.0, 1.0], [1.0, 1.0]]).is_empty());
        assert!(sig(&[]).is_empty());
    }

    #[test]
    fn compare_sqrt_sum_cases() {
        let c = |x: i64, y: i64, z: i64| {
            compare_sqrt_sum(&BigInt::from(x), &BigInt::from(y), &BigInt::from(z))
        };
        assert_eq!(c(64, 25, 9), Ordering::Equal);
        assert_eq!(c(65, 25, 9), Ordering::Greater);
        assert_eq!(c(63, 25, 9), Ordering::Less);
        assert_eq!(c(25, 25, 0), Ordering::Equal);
        assert_eq!(c(25, 25, 1), Ordering::Less);
        assert_eq!(c(4, 9, 0), Ordering::Less);
        assert_eq!(c(0, 0, 0), Ordering::Equal);
        assert_eq!(c(2, 1, 1), Ordering::Less);
        assert_eq!(c(5, 1, 1), Ordering::Greater);
    }

    #[test]
    fn collinear_delaunay_bounds_are_the_path() {
        let pts = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [3.0, 0.0]];
        let (s, w) = delaunay_edge_bounds(&pts);
        assert_eq!(s, vec![(0, 2), (1, 2), (1, 3)]);
        assert_eq!(s, w);
    }

    #[test]
    fn tiny_and_huge_coordinates_scale_exactly() {
        let pts = [[1e-300, 0.0], [0.0, 1e300], [5e-324, 5e-324]];
        let e = ExactPoints::new(&pts);
        assert_eq!(e.len(), 3);
        assert!(e.dist2(0, 2) < e.dist2(0, 1));
    }
}
