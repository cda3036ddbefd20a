//! Issue 19 item 1: every finite point set triangulates, whatever the span
//! of its coordinates, and the triangulation is the exact (perturbed)
//! Delaunay triangulation of the oracle, with both algorithms.
//!
//! The sets here are the ones no power of two brings inside the predicates'
//! fast domain (a span of more than 342 binary orders): the two `printf`
//! reproductions of the issue, `1e200` beside `1e-200`, subnormals beside
//! `f64::MAX`, and proptest sets drawn from every binade.

mod common;

use common::*;
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use lune_oracle::delaunay as oracle;
use proptest::prelude::*;

/// Both algorithms, the checker, the exact empty-circle property, and the
/// O(n⁴) perturbed triangulation of the oracle (on at most 14 distinct points).
fn verify_both(p: &[Point]) -> Result<Triangulation, TestCaseError> {
    let t = triangulate(p, Algorithm::DivideAndConquer)
        .map_err(|e| TestCaseError::fail(format!("divide and conquer refused: {e}")))?;
    let bw = triangulate(p, Algorithm::BowyerWatson)
        .map_err(|e| TestCaseError::fail(format!("Bowyer–Watson refused: {e}")))?;
    t.check().map_err(|b| TestCaseError::fail(b.to_string()))?;
    bw.check().map_err(|b| TestCaseError::fail(b.to_string()))?;
    prop_assert_eq!(t.scale(), bw.scale());
    prop_assert_eq!(edges(&t), edges(&bw), "the two algorithms differ");
    let a = arr(p);
    let tris = triangles(&t);
    prop_assert_eq!(oracle::empty_circle_violations(&a, &tris), vec![]);
    if oracle::first_occurrences(&a).1.len() <= 14 {
        prop_assert_eq!(&tris, &oracle::perturbed_delaunay_triangles(&a));
        prop_assert_eq!(edges(&t), oracle::perturbed_delaunay_edges(&a));
    }
    for (i, q) in p.iter().enumerate() {
        prop_assert_eq!(t.scale().point_to_input(t.points()[i]), *q);
    }
    Ok(t)
}

/// `printf '0 0\n1 0\n1e-90 1\n' | lune triangulate -` and
/// `printf '0 0\n1.7976931348623157e308 0\n0 1\n' | lune triangulate -`
/// used to exit 2 (`DynamicRange`); both are one ccw triangle.
#[test]
fn issue19_item1_the_printf_reproductions_triangulate() -> TestResult {
    for p in [
        pts(&[(0., 0.), (1., 0.), (1e-90, 1.)]),
        pts(&[(0., 0.), (1.797_693_134_862_315_7e308, 0.), (0., 1.)]),
    ] {
        let t = run_ok(verify_both(&p))?;
        assert!(t.scale().is_identity());
        assert_eq!(triangles(&t), vec![[0, 1, 2]]);
        assert_eq!(edges(&t), vec![(0, 1), (0, 2), (1, 2)]);
    }
    Ok(())
}

/// `1e200` beside `1e-200`: a small square near the origin, a huge one
/// around it, and points mixing both scales in one coordinate pair.
#[test]
fn issue19_item1_mixed_scales_triangulate_exactly() -> TestResult {
    let (s, b) = (1e-200, 1e200);
    let p = pts(&[
        (0., 0.),
        (s, 0.),
        (0., s),
        (s, s),
        (-b, -b),
        (b, -b),
        (b, b),
        (-b, b),
        (s, b),
        (b, s),
        (-s, -b),
        (f64::MAX, f64::MAX),
        (-f64::MAX, f64::from_bits(1)),
        (f64::from_bits(3), -f64::MAX),
    ]);
    run_ok(verify_both(&p)).map(|_| ())
}

fn run_ok<T>(r: Result<T, TestCaseError>) -> Result<T, Box<dyn std::error::Error>> {
    r.map_err(|e| e.to_string().into())
}

/// A coordinate from any binade `2^-1074 … 2^1023`, or a special value.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (-64i32..64, -1074i32..=1016).prop_map(|(m, e)| {
            let f = if e >= -1022 {
                f64::from_bits(((e + 1023) as u64) << 52)
            } else {
                f64::from_bits(1u64 << (e + 1074))
            };
            f64::from(m) * f
        }),
        1 => prop::sample::select(vec![0.0, -0.0, f64::MAX, -f64::MAX, f64::from_bits(1), 1.0, 1e200, -1e-200]),
    ]
}

/// Points from every binade; with probability 1/2 a small integer grid at
/// one extreme scale (ties: collinear and cocircular) is mixed in.
fn mixed_points(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec((coordinate(), coordinate()), 1..max),
        prop::collection::vec((0i32..4, 0i32..4), 0..6),
        -1074i32..=1010,
    )
        .prop_map(|(v, grid, e)| {
            let f = if e >= -1022 {
                f64::from_bits(((e + 1023) as u64) << 52)
            } else {
                f64::from_bits(1u64 << (e + 1074))
            };
            v.into_iter()
                .map(|(x, y)| Point::new(x, y))
                .chain(
                    grid.into_iter()
                        .map(|(x, y)| Point::new(f64::from(x) * f, f64::from(y) * f)),
                )
                .collect()
        })
}

proptest! {
    #![proptest_config(cases(16))]

    #[test]
    fn issue19_item1_every_finite_set_is_the_perturbed_triangulation(p in mixed_points(10)) {
        verify_both(&p)?;
    }
}
