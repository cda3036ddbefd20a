//! The Voronoi dual against its definition, on small random and grid inputs:
//! each Voronoi vertex is a point whose nearest sites include its triangle's
//! corners (exact, at the exact circumcentre), each cell's ring is the ring of
//! faces round its site with two rays exactly for hull sites, each ray's far
//! points are nearest to the ray's two sites, and the clipped cells tile the
//! box with every sample point in the cell of its nearest site.
//!
//! Case counts follow `PROPTEST_CASES` (default 256, a quarter of it here).

use lune_delaunay::{triangulate, Algorithm, BBox, Point, Triangulation, VoronoiVertex};
use lune_oracle::delaunay::compare_distance_q;
use lune_oracle::predicates::{circumcentre_q, point_q};
use proptest::prelude::*;
use std::cmp::Ordering;

fn dc(p: &[Point]) -> Triangulation {
    triangulate(p, Algorithm::DivideAndConquer).expect("valid input")
}

fn arr(p: Point) -> [f64; 2] {
    [p.x, p.y]
}

fn d2(a: Point, b: Point) -> f64 {
    (a.x - b.x).powi(2) + (a.y - b.y).powi(2)
}

/// Twice the signed area of a polygon.
fn area2(poly: &[Point]) -> f64 {
    (0..poly.len())
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            a.x * b.y - a.y * b.x
        })
        .sum()
}

/// `x` inside or on the convex ccw polygon, up to `tol` (a distance). Edges
/// shorter than `tol` are skipped: clipping can leave two vertices a rounding
/// apart, and the direction of such an edge is noise.
fn in_convex(poly: &[Point], x: Point, tol: f64) -> bool {
    (0..poly.len()).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let cross = (b.x - a.x) * (x.y - a.y) - (b.y - a.y) * (x.x - a.x);
        let len = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        len <= tol || cross >= -tol * len
    })
}

fn verify_voronoi(p: &[Point]) -> Result<(), TestCaseError> {
    let t = dc(p);
    let v = t.voronoi();
    prop_assert_eq!(v.num_vertices(), t.num_triangles());
    let sites: Vec<_> = t.vertices().collect();
    // 1. Voronoi vertices: at the exact circumcentre, the three corners are
    //    among the nearest sites; the f64 vertex is close to it.
    for (f, tri) in t.triangles().iter().enumerate() {
        let [a, b, c] = tri.map(|x| point_q(arr(t.point(x))));
        let centre = circumcentre_q(&a, &b, &c).expect("triangles are not degenerate");
        for &s in &sites {
            prop_assert_ne!(
                compare_distance_q(&centre, arr(t.point(s)), arr(t.point(tri[0]))),
                Ordering::Less,
                "site {} is closer to Voronoi vertex {} than its corners",
                s.index(),
                f
            );
        }
        let got = v.vertices()[f];
        let want = [
            num_traits::ToPrimitive::to_f64(&centre.0).unwrap(),
            num_traits::ToPrimitive::to_f64(&centre.1).unwrap(),
        ];
        let scale = 1.0 + want[0].abs().max(want[1].abs());
        prop_assert!(((got.x - want[0]).abs() + (got.y - want[1]).abs()) <= 1e-6 * scale);
    }
    // 2. Cells: ring = faces round the site, two consecutive rays iff hull site.
    let bbox = BBox::of_points(p).map(|b| b.expanded(0.5));
    let mut total = 0.0;
    for &s in &sites {
        let cell = v.cell(s);
        let inner: Vec<_> = cell
            .ring
            .iter()
            .filter_map(|x| match x {
                VoronoiVertex::Inner(f) => Some(*f),
                VoronoiVertex::Outer { .. } => None,
            })
            .collect();
        let around: Vec<_> = t.faces_around(s).collect();
        prop_assert_eq!(&inner, &around);
        let outer = cell.ring.len() - inner.len();
        if t.num_vertices() >= 2 && t.num_triangles() > 0 {
            prop_assert_eq!(outer, if t.is_hull_vertex(s) { 2 } else { 0 });
            prop_assert_eq!(cell.is_bounded(), !t.is_hull_vertex(s));
        }
        let k = cell.ring.len();
        for (i, x) in cell.ring.iter().enumerate() {
            if let VoronoiVertex::Outer {
                site,
                neighbor,
                direction,
            } = *x
            {
                prop_assert_eq!(site, s);
                let (ps, pn) = (t.point(site), t.point(neighbor));
                // Perpendicular to the hull edge.
                let dot = direction[0] * (pn.x - ps.x) + direction[1] * (pn.y - ps.y);
                prop_assert!(dot.abs() <= 1e-9 * d2(ps, pn));
                // The ray starts at the Voronoi vertex beside it in the ring
                // (before the first ray of the pair, after the second); without
                // triangles the bisector is a whole line through the midpoint.
                let c = if t.num_triangles() == 0 {
                    Point::new(0.5 * (ps.x + pn.x), 0.5 * (ps.y + pn.y))
                } else {
                    let beside = if matches!(cell.ring[(i + 1) % k], VoronoiVertex::Outer { .. }) {
                        cell.ring[(i + k - 1) % k]
                    } else {
                        cell.ring[(i + 1) % k]
                    };
                    let VoronoiVertex::Inner(f) = beside else {
                        return Err(TestCaseError::fail(
                            "a ray pair is not flanked by Voronoi vertices",
                        ));
                    };
                    prop_assert!(
                        t.triangle(f).contains(&neighbor),
                        "the ray starts at a triangle of its edge"
                    );
                    v.vertex(f)
                };
                let len = (direction[0].powi(2) + direction[1].powi(2)).sqrt();
                let far = Point::new(
                    c.x + 1e3 * direction[0] / len,
                    c.y + 1e3 * direction[1] / len,
                );
                for &w in &sites {
                    prop_assert!(
                        d2(far, t.point(w)) >= d2(far, ps) * (1.0 - 1e-9),
                        "ray of {}-{}",
                        site.index(),
                        neighbor.index()
                    );
                }
            }
        }
        if let Some(b) = bbox {
            total += area2(&v.clip(s, b));
        }
    }
    // 3. Clipped cells tile the box, and samples lie in their nearest site's cell.
    if let Some(b) = bbox {
        let box_area2 = 2.0 * (b.max.x - b.min.x) * (b.max.y - b.min.y);
        prop_assert!(
            (total - box_area2).abs() <= 1e-9 * box_area2,
            "{} vs {}",
            total,
            box_area2
        );
        let size = (b.max.x - b.min.x).max(b.max.y - b.min.y);
        let polys: Vec<_> = sites.iter().map(|&s| v.clip(s, b)).collect();
        for i in 0..7 {
            for j in 0..7 {
                let x = Point::new(
                    b.min.x + (i as f64 + 0.37) / 7.0 * (b.max.x - b.min.x),
                    b.min.y + (j as f64 + 0.61) / 7.0 * (b.max.y - b.min.y),
                );
                let xq = point_q(arr(x));
                let (k, &s) = sites
                    .iter()
                    .enumerate()
                    .min_by(|a, c| compare_distance_q(&xq, arr(t.point(*a.1)), arr(t.point(*c.1))))
                    .expect("a site");
                prop_assert!(
                    in_convex(&polys[k], x, 1e-9 * size),
                    "sample in the cell of its nearest site {}",
                    s.index()
                );
            }
        }
    }
    Ok(())
}

fn cases() -> ProptestConfig {
    let n = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse::<u32>().ok())
        .unwrap_or(256);
    ProptestConfig::with_cases((n / 4).max(1))
}

#[test]
fn square_with_centre() -> Result<(), TestCaseError> {
    let p = [(0., 0.), (2., 0.), (2., 2.), (0., 2.), (1., 1.)].map(|(x, y)| Point::new(x, y));
    verify_voronoi(&p)?;
    let t = dc(&p);
    let v = t.voronoi();
    let centre = t.representative(4);
    assert!(v.cell(centre).is_bounded());
    // The centre's cell is the square |x-1|+|y-1| <= 1 (corners at the edge midpoints).
    let poly = v.clip(
        centre,
        BBox {
            min: Point::new(-5., -5.),
            max: Point::new(5., 5.),
        },
    );
    assert!((area2(&poly) / 2.0 - 2.0).abs() < 1e-12);
    Ok(())
}

#[test]
fn collinear_cells_are_slabs() -> Result<(), TestCaseError> {
    let p: Vec<Point> = (0..5).map(|i| Point::new(i as f64, 0.0)).collect();
    verify_voronoi(&p)?;
    let t = dc(&p);
    let b = BBox {
        min: Point::new(-1., -1.),
        max: Point::new(5., 1.),
    };
    let poly = t.voronoi().clip(t.representative(2), b);
    assert!(
        (area2(&poly) / 2.0 - 2.0).abs() < 1e-12,
        "slab 1.5 <= x <= 2.5"
    );
    Ok(())
}

#[test]
fn lone_point_cell_is_the_plane() {
    let t = dc(&[Point::new(1., 1.)]);
    let v = t.voronoi();
    let cell = v.cell(t.representative(0));
    assert!(cell.ring.is_empty() && !cell.is_bounded());
    let b = BBox {
        min: Point::new(0., 0.),
        max: Point::new(3., 2.),
    };
    assert_eq!(v.clip(t.representative(0), b).len(), 4);
}

proptest! {
    #![proptest_config(cases())]

    #[test]
    fn random_cells_match_definition(v in prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 1..14)) {
        let p: Vec<Point> = v.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        verify_voronoi(&p)?;
    }

    #[test]
    fn grid_cells_match_definition(v in prop::collection::vec((0i32..5, 0i32..5), 1..16)) {
        let p: Vec<Point> = v.into_iter().map(|(x, y)| Point::new(x as f64, y as f64)).collect();
        verify_voronoi(&p)?;
    }
}

/// Each Voronoi vertex keyed by its triangle's sorted corners, with the bits
/// of the computed circumcentre.
fn keyed_centres(t: &Triangulation) -> Vec<([usize; 3], [u64; 2])> {
    let v = t.voronoi();
    let mut out: Vec<([usize; 3], [u64; 2])> = t
        .triangles()
        .iter()
        .zip(v.vertices())
        .map(|(tri, c)| {
            let mut k = tri.map(|x| x.index());
            k.sort_unstable();
            (k, [c.x.to_bits(), c.y.to_bits()])
        })
        .collect();
    out.sort_unstable();
    out
}

/// The circumcentre is computed from a canonical corner, so the two
/// algorithms (whose meshes list the corners of a triangle from different
/// edges) give bit-identical Voronoi vertices, not just equal triangles.
fn same_voronoi_bits(p: &[Point]) -> Result<(), TestCaseError> {
    let a = triangulate(p, Algorithm::DivideAndConquer).unwrap();
    let b = triangulate(p, Algorithm::BowyerWatson).unwrap();
    prop_assert_eq!(keyed_centres(&a), keyed_centres(&b));
    Ok(())
}

proptest! {
    #![proptest_config(cases())]

    #[test]
    fn dc_and_bw_voronoi_vertices_are_bit_identical(
        v in prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..200),
        shift in -40i32..40,
    ) {
        // Shifted far from the origin, where the corner a circumcentre is
        // computed from changes its rounding.
        let s = 2f64.powi(shift);
        let p: Vec<Point> = v.into_iter().map(|(x, y)| Point::new(x + s, y - s)).collect();
        same_voronoi_bits(&p)?;
    }
}

/// The Voronoi edges: one per Delaunay edge, in `edge_refs` order; a segment
/// between the two triangles of an interior edge, a ray from the one triangle
/// of a hull edge pointing away from that triangle's third corner, lines only
/// when there is no triangle (then one per path edge, through the midpoint,
/// perpendicular).
#[test]
fn voronoi_edges_by_kind() {
    use lune_delaunay::VoronoiEdge;
    let pts: Vec<Point> = (0..60)
        .map(|i| Point::new(((i * 7919) % 101) as f64, ((i * 104_729) % 97) as f64))
        .collect();
    let t = dc(&pts);
    let v = t.voronoi();
    let (mut segments, mut rays) = (0, 0);
    for ((e, edge), e2) in v.edges().zip(t.edge_refs()) {
        assert_eq!(e, e2);
        let (a, b) = (t.point(t.org(e)), t.point(t.dest(e)));
        match edge {
            VoronoiEdge::Segment { left, right } => {
                assert_eq!((Some(left), Some(right)), (t.left_face(e), t.right_face(e)));
                segments += 1;
            }
            VoronoiEdge::Ray { from, direction } => {
                // Away from the inner triangle's apex: (apex − a) · direction < 0.
                let [x, y, z] = t.triangle(from).map(|c| t.point(c));
                let apex = [x, y, z]
                    .into_iter()
                    .find(|&c| c != a && c != b)
                    .expect("a triangle has a third corner");
                let dot = (apex.x - a.x) * direction[0] + (apex.y - a.y) * direction[1];
                assert!(dot < 0.0, "ray points outward");
                assert_eq!((b.x - a.x) * direction[0] + (b.y - a.y) * direction[1], 0.0);
                rays += 1;
            }
            VoronoiEdge::Line { .. } => panic!("a line with triangles present"),
        }
    }
    assert_eq!(segments + rays, t.num_edges());
    assert_eq!(rays, t.hull().len());
    let line = dc(&[Point::new(0., 0.), Point::new(2., 2.), Point::new(4., 4.)]);
    let lines: Vec<VoronoiEdge> = line.voronoi().edges().map(|(_, e)| e).collect();
    assert_eq!(lines.len(), 2);
    for e in lines {
        let VoronoiEdge::Line { through, direction } = e else {
            panic!("collinear input gives lines, got {e:?}");
        };
        assert!(through == Point::new(1., 1.) || through == Point::new(3., 3.));
        assert_eq!(
            direction[0] + direction[1],
            0.0,
            "perpendicular to the diagonal"
        );
    }
}

/// `feature_size` is the distance from each site to its nearest Voronoi
/// vertex (`Voronoi::vertex`), bit for bit; the nearest neighbour without
/// triangles; 0 for a lone point; duplicates take their representative's.
#[test]
fn feature_size_is_the_distance_to_the_nearest_cell_vertex() {
    use lune_delaunay::construct::{circumradius, circumradius2, feature_size};
    let mut pts: Vec<Point> = (0..80)
        .map(|i| {
            Point::new(
                ((i * 7919) % 101) as f64 * 0.1,
                ((i * 104_729) % 97) as f64 * 0.1,
            )
        })
        .collect();
    pts.push(pts[3]);
    let t = dc(&pts);
    let vor = t.voronoi();
    let f = feature_size(&t);
    for (i, &fi) in f.iter().enumerate() {
        let v = t.representative(i);
        let p = t.point(v);
        let want = t
            .faces_around(v)
            .map(|face| {
                let q = vor.vertex(face);
                (q.x - p.x).hypot(q.y - p.y)
            })
            .fold(f64::INFINITY, f64::min);
        assert_eq!(fi.to_bits(), want.to_bits(), "point {i}");
        let r = t
            .triangles_around(v)
            .map(|(a, b)| circumradius(p, t.point(a), t.point(b)))
            .fold(f64::INFINITY, f64::min);
        assert!((r - fi).abs() <= 1e-9 * r, "{r} vs {fi}");
    }
    assert_eq!(f[pts.len() - 1], f[3]);
    let path = dc(&[Point::new(0., 0.), Point::new(3., 0.), Point::new(4., 0.)]);
    assert_eq!(feature_size(&path), vec![3., 1., 1.]);
    assert_eq!(feature_size(&dc(&[Point::new(5., 5.)])), vec![0.]);
    let (a, b, c) = (Point::new(0., 0.), Point::new(4., 0.), Point::new(0., 3.));
    assert_eq!(circumradius2(a, b, c), 6.25);
    assert_eq!(circumradius(a, b, c), 2.5);
}
