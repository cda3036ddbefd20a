//! Bowyer–Watson against divide and conquer (identical output) and against the
//! exact oracles of `lune-oracle`, in bulk and one point at a time.
//!
//! "Identical" means: the same triangles (as sets of counter-clockwise
//! triples rotated to their smallest index), the same edges, the same
//! representatives, the same hull. Both algorithms use the same perturbed
//! in-circle test, so this must hold on every input, degenerate or not.
//!
//! Case counts follow `PROPTEST_CASES` (default 256; an eighth of it for the
//! tests against the O(n⁴) brute force). Long mode:
//! `PROPTEST_CASES=20000 cargo test -p lune-delaunay --release --test bowyer_watson`.

mod common;

use common::*;
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, TriangulationError, VertexId};
use lune_oracle::delaunay as oracle;
use proptest::prelude::*;

fn bw(p: &[Point]) -> Triangulation {
    triangulate(p, Algorithm::BowyerWatson).expect("valid input")
}

/// Everything the public API reports, in canonical form.
#[derive(Debug, PartialEq, Eq)]
struct Canon {
    triangles: Vec<[usize; 3]>,
    edges: Vec<(usize, usize)>,
    rep: Vec<usize>,
    hull: Vec<usize>,
    duplicates: usize,
    neighbours: Vec<Vec<usize>>,
}

fn canon(t: &Triangulation) -> Canon {
    Canon {
        triangles: triangles(t),
        edges: edges(t),
        rep: (0..t.points().len())
            .map(|i| t.representative(i).index())
            .collect(),
        hull: t.hull().into_iter().map(VertexId::index).collect(),
        duplicates: t.duplicate_count(),
        // Neighbour rings, ccw; a hull vertex's ring starts at the next hull
        // vertex, an interior vertex's anywhere (rotated to its smallest here).
        neighbours: t
            .vertices()
            .map(|v| {
                let mut r: Vec<usize> = t.neighbors(v).map(VertexId::index).collect();
                if !t.is_hull_vertex(v) {
                    let k = (0..r.len()).min_by_key(|&k| r[k]).unwrap_or(0);
                    r.rotate_left(k);
                }
                r
            })
            .collect(),
    }
}

/// Bulk Bowyer–Watson passes the checker and equals divide and conquer.
fn same_as_dc(p: &[Point]) -> Result<Triangulation, TestCaseError> {
    let t = bw(p);
    t.check()
        .map_err(|b| TestCaseError::fail(format!("bw: {b}")))?;
    let d = dc(p);
    prop_assert_eq!(canon(&t), canon(&d));
    Ok(t)
}

/// [`same_as_dc`] plus the O(n⁴) brute force of the perturbed triangulation.
fn same_as_oracle(p: &[Point]) -> Result<(), TestCaseError> {
    let t = same_as_dc(p)?;
    let a = arr(p);
    prop_assert_eq!(triangles(&t), oracle::perturbed_delaunay_triangles(&a));
    prop_assert_eq!(edges(&t), oracle::perturbed_delaunay_edges(&a));
    Ok(())
}

/// Insert `p` one point at a time into `start` (built from `p[..k]`),
/// checking after every insertion when `check_each`; the result must equal
/// divide and conquer on all of `p`.
fn one_by_one(
    p: &[Point],
    k: usize,
    algo: Algorithm,
    check_each: bool,
) -> Result<(), TestCaseError> {
    let mut t = triangulate(&p[..k], algo).expect("valid input");
    for (i, &q) in p.iter().enumerate().skip(k) {
        let v = t
            .insert(q)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(v, t.representative(i));
        prop_assert_eq!(t.points().len(), i + 1);
        if check_each {
            t.check()
                .map_err(|b| TestCaseError::fail(format!("after inserting point {i}: {b}")))?;
        }
    }
    t.check().map_err(|b| TestCaseError::fail(b.to_string()))?;
    prop_assert_eq!(canon(&t), canon(&dc(p)));
    Ok(())
}

/// A fixed pseudo-random permutation of `0..n` (xorshift Fisher–Yates).
fn permutation(n: usize, seed: u64) -> Vec<usize> {
    let mut s = seed | 1;
    let mut v: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        v.swap(i, (s % (i as u64 + 1)) as usize);
    }
    v
}

// ---------------------------------------------------------------------------
// Degenerate catalogue
// ---------------------------------------------------------------------------

#[test]
fn empty_one_two_points() -> TestResult {
    run(same_as_oracle(&[]))?;
    run(same_as_oracle(&pts(&[(3., 4.)])))?;
    run(same_as_oracle(&pts(&[(1., 0.), (0., 0.)])))?;
    run(same_as_oracle(&pts(&[(1., 0.), (1., 0.), (1., 0.)])))?;
    Ok(())
}

#[test]
fn three_points_ccw_cw_collinear() -> TestResult {
    for p in [
        pts(&[(0., 0.), (1., 0.), (0., 1.)]),
        pts(&[(0., 0.), (0., 1.), (1., 0.)]),
        pts(&[(0., 0.), (2., 2.), (1., 1.)]),
    ] {
        run(same_as_oracle(&p))?;
    }
    Ok(())
}

#[test]
fn collinear_then_one_off_the_line() -> TestResult {
    for (dx, dy) in [(1., 0.), (0., 1.), (1., 1.), (3., -7.)] {
        let mut p: Vec<Point> = (0..40)
            .map(|i| ((i * 17) % 40) as f64)
            .map(|k| Point::new(k * dx, k * dy))
            .collect();
        run(same_as_dc(&p).map(|_| ()))?;
        assert!(bw(&p).triangles().is_empty());
        // One point off the line: a fan over the whole path.
        p.push(Point::new(5.0 * dx - dy, 5.0 * dy + dx));
        let t = run(same_as_dc(&p).map(|_| ()));
        t?;
        assert_eq!(bw(&p).num_triangles(), 39);
        // Then more on the line, beyond both ends and in between.
        p.extend([
            Point::new(-3.0 * dx, -3.0 * dy),
            Point::new(50.0 * dx, 50.0 * dy),
            Point::new(2.5 * dx, 2.5 * dy),
        ]);
        run(same_as_oracle(&p[..12]))?;
        run(same_as_dc(&p).map(|_| ()))?;
        run(one_by_one(&p, 0, Algorithm::BowyerWatson, true))?;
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
        (0.5, 0.5),
    ]);
    let t = bw(&p);
    assert_eq!(t.duplicate_count(), 4);
    assert_eq!(t.representative(4).index(), 0, "-0 equals 0");
    assert_eq!(t.representative(7).index(), 6);
    run(same_as_oracle(&p))?;
    run(one_by_one(&p, 0, Algorithm::BowyerWatson, true))?;
    // Many copies of a grid, in an order that puts late copies first in space.
    let g: Vec<Point> = (0..300)
        .map(|i| Point::new(((i * 7) % 5) as f64, ((i * 3) % 4) as f64))
        .collect();
    run(same_as_dc(&g).map(|_| ()))?;
    run(one_by_one(&g, 0, Algorithm::BowyerWatson, false))
}

#[test]
fn square_grid_cocircular_ties() -> TestResult {
    // The O(n⁴) oracle on a 4 × 5 grid; identity with divide and conquer on larger ones.
    let p: Vec<Point> = (0..4)
        .flat_map(|i| (0..5).map(move |j| Point::new(i as f64, j as f64)))
        .collect();
    run(same_as_oracle(&p))?;
    let p: Vec<Point> = (0..8)
        .flat_map(|i| (0..8).map(move |j| Point::new(i as f64, j as f64)))
        .collect();
    run(same_as_dc(&p).map(|_| ()))?;
    let big: Vec<Point> = (0..70)
        .flat_map(|i| (0..70).map(move |j| Point::new(j as f64, i as f64)))
        .collect();
    run(same_as_dc(&big).map(|_| ()))?;
    run(one_by_one(&big, 0, Algorithm::BowyerWatson, false))
}

#[test]
fn cocircular_lattice_points() -> TestResult {
    let small = lattice_circle(5 * 5 * 13); // 24 points
    run(same_as_oracle(&small))?;
    let mut with_centre = small.clone();
    with_centre.push(Point::new(0., 0.));
    run(same_as_dc(&with_centre).map(|_| ()))?;
    let big = lattice_circle(5 * 5 * 13 * 13 * 17);
    assert!(big.len() > 60);
    run(same_as_dc(&big).map(|_| ()))?;
    run(one_by_one(&big, 0, Algorithm::BowyerWatson, true))?;
    let perm = permutation(big.len(), 7);
    let shuffled: Vec<Point> = perm.iter().map(|&i| big[i]).collect();
    run(one_by_one(&shuffled, 3, Algorithm::DivideAndConquer, true))
}

#[test]
fn points_on_a_float_circle() -> TestResult {
    let n = 500;
    let p: Vec<Point> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            Point::new(a.cos(), a.sin())
        })
        .collect();
    run(same_as_dc(&p).map(|_| ()))?;
    run(one_by_one(&p, 0, Algorithm::BowyerWatson, false))
}

#[test]
fn scaled_from_tiny_to_huge_and_far_from_the_origin() -> TestResult {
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
    for e in [-30, -9, 0, 9, 30] {
        let s = 2f64.powi(e * 3);
        let p: Vec<Point> = base.iter().map(|q| Point::new(q.x * s, q.y * s)).collect();
        run(same_as_oracle(&p))?;
    }
    let o = 1e15;
    let p: Vec<Point> = (0..12)
        .flat_map(|i| (0..12).map(move |j| Point::new(o + i as f64, o + j as f64)))
        .collect();
    run(same_as_dc(&p).map(|_| ()))
}

/// Kettner et al., "Classroom examples of robustness problems in geometric
/// computations", CGTA 40(1), 2008: points within a few ulps of a line.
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
    run(same_as_dc(&p).map(|_| ()))?;
    run(one_by_one(&p, 0, Algorithm::BowyerWatson, true))?;
    let (a, b) = (Point::new(0.1, 0.3), Point::new(17.3, 12.7));
    let q: Vec<Point> = (0..60)
        .map(|i| {
            let t = i as f64 / 59.0;
            Point::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y))
        })
        .collect();
    run(same_as_dc(&q).map(|_| ()))?;
    run(same_as_oracle(&q[..12]))?;
    run(one_by_one(&q, 0, Algorithm::BowyerWatson, true))
}

/// Points outside the hull on every side, in an order that grows the hull
/// each time (every insertion is a hull insertion with a long visible chain).
#[test]
fn growing_hull_spiral() -> TestResult {
    let p: Vec<Point> = (0..400)
        .map(|i| {
            let a = i as f64 * 2.399_963; // golden angle
            let r = 1.0 + i as f64;
            Point::new(r * a.cos(), r * a.sin())
        })
        .collect();
    run(same_as_dc(&p).map(|_| ()))?;
    run(one_by_one(&p, 0, Algorithm::BowyerWatson, false))
}

#[test]
fn insert_into_divide_and_conquer_result() -> TestResult {
    let p: Vec<Point> = (0..200)
        .map(|i| Point::new(((i * 7919) % 211) as f64, ((i * 104_729) % 199) as f64))
        .collect();
    for k in [0, 1, 2, 3, 50, 199] {
        run(one_by_one(&p, k, Algorithm::DivideAndConquer, k >= 50))?;
    }
    Ok(())
}

#[test]
fn insert_bad_point_is_a_typed_error_and_changes_nothing() -> TestResult {
    let mut t = bw(&pts(&[(0., 0.), (1., 0.), (0., 1.)]));
    let before = canon(&t);
    assert_eq!(
        t.insert(Point::new(f64::NAN, 0.)),
        Err(TriangulationError::NonFinite { index: 3 })
    );
    assert_eq!(canon(&t), before);
    assert_eq!(t.points().len(), 3);
    t.check()?;
    // Issue 19 item 1: at the identity scale every finite point is accepted,
    // far outside the fast domain or not (it used to be OutOfDomain).
    assert_eq!(t.insert(Point::new(0., 1e300)), Ok(VertexId::from_index(3)));
    assert_eq!(
        t.insert(Point::new(1e-300, f64::from_bits(1))),
        Ok(VertexId::from_index(4))
    );
    t.check()?;
    assert_eq!(
        canon(&t),
        canon(&bw(&pts(&[
            (0., 0.),
            (1., 0.),
            (0., 1.),
            (0., 1e300),
            (1e-300, 5e-324)
        ])))
    );
    // A rescaled triangulation refuses a point its scale cannot carry exactly.
    let f = 2f64.powi(700);
    let mut big = bw(&pts(&[(0., 0.), (f, 0.), (0., f)]));
    assert!(!big.scale().is_identity());
    let before = canon(&big);
    assert_eq!(
        big.insert(Point::new(f64::from_bits(1), 0.)),
        Err(TriangulationError::OutOfDomain { index: 3 })
    );
    assert_eq!(canon(&big), before);
    let bad = pts(&[(0., 0.), (f64::INFINITY, 0.)]);
    assert_eq!(
        triangulate(&bad, Algorithm::BowyerWatson).err(),
        Some(TriangulationError::NonFinite { index: 1 })
    );
    Ok(())
}

/// The interactive page's use: a duplicate insertion returns the existing
/// vertex and is still recorded as an input point.
#[test]
fn insert_duplicate_returns_existing_vertex() -> TestResult {
    let mut t = bw(&pts(&[(0., 0.), (1., 0.), (0., 1.), (1., 1.)]));
    assert_eq!(t.insert(Point::new(1., 0.))?, VertexId::from_index(1));
    assert_eq!(t.insert(Point::new(0.5, 0.25))?, VertexId::from_index(5));
    assert_eq!(t.insert(Point::new(0.5, 0.25))?, VertexId::from_index(5));
    assert_eq!(t.duplicate_count(), 2);
    t.check()?;
    Ok(())
}

// ---------------------------------------------------------------------------
// Property tests
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(cases(8))]

    #[test]
    fn random_small_is_the_perturbed_triangulation(p in random_points(10)) {
        same_as_oracle(&p)?;
    }

    #[test]
    fn grid_small_is_the_perturbed_triangulation(p in grid_points(12)) {
        same_as_oracle(&p)?;
    }

    #[test]
    fn cocircular_small_is_the_perturbed_triangulation(p in cocircular_points(2)) {
        // The O(n⁴) oracle: at most 10 points (8 or more of them cocircular).
        same_as_oracle(&p[p.len().saturating_sub(10)..])?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::default())]

    #[test]
    fn random_medium_equals_divide_and_conquer(p in random_points(300)) {
        same_as_dc(&p)?;
    }

    #[test]
    fn grid_medium_equals_divide_and_conquer(p in grid_points(300)) {
        same_as_dc(&p)?;
    }

    #[test]
    fn cocircular_medium_equals_divide_and_conquer(p in cocircular_points(60)) {
        same_as_dc(&p)?;
    }

    #[test]
    fn clustered_equals_divide_and_conquer(p in clustered_points(200)) {
        same_as_dc(&p)?;
    }

    #[test]
    fn near_collinear_equals_divide_and_conquer(p in near_collinear_points(120)) {
        same_as_dc(&p)?;
    }

    #[test]
    fn one_by_one_in_input_order_equals_bulk(p in grid_points(60), k in 0usize..8) {
        let k = k.min(p.len());
        one_by_one(&p, k, Algorithm::BowyerWatson, true)?;
    }

    #[test]
    fn one_by_one_in_random_order_equals_bulk(p in random_points(80), seed in any::<u64>()) {
        let q: Vec<Point> = permutation(p.len(), seed).into_iter().map(|i| p[i]).collect();
        one_by_one(&q, 0, Algorithm::BowyerWatson, false)?;
        prop_assert_eq!(canon(&bw(&q)), canon(&dc(&q)));
    }

    #[test]
    fn one_by_one_into_divide_and_conquer(p in cocircular_points(30), k in 0usize..30) {
        let k = k.min(p.len());
        one_by_one(&p, k, Algorithm::DivideAndConquer, true)?;
    }

    #[test]
    fn one_by_one_near_collinear(p in near_collinear_points(40)) {
        one_by_one(&p, 0, Algorithm::BowyerWatson, true)?;
    }
}
