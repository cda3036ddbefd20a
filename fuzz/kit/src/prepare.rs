//! The `prepare` target: the one preparation path of every front end (the CLI, the server,
//! the method table): `lune_delaunay::InputScale` (built on `lune_predicates::Scale`), the
//! exact power-of-two rescaling `triangulate` applies at entry, and everything run on its
//! result. Scaling the input by a power of two must change nothing but the units.
//!
//! # Inputs
//! Mixed-scale sets of up to [`MAX_POINTS`] points: the `triangulate` target's tie-heavy
//! sets, with outliers from the subnormals to `f64::MAX` added; or clusters at binary
//! exponents from `2^-1074` to `2^1020` (the `large` target's mixed-scale family). And a
//! shift `k`, taken inside the range in which every coordinate times `2^k` is exact (the
//! lowest set bit stays at or above `2^-1074`, the highest below `2^1024`).
//!
//! # Property
//! With `P` the set, `Q = P·2^k` (exact), `s = InputScale::for_points(P)`:
//! * two threads give `triangulate(P)`'s arrays ([`crate::threads`]), and the methods
//!   below run on that two-thread triangulation;
//! * `triangulate(P)` has the scale `s`; its points are `P` times `2^s`, bit for bit, and
//!   map back to `P` bit for bit (`point_to_input`);
//! * `triangulate(Q)` has the same combinatorics: representatives, edges, triangles (up to
//!   rotation), hull;
//! * when both scales bring the sets to the same internal units (`s_P = s_Q + k`), the
//!   internal points are identical, and so is the output of every method of the method
//!   table (graphs, crusts, CR, CRWN, `curve`, `curve-noisy`: edges, new points, deleted
//!   edges); otherwise (a span no power of two fits, or a set already inside the fast
//!   domain) every method decided by exact predicates alone (the graphs but the two crusts,
//!   and CR) gives the same edges;
//! * every predicate gives the same answer on tuples of `P` and on their images in `Q`
//!   (`orient2d`, `in_circle`, `in_circle_perturbed`, `compare_distance`, `compare_lengths`,
//!   `compare_distance_to` with the radius scaled too, `diametral_side`, `lune_side`,
//!   `angle_sign`, `beta_lune_side`, `beta_circle_side`, `compare_circumradius`,
//!   `compare_distance_sum`).

use crate::bytes::{pow2, Bytes};
use crate::print::{points_lit, test_fn};
use crate::triangulate::TriangulateCase;
use lune_delaunay::{triangulate, Algorithm, InputScale, Point, Triangulation};
use lune_methods::{Family, Spec};
use lune_predicates as pr;

/// The largest number of points decoded.
pub const MAX_POINTS: usize = 400;

/// The methods whose output is decided by exact predicates on the input points alone (no
/// construction): invariant under any exact rescaling.
const PREDICATE_ONLY: [&str; 10] = [
    "delaunay",
    "gabriel",
    "rng",
    "beta",
    "beta-circle",
    "nng",
    "emst",
    "urquhart",
    "sig",
    "nn-crust",
];

/// One decoded input of the `prepare` target.
#[derive(Clone, PartialEq)]
pub struct PrepareCase {
    /// The points, in input order.
    pub points: Vec<[f64; 2]>,
    /// The shift: `Q = P · 2^shift` (exact for these points).
    pub shift: i32,
    /// β for the β-skeletons.
    pub beta: f64,
}

/// Prints the case as a regression test for `crates/lune-methods/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for PrepareCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!(
            "check_prepare(&{}, {}, {:?});",
            points_lit(&self.points),
            self.shift,
            self.beta
        );
        f.write_str(&test_fn("prepare", &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for PrepareCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(PrepareCase::decode(u.bytes(n)?))
    }
}

/// The exponents of the lowest and the highest set bit of a finite non-zero `x`.
fn bit_range(x: f64) -> (i32, i32) {
    let bits = x.abs().to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32;
    let m = bits & ((1u64 << 52) - 1);
    let (m, e) = if e == 0 {
        (m, -1074)
    } else {
        (m | (1u64 << 52), e - 1075)
    };
    (
        e + m.trailing_zeros() as i32,
        e + 63 - m.leading_zeros() as i32,
    )
}

/// `[kmin, kmax]`: the shifts `k` with every `x · 2^k` exact and finite.
pub fn exact_shifts(points: &[[f64; 2]]) -> (i32, i32) {
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    for &x in points.iter().flatten() {
        if x != 0.0 {
            let (l, h) = bit_range(x);
            lo = lo.min(l);
            hi = hi.max(h);
        }
    }
    if lo == i32::MAX {
        return (-1074, 1023);
    }
    (-1074 - lo, 1023 - hi)
}

/// `x · 2^k` by steps that move monotonically towards the result (exact when the result
/// is, [`exact_shifts`]).
pub fn shifted(x: f64, k: i32) -> f64 {
    let mut v = x;
    let mut left = k;
    while left != 0 {
        let step = left.clamp(-1000, 1000);
        v *= pow2(step);
        left -= step;
    }
    v
}

impl PrepareCase {
    /// Decode a case (never fails): see the module docs.
    pub fn decode(data: &[u8]) -> PrepareCase {
        let mut b = Bytes::new(data);
        let kind = b.below(4);
        let want_shift = b.u16();
        let beta = 1.0 + f64::from(b.below(32)) / 8.0;
        let rest = data.get(4..).unwrap_or(&[]);
        let mut points = if kind == 0 {
            // Clusters at very different exponents (the `large` target's mixed-scale family).
            let mut d = vec![0u8, 0, 3];
            let n = (rest.first().copied().unwrap_or(0) as u16) * 2;
            d[0] = n.to_le_bytes()[0];
            d[1] = n.to_le_bytes()[1];
            d.extend_from_slice(rest.get(1..).unwrap_or(&[]));
            crate::large::LargeCase::decode(&d).points
        } else {
            TriangulateCase::decode(rest).points
        };
        points.truncate(MAX_POINTS);
        if kind >= 2 {
            // Outliers: huge, tiny, subnormal.
            let mut ob = Bytes::new(rest.get(rest.len() / 2..).unwrap_or(&[]));
            for _ in 0..1 + ob.below(4) {
                let v = match ob.below(5) {
                    0 => f64::MAX,
                    1 => pow2(ob.range(300, 1023)),
                    2 => pow2(ob.range(-1074, -300)),
                    3 => f64::from_bits(1 + ob.below(200) as u64),
                    _ => 1e200,
                };
                let sign = if ob.below(2) == 0 { 1.0 } else { -1.0 };
                let p = if ob.below(2) == 0 {
                    [sign * v, 0.0]
                } else {
                    [1.0, sign * v]
                };
                points.push(p);
            }
        }
        points.retain(|p| p[0].is_finite() && p[1].is_finite());
        let (lo, hi) = exact_shifts(&points);
        let shift = lo + (want_shift as i32 % (hi - lo + 1));
        PrepareCase {
            points,
            shift,
            beta,
        }
    }
}

/// Representatives, edges, triangles (sorted, rotated), hull.
type Combinatorics = (Vec<usize>, Vec<(usize, usize)>, Vec<[usize; 3]>, Vec<usize>);

fn combinatorics(t: &Triangulation) -> Combinatorics {
    let reps = (0..t.points().len())
        .map(|i| t.representative(i).index())
        .collect();
    let edges = t
        .edges()
        .into_iter()
        .map(|(a, b)| (a.index(), b.index()))
        .collect();
    let mut tris: Vec<[usize; 3]> = t
        .triangles()
        .into_iter()
        .map(|tr| lune_oracle::delaunay::normalise_triangle(tr.map(|v| v.index())))
        .collect();
    tris.sort_unstable();
    let hull = t.hull().into_iter().map(|v| v.index()).collect();
    (reps, edges, tris, hull)
}

fn same_bits(a: &[Point], b: &[Point]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| p.x.to_bits() == q.x.to_bits() && p.y.to_bits() == q.y.to_bits())
}

/// Run the property of the module docs on one case.
pub fn check(case: &PrepareCase) -> Result<(), String> {
    let k = case.shift;
    let p: Vec<Point> = case
        .points
        .iter()
        .map(|&c| Point::new(c[0], c[1]))
        .collect();
    let q: Vec<Point> = p
        .iter()
        .map(|c| Point::new(shifted(c.x, k), shifted(c.y, k)))
        .collect();
    for (a, b) in p.iter().zip(&q) {
        let back = Point::new(shifted(b.x, -k), shifted(b.y, -k));
        if !b.is_finite() || !same_bits(&[back], &[*a]) {
            return Err(format!("harness: {a:?} times 2^{k} is not exact"));
        }
    }
    let s = InputScale::for_points(&p).map_err(|e| format!("scale of a finite set: {e}"))?;
    let tp = triangulate(&p, Algorithm::DivideAndConquer).map_err(|e| format!("P refused: {e}"))?;
    let tp = crate::threads::same_on_two_threads(&p, &tp)?;
    let tq = triangulate(&q, Algorithm::DivideAndConquer)
        .map_err(|e| format!("P·2^{k} refused: {e}"))?;
    if tp.scale() != s {
        return Err(format!(
            "triangulate chose {:?}, for_points {s:?}",
            tp.scale()
        ));
    }
    for (i, (&a, &b)) in p.iter().zip(tp.points()).enumerate() {
        let want = s.point_to_internal(a);
        if !same_bits(&[b], &[want]) || !same_bits(&[s.point_to_input(b)], &[a]) {
            return Err(format!(
                "point {i}: internal {b:?}, input {a:?}, scale {s:?}"
            ));
        }
    }
    if combinatorics(&tp) != combinatorics(&tq) {
        return Err(format!(
            "P and P·2^{k} triangulate differently (scales {:?}, {:?})",
            tp.scale(),
            tq.scale()
        ));
    }
    let same_units = same_bits(tp.points(), tq.points());
    if tp.scale().exponent() == tq.scale().exponent() + k && !same_units {
        return Err("the same internal units, different internal points".into());
    }
    for spec in Spec::every(case.beta) {
        let m = spec.method();
        let decided_by_predicates = PREDICATE_ONLY.contains(&m.name) || m.name == "cr";
        if !same_units && !decided_by_predicates {
            continue;
        }
        let a = spec.run(&tp);
        let b = spec.run(&tq);
        match (&a, &b) {
            (Ok(x), Ok(y)) => {
                if x.graph.edges() != y.graph.edges() {
                    return Err(format!(
                        "{}: different edges on P and P·2^{k}",
                        spec.label()
                    ));
                }
                // By their Debug text: a constructed length may be NaN (CR's `d_j` of a
                // cell that overflows), and NaN != NaN.
                if same_units && format!("{x:?}") != format!("{y:?}") {
                    return Err(format!(
                        "{}: different output in the same units",
                        spec.label()
                    ));
                }
            }
            (Err(e), _) | (_, Err(e))
                if m.family == Family::Reconstruction || m.name == "crust" =>
            {
                return Err(format!("{}: refused valid input: {e}", spec.label()))
            }
            _ if a.is_err() != b.is_err() => {
                return Err(format!("{}: {a:?} on P, {b:?} on P·2^{k}", spec.label()))
            }
            _ => {}
        }
    }
    check_predicates(&p, &q, k, case.beta)
}

fn check_predicates(p: &[Point], q: &[Point], k: i32, beta: f64) -> Result<(), String> {
    let n = p.len();
    if n == 0 {
        return Ok(());
    }
    let mut seed = 0x2545_f491_4f6c_dd1du64 ^ n as u64 ^ ((k as u64) << 32);
    let mut pick = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    for _ in 0..64.min(4 * n) {
        let i: [usize; 6] = [pick(), pick(), pick(), pick(), pick(), pick()];
        let a = i.map(|j| p[j]);
        let b = i.map(|j| q[j]);
        let f = |x: &[Point; 6]| -> Vec<i8> {
            use core::cmp::Ordering as O;
            let o = |v: O| v as i8;
            let d = |v: pr::DiskSide| o(v.sign());
            let c = |v: pr::CircleSide| match v {
                pr::CircleSide::Inside => -1,
                pr::CircleSide::On => 0,
                pr::CircleSide::Outside => 1,
            };
            let or = match pr::orient2d(x[0], x[1], x[2]) {
                pr::Orientation::Clockwise => -1,
                pr::Orientation::Collinear => 0,
                pr::Orientation::CounterClockwise => 1,
            };
            vec![
                or,
                c(pr::in_circle(x[0], x[1], x[2], x[3])),
                c(pr::in_circle_perturbed(x[0], x[1], x[2], x[3])),
                o(pr::compare_distance(x[0], x[1], x[2])),
                o(pr::compare_lengths(x[0], x[1], x[2], x[3])),
                d(pr::diametral_side(x[0], x[1], x[2])),
                d(pr::lune_side(x[0], x[1], x[2])),
                o(pr::angle_sign(x[0], x[1], x[2])),
                d(pr::beta_lune_side(x[0], x[1], x[2], beta)),
                d(pr::beta_circle_side(x[0], x[1], x[2], beta)),
                o(pr::compare_circumradius(x[0], x[1], x[2], x[3], x[4])),
                o(pr::compare_distance_sum(x[0], x[1], x[2], x[3], x[4], x[5])),
            ]
        };
        let (fa, fb) = (f(&a), f(&b));
        if fa != fb {
            return Err(format!(
                "predicates differ on points {i:?} and their images times 2^{k}: {fa:?} vs {fb:?}"
            ));
        }
        // compare_distance_to with a radius: |a1 - a0| rounded, in each set's units.
        let r = (a[1].x - a[0].x).abs();
        let rq = shifted(r, k);
        if r.is_finite() && shifted(rq, -k) == r {
            let x = pr::compare_distance_to(a[0], r, a[2]);
            let y = pr::compare_distance_to(b[0], rq, b[2]);
            if x != y {
                return Err(format!(
                    "compare_distance_to({:?}, {r:?}, {:?}) = {x:?}, times 2^{k}: {y:?}",
                    a[0], a[2]
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shifts_are_exact_at_both_ends() {
        let pts = [[f64::from_bits(1), 0.0], [3.0, f64::MAX]];
        assert_eq!(exact_shifts(&pts), (0, 0));
        let pts = [[1.0, 0.5]];
        let (lo, hi) = exact_shifts(&pts);
        assert_eq!((lo, hi), (-1073, 1023));
        assert_eq!(shifted(1.0, lo), f64::from_bits(2));
        assert_eq!(shifted(shifted(0.5, lo), -lo), 0.5);
        assert_eq!(shifted(1.0, hi), pow2(1023));
    }
}
