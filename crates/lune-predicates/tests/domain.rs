//! The domain and the power-of-two rescaling: tiny, subnormal, huge and mixed coordinates.

use core::cmp::Ordering;
use lune_oracle::predicates as oracle;
use lune_predicates::domain::{in_domain, Scale, MAX_DEGREE};
use lune_predicates::{self as lp, DiskSide, DomainError, Point};
use proptest::prelude::*;

fn pow2(e: i32) -> f64 {
    if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        pow2(-1022) * pow2(e + 1022)
    }
}

/// The span `H - G` of the non-zero coordinates exceeds the degree-6 domain's 342.
fn too_wide(pts: &[Point]) -> bool {
    let e: Vec<(i32, i32)> = pts
        .iter()
        .flat_map(|p| [p.x, p.y])
        .filter(|&x| x != 0.0)
        .map(lune_predicates::domain::exponents)
        .collect();
    let g = e.iter().map(|x| x.0).min().unwrap_or(0);
    let h = e.iter().map(|x| x.1).max().unwrap_or(0);
    h - g > 342
}

fn arr(p: Point) -> [f64; 2] {
    [p.x, p.y]
}

/// Every derived predicate on the first points of `pts`, scaled, against the oracle on the originals.
///
/// The scaled points must lie inside the domain unless the set spans more
/// binary orders than any power of two fits (then the scale is the identity,
/// and the predicates are exact on the points as they are).
fn check_scaled(pts: &[Point], scale: Scale) -> Result<(), TestCaseError> {
    let s: Vec<Point> = pts.iter().map(|&p| scale.apply(p)).collect();
    prop_assert!(
        in_domain(&s, MAX_DEGREE) || (scale.is_identity() && too_wide(pts)),
        "scaled points must be inside the domain"
    );
    for (&p, &q) in pts.iter().zip(&s) {
        prop_assert_eq!(scale.invert(q), p, "apply/invert must round-trip exactly");
    }
    let o: Vec<[f64; 2]> = pts.iter().map(|&p| arr(p)).collect();
    let (a, b, c, d, e) = (s[0], s[1], s[2], s[3], s[4]);
    prop_assert_eq!(
        lp::compare_distance(a, b, c),
        oracle::compare_distance(o[0], o[1], o[2])
    );
    prop_assert_eq!(
        lp::compare_lengths(a, b, c, d),
        oracle::compare_lengths(o[0], o[1], o[2], o[3])
    );
    prop_assert_eq!(
        lp::diametral_side(a, b, c).sign(),
        oracle::diametral_side(o[0], o[1], o[2])
    );
    prop_assert_eq!(
        lp::lune_side(a, b, c).sign(),
        oracle::lune_side(o[0], o[1], o[2])
    );
    prop_assert_eq!(
        lp::beta_lune_side(a, b, c, 1.5).sign(),
        oracle::beta_lune_side(o[0], o[1], o[2], 1.5)
    );
    prop_assert_eq!(
        lp::beta_circle_side(a, b, c, 1.7).sign(),
        oracle::beta_circle_side(o[0], o[1], o[2], 1.7)
    );
    prop_assert_eq!(
        lp::angle_sign(a, b, c),
        oracle::angle_sign(o[0], o[1], o[2])
    );
    prop_assert_eq!(
        lp::compare_circumradius(a, b, c, d, e),
        oracle::compare_circumradius(o[0], o[1], o[2], o[3], o[4])
    );
    let r = scale.apply_value(pts[4].x);
    prop_assert_eq!(
        lp::compare_distance_to(a, r, b),
        oracle::compare_distance_to(o[0], pts[4].x, o[1])
    );
    let orient = match lp::orient2d(a, b, c) {
        lp::Orientation::CounterClockwise => Ordering::Greater,
        lp::Orientation::Clockwise => Ordering::Less,
        lp::Orientation::Collinear => Ordering::Equal,
    };
    prop_assert_eq!(orient, oracle::orient2d(o[0], o[1], o[2]));
    let inc = match lp::in_circle(a, b, c, d) {
        lp::CircleSide::Inside => Ordering::Greater,
        lp::CircleSide::Outside => Ordering::Less,
        lp::CircleSide::On => Ordering::Equal,
    };
    prop_assert_eq!(inc, oracle::in_circle(o[0], o[1], o[2], o[3]));
    Ok(())
}

fn run(pts: &[Point]) {
    let scale = Scale::for_points(pts, MAX_DEGREE).expect("span fits");
    check_scaled(pts, scale).unwrap();
}

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

#[test]
fn coordinates_near_1e_minus_300_are_rescaled() {
    let t = 1e-300;
    let pts = [
        p(0.1 * t, 0.7 * t),
        p(3.3 * t, -1.1 * t),
        p(-2.0 * t, 5.5 * t),
        p(t, t),
        p(0.5 * t, -3.0 * t),
    ];
    let s = Scale::for_points(&pts, MAX_DEGREE).unwrap();
    assert!(s.exponent() > 800, "{s:?}");
    run(&pts);
}

#[test]
fn subnormal_coordinates_are_rescaled() {
    let u = f64::from_bits(1); // 2^-1074
    let pts = [
        p(0., 0.),
        p(3. * u, 0.),
        p(2. * u, 2. * u),
        p(-7. * u, 5. * u),
        p(11. * u, -13. * u),
    ];
    assert!(!in_domain(&pts, 2));
    run(&pts);
}

/// Outside the domain the floating-point arithmetic underflows: the squares
/// of subnormal values are 0, so the expansions would say `Equal` (they did
/// before issue 19 item 1). The filter's absolute term refuses to certify,
/// and the per-call domain test sends the call to the dyadic stage, which
/// answers right without rescaling; rescaled, the fast stages answer.
#[test]
fn subnormal_squares_underflow_outside_the_domain() {
    let u = f64::from_bits(1);
    let (c, x, r) = (p(0., 0.), p(3. * u, 0.), 2. * u);
    assert_eq!(
        oracle::compare_distance_to(arr(c), r, arr(x)),
        Ordering::Greater
    );
    assert_eq!(
        lp::stages::distance_to_filter(c, r, x),
        None,
        "an underflowing filter must abstain"
    );
    assert_eq!(
        lp::compare_distance_to(c, r, x),
        Ordering::Greater,
        "unscaled subnormals: the dyadic stage"
    );
    let s = Scale::for_points(&[c, x, p(r, 0.)], 2).unwrap();
    assert_eq!(
        lp::compare_distance_to(s.apply(c), s.apply_value(r), s.apply(x)),
        Ordering::Greater
    );
    let q = p(2. * u, 2. * u);
    assert_eq!(lp::compare_distance(c, x, q), Ordering::Greater);
}

#[test]
fn coordinates_near_1e150_are_rescaled_for_degree_six() {
    let t = 1e150;
    let pts = [
        p(0.1 * t, 0.7 * t),
        p(3.3 * t, -1.1 * t),
        p(-2.0 * t, 5.5 * t),
        p(t, t),
        p(0.5 * t, -3.0 * t),
    ];
    // Degree 6 would overflow (1e900); degree 2 allows |x| < 2^492 ≈ 1.3e148
    // (conservative: it keeps room for Dekker's splitter), so 1e150 is
    // rescaled for every degree, while 1e140 is inside for degree 2.
    assert!(!in_domain(&pts, 2));
    assert!(!in_domain(&pts, 6));
    assert!(in_domain(&pts.map(|q| p(q.x * 1e-10, q.y * 1e-10)), 2));
    let s = Scale::for_points(&pts, MAX_DEGREE).unwrap();
    assert!(s.exponent() < 0);
    run(&pts);
}

#[test]
fn circumradius_overflows_outside_the_domain_but_not_after_rescaling() {
    // R = 5e150, |pq| = 5e150 (1 + tiny): the unscaled products overflow to inf.
    let t = 2f64.powi(500);
    let (a, b, c) = (p(3. * t, 4. * t), p(-3. * t, 4. * t), p(5. * t, 0.));
    let (o, q) = (p(0., 0.), p(0., 5. * t));
    let want = oracle::compare_circumradius(arr(a), arr(b), arr(c), arr(o), arr(q));
    assert_eq!(want, Ordering::Equal);
    let s = Scale::for_points(&[a, b, c, o, q], MAX_DEGREE).unwrap();
    let [a, b, c, o, q] = [a, b, c, o, q].map(|x| s.apply(x));
    assert_eq!(lp::compare_circumradius(a, b, c, o, q), want);
}

/// Issue 19 item 1: a span no power of two fits is no error: the scale is
/// the identity and every predicate is exact on the points as they are.
#[test]
fn mixed_spans_keep_the_identity_and_stay_exact() -> Result<(), TestCaseError> {
    let pts = [
        p(1e150, 0.),
        p(1e-300, 1.),
        p(-1e200, 1e-200),
        p(3.0, f64::MIN_POSITIVE),
        p(f64::MAX, -f64::from_bits(1)),
    ];
    for d in [2, 4, 6] {
        assert_eq!(
            Scale::for_points(&pts, d),
            Ok(Scale::IDENTITY),
            "degree {d}"
        );
    }
    check_scaled(&pts, Scale::IDENTITY)?;
    // 1.0 with 0.1 (lowest bit 2^-56) and 1e100: rescaled for degree 2, identity for degree 6.
    let pts = [p(0.1, 1.0), p(1e100, 0.)];
    assert!(in_domain(&pts, 2) || !Scale::for_points(&pts, 2).unwrap().is_identity());
    assert!(Scale::for_points(&pts, 6).unwrap().is_identity());
    assert!(!in_domain(&pts, 6));
    Ok(())
}

#[test]
fn non_finite_points_are_an_error_not_a_panic() {
    let pts = [p(0., 0.), p(1., f64::INFINITY)];
    assert_eq!(
        Scale::for_points(&pts, 2),
        Err(DomainError::NotFinite { index: 1 })
    );
    assert!(!in_domain(&pts, 2));
}

#[test]
fn beta_predicates_inside_the_degree_six_domain() {
    // The extreme corners of the degree-6 domain: |coord| just below 2^163 and bits at 2^-179.
    let big = pow2(162) * 1.5;
    let fine = pow2(-179);
    let pts = [
        p(big, -big),
        p(-big, big * 0.75),
        p(fine * 3., big),
        p(big, fine),
        p(-big, -fine),
    ];
    assert!(in_domain(&pts, MAX_DEGREE));
    let o: Vec<[f64; 2]> = pts.iter().map(|&q| arr(q)).collect();
    for beta in [
        1.0,
        1.5,
        1.0 + f64::EPSILON,
        1e6,
        lune_predicates::domain::MAX_BETA,
    ] {
        let (a, b, c) = (pts[0], pts[1], pts[2]);
        assert_eq!(
            lp::beta_circle_side(a, b, c, beta).sign(),
            oracle::beta_circle_side(o[0], o[1], o[2], beta)
        );
        assert_eq!(
            lp::beta_lune_side(a, b, c, beta).sign(),
            oracle::beta_lune_side(o[0], o[1], o[2], beta)
        );
        assert_eq!(
            lp::compare_circumradius(a, b, c, pts[3], pts[4]),
            oracle::compare_circumradius(o[0], o[1], o[2], o[3], o[4])
        );
    }
    let _ = DiskSide::On;
}

proptest! {
    /// Random point sets with exponents anywhere in the f64 range: the scale
    /// exists (the identity for a span that fits no power of two), and every
    /// predicate on the scaled set answers the exact question about the
    /// original set.
    #[test]
    fn rescaled_predicates_match_the_oracle_everywhere(
        base in -1074i32..=800,
        coords in prop::collection::vec((any::<i64>(), 0u32..63, 0i32..200), 10),
    ) {
        let pts: Vec<Point> = coords
            .chunks(2)
            .map(|c| {
                let v = |(m, sh, k): (i64, u32, i32)| ((m >> sh) as f64 * pow2((base + k).min(1023 - 64))).max(-f64::MAX);
                p(v(c[0]), v(c[1]))
            })
            .collect();
        prop_assume!(pts.iter().all(|q| q.is_finite()));
        match Scale::for_points(&pts, MAX_DEGREE) {
            Ok(scale) => check_scaled(&pts, scale)?,
            Err(e) => prop_assert!(false, "unexpected error {e}"),
        }
    }
}
