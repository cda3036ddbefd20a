//! Inputs from the `predicates` fuzz target (`fuzz/`), as named tests.
//!
//! Paste the `Debug` of a failing `PredicateCase` (printed by the target and
//! by `cargo fuzz fmt predicates <artifact>`) below; it calls
//! [`check_predicate`], the target's property in short: the predicate on the
//! points rescaled by `domain::Scale::for_points` (the identity for a set
//! that no power of two fits) equals the exact-rational oracle on the
//! original points.
//! The first tests are seeds of the fuzz corpus, kept as examples.

use core::cmp::Ordering;
use lune_oracle::predicates as oracle;
use lune_predicates::{self as lp, domain::Scale, CircleSide, Orientation, Point};

fn circle(s: CircleSide) -> Ordering {
    match s {
        CircleSide::Inside => Ordering::Greater,
        CircleSide::Outside => Ordering::Less,
        CircleSide::On => Ordering::Equal,
    }
}

/// The `predicates` fuzz target's property on one case (see the module docs).
fn check_predicate(name: &str, v: &[[f64; 2]], beta: f64, radius: f64) {
    let degree = match name {
        "in_circle" | "in_circle_perturbed" | "beta_lune_side" => 4,
        "beta_circle_side" | "compare_circumradius" => 6,
        _ => 2,
    };
    let mut dom: Vec<Point> = v.iter().map(|&p| Point::from(p)).collect();
    if name == "compare_distance_to" {
        dom.push(Point::new(radius, 0.0));
    }
    let s = Scale::for_points(&dom, degree).expect("every finite set has a scale");
    let p: Vec<Point> = v.iter().map(|&q| s.apply(Point::from(q))).collect();
    let r = s.apply_value(radius);
    let got = match name {
        "orient2d" => match lp::orient2d(p[0], p[1], p[2]) {
            Orientation::CounterClockwise => Ordering::Greater,
            Orientation::Clockwise => Ordering::Less,
            Orientation::Collinear => Ordering::Equal,
        },
        "in_circle" => circle(lp::in_circle(p[0], p[1], p[2], p[3])),
        "in_circle_perturbed" => circle(lp::in_circle_perturbed(p[0], p[1], p[2], p[3])),
        "compare_distance" => lp::compare_distance(p[0], p[1], p[2]),
        "compare_lengths" => lp::compare_lengths(p[0], p[1], p[2], p[3]),
        "diametral_side" => lp::diametral_side(p[0], p[1], p[2]).sign(),
        "angle_sign" => lp::angle_sign(p[0], p[1], p[2]),
        "lune_side" => lp::lune_side(p[0], p[1], p[2]).sign(),
        "beta_lune_side" => lp::beta_lune_side(p[0], p[1], p[2], beta).sign(),
        "beta_circle_side" => lp::beta_circle_side(p[0], p[1], p[2], beta).sign(),
        "compare_circumradius" => lp::compare_circumradius(p[0], p[1], p[2], p[3], p[4]),
        "compare_distance_to" => lp::compare_distance_to(p[0], r, p[1]),
        other => panic!("unknown predicate {other}"),
    };
    let want = match name {
        "orient2d" => oracle::orient2d(v[0], v[1], v[2]),
        "in_circle" => oracle::in_circle(v[0], v[1], v[2], v[3]),
        "in_circle_perturbed" => oracle::in_circle_perturbed(v[0], v[1], v[2], v[3]),
        "compare_distance" => oracle::compare_distance(v[0], v[1], v[2]),
        "compare_lengths" => oracle::compare_lengths(v[0], v[1], v[2], v[3]),
        "diametral_side" => oracle::diametral_side(v[0], v[1], v[2]),
        "angle_sign" => oracle::angle_sign(v[0], v[1], v[2]),
        "lune_side" => oracle::lune_side(v[0], v[1], v[2]),
        "beta_lune_side" => oracle::beta_lune_side(v[0], v[1], v[2], beta),
        "beta_circle_side" => oracle::beta_circle_side(v[0], v[1], v[2], beta),
        "compare_circumradius" => oracle::compare_circumradius(v[0], v[1], v[2], v[3], v[4]),
        _ => oracle::compare_distance_to(v[0], radius, v[1]),
    };
    assert_eq!(
        got,
        want,
        "{name} on {v:?} (beta {beta}, radius {radius}, scale 2^{})",
        s.exponent()
    );
}

/// Seed `corpus/predicates/kettner-00`: three points a few ulps off a lattice line.
#[test]
fn seed_orient2d_near_lattice_line() {
    check_predicate(
        "orient2d",
        &[
            [-23.999999999999993, 535.9999999999966],
            [-3.999999999999951, 520.0000000000131],
            [-38.9999999999995, 548.0000000000043],
        ],
        1.0,
        0.0,
    );
}

/// Seed `corpus/predicates/tie-01`: four lattice-circle points, translated by ~2^26, kicked by ulps.
#[test]
fn seed_in_circle_far_translated_lattice_circle() {
    check_predicate(
        "in_circle",
        &[
            [-78203471.99999999, -25.000000000000007],
            [-78203471.99999997, -25.0],
            [-78203356.0, 33.000000000000014],
            [-78203412.00000003, 65.0],
        ],
        1.0,
        0.0,
    );
}

/// Coordinates `2^-1074` and `2^900` together: too wide for any power of two
/// at degree 2, so the scale is the identity, and the predicate is exact
/// there too (issue 19 item 1; this seed used to be reported, never evaluated).
#[test]
fn seed_out_of_domain_spread_is_evaluated_exactly() {
    let pts = [
        Point::new(f64::from_bits(1), 0.0),
        Point::new(0.0, 2f64.powi(900)),
        Point::new(1.0, 1.0),
    ];
    assert_eq!(Scale::for_points(&pts, 2), Ok(Scale::IDENTITY));
    check_predicate(
        "orient2d",
        &[[f64::from_bits(1), 0.0], [0.0, 2f64.powi(900)], [1.0, 1.0]],
        1.0,
        0.0,
    );
}
