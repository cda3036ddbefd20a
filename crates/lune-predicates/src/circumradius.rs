//! `compare_circumradius`: the circumradius of a triangle against a length.

use crate::basic::{orient2d, Orientation};
use crate::bounds::{certified_sign, CIRCUMRADIUS_ERRBOUND, UNDERFLOW_4};
use crate::distance::{dist2_exact, dist2_int};
use crate::domain::fits;
use crate::dyadic::integers;
use crate::errorfree::{Proof, Span};
use crate::expansion::Expansion;
use crate::point::Point;
use core::cmp::Ordering;

/// Filter stage of [`compare_circumradius`] for a non-degenerate `abc`: the sign of
/// `|ab|²|bc|²|ca|² - 4 O² |pq|²` (bound `(14 + 476ε)ε` plus the absolute
/// term; sound for every finite input).
#[inline]
pub fn circumradius_filter(a: Point, b: Point, c: Point, p: Point, q: Point) -> Option<Ordering> {
    let sq = |u: Point, v: Point| {
        let (dx, dy) = (u.x - v.x, u.y - v.y);
        dx * dx + dy * dy
    };
    let (lab, lbc, lca) = (sq(a, b), sq(b, c), sq(c, a));
    let lhs = (lab * lbc) * lca;
    let t1 = (a.x - c.x) * (b.y - c.y);
    let t2 = (a.y - c.y) * (b.x - c.x);
    let o = t1 - t2;
    let o_perm = t1.abs() + t2.abs();
    let lpq = sq(p, q);
    let rhs = (4.0 * (o * o)) * lpq;
    let permanent = lhs + (4.0 * (o_perm * o_perm)) * lpq;
    // Underflow: at most 32 (S + 1)² errors of 2^-1075 (`docs/predicates.md`).
    let s = lab + lbc + lca + lpq + o_perm + 1.0;
    certified_sign(
        lhs - rhs,
        permanent,
        CIRCUMRADIUS_ERRBOUND,
        (s * s) * UNDERFLOW_4,
    )
}

/// Error-free stage of [`circumradius_filter`]'s polynomial (see
/// [`crate::errorfree`]), evaluated as the filter does. Twelve differences
/// of common span `D`: the lengths `D²` plus one bit, their triple product
/// degree 6; `O` likewise, `4·O²·|pq|²` degree 6; the test reads roughly
/// `h - g ≤ 7` for `D = [g, h)`.
#[inline]
pub fn circumradius_error_free(
    a: Point,
    b: Point,
    c: Point,
    p: Point,
    q: Point,
) -> Option<Ordering> {
    let mut pr = Proof::new();
    let mut sq = |u: Point, v: Point| {
        let (dx, dy) = (pr.diff(u.x, v.x), pr.diff(u.y, v.y));
        dx * dx + dy * dy
    };
    let lhs = (sq(a, b) * sq(b, c)) * sq(c, a);
    let lpq = sq(p, q);
    let t1 = pr.diff(a.x, c.x) * pr.diff(b.y, c.y);
    let t2 = pr.diff(a.y, c.y) * pr.diff(b.x, c.x);
    let o = t1 - t2;
    let det = lhs - (4.0 * (o * o)) * lpq;
    let prod = pr.leaves().mul(pr.leaves());
    let pair = prod.add(prod);
    let quartic = pair.mul(pair);
    let sextic = quartic.mul(pair);
    let rhs = Span::of(4.0).mul(quartic).mul(pair);
    for s in [prod, pair, quartic, sextic, rhs, sextic.add(rhs)] {
        pr.node(s);
    }
    pr.sign(det)
}

#[inline(never)]
fn circumradius_after_filter(a: Point, b: Point, c: Point, p: Point, q: Point) -> Ordering {
    circumradius_error_free(a, b, c, p, q).unwrap_or_else(|| circumradius_exact(a, b, c, p, q))
}

/// Exact stage of [`circumradius_filter`]'s polynomial, for every finite
/// input: (heap) expansions inside the degree-6 domain, else exact dyadic
/// integers.
pub fn circumradius_exact(a: Point, b: Point, c: Point, p: Point, q: Point) -> Ordering {
    if fits([a.x, a.y, b.x, b.y, c.x, c.y, p.x, p.y, q.x, q.y], 6) {
        circumradius_expansion(a, b, c, p, q)
    } else {
        circumradius_dyadic(a, b, c, p, q)
    }
}

/// The dyadic last stage of [`circumradius_exact`] (`dyadic.rs`).
#[inline(never)]
fn circumradius_dyadic(a: Point, b: Point, c: Point, p: Point, q: Point) -> Ordering {
    let [ax, ay, bx, by, cx, cy, px, py, qx, qy] =
        integers([a.x, a.y, b.x, b.y, c.x, c.y, p.x, p.y, q.x, q.y]);
    let lhs = dist2_int(&ax, &ay, &bx, &by)
        .mul(&dist2_int(&bx, &by, &cx, &cy))
        .mul(&dist2_int(&cx, &cy, &ax, &ay));
    let o = ax
        .sub(&cx)
        .mul(&by.sub(&cy))
        .sub(&ay.sub(&cy).mul(&bx.sub(&cx)));
    let rhs = o.mul(&o).shl(2).mul(&dist2_int(&px, &py, &qx, &qy));
    lhs.sub(&rhs).sign()
}

/// The expansion stage of [`circumradius_exact`], inside the domain.
fn circumradius_expansion(a: Point, b: Point, c: Point, p: Point, q: Point) -> Ordering {
    let lhs = dist2_exact(a, b)
        .mul(&dist2_exact(b, c))
        .mul(&dist2_exact(c, a));
    let o = Expansion::diff(a.x, c.x)
        .mul(&Expansion::diff(b.y, c.y))
        .sub(&Expansion::diff(a.y, c.y).mul(&Expansion::diff(b.x, c.x)));
    let rhs = o.square().scale(4.0).mul(&dist2_exact(p, q));
    lhs.sub(&rhs).sign()
}

/// Compares the circumradius of the triangle `abc` with the length `|pq|`.
///
/// # Question and sign
/// The sign of `R(abc)² - |p - q|²`: [`Ordering::Less`] when the circumradius
/// is strictly smaller than `|pq|`, `Equal` when equal, `Greater` when
/// larger. CR compares an RNG edge with `d_i`, the distance from a site to
/// the farthest vertex of its Voronoi cell; a Voronoi vertex is the
/// circumcentre of a Delaunay triangle incident to the site, so `d_i` is that
/// triangle's circumradius and CR's deletion test `d_i < |p_i p_j|` is
/// `compare_circumradius(a, b, c, p_i, p_j) == Less`, exactly, with no
/// circumcentre ever constructed.
///
/// # Polynomial
/// `R² = |ab|² |bc|² |ca|² / (4 O²)` with `O` the [`orient2d`] determinant
/// (twice the signed area), so the sign is that of
/// `|ab|² |bc|² |ca|² - 4 O² |pq|²`, degree 6.
///
/// # Exactness
/// [`orient2d`] first (exact), then a filter with bound `(14 + 476ε)ε` times
/// the permanent `|ab|²|bc|²|ca|² + 4 (|t1| + |t2|)² |pq|²` plus
/// `2^-1022 (S + 1)²` for underflow (`S` the sum of the four squared lengths
/// and `|t1| + |t2|`), the error-free stage, else exact (heap) expansions
/// inside the degree-6 domain of [`crate::domain`]
/// ([`MAX_DEGREE`](crate::domain::MAX_DEGREE) is this predicate's degree),
/// exact dyadic integers outside it: exact for every finite input.
///
/// # Degenerate cases
/// `a, b, c` collinear (or two of them equal): the circumradius is taken as
/// infinite, `Greater` (also for `p == q`). A non-degenerate `abc` with
/// `p == q`: `Greater`.
///
/// # References
/// A. K. Das, MSc thesis, University of Windsor (CR); A. Mukhopadhyay and
/// A. Das, ISVD 2006, 246–251.
///
/// # Example
/// ```
/// use lune_predicates::{compare_circumradius, Point};
/// use core::cmp::Ordering;
/// // A triangle inscribed in the circle of radius 5 about the origin.
/// let (a, b, c) = (Point::new(3.0, 4.0), Point::new(-3.0, 4.0), Point::new(5.0, 0.0));
/// let o = Point::new(0.0, 0.0);
/// assert_eq!(compare_circumradius(a, b, c, o, Point::new(0.0, 5.0)), Ordering::Equal);
/// assert_eq!(compare_circumradius(a, b, c, o, Point::new(0.0, 5.5)), Ordering::Less);
/// ```
#[inline]
pub fn compare_circumradius(a: Point, b: Point, c: Point, p: Point, q: Point) -> Ordering {
    if orient2d(a, b, c) == Orientation::Collinear {
        return Ordering::Greater;
    }
    circumradius_filter(a, b, c, p, q).unwrap_or_else(|| circumradius_after_filter(a, b, c, p, q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use Ordering::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn compare_circumradius_every_sign() {
        let (a, b, c) = (p(3., 4.), p(-4., -3.), p(5., 0.));
        let o = p(0., 0.);
        assert_eq!(compare_circumradius(a, b, c, o, p(3., -4.)), Equal);
        assert_eq!(compare_circumradius(c, b, a, p(3., -4.), o), Equal); // clockwise, swapped
        assert_eq!(compare_circumradius(a, b, c, o, p(4.9, 0.)), Greater);
        assert_eq!(compare_circumradius(a, b, c, o, p(5.1, 0.)), Less);
        assert_eq!(compare_circumradius(a, b, c, o, o), Greater);
    }

    #[test]
    fn collinear_triangle_has_infinite_circumradius() {
        let (a, b, c) = (p(0., 0.), p(1., 1.), p(2., 2.));
        assert_eq!(
            compare_circumradius(a, b, c, p(0., 0.), p(1e300, 0.)),
            Greater
        );
        assert_eq!(compare_circumradius(a, a, c, p(0., 0.), p(0., 0.)), Greater);
    }

    #[test]
    fn circumradius_of_a_thin_triangle_near_a_tie() {
        // Right triangle with hypotenuse 10: R = 5 exactly; shift by 2^20.
        let t = 2f64.powi(20);
        let (a, b, c) = (p(t - 5., t), p(t + 5., t), p(t + 3., t + 4.));
        assert_eq!(compare_circumradius(a, b, c, p(0., 0.), p(5., 0.)), Equal);
        let five_up = f64::from_bits(5f64.to_bits() + 1);
        assert_eq!(
            compare_circumradius(a, b, c, p(0., 0.), p(five_up, 0.)),
            Less
        );
        assert_eq!(circumradius_filter(a, b, c, p(0., 0.), p(5., 0.)), None);
    }
}
