//! Constructions from the triangulation's points: circumcentres,
//! circumradii, a local feature-size estimate.
//!
//! These are *inexact constructions* (CGAL's "exact predicates, inexact
//! constructions"): `f64` values a few ulps off the true ones (more for
//! slivers). Use them to draw, to report and to order work; never to decide
//! topology, which the exact predicates of `lune-predicates` do. The
//! Voronoi diagram's edges ([`Voronoi::edges`](crate::Voronoi::edges),
//! [`VoronoiEdge`](crate::VoronoiEdge)) are constructions of the same kind.
//!
//! Every value is in the triangulation's internal units (see
//! [`Triangulation::points`]); [`Triangulation::scale`] maps coordinates and
//! lengths back to the input's.
//!
//! # Range
//! For input inside the predicates' fast domain (after the triangulation's
//! rescaling: all but extreme data) these values are finite. For a set that
//! spans more binary orders of magnitude than any power of two fits (kept at
//! the identity scale, `prepare`), products of coordinates can overflow: a
//! circumcentre or circumradius may be `±∞` or NaN, and a tiny triangle's
//! may lose all precision to underflow. The triangulation itself is exact
//! whatever these values are; consumers that use them must check
//! `is_finite()`.

use crate::triangulation::{FaceId, Triangulation};
use lune_predicates::{lexicographic, Point};

/// Circumcentre of the ccw triangle `a, b, c` (an inexact construction):
/// the Voronoi vertex [`Voronoi::vertex`](crate::Voronoi::vertex) gives for that face, bit for bit.
///
/// Computed relative to the lexicographically smallest corner (the triple is
/// rotated first, which keeps it counter-clockwise), so the rounded result
/// depends on the three points only, not on which corner the mesh happens
/// to list first: both triangulation algorithms give bit-identical Voronoi
/// vertices, and so do the constructions built on them (crust, CR's `clip`).
///
/// ```
/// use lune_delaunay::construct::circumcentre;
/// use lune_delaunay::{triangulate, Algorithm, FaceId, Point};
/// let pts = [Point::new(0., 0.), Point::new(3., 0.1), Point::new(1., 2.), Point::new(2.5, 2.5)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// let v = t.voronoi();
/// for f in 0..t.num_triangles() {
///     let [a, b, c] = t.triangle(FaceId::from_index(f)).map(|x| t.point(x));
///     assert_eq!(circumcentre(a, b, c), v.vertices()[f]);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn circumcentre(a: Point, b: Point, c: Point) -> Point {
    let (a, b, c) = if lexicographic(a, b).is_le() && lexicographic(a, c).is_le() {
        (a, b, c)
    } else if lexicographic(b, c).is_le() {
        (b, c, a)
    } else {
        (c, a, b)
    };
    let (bx, by) = (b.x - a.x, b.y - a.y);
    let (cx, cy) = (c.x - a.x, c.y - a.y);
    let b2 = bx * bx + by * by;
    let c2 = cx * cx + cy * cy;
    let d = 2.0 * (bx * cy - by * cx);
    Point::new(a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d)
}

/// Squared circumradius of the triangle `a, b, c`,
/// `|ab|² |ac|² |bc|² / (4 O²)` with `O = (b − a) × (c − a)`, as an `f64`
/// (an inexact construction; `∞` when the float `O` is 0, e.g. a collinear
/// triple). No square root and no division but one: cheap enough for hot
/// loops that only order triangles. The rounding depends on which corner is
/// `a` (the differences are taken from it).
///
/// ```
/// use lune_delaunay::{construct::circumradius2, Point};
/// let r2 = circumradius2(Point::new(0., 0.), Point::new(2., 0.), Point::new(0., 2.));
/// assert_eq!(r2, 2.0);
/// assert_eq!(circumradius2(Point::new(0., 0.), Point::new(1., 1.), Point::new(2., 2.)), f64::INFINITY);
/// ```
#[inline]
pub fn circumradius2(a: Point, b: Point, c: Point) -> f64 {
    let (abx, aby) = (b.x - a.x, b.y - a.y);
    let (acx, acy) = (c.x - a.x, c.y - a.y);
    let (bcx, bcy) = (c.x - b.x, c.y - b.y);
    let o = abx * acy - aby * acx;
    if o == 0.0 {
        f64::INFINITY
    } else {
        (abx * abx + aby * aby) * (acx * acx + acy * acy) * (bcx * bcx + bcy * bcy) / (4.0 * o * o)
    }
}

/// Circumradius of the triangle `a, b, c`: `√`[`circumradius2`] (an inexact
/// construction; `∞` for a collinear triple).
#[inline]
pub fn circumradius(a: Point, b: Point, c: Point) -> f64 {
    circumradius2(a, b, c).sqrt()
}

/// A local feature-size estimate at every input point: the distance from
/// the site to the nearest vertex of its Voronoi cell, i.e. the smallest
/// circumradius of its Delaunay triangles, measured as
/// `hypot(circumcentre − site)` (an inexact construction).
///
/// For samples of a smooth curve this is the thesis's estimate of the local
/// feature size (the distance to the medial axis, which the Voronoi vertices
/// of a dense sample approach). A site with no triangle (collinear input)
/// takes the distance to its nearest Delaunay neighbour; a lone site takes 0.
///
/// # Returns
/// One value per input point, indexed by input index (a duplicate gets its
/// representative's value), in internal units.
///
/// # Complexity
/// O(n): a circumcentre per triangle, then each site's ring.
///
/// # Example
/// ```
/// use lune_delaunay::{construct::feature_size, triangulate, Algorithm, Point};
/// let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(0., 2.), Point::new(0., 0.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// let f = feature_size(&t);
/// assert_eq!(f, vec![2f64.sqrt(); 4]); // one triangle, centre (1, 1)
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn feature_size(t: &Triangulation) -> Vec<f64> {
    let centres: Vec<Point> = t
        .triangles()
        .iter()
        .map(|&[a, b, c]| circumcentre(t.point(a), t.point(b), t.point(c)))
        .collect();
    let centre = |f: FaceId| centres[f.index()];
    let n = t.points().len();
    let mut f = vec![0.0; n];
    for v in t.vertices() {
        let p = t.point(v);
        let dist = |q: Point| (q.x - p.x).hypot(q.y - p.y);
        let mut best = t
            .faces_around(v)
            .map(|face| dist(centre(face)))
            .fold(f64::INFINITY, f64::min);
        if !best.is_finite() {
            best = t
                .neighbors(v)
                .map(|u| dist(t.point(u)))
                .fold(f64::INFINITY, f64::min);
        }
        f[v.index()] = if best.is_finite() { best } else { 0.0 };
    }
    (0..n).map(|i| f[t.representative(i).index()]).collect()
}
