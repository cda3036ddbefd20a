//! Distance comparisons: `compare_distance`, `compare_lengths`, `compare_distance_to`.

use crate::bounds::{certified_sign, DIST2_ERRBOUND, UNDERFLOW_2};
use crate::domain::fits;
use crate::dyadic::{integers, Int};
use crate::errorfree::Proof;
use crate::expansion::{Expansion, Stack};
use crate::integer::quadratic_integer;
use crate::point::Point;
use core::cmp::Ordering;

/// The exact squared distance `|a - b|²` on the stack: each difference has
/// two components, its square at most 8, the sum at most 16.
#[inline]
pub(crate) fn dist2_stack(a: Point, b: Point) -> Stack<16> {
    let x: Stack<8> = Stack::<2>::diff(a.x, b.x).square();
    let y: Stack<8> = Stack::<2>::diff(a.y, b.y).square();
    x.add(&y)
}

/// The exact squared distance `|a - b|²` as a (heap) expansion, for the
/// degree-4 and -6 predicates.
pub(crate) fn dist2_exact(a: Point, b: Point) -> Expansion {
    Expansion::from_stack(&dist2_stack(a, b))
}

/// The four differences of `|a-b|² - |c-d|²`, the error-free proof of its
/// `f64` evaluation, and the evaluation. Four differences of common span
/// `D`: squares `D²`, the two lengths one bit more, their difference one more.
#[inline]
fn lengths_proof(a: Point, b: Point, c: Point, d: Point) -> (Proof, [f64; 4], f64) {
    let mut p = Proof::new();
    let (x1, y1) = (p.diff(a.x, b.x), p.diff(a.y, b.y));
    let (x2, y2) = (p.diff(c.x, d.x), p.diff(c.y, d.y));
    let det = (x1 * x1 + y1 * y1) - (x2 * x2 + y2 * y2);
    let sq = p.leaves().mul(p.leaves());
    let len = sq.add(sq);
    p.node(sq);
    p.node(len);
    p.node(len.add(len));
    (p, [x1, y1, x2, y2], det)
}

/// Error-free stage of [`compare_lengths`] (see [`crate::errorfree`]): the
/// sign of `|a-b|² - |c-d|²` when its `f64` evaluation is proven exact, else
/// `None`.
#[inline]
pub fn lengths_error_free(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (p, _, det) = lengths_proof(a, b, c, d);
    p.sign(det)
}

/// Integer stage of [`compare_lengths`] (`integer.rs`): the exact sign in
/// `i128` when the four differences are exact and share a span of at most
/// 62 bits, else `None`.
#[inline]
pub fn lengths_integer(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (p, diffs, _) = lengths_proof(a, b, c, d);
    lengths_integer_from(&p, diffs)
}

#[inline]
fn lengths_integer_from(p: &Proof, diffs: [f64; 4]) -> Option<Ordering> {
    if !p.leaves_exact() {
        return None;
    }
    quadratic_integer(diffs, p.leaves(), |[x1, y1, x2, y2]| {
        (x1 * x1 + y1 * y1) - (x2 * x2 + y2 * y2)
    })
}

/// Filter stage of [`compare_lengths`]: the sign of `|a-b|² - |c-d|²` when the
/// `f64` evaluation is certified by the error bound `(4 + 56ε)ε`, else `None`.
#[inline]
pub fn lengths_filter(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (x1, y1) = (a.x - b.x, a.y - b.y);
    let (x2, y2) = (c.x - d.x, c.y - d.y);
    let l1 = x1 * x1 + y1 * y1;
    let l2 = x2 * x2 + y2 * y2;
    certified_sign(l1 - l2, l1 + l2, DIST2_ERRBOUND, UNDERFLOW_2)
}

/// Exact stage of [`compare_lengths`], for every finite input: the sign of
/// `|a-b|² - |c-d|²` in expansion arithmetic on the stack (at most 32
/// components, no allocation) inside the degree-2 domain, else in exact
/// dyadic integers.
pub fn lengths_exact(a: Point, b: Point, c: Point, d: Point) -> Ordering {
    if fits([a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y], 2) {
        let diff: Stack<32> = dist2_stack(a, b).sub(&dist2_stack(c, d));
        diff.sign()
    } else {
        lengths_dyadic(a, b, c, d)
    }
}

/// `|u - v|²` in exact integers.
pub(crate) fn dist2_int(ux: &Int, uy: &Int, vx: &Int, vy: &Int) -> Int {
    let (dx, dy) = (ux.sub(vx), uy.sub(vy));
    dx.mul(&dx).add(&dy.mul(&dy))
}

/// The dyadic last stage of [`compare_lengths`] (`dyadic.rs`).
#[inline(never)]
fn lengths_dyadic(a: Point, b: Point, c: Point, d: Point) -> Ordering {
    let [ax, ay, bx, by, cx, cy, dx, dy] = integers([a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y]);
    dist2_int(&ax, &ay, &bx, &by)
        .sub(&dist2_int(&cx, &cy, &dx, &dy))
        .sign()
}

/// The stages after the filter, out of line so that the filtered path stays small.
#[inline(never)]
fn lengths_after_filter(a: Point, b: Point, c: Point, d: Point) -> Ordering {
    let (p, diffs, det) = lengths_proof(a, b, c, d);
    p.sign(det)
        .or_else(|| lengths_integer_from(&p, diffs))
        .unwrap_or_else(|| lengths_exact(a, b, c, d))
}

/// Compares the lengths of the segments `ab` and `cd`.
///
/// # Question and sign
/// The sign of `|a - b|² - |c - d|²`: [`Ordering::Less`] when `ab` is
/// strictly shorter than `cd`, `Equal` when they have exactly the same
/// length, `Greater` when `ab` is longer. The order of the two endpoints of
/// a segment does not matter. This is the comparison an exact EMST (Kruskal,
/// Prim) sorts its edges with.
///
/// # Polynomial
/// `(a.x-b.x)² + (a.y-b.y)² - (c.x-d.x)² - (c.y-d.y)²`, degree 2.
///
/// # Exactness
/// Exact for **every finite input**. A floating-point filter (error bound
/// `(4 + 56ε)ε` times the sum of the two squared lengths, plus `2^-1022`
/// for underflow; overflow abstains; derivation in `docs/predicates.md`)
/// answers unless the
/// lengths are within about 4 ulps of each other; then the error-free stage
/// ([`crate::errorfree`]: exact ties on grids), the integer stage (exact
/// differences spanning at most 62 bits, in `i128`), and last the exact
/// polynomial: in stack expansions (two exact differences per segment,
/// squared and summed; no allocation) when the four points lie in the
/// degree-2 domain of [`crate::domain`], else in exact dyadic integers.
///
/// # Degenerate cases
/// A segment with equal endpoints has length 0: `compare_lengths(a, a, c, d)`
/// is `Equal` if `c == d`, else `Less`.
///
/// # References
/// J. R. Shewchuk, DCG 18(3):305–363, 1997 (expansions); CGAL `Compare_distance_2`.
///
/// # Example
/// ```
/// use lune_predicates::{compare_lengths, Point};
/// use core::cmp::Ordering;
/// let o = Point::new(0.0, 0.0);
/// assert_eq!(compare_lengths(o, Point::new(3.0, 4.0), o, Point::new(5.0, 0.0)), Ordering::Equal);
/// ```
#[inline]
pub fn compare_lengths(a: Point, b: Point, c: Point, d: Point) -> Ordering {
    lengths_filter(a, b, c, d).unwrap_or_else(|| lengths_after_filter(a, b, c, d))
}

/// Which of `q` and `r` is closer to `p`.
///
/// # Question and sign
/// The sign of `|p - q|² - |p - r|²`: [`Ordering::Less`] when `q` is strictly
/// closer to `p` than `r`, `Equal` when both are at exactly the same
/// distance, `Greater` when `r` is closer. (CGAL's `compare_distance(p, q, r)`.)
///
/// # Polynomial
/// `(q.x-p.x)² + (q.y-p.y)² - (r.x-p.x)² - (r.y-p.y)²`, degree 2.
///
/// # Exactness
/// [`compare_lengths`]`(p, q, p, r)`: same filter `(4 + 56ε)ε`, same exact
/// path; exact for every finite input.
///
/// # Degenerate cases
/// `q == r` gives `Equal`; `q == p != r` gives `Less`.
///
/// # References
/// J. R. Shewchuk, DCG 18(3):305–363, 1997; CGAL `Compare_distance_2`.
///
/// # Example
/// ```
/// use lune_predicates::{compare_distance, Point};
/// use core::cmp::Ordering;
/// let p = Point::new(0.0, 0.0);
/// assert_eq!(compare_distance(p, Point::new(1.0, 0.0), Point::new(0.0, 2.0)), Ordering::Less);
/// ```
#[inline]
pub fn compare_distance(p: Point, q: Point, r: Point) -> Ordering {
    compare_lengths(p, q, p, r)
}

/// Filter stage of [`compare_distance_to`] (bound `(4 + 56ε)ε`; `r²` has rounding depth 1).
#[inline]
pub fn distance_to_filter(c: Point, r: f64, x: Point) -> Option<Ordering> {
    let (dx, dy) = (x.x - c.x, x.y - c.y);
    let l = dx * dx + dy * dy;
    let r2 = r * r;
    certified_sign(l - r2, l + r2, DIST2_ERRBOUND, UNDERFLOW_2)
}

/// Error-free stage of [`compare_distance_to`] (see [`crate::errorfree`]):
/// leaves the two differences and `r` itself.
#[inline]
pub fn distance_to_error_free(c: Point, r: f64, x: Point) -> Option<Ordering> {
    let mut p = Proof::new();
    let (dx, dy) = (p.diff(x.x, c.x), p.diff(x.y, c.y));
    let r = p.value(r);
    let det = (dx * dx + dy * dy) - r * r;
    let sq = p.leaves().mul(p.leaves());
    let len = sq.add(sq);
    p.node(sq);
    p.node(len);
    p.node(len.add(sq));
    p.sign(det)
}

/// Exact stage of [`compare_distance_to`], for every finite input: on the
/// stack (at most 18 components) inside the degree-2 domain (`r` counted as
/// a coordinate), else in exact dyadic integers.
pub fn distance_to_exact(c: Point, r: f64, x: Point) -> Ordering {
    if fits([c.x, c.y, r, x.x, x.y], 2) {
        let diff: Stack<18> = dist2_stack(x, c).sub(&Stack::<2>::product(r, r));
        diff.sign()
    } else {
        distance_to_dyadic(c, r, x)
    }
}

/// The dyadic last stage of [`compare_distance_to`] (`dyadic.rs`; `r` is
/// in the units of the coordinates, the form is homogeneous of degree 2).
#[inline(never)]
fn distance_to_dyadic(c: Point, r: f64, x: Point) -> Ordering {
    let [cx, cy, r, xx, xy] = integers([c.x, c.y, r, x.x, x.y]);
    dist2_int(&xx, &xy, &cx, &cy).sub(&r.mul(&r)).sign()
}

#[inline(never)]
fn distance_to_after_filter(c: Point, r: f64, x: Point) -> Ordering {
    distance_to_error_free(c, r, x).unwrap_or_else(|| distance_to_exact(c, r, x))
}

/// Where `x` lies relative to the circle with centre `c` and radius `r`.
///
/// # Question and sign
/// The sign of `|x - c|² - r²`: [`Ordering::Less`] when `x` is strictly
/// inside the disk, `Equal` on the circle, `Greater` outside. The sign of
/// `r` does not matter (only `r²` enters).
///
/// This is the predicate for a circle whose centre and radius are *given*
/// `f64` values, for instance CRWN's prune circle, whose centre is an inexact
/// construction. The answer is exact **for those `f64` values**: it does not
/// repair the error of the construction that produced them, but it is a
/// consistent, reproducible decision about a well-defined circle.
///
/// # Polynomial
/// `(x.x-c.x)² + (x.y-c.y)² - r²`, degree 2 (in `c`, `x` and `r`).
///
/// # Exactness
/// Filter `(4 + 56ε)ε` (the sum of `|x-c|²` and `r²` as permanent, plus
/// `2^-1022`), the error-free stage, then exact stack expansions when `c`,
/// `x` and `r` together lie in the degree-2 domain, else exact dyadic
/// integers: exact for every finite `c`, `r`, `x` (a computed centre far
/// outside the input's range included).
///
/// # Degenerate cases
/// `r == 0`: `Equal` iff `x == c`, else `Greater`.
///
/// # References
/// Shewchuk, DCG 18(3):305–363, 1997; the thesis's CRWN (`../THESIS.md`).
///
/// # Example
/// ```
/// use lune_predicates::{compare_distance_to, Point};
/// use core::cmp::Ordering;
/// let c = Point::new(1.0, 1.0);
/// assert_eq!(compare_distance_to(c, 5.0, Point::new(4.0, 5.0)), Ordering::Equal);
/// ```
#[inline]
pub fn compare_distance_to(c: Point, r: f64, x: Point) -> Ordering {
    distance_to_filter(c, r, x).unwrap_or_else(|| distance_to_after_filter(c, r, x))
}

#[cfg(test)]
mod tests {
    use super::*;
    use Ordering::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn compare_distance_every_sign() {
        let o = p(0., 0.);
        assert_eq!(compare_distance(o, p(3., 4.), p(5., 0.)), Equal);
        assert_eq!(compare_distance(o, p(3., 4.), p(5., 0.1)), Less);
        assert_eq!(compare_distance(o, p(3., 4.1), p(5., 0.)), Greater);
        assert_eq!(compare_distance(o, o, o), Equal);
        assert_eq!(compare_distance(o, o, p(1., 0.)), Less);
    }

    #[test]
    fn compare_distance_one_ulp_apart_near_a_big_offset() {
        // |p-q| = |p-r| = 5 exactly after a translation by 2^30; then r one ulp out.
        let t = 2f64.powi(30);
        let (pp, q, r) = (p(t, t), p(t + 3., t + 4.), p(t + 5., t));
        assert_eq!(compare_distance(pp, q, r), Equal);
        let r_out = p(f64::from_bits((t + 5.).to_bits() + 1), t);
        assert_eq!(compare_distance(pp, q, r_out), Less);
        let r_in = p(f64::from_bits((t + 5.).to_bits() - 1), t);
        assert_eq!(compare_distance(pp, q, r_in), Greater);
        assert_eq!(
            lengths_filter(pp, q, pp, r),
            None,
            "an exact tie must reach the exact stage"
        );
    }

    #[test]
    fn compare_lengths_every_sign() {
        let (a, b) = (p(1., 1.), p(4., 5.));
        assert_eq!(compare_lengths(a, b, p(0., 0.), p(0., 5.)), Equal);
        assert_eq!(compare_lengths(b, a, p(0., 0.), p(0., 5.)), Equal);
        assert_eq!(compare_lengths(a, b, p(0., 0.), p(0., 6.)), Less);
        assert_eq!(compare_lengths(a, b, p(0., 0.), p(0., 4.)), Greater);
        assert_eq!(compare_lengths(a, a, p(2., 2.), p(2., 2.)), Equal);
    }

    #[test]
    fn compare_distance_to_every_sign() {
        let c = p(0.5, -0.25);
        assert_eq!(compare_distance_to(c, 5., p(3.5, 3.75)), Equal);
        assert_eq!(compare_distance_to(c, 5., p(3.5, 3.7)), Less);
        assert_eq!(compare_distance_to(c, 5., p(3.5, 3.8)), Greater);
        assert_eq!(compare_distance_to(c, -5., p(3.5, 3.75)), Equal);
        assert_eq!(compare_distance_to(c, 0., c), Equal);
        assert_eq!(compare_distance_to(c, 0., p(0.5, 0.)), Greater);
    }

    #[test]
    fn exact_stage_agrees_with_filter_on_clear_cases() {
        let (a, b, c, d) = (p(0.1, 0.2), p(0.7, -0.3), p(1e-3, 5.), p(0.3, 4.4));
        assert_eq!(lengths_filter(a, b, c, d), Some(lengths_exact(a, b, c, d)));
        assert_eq!(
            distance_to_filter(a, 0.3, b),
            Some(distance_to_exact(a, 0.3, b))
        );
    }
}
