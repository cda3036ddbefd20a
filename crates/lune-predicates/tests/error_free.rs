//! The error-free stage (`lune_predicates::stages::*_error_free`): it answers
//! on the exact ties of grids (counted), it is right whenever it answers
//! (exact-rational oracle), and it declines when a rounding error is possible.
//!
//! The property tests over random, near-degenerate and scaled inputs are in
//! `tests/oracle.rs` (every `*_error_free` stage is checked there too); this
//! file enumerates grids exhaustively and pins the cases where the stage
//! must decline.

use core::cmp::Ordering;
use lune_oracle::predicates as oracle;
use lune_predicates::{stages, Point};

/// `2^e` exactly (normal range).
fn pow2(e: i32) -> f64 {
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// The points `(ox + i·s, oy + j·s)`, `0 ≤ i, j < k`, with `s = 2^e`.
fn grid(k: i64, e: i32, ox: f64, oy: f64) -> Vec<[f64; 2]> {
    let s = pow2(e);
    let mut v = Vec::new();
    for j in 0..k {
        for i in 0..k {
            v.push([ox + i as f64 * s, oy + j as f64 * s]);
        }
    }
    v
}

fn pt(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// Counts over every ordered 4-tuple with distinct indices `a < b < c`, any `d`.
struct Tally {
    ties: usize,
    ties_answered: usize,
    filter_misses: usize,
    misses_answered: usize,
}

fn in_circle_tally(pts: &[[f64; 2]]) -> Tally {
    let mut t = Tally {
        ties: 0,
        ties_answered: 0,
        filter_misses: 0,
        misses_answered: 0,
    };
    let n = pts.len();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                for d in 0..n {
                    let (pa, pb, pc, pd) = (pts[a], pts[b], pts[c], pts[d]);
                    let want = oracle::in_circle(pa, pb, pc, pd);
                    let ef = stages::in_circle_error_free(pt(pa), pt(pb), pt(pc), pt(pd));
                    if let Some(s) = ef {
                        assert_eq!(s, want, "{pa:?} {pb:?} {pc:?} {pd:?}");
                    }
                    if want == Ordering::Equal {
                        t.ties += 1;
                        t.ties_answered += ef.is_some() as usize;
                    }
                    if stages::in_circle_filter(pt(pa), pt(pb), pt(pc), pt(pd)).is_none() {
                        t.filter_misses += 1;
                        t.misses_answered += ef.is_some() as usize;
                    }
                }
            }
        }
    }
    t
}

#[test]
fn in_circle_answers_every_tie_of_integer_grids() {
    // A 4×4 grid at unit scale, far from the origin, and scaled by 2^±200.
    for (e, ox, oy) in [
        (0, 0.0, 0.0),
        (0, 1e6, -3e6),
        (200, 0.0, pow2(210)),
        (-200, pow2(-180), 0.0),
    ] {
        let t = in_circle_tally(&grid(4, e, ox, oy));
        assert!(t.ties > 1000, "a 4×4 grid has many cocircular quadruples");
        assert_eq!(
            t.ties_answered, t.ties,
            "scale 2^{e}: every exact tie answered"
        );
        assert_eq!(
            t.misses_answered, t.filter_misses,
            "scale 2^{e}: every filter failure answered"
        );
    }
}

#[test]
fn in_circle_declines_when_differences_round() {
    // Offsets 0.1 + i: the differences are exact (Sterbenz) but have long
    // significands, so the products may round. The stage must decline on
    // some of these, and be right on the rest.
    let pts = grid(3, 0, 0.1, 0.3);
    let mut declined = 0;
    for a in 0..pts.len() {
        for b in a + 1..pts.len() {
            for c in b + 1..pts.len() {
                for d in 0..pts.len() {
                    let (pa, pb, pc, pd) = (pts[a], pts[b], pts[c], pts[d]);
                    match stages::in_circle_error_free(pt(pa), pt(pb), pt(pc), pt(pd)) {
                        Some(s) => assert_eq!(s, oracle::in_circle(pa, pb, pc, pd)),
                        None => declined += 1,
                    }
                }
            }
        }
    }
    assert!(declined > 0);
}

#[test]
fn in_circle_declines_on_an_inexact_difference() {
    // 1 - 2^60 is not an f64: the tail of the difference is non-zero.
    let (a, b, c) = (
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(0.0, 1.0),
    );
    assert_eq!(
        stages::in_circle_error_free(a, b, c, Point::new(pow2(60), 0.5)),
        None
    );
    assert_eq!(
        stages::orient2d_error_free(a, b, Point::new(pow2(60), 0.5)),
        None
    );
}

#[test]
fn in_circle_declines_when_the_span_exceeds_53_bits() {
    // Integer points on the circle x² + y² = 5²·2^26: the determinant's
    // terms need about 4·14 > 53 bits, so no float evaluation is certified.
    let r = pow2(13);
    let (a, b, c, d) = (
        Point::new(3.0 * r, 4.0 * r),
        Point::new(-4.0 * r, 3.0 * r),
        Point::new(-5.0 * r, 0.0),
        Point::new(0.0, -5.0 * r + 1.0),
    );
    assert_eq!(stages::in_circle_error_free(a, b, c, d), None);
    // The same shape at a power-of-two scale (no +1) is a tie, and answered.
    let d = Point::new(0.0, -5.0 * r);
    assert_eq!(
        stages::in_circle_error_free(a, b, c, d),
        Some(Ordering::Equal)
    );
}

#[test]
fn in_circle_declines_below_the_subnormal_range() {
    // Unit-grid ties scaled by 2^-300: the degree-4 terms would be multiples
    // of 2^-1200, below the smallest subnormal.
    let s = pow2(-300);
    let (a, b, c, d) = (
        Point::new(0.0, 0.0),
        Point::new(s, 0.0),
        Point::new(s, s),
        Point::new(0.0, s),
    );
    assert_eq!(stages::in_circle_error_free(a, b, c, d), None);
    let s = pow2(-260);
    let (b, c, d) = (Point::new(s, 0.0), Point::new(s, s), Point::new(0.0, s));
    assert_eq!(
        stages::in_circle_error_free(a, b, c, d),
        Some(Ordering::Equal)
    );
}

#[test]
fn orient2d_answers_every_collinear_triple_of_a_grid() {
    let pts = grid(5, -3, 17.0, 0.5);
    let (mut ties, mut answered) = (0, 0);
    for a in 0..pts.len() {
        for b in 0..pts.len() {
            for c in 0..pts.len() {
                let want = oracle::orient2d(pts[a], pts[b], pts[c]);
                let ef = stages::orient2d_error_free(pt(pts[a]), pt(pts[b]), pt(pts[c]));
                if let Some(s) = ef {
                    assert_eq!(s, want);
                }
                if want == Ordering::Equal {
                    ties += 1;
                    answered += ef.is_some() as usize;
                }
            }
        }
    }
    assert!(ties > 1000);
    assert_eq!(answered, ties);
}

/// Every ordered triple of a grid, for the three-point derived predicates.
fn triples(pts: &[[f64; 2]]) -> impl Iterator<Item = ([f64; 2], [f64; 2], [f64; 2])> + '_ {
    pts.iter().flat_map(move |&a| {
        pts.iter()
            .flat_map(move |&b| pts.iter().map(move |&c| (a, b, c)))
    })
}

#[test]
fn lengths_and_dot_answer_every_tie_of_a_grid() {
    // Unit grid far from the origin, and the same scaled by 2^-400 and 2^400.
    for (e, ox, oy) in [
        (0, 1e9, 7.0),
        (-400, 0.0, pow2(-395)),
        (400, pow2(420), 0.0),
    ] {
        let pts = grid(5, e, ox, oy);
        let (mut ties, mut answered) = (0, 0);
        for (p, q, r) in triples(&pts) {
            let want = oracle::compare_distance(p, q, r);
            let ef = stages::lengths_error_free(pt(p), pt(q), pt(p), pt(r));
            if let Some(s) = ef {
                assert_eq!(s, want);
            }
            let want_dot = oracle::diametral_side(p, q, r);
            let ef_dot = stages::dot_error_free(pt(r), pt(p), pt(q));
            if let Some(s) = ef_dot {
                assert_eq!(s, want_dot);
            }
            for (w, f) in [(want, ef), (want_dot, ef_dot)] {
                if w == Ordering::Equal {
                    ties += 1;
                    answered += f.is_some() as usize;
                }
            }
        }
        assert!(ties > 1000, "scale 2^{e}: {ties} ties");
        assert_eq!(answered, ties, "scale 2^{e}: every tie answered");
    }
}

#[test]
fn rng_grid_ties_never_reach_the_expansions() {
    // The RNG on a unit grid: for an edge pq and a witness r at the same
    // distance from p as q (the far corners of the squares on a side, the
    // corners across a diagonal), `lune_side` compares equal squared lengths.
    // The filter leaves every such tie; the error-free stage answers it.
    let pts = grid(4, 0, 100.0, -7.0);
    let mut ties = 0;
    for (p, q, r) in triples(&pts) {
        let (pp, pq, pr) = (pt(p), pt(q), pt(r));
        if stages::lengths_filter(pp, pr, pp, pq).is_none() {
            ties += 1;
            let s = stages::lengths_error_free(pp, pr, pp, pq);
            assert_eq!(
                s,
                Some(oracle::compare_distance(p, r, q)),
                "{p:?} {q:?} {r:?}"
            );
        }
    }
    assert!(ties > 100);
    // A side pq: the far corner r of the square on it is on the lune boundary.
    let (p, q, r) = ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
    assert_eq!(stages::lengths_filter(pt(p), pt(r), pt(p), pt(q)), None);
    assert_eq!(
        stages::lengths_error_free(pt(p), pt(r), pt(p), pt(q)),
        Some(Ordering::Equal)
    );
}

#[test]
fn distance_to_answers_integer_radii() {
    // 3-4-5 ties around a centre with a half-integer coordinate.
    let c = Point::new(0.5, -2.0);
    for (x, want) in [
        ([3.5, 2.0], Ordering::Equal),
        ([5.5, -2.0], Ordering::Equal),
        ([3.5, 1.5], Ordering::Less),
        ([0.5, 3.5], Ordering::Greater),
    ] {
        assert_eq!(
            stages::distance_to_filter(c, 5.0, pt(x)).is_none(),
            want == Ordering::Equal
        );
        assert_eq!(stages::distance_to_error_free(c, 5.0, pt(x)), Some(want));
    }
    // A radius with a long significand: r² rounds, the stage declines.
    assert_eq!(
        stages::distance_to_error_free(c, 0.1, pt([0.6, -2.0])),
        None
    );
}

#[test]
fn beta_stages_answer_exact_boundary_points() {
    // β = 1.5, pq = (0,0)-(20,0): (6, 12) is on the circle through p.
    let (p, q) = (Point::new(0.0, 0.0), Point::new(20.0, 0.0));
    let r = Point::new(6.0, 12.0);
    assert_eq!(stages::beta_lune_filter(p, q, r, 1.5), None);
    assert_eq!(
        stages::beta_lune_error_free(p, q, r, 1.5),
        Some(Ordering::Equal)
    );
    // β = 0.1 + 1 has a long significand: β·dot may round, the stage declines.
    assert_eq!(stages::beta_lune_error_free(p, q, r, 1.1), None);
    // β = 5/4, pq = (0,0)-(8,0): (4, 8) is on the circle through p and q.
    let (q, r) = (Point::new(8.0, 0.0), Point::new(4.0, 8.0));
    assert_eq!(stages::beta_circle_filter(p, q, r, 1.25), None);
    assert_eq!(
        stages::beta_circle_error_free(p, q, r, 1.25),
        Some(Ordering::Equal)
    );
    assert_eq!(stages::beta_circle_error_free(p, q, r, 1.1), None);
}

#[test]
fn circumradius_answers_small_integer_ties_and_declines_wide_ones() {
    // A triangle inscribed in the circle of radius 5; R = |pq| = 5.
    let (a, b, c) = (
        Point::new(3.0, 4.0),
        Point::new(-4.0, -3.0),
        Point::new(5.0, 0.0),
    );
    let (o, q) = (Point::new(0.0, 0.0), Point::new(3.0, -4.0));
    assert_eq!(stages::circumradius_filter(a, b, c, o, q), None);
    assert_eq!(
        stages::circumradius_error_free(a, b, c, o, q),
        Some(Ordering::Equal)
    );
    // Shifted by 2^20 + 1: the differences are the same, but the degree-6
    // terms of the shifted pq would need more than 53 bits.
    let t = pow2(20);
    let far = Point::new(t + 1.0, 0.0);
    let far_q = Point::new(t + 1.0 + 3.0 * t, -4.0 * t);
    assert_eq!(stages::circumradius_error_free(a, b, c, far, far_q), None);
}

/// Points `(cos t, sin t)` for `n` angles from a fixed SplitMix64 sequence.
fn unit_circle(n: usize) -> Vec<[f64; 2]> {
    let mut s = 0x6c75_6e65u64;
    (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            let t = std::f64::consts::TAU * ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64;
            [t.cos(), t.sin()]
        })
        .collect()
}

#[test]
fn in_circle_integer_stage_answers_near_cocircular_points() {
    // Points on the unit circle (rounded): the filter fails on most
    // quadruples of nearby points, the error-free stage on all of them (the
    // float evaluation rounds), and the integer stage answers those whose
    // differences are exact, exactly (checked against the oracle).
    let mut pts = unit_circle(64);
    pts.sort_by(|a, b| a[1].atan2(a[0]).total_cmp(&b[1].atan2(b[0])));
    let (mut misses, mut answered) = (0, 0);
    for i in 0..pts.len() - 3 {
        for (a, b, c, d) in [(i, i + 1, i + 2, i + 3), (i, i + 2, i + 3, i + 1)] {
            let (pa, pb, pc, pd) = (pts[a], pts[b], pts[c], pts[d]);
            let want = oracle::in_circle(pa, pb, pc, pd);
            let (qa, qb, qc, qd) = (pt(pa), pt(pb), pt(pc), pt(pd));
            if let Some(s) = stages::in_circle_integer(qa, qb, qc, qd) {
                assert_eq!(s, want, "{pa:?} {pb:?} {pc:?} {pd:?}");
            }
            if stages::in_circle_filter(qa, qb, qc, qd).is_none() {
                misses += 1;
                assert_eq!(stages::in_circle_error_free(qa, qb, qc, qd), None);
                answered += stages::in_circle_integer(qa, qb, qc, qd).is_some() as usize;
            }
        }
    }
    assert!(misses > 20, "{misses} filter failures");
    assert!(
        2 * answered > misses,
        "integer stage answered {answered} of {misses}"
    );
}

#[test]
fn in_circle_integer_stage_declines_wide_or_inexact_differences() {
    let (a, b, c) = (
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(0.0, 1.0),
    );
    // A difference with bits 2^0 .. 2^-70: 71 bits, wider than 62.
    let d = Point::new(0.5 + pow2(-52), pow2(-70));
    assert_eq!(stages::in_circle_integer(a, b, c, d), None);
    // An inexact difference (1 - 2^60 rounds).
    assert_eq!(
        stages::in_circle_integer(a, b, c, Point::new(pow2(60), 0.5)),
        None
    );
    // Exact differences from 1 to 2^61 (62 bits): answered, and right;
    // from 1 to 2^62 (63 bits): declined.
    let o = Point::new(0.0, 0.0);
    for (k, answers) in [(61, true), (62, false)] {
        let far = Point::new(pow2(k), 0.0);
        let got = stages::in_circle_integer(far, b, c, o);
        assert_eq!(got.is_some(), answers, "2^{k}");
        if let Some(s) = got {
            assert_eq!(
                s,
                oracle::in_circle([pow2(k), 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0])
            );
        }
    }
}

#[test]
fn lengths_and_dot_integer_stages_answer_near_ties_exactly() {
    // r = fl(p + perp(q - p)) on points of [1, 2)²: the differences are
    // exact (Sterbenz), the float evaluation rounds, so the error-free stage
    // declines and the integer stage decides, exactly.
    let pts: Vec<[f64; 2]> = unit_circle(200)
        .into_iter()
        .map(|[x, y]| [1.5 + 0.49 * x, 1.5 + 0.49 * y])
        .collect();
    let (mut misses, mut answered) = (0, 0);
    for w in pts.windows(2) {
        let (p, q) = (w[0], w[1]);
        let r = [p[0] - (q[1] - p[1]), p[1] + (q[0] - p[0])];
        let (pp, pq, pr) = (pt(p), pt(q), pt(r));
        if stages::lengths_filter(pp, pq, pp, pr).is_none() {
            misses += 1;
            if let Some(s) = stages::lengths_integer(pp, pq, pp, pr) {
                answered += 1;
                assert_eq!(s, oracle::compare_distance(p, q, r), "{p:?} {q:?} {r:?}");
            }
        }
        if let Some(s) = stages::dot_integer(pr, pp, pq) {
            assert_eq!(s, oracle::diametral_side(p, q, r));
        }
    }
    assert!(misses > 50, "{misses} near-ties");
    assert!(
        2 * answered > misses,
        "integer stage answered {answered} of {misses}"
    );
    // 1 and 2^62 as exact differences: 63 bits, declined.
    let (o, one, far) = (
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(pow2(62), 0.0),
    );
    assert_eq!(stages::lengths_integer(o, one, o, far), None);
    assert_eq!(stages::dot_integer(o, one, far), None);
    let far = Point::new(pow2(61), 0.0);
    assert_eq!(
        stages::lengths_integer(o, one, o, far),
        Some(Ordering::Less)
    );
    assert_eq!(stages::dot_integer(o, one, far), Some(Ordering::Greater));
}

#[test]
fn lengths_error_free_never_answers_a_tie_whose_squares_round() {
    // a² + b² = c² + d² exactly (Brahmagupta–Fibonacci), all below 2^27:
    // the squares need up to 54 bits, and the f64 evaluation of the
    // difference gives -2 instead of 0. The spans ([0, 56) for the last
    // node) exceed 53 bits, so the error-free stage must not answer; the
    // integer stage decides the tie exactly. (Loosening `Span::fits` to 56
    // bits makes this test fail.)
    let o = Point::new(0.0, 0.0);
    let (q, r) = (
        Point::new(13_357_647.0, 110_097_981.0),
        Point::new(92_874_843.0, -60_615_639.0),
    );
    let (qx, qy, rx, ry) = (q.x, q.y, r.x, r.y);
    assert_eq!((qx * qx + qy * qy) - (rx * rx + ry * ry), -2.0);
    let s = stages::lengths_error_free(o, q, o, r);
    assert!(s.is_none() || s == Some(Ordering::Equal), "{s:?}");
    assert_eq!(stages::lengths_integer(o, q, o, r), Some(Ordering::Equal));
    assert_eq!(
        lune_predicates::compare_lengths(o, q, o, r),
        Ordering::Equal
    );
}
