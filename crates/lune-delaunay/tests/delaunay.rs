//! Divide and conquer against the exact oracles of `lune-oracle`, on the
//! degenerate catalogue and on proptest inputs (random, grid-snapped,
//! clustered, cocircular, near-collinear).
//!
//! Case counts follow `PROPTEST_CASES` (default 256). Long mode:
//! `PROPTEST_CASES=100000 cargo test -p lune-delaunay --release`.

mod common;

use common::*;
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, TriangulationError, VertexId};
use lune_oracle::delaunay as oracle;
use proptest::prelude::*;

/// Checker, exact empty-circle property, hull, vertex map: everything that
/// does not need the O(n⁴) oracle.
///
/// Inputs above 400 points get the checker only (exact local Delaunay
/// everywhere plus a convex hull, which by the Delaunay lemma is the global
/// property); the rational oracles are too slow there.
fn verify(p: &[Point]) -> Result<Triangulation, TestCaseError> {
    let t = dc(p);
    t.check().map_err(|b| TestCaseError::fail(b.to_string()))?;
    if p.len() > 400 {
        return Ok(t);
    }
    let a = arr(p);
    let tris = triangles(&t);
    let v = oracle::empty_circle_violations(&a, &tris);
    prop_assert!(
        v.is_empty(),
        "empty-circle violations: {:?}",
        &v[..v.len().min(5)]
    );
    let (rep, distinct) = oracle::first_occurrences(&a);
    for (i, &r) in rep.iter().enumerate() {
        prop_assert_eq!(t.representative(i).index(), r);
    }
    prop_assert_eq!(t.num_vertices(), distinct.len());
    prop_assert_eq!(t.duplicate_count(), p.len() - distinct.len());
    let verts: Vec<usize> = t.vertices().map(VertexId::index).collect();
    prop_assert_eq!(&verts, &distinct);
    if tris.is_empty() {
        prop_assert_eq!(edges(&t), oracle::sorted_path(&a));
    } else {
        prop_assert_eq!(edges(&t), oracle::edges_of_triangles(&tris));
    }
    if p.len() <= 120 {
        let mut hull: Vec<usize> = t.hull().into_iter().map(VertexId::index).collect();
        hull.sort_unstable();
        let expected = oracle::hull_points(&a);
        prop_assert_eq!(&hull, &expected);
        for v in t.vertices() {
            prop_assert_eq!(
                t.is_hull_vertex(v),
                expected.binary_search(&v.index()).is_ok()
            );
        }
    }
    Ok(t)
}

/// [`verify`] plus the O(n⁴) brute force of the perturbed triangulation.
fn verify_canonical(p: &[Point]) -> Result<(), TestCaseError> {
    let t = verify(p)?;
    let a = arr(p);
    prop_assert_eq!(triangles(&t), oracle::perturbed_delaunay_triangles(&a));
    prop_assert_eq!(edges(&t), oracle::perturbed_delaunay_edges(&a));
    Ok(())
}

// ---------------------------------------------------------------------------
// Degenerate catalogue
// ---------------------------------------------------------------------------

#[test]
fn empty_input() -> TestResult {
    let t = dc(&[]);
    assert_eq!(t.num_vertices(), 0);
    assert!(t.edges().is_empty() && t.triangles().is_empty() && t.hull().is_empty());
    t.check()?;
    Ok(())
}

#[test]
fn one_point() -> TestResult {
    let t = dc(&pts(&[(3., 4.)]));
    assert_eq!(t.num_vertices(), 1);
    assert!(t.edges().is_empty());
    assert_eq!(t.hull(), vec![VertexId::from_index(0)]);
    assert_eq!(t.neighbors(VertexId::from_index(0)).count(), 0);
    t.check()?;
    Ok(())
}

#[test]
fn two_points() -> TestResult {
    let t = dc(&pts(&[(1., 0.), (0., 0.)]));
    assert_eq!(edges(&t), vec![(0, 1)]);
    assert_eq!(
        t.hull().iter().map(|v| v.index()).collect::<Vec<_>>(),
        vec![1, 0]
    );
    t.check()?;
    Ok(())
}

#[test]
fn three_points_ccw_cw_collinear() -> TestResult {
    for p in [
        pts(&[(0., 0.), (1., 0.), (0., 1.)]),
        pts(&[(0., 0.), (0., 1.), (1., 0.)]),
        pts(&[(0., 0.), (2., 2.), (1., 1.)]),
    ] {
        run(verify_canonical(&p))?;
    }
    let t = dc(&pts(&[(0., 0.), (2., 2.), (1., 1.)]));
    assert!(t.triangles().is_empty());
    assert_eq!(edges(&t), vec![(0, 2), (1, 2)]);
    Ok(())
}

#[test]
fn collinear_horizontal_vertical_diagonal() -> TestResult {
    let n = 50;
    for (dx, dy) in [(1., 0.), (0., 1.), (1., 1.), (3., -7.)] {
        // Shuffled by a fixed permutation (i·17 mod n).
        let p: Vec<Point> = (0..n)
            .map(|i| ((i * 17) % n) as f64)
            .map(|k| Point::new(k * dx, k * dy))
            .collect();
        let t = dc(&p);
        assert!(t.triangles().is_empty());
        assert_eq!(t.num_edges(), n - 1);
        run(verify(&p).map(|_| ()))?;
    }
    Ok(())
}

#[test]
fn duplicates_first_occurrence_stands_for_all() -> TestResult {
    let p = pts(&[
        (0., 0.),
        (1., 0.),
        (0., 0.),
        (0., 1.),
        (-0.0, 0.0),
        (1., 0.),
        (0.5, 0.5),
    ]);
    let t = dc(&p);
    assert_eq!(t.duplicate_count(), 3);
    assert_eq!(t.representative(2).index(), 0);
    assert_eq!(t.representative(4).index(), 0, "-0 equals 0");
    assert_eq!(t.representative(5).index(), 1);
    assert_eq!(t.points().len(), 7);
    for (a, b) in t.edges() {
        assert!(![2, 4, 5].contains(&a.index()) && ![2, 4, 5].contains(&b.index()));
    }
    run(verify_canonical(&p))
}

#[test]
fn square_grid_cocircular_ties() -> TestResult {
    let p: Vec<Point> = (0..5)
        .flat_map(|i| (0..5).map(move |j| Point::new(i as f64, j as f64)))
        .collect();
    run(verify_canonical(&p))?;
    let big: Vec<Point> = (0..60)
        .flat_map(|i| (0..60).map(move |j| Point::new(j as f64, i as f64)))
        .collect();
    let t = run(verify(&big).map(|_| ()));
    t?;
    assert_eq!(dc(&big).num_triangles(), 2 * 59 * 59);
    Ok(())
}

#[test]
fn cocircular_lattice_points_are_the_perturbed_triangulation() -> TestResult {
    let small = lattice_circle(5 * 5 * 13); // 24 points
    assert!(small.len() >= 20);
    run(verify_canonical(&small))?;
    let mut with_centre = small.clone();
    with_centre.push(Point::new(0., 0.));
    run(verify_canonical(&with_centre))?;
    // r² = 5²·13²·17: many more cocircular points; checker (perturbed local
    // Delaunay everywhere, which certifies the unique perturbed result) and
    // the exact empty-circle property.
    let big = lattice_circle(5 * 5 * 13 * 13 * 17);
    assert!(big.len() > 60, "{}", big.len());
    run(verify(&big).map(|_| ()))
}

#[test]
fn points_on_a_float_circle() -> TestResult {
    let n = 200;
    let p: Vec<Point> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            Point::new(a.cos(), a.sin())
        })
        .collect();
    run(verify(&p).map(|_| ()))
}

#[test]
fn scaled_from_tiny_to_huge() -> TestResult {
    let base = pts(&[
        (0., 0.),
        (1., 0.),
        (1., 1.),
        (0., 1.),
        (0.5, 0.5),
        (0.25, 0.75),
        (2., 3.),
        (-1., 0.5),
    ]);
    let reference = triangles(&dc(&base));
    for e in [-30, -20, -9, 0, 9, 20, 30] {
        let s = 2f64.powi(e * 3);
        let p: Vec<Point> = base.iter().map(|q| Point::new(q.x * s, q.y * s)).collect();
        run(verify_canonical(&p))?;
        assert_eq!(
            triangles(&dc(&p)),
            reference,
            "power-of-two scaling keeps the triangulation"
        );
    }
    Ok(())
}

#[test]
fn far_from_the_origin() -> TestResult {
    let o = 1e15;
    let p: Vec<Point> = (0..10)
        .flat_map(|i| (0..10).map(move |j| Point::new(o + i as f64, o + j as f64)))
        .collect();
    run(verify(&p).map(|_| ()))?;
    let q = pts(&[
        (o, o),
        (o + 1., o),
        (o, o + 1.),
        (o + 1., o + 1.),
        (o + 0.5, o + 0.25),
    ]);
    run(verify_canonical(&q))
}

/// Kettner et al., "Classroom examples of robustness problems in geometric
/// computations" (CGTA 40(1), 2008): points within a few ulps of a line.
#[test]
fn near_collinear_kettner() -> TestResult {
    let u = f64::EPSILON / 2.0;
    let mut p = vec![
        Point::new(24.0, 24.0),
        Point::new(0.5, 0.5),
        Point::new(12.0, 12.0),
    ];
    for i in 0..16 {
        for j in 0..16 {
            p.push(Point::new(0.5 + i as f64 * u, 0.5 + j as f64 * u));
        }
    }
    run(verify(&p).map(|_| ()))?;
    // Points computed on the segment (a, b): rounding puts them just off it.
    let (a, b) = (Point::new(0.1, 0.3), Point::new(17.3, 12.7));
    let q: Vec<Point> = (0..40)
        .map(|i| {
            let t = i as f64 / 39.0;
            Point::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y))
        })
        .collect();
    run(verify(&q).map(|_| ()))?;
    run(verify_canonical(&q[..12]))
}

#[test]
fn non_finite_and_out_of_domain_are_typed_errors() {
    let bad = pts(&[(0., 0.), (f64::NAN, 0.)]);
    assert_eq!(
        triangulate(&bad, Algorithm::DivideAndConquer).err(),
        Some(TriangulationError::NonFinite { index: 1 })
    );
    let bad = pts(&[(f64::INFINITY, 0.)]);
    assert_eq!(
        triangulate(&bad, Algorithm::DivideAndConquer).err(),
        Some(TriangulationError::NonFinite { index: 0 })
    );
    // 2^0 and 2^997 in one set: no power of two brings both inside, and
    // since issue 19 item 1 that is no error: triangulated as given.
    let wide = pts(&[(0., 0.), (1., 1.), (1e300, 0.)]);
    let t = triangulate(&wide, Algorithm::DivideAndConquer).expect("every finite set");
    assert!(t.scale().is_identity());
    assert_eq!(triangles(&t), vec![[0, 2, 1]]);
}

/// Points times `2^600` and times `2^-900` (outside the domain, rescaled by
/// `triangulate`) give the triangulation of the unscaled points, with both
/// algorithms; the stored points are the scaled input, which the scale maps
/// back bit for bit.
#[test]
fn rescaled_input_gives_the_same_topology() -> TestResult {
    let base: Vec<Point> = (0..300)
        .map(|i| {
            Point::new(
                ((i * 7919) % 1009) as f64 / 64.0,
                ((i * 104_729) % 997) as f64 / 8.0,
            )
        })
        .chain([Point::new(1.0, 1.0), Point::new(1.0, 1.0)]) // a duplicate
        .collect();
    for algo in [Algorithm::DivideAndConquer, Algorithm::BowyerWatson] {
        let want = triangulate(&base, algo)?;
        assert!(want.scale().is_identity());
        assert_eq!(want.points(), &base[..]);
        for e in [600, -900, 200, -250] {
            let f = 2f64.powi(e);
            let input: Vec<Point> = base.iter().map(|p| Point::new(p.x * f, p.y * f)).collect();
            let t = triangulate(&input, algo)?;
            t.check()?;
            assert!(!t.scale().is_identity(), "2^{e} is outside the domain");
            assert_eq!(edges(&t), edges(&want), "2^{e}, {algo:?}");
            assert_eq!(triangles(&t), triangles(&want), "2^{e}, {algo:?}");
            assert_eq!(t.hull(), want.hull());
            assert_eq!(t.duplicate_count(), 1);
            for (p, q) in input.iter().zip(t.points()) {
                let back = t.scale().point_to_input(*q);
                assert_eq!(
                    (back.x.to_bits(), back.y.to_bits()),
                    (p.x.to_bits(), p.y.to_bits())
                );
                assert_eq!(t.scale().point_to_internal(*p), *q);
            }
            // Largest magnitude brought just below 2^1.
            let largest = t
                .points()
                .iter()
                .map(|p| p.x.abs().max(p.y.abs()))
                .fold(0.0, f64::max);
            assert!((1.0..2.0).contains(&largest), "{largest}");
        }
    }
    Ok(())
}

/// Insertion into a rescaled triangulation takes the point in the input's
/// units and stores it scaled: the same topology as inserting unscaled.
#[test]
fn insert_into_a_rescaled_triangulation() -> TestResult {
    let f = 2f64.powi(700);
    let base = pts(&[(0., 0.), (4., 0.), (0., 4.), (4., 4.)]);
    let big: Vec<Point> = base.iter().map(|p| Point::new(p.x * f, p.y * f)).collect();
    let (mut a, mut b) = (dc(&base), dc(&big));
    for p in [Point::new(1., 2.), Point::new(3., 0.5), Point::new(1., 2.)] {
        let va = a.insert(p)?;
        let vb = b.insert(Point::new(p.x * f, p.y * f))?;
        assert_eq!(va, vb);
    }
    b.check()?;
    assert_eq!(edges(&a), edges(&b));
    assert_eq!(
        b.scale().point_to_input(b.points()[5]),
        Point::new(3. * f, 0.5 * f)
    );
    // A point the scale cannot carry exactly (2^-1074 · 2^k underflows) is
    // refused, nothing changed; any other finite point is accepted, inside
    // the fast domain or not (issue 19 item 1).
    assert_eq!(
        b.insert(Point::new(f64::from_bits(1), 0.0)),
        Err(TriangulationError::OutOfDomain { index: 7 })
    );
    assert_eq!(b.points().len(), 7);
    assert!(b.insert(Point::new(1.0, 0.0)).is_ok());
    b.check()?;
    Ok(())
}

#[test]
fn neighbors_are_ccw_and_triangles_around_match() -> TestResult {
    let p: Vec<Point> = (0..30)
        .map(|i| Point::new(((i * 7919) % 101) as f64, ((i * 104729) % 97) as f64))
        .collect();
    let t = dc(&p);
    t.check()?;
    let tris: std::collections::BTreeSet<[usize; 3]> = triangles(&t).into_iter().collect();
    for v in t.vertices() {
        let nb: Vec<VertexId> = t.neighbors(v).collect();
        let mut count = 0;
        for (a, b) in t.triangles_around(v) {
            let tri = oracle::normalise_triangle([v.index(), a.index(), b.index()]);
            assert!(tris.contains(&tri), "triangle {tri:?} round {}", v.index());
            count += 1;
        }
        // Interior: as many triangles as neighbours; hull: one fewer.
        assert_eq!(count + usize::from(t.is_hull_vertex(v)), nb.len());
        if t.is_hull_vertex(v) {
            // The ring starts at the next hull vertex and ends at the previous one.
            let h = t.hull();
            let k = h.iter().position(|&x| x == v).expect("on hull");
            assert_eq!(nb[0], h[(k + 1) % h.len()]);
            assert_eq!(*nb.last().unwrap(), h[(k + h.len() - 1) % h.len()]);
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Property tests
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(cases(4))]

    #[test]
    fn random_small_is_the_perturbed_triangulation(p in random_points(10)) {
        verify_canonical(&p)?;
    }

    #[test]
    fn grid_small_is_the_perturbed_triangulation(p in grid_points(12)) {
        verify_canonical(&p)?;
    }
}

proptest! {
    #![proptest_config(cases(16))]

    #[test]
    fn cocircular_is_the_perturbed_triangulation(p in cocircular_points(3)) {
        verify_canonical(&p)?;
    }
}

proptest! {
    #![proptest_config(cases(4))]

    #[test]
    fn random_medium_has_empty_circles(p in random_points(50)) {
        verify(&p)?;
    }

    #[test]
    fn grid_medium_has_empty_circles(p in grid_points(50)) {
        verify(&p)?;
    }

    #[test]
    fn clustered_has_empty_circles(p in clustered_points(40)) {
        verify(&p)?;
    }

    #[test]
    fn input_order_does_not_matter(p in grid_points(40), seed in any::<u64>()) {
        let t = dc(&p);
        // Reverse-and-rotate permutation: same point set, other indices.
        let n = p.len();
        let k = if n == 0 { 0 } else { (seed as usize) % n };
        let perm: Vec<usize> = (0..n).map(|i| (n - 1 - i + k) % n.max(1)).collect();
        let q: Vec<Point> = perm.iter().map(|&i| p[i]).collect();
        let u = dc(&q);
        // Compare as sets of point pairs (indices differ, duplicates pick other representatives).
        let key = |t: &Triangulation| {
            let mut v: Vec<[u64; 4]> = t.edges().into_iter().map(|(a, b)| {
                let (pa, pb) = (t.point(a), t.point(b));
                let (x, y) = if (pa.x, pa.y) < (pb.x, pb.y) { (pa, pb) } else { (pb, pa) };
                [(x.x + 0.0).to_bits(), (x.y + 0.0).to_bits(), (y.x + 0.0).to_bits(), (y.y + 0.0).to_bits()]
            }).collect();
            v.sort_unstable();
            v
        };
        prop_assert_eq!(key(&t), key(&u));
    }
}
