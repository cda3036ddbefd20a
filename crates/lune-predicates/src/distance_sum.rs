//! `compare_distance_sum`: one distance against the sum of two others, the
//! predicate of the sphere-of-influence graph.

use crate::bounds::{certified_sign, DISTANCE_SUM_D_ERRBOUND, DISTANCE_SUM_ERRBOUND};
use crate::domain::exponents;
use crate::dyadic::{lowest_exponent, Int};
use crate::point::Point;
use core::cmp::Ordering;

/// The filter evaluates its tree as it is when the largest of the six
/// coordinate differences lies in `[2^-100, 2^100]`, and on the differences
/// rescaled by a power of two into `[1, 2)` otherwise: inside that window no
/// intermediate can overflow and every underflow error is negligible
/// against the bound (`docs/predicates.md`, "compare_distance_sum").
const WINDOW_LOW: f64 = 7.888_609_052_210_118e-31; // 2^-100
const WINDOW_HIGH: f64 = 1.267_650_600_228_229_4e30; // 2^100

/// `2^s` for `-1022 ≤ s ≤ 1023`, exactly.
fn pow2(s: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&s));
    f64::from_bits(((s + 1023) as u64) << 52)
}

/// Filter stage of [`compare_distance_sum`]: the sign of
/// `|p-q| - (|a-b| + |c-d|)` when the `f64` evaluation of `D = C - A - B`
/// (bound `(6 + 108ε)ε`) and of `D² - 4AB` (bound `(14 + 476ε)ε`) certifies
/// it, else `None`. Sound for every finite input: an overflowing difference
/// abstains, and differences outside `[2^-100, 2^100]` are first rescaled by
/// a power of two (the signs are homogeneous).
#[inline]
pub fn distance_sum_filter(
    p: Point,
    q: Point,
    a: Point,
    b: Point,
    c: Point,
    d: Point,
) -> Option<Ordering> {
    let mut v = [
        p.x - q.x,
        p.y - q.y,
        a.x - b.x,
        a.y - b.y,
        c.x - d.x,
        c.y - d.y,
    ];
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(WINDOW_LOW..=WINDOW_HIGH).contains(&m) {
        if m == 0.0 {
            // A computed difference is 0 only for equal operands: all three lengths are 0.
            return Some(Ordering::Equal);
        }
        if !m.is_finite() {
            return None;
        }
        // m·2^s in [1, 2); |s| ≤ 1074, applied in two halves of at most 537.
        let s = 1 - exponents(m).1;
        let (s1, s2) = (s / 2, s - s / 2);
        let (f1, f2) = (pow2(s1), pow2(s2));
        for x in &mut v {
            *x = *x * f1 * f2;
        }
    }
    let [px, py, ax, ay, cx, cy] = v;
    let cc = px * px + py * py;
    let aa = ax * ax + ay * ay;
    let bb = cx * cx + cy * cy;
    let dd = (cc - aa) - bb;
    let dd_perm = (cc + aa) + bb;
    let d_sign = certified_sign(dd, dd_perm, DISTANCE_SUM_D_ERRBOUND, 0.0);
    if d_sign == Some(Ordering::Less) {
        return Some(Ordering::Less);
    }
    let ab4 = 4.0 * (aa * bb);
    let e = dd * dd - ab4;
    match certified_sign(e, dd_perm * dd_perm + ab4, DISTANCE_SUM_ERRBOUND, 0.0) {
        // D² < 4AB: |D| < 2√(AB), whatever the sign of D.
        Some(Ordering::Less) => Some(Ordering::Less),
        Some(Ordering::Greater) if d_sign == Some(Ordering::Greater) => Some(Ordering::Greater),
        _ => None,
    }
}

/// Exact stage of [`compare_distance_sum`], for every finite input: the
/// twelve coordinates shifted to their common lowest exponent as exact
/// integers (the private `dyadic` module), then `D < 0`, else the sign of `D² - 4AB`.
pub fn distance_sum_exact(p: Point, q: Point, a: Point, b: Point, c: Point, d: Point) -> Ordering {
    let coords = [p.x, p.y, q.x, q.y, a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y];
    let e0 = lowest_exponent(&coords);
    let int = |x: f64| Int::from_f64(x, e0);
    let sq = |u: Point, w: Point| {
        let dx = int(u.x).sub(&int(w.x));
        let dy = int(u.y).sub(&int(w.y));
        dx.mul(&dx).add(&dy.mul(&dy))
    };
    let (cc, aa, bb) = (sq(p, q), sq(a, b), sq(c, d));
    let dd = cc.sub(&aa).sub(&bb);
    if dd.sign() == Ordering::Less {
        return Ordering::Less;
    }
    dd.mul(&dd).sub(&aa.mul(&bb).shl(2)).sign()
}

#[inline(never)]
fn distance_sum_after_filter(
    p: Point,
    q: Point,
    a: Point,
    b: Point,
    c: Point,
    d: Point,
) -> Ordering {
    distance_sum_exact(p, q, a, b, c, d)
}

/// Compares the length of `pq` with the sum of the lengths of `ab` and `cd`.
///
/// # Question and sign
/// The sign of `|p - q| - (|a - b| + |c - d|)`: [`Ordering::Less`] when `pq`
/// is strictly shorter than the two segments laid end to end, `Equal` when
/// it is exactly as long, `Greater` when it is longer. The order of the
/// endpoints of each segment, and of the two segments, does not matter.
/// This is the test of the sphere-of-influence graph: with `a = p`, `b` a
/// nearest neighbour of `p`, `c = q` and `d` one of `q`,
/// `compare_distance_sum(p, q, p, b, q, d) != Greater` says that the closed
/// disks of influence of `p` and `q` meet.
///
/// # Polynomial
/// With `A = |ab|²`, `B = |cd|²`, `C = |pq|²` and `D = C - A - B`:
/// `√C ≤ √A + √B ⟺ C ≤ A + B + 2√(AB) ⟺ D ≤ 0 or D² ≤ 4AB` (both sides of
/// the last squaring are non-negative), with equality on both sides of each
/// step. So the answer is `Less` when `D < 0`, else the sign of
/// `D² - 4AB = A² + B² + C² - 2AB - 2BC - 2CA` (minus 16 times the squared
/// area of a triangle with sides `√A, √B, √C`, Heron): degree 2, then
/// degree 4 in the coordinates (`A`, `B`, `C` are each of degree 2).
///
/// # Exactness
/// Exact for **all finite `f64` input**, with no domain condition (unlike
/// the expansion predicates, which are exact inside [`crate::domain`]): a
/// floating-point filter (bounds `(6 + 108ε)ε` on `D` and `(14 + 476ε)ε` on
/// `D² - 4AB` times their permanents, on differences rescaled by a power of
/// two into a window where nothing overflows and every underflow is
/// negligible; derivation in `docs/predicates.md`) answers except on
/// near-ties, where neither `D < 0` nor the sign of `D² - 4AB` (with
/// `D > 0` certified for `Greater`) clears its bound; then exact integer
/// arithmetic on the coordinates shifted to their common lowest exponent
/// (the private `dyadic` module: at most 2098 bits each, about 8,400 for the
/// polynomial), which cannot overflow or underflow.
///
/// # Degenerate cases
/// Zero-length segments have length 0: with `a == b` and `c == d` the answer
/// is `compare_lengths(p, q, p, p)` (`Equal` iff `p == q`). Collinear
/// configurations with `|pq| = |ab| + |cd|` exactly (`D² = 4AB`, `D ≥ 0`),
/// such as `p, q = (0,0), (8,0)` against two segments of lengths 3 and 5,
/// give `Equal`.
///
/// # References
/// G. T. Toussaint, "A graph-theoretical primal sketch", Computational
/// Morphology (G. T. Toussaint, ed.), 229–260, North-Holland, 1988 (the
/// sphere-of-influence graph); J. R. Shewchuk, DCG 18(3):305–363, 1997 (the
/// filter's error analysis); CGAL `Compare_distance_2`.
///
/// # Example
/// ```
/// use lune_predicates::{compare_distance_sum, Point};
/// use core::cmp::Ordering;
/// let o = Point::new(0.0, 0.0);
/// // |(0,0)(8,0)| = 8 = |(0,0)(3,4)| + |(0,0)(0,3)| exactly.
/// let (p, q) = (o, Point::new(8.0, 0.0));
/// assert_eq!(compare_distance_sum(p, q, o, Point::new(3.0, 4.0), o, Point::new(0.0, 3.0)), Ordering::Equal);
/// assert_eq!(compare_distance_sum(p, q, o, Point::new(3.0, 4.0), o, Point::new(0.0, 2.9)), Ordering::Greater);
/// ```
#[inline]
pub fn compare_distance_sum(
    p: Point,
    q: Point,
    a: Point,
    b: Point,
    c: Point,
    d: Point,
) -> Ordering {
    distance_sum_filter(p, q, a, b, c, d)
        .unwrap_or_else(|| distance_sum_after_filter(p, q, a, b, c, d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use Ordering::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// `compare_distance_sum` with both stages checked against each other.
    fn both(v: [Point; 6]) -> Ordering {
        let exact = distance_sum_exact(v[0], v[1], v[2], v[3], v[4], v[5]);
        if let Some(f) = distance_sum_filter(v[0], v[1], v[2], v[3], v[4], v[5]) {
            assert_eq!(f, exact, "filter disagrees with the exact stage on {v:?}");
        }
        assert_eq!(
            compare_distance_sum(v[0], v[1], v[2], v[3], v[4], v[5]),
            exact
        );
        exact
    }

    #[test]
    fn three_four_five_ties_every_sign() {
        let o = p(0., 0.);
        // 8 = 5 + 3, 10 = 5 + 5, 13 = 10 + 3; 13 against 13 + 5.
        assert_eq!(
            both([o, p(8., 0.), o, p(3., 4.), p(1., 1.), p(1., 4.)]),
            Equal
        );
        assert_eq!(
            both([p(1., 2.), p(7., 10.), o, p(3., 4.), o, p(-4., 3.)]),
            Equal
        );
        assert_eq!(
            both([o, p(13., 0.), p(5., 12.), o, p(-3., -4.), p(0., 0.)]),
            Less
        );
        assert_eq!(
            both([o, p(5., 12.), o, p(8., 6.), p(0., 0.), p(-3., 0.)]),
            Equal
        );
        assert_eq!(
            both([o, p(5., 12.), o, p(8., 6.), p(0., 0.), p(-3., 0.001)]),
            Less
        );
        assert_eq!(
            both([o, p(5., 12.), o, p(8., 6.), p(0., 0.), p(-2.999, 0.)]),
            Greater
        );
    }

    #[test]
    fn zero_lengths() {
        let (o, x) = (p(0., 0.), p(1., 0.));
        assert_eq!(both([o, o, o, o, x, x]), Equal);
        assert_eq!(both([o, x, o, o, x, x]), Greater);
        assert_eq!(both([o, o, o, x, x, x]), Less);
        assert_eq!(both([o, x, o, x, x, x]), Equal);
        assert_eq!(both([o, x, o, o, o, x]), Equal);
    }

    #[test]
    fn ties_scaled_to_the_ends_of_the_f64_range() {
        let o = p(0., 0.);
        for s in [
            -1074 + 4,
            -1000,
            -537,
            -300,
            -100,
            0,
            100,
            300,
            500,
            900,
            1019,
        ] {
            let f = 2f64.powi(s.max(-1022)) * if s < -1022 { 2f64.powi(s + 1022) } else { 1.0 };
            let sc = |x: f64, y: f64| p(x * f, y * f);
            let v = [o, sc(8., 0.), o, sc(3., 4.), sc(1., 1.), sc(1., 4.)];
            assert_eq!(both(v), Equal, "scale 2^{s}");
            let near = [
                o,
                sc(8., 0.),
                o,
                sc(3., 4.),
                sc(1., 1.),
                p(f, f64::from_bits((4. * f).to_bits() + 1)),
            ];
            assert_eq!(both(near), Less, "scale 2^{s}, one ulp longer");
        }
    }

    #[test]
    fn overflowing_differences_reach_the_exact_stage() {
        let (m, o) = (f64::MAX, p(0., 0.));
        let v = [p(-m, 0.), p(m, 0.), o, p(m, 0.), o, p(-m, 0.)];
        assert_eq!(
            distance_sum_filter(v[0], v[1], v[2], v[3], v[4], v[5]),
            None
        );
        assert_eq!(both(v), Equal);
        let w = [p(-m, 0.), p(m, 0.), o, p(m, 0.), o, p(0., m)];
        assert_eq!(both(w), Equal);
        let u = [p(-m, 0.), p(m, m), o, p(m, 0.), o, p(0., m)];
        assert_eq!(both(u), Greater);
    }

    #[test]
    fn clear_cases_are_answered_by_the_filter() {
        let (o, x) = (p(0.1, 0.2), p(0.7, -0.3));
        assert_eq!(
            distance_sum_filter(o, x, o, p(0.2, 0.2), x, p(0.6, -0.3)),
            Some(Greater)
        );
        assert_eq!(
            distance_sum_filter(o, x, o, p(0.6, 0.2), x, p(0.4, -0.3)),
            Some(Less)
        );
        // Far from the window: rescaled, still answered.
        let t = 1e-200;
        let sc = |u: Point| p(u.x * t, u.y * t);
        assert_eq!(
            distance_sum_filter(
                sc(o),
                sc(x),
                sc(o),
                sc(p(0.2, 0.2)),
                sc(x),
                sc(p(0.6, -0.3))
            ),
            Some(Greater)
        );
    }
}
