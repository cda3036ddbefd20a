//! Beta-skeletons for `beta >= 1`: lune-based and circle-based, open regions.

use crate::engine::local::gabriel_edge;
use crate::engine::rings::Rings;
use crate::engine::search::DiskSearch;
use crate::unionfind::UnionFind;
use crate::{Graph, GraphError};
use core::cmp::Ordering;
use lune_delaunay::Triangulation;
use lune_predicates::{
    beta_circle_side, beta_lune_side, compare_distance, compare_lengths, diametral_side, in_circle,
    CircleSide, DiskSide, Point,
};
use std::collections::HashMap;

/// The lune-based beta-skeleton (Kirkpatrick–Radke), `beta >= 1`, open region.
///
/// # Definition and ties
/// `pq` is an edge iff no other point lies in the OPEN intersection of the
/// two disks of radius `beta·|pq|/2` centred at `(1-beta/2)p + (beta/2)q` and
/// `(beta/2)p + (1-beta/2)q`; equivalently no `r` with
/// `|r-p|² < beta (r-p)·(q-p)` and `|r-q|² < beta (r-q)·(p-q)`. A point on
/// the region's boundary is no witness. `beta = 2` is the RNG; `beta = 1` is
/// the open-disk Gabriel graph, which on cocircular input keeps chords that
/// are not Delaunay edges of the chosen triangulation (both diagonals of a
/// square); it is then not planar.
///
/// # Algorithm
/// `beta > 1`: the region contains the closed diametral disk minus `p`, `q`,
/// so every edge is Gabriel (a Delaunay edge); candidates are the Gabriel
/// edges, the apexes of their triangles reject cheaply, and the complete
/// disk search (crate docs) runs over `B(p, R)`: `R = |pq|` for
/// `beta <= 2` (the region lies in the RNG lune, as the region grows with
/// beta), and `R = 2^k |pq|` with `4^k >= beta` for `beta > 2` (the region
/// lies in the slab over `pq` and in the first disk, so `|r-p|² < beta·|pq|²`).
/// `beta = 1`: the Delaunay edges whose apexes are not strictly inside the
/// diametral disk, plus the diameters of cocircular Delaunay cells (see
/// `docs/graphs.md` for the proof).
///
/// # Errors
/// [`GraphError::InvalidBeta`] for `beta < 1`, NaN, or above
/// [`MAX_BETA`](lune_predicates::domain::MAX_BETA) `= 2^64` (where the
/// beta predicates stop being proven exact).
///
/// # Complexity
/// O(n) expected after the triangulation for uniform points with bounded
/// beta (the search disk holds O(beta) sites); O(n²) worst case.
///
/// # Exactness
/// Exact: [`beta_lune_side`], [`compare_distance`], [`compare_lengths`]
/// (on points scaled by a power of two, which is exact).
///
/// # References
/// D. G. Kirkpatrick and J. D. Radke, "A framework for computational
/// morphology", Computational Geometry (G. Toussaint, ed.), 217–248, 1985.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let sq = [Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 1.), Point::new(0., 1.)];
/// let t = triangulate(&sq, Algorithm::default())?;
/// assert_eq!(lune_graphs::beta_skeleton(&t, 1.0)?.len(), 6);
/// assert_eq!(lune_graphs::beta_skeleton(&t, 1.5)?.len(), 4);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn beta_skeleton(t: &Triangulation, beta: f64) -> Result<Graph, GraphError> {
    check_beta(beta)?;
    let m = Rings::new(t);
    if beta == 1.0 {
        return Ok(m.graph(open_gabriel_edges(&m)));
    }
    let k = if beta <= 2.0 { 0 } else { least_k(beta, 4.0) };
    skeleton_by_search(&m, k, |p, q, r| {
        beta_lune_side(p, q, r, beta) == DiskSide::Inside
    })
}

/// The circle-based beta-skeleton, `beta >= 1`, open region.
///
/// # Definition and ties
/// `pq` is an edge iff no other point lies in the OPEN union of the two disks
/// of radius `beta·|pq|/2` whose boundaries pass through `p` and `q`, i.e. no
/// `r` with angle `prq > arcsin(1/beta)`. `beta = 1` is the open-disk Gabriel
/// graph (as for [`beta_skeleton`]).
///
/// # Algorithm
/// `beta > 1`: every edge is Gabriel (the region contains every `r` with
/// angle `prq >= 90°`), the region lies in `B(p, beta·|pq|)` (each disk has
/// `p` on its circle and diameter `beta·|pq|`), so the complete disk search
/// runs over `B(p, 2^k |pq|)` with `2^k >= beta`.
///
/// # Errors, complexity, exactness
/// As [`beta_skeleton`], with [`beta_circle_side`].
///
/// # References
/// Kirkpatrick and Radke 1985; N. Amenta, M. Bern and D. Eppstein, Graphical
/// Models and Image Processing 60(2):125–135, 1998 (circle-based, beta = 1.7
/// for curve reconstruction).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(8., 0.), Point::new(4., 7.9)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// // (4, 7.9) sees (0,0)–(8,0) under an angle above arcsin(1/1.25).
/// assert!(!lune_graphs::beta_circle_skeleton(&t, 1.25)?.contains(0, 1));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn beta_circle_skeleton(t: &Triangulation, beta: f64) -> Result<Graph, GraphError> {
    check_beta(beta)?;
    let m = Rings::new(t);
    if beta == 1.0 {
        return Ok(m.graph(open_gabriel_edges(&m)));
    }
    let k = least_k(beta, 2.0);
    skeleton_by_search(&m, k, |p, q, r| {
        beta_circle_side(p, q, r, beta) == DiskSide::Inside
    })
}

fn check_beta(beta: f64) -> Result<(), GraphError> {
    if (1.0..=lune_predicates::domain::MAX_BETA).contains(&beta) {
        Ok(())
    } else {
        Err(GraphError::InvalidBeta(beta))
    }
}

/// The least `k` with `base^k >= x` (base 2 or 4, exact in `f64`).
fn least_k(x: f64, base: f64) -> u32 {
    let mut k = 0;
    let mut p = 1.0f64;
    while p < x {
        p *= base;
        k += 1;
    }
    k
}

/// Gabriel candidates, apex rejection, then the complete search over
/// `B(a, 2^k |ab|)`. `inside(p, q, r)` is the region test.
fn skeleton_by_search(
    m: &Rings,
    k: u32,
    inside: impl Fn(Point, Point, Point) -> bool,
) -> Result<Graph, GraphError> {
    // Scaling by 2^k (k <= 64 as beta <= MAX_BETA = 2^64) is exact and keeps
    // the triangulation's coordinates (|x| <= 2^150) far inside the degree-2
    // domain of compare_lengths (|x| < 2^492); the finest bit is unchanged.
    let scale = (2.0f64).powi(k as i32);
    let mut search = DiskSearch::new(m.n());
    let mut edges = Vec::new();
    m.for_each_edge(|a, b, s| {
        if !gabriel_edge(m.pt(a), m.pt(b), m.apex_points(a, s)) {
            return;
        }
        let (pa, pb) = (m.pt(a), m.pt(b));
        if m.opposite(a, s)
            .into_iter()
            .flatten()
            .any(|c| inside(pa, pb, m.pt(c)))
        {
            return;
        }
        let (sa, sb) = (
            Point::new(pa.x * scale, pa.y * scale),
            Point::new(pb.x * scale, pb.y * scale),
        );
        let found = search.any(
            |v| m.neighbors(v).iter().copied(),
            a,
            |v| {
                if k == 0 {
                    v != b && compare_distance(pa, m.pt(v), pb) == Ordering::Less
                } else {
                    compare_lengths(pa, m.pt(v), sa, sb) == Ordering::Less
                }
            },
            |v| v != b && inside(pa, pb, m.pt(v)),
        );
        if !found {
            edges.push((a, b));
        }
    });
    Ok(m.graph(edges))
}

/// The open-disk Gabriel graph (beta = 1): `pq` iff no point strictly inside
/// the disk with diameter `pq`.
///
/// Every such pair has an empty open circle through it, so it is a chord of a
/// Delaunay cell (a convex polygon of cocircular points, a triangle in the
/// generic case). (1) A Delaunay edge qualifies iff no apex of its triangles
/// is strictly inside its diametral disk (the proof of [`crate::gabriel`]
/// with "inside" for "inside or on": if the apex is on the circle, the
/// circumcircle IS the diametral circle, whose open disk is empty). (2) A
/// chord of a cell with `k >= 4` cocircular vertices that is not a Delaunay
/// edge qualifies iff it is a diameter of the cell's circle: otherwise its
/// minor arc holds a cell vertex, strictly inside its diametral disk; a
/// diameter's disk is the cell's empty circumdisk. Cells are found by joining
/// triangles across edges whose four points are cocircular (exact
/// `in_circle == On`); each cell costs O(k²) (at most a few thousand
/// cocircular `f64` points exist on a circle).
pub(crate) fn open_gabriel_edges(m: &Rings) -> Vec<(u32, u32)> {
    let mut edges = Vec::new();
    let mut cocircular: Vec<(u32, u32)> = Vec::new();
    let mut corners: HashMap<u32, [u32; 3]> = HashMap::new();
    m.for_each_edge(|a, b, s| {
        let (pa, pb) = (m.pt(a), m.pt(b));
        let opp = m.opposite(a, s);
        if opp
            .iter()
            .flatten()
            .all(|&c| diametral_side(pa, pb, m.pt(c)) != DiskSide::Inside)
        {
            edges.push((a, b));
        }
        if let [Some(c), Some(d)] = opp {
            if in_circle(pa, pb, m.pt(c), m.pt(d)) == CircleSide::On {
                let (fl, fr) = (m.face[s], m.face[m.prev(a, s)]);
                corners.insert(fl, [a, b, c]);
                corners.insert(fr, [a, d, b]);
                cocircular.push((fl, fr));
            }
        }
    });
    if cocircular.is_empty() {
        return edges;
    }
    let ids: Vec<u32> = corners.keys().copied().collect();
    let local: HashMap<u32, u32> = ids
        .iter()
        .enumerate()
        .map(|(i, &f)| (f, i as u32))
        .collect();
    let mut uf = UnionFind::new(ids.len());
    for &(f, g) in &cocircular {
        uf.union(local[&f], local[&g]);
    }
    let mut cells: HashMap<u32, Vec<u32>> = HashMap::new();
    for (i, &f) in ids.iter().enumerate() {
        cells
            .entry(uf.find(i as u32))
            .or_default()
            .extend_from_slice(&corners[&f]);
    }
    for (_, mut vs) in cells {
        vs.sort_unstable();
        vs.dedup();
        for (x, &i) in vs.iter().enumerate() {
            for &j in &vs[x + 1..] {
                if m.neighbors(i).contains(&j) {
                    continue;
                }
                let r = *vs
                    .iter()
                    .find(|&&r| r != i && r != j)
                    .expect("a cell has >= 4 vertices");
                if diametral_side(m.pt(i), m.pt(j), m.pt(r)) == DiskSide::On {
                    edges.push((i, j));
                }
            }
        }
    }
    edges
}
