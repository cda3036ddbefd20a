//! The `large` target: triangulations and graphs of up to [`MAX_POINTS`] points (so that
//! the radix sort of the preparation, at 1024 points and more, and the 256-edge chunks of
//! the graphs' fused scan run), checked by oracles that scale.
//!
//! # Inputs
//! A point count (up to [`MAX_POINTS`], from two bytes) and one of six families, whose
//! parameters come from the bytes and whose bulk comes from a generator seeded by them:
//! **clustered** (up to 16 clusters of very different sizes and densities, snapped to a
//! grid, so many ties and duplicates); **gridded** (a full or sampled integer lattice, sheared
//! by an integer matrix, with duplicates); **cocircular** (the 972 lattice points of the
//! circle `x² + y² = (5·13·17·29·37)²`, their subsets and several concentric copies, with the
//! centre); **mixed-scale** (clusters at exponents from the subnormals to `2^1000` in one set,
//! spans no power of two fits); **uniform** (53-bit random coordinates); **mixed** (a union
//! of the others). Each is translated by lattice units and scaled by a power of two.
//!
//! # Property: the triangulation (O(n log n) apart from the hull scan)
//! Checked from the definition with lune's exact predicates (exact on every finite input,
//! checked themselves by the `predicates` target) on the **input** points, not with
//! `Triangulation::check`:
//! * duplicates: `representative(i)` is the first IEEE-equal point (a hash map here); the
//!   vertices are exactly the distinct points;
//! * no triangles: every point on one line (exact `orient2d` against the two extreme points)
//!   and the edges are the lexicographic path;
//! * otherwise: every triangle strictly counter-clockwise (exact `orient2d`) over distinct
//!   vertices; each directed edge used once; the edges are those of the triangles; the
//!   boundary (directed edges without a twin) is one cycle, every turn of it a left turn or
//!   straight on (exact `orient2d`, and the middle point strictly between its neighbours),
//!   with exactly one lexicographic minimum (so it winds once: a convex polygon); Euler's
//!   counts `T = 2V − h − 2`, `E = 3V − h − 3`; `hull()` is that cycle; every vertex is in a
//!   triangle. These make the triangles a triangulation of the convex hull whose vertex set is
//!   the input;
//! * **local Delaunay**: for each interior edge, the vertex opposite is not strictly inside
//!   the other triangle's circumcircle (exact `in_circle`) and is outside it under the
//!   symbolic perturbation (exact `in_circle_perturbed`, never `On`). Local Delaunay implies
//!   global (Delaunay's lemma), and the perturbed Delaunay triangulation is unique, so this is
//!   the O(n⁴) oracle of the `triangulate` target at O(n);
//! * Bowyer–Watson gives the same edges and triangles (when it is available);
//! * two threads, at the default windows and at windows from 16 points (so up to hundreds
//!   of parallel merges): the one-thread arrays ([`crate::threads`]); the graphs below are
//!   computed on the two-thread triangulation.
//!
//! # Property: the graphs (O(n²) definitions, windowed)
//! Over the distinct points, with exact predicates and the tie conventions of
//! `docs/graphs.md`: Gabriel (no other point in the CLOSED diametral disk,
//! `diametral_side != Outside` is a witness), RNG (no other point strictly inside the OPEN
//! lune), Urquhart (a Delaunay edge not strictly longest in one of its triangles), NNG (every
//! nearest neighbour, ties kept, by exact `compare_distance` against every point in a
//! window), EMST (a spanning tree of the distinct points whose sorted lengths equal those of
//! Kruskal's tree over the RNG, compared by exact `compare_lengths`). Gabriel and RNG take
//! the Delaunay edges as candidates (every Gabriel edge is in every Delaunay triangulation,
//! RNG ⊆ Gabriel; the triangulation has just been checked) and test every point of an x-window
//! that contains the region (a float bound with a factor-2 margin: only which points are
//! tested, never a decision).

use crate::bytes::{pow2, spread_coordinate, Bytes};
use crate::print::{points_lit, test_fn};
use core::cmp::Ordering;
use lune_delaunay::{triangulate, Algorithm, Triangulation, TriangulationError};
use lune_graphs as g;
use lune_predicates::{
    compare_distance, compare_lengths, diametral_side, in_circle, in_circle_perturbed,
    lexicographic, lune_side, orient2d, CircleSide, DiskSide, Orientation, Point,
};
use std::collections::HashMap;

/// The largest number of points decoded.
pub const MAX_POINTS: usize = 4096;

/// One decoded input of the `large` target.
#[derive(Clone, PartialEq)]
pub struct LargeCase {
    /// The points, in input order.
    pub points: Vec<[f64; 2]>,
}

/// Prints the case as a regression test for `crates/lune-delaunay/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for LargeCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!("check_large(&{});", points_lit(&self.points));
        f.write_str(&test_fn("large", &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for LargeCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(LargeCase::decode(u.bytes(n)?))
    }
}

/// A small xorshift generator for the bulk of a set (seeded by the bytes).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64) as i64
    }
    /// Uniform in `[-1, 1)`, 53 bits.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// `R = 5·13·17·29·37`; `R²` has 972 lattice representations.
const R: i64 = 5 * 13 * 17 * 29 * 37;

/// The 972 integer points of `x² + y² = R²`, by Gaussian-integer products (cached).
pub fn big_circle() -> &'static [(i64, i64)] {
    use std::sync::OnceLock;
    static PTS: OnceLock<Vec<(i64, i64)>> = OnceLock::new();
    PTS.get_or_init(|| {
        // p = a² + b² for p = 5, 13, 17, 29, 37.
        let g = [(2i64, 1i64), (3, 2), (4, 1), (5, 2), (6, 1)];
        let mut out: Vec<(i64, i64)> = vec![(1, 0)];
        for &(a, b) in &g {
            let p = a * a + b * b;
            // (a+bi)², p, (a-bi)²: the three factors of p² up to units.
            let f = [
                (a * a - b * b, 2 * a * b),
                (p, 0),
                (a * a - b * b, -2 * a * b),
            ];
            out = out
                .iter()
                .flat_map(|&(x, y)| f.iter().map(move |&(u, v)| (x * u - y * v, x * v + y * u)))
                .collect();
        }
        let mut all: Vec<(i64, i64)> = out
            .iter()
            .flat_map(|&(x, y)| [(x, y), (-y, x), (-x, -y), (y, -x)])
            .collect();
        all.sort_unstable();
        all.dedup();
        debug_assert!(all.iter().all(|&(x, y)| x * x + y * y == R * R));
        all
    })
}

fn family(b: &mut Bytes<'_>, rng: &mut Rng, kind: u32, n: usize) -> Vec<[f64; 2]> {
    match kind {
        // Clustered: clusters of different radii, snapped to a grid of 2^-g.
        0 => {
            let k = 1 + b.below(16) as usize;
            let clusters: Vec<(f64, f64, f64, f64)> = (0..k)
                .map(|_| {
                    let cx = b.range(-1000, 1000) as f64;
                    let cy = b.range(-1000, 1000) as f64;
                    let r = pow2(b.range(-30, 8));
                    let grid = pow2(b.range(-40, 0));
                    (cx, cy, r, grid)
                })
                .collect();
            (0..n)
                .map(|_| {
                    let (cx, cy, r, grid) = clusters[rng.below(k as u64) as usize];
                    let snap = |v: f64| (v / grid).round() * grid;
                    [snap(cx + r * rng.unit()), snap(cy + r * rng.unit())]
                })
                .collect()
        }
        // Gridded: an integer lattice, sheared, sampled (duplicates) or full.
        1 => {
            let w = 1 + b.below(64) as i64;
            let h = 1 + b.below(64) as i64;
            let m = [
                1 + b.below(3) as i64,
                b.range(-2, 2) as i64,
                b.range(-2, 2) as i64,
                1 + b.below(3) as i64,
            ];
            let full = b.below(2) == 0;
            (0..n)
                .map(|k| {
                    let (i, j) = if full {
                        ((k as i64) % w, (k as i64 / w) % h)
                    } else {
                        (rng.int(0, w - 1), rng.int(0, h - 1))
                    };
                    [(m[0] * i + m[1] * j) as f64, (m[2] * i + m[3] * j) as f64]
                })
                .collect()
        }
        // Cocircular: points of the big lattice circle, concentric copies, the centre.
        2 => {
            let c = big_circle();
            let rings = 1 + b.below(4) as i64;
            let centre = b.below(2) == 0;
            let mut v: Vec<[f64; 2]> = if centre { vec![[0.0, 0.0]] } else { Vec::new() };
            let step = 1 + b.below(8) as usize;
            let start = b.below(c.len() as u32) as usize;
            v.extend((0..n.saturating_sub(v.len())).map(|k| {
                let (x, y) = c[(start + k * step) % c.len()];
                let ring = 1 + (k as i64 / c.len() as i64) % rings;
                [(x * ring) as f64, (y * ring) as f64]
            }));
            v
        }
        // Mixed scale: clusters at binary exponents from the subnormals to 2^1000.
        3 => {
            let k = 1 + b.below(6) as usize;
            let frames: Vec<(i32, i32)> = (0..k)
                .map(|_| {
                    let lo = b.range(-1074, 960);
                    (lo, lo + b.range(0, 60))
                })
                .collect();
            (0..n)
                .map(|_| {
                    let (lo, hi) = frames[rng.below(k as u64) as usize];
                    let bytes = rng.next().to_le_bytes();
                    let more = rng.next().to_le_bytes();
                    let data: Vec<u8> = bytes.iter().chain(&more).copied().collect();
                    let mut bb = Bytes::new(&data);
                    [
                        spread_coordinate(&mut bb, lo, hi),
                        spread_coordinate(&mut bb, lo, hi),
                    ]
                })
                .collect()
        }
        // Uniform: 53-bit coordinates in [-1, 1).
        _ => (0..n).map(|_| [rng.unit(), rng.unit()]).collect(),
    }
}

impl LargeCase {
    /// Decode a case from fuzz bytes (never fails): see the module docs.
    pub fn decode(data: &[u8]) -> LargeCase {
        let mut b = Bytes::new(data);
        let n = b.u16() as usize % (MAX_POINTS + 1);
        let kind = b.below(6);
        let mut rng = Rng(b.u64() | 1);
        let mut points = if kind == 5 {
            // Mixed: a union of up to four families.
            let parts = 2 + b.below(3) as usize;
            let mut v = Vec::with_capacity(n);
            for p in 0..parts {
                let m = if p + 1 == parts {
                    n - v.len()
                } else {
                    (n - v.len()) / 2
                };
                let k = b.below(5);
                v.extend(family(&mut b, &mut rng, k, m));
            }
            v
        } else {
            family(&mut b, &mut rng, kind, n)
        };
        // Copies of earlier points (duplicates at random places).
        let dups = b.below(4);
        if dups > 0 && !points.is_empty() {
            for i in 0..points.len() {
                if rng.below(16) < dups as u64 {
                    let j = rng.below(points.len() as u64) as usize;
                    points[i] = points[j];
                }
            }
        }
        // Translation in lattice units and a power-of-two scale (exact for lattice sets).
        if kind != 3 {
            let ox = f64::from(b.range(-(1 << 15), 1 << 15));
            let oy = f64::from(b.range(-(1 << 15), 1 << 15));
            let s = if b.below(2) == 0 {
                1.0
            } else {
                pow2(b.range(-300, 300))
            };
            let moved: Vec<[f64; 2]> = points
                .iter()
                .map(|p| [(p[0] + ox) * s, (p[1] + oy) * s])
                .collect();
            // A mixed union may hold huge points: keep the set as it is when it would overflow.
            if moved.iter().flatten().all(|v| v.is_finite()) {
                points = moved;
            }
        }
        LargeCase { points }
    }
}

fn pt(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// `rep[i]`: the first point IEEE-equal to point `i` (`-0 == 0`).
fn first_occurrences(a: &[[f64; 2]]) -> Vec<usize> {
    let mut seen: HashMap<(u64, u64), usize> = HashMap::with_capacity(a.len());
    a.iter()
        .enumerate()
        .map(|(i, p)| {
            let key = ((p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits());
            *seen.entry(key).or_insert(i)
        })
        .collect()
}

/// The verified triangulation: what the graph checks need.
struct Checked {
    /// Distinct points (input indices), sorted by x (then y).
    by_x: Vec<usize>,
    /// The edges (input indices, `a < b`), sorted.
    edges: Vec<(u32, u32)>,
    /// Directed edge `(a, b)` → the third corner of the triangle on its left.
    left: HashMap<(u32, u32), u32>,
}

/// Run both properties of the module docs on one case.
pub fn check(case: &LargeCase) -> Result<(), String> {
    check_points(&case.points)
}

/// [`check`] on raw points.
pub fn check_points(a: &[[f64; 2]]) -> Result<(), String> {
    let pts: Vec<Point> = a.iter().map(|&p| pt(p)).collect();
    let t = match triangulate(&pts, Algorithm::DivideAndConquer) {
        Ok(t) => t,
        Err(e) => return Err(format!("a finite set of {} points refused: {e}", a.len())),
    };
    let checked = check_triangulation(&t, a)?;
    let t = crate::threads::same_on_two_threads(&pts, &t)?;
    match triangulate(&pts, Algorithm::BowyerWatson) {
        Ok(bw) => {
            if bw.edges() != t.edges() {
                return Err("Bowyer-Watson's edges differ from divide and conquer's".into());
            }
        }
        Err(TriangulationError::Unsupported(_)) => {}
        Err(e) => return Err(format!("Bowyer-Watson failed: {e}")),
    }
    check_graphs(&t, a, &checked)
}

fn check_triangulation(t: &Triangulation, a: &[[f64; 2]]) -> Result<Checked, String> {
    let rep = first_occurrences(a);
    for (i, &r) in rep.iter().enumerate() {
        if t.representative(i).index() != r {
            return Err(format!(
                "point {i}: representative {}, want {r}",
                t.representative(i).index()
            ));
        }
    }
    let distinct: Vec<usize> = (0..a.len()).filter(|&i| rep[i] == i).collect();
    if t.num_vertices() != distinct.len() {
        return Err(format!(
            "{} vertices, want {} distinct points",
            t.num_vertices(),
            distinct.len()
        ));
    }
    let lex = |i: &usize, j: &usize| lexicographic(pt(a[*i]), pt(a[*j]));
    let mut by_x = distinct.clone();
    by_x.sort_by(lex);
    let mut edges: Vec<(u32, u32)> = t
        .edges()
        .into_iter()
        .map(|(u, v)| (u.index() as u32, v.index() as u32))
        .collect();
    edges.sort_unstable();
    let tris: Vec<[u32; 3]> = t
        .triangles()
        .into_iter()
        .map(|tr| tr.map(|v| v.index() as u32))
        .collect();
    let p = |v: u32| pt(a[v as usize]);
    if tris.is_empty() {
        // Collinear (or fewer than three distinct points): the lexicographic path.
        if let (Some(&lo), Some(&hi)) = (by_x.first(), by_x.last()) {
            if let Some(&k) = by_x
                .iter()
                .find(|&&k| orient2d(pt(a[lo]), pt(a[hi]), pt(a[k])) != Orientation::Collinear)
            {
                return Err(format!("no triangles, yet point {k} is off the line"));
            }
        }
        let mut path: Vec<(u32, u32)> = by_x
            .windows(2)
            .map(|w| (w[0].min(w[1]) as u32, w[0].max(w[1]) as u32))
            .collect();
        path.sort_unstable();
        if edges != path {
            return Err("collinear set: the edges are not the lexicographic path".into());
        }
        return Ok(Checked {
            by_x,
            edges,
            left: HashMap::new(),
        });
    }
    let mut left: HashMap<(u32, u32), u32> = HashMap::with_capacity(3 * tris.len());
    let mut used = vec![false; a.len()];
    for tr in &tris {
        for &v in tr {
            if rep[v as usize] != v as usize {
                return Err(format!("triangle {tr:?} uses duplicate {v}"));
            }
            used[v as usize] = true;
        }
        if orient2d(p(tr[0]), p(tr[1]), p(tr[2])) != Orientation::CounterClockwise {
            return Err(format!("triangle {tr:?} is not counter-clockwise"));
        }
        for k in 0..3 {
            let (u, v, w) = (tr[k], tr[(k + 1) % 3], tr[(k + 2) % 3]);
            if left.insert((u, v), w).is_some() {
                return Err(format!("directed edge ({u}, {v}) in two triangles"));
            }
        }
    }
    if let Some(&v) = distinct.iter().find(|&&v| !used[v]) {
        return Err(format!("point {v} is in no triangle"));
    }
    let mut from_tris: Vec<(u32, u32)> = left.keys().map(|&(u, v)| (u.min(v), u.max(v))).collect();
    from_tris.sort_unstable();
    from_tris.dedup();
    if from_tris != edges {
        return Err("the edges are not the edges of the triangles".into());
    }
    // The boundary: directed edges without a twin, one cycle, locally convex, winding once.
    let mut next: HashMap<u32, u32> = HashMap::new();
    for &(u, v) in left.keys() {
        if !left.contains_key(&(v, u)) && next.insert(u, v).is_some() {
            return Err(format!("two boundary edges leave {u}"));
        }
    }
    let start = *next
        .keys()
        .min_by(|&&i, &&j| lex(&(i as usize), &(j as usize)))
        .ok_or("no boundary")?;
    let mut cycle = vec![start];
    let mut v = next[&start];
    while v != start {
        if cycle.len() > next.len() {
            return Err("the boundary is not one cycle".into());
        }
        cycle.push(v);
        v = *next.get(&v).ok_or("the boundary is not closed")?;
    }
    if cycle.len() != next.len() {
        return Err(format!(
            "the boundary is {} cycles' worth: {} edges, a cycle of {}",
            2,
            next.len(),
            cycle.len()
        ));
    }
    let h = cycle.len();
    let mut minima = 0;
    for k in 0..h {
        let (u, v, w) = (cycle[(k + h - 1) % h], cycle[k], cycle[(k + 1) % h]);
        match orient2d(p(u), p(v), p(w)) {
            Orientation::CounterClockwise => {}
            Orientation::Collinear if diametral_side(p(u), p(w), p(v)) == DiskSide::Inside => {}
            _ => {
                return Err(format!(
                    "the boundary is not convex at {v} ({u} -> {v} -> {w})"
                ))
            }
        }
        let less = |x: u32, y: u32| lexicographic(p(x), p(y)) == Ordering::Less;
        if less(v, u) && less(v, w) {
            minima += 1;
        }
    }
    if minima != 1 {
        return Err(format!("the boundary winds {minima} times"));
    }
    let nv = distinct.len();
    if tris.len() + h + 2 != 2 * nv || edges.len() + h + 3 != 3 * nv {
        return Err(format!(
            "Euler: {} triangles, {} edges, {nv} vertices, {h} on the hull",
            tris.len(),
            edges.len()
        ));
    }
    let hull: Vec<u32> = t.hull().into_iter().map(|v| v.index() as u32).collect();
    if hull != cycle {
        return Err("hull() is not the boundary cycle from its lexicographic minimum".into());
    }
    // Local Delaunay, plain and perturbed.
    for (&(u, v), &w) in &left {
        if u > v {
            continue;
        }
        let Some(&x) = left.get(&(v, u)) else {
            continue;
        };
        if in_circle(p(u), p(v), p(w), p(x)) == CircleSide::Inside {
            return Err(format!(
                "edge ({u}, {v}): {x} strictly inside the circumcircle of ({u}, {v}, {w})"
            ));
        }
        if in_circle_perturbed(p(u), p(v), p(w), p(x)) != CircleSide::Outside {
            return Err(format!(
                "edge ({u}, {v}): {x} not outside the perturbed circumcircle of ({u}, {v}, {w})"
            ));
        }
    }
    Ok(Checked { by_x, edges, left })
}

/// The distinct points whose x lies in `[lo, hi]` (NaN bounds: all).
fn window<'c>(c: &'c Checked, a: &[[f64; 2]], lo: f64, hi: f64) -> &'c [usize] {
    let from = c.by_x.partition_point(|&i| a[i][0] < lo);
    let to = c.by_x.partition_point(|&i| a[i][0] <= hi);
    if lo.is_nan() || hi.is_nan() || from > to {
        &c.by_x
    } else {
        &c.by_x[from..to]
    }
}

/// `|dx| + |dy|` of `p - q`, at least `|pq|` (inf on overflow: every point).
fn l1(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).abs() + (p[1] - q[1]).abs()
}

/// The x-window `[min x - 2 L, max x + 2 L]`, `L = |dx| + |dy|` of `p, q`: it holds every
/// disk of radius `|pq|` centred at `p` or `q` (so the lune and the diametral disk).
fn pair_window(p: [f64; 2], q: [f64; 2]) -> (f64, f64) {
    let l = 2.0 * l1(p, q);
    (p[0].min(q[0]) - l, p[0].max(q[0]) + l)
}

fn check_graphs(t: &Triangulation, a: &[[f64; 2]], c: &Checked) -> Result<(), String> {
    let p = |v: u32| pt(a[v as usize]);
    let same = |name: &str, got: &g::Graph, want: &[(u32, u32)]| -> Result<(), String> {
        if got.edges() == want {
            Ok(())
        } else {
            let extra: Vec<_> = got
                .edges()
                .iter()
                .filter(|e| want.binary_search(e).is_err())
                .take(4)
                .collect();
            let missing: Vec<_> = want
                .iter()
                .filter(|e| got.edges().binary_search(e).is_err())
                .take(4)
                .collect();
            Err(format!(
                "{name}: extra edges {extra:?}, missing edges {missing:?}"
            ))
        }
    };
    // Gabriel and RNG: every Delaunay edge against every point of its window.
    let mut gabriel = Vec::new();
    let mut rng = Vec::new();
    for &(u, v) in &c.edges {
        let (lo, hi) = pair_window(a[u as usize], a[v as usize]);
        let w = window(c, a, lo, hi);
        let others = || w.iter().map(|&r| r as u32).filter(|&r| r != u && r != v);
        if others().all(|r| diametral_side(p(u), p(v), p(r)) == DiskSide::Outside) {
            gabriel.push((u, v));
        }
        if others().all(|r| lune_side(p(u), p(v), p(r)) != DiskSide::Inside) {
            rng.push((u, v));
        }
    }
    same("gabriel", &g::gabriel(t), &gabriel)?;
    same("rng", &g::rng(t), &rng)?;
    // Urquhart: a Delaunay edge not strictly longest in one of its triangles.
    let strictly_longest = |u: u32, v: u32, w: u32| {
        compare_lengths(p(u), p(v), p(u), p(w)) == Ordering::Greater
            && compare_lengths(p(u), p(v), p(v), p(w)) == Ordering::Greater
    };
    let urquhart: Vec<(u32, u32)> = if c.left.is_empty() {
        c.edges.clone()
    } else {
        c.edges
            .iter()
            .copied()
            .filter(|&(u, v)| {
                [c.left.get(&(u, v)), c.left.get(&(v, u))]
                    .into_iter()
                    .flatten()
                    .all(|&w| !strictly_longest(u, v, w))
            })
            .collect()
    };
    same("urquhart", &g::urquhart(t), &urquhart)?;
    // NNG: for each point, every point of its window at the least distance.
    let mut nng = Vec::new();
    let mut neighbours: HashMap<u32, Vec<u32>> = HashMap::new();
    for &(u, v) in &c.edges {
        neighbours.entry(u).or_default().push(v);
        neighbours.entry(v).or_default().push(u);
    }
    for (&u, around) in &neighbours {
        let mut best = around[0];
        for &v in &around[1..] {
            if compare_distance(p(u), p(v), p(best)) == Ordering::Less {
                best = v;
            }
        }
        let l = 2.0 * l1(a[u as usize], a[best as usize]);
        let x = a[u as usize][0];
        for &r in window(c, a, x - l, x + l) {
            let r = r as u32;
            if r == u {
                continue;
            }
            match compare_distance(p(u), p(r), p(best)) {
                Ordering::Less => {
                    return Err(format!(
                        "nng: {r} is nearer to {u} than its nearest Delaunay neighbour {best}"
                    ))
                }
                Ordering::Equal => nng.push((u.min(r), u.max(r))),
                Ordering::Greater => {}
            }
        }
    }
    nng.sort_unstable();
    nng.dedup();
    same("nng", &g::nng(t), &nng)?;
    // EMST: a spanning tree with the lengths of Kruskal's tree over the RNG.
    let emst = g::emst(t);
    let nv = c.by_x.len();
    let by_length =
        |x: &(u32, u32), y: &(u32, u32)| compare_lengths(p(x.0), p(x.1), p(y.0), p(y.1));
    let mut got: Vec<(u32, u32)> = emst.edges().to_vec();
    if got.len() + 1 != nv.max(1) {
        return Err(format!("emst: {} edges for {nv} points", got.len()));
    }
    let index: HashMap<u32, usize> = c
        .by_x
        .iter()
        .enumerate()
        .map(|(k, &i)| (i as u32, k))
        .collect();
    let mut uf = UnionFind::new(nv);
    for &(u, v) in &got {
        let (Some(&i), Some(&j)) = (index.get(&u), index.get(&v)) else {
            return Err(format!("emst edge ({u}, {v}) not between distinct points"));
        };
        if !uf.union(i, j) {
            return Err(format!("emst has a cycle through ({u}, {v})"));
        }
    }
    let mut cand = rng.clone();
    cand.sort_by(by_length);
    let mut uf = UnionFind::new(nv);
    let mut want: Vec<(u32, u32)> = cand
        .into_iter()
        .filter(|&(u, v)| uf.union(index[&u], index[&v]))
        .collect();
    if want.len() != got.len() {
        return Err(format!(
            "Kruskal over the RNG gives {} edges, the emst {}",
            want.len(),
            got.len()
        ));
    }
    got.sort_by(by_length);
    want.sort_by(by_length);
    if let Some((x, y)) = got
        .iter()
        .zip(&want)
        .find(|(x, y)| by_length(x, y) != Ordering::Equal)
    {
        return Err(format!(
            "emst is not minimum: its edge {x:?} against Kruskal's {y:?}"
        ));
    }
    Ok(())
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind((0..n).collect())
    }
    fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }
    /// Join the sets of `x` and `y`; `false` when they were one already.
    fn union(&mut self, x: usize, y: usize) -> bool {
        let (a, b) = (self.find(x), self.find(y));
        self.0[a] = b;
        a != b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_big_circle_has_972_lattice_points() {
        assert_eq!(big_circle().len(), 972);
    }

    #[test]
    fn every_family_at_a_few_thousand_points_passes() {
        for kind in 0..6u8 {
            let n: u16 = 1500;
            let mut data = n.to_le_bytes().to_vec();
            data.push(kind);
            data.extend([7, 1, 2, 3, 4, 5, 6, 9, 40, 3, 8, 8, 200, 1, 0, 3]);
            let case = LargeCase::decode(&data);
            assert_eq!(case.points.len(), 1500, "kind {kind}");
            check(&case).unwrap_or_else(|e| panic!("kind {kind}: {e}"));
        }
    }
}
