//! lune's own curve reconstruction: the conservative crust with three local,
//! exact repairs (degree cap, long-edge cut, end matching), and a noisy
//! variant that first denoises the sample (moving-least-squares projection
//! over EMST neighbourhoods, then thinning; [`denoise`]), reconstructs, and
//! then smooths the points along each reconstructed component (circle fits
//! over windows along it) and splits each edge at a four-point midpoint
//! ([`curve_noisy`]).
//!
//! # Method
//! 1. **Base**: the conservative crust ([`lune_graphs::conservative_crust`],
//!    Dey–Mehlhorn–Ramos 1999): Gabriel edges whose diametral disk holds no
//!    Voronoi vertex. It never keeps a rung across a thin part (the Voronoi
//!    vertices of the medial axis sit inside the rung's disk) and it keeps the
//!    edges at the ends of open curves; on the sweeps of
//!    docs/reconstruction.md it is the best of the classic methods.
//! 2. **Degree cap**: a vertex of degree `> 2` keeps its two shortest edges
//!    (exact [`compare_distance`], ties by index); an edge survives when both
//!    of its ends keep it. The output has maximum degree 2.
//! 3. **Long-edge cut**: an edge `pq` is removed when it is more than
//!    [`RATIO`] times longer than the longest other edge at `p` or `q`
//!    (exact: the comparison is on points scaled by the power of two
//!    `RATIO`). This is the edge the conservative crust keeps across an
//!    empty region between the ends of two open curves (no Voronoi vertex
//!    falls in its disk because nothing is there). An isolated segment has
//!    no reference edge and is kept.
//! 4. **End matching**: the conservative crust can miss a true edge at a
//!    sparse spot, leaving two ends. Each vertex `p` of degree ≤ 1 proposes
//!    its nearest Delaunay neighbour `r` of degree ≤ 1 such that `r` lies
//!    strictly beyond the perpendicular at `p` to its edge `pq` (the
//!    NN-crust half-neighbour test, exact [`angle_sign`]) or, seen from `r`,
//!    `p` lies beyond the perpendicular at `r` to its edge; the pair is
//!    joined when the proposal is mutual and `pr` is not longer than
//!    [`MATCH_RATIO`] times the longest other edge at `p` or `r` when the
//!    test passes at both ends, [`CORNER_RATIO`] times when it passes at
//!    one end only (a *corner pair*: at a corner of at most 90° the
//!    conservative crust drops the longer leg, the corner sees the other
//!    end at 90° or less, the other end sees the corner straight ahead, and
//!    the missing leg is longer than the kept edges). At least one of the
//!    two must have degree 1 (two isolated points are never joined). The
//!    matching runs in rounds until one joins nothing: an end whose nearest
//!    candidate was joined elsewhere proposes its next one (each round
//!    re-examines only the ends a join of the round before can affect).
//!
//! 5. **Isolated tips** put back (`tips.rs`).
//!
//! # Invariants
//! The output is a subgraph of the Delaunay graph, on representative
//! vertices only, with maximum degree 2, sorted `(i, j)` with `i < j`.
//!
//! # Complexity
//! The conservative crust is O(n) expected after the triangulation; the
//! degree cap and the long-edge cut touch each vertex's incident edges and
//! Delaunay neighbours a constant number of times: O(n) (sum of degrees).
//! End matching: the first round examines every end; a later one only the
//! ends a join of the round before can affect (at or next to it), each at
//! the cost of its Delaunay degree. There are fewer than n joins, so all rounds together
//! cost O(Σ over joins of the degrees in the two ends' neighbourhoods):
//! O(n) for bounded degrees (expected for the inputs measured).
//!
//! # Exactness
//! Every decision is an exact predicate from `lune-predicates` on input
//! coordinates (scaled by powers of two, exact barring overflow); the only
//! inexact ingredient is the conservative crust's use of computed
//! circumcentres (see its docs). [`curve_noisy`] outputs new, inexact
//! (projected and merged) points; its reconstruction step makes the same
//! exact decisions on those points.
//!
//! # What it still gets wrong
//! A gap between two curve ends shorter than [`RATIO`] times the local
//! spacing is closed; a true edge more than [`RATIO`] times longer than
//! both neighbours (very non-uniform sampling) is cut; sharp tips (the
//! star's 36°: the conservative crust keeps the chord across the tip) and
//! crossings (figure eight) remain failures of the base graph.
//!
//! # References
//! T. K. Dey, K. Mehlhorn and E. A. Ramos, "Curve reconstruction:
//! connecting dots with good reason", CGTA 15(4), 2000. T. K. Dey and
//! P. Kumar, "A simple provable algorithm for curve reconstruction", SODA
//! 1999 (half-neighbours). I.-K. Lee, "Curve reconstruction from
//! unorganized points", Computer Aided Geometric Design 17(2):161–177,
//! 2000 (moving least squares over EMST neighbourhoods). G. Taubin,
//! "Estimation of planar curves, surfaces and nonplanar space curves defined
//! by implicit equations", IEEE PAMI 13(11):1115–1138, 1991 (the circle fit
//! of the smoothing).

use core::cmp::Ordering;

use lune_delaunay::{triangulate, Algorithm, Triangulation, VertexId};
use lune_graphs::{Adjacency, Graph};
use lune_predicates::{
    angle_sign, compare_distance, compare_distance_to, compare_lengths, orient2d, Orientation,
    Point,
};

use crate::{Edge, Reconstruction};

/// The long-edge ratio of steps 3 and 4 (a power of two, so the scaled
/// comparison is exact).
pub const RATIO: f64 = 4.0;

/// The ratio of the end-matching test of step 4 (a power of two).
pub const MATCH_RATIO: f64 = 1.0;

/// The ratio of step 4 for a *corner pair* (the half-neighbour test passes
/// at one end only; a power of two).
pub const CORNER_RATIO: f64 = 2.0;

/// Errors of [`curve_noisy`].
#[derive(Clone, Debug, PartialEq)]
pub enum CurveError {
    /// The triangulation refused the points (message from lune-delaunay).
    Triangulation(String),
}

impl core::fmt::Display for CurveError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            CurveError::Triangulation(m) => write!(f, "triangulation: {m}"),
        }
    }
}

impl std::error::Error for CurveError {}

fn scaled(p: Point, s: f64) -> Point {
    Point::new(p.x * s, p.y * s)
}

/// `|ab| > ratio * |cd|` for a power of two `ratio`, exactly (scaling `cd`;
/// when that overflows, `ab` is scaled down instead).
pub(crate) fn longer_than_ratio(a: Point, b: Point, c: Point, d: Point, ratio: f64) -> bool {
    let (c4, d4) = (scaled(c, ratio), scaled(d, ratio));
    if [c4.x, c4.y, d4.x, d4.y].iter().all(|v| v.is_finite()) {
        compare_lengths(a, b, c4, d4) == Ordering::Greater
    } else {
        let s = 1.0 / ratio;
        compare_lengths(scaled(a, s), scaled(b, s), c, d) == Ordering::Greater
    }
}

/// Order of `q` and `r` by distance from `p`, ties by index.
pub(crate) fn by_distance(pts: &[Point], p: usize, q: usize, r: usize) -> Ordering {
    compare_distance(pts[p], pts[q], pts[r]).then(q.cmp(&r))
}

/// Adjacency of a graph of maximum degree 2 (the capped graph of
/// [`curve`]): each vertex's neighbours in insertion order, without a heap
/// allocation per vertex.
#[derive(Clone)]
struct Deg2 {
    nb: Vec<[u32; 2]>,
    len: Vec<u8>,
}

impl Deg2 {
    /// The edges `(a, b)`, `a < b`, sorted.
    fn edges(&self) -> Vec<Edge> {
        let mut out: Vec<Edge> = (0..self.len.len())
            .flat_map(|a| {
                self.of(a)
                    .iter()
                    .map(|&b| b as usize)
                    .filter(move |&b| a < b)
                    .map(move |b| (a, b))
            })
            .collect();
        out.sort_unstable();
        out
    }

    fn of(&self, v: usize) -> &[u32] {
        &self.nb[v][..usize::from(self.len[v])]
    }

    fn degree(&self, v: usize) -> usize {
        usize::from(self.len[v])
    }

    fn contains(&self, v: usize, x: usize) -> bool {
        self.of(v).contains(&(x as u32))
    }

    /// Appends `x` to `v`'s neighbours (the caller keeps the degree <= 2).
    fn push(&mut self, v: usize, x: usize) {
        let k = usize::from(self.len[v]);
        self.nb[v][k] = x as u32;
        self.len[v] += 1;
    }

    /// Removes `x` from `v`'s neighbours, keeping the order of the others.
    fn drop_one(&mut self, v: usize, x: usize) {
        let k = usize::from(self.len[v]);
        if let Some(i) = self.nb[v][..k].iter().position(|&y| y as usize == x) {
            self.nb[v].copy_within(i + 1..k, i);
            self.len[v] -= 1;
        }
    }

    fn remove(&mut self, a: usize, b: usize) {
        self.drop_one(a, b);
        self.drop_one(b, a);
    }
}

/// The longest edge at `v` other than `(v, skip)`.
fn longest_other(pts: &[Point], adj: &Deg2, v: usize, skip: usize) -> Option<usize> {
    adj.of(v)
        .iter()
        .map(|&x| x as usize)
        .filter(|&x| x != skip)
        .max_by(|&x, &y| by_distance(pts, v, x, y))
}

/// Whether `pr` is too long against the reference edges at `p` and `r`
/// (ignoring `pr` itself); `None` when neither end has another edge. Of two
/// equally long references, the one at `r` is taken (as `Iterator::max_by`
/// would).
fn too_long(pts: &[Point], adj: &Deg2, p: usize, r: usize, ratio: f64) -> Option<bool> {
    let at_p = longest_other(pts, adj, p, r).map(|o| (p, o));
    let at_r = longest_other(pts, adj, r, p).map(|o| (r, o));
    let (v, o) = match (at_p, at_r) {
        (Some((a, b)), Some((c, d))) => {
            if compare_lengths(pts[a], pts[b], pts[c], pts[d]) == Ordering::Greater {
                (a, b)
            } else {
                (c, d)
            }
        }
        (x, y) => x.or(y)?,
    };
    Some(longer_than_ratio(pts[p], pts[r], pts[v], pts[o], ratio))
}

/// lune's curve reconstruction of the triangulation's points (see the
/// module docs). Edges are between input indices (representatives of
/// duplicates), sorted, `i < j`.
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts: Vec<Point> = (0..16)
///     .map(|i| { let a = i as f64 * std::f64::consts::TAU / 16.0; Point::new(a.cos(), a.sin()) })
///     .collect();
/// let t = triangulate(&pts, Algorithm::default())?;
/// let g = lune_reconstruct::curve::curve(&t);
/// assert_eq!((g.len(), g.max_degree()), (16, 2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn curve(t: &Triangulation) -> Graph {
    let edges = curve_edges(t);
    Graph::on(t, edges.iter().map(|&(i, j)| (i as u32, j as u32)))
        .expect("curve invariant: edges join distinct input vertices")
}

/// The edges of [`curve`] over input indices, `(i < j)`, sorted.
pub(crate) fn curve_edges(t: &Triangulation) -> Vec<Edge> {
    let mut adj = capped(t);
    // 4. End matching.
    match_ends(t, &mut adj, false);
    // 5. Isolated samples (sharp tips) routed through the edge they face.
    crate::tips::insert_isolated(t, adj.edges())
}

/// Steps 1–3 of [`curve`]: the conservative crust, capped at degree 2, with
/// the long-edge cut applied.
fn capped(t: &Triangulation) -> Deg2 {
    let pts = t.points();
    let n = pts.len();
    // The conservative crust as compressed rows (neighbours increasing).
    let rows = lune_graphs::conservative_crust(t).adjacency();
    let row_of = |v: usize| rows.neighbors(v);
    // 2. Degree cap: an edge survives iff both ends keep it among their two
    // shortest (`by_distance` is a strict order, so the two are unique).
    let kept: Vec<([u32; 2], u8)> = (0..n)
        .map(|v| {
            let (mut k, mut len) = ([0u32; 2], 0u8);
            for &x in row_of(v) {
                let x = x as usize;
                let closer = |y: u32| by_distance(pts, v, x, y as usize) == Ordering::Less;
                match len {
                    0 => {
                        k[0] = x as u32;
                        len = 1;
                    }
                    1 => {
                        if closer(k[0]) {
                            k = [x as u32, k[0]];
                        } else {
                            k[1] = x as u32;
                        }
                        len = 2;
                    }
                    _ => {
                        if closer(k[0]) {
                            k = [x as u32, k[0]];
                        } else if closer(k[1]) {
                            k[1] = x as u32;
                        }
                    }
                }
            }
            (k, len)
        })
        .collect();
    let keeps = |v: usize, x: usize| kept[v].0[..usize::from(kept[v].1)].contains(&(x as u32));
    let mut adj = Deg2 {
        nb: vec![[0; 2]; n],
        len: vec![0; n],
    };
    for v in 0..n {
        for &x in row_of(v) {
            if keeps(v, x as usize) && keeps(x as usize, v) {
                adj.push(v, x as usize);
            }
        }
    }
    drop((kept, rows));
    // 3. Long-edge cut, decided on the capped graph (order-independent).
    let mut cut = Vec::new();
    for a in 0..n {
        for &b in adj.of(a) {
            let b = b as usize;
            if a < b && too_long(pts, &adj, a, b, RATIO) == Some(true) {
                cut.push((a, b));
            }
        }
    }
    for (a, b) in cut {
        adj.remove(a, b);
    }
    adj
}

/// Step 4 of [`curve`], end matching (module docs), on the capped graph
/// `adj`: rounds of mutual half-neighbour proposals among the ends until a
/// round joins nothing. With `every_end` every end is re-examined each round
/// (the definition; for the test that the worklist gives the same result).
/// Returns the number of rounds that joined something.
fn match_ends(t: &Triangulation, adj: &mut Deg2, every_end: bool) -> u32 {
    let pts = t.points();
    let n = pts.len();
    // `r` lies strictly beyond the perpendicular at `p` to `p`'s edge (or `p` has none).
    let half = |p: usize, r: usize, adj: &Deg2| {
        adj.of(p)
            .first()
            .is_none_or(|&q| angle_sign(pts[p], pts[q as usize], pts[r]) == Ordering::Less)
    };
    let proposal = |p: usize, adj: &Deg2| -> Option<usize> {
        let q = adj.of(p).first().copied();
        t.neighbors(VertexId::from_index(p))
            .map(|v| v.index())
            .filter(|&r| adj.degree(r) <= 1 && !adj.contains(p, r))
            .filter(|&r| q.is_some() || adj.degree(r) == 1)
            .filter(|&r| half(p, r, adj) || half(r, p, adj))
            .min_by(|&x, &y| by_distance(pts, p, x, y))
    };
    // Rounds until no join: an end whose nearest candidate joined another
    // end proposes its next candidate in the following round. A proposal
    // depends only on the end's own edges and on those of its Delaunay
    // neighbours, and a join decision on the two ends' edges and proposals,
    // so each round re-examines only the ends a join of the round before can
    // affect (below; the others would decide as they did): the same result
    // as recomputing every end each round, in time proportional to the
    // joins' neighbourhoods. Each end is in at most one join per round (the
    // proposals are mutual), so the degree stays at most 2.
    const NONE: u32 = u32::MAX;
    let mut prop_of = vec![NONE; n];
    let mut dirty: Vec<usize> = t
        .vertices()
        .map(|v| v.index())
        .filter(|&v| adj.degree(v) <= 1)
        .collect();
    let mut seen = vec![0u32; n];
    let mut round = 0u32;
    let mut joins = Vec::new();
    let mut joining = 0;
    while !dirty.is_empty() {
        round += 1;
        for &p in &dirty {
            prop_of[p] = if adj.degree(p) <= 1 {
                proposal(p, adj).map_or(NONE, |r| r as u32)
            } else {
                NONE
            };
        }
        joins.clear();
        for &p in &dirty {
            let r = prop_of[p];
            if r == NONE || prop_of[r as usize] != p as u32 {
                continue;
            }
            let r = r as usize;
            // A pair of two re-examined ends is seen from both: once.
            if seen[r] == round {
                continue;
            }
            seen[p] = round;
            let ratio = if half(p, r, adj) && half(r, p, adj) {
                MATCH_RATIO
            } else {
                CORNER_RATIO
            };
            if too_long(pts, adj, p, r, ratio) == Some(false) {
                joins.push((p, r));
            }
        }
        dirty.clear();
        round += 1;
        joining += u32::from(!joins.is_empty());
        for &(p, r) in &joins {
            adj.push(p, r);
            adj.push(r, p);
        }
        if every_end {
            // The definition: every end again.
            if !joins.is_empty() {
                dirty.extend(
                    t.vertices()
                        .map(|v| v.index())
                        .filter(|&v| adj.degree(v) <= 1),
                );
            }
            continue;
        }
        // Who may decide differently now: a joined vertex still an end
        // (degree 0 -> 1) and its neighbours (it is a new candidate for them,
        // seen from a new edge); for a joined vertex of degree 2, only the
        // neighbours that proposed it (losing another candidate does not
        // change a nearest one).
        let mut mark = |w: usize, dirty: &mut Vec<usize>| {
            if adj.degree(w) <= 1 && seen[w] != round {
                seen[w] = round;
                dirty.push(w);
            }
        };
        for &(p, r) in &joins {
            for v in [p, r] {
                let still_end = adj.degree(v) <= 1;
                if still_end {
                    mark(v, &mut dirty);
                }
                for w in t.neighbors(VertexId::from_index(v)).map(|w| w.index()) {
                    if still_end || prop_of[w] == v as u32 {
                        mark(w, &mut dirty);
                    }
                }
            }
        }
    }
    joining
}

/// [`curve`] of raw points (triangulated with lune's default algorithm).
///
/// # Errors
/// [`CurveError::Triangulation`] when lune-delaunay refuses the points
/// (non-finite or out-of-domain coordinates).
pub fn curve_points(points: &[Point]) -> Result<Graph, CurveError> {
    if points.is_empty() {
        return Ok(Reconstruction::default().graph);
    }
    let t = triangulate(points, Algorithm::DivideAndConquer)
        .map_err(|e| CurveError::Triangulation(e.to_string()))?;
    Ok(curve(&t))
}

/// [`curve_points`]' edges as pairs (empty for no points).
fn curve_point_edges(points: &[Point]) -> Result<Vec<Edge>, CurveError> {
    if points.is_empty() {
        return Ok(Vec::new());
    }
    let t = triangulate(points, Algorithm::DivideAndConquer)
        .map_err(|e| CurveError::Triangulation(e.to_string()))?;
    Ok(curve_edges(&t))
}

/// Smallest neighbourhood of the projection of [`denoise`] (`p` and 4
/// others: enough for a quadratic fit with residual).
pub const MIN_NEIGHBOURS: usize = 5;

/// Largest neighbourhood of the projection of [`denoise`].
pub const MAX_NEIGHBOURS: usize = 32;

/// Elongation of a neighbourhood at which its growth stops (Lee's
/// correlation criterion, as an eigenvalue ratio): the region grows from
/// [`MIN_NEIGHBOURS`] points until the smaller eigenvalue of its covariance
/// is at most `ELONGATION` times the larger one (the points then look like a
/// piece of curve, not a blob of noise), or [`MAX_NEIGHBOURS`] is reached.
pub const ELONGATION: f64 = 1.0 / 16.0;

/// Thinning radius of [`denoise`], in units of the point's own fit residual:
/// a projected point is merged into an already kept point of its
/// neighbourhood that lies within `THIN * sigma` of it.
pub const THIN: f64 = 6.0;

/// Rounds of the projection (Lee's refining iteration): each round fits the
/// points moved by the previous one, over the same neighbourhoods. One
/// round: a second one lowered the noisy medians slightly but broke
/// thesis-style samples into more pieces (see `docs/reconstruction.md`).
pub const ROUNDS: usize = 1;

/// The result of [`denoise`].
#[derive(Clone, Debug, PartialEq)]
pub struct Denoised {
    /// The kept, projected points (new points: inexact constructions).
    pub points: Vec<Point>,
    /// For each kept point, the input index it was projected from.
    pub source: Vec<usize>,
    /// For each kept point, the weighted RMS residual `sigma` of its last
    /// fit (an estimate of the local noise level).
    pub residual: Vec<f64>,
}

/// Reusable state of [`neighbourhood`]: the search heap and the "seen"
/// marks (one stamp per vertex, so that no search clears or allocates).
struct Search {
    heap: std::collections::BinaryHeap<core::cmp::Reverse<(u64, u32)>>,
    mark: Vec<u32>,
}

impl Search {
    fn new(n: usize) -> Self {
        Search {
            heap: std::collections::BinaryHeap::new(),
            mark: vec![u32::MAX; n],
        }
    }
}

/// The neighbourhood of `p` (step 1 of [`denoise`]): a best-first search
/// from `p` over the graph `adj` (the EMST, compressed rows `start`/`adj`),
/// keyed by the Euclidean distance to `p` (`p` first, ties by index), grows
/// the region one point at a time; it stops at the first size
/// `k >= MIN_NEIGHBOURS` whose covariance has eigenvalue ratio `<=`
/// [`ELONGATION`], and otherwise, at [`MAX_NEIGHBOURS`] points (or when the
/// search runs out), keeps the prefix with the smallest ratio (the most
/// curve-like: growing further only adds curvature). The region is
/// appended to `out`.
fn neighbourhood(
    pts: &[Point],
    tree: &Adjacency,
    p: usize,
    search: &mut Search,
    out: &mut Vec<u32>,
) {
    use core::cmp::Reverse;
    let base = out.len();
    let o = pts[p];
    let d2 = |q: usize| {
        let (dx, dy) = (pts[q].x - o.x, pts[q].y - o.y);
        dx * dx + dy * dy
    };
    // Min-heap on (distance, index); a non-negative f64 orders as its bits.
    // The keys are distinct (one entry per vertex), so the pop order is the
    // key order whatever the heap's internals.
    let heap = &mut search.heap;
    heap.clear();
    let stamp = p as u32;
    search.mark[p] = stamp;
    heap.push(Reverse((0, p as u32)));
    let (mut sx, mut sy, mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut best = (f64::INFINITY, 0);
    while let Some(Reverse((_, q))) = heap.pop() {
        out.push(q);
        let (x, y) = (pts[q as usize].x - o.x, pts[q as usize].y - o.y);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
        let k = out.len() - base;
        if k >= MIN_NEIGHBOURS {
            let kf = k as f64;
            let (mx, my) = (sx / kf, sy / kf);
            let (cxx, cxy, cyy) = (sxx / kf - mx * mx, sxy / kf - mx * my, syy / kf - my * my);
            let disc = (0.25 * (cxx - cyy).powi(2) + cxy * cxy).sqrt();
            let (l1, l2) = (0.5 * (cxx + cyy) + disc, 0.5 * (cxx + cyy) - disc);
            if l2 <= ELONGATION * l1 {
                return;
            }
            let r = l2 / l1;
            if r < best.0 {
                best = (r, k);
            }
        }
        if k == MAX_NEIGHBOURS {
            break;
        }
        let q = q as usize;
        for &r in tree.neighbors(q) {
            if search.mark[r as usize] != stamp {
                search.mark[r as usize] = stamp;
                heap.push(Reverse((d2(r as usize).to_bits(), r)));
            }
        }
    }
    if best.1 > 0 {
        out.truncate(base + best.1);
    }
}

/// Moving-least-squares projection of `pts[p]` onto the quadratic fitted to
/// the points `nb` (Lee 2000): weighted principal line through `nb`
/// (Gaussian weights `exp(-d^2/H^2)`, `H` = distance to the farthest of
/// `nb`), then `y = a + b x + c x^2` fitted in the frame of that line with
/// its origin at the foot of `p`, in units of `H` (dimensionless, so the
/// result does not depend on the input's scale); `p` moves to `(0, a)`. Returns the new
/// point and the weighted RMS residual of the quadratic fit.
fn project(pts: &[Point], p: usize, nb: &[u32], w: &mut Vec<(f64, f64, f64)>) -> (Point, f64) {
    let o = pts[p];
    let d2 = |q: Point| (q.x - o.x) * (q.x - o.x) + (q.y - o.y) * (q.y - o.y);
    let h2 = nb.iter().map(|&q| d2(pts[q as usize])).fold(0.0, f64::max);
    if nb.len() < MIN_NEIGHBOURS || h2 <= 0.0 || !h2.is_finite() {
        return (o, 0.0);
    }
    // Work relative to p (smaller rounding for large coordinates).
    w.clear();
    w.extend(nb.iter().map(|&q| {
        let q = pts[q as usize];
        ((-d2(q) / h2).exp(), q.x - o.x, q.y - o.y)
    }));
    let w = &w[..];
    let (sw, swx, swy) = w.iter().fold((0.0, 0.0, 0.0), |(a, b, c), &(wi, x, y)| {
        (a + wi, b + wi * x, c + wi * y)
    });
    let (mx, my) = (swx / sw, swy / sw);
    let (mut cxx, mut cxy, mut cyy) = (0.0, 0.0, 0.0);
    for &(wi, x, y) in w {
        let (x, y) = (x - mx, y - my);
        cxx += wi * x * x;
        cxy += wi * x * y;
        cyy += wi * y * y;
    }
    // The principal direction (cos θ, sin θ), θ = atan2(2cxy, cxx − cyy)/2,
    // by the half-angle formulas (no trigonometric calls: 4% of `denoise`'s
    // instructions). `c2²` and `s2²` are fourth powers of coordinate
    // differences, within 2^±716 in the predicates' domain: no overflow.
    let (c2, s2) = (cxx - cyy, 2.0 * cxy);
    let r2 = (c2 * c2 + s2 * s2).sqrt();
    // θ ∈ (−π/2, π/2], so cos θ ≥ 0 and sin θ has the sign of s2; the larger
    // of the two comes from its half-angle formula (no cancellation) and the
    // other from sin 2θ = 2 sin θ cos θ.
    let (sn, cs) = if r2 > 0.0 {
        let cos2 = c2 / r2;
        if cos2 >= 0.0 {
            let cs = (0.5 * (1.0 + cos2)).sqrt();
            (s2 / (2.0 * r2 * cs), cs)
        } else {
            let sn = (0.5 * (1.0 - cos2)).sqrt().copysign(s2);
            (sn, s2 / (2.0 * r2 * sn))
        }
    } else {
        (0.0, 1.0)
    };
    // Foot of p on the line: origin of the local frame (tangent t, normal n).
    let s0 = -mx * cs - my * sn;
    let (fx, fy) = (mx + s0 * cs, my + s0 * sn);
    // Weighted least squares y = a + b x + c x^2 (normal equations), in
    // units of the region's radius `H`, so that the system is dimensionless
    // and `solve3`'s relative pivot test does not depend on the scale of the
    // input (in input units its entries are lengths to the powers 0..4).
    let hr = h2.sqrt();
    let ih = 1.0 / hr;
    // The normal matrix has five distinct entries, the weighted power sums
    // of u up to u⁴, and the right-hand side three.
    let (mut su, mut sv) = ([0.0f64; 5], [0.0f64; 3]);
    for &(wi, x, y) in w {
        let (dx, dy) = (x - fx, y - fy);
        let u = (dx * cs + dy * sn) * ih;
        let v = (-dx * sn + dy * cs) * ih;
        let (w1, w2) = (wi * u, wi * u * u);
        su[0] += wi;
        su[1] += w1;
        su[2] += w2;
        su[3] += w2 * u;
        su[4] += w2 * u * u;
        sv[0] += wi * v;
        sv[1] += w1 * v;
        sv[2] += w2 * v;
    }
    let m = [
        [su[0], su[1], su[2], sv[0]],
        [su[1], su[2], su[3], sv[1]],
        [su[2], su[3], su[4], sv[2]],
    ];
    let coef = solve3(m).unwrap_or([
        0.0, 0.0, 0.0, // the line itself
    ]);
    let mut res = 0.0;
    for &(wi, x, y) in w {
        let (dx, dy) = (x - fx, y - fy);
        let u = (dx * cs + dy * sn) * ih;
        let v = (-dx * sn + dy * cs) * ih;
        let e = v - (coef[0] + coef[1] * u + coef[2] * u * u);
        res += wi * e * e;
    }
    let a = coef[0] * hr;
    let np = Point::new(o.x + fx - a * sn, o.y + fy + a * cs);
    if np.x.is_finite() && np.y.is_finite() {
        (np, (res / sw).sqrt() * hr)
    } else {
        (o, 0.0)
    }
}

/// Solves the 3x3 system `[A | b]` by Gaussian elimination with partial
/// pivoting; `None` when it is (numerically) singular.
fn solve3(mut m: [[f64; 4]; 3]) -> Option<[f64; 3]> {
    let scale = m
        .iter()
        .flat_map(|r| r[..3].iter())
        .fold(0.0f64, |a, &v| a.max(v.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for c in 0..3 {
        let piv = (c..3).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))?;
        if m[piv][c].abs() <= 1e-12 * scale {
            return None;
        }
        m.swap(c, piv);
        let pivot = m[c];
        for (r, row) in m.iter_mut().enumerate() {
            if r != c {
                let f = row[c] / pivot[c];
                for (x, &y) in row.iter_mut().zip(&pivot).skip(c) {
                    *x -= f * y;
                }
            }
        }
    }
    Some([m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]])
}

/// Denoising for noisy samples: moving-least-squares projection, then
/// thinning (I.-K. Lee, "Curve reconstruction from unorganized points",
/// CAGD 17(2):161–177, 2000, with lune's own thinning rule).
///
/// 1. **Neighbourhood** (Lee's region expansion over the EMST): for each
///    distinct point `p`, the points nearest to `p` reached by a
///    best-first search from `p` along EMST edges, grown from
///    [`MIN_NEIGHBOURS`] until they are elongated ([`ELONGATION`]) or
///    [`MAX_NEIGHBOURS`] are reached. Following the tree
///    keeps points across a thin part (another branch of the curve) out of
///    `p`'s fit unless the tree itself crosses there.
/// 2. **Projection** ([`ROUNDS`] rounds, Lee's refining iteration): `p`
///    moves onto the weighted quadratic fitted to its neighbourhood in the
///    frame of the weighted principal line (see the source of `project`);
///    the second round fits the moved points. A point whose neighbourhood
///    is exactly collinear with it (exact [`lune_predicates::orient2d`]) is
///    already on its fit and does not move.
/// 3. **Thinning**: points in order of increasing residual `sigma` (ties by
///    index) are kept unless an already kept point of their neighbourhood
///    lies strictly within `THIN * sigma` of them (exact
///    [`lune_predicates::compare_distance_to`] on the projected points and
///    the computed radius); a dropped point is merged into the first such
///    kept point (in neighbourhood order), and each kept point is output as
///    the mean of itself and the points merged into it. Several noisy
///    points of one curve spot land close together after projection; the
///    rule keeps output points farther apart than the remaining error, so
///    that the reconstruction sees a clean-looking sample. On clean input
///    `sigma` is tiny and nothing is merged.
///
/// # Complexity
/// After the triangulation: the EMST (`O(n log n)`, Kruskal on Delaunay
/// edges), then `O(k log k)` per point for the region and `O(k)` per fit
/// and per thinning test: `O(n log n)` overall. The thinning's order is not
/// materialised by a sort: each decision depends only on earlier points of
/// its own neighbourhood, so they are resolved by a memoised depth-first
/// pass in index order (local memory access on samples given in curve
/// order), and only the merged points are sorted, to sum them in the
/// rule's order. No allocation per point (compressed rows, reused buffers).
///
/// # Exactness
/// The projected points and `sigma` are `f64` constructions (inexact).
/// The neighbourhood search orders by `f64` distances (a construction
/// choice, not a topological decision). The collinearity and thinning
/// decisions are exact predicates on the points they are made on.
pub fn denoise(t: &Triangulation) -> Denoised {
    denoise_groups(t).0
}

/// [`denoise`], and for each input vertex the kept point (index into
/// `points`) that stands for it (`u32::MAX` for duplicates).
pub(crate) fn denoise_groups(t: &Triangulation) -> (Denoised, Vec<u32>) {
    let pts = t.points();
    let n = pts.len();
    // The EMST as compressed rows (neighbours increasing).
    let tree = lune_graphs::emst(t).adjacency();
    let verts: Vec<usize> = t.vertices().map(|v| v.index()).collect();
    // The neighbourhoods, compressed: `nbs[nb_start[p]..nb_start[p + 1]]`
    // (empty for duplicates).
    let mut nb_start = vec![0usize; n + 1];
    let mut nbs: Vec<u32> = Vec::with_capacity(n * (MIN_NEIGHBOURS + 2));
    let mut search = Search::new(n);
    let mut next_v = 0;
    for &p in &verts {
        while next_v <= p {
            nb_start[next_v] = nbs.len();
            next_v += 1;
        }
        neighbourhood(pts, &tree, p, &mut search, &mut nbs);
    }
    for s in &mut nb_start[next_v..] {
        *s = nbs.len();
    }
    drop((search, tree));
    let nb_of = |p: usize| &nbs[nb_start[p]..nb_start[p + 1]];
    let mut cur: Vec<Point> = pts.to_vec();
    let mut sigma = vec![0.0; n];
    let mut w = Vec::with_capacity(MAX_NEIGHBOURS);
    for _ in 0..ROUNDS {
        let mut next = cur.clone();
        for &p in &verts {
            let nb = nb_of(p);
            if all_collinear(&cur, p, nb) {
                sigma[p] = 0.0;
                continue;
            }
            let (np, s) = project(&cur, p, nb, &mut w);
            next[p] = np;
            sigma[p] = s;
        }
        cur = next;
    }
    // 3. Thinning. The rule reads as a loop over the points in order of
    // increasing (sigma, index), each kept unless an earlier kept point of
    // its neighbourhood is near. The decision at `q` depends only on the
    // decisions at earlier points, so it is made here by a memoised
    // depth-first resolution in index order (same decisions, local memory
    // access), and the merged coordinates are summed afterwards in the
    // loop's order (the same sums, bit for bit). `before` is that order:
    // the key of `f64::total_cmp`, then the index.
    let total_key = |s: f64| {
        let b = s.to_bits() as i64;
        b ^ ((((b >> 63) as u64) >> 1) as i64)
    };
    let key: Vec<i64> = sigma.iter().map(|&s| total_key(s)).collect();
    let before = |p: usize, q: usize| (key[p], p) < (key[q], q);
    // `into[q]`: UNKNOWN, KEPT, or the kept point `q` merges into (vertex
    // indices are u32 and fewer than u32::MAX - 1).
    const UNKNOWN: u32 = u32::MAX;
    const KEPT: u32 = u32::MAX - 1;
    let mut into = vec![UNKNOWN; n];
    let mut stack: Vec<(u32, u32)> = Vec::new();
    for &v in &verts {
        if into[v] != UNKNOWN {
            continue;
        }
        stack.push((v as u32, 0));
        while let Some(top) = stack.last_mut() {
            let q = top.0 as usize;
            let r = THIN * sigma[q];
            let nb = nb_of(q);
            let mut k = top.1 as usize;
            let mut result = KEPT;
            let mut pending = None;
            if r > 0.0 {
                while k < nb.len() {
                    let p = nb[k] as usize;
                    if before(p, q) && compare_distance_to(cur[q], r, cur[p]) == Ordering::Less {
                        match into[p] {
                            KEPT => {
                                result = p as u32;
                                break;
                            }
                            UNKNOWN => {
                                pending = Some(p);
                                break;
                            }
                            _ => {}
                        }
                    }
                    k += 1;
                }
            }
            if let Some(p) = pending {
                top.1 = k as u32;
                stack.push((p as u32, 0));
            } else {
                into[q] = result;
                stack.pop();
            }
        }
    }
    // The merges, by target and then in the loop's order.
    let mut merges: Vec<(u32, i64, u32)> = verts
        .iter()
        .filter(|&&q| into[q] < KEPT)
        .map(|&q| (into[q], key[q], q as u32))
        .collect();
    merges.sort_unstable();
    let mut out = Denoised {
        points: Vec::new(),
        source: Vec::new(),
        residual: Vec::new(),
    };
    let mut j = 0;
    for &p in &verts {
        if into[p] == KEPT {
            let mut sum = (cur[p].x, cur[p].y, 1.0);
            while j < merges.len() && merges[j].0 as usize == p {
                let q = merges[j].2 as usize;
                sum.0 += cur[q].x;
                sum.1 += cur[q].y;
                sum.2 += 1.0;
                j += 1;
            }
            let c = if sum.2 > 1.0 {
                Point::new(sum.0 / sum.2, sum.1 / sum.2)
            } else {
                cur[p]
            };
            out.points.push(c);
            out.source.push(p);
            out.residual.push(sigma[p]);
        }
    }
    // Group of every input vertex: its kept point's output index.
    let mut slot = vec![u32::MAX; n];
    for (k, &p) in out.source.iter().enumerate() {
        slot[p] = k as u32;
    }
    let group: Vec<u32> = (0..n)
        .map(|q| match into[q] {
            KEPT => slot[q],
            UNKNOWN => u32::MAX,
            p => slot[p as usize],
        })
        .collect();
    (out, group)
}

/// Whether every triple of `cur[p]` and the points `nb` is collinear (exact
/// [`orient2d`]). Equivalent to testing all pairs `q, r` of `nb` against `p`,
/// but linear: with `a` the first point of `nb` other than `cur[p]`, all
/// triples are collinear iff every point lies on the line `cur[p] a`
/// (triples with a repeated point are collinear and skipped).
fn all_collinear(cur: &[Point], p: usize, nb: &[u32]) -> bool {
    let o = cur[p];
    let Some(a) = nb.iter().map(|&q| cur[q as usize]).find(|&q| q != o) else {
        return true;
    };
    nb.iter().all(|&r| {
        let c = cur[r as usize];
        c == o || c == a || orient2d(o, a, c) == Orientation::Collinear
    })
}

pub use crate::smooth::{CV_POSITIONS, MAX_HALF_WINDOW, MIN_HALF_WINDOW};

/// Noisy samples: [`denoise`] (moving-least-squares projection and
/// thinning), then [`curve`] on the kept, projected points, then a smoothing
/// along the result: each component is an ordered path or cycle, and each of
/// its points moves onto a circle fitted along it.
///
/// 1. **Reconstruction**: the edges are [`curve`] of [`denoise`]'s points
///    and are final (the smoothing moves points, it decides nothing).
/// 2. **Data**: each kept point stands for a group of input points (itself
///    and those the thinning merged into it); the circle fits use the mean
///    of the group's *input* coordinates, whose errors are independent from
///    point to point (the projected points share their neighbours'
///    regions).
/// 3. **Smoothing** (module docs of `smooth.rs`; Taubin's algebraic circle
///    fit, IEEE PAMI 13(11), 1991): for a component of at least
///    `2 MIN_HALF_WINDOW + 1` points, one half-width `k` in
///    [`MIN_HALF_WINDOW`]`..=`[`MAX_HALF_WINDOW`] chosen by leave-one-out
///    cross-validation over up to [`CV_POSITIONS`] positions; each point
///    moves to the closest point of the circle (or line) fitted to the
///    `2k + 1` group means around it along the component (wrapping on a
///    cycle, one-sided near the ends of a path). Circles carry no curvature
///    bias on arcs; a window whose means are exactly collinear (exact
///    `orient2d`) is not fitted and its point stays where [`denoise`] put it.
/// 4. **Ends**: the end of a path is projected from the member of its group
///    farthest out along the path (not from the group's mean, which the
///    thinning pulls inwards by up to half a spacing); it keeps degree 1.
/// 5. **Refinement**: every edge of a smoothed component is split at its
///    four-point midpoint (Dyn, Levin, Gregory, CAGD 4(4), 1987:
///    `(9 (p₁ + p₂) − (p₀ + p₃)) / 16`, the quadratic rule on a path's end
///    edges), which removes the chords' sagitta on sparse samples.
///
/// Returns the new points and the edges on them: first the `n` smoothed
/// vertices, in [`denoise`]'s order (it says where each came from), then one
/// midpoint per split edge, each of degree 2 between that edge's ends (all
/// inexact constructions). Contracting the midpoints gives [`curve`]'s edges
/// on [`denoise`]'s points. Duplicates are merged first (the first
/// occurrence stands for all).
///
/// # Complexity
/// As [`denoise`] and [`curve`], plus `O(n)` for the smoothing (sliding
/// window moments; `O(n · k)` at worst) and the refinement.
///
/// # Errors
/// As [`curve_points`].
///
/// # Example
/// ```
/// use lune_delaunay::Point;
/// // A noisy circle: 48 points, radii alternating 0.97 and 1.03.
/// let pts: Vec<Point> = (0..48)
///     .map(|i| {
///         let (a, r) = (i as f64 * std::f64::consts::TAU / 48.0, 1.0 + 0.03 * f64::from(i % 2 * 2 - 1));
///         Point::new(r * a.cos(), r * a.sin())
///     })
///     .collect();
/// let r = lune_reconstruct::curve::curve_noisy(&pts)?;
/// assert_eq!(r.graph.len(), r.points.len()); // one closed polygon
/// // The smoothing takes the points close to the unit circle.
/// assert!(r.points.iter().all(|p| (p.x.hypot(p.y) - 1.0).abs() < 0.01));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn curve_noisy(points: &[Point]) -> Result<Reconstruction, CurveError> {
    if points.is_empty() {
        return Ok(Reconstruction::default());
    }
    let t = triangulate(points, Algorithm::DivideAndConquer)
        .map_err(|e| CurveError::Triangulation(e.to_string()))?;
    curve_noisy_on(&t)
}

/// [`curve_noisy`] of a triangulation's points, on that triangulation (for a
/// caller that has already triangulated them, as `lune graph` and the
/// experiment runner have: it saves the first triangulation). On a
/// triangulation by divide and conquer the result is [`curve_noisy`]'s, bit
/// for bit; on another triangulation of the same points it can differ only
/// where the EMST of [`denoise`] breaks a tie of exactly equal lengths
/// differently.
///
/// # Errors
/// As [`curve_points`] (the kept points are triangulated again).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// use lune_reconstruct::curve::{curve_noisy, curve_noisy_on};
/// let pts: Vec<Point> = (0..40)
///     .map(|i| {
///         let (a, r) = (i as f64 * std::f64::consts::TAU / 40.0, 1.0 + 0.02 * f64::from(i % 3));
///         Point::new(r * a.cos(), r * a.sin())
///     })
///     .collect();
/// let t = triangulate(&pts, Algorithm::DivideAndConquer)?;
/// assert_eq!(curve_noisy_on(&t)?, curve_noisy(&pts)?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn curve_noisy_on(t: &Triangulation) -> Result<Reconstruction, CurveError> {
    if t.points().is_empty() {
        return Ok(Reconstruction::default());
    }
    let (d, group) = denoise_groups(t);
    let edges = curve_point_edges(&d.points)?;
    let n = d.points.len();
    let input = t.points();
    // Each path end's one neighbour (degree counted up to 2).
    let mut other = vec![(0u8, 0u32); n];
    for &(a, b) in &edges {
        other[a] = (other[a].0 + 1, b as u32);
        other[b] = (other[b].0 + 1, a as u32);
    }
    // One pass over the input: group sums (in input order) and, for a path
    // end, the group member farthest out along the path.
    let mut sum = vec![(0.0f64, 0.0f64, 0u32); n];
    let mut pos = d.points.clone();
    let mut reach = vec![f64::NEG_INFINITY; n];
    for (q, &g) in group.iter().enumerate() {
        let Some(s) = sum.get_mut(g as usize) else {
            continue; // a duplicate
        };
        let p = input[q];
        s.0 += p.x;
        s.1 += p.y;
        s.2 += 1;
        let g = g as usize;
        if other[g].0 == 1 {
            let (e, o) = (d.points[g], d.points[other[g].1 as usize]);
            let along = (p.x - o.x) * (e.x - o.x) + (p.y - o.y) * (e.y - o.y);
            if along > reach[g] {
                reach[g] = along;
                pos[g] = p;
            }
        }
    }
    let data: Vec<Point> = sum
        .iter()
        .zip(&d.points)
        .map(|(s, &p)| match s.2 {
            0 => p,
            1 => Point::new(s.0, s.1),
            c => Point::new(s.0 / f64::from(c), s.1 / f64::from(c)),
        })
        .collect();
    let (points, edges) = crate::smooth::smooth_along(&data, &pos, &d.points, &edges);
    let graph = Graph::new(
        points.len(),
        edges.iter().map(|&(i, j)| (i as u32, j as u32)),
    )
    .expect("curve-noisy invariant: edges join distinct new points");
    Ok(Reconstruction { points, graph })
}

#[cfg(test)]
mod tests {
    use super::{capped, match_ends};
    use lune_delaunay::{triangulate, Algorithm, Point};
    use lune_workbench::sample::{Noise, NoiseKind, Shape};

    #[test]
    fn end_matching_worklist_equals_recomputing_every_end_each_round() {
        // The worklist re-examines only the ends a join can affect; the
        // definition re-examines every end each round. Same edges on uniform
        // points (many ends, up to a dozen rounds), grid-snapped points
        // (ties), noisy samples and corner shapes. A worklist that forgot the
        // proposers of a vertex now of degree 2 fails here (checked).
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut u = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut inputs: Vec<Vec<Point>> = Vec::new();
        for k in 0..40 {
            let n = 50 + 97 * k;
            inputs.push((0..n).map(|_| Point::new(u(), u())).collect());
            inputs.push(
                (0..n)
                    .map(|_| Point::new((u() * 40.0).round(), (u() * 40.0).round()))
                    .collect(),
            );
        }
        for (name, d) in [("blob", 0.2), ("two-circles", 0.3), ("spiral", 0.2)] {
            let p = Shape::named(name).unwrap().prepare();
            for seed in 0..4 {
                let clean = p.adaptive(0.1, 0.3, seed).unwrap();
                let noise = Noise {
                    factor: d,
                    per_sample: 2,
                    kind: NoiseKind::Disk,
                    outliers: 5,
                };
                inputs.push(p.noisy(&clean, &noise, seed).unwrap().points);
            }
        }
        for name in ["square", "star", "zigzag"] {
            let p = Shape::named(name).unwrap().prepare();
            for seed in 0..4 {
                inputs.push(
                    p.piecewise(0.5 * p.shortest_piece(), 0.3, seed)
                        .unwrap()
                        .points,
                );
            }
        }
        let mut multi = 0;
        for pts in &inputs {
            let t = triangulate(pts, Algorithm::DivideAndConquer).unwrap();
            let start = capped(&t);
            let (mut fast, mut full) = (start.clone(), start);
            let rounds = match_ends(&t, &mut fast, false);
            assert_eq!(match_ends(&t, &mut full, true), rounds);
            assert_eq!(fast.edges(), full.edges(), "{} points", pts.len());
            multi += usize::from(rounds > 1);
        }
        // Many inputs join in more than one round.
        assert!(multi > 20, "{multi} of {} inputs", inputs.len());
    }
}
