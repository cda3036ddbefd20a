//! The conservative crust (Dey–Mehlhorn–Ramos 1999): Gabriel edges whose
//! diametral disk holds no Voronoi vertex.

use crate::gabriel::is_gabriel;
use crate::mesh::{Mesh, NO_FACE};
use crate::search::DiskSearch;
use crate::Graph;
use core::cmp::Ordering;
use lune_delaunay::{Point, Triangulation};
use lune_predicates::{compare_lengths, diametral_side, DiskSide};

/// 2^300 (checked in the tests).
const FAR: f64 = 2.037_035_976_334_486e90;
/// 2^537 (checked in the tests).
const GRID: f64 = 4.498_913_794_543_196_4e161;

/// A computed Voronoi vertex (an inexact construction) made safe for the exact
/// degree-2 `diametral_side` against in-domain sites, or `None` when it cannot lie in any
/// diametral disk of the sites.
///
/// The sites are inside lune-predicates' degree-6 domain (|x| < 2^163), so their diametral
/// disks are inside |x| < 2^164: a vertex that is not finite (the circumcentre of a nearly
/// flat triangle overflows, or is NaN) or has a coordinate of magnitude at least 2^300 is
/// outside all of them. Otherwise each coordinate is rounded to a multiple of 2^-537, the
/// granularity of the degree-2 domain (an error below 4e-162, far below the construction's
/// own rounding error relative to the site spacing), so that the predicate is exact on the
/// rounded vertex.
fn voronoi_vertex_in_domain(c: Point) -> Option<Point> {
    let near = |x: f64| x.abs() < FAR; // false for NaN and infinities
    if !(near(c.x) && near(c.y)) {
        return None;
    }
    let snap = |x: f64| (x * GRID).round() / GRID;
    Some(Point::new(snap(c.x), snap(c.y)))
}

/// The conservative crust of the triangulation's points.
///
/// # Definition and choices
/// lune's reading of Dey, Mehlhorn and Ramos: a Delaunay edge `pq` is kept iff
/// it is a Gabriel edge (its dual Voronoi edge crosses the segment `pq`) and
/// its CLOSED diametral disk `D` contains no Voronoi vertex (no computed
/// circumcentre of any Delaunay triangle). This is the "Gabriel graph
/// filtered by empty Voronoi balls" of the thesis. The paper's bounding box
/// (added to handle boundaries) is not used: only the finite Voronoi
/// vertices count.
///
/// # Algorithm
/// Gabriel candidates; reject if the circumcentre of an incident triangle is
/// in `D`; otherwise search every triangle incident to a site of the open
/// disk `B(p, 4|pq|)` (complete disk search, crate docs). Why that suffices:
/// a triangle with exact circumcentre `w ∈ D` and radius `R` has its
/// vertices at distance `R ≤ |pw|` (empty circle, `p` a site) from `w`, so
/// within `2|pw| < 2|pq|` of `p`; a computed circumcentre `w'` within `|pq|`
/// of the exact one keeps them within `4|pq|`.
///
/// # Exactness
/// Circumcentres are *inexact* constructions; given them, the tests are the
/// exact [`diametral_side`] and [`compare_lengths`] (on points scaled by 4,
/// exact). Completeness holds when every computed circumcentre is within
/// `|pq|` of the exact one, which fails only for extreme slivers.
///
/// # Complexity
/// O(n) expected after the triangulation for uniform points.
///
/// # References
/// T. K. Dey, K. Mehlhorn and E. A. Ramos, "Curve reconstruction: connecting
/// dots with good reason", Computational Geometry 15(4):229–244, 2000
/// (SoCG 1999).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// let pts: Vec<Point> = (0..12)
///     .map(|i| { let a = i as f64 * std::f64::consts::TAU / 12.0; Point::new(a.cos(), 0.5 * a.sin()) })
///     .collect();
/// let t = triangulate(&pts, Algorithm::default())?;
/// let g = lune_graphs::conservative_crust(&t);
/// assert!(g.is_subgraph_of(&lune_graphs::gabriel(&t)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn conservative_crust(t: &Triangulation) -> Graph {
    let m = Mesh::new(t);
    // Each face's Voronoi vertex made safe for the predicate once, not per test.
    let centres: Vec<Option<Point>> = t
        .voronoi()
        .vertices()
        .iter()
        .map(|&c| voronoi_vertex_in_domain(c))
        .collect();
    let mut search = DiskSearch::new(m.n());
    let mut edges = Vec::new();
    m.for_each_edge(|a, b, s| {
        if !is_gabriel(&m, a, b, s) {
            return;
        }
        let (pa, pb) = (m.pt(a), m.pt(b));
        let in_d = |f: u32| {
            f != NO_FACE && {
                // A circumcentre that is not finite or huge lies outside every diametral
                // disk of in-domain sites; the exact predicate must not see it.
                centres[f as usize].is_some_and(|c| diametral_side(pa, pb, c) != DiskSide::Outside)
            }
        };
        if in_d(m.face[s]) || in_d(m.face[m.prev(a, s)]) {
            return;
        }
        let around = |v: u32| m.range(v).any(|slot| in_d(m.face[slot]));
        if around(a) {
            return;
        }
        let (sa, sb) = (
            Point::new(4.0 * pa.x, 4.0 * pa.y),
            Point::new(4.0 * pb.x, 4.0 * pb.y),
        );
        let found = search.any(
            |v| m.neighbors(v).iter().copied(),
            a,
            |v| compare_lengths(pa, m.pt(v), sa, sb) == Ordering::Less,
            around,
        );
        if !found {
            edges.push((a, b));
        }
    });
    m.graph(edges)
}

#[cfg(test)]
mod tests {
    use super::{voronoi_vertex_in_domain, FAR, GRID};
    use lune_delaunay::Point;

    #[test]
    fn domain_constants_are_powers_of_two() {
        assert_eq!(FAR, 2f64.powi(300));
        assert_eq!(GRID, 2f64.powi(537));
        assert_eq!(
            voronoi_vertex_in_domain(Point::new(2f64.powi(300), 0.0)),
            None
        );
        assert!(voronoi_vertex_in_domain(Point::new(2f64.powi(299), 0.0)).is_some());
        // 2^-537 stays, half of it rounds to 0 or 2^-537, a third of it to 0.
        let g = 2f64.powi(-537);
        assert_eq!(
            voronoi_vertex_in_domain(Point::new(g, -g)),
            Some(Point::new(g, -g))
        );
        assert_eq!(
            voronoi_vertex_in_domain(Point::new(g / 3.0, 1.5)),
            Some(Point::new(0.0, 1.5))
        );
        assert_eq!(voronoi_vertex_in_domain(Point::new(f64::NAN, 0.0)), None);
        assert_eq!(
            voronoi_vertex_in_domain(Point::new(0.0, f64::INFINITY)),
            None
        );
    }
}
