//! Oracles: every lune predicate by its definition, in exact rationals.
//!
//! Inputs are `[f64; 2]` points (this crate must not depend on
//! `lune-predicates`, whose tests use it). Every finite `f64` converts to a
//! [`BigRational`] exactly ([`to_rational`]); from there on nothing rounds.
//! Results are [`Ordering`]s: the sign of the defining quantity, or, for the
//! region tests, `Less` = strictly inside, `Equal` = on the boundary,
//! `Greater` = strictly outside (think "signed distance to the region").
//!
//! Where a definition other than the polynomial of `lune-predicates` exists,
//! the oracle uses it (disk centres for the beta-lune, the exact circumcentre
//! for the circumradius), so that the tests also check the derivations of
//! `docs/predicates.md`.

use core::cmp::Ordering;
use core::ops::{Add, Mul, Sub};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// A point in exact rationals.
pub type PointQ = (BigRational, BigRational);

/// The exact rational value of a finite `f64` (every finite `f64` is `m · 2^e`).
///
/// # Panics
/// If `x` is NaN or infinite (the oracle is a test tool; callers pass finite values).
pub fn to_rational(x: f64) -> BigRational {
    assert!(x.is_finite(), "to_rational: {x} is not finite");
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let man = bits & ((1u64 << 52) - 1);
    let (m, e) = if exp == 0 {
        (man, -1074)
    } else {
        (man | (1u64 << 52), exp - 1075)
    };
    let m = BigInt::from(m);
    let m = if negative { -m } else { m };
    if e >= 0 {
        BigRational::from_integer(m << e as usize)
    } else {
        BigRational::new(m, BigInt::one() << (-e) as usize)
    }
}

/// Mantissa and binary exponent of a finite `f64`: `v = m * 2^e`.
pub(crate) fn decode(v: f64) -> (BigInt, i32) {
    assert!(v.is_finite(), "oracle input must be finite");
    if v == 0.0 {
        return (BigInt::zero(), 0);
    }
    let bits = v.to_bits();
    let sign = if bits >> 63 == 1 { -1 } else { 1 };
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    (BigInt::from(m) * sign, e)
}

/// Scale every coordinate of `coords` by the same power of two into integers.
pub(crate) fn scale_all(coords: &[f64]) -> Vec<BigInt> {
    let decoded: Vec<(BigInt, i32)> = coords.iter().map(|&v| decode(v)).collect();
    let emin = decoded
        .iter()
        .filter(|(m, _)| !m.is_zero())
        .map(|&(_, e)| e)
        .min()
        .unwrap_or(0);
    decoded
        .into_iter()
        .map(|(m, e)| m << ((e - emin) as usize))
        .collect()
}

/// A point in exact integers: a point set scaled by one common power of two.
pub type PointZ = (BigInt, BigInt);

/// A whole point set as integers: every coordinate times one power of two
/// `2^k` that makes them all integers (every finite `f64` is an integer
/// multiple of `2^-1074`). The scaling is positive and common to all
/// points, so the signs of [`orient_z`] and [`in_circle_z`] are those of
/// [`orient_q`] and [`in_circle_q`]; integers need no gcd, which makes the
/// O(n⁴) oracles fast on sets that mix every binade.
pub fn points_z(points: &[[f64; 2]]) -> Vec<PointZ> {
    let flat: Vec<f64> = points.iter().flatten().copied().collect();
    let mut z = scale_all(&flat).into_iter();
    points
        .iter()
        .map(|_| (z.next().unwrap_or_default(), z.next().unwrap_or_default()))
        .collect()
}

/// [`orient_q`] on integer points.
pub fn orient_z(a: &PointZ, b: &PointZ, c: &PointZ) -> BigInt {
    orient_det(a, b, c)
}

/// [`in_circle_q`] on integer points.
pub fn in_circle_z(a: &PointZ, b: &PointZ, c: &PointZ, d: &PointZ) -> BigInt {
    in_circle_det(a, b, c, d)
}

/// A point `[x, y]` as an exact rational pair.
pub fn point_q(p: [f64; 2]) -> PointQ {
    (to_rational(p[0]), to_rational(p[1]))
}

/// The sign of a rational as an [`Ordering`] against zero.
pub fn sign(x: &BigRational) -> Ordering {
    if x.is_positive() {
        Ordering::Greater
    } else if x.is_negative() {
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

/// Squared distance `|a - b|²`.
pub fn dist2_q(a: &PointQ, b: &PointQ) -> BigRational {
    let dx = &a.0 - &b.0;
    let dy = &a.1 - &b.1;
    &dx * &dx + &dy * &dy
}

/// Dot product `(a - o) · (b - o)`.
pub fn dot_q(o: &PointQ, a: &PointQ, b: &PointQ) -> BigRational {
    (&a.0 - &o.0) * (&b.0 - &o.0) + (&a.1 - &o.1) * (&b.1 - &o.1)
}

/// Twice the signed area of `a, b, c` (positive when counter-clockwise).
pub fn orient_q(a: &PointQ, b: &PointQ, c: &PointQ) -> BigRational {
    orient_det(a, b, c)
}

/// The exact ring operations of the determinants: [`BigRational`] and [`BigInt`] have them.
trait Ring: Sized + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {}
impl<T: Add<Output = T> + Sub<Output = T> + Mul<Output = T>> Ring for T {}

fn orient_det<T: Ring>(a: &(T, T), b: &(T, T), c: &(T, T)) -> T
where
    for<'x> &'x T: Sub<&'x T, Output = T>,
{
    (&b.0 - &a.0) * (&c.1 - &a.1) - (&b.1 - &a.1) * (&c.0 - &a.0)
}

fn in_circle_det<T: Ring>(a: &(T, T), b: &(T, T), c: &(T, T), d: &(T, T)) -> T
where
    for<'x> &'x T: Sub<&'x T, Output = T> + Mul<&'x T, Output = T>,
{
    let row = |p: &(T, T)| {
        let x = &p.0 - &d.0;
        let y = &p.1 - &d.1;
        let l = &x * &x + &y * &y;
        (x, y, l)
    };
    let (ax, ay, al) = row(a);
    let (bx, by, bl) = row(b);
    let (cx, cy, cl) = row(c);
    ax * (&by * &cl - &bl * &cy) - ay * (&bx * &cl - &bl * &cx) + al * (&bx * &cy - &by * &cx)
}

/// Sign of `orient2d(a, b, c)`: `Greater` = counter-clockwise.
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Ordering {
    sign(&orient_q(&point_q(a), &point_q(b), &point_q(c)))
}

/// The in-circle determinant `det[[x, y, x² + y², 1]]` over the rows `a, b, c, d`.
pub fn in_circle_q(a: &PointQ, b: &PointQ, c: &PointQ, d: &PointQ) -> BigRational {
    in_circle_det(a, b, c, d)
}

/// Sign of `in_circle(a, b, c, d)`: `Greater` = `d` inside the circle of a ccw `a, b, c`.
pub fn in_circle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    sign(&in_circle_q(
        &point_q(a),
        &point_q(b),
        &point_q(c),
        &point_q(d),
    ))
}

/// The symbolically perturbed in-circle sign, by its definition: the
/// determinant with lifted heights `x² + y² + ε_p`, where the
/// lexicographically greatest point gets the largest infinitesimal. Expands
/// the perturbed determinant as a polynomial in the `ε`s and returns the sign
/// of its leading non-zero coefficient, in the order of the `ε`s.
pub fn in_circle_perturbed(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    let pts = [point_q(a), point_q(b), point_q(c), point_q(d)];
    let det = in_circle_q(&pts[0], &pts[1], &pts[2], &pts[3]);
    if !det.is_zero() {
        return sign(&det);
    }
    // det[[x, y, h, 1]] with h = l + ε: the coefficient of ε_i is the cofactor
    // of row i, column 3 (1-based 3: sign (-1)^(i+3) in 1-based rows i+1):
    // (-1)^(i+1+3) · det of the 3x3 [x, y, 1] of the other rows.
    let mut order = [0usize, 1, 2, 3];
    order.sort_by(|&i, &j| {
        let (pi, pj) = (&pts[i], &pts[j]);
        (&pj.0, &pj.1).cmp(&(&pi.0, &pi.1))
    });
    for &i in &order {
        let others: Vec<&PointQ> = (0..4).filter(|&k| k != i).map(|k| &pts[k]).collect();
        // det[[x, y, 1]] of three rows = orient(p, q, r).
        let minor = orient_q(others[0], others[1], others[2]);
        let cofactor = if (i + 4) % 2 == 0 { minor } else { -minor };
        // The row expansion along the lifted column (index 2, 0-based) of the
        // 4x4 matrix: sign (-1)^(i + 2) = (-1)^i.
        if !cofactor.is_zero() {
            return sign(&cofactor);
        }
    }
    Ordering::Equal
}

/// Sign of `|p - q|² - |p - r|²`.
pub fn compare_distance(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> Ordering {
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    dist2_q(&p, &q).cmp(&dist2_q(&p, &r))
}

/// Sign of `|a - b|² - |c - d|²`.
pub fn compare_lengths(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Ordering {
    dist2_q(&point_q(a), &point_q(b)).cmp(&dist2_q(&point_q(c), &point_q(d)))
}

/// Where `r` lies relative to the disk with diameter `pq`, by its centre and
/// radius: sign of `|r - m|² - |p - q|²/4` with `m` the midpoint.
pub fn diametral_side(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> Ordering {
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    let two = BigRational::from_integer(2.into());
    let four = BigRational::from_integer(4.into());
    let m = ((&p.0 + &q.0) / &two, (&p.1 + &q.1) / &two);
    dist2_q(&r, &m).cmp(&(dist2_q(&p, &q) / four))
}

/// Sign of `(a - p) · (b - p)` (`Greater` = acute angle at `p`).
pub fn angle_sign(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> Ordering {
    sign(&dot_q(&point_q(p), &point_q(a), &point_q(b)))
}

/// `r` against the open lune of `pq`: sign of `max(|p-r|², |q-r|²) - |p-q|²`.
pub fn lune_side(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> Ordering {
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    let m = dist2_q(&p, &r).max(dist2_q(&q, &r));
    m.cmp(&dist2_q(&p, &q))
}

/// `r` against a disk given by an exact centre and squared radius.
fn disk_side(c: &PointQ, radius2: &BigRational, r: &PointQ) -> Ordering {
    dist2_q(r, c).cmp(radius2)
}

/// The region side of the intersection (`Less` inside both, `Equal` on the
/// boundary, `Greater` outside) from the sides of its two disks.
fn intersection_side(a: Ordering, b: Ordering) -> Ordering {
    a.max(b)
}

/// The region side of the union from the sides of its two disks.
fn union_side(a: Ordering, b: Ordering) -> Ordering {
    a.min(b)
}

/// `r` against the lune-based beta region of `pq` (Kirkpatrick–Radke), by its
/// definition: the intersection of the two disks of radius `β|pq|/2` centred
/// at `(1 - β/2) p + (β/2) q` and `(β/2) p + (1 - β/2) q`.
pub fn beta_lune_side(p: [f64; 2], q: [f64; 2], r: [f64; 2], beta: f64) -> Ordering {
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    let half_beta = to_rational(beta) / BigRational::from_integer(2.into());
    let one = BigRational::one();
    let mix = |s: &BigRational, a: &PointQ, b: &PointQ| -> PointQ {
        let t = &one - s;
        (&t * &a.0 + s * &b.0, &t * &a.1 + s * &b.1)
    };
    let c1 = mix(&half_beta, &p, &q);
    let c2 = mix(&half_beta, &q, &p);
    let radius2 = &half_beta * &half_beta * dist2_q(&p, &q);
    intersection_side(disk_side(&c1, &radius2, &r), disk_side(&c2, &radius2, &r))
}

/// `r` against the circle-based beta region of `pq`, by the angle definition
/// of the contract: inside iff the angle `prq` exceeds `arcsin(1/β)`, i.e.
/// `D < 0`, or `D ≥ 0` and `β² D² < (β² - 1) |p-r|² |q-r|²` with `D = (p-r)·(q-r)`
/// (`Equal` when `D ≥ 0` and the two sides are equal).
pub fn beta_circle_side(p: [f64; 2], q: [f64; 2], r: [f64; 2], beta: f64) -> Ordering {
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    let d = dot_q(&r, &p, &q);
    if d.is_negative() {
        return Ordering::Less;
    }
    let b2 = to_rational(beta) * to_rational(beta);
    let lhs = &b2 * &d * &d;
    let rhs = (&b2 - BigRational::one()) * dist2_q(&p, &r) * dist2_q(&q, &r);
    lhs.cmp(&rhs)
}

/// The same region as [`beta_circle_side`], by its *other* definition: the
/// union of the two disks of radius `β|pq|/2` whose circles pass through `p`
/// and `q`. Their centres are `m ± h·perp(q - p)` with `m` the midpoint and
/// `h = sqrt(β² - 1)/2`, which is rational only for some β (1, 5/4, 17/8,
/// 65/16, ...): returns `None` when `sqrt(β² - 1)` is irrational.
pub fn beta_circle_side_by_disks(
    p: [f64; 2],
    q: [f64; 2],
    r: [f64; 2],
    beta: f64,
) -> Option<Ordering> {
    let b = to_rational(beta);
    let s = rational_sqrt(&(&b * &b - BigRational::one()))?;
    let (p, q, r) = (point_q(p), point_q(q), point_q(r));
    let two = BigRational::from_integer(2.into());
    let h = s / &two;
    let m = ((&p.0 + &q.0) / &two, (&p.1 + &q.1) / &two);
    let (vx, vy) = (&q.0 - &p.0, &q.1 - &p.1);
    // perp(v) = (-vy, vx)
    let c1 = (&m.0 - &h * &vy, &m.1 + &h * &vx);
    let c2 = (&m.0 + &h * &vy, &m.1 - &h * &vx);
    let radius2 = &b * &b * dist2_q(&p, &q) / BigRational::from_integer(4.into());
    Some(union_side(
        disk_side(&c1, &radius2, &r),
        disk_side(&c2, &radius2, &r),
    ))
}

/// The square root of a non-negative rational, if it is rational.
pub fn rational_sqrt(x: &BigRational) -> Option<BigRational> {
    if x.is_negative() {
        return None;
    }
    let (n, d) = (x.numer(), x.denom());
    let (sn, sd) = (n.sqrt(), d.sqrt());
    (&sn * &sn == *n && &sd * &sd == *d).then(|| BigRational::new(sn, sd))
}

/// The exact circumcentre of a non-degenerate triangle, `None` if `a, b, c` are collinear.
pub fn circumcentre_q(a: &PointQ, b: &PointQ, c: &PointQ) -> Option<PointQ> {
    let o = orient_q(a, b, c);
    if o.is_zero() {
        return None;
    }
    let (bx, by) = (&b.0 - &a.0, &b.1 - &a.1);
    let (cx, cy) = (&c.0 - &a.0, &c.1 - &a.1);
    let b2 = &bx * &bx + &by * &by;
    let c2 = &cx * &cx + &cy * &cy;
    let two_o = &o * BigRational::from_integer(2.into());
    let ux = (&cy * &b2 - &by * &c2) / &two_o;
    let uy = (&bx * &c2 - &cx * &b2) / &two_o;
    Some((&a.0 + ux, &a.1 + uy))
}

/// Sign of `R(abc)² - |p - q|²`, with the circumradius from the exact
/// circumcentre; a collinear (or degenerate) `a, b, c` has an infinite
/// radius: `Greater`.
pub fn compare_circumradius(
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    p: [f64; 2],
    q: [f64; 2],
) -> Ordering {
    let (a, b, c) = (point_q(a), point_q(b), point_q(c));
    match circumcentre_q(&a, &b, &c) {
        None => Ordering::Greater,
        Some(centre) => dist2_q(&a, &centre).cmp(&dist2_q(&point_q(p), &point_q(q))),
    }
}

/// The sign of `√c - (√a + √b)` for non-negative `a`, `b`, `c`, by isolating
/// `√a` (a different case split from `lune-predicates`, which isolates
/// `D = c - a - b`): if `c ≤ a`, then `√c - √a ≤ 0 ≤ √b` and the sign is
/// `Equal` iff `c == a` and `b == 0`, else `Less`; if `c > a`, both
/// `√c - √a` and `√b` are non-negative, so the sign is that of
/// `(√c - √a)² - b = s - 2√(ac)` with `s = c + a - b`: `Less` if `s < 0`,
/// else the sign of `s² - 4ac`.
pub fn compare_sqrt_sum<T>(c: &T, a: &T, b: &T) -> Ordering
where
    T: Clone
        + Ord
        + Zero
        + core::ops::Add<Output = T>
        + core::ops::Sub<Output = T>
        + core::ops::Mul<Output = T>,
{
    assert!(*a >= T::zero() && *b >= T::zero() && *c >= T::zero());
    match c.cmp(a) {
        Ordering::Less => Ordering::Less,
        Ordering::Equal => {
            if b.is_zero() {
                Ordering::Equal
            } else {
                Ordering::Less
            }
        }
        Ordering::Greater => {
            let s = c.clone() + a.clone() - b.clone();
            if s < T::zero() {
                return Ordering::Less;
            }
            let four_ac = (a.clone() + a.clone() + a.clone() + a.clone()) * c.clone();
            (s.clone() * s).cmp(&four_ac)
        }
    }
}

/// Sign of `|p - q| - (|a - b| + |c - d|)`, by [`compare_sqrt_sum`] on the
/// exact squared lengths.
pub fn compare_distance_sum(
    p: [f64; 2],
    q: [f64; 2],
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    d: [f64; 2],
) -> Ordering {
    let l = |u: [f64; 2], v: [f64; 2]| dist2_q(&point_q(u), &point_q(v));
    compare_sqrt_sum(&l(p, q), &l(a, b), &l(c, d))
}

/// Sign of `|x - c|² - r²`.
pub fn compare_distance_to(c: [f64; 2], r: f64, x: [f64; 2]) -> Ordering {
    let r = to_rational(r);
    dist2_q(&point_q(x), &point_q(c)).cmp(&(&r * &r))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The integer forms give the signs of the rational ones: a fixed set
    /// mixing every binade (subnormals, `f64::MAX`, negative zero, ties).
    #[test]
    fn integer_forms_have_the_rational_signs() {
        let c = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            3.0,
            0.1,
            f64::from_bits(1),
            -f64::from_bits(3),
            1e-200,
            -1e200,
            f64::MAX,
            -f64::MAX,
        ];
        let pts: Vec<[f64; 2]> = (0..c.len() * c.len())
            .map(|i| [c[i % c.len()], c[(i * 7 + 3) % c.len()]])
            .step_by(5)
            .collect();
        let z = points_z(&pts);
        let q: Vec<PointQ> = pts.iter().map(|&p| point_q(p)).collect();
        let zs = |x: &BigInt| x.cmp(&BigInt::zero());
        let n = pts.len();
        for i in 0..n {
            for j in 0..n {
                let (a, b, cc, d) = (i, j, (i + j + 1) % n, (i * 3 + j * 5 + 2) % n);
                assert_eq!(
                    zs(&orient_z(&z[a], &z[b], &z[cc])),
                    sign(&orient_q(&q[a], &q[b], &q[cc]))
                );
                assert_eq!(
                    zs(&in_circle_z(&z[a], &z[b], &z[cc], &z[d])),
                    sign(&in_circle_q(&q[a], &q[b], &q[cc], &q[d]))
                );
            }
        }
        let z = points_z(&[[0.5, 3.0], [-0.25, 0.0]]);
        assert_eq!(&z[0].0 * BigInt::from(6), z[0].1);
        assert_eq!(&z[1].0 * BigInt::from(-2), z[0].0);
        assert_eq!(z[1].1, BigInt::zero());
    }

    #[test]
    fn to_rational_is_exact() {
        assert_eq!(to_rational(0.5), BigRational::new(1.into(), 2.into()));
        assert_eq!(to_rational(-3.0), BigRational::from_integer((-3).into()));
        assert_eq!(
            to_rational(0.1),
            BigRational::new(3602879701896397u64.into(), BigInt::one() << 55usize)
        );
        let tiny = to_rational(f64::from_bits(1));
        assert_eq!(tiny, BigRational::new(1.into(), BigInt::one() << 1074usize));
        assert_eq!(to_rational(-0.0), BigRational::zero());
        assert_eq!(
            to_rational(f64::MAX),
            BigRational::from_integer(((BigInt::one() << 53usize) - 1) << 971usize)
        );
    }

    #[test]
    fn oracles_on_hand_cases() {
        assert_eq!(orient2d([0., 0.], [1., 0.], [0., 1.]), Ordering::Greater);
        assert_eq!(
            in_circle([1., 0.], [0., 1.], [-1., 0.], [0., 0.]),
            Ordering::Greater
        );
        assert_eq!(
            diametral_side([-5., 0.], [5., 0.], [3., 4.]),
            Ordering::Equal
        );
        assert_eq!(lune_side([0., 0.], [5., 0.], [3., 4.]), Ordering::Equal);
        assert_eq!(
            beta_lune_side([0., 0.], [20., 0.], [6., 12.], 1.5),
            Ordering::Equal
        );
        assert_eq!(
            compare_circumradius([3., 4.], [-3., 4.], [5., 0.], [0., 0.], [0., 5.]),
            Ordering::Equal
        );
        // β = 5/4: h = 3/8; circle through (0,0), (8,0) with centre (4, ±3), radius 5.
        assert_eq!(
            beta_circle_side_by_disks([0., 0.], [8., 0.], [4., 8.], 1.25),
            Some(Ordering::Equal)
        );
        assert_eq!(
            beta_circle_side([0., 0.], [8., 0.], [4., 8.], 1.25),
            Ordering::Equal
        );
        assert_eq!(
            beta_circle_side_by_disks([0., 0.], [8., 0.], [4., 8.], 1.3),
            None
        );
        // The perturbed square: exactly one diagonal is legal.
        let s = [[0., 0.], [1., 0.], [1., 1.], [0., 1.]];
        let a = in_circle_perturbed(s[0], s[1], s[2], s[3]);
        let b = in_circle_perturbed(s[1], s[2], s[3], s[0]);
        assert_ne!(a, Ordering::Equal);
        assert_ne!(a, b);
    }
}
