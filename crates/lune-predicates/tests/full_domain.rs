//! Issue 19 item 1: every predicate exact for every finite `f64`, whatever
//! the span of its arguments, against the exact-rational oracle.
//!
//! The inputs here are the ones the fast domain (`lune_predicates::domain`)
//! excludes: coordinates drawn from every binade `2^-1074 … 2^1023`
//! (subnormals, `±0`, `±f64::MAX`, `f64::MIN_POSITIVE`), sets that mix
//! `1e200`-sized and `1e-200`-sized points, and near-degenerate
//! configurations (cocircular, collinear, equal distances, on a disk or a
//! beta-region boundary, moved by a few ulps) built at extreme scales, alone
//! or beside a far point. Every stage that answers (filter, error-free,
//! integer, exact) must agree with the oracle; the predicate always must.
//!
//! Case count: `PROPTEST_CASES` (default 256).

use core::cmp::Ordering;
use lune_oracle::predicates as oracle;
use lune_predicates::{self as lp, domain, stages, CircleSide, DiskSide, Orientation, Point};
use proptest::prelude::*;

type P = [f64; 2];

fn pt(p: P) -> Point {
    Point::new(p[0], p[1])
}

/// `2^e` exactly, for `-1074 ≤ e ≤ 1023`.
fn pow2(e: i32) -> f64 {
    if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (e + 1074))
    }
}

/// `x` moved by `k` ulps (finite in, finite out: stops at ±MAX).
fn ulps(x: f64, k: i32) -> f64 {
    let mut x = x;
    for _ in 0..k.abs() {
        let up = |v: f64| {
            if v == 0.0 {
                f64::from_bits(1)
            } else if v > 0.0 {
                f64::from_bits(v.to_bits() + 1)
            } else {
                f64::from_bits(v.to_bits() - 1)
            }
        };
        let next = if k > 0 { up(x) } else { -up(-x) };
        if next.is_finite() {
            x = next;
        }
    }
    x
}

/// A coordinate from any binade: a random significand of random length
/// times `2^e`, `e` anywhere in the range, or one of the special values.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (any::<i64>(), 0u32..63, -1074i32..=1023).prop_map(|(m, sh, e)| {
            let m = (m >> sh) as f64; // |m| < 2^63, rounded to 53 bits
            // m · 2^e in two exact steps when possible; clamp to finite.
            let v = m * pow2(e.min(960)) * pow2((e - e.min(960)).min(63));
            if v.is_finite() { v } else { f64::MAX.copysign(m) }
        }),
        1 => prop::sample::select(vec![
            0.0, -0.0, f64::MAX, -f64::MAX, f64::MIN_POSITIVE, -f64::MIN_POSITIVE,
            f64::from_bits(1), -f64::from_bits(1), f64::from_bits(3), 1.0, -1.0, 1e200, -1e-200,
        ]),
    ]
}

fn any_points(n: usize) -> impl Strategy<Value = Vec<P>> {
    prop::collection::vec((coordinate(), coordinate()).prop_map(|(x, y)| [x, y]), n)
}

/// Each point near `1e200` or near `1e-200` (`2^±664`), with random
/// significands: the mixed-scale sets of the issue.
fn two_scales(n: usize) -> impl Strategy<Value = Vec<P>> {
    prop::collection::vec((any::<bool>(), any::<i32>(), any::<i32>(), -8i32..8), n).prop_map(|v| {
        v.into_iter()
            .map(|(big, mx, my, k)| {
                let e = if big { 664 } else { -664 - 31 } + k;
                [f64::from(mx) * pow2(e), f64::from(my) * pow2(e)]
            })
            .collect()
    })
}

/// The 36 integer points of `x² + y² = 65²`, by index.
fn circle65() -> Vec<(i64, i64)> {
    let mut v = Vec::new();
    for x in -65i64..=65 {
        for y in -65i64..=65 {
            if x * x + y * y == 65 * 65 {
                v.push((x, y));
            }
        }
    }
    v
}

/// Near-degenerate sets at an extreme scale: `n` lattice points of the
/// circle of radius 65 (centre `(cx, cy)`, integers) times `2^e` for `e`
/// anywhere (the products stay finite and exact: subnormal multiples of
/// `2^-1074` included), each coordinate moved by `-1..=1` ulps with
/// probability 1/2; with probability 1/3 one point is replaced by a far one
/// (`2^±900`) so that the set also spans the whole range.
fn extreme_ties(n: usize) -> impl Strategy<Value = Vec<P>> {
    (
        prop::sample::subsequence((0..36usize).collect::<Vec<_>>(), n),
        -1074i32..=1000,
        -100i64..100,
        -100i64..100,
        prop::collection::vec((-1i32..=1, -1i32..=1), n),
        any::<bool>(),
        0u8..3,
        any::<bool>(),
    )
        .prop_map(|(idx, e, cx, cy, kicks, kick, far, far_big)| {
            let c = circle65();
            let f = pow2(e.min(1023 - 8));
            let mut v: Vec<P> = idx
                .iter()
                .zip(&kicks)
                .map(|(&i, &(kx, ky))| {
                    let (x, y) = ((c[i].0 + cx) as f64 * f, (c[i].1 + cy) as f64 * f);
                    if kick {
                        [ulps(x, kx), ulps(y, ky)]
                    } else {
                        [x, y]
                    }
                })
                .collect();
            if far == 0 {
                let g = if far_big { pow2(900) } else { pow2(-900) };
                v[0] = [3.0 * g, -5.0 * g];
            }
            v
        })
}

/// Collinear triples at an extreme scale: `a`, `a + k·v`, `a + l·v` with small
/// integers, times `2^e`, kicked by an ulp or not.
fn extreme_collinear() -> impl Strategy<Value = Vec<P>> {
    (
        (
            -50i64..50,
            -50i64..50,
            -9i64..9,
            -9i64..9,
            -5i64..5,
            -5i64..5,
        ),
        -1074i32..=1000,
        -1i32..=1,
    )
        .prop_map(|((ax, ay, vx, vy, k, l), e, kick)| {
            let f = pow2(e.min(1014));
            let p = |t: i64| [((ax + t * vx) as f64) * f, ((ay + t * vy) as f64) * f];
            let mut v = vec![p(0), p(k), p(l)];
            v[2][1] = ulps(v[2][1], kick);
            v
        })
}

fn points(n: usize) -> BoxedStrategy<Vec<P>> {
    prop_oneof![
        3 => any_points(n),
        2 => two_scales(n),
        3 => extreme_ties(n),
    ]
    .boxed()
}

/// `β` values inside and outside `[1, MAX_BETA]`, including tiny, huge and
/// negative ones (the predicates take any finite `β`).
fn beta() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(1.0),
        Just(1.5),
        Just(2.0),
        Just(1.25),
        Just(1.0 + f64::EPSILON),
        Just(domain::MAX_BETA),
        Just(3.0 * domain::MAX_BETA),
        Just(0.5),
        Just(0.0),
        Just(-2.0),
        Just(1e-300),
        Just(1e300),
        1.0f64..4.0,
        coordinate(),
    ]
}

fn check(stage: Option<Ordering>, want: Ordering, what: &str) -> Result<(), TestCaseError> {
    if let Some(s) = stage {
        prop_assert_eq!(s, want, "stage {} answered wrongly", what);
    }
    Ok(())
}

fn side(s: DiskSide) -> Ordering {
    s.sign()
}

proptest! {
    #[test]
    fn issue19_item1_orient2d_on_every_finite_input(v in prop_oneof![points(3), extreme_collinear()]) {
        let (a, b, c) = (pt(v[0]), pt(v[1]), pt(v[2]));
        let want = oracle::orient2d(v[0], v[1], v[2]);
        let got = match lp::orient2d(a, b, c) {
            Orientation::CounterClockwise => Ordering::Greater,
            Orientation::Clockwise => Ordering::Less,
            Orientation::Collinear => Ordering::Equal,
        };
        prop_assert_eq!(got, want);
        check(stages::orient2d_error_free(a, b, c), want, "error-free")?;
    }

    #[test]
    fn issue19_item1_in_circle_on_every_finite_input(v in points(4)) {
        let (a, b, c, d) = (pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3]));
        let want = oracle::in_circle(v[0], v[1], v[2], v[3]);
        let got = match lp::in_circle(a, b, c, d) {
            CircleSide::Inside => Ordering::Greater,
            CircleSide::Outside => Ordering::Less,
            CircleSide::On => Ordering::Equal,
        };
        prop_assert_eq!(got, want);
        check(stages::in_circle_filter(a, b, c, d), want, "filter")?;
        check(stages::in_circle_error_free(a, b, c, d), want, "error-free")?;
        check(stages::in_circle_integer(a, b, c, d), want, "integer")?;
    }

    #[test]
    fn issue19_item1_in_circle_perturbed_on_every_finite_input(v in points(4)) {
        prop_assume!((0..4).all(|i| (0..i).all(|j| pt(v[i]) != pt(v[j]))));
        let (a, b, c, d) = (pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3]));
        let want = oracle::in_circle_perturbed(v[0], v[1], v[2], v[3]);
        let got = match lp::in_circle_perturbed(a, b, c, d) {
            CircleSide::Inside => Ordering::Greater,
            CircleSide::Outside => Ordering::Less,
            CircleSide::On => Ordering::Equal,
        };
        prop_assert_eq!(got, want);
    }

    #[test]
    fn issue19_item1_distances_on_every_finite_input(v in points(4)) {
        let (a, b, c, d) = (pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3]));
        let want = oracle::compare_lengths(v[0], v[1], v[2], v[3]);
        prop_assert_eq!(lp::compare_lengths(a, b, c, d), want);
        check(stages::lengths_filter(a, b, c, d), want, "filter")?;
        check(stages::lengths_error_free(a, b, c, d), want, "error-free")?;
        check(stages::lengths_integer(a, b, c, d), want, "integer")?;
        prop_assert_eq!(stages::lengths_exact(a, b, c, d), want);
        prop_assert_eq!(lp::compare_distance(a, b, c), oracle::compare_distance(v[0], v[1], v[2]));
        prop_assert_eq!(side(lp::lune_side(a, b, c)), oracle::lune_side(v[0], v[1], v[2]));
    }

    #[test]
    fn issue19_item1_dot_products_on_every_finite_input(v in prop_oneof![points(3), extreme_collinear()]) {
        let (o, a, b) = (pt(v[0]), pt(v[1]), pt(v[2]));
        let want = oracle::angle_sign(v[0], v[1], v[2]);
        prop_assert_eq!(lp::angle_sign(o, a, b), want);
        check(stages::dot_filter(o, a, b), want, "filter")?;
        check(stages::dot_error_free(o, a, b), want, "error-free")?;
        check(stages::dot_integer(o, a, b), want, "integer")?;
        prop_assert_eq!(stages::dot_exact(o, a, b), want);
        prop_assert_eq!(side(lp::diametral_side(a, b, o)), oracle::diametral_side(v[1], v[2], v[0]));
    }

    #[test]
    fn issue19_item1_distance_to_on_every_finite_input(v in points(3)) {
        // The radius: a coordinate of the third point, or the exact distance of a lattice tie.
        let (c, x) = (pt(v[0]), pt(v[1]));
        // (The last is the exact tie when the difference is exact; it may overflow: skipped.)
        for r in [v[2][0], v[2][1], (v[1][0] - v[0][0]).abs()].into_iter().filter(|r| r.is_finite()) {
            let want = oracle::compare_distance_to(v[0], r, v[1]);
            prop_assert_eq!(lp::compare_distance_to(c, r, x), want);
            check(stages::distance_to_filter(c, r, x), want, "filter")?;
            check(stages::distance_to_error_free(c, r, x), want, "error-free")?;
            prop_assert_eq!(stages::distance_to_exact(c, r, x), want);
        }
    }

    #[test]
    fn issue19_item1_beta_lune_on_every_finite_input(v in points(3), beta in beta()) {
        let (p, q, r) = (pt(v[0]), pt(v[1]), pt(v[2]));
        let want = oracle::beta_lune_side(v[0], v[1], v[2], beta);
        prop_assert_eq!(side(lp::beta_lune_side(p, q, r, beta)), want);
        let (exact_p, exact_q) = (stages::beta_lune_exact(p, q, r, beta), stages::beta_lune_exact(q, p, r, beta));
        prop_assert_eq!(exact_p.max(exact_q), want);
        check(stages::beta_lune_filter(p, q, r, beta), exact_p, "filter")?;
        check(stages::beta_lune_error_free(p, q, r, beta), exact_p, "error-free")?;
    }

    #[test]
    fn issue19_item1_beta_circle_on_every_finite_input(v in points(3), beta in beta()) {
        let (p, q, r) = (pt(v[0]), pt(v[1]), pt(v[2]));
        let want = oracle::beta_circle_side(v[0], v[1], v[2], beta);
        prop_assert_eq!(side(lp::beta_circle_side(p, q, r, beta)), want);
        if oracle::dot_q(&oracle::point_q(v[2]), &oracle::point_q(v[0]), &oracle::point_q(v[1])) >= num_traits::Zero::zero() {
            prop_assert_eq!(stages::beta_circle_exact(p, q, r, beta), want);
            check(stages::beta_circle_filter(p, q, r, beta), want, "filter")?;
            check(stages::beta_circle_error_free(p, q, r, beta), want, "error-free")?;
        }
    }

    #[test]
    fn issue19_item1_circumradius_on_every_finite_input(v in points(5)) {
        let [a, b, c, p, q] = [0, 1, 2, 3, 4].map(|i| pt(v[i]));
        let want = oracle::compare_circumradius(v[0], v[1], v[2], v[3], v[4]);
        prop_assert_eq!(lp::compare_circumradius(a, b, c, p, q), want);
        if lp::orient2d(a, b, c) != Orientation::Collinear {
            prop_assert_eq!(stages::circumradius_exact(a, b, c, p, q), want);
            check(stages::circumradius_filter(a, b, c, p, q), want, "filter")?;
            check(stages::circumradius_error_free(a, b, c, p, q), want, "error-free")?;
        }
    }

    #[test]
    fn issue19_item1_distance_sum_on_every_finite_input(v in points(6)) {
        let [p, q, a, b, c, d] = [0, 1, 2, 3, 4, 5].map(|i| pt(v[i]));
        let want = oracle::compare_distance_sum(v[0], v[1], v[2], v[3], v[4], v[5]);
        prop_assert_eq!(lp::compare_distance_sum(p, q, a, b, c, d), want);
        check(stages::distance_sum_filter(p, q, a, b, c, d), want, "filter")?;
    }
}

/// The issue's mixed-scale sets, by hand: `1e200` beside `1e-200`, and the
/// two `printf` reproductions (`0 0, 1 0, 1e-90 1` and `0 0, MAX 0, 0 1`),
/// for every predicate on every ordered choice of their points.
#[test]
fn issue19_item1_the_reported_sets() {
    let sets: [&[P]; 3] = [
        &[
            [0., 0.],
            [1., 0.],
            [1e-90, 1.],
            [1e200, 1e-200],
            [-1e-200, 1e200],
        ],
        &[
            [0., 0.],
            [f64::MAX, 0.],
            [0., 1.],
            [f64::MAX, f64::MAX],
            [-f64::MAX, 1.],
        ],
        &[
            [1e-200, 0.],
            [0., 1e-200],
            [1e200, 0.],
            [0., 1e200],
            [1e-200, 1e-200],
        ],
    ];
    for s in sets {
        let n = s.len();
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let (a, b, c) = (s[i], s[j], s[k]);
                    let o = match lp::orient2d(pt(a), pt(b), pt(c)) {
                        Orientation::CounterClockwise => Ordering::Greater,
                        Orientation::Clockwise => Ordering::Less,
                        Orientation::Collinear => Ordering::Equal,
                    };
                    assert_eq!(o, oracle::orient2d(a, b, c), "{a:?} {b:?} {c:?}");
                    assert_eq!(
                        lp::compare_distance(pt(a), pt(b), pt(c)),
                        oracle::compare_distance(a, b, c)
                    );
                    assert_eq!(
                        side(lp::diametral_side(pt(a), pt(b), pt(c))),
                        oracle::diametral_side(a, b, c)
                    );
                    assert_eq!(
                        side(lp::beta_circle_side(pt(a), pt(b), pt(c), 1.5)),
                        oracle::beta_circle_side(a, b, c, 1.5)
                    );
                    for (l, d) in s.iter().enumerate() {
                        let want = oracle::in_circle(a, b, c, *d);
                        let got = match lp::in_circle(pt(a), pt(b), pt(c), pt(*d)) {
                            CircleSide::Inside => Ordering::Greater,
                            CircleSide::Outside => Ordering::Less,
                            CircleSide::On => Ordering::Equal,
                        };
                        assert_eq!(got, want, "{a:?} {b:?} {c:?} {d:?}");
                        let e = s[(l + 1) % n];
                        assert_eq!(
                            lp::compare_circumradius(pt(a), pt(b), pt(c), pt(*d), pt(e)),
                            oracle::compare_circumradius(a, b, c, *d, e)
                        );
                    }
                }
            }
        }
    }
}

/// The filter's absolute term, needed: with `c = (2^-57, 0)`,
/// `a = (0.1, 2^-1018)`, `b = (2^-56, 5·2^-1074)`, the difference
/// `a.x - c.x` rounds up to `0.1` (a tie, to even), so `t1 = fl(0.1 · 5·2^-1074)`
/// rounds up to `2^-1074` although the exact `t1` is below `2^-1075`, while
/// `t2 = 2^-1018 · 2^-57 = 2^-1075` exactly rounds (to even) to 0. The
/// computed determinant is `+2^-1074`, far above the relative bound
/// `(3 + 32ε)ε · 2^-1074` (which rounds to 0); the exact one is negative.
/// Without the absolute term (`2^-1069` would do; lune adds `2^-1022`) the
/// filter certified the wrong sign.
#[test]
fn issue19_item1_an_underflowing_product_defeats_a_relative_bound() {
    let (a, b, c) = (
        [0.1, 2f64.powi(-1018)],
        [2f64.powi(-56), 5.0 * f64::from_bits(1)],
        [2f64.powi(-57), 0.0],
    );
    assert_eq!(oracle::orient2d(a, b, c), Ordering::Less);
    let (dx, dy) = (a[0] - c[0], b[1] - c[1]);
    assert_eq!((dx, dx * dy), (0.1, f64::from_bits(1)));
    assert_eq!((a[1] - c[1]) * (b[0] - c[0]), 0.0);
    assert_eq!(lp::orient2d(pt(a), pt(b), pt(c)), Orientation::Clockwise);
    assert_eq!(
        lp::orient2d(pt(b), pt(a), pt(c)),
        Orientation::CounterClockwise
    );
}

/// Underflow in the filters: every product of these differences is below
/// the least subnormal or rounds to a few multiples of it, so a filter
/// without its absolute term would certify the rounded sign.
#[test]
fn issue19_item1_underflowing_products_are_not_certified_wrongly() {
    let t = f64::from_bits(1); // 2^-1074
    for (a, b, c) in [
        ([0., 0.], [3. * t, 1e-300], [1e-300, 5. * t]),
        (
            [0., 0.],
            [1.5e-162, 1.5e-162],
            [1.5e-162, 1.5000000000000002e-162],
        ),
        (
            [t, t],
            [2f64.powi(-540), 2f64.powi(-535)],
            [2f64.powi(-534), 2f64.powi(-539)],
        ),
    ] {
        let o = match lp::orient2d(pt(a), pt(b), pt(c)) {
            Orientation::CounterClockwise => Ordering::Greater,
            Orientation::Clockwise => Ordering::Less,
            Orientation::Collinear => Ordering::Equal,
        };
        assert_eq!(o, oracle::orient2d(a, b, c), "{a:?} {b:?} {c:?}");
        assert_eq!(
            lp::angle_sign(pt(a), pt(b), pt(c)),
            oracle::angle_sign(a, b, c)
        );
        assert_eq!(
            lp::compare_distance(pt(a), pt(b), pt(c)),
            oracle::compare_distance(a, b, c)
        );
    }
}
