//! Disk and region tests: `diametral_side` (Gabriel), `lune_side` (RNG),
//! `beta_lune_side` and `beta_circle_side` (beta-skeletons), and `angle_sign`.

use crate::bounds::{
    certified_sign, BETA_CIRCLE_ERRBOUND, BETA_LUNE_ERRBOUND, DOT_ERRBOUND, UNDERFLOW_2,
    UNDERFLOW_4,
};
use crate::distance::{compare_distance, dist2_exact, dist2_int, dist2_stack};
use crate::domain::{fits, MAX_BETA};
use crate::dyadic::{integers, lowest_exponent, Int};
use crate::errorfree::{Proof, Span};
use crate::expansion::{Expansion, Stack};
use crate::integer::quadratic_integer;
use crate::point::Point;
use core::cmp::Ordering;

/// Where a point lies relative to a region (a disk, a lune, a beta-region).
///
/// The region of each predicate is *open*; `On` is its boundary (the closure
/// minus the region), `Outside` the rest of the plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DiskSide {
    /// Strictly inside the open region.
    Inside,
    /// On the boundary of the region.
    On,
    /// Strictly outside the closed region.
    Outside,
}

impl DiskSide {
    /// From the sign of a "signed distance" to the region: `Less` is
    /// [`DiskSide::Inside`], `Equal` [`DiskSide::On`], `Greater` [`DiskSide::Outside`].
    #[inline]
    pub fn from_sign(sign: Ordering) -> Self {
        match sign {
            Ordering::Less => DiskSide::Inside,
            Ordering::Equal => DiskSide::On,
            Ordering::Greater => DiskSide::Outside,
        }
    }

    /// The inverse of [`DiskSide::from_sign`].
    #[inline]
    pub fn sign(self) -> Ordering {
        match self {
            DiskSide::Inside => Ordering::Less,
            DiskSide::On => Ordering::Equal,
            DiskSide::Outside => Ordering::Greater,
        }
    }
}

/// Filter stage of the dot-product sign `sign((a-o)·(b-o))` (bound `(3 + 36ε)ε`).
#[inline]
pub fn dot_filter(o: Point, a: Point, b: Point) -> Option<Ordering> {
    let t1 = (a.x - o.x) * (b.x - o.x);
    let t2 = (a.y - o.y) * (b.y - o.y);
    certified_sign(t1 + t2, t1.abs() + t2.abs(), DOT_ERRBOUND, UNDERFLOW_2)
}

/// The four differences of `(a-o)·(b-o)`, the error-free proof of its `f64`
/// evaluation (two products, one sum), and the evaluation.
#[inline]
fn dot_proof(o: Point, a: Point, b: Point) -> (Proof, [f64; 4], f64) {
    let mut p = Proof::new();
    let (ax, bx) = (p.diff(a.x, o.x), p.diff(b.x, o.x));
    let (ay, by) = (p.diff(a.y, o.y), p.diff(b.y, o.y));
    let det = ax * bx + ay * by;
    let prod = p.leaves().mul(p.leaves());
    p.node(prod);
    p.node(prod.add(prod));
    (p, [ax, bx, ay, by], det)
}

/// Error-free stage of the dot-product sign (see [`crate::errorfree`]).
#[inline]
pub fn dot_error_free(o: Point, a: Point, b: Point) -> Option<Ordering> {
    let (p, _, det) = dot_proof(o, a, b);
    p.sign(det)
}

/// Integer stage of the dot-product sign (`integer.rs`): exact in `i128`
/// when the four differences are exact and share a span of at most 62 bits.
#[inline]
pub fn dot_integer(o: Point, a: Point, b: Point) -> Option<Ordering> {
    let (p, diffs, _) = dot_proof(o, a, b);
    dot_integer_from(&p, diffs)
}

#[inline]
fn dot_integer_from(p: &Proof, diffs: [f64; 4]) -> Option<Ordering> {
    if !p.leaves_exact() {
        return None;
    }
    quadratic_integer(diffs, p.leaves(), |[ax, bx, ay, by]| ax * bx + ay * by)
}

/// The exact dot product `(a-o)·(b-o)` on the stack (at most 16 components).
#[inline]
fn dot_stack(o: Point, a: Point, b: Point) -> Stack<16> {
    let x: Stack<8> = Stack::<2>::diff(a.x, o.x).mul(&Stack::<2>::diff(b.x, o.x));
    let y: Stack<8> = Stack::<2>::diff(a.y, o.y).mul(&Stack::<2>::diff(b.y, o.y));
    x.add(&y)
}

/// The exact dot product `(a-o)·(b-o)` as a (heap) expansion.
fn dot_expansion(o: Point, a: Point, b: Point) -> Expansion {
    Expansion::from_stack(&dot_stack(o, a, b))
}

/// Exact stage of the dot-product sign `sign((a-o)·(b-o))`, for every
/// finite input: on the stack inside the degree-2 domain, else in exact
/// dyadic integers.
pub fn dot_exact(o: Point, a: Point, b: Point) -> Ordering {
    if fits([o.x, o.y, a.x, a.y, b.x, b.y], 2) {
        dot_stack(o, a, b).sign()
    } else {
        dot_dyadic(o, a, b)
    }
}

/// `(a - o)·(b - o)` in exact integers.
fn dot_int(o: [&Int; 2], a: [&Int; 2], b: [&Int; 2]) -> Int {
    a[0].sub(o[0])
        .mul(&b[0].sub(o[0]))
        .add(&a[1].sub(o[1]).mul(&b[1].sub(o[1])))
}

/// The dyadic last stage of the dot-product sign (`dyadic.rs`).
#[inline(never)]
fn dot_dyadic(o: Point, a: Point, b: Point) -> Ordering {
    let [ox, oy, ax, ay, bx, by] = integers([o.x, o.y, a.x, a.y, b.x, b.y]);
    dot_int([&ox, &oy], [&ax, &ay], [&bx, &by]).sign()
}

/// `β` as an exact integer and the exponent of its unit: `β = n · 2^e`.
fn beta_int(beta: f64) -> (Int, i32) {
    let e = lowest_exponent(&[beta]);
    (Int::from_f64(beta, e), e)
}

/// Whether the beta predicates' expansion stages are exact: the points in
/// the domain of `degree` and `1 ≤ β ≤ MAX_BETA` (`crate::domain`).
#[inline]
fn beta_fits(p: Point, q: Point, r: Point, beta: f64, degree: u32) -> bool {
    (1.0..=MAX_BETA).contains(&beta) && fits([p.x, p.y, q.x, q.y, r.x, r.y], degree)
}

#[inline(never)]
fn dot_after_filter(o: Point, a: Point, b: Point) -> Ordering {
    let (p, diffs, det) = dot_proof(o, a, b);
    p.sign(det)
        .or_else(|| dot_integer_from(&p, diffs))
        .unwrap_or_else(|| dot_exact(o, a, b))
}

#[inline]
fn dot_sign(o: Point, a: Point, b: Point) -> Ordering {
    dot_filter(o, a, b).unwrap_or_else(|| dot_after_filter(o, a, b))
}

/// Whether the angle `a p b` is acute, right or obtuse.
///
/// # Question and sign
/// The sign of `(a - p)·(b - p)`: [`Ordering::Greater`] when the angle at `p`
/// is acute (less than 90°), `Equal` when it is exactly right, `Less` when it
/// is obtuse. NN-crust uses it to find the half-neighbour of `p`: the
/// nearest `b` with `(a - p)·(b - p) < 0`, i.e. on the other side of `p`.
///
/// # Polynomial
/// `(a.x-p.x)(b.x-p.x) + (a.y-p.y)(b.y-p.y)`, degree 2.
///
/// # Exactness
/// Filter `(3 + 36ε)ε` times `|t1| + |t2|` (the two products) plus
/// `2^-1022`, then the error-free stage, the integer stage (`i128`), and
/// exact stack expansions inside the degree-2 domain of [`crate::domain`]
/// (exact dyadic integers outside it): exact for every finite input.
///
/// # Degenerate cases
/// `a == p` or `b == p`: `Equal`. `a == b != p`: `Greater`.
///
/// # References
/// T. K. Dey and P. Kumar, "A simple provable algorithm for curve
/// reconstruction", SODA 1999, 893–894 (NN-crust).
///
/// # Example
/// ```
/// use lune_predicates::{angle_sign, Point};
/// use core::cmp::Ordering;
/// let p = Point::new(0.0, 0.0);
/// assert_eq!(angle_sign(p, Point::new(1.0, 0.0), Point::new(-1.0, 5.0)), Ordering::Less);
/// ```
#[inline]
pub fn angle_sign(p: Point, a: Point, b: Point) -> Ordering {
    dot_sign(p, a, b)
}

/// Where `r` lies relative to the disk with diameter `pq` (the Gabriel test).
///
/// # Question and sign
/// The sign of `(p - r)·(q - r)`: negative ([`DiskSide::Inside`]) exactly
/// when the angle `p r q` is obtuse, i.e. `r` is inside the open disk with
/// diameter `pq` (Thales); zero ([`DiskSide::On`]) on its circle; positive
/// ([`DiskSide::Outside`]) outside. The Gabriel graph of the contract keeps
/// `pq` iff every other `r` is `Outside` (closed disk empty); the beta = 1
/// skeleton keeps it iff none is `Inside` (open disk empty).
///
/// # Polynomial
/// `(p.x-r.x)(q.x-r.x) + (p.y-r.y)(q.y-r.y) = |r - m|² - |p - q|²/4`
/// (`m` the midpoint), degree 2.
///
/// # Exactness
/// As [`angle_sign`]: filter `(3 + 36ε)ε`, error-free stage, integer
/// stage, exact stack expansions (dyadic integers outside the domain);
/// exact for every finite input.
///
/// # Degenerate cases
/// `r == p` or `r == q`: `On` (they lie on the circle). `p == q`: the disk
/// is the single point `p`, so `On` if `r == p`, else `Outside`.
///
/// # References
/// K. R. Gabriel and R. R. Sokal, Systematic Zoology 18(3):259–278, 1969;
/// D. W. Matula and R. R. Sokal, Geographical Analysis 12(3):205–222, 1980.
///
/// # Example
/// ```
/// use lune_predicates::{diametral_side, DiskSide, Point};
/// let (p, q) = (Point::new(-5.0, 0.0), Point::new(5.0, 0.0));
/// assert_eq!(diametral_side(p, q, Point::new(3.0, 4.0)), DiskSide::On);
/// assert_eq!(diametral_side(p, q, Point::new(3.0, 3.9)), DiskSide::Inside);
/// ```
#[inline]
pub fn diametral_side(p: Point, q: Point, r: Point) -> DiskSide {
    DiskSide::from_sign(dot_sign(r, p, q))
}

/// Where `r` lies relative to the open lune of `pq` (the RNG test).
///
/// # Question and sign
/// The lune is the intersection of the open disks of radius `|pq|` centred at
/// `p` and at `q`: `r` is [`DiskSide::Inside`] iff `max(|p-r|, |q-r|) < |p-q|`,
/// [`DiskSide::On`] iff the maximum equals `|p-q|`, [`DiskSide::Outside`]
/// otherwise. The RNG keeps `pq` iff no other point is `Inside` (Toussaint;
/// ../shared/CLI-CONTRACT.md).
///
/// # Polynomial
/// Two signs of degree 2: `|p-r|² - |p-q|²` and `|q-r|² - |q-p|²`, combined
/// by their maximum.
///
/// # Exactness
/// Two [`compare_distance`](crate::compare_distance) calls (filter
/// `(4 + 56ε)ε` each, then the error-free, integer and stack-expansion
/// stages); exact for every finite input.
///
/// # Degenerate cases
/// `r == p` or `r == q`: `On` (each end point lies on the other's circle).
/// `p == q`: `On` if `r == p`, else `Outside`.
///
/// # References
/// G. T. Toussaint, "The relative neighbourhood graph of a finite planar
/// set", Pattern Recognition 12(4):261–268, 1980.
///
/// # Example
/// ```
/// use lune_predicates::{lune_side, DiskSide, Point};
/// let (p, q) = (Point::new(0.0, 0.0), Point::new(5.0, 0.0));
/// assert_eq!(lune_side(p, q, Point::new(3.0, 4.0)), DiskSide::On);
/// assert_eq!(lune_side(p, q, Point::new(2.5, 4.0)), DiskSide::Inside);
/// ```
#[inline]
pub fn lune_side(p: Point, q: Point, r: Point) -> DiskSide {
    let from_p = compare_distance(p, r, q);
    let from_q = compare_distance(q, r, p);
    DiskSide::from_sign(from_p.max(from_q))
}

/// Filter stage of one beta-lune disk: the sign of `|r-p|² - β (r-p)·(q-p)` (bound `(5 + 80ε)ε`).
#[inline]
pub fn beta_lune_filter(p: Point, q: Point, r: Point, beta: f64) -> Option<Ordering> {
    let (wx, wy) = (r.x - p.x, r.y - p.y);
    let (vx, vy) = (q.x - p.x, q.y - p.y);
    let t1 = wx * vx;
    let t2 = wy * vy;
    let n = wx * wx + wy * wy;
    let det = n - beta * (t1 + t2);
    let beta_abs = beta.abs();
    let permanent = n + beta_abs * (t1.abs() + t2.abs());
    // Underflow: 3 + 2|β| errors of at most 2^-1075 (`docs/predicates.md`).
    let absolute = (beta_abs + 1.0) * UNDERFLOW_2;
    certified_sign(det, permanent, BETA_LUNE_ERRBOUND, absolute)
}

/// Error-free stage of one beta-lune disk (see [`crate::errorfree`]): the
/// four differences share a span `D`, `β` has its own; the dot product and
/// `|r-p|²` are `D²` plus one bit, `β·dot` adds `β`'s span, the difference one bit.
#[inline]
pub fn beta_lune_error_free(p: Point, q: Point, r: Point, beta: f64) -> Option<Ordering> {
    let mut pr = Proof::new();
    let (wx, wy) = (pr.diff(r.x, p.x), pr.diff(r.y, p.y));
    let (vx, vy) = (pr.diff(q.x, p.x), pr.diff(q.y, p.y));
    let n = wx * wx + wy * wy;
    let det = n - beta * (wx * vx + wy * vy);
    let prod = pr.leaves().mul(pr.leaves());
    let pair = prod.add(prod);
    let scaled = Span::of(beta).mul(pair);
    pr.node(prod);
    pr.node(pair);
    pr.node(scaled);
    pr.node(pair.add(scaled));
    pr.sign(det)
}

/// Exact stage of one beta-lune disk, for every finite input and `β`: the
/// sign of `|r-p|² - β (r-p)·(q-p)`, on the stack (16 + 2·16 = 48
/// components at most) for points in the degree-4 domain and
/// `1 ≤ β ≤ MAX_BETA`, else in exact dyadic integers.
pub fn beta_lune_exact(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    if beta_fits(p, q, r, beta, 4) {
        let w2 = dist2_stack(r, p);
        let scaled: Stack<32> = dot_stack(p, r, q).scale(beta);
        let det: Stack<48> = w2.sub(&scaled);
        det.sign()
    } else {
        beta_lune_dyadic(p, q, r, beta)
    }
}

/// The dyadic last stage of one beta-lune disk (`dyadic.rs`). With the
/// coordinates in units `2^e₀` and `β = n_β 2^e`, the form is `2^(2e₀)`
/// times `N - n_β 2^e · D` (`N`, `D` the integer `|r-p|²` and dot product),
/// whose sign is that of `N - (n_β D)·2^e` for `e ≥ 0` and of
/// `N·2^-e - n_β D` for `e < 0`.
#[inline(never)]
fn beta_lune_dyadic(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    let [px, py, qx, qy, rx, ry] = integers([p.x, p.y, q.x, q.y, r.x, r.y]);
    let n = dist2_int(&rx, &ry, &px, &py);
    let dot = dot_int([&px, &py], [&rx, &ry], [&qx, &qy]);
    let (b, e) = beta_int(beta);
    let scaled = b.mul(&dot);
    if e >= 0 {
        n.sub(&scaled.shl(e as u32)).sign()
    } else {
        n.shl((-e) as u32).sub(&scaled).sign()
    }
}

#[inline(never)]
fn beta_lune_after_filter(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    beta_lune_error_free(p, q, r, beta).unwrap_or_else(|| beta_lune_exact(p, q, r, beta))
}

#[inline]
fn beta_disk_sign(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    beta_lune_filter(p, q, r, beta).unwrap_or_else(|| beta_lune_after_filter(p, q, r, beta))
}

/// Where `r` lies relative to the open lune-based beta region of `pq`, `β ≥ 1`.
///
/// # Question and sign
/// The region (Kirkpatrick–Radke) is the intersection of the two open disks
/// of radius `β|pq|/2` centred at `(1 - β/2)p + (β/2)q` and
/// `(β/2)p + (1 - β/2)q`. `r` is [`DiskSide::Inside`] iff
/// `|r-p|² < β (r-p)·(q-p)` and `|r-q|² < β (r-q)·(p-q)` (the first is the
/// disk whose circle passes through `p`; derivation in `docs/predicates.md`),
/// [`DiskSide::On`] iff both hold with `≤` and one with `=`,
/// [`DiskSide::Outside`] otherwise. `β = 1` gives the open diametral disk
/// (same answers as [`diametral_side`]), `β = 2` the RNG lune (same answers
/// as [`lune_side`]).
///
/// # Polynomial
/// Two signs of `|r-p|² - β (r-p)·(q-p)` (and `p, q` swapped), degree 2 in
/// the coordinates, linear in `β`; combined by their maximum.
///
/// # Exactness
/// Filter `(5 + 80ε)ε` times `|r-p|² + β(|t1| + |t2|)` plus
/// `2^-1022 (|β| + 1)`, then the error-free stage, else exact stack
/// expansions, the product with `β` included (`β` is the given `f64`, taken
/// exactly), for points inside the degree-4 domain of [`crate::domain`] and
/// `1 ≤ β ≤` [`MAX_BETA`](crate::domain::MAX_BETA), exact dyadic integers
/// otherwise: exact for every finite input and every finite `β`.
///
/// # Degenerate cases
/// `r == p` or `r == q`: `On`. `p == q`: both disks shrink to the point `p`:
/// `On` if `r == p`, else `Outside`. `β` is not validated here (hot loop):
/// the caller checks `β ≥ 1` once (`lune graph beta=B` rejects `B < 1`); for
/// `0 ≤ β < 1` the answer is still the exact intersection of the two disks
/// of the formula.
///
/// # References
/// D. G. Kirkpatrick and J. D. Radke, "A framework for computational
/// morphology", Computational Geometry (G. T. Toussaint, ed.), 217–248, 1985.
///
/// # Example
/// ```
/// use lune_predicates::{beta_lune_side, DiskSide, Point};
/// let (p, q) = (Point::new(0.0, 0.0), Point::new(20.0, 0.0));
/// // β = 1.5: centres (15, 0) and (5, 0), radius 15; (6, 12) is on the first circle.
/// assert_eq!(beta_lune_side(p, q, Point::new(6.0, 12.0), 1.5), DiskSide::On);
/// assert_eq!(beta_lune_side(p, q, Point::new(6.0, 11.0), 1.5), DiskSide::Inside);
/// ```
#[inline]
pub fn beta_lune_side(p: Point, q: Point, r: Point, beta: f64) -> DiskSide {
    let disk_through_p = beta_disk_sign(p, q, r, beta);
    if disk_through_p == Ordering::Greater {
        return DiskSide::Outside;
    }
    let disk_through_q = beta_disk_sign(q, p, r, beta);
    DiskSide::from_sign(disk_through_p.max(disk_through_q))
}

/// Filter stage of [`beta_circle_side`] for `D ≥ 0`: the sign of
/// `β² D² - (β-1)(β+1) |p-r|² |q-r|²` with `D = (p-r)·(q-r)` (bound `(13 + 416ε)ε`).
#[inline]
pub fn beta_circle_filter(p: Point, q: Point, r: Point, beta: f64) -> Option<Ordering> {
    let (ax, ay) = (p.x - r.x, p.y - r.y);
    let (bx, by) = (q.x - r.x, q.y - r.y);
    let t1 = ax * bx;
    let t2 = ay * by;
    let d = t1 + t2;
    let d_perm = t1.abs() + t2.abs();
    let (n1, n2) = (ax * ax + ay * ay, bx * bx + by * by);
    let nn = n1 * n2;
    let a = (beta - 1.0) * (beta + 1.0);
    let b = beta * beta;
    let det = b * (d * d) - a * nn;
    let a_abs = a.abs();
    let permanent = b * (d_perm * d_perm) + a_abs * nn;
    // Underflow: at most 8 (W + 1)² errors of 2^-1075, W = β² + |β² - 1| + n1 + n2.
    let w = b + a_abs + n1 + n2 + 1.0;
    certified_sign(det, permanent, BETA_CIRCLE_ERRBOUND, (w * w) * UNDERFLOW_4)
}

/// Error-free stage of [`beta_circle_filter`]'s polynomial (see
/// [`crate::errorfree`]), evaluated as the filter does: `β - 1` and `β + 1`
/// must be exact (zero `two_sum` tails), then the spans of `β²D²` and
/// `(β-1)(β+1)|p-r|²|q-r|²` (degree 4 in `D`) must fit.
#[inline]
pub fn beta_circle_error_free(p: Point, q: Point, r: Point, beta: f64) -> Option<Ordering> {
    let mut pr = Proof::new();
    let (ax, ay) = (pr.diff(p.x, r.x), pr.diff(p.y, r.y));
    let (bx, by) = (pr.diff(q.x, r.x), pr.diff(q.y, r.y));
    let (bm, bp) = (beta - 1.0, beta + 1.0);
    pr.exact_sum(beta, -1.0, bm);
    pr.exact_sum(beta, 1.0, bp);
    let d = ax * bx + ay * by;
    let nn = (ax * ax + ay * ay) * (bx * bx + by * by);
    let det = (beta * beta) * (d * d) - (bm * bp) * nn;
    let prod = pr.leaves().mul(pr.leaves());
    let pair = prod.add(prod);
    let quartic = pair.mul(pair);
    let b2 = Span::of(beta).mul(Span::of(beta));
    let a = Span::of(bm).mul(Span::of(bp));
    let (lhs, rhs) = (b2.mul(quartic), a.mul(quartic));
    for s in [prod, pair, quartic, b2, a, lhs, rhs, lhs.add(rhs)] {
        pr.node(s);
    }
    pr.sign(det)
}

#[inline(never)]
fn beta_circle_after_filter(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    beta_circle_error_free(p, q, r, beta).unwrap_or_else(|| beta_circle_exact(p, q, r, beta))
}

/// Exact stage of [`beta_circle_filter`]'s polynomial, for every finite
/// input and `β`: (heap) expansions for points in the degree-6 domain and
/// `1 ≤ β ≤ MAX_BETA`, else exact dyadic integers.
pub fn beta_circle_exact(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    if beta_fits(p, q, r, beta, 6) {
        beta_circle_expansion(p, q, r, beta)
    } else {
        beta_circle_dyadic(p, q, r, beta)
    }
}

/// The dyadic last stage of [`beta_circle_exact`] (`dyadic.rs`). With the
/// coordinates in units `2^e₀` and `β = n_β 2^e`, the polynomial is
/// `2^(4e₀)` times `β² D² - (β² - 1) N` (`D`, `N` the integer dot product
/// and product of squared lengths); with `B = n_β²` its sign is that of
/// `b D² - (b - 1) N`, `b = B·2^(2e)`, for `e ≥ 0`, and of
/// `B D² - (B - 2^(-2e)) N` (the same times `2^(-2e)`) for `e < 0`.
#[inline(never)]
fn beta_circle_dyadic(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    let [px, py, qx, qy, rx, ry] = integers([p.x, p.y, q.x, q.y, r.x, r.y]);
    let d = dot_int([&rx, &ry], [&px, &py], [&qx, &qy]);
    let nn = dist2_int(&px, &py, &rx, &ry).mul(&dist2_int(&qx, &qy, &rx, &ry));
    let (n, e) = beta_int(beta);
    let big_b = n.mul(&n);
    let one = Int::from_f64(1.0, 0);
    let (b, a) = if e >= 0 {
        let b = big_b.shl(2 * e as u32);
        let a = b.sub(&one);
        (b, a)
    } else {
        let a = big_b.sub(&one.shl((-2 * e) as u32));
        (big_b, a)
    };
    b.mul(&d.mul(&d)).sub(&a.mul(&nn)).sign()
}

/// The expansion stage of [`beta_circle_exact`], inside the domain.
fn beta_circle_expansion(p: Point, q: Point, r: Point, beta: f64) -> Ordering {
    let d = dot_expansion(r, p, q);
    let nn = dist2_exact(p, r).mul(&dist2_exact(q, r));
    // β² - 1 exactly: the two-product β·β, minus 1.
    let (hi, lo) = crate::expansion::two_product(beta, beta);
    let a = Expansion::from_f64(lo).grow(hi).grow(-1.0);
    let lhs = d.square().scale(beta).scale(beta);
    lhs.sub(&a.mul(&nn)).sign()
}

/// Where `r` lies relative to the open circle-based beta region of `pq`, `β ≥ 1`.
///
/// # Question and sign
/// The region is the union of the two open disks of radius `β|pq|/2` whose
/// circles pass through `p` and `q`; equivalently (inscribed angles) the
/// points `r` with angle `p r q > arcsin(1/β)`. With `D = (p-r)·(q-r)`:
/// [`DiskSide::Inside`] iff `D < 0`, or `D ≥ 0` and
/// `β² D² < (β² - 1) |p-r|² |q-r|²`; [`DiskSide::On`] iff `D ≥ 0` and the
/// two sides are equal (the angle is exactly `arcsin(1/β)`, or `r` is `p` or
/// `q`); [`DiskSide::Outside`] otherwise. For `β = 1` this is exactly
/// [`diametral_side`] (`D = 0` is `On`, outside the open region).
///
/// # Polynomial
/// The sign of `D` (degree 2), then the sign of
/// `β² D² - (β - 1)(β + 1) |p-r|² |q-r|²`, degree 4 in the coordinates and 2
/// in `β`. `β² - 1` is evaluated as `(β - 1)(β + 1)` in the filter, so its
/// permanent equals its value and `β` near 1 costs no precision.
///
/// # Exactness
/// Filter `(3 + 36ε)ε` on `D`, then `(13 + 416ε)ε` on the quartic (plus
/// `2^-1022 (W + 1)²` for underflow, `W = β² + |β² - 1| + |p-r|² + |q-r|²`),
/// the error-free stage, else exact (heap) expansions (with `β² - 1` exact)
/// for points inside the degree-6 domain of [`crate::domain`] (β counts as a
/// coordinate of granularity `2^-52`) and `1 ≤ β ≤`
/// [`MAX_BETA`](crate::domain::MAX_BETA), exact dyadic integers otherwise:
/// exact for every finite input and every finite `β`.
///
/// # Degenerate cases
/// `r == p` or `r == q`: `On`. `r` on the open segment `pq`: `Inside`
/// (`D < 0`). `r` on the line `pq` outside the segment: `Outside` (angle 0).
/// `p == q`: `On` if `r == p`, else `Outside`.
///
/// # References
/// Kirkpatrick and Radke 1985 (above); N. Amenta, M. Bern and D. Eppstein,
/// "The crust and the β-skeleton: combinatorial curve reconstruction",
/// Graphical Models and Image Processing 60(2):125–135, 1998.
///
/// # Example
/// ```
/// use lune_predicates::{beta_circle_side, DiskSide, Point};
/// let (p, q) = (Point::new(0.0, 0.0), Point::new(8.0, 0.0));
/// // β = 5/4: the circles through p, q have centres (4, ±3) and radius 5.
/// assert_eq!(beta_circle_side(p, q, Point::new(4.0, 8.0), 1.25), DiskSide::On);
/// assert_eq!(beta_circle_side(p, q, Point::new(4.0, 7.9), 1.25), DiskSide::Inside);
/// ```
#[inline]
pub fn beta_circle_side(p: Point, q: Point, r: Point, beta: f64) -> DiskSide {
    if dot_sign(r, p, q) == Ordering::Less {
        return DiskSide::Inside;
    }
    let s = beta_circle_filter(p, q, r, beta)
        .unwrap_or_else(|| beta_circle_after_filter(p, q, r, beta));
    DiskSide::from_sign(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use DiskSide::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn diametral_side_every_sign() {
        let (a, b) = (p(-5., 0.), p(5., 0.));
        assert_eq!(diametral_side(a, b, p(0., 0.)), Inside);
        assert_eq!(diametral_side(a, b, p(-4., 3.)), On);
        assert_eq!(diametral_side(a, b, p(4., -3.)), On);
        assert_eq!(diametral_side(a, b, p(4., 3.1)), Outside);
        assert_eq!(diametral_side(a, b, a), On);
        assert_eq!(diametral_side(a, a, a), On);
        assert_eq!(diametral_side(a, a, b), Outside);
    }

    #[test]
    fn angle_sign_every_sign() {
        let o = p(1., 1.);
        assert_eq!(angle_sign(o, p(2., 1.), p(2., 2.)), Ordering::Greater);
        assert_eq!(angle_sign(o, p(2., 1.), p(1., 2.)), Ordering::Equal);
        assert_eq!(angle_sign(o, p(2., 1.), p(0., 2.)), Ordering::Less);
        assert_eq!(angle_sign(o, o, p(0., 2.)), Ordering::Equal);
    }

    #[test]
    fn lune_side_every_sign() {
        let (a, b) = (p(0., 0.), p(5., 0.));
        assert_eq!(lune_side(a, b, p(2.5, 0.)), Inside);
        assert_eq!(lune_side(a, b, p(3., 4.)), On);
        assert_eq!(lune_side(a, b, p(2., 4.)), On); // |qr| = 5
        assert_eq!(lune_side(a, b, p(2.5, 4.)), Inside);
        assert_eq!(lune_side(a, b, p(2., -4.9)), Outside);
        assert_eq!(lune_side(a, b, p(5., 5.)), Outside);
        assert_eq!(lune_side(a, b, a), On);
        assert_eq!(lune_side(a, b, b), On);
        assert_eq!(lune_side(a, a, a), On);
        assert_eq!(lune_side(a, a, b), Outside);
    }

    #[test]
    fn beta_lune_side_every_sign() {
        let (a, b) = (p(0., 0.), p(20., 0.));
        // β = 1.5: disks centred (15,0) and (5,0), radius 15.
        assert_eq!(beta_lune_side(a, b, p(6., 12.), 1.5), On);
        assert_eq!(beta_lune_side(a, b, p(14., -12.), 1.5), On);
        assert_eq!(beta_lune_side(a, b, p(10., 0.), 1.5), Inside);
        assert_eq!(beta_lune_side(a, b, p(10., 14.1), 1.5), Inside);
        assert_eq!(beta_lune_side(a, b, p(10., 14.2), 1.5), Outside);
        assert_eq!(beta_lune_side(a, b, p(24., 12.), 1.5), Outside); // on one circle, outside the other
        assert_eq!(beta_lune_side(a, b, a, 1.5), On);
        assert_eq!(beta_lune_side(a, b, b, 3.0), On);
        assert_eq!(beta_lune_side(a, a, b, 3.0), Outside);
    }

    #[test]
    fn beta_lune_at_one_and_two_is_gabriel_and_rng() {
        let (a, b) = (p(-5., 0.), p(5., 0.));
        for r in [
            p(0., 0.),
            p(3., 4.),
            p(3., 4.5),
            p(0., 8.66),
            p(0., 8.67),
            p(-5., 0.),
            p(1., 9.),
        ] {
            assert_eq!(
                beta_lune_side(a, b, r, 1.0),
                diametral_side(a, b, r),
                "{r:?}"
            );
            assert_eq!(beta_lune_side(a, b, r, 2.0), lune_side(a, b, r), "{r:?}");
        }
    }

    #[test]
    fn beta_circle_side_every_sign() {
        let (a, b) = (p(0., 0.), p(8., 0.));
        assert_eq!(beta_circle_side(a, b, p(4., 8.), 1.25), On);
        assert_eq!(beta_circle_side(a, b, p(4., -8.), 1.25), On);
        assert_eq!(beta_circle_side(a, b, p(0., 6.), 1.25), On); // (0-4)²+(6-3)² = 25
        assert_eq!(beta_circle_side(a, b, p(4., 7.9), 1.25), Inside);
        assert_eq!(beta_circle_side(a, b, p(4., 8.1), 1.25), Outside);
        assert_eq!(beta_circle_side(a, b, p(4., 0.), 1.25), Inside);
        assert_eq!(beta_circle_side(a, b, p(9., 0.), 1.25), Outside);
        assert_eq!(beta_circle_side(a, b, a, 1.25), On);
        assert_eq!(beta_circle_side(a, a, b, 1.25), Outside);
        // β = 1 is the diametral test, D = 0 is On.
        assert_eq!(beta_circle_side(a, b, p(4., 4.), 1.0), On);
        assert_eq!(beta_circle_side(a, b, p(4., 3.9), 1.0), Inside);
        assert_eq!(beta_circle_side(a, b, p(4., 4.1), 1.0), Outside);
        // β > 1 and a right angle at r: inside.
        assert_eq!(
            beta_circle_side(a, b, p(4., 4.), 1.0 + f64::EPSILON),
            Inside
        );
    }
}
