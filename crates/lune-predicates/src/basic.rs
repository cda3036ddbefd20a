//! Orientation and in-circle, through `robust`, and the symbolically
//! perturbed in-circle that makes the Delaunay triangulation unique.

use crate::bounds::{
    certified_sign, INCIRCLE_ERRBOUND_A, ORIENT_ERRBOUND_A, UNDERFLOW_2, UNDERFLOW_4,
};
use crate::domain::fits;
use crate::dyadic::{integers, Int};
use crate::errorfree::Proof;
use crate::integer::in_circle_integer;
use crate::point::{lexicographic, Point};
use core::cmp::Ordering;

/// Which way three points turn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// `a, b, c` make a left turn: `c` lies strictly left of the directed line `ab`.
    CounterClockwise,
    /// `a, b, c` make a right turn: `c` lies strictly right of the directed line `ab`.
    Clockwise,
    /// The three points lie on one line (two or three of them may coincide).
    Collinear,
}

impl Orientation {
    /// The orientation of the same points in the other order (`a, c, b`).
    #[inline]
    pub fn reversed(self) -> Self {
        match self {
            Orientation::CounterClockwise => Orientation::Clockwise,
            Orientation::Clockwise => Orientation::CounterClockwise,
            Orientation::Collinear => Orientation::Collinear,
        }
    }
}

/// Where a point lies relative to the circle through three points, for the
/// circle oriented by those three points.
///
/// For a counter-clockwise triple `a, b, c`, `Inside` means inside the disk.
/// For a clockwise triple the answer is mirrored (`Inside` means outside the
/// disk), exactly as for the determinant whose sign it reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CircleSide {
    /// Positive side of the oriented circle (inside the disk when `a, b, c` is counter-clockwise).
    Inside,
    /// Negative side of the oriented circle (outside the disk when `a, b, c` is counter-clockwise).
    Outside,
    /// On the circle (the four points are cocircular, or `a, b, c` are collinear and `d` on their line).
    On,
}

/// The one place where `robust`'s `f64` result becomes a sign.
///
/// `robust` returns a value whose *sign* is exact (its magnitude is only an
/// approximation); positive, negative and zero are all that is read from it.
#[inline]
fn robust_sign(value: f64) -> Ordering {
    debug_assert!(
        !value.is_nan(),
        "robust returned NaN: input out of the predicates' domain"
    );
    if value > 0.0 {
        Ordering::Greater
    } else if value < 0.0 {
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

#[inline]
fn coord(p: Point) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// The orientation of the triangle `a, b, c`.
///
/// The sign of the degree-2 polynomial
/// `(a.x - c.x) (b.y - c.y) - (a.y - c.y) (b.x - c.x)`
/// (twice the signed area): positive is [`Orientation::CounterClockwise`].
///
/// # Exactness
/// Exact for **every finite input**, in three stages: Shewchuk's
/// floating-point filter (error bound `(3 + 32ε)ε` times
/// `|detleft| + |detright|`, plus `2^-1022` for underflow; overflow
/// abstains); when the rounded determinant is exactly zero, the error-free
/// stage of [`crate::errorfree`] (exact ties on grids and integers);
/// Shewchuk's adaptive `orient2d` through `robust` when the three points lie
/// in the degree-2 domain of [`crate::domain`], else the determinant in
/// exact dyadic integers (which cannot overflow or underflow).
///
/// # Degenerate cases
/// Any two equal points, or three points on a line: [`Orientation::Collinear`].
///
/// # References
/// J. R. Shewchuk, DCG 18(3):305–363, 1997.
#[inline]
pub fn orient2d(a: Point, b: Point, c: Point) -> Orientation {
    // The expression as `robust` writes it; the differences are recomputed
    // out of line (keeps this path as small as robust's).
    let detleft = (a.x - c.x) * (b.y - c.y);
    let detright = (a.y - c.y) * (b.x - c.x);
    let det = detleft - detright;
    let bound = ORIENT_ERRBOUND_A * (detleft.abs() + detright.abs()) + UNDERFLOW_2;
    if det > bound {
        Orientation::CounterClockwise
    } else if -det > bound {
        Orientation::Clockwise
    } else {
        orient2d_exact(a, b, c, det)
    }
}

/// The stages after the filter, out of line so that the filtered path stays small.
#[inline(never)]
fn orient2d_exact(a: Point, b: Point, c: Point, det: f64) -> Orientation {
    // The error-free stage only where it pays: an exact evaluation that the
    // filter could not certify is (almost always) an exact zero, a tie; a
    // rounded non-zero `det` goes straight to `robust` (exact either way).
    let error_free = if det == 0.0 {
        orient_error_free(a, b, c, [a.x - c.x, b.y - c.y, a.y - c.y, b.x - c.x], det)
    } else {
        None
    };
    let sign = error_free.unwrap_or_else(|| {
        if fits([a.x, a.y, b.x, b.y, c.x, c.y], 2) {
            robust_sign(robust::orient2d(coord(a), coord(b), coord(c)))
        } else {
            orient_dyadic(a, b, c)
        }
    });
    match sign {
        Ordering::Greater => Orientation::CounterClockwise,
        Ordering::Less => Orientation::Clockwise,
        Ordering::Equal => Orientation::Collinear,
    }
}

/// The dyadic last stage of [`orient2d`] (outside the domain): the
/// determinant on the coordinates as exact integers (`dyadic.rs`).
#[inline(never)]
fn orient_dyadic(a: Point, b: Point, c: Point) -> Ordering {
    let [ax, ay, bx, by, cx, cy] = integers([a.x, a.y, b.x, b.y, c.x, c.y]);
    orient_int(&ax, &ay, &bx, &by, &cx, &cy).sign()
}

/// `(ax-cx)(by-cy) - (ay-cy)(bx-cx)` in exact integers.
fn orient_int(ax: &Int, ay: &Int, bx: &Int, by: &Int, cx: &Int, cy: &Int) -> Int {
    ax.sub(cx)
        .mul(&by.sub(cy))
        .sub(&ay.sub(cy).mul(&bx.sub(cx)))
}

/// The error-free stage of [`orient2d`], given the four differences
/// `[a.x-c.x, b.y-c.y, a.y-c.y, b.x-c.x]` and `det` as the filter computed them.
///
/// Spans (see [`crate::errorfree`]): products `2d`, `det` one bit more.
#[inline]
fn orient_error_free(a: Point, b: Point, c: Point, d: [f64; 4], det: f64) -> Option<Ordering> {
    let mut p = Proof::new();
    p.diff_computed(a.x, c.x, d[0]);
    p.diff_computed(b.y, c.y, d[1]);
    p.diff_computed(a.y, c.y, d[2]);
    p.diff_computed(b.x, c.x, d[3]);
    let prod = p.leaves().mul(p.leaves());
    p.node(prod);
    p.node(prod.add(prod));
    p.sign(det)
}

/// Error-free stage of [`orient2d`] alone (see [`crate::stages`]): the exact
/// sign of the orientation determinant when its `f64` evaluation is proven
/// free of rounding errors, else `None`.
pub fn orient2d_error_free(a: Point, b: Point, c: Point) -> Option<Ordering> {
    let d = [a.x - c.x, b.y - c.y, a.y - c.y, b.x - c.x];
    orient_error_free(a, b, c, d, d[0] * d[1] - d[2] * d[3])
}

/// Where `d` lies relative to the circle through `a, b, c`, oriented by them.
///
/// The sign of the degree-4 determinant
/// ```text
/// | a.x-d.x  a.y-d.y  (a.x-d.x)²+(a.y-d.y)² |
/// | b.x-d.x  b.y-d.y  (b.x-d.x)²+(b.y-d.y)² |
/// | c.x-d.x  c.y-d.y  (c.x-d.x)²+(c.y-d.y)² |
/// ```
/// which equals `det[[x, y, x²+y², 1]]` over the rows `a, b, c, d`: positive
/// ([`CircleSide::Inside`]) when `a, b, c` is counter-clockwise and `d` is
/// strictly inside their circle. A clockwise `a, b, c` flips the sign.
///
/// # Exactness
/// Exact for **every finite input**, in four stages: Shewchuk's filter
/// (bound `(10 + 128ε)ε` times the permanent, plus `2^-1022 (L + 1)` for
/// underflow, `L` the sum of the three lifts; overflow abstains); the
/// error-free stage of [`crate::errorfree`], which resolves exact ties on
/// grids and integer input in a few integer operations; the integer stage
/// (the determinant in 256-bit integers when the six differences are exact
/// and span at most 62 bits: near-cocircular points such as samples of a
/// circle); Shewchuk's adaptive `incircle` through `robust` when the four
/// points lie in the degree-4 domain of [`crate::domain`], else the
/// determinant in exact dyadic integers.
///
/// # Degenerate cases
/// Cocircular points give [`CircleSide::On`]; so do collinear `a, b, c` with
/// `d` on their line. See [`in_circle_perturbed`] for the tie-break that the
/// Delaunay triangulation uses.
///
/// # References
/// J. R. Shewchuk, DCG 18(3):305–363, 1997.
#[inline]
pub fn in_circle(a: Point, b: Point, c: Point, d: Point) -> CircleSide {
    let (diffs, det, permanent, absolute) = in_circle_eval(a, b, c, d);
    let sign = match certified_sign(det, permanent, INCIRCLE_ERRBOUND_A, absolute) {
        Some(sign) => sign,
        None => in_circle_exact(a, b, c, d, diffs, det),
    };
    match sign {
        Ordering::Greater => CircleSide::Inside,
        Ordering::Less => CircleSide::Outside,
        Ordering::Equal => CircleSide::On,
    }
}

/// The `f64` evaluation of the in-circle determinant, exactly as `robust`
/// (and `predicates.c`) performs it: the six differences
/// `[adx, bdx, cdx, ady, bdy, cdy]`, `det`, its permanent, and the absolute
/// term of the bound, `2^-1022 (L + 1)` with `L` the sum of the three lifts
/// (it covers the underflow errors, `docs/predicates.md`).
#[inline]
fn in_circle_eval(a: Point, b: Point, c: Point, d: Point) -> ([f64; 6], f64, f64, f64) {
    let (adx, bdx, cdx) = (a.x - d.x, b.x - d.x, c.x - d.x);
    let (ady, bdy, cdy) = (a.y - d.y, b.y - d.y, c.y - d.y);

    let bdxcdy = bdx * cdy;
    let cdxbdy = cdx * bdy;
    let alift = adx * adx + ady * ady;

    let cdxady = cdx * ady;
    let adxcdy = adx * cdy;
    let blift = bdx * bdx + bdy * bdy;

    let adxbdy = adx * bdy;
    let bdxady = bdx * ady;
    let clift = cdx * cdx + cdy * cdy;

    let det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * alift
        + (cdxady.abs() + adxcdy.abs()) * blift
        + (adxbdy.abs() + bdxady.abs()) * clift;
    let absolute = (alift + blift + clift + 1.0) * UNDERFLOW_4;
    ([adx, bdx, cdx, ady, bdy, cdy], det, permanent, absolute)
}

/// The stages after the filter, out of line so that the filtered path stays small.
#[inline(never)]
fn in_circle_exact(a: Point, b: Point, c: Point, d: Point, diffs: [f64; 6], det: f64) -> Ordering {
    let proof = in_circle_proof(a, b, c, d, diffs);
    proof
        .sign(det)
        .or_else(|| {
            proof
                .leaves_exact()
                .then(|| in_circle_integer(diffs, proof.leaves()))
                .flatten()
        })
        .unwrap_or_else(|| {
            if fits([a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y], 4) {
                robust_sign(robust::incircle(coord(a), coord(b), coord(c), coord(d)))
            } else {
                in_circle_dyadic(a, b, c, d)
            }
        })
}

/// The dyadic last stage of [`in_circle`] (outside the domain): the
/// determinant on the coordinates as exact integers (`dyadic.rs`).
#[inline(never)]
fn in_circle_dyadic(a: Point, b: Point, c: Point, d: Point) -> Ordering {
    let [ax, ay, bx, by, cx, cy, dx, dy] = integers([a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y]);
    let (adx, ady) = (ax.sub(&dx), ay.sub(&dy));
    let (bdx, bdy) = (bx.sub(&dx), by.sub(&dy));
    let (cdx, cdy) = (cx.sub(&dx), cy.sub(&dy));
    let lift = |x: &Int, y: &Int| x.mul(x).add(&y.mul(y));
    let minor = |x1: &Int, y1: &Int, x2: &Int, y2: &Int| x1.mul(y2).sub(&x2.mul(y1));
    lift(&adx, &ady)
        .mul(&minor(&bdx, &bdy, &cdx, &cdy))
        .add(&lift(&bdx, &bdy).mul(&minor(&cdx, &cdy, &adx, &ady)))
        .add(&lift(&cdx, &cdy).mul(&minor(&adx, &ady, &bdx, &bdy)))
        .sign()
}

/// The error-free proof for [`in_circle`] on the filter's differences.
///
/// Spans over the common span `D` of the six differences: the products and
/// squares `D²`, the lifts and the 2×2 minors one bit more, their products,
/// then two sums. With `D = [g, h)` the last node is `[4g, 4h + 4)`: the test
/// is `h - g ≤ 12` (and no underflow or overflow).
#[inline]
fn in_circle_proof(a: Point, b: Point, c: Point, d: Point, diffs: [f64; 6]) -> Proof {
    let mut p = Proof::new();
    p.diff_computed(a.x, d.x, diffs[0]);
    p.diff_computed(b.x, d.x, diffs[1]);
    p.diff_computed(c.x, d.x, diffs[2]);
    p.diff_computed(a.y, d.y, diffs[3]);
    p.diff_computed(b.y, d.y, diffs[4]);
    p.diff_computed(c.y, d.y, diffs[5]);
    let prod = p.leaves().mul(p.leaves());
    let lift = prod.add(prod); // also the span of each minor
    let term = lift.mul(lift);
    let two = term.add(term);
    p.node(prod);
    p.node(lift);
    p.node(term);
    p.node(two);
    p.node(two.add(term));
    p
}

/// Filter stage of [`in_circle`] alone (see [`crate::stages`]): the sign of
/// the in-circle determinant when Shewchuk's bound (here `(10 + 128ε)ε`, plus
/// the absolute term for underflow) certifies its `f64` evaluation, else
/// `None`. Sound for every finite input.
pub fn in_circle_filter(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (_, det, permanent, absolute) = in_circle_eval(a, b, c, d);
    certified_sign(det, permanent, INCIRCLE_ERRBOUND_A, absolute)
}

/// Error-free stage of [`in_circle`] alone (see [`crate::stages`]): the exact
/// sign of the in-circle determinant when its `f64` evaluation is proven free
/// of rounding errors, else `None`. Independent of the filter: it also
/// answers clear cases that the filter would certify.
pub fn in_circle_error_free(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (diffs, det, _, _) = in_circle_eval(a, b, c, d);
    in_circle_proof(a, b, c, d, diffs).sign(det)
}

/// Integer stage of [`in_circle`] alone (see [`crate::stages`] and
/// `integer.rs`): the exact sign of the in-circle determinant in 256-bit
/// integer arithmetic when the six coordinate differences are exact and
/// share a span of at most 62 bits, else `None`.
pub fn in_circle_integer_stage(a: Point, b: Point, c: Point, d: Point) -> Option<Ordering> {
    let (diffs, _, _, _) = in_circle_eval(a, b, c, d);
    let proof = in_circle_proof(a, b, c, d, diffs);
    if proof.leaves_exact() {
        in_circle_integer(diffs, proof.leaves())
    } else {
        None
    }
}

/// [`in_circle`] with a symbolic perturbation that breaks every cocircular tie.
///
/// # The perturbation
/// Lift each point `p` to `(p.x, p.y, p.x² + p.y² + ε_p)`, where the `ε_p` are
/// infinitesimals of different orders: the lexicographically greatest of the
/// four points (see [`lexicographic`]) gets the largest, the next one a
/// smaller order, and so on (`ε_1 ≫ ε_2 ≫ ε_3 ≫ ε_4 > 0`). Because the order
/// is the lexicographic order of the coordinates, the perturbation depends on
/// the point *set* only, never on the input order, so every algorithm that
/// uses this predicate builds the same triangulation. This is the scheme of
/// CGAL's perturbed `side_of_oriented_circle` (Devillers, "Perturbations for
/// Delaunay and weighted Delaunay 3D triangulations", CGTA 44(3), 2011) in
/// the plane.
///
/// The perturbed determinant is
/// `D + ε_a·orient(b,c,d) − ε_b·orient(a,c,d) + ε_c·orient(a,b,d) − ε_d·orient(a,b,c)`
/// (the cofactors of the lifted column), so when `D = 0` its sign is the sign
/// of the first non-zero cofactor, taken in the order of the `ε`s. Each
/// cofactor is an exact [`orient2d`].
///
/// # Returns
/// [`CircleSide::Inside`] or [`CircleSide::Outside`] whenever `a, b, c` are
/// not collinear (the cofactor of `d` is then non-zero), which is the case
/// for every call the triangulation makes. `On` only when all four points are
/// collinear or some coincide.
///
/// # Exactness
/// Exact for every finite input: one [`in_circle`], plus up to four
/// [`orient2d`] only on exact ties.
///
/// # Preconditions
/// The four points are distinct (lune merges duplicates before triangulating).
pub fn in_circle_perturbed(a: Point, b: Point, c: Point, d: Point) -> CircleSide {
    match in_circle(a, b, c, d) {
        CircleSide::On => perturbed_tie(a, b, c, d),
        side => side,
    }
}

/// The tie-break of [`in_circle_perturbed`], out of line (it runs on exact ties only).
#[inline(never)]
fn perturbed_tie(a: Point, b: Point, c: Point, d: Point) -> CircleSide {
    // Indices 0..4 for a, b, c, d, ordered by decreasing perturbation with a
    // five-comparator sorting network (Knuth, TAOCP 3, §5.3.4).
    let pts = [a, b, c, d];
    let mut order = [0usize, 1, 2, 3];
    for (i, j) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
        if lexicographic(pts[order[i]], pts[order[j]]) == Ordering::Less {
            order.swap(i, j);
        }
    }
    for &i in &order {
        // Cofactor of the lifted coordinate of point i, with its sign (-1)^i.
        let (o, negate) = match i {
            0 => (orient2d(b, c, d), false),
            1 => (orient2d(a, c, d), true),
            2 => (orient2d(a, b, d), false),
            _ => (orient2d(a, b, c), true),
        };
        let o = if negate { o.reversed() } else { o };
        match o {
            Orientation::CounterClockwise => return CircleSide::Inside,
            Orientation::Clockwise => return CircleSide::Outside,
            Orientation::Collinear => {}
        }
    }
    CircleSide::On
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// Hand-checked: (0,0), (1,0), (0,1) turns left; twice its area is +1.
    #[test]
    fn ccw_triangle_is_counter_clockwise() {
        assert_eq!(
            orient2d(p(0., 0.), p(1., 0.), p(0., 1.)),
            Orientation::CounterClockwise
        );
        assert_eq!(
            orient2d(p(0., 0.), p(0., 1.), p(1., 0.)),
            Orientation::Clockwise
        );
        assert_eq!(
            orient2d(p(0., 0.), p(1., 1.), p(2., 2.)),
            Orientation::Collinear
        );
        assert_eq!(
            orient2d(p(1., 1.), p(1., 1.), p(5., -3.)),
            Orientation::Collinear
        );
    }

    /// Hand-checked: the unit circle through (1,0), (0,1), (-1,0), counter-clockwise.
    #[test]
    fn unit_circle_sides() {
        let (a, b, c) = (p(1., 0.), p(0., 1.), p(-1., 0.));
        assert_eq!(in_circle(a, b, c, p(0., 0.)), CircleSide::Inside);
        assert_eq!(in_circle(a, b, c, p(2., 0.)), CircleSide::Outside);
        assert_eq!(in_circle(a, b, c, p(0., -1.)), CircleSide::On);
        // Clockwise order mirrors the answer.
        assert_eq!(in_circle(c, b, a, p(0., 0.)), CircleSide::Outside);
    }

    /// The perturbed test never ties for a non-collinear triple, and it answers
    /// opposite for the two diagonals of a cocircular square, so exactly one
    /// diagonal is Delaunay.
    #[test]
    fn perturbed_square_picks_one_diagonal() {
        let (s0, s1, s2, s3) = (p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.));
        assert_eq!(in_circle(s0, s1, s2, s3), CircleSide::On);
        // Diagonal s0-s2: triangles (s0,s1,s2) and (s0,s2,s3); s3 against (s0,s1,s2).
        let a = in_circle_perturbed(s0, s1, s2, s3);
        // Diagonal s1-s3: triangles (s1,s2,s3) and (s1,s3,s0); s0 against (s1,s2,s3).
        let b = in_circle_perturbed(s1, s2, s3, s0);
        assert_ne!(a, CircleSide::On);
        assert_ne!(b, CircleSide::On);
        assert_ne!(a, b, "exactly one diagonal of the square must be legal");
    }

    /// The sorting network orders every permutation of four distinct points:
    /// the perturbed answer changes sign with each transposition.
    #[test]
    fn perturbed_is_alternating_for_all_24_orders_of_a_square() {
        let pts = [p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.)];
        let base = in_circle_perturbed(pts[0], pts[1], pts[2], pts[3]);
        let mut perm = [0usize, 1, 2, 3];
        // Heap's algorithm: each step is one transposition.
        let mut c = [0usize; 4];
        let mut parity = false;
        let mut i = 1;
        while i < 4 {
            if c[i] < i {
                let k = if i % 2 == 0 { 0 } else { c[i] };
                perm.swap(k, i);
                parity = !parity;
                let s = in_circle_perturbed(pts[perm[0]], pts[perm[1]], pts[perm[2]], pts[perm[3]]);
                let want = if parity {
                    match base {
                        CircleSide::Inside => CircleSide::Outside,
                        CircleSide::Outside => CircleSide::Inside,
                        CircleSide::On => CircleSide::On,
                    }
                } else {
                    base
                };
                assert_eq!(s, want, "{perm:?}");
                c[i] += 1;
                i = 1;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
    }

    /// The perturbed answer is the same for every rotation of the ccw triple
    /// (the perturbed determinant is invariant under even permutations).
    #[test]
    fn perturbed_rotation_invariant() {
        let (a, b, c, d) = (p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.));
        let s = in_circle_perturbed(a, b, c, d);
        assert_eq!(in_circle_perturbed(b, c, a, d), s);
        assert_eq!(in_circle_perturbed(c, a, b, d), s);
    }
}
