//! The Voronoi diagram, read from the triangulation's quad-edge through `rot`.
//!
//! The dual of the Delaunay triangulation: a Voronoi vertex per triangle (its
//! circumcentre), a Voronoi edge per Delaunay edge (the slot `rot(e)` runs
//! from the right face of `e` to its left face), and a cell per site (the
//! dual face of a vertex: its `onext` ring read as the faces on the left of
//! each edge). Nothing is stored beyond the circumcentres.
//!
//! # Exactness
//! The *combinatorics* (which Voronoi vertices bound which cell, in which
//! order) are exact: they are the triangulation's. The circumcentres, ray
//! directions and clipped polygons are *inexact constructions* in `f64`
//! (a few ulps off); never decide topology from them.
//!
//! # Unbounded cells
//! The cell of a hull site is unbounded. Its ring holds, where the outer face
//! would be, two [`VoronoiVertex::Outer`] entries: the points at infinity of
//! the two Voronoi rays dual to the two hull edges at that site. No far point
//! is made up; use [`Voronoi::clip`] to draw. [`Voronoi::edges`] lists the
//! diagram's edges: segments, rays (dual to hull edges) and, when all points
//! are collinear, whole lines ([`VoronoiEdge`]).

use crate::construct::circumcentre;
use crate::quadedge::EdgeRef;
use crate::triangulation::{FaceId, Triangulation, VertexId};
use lune_predicates::Point;

/// A corner of a Voronoi cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VoronoiVertex {
    /// The circumcentre of a triangle (see [`Voronoi::vertex`]).
    Inner(FaceId),
    /// The point at infinity of the Voronoi ray between the cells of `site`
    /// and `neighbor` (dual to the hull edge `site`–`neighbor`), in the
    /// outward direction `direction`, perpendicular to that edge (inexact
    /// only through the subtraction of the coordinates).
    Outer {
        /// The site whose cell this is.
        site: VertexId,
        /// The other site of the hull edge.
        neighbor: VertexId,
        /// Outward direction of the ray, `(dx, dy)`, not normalised.
        direction: [f64; 2],
    },
}

/// The cell of one site: its corners, counter-clockwise round the site.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// The site.
    pub site: VertexId,
    /// Corners in ccw order. For a hull site, two consecutive
    /// [`VoronoiVertex::Outer`] entries stand for the unbounded part.
    /// Empty for a lone point (its cell is the plane).
    pub ring: Vec<VoronoiVertex>,
}

impl Cell {
    /// `true` if every corner is a Voronoi vertex (the site is interior).
    pub fn is_bounded(&self) -> bool {
        !self.ring.is_empty()
            && self
                .ring
                .iter()
                .all(|v| matches!(v, VoronoiVertex::Inner(_)))
    }
}

/// A Voronoi edge, the dual of one Delaunay edge `e = a → b` (an *inexact
/// construction* in its directions and points; which kind it is, and which
/// Voronoi vertices it joins, is exact: the triangulation's topology).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VoronoiEdge {
    /// Dual to an interior edge: the segment between the Voronoi vertices of
    /// the triangles on its left and on its right ([`Voronoi::vertex`]).
    Segment {
        /// The triangle on the left of `e`.
        left: FaceId,
        /// The triangle on the right of `e`.
        right: FaceId,
    },
    /// Dual to a hull edge: the ray from the Voronoi vertex of its one
    /// triangle, outward (away from that triangle, across the hull edge),
    /// perpendicular to the edge: `(b − a)` turned a quarter towards the outer face.
    Ray {
        /// The triangle on the edge's inner side; the ray starts at its Voronoi vertex.
        from: FaceId,
        /// Outward direction, `(dx, dy)`, not normalised (the edge's length).
        direction: [f64; 2],
    },
    /// No triangle at all (every point on one line): the whole bisector of
    /// the two consecutive points `a`, `b`.
    Line {
        /// The midpoint of `a` and `b`.
        through: Point,
        /// `(b − a)` turned a quarter counter-clockwise, not normalised.
        direction: [f64; 2],
    },
}

/// An axis-aligned box for clipping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BBox {
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
}

impl BBox {
    /// The bounding box of `points`, `None` if there are none.
    pub fn of_points(points: &[Point]) -> Option<BBox> {
        let first = *points.first()?;
        let mut b = BBox {
            min: first,
            max: first,
        };
        for p in points {
            b.min.x = b.min.x.min(p.x);
            b.min.y = b.min.y.min(p.y);
            b.max.x = b.max.x.max(p.x);
            b.max.y = b.max.y.max(p.y);
        }
        Some(b)
    }

    /// The box grown on each side by `fraction × max(width, height)`
    /// (inexact; the contract's `--hull clip` uses `fraction = 0.1`).
    /// A box of zero size grows by `fraction` instead.
    pub fn expanded(self, fraction: f64) -> BBox {
        let size = (self.max.x - self.min.x).max(self.max.y - self.min.y);
        let d = if size > 0.0 {
            fraction * size
        } else {
            fraction
        };
        BBox {
            min: Point::new(self.min.x - d, self.min.y - d),
            max: Point::new(self.max.x + d, self.max.y + d),
        }
    }
}

/// The Voronoi diagram of a [`Triangulation`]'s vertices.
#[derive(Clone, Debug)]
pub struct Voronoi<'a> {
    tri: &'a Triangulation,
    centres: Vec<Point>,
}

impl Triangulation {
    /// The Voronoi diagram, read from this triangulation through `rot`.
    pub fn voronoi(&self) -> Voronoi<'_> {
        Voronoi::new(self)
    }
}

impl<'a> Voronoi<'a> {
    fn new(tri: &'a Triangulation) -> Self {
        let centres = tri
            .triangles()
            .iter()
            .map(|&[a, b, c]| circumcentre(tri.point(a), tri.point(b), tri.point(c)))
            .collect();
        Voronoi { tri, centres }
    }

    /// The triangulation this diagram is the dual of.
    pub fn triangulation(&self) -> &'a Triangulation {
        self.tri
    }

    /// Number of Voronoi vertices (= number of triangles).
    pub fn num_vertices(&self) -> usize {
        self.centres.len()
    }

    /// Every Voronoi vertex, indexed like [`Triangulation::triangles`].
    pub fn vertices(&self) -> &[Point] {
        &self.centres
    }

    /// The Voronoi vertex of face `f`: its circumcentre (inexact construction).
    pub fn vertex(&self, f: FaceId) -> Point {
        self.centres[f.index()]
    }

    /// The Voronoi edge dual to the primal edge `e` (see [`VoronoiEdge`]).
    pub fn edge(&self, e: EdgeRef) -> VoronoiEdge {
        let t = self.tri;
        let (a, b) = (t.point(t.org(e)), t.point(t.dest(e)));
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        match (t.left_face(e), t.right_face(e)) {
            (Some(left), Some(right)) => VoronoiEdge::Segment { left, right },
            // The outer face is on the right: the ray leaves to the right of a → b.
            (Some(from), None) => VoronoiEdge::Ray {
                from,
                direction: [dy, -dx],
            },
            (None, Some(from)) => VoronoiEdge::Ray {
                from,
                direction: [-dy, dx],
            },
            (None, None) => VoronoiEdge::Line {
                through: Point::new(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)),
                direction: [-dy, dx],
            },
        }
    }

    /// Every Voronoi edge once, dual to [`Triangulation::edge_refs`] in that
    /// order: `(e, the edge dual to e)`.
    pub fn edges(&self) -> impl Iterator<Item = (EdgeRef, VoronoiEdge)> + '_ {
        self.tri.edge_refs().map(move |e| (e, self.edge(e)))
    }

    /// The cell of `site` (a duplicate maps to its representative).
    ///
    /// The ring follows the `onext` ring of the site: for each edge `e` out
    /// of it, the face on the left of `e` (`org(rot_inv(e))`), or, for the
    /// outer face, the two rays dual to the hull edges on either side of it.
    pub fn cell(&self, site: VertexId) -> Cell {
        let t = self.tri;
        let site = t.representative(site.index());
        let mut ring = Vec::new();
        for e in t.out_edges(site) {
            match t.left_face(e) {
                Some(f) => ring.push(VoronoiVertex::Inner(f)),
                None => {
                    // e = site → a has the outer face on its left: the ray
                    // dual to e points to e's left; the next edge's ray to its right.
                    let n = t.onext(e);
                    let (a, b) = (t.dest(e), t.dest(n));
                    let (s, pa, pb) = (t.point(site), t.point(a), t.point(b));
                    ring.push(VoronoiVertex::Outer {
                        site,
                        neighbor: a,
                        direction: [-(pa.y - s.y), pa.x - s.x],
                    });
                    ring.push(VoronoiVertex::Outer {
                        site,
                        neighbor: b,
                        direction: [pb.y - s.y, -(pb.x - s.x)],
                    });
                }
            }
        }
        Cell { site, ring }
    }

    /// The cell of `site` clipped to `bbox`, as a ccw polygon (inexact
    /// construction): `bbox` cut by the bisector half-plane of every Delaunay
    /// neighbour of the site (the cell is exactly their intersection).
    /// Empty if the site lies outside the box far enough for the cell to miss it.
    pub fn clip(&self, site: VertexId, bbox: BBox) -> Vec<Point> {
        let t = self.tri;
        let site = t.representative(site.index());
        let s = t.point(site);
        let mut poly = vec![
            bbox.min,
            Point::new(bbox.max.x, bbox.min.y),
            bbox.max,
            Point::new(bbox.min.x, bbox.max.y),
        ];
        let mut next = Vec::with_capacity(8);
        for nb in t.neighbors(site) {
            let p = t.point(nb);
            // Keep x with (x − m)·(p − s) ≤ 0, m the midpoint of s and p.
            let (nx, ny) = (p.x - s.x, p.y - s.y);
            let (mx, my) = (0.5 * (p.x + s.x), 0.5 * (p.y + s.y));
            let side = |q: Point| (q.x - mx) * nx + (q.y - my) * ny;
            next.clear();
            for i in 0..poly.len() {
                let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
                let (su, sv) = (side(u), side(v));
                if su <= 0.0 {
                    next.push(u);
                }
                if (su < 0.0 && sv > 0.0) || (su > 0.0 && sv < 0.0) {
                    let k = su / (su - sv);
                    next.push(Point::new(u.x + k * (v.x - u.x), u.y + k * (v.y - u.y)));
                }
            }
            std::mem::swap(&mut poly, &mut next);
            if poly.is_empty() {
                break;
            }
        }
        poly
    }
}
