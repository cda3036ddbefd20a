//! CR: the thesis's curve reconstruction from the relative neighbourhood graph.
//!
//! # Definition (Das, MSc thesis, ch. 3; Mukhopadhyay and Das, ISVD 2006)
//! 1. Delaunay triangulation `DT` of the sample `S`;
//! 2. the RNG from `DT`;
//! 3. the Voronoi diagram as the dual of `DT`;
//! 4. for every RNG edge `p_i p_j`: `d_i` = the largest distance from `p_i` to
//!    a vertex of its Voronoi cell, `d_j` likewise; **delete** the edge iff
//!    `max(d_i, d_j) < |p_i p_j|` (strict: an edge as long as `max(d_i, d_j)`
//!    stays);
//! 5. output the remaining edges.
//!
//! The Voronoi vertices of the cell of `p_i` are the circumcentres of the
//! Delaunay triangles at `p_i`, so `|p_i v|` is that triangle's circumradius,
//! and `d_i < |p_i p_j|` holds iff **every** triangle at `p_i` has a
//! circumradius below `|p_i p_j|`.
//!
//! # Hull cells ([`HullPolicy`], the contract's `--hull`)
//! A hull site's cell is unbounded.
//! - [`HullPolicy::Finite`] (default): `d_i` is the maximum over the finite
//!   Voronoi vertices only (the triangles at `p_i`); a site with none (no
//!   triangle: collinear input, two points) keeps its edges (`d_i = ∞`).
//!   Default because it is what a reader of the thesis computes from the
//!   drawn diagram, and it keeps CR exact.
//! - [`HullPolicy::Infinite`]: a hull site (collinear hull points included)
//!   has `d_i = ∞`, so its edges are never deleted.
//! - [`HullPolicy::Clip`]: every cell is clipped to the bounding box of the
//!   points enlarged on each side by 10% of `max(width, height)`, and `d_i` is
//!   the largest distance from `p_i` to a corner of the clipped polygon.
//!
//! # Exactness
//! `Finite` and `Infinite` are **exact**: each test `d_i < |p_i p_j|` is
//! [`compare_circumradius`] on the triangles at `p_i` (no circumcentre is
//! constructed). `Clip` needs the clipped polygon, an *inexact* `f64`
//! construction; the comparison of each of its corners with `|p_i p_j|` is
//! then the exact [`compare_distance`] on those constructed corners. The `f64`
//! values of `d_i`, `d_j` in [`DeletedEdge`] are for display only.
//!
//! # Complexity
//! O(n) predicate calls after the triangulation and the RNG: per site, the
//! triangle with the largest (approximate) circumradius is tested first, so
//! an edge that stays usually costs one call per endpoint; a deleted edge
//! costs one call per triangle at each endpoint.
//!
//! # Degenerate input
//! Duplicates are merged by the triangulation (a later copy is in no edge).
//! 0 or 1 distinct point: no edge. 2 points: the one edge stays (no
//! triangle). All collinear: no triangle, every RNG edge (the sorted path)
//! stays under `Finite` and `Infinite`; under `Clip` cells are slabs clipped
//! to the box and path edges may be deleted.

use core::cmp::Ordering;
use core::fmt;

use lune_delaunay::construct::circumradius2;
use lune_delaunay::{triangulate, Algorithm, BBox, Triangulation, TriangulationError, VertexId};
use lune_predicates::{compare_circumradius, compare_distance, Point};

use lune_graphs::Graph;

/// How the cells of hull sites enter `d_i` (see the module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum HullPolicy {
    /// Finite Voronoi vertices only; a site with none keeps its edges.
    #[default]
    Finite,
    /// Hull sites have `d = ∞`: their edges are never deleted.
    Infinite,
    /// Every cell clipped to the points' bbox enlarged by 10% per side.
    Clip,
}

impl HullPolicy {
    /// Parses `finite`, `infinite` or `clip`.
    pub fn parse(s: &str) -> Option<HullPolicy> {
        match s {
            "finite" => Some(HullPolicy::Finite),
            "infinite" => Some(HullPolicy::Infinite),
            "clip" => Some(HullPolicy::Clip),
            _ => None,
        }
    }

    /// The contract's name of the policy.
    pub fn name(self) -> &'static str {
        match self {
            HullPolicy::Finite => "finite",
            HullPolicy::Infinite => "infinite",
            HullPolicy::Clip => "clip",
        }
    }
}

impl fmt::Display for HullPolicy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An RNG edge that CR deleted, and why: `max(d_i, d_j) < length`.
/// All three values are `f64` approximations, for display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeletedEdge {
    /// The edge `(i, j)`, `i < j`, input indices.
    pub edge: (u32, u32),
    /// `|p_i p_j|`.
    pub length: f64,
    /// `d_i` (largest distance from `p_i` to its cell's vertices).
    pub d_i: f64,
    /// `d_j`.
    pub d_j: f64,
}

/// What [`cr`] returns.
#[derive(Clone, Debug, PartialEq)]
pub struct CrOutput {
    /// The kept RNG edges (input indices).
    pub graph: Graph,
    /// The deleted RNG edges with their reasons, sorted by edge.
    pub deleted: Vec<DeletedEdge>,
    /// `d_i` per input index as an `f64` (display only): `∞` where the site
    /// keeps its edges by the policy, `NaN` for a duplicate.
    pub d: Vec<f64>,
}

#[cfg(test)]
impl CrOutput {
    /// The kept edges as `usize` pairs, for comparing with the oracles.
    pub(crate) fn edge_list(&self) -> Vec<crate::Edge> {
        let e = self.graph.edges();
        e.iter().map(|&(i, j)| (i as usize, j as usize)).collect()
    }
}

/// Why CR could not run.
#[derive(Clone, Debug, PartialEq)]
pub enum CrError {
    /// The triangulation refused the points (non-finite, out of the exact
    /// domain, too many).
    Triangulation(TriangulationError),
}

impl fmt::Display for CrError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CrError::Triangulation(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for CrError {}

impl From<TriangulationError> for CrError {
    fn from(e: TriangulationError) -> Self {
        CrError::Triangulation(e)
    }
}

/// A site's Voronoi cell as the hull policy reads it: the one interpretation
/// of [`HullPolicy`], shared by CR (`d_i`, the farthest cell vertex) and
/// CRWN's `rho` (the nearest).
pub(crate) enum Cell {
    /// No cell vertex counts: `d_i = ∞`, never below any length.
    Infinite,
    /// The triangles `(i, a, b)` at the site: the cell's vertices are their
    /// circumcentres.
    Triangles(Vec<(VertexId, VertexId)>),
    /// Corners of the clipped cell (constructed).
    Corners(Vec<Point>),
}

/// The cells of a triangulation's sites under a hull policy.
pub(crate) struct Cells<'t> {
    t: &'t Triangulation,
    hull: HullPolicy,
    clip: Option<(lune_delaunay::Voronoi<'t>, BBox)>,
}

impl<'t> Cells<'t> {
    pub(crate) fn new(t: &'t Triangulation, hull: HullPolicy) -> Cells<'t> {
        let clip = match hull {
            HullPolicy::Clip => BBox::of_points(t.points()).map(|b| (t.voronoi(), b.expanded(0.1))),
            _ => None,
        };
        Cells { t, hull, clip }
    }

    /// The cell of site `v`; [`Cell::Infinite`] when it has no vertex that counts.
    pub(crate) fn cell(&self, v: VertexId) -> Cell {
        let t = self.t;
        let cell = match (self.hull, &self.clip) {
            (HullPolicy::Clip, Some((vor, b))) => Cell::Corners(vor.clip(v, *b)),
            (HullPolicy::Infinite, _) if t.is_hull_vertex(v) => Cell::Infinite,
            (HullPolicy::Clip, None) => Cell::Infinite,
            _ => Cell::Triangles(t.triangles_around(v).collect()),
        };
        match &cell {
            Cell::Corners(c) if c.is_empty() => Cell::Infinite,
            Cell::Triangles(c) if c.is_empty() => Cell::Infinite,
            _ => cell,
        }
    }

    /// The `f64` distances from site `v` to its cell's vertices (inexact
    /// constructions, for display and for `rho`), in the cell's order.
    pub(crate) fn distances(&self, v: VertexId, cell: &Cell) -> Vec<f64> {
        let t = self.t;
        let p = t.point(v);
        match cell {
            Cell::Infinite => Vec::new(),
            Cell::Triangles(tris) => tris
                .iter()
                .map(|&(a, b)| circumradius2(p, t.point(a), t.point(b)).sqrt())
                .collect(),
            Cell::Corners(cs) => cs.iter().map(|q| (q.x - p.x).hypot(q.y - p.y)).collect(),
        }
    }
}

/// CR on the points: triangulates ([`Algorithm::DivideAndConquer`]), then [`cr`].
///
/// # Errors
/// [`CrError::Triangulation`] if the points are refused.
pub fn cr_points(points: &[Point], hull: HullPolicy) -> Result<CrOutput, CrError> {
    let t = triangulate(points, Algorithm::DivideAndConquer)?;
    Ok(cr(&t, hull))
}

/// CR on a triangulation (see the module docs for the definition, the hull
/// policies, exactness and complexity).
///
/// # Arguments
/// `t`: the Delaunay triangulation of the sample; `hull`: the hull policy.
///
/// # Returns
/// The kept RNG edges, the deleted ones with `(length, d_i, d_j)`, and `d_i`
/// per site (all over input indices).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// use lune_reconstruct::cr::{cr, HullPolicy};
/// // A regular 12-gon: every side stays (d_i, the circumradius of the centre
/// // triangles, is the polygon's radius, longer than a side).
/// let pts: Vec<Point> = (0..12)
///     .map(|k| { let a = k as f64 * std::f64::consts::TAU / 12.0; Point::new(a.cos(), a.sin()) })
///     .collect();
/// let t = triangulate(&pts, Algorithm::default())?;
/// let out = cr(&t, HullPolicy::Finite);
/// assert_eq!(out.graph.len(), 12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn cr(t: &Triangulation, hull: HullPolicy) -> CrOutput {
    let rng = lune_graphs::rng(t);
    let n = t.points().len();
    let policy = Cells::new(t, hull);
    let mut d = vec![f64::NAN; n];
    let mut cells: Vec<Option<Cell>> = (0..n).map(|_| None).collect();
    // The cell of `v` with its farthest vertex first (the likeliest to decide
    // `d_v >= L` at once), and `d_v` for display.
    let cell_of = |v: usize, d: &mut Vec<f64>| -> Cell {
        let vid = VertexId::from_index(v);
        let mut cell = policy.cell(vid);
        let dist = policy.distances(vid, &cell);
        match (
            &mut cell,
            dist.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)),
        ) {
            (Cell::Triangles(c), Some((k, &m))) => {
                c.swap(0, k);
                d[v] = m;
            }
            (Cell::Corners(c), Some((k, &m))) => {
                c.swap(0, k);
                d[v] = m;
            }
            _ => d[v] = f64::INFINITY,
        }
        cell
    };
    let mut kept = Vec::with_capacity(rng.len());
    let mut deleted = Vec::new();
    for &(i, j) in rng.edges() {
        let (i, j) = (i as usize, j as usize);
        for v in [i, j] {
            if cells[v].is_none() {
                cells[v] = Some(cell_of(v, &mut d));
            }
        }
        let (pi, pj) = (
            t.point(VertexId::from_index(i)),
            t.point(VertexId::from_index(j)),
        );
        let below = |v: usize, pv: Point| -> bool {
            match cells[v].as_ref().expect("cell computed") {
                Cell::Infinite => false,
                Cell::Triangles(tris) => tris.iter().all(|&(a, b)| {
                    compare_circumradius(pv, t.point(a), t.point(b), pi, pj) == Ordering::Less
                }),
                Cell::Corners(cs) => cs.iter().all(|&c| {
                    compare_distance(pv, c, if v == i { pj } else { pi }) == Ordering::Less
                }),
            }
        };
        let delete = below(i, pi) && below(j, pj);
        if delete {
            let length = (pj.x - pi.x).hypot(pj.y - pi.y);
            deleted.push(DeletedEdge {
                edge: (i as u32, j as u32),
                length,
                d_i: d[i],
                d_j: d[j],
            });
        }
        kept.push(!delete);
    }
    // Sites not on any RNG edge: fill d for display.
    for v in t.vertices() {
        let v = v.index();
        if cells[v].is_none() {
            cells[v] = Some(cell_of(v, &mut d));
        }
    }
    CrOutput {
        graph: rng.filter(|k, _| kept[k]),
        deleted,
        d,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_oracle::delaunay::{hull_points, perturbed_delaunay_triangles};
    use proptest::prelude::*;

    /// CR by its definition, in exact rationals: the oracle RNG, the oracle
    /// (brute-force) Delaunay triangles as the Voronoi vertices of each cell,
    /// and the exact rational circumradius comparison.
    fn oracle_cr(pts: &[[f64; 2]], hull: HullPolicy) -> Vec<crate::Edge> {
        let rng = lune_oracle::graphs::rng(pts);
        let tris = perturbed_delaunay_triangles(pts);
        let on_hull = hull_points(pts);
        let below = |v: usize, i: usize, j: usize| -> bool {
            if hull == HullPolicy::Infinite && on_hull.contains(&v) {
                return false;
            }
            let at_v: Vec<&[usize; 3]> = tris.iter().filter(|t| t.contains(&v)).collect();
            !at_v.is_empty()
                && at_v.iter().all(|t| {
                    lune_oracle::predicates::compare_circumradius(
                        pts[t[0]], pts[t[1]], pts[t[2]], pts[i], pts[j],
                    ) == Ordering::Less
                })
        };
        rng.iter()
            .map(|&(i, j)| (i as usize, j as usize))
            .filter(|&(i, j)| !(below(i, i, j) && below(j, i, j)))
            .collect()
    }

    fn run(pts: &[[f64; 2]], hull: HullPolicy) -> CrOutput {
        let p: Vec<Point> = pts.iter().map(|&[x, y]| Point::new(x, y)).collect();
        cr_points(&p, hull).expect("valid input")
    }

    fn points_strategy() -> impl Strategy<Value = Vec<[f64; 2]>> {
        prop_oneof![
            prop::collection::vec(prop::array::uniform2(-100.0f64..100.0), 0..12),
            // Snapped to a coarse grid: cocircular and collinear ties, duplicates.
            prop::collection::vec(prop::array::uniform2((0i32..5).prop_map(f64::from)), 0..12),
            prop::collection::vec(
                prop::array::uniform2((0i32..9).prop_map(|k| f64::from(k) * 0.125)),
                0..11
            ),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::default())]
        #[test]
        fn cr_matches_the_exact_oracle(pts in points_strategy()) {
            for hull in [HullPolicy::Finite, HullPolicy::Infinite] {
                let out = run(&pts, hull);
                prop_assert_eq!(&out.edge_list(), &oracle_cr(&pts, hull), "hull {}", hull);
                let rng = lune_oracle::graphs::rng(&pts);
                prop_assert_eq!(out.edge_list().len() + out.deleted.len(), rng.len());
                for dlt in &out.deleted {
                    prop_assert!(dlt.d_i.max(dlt.d_j) <= dlt.length * (1.0 + 1e-9));
                }
            }
        }

        #[test]
        fn clip_keeps_a_subset_of_the_rng(pts in points_strategy()) {
            let out = run(&pts, HullPolicy::Clip);
            let rng = lune_oracle::graphs::rng(&pts);
            for e in &out.edge_list() {
                prop_assert!(rng.contains(&(e.0 as u32, e.1 as u32)));
            }
            prop_assert_eq!(out.edge_list().len() + out.deleted.len(), rng.len());
        }
    }

    #[test]
    fn empty_one_two_points() {
        for hull in [HullPolicy::Finite, HullPolicy::Infinite, HullPolicy::Clip] {
            assert!(run(&[], hull).edge_list().is_empty());
            assert!(run(&[[1.0, 2.0]], hull).edge_list().is_empty());
        }
        for hull in [HullPolicy::Finite, HullPolicy::Infinite] {
            assert_eq!(
                run(&[[0.0, 0.0], [1.0, 0.0]], hull).edge_list(),
                vec![(0, 1)]
            );
        }
        // Clip: each cell is half of the box [-0.1, 1.1] x [-0.1, 0.1]; its
        // farthest corner is sqrt(0.26) < 1 away: the edge is deleted (an
        // artefact of clipping, documented).
        let c = run(&[[0.0, 0.0], [1.0, 0.0]], HullPolicy::Clip);
        assert!(c.edge_list().is_empty());
        assert!((c.deleted[0].d_i - 0.26f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn collinear_keeps_the_path_unless_clipped() {
        let pts = [[0.0, 0.0], [3.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
        for hull in [HullPolicy::Finite, HullPolicy::Infinite] {
            assert_eq!(run(&pts, hull).edge_list(), vec![(0, 2), (1, 3), (2, 3)]);
        }
    }

    #[test]
    fn duplicates_are_in_no_edge() {
        let pts = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.5, 0.8], [-0.0, 0.0]];
        let out = run(&pts, HullPolicy::Finite);
        assert!(out
            .edge_list()
            .iter()
            .all(|&(i, j)| i != 2 && j != 2 && i != 4 && j != 4));
        assert!(out.d[2].is_nan());
    }

    #[test]
    fn every_small_subset_of_a_grid_matches_the_oracle() {
        // Exhaustive tie catalogue: every 4- and 5-point subset of the 3x3
        // grid (cocircular and collinear everywhere). Counts the RNG edges
        // whose length equals the circumradius of a triangle at an endpoint
        // (the tie `d_i = |p_i p_j|` of the rule), to show ties occur.
        let grid: Vec<[f64; 2]> = (0..9)
            .map(|k| [f64::from(k % 3), f64::from(k / 3)])
            .collect();
        let mut ties = 0;
        for mask in 0u32..512 {
            if !(4..=5).contains(&mask.count_ones()) {
                continue;
            }
            let pts: Vec<[f64; 2]> = (0..9)
                .filter(|k| mask >> k & 1 == 1)
                .map(|k| grid[k])
                .collect();
            for hull in [HullPolicy::Finite, HullPolicy::Infinite] {
                assert_eq!(
                    run(&pts, hull).edge_list(),
                    oracle_cr(&pts, hull),
                    "{pts:?} {hull}"
                );
            }
            let tris = perturbed_delaunay_triangles(&pts);
            for (i, j) in lune_oracle::graphs::rng(&pts) {
                let (i, j) = (i as usize, j as usize);
                ties += tris
                    .iter()
                    .filter(|t| t.contains(&i) || t.contains(&j))
                    .filter(|t| {
                        lune_oracle::predicates::compare_circumradius(
                            pts[t[0]], pts[t[1]], pts[t[2]], pts[i], pts[j],
                        ) == Ordering::Equal
                    })
                    .count();
            }
        }
        assert!(ties > 0);
    }

    #[test]
    fn a_lone_triangle_loses_its_edges_unless_hull_is_infinite() {
        // (0,0), (4,0), (0,3): RNG = the two legs (the hypotenuse has the
        // right-angle vertex in its lune); R = 5/2 < 3 and < 4: both legs go
        // under Finite, both stay under Infinite (all three are hull sites).
        let pts = [[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]];
        let f = run(&pts, HullPolicy::Finite);
        assert!(f.edge_list().is_empty());
        assert_eq!(f.deleted.len(), 2);
        assert_eq!(f.deleted[0].d_i, 2.5);
        assert_eq!(
            run(&pts, HullPolicy::Infinite).edge_list(),
            vec![(0, 1), (0, 2)]
        );
    }

    #[test]
    fn theorem_3_1_rng_holds_every_true_edge() {
        // Thesis Theorem 3.1: for an eps-sample of a smooth closed curve with
        // eps < 1/5, every curve edge is an RNG edge. Checked with lune's RNG
        // on every smooth closed catalog shape, and with the exact oracle RNG
        // on the smaller samples.
        for name in lune_workbench::sample::Shape::smooth_closed() {
            let p = lune_workbench::sample::Shape::named(name)
                .unwrap()
                .prepare();
            for seed in 0..3 {
                let s = p.adaptive(0.19, 0.3, seed).unwrap();
                let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
                let rng = lune_graphs::rng(&t);
                for &(i, j) in &s.edges {
                    assert!(
                        rng.contains(i as u32, j as u32),
                        "{name} seed {seed}: ({i}, {j})"
                    );
                }
                if s.points.len() <= 60 {
                    let pts: Vec<[f64; 2]> = s.points.iter().map(|q| [q.x, q.y]).collect();
                    let oracle = lune_oracle::graphs::rng(&pts);
                    for &(i, j) in &s.edges {
                        assert!(
                            oracle.contains(&(i as u32, j as u32)),
                            "{name} oracle ({i}, {j})"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn dense_circle_is_reconstructed_exactly() {
        let p = lune_workbench::sample::Shape::named("circle")
            .unwrap()
            .prepare();
        let s = p.uniform(200, 0.0, 1).unwrap();
        for hull in [HullPolicy::Finite, HullPolicy::Infinite, HullPolicy::Clip] {
            let out = cr_points(&s.points, hull).unwrap();
            assert_eq!(out.edge_list(), s.edges, "hull {hull}");
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(cr_points(&[Point::new(f64::NAN, 0.0)], HullPolicy::Finite).is_err());
        // A span no power of two fits (1e300 beside 1) is no error since issue
        // 19 item 1: the predicates are exact on every finite input.
        assert!(cr_points(
            &[Point::new(1e300, 0.0), Point::new(0.0, 1.0)],
            HullPolicy::Finite
        )
        .is_ok());
    }
}
